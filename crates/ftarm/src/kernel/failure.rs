//! Every failure singular value fσm = σ₆(ᶠJ) (eq. 2) and K = min_f fσm (eq. 3) from one Gram
//! matrix G = JJᵀ and n rank-1 downdates ᶠJᶠJᵀ = G − j_f j_fᵀ, eight failures at a time.

use super::chain::Column;
use super::fallback::svd_without;
use super::smallest_singular::{DIRECT_RATIO, GAP_RATIO, NO_SKIP, smallest_singular};
use crate::linalg::extreme_eigen::{
    count_below_of, inverse_iteration_of, smallest_eigenvalue_of, smallest_eigenvalue_within,
};
use crate::linalg::lanes::LANES;
use crate::linalg::ldlt::Ldlt;
use crate::linalg::sym6::{Sym6, downdate, downdate_lanes, gram, shifted, trace};
use crate::linalg::tridiagonal::Tridiagonal;
use crate::model::robot::MAX_JOINTS;
use crate::reference::measures::{TASK_DIM, worst_failure};

/// fσm for every f, K and F, as in [`crate::reference::measures::FaultMeasures`] but on the stack.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FailureValues {
    /// Number of joints n.
    pub n: usize,
    /// fσm for f = 1..n at index f−1 (entries `n..` are zero).
    pub sigma_fail: [f64; MAX_JOINTS],
    /// K = min_f fσm (eq. 3); 0 when n ≤ 6.
    pub k: f64,
    /// F = argmin_f fσm, 0-based; a tie goes to the lowest index, by the same tolerance as the
    /// reference ([`crate::reference::measures::worst_failure`]).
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
    out.worst = worst_failure(out.sigma_fail());
    out.k = out
        .sigma_fail()
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    out
}

/// Round-off bound on λ₆ of a Gram matrix, in units of ε·tr G: a failure whose λ₆ exceeds the
/// smallest found so far by more than twice this cannot be the worst one.
pub(super) const EIGEN_ERROR: f64 = 32.0;

/// The pruning test of the branch and bounds ([`k_only`], [`super::ascent`]): whether
/// `G − j jᵀ − τI ≻ 0`, i.e. λ₆ of that failure exceeds τ, by Haynsworth's inertia formula
/// (`G − τI ≻ 0` and `jᵀ(G − τI)⁻¹j < 1 −` [`PRUNE_SLACK`]); the factorisation of `G − τI`
/// is kept while τ stays the same.
#[derive(Debug, Default)]
pub(super) struct Pruner {
    shifted: Option<(f64, Option<Ldlt>)>,
}

impl Pruner {
    /// Whether the failure with column `j` provably has λ₆ > `tau`.
    #[inline]
    pub(super) fn proves_above(&mut self, g: &Sym6, tau: f64, j: &Column) -> bool {
        self.quadratic(g, tau, j).is_some_and(proves)
    }

    /// `jᵀ(G − τI)⁻¹j` where `G − τI ≻ 0` ([`proves`] tells whether it proves λ₆ > τ).
    #[inline]
    pub(super) fn quadratic(&mut self, g: &Sym6, tau: f64, j: &Column) -> Option<f64> {
        if self.shifted.as_ref().is_none_or(|(t, _)| *t != tau) {
            self.shifted = Some((tau, Ldlt::new(&shifted(g, tau))));
        }
        match &self.shifted {
            Some((_, Some(l))) => Some(l.quadratic_inverse(j)),
            _ => None,
        }
    }
}

/// Whether `q = jᵀ(G − τI)⁻¹j` proves λ₆(G − jjᵀ) > τ (Haynsworth, with [`PRUNE_SLACK`]).
#[inline]
pub(super) fn proves(q: f64) -> bool {
    q < 1.0 - PRUNE_SLACK
}

/// Whether `q = jᵀ(G − τ₀I)⁻¹j`, measured at τ₀ < `floor` ≤ λ₆(G), also proves λ₆ > τ for a
/// larger τ < `floor`, without factoring G − τI: in G's eigenbasis, with a = `floor` − τ₀ and
/// δ = τ − τ₀, jᵀ(G − τI)⁻¹j = Σ z_i²/(λ_i − τ₀ − δ) ≤ q·a/(a − δ).
#[inline]
pub(super) fn still_proves(q: f64, tau0: f64, floor: f64, tau: f64) -> bool {
    let (a, delta) = (floor - tau0, tau - tau0);
    delta <= 0.0 || (a > delta && proves(q * a / (a - delta)))
}

