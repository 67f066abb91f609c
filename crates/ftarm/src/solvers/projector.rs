//! The nullspace projection `(I − J⁺J) g` of eq. 8 and the minimum-norm solve `J⁺e` of the
//! Newton pose correction for the task rows of a Jacobian J (all six rows for a pose, the
//! three linear ones for a position), on the stack. [`NullspaceProjector`] is the one
//! projector of the crate: the stepper, the IK and the manifold ascent all use it.
//!
//! - [`project_svd`] is the reference: it removes from g its components along the right
//!   singular vectors of J whose σ is above 1e-12·σ₁ (rank-revealing, valid at any rank).
//! - [`GramSolver`] factors the Gram matrix G = JJᵀ (6×6, one LDLᵀ) once and then gives
//!   `(I − JᵀG⁻¹J) g` and `JᵀG⁻¹e` in O(6m) each. For a J of full row rank these are exactly
//!   the same operators; numerically, squaring J costs a relative error of O(ε·κ(J)²) in one
//!   solve, so [`GramSolver::project`] applies the projection twice (the second pass removes
//!   what the first left in the row space, like re-orthogonalisation), which brings the
//!   error down to O(ε·κ(J)). It is used only where σ_min of the task rows is at least
//!   [`FAST_SOLVE_SIGMA`] (known, as the stepper knows σ₆ from the kernel, or certified by
//!   λ_min(G) ≥ 1/tr G⁻¹); below that the SVD path runs.

use nalgebra::{Dyn, OMatrix, U6};

use crate::kernel::Column;
use crate::linalg::ldlt::Ldlt;
use crate::linalg::svd::Svd6;
use crate::linalg::sym6::{Sym6, gram};

/// σ_min of the task rows above which the Gram path ([`GramSolver`]) is used.
pub const FAST_SOLVE_SIGMA: f64 = 1e-2;

/// The task rows of J as a 6×c matrix (rows from `rows` on zero), for the SVD paths.
pub fn task_matrix(columns: &[Column], rows: usize) -> OMatrix<f64, U6, Dyn> {
    OMatrix::<f64, U6, Dyn>::from_fn(
        columns.len(),
        |r, c| {
            if r < rows { columns[c][r] } else { 0.0 }
        },
    )
}

/// JJᵀ of the first `rows` rows, the identity below them (so one 6×6 LDLᵀ serves both tasks).
fn task_gram(columns: &[Column], rows: usize) -> Sym6 {
    if rows >= 6 {
        return gram(columns);
    }
    let mut g = [[0.0; 6]; 6];
    for c in columns {
        for r in 0..rows {
            for s in 0..rows {
                g[r][s] += c[r] * c[s];
            }
        }
    }
    for (r, row) in g.iter_mut().enumerate().skip(rows) {
        row[r] = 1.0;
    }
    g
}

/// `out = (I − J⁺J) g` for the J that `svd` decomposes (`g` and `out` of length m = its
/// column count).
pub fn project_svd(svd: &Svd6, g: &[f64], out: &mut [f64]) {
    let tol = svd.sigma.first().copied().unwrap_or(0.0) * 1e-12;
    out.copy_from_slice(g);
    for (i, &s) in svd.sigma.iter().enumerate() {
        if s > tol {
            let v = svd.v.column(i);
            let c: f64 = v.iter().zip(g).map(|(a, b)| a * b).sum();
            for (o, vk) in out.iter_mut().zip(v.iter()) {
                *o -= c * vk;
            }
        }
    }
}

/// The task rows of a J (its columns) with G = JJᵀ factored: nullspace projection and
/// minimum-norm solves.
#[derive(Debug, Clone, Copy)]
pub struct GramSolver<'a> {
    columns: &'a [Column],
    /// Task rows m (6 or 3); G is padded with the identity below them.
    rows: usize,
    ldlt: Ldlt,
}

impl<'a> GramSolver<'a> {
    /// Factors JJᵀ for the J with these columns (all six rows); `None` unless it is
    /// numerically positive definite (J of full row rank).
    #[inline]
    pub fn new(columns: &'a [Column]) -> Option<Self> {
        Self::for_rows(columns, 6, 0.0)
    }

    /// Factors `J_m J_mᵀ + λ²I` for the first `rows` rows J_m of these columns (λ² =
    /// `damping`, 0 for the exact operators); `None` unless it is positive definite.
    #[inline]
    pub fn for_rows(columns: &'a [Column], rows: usize, damping: f64) -> Option<Self> {
        Self::damped(columns, rows, task_gram(columns, rows), damping)
    }

