//! Would the task have survived? Task completion under one locked-joint failure (C. Xie and
//! A. A. Maciejewski, "Maximizing the probability of task completion for redundant robots
//! experiencing locked joint failures", IEEE T-RO 38(1), 2022), for any arm and task space.
//!
//! A **plan** is the arm's configuration θ(tₖ) at every sample of a [`TaskPath`] before any
//! failure ([`Plan`]: the recorded motion, the pseudo-inverse, the paper's ρK + I nullspace
//! gradient, or the optimal plan of [`optimal`]). When joint f locks at tₖ, the other joints
//! follow the rest of the path continuously from θ(tₖ) ([`PathFollower`], with θ_f fixed),
//! within their limits and speed limits and without a singularity of the reduced arm; the
//! **map** entry (f, tₖ) is *completed*, or *failed at t′* with the reason.
//!
//! With pᶠ the relative likelihood that joint f is the one that fails (default equal;
//! normalised to wᶠ = pᶠ/Σp) and the failure time uniform over the task (the grid of failure
//! times tₖ, equally spaced samples of the path, stands for it),
//!
//! **P(completion | one locked failure) = Σ_f wᶠ · sᶠ**, sᶠ = (the share of the tₖ at which
//! f's failure is survived).
//!
//! The map entry (f, tₖ) depends only on θ(tₖ) and the rest of the path, which is what makes
//! the optimal plan a dynamic programme over configurations at the samples ([`optimal`]).
//! One study unit is one failure time: every plan's entries at it, for every joint.

pub mod job;
pub mod optimal;
pub mod plans;

use std::ops::Range;

use serde::{Deserialize, Serialize};

use super::{AnalysisError, Control, in_range, par_map};
use crate::error::{Error, Result, shown};
use crate::kernel::ChainEval;
use crate::model::robot::Robot;
use crate::solvers::Arm;
use crate::solvers::path_follow::{FollowSettings, Followed, PathFollower};
use crate::solvers::reach_after_lock::{Interval, physical_limits};
use crate::solvers::task_path::TaskPath;
use crate::task_space::fast_measures;

pub use job::SurvivalJob;
pub use plans::Plan;

/// A task as the front ends build it: the path, the start configuration (rad) and the
/// recorded motion it came from, if any.
pub type SurvivalTask = (TaskPath, Vec<f64>, Option<Vec<Vec<f64>>>);

/// The most failure times of a map.
pub const MAX_FAILURE_TIMES: usize = 100_000;
/// The most self-motion points per sample of the optimal plan.
pub const MAX_MANIFOLD_POINTS: usize = 4096;

/// A survival study's parameters: the task, the arm's start, the plans and how failures are
/// weighed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurvivalConfig {
    /// The task path (its task space included).
    pub path: TaskPath,
    /// θ at the first sample, rad (on the path there).
    pub start: Vec<f64>,
    /// The recorded motion, θ at every sample (rad), when the path came from one.
    pub recorded: Option<Vec<Vec<f64>>>,
    /// The plans to compare, in order.
    pub plans: Vec<Plan>,
    /// pᶠ for each joint (relative; normalised); `None`: equal.
    pub failure_prob: Option<Vec<f64>>,
    /// How many failure times, equally spaced over the samples (ends included); `None`: every
    /// sample.
    pub times: Option<usize>,
    /// Joint speed limits, °/s; `None`: none.
    pub speed_limits_deg: Option<Vec<f64>>,
    /// ρ of the gradient plan's ρK + I (eq. 8).
    pub rho: f64,
    /// The gradient plan's largest self-motion per sample, degrees.
    pub gradient_step_deg: f64,
    /// Self-motion points per sample for the optimal plan.
    pub manifold_points: usize,
    /// The optimal plan's largest change of any joint between samples, degrees.
    pub max_plan_step_deg: f64,
    /// How paths are followed.
    pub follow: FollowSettings,
    /// Seed of the optimal plan's inverse-kinematics starts.
    pub seed: u64,
}

impl SurvivalConfig {
    /// The defaults for `path` from `start`: the pseudo-inverse, gradient and optimal plans
    /// (and the recorded one when given), every sample a failure time.
    pub fn new(path: TaskPath, start: Vec<f64>, recorded: Option<Vec<Vec<f64>>>) -> Self {
        let mut plans = Vec::new();
        if recorded.is_some() {
            plans.push(Plan::Recorded);
        }
        plans.extend([Plan::Pinv, Plan::Gradient, Plan::Optimal]);
        Self {
            path,
            start,
            recorded,
            plans,
            failure_prob: None,
            times: None,
            speed_limits_deg: None,
            rho: 1.0,
            gradient_step_deg: 1.0,
            manifold_points: 64,
            max_plan_step_deg: 10.0,
            follow: FollowSettings::default(),
            seed: 1,
        }
    }

