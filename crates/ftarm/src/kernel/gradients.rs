//! ∇K (eqs. 11, 13, 14) and ∇I (eqs. 15–17) on the fast path: the singular triplets come from
//! the Gram matrix ([`super::smallest_singular`]) instead of n + 1 SVDs, and the contraction
//! `Σ_k w_k uᵀ ∂j_k/∂θ_i` is the O(n) prefix/suffix form of
//! [`crate::reference::jacobian_derivative::contract`] on fixed-size arrays.

use super::chain::{ChainEval, Column};
use super::failure::FailureValues;
use super::fallback::{svd_without, triplet};
use super::smallest_singular::{GAP_RATIO, NO_SKIP, smallest_singular_of};
use crate::linalg::extreme_eigen::{count_below_of, inverse_iteration_of, smallest_of_negated};
use crate::linalg::lanes::LANES;
use crate::linalg::sym6::{Sym6, downdate_lanes, gram, trace};
use crate::linalg::tridiagonal::Tridiagonal;
use crate::model::robot::MAX_JOINTS;
use crate::reference::measures::{TASK_DIM, worst_failure};

/// σ² below this · tr G: v = Mᵀu/σ would lose accuracy, so the vectors come from the SVD.
pub const VECTOR_RATIO: f64 = 1e-8;

/// The measures the stepper and design searches need, with their gradients (per radian).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FastAnalysis {
    /// fσm, K and F.
    pub failures: FailureValues,
    /// σ₁ = ‖J‖₂; 0 when n < 6 (not needed there).
    pub sigma_max: f64,
    /// σ₆ of J; 0 when n < 6.
    pub sigma_min: f64,
    /// I = σ₆/σ₁ (eq. 7); 0 for n < 6 or J = 0.
    pub isotropy: f64,
    /// ∂K/∂θ_i (eq. 11); zeros when n ≤ 6. Entries `n..` are zero.
    pub grad_k: [f64; MAX_JOINTS],
    /// ∂I/∂θ_i (eq. 17); zeros when n < 6 or J = 0.
    pub grad_i: [f64; MAX_JOINTS],
}

type Triplet = (f64, [f64; 6], [f64; MAX_JOINTS]);
/// `(u₁, u₆)` of J.
type Extremes = ([f64; 6], [f64; 6]);

/// `g_i = Σ_k w_k · uᵀ (∂j_k/∂θ_i)` for all i (eq. 13 contracted; see
/// [`crate::reference::jacobian_derivative::contract`] for the derivation).
#[inline]
pub fn contract(eval: &ChainEval, u: &[f64; 6], w: &[f64], out: &mut [f64]) {
    let n = eval.n;
    let ul = [u[0], u[1], u[2]];
    let ua = [u[3], u[4], u[5]];
    let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut suffix = [0.0; 3];
    for i in (0..n).rev() {
        let (z, p) = (&eval.axes[i], &eval.levers[i]);
        out[i] = dot(z, &suffix);
        let (uz, up) = (dot(&ul, z), dot(&ul, p));
        let zxu = [
            z[1] * ua[2] - z[2] * ua[1],
            z[2] * ua[0] - z[0] * ua[2],
            z[0] * ua[1] - z[1] * ua[0],
        ];
        for r in 0..3 {
            suffix[r] += (p[r] * uz - z[r] * up + zxu[r]) * w[i];
        }
    }
    let mut prefix = [0.0; 3];
    for i in 0..n {
        let (z, p) = (&eval.axes[i], &eval.levers[i]);
        for r in 0..3 {
            prefix[r] += z[r] * w[i];
        }
        out[i] += dot(&ul, z) * dot(p, &prefix) - dot(&ul, p) * dot(z, &prefix);
    }
}

