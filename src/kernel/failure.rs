//! Every failure singular value fσm = σ₆(ᶠJ) (eq. 2) and K = min_f fσm (eq. 3) from one Gram
//! matrix G = JJᵀ and n rank-1 downdates ᶠJᶠJᵀ = G − j_f j_fᵀ, eight failures at a time.

use super::chain::Column;
use super::fallback::svd_without;
use super::lanes::LANES;
use super::smallest_singular::{NO_SKIP, smallest_singular};
use super::sym6::{Sym6, downdate_lanes, gram, trace};
use crate::measures::TASK_DIM;
use crate::robot::MAX_JOINTS;

/// fσm for every f, K and F, as in [`crate::measures::FaultMeasures`] but on the stack.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FailureValues {
    /// Number of joints n.
    pub n: usize,
    /// fσm for f = 1..n at index f−1 (entries `n..` are zero).
    pub sigma_fail: [f64; MAX_JOINTS],
    /// K = min_f fσm (eq. 3); 0 when n ≤ 6.
    pub k: f64,
    /// F = argmin_f fσm, 0-based; ties go to the lowest index.
    pub worst: usize,
    /// How many fσm took the exact-SVD fallback.
    pub fallbacks: u32,
}

impl FailureValues {
    /// fσm as a slice of length n.
    pub fn sigma_fail(&self) -> &[f64] {
        &self.sigma_fail[..self.n]
    }
}

/// fσm, K and F of the Jacobian whose columns are `columns` (n ≤ 32).
#[inline]
pub fn failure_values(columns: &[Column]) -> FailureValues {
    let n = columns.len();
    if n <= TASK_DIM {
        // ᶠJ has fewer than six columns: every fσm is 0.
        return FailureValues {
            n,
            sigma_fail: [0.0; MAX_JOINTS],
            k: 0.0,
            worst: 0,
            fallbacks: 0,
        };
    }
    let g = gram(columns);
    failure_values_from_gram(columns, &g, trace(&g))
}

/// As [`failure_values`] with G = JJᵀ and `scale` = tr G already computed (n > 6).
#[inline]
pub fn failure_values_from_gram(columns: &[Column], g: &Sym6, scale: f64) -> FailureValues {
    let n = columns.len();
    let mut out = FailureValues {
        n,
        sigma_fail: [0.0; MAX_JOINTS],
        k: 0.0,
        worst: 0,
        fallbacks: 0,
    };
    for f0 in (0..n).step_by(LANES) {
        let count = LANES.min(n - f0);
        let mut skip = [NO_SKIP; LANES];
        for (l, s) in skip.iter_mut().enumerate().take(count) {
            *s = f0 + l;
        }
        let a = downdate_lanes(g, &columns[f0..f0 + count]);
        let lanes = smallest_singular(a, columns, &skip, scale, false);
        for l in 0..LANES.min(n - f0) {
            let f = f0 + l;
            out.sigma_fail[f] = if lanes.uncertain_value[l] {
                out.fallbacks += 1;
                svd_without(columns, Some(f)).sigma_min6()
            } else {
                lanes.sigma.0[l]
            };
        }
    }
    for f in 1..n {
        if out.sigma_fail[f] < out.sigma_fail[out.worst] {
            out.worst = f;
        }
    }
    out.k = out.sigma_fail[out.worst];
    out
}
