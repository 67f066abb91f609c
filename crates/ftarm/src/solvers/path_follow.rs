//! Following a [`TaskPath`] continuously, all joints free (a pre-failure plan) or with one
//! joint locked (the continuation after a failure).
//!
//! Each segment between samples is cut into substeps (at most `substep` of the reach in
//! position and `substep_rad` in orientation); each substep is one Newton correction
//! ([`correct`]: the minimum-norm step J⁺e on the free joints, so with redundancy left the
//! motion is the pseudo-inverse's minimum joint speed). A substep is taken only when Newton
//! converges and no joint moves more than `max_joint_step`: a larger change is a jump to
//! another inverse-kinematics branch, not a continuous motion, so the substep is halved (to
//! 1/64 of its length) before the follower gives up. After every substep:
//!
//! - the smallest singular value of the free joints' task rows must stay at or above
//!   `singular_below` (the reduced arm may not reach, let alone cross, a singularity);
//! - every free joint must stay inside its limits (angles are followed continuously, so a
//!   limited joint cannot wrap by a turn).
//!
//! At each sample, a joint's change over the segment divided by the segment's duration must
//! not exceed its speed limit, when limits are given. When the reduced arm has no redundancy
//! left (n − 1 = m) the continuation is unique: the one branch of the inverse kinematics that
//! passes through the configuration at the failure, followed until it meets a limit or a
//! singularity, where the branches meet and the motion could not be continued without a jump.

use std::f64::consts::TAU;

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::free_joints::FreeJoints;
use super::newton::{NewtonOptions, correct};
use super::reach_after_lock::Interval;
use super::task::Task;
use super::task_path::TaskPath;
use crate::kernel::{Chain, ChainEval};
use crate::task_space::TaskSpace;

/// Slack on a joint limit, rad.
const LIMIT_SLACK: f64 = 1e-12;
/// How many times a substep may be halved.
const MAX_HALVINGS: u32 = 6;

/// How a path is followed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FollowSettings {
    /// Longest substep in position, as a share of the robot's length scale L.
    pub substep: f64,
    /// Longest substep in orientation, rad.
    pub substep_rad: f64,
    /// Largest change of any joint in one substep, rad (more is a jump of branch).
    pub max_joint_step: f64,
    /// The free joints' task rows must keep their smallest singular value at or above this
    /// (linear rows divided by L).
    pub singular_below: f64,
}

impl Default for FollowSettings {
    fn default() -> Self {
        Self {
            substep: 0.01,
            substep_rad: 0.01,
            max_joint_step: 0.1,
            singular_below: 1e-3,
        }
    }
}

/// Why a follower stopped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Stop {
    /// Joint `joint` (0-based) reached a limit.
    Limit {
        /// The joint.
        joint: usize,
    },
    /// Joint `joint` would have to move faster than its speed limit.
    Speed {
        /// The joint.
        joint: usize,
    },
    /// The free joints' task rows became singular (smallest singular value `sigma`).
    Singular {
        /// σ_m of the free joints' task rows where the follower stopped.
        sigma: f64,
    },
    /// The next point could not be reached continuously.
    OutOfReach,
}

impl Stop {
    /// The reason in words (joints 1-based).
    pub fn describe(&self, locked: Option<usize>) -> String {
        match self {
            Self::Limit { joint } => format!("joint {} reached its limit", joint + 1),
            Self::Speed { joint } => format!("joint {} would exceed its speed limit", joint + 1),
            Self::Singular { sigma } => match locked {
                Some(f) => format!(
                    "the arm without joint {} became singular (σ = {sigma:.1e})",
                    f + 1
                ),
                None => format!("the arm became singular (σ = {sigma:.1e})"),
            },
            Self::OutOfReach => "the path left the reach of the free joints".into(),
        }
    }
}

/// Where a follower went: the configuration at each sample it reached (from the first), and
/// where and why it stopped, if it did.
#[derive(Debug, Clone, PartialEq)]
pub struct Followed {
    /// θ at samples `from`, `from + 1`, … it reached (only when recorded).
    pub theta: Vec<Vec<f64>>,
    /// (t′ in s, the reason) if it did not reach the end.
    pub stop: Option<(f64, Stop)>,
}

/// A proposed self-motion at a sample (the gradient plan's ∇ step); `None` for none.
pub type Nullspace<'a> = &'a dyn Fn(&[f64], &mut ChainEval) -> Option<Vec<f64>>;

/// Follows one path of one robot.
#[derive(Debug, Clone, Copy)]
pub struct PathFollower<'a> {
    /// The robot's chain.
    pub chain: &'a Chain,
    /// The path.
    pub path: &'a TaskPath,
    /// Every joint's limits, rad.
    pub limits: &'a [Interval],
    /// Every joint's speed limit, rad/s, if any.
    pub speed: Option<&'a [f64]>,
    /// How.
    pub settings: FollowSettings,
}