/// `g_i = Σ_k m_kᵀ (∂j_k/∂θ_i)` for `m_k = a·w_a[k]·u_a + b·w_b[k]·u_b` (two terms of
/// [`contract`] in one pass). With `m_k = [l_k; a_k]` and the column `j_k = [j_k^lin; z_k]`,
/// eq. 13 gives `g_i = z_i · Σ_{k>i} (j_k^lin × l_k + z_k × a_k) + j_i^lin · Σ_{k≤i} l_k × z_k`.
#[inline]
pub fn contract_pair(
    eval: &ChainEval,
    (a, u_a, w_a): (f64, &[f64; 6], &[f64]),
    (b, u_b, w_b): (f64, &[f64; 6], &[f64]),
    out: &mut [f64],
) {
    let n = eval.n;
    let cross = |x: &[f64], y: &[f64]| {
        [
            x[1] * y[2] - x[2] * y[1],
            x[2] * y[0] - x[0] * y[2],
            x[0] * y[1] - x[1] * y[0],
        ]
    };
    let dot = |x: &[f64], y: &[f64]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
    let m = |k: usize| {
        let (ca, cb) = (a * w_a[k], b * w_b[k]);
        let mut mk = [0.0; 6];
        for r in 0..6 {
            mk[r] = ca * u_a[r] + cb * u_b[r];
        }
        mk
    };
    let mut suffix = [0.0; 3];
    for i in (0..n).rev() {
        let (z, lin, mi) = (&eval.axes[i], &eval.columns[i][..3], m(i));
        out[i] = dot(z, &suffix);
        let (c1, c2) = (cross(lin, &mi[..3]), cross(z, &mi[3..]));
        for r in 0..3 {
            suffix[r] += c1[r] + c2[r];
        }
    }
    let mut prefix = [0.0; 3];
    for (i, o) in out[..n].iter_mut().enumerate() {
        let (z, lin) = (&eval.axes[i], &eval.columns[i][..3]);
        let e = cross(&m(i)[..3], z);
        for r in 0..3 {
            prefix[r] += e[r];
        }
        *o += dot(lin, &prefix);
    }
}

/// ∂I/∂θ (eq. 17): `(σ₁∇σ₆ − σ₆∇σ₁)/σ₁²` with `∇σ = uᵀ(∂J/∂θ)v`, from the two extreme
/// triplets, into `out` (n entries).
#[inline]
pub fn isotropy_gradient(
    eval: &ChainEval,
    (s1, u1, v1): (f64, &[f64; 6], &[f64]),
    (s6, u6, v6): (f64, &[f64; 6], &[f64]),
    out: &mut [f64],
) {
    contract_pair(eval, (1.0 / s1, u6, v6), (-s6 / (s1 * s1), u1, v1), out);
}

/// v = Mᵀu/‖Mᵀu‖ expanded to n entries (0 at `skip`).
pub(super) fn right_vector(
    columns: &[Column],
    skip: Option<usize>,
    u: &[f64; 6],
) -> [f64; MAX_JOINTS] {
    let mut v = [0.0; MAX_JOINTS];
    let mut norm2 = 0.0;
    for (k, c) in columns.iter().enumerate() {
        if Some(k) != skip {
            let d =
                c[0] * u[0] + c[1] * u[1] + c[2] * u[2] + c[3] * u[3] + c[4] * u[4] + c[5] * u[5];
            v[k] = d;
            norm2 += d * d;
        }
    }
    let inv = 1.0 / norm2.sqrt();
    for x in &mut v {
        *x *= inv;
    }
    v
}

/// Per job (a failure f < n, or J itself at index n): σ₆, u₆ and whether u₆ is certified.
struct Jobs {
    sigma: [f64; MAX_JOINTS + 1],
    u: [[f64; 6]; MAX_JOINTS + 1],
    vector_ok: [bool; MAX_JOINTS + 1],
    fallbacks: u32,
    /// The tridiagonal reduction of G (job n's lane), reused for σ₁.
    gram_tridiagonal: Tridiagonal<f64>,
}

