//! Householder reduction of a symmetric 6×6 matrix (or eight, one per lane) to tridiagonal
//! form, `A = Q T Qᵀ`, keeping the four reflectors so that eigenvectors of T map back to A.

use super::lanes::{F8, Lane};

/// A symmetric 6×6 matrix per lane, stored in full.
pub type Sym6x8 = [[F8; 6]; 6];

/// `T = Qᵀ A Q` (symmetric tridiagonal) and `Q = H₀H₁H₂H₃`, `H_k = I − β_k v_k v_kᵀ`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Tridiagonal<L = F8> {
    /// Diagonal of T.
    pub diag: [L; 6],
    /// Off-diagonal of T, `e_k = T[k+1][k]`.
    pub off: [L; 5],
    /// Squared off-diagonal, `e_k²`.
    pub off2: [L; 5],
    vectors: [[L; 6]; 4],
    betas: [L; 4],
}

impl<L: Lane> Tridiagonal<L> {
    /// Reduces `a` (backward stable: T is exactly similar to a + E with ‖E‖ = O(ε‖a‖)).
    #[inline(always)]
    pub fn new(mut a: [[L; 6]; 6]) -> Self {
        let zero = L::splat(0.0);
        let mut off = [zero; 5];
        let mut vectors = [[zero; 6]; 4];
        let mut betas = [zero; 4];
        for k in 0..4 {
            let x0 = a[k + 1][k];
            let mut tail = zero;
            for row in &a[k + 2..6] {
                tail += row[k] * row[k];
            }
            let reflect = zero.less(tail);
            let norm = (x0 * x0 + tail).sqrt();
            let alpha = L::reflector_alpha(norm, x0);
            let mut v = [zero; 6];
            v[k + 1] = x0 - alpha;
            for i in k + 2..6 {
                v[i] = a[i][k];
            }
            let beta = L::choose(reflect, L::splat(2.0) / (v[k + 1] * v[k + 1] + tail), zero);
            off[k] = L::choose(reflect, alpha, x0);
            // p = β A v, w = p − (β/2)(vᵀp) v, A ← A − v wᵀ − w vᵀ on the trailing block.
            let mut p = [zero; 6];
            let mut vp = zero;
            for i in k + 1..6 {
                let mut s = zero;
                for j in k + 1..6 {
                    s += a[i][j] * v[j];
                }
                p[i] = beta * s;
                vp += v[i] * p[i];
            }
            let half = L::splat(0.5) * beta * vp;
            let mut w = [zero; 6];
            for i in k + 1..6 {
                w[i] = p[i] - half * v[i];
            }
            for i in k + 1..6 {
                for j in i..6 {
                    a[i][j] -= v[i] * w[j] + w[i] * v[j];
                    a[j][i] = a[i][j];
                }
            }
            vectors[k] = v;
            betas[k] = beta;
        }
        off[4] = a[5][4];
        let mut diag = [zero; 6];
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

    /// `Q x`: maps eigenvectors of T to eigenvectors of A.
    #[inline(always)]
    pub fn back_transform(&self, x: &[L; 6]) -> [L; 6] {
        let mut y = *x;
        for k in (0..4).rev() {
            let v = &self.vectors[k];
            let mut dot = L::splat(0.0);
            for i in k + 1..6 {
                dot += v[i] * y[i];
            }
            let c = self.betas[k] * dot;
            for i in k + 1..6 {
                y[i] -= c * v[i];
            }
        }
        y
    }
}

impl<L: Lane + std::ops::Neg<Output = L>> Tridiagonal<L> {
    /// The reduction of −A from that of A: −T with the same Q (a Householder reduction of −A
    /// produces exactly this, every step being odd in A), so the largest eigenpair of A is
    /// the smallest of the result.
    #[must_use]
    pub fn negated(&self) -> Self {
        Self {
            diag: self.diag.map(|x| -x),
            off: self.off.map(|x| -x),
            ..*self
        }
    }
}

impl Tridiagonal<f64> {
    /// Every eigenvalue of T (so of A), unordered: the implicit QL iteration with Wilkinson's
    /// shift (EISPACK's `tql1`), deflating where |e_m| ≤ ε(|d_m| + |d_{m+1}|). Backward stable:
    /// each value is within O(ε‖T‖) of an exact eigenvalue.
    pub fn eigenvalues(&self) -> [f64; 6] {
        let mut d = self.diag;
        let mut e = [
            self.off[0],
            self.off[1],
            self.off[2],
            self.off[3],
            self.off[4],
            0.0,
        ];
        for l in 0..6 {
            // 30 sweeps per eigenvalue is far above what QL needs (2–3); the cap only stops a
            // non-finite input from spinning.
            for _ in 0..30 {
                let mut m = l;
                while m < 5 && e[m].abs() > f64::EPSILON * (d[m].abs() + d[m + 1].abs()) {
                    m += 1;
                }
                if m == l {
                    break;
                }
                ql_sweep(&mut d, &mut e, l, m);
            }
        }
        d
    }
}

/// One implicit QL sweep with Wilkinson's shift on the unreduced block `l..=m` of the
/// tridiagonal (d, e) (`e[m]` is negligible). Rotations are computed as √(f² + g²): with
/// |e_l| > ε·(|d_l| + |d_{l+1}|) the shift term stays below 1/ε, far from overflow.
#[inline(always)]
fn ql_sweep(d: &mut [f64; 6], e: &mut [f64; 6], l: usize, m: usize) {
    let mut g = (d[l + 1] - d[l]) / (2.0 * e[l]);
    let r = (g * g + 1.0).sqrt();
    g = d[m] - d[l] + e[l] / (g + r.copysign(g));
    let (mut s, mut c, mut p) = (1.0_f64, 1.0_f64, 0.0_f64);
    for i in (l..m).rev() {
        let f = s * e[i];
        let b = c * e[i];
        let r = (f * f + g * g).sqrt();
        e[i + 1] = r;
        if r == 0.0 {
            // The block splits at i + 1: recover and let the caller deflate.
            d[i + 1] -= p;
            e[m] = 0.0;
            return;
        }
        s = f / r;
        c = g / r;
        g = d[i + 1] - p;
        let r = (d[i] - g) * s + 2.0 * c * b;
        p = s * r;
        d[i + 1] = g + p;
        g = c * r - b;
    }
    d[l] -= p;
    e[l] = g;
    e[m] = 0.0;
}

impl Tridiagonal<F8> {
    /// Lane `l` as a single tridiagonal with its own Q.
    pub fn lane(&self, l: usize) -> Tridiagonal<f64> {
        Tridiagonal {
            diag: self.diag.map(|x| x.0[l]),
            off: self.off.map(|x| x.0[l]),
            off2: self.off2.map(|x| x.0[l]),
            vectors: self.vectors.map(|v| v.map(|x| x.0[l])),
            betas: self.betas.map(|x| x.0[l]),
        }
    }
}
