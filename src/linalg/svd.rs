//! Thin SVD of a 6×c matrix with singular values in descending order.

use nalgebra::{DMatrix, Dyn, OMatrix, U6, Vector6};

/// Thin SVD `A = U Σ Vᵀ` of a 6×c matrix, r = min(6, c) singular triplets, σ descending.
#[derive(Debug, Clone)]
pub struct Svd6 {
    /// Singular values, descending, length r.
    pub sigma: Vec<f64>,
    /// Left singular vectors as columns (6×r).
    pub u: OMatrix<f64, U6, Dyn>,
    /// Right singular vectors as columns (c×r).
    pub v: DMatrix<f64>,
}

impl Svd6 {
    /// Decomposes `a` (f64, Golub–Kahan via nalgebra, sorted descending).
    pub fn new(a: &OMatrix<f64, U6, Dyn>) -> Self {
        let c = a.ncols();
        let r = c.min(6);
        let svd = a.clone().svd(true, true);
        let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
            // nalgebra always returns U and Vᵀ when asked; keep a safe fallback anyway.
            return Self {
                sigma: vec![0.0; r],
                u: OMatrix::<f64, U6, Dyn>::zeros(r),
                v: DMatrix::zeros(c, r),
            };
        };
        let mut order: Vec<usize> = (0..r).collect();
        order.sort_by(|&x, &y| svd.singular_values[y].total_cmp(&svd.singular_values[x]));
        let sigma = order.iter().map(|&i| svd.singular_values[i]).collect();
        let mut uu = OMatrix::<f64, U6, Dyn>::zeros(r);
        let mut vv = DMatrix::zeros(c, r);
        for (dst, &src) in order.iter().enumerate() {
            uu.set_column(dst, &u.column(src));
            vv.set_column(dst, &v_t.row(src).transpose());
        }
        Self {
            sigma,
            u: uu,
            v: vv,
        }
    }

    /// Left singular vector `i` (0-based).
    pub fn u_col(&self, i: usize) -> Vector6<f64> {
        self.u.column(i).into_owned()
    }

    /// Smallest of the six task-space singular values: σ₆, or 0 when c < 6.
    pub fn sigma_min6(&self) -> f64 {
        if self.sigma.len() < 6 {
            0.0
        } else {
            self.sigma[5]
        }
    }
}