/// σ₆ and u₆ of every ᶠJ (jobs `0..n`, only when n > 6) and of J (job n), eight per lane pass.
fn run_jobs(columns: &[Column], g: &Sym6, scale: f64) -> Jobs {
    let n = columns.len();
    let mut out = Jobs {
        sigma: [0.0; MAX_JOINTS + 1],
        u: [[0.0; 6]; MAX_JOINTS + 1],
        vector_ok: [false; MAX_JOINTS + 1],
        fallbacks: 0,
        gram_tridiagonal: Tridiagonal::default(),
    };
    let first = if n > TASK_DIM { 0 } else { n };
    for c0 in (first..=n).step_by(LANES) {
        let count = LANES.min(n + 1 - c0);
        let mut js = [[0.0; 6]; LANES];
        let mut skip = [NO_SKIP; LANES];
        for l in 0..count {
            if c0 + l < n {
                js[l] = columns[c0 + l];
                skip[l] = c0 + l;
            }
        }
        let t = Tridiagonal::new(downdate_lanes(g, &js[..count]));
        let lanes = smallest_singular_of(&t, columns, &skip, scale, true);
        for l in 0..count {
            let job = c0 + l;
            if job == n {
                out.gram_tridiagonal = t.lane(l);
            }
            let skip_col = (job < n).then_some(job);
            let sigma = lanes.sigma.0[l];
            if lanes.uncertain_value[l] {
                out.fallbacks += u32::from(job < n);
                out.sigma[job] = svd_without(columns, skip_col).sigma_min6();
            } else {
                out.sigma[job] = sigma;
            }
            if let Some(u) = &lanes.u {
                out.u[job] = u.map(|x| x.0[l]);
                out.vector_ok[job] =
                    !lanes.uncertain_vector[l] && sigma * sigma >= VECTOR_RATIO * scale;
            }
        }
    }
    out
}

/// (σ₆, u₆, v₆) of job `job`, from the lanes or, uncertified, from the exact SVD.
fn smallest_triplet(jobs: &Jobs, job: usize, columns: &[Column]) -> Option<Triplet> {
    let skip = (job < columns.len()).then_some(job);
    smallest_triplet_of(
        jobs.sigma[job],
        &jobs.u[job],
        jobs.vector_ok[job],
        columns,
        skip,
    )
}

/// (σ₆, u₆, v₆) of the columns without `skip`: σ₆ = `sigma` with its u₆ = `u` and
/// v = Mᵀu/‖Mᵀu‖ when `vector_ok` (u certified for a gradient), else the exact SVD's triplet.
pub(super) fn smallest_triplet_of(
    sigma: f64,
    u: &[f64; 6],
    vector_ok: bool,
    columns: &[Column],
    skip: Option<usize>,
) -> Option<Triplet> {
    if vector_ok {
        Some((sigma, *u, right_vector(columns, skip, u)))
    } else {
        triplet(
            &svd_without(columns, skip),
            TASK_DIM - 1,
            columns.len(),
            skip,
        )
    }
}

/// (σ₁, u₁, v₁) of J from the tridiagonal reduction `gram` of G (the J lane of [`run_jobs`]):
/// λ_max(G) = −λ_min(−T), u₁ by inverse iteration, σ₁ = ‖Jᵀu₁‖; the exact SVD when σ₁ ≈ σ₂.
pub(super) fn largest_triplet(
    gram: &Tridiagonal<f64>,
    columns: &[Column],
    scale: f64,
) -> Option<Triplet> {
    let t = gram.negated();
    largest_triplet_at(&t, smallest_of_negated(&t), columns, scale)
}

/// As [`largest_triplet`], with `t` = −T and `mu` = λ_min(−T) = −λ_max(G) already computed.
pub(super) fn largest_triplet_at(
    t: &Tridiagonal<f64>,
    mu: f64,
    columns: &[Column],
    scale: f64,
) -> Option<Triplet> {
    let separated = count_below_of(t, mu + GAP_RATIO * scale) < 2;
    largest_triplet_with(t, separated, &inverse_iteration_of(t, mu), columns)
}

/// As [`largest_triplet_at`], given whether σ₁² is separated from σ₂² (`separated`: fewer
/// than two eigenvalues of −T below −σ₁² + [`GAP_RATIO`]·tr G) and `x` = t's eigenvector
/// there from inverse iteration.
pub(super) fn largest_triplet_with(
    t: &Tridiagonal<f64>,
    separated: bool,
    x: &[f64; 6],
    columns: &[Column],
) -> Option<Triplet> {
    let mut u = t.back_transform(x);
    let norm = u.iter().map(|x| x * x).sum::<f64>().sqrt();
    if !(separated && norm > 0.0 && norm.is_finite()) {
        return triplet(&svd_without(columns, None), 0, columns.len(), None);
    }
    for x in &mut u {
        *x /= norm;
    }
    let v = right_vector(columns, None, &u);
    let sigma = transposed_norm2(columns, None, &u).sqrt();
    Some((sigma, u, v))
}

