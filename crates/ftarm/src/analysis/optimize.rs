//! Multi-start maximisation of K (eq. 3) and of ρK + I (§III, eq. 8) over the configuration.
//!
//! As in §III, each start is a uniform random configuration moved along its self-motion
//! manifold by the eq. 8 stepper ([`crate::stepper`]) to a local maximum of ρK + I. The paper
//! then takes the start with the largest K. Because K is a max-min function that the stepper
//! (which also weighs I) leaves at a kink or at a compromise with I, the best `refine` starts
//! by K are then refined by the max-min bundle ascent of [`crate::solvers::manifold::ascend_k`] in free
//! joint space, which never lowers K: the refined K is ≥ the stepper's best K.

use std::ops::Range;

use serde::Serialize;

use super::{AnalysisError, Arm, Control, MAX_STARTS, in_range, par_map, rng_for};
use crate::error::Error;
use crate::model::robot::Robot;
use crate::reference::kinematics::Kinematics;
use crate::reference::measures::analyze;
use crate::solvers::manifold::{AscentOptions, ascend_k};
use crate::solvers::sampling::{uniform_config, wrap_angle};
use crate::stepper::{Stepper, StepperConfig, check_rho};

/// The most stepper steps of one start.
pub const MAX_STEPS: usize = 10_000_000;

/// Parameters of [`optimize`].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimizeConfig {
    /// Number of uniform random starts.
    pub starts: usize,
    /// ρ of ρK + I.
    pub rho: f64,
    /// Seed.
    pub seed: u64,
    /// Most stepper steps per start.
    pub max_steps: usize,
    /// How many of the best starts by K to refine.
    pub refine: usize,
}

impl Default for OptimizeConfig {
    fn default() -> Self {
        Self {
            starts: 64,
            rho: 1.0,
            seed: 1,
            max_steps: 3000,
            refine: 4,
        }
    }
}

impl OptimizeConfig {
    /// Checks the sizes: 1 to [`MAX_STARTS`] starts and refinements, 1 to [`MAX_STEPS`] stepper
    /// steps, 0 ≤ ρ ≤ [`MAX_RHO`](crate::stepper::MAX_RHO) (eq. 8).
    pub fn check(&self) -> Result<(), Error> {
        in_range("starts", self.starts, 1, MAX_STARTS)?;
        in_range("refine", self.refine, 1, MAX_STARTS)?;
        in_range("max_steps", self.max_steps, 1, MAX_STEPS)?;
        check_rho(self.rho)
    }
}

/// A configuration with its measures.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct Candidate {
    /// Configuration, degrees, wrapped to (−180, 180].
    pub theta_deg: Vec<f64>,
    /// K (eq. 3).
    pub k: f64,
    /// I (eq. 7).
    pub isotropy: f64,
    /// ρK + I.
    pub objective: f64,
    /// Worst failure F, 1-based.
    pub worst_joint: usize,
}

impl Candidate {
    /// Measures of `robot` at `theta` (rad) with the reference SVD path.
    pub fn at(robot: &Robot, theta: &[f64], rho: f64) -> Self {
        let a = analyze(&Kinematics::new(robot, theta).jacobian());
        let m = a.measures;
        Self {
            theta_deg: theta.iter().map(|t| wrap_angle(*t).to_degrees()).collect(),
            k: m.k,
            isotropy: m.isotropy,
            objective: rho * m.k + m.isotropy,
            worst_joint: m.worst + 1,
        }
    }

    /// The configuration in radians.
    pub fn theta(&self) -> Vec<f64> {
        self.theta_deg.iter().map(|d| d.to_radians()).collect()
    }
}

/// One start of [`optimize`].
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct StartOutcome {
    /// Start index.
    pub index: usize,
    /// Where the stepper ended.
    pub end: Candidate,
    /// Stepper steps.
    pub steps: usize,
    /// Whether the stepper converged (rather than hitting the step limit or a singularity).
    pub converged: bool,
}

/// Result of [`optimize`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OptimizeResult {
    /// ρ used.
    pub rho: f64,
    /// The stepper end point with the largest K (the paper's selection in §III).
    pub stepper_best_k: Candidate,
    /// The stepper end point with the largest ρK + I.
    pub stepper_best_objective: Candidate,
    /// The max-min refinement of the best starts by K: K ≥ `stepper_best_k.k`.
    pub refined_best_k: Candidate,
    /// Every start, in index order.
    pub starts: Vec<StartOutcome>,
}

/// One start of a sharded [`optimize`]: the start and, when it is among its shard's best
/// `refine` starts by K, its max-min refinement. The global best `refine` starts are among
/// their shards' best (a stable order by K), so the merge has every refinement it needs.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct OptimizeUnit {
    /// The start.
    pub start: StartOutcome,
    /// Its refinement, if among the shard's best.
    pub refined: Option<Candidate>,
}

