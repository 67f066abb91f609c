//! The threshold test K > γ (eq. 3) without computing K: K > γ exactly when every
//! ᶠJᶠJᵀ − γ²I = G − j_f j_fᵀ − γ²I is positive definite, which one LDLᵀ per failure decides.

use super::chain::Column;
use super::ldlt::is_positive_definite;
use super::sym6::{downdate, gram};
use crate::measures::TASK_DIM;

/// Whether K > γ for the Jacobian with these columns. Stops at the first failure f with
/// fσm ≤ γ. Exact up to round-off: decisions may differ from K > γ only where
/// |K − γ| ≲ ε·tr(G)/γ (about 1e-13 for the paper's arms at γ = 0.2).
#[inline]
pub fn k_exceeds(columns: &[Column], gamma: f64) -> bool {
    if gamma < 0.0 {
        return true;
    }
    if columns.len() <= TASK_DIM {
        return false;
    }
    let g = gram(columns);
    let shift = gamma * gamma;
    columns
        .iter()
        .all(|j| is_positive_definite(&downdate(&g, j, shift)))
}