    /// Checks the configuration against `robot`, naming the field at fault.
    pub fn check(&self, robot: &Robot) -> Result<()> {
        let n = robot.dof();
        let joints = |what: &str, v: &[f64]| -> Result<()> {
            if v.len() != n {
                return Err(Error::field(
                    what,
                    format!("expected {n} values (one per joint), got {}", v.len()),
                ));
            }
            Ok(())
        };
        joints("start", &self.start)?;
        check_start(robot, &self.start)?;
        self.path.check(robot, &self.start)?;
        if let Some(rec) = &self.recorded {
            if rec.len() != self.path.len() {
                return Err(Error::field(
                    "recorded",
                    format!(
                        "{} configurations for {} samples",
                        rec.len(),
                        self.path.len()
                    ),
                ));
            }
            for q in rec {
                joints("recorded", q)?;
            }
        }
        if self.plans.is_empty() {
            return Err(Error::field("plan", "name at least one plan"));
        }
        for (i, p) in self.plans.iter().enumerate() {
            if self.plans[..i].contains(p) {
                return Err(Error::field(
                    "plan",
                    format!("'{}' is named twice", p.name()),
                ));
            }
            if *p == Plan::Recorded && self.recorded.is_none() {
                return Err(Error::field(
                    "plan",
                    "'recorded' needs a recorded motion (a joint trajectory or a bag)",
                ));
            }
        }
        if let Some(p) = &self.failure_prob {
            joints("failure_prob", p)?;
            if p.iter().any(|x| !(x.is_finite() && *x >= 0.0)) || p.iter().sum::<f64>() <= 0.0 {
                return Err(Error::field(
                    "failure_prob",
                    "needs finite non-negative values, not all zero",
                ));
            }
        }
        if let Some(t) = self.times {
            in_range("times", t, 1, self.path.len().min(MAX_FAILURE_TIMES))?;
        }
        if let Some(v) = &self.speed_limits_deg {
            joints("speed_limits_deg", v)?;
            if let Some(i) = v.iter().position(|x| !(x.is_finite() && *x > 0.0)) {
                return Err(Error::field(
                    "speed_limits_deg",
                    format!(
                        "joint {}: must be a positive speed, got {}",
                        i + 1,
                        shown(v[i])
                    ),
                ));
            }
        }
        crate::stepper::check_rho(self.rho)?;
        positive("gradient_step_deg", self.gradient_step_deg, 45.0)?;
        in_range(
            "manifold_points",
            self.manifold_points,
            1,
            MAX_MANIFOLD_POINTS,
        )?;
        positive("max_plan_step_deg", self.max_plan_step_deg, 180.0)?;
        let f = &self.follow;
        positive("substep", f.substep, 1.0)?;
        positive("substep_rad", f.substep_rad, 1.0)?;
        positive("max_joint_step", f.max_joint_step, 1.0)?;
        positive("singular_below", f.singular_below, 1.0)?;
        Ok(())
    }

    /// The samples at which failures are tried: `times` equally spaced, both ends included.
    pub fn failure_samples(&self) -> Vec<usize> {
        let s = self.path.len();
        let n = self.times.unwrap_or(s).clamp(1, s);
        if n == 1 {
            return vec![0];
        }
        (0..n)
            .map(|i| ((i * (s - 1)) as f64 / (n - 1) as f64).round() as usize)
            .collect()
    }

    /// wᶠ = pᶠ/Σp (equal by default).
    pub fn weights(&self, n: usize) -> Vec<f64> {
        let p = self.failure_prob.clone().unwrap_or_else(|| vec![1.0; n]);
        let sum: f64 = p.iter().sum();
        p.iter().map(|x| x / sum).collect()
    }
}

/// The start configuration is finite and inside every joint's limits, refused naming `start`
/// and the joint.
fn check_start(robot: &Robot, start: &[f64]) -> Result<()> {
    if let Some(i) = start.iter().position(|t| !t.is_finite()) {
        return Err(Error::field(
            "start",
            format!("joint {} is not a number", i + 1),
        ));
    }
    let outside = robot.joints().iter().enumerate().find_map(|(i, j)| {
        j.limits
            .filter(|[lo, hi]| !(*lo..=*hi).contains(&start[i]))
            .map(|l| (i, l))
    });
    if let Some((i, [lo, hi])) = outside {
        return Err(Error::field(
            "start",
            format!(
                "joint {} at {}° lies outside its limits [{}°, {}°] (a robot file without a home starts at zero)",
                i + 1,
                shown(start[i].to_degrees()),
                shown(lo.to_degrees()),
                shown(hi.to_degrees())
            ),
        ));
    }
    Ok(())
}

