//! The smallest eigenvalue of a 6×6 symmetric tridiagonal T (eight at once, one per lane) and
//! its eigenvector, without a full eigendecomposition.
//!
//! The LDLᵀ pivots `q_k(μ)` of `T − μI` (the Sturm sequence) give, with their first two
//! μ-derivatives, the number of eigenvalues below μ and `S₁ = Σ 1/(λ_i − μ)`,
//! `S₂ = Σ 1/(λ_i − μ)²`. Laguerre's iteration `μ ← μ + 6 / (S₁ + √(5(6S₂ − S₁²)))` started
//! below λ_min increases monotonically to λ_min and converges cubically (the characteristic
//! polynomial has only real roots), typically in 3–5 steps. The eigenvector then comes from
//! two steps of inverse iteration with the positive semi-definite `T − μI`.

use super::lanes::{F8, LANES, M8, and, any, not, or};
use super::tridiagonal::Tridiagonal;

/// Most Laguerre steps (the iteration converges in far fewer).
const MAX_STEPS: usize = 40;
/// A Laguerre step below this · |μ| means μ has converged (the next error is O(step³)).
const CONVERGED: f64 = 1e-6;

/// Sturm data of `T − μI`: eigenvalues below μ (as a float count), S₁ and S₂.
#[derive(Debug, Clone, Copy)]
struct Terms {
    below: F8,
    s1: F8,
    s2: F8,
}

#[inline(always)]
fn terms(t: &Tridiagonal, mu: F8, pivmin: F8) -> Terms {
    let (zero, one, two) = (F8::splat(0.0), F8::splat(1.0), F8::splat(2.0));
    let mut below = zero;
    let (mut s1, mut s2) = (zero, zero);
    // q, q′, q″ of the previous pivot and 1/q.
    let (mut r, mut dq, mut ddq) = (zero, zero, zero);
    for k in 0..6 {
        let (mut qn, dqn, ddqn) = if k == 0 {
            (t.diag[0] - mu, -one, zero)
        } else {
            let c = t.off2[k - 1];
            let cr2 = c * r * r;
            (
                t.diag[k] - mu - c * r,
                cr2 * dq - one,
                cr2 * (ddq - two * dq * dq * r),
            )
        };
        qn = F8::select(qn.abs().lt(pivmin), -pivmin, qn);
        below += F8::select(qn.lt(zero), one, zero);
        let rq = one / qn;
        let a = dqn * rq;
        s1 -= a;
        s2 += a * a - ddqn * rq;
        (r, dq, ddq) = (rq, dqn, ddqn);
    }
    Terms { below, s1, s2 }
}

/// Smallest pivot magnitude (LAPACK's `pivmin` idea), relative to T's scale.
#[inline(always)]
fn pivmin(t: &Tridiagonal) -> F8 {
    let mut m = F8::splat(1.0);
    for e in &t.off2 {
        m = m.max(*e);
    }
    m * F8::splat(f64::MIN_POSITIVE)
}

/// Gershgorin lower bound of T's spectrum.
fn gershgorin_lower(t: &Tridiagonal) -> F8 {
    let e = t.off.map(F8::abs);
    let mut lo = F8::splat(f64::INFINITY);
    for k in 0..6 {
        let mut r = t.diag[k];
        if k > 0 {
            r -= e[k - 1];
        }
        if k < 5 {
            r -= e[k];
        }
        lo = lo.zip(r, f64::min);
    }
    lo
}

/// Whether at least two eigenvalues of T lie below `mu`, lane by lane.
#[inline(always)]
pub fn two_below(t: &Tridiagonal, mu: F8) -> M8 {
    let below = terms(t, mu, pivmin(t)).below;
    F8::splat(1.5).lt(below)
}

