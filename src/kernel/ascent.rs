//! What one eq. 8 step needs at a configuration, and nothing more: K and F with ∇K
//! (eqs. 11, 13, 14), the runner-up failure f′ with its left singular vector, σ₁, σ₆, I and ∇I
//! (eqs. 15–17), and the [`Probes`] of the line search — without the value of every fσm.
//!
//! [`super::gradients::analyze_with_runner_up`] runs all n failures and J through the
//! eight-lane eigen-solve. Here only the two smallest failures are solved:
//!
//! 1. **J first**: one scalar tridiagonal reduction of G = JJᵀ gives λ₆(G) = σ₆² and
//!    λ₁(G) = σ₁² with their eigenvectors (as the lane path's J lane does).
//! 2. **Branch and bound for the two smallest fσm**, as [`super::failure::k_only`] does for
//!    the smallest: failures are visited in increasing order of det(ᶠJᶠJᵀ)/det G =
//!    1 − j_fᵀG⁻¹j_f, and a failure is skipped once `G − j_f j_fᵀ − τI ≻ 0` for τ just above
//!    the second-smallest λ₆ found so far (Haynsworth; one LDLᵀ of G − τI per τ).
//! 3. **Each survivor by the secular iteration**: the eigenvector of ᶠJᶠJᵀ = G − j_f j_fᵀ
//!    for an eigenvalue λ is u ∝ (G − λI)⁻¹j_f, so x_k = (G − ρ_kI)⁻¹j_f with ρ_{k+1} =
//!    ‖ᶠJᵀx_k‖²/‖x_k‖² (the Rayleigh quotient from the unsquared columns) converges
//!    quadratically from ρ₀ = 0. The gap λ₅(ᶠJᶠJᵀ) − ρ is bounded below by λ₆(G) − ρ
//!    (interlacing), which certifies the value by Temple's bound and the vector by the
//!    Davis–Kahan bound sin∠(x, u₆) ≤ ‖r‖/gap. Uncertified survivors take the scalar
//!    tridiagonal path of [`super::smallest_singular`], and the exact SVD where that cannot
//!    certify either.
//!
//! The values equal the lane path's to its accuracy; the vectors agree to
//! [`VECTOR_SINE`] in angle, so the gradients agree to about that relative to ‖∂J/∂θ‖.

use super::chain::{ChainEval, Column};
use super::extreme_eigen::{
    count_below_of, extreme_eigenvalues_of, inverse_iteration_of, smallest_eigenvalue_of,
};
use super::failure::{EIGEN_ERROR, Pruner, TEMPLE_ABSOLUTE, TEMPLE_RELATIVE};
use super::fallback::{svd_without, triplet};
use super::gradients::{
    FastAnalysis, Probes, RunnerUp, analyze_with_runner_up, contract, largest_triplet_at,
    smallest_triplet_of, transposed_norm2,
};
use super::ldlt::Ldlt;
use super::smallest_singular::{DIRECT_RATIO, GAP_RATIO};
use super::sym6::{Sym6, downdate, gram, shifted, trace};
use super::tridiagonal::Tridiagonal;
use crate::measures::TASK_DIM;
use crate::robot::MAX_JOINTS;

/// A survivor's vector is accepted from the secular iteration once the Davis–Kahan bound puts
/// it within this angle (rad) of the true u₆.
pub const VECTOR_SINE: f64 = 1e-6;
/// σ² below this · tr G: v = ᶠJᵀu/σ would carry a relative error above ≈ ε/√ratio = 2e-8, so
/// the vectors come from the exact SVD. (The full path's [`super::gradients::VECTOR_RATIO`]
/// is 1e-8, for gradients to ≈ 1e-12; a step direction needs far less.)
pub const ASCENT_VECTOR_RATIO: f64 = 1e-16;
/// Most secular iterations before the tridiagonal path takes over.
const SECULAR_STEPS: usize = 6;