fn positive(what: &str, x: f64, max: f64) -> Result<()> {
    if !(x.is_finite() && x > 0.0 && x <= max) {
        return Err(Error::field(
            what,
            format!("must be in (0, {max}], got {}", shown(x)),
        ));
    }
    Ok(())
}

/// One entry of a survival map: was the task completed after joint f locked at tₖ?
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MapEntry {
    /// The rest of the path was followed to its end.
    pub completed: bool,
    /// When the arm could not go on, s.
    pub failed_at: Option<f64>,
    /// Why, in words.
    pub reason: Option<String>,
}

impl MapEntry {
    fn of(followed: &Followed, locked: usize) -> Self {
        match &followed.stop {
            None => Self {
                completed: true,
                failed_at: None,
                reason: None,
            },
            Some((t, stop)) => Self {
                completed: false,
                failed_at: Some(*t),
                reason: Some(stop.describe(Some(locked))),
            },
        }
    }
}

/// One unit of the study: the entries at one failure time, `[plan][joint]` (empty for a plan
/// that could not follow the path).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SurvivalRow {
    /// `entries[p][f]`.
    pub entries: Vec<Vec<MapEntry>>,
}

/// A plan's outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanResult {
    /// Which plan.
    pub plan: Plan,
    /// Why the plan could not follow the path before any failure; the rest is empty then.
    pub error: Option<String>,
    /// P(completion | one locked failure).
    pub p_completion: f64,
    /// sᶠ: the share of failure times at which joint f's failure is survived.
    pub per_joint: Vec<f64>,
    /// `map[f][k]`: joint f locked at the k-th failure time.
    pub map: Vec<Vec<MapEntry>>,
    /// θ at every sample, rad.
    pub theta: Vec<Vec<f64>>,
    /// The task's K (eq. 3 on the task rows) at every sample.
    pub k: Vec<f64>,
}

/// A survival study's result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SurvivalResult {
    /// The failure times, s.
    pub failure_times: Vec<f64>,
    /// wᶠ.
    pub weights: Vec<f64>,
    /// One per plan, in the configuration's order.
    pub plans: Vec<PlanResult>,
}

/// A survival run prepared: the robot, its configuration and every plan followed.
#[derive(Debug, Clone)]
pub struct Survival {
    /// The arm.
    pub arm: Arm,
    /// The configuration (checked).
    pub config: SurvivalConfig,
    /// Each plan's θ at every sample, or why it cannot follow the path.
    pub plans: Vec<std::result::Result<Vec<Vec<f64>>, String>>,
    limits: Vec<Interval>,
    /// The speed limits, rad/s.
    speed: Option<Vec<f64>>,
}

impl Survival {
    /// `config` checked against `robot`, no plan followed yet ([`Self::prepare`] and
    /// [`SurvivalJob`] follow them).
    pub fn unprepared(robot: Robot, config: SurvivalConfig) -> Result<Self> {
        config.check(&robot)?;
        let limits = physical_limits(&robot);
        let speed = config
            .speed_limits_deg
            .as_ref()
            .map(|v| v.iter().map(|x| x.to_radians()).collect());
        Ok(Self {
            arm: Arm::new(robot),
            config,
            plans: Vec::new(),
            limits,
            speed,
        })
    }

    /// Checks `config` against `robot`, refuses a path the arm cannot reach, and computes
    /// every plan (the optimal one's dynamic programme reports to `control`).
    pub fn prepare(
        robot: Robot,
        config: SurvivalConfig,
        control: Control<'_>,
    ) -> std::result::Result<Self, AnalysisError> {
        let mut run = Self::unprepared(robot, config)?;
        plans::check_reachable(&run)?;
        let mut done = Vec::new();
        for &plan in &run.config.plans {
            let p = match plan {
                Plan::Optimal => optimal::optimal_plan(&run, &done, control)?,
                _ => plans::follow_plan(&run, plan),
            };
            done.push(p);
        }
        run.plans = done;
        Ok(run)
    }

    /// The entries of every plan at failure time `i` (of [`SurvivalConfig::failure_samples`]).
    pub fn row(&self, i: usize) -> SurvivalRow {
        let k = self.config.failure_samples()[i];
        SurvivalRow {
            entries: self
                .plans
                .iter()
                .map(|p| {
                    p.as_ref()
                        .map_or_else(|_| Vec::new(), |th| self.entries_at(k, &th[k]))
                })
                .collect(),
        }
    }

