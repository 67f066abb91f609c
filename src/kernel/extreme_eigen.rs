//! The smallest eigenvalue of a 6×6 symmetric tridiagonal T and its eigenvector, without a
//! full eigendecomposition.
//!
//! The LDLᵀ pivots `q_k(μ)` of `T − μI` (the Sturm sequence) give, with their first two
//! μ-derivatives, the number of eigenvalues below μ and `S₁ = Σ 1/(λ_i − μ)`,
//! `S₂ = Σ 1/(λ_i − μ)²`. Laguerre's iteration `μ ← μ + 6 / (S₁ + √(5(6S₂ − S₁²)))` started
//! below λ_min increases monotonically to λ_min and converges cubically (the characteristic
//! polynomial has only real roots), typically in 2–4 steps. The eigenvector then comes from
//! two steps of inverse iteration with the (positive semi-definite) `T − μI`.

use super::tridiagonal::Tridiagonal;

/// Most Laguerre steps (the iteration converges in far fewer).
const MAX_STEPS: usize = 40;
const N: f64 = 6.0;

/// Sturm data of `T − μI`: eigenvalues below μ, S₁ and S₂.
#[derive(Debug, Clone, Copy)]
struct Terms {
    below: u32,
    s1: f64,
    s2: f64,
}

#[inline(always)]
fn terms(t: &Tridiagonal, mu: f64, pivmin: f64) -> Terms {
    let mut below = 0;
    let (mut s1, mut s2) = (0.0, 0.0);
    let (mut q, mut dq, mut ddq) = (1.0, 0.0, 0.0);
    for k in 0..6 {
        let (mut qn, dqn, ddqn) = if k == 0 {
            (t.diag[0] - mu, -1.0, 0.0)
        } else {
            let c = t.off2[k - 1];
            let r = 1.0 / q;
            let cr2 = c * r * r;
            (
                t.diag[k] - mu - c * r,
                -1.0 + cr2 * dq,
                cr2 * (ddq - 2.0 * dq * dq * r),
            )
        };
        if qn.abs() < pivmin {
            qn = -pivmin;
        }
        below += u32::from(qn < 0.0);
        let a = dqn / qn;
        s1 -= a;
        s2 += a * a - ddqn / qn;
        (q, dq, ddq) = (qn, dqn, ddqn);
    }
    Terms { below, s1, s2 }
}

/// Smallest pivot magnitude (LAPACK's `pivmin` idea), relative to T's scale.
#[inline(always)]
fn pivmin(t: &Tridiagonal) -> f64 {
    let m = t.off2.iter().fold(1.0_f64, |m, &e| m.max(e));
    f64::MIN_POSITIVE * m
}

/// Gershgorin lower bound of T's spectrum.
fn gershgorin_lower(t: &Tridiagonal) -> f64 {
    let e: [f64; 5] = t.off2.map(f64::sqrt);
    (0..6)
        .map(|k| {
            let left = if k > 0 { e[k - 1] } else { 0.0 };
            let right = if k < 5 { e[k] } else { 0.0 };
            t.diag[k] - left - right
        })
        .fold(f64::INFINITY, f64::min)
}

/// How many eigenvalues of T lie below `mu` (Sylvester's law of inertia).
#[inline]
pub fn count_below(t: &Tridiagonal, mu: f64) -> u32 {
    terms(t, mu, pivmin(t)).below
}

/// λ_min(T) by Laguerre's iteration from below (see the module docs); absolute accuracy
/// O(ε‖T‖). NaN only for non-finite input.
#[inline]
pub fn smallest_eigenvalue(t: &Tridiagonal) -> f64 {
    let pm = pivmin(t);
    let mut mu = 0.0;
    let mut cur = terms(t, mu, pm);
    if cur.below > 0 {
        // Round-off made T slightly indefinite: start from the Gershgorin bound instead.
        mu = gershgorin_lower(t);
        mu -= f64::EPSILON * mu.abs();
        cur = terms(t, mu, pm);
        if cur.below > 0 || !mu.is_finite() {
            return mu;
        }
    }
    for _ in 0..MAX_STEPS {
        let disc = ((N - 1.0) * (N * cur.s2 - cur.s1 * cur.s1)).max(0.0);
        let mut step = N / (cur.s1 + disc.sqrt());
        if !(step > 0.0 && step.is_finite()) {
            break;
        }
        // Round-off can carry the last step past λ_min: halve it until it stays below.
        let mut next = terms(t, mu + step, pm);
        while next.below > 0 && step > 4.0 * f64::EPSILON * mu.abs() {
            step *= 0.5;
            next = terms(t, mu + step, pm);
        }
        if next.below > 0 || mu + step == mu {
            break;
        }
        mu += step;
        cur = next;
        if step <= 4.0 * f64::EPSILON * mu.abs() {
            break;
        }
    }
    mu
}

/// A unit eigenvector of T for the eigenvalue at (or just above) `mu`, by two steps of inverse
/// iteration with `T − μI` (LDLᵀ without pivoting; `T − μI` is positive semi-definite when μ
/// comes from [`smallest_eigenvalue`], so the factorisation is stable).
#[inline]
pub fn inverse_iteration(t: &Tridiagonal, mu: f64) -> [f64; 6] {
    let scale = t.diag.iter().fold(0.0_f64, |m, d| m.max(d.abs()))
        + t.off2.iter().fold(0.0_f64, |m, e| m.max(*e)).sqrt();
    let tiny = (f64::EPSILON * scale).max(f64::MIN_POSITIVE);
    // Factor T − μI = L D Lᵀ, L unit lower bidiagonal with multipliers l_k.
    let mut q = [0.0; 6];
    let mut l = [0.0; 5];
    let guard = |x: f64| if x.abs() < tiny { tiny.copysign(x) } else { x };
    q[0] = guard(t.diag[0] - mu);
    for k in 0..5 {
        l[k] = t.off[k] / q[k];
        q[k + 1] = guard(t.diag[k + 1] - mu - l[k] * t.off[k]);
    }
    let mut x = [1.0, 0.8, 0.6, 0.5, 0.4, 0.3];
    for _ in 0..2 {
        for k in 0..5 {
            x[k + 1] -= l[k] * x[k];
        }
        for k in 0..6 {
            x[k] /= q[k];
        }
        for k in (0..5).rev() {
            x[k] -= l[k] * x[k + 1];
        }
        let norm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !(norm > 0.0 && norm.is_finite()) {
            return [f64::NAN; 6];
        }
        for v in &mut x {
            *v /= norm;
        }
    }
    x
}
