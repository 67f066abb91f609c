//! Householder reduction of a symmetric 6×6 matrix (or eight, one per lane) to tridiagonal
//! form, `A = Q T Qᵀ`, keeping the four reflectors so that eigenvectors of T map back to A.

use super::lanes::{F8, LANES, Lane, M8, and, any, not};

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

/// Sweeps per eigenvalue at most: QL needs two or three; the cap only stops a non-finite
/// lane from spinning.
const MAX_SWEEPS: usize = 30;

impl Tridiagonal<F8> {
    /// Every eigenvalue of T (so of A), unordered, in every lane: the implicit QL iteration
    /// with Wilkinson's shift (EISPACK's `tql1`), deflating where |e_m| ≤ ε(|d_m| + |d_{m+1}|),
    /// run in all lanes together with masks: each lane gets exactly the operations `tql1`
    /// would do on it alone (its own block l..=m, its own restarts), so a lane's result does
    /// not depend on the others. Backward stable: each value is within O(ε‖T‖) of an exact
    /// eigenvalue.
    pub fn eigenvalues(&self) -> [F8; 6] {
        let zero = F8::splat(0.0);
        let eps = F8::splat(f64::EPSILON);
        let mut d = self.diag;
        let mut e = [
            self.off[0],
            self.off[1],
            self.off[2],
            self.off[3],
            self.off[4],
            zero,
        ];
        for l in 0..5 {
            for _ in 0..MAX_SWEEPS {
                // m per lane: the first negligible e at or after l (e[5] = 0 ends the search).
                let mut m = [5_usize; LANES];
                for k in (l..5).rev() {
                    let small = (eps * (d[k].abs() + d[k + 1].abs())).lt(e[k].abs());
                    for (mi, big) in m.iter_mut().zip(small) {
                        if !big {
                            *mi = k;
                        }
                    }
                }
                if m.iter().all(|&mi| mi == l) {
                    break;
                }
                ql_sweep(&mut d, &mut e, l, &m);
            }
        }
        d
    }
}

/// One implicit QL sweep with Wilkinson's shift on the block `l..=m[k]` of lane k of the
/// tridiagonal (d, e) (`e[m[k]]` negligible; lanes with m = l are left alone). Rotations are
/// computed as √(f² + g²): with |e_l| > ε(|d_l| + |d_{l+1}|) the shift term stays below 1/ε,
/// far from overflow. A zero rotation radius splits the block (EISPACK's restart): that lane
/// stops for this sweep.
#[inline(always)]
fn ql_sweep(d: &mut [F8; 6], e: &mut [F8; 6], l: usize, m: &[usize; LANES]) {
    let (zero, one, two) = (F8::splat(0.0), F8::splat(1.0), F8::splat(2.0));
    let mut dm = zero;
    for (k, &mk) in m.iter().enumerate() {
        dm.0[k] = d[mk].0[k];
    }
    let mut g = (d[l + 1] - d[l]) / (two * e[l]);
    let r = (g * g + one).sqrt();
    g = dm - d[l] + e[l] / (g + r.zip(g, f64::copysign));
    let (mut s, mut c, mut p) = (one, one, zero);
    let mut stopped = m.map(|mk| mk == l);
    for i in (l..5).rev() {
        let step: M8 = std::array::from_fn(|k| i < m[k] && !stopped[k]);
        if !any(&step) {
            continue;
        }
        let f = s * e[i];
        let b = c * e[i];
        let r = (f * f + g * g).sqrt();
        e[i + 1] = F8::select(step, r, e[i + 1]);
        let split: M8 = std::array::from_fn(|k| step[k] && r.0[k] == 0.0);
        if any(&split) {
            for k in (0..LANES).filter(|&k| split[k]) {
                d[i + 1].0[k] -= p.0[k];
                e[m[k]].0[k] = 0.0;
                stopped[k] = true;
            }
        }
        let go = and(step, not(split));
        let sn = f / r;
        let cn = g / r;
        let gn = d[i + 1] - p;
        let rn = (d[i] - gn) * sn + two * cn * b;
        let pn = sn * rn;
        d[i + 1] = F8::select(go, gn + pn, d[i + 1]);
        g = F8::select(go, cn * rn - b, g);
        s = F8::select(go, sn, s);
        c = F8::select(go, cn, c);
        p = F8::select(go, pn, p);
    }
    for k in (0..LANES).filter(|&k| !stopped[k]) {
        d[l].0[k] -= p.0[k];
        e[l].0[k] = g.0[k];
        e[m[k]].0[k] = 0.0;
    }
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