    /// The follower of this run's path, limits and settings.
    pub fn follower(&self) -> PathFollower<'_> {
        PathFollower {
            chain: self.arm.kernel.chain(),
            path: &self.config.path,
            limits: &self.limits,
            speed: self.speed.as_deref(),
            settings: self.config.follow,
        }
    }

    /// The joint limits, rad.
    pub fn limits(&self) -> &[Interval] {
        &self.limits
    }

    /// The joint speed limits, rad/s.
    pub fn speed_limits(&self) -> Option<&[f64]> {
        self.speed.as_deref()
    }

    /// The map entries of every joint f, locked at sample `k` from `theta` (index f).
    pub fn entries_at(&self, k: usize, theta: &[f64]) -> Vec<MapEntry> {
        let follower = self.follower();
        (0..self.arm.dof())
            .map(|f| MapEntry::of(&follower.follow(k, theta, Some(f), None, false), f))
            .collect()
    }

    /// How many units (failure times).
    pub fn units(&self) -> usize {
        self.config.failure_samples().len()
    }

    /// Every unit of the prepared run, then its result: the single run.
    pub fn whole(
        &self,
        control: Control<'_>,
    ) -> std::result::Result<SurvivalResult, AnalysisError> {
        let rows = self.rows(0..self.units(), control)?;
        Ok(self.result(rows.into_iter().map(Some).collect())?)
    }

    /// The units `range`: every plan's entries at those failure times.
    pub fn rows(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<SurvivalRow>, AnalysisError> {
        in_range("units", range.end, 0, self.units())?;
        let start = range.start;
        par_map(range.len(), control, |i| self.row(start + i))
    }

    /// The result of the units `rows` (one per failure time; `None` where not computed is
    /// refused).
    pub fn result(&self, rows: Vec<Option<SurvivalRow>>) -> Result<SurvivalResult> {
        let n = self.arm.dof();
        let samples = self.config.failure_samples();
        if rows.len() != samples.len() {
            return Err(Error::invalid(
                "survival",
                format!("{} rows for {} failure times", rows.len(), samples.len()),
            ));
        }
        let rows: Vec<SurvivalRow> = rows
            .into_iter()
            .enumerate()
            .map(|(i, r)| {
                r.ok_or_else(|| {
                    Error::invalid(
                        "survival",
                        format!("failure time {} was not computed", i + 1),
                    )
                })
            })
            .collect::<Result<_>>()?;
        let weights = self.config.weights(n);
        let t = self.config.path.times();
        let mut eval = ChainEval::default();
        let plans = self
            .config
            .plans
            .iter()
            .zip(&self.plans)
            .enumerate()
            .map(|(p, (&plan, outcome))| {
                let theta = match outcome {
                    Err(e) => return Ok(PlanResult::failed(plan, e)),
                    Ok(theta) => theta,
                };
                let map: Vec<Vec<MapEntry>> = (0..n)
                    .map(|f| {
                        rows.iter()
                            .map(|r| r.entries.get(p).and_then(|e| e.get(f)).cloned())
                            .collect::<Option<Vec<_>>>()
                    })
                    .collect::<Option<_>>()
                    .ok_or_else(|| {
                        Error::invalid("survival", format!("plan '{}' lacks entries", plan.name()))
                    })?;
                let per_joint: Vec<f64> = map
                    .iter()
                    .map(|row| row.iter().filter(|e| e.completed).count() as f64 / row.len() as f64)
                    .collect();
                let p_completion = per_joint.iter().zip(&weights).map(|(s, w)| s * w).sum();
                let k = theta
                    .iter()
                    .map(|q| {
                        fast_measures(&self.arm.kernel, q, self.config.path.space, &mut eval).k
                    })
                    .collect();
                Ok(PlanResult {
                    plan,
                    error: None,
                    p_completion,
                    per_joint,
                    map,
                    theta: theta.clone(),
                    k,
                })
            })
            .collect::<Result<_>>()?;
        Ok(SurvivalResult {
            failure_times: samples.iter().map(|&k| t[k]).collect(),
            weights,
            plans,
        })
    }
}

impl PlanResult {
    fn failed(plan: Plan, why: &str) -> Self {
        Self {
            plan,
            error: Some(why.to_owned()),
            p_completion: 0.0,
            per_joint: Vec::new(),
            map: Vec::new(),
            theta: Vec::new(),
            k: Vec::new(),
        }
    }
}

/// The whole study in one process: prepared, every unit, the result.
pub fn survival(
    robot: Robot,
    config: SurvivalConfig,
    control: Control<'_>,
) -> std::result::Result<SurvivalResult, AnalysisError> {
    Survival::prepare(robot, config, control)?.whole(control)
}
