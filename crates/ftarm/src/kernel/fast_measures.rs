//! The measures of one Jacobian on the fast path, for batches: every fσm (eq. 2), K and F
//! (eq. 3), σ₁ ≥ … ≥ σ₆ of J, I = σ₆/σ₁ (eq. 7) and σave (eq. 6), from one Gram matrix
//! G = JJᵀ. The n failures and J itself go through one lane pass of eight (`failure`'s
//! tridiagonal and Laguerre iteration, J in a lane of its own, as in the gradients' jobs), so
//! for n = 7 one pass gives every value; the J lane's eigenvalues by implicit QL give
//! σ₁…σ₅, its certified smallest singular value (or the exact SVD's) gives σ₆.
//!
//! Accuracy: fσm, K and σ₆ as the kernel's (1e-10 relative / 1e-12 absolute against the
//! reference); σ₁…σ₅ from eigenvalues of G carry ≈ ε·tr G / (2σ_i) absolutely (see
//! `sigma_ave`). [`k_of_columns`] is [`super::failure::k_only`], the routine behind
//! [`super::FaultKernel::k`], so a Jacobian taken from [`super::Chain`] gives K bit for bit.

use super::chain::Column;
use super::failure::{FailureValues, k_only};
use super::fallback::svd_without;
use super::smallest_singular::{NO_SKIP, smallest_singular_of};
use crate::linalg::lanes::LANES;
use crate::linalg::sym6::{downdate_lanes, gram, trace};
use crate::linalg::tridiagonal::Tridiagonal;
use crate::model::robot::MAX_JOINTS;
use crate::reference::measures::{TASK_DIM, worst_failure};

/// Every measure of one Jacobian that the fast path computes without gradients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FastMeasures {
    /// fσm for every f, K and F (0-based).
    pub failures: FailureValues,
    /// σ₁ ≥ … ≥ σ₆ of J.
    pub sigma: [f64; 6],
    /// I = σ₆/σ₁ (eq. 7); 0 for a zero J.
    pub isotropy: f64,
    /// σave = (σ₁ + … + σ₆)/6 (eq. 6).
    pub sigma_ave: f64,
}

/// K = min_f fσm (eq. 3) of the 6×n Jacobian with `columns` (n ≤ 32): exactly
/// [`super::FaultKernel::k`]'s routine.
#[inline]
pub fn k_of_columns(columns: &[Column]) -> f64 {
    k_only(columns)
}

/// The measures of the 6×n Jacobian with `columns` (1 ≤ n ≤ 32).
pub fn fast_measures(columns: &[Column]) -> FastMeasures {
    let n = columns.len();
    debug_assert!(n <= MAX_JOINTS, "at most {MAX_JOINTS} columns");
    let g = gram(columns);
    let scale = trace(&g);
    let mut failures = FailureValues {
        n,
        sigma_fail: [0.0; MAX_JOINTS],
        k: 0.0,
        worst: 0,
        fallbacks: 0,
    };
    let mut sigma6 = 0.0;
    let mut eigen = [0.0; 6];
    // Jobs 0..n are the failures (only when n > 6: else every fσm is 0), job n is J.
    let first = if n > TASK_DIM { 0 } else { n };
    for c0 in (first..=n).step_by(LANES) {
        let count = LANES.min(n + 1 - c0);
        let used = count.min(n.saturating_sub(c0));
        let mut skip = [NO_SKIP; LANES];
        for (l, s) in skip.iter_mut().enumerate().take(used) {
            *s = c0 + l;
        }
        // Lanes past `used` hold G itself (J's lane is the one at job n).
        let t = Tridiagonal::new(downdate_lanes(&g, &columns[c0..c0 + used]));
        let lanes = smallest_singular_of(&t, columns, &skip, scale, false);
        for l in 0..count {
            let job = c0 + l;
            let skip_col = (job < n).then_some(job);
            let value = if lanes.uncertain_value[l] {
                failures.fallbacks += u32::from(job < n);
                svd_without(columns, skip_col).sigma_min6()
            } else {
                lanes.sigma.0[l]
            };
            if job < n {
                failures.sigma_fail[job] = value;
            } else {
                sigma6 = value;
                let all = t.eigenvalues();
                for (e, lane) in eigen.iter_mut().zip(all) {
                    *e = lane.0[l];
                }
            }
        }
    }
    if n > TASK_DIM {
        failures.worst = worst_failure(failures.sigma_fail());
        failures.k = failures
            .sigma_fail()
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
    }
    let mut sigma = eigen.map(|l| if l > 0.0 { l.sqrt() } else { 0.0 });
    sigma.sort_by(|a, b| b.total_cmp(a));
    sigma[5] = sigma6;
    let isotropy = if sigma[0] > 0.0 {
        sigma6 / sigma[0]
    } else {
        0.0
    };
    FastMeasures {
        failures,
        sigma,
        isotropy,
        sigma_ave: sigma.iter().sum::<f64>() / 6.0,
    }
}