/// λ_min(T) per lane by Laguerre's iteration from below (see the module docs); absolute
/// accuracy O(ε‖T‖). NaN only for non-finite input.
#[inline(always)]
pub fn smallest_eigenvalue(t: &Tridiagonal) -> F8 {
    let zero = F8::splat(0.0);
    let pm = pivmin(t);
    let mut mu = zero;
    let mut cur = terms(t, mu, pm);
    let indefinite = zero.lt(cur.below);
    if any(&indefinite) {
        // Round-off made T slightly indefinite: start from the Gershgorin bound instead.
        let g = gershgorin_lower(t);
        let g = g - g.abs() * F8::splat(f64::EPSILON);
        mu = F8::select(indefinite, g, mu);
        let fresh = terms(t, mu, pm);
        cur = Terms {
            below: F8::select(indefinite, fresh.below, cur.below),
            s1: F8::select(indefinite, fresh.s1, cur.s1),
            s2: F8::select(indefinite, fresh.s2, cur.s2),
        };
    }
    let mut done: M8 = zero.lt(cur.below);
    for _ in 0..MAX_STEPS {
        if done.iter().all(|&d| d) {
            break;
        }
        let disc = (F8::splat(5.0) * (F8::splat(6.0) * cur.s2 - cur.s1 * cur.s1)).max(zero);
        let step = F8::splat(6.0) / (cur.s1 + disc.sqrt());
        let mut valid = [false; LANES];
        for i in 0..LANES {
            valid[i] = !done[i] && step.0[i] > 0.0 && step.0[i].is_finite();
        }
        let trial = F8::select(valid, mu + step, mu);
        let small = step.lt(F8::splat(CONVERGED) * trial.abs() + F8::splat(f64::MIN_POSITIVE));
        if (0..LANES).all(|i| done[i] || !valid[i] || small[i]) {
            // Every lane's last step is below the tolerance: μ + step is the answer (the
            // error left is O(step³)), so the Sturm data there are not needed.
            mu = trial;
            break;
        }
        let next = terms(t, trial, pm);
        let mut ok = [false; LANES];
        for i in 0..LANES {
            ok[i] = valid[i] && next.below.0[i] == 0.0 && trial.0[i] != mu.0[i];
        }
        // In exact arithmetic a step never passes λ_min; in floating point it does only when
        // the step lands on λ_min to within round-off, so μ + step is then the answer.
        let over = and(valid, not(ok));
        mu = F8::select(valid, trial, mu);
        cur = Terms {
            below: F8::select(ok, next.below, cur.below),
            s1: F8::select(ok, next.s1, cur.s1),
            s2: F8::select(ok, next.s2, cur.s2),
        };
        done = or(or(done, not(valid)), or(over, small));
    }
    mu
}

/// Unit eigenvectors of T for the eigenvalues at (or just above) `mu`, by two steps of inverse
/// iteration with `T − μI` (LDLᵀ without pivoting; `T − μI` is positive semi-definite when μ
/// comes from [`smallest_eigenvalue`], so the factorisation is stable).
#[inline(always)]
pub fn inverse_iteration(t: &Tridiagonal, mu: F8) -> [F8; 6] {
    let one = F8::splat(1.0);
    let mut scale = F8::splat(0.0);
    for k in 0..6 {
        scale = scale.max(t.diag[k].abs());
    }
    for k in 0..5 {
        scale = scale.max(t.off[k].abs());
    }
    let tiny = (scale * F8::splat(f64::EPSILON)).max(F8::splat(f64::MIN_POSITIVE));
    let guard = |x: F8| F8::select(x.abs().lt(tiny), tiny.zip(x, f64::copysign), x);
    let mut rq = [one; 6];
    let mut l = [F8::splat(0.0); 5];
    let mut q = guard(t.diag[0] - mu);
    rq[0] = one / q;
    for k in 0..5 {
        l[k] = t.off[k] * rq[k];
        q = guard(t.diag[k + 1] - mu - l[k] * t.off[k]);
        rq[k + 1] = one / q;
    }
    let mut x = [1.0, 0.8, 0.6, 0.5, 0.4, 0.3].map(F8::splat);
    for _ in 0..2 {
        for k in 0..5 {
            x[k + 1] -= l[k] * x[k];
        }
        for k in 0..6 {
            x[k] *= rq[k];
        }
        for k in (0..5).rev() {
            x[k] -= l[k] * x[k + 1];
        }
        let mut norm2 = F8::splat(0.0);
        for v in &x {
            norm2 += *v * *v;
        }
        let inv = one / norm2.sqrt();
        for v in &mut x {
            *v *= inv;
        }
    }
    x
}

/// Sturm data of one tridiagonal (the scalar form of `terms`).
fn terms_of(t: &Tridiagonal<f64>, mu: f64, pivmin: f64) -> (u32, f64, f64) {
    let (mut below, mut s1, mut s2) = (0u32, 0.0, 0.0);
    let (mut r, mut dq, mut ddq) = (0.0, 0.0, 0.0);
    for k in 0..6 {
        let (mut q, dqn, ddqn) = if k == 0 {
            (t.diag[0] - mu, -1.0, 0.0)
        } else {
            let c = t.off2[k - 1];
            let cr2 = c * r * r;
            (
                t.diag[k] - mu - c * r,
                cr2 * dq - 1.0,
                cr2 * (ddq - 2.0 * dq * dq * r),
            )
        };
        if q.abs() < pivmin {
            q = -pivmin;
        }
        below += u32::from(q < 0.0);
        let rq = 1.0 / q;
        let a = dqn * rq;
        s1 -= a;
        s2 += a * a - ddqn * rq;
        (r, dq, ddq) = (rq, dqn, ddqn);
    }
    (below, s1, s2)
}