    /// As [`Self::for_rows`] with λ² = `relative`·tr(J_m J_mᵀ)/m, the trace taken from the
    /// Gram matrix itself (Levenberg–Marquardt scaled to the task's size).
    #[inline]
    pub fn levenberg(columns: &'a [Column], rows: usize, relative: f64) -> Option<Self> {
        let g = task_gram(columns, rows);
        let m = rows.min(6);
        let tr: f64 = (0..m).map(|r| g[r][r]).sum();
        Self::damped(columns, rows, g, relative * tr / m as f64)
    }

    /// Factors `g + damping·I` on the task rows.
    #[inline]
    fn damped(columns: &'a [Column], rows: usize, mut g: Sym6, damping: f64) -> Option<Self> {
        if damping != 0.0 {
            for (r, row) in g.iter_mut().enumerate().take(rows) {
                row[r] += damping;
            }
        }
        let ldlt = Ldlt::new(&g)?;
        Some(Self {
            columns,
            rows: rows.min(6),
            ldlt,
        })
    }

    /// As [`Self::new`] with `ldlt` already factoring JJᵀ for these columns (the stepper
    /// reuses the kernel analysis's factors, [`crate::kernel::AscentAnalysis::gram`]).
    #[inline]
    pub fn with_factors(columns: &'a [Column], ldlt: Ldlt) -> Self {
        Self {
            columns,
            rows: 6,
            ldlt,
        }
    }

    /// Whether λ_min(G) ≥ σ², certified by λ_min ≥ 1/tr G⁻¹ (at most 6× pessimistic).
    #[inline]
    pub fn certifies_sigma_min(&self, sigma: f64) -> bool {
        1.0 / self.ldlt.trace_inverse() >= sigma * sigma
    }

    /// `J x` (task rows) for `x` of length m.
    #[inline(always)]
    fn apply(&self, x: &[f64]) -> [f64; 6] {
        let mut r = [0.0; 6];
        for (c, &xk) in self.columns.iter().zip(x) {
            for (ri, ci) in r.iter_mut().zip(c) {
                *ri += ci * xk;
            }
        }
        // Rows below the task's are not part of J (a position task): zero, as in G.
        if self.rows < 6 {
            r[self.rows..].fill(0.0);
        }
        r
    }

    /// `out −= Jᵀ G⁻¹ r`.
    #[inline(always)]
    fn subtract_transpose_solve(&self, r: &[f64; 6], out: &mut [f64]) {
        let y = self.ldlt.solve(r);
        for (o, c) in out.iter_mut().zip(self.columns) {
            *o -= c[0] * y[0] + c[1] * y[1] + c[2] * y[2] + c[3] * y[3] + c[4] * y[4] + c[5] * y[5];
        }
    }

    /// `out = (I − JᵀG⁻¹J) g = (I − J⁺J) g`, projected twice (see the module docs).
    #[inline]
    pub fn project(&self, g: &[f64], out: &mut [f64]) {
        out.copy_from_slice(g);
        for _ in 0..2 {
            let r = self.apply(out);
            self.subtract_transpose_solve(&r, out);
        }
    }

    /// `out = JᵀG⁻¹e = J⁺e`, the minimum-norm solution of `J x = e` (e zero below the task
    /// rows); false if it is not finite.
    #[inline]
    pub fn solve_min_norm(&self, e: &[f64; 6], out: &mut [f64]) -> bool {
        out.fill(0.0);
        self.subtract_transpose_solve(&e.map(|x| -x), out);
        out.iter().all(|x| x.is_finite())
    }
}

/// `(I − J⁺J)` on the task rows of J: from the factored Gram matrix when σ_min is well away
/// from zero, else from the rank-revealing SVD.
#[expect(
    clippy::large_enum_variant,
    reason = "the Gram variant is the hot path; boxing it would allocate every step"
)]
#[derive(Debug, Clone)]
pub enum NullspaceProjector<'a> {
    /// The Gram path ([`GramSolver::project`]).
    Gram(GramSolver<'a>),
    /// The SVD path ([`project_svd`]).
    Svd(Svd6),
}

impl<'a> NullspaceProjector<'a> {
    /// The projector for the first `rows` rows of the J with these columns, with no σ_min
    /// known: the Gram path when its factors certify σ_min ≥ [`FAST_SOLVE_SIGMA`], else the SVD.
    pub fn certified(columns: &'a [Column], rows: usize) -> Self {
        match GramSolver::for_rows(columns, rows, 0.0) {
            Some(g) if g.certifies_sigma_min(FAST_SOLVE_SIGMA) => Self::Gram(g),
            _ => Self::Svd(Svd6::new(&task_matrix(columns, rows))),
        }
    }

    /// `out = (I − J⁺J) g`.
    #[inline]
    pub fn project(&self, g: &[f64], out: &mut [f64]) {
        match self {
            Self::Gram(solver) => solver.project(g, out),
            Self::Svd(svd) => project_svd(svd, g, out),
        }
    }
}
