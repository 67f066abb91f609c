//! The measures of one Jacobian on the fast path, for batches: every fσm (eq. 2), K and F
//! (eq. 3), σ₁ ≥ … ≥ σ₆ of J, I = σ₆/σ₁ (eq. 7) and σave (eq. 6), from one Gram matrix
//! G = JJᵀ. The n failures and J itself go through one lane pass of eight (`failure`'s
//! tridiagonal and Laguerre iteration, J in a lane of its own, as in the gradients' jobs), so
//! for n = 7 one pass gives every fσm and σ₆ (certified, or the exact SVD's); σ₁…σ₅ are the
//! eigenvalues of G by implicit QL, eight Jacobians' Gram matrices side by side in SIMD lanes
//! ([`fast_measures_lanes`], as `sigma_ave` does).
//!
//! Accuracy: fσm, K and σ₆ as the kernel's (1e-10 relative / 1e-12 absolute against the
//! reference); σ₁…σ₅ from eigenvalues of G carry ≈ ε·tr G / (2σ_i) absolutely (see
//! `sigma_ave`). [`k_of_columns`] is `kernel::failure::k_only`, the routine behind
//! [`super::FaultKernel::k`], so a Jacobian taken from [`super::Chain`] gives K bit for bit.

use super::chain::Column;
use super::failure::{FailureValues, k_only};
use super::fallback::svd_without;
use super::smallest_singular::{NO_SKIP, smallest_singular_of};
use crate::linalg::lanes::{F8, LANES};
use crate::linalg::sym6::{Sym6, downdate_lanes, gram, trace};
use crate::linalg::tridiagonal::{Sym6x8, Tridiagonal};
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

/// The measures of the 6×n Jacobian with `columns` (1 ≤ n ≤ 32): [`fast_measures_lanes`]
/// with one Jacobian (which costs the eigenvalue sweep of eight; batch for speed).
pub fn fast_measures(columns: &[Column]) -> FastMeasures {
    let mut out = [EMPTY; LANES];
    fast_measures_lanes(&[columns], &mut out);
    out[0]
}

const EMPTY: FastMeasures = FastMeasures {
    failures: FailureValues {
        n: 0,
        sigma_fail: [0.0; MAX_JOINTS],
        k: 0.0,
        worst: 0,
        fallbacks: 0,
    },
    sigma: [0.0; 6],
    isotropy: 0.0,
    sigma_ave: 0.0,
};

/// The measures of up to eight Jacobians (`jacobians[c]` the columns of the c-th, 1 ≤ n ≤ 32
/// each) into `out[c]`. Their Gram matrices share one implicit-QL sweep for σ₁…σ₅, one
/// per SIMD lane; a lane's result does not depend on the others, so every Jacobian gets
/// exactly the values it gets alone.
pub fn fast_measures_lanes(jacobians: &[&[Column]], out: &mut [FastMeasures]) {
    assert!(
        jacobians.len() <= LANES && out.len() >= jacobians.len(),
        "at most eight Jacobians, and room for them"
    );
    // Unused lanes hold the identity, which needs no QL sweep.
    let mut grams: Sym6x8 = [[F8::splat(0.0); 6]; 6];
    for (i, row) in grams.iter_mut().enumerate() {
        row[i] = F8::splat(1.0);
    }
    for (c, (columns, o)) in jacobians.iter().zip(out.iter_mut()).enumerate() {
        let g = gram(columns);
        for (row, grow) in grams.iter_mut().zip(&g) {
            for (x, v) in row.iter_mut().zip(grow) {
                x.0[c] = *v;
            }
        }
        let (failures, sigma6) = failures_and_sigma6(columns, &g);
        *o = FastMeasures {
            failures,
            sigma: [0.0, 0.0, 0.0, 0.0, 0.0, sigma6],
            ..EMPTY
        };
    }
    let eigen = Tridiagonal::new(grams).eigenvalues();
    for (c, o) in out.iter_mut().enumerate().take(jacobians.len()) {
        let mut sigma = eigen.map(|l| {
            let l = l.0[c];
            if l > 0.0 { l.sqrt() } else { 0.0 }
        });
        sigma.sort_by(|a, b| b.total_cmp(a));
        let sigma6 = o.sigma[5];
        sigma[5] = sigma6;
        o.sigma = sigma;
        o.isotropy = if sigma[0] > 0.0 {
            sigma6 / sigma[0]
        } else {
            0.0
        };
        o.sigma_ave = sigma.iter().sum::<f64>() / 6.0;
    }
}

/// Every fσm, K and F, and σ₆ of J itself, of the Jacobian with `columns` and Gram matrix
/// `g`: the failures (only when n > 6: else every fσm is 0) and J (job n) eight per lane
/// pass, each certified or taken from the exact SVD.
fn failures_and_sigma6(columns: &[Column], g: &Sym6) -> (FailureValues, f64) {
    let n = columns.len();
    debug_assert!((1..=MAX_JOINTS).contains(&n), "1 to {MAX_JOINTS} columns");
    let scale = trace(g);
    let mut failures = FailureValues {
        n,
        ..EMPTY.failures
    };
    let mut sigma6 = 0.0;
    let first = if n > TASK_DIM { 0 } else { n };
    for c0 in (first..=n).step_by(LANES) {
        let count = LANES.min(n + 1 - c0);
        let used = count.min(n.saturating_sub(c0));
        let mut skip = [NO_SKIP; LANES];
        for (l, s) in skip.iter_mut().enumerate().take(used) {
            *s = c0 + l;
        }
        // Lanes past `used` hold G itself (J's lane is the one at job n).
        let t = Tridiagonal::new(downdate_lanes(g, &columns[c0..c0 + used]));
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
    (failures, sigma6)
}
