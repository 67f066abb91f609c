//! The minimum-norm point of the convex hull of a few vectors: the max-min ascent direction
//! at a kink of K = min_f ᶠσm (eq. 3). With the projected gradients `P∇(ᶠσm)` of the failures
//! that are (nearly) the worst, it is the direction that raises all of them at first order
//! (zero exactly at a Clarke-stationary point of K on the manifold). The stepper uses the
//! two-failure case ([`min_norm_segment`]), the manifold ascent up to five failures
//! ([`min_norm_hull`]).

use nalgebra::{DMatrix, DVector};

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The minimum-norm point of the segment [a, b], `a − t(a − b)` with
/// t = clamp(a·(a − b)/‖a − b‖², 0, 1), written to `out`; false (and `out` untouched) when
/// a = b.
pub fn min_norm_segment(a: &[f64], b: &[f64], out: &mut [f64]) -> bool {
    let m = a.len();
    let mut diff = [0.0; crate::model::robot::MAX_JOINTS];
    for c in 0..m {
        diff[c] = a[c] - b[c];
    }
    let dd = diff[..m].iter().map(|x| x * x).sum::<f64>();
    // Also false for a NaN dd: no combination is defined then.
    if dd.is_nan() || dd <= 0.0 {
        return false;
    }
    let t = (dot(a, &diff[..m]) / dd).clamp(0.0, 1.0);
    for c in 0..m {
        out[c] = a[c] - diff[c] * t;
    }
    true
}

/// The minimum-norm point of the convex hull of `g` (a few vectors of one length, at most
/// [`crate::model::robot::MAX_JOINTS`]): the segment formula for two, otherwise every support
/// is enumerated, solving the affine min-norm problem on each and keeping the feasible
/// (λ ≥ 0) one of least norm.
pub fn min_norm_hull(g: &[Vec<f64>]) -> Vec<f64> {
    match g {
        [] => Vec::new(),
        [only] => only.clone(),
        [a, b] => {
            let mut out = a.clone();
            min_norm_segment(a, b, &mut out);
            out
        }
        _ => enumerate_supports(g),
    }
}

fn enumerate_supports(g: &[Vec<f64>]) -> Vec<f64> {
    let k = g.len();
    let mut best: Option<(f64, Vec<f64>)> = None;
    for mask in 1_u32..(1 << k) {
        let idx: Vec<usize> = (0..k).filter(|i| mask & (1 << i) != 0).collect();
        let s = idx.len();
        let mut a = DMatrix::<f64>::zeros(s + 1, s + 1);
        let mut b = DVector::<f64>::zeros(s + 1);
        for (r, &i) in idx.iter().enumerate() {
            for (c, &j) in idx.iter().enumerate() {
                a[(r, c)] = dot(&g[i], &g[j]);
            }
            a[(r, s)] = 1.0;
            a[(s, r)] = 1.0;
        }
        b[s] = 1.0;
        let Some(x) = a.lu().solve(&b) else { continue };
        if (0..s).any(|r| x[r].is_nan() || x[r] < -1e-12) {
            continue;
        }
        let mut p = vec![0.0; g[0].len()];
        for (r, &i) in idx.iter().enumerate() {
            for (pj, gj) in p.iter_mut().zip(&g[i]) {
                *pj += x[r] * gj;
            }
        }
        let norm = dot(&p, &p);
        if best.as_ref().is_none_or(|(bn, _)| norm < *bn) {
            best = Some((norm, p));
        }
    }
    best.map_or_else(|| vec![0.0; g[0].len()], |(_, p)| p)
}

#[cfg(test)]
mod tests {
    use super::{enumerate_supports, min_norm_hull};

    #[test]
    fn the_segment_formula_agrees_with_the_support_enumeration() {
        for (a, b) in [
            ([1.0, 0.0, 0.5], [-1.0, 0.2, 0.5]),
            ([1.0, 1.0, 0.0], [3.0, 1.0, 0.0]),
            ([0.3, -2.0, 1.0], [0.1, 0.4, -0.7]),
        ] {
            let (a, b) = (a.to_vec(), b.to_vec());
            let closed = min_norm_hull(&[a.clone(), b.clone()]);
            let enumerated = enumerate_supports(&[a, b]);
            for (x, y) in closed.iter().zip(&enumerated) {
                assert!((x - y).abs() < 1e-14, "{closed:?} vs {enumerated:?}");
            }
        }
    }
}
