//! σave (eq. 6), the mean of the six singular values of J, without allocation: one Gram matrix
//! G = JJᵀ per Jacobian (`linalg::sym6`), eight of them side by side in SIMD lanes through the
//! kernel's own Householder tridiagonalisation (`linalg::tridiagonal`) and every eigenvalue
//! by implicit QL; σave = Σ √λ_i / 6 = tr(G^{1/2}) / 6. A lane's result does not depend on
//! what the other lanes hold, so a batch gives every Jacobian exactly its value alone.
//!
//! Like every Gram-matrix path (the nalgebra eigendecomposition it replaces in the design
//! search included), each λ_i is known to O(ε·tr G) absolutely, so a singular value σ_i
//! carries an error ≈ ε·tr G / (2σ_i): ≲ 1e-12 relative to σave unless J is within ~1e-4 (in
//! σ₆/σ₁) of a singularity, and ≈ √ε·‖J‖ at an exact one.

use super::chain::Column;
use crate::linalg::lanes::{F8, LANES};
use crate::linalg::sym6::gram;
use crate::linalg::tridiagonal::{Sym6x8, Tridiagonal};

/// Up to eight Jacobians whose σave are computed together (one per SIMD lane).
#[derive(Debug, Clone)]
pub struct SigmaAveLanes {
    grams: Sym6x8,
    len: usize,
}

impl Default for SigmaAveLanes {
    fn default() -> Self {
        Self::new()
    }
}

impl SigmaAveLanes {
    /// An empty batch (unused lanes hold the identity, which needs no QL sweep).
    pub fn new() -> Self {
        let mut grams = [[F8::splat(0.0); 6]; 6];
        for (i, row) in grams.iter_mut().enumerate() {
            row[i] = F8::splat(1.0);
        }
        Self { grams, len: 0 }
    }

    /// Jacobians pushed since the last [`Self::finish`].
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether no Jacobian is pushed.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Adds the 6×n Jacobian with `columns` (at most eight per batch).
    #[inline]
    pub fn push(&mut self, columns: &[Column]) {
        assert!(self.len < LANES, "at most eight Jacobians per batch");
        let g = gram(columns);
        for (row, grow) in self.grams.iter_mut().zip(&g) {
            for (x, v) in row.iter_mut().zip(grow) {
                x.0[self.len] = *v;
            }
        }
        self.len += 1;
    }

    /// σave of the Jacobians pushed, in order (entries past [`Self::len`] are 1, the identity's),
    /// and an empty batch again.
    #[inline]
    pub fn finish(&mut self) -> [f64; LANES] {
        let t = Tridiagonal::new(self.grams);
        let zero = F8::splat(0.0);
        let mut sum = zero;
        for l in t.eigenvalues() {
            sum += l.max(zero).sqrt();
        }
        *self = Self::new();
        (sum / F8::splat(6.0)).0
    }
}

/// σave of the 6×n Jacobian with `columns` (eq. 6): [`SigmaAveLanes`] with one lane used, so
/// it costs a whole batch (≈ 3.5× nalgebra's `symmetric_eigenvalues`); batch for speed.
#[inline]
pub fn sigma_ave_of(columns: &[Column]) -> f64 {
    let mut lanes = SigmaAveLanes::new();
    lanes.push(columns);
    lanes.finish()[0]
}
