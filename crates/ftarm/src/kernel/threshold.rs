//! The threshold test K > γ (eq. 3) without computing K: K > γ exactly when every
//! ᶠJᶠJᵀ − γ²I = G − j_f j_fᵀ − γ²I is positive definite. By Haynsworth's inertia formula
//! that holds exactly when `G − γ²I ≻ 0` and `j_fᵀ(G − γ²I)⁻¹j_f < 1` for every f: one LDLᵀ
//! and n triangular solves.

use super::chain::Column;
use crate::linalg::ldlt::Ldlt;
use crate::linalg::sym6::gram;
use crate::reference::measures::TASK_DIM;

/// Whether K > γ for the Jacobian with these columns. Exact up to round-off: decisions may
/// differ from K > γ only where |K² − γ²| ≲ ε·tr G (about 1e-14 for the paper's arms), or where
/// G − γ²I is within round-off of singular.
#[inline]
pub fn k_exceeds(columns: &[Column], gamma: f64) -> bool {
    if gamma < 0.0 {
        return true;
    }
    if columns.len() <= TASK_DIM {
        return false;
    }
    let mut a = gram(columns);
    let shift = gamma * gamma;
    for (i, row) in a.iter_mut().enumerate() {
        row[i] -= shift;
    }
    // λ₆(ᶠJᶠJᵀ) ≤ λ₆(G): if G − γ²I is not positive definite, no failure matrix is.
    let Some(l) = Ldlt::new(&a) else {
        return false;
    };
    columns.iter().all(|j| l.quadratic_inverse(j) < 1.0)
}
