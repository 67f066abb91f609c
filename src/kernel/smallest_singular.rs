//! σ₆ (the smallest of the six task-space singular values) of J or of a failure Jacobian ᶠJ
//! (eqs. 2–3) from its 6×6 Gram matrix, with a one-sided refinement that undoes the
//! precision loss of squaring.
//!
//! 1. λ₆ of the Gram matrix A by Householder tridiagonalisation and Laguerre's iteration
//!    ([`super::extreme_eigen`]); its absolute error is O(ε·tr G).
//! 2. If λ₆ ≥ [`DIRECT_RATIO`]·tr G, σ₆ = √λ₆ already has relative error ≤ O(ε)/DIRECT_RATIO.
//! 3. Otherwise (and whenever the singular vectors are wanted) the eigenvector u of λ₆ is found
//!    by inverse iteration and σ₆ is recomputed from the columns themselves as ‖ᶠJᵀu‖. Its
//!    error is second order in the angle error of u, which is O(ε·tr G / gap) with
//!    gap = λ₅ − λ₆, so the result is as accurate as an SVD's when the gap is not tiny.
//! 4. If a Sturm count finds λ₅ < λ₆ + [`GAP_RATIO`]·tr G the result cannot be certified and
//!    the caller falls back to the exact SVD ([`super::fallback`]).

use super::chain::Column;
use super::extreme_eigen::{count_below, inverse_iteration, smallest_eigenvalue};
use super::sym6::Sym6;
use super::tridiagonal::Tridiagonal;

/// λ₆ ≥ this · tr G: σ₆ = √λ₆ is returned directly (relative error ≲ 1e-13 · (c/20)).
pub const DIRECT_RATIO: f64 = 1e-3;
/// λ₅ − λ₆ below this · tr G: too close a pair to refine; fall back to the exact SVD.
pub const GAP_RATIO: f64 = 1e-4;

/// σ₆ and, when computed, its left singular vector u₆.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Smallest {
    /// σ₆ ≥ 0.
    pub sigma: f64,
    /// u₆ (unit), present when refined or asked for.
    pub u: Option<[f64; 6]>,
}

/// ‖Mᵀu‖ for M = the columns without `skip`: the singular value belonging to a unit u.
#[inline(always)]
pub fn norm_of_transpose_times(columns: &[Column], skip: Option<usize>, u: &[f64; 6]) -> f64 {
    let mut s = 0.0;
    for (k, c) in columns.iter().enumerate() {
        if Some(k) == skip {
            continue;
        }
        let d = c[0] * u[0] + c[1] * u[1] + c[2] * u[2] + c[3] * u[3] + c[4] * u[4] + c[5] * u[5];
        s += d * d;
    }
    s.sqrt()
}

/// σ₆ of M (= `columns` without `skip`) from its Gram matrix `a`; `scale` = tr G of the full
/// J. `None` when the fast path cannot certify its accuracy (use the exact SVD).
#[inline]
pub fn smallest_singular(
    a: &Sym6,
    columns: &[Column],
    skip: Option<usize>,
    scale: f64,
    want_vector: bool,
) -> Option<Smallest> {
    let t = Tridiagonal::new(a);
    let mu = smallest_eigenvalue(&t);
    if !mu.is_finite() {
        return None;
    }
    if !want_vector && mu >= DIRECT_RATIO * scale {
        return Some(Smallest {
            sigma: mu.sqrt(),
            u: None,
        });
    }
    if count_below(&t, mu + GAP_RATIO * scale) >= 2 {
        return None;
    }
    let x = inverse_iteration(&t, mu);
    let mut u = t.back_transform(&x);
    let norm = u.iter().map(|v| v * v).sum::<f64>().sqrt();
    if !(norm > 0.0 && norm.is_finite()) {
        return None;
    }
    for v in &mut u {
        *v /= norm;
    }
    let sigma = norm_of_transpose_times(columns, skip, &u);
    sigma.is_finite().then_some(Smallest { sigma, u: Some(u) })
}
