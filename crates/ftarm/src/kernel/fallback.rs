//! The exact path: a full f64 SVD ([`crate::linalg::svd::Svd6`], the reference of
//! [`crate::reference::measures::analyze`]) of J or ᶠJ, used where the Gram-matrix path cannot certify
//! its accuracy (see the [module docs](super)).

use nalgebra::{Dyn, OMatrix, U6};

use super::chain::Column;
use crate::linalg::svd::Svd6;
use crate::model::robot::MAX_JOINTS;

/// SVD of the 6×c matrix of `columns` without column `skip` (`None`: all columns).
pub fn svd_without(columns: &[Column], skip: Option<usize>) -> Svd6 {
    let kept: Vec<&Column> = columns
        .iter()
        .enumerate()
        .filter(|&(k, _)| Some(k) != skip)
        .map(|(_, c)| c)
        .collect();
    let m = OMatrix::<f64, U6, Dyn>::from_fn(kept.len(), |r, c| kept[c][r]);
    Svd6::new(&m)
}

/// `(σ_i, u_i, v_i)` of `svd` for index `i`, v expanded to n = `columns.len()` entries with 0 at
/// `skip`; `None` when the SVD has fewer than `i + 1` triplets.
pub fn triplet(
    svd: &Svd6,
    i: usize,
    n: usize,
    skip: Option<usize>,
) -> Option<(f64, [f64; 6], [f64; MAX_JOINTS])> {
    if svd.sigma.len() <= i {
        return None;
    }
    let mut u = [0.0; 6];
    for (r, x) in u.iter_mut().enumerate() {
        *x = svd.u[(r, i)];
    }
    let mut v = [0.0; MAX_JOINTS];
    let mut src = 0;
    for (k, x) in v.iter_mut().enumerate().take(n) {
        if Some(k) == skip {
            continue;
        }
        *x = svd.v[(src, i)];
        src += 1;
    }
    Some((svd.sigma[i], u, v))
}