/// Measures and gradients at an evaluated configuration.
pub fn analyze_with_gradients(eval: &ChainEval) -> FastAnalysis {
    analyze_jobs(eval).0
}

/// The runner-up failure f′ of an analysis (the smallest fσm other than F's; ties go to the
/// lowest index), with what ∇(f′σm) needs: the eq. 8 stepper's max-min direction near a kink.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunnerUp {
    /// f′, 0-based.
    pub failure: usize,
    /// f′σm.
    pub sigma: f64,
    u: [f64; 6],
    vector_ok: bool,
}

impl RunnerUp {
    /// f′ with f′σm = `sigma` and its u₆ (`vector_ok`: certified for the gradient).
    pub(super) fn new(failure: usize, sigma: f64, u: [f64; 6], vector_ok: bool) -> Self {
        Self {
            failure,
            sigma,
            u,
            vector_ok,
        }
    }

    /// ∇(f′σm) (eq. 13) at `eval`, the configuration this came from: from the kernel's u when
    /// it is certified, else from the exact SVD of ᶠJ (as the reference
    /// [`crate::reference::gradients::failure_gradient`]). Entries `n..` are zero.
    pub fn gradient(&self, eval: &ChainEval) -> [f64; MAX_JOINTS] {
        failure_gradient_of(eval, self.failure, self.sigma, &self.u, self.vector_ok)
    }
}

/// ∇(fσm) (eq. 13) at `eval` from fσm = `sigma` and its u₆ = `u` (`vector_ok`: certified for
/// the gradient), else from the exact SVD of ᶠJ. Entries `n..` are zero.
fn failure_gradient_of(
    eval: &ChainEval,
    f: usize,
    sigma: f64,
    u: &[f64; 6],
    vector_ok: bool,
) -> [f64; MAX_JOINTS] {
    let n = eval.n;
    let columns = &eval.columns[..n];
    let mut out = [0.0; MAX_JOINTS];
    if let Some((_, u, v)) = smallest_triplet_of(sigma, u, vector_ok, columns, Some(f)) {
        contract(eval, &u, &v[..n], &mut out[..n]);
    }
    out
}

/// fσm and u₆ of every failure of an analysis (the kernel's lanes, each marked certified or
/// not), so that the gradient of any fσm (eq. 13) costs one contraction: what the max-min
/// ascent's bundle needs at a kink, where several failures are active
/// ([`crate::solvers::manifold::ascend_k`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FailureVectors {
    n: usize,
    sigma: [f64; MAX_JOINTS],
    u: [[f64; 6]; MAX_JOINTS],
    vector_ok: [bool; MAX_JOINTS],
}

impl FailureVectors {
    /// ∇(fσm) (eq. 13) at `eval`, the configuration these came from: from the kernel's u
    /// when it is certified, else from the exact SVD of ᶠJ (as the reference
    /// [`crate::reference::gradients::failure_gradient`]). Entries `n..` are zero; zeros for
    /// f ≥ n.
    pub fn gradient(&self, eval: &ChainEval, f: usize) -> [f64; MAX_JOINTS] {
        debug_assert_eq!(eval.n, self.n, "an evaluation of another robot");
        if f >= self.n {
            return [0.0; MAX_JOINTS];
        }
        failure_gradient_of(eval, f, self.sigma[f], &self.u[f], self.vector_ok[f])
    }
}

/// As `analyze_with_gradients`, with every failure's u₆ ([`FailureVectors`]; `None` when
/// n ≤ 6).
pub fn analyze_with_failure_vectors(eval: &ChainEval) -> (FastAnalysis, Option<FailureVectors>) {
    let (out, jobs, _) = analyze_jobs(eval);
    let n = eval.n;
    let vectors = jobs.filter(|_| n > TASK_DIM).map(|jobs| {
        let mut v = FailureVectors {
            n,
            sigma: [0.0; MAX_JOINTS],
            u: [[0.0; 6]; MAX_JOINTS],
            vector_ok: [false; MAX_JOINTS],
        };
        v.sigma[..n].copy_from_slice(&jobs.sigma[..n]);
        v.u[..n].copy_from_slice(&jobs.u[..n]);
        v.vector_ok[..n].copy_from_slice(&jobs.vector_ok[..n]);
        v
    });
    (out, vectors)
}