/// The measures and gradients of one eq. 8 step (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AscentAnalysis {
    /// K = min_f fσm (eq. 3); 0 when n ≤ 6.
    pub k: f64,
    /// F = argmin_f fσm, 0-based; ties go to the lowest index.
    pub worst: usize,
    /// σ₁ = ‖J‖₂; 0 when n < 6.
    pub sigma_max: f64,
    /// σ₆ of J; 0 when n < 6.
    pub sigma_min: f64,
    /// I = σ₆/σ₁ (eq. 7).
    pub isotropy: f64,
    /// ∂K/∂θ_i (eq. 11); zeros when n ≤ 6. Entries `n..` are zero.
    pub grad_k: [f64; MAX_JOINTS],
    /// ∂I/∂θ_i (eq. 17). Entries `n..` are zero.
    pub grad_i: [f64; MAX_JOINTS],
    /// The runner-up failure (n > 6).
    pub runner_up: Option<RunnerUp>,
    /// Vectors that bound ρK + I nearby (n > 6 and σ₁ > 0).
    pub probes: Option<Probes>,
}

impl AscentAnalysis {
    /// From the full lane analysis (the path for n ≤ 6 and for singular G).
    fn from_full(eval: &ChainEval) -> Self {
        let (fast, runner_up, probes): (FastAnalysis, _, _) = analyze_with_runner_up(eval);
        Self {
            k: fast.failures.k,
            worst: fast.failures.worst,
            sigma_max: fast.sigma_max,
            sigma_min: fast.sigma_min,
            isotropy: fast.isotropy,
            grad_k: fast.grad_k,
            grad_i: fast.grad_i,
            runner_up,
            probes,
        }
    }
}

/// σ₆ of one matrix (a failure's ᶠJ or J) with its left singular vector when certified.
#[derive(Debug, Clone, Copy)]
struct Smallest {
    sigma: f64,
    /// An upper bound of λ₆ (for the pruning threshold).
    lambda: f64,
    /// λ₆ as computed, within [`EIGEN_ERROR`]·ε·tr G of the true value or below it.
    lower: f64,
    u: [f64; 6],
    vector_ok: bool,
}

/// σ₆ of the columns without `skip` from the scalar tridiagonal `t` of their Gram matrix:
/// the scalar form of [`super::smallest_singular::smallest_singular_of`], the exact SVD where
/// σ₅ ≈ σ₆ or anything is non-finite.
fn smallest_from_tridiagonal(
    t: &Tridiagonal<f64>,
    columns: &[Column],
    skip: Option<usize>,
    scale: f64,
) -> Smallest {
    smallest_at(t, smallest_eigenvalue_of(t), columns, skip, scale)
}

/// As [`smallest_from_tridiagonal`] with `mu` = λ_min(t) already computed.
fn smallest_at(
    t: &Tridiagonal<f64>,
    mu: f64,
    columns: &[Column],
    skip: Option<usize>,
    scale: f64,
) -> Smallest {
    if mu.is_finite() && count_below_of(t, mu + GAP_RATIO * scale) < 2 {
        let mut u = t.back_transform(&inverse_iteration_of(t, mu));
        let norm = u.iter().map(|x| x * x).sum::<f64>().sqrt();
        let refined = transposed_norm2(columns, skip, &u).sqrt() / norm;
        if refined.is_finite() && norm > 0.0 {
            for x in &mut u {
                *x /= norm;
            }
            let sigma = if mu >= DIRECT_RATIO * scale {
                mu.sqrt()
            } else {
                refined
            };
            return Smallest {
                sigma,
                lambda: mu.max(refined * refined),
                lower: mu,
                u,
                vector_ok: sigma * sigma >= ASCENT_VECTOR_RATIO * scale,
            };
        }
    }
    let svd = svd_without(columns, skip);
    let sigma = svd.sigma_min6();
    let u = triplet(&svd, TASK_DIM - 1, columns.len(), skip).map_or([0.0; 6], |(_, u, _)| u);
    // The SVD's σ is within a few ε·σ₁ of the true one.
    let low = (sigma - 16.0 * f64::EPSILON * scale.sqrt()).max(0.0);
    Smallest {
        sigma,
        lambda: sigma * sigma,
        lower: low * low,
        u,
        vector_ok: false,
    }
}

