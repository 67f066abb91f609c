//! Arms side by side: the distribution of K (eq. 3) over uniform random configurations, which
//! joint's failure sets it, whether K is structurally zero (and why), the best K that a short
//! [`super::optimize`] run or the max-min ascent from the best sample finds, σave (eq. 6) and
//! the reach.
//!
//! Each arm is sampled at N configurations uniform inside its joint limits (unlimited joints in
//! [−π, π)), sample i drawn from its own generator seeded by (seed, i) ([`super::rng_for`]), and
//! measured on the reference SVD path ([`crate::reference::measures::analyze`]); results are
//! reduced in index order, so a comparison is identical for any number of threads. K, σ and σave
//! are in the units the arm's length scale L gives them ([`crate::model::length_scale`]): give
//! every arm the same L, or `auto`, to compare arms of different sizes.
//!
//! # Structural zeros
//!
//! K is *structurally zero* when fσm ≤ [`STRUCTURAL_RELATIVE`]·σ₁ for some failure at every
//! sample (σ₁ = ‖J‖₂ at that sample). The SVD computes a zero singular value of a 6×6 matrix to
//! ≈ 6ε·σ₁ ≈ 1e-15·σ₁, so the threshold 1e-10·σ₁ leaves five orders of margin for round-off,
//! while a genuinely positive K lies below it at a uniform random configuration with
//! probability far below 1/N. `structural_joint` is the lowest joint whose failure alone gives
//! such a K at every sample. The reason is computed from the geometry at the first sample:
//! the left null vector (u_l, u_a) of ᶠJ is a wrench (force u_l at the tool, moment u_a) that
//! does no work on any remaining joint; when it is a pure force (u_l·u_a = 0) its line meets
//! every remaining axis. When the axes before the failed joint meet at one point S (the
//! shoulder centre) and those after it at W (the wrist centre), that line is SW: an S-R-S arm
//! whose elbow locks cannot move along its shoulder–wrist line.

mod job;

pub use job::{BLOCK, CompareJob};

use std::fmt::Write as _;

use serde::{Deserialize, Serialize};

use crate::analysis::optimize::{Candidate, OptimizeConfig, optimize};
use crate::analysis::{
    AnalysisError, Arm, Control, MAX_IK_STARTS, at_least, in_range, par_map, rng_for,
};
use crate::error::Error;
use crate::model::length_scale::auto_length_scale;
use crate::model::robot::Robot;
use crate::reference::kinematics::Kinematics;
use crate::reference::measures::{TASK_DIM, analyze, failure_svd};
use crate::solvers::manifold::{AscentOptions, ascend_k};
use crate::solvers::sampling::uniform_config;

/// fσm ≤ this · σ₁ counts as zero to machine precision (see the module docs).
pub const STRUCTURAL_RELATIVE: f64 = 1e-10;
/// Axes meet at one point when every one passes within this · (the arm's `auto` length plus
/// its base offset) of the point, and a wrench is a pure force when |u_l·u_a| ≤ this · |u_l|·|u_a|.
pub const GEOMETRY_TOLERANCE: f64 = 1e-8;
/// The random stream of the samples ([`super::rng_for`]).
const SAMPLE_STREAM: u64 = 0xC0A7;
/// Most configurations per arm.
pub const MAX_CONFIGS: usize = 10_000_000;

/// Parameters of [`compare`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompareConfig {
    /// Configurations N per arm.
    pub configs: usize,
    /// γ: `fraction_above` counts K > γ.
    pub gamma: f64,
    /// Seed of the samples and of the optimize starts.
    pub seed: u64,
    /// Starts of the short optimize run that gives `best_k`.
    pub starts: usize,
}

impl Default for CompareConfig {
    fn default() -> Self {
        Self {
            configs: 2000,
            gamma: 0.2,
            seed: 1,
            starts: 16,
        }
    }
}

impl CompareConfig {
    /// Checks: 2 ≤ configs ≤ [`MAX_CONFIGS`], finite γ ≥ 0, 1 to [`MAX_IK_STARTS`] starts.
    pub fn check(&self) -> Result<(), Error> {
        at_least("configs", self.configs, 2)?;
        if self.configs > MAX_CONFIGS {
            return Err(Error::invalid(
                "configs",
                format!("at most {MAX_CONFIGS}, got {}", self.configs),
            ));
        }
        if !self.gamma.is_finite() {
            return Err(Error::invalid("gamma", "must be a finite number"));
        }
        if self.gamma < 0.0 {
            return Err(Error::invalid("gamma", "must be ≥ 0"));
        }
        in_range("starts", self.starts, 1, MAX_IK_STARTS)
    }
}

