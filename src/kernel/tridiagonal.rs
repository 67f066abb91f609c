//! Householder reduction of a symmetric 6×6 matrix to tridiagonal form, `A = Q T Qᵀ`, keeping
//! the four reflectors so that eigenvectors of T can be mapped back to eigenvectors of A.

use super::sym6::Sym6;

/// `T = Qᵀ A Q` (symmetric tridiagonal) and `Q = H₀H₁H₂H₃`, `H_k = I − β_k v_k v_kᵀ`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tridiagonal {
    /// Diagonal of T.
    pub diag: [f64; 6],
    /// Off-diagonal of T, `e_k = T[k+1][k]`.
    pub off: [f64; 5],
    /// Squared off-diagonal, `e_k²`.
    pub off2: [f64; 5],
    vectors: [[f64; 6]; 4],
    betas: [f64; 4],
}

impl Tridiagonal {
    /// Reduces `a` (backward stable: T is exactly similar to a + E with ‖E‖ = O(ε‖a‖)).
    #[inline]
    pub fn new(a: &Sym6) -> Self {
        let mut a = *a;
        let mut off = [0.0; 5];
        let mut vectors = [[0.0; 6]; 4];
        let mut betas = [0.0; 4];
        for k in 0..4 {
            let x0 = a[k + 1][k];
            let mut tail = 0.0;
            for row in &a[k + 2..6] {
                tail += row[k] * row[k];
            }
            if tail == 0.0 {
                off[k] = x0;
                continue;
            }
            let norm = (x0 * x0 + tail).sqrt();
            let alpha = if x0 >= 0.0 { -norm } else { norm };
            let mut v = [0.0; 6];
            v[k + 1] = x0 - alpha;
            for i in k + 2..6 {
                v[i] = a[i][k];
            }
            let beta = 2.0 / (v[k + 1] * v[k + 1] + tail);
            off[k] = alpha;
            // p = β A v, w = p − (β/2)(vᵀp) v, A ← A − v wᵀ − w vᵀ on the trailing block.
            let mut p = [0.0; 6];
            let mut vp = 0.0;
            for i in k + 1..6 {
                let mut s = 0.0;
                for j in k + 1..6 {
                    s += a[i][j] * v[j];
                }
                p[i] = beta * s;
                vp += v[i] * p[i];
            }
            let half = 0.5 * beta * vp;
            let mut w = [0.0; 6];
            for i in k + 1..6 {
                w[i] = p[i] - half * v[i];
            }
            for i in k + 1..6 {
                for j in k + 1..6 {
                    a[i][j] -= v[i] * w[j] + w[i] * v[j];
                }
            }
            vectors[k] = v;
            betas[k] = beta;
        }
        off[4] = a[5][4];
        let mut diag = [0.0; 6];
        for (i, d) in diag.iter_mut().enumerate() {
            *d = a[i][i];
        }
        Self {
            diag,
            off2: off.map(|e| e * e),
            off,
            vectors,
            betas,
        }
    }

    /// −T with the same Q (for the largest eigenvalue via the smallest of −T).
    #[must_use]
    pub fn negated(&self) -> Self {
        Self {
            diag: self.diag.map(|d| -d),
            off: self.off.map(|e| -e),
            ..*self
        }
    }

    /// `Q x`: maps an eigenvector of T to one of A.
    #[inline]
    pub fn back_transform(&self, x: &[f64; 6]) -> [f64; 6] {
        let mut y = *x;
        for k in (0..4).rev() {
            let v = &self.vectors[k];
            let dot: f64 = v.iter().zip(&y).map(|(a, b)| a * b).sum();
            let c = self.betas[k] * dot;
            for (yi, vi) in y.iter_mut().zip(v) {
                *yi -= c * vi;
            }
        }
        y
    }
}
