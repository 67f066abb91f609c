//! Symmetric 6×6 matrices: the Gram matrix G = J Jᵀ and its rank-1 downdates
//! ᶠJ ᶠJᵀ = G − j_f j_fᵀ (the failure Jacobians of eq. 2 without forming them).

use super::Column;
use super::lanes::{F8, LANES};
use super::tridiagonal::Sym6x8;

/// A symmetric 6×6 matrix stored in full (both triangles kept equal).
pub type Sym6 = [[f64; 6]; 6];

/// G = Σ_k j_k j_kᵀ over `columns`.
#[inline]
pub fn gram(columns: &[Column]) -> Sym6 {
    let mut g = [[0.0; 6]; 6];
    for c in columns {
        for r in 0..6 {
            for s in r..6 {
                g[r][s] += c[r] * c[s];
            }
        }
    }
    mirror(&mut g);
    g
}

/// Copies the upper triangle into the lower one.
#[inline(always)]
#[expect(
    clippy::needless_range_loop,
    reason = "a transpose reads a[s][r] while writing a[r][s]"
)]
pub fn mirror(a: &mut Sym6) {
    for r in 0..6 {
        for s in 0..r {
            a[r][s] = a[s][r];
        }
    }
}

/// `G − j jᵀ − shift·I`: the Gram matrix of ᶠJ (eq. 2) for `j = j_f`, shifted.
#[inline(always)]
pub fn downdate(g: &Sym6, j: &Column, shift: f64) -> Sym6 {
    let mut a = *g;
    for (r, row) in a.iter_mut().enumerate() {
        for (x, js) in row.iter_mut().zip(j) {
            *x -= j[r] * js;
        }
        row[r] -= shift;
    }
    a
}

/// `G − shift·I`.
#[inline(always)]
pub fn shifted(g: &Sym6, shift: f64) -> Sym6 {
    let mut a = *g;
    for (i, row) in a.iter_mut().enumerate() {
        row[i] -= shift;
    }
    a
}

/// The trace: Σ σ_i² = ‖J‖_F², the scale against which Gram-matrix round-off is measured.
#[inline(always)]
pub fn trace(a: &Sym6) -> f64 {
    (0..6).map(|i| a[i][i]).sum()
}

/// `G − j_l j_lᵀ` in lane l for the columns `js` (lanes without a column hold G itself),
/// built directly in lane-major (SoA) form.
#[inline(always)]
pub fn downdate_lanes(g: &Sym6, js: &[Column]) -> Sym6x8 {
    debug_assert!(js.len() <= LANES, "at most eight columns");
    let mut col = [F8::splat(0.0); 6];
    for (l, j) in js.iter().enumerate() {
        for r in 0..6 {
            col[r].0[l] = j[r];
        }
    }
    let mut a = [[F8::splat(0.0); 6]; 6];
    for r in 0..6 {
        for s in r..6 {
            a[r][s] = F8::splat(g[r][s]) - col[r] * col[s];
            a[s][r] = a[r][s];
        }
    }
    a
}