/// One arm's row of the comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ArmComparison {
    /// The robot's name.
    pub name: String,
    /// Number of joints n.
    pub dof: usize,
    /// L, metres: K, σave and `best_k` are in its units.
    pub length_scale: f64,
    /// Configurations sampled.
    pub configs: usize,
    /// Smallest K sampled.
    pub k_min: f64,
    /// 25th percentile of K (linear interpolation between order statistics).
    pub k_p25: f64,
    /// Median of K.
    pub k_median: f64,
    /// 75th percentile of K.
    pub k_p75: f64,
    /// 90th percentile of K.
    pub k_p90: f64,
    /// 99th percentile of K.
    pub k_p99: f64,
    /// Largest K sampled.
    pub k_max: f64,
    /// Fraction of the samples with K > γ.
    pub fraction_above: f64,
    /// γ.
    pub gamma: f64,
    /// For each joint (index j−1), the fraction of samples where its failure sets K (F = j);
    /// sums to 1.
    pub worst_joint_share: Vec<f64>,
    /// K ≤ [`STRUCTURAL_RELATIVE`]·σ₁ at every sample.
    pub structural_zero: bool,
    /// The lowest joint (1-based) whose failure gives that K at every sample.
    pub structural_joint: Option<usize>,
    /// One line on why K is structurally zero; `None` when it is not.
    pub reason: Option<String>,
    /// The best K found: the larger of a short optimize run ([`super::optimize`] with `starts`
    /// starts, ρ = 1, the best min(4, starts) refined by the max-min ascent) and the max-min
    /// ascent from the sample of largest K. A lower bound of max K, never below `k_max`.
    pub best_k: f64,
    /// Where `best_k` is, degrees.
    pub best_theta_deg: Vec<f64>,
    /// σave (eq. 6), the mean over the samples.
    pub sigma_ave: f64,
    /// The largest distance from the base frame's origin to the tool point over the samples, m.
    pub reach: f64,
}

/// What one configuration gives.
#[derive(Debug)]
pub(crate) struct Sample {
    k: f64,
    worst: usize,
    sigma_max: f64,
    sigma_ave: f64,
    reach: f64,
    /// fσm / σ₁ for every failure (0 when σ₁ = 0).
    relative_fail: Vec<f64>,
}

/// Sample `i` of `robot` for `seed`: a uniform configuration drawn from its own generator.
pub(crate) fn sample(robot: &Robot, seed: u64, i: usize) -> Sample {
    let theta = sample_config(robot, seed, i);
    let kin = Kinematics::new(robot, &theta);
    let m = analyze(&kin.jacobian()).measures;
    let s1 = m.singular_values[0];
    Sample {
        k: m.k,
        worst: m.worst,
        sigma_max: s1,
        sigma_ave: m.sigma_ave,
        reach: (kin.end_effector.translation - robot.base().translation).norm(),
        relative_fail: m
            .sigma_fail
            .iter()
            .map(|s| if s1 > 0.0 { s / s1 } else { 0.0 })
            .collect(),
    }
}

/// The configuration (rad) of sample `i` of `robot` for `seed`.
pub(crate) fn sample_config(robot: &Robot, seed: u64, i: usize) -> Vec<f64> {
    uniform_config(robot, &mut rng_for(seed, SAMPLE_STREAM, i as u64))
}

/// The index of the sample with the largest K (the first such); `None` for no samples.
pub(crate) fn best_sample(samples: &[Sample]) -> Option<usize> {
    (!samples.is_empty()).then(|| {
        samples
            .iter()
            .enumerate()
            .fold(0, |b, (i, s)| if s.k > samples[b].k { i } else { b })
    })
}

/// The p-quantile (0 ≤ p ≤ 1) of sorted `xs` by linear interpolation between order statistics.
pub fn quantile(sorted: &[f64], p: f64) -> f64 {
    match sorted.len() {
        0 => 0.0,
        1 => sorted[0],
        n => {
            let h = (n - 1) as f64 * p.clamp(0.0, 1.0);
            let lo = h.floor() as usize;
            let hi = (lo + 1).min(n - 1);
            sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
        }
    }
}