/// K alone (eq. 3) by branch and bound; the value equals [`failure_values`]`.k` (NaN for
/// non-finite columns).
///
/// With `G = LDLᵀ`, the matrix determinant lemma gives det(ᶠJᶠJᵀ) = det G·(1 − j_fᵀG⁻¹j_f),
/// a cheap proxy for fσm (for n = 7 it is det G·n_f², n the unit null vector of J); failures
/// are visited in increasing order of it. A later failure is skipped when
/// `G − j_f j_fᵀ − τI` is positive definite for τ = μ* + margin (μ* the smallest λ₆ found
/// so far, or the refined σ² where larger), which by Haynsworth's inertia formula holds exactly when `G − τI ≻ 0` and
/// `j_fᵀ(G − τI)⁻¹j_f < 1`: one LDLᵀ per value of τ and one triangular solve per failure. Only
/// the failures that survive (1.2 per configuration on random Table III configurations) get
/// the tridiagonal eigen-solve and the refinement of [`super::smallest_singular`].
#[inline]
pub fn k_only(columns: &[Column]) -> f64 {
    let n = columns.len();
    if n <= TASK_DIM {
        return 0.0;
    }
    let g = gram(columns);
    let scale = trace(&g);
    let mut order = [0usize; MAX_JOINTS];
    let mut proxy = [0.0; MAX_JOINTS];
    let base = Ldlt::new(&g);
    // λ₅(ᶠJᶠJᵀ) ≥ λ₆(G) ≥ 1/tr G⁻¹ (interlacing): the gap floor for the Temple bound.
    let floor = base.as_ref().map_or(0.0, |b| 1.0 / b.trace_inverse());
    if let Some(b) = &base {
        for f in 0..n {
            proxy[f] = 1.0 - b.quadratic_inverse(&columns[f]);
        }
    }
    // The likeliest worst failure first; the order of the rest matters little.
    for (f, o) in order.iter_mut().enumerate().take(n) {
        *o = f;
    }
    let first = (0..n).fold(0, |m, f| if proxy[f] < proxy[m] { f } else { m });
    order.swap(0, first);
    let margin = 2.0 * EIGEN_ERROR * f64::EPSILON * scale;
    let mut best_mu = f64::INFINITY;
    let mut pruner = Pruner::default();
    let mut k = f64::INFINITY;
    for &f in &order[..n] {
        if best_mu.is_finite() && pruner.proves_above(&g, best_mu + margin, &columns[f]) {
            continue;
        }
        if let Some(b) = &base
            && let Some(sigma) = inverse_power(b, &g, columns, f, proxy[f], floor)
        {
            k = k.min(sigma);
            best_mu = best_mu.min(sigma * sigma);
            continue;
        }
        let t = Tridiagonal::<f64>::new(downdate(&g, &columns[f], 0.0));
        // Loose first: below DIRECT_RATIO·tr G the value comes from the refinement anyway.
        let mut mu = smallest_eigenvalue_within(&t, SEED_TOLERANCE);
        if mu.is_finite() && mu >= 0.5 * DIRECT_RATIO * scale {
            mu = smallest_eigenvalue_of(&t);
        }
        let sigma = if mu.is_finite() && mu >= DIRECT_RATIO * scale {
            mu.sqrt()
        } else {
            refined_sigma(&t, mu, columns, f, scale)
                .unwrap_or_else(|| svd_without(columns, Some(f)).sigma_min6())
        };
        if sigma.is_nan() {
            return f64::NAN;
        }
        k = k.min(sigma);
        // τ must not undercut the best λ₆: the refined σ² = ‖ᶠJᵀu‖² is an upper bound of it.
        let lambda = mu.max(sigma * sigma);
        if lambda.is_finite() {
            best_mu = best_mu.min(lambda);
        }
    }
    k
}

/// Temple-bound tolerance of [`inverse_power`]: relative on λ₆, and absolute on σ² (m² ·, so
/// σ itself is within 1e-13 of the true value near a singularity).
pub(super) const TEMPLE_RELATIVE: f64 = 2e-12;
pub(super) const TEMPLE_ABSOLUTE: f64 = 1e-26;
/// Most inverse-iteration steps before the tridiagonal path takes over.
const POWER_STEPS: usize = 8;

