//! Thin SVD of a 6×c matrix by one-sided Jacobi (Hestenes) rotations, σ descending.
//!
//! One-sided Jacobi orthogonalises the rows of A (the columns of Aᵀ) with plane rotations
//! until every pair is orthogonal to machine precision. It is accurate to a few ulps relative
//! to each σ_i for well-scaled matrices and, unlike nalgebra 0.35's Golub–Kahan SVD with
//! singular vectors, it does not lose accuracy when singular values repeat (the isotropic
//! Jacobians of eq. 4 have six equal σ; nalgebra returned σ off by 10⁻² there).

use nalgebra::{DMatrix, Dyn, Matrix6, OMatrix, U6, Vector6};

/// Thin SVD `A = U Σ Vᵀ` of a 6×c matrix, r = min(6, c) singular triplets, σ descending.
#[derive(Debug, Clone)]
pub struct Svd6 {
    /// Singular values, descending, length r.
    pub sigma: Vec<f64>,
    /// Left singular vectors as columns (6×r).
    pub u: OMatrix<f64, U6, Dyn>,
    /// Right singular vectors as columns (c×r), orthonormal; for σ_i at rounding level the
    /// vector is completed to an orthonormal set.
    pub v: DMatrix<f64>,
}

/// Most Jacobi sweeps (convergence is quadratic; 6×7 matrices need about 6).
const MAX_SWEEPS: usize = 60;

impl Svd6 {
    /// Decomposes `a`.
    pub fn new(a: &OMatrix<f64, U6, Dyn>) -> Self {
        let c = a.ncols();
        let r = c.min(6);
        // rows[i] is row i of A; rotations act on pairs of rows and accumulate in W.
        let mut rows: Vec<Vec<f64>> = (0..6).map(|i| a.row(i).iter().copied().collect()).collect();
        let mut w = Matrix6::<f64>::identity();
        for _ in 0..MAX_SWEEPS {
            let mut rotated = false;
            for p in 0..6 {
                for q in p + 1..6 {
                    let (alpha, beta, gamma) = rows[p]
                        .iter()
                        .zip(&rows[q])
                        .fold((0.0, 0.0, 0.0), |(a, b, g), (x, y)| {
                            (a + x * x, b + y * y, g + x * y)
                        });
                    if gamma == 0.0 || gamma.abs() <= f64::EPSILON * (alpha * beta).sqrt() {
                        continue;
                    }
                    rotated = true;
                    let zeta = (beta - alpha) / (2.0 * gamma);
                    let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                    let cs = 1.0 / (1.0 + t * t).sqrt();
                    let sn = cs * t;
                    let (lo, hi) = rows.split_at_mut(q);
                    for (x, y) in lo[p].iter_mut().zip(hi[0].iter_mut()) {
                        let (xp, yq) = (*x, *y);
                        *x = cs * xp - sn * yq;
                        *y = sn * xp + cs * yq;
                    }
                    for k in 0..6 {
                        let (xp, yq) = (w[(k, p)], w[(k, q)]);
                        w[(k, p)] = cs * xp - sn * yq;
                        w[(k, q)] = sn * xp + cs * yq;
                    }
                }
            }
            if !rotated {
                break;
            }
        }
        let norms: Vec<f64> = rows
            .iter()
            .map(|x| x.iter().map(|v| v * v).sum::<f64>().sqrt())
            .collect();
        let mut order: Vec<usize> = (0..6).collect();
        order.sort_by(|&x, &y| norms[y].total_cmp(&norms[x]));
        order.truncate(r);
        let sigma: Vec<f64> = order.iter().map(|&i| norms[i]).collect();
        let mut u = OMatrix::<f64, U6, Dyn>::zeros(r);
        let mut v = DMatrix::zeros(c, r);
        let negligible = sigma.first().copied().unwrap_or(0.0) * f64::EPSILON * 8.0 * c as f64;
        let mut complete = Vec::new();
        for (dst, &src) in order.iter().enumerate() {
            u.set_column(dst, &w.column(src));
            if norms[src] > negligible && norms[src] > 0.0 {
                for k in 0..c {
                    v[(k, dst)] = rows[src][k] / norms[src];
                }
            } else {
                complete.push(dst);
            }
        }
        for dst in complete {
            orthonormal_completion(&mut v, dst);
        }
        Self { sigma, u, v }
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

/// Fills column `dst` of `v` with a unit vector orthogonal to its other nonzero columns
/// (Gram–Schmidt on the canonical basis, twice for stability).
fn orthonormal_completion(v: &mut DMatrix<f64>, dst: usize) {
    let c = v.nrows();
    let mut best = DMatrix::<f64>::zeros(c, 1);
    let mut best_norm = 0.0;
    for e in 0..c {
        let mut x = DMatrix::<f64>::zeros(c, 1);
        x[e] = 1.0;
        for _ in 0..2 {
            for j in 0..v.ncols() {
                if j != dst {
                    let col = v.column(j);
                    let d = col.dot(&x.column(0));
                    x.column_mut(0).axpy(-d, &col, 1.0);
                }
            }
        }
        let nrm = x.norm();
        if nrm > best_norm {
            best_norm = nrm;
            best = x;
        }
    }
    if best_norm > 0.0 {
        v.set_column(dst, &(best.column(0) / best_norm));
    }
}
