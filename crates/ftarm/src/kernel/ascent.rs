//! What one eq. 8 step needs at a configuration, and nothing more: K and F with ∇K
//! (eqs. 11, 13, 14), the runner-up failure f′ with its left singular vector, σ₁, σ₆, I and ∇I
//! (eqs. 15–17), and the [`Probes`] of the line search — without the value of every fσm.
//!
//! [`super::gradients::analyze_with_runner_up`] runs all n failures and J through the
//! eight-lane eigen-solve. Here only the two smallest failures are solved:
//!
//! 1. **J first**: one scalar tridiagonal reduction of G = JJᵀ gives λ₆(G) = σ₆² and
//!    λ₁(G) = σ₁² with their eigenvectors (as the lane path's J lane does).
//! 2. **Branch and bound for the smallest fσm and the runner-up**, as
//!    [`super::failure::k_only`] does for the smallest: failures are visited in increasing
//!    order of det(ᶠJᶠJᵀ)/det G = 1 − j_fᵀG⁻¹j_f, and a failure is skipped once
//!    `G − j_f j_fᵀ − τI ≻ 0` for τ just above the smallest λ₆ found so far (Haynsworth; one
//!    LDLᵀ of G − τI per τ). The skipped ones are then revisited for the runner-up f′ with τ
//!    just above min(λ₆ of the runner-up so far, (K + window)²): the stepper needs f′ only
//!    within one step of K ([`analyze_ascent_within`]); [`analyze_ascent`] always finds it.
//! 3. **Each survivor by the secular iteration**: the eigenvector of ᶠJᶠJᵀ = G − j_f j_fᵀ
//!    for an eigenvalue λ is u ∝ (G − λI)⁻¹j_f, where λ solves the secular equation
//!    ψ(λ) = j_fᵀ(G − λI)⁻¹j_f = 1. From ρ₀ = 0, x_k = (G − ρ_kI)⁻¹j_f gives ψ(ρ_k) = j_fᵀx_k
//!    and ψ′(ρ_k) = ‖x_k‖², and ρ_{k+1} is the root of the model a + b/(λ₆(G) − ρ) that
//!    matches both (exact when j_f lies in G's u₆ direction; 3.2 iterations per survivor on
//!    the stepper's workload against 3.4 with the Rayleigh quotient, which remains the
//!    fallback step). The gap λ₅(ᶠJᶠJᵀ) − ρ is bounded below by λ₆(G) − ρ
//!    (interlacing), which certifies the value by Temple's bound and the vector by the
//!    Davis–Kahan bound sin∠(x, u₆) ≤ ‖r‖/gap. Uncertified survivors take the scalar
//!    tridiagonal path of [`super::smallest_singular`], and the exact SVD where that cannot
//!    certify either.
//!
//! The values equal the lane path's to its accuracy; the vectors agree to
//! [`VECTOR_SINE`] in angle, so the gradients agree to about that relative to ‖∂J/∂θ‖.