/// Compares `robots` (in the order given); see the module docs. Progress counts samples and
/// optimize starts over all arms.
pub fn compare(
    robots: &[Robot],
    config: &CompareConfig,
    control: Control<'_>,
) -> Result<Vec<ArmComparison>, AnalysisError> {
    config.check()?;
    if robots.is_empty() {
        return Err(Error::invalid("robot", "give at least one robot").into());
    }
    let per_arm = config.configs + config.starts;
    let total = per_arm * robots.len();
    let mut out = Vec::with_capacity(robots.len());
    for (a, robot) in robots.iter().enumerate() {
        let offset = a * per_arm;
        let progress = |d: usize, _: usize| (control.progress)(offset + d, total);
        let arm_control = Control {
            progress: &progress,
            cancel: control.cancel,
        };
        let samples = par_map(config.configs, arm_control, |i| {
            sample(robot, config.seed, i)
        })?;
        let silent = |_: usize, _: usize| {};
        let opt = optimize(
            robot,
            &optimize_config(config),
            Control {
                progress: &silent,
                cancel: control.cancel,
            },
        )?;
        let best = better(
            opt.refined_best_k,
            ascend_from_best_sample(robot, config.seed, &samples),
        );
        (control.progress)(offset + per_arm, total);
        out.push(summarise(robot, config, &samples, &best));
    }
    Ok(out)
}

/// The short optimize run of `config` that gives `best_k`: `starts` starts, ρ = 1, the best
/// min(4, starts) refined.
pub(crate) fn optimize_config(config: &CompareConfig) -> OptimizeConfig {
    OptimizeConfig {
        starts: config.starts,
        seed: config.seed,
        refine: config.starts.min(4),
        ..OptimizeConfig::default()
    }
}

fn opt(x: Option<usize>) -> String {
    x.map_or_else(|| "-".to_owned(), |j| j.to_string())
}

/// One CSV row per arm (the shares `;`-separated in one cell): `ftarm compare --csv` and the
/// app's Compare window export it.
pub fn to_csv(rows: &[ArmComparison]) -> String {
    let mut s = String::from(
        "name,dof,length_scale,configs,k_median,k_p90,k_p99,k_max,fraction_above,gamma,\
         worst_joint_share,structural_zero,structural_joint,best_k,sigma_ave,reach,reason\n",
    );
    for r in rows {
        let _ = writeln!(
            s,
            "\"{}\",{},{},{},{:.9},{:.9},{:.9},{:.9},{:.6},{},{},{},{},{:.9},{:.9},{:.6},\"{}\"",
            r.name.replace('"', "\"\""),
            r.dof,
            r.length_scale,
            r.configs,
            r.k_median,
            r.k_p90,
            r.k_p99,
            r.k_max,
            r.fraction_above,
            r.gamma,
            super::cell_list(&r.worst_joint_share),
            r.structural_zero,
            opt(r.structural_joint),
            r.best_k,
            r.sigma_ave,
            r.reach,
            r.reason.as_deref().unwrap_or("").replace('"', "\"\"")
        );
    }
    s
}

/// The candidate with the larger K (`a` on a tie).
pub(crate) fn better(a: Candidate, b: Candidate) -> Candidate {
    if b.k > a.k { b } else { a }
}

/// The max-min ascent of K ([`crate::solvers::manifold::ascend_k`], free joint space, inside the limits)
/// from the sample with the largest K (the first such): never below `k_max`.
pub(crate) fn ascend_from_best_sample(robot: &Robot, seed: u64, samples: &[Sample]) -> Candidate {
    let theta = sample_config(robot, seed, best_sample(samples).unwrap_or(0));
    let asc = ascend_k(
        &Arm::new(robot.clone()),
        None,
        theta.clone(),
        AscentOptions {
            max_iterations: 2000,
            ..AscentOptions::default()
        },
        None,
    );
    let end = Candidate::at(robot, &asc.theta, 1.0);
    better(Candidate::at(robot, &theta, 1.0), end)
}

