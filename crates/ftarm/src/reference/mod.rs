//! The reference path: slow, allocation-happy and obviously right. Forward kinematics and the
//! geometric Jacobian (eq. 1, [`kinematics`]), its derivative (eq. 13,
//! [`jacobian_derivative`]), every measure of the paper from full SVDs (eqs. 2–7,
//! [`measures`]) and the analytic gradients (eqs. 11–17, [`gradients`]), and the velocity ellipsoids of J and ᶠJ
//! ([`velocity_ellipsoid`]). The fast kernel
//! ([`crate::kernel`]) is tested against this path.

pub mod gradients;
pub mod jacobian_derivative;
pub mod kinematics;
pub mod measures;
pub mod velocity_ellipsoid;
