//! A recorded joint trajectory θ(t): sample times and configurations in the robot's joint
//! order, read from a CSV or JSON file ([`super::joint_trajectory_text`]) or a ROS 2 bag
//! ([`super::ros2_bag`]). The recorded motion is one of the pre-failure plans of a task; the
//! task itself is the end-effector path FK(θ(t)).
//!
//! A trajectory holds at least two samples, at finite, strictly increasing times (s); every
//! configuration is admitted by [`Robot::admit_theta`]: finite, and inside the joint limits
//! (moved by whole turns where one does) unless the caller allows angles outside them.

use crate::error::{Error, Result, Words, shown};
use crate::model::joint_angles::OutsideLimits;
use crate::model::robot::Robot;

/// The most samples a trajectory may hold (a 1 kHz recording of 16 minutes).
pub const MAX_TRAJECTORY_SAMPLES: usize = 1_000_000;

/// Which recorded name stands for which of the robot's joints.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum JointNames {
    /// Joint i is the recorded name equal to the robot's name of joint i (from its URDF or
    /// JSON `name`), or `thetaI` (1-based) — the spelling of a file written by hand.
    #[default]
    Robot,
    /// Joint i is the recorded name `names[i]`: for a robot whose file names no joints (the
    /// presets) or names them differently from the recording.
    Given(Vec<String>),
}

impl JointNames {
    /// The names that stand for joint `i` (0-based) of `robot`.
    fn candidates(&self, robot: &Robot, i: usize) -> Vec<String> {
        match self {
            Self::Given(names) => names.get(i).cloned().into_iter().collect(),
            Self::Robot => {
                let mut names: Vec<String> =
                    robot.spec().joints[i].name.clone().into_iter().collect();
                names.push(format!("theta{}", i + 1));
                names
            }
        }
    }

    /// Checks a [`JointNames::Given`] list against `robot`: one name a joint, no repeats. The
    /// errors name the field `joint_names`, spelled by each front end.
    pub fn check(&self, robot: &Robot) -> Result<()> {
        let Self::Given(names) = self else {
            return Ok(());
        };
        let at = |i: usize| Words::field("joint_names").then(format!("[{i}]"));
        if names.len() != robot.dof() {
            return Err(Error::field(
                "joint_names",
                format!(
                    "expected {} names (one per joint of robot '{}'), got {}",
                    robot.dof(),
                    robot.name(),
                    names.len()
                ),
            ));
        }
        for (i, name) in names.iter().enumerate() {
            if name.trim().is_empty() {
                return Err(Error::field_words(at(i), Words::text("is empty")));
            }
            if let Some(j) = names[..i].iter().position(|n| n == name) {
                let why = Words::text(format!("'{name}' is also "))
                    .then_field("joint_names")
                    .then(format!("[{j}]"));
                return Err(Error::field_words(at(i), why));
            }
        }
        Ok(())
    }

    /// For each of the robot's joints, the index of its column among `recorded`; an error
    /// names every joint that has none. `what` names the recording.
    pub fn columns(&self, robot: &Robot, recorded: &[String], what: &str) -> Result<Vec<usize>> {
        self.check(robot)?;
        let mut columns = Vec::with_capacity(robot.dof());
        let mut missing = Vec::new();
        for i in 0..robot.dof() {
            let names = self.candidates(robot, i);
            match recorded.iter().position(|r| names.contains(r)) {
                Some(c) => columns.push(c),
                None => missing.push(format!("joint {} ({})", i + 1, names.join(" or "))),
            }
        }
        if missing.is_empty() {
            return Ok(columns);
        }
        let mut why = Words::text(format!(
            "no recorded joint for {} of robot '{}' (recorded: {})",
            missing.join(", "),
            robot.name(),
            listed(recorded)
        ));
        if *self == Self::Robot && robot.spec().joints.iter().all(|j| j.name.is_none()) {
            why = why
                .then(format!(
                    "; robot '{}' names no joints, so give the recorded names in its joint order (",
                    robot.name()
                ))
                .then_field("joint_names")
                .then(")");
        }
        Err(Error::field_words(Words::text(what), why))
    }
}

/// At most eight names, quoted, and how many more.
pub(crate) fn listed(names: &[String]) -> String {
    let mut s: Vec<String> = names.iter().take(8).map(|n| format!("'{n}'")).collect();
    if names.len() > 8 {
        s.push(format!("and {} more", names.len() - 8));
    }
    if s.is_empty() {
        "none".to_owned()
    } else {
        s.join(", ")
    }
}

/// Times (s) and configurations (rad, the robot's joint order) of a recorded motion.
#[derive(Debug, Clone, PartialEq)]
pub struct JointTrajectory {
    t: Vec<f64>,
    theta: Vec<Vec<f64>>,
}

impl JointTrajectory {
    /// Checks and admits samples: at least two and at most [`MAX_TRAJECTORY_SAMPLES`], finite
    /// strictly increasing times, each configuration admitted by [`Robot::admit_theta`].
    /// `what` names the recording; sample k is named `what: sample k (t = …)`.
    pub fn new(
        robot: &Robot,
        t: Vec<f64>,
        theta: &[Vec<f64>],
        what: &str,
        outside: OutsideLimits,
    ) -> Result<Self> {
        if t.len() != theta.len() {
            return Err(Error::invalid(
                what,
                format!("{} times but {} configurations", t.len(), theta.len()),
            ));
        }
        if t.len() < 2 {
            return Err(Error::invalid(
                what,
                format!("holds {} sample(s); a trajectory needs at least 2", t.len()),
            ));
        }
        if t.len() > MAX_TRAJECTORY_SAMPLES {
            return Err(Error::invalid(
                what,
                format!(
                    "holds {} samples; at most {MAX_TRAJECTORY_SAMPLES} are read",
                    t.len()
                ),
            ));
        }
        let mut admitted = Vec::with_capacity(theta.len());
        for (k, (&tk, q)) in t.iter().zip(theta).enumerate() {
            let sample = format!("{what}: sample {k} (t = {} s)", shown(tk));
            if !tk.is_finite() {
                return Err(Error::invalid(sample, "the time is not finite"));
            }
            if k > 0 && tk <= t[k - 1] {
                return Err(Error::invalid(
                    sample,
                    format!(
                        "times must increase, but the previous sample is at t = {} s",
                        shown(t[k - 1])
                    ),
                ));
            }
            let admitted_q = robot
                .admit_theta(q, "theta", outside)
                .map_err(|e| in_sample(e, &sample))?;
            admitted.push(admitted_q);
        }
        Ok(Self { t, theta: admitted })
    }

    /// The sample times (s).
    pub fn t(&self) -> &[f64] {
        &self.t
    }

    /// The configurations (rad), one per time.
    pub fn theta(&self) -> &[Vec<f64>] {
        &self.theta
    }

    /// The number of samples (at least 2).
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Always false: a trajectory holds at least two samples.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The duration (s) from the first sample to the last.
    pub fn duration(&self) -> f64 {
        self.t[self.t.len() - 1] - self.t[0]
    }
}

/// An error of one sample's configuration, named by the sample (words of the recording, not a
/// field a front end would spell as its own option); the reason keeps its fields
/// (`allow_outside_limits`).
fn in_sample(e: Error, sample: &str) -> Error {
    match e {
        Error::Field { why, .. } => Error::field_words(Words::text(sample), why),
        Error::Invalid { why, .. } => Error::invalid(sample, why),
        other @ Error::Io { .. } => other,
    }
}
