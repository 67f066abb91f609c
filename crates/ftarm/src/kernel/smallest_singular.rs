//! σ₆ (the smallest of the six task-space singular values) of J or of failure Jacobians ᶠJ
//! (eqs. 2–3), eight at once, from their 6×6 Gram matrices, with a one-sided refinement that
//! undoes the precision loss of squaring.
//!
//! 1. λ₆ of each Gram matrix A by Householder tridiagonalisation and Laguerre's iteration
//!    ([`crate::linalg::extreme_eigen`]); its absolute error is O(ε·tr G).
//! 2. If λ₆ ≥ [`DIRECT_RATIO`]·tr G, σ₆ = √λ₆ already has relative error ≤ O(ε)/DIRECT_RATIO.
//! 3. Otherwise (and whenever the singular vectors are wanted) the eigenvector u of λ₆ is found
//!    by inverse iteration and σ₆ is recomputed from the columns themselves as ‖ᶠJᵀu‖. Its
//!    error is second order in the angle error of u, which is O(ε·tr G / gap) with
//!    gap = λ₅ − λ₆, so the result is as accurate as an SVD's when the gap is not tiny.
//! 4. If a Sturm count finds λ₅ < λ₆ + [`GAP_RATIO`]·tr G the result is flagged uncertain and
//!    the caller falls back to the exact SVD ([`super::fallback`]).

use super::chain::Column;
use crate::linalg::extreme_eigen::{inverse_iteration, smallest_eigenvalue, two_below};
use crate::linalg::lanes::{F8, LANES, M8, and, not, or};
use crate::linalg::tridiagonal::{Sym6x8, Tridiagonal};

/// λ₆ ≥ this · tr G: σ₆ = √λ₆ is returned directly (relative error ≲ 1e-13 · (c/20)).
pub const DIRECT_RATIO: f64 = 1e-3;
/// λ₅ − λ₆ below this · tr G: too close a pair to refine; fall back to the exact SVD.
pub const GAP_RATIO: f64 = 1e-4;
/// Marks a lane that skips no column.
pub const NO_SKIP: usize = usize::MAX;

/// σ₆ per lane and, when computed, the left singular vectors u₆.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Smallest {
    /// σ₆ (√λ₆ where λ₆ is large, ‖Mᵀu‖ otherwise). For a lane holding −G this is σ₁.
    pub sigma: F8,
    /// λ₆ of the lane's matrix.
    pub lambda: F8,
    /// u₆ per lane (unit), present when refined or asked for.
    pub u: Option<[F8; 6]>,
    /// Lanes whose σ cannot be certified (use the exact SVD).
    pub uncertain_value: M8,
    /// Lanes whose u cannot be certified (σ₅ ≈ σ₆).
    pub uncertain_vector: M8,
}

/// ‖Mᵀu‖ per lane, M = `columns` without column `skip[l]`.
#[inline(always)]
pub fn norm_of_transpose_times(columns: &[Column], skip: &[usize; LANES], u: &[F8; 6]) -> F8 {
    let mut s = F8::splat(0.0);
    for (k, c) in columns.iter().enumerate() {
        let mut d = u[0] * F8::splat(c[0]);
        for r in 1..6 {
            d += u[r] * F8::splat(c[r]);
        }
        let keep: M8 = skip.map(|f| f != k);
        s += F8::select(keep, d * d, F8::splat(0.0));
    }
    s.sqrt()
}

/// σ₆ of each lane's M (= `columns` without `skip[l]`) from its Gram matrix in `a`; `scale` =
/// tr G of the full J.
#[inline(always)]
pub fn smallest_singular(
    a: Sym6x8,
    columns: &[Column],
    skip: &[usize; LANES],
    scale: f64,
    want_vectors: bool,
) -> Smallest {
    smallest_singular_of(&Tridiagonal::new(a), columns, skip, scale, want_vectors)
}

/// As [`smallest_singular`], from the lanes' tridiagonal reduction `t` (kept by callers that
/// need more of it, such as σ₁ of J).
#[inline(always)]
pub fn smallest_singular_of(
    t: &Tridiagonal,
    columns: &[Column],
    skip: &[usize; LANES],
    scale: f64,
    want_vectors: bool,
) -> Smallest {
    let mu = smallest_eigenvalue(t);
    let sc = F8::splat(scale);
    let nonfinite: M8 = mu.0.map(|m| !m.is_finite());
    let direct = not(mu.lt(F8::splat(DIRECT_RATIO) * sc));
    let direct_sigma = mu.max(F8::splat(0.0)).sqrt();
    if !want_vectors && direct.iter().all(|&d| d) {
        return Smallest {
            sigma: direct_sigma,
            lambda: mu,
            u: None,
            uncertain_value: nonfinite,
            uncertain_vector: [true; LANES],
        };
    }
    let close_pair = two_below(t, mu + F8::splat(GAP_RATIO) * sc);
    let x = inverse_iteration(t, mu);
    let mut u = t.back_transform(&x);
    let mut norm2 = F8::splat(0.0);
    for v in &u {
        norm2 += *v * *v;
    }
    let inv = F8::splat(1.0) / norm2.sqrt();
    for v in &mut u {
        *v *= inv;
    }
    let refined = norm_of_transpose_times(columns, skip, &u);
    let bad: M8 = refined.0.map(|s| !s.is_finite());
    let uncertain_vector = or(or(close_pair, nonfinite), bad);
    Smallest {
        sigma: F8::select(direct, direct_sigma, refined),
        lambda: mu,
        u: Some(u),
        uncertain_value: or(nonfinite, and(not(direct), or(close_pair, bad))),
        uncertain_vector,
    }
}