/// How many failures' vectors [`Probes`] keep: the smallest fσm's, which are the ones that
/// can bound K at a nearby configuration.
pub const PROBE_FAILURES: usize = 4;

/// Unit vectors from an analysis that bound the objective ρK + I at nearby configurations
/// ([`Probes::objective_upper_bound`]): u₆ of up to `PROBE_FAILURES` failures with the
/// smallest fσm, and u₆ and u₁ of J.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probes {
    n: usize,
    count: usize,
    /// `(f, u₆ of ᶠJ)`.
    failures: [(usize, [f64; 6]); PROBE_FAILURES],
    smallest: [f64; 6],
    largest: [f64; 6],
}

/// ‖Mᵀu‖/‖u‖ for the matrix M with these columns.
fn transposed_norm(columns: &[Column], u: &[f64; 6]) -> f64 {
    (transposed_norm2(columns, None, u) / norm2(u)).sqrt()
}

/// ‖Mᵀu‖² for M = `columns` without column `skip`, summed over the kept columns (never by
/// subtracting column `skip`'s term, which would cancel when the result is tiny).
#[inline]
pub(super) fn transposed_norm2(columns: &[Column], skip: Option<usize>, u: &[f64; 6]) -> f64 {
    let mut s = 0.0;
    for (k, c) in columns.iter().enumerate() {
        if Some(k) != skip {
            let d =
                c[0] * u[0] + c[1] * u[1] + c[2] * u[2] + c[3] * u[3] + c[4] * u[4] + c[5] * u[5];
            s += d * d;
        }
    }
    s
}

/// ‖u‖².
#[inline]
fn norm2(u: &[f64; 6]) -> f64 {
    u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + u[3] * u[3] + u[4] * u[4] + u[5] * u[5]
}

/// `(1 − t)·a + t·b` with b's sign matched to a's (singular vectors have no sign).
fn blend(a: &[f64; 6], b: &[f64; 6], t: f64) -> [f64; 6] {
    let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let t = if dot < 0.0 { -t } else { t };
    let mut out = [0.0; 6];
    for ((o, x), y) in out.iter_mut().zip(a).zip(b) {
        *o = (1.0 - t.abs()) * x + t * y;
    }
    out
}

impl Probes {
    /// Probes from `(f, u₆ of ᶠJ)` pairs (the first [`PROBE_FAILURES`] are kept), and u₆ and
    /// u₁ of J.
    pub(super) fn new(
        n: usize,
        failures: impl IntoIterator<Item = (usize, [f64; 6])>,
        smallest: [f64; 6],
        largest: [f64; 6],
    ) -> Self {
        let mut out = Self {
            n,
            count: 0,
            failures: [(0, [0.0; 6]); PROBE_FAILURES],
            smallest,
            largest,
        };
        for (slot, pair) in out.failures.iter_mut().zip(failures) {
            *slot = pair;
            out.count += 1;
        }
        out
    }

    /// Probes between these (weight 1 − t) and `other`'s (weight t), from two configurations
    /// on one line-search ray: at a candidate a fraction t of the way to `other`'s
    /// configuration they are closer to its singular vectors than either end's.
    #[must_use]
    pub fn interpolated(&self, other: &Self, t: f64) -> Self {
        let mut out = *self;
        for (f, u) in &mut out.failures[..self.count] {
            if let Some((_, b)) = other.failures[..other.count].iter().find(|(g, _)| g == f) {
                *u = blend(u, b, t);
            }
        }
        out.smallest = blend(&self.smallest, &other.smallest, t);
        out.largest = blend(&self.largest, &other.largest, t);
        out
    }

