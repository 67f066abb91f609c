//! Wall-clock pacing of the displayed self-motion: the eq. 8 stepper's
//! configurations are waypoints on the self-motion manifold, and the displayed configuration
//! moves along them at a joint speed (rad/s of joint-space arc length), a step's chord
//! interpolated and Newton-corrected back onto the held pose (footnote 1), so the arm moves
//! continuously with the end effector still, at the same speed whatever the frame rate.

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

use ftarm::kernel::{Chain, ChainEval};
use ftarm::model::robot::Robot;
use ftarm::solvers::{FreeJoints, NewtonOptions, Task, correct};
use ftarm::spatial::frame::Frame;

/// Default joint speed of the displayed motion, rad/s.
pub const DEFAULT_JOINT_SPEED: f64 = 0.5;
/// Smallest and largest joint speed the UI offers, rad/s.
pub const JOINT_SPEED_RANGE: [f64; 2] = [0.02, 20.0];
/// A frame longer than this (s) counts as this long: after a stall or a hidden window the
/// arm goes on from where it was instead of jumping (a software renderer at 4 fps still
/// runs in real time).
pub const MAX_FRAME_S: f64 = 0.25;

/// How fast the displayed self-motion runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Pace {
    /// At most this joint speed, rad/s (joint-space arc length per second of wall clock).
    JointSpeed(f64),
    /// Flat out: `steps_per_frame` stepper steps per frame, each shown as it lands (the
    /// benchmark mode of `speed=` links).
    Fast,
}

impl Default for Pace {
    fn default() -> Self {
        Self::JointSpeed(DEFAULT_JOINT_SPEED)
    }
}

impl Pace {
    /// The joint speed clamped to [`JOINT_SPEED_RANGE`] (a non-finite one becomes the
    /// default); `Fast` stays.
    #[must_use]
    pub fn sanitized(self) -> Self {
        match self {
            Self::JointSpeed(v) if v.is_finite() => {
                Self::JointSpeed(v.clamp(JOINT_SPEED_RANGE[0], JOINT_SPEED_RANGE[1]))
            }
            Self::JointSpeed(_) => Self::default(),
            Self::Fast => Self::Fast,
        }
    }
}

/// The distance budget for a frame of `dt` seconds at `speed` rad/s (dt clamped to
/// [0, [`MAX_FRAME_S`]]).
pub fn frame_budget(speed: f64, dt: f64) -> f64 {
    let dt = if dt.is_finite() {
        dt.clamp(0.0, MAX_FRAME_S)
    } else {
        0.0
    };
    speed.max(0.0) * dt
}

/// Joint-space distance (Euclidean, rad).
pub fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// The displayed configuration following the stepper's waypoints at a bounded speed.
#[derive(Debug)]
pub struct Pacer {
    chain: Chain,
    task: Task,
    free: FreeJoints,
    eval: ChainEval,
    shown: Vec<f64>,
    ahead: VecDeque<Vec<f64>>,
    travelled: f64,
}

impl Pacer {
    /// Starts at `theta` (rad), holding `target` (the stepper's held pose) with the joints
    /// `locked` fixed.
    pub fn new(robot: &Robot, theta: &[f64], target: Frame, locked: &[usize]) -> Self {
        Self {
            chain: Chain::new(robot),
            task: Task::Pose(target),
            free: FreeJoints::without(robot.dof(), locked),
            eval: ChainEval::default(),
            shown: theta.to_vec(),
            ahead: VecDeque::new(),
            travelled: 0.0,
        }
    }

    /// The displayed configuration.
    pub fn shown(&self) -> &[f64] {
        &self.shown
    }

    /// Whether waypoints are still ahead of the displayed configuration.
    pub fn has_ahead(&self) -> bool {
        !self.ahead.is_empty()
    }

    /// Joint-space arc length shown so far, rad.
    pub fn travelled(&self) -> f64 {
        self.travelled
    }

    /// Queues the next waypoint (a configuration that holds the pose).
    pub fn push(&mut self, theta: Vec<f64>) {
        self.ahead.push_back(theta);
    }

    /// Moves the displayed configuration up to `budget` rad along the waypoints, calling
    /// `more` for the next waypoint whenever none is queued (`None`: no more for now).
    /// Returns the distance moved. A partial chord is corrected onto the held pose; where
    /// that fails the configuration stays at the last waypoint reached.
    pub fn advance(&mut self, budget: f64, mut more: impl FnMut() -> Option<Vec<f64>>) -> f64 {
        let mut left = budget.max(0.0);
        let mut moved = 0.0;
        loop {
            if self.ahead.is_empty() {
                match more() {
                    Some(w) => self.ahead.push_back(w),
                    None => break,
                }
            }
            let Some(next) = self.ahead.front() else {
                break;
            };
            let d = distance(&self.shown, next);
            if d <= left {
                left -= d;
                moved += d;
                self.shown = next.clone();
                self.ahead.pop_front();
                continue;
            }
            if left <= 0.0 {
                break;
            }
            let f = left / d;
            let mut mid: Vec<f64> = self
                .shown
                .iter()
                .zip(next)
                .map(|(a, b)| a + f * (b - a))
                .collect();
            let ok = correct(
                &self.chain,
                &self.task,
                &self.free,
                &mut mid,
                &mut self.eval,
                &NewtonOptions::CORRECT,
            )
            .is_some_and(|(ep, eo)| ep <= 1e-10 && eo <= 1e-10);
            if ok {
                moved += distance(&self.shown, &mid);
                self.shown = mid;
            } else {
                moved += d;
                self.shown = next.clone();
                self.ahead.pop_front();
            }
            break;
        }
        self.travelled += moved;
        moved
    }

    /// Jumps to `theta` (fast mode, a single step), dropping the waypoints ahead.
    pub fn jump_to(&mut self, theta: Vec<f64>) {
        self.travelled += distance(&self.shown, &theta);
        self.shown = theta;
        self.ahead.clear();
    }
}