/// σ₆ of ᶠJ by inverse iteration with ᶠJᶠJᵀ⁻¹ = G⁻¹ + h hᵀ/(1 − j_fᵀh), h = G⁻¹j_f
/// (Sherman–Morrison on the factorisation of G already at hand), started from h itself
/// (the secular-equation eigenvector (G − λI)⁻¹j_f at λ ≈ 0). σ² is the Rayleigh quotient
/// ‖ᶠJᵀx‖² from the unsquared columns, accepted once Temple's bound
/// `ρ − λ₆ ≤ ‖r‖²/(λ₅ − ρ)`, with λ₅ ≥ `floor`, certifies it; `None` otherwise (the caller uses
/// the tridiagonal path).
fn inverse_power(
    base: &Ldlt,
    g: &Sym6,
    columns: &[Column],
    f: usize,
    proxy: f64,
    floor: f64,
) -> Option<f64> {
    if proxy.is_nan() || proxy <= 1e-12 {
        return None;
    }
    let j = &columns[f];
    let h = base.solve(j);
    let normalize = |v: &mut [f64; 6]| {
        let inv = 1.0 / v.iter().map(|x| x * x).sum::<f64>().sqrt();
        for x in v.iter_mut() {
            *x *= inv;
        }
    };
    let mut x = h;
    normalize(&mut x);
    for step in 0..=POWER_STEPS {
        if step > 0 {
            let hx: f64 = h.iter().zip(&x).map(|(a, b)| a * b).sum::<f64>() / proxy;
            let mut y = base.solve(&x);
            for (yi, hi) in y.iter_mut().zip(&h) {
                *yi += hx * hi;
            }
            normalize(&mut y);
            x = y;
        }
        let mut rho = 0.0;
        for (k, c) in columns.iter().enumerate() {
            if k != f {
                let d: f64 = c.iter().zip(&x).map(|(a, b)| a * b).sum();
                rho += d * d;
            }
        }
        let gap = floor - rho;
        if gap.is_nan() || gap <= 0.0 {
            return None;
        }
        let jx: f64 = j.iter().zip(&x).map(|(a, b)| a * b).sum();
        let mut r2 = 0.0;
        for i in 0..6 {
            let gx: f64 = g[i].iter().zip(&x).map(|(a, b)| a * b).sum();
            let r = gx - j[i] * jx - rho * x[i];
            r2 += r * r;
        }
        if r2 / gap <= TEMPLE_RELATIVE * rho + TEMPLE_ABSOLUTE {
            return Some(rho.sqrt());
        }
    }
    None
}

/// Laguerre tolerance where λ₆ only seeds the inverse iteration of the refinement.
const SEED_TOLERANCE: f64 = 1e-3;

/// `j_fᵀ(G − τI)⁻¹j_f` must be below 1 by this much for a failure to be skipped.
const PRUNE_SLACK: f64 = 1e-8;

/// ‖ᶠJᵀu‖ with u the eigenvector of λ₆ = `mu` of one failure's tridiagonal; `None` when σ₅ ≈ σ₆
/// or anything is non-finite (see [`super::smallest_singular`]).
fn refined_sigma(
    t: &Tridiagonal<f64>,
    mu: f64,
    columns: &[Column],
    f: usize,
    scale: f64,
) -> Option<f64> {
    if !mu.is_finite() || count_below_of(t, mu + GAP_RATIO * scale) >= 2 {
        return None;
    }
    let u = t.back_transform(&inverse_iteration_of(t, mu));
    let norm = u.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut s = 0.0;
    for (k, c) in columns.iter().enumerate() {
        if k != f {
            let d = c.iter().zip(&u).map(|(a, b)| a * b).sum::<f64>() / norm;
            s += d * d;
        }
    }
    let sigma = s.sqrt();
    sigma.is_finite().then_some(sigma)
}

#[cfg(test)]
mod tests {
    use super::{Pruner, proves, still_proves};
    use crate::linalg::ldlt::Ldlt;
    use crate::linalg::sym6::{downdate, gram};

    /// The bound of [`still_proves`] against the exact quadratic form, on random Gram matrices:
    /// it never claims a proof that the factorisation at the larger τ would not give, and
    /// what it proves is true (λ₆ of G − jjᵀ above τ: G − jjᵀ − τI factors).
    #[test]
    fn still_proves_only_what_is_true() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut claimed = 0;
        for _ in 0..2000 {
            let columns: Vec<[f64; 6]> = (0..7).map(|_| std::array::from_fn(|_| next())).collect();
            let g = gram(&columns);
            let j = columns[(next().abs() * 6.99) as usize];
            // λ₆(G) from below: the largest τ at which G − τI still factors, by bisection.
            let (mut lo, mut hi) = (0.0, 50.0);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if Ldlt::new(&downdate(&g, &[0.0; 6], mid)).is_some() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let floor = lo;
            let tau0 = floor * next().abs() * 0.5;
            let mut pruner = Pruner::default();
            let Some(q) = pruner.quadratic(&g, tau0, &j) else {
                continue;
            };
            for step in 1..8 {
                let tau = tau0 + (floor - tau0) * f64::from(step) / 8.0;
                if still_proves(q, tau0, floor, tau) {
                    claimed += 1;
                    assert!(pruner.proves_above(&g, tau, &j), "claimed at τ = {tau}");
                    assert!(
                        Ldlt::new(&downdate(&g, &j, tau)).is_some(),
                        "λ₆ ≤ τ = {tau}"
                    );
                    assert!(proves(q));
                }
            }
        }
        assert!(claimed > 1000, "the bound proved only {claimed} cases");
    }
}