use super::chain::{ChainEval, Column};
use super::failure::{EIGEN_ERROR, Pruner, TEMPLE_ABSOLUTE, TEMPLE_RELATIVE, proves, still_proves};
use super::fallback::{svd_without, triplet};
use super::gradients::{
    FastAnalysis, PROBE_FAILURES, Probes, RunnerUp, analyze_with_runner_up, contract,
    isotropy_gradient, largest_triplet_with, smallest_triplet_of, transposed_norm2,
};
use super::smallest_singular::{DIRECT_RATIO, GAP_RATIO};
use crate::linalg::extreme_eigen::{
    count_below_of, count_below_pair_of, extreme_eigenvalues_of, inverse_iteration_of,
    inverse_iteration_pair_of, smallest_eigenvalue_of,
};
use crate::linalg::ldlt::Ldlt;
use crate::linalg::sym6::{Sym6, downdate, gram, shifted, trace};
use crate::linalg::tridiagonal::Tridiagonal;
use crate::model::robot::MAX_JOINTS;
use crate::reference::measures::TASK_DIM;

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
    /// F = argmin_f fσm, 0-based, of the failures the branch and bound solved: the smallest
    /// value found, not the tie rule of [`crate::reference::measures::worst_failure`] (a
    /// failure within the tie tolerance may be pruned unsolved). Near a tie the stepper
    /// takes the max-min direction of F and the runner-up instead of ∇K alone.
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
    /// The runner-up failure (n > 6); from [`analyze_ascent_within`], `None` or a failure above
    /// the window when none lies within it.
    pub runner_up: Option<RunnerUp>,
    /// Vectors that bound ρK + I nearby (n > 6 and σ₁ > 0).
    pub probes: Option<Probes>,
    /// The LDLᵀ factors of G = JJᵀ (all n columns) when G is numerically positive definite
    /// and n > 6: what [`crate::solvers::GramSolver::new`] would compute for J.
    pub gram: Option<Ldlt>,
    /// Failures whose σ₆ was computed (the branch and bound proved the others above K, or
    /// above the runner-up window, without computing them); n on the full lane path.
    pub solved: usize,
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
            gram: None,
            solved: eval.n,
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
    let separated = count_below_of(t, mu + GAP_RATIO * scale) < 2;
    smallest_with(
        t,
        mu,
        separated,
        || inverse_iteration_of(t, mu),
        columns,
        skip,
        scale,
    )
}