impl PathFollower<'_> {
    /// Follows the path from sample `from` at `theta` (on the path there) to its end with
    /// joint `locked` fixed (or none), taking the self-motion `nullspace` proposes after each
    /// sample when it keeps every check. Records θ at each sample when `record`.
    pub fn follow(
        &self,
        from: usize,
        theta: &[f64],
        locked: Option<usize>,
        nullspace: Option<Nullspace<'_>>,
        record: bool,
    ) -> Followed {
        let n = theta.len();
        let free = FreeJoints::without(n, locked.as_slice());
        let mut eval = ChainEval::default();
        let mut theta = theta.to_vec();
        let mut out = Followed {
            theta: if record {
                vec![theta.clone()]
            } else {
                Vec::new()
            },
            stop: None,
        };
        let t = self.path.times();
        for j in from..self.path.len() - 1 {
            let start = theta.clone();
            if let Err((frac, stop)) = self.segment(j, &free, &mut theta, &mut eval) {
                out.stop = Some((t[j] + frac * (t[j + 1] - t[j]), stop));
                return out;
            }
            if let Some(step) = nullspace {
                self.self_motion(j + 1, &free, &mut theta, &mut eval, step);
            }
            if let Some(joint) = self.too_fast(&free, &start, &theta, t[j + 1] - t[j]) {
                out.stop = Some((t[j + 1], Stop::Speed { joint }));
                return out;
            }
            if record {
                out.theta.push(theta.clone());
            }
        }
        out
    }

    /// Moves `theta` from sample `j` to sample `j + 1`; on failure the fraction of the
    /// segment where it stopped and why.
    fn segment(
        &self,
        j: usize,
        free: &FreeJoints,
        theta: &mut Vec<f64>,
        eval: &mut ChainEval,
    ) -> Result<(), (f64, Stop)> {
        let (a, b) = (self.path.task(j), self.path.task(j + 1));
        let (dist, angle) = Task::distance(&a, &b).unwrap_or((0.0, 0.0));
        let length = self.chain.length_scale();
        let s = &self.settings;
        let pieces = (dist / (s.substep * length))
            .max(angle / s.substep_rad)
            .ceil()
            .max(1.0);
        let full = 1.0 / pieces;
        let (mut frac, mut h) = (0.0_f64, full);
        while frac < 1.0 {
            let next = if frac + h > 1.0 - 1e-12 {
                1.0
            } else {
                frac + h
            };
            let target = Task::between(&a, &b, next);
            let mut trial = theta.clone();
            if !self.converges(&target, free, &mut trial, theta, eval) {
                h *= 0.5;
                if h < full / f64::from(1 << MAX_HALVINGS) {
                    self.chain.evaluate_into(theta, eval);
                    let sigma = self.sigma(eval, free);
                    let stop = if sigma < 10.0 * s.singular_below {
                        Stop::Singular { sigma }
                    } else {
                        Stop::OutOfReach
                    };
                    return Err((next, stop));
                }
                continue;
            }
            *theta = trial;
            frac = next;
            self.check(theta, free, eval).map_err(|stop| (frac, stop))?;
            h = (2.0 * h).min(full);
        }
        Ok(())
    }

    /// Newton from `trial` to `target` converged without a jump from `theta`.
    fn converges(
        &self,
        target: &Task,
        free: &FreeJoints,
        trial: &mut [f64],
        theta: &[f64],
        eval: &mut ChainEval,
    ) -> bool {
        let opts = NewtonOptions {
            max_joint_step: self.settings.max_joint_step,
            ..NewtonOptions::CORRECT
        };
        let Some((ep, eo)) = correct(self.chain, target, free, trial, eval, &opts) else {
            return false;
        };
        ep <= opts.tolerance
            && eo <= opts.tolerance
            && trial
                .iter()
                .zip(theta)
                .all(|(a, b)| (a - b).abs() <= self.settings.max_joint_step)
    }

    /// The singularity and limit checks at `theta` (`eval` holds it).
    fn check(&self, theta: &[f64], free: &FreeJoints, eval: &ChainEval) -> Result<(), Stop> {
        let sigma = self.sigma(eval, free);
        if sigma < self.settings.singular_below {
            return Err(Stop::Singular { sigma });
        }
        match free
            .index()
            .iter()
            .find(|&&i| !within(theta[i], self.limits[i]))
        {
            Some(&joint) => Err(Stop::Limit { joint }),
            None => Ok(()),
        }
    }

    /// σ_m of the free joints' task rows at `eval` (0 with fewer free joints than rows).
    pub fn sigma(&self, eval: &ChainEval, free: &FreeJoints) -> f64 {
        task_sigma(self.path.space, eval, free)
    }

    /// Tries the self-motion `step` proposes at sample `k`; keeps it when Newton brings it
    /// back onto the path and every check holds.
    fn self_motion(
        &self,
        k: usize,
        free: &FreeJoints,
        theta: &mut Vec<f64>,
        eval: &mut ChainEval,
        step: Nullspace<'_>,
    ) {
        let Some(delta) = step(theta, eval) else {
            return;
        };
        let mut trial: Vec<f64> = theta.iter().zip(&delta).map(|(t, d)| t + d).collect();
        let target = self.path.task(k);
        if self.converges(&target, free, &mut trial, theta, eval)
            && self.check(&trial, free, eval).is_ok()
        {
            *theta = trial;
        }
    }

    /// The first free joint whose change from `a` to `b` over `dt` s exceeds its speed limit.
    fn too_fast(&self, free: &FreeJoints, a: &[f64], b: &[f64], dt: f64) -> Option<usize> {
        let speed = self.speed?;
        free.index()
            .iter()
            .copied()
            .find(|&i| (b[i] - a[i]).abs() > speed[i] * dt * (1.0 + 1e-9) + LIMIT_SLACK)
    }
}

/// Whether `t` lies in `[lo, hi]` (an interval of a full turn or more holds every angle).
pub fn within(t: f64, [lo, hi]: Interval) -> bool {
    hi - lo >= TAU || (lo - LIMIT_SLACK..=hi + LIMIT_SLACK).contains(&t)
}

/// σ_m of the `free` joints' rows of task `space` at `eval` (0 with fewer free joints than
/// rows).
pub fn task_sigma(space: TaskSpace, eval: &ChainEval, free: &FreeJoints) -> f64 {
    let m = space.rows();
    let c = free.len();
    if c < m {
        return 0.0;
    }
    free.with_columns(eval, |cols| {
        DMatrix::from_fn(m, c, |r, k| cols[k][r])
            .singular_values()
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min)
    })
}
