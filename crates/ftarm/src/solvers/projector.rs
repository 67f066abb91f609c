//! The nullspace projection `(I − J⁺J) g` of eq. 8 and the minimum-norm solve `J⁺e` of the
//! Newton pose correction for a 6×m Jacobian J, on the stack.
//!
//! - [`project_svd`] is the reference: it removes from g its components along the right
//!   singular vectors of J whose σ is above 1e-12·σ₁ (rank-revealing, valid at any rank).
//! - [`GramSolver`] factors the Gram matrix G = JJᵀ (6×6, one LDLᵀ) once and then gives
//!   `(I − JᵀG⁻¹J) g` and `JᵀG⁻¹e` in O(6m) each. For a J of full row rank these are exactly
//!   the same operators; numerically, squaring J costs a relative error of O(ε·κ(J)²) in one
//!   solve, so [`GramSolver::project`] applies the projection twice (the second pass removes
//!   what the first left in the row space, like re-orthogonalisation), which brings the
//!   error down to O(ε·κ(J)). Callers use it only where σ₆(J) is well away from zero (the
//!   stepper: σ₆ ≥ [`crate::stepper::FAST_SOLVE_SIGMA`]) and fall back to the SVD otherwise.

use crate::kernel::chain::Column;
use crate::linalg::ldlt::Ldlt;
use crate::linalg::svd::Svd6;
use crate::linalg::sym6::gram;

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

/// A 6×m J (its columns) with G = JJᵀ factored: nullspace projection and minimum-norm solves.
#[derive(Debug, Clone, Copy)]
pub struct GramSolver<'a> {
    columns: &'a [Column],
    ldlt: Ldlt,
}

impl<'a> GramSolver<'a> {
    /// Factors JJᵀ for the J with these columns; `None` unless it is numerically positive
    /// definite (J of full row rank).
    #[inline]
    pub fn new(columns: &'a [Column]) -> Option<Self> {
        let ldlt = Ldlt::new(&gram(columns))?;
        Some(Self { columns, ldlt })
    }

    /// As [`Self::new`] with `ldlt` already factoring JJᵀ for these columns (the stepper
    /// reuses the kernel analysis's factors, [`crate::kernel::AscentAnalysis::gram`]).
    #[inline]
    pub fn with_factors(columns: &'a [Column], ldlt: Ldlt) -> Self {
        Self { columns, ldlt }
    }

    /// `J x` for `x` of length m.
    #[inline(always)]
    fn apply(&self, x: &[f64]) -> [f64; 6] {
        let mut r = [0.0; 6];
        for (c, &xk) in self.columns.iter().zip(x) {
            for (ri, ci) in r.iter_mut().zip(c) {
                *ri += ci * xk;
            }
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

    /// `out = JᵀG⁻¹e = J⁺e`, the minimum-norm solution of `J x = e`; false if it is not finite.
    #[inline]
    pub fn solve_min_norm(&self, e: &[f64; 6], out: &mut [f64]) -> bool {
        out.fill(0.0);
        self.subtract_transpose_solve(&e.map(|x| -x), out);
        out.iter().all(|x| x.is_finite())
    }
}
