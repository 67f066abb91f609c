//! Artificial limits that maximise the failure-tolerant workspace ([`super::ftw`]).
//!
//! Bader and Maciejewski (MMT 2020) ascend the FTW area's gradient in the limits, handling its
//! jumps where the boundary's shape changes. On a grid the measure is piecewise constant, so
//! here the search is derivative-free: a **compass (pattern) search** over the 2n limits
//! (aᵢ, bᵢ) in degrees. From the starting A, each limit in turn is moved by ±step (kept inside
//! the physical limits and aᵢ ≤ bᵢ) and the first move that raises the FTW measure is taken;
//! when no move does, the step halves, until it is below `min_step_deg` or the evaluations run
//! out. Each evaluation is a whole FTW run of the configuration's grid, so the optimum is
//! that grid's (re-run the optimum at a finer grid to report it). Deterministic: the moves
//! are tried in a fixed order and each run is.

use serde::{Deserialize, Serialize};

use super::ftw::{FtwConfig, ftw, physical_limits_deg};
use super::{AnalysisError, Control};
use crate::error::{Error, Result};
use crate::model::robot::Robot;

/// The most FTW runs an optimisation may make.
pub const MAX_EVALUATIONS: usize = 10_000;

/// The parameters of a limits optimisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FtwOptimizeConfig {
    /// The FTW run of the starting design (its limits are the start).
    pub ftw: FtwConfig,
    /// The first step, degrees.
    pub step_deg: f64,
    /// Stop once the step is below this, degrees.
    pub min_step_deg: f64,
    /// The most FTW runs.
    pub max_evaluations: usize,
}

impl FtwOptimizeConfig {
    /// The defaults around `ftw`: steps from 8° down to 0.5°, at most 200 runs.
    pub fn new(ftw: FtwConfig) -> Self {
        Self {
            ftw,
            step_deg: 8.0,
            min_step_deg: 0.5,
            max_evaluations: 200,
        }
    }

    /// Refuses what no run can use, naming the field.
    pub fn check(&self, robot: &Robot) -> Result<()> {
        self.ftw.check(robot)?;
        if !(self.step_deg.is_finite() && self.step_deg > 0.0 && self.step_deg <= 360.0) {
            return Err(Error::invalid(
                "step_deg",
                format!("must be in (0, 360], got {}", self.step_deg),
            ));
        }
        if !(self.min_step_deg.is_finite()
            && self.min_step_deg > 0.0
            && self.min_step_deg <= self.step_deg)
        {
            return Err(Error::invalid(
                "min_step_deg",
                format!("must be in (0, step_deg], got {}", self.min_step_deg),
            ));
        }
        super::in_range("max_evaluations", self.max_evaluations, 1, MAX_EVALUATIONS)
    }
}

/// The outcome of a limits optimisation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FtwOptimum {
    /// The starting limits, degrees.
    pub start_limits_deg: Vec<[f64; 2]>,
    /// Their FTW measure (m², m³ or share of poses).
    pub start_measure: f64,
    /// The best limits found, degrees.
    pub limits_deg: Vec<[f64; 2]>,
    /// Their FTW measure.
    pub measure: f64,
    /// FTW runs made.
    pub evaluations: usize,
    /// The last step, degrees.
    pub final_step_deg: f64,
}

/// Maximises the FTW measure of `config.ftw` on `robot` over the artificial limits; progress
/// is reported in FTW runs (of `max_evaluations`), and a cancel stops between cells.
pub fn optimize_limits(
    robot: &Robot,
    config: &FtwOptimizeConfig,
    control: Control<'_>,
) -> std::result::Result<FtwOptimum, AnalysisError> {
    config.check(robot)?;
    let physical = physical_limits_deg(robot);
    let continuous: Vec<bool> = robot.joints().iter().map(|j| j.limits.is_none()).collect();
    let silent = |_: usize, _: usize| {};
    let inner = Control {
        progress: &silent,
        cancel: control.cancel,
    };
    let evaluations = std::cell::Cell::new(0);
    let measure_of = |limits: &[[f64; 2]]| -> std::result::Result<f64, AnalysisError> {
        let mut c = config.ftw.clone();
        c.limits_deg = limits.to_vec();
        evaluations.set(evaluations.get() + 1);
        (control.progress)(evaluations.get(), config.max_evaluations);
        Ok(ftw(robot, &c, inner)?.ftw_measure)
    };
    let start = config.ftw.limits_deg.clone();
    let start_measure = measure_of(&start)?;
    let (mut best, mut best_measure) = (start.clone(), start_measure);
    let mut step = config.step_deg;
    let allowed = |i: usize, [a, b]: [f64; 2]| {
        a <= b
            && if continuous[i] {
                b - a <= 360.0 && a.abs() <= 720.0 && b.abs() <= 720.0
            } else {
                a >= physical[i][0] && b <= physical[i][1]
            }
    };
    'search: while step >= config.min_step_deg {
        let mut improved = false;
        for k in 0..2 * best.len() {
            for sign in [1.0, -1.0] {
                if evaluations.get() >= config.max_evaluations {
                    break 'search;
                }
                let mut trial = best.clone();
                let (i, end) = (k / 2, k % 2);
                trial[i][end] += sign * step;
                if !allowed(i, trial[i]) {
                    continue;
                }
                let m = measure_of(&trial)?;
                if m > best_measure {
                    best = trial;
                    best_measure = m;
                    improved = true;
                    break;
                }
            }
        }
        if !improved {
            step /= 2.0;
        }
    }
    Ok(FtwOptimum {
        start_limits_deg: start,
        start_measure,
        limits_deg: best,
        measure: best_measure,
        evaluations: evaluations.get(),
        final_step_deg: step,
    })
}