/// As [`smallest_at`], given whether λ₅ − λ₆ ≥ [`GAP_RATIO`]·`scale` (`separated`: fewer
/// than two eigenvalues of t below μ + that) and t's eigenvector at `mu` from `vector`
/// (called only if needed).
fn smallest_with(
    t: &Tridiagonal<f64>,
    mu: f64,
    separated: bool,
    vector: impl FnOnce() -> [f64; 6],
    columns: &[Column],
    skip: Option<usize>,
    scale: f64,
) -> Smallest {
    if mu.is_finite() && separated {
        let mut u = t.back_transform(&vector());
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
/// value and vector within [`SECULAR_STEPS`]. `base` factors G, `pole` ≈ λ₆(G) steers the
/// shifts, `floor` ≤ λ₆(G) ≤ λ₅(ᶠJᶠJᵀ) certifies.
fn secular(
    g: &Sym6,
    base: &Ldlt,
    columns: &[Column],
    f: usize,
    pole: f64,
    floor: f64,
    scale: f64,
) -> Option<Smallest> {
    let j = &columns[f];
    let mut x = base.solve(j);
    let mut shift = 0.0;
    for _ in 0..SECULAR_STEPS {
        let norm2: f64 = x.iter().map(|v| v * v).sum();
        if !(norm2 > 0.0 && norm2.is_finite()) {
            return None;
        }
        let norm = norm2.sqrt();
        // ψ(shift) = jᵀ(G − shift·I)⁻¹j before x is normalised; ψ′ = ‖x‖².
        let psi: f64 = j.iter().zip(&x).map(|(a, b)| a * b).sum();
        let inv = 1.0 / norm;
        for v in &mut x {
            *v *= inv;
        }
        // ᶠJᶠJᵀx = Gx − j(jᵀx); its Rayleigh quotient and residual in squared form, which is
        // enough to steer the iteration and to test the vector.
        let jx = psi * inv;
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
        // The next shift: the root of the one-pole model a + b/(pole − σ) of ψ that matches
        // ψ and ψ′ at the current shift (exact when j has no component off G's u₆), else the
        // Rayleigh quotient.
        let d = pole - shift;
        let den = 1.0 - psi + norm2 * d;
        let model = pole - norm2 * d * d / den;
        shift = if den > 0.0 && model.is_finite() && model < floor {
            model
        } else {
            rho_squared
        };
        x = Ldlt::new(&shifted(g, shift))?.solve(j);
    }
    None
}

/// A solved failure: its index and σ₆ with u.
type Solved = (usize, Smallest);

/// The branch and bound of the module docs for the smallest fσm and, within a window above it,
/// the runner-up (n > 6). [`Self::smallest`] finds F, pruning at τ = its λ₆; [`Self::runner_up`]
/// then revisits the pruned failures at τ = min(λ₆ of the runner-up so far, (K + window)²).
/// The first solved failures' u are kept for the probes.
struct Failures<'a> {
    g: &'a Sym6,
    base: &'a Ldlt,
    columns: &'a [Column],
    /// ≈ λ₆(G) (steers the secular iteration) and ≤ λ₆(G) (certifies it), see [`secular`].
    pole: f64,
    floor: f64,
    scale: f64,
    /// Failures in increasing order of the determinant proxy.
    order: [usize; MAX_JOINTS],
    /// `(τ, jᵀ(G − τI)⁻¹j)` of each failure pruned by [`Self::smallest`] (τ = ∞: not pruned).
    pruned: [(f64, f64); MAX_JOINTS],
    pruner: Pruner,
    /// The two smallest solved so far by (σ, f).
    best: [Option<Solved>; 2],
    /// The first failures solved with their u (for the probes; two more than they keep, so
    /// that enough remain besides F and f′).
    solved: [(usize, [f64; 6]); PROBE_FAILURES + 2],
    solved_count: usize,
    /// Failures solved in all.
    solves: usize,
}

impl<'a> Failures<'a> {
    fn new(g: &'a Sym6, base: &'a Ldlt, columns: &'a [Column], pole: f64, floor: f64) -> Self {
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
        Self {
            g,
            base,
            columns,
            pole,
            floor,
            scale: trace(g),
            order,
            pruned: [(f64::INFINITY, 0.0); MAX_JOINTS],
            pruner: Pruner::default(),
            best: [None, None],
            solved: [(0, [0.0; 6]); PROBE_FAILURES + 2],
            solved_count: 0,
            solves: 0,
        }
    }

    /// Twice the kernel's eigenvalue error: the pruning margin above a threshold.
    fn margin(&self) -> f64 {
        2.0 * EIGEN_ERROR * f64::EPSILON * self.scale
    }

    fn solve(&mut self, f: usize) {
        self.solves += 1;
        let (g, columns, scale) = (self.g, self.columns, self.scale);
        let found =
            secular(g, self.base, columns, f, self.pole, self.floor, scale).unwrap_or_else(|| {
                let t = Tridiagonal::<f64>::new(downdate(g, &columns[f], 0.0));
                smallest_from_tridiagonal(&t, columns, Some(f), scale)
            });
        if let Some(slot) = self.solved.get_mut(self.solved_count) {
            *slot = (f, found.u);
            self.solved_count += 1;
        }
        self.pruned[f].0 = f64::INFINITY;
        // Keep the two smallest by (σ, f): ties go to the lowest index.
        let before =
            |a: &Solved, b: &Solved| a.1.sigma < b.1.sigma || (a.1.sigma == b.1.sigma && a.0 < b.0);
        let entry = (f, found);
        match &self.best {
            [None, _] => self.best[0] = Some(entry),
            [Some(first), _] if before(&entry, first) => {
                self.best[1] = self.best[0];
                self.best[0] = Some(entry);
            }
            [Some(_), None] => self.best[1] = Some(entry),
            [Some(_), Some(second)] if before(&entry, second) => self.best[1] = Some(entry),
            _ => {}
        }
    }

    /// F and its σ₆ (n > 6): every failure not solved is proven above it.
    fn smallest(&mut self) -> Solved {
        let margin = self.margin();
        for i in 0..self.columns.len() {
            let f = self.order[i];
            if let Some((_, first)) = &self.best[0] {
                let tau = first.lambda + margin;
                if let Some(q) = self.pruner.quadratic(self.g, tau, &self.columns[f])
                    && proves(q)
                {
                    self.pruned[f] = (tau, q);
                    continue;
                }
            }
            self.solve(f);
        }
        self.best[0].expect("n > 6 failures visited")
    }

    /// The runner-up f′ (after [`Self::smallest`]) where f′σm ≤ K + `window`; otherwise the
    /// smallest other failure already solved, if any (then above K + `window` too).
    fn runner_up(&mut self, window: f64) -> Option<Solved> {
        let margin = self.margin();
        let k = self.best[0].map_or(0.0, |(_, s)| s.sigma);
        let reach = (k + window) * (k + window);
        for i in 0..self.columns.len() {
            let f = self.order[i];
            let (tau0, q) = self.pruned[f];
            if tau0 == f64::INFINITY {
                continue;
            }
            let tau = self.best[1].map_or(reach, |(_, s)| s.lambda.min(reach)) + margin;
            // The first pass's quadratic form often still proves it (no new factorisation).
            if !still_proves(q, tau0, self.floor, tau)
                && !self.pruner.proves_above(self.g, tau, &self.columns[f])
            {
                self.solve(f);
            }
        }
        self.best[1]
    }
}

/// `(σ, u, v)` of a solved matrix, from the exact SVD where its vector is not certified.
fn vectors(
    s: &Smallest,
    columns: &[Column],
    skip: Option<usize>,
) -> Option<(f64, [f64; 6], [f64; MAX_JOINTS])> {
    smallest_triplet_of(s.sigma, &s.u, s.vector_ok, columns, skip)
}

/// The analysis of one eq. 8 step at an evaluated configuration (see the module docs), with
/// the runner-up failure always found.
pub fn analyze_ascent(eval: &ChainEval) -> AscentAnalysis {
    analyze_ascent_within(eval, f64::INFINITY)
}

/// As [`analyze_ascent`], but the runner-up f′ is searched for only where f′σm ≤ K +
/// `reach`·‖∇K‖ (the stepper's kink test, [`crate::stepper`]); outside that window
/// `runner_up` is `None` or a failure that is also outside it.
pub fn analyze_ascent_within(eval: &ChainEval, reach: f64) -> AscentAnalysis {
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
    // Both eigenvectors at once: the two inverse iterations' divisions overlap.
    let [x_min, x_max] = inverse_iteration_pair_of((&t, lambda_min), (&negated, -lambda_max));
    let gap = GAP_RATIO * scale;
    let [below_min, below_max] =
        count_below_pair_of((&t, lambda_min + gap), (&negated, -lambda_max + gap));
    let smallest = smallest_with(
        &t,
        lambda_min,
        below_min < 2,
        || x_min,
        columns,
        None,
        scale,
    );
    let floor = smallest.lower - 2.0 * EIGEN_ERROR * f64::EPSILON * scale;
    let mut failures = Failures::new(&g, &base, columns, smallest.lambda, floor);
    let (worst, first) = failures.smallest();
    let mut out = AscentAnalysis {
        k: first.sigma,
        worst,
        sigma_max: 0.0,
        sigma_min: 0.0,
        isotropy: 0.0,
        grad_k: [0.0; MAX_JOINTS],
        grad_i: [0.0; MAX_JOINTS],
        runner_up: None,
        probes: None,
        gram: Some(base),
        solved: 0,
    };
    if let Some((_, u, v)) = vectors(&first, columns, Some(worst)) {
        contract(eval, &u, &v[..n], &mut out.grad_k[..n]);
    }
    // The runner-up matters within `reach`·‖∇K‖ of K; the window is widened by a few ulps so
    // that it covers the caller's own test of the same product.
    let slope = out.grad_k[..n].iter().map(|g| g * g).sum::<f64>().sqrt();
    let window = reach * slope * (1.0 + 8.0 * f64::EPSILON);
    let second = failures.runner_up(if window.is_nan() {
        f64::INFINITY
    } else {
        window
    });
    out.solved = failures.solves;
    let second_f = second.map_or(worst, |(f, _)| f);
    out.runner_up = second.map(|(f, s)| RunnerUp::new(f, s.sigma, s.u, s.vector_ok));
    let (Some((s1, u1, v1)), Some((s6, u6, v6))) = (
        largest_triplet_with(&negated, below_max < 2, &x_max, columns),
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
    isotropy_gradient(
        eval,
        (s1, &u1, &v1[..n]),
        (s6, &u6, &v6[..n]),
        &mut out.grad_i[..n],
    );
    let others = failures.solved[..failures.solved_count]
        .iter()
        .filter(|(f, _)| *f != worst && *f != second_f)
        .copied();
    let second = second.map(|(f, s)| (f, s.u));
    out.probes = Some(Probes::new(
        n,
        [(worst, first.u)].into_iter().chain(second).chain(others),
        u6,
        u1,
    ));
    out
}