fn pivmin_of(t: &Tridiagonal<f64>) -> f64 {
    f64::MIN_POSITIVE * t.off2.iter().fold(1.0_f64, |m, &e| m.max(e))
}

/// How many eigenvalues of one tridiagonal lie below `mu`.
pub fn count_below_of(t: &Tridiagonal<f64>, mu: f64) -> u32 {
    terms_of(t, mu, pivmin_of(t)).0
}

/// [`count_below_of`] for two tridiagonals at once (the gap checks of J's λ₆ and λ₁: their
/// chains of divisions are independent, so their latencies overlap).
pub fn count_below_pair_of(a: (&Tridiagonal<f64>, f64), b: (&Tridiagonal<f64>, f64)) -> [u32; 2] {
    let jobs = [a, b];
    let pm = jobs.map(|(t, _)| pivmin_of(t));
    let mut below = [0u32; 2];
    let mut r = [0.0; 2];
    for k in 0..6 {
        for (j, (t, mu)) in jobs.iter().enumerate() {
            // The pivots of `terms_of`, without their derivatives.
            let mut q = if k == 0 {
                t.diag[0] - mu
            } else {
                t.diag[k] - mu - t.off2[k - 1] * r[j]
            };
            if q.abs() < pm[j] {
                q = -pm[j];
            }
            below[j] += u32::from(q < 0.0);
            r[j] = 1.0 / q;
        }
    }
    below
}

/// λ_min of one tridiagonal (the scalar form of [`smallest_eigenvalue`]).
pub fn smallest_eigenvalue_of(t: &Tridiagonal<f64>) -> f64 {
    smallest_eigenvalue_within(t, CONVERGED)
}

/// λ_min of one tridiagonal, stopping once a Laguerre step is below `tolerance`·|μ|. A loose
/// tolerance suffices where μ only seeds inverse iteration (the refined path).
pub fn smallest_eigenvalue_within(t: &Tridiagonal<f64>, tolerance: f64) -> f64 {
    Laguerre::run(t, 0.0, tolerance)
}

/// `(λ_min, λ_max)` of one tridiagonal T, given `negated` = −T: [`smallest_eigenvalue_of`] of
/// T and [`smallest_of_negated`], the two Laguerre iterations interleaved (they are
/// independent, so their latency chains overlap).
pub fn extreme_eigenvalues_of(t: &Tridiagonal<f64>, negated: &Tridiagonal<f64>) -> (f64, f64) {
    let pm = pivmin_of(t);
    let mut low = Laguerre::start(t, 0.0, pm);
    let mut high = Laguerre::start(negated, -upper_bound_of_negated(negated), pm);
    while !(low.done && high.done) {
        if !low.done {
            low.step(t, pm, CONVERGED);
        }
        if !high.done {
            high.step(negated, pm, CONVERGED);
        }
    }
    (low.mu, -high.mu)
}

/// λ_min(−T) = −λ_max(T) by Laguerre's iteration on `negated` = −T, started from
/// −min(‖T‖_F, Gershgorin's upper bound) (the Frobenius norm is within a few per cent of
/// λ_max when it dominates, as for a Gram matrix JJᵀ).
pub fn smallest_of_negated(negated: &Tridiagonal<f64>) -> f64 {
    Laguerre::run(negated, -upper_bound_of_negated(negated), CONVERGED)
}

/// min(‖T‖_F, Gershgorin's upper bound) ≥ λ_max(T), from −T, slightly enlarged.
fn upper_bound_of_negated(negated: &Tridiagonal<f64>) -> f64 {
    let frobenius = (negated.diag.iter().map(|d| d * d).sum::<f64>()
        + 2.0 * negated.off2.iter().sum::<f64>())
    .sqrt();
    frobenius.min(-gershgorin_lower_of(negated)) * (1.0 + f64::EPSILON)
}

/// Gershgorin lower bound of one tridiagonal's spectrum.
fn gershgorin_lower_of(t: &Tridiagonal<f64>) -> f64 {
    let e: [f64; 5] = t.off.map(f64::abs);
    (0..6)
        .map(|k| t.diag[k] - if k > 0 { e[k - 1] } else { 0.0 } - if k < 5 { e[k] } else { 0.0 })
        .fold(f64::INFINITY, f64::min)
}

/// Laguerre's iteration for λ_min of one tridiagonal from below (see the module docs).
#[derive(Debug, Clone, Copy)]
struct Laguerre {
    mu: f64,
    /// Sturm data at μ.
    cur: (u32, f64, f64),
    steps: usize,
    done: bool,
}