/// The row of `robot` from its `samples` and the best candidate found.
pub(crate) fn summarise(
    robot: &Robot,
    config: &CompareConfig,
    samples: &[Sample],
    best: &Candidate,
) -> ArmComparison {
    let n = robot.dof();
    let count = samples.len();
    let mut ks: Vec<f64> = samples.iter().map(|s| s.k).collect();
    ks.sort_by(f64::total_cmp);
    let mut worst = vec![0usize; n];
    for s in samples {
        worst[s.worst] += 1;
    }
    let structural_zero = samples
        .iter()
        .all(|s| s.k <= STRUCTURAL_RELATIVE * s.sigma_max);
    let structural_joint = if structural_zero {
        (0..n).find(|&f| {
            samples
                .iter()
                .all(|s| s.relative_fail[f] <= STRUCTURAL_RELATIVE)
        })
    } else {
        None
    };
    let reason = structural_zero.then(|| match structural_joint {
        _ if n <= TASK_DIM => format!(
            "n = {n} ≤ 6: any locked joint leaves fewer than 6 columns, so ᶠJ is rank-deficient"
        ),
        Some(f) => geometric_reason(robot, config.seed, f),
        None => "K = 0 at every sample, but no single joint's failure gives it at all of them"
            .to_owned(),
    });
    ArmComparison {
        name: robot.name().to_owned(),
        dof: n,
        length_scale: robot.length_scale(),
        configs: count,
        k_min: quantile(&ks, 0.0),
        k_p25: quantile(&ks, 0.25),
        k_median: quantile(&ks, 0.5),
        k_p75: quantile(&ks, 0.75),
        k_p90: quantile(&ks, 0.9),
        k_p99: quantile(&ks, 0.99),
        k_max: quantile(&ks, 1.0),
        fraction_above: ks.iter().filter(|&&k| k > config.gamma).count() as f64 / count as f64,
        gamma: config.gamma,
        worst_joint_share: worst.iter().map(|&c| c as f64 / count as f64).collect(),
        structural_zero,
        structural_joint: structural_joint.map(|f| f + 1),
        reason,
        best_k: best.k,
        best_theta_deg: best.theta_deg.clone(),
        sigma_ave: samples.iter().map(|s| s.sigma_ave).sum::<f64>() / count as f64,
        reach: samples.iter().map(|s| s.reach).fold(0.0, f64::max),
    }
}

/// The least-squares point of the lines (point q_k, unit direction z_k) and the largest
/// distance of a line from it; `None` for fewer than two lines or (near-)parallel lines.
fn meeting_point(
    lines: &[(nalgebra::Vector3<f64>, nalgebra::Vector3<f64>)],
) -> Option<(nalgebra::Vector3<f64>, f64)> {
    use nalgebra::{Matrix3, Vector3};
    if lines.len() < 2 {
        return None;
    }
    let mut a = Matrix3::zeros();
    let mut b = Vector3::zeros();
    for (q, z) in lines {
        let p = Matrix3::identity() - z * z.transpose();
        a += p;
        b += p * q;
    }
    let x = a.try_inverse()? * b;
    let worst = lines
        .iter()
        .map(|(q, z)| {
            let d = x - q;
            (d - z * z.dot(&d)).norm()
        })
        .fold(0.0, f64::max);
    Some((x, worst))
}

/// Why the failure of joint `f` (0-based) leaves ᶠJ rank-deficient, from the geometry at the
/// first sample (see the module docs).
fn geometric_reason(robot: &Robot, seed: u64, f: usize) -> String {
    let n = robot.dof();
    let generic = format!(
        "K = 0 at every sample: failure of joint {} leaves J rank-deficient",
        f + 1
    );
    let mut rng = rng_for(seed, SAMPLE_STREAM, 0);
    let theta = uniform_config(robot, &mut rng);
    let kin = Kinematics::new(robot, &theta);
    let svd = failure_svd(&kin.jacobian(), f);
    if svd.sigma.len() < TASK_DIM {
        return generic;
    }
    let u = svd.u_col(TASK_DIM - 1);
    let (force, moment) = (u.fixed_rows::<3>(0), u.fixed_rows::<3>(3));
    let pure_force =
        force.norm() > 1e-3 && force.dot(&moment).abs() <= GEOMETRY_TOLERANCE * force.norm();
    if !pure_force {
        return generic;
    }
    // Axis points are in metres, in the world: tolerance relative to the arm's size there.
    let size = auto_length_scale(robot) + robot.base().translation.norm();
    let tol = GEOMETRY_TOLERANCE * size.max(1e-3);
    let lines = |r: std::ops::Range<usize>| -> Vec<_> {
        r.map(|k| (kin.axis_points[k], kin.axes[k])).collect()
    };
    let range = |r: std::ops::Range<usize>| {
        if r.len() == 1 {
            format!("joint {}", r.start + 1)
        } else {
            format!("joints {}–{}", r.start + 1, r.end)
        }
    };
    let before = meeting_point(&lines(0..f)).filter(|(_, d)| *d <= tol);
    let after = meeting_point(&lines(f + 1..n)).filter(|(_, d)| *d <= tol);
    if before.is_some() && after.is_some() {
        format!(
            "S-R-S: {} meet at the shoulder centre and {} at the wrist centre; the \
             shoulder–wrist line meets every axis but joint {}'s, so with joint {} locked no \
             joint moves the tool along it",
            range(0..f),
            range(f + 1..n),
            f + 1,
            f + 1
        )
    } else {
        format!(
            "a line meets every axis but joint {}'s, so with joint {} locked no joint moves \
             the tool along it",
            f + 1,
            f + 1
        )
    }
}
