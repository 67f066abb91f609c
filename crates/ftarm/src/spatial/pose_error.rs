//! End-effector pose error: position difference and the rotation vector (axis·angle) of
//! `R_target · R_currentᵀ`, stacked like the Jacobian rows (linear on top).

use nalgebra::{Matrix3, Rotation3, Vector3, Vector6};

use crate::spatial::frame::Frame;

/// Error from `current` to `target`: `[p_t − p_c ; log(R_t R_cᵀ)]` (m and rad).
pub fn pose_error(target: &Frame, current: &Frame) -> Vector6<f64> {
    let dp = target.translation - current.translation;
    let w = rotation_vector(&(target.rotation * current.rotation.transpose()));
    Vector6::new(dp.x, dp.y, dp.z, w.x, w.y, w.z)
}

/// The rotation vector (axis · angle) of a rotation matrix, accurate for tiny angles too.
pub fn rotation_vector(r: &Matrix3<f64>) -> Vector3<f64> {
    let s = Vector3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    ) * 0.5;
    let sin = s.norm();
    let cos = (r.trace() - 1.0) * 0.5;
    if sin < 1e-7 && cos > 0.0 {
        // θ = asin(sin θ) = sin θ·(1 + O(sin²θ)), so θ²/6 needs no atan2 (the case of every
        // converged Newton iterate of the stepper).
        return s * (1.0 + sin * sin / 6.0);
    }
    let angle = sin.atan2(cos);
    if angle < 1e-6 {
        // θ/sin θ = 1 + θ²/6 + …
        s * (1.0 + angle * angle / 6.0)
    } else if angle < 3.0 {
        s * (angle / sin)
    } else {
        // Near π the antisymmetric part vanishes; use nalgebra's eigen-based axis.
        Rotation3::from_matrix_unchecked(*r).scaled_axis()
    }
}

/// `(‖position error‖ in m, ‖orientation error‖ in rad)` of a [`pose_error`] vector.
pub fn error_norms(e: &Vector6<f64>) -> (f64, f64) {
    (
        Vector3::new(e[0], e[1], e[2]).norm(),
        Vector3::new(e[3], e[4], e[5]).norm(),
    )
}
