//! Damped least-squares pseudo-inverse (Nakamura–Hanafusa / Maciejewski–Klein style): exact
//! `J⁺` away from singularities, smoothly damped when σ_min falls below a threshold so that
//! every solve stays finite.

use nalgebra::{DVector, Dyn, OMatrix, U6, Vector6};

use crate::linalg::svd::Svd6;

/// σ_min below which damping switches on.
pub const DAMPING_THRESHOLD: f64 = 1e-3;
/// Largest damping factor λ (reached when σ_min = 0).
pub const MAX_DAMPING: f64 = 1e-2;

/// Solves `J Δθ = e` in the damped least-squares sense:
/// `Δθ = Σ_i σ_i / (σ_i² + λ²) v_i u_iᵀ e` with `λ² = (1 − (σ_min/ε)²) λ_max²` when `σ_min < ε`.
pub fn damped_solve(j: &OMatrix<f64, U6, Dyn>, e: &Vector6<f64>) -> DVector<f64> {
    let svd = Svd6::new(j);
    let smin = svd.sigma_min6();
    let lambda2 = if smin < DAMPING_THRESHOLD {
        (1.0 - (smin / DAMPING_THRESHOLD).powi(2)) * MAX_DAMPING * MAX_DAMPING
    } else {
        0.0
    };
    let mut x = DVector::zeros(j.ncols());
    for (i, &s) in svd.sigma.iter().enumerate() {
        let denom = s * s + lambda2;
        if denom > 0.0 {
            let coef = s / denom * svd.u_col(i).dot(e);
            x.axpy(coef, &svd.v.column(i), 1.0);
        }
    }
    x
}
