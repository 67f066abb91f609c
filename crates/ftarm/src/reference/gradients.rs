//! Analytic gradients ∇K (eqs. 11, 13, 14) and ∇I (eqs. 15–17), per radian.
//!
//! K is differentiable where the worst failure F is unique and its σ₆ is simple and nonzero.
//! At a tie between failures the gradient of the lowest-index worst failure is returned: a
//! deterministic one-sided derivative (an element of K's Clarke subdifferential).

use nalgebra::Vector6;

use crate::reference::jacobian_derivative::contract;
use crate::reference::kinematics::{Jacobian, Kinematics};
use crate::reference::measures::{FaultAnalysis, TASK_DIM, failure_svd, failure_vectors};

/// ∇K and ∇I at one configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct Gradients {
    /// ∂K/∂θ_i (eq. 11); zeros when n ≤ 6 (K ≡ 0).
    pub grad_k: Vec<f64>,
    /// ∂I/∂θ_i (eq. 17); zeros when n < 6 or J = 0.
    pub grad_i: Vec<f64>,
}

/// `∂σ/∂θ_i = uᵀ (∂J/∂θ_i) v` for a singular triplet (u, v) of J or of a failure Jacobian.
fn singular_value_gradient(kin: &Kinematics, u: &Vector6<f64>, v: &[f64]) -> Vec<f64> {
    let mut g = vec![0.0; kin.dof()];
    contract(kin, u, v, &mut g);
    g
}

/// ∇(fσm) for one failure `f` (0-based); zeros when n ≤ 6.
pub fn failure_gradient(kin: &Kinematics, j: &Jacobian, f: usize) -> Vec<f64> {
    match failure_vectors(&failure_svd(j, f), f) {
        Some((u, v)) => singular_value_gradient(kin, &u, &v),
        None => vec![0.0; kin.dof()],
    }
}

/// ∇K (eq. 11) and ∇I (eq. 17) from an analysis of `kin`'s Jacobian.
pub fn gradients(kin: &Kinematics, analysis: &FaultAnalysis) -> Gradients {
    let n = kin.dof();
    let grad_k = match &analysis.worst_vectors {
        Some((u, v)) => singular_value_gradient(kin, u, v),
        None => vec![0.0; n],
    };
    let svd = &analysis.svd;
    let grad_i = if svd.sigma.len() == TASK_DIM && svd.sigma[0] > 0.0 {
        let (s1, s6) = (svd.sigma[0], svd.sigma[TASK_DIM - 1]);
        let v1: Vec<f64> = svd.v.column(0).iter().copied().collect();
        let v6: Vec<f64> = svd.v.column(TASK_DIM - 1).iter().copied().collect();
        let d1 = singular_value_gradient(kin, &svd.u_col(0), &v1);
        let d6 = singular_value_gradient(kin, &svd.u_col(TASK_DIM - 1), &v6);
        d1.iter()
            .zip(&d6)
            .map(|(a, b)| (s1 * b - s6 * a) / (s1 * s1))
            .collect()
    } else {
        vec![0.0; n]
    };
    Gradients { grad_k, grad_i }
}