impl Laguerre {
    /// λ_min of `t`, iterated from `mu0` (see [`Self::start`]) until converged to `tolerance`.
    #[inline(always)]
    fn run(t: &Tridiagonal<f64>, mu0: f64, tolerance: f64) -> f64 {
        let pm = pivmin_of(t);
        let mut state = Self::start(t, mu0, pm);
        while !state.done {
            state.step(t, pm, tolerance);
        }
        state.mu
    }

    /// From `mu0` if no eigenvalue lies below it, else from Gershgorin's lower bound.
    #[inline(always)]
    fn start(t: &Tridiagonal<f64>, mu0: f64, pm: f64) -> Self {
        let mut mu = mu0;
        let mut cur = terms_of(t, mu, pm);
        if cur.0 > 0 || !mu.is_finite() {
            mu = gershgorin_lower_of(t);
            mu -= f64::EPSILON * mu.abs();
            cur = terms_of(t, mu, pm);
        }
        Self {
            mu,
            cur,
            steps: 0,
            done: cur.0 > 0 || !mu.is_finite(),
        }
    }

    /// One Laguerre step; sets `done` once converged (or when no step is possible).
    #[inline(always)]
    fn step(&mut self, t: &Tridiagonal<f64>, pm: f64, tolerance: f64) {
        let cur = self.cur;
        let disc = (5.0 * (6.0 * cur.2 - cur.1 * cur.1)).max(0.0);
        let step = 6.0 / (cur.1 + disc.sqrt());
        if !(step > 0.0 && step.is_finite()) {
            self.done = true;
            return;
        }
        self.steps += 1;
        if step <= tolerance * (self.mu + step).abs() {
            // The error left is O(step³): μ + step is the answer, without its Sturm data.
            self.mu += step;
            self.done = true;
            return;
        }
        let next = terms_of(t, self.mu + step, pm);
        self.mu += step;
        self.cur = next;
        self.done = next.0 > 0 || self.steps >= MAX_STEPS;
    }
}

/// Unit eigenvector of one tridiagonal at `mu` (the scalar form of [`inverse_iteration`]).
pub fn inverse_iteration_of(t: &Tridiagonal<f64>, mu: f64) -> [f64; 6] {
    let [x] = inverse_iterations_of([(t, mu)]);
    x
}

/// [`inverse_iteration_of`] for two tridiagonals at once (J's λ₆ and λ₁: their chains of
/// divisions are independent, so their latencies overlap).
pub fn inverse_iteration_pair_of(
    a: (&Tridiagonal<f64>, f64),
    b: (&Tridiagonal<f64>, f64),
) -> [[f64; 6]; 2] {
    inverse_iterations_of([a, b])
}

/// Two steps of inverse iteration with `T − μI` (LDLᵀ without pivoting) for each `(T, μ)`,
/// interleaved.
#[inline(always)]
fn inverse_iterations_of<const N: usize>(jobs: [(&Tridiagonal<f64>, f64); N]) -> [[f64; 6]; N] {
    let mut rq = [[1.0; 6]; N];
    let mut l = [[0.0; 5]; N];
    let mut tiny = [0.0; N];
    for (j, (t, _)) in jobs.iter().enumerate() {
        let scale = t
            .diag
            .iter()
            .chain(&t.off)
            .fold(0.0_f64, |m, x| m.max(x.abs()));
        tiny[j] = (scale * f64::EPSILON).max(f64::MIN_POSITIVE);
    }
    let guard = |x: f64, tiny: f64| if x.abs() < tiny { tiny.copysign(x) } else { x };
    for (j, (t, mu)) in jobs.iter().enumerate() {
        rq[j][0] = 1.0 / guard(t.diag[0] - mu, tiny[j]);
    }
    for k in 0..5 {
        for (j, (t, mu)) in jobs.iter().enumerate() {
            l[j][k] = t.off[k] * rq[j][k];
            rq[j][k + 1] = 1.0 / guard(t.diag[k + 1] - mu - l[j][k] * t.off[k], tiny[j]);
        }
    }
    let mut x = [[1.0, 0.8, 0.6, 0.5, 0.4, 0.3]; N];
    for _ in 0..2 {
        for j in 0..N {
            let (x, l, rq) = (&mut x[j], &l[j], &rq[j]);
            for k in 0..5 {
                x[k + 1] -= l[k] * x[k];
            }
            for k in 0..6 {
                x[k] *= rq[k];
            }
            for k in (0..5).rev() {
                x[k] -= l[k] * x[k + 1];
            }
            let inv = 1.0 / x.iter().map(|v| v * v).sum::<f64>().sqrt();
            for v in x.iter_mut() {
                *v *= inv;
            }
        }
    }
    x
}