    /// An upper bound of ρK + I (ρ ≥ 0) for the Jacobian with these `columns` (n of them, the
    /// robot the probes came from), from the Courant–Fischer characterisations
    /// σ₆(M) = min_u ‖Mᵀu‖/‖u‖ and σ₁(M) = max_u ‖Mᵀu‖/‖u‖ (M with ≥ 6 columns):
    /// K ≤ min_f ‖ᶠJᵀu_f‖, σ₆ ≤ ‖Jᵀu₆‖, σ₁ ≥ ‖Jᵀu₁‖. Close to the probes' configuration (one
    /// stepper step away) it is tight to second order in the step. Not finite, or +∞, where
    /// it proves nothing.
    pub fn objective_upper_bound(&self, columns: &[Column], rho: f64) -> f64 {
        let n = self.n;
        debug_assert_eq!(columns.len(), n, "columns of another robot");
        let mut k_bound = f64::INFINITY;
        for &(f, ref u) in &self.failures[..self.count] {
            k_bound = k_bound.min((transposed_norm2(columns, Some(f), u) / norm2(u)).sqrt());
        }
        let s6 = transposed_norm(columns, &self.smallest);
        let s1 = transposed_norm(columns, &self.largest);
        rho * k_bound + s6 / s1
    }
}

/// As `analyze_with_gradients`, with the runner-up failure and the probes of
/// [`Probes::objective_upper_bound`] (both `None` when n ≤ 6).
pub fn analyze_with_runner_up(
    eval: &ChainEval,
) -> (FastAnalysis, Option<RunnerUp>, Option<Probes>) {
    let (out, jobs, extremes) = analyze_jobs(eval);
    let n = eval.n;
    let Some(jobs) = jobs.filter(|_| n > TASK_DIM) else {
        return (out, None, None);
    };
    let fv = &out.failures;
    let runner_up = fv
        .sigma_fail()
        .iter()
        .enumerate()
        .filter(|&(f, _)| f != fv.worst)
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map(|(failure, &sigma)| RunnerUp {
            failure,
            sigma,
            u: jobs.u[failure],
            vector_ok: jobs.vector_ok[failure],
        });
    let probes = extremes.map(|(largest, smallest)| {
        let mut order = [0usize; MAX_JOINTS];
        for (f, o) in order[..n].iter_mut().enumerate() {
            *o = f;
        }
        order[..n].sort_unstable_by(|&a, &b| fv.sigma_fail[a].total_cmp(&fv.sigma_fail[b]));
        Probes::new(
            n,
            order[..n].iter().map(|&f| (f, jobs.u[f])),
            smallest,
            largest,
        )
    });
    (out, runner_up, probes)
}

/// The analysis; once the eigen-solves ran, their per-job results; once σ₁ and σ₆ of J are
/// known, their left singular vectors `(u₁, u₆)`.
fn analyze_jobs(eval: &ChainEval) -> (FastAnalysis, Option<Jobs>, Option<Extremes>) {
    let n = eval.n;
    let columns = &eval.columns[..n];
    let mut out = FastAnalysis {
        failures: FailureValues {
            n,
            sigma_fail: [0.0; MAX_JOINTS],
            k: 0.0,
            worst: 0,
            fallbacks: 0,
        },
        sigma_max: 0.0,
        sigma_min: 0.0,
        isotropy: 0.0,
        grad_k: [0.0; MAX_JOINTS],
        grad_i: [0.0; MAX_JOINTS],
    };
    let g = gram(columns);
    let scale = trace(&g);
    if n < TASK_DIM || scale.is_nan() || scale <= 0.0 {
        return (out, None, None);
    }
    let jobs = run_jobs(columns, &g, scale);
    if n > TASK_DIM {
        let fv = &mut out.failures;
        fv.sigma_fail[..n].copy_from_slice(&jobs.sigma[..n]);
        fv.fallbacks = jobs.fallbacks;
        fv.worst = worst_failure(fv.sigma_fail());
        fv.k = fv
            .sigma_fail()
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        if let Some((_, u, v)) = smallest_triplet(&jobs, fv.worst, columns) {
            contract(eval, &u, &v[..n], &mut out.grad_k[..n]);
        }
    }
    let (Some((s1, u1, v1)), Some((s6, u6, v6))) = (
        largest_triplet(&jobs.gram_tridiagonal, columns, scale),
        smallest_triplet(&jobs, n, columns),
    ) else {
        return (out, Some(jobs), None);
    };
    if s1.is_nan() || s1 <= 0.0 {
        return (out, Some(jobs), None);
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
    (out, Some(jobs), Some((u1, u6)))
}
