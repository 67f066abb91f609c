//! Positive-definiteness of a symmetric 6×6 matrix by an LDLᵀ factorisation (Cholesky without
//! square roots): A ≻ 0 exactly when every pivot d_j is positive (Sylvester's criterion); the
//! factors also give quadratic forms jᵀA⁻¹j.

use super::sym6::Sym6;

/// An LDLᵀ factorisation of a positive definite 6×6 matrix, for quadratic forms `jᵀA⁻¹j`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ldlt {
    /// `w[i][k] = L_ik · d_k` for k < i.
    w: [[f64; 6]; 6],
    /// `1 / d_k`.
    inv: [f64; 6],
}

impl Ldlt {
    /// Factors `a`; `None` unless every pivot is positive.
    #[inline]
    pub fn new(a: &Sym6) -> Option<Self> {
        let mut w = [[0.0; 6]; 6];
        let mut inv = [0.0; 6];
        for j in 0..6 {
            let mut d = a[j][j];
            for k in 0..j {
                d -= w[j][k] * w[j][k] * inv[k];
            }
            if d.is_nan() || d <= 0.0 {
                return None;
            }
            inv[j] = 1.0 / d;
            for i in j + 1..6 {
                let mut s = a[i][j];
                for k in 0..j {
                    s -= w[i][k] * w[j][k] * inv[k];
                }
                w[i][j] = s;
            }
        }
        Some(Self { w, inv })
    }

    /// `A⁻¹ b`.
    #[inline]
    pub fn solve(&self, b: &[f64; 6]) -> [f64; 6] {
        let mut y = [0.0; 6];
        for i in 0..6 {
            let mut s = b[i];
            for ((w, inv), yk) in self.w[i][..i].iter().zip(&self.inv[..i]).zip(&y[..i]) {
                s -= w * inv * yk;
            }
            y[i] = s;
        }
        let mut x = [0.0; 6];
        for i in (0..6).rev() {
            let mut s = y[i] * self.inv[i];
            for (row, xk) in self.w[i + 1..].iter().zip(&x[i + 1..]) {
                s -= row[i] * self.inv[i] * xk;
            }
            x[i] = s;
        }
        x
    }

    /// tr A⁻¹ = Σ 1/λ_i, so 1/tr A⁻¹ ≤ λ_min(A).
    #[inline]
    pub fn trace_inverse(&self) -> f64 {
        // e_iᵀA⁻¹e_i = ‖D^{-1/2}L⁻¹e_i‖²: forward substitutions only.
        (0..6)
            .map(|i| {
                let mut e = [0.0; 6];
                e[i] = 1.0;
                self.quadratic_inverse(&e)
            })
            .sum()
    }

    /// `jᵀ A⁻¹ j = ‖D^{-1/2} L⁻¹ j‖²`.
    #[inline]
    pub fn quadratic_inverse(&self, j: &[f64; 6]) -> f64 {
        let mut y = [0.0; 6];
        let mut q = 0.0;
        for i in 0..6 {
            let mut s = j[i];
            for ((w, inv), yk) in self.w[i][..i].iter().zip(&self.inv[..i]).zip(&y[..i]) {
                s -= w * inv * yk;
            }
            y[i] = s;
            q += s * s * self.inv[i];
        }
        q
    }
}
