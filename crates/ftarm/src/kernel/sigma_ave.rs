//! σave (eq. 6), the mean of the six singular values of J, without allocation: one Gram matrix
//! G = JJᵀ (`linalg::sym6`), its Householder tridiagonal (`linalg::tridiagonal`, the kernel's
//! own reduction) and every eigenvalue by implicit QL; σave = Σ √λ_i / 6 = tr(G^{1/2}) / 6.
//!
//! Like every Gram-matrix path (the nalgebra eigendecomposition it replaces in the design
//! search included), each λ_i is known to O(ε·tr G) absolutely, so a singular value σ_i
//! carries an error ≈ ε·tr G / (2σ_i): ≲ 1e-13 relative to σave unless J is within ~1e-4 (in
//! σ₆/σ₁) of a singularity, and ≈ √ε·‖J‖ at an exact one.

use super::chain::Column;
use crate::linalg::sym6::gram;
use crate::linalg::tridiagonal::Tridiagonal;

/// σave of the 6×n Jacobian with `columns` (eq. 6).
#[inline]
pub fn sigma_ave_of(columns: &[Column]) -> f64 {
    let t = Tridiagonal::<f64>::new(gram(columns));
    t.eigenvalues()
        .iter()
        .map(|l| l.max(0.0).sqrt())
        .sum::<f64>()
        / 6.0
}