/// The positions in `starts` of the best `refine` by K (stable: ties in index order).
pub(crate) fn best_by_k(starts: &[StartOutcome], refine: usize) -> Vec<usize> {
    let mut order: Vec<usize> = (0..starts.len()).collect();
    order.sort_by(|&a, &b| starts[b].end.k.total_cmp(&starts[a].end.k));
    order.truncate(refine);
    order
}

/// Start `i`: the stepper from a uniform configuration seeded by (seed, i).
pub(crate) fn run_start(
    robot: &Robot,
    config: &OptimizeConfig,
    i: usize,
    control: Control<'_>,
) -> StartOutcome {
    let stepper_config = StepperConfig {
        rho: config.rho,
        ..StepperConfig::default()
    };
    let mut rng = rng_for(config.seed, 0x0971, i as u64);
    let theta0 = uniform_config(robot, &mut rng);
    match Stepper::new(robot.clone(), theta0.clone(), &[], stepper_config) {
        Ok(mut s) => {
            let run = s.run(config.max_steps, |_| control.cancelled());
            StartOutcome {
                index: i,
                end: Candidate::at(robot, s.theta(), config.rho),
                steps: run.steps,
                converged: run.finish.is_some_and(|f| f.is_converged()),
            }
        }
        Err(_) => StartOutcome {
            index: i,
            end: Candidate::at(robot, &theta0, config.rho),
            steps: 0,
            converged: false,
        },
    }
}

/// The max-min refinement of `start` ([`crate::solvers::manifold::ascend_k`], free joint space).
pub(crate) fn refine_start(arm: &Arm, config: &OptimizeConfig, start: &StartOutcome) -> Candidate {
    let asc = ascend_k(
        arm,
        None,
        start.end.theta(),
        AscentOptions {
            max_iterations: 2000,
            ..AscentOptions::default()
        },
        None,
    );
    Candidate::at(&arm.robot, &asc.theta, config.rho)
}

/// The starts `range` (a shard's units, [`crate::study::shard`]), the best `refine` of them refined.
pub fn optimize_units(
    robot: &Robot,
    config: &OptimizeConfig,
    range: Range<usize>,
    control: Control<'_>,
) -> Result<Vec<OptimizeUnit>, AnalysisError> {
    config.check()?;
    let arm = Arm::new(robot.clone());
    let start = range.start;
    let starts = par_map(range.len(), control, |k| {
        run_start(robot, config, start + k, control)
    })?;
    if control.cancelled() {
        return Err(AnalysisError::Cancelled);
    }
    let best = best_by_k(&starts, config.refine);
    let refined = par_map(best.len(), control, |r| {
        refine_start(&arm, config, &starts[best[r]])
    })?;
    let mut units: Vec<OptimizeUnit> = starts
        .into_iter()
        .map(|start| OptimizeUnit {
            start,
            refined: None,
        })
        .collect();
    for (r, c) in best.into_iter().zip(refined) {
        units[r].refined = Some(c);
    }
    Ok(units)
}

/// The result of the starts `units` (in index order): the best by K and by ρK + I, and the
/// best refinement of the best `refine` starts by K.
pub fn optimize_result(
    robot: &Robot,
    config: &OptimizeConfig,
    units: &[OptimizeUnit],
) -> Result<OptimizeResult, Error> {
    let starts: Vec<StartOutcome> = units.iter().map(|u| u.start.clone()).collect();
    let by = |key: fn(&Candidate) -> f64| {
        starts
            .iter()
            .max_by(|a, b| key(&a.end).total_cmp(&key(&b.end)))
            .map(|s| s.end.clone())
    };
    let fallback = Candidate::at(robot, robot.home(), config.rho);
    let stepper_best_k = by(|c| c.k).unwrap_or_else(|| fallback.clone());
    let stepper_best_objective = by(|c| c.objective).unwrap_or(fallback);
    let mut refined_best_k = stepper_best_k.clone();
    for r in best_by_k(&starts, config.refine) {
        let c = units[r].refined.as_ref().ok_or_else(|| {
            Error::invalid(
                format!("start {}", starts[r].index),
                "among the best by K but not refined (not from optimize_units)",
            )
        })?;
        if c.k > refined_best_k.k {
            refined_best_k = c.clone();
        }
    }
    Ok(OptimizeResult {
        rho: config.rho,
        stepper_best_k,
        stepper_best_objective,
        refined_best_k,
        starts,
    })
}

/// Runs the multi-start search on `robot`; see the module docs.
pub fn optimize(
    robot: &Robot,
    config: &OptimizeConfig,
    control: Control<'_>,
) -> Result<OptimizeResult, AnalysisError> {
    let units = optimize_units(robot, config, 0..config.starts, control)?;
    Ok(optimize_result(robot, config, &units)?)
}
