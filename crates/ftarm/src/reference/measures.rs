//! Fault-tolerance measures of a 6×n Jacobian: fσm for every locked joint f (eqs. 2–3),
//! K = min_f fσm (eq. 3), the isotropy I = σ₆/σ₁ (eq. 7), σ_ave (eq. 6) and the bound of eq. 4.

use nalgebra::Vector6;

use crate::linalg::svd::Svd6;
use crate::reference::kinematics::Jacobian;

/// Task-space dimension m.
pub const TASK_DIM: usize = 6;

/// Two failures tie when their fσm differ by at most `TIE_RELATIVE`·K + [`TIE_ABSOLUTE`]:
/// ten times the fast kernel's agreement with the reference SVDs (1e-10 relative, 1e-12
/// absolute), so both paths name the same worst failure at a tie.
pub const TIE_RELATIVE: f64 = 1e-9;
/// The absolute part of the tie tolerance (see [`TIE_RELATIVE`]).
pub const TIE_ABSOLUTE: f64 = 1e-11;

/// F: the lowest f whose fσm ties with K = min_f fσm (within [`TIE_RELATIVE`]·K +
/// [`TIE_ABSOLUTE`]); 0 for an empty list. A NaN fσm never becomes the minimum.
pub fn worst_failure(sigma_fail: &[f64]) -> usize {
    let k = sigma_fail.iter().copied().fold(f64::INFINITY, f64::min);
    let tie = k + TIE_RELATIVE * k.abs() + TIE_ABSOLUTE;
    sigma_fail.iter().position(|&s| s <= tie).unwrap_or(0)
}

/// The scalar measures of one Jacobian.
#[derive(Debug, Clone, PartialEq)]
pub struct FaultMeasures {
    /// σ₁ ≥ … ≥ σ₆ of J (zeros pad the list when n < 6).
    pub singular_values: [f64; TASK_DIM],
    /// fσm: the smallest singular value of J without column f, for f = 1..n (index f−1).
    pub sigma_fail: Vec<f64>,
    /// K = min_f fσm (eq. 3).
    pub k: f64,
    /// F = argmin_f fσm, 0-based; a tie (within [`TIE_RELATIVE`]·K + [`TIE_ABSOLUTE`]) goes
    /// to the lowest index ([`worst_failure`]).
    pub worst: usize,
    /// I = σ₆/σ₁ (eq. 7); 0 for the zero matrix.
    pub isotropy: f64,
    /// σ_ave = (σ₁ + … + σ₆)/6 (eq. 6).
    pub sigma_ave: f64,
    /// Eq. 4's right-hand side σ·√((n−m)/n) with σ = σ₁ = ‖J‖₂ (the paper's "norm of the
    /// original Jacobian"); for an isotropic J every σ_i equals it. 0 when n ≤ m.
    pub bound: f64,
}

/// The measures with the singular vectors the gradients (eqs. 11, 17) need.
#[derive(Debug, Clone)]
pub struct FaultAnalysis {
    /// Scalar measures.
    pub measures: FaultMeasures,
    /// SVD of J.
    pub svd: Svd6,
    /// `(u₆, v₆)` of ᶠJ for the worst failure F, with v₆ expanded to n entries (0 at F).
    /// `None` when n ≤ 6 (then K ≡ 0).
    pub worst_vectors: Option<(Vector6<f64>, Vec<f64>)>,
}

/// The singular value decomposition of J with column `f` removed.
pub fn failure_svd(j: &Jacobian, f: usize) -> Svd6 {
    Svd6::new(&j.clone().remove_column(f))
}

/// `(u₆, v₆)` of ᶠJ with v₆ expanded to n entries (0 at f); `None` when ᶠJ has fewer than 6 columns.
pub fn failure_vectors(svd: &Svd6, f: usize) -> Option<(Vector6<f64>, Vec<f64>)> {
    if svd.sigma.len() < TASK_DIM {
        return None;
    }
    let v = svd.v.column(TASK_DIM - 1);
    let mut w = Vec::with_capacity(v.len() + 1);
    w.extend(v.iter().take(f));
    w.push(0.0);
    w.extend(v.iter().skip(f));
    Some((svd.u_col(TASK_DIM - 1), w))
}

/// Full analysis of a Jacobian (any 6×n, n ≥ 1).
pub fn analyze(j: &Jacobian) -> FaultAnalysis {
    let n = j.ncols();
    let svd = Svd6::new(j);
    let mut singular_values = [0.0; TASK_DIM];
    singular_values[..svd.sigma.len()].copy_from_slice(&svd.sigma);
    let failures: Vec<Svd6> = (0..n).map(|f| failure_svd(j, f)).collect();
    let sigma_fail: Vec<f64> = failures.iter().map(Svd6::sigma_min6).collect();
    let worst = worst_failure(&sigma_fail);
    let worst_svd = failures.into_iter().nth(worst);
    let k = if n == 0 {
        0.0
    } else {
        sigma_fail.iter().copied().fold(f64::INFINITY, f64::min)
    };
    let s1 = singular_values[0];
    let isotropy = if s1 > 0.0 {
        singular_values[TASK_DIM - 1] / s1
    } else {
        0.0
    };
    let sigma_ave = singular_values.iter().sum::<f64>() / TASK_DIM as f64;
    let bound = if n > TASK_DIM {
        s1 * ((n - TASK_DIM) as f64 / n as f64).sqrt()
    } else {
        0.0
    };
    let worst_vectors = worst_svd.as_ref().and_then(|s| failure_vectors(s, worst));
    FaultAnalysis {
        measures: FaultMeasures {
            singular_values,
            sigma_fail,
            k,
            worst,
            isotropy,
            sigma_ave,
            bound,
        },
        svd,
        worst_vectors,
    }
}