/// Failure f by the secular iteration of the module docs; `None` when it cannot certify both
/// value and vector within [`SECULAR_STEPS`]. `base` factors G, `floor` ≤ λ₆(G) ≤ λ₅(ᶠJᶠJᵀ).
fn secular(
    g: &Sym6,
    base: &Ldlt,
    columns: &[Column],
    f: usize,
    floor: f64,
    scale: f64,
) -> Option<Smallest> {
    let j = &columns[f];
    let mut x = base.solve(j);
    for _ in 0..SECULAR_STEPS {
        let norm2: f64 = x.iter().map(|v| v * v).sum();
        if !(norm2 > 0.0 && norm2.is_finite()) {
            return None;
        }
        let inv = 1.0 / norm2.sqrt();
        for v in &mut x {
            *v *= inv;
        }
        // ᶠJᶠJᵀx = Gx − j(jᵀx); its Rayleigh quotient and residual in squared form, which is
        // enough to steer the iteration and to test the vector.
        let jx: f64 = j.iter().zip(&x).map(|(a, b)| a * b).sum();
        let mut ax = [0.0; 6];
        for (i, a) in ax.iter_mut().enumerate() {
            *a = g[i].iter().zip(&x).map(|(a, b)| a * b).sum::<f64>() - j[i] * jx;
        }
        let residual2 = |rho: f64| {
            ax.iter()
                .zip(&x)
                .map(|(a, xi)| (a - rho * xi) * (a - rho * xi))
                .sum::<f64>()
        };
        let rho_squared: f64 = ax.iter().zip(&x).map(|(a, b)| a * b).sum();
        let gap = floor - rho_squared;
        if gap.is_nan() || gap <= 0.0 {
            return None;
        }
        let r2_squared = residual2(rho_squared);
        let temple =
            |r2: f64, gap: f64, rho: f64| r2 / gap <= TEMPLE_RELATIVE * rho + TEMPLE_ABSOLUTE;
        if r2_squared <= (VECTOR_SINE * gap) * (VECTOR_SINE * gap)
            && temple(r2_squared, gap, rho_squared)
        {
            // The value from the unsquared columns, certified by Temple's bound.
            let rho = transposed_norm2(columns, Some(f), &x);
            let gap = floor - rho;
            let r2 = residual2(rho);
            if gap > 0.0 && temple(r2, gap, rho) {
                return Some(Smallest {
                    sigma: rho.sqrt(),
                    lambda: rho,
                    lower: rho - r2 / gap,
                    u: x,
                    vector_ok: rho >= ASCENT_VECTOR_RATIO * scale,
                });
            }
        }
        x = Ldlt::new(&shifted(g, rho_squared))?.solve(j);
    }
    None
}

/// The two smallest fσm (n > 6), each with its u, by the branch and bound of the module docs;
/// the second is `None` only for n = 1. `floor` ≤ λ₆(G). Every other failure that was solved
/// is reported through `also` (for the probes).
fn two_smallest(
    g: &Sym6,
    base: &Ldlt,
    columns: &[Column],
    floor: f64,
    scale: f64,
    also: &mut [Option<[f64; 6]>; MAX_JOINTS],
) -> [(usize, Smallest); 2] {
    let n = columns.len();
    let mut proxy = [0.0; MAX_JOINTS];
    let mut order = [0usize; MAX_JOINTS];
    for f in 0..n {
        proxy[f] = 1.0 - base.quadratic_inverse(&columns[f]);
        order[f] = f;
    }
    // Insertion sort by the determinant proxy (n ≤ 32).
    for i in 1..n {
        let mut k = i;
        while k > 0 && proxy[order[k]] < proxy[order[k - 1]] {
            order.swap(k, k - 1);
            k -= 1;
        }
    }
    let margin = 2.0 * EIGEN_ERROR * f64::EPSILON * scale;
    let mut best: [Option<(usize, Smallest)>; 2] = [None, None];
    let mut pruner = Pruner::default();
    for &f in &order[..n] {
        if let Some((_, second)) = &best[1]
            && pruner.proves_above(g, second.lambda + margin, &columns[f])
        {
            continue;
        }
        let found = secular(g, base, columns, f, floor, scale).unwrap_or_else(|| {
            let t = Tridiagonal::<f64>::new(downdate(g, &columns[f], 0.0));
            smallest_from_tridiagonal(&t, columns, Some(f), scale)
        });
        also[f] = Some(found.u);
        // Keep the two smallest by (σ, f): ties go to the lowest index.
        let before = |a: &(usize, Smallest), b: &(usize, Smallest)| {
            a.1.sigma < b.1.sigma || (a.1.sigma == b.1.sigma && a.0 < b.0)
        };
        let entry = (f, found);
        match &best {
            [None, _] => best[0] = Some(entry),
            [Some(first), _] if before(&entry, first) => {
                best[1] = best[0];
                best[0] = Some(entry);
            }
            [Some(_), None] => best[1] = Some(entry),
            [Some(_), Some(second)] if before(&entry, second) => best[1] = Some(entry),
            _ => {}
        }
    }
    let first = best[0].expect("n > 6 failures visited");
    [first, best[1].unwrap_or(first)]
}

/// `(σ, u, v)` of a solved matrix, from the exact SVD where its vector is not certified.
fn vectors(
    s: &Smallest,
    columns: &[Column],
    skip: Option<usize>,
) -> Option<(f64, [f64; 6], [f64; MAX_JOINTS])> {
    smallest_triplet_of(s.sigma, &s.u, s.vector_ok, columns, skip)
}

/// The analysis of one eq. 8 step at an evaluated configuration (see the module docs).
pub fn analyze_ascent(eval: &ChainEval) -> AscentAnalysis {
    let n = eval.n;
    let columns = &eval.columns[..n];
    if n <= TASK_DIM {
        return AscentAnalysis::from_full(eval);
    }
    let g = gram(columns);
    let scale = trace(&g);
    let Some(base) = Ldlt::new(&g).filter(|_| scale.is_finite() && scale > 0.0) else {
        return AscentAnalysis::from_full(eval);
    };
    // J: σ₆ and σ₁ from one tridiagonal reduction of G.
    let t = Tridiagonal::<f64>::new(g);
    let negated = t.negated();
    let (lambda_min, lambda_max) = extreme_eigenvalues_of(&t, &negated);
    let smallest = smallest_at(&t, lambda_min, columns, None, scale);
    let floor = smallest.lower - 2.0 * EIGEN_ERROR * f64::EPSILON * scale;
    let mut also = [None; MAX_JOINTS];
    let [(worst, first), (second_f, second)] =
        two_smallest(&g, &base, columns, floor, scale, &mut also);
    let mut out = AscentAnalysis {
        k: first.sigma,
        worst,
        sigma_max: 0.0,
        sigma_min: 0.0,
        isotropy: 0.0,
        grad_k: [0.0; MAX_JOINTS],
        grad_i: [0.0; MAX_JOINTS],
        runner_up: (second_f != worst)
            .then(|| RunnerUp::new(second_f, second.sigma, second.u, second.vector_ok)),
        probes: None,
    };
    if let Some((_, u, v)) = vectors(&first, columns, Some(worst)) {
        contract(eval, &u, &v[..n], &mut out.grad_k[..n]);
    }
    let (Some((s1, u1, v1)), Some((s6, u6, v6))) = (
        largest_triplet_at(&negated, -lambda_max, columns, scale),
        vectors(&smallest, columns, None),
    ) else {
        return out;
    };
    if s1.is_nan() || s1 <= 0.0 {
        return out;
    }
    out.sigma_max = s1;
    out.sigma_min = s6;
    out.isotropy = s6 / s1;
    let mut d1 = [0.0; MAX_JOINTS];
    let mut d6 = [0.0; MAX_JOINTS];
    contract(eval, &u1, &v1[..n], &mut d1[..n]);
    contract(eval, &u6, &v6[..n], &mut d6[..n]);
    for i in 0..n {
        out.grad_i[i] = (s1 * d6[i] - s6 * d1[i]) / (s1 * s1);
    }
    let others = (0..n).filter(|&f| f != worst && f != second_f);
    out.probes = Some(Probes::new(
        n,
        [worst, second_f]
            .into_iter()
            .chain(others)
            .filter_map(|f| also[f].map(|u| (f, u))),
        u6,
        u1,
    ));
    out
}
