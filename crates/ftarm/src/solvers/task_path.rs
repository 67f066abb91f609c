//! A timed task path: the end effector's frame at sample times t₀ < t₁ < … (s), for a task
//! space (`planar`, `position`, `pose`; [`TaskSpace`]). Between samples the path is the
//! straight segment ([`Task::between`]: linear in position, geodesic in orientation).
//!
//! Built from a recorded joint trajectory (the path FK(θ(t)), [`TaskPath::of_joint_path`]),
//! from a Cartesian file ([`TaskPath::new`] on its rows) or by the generators
//! [`TaskPath::line`] and [`TaskPath::arc`] from a configuration's pose. Frames are stored
//! exactly (row-major rotations), so a path written into a study's configuration and read back
//! is the same path bit for bit.

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use serde::{Deserialize, Serialize};

use super::task::Task;
use crate::error::{Error, Result, shown};
use crate::model::robot::Robot;
use crate::reference::kinematics::end_frame;
use crate::spatial::frame::Frame;
use crate::task_space::TaskSpace;

/// The most samples of a task path.
pub const MAX_PATH_SAMPLES: usize = 100_000;

/// Slack on a rotation matrix's orthonormality in a path file.
const ROTATION_SLACK: f64 = 1e-6;

/// A timed sequence of end-effector frames for a task space.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskPath {
    /// Which rows of the frame the task holds.
    pub space: TaskSpace,
    /// Sample times, s, strictly increasing.
    t: Vec<f64>,
    /// Tool points, m.
    position: Vec<[f64; 3]>,
    /// Tool orientations, row-major rotation matrices.
    rotation: Vec<[f64; 9]>,
}

fn rows(r: &Matrix3<f64>) -> [f64; 9] {
    std::array::from_fn(|i| r[(i / 3, i % 3)])
}

impl TaskPath {
    /// The path through `frames` at times `t`, checked: at least two and at most
    /// [`MAX_PATH_SAMPLES`] samples, finite strictly increasing times, finite frames with
    /// orthonormal rotations. Errors name the field `path` and the sample.
    pub fn new(space: TaskSpace, t: Vec<f64>, frames: &[Frame]) -> Result<Self> {
        let n = t.len();
        if n != frames.len() {
            return Err(Error::field(
                "path",
                format!("{n} times for {} frames", frames.len()),
            ));
        }
        if !(2..=MAX_PATH_SAMPLES).contains(&n) {
            return Err(Error::field(
                "path",
                format!("needs between 2 and {MAX_PATH_SAMPLES} samples, got {n}"),
            ));
        }
        for (i, (&ti, f)) in t.iter().zip(frames).enumerate() {
            let at = |why: String| Error::field("path", format!("sample {}: {why}", i + 1));
            if !ti.is_finite() {
                return Err(at(format!("time {} is not a finite number", shown(ti))));
            }
            if i > 0 && ti <= t[i - 1] {
                return Err(at(format!(
                    "time {ti} s is not after the previous sample's {} s",
                    t[i - 1]
                )));
            }
            if f.translation
                .iter()
                .chain(f.rotation.iter())
                .any(|x| !x.is_finite())
            {
                return Err(at(
                    "the frame holds a value that is not a finite number".into()
                ));
            }
            let defect = (f.rotation.transpose() * f.rotation - Matrix3::identity()).amax();
            if defect > ROTATION_SLACK || f.rotation.determinant() < 0.0 {
                return Err(at(format!(
                    "the orientation is not a rotation (‖RᵀR − I‖ = {defect:.2e})"
                )));
            }
        }
        Ok(Self {
            space,
            t,
            position: frames.iter().map(|f| f.translation.into()).collect(),
            rotation: frames.iter().map(|f| rows(&f.rotation)).collect(),
        })
    }

    /// The path the tool of `robot` traces through the configurations `theta` at times `t`.
    pub fn of_joint_path(
        robot: &Robot,
        space: TaskSpace,
        t: &[f64],
        theta: &[Vec<f64>],
    ) -> Result<Self> {
        let frames: Vec<Frame> = theta.iter().map(|q| end_frame(robot, q)).collect();
        Self::new(space, t.to_vec(), &frames)
    }

    /// `samples` points equally spaced in time over `duration` s along the straight line from
    /// the pose of `robot` at `theta` to that pose moved by `offset` (m), orientation fixed;
    /// refused (naming `task`) when `space` does not fit the robot.
    pub fn line(
        robot: &Robot,
        space: TaskSpace,
        theta: &[f64],
        offset: Vector3<f64>,
        duration: f64,
        samples: usize,
    ) -> Result<Self> {
        space.check(robot)?;
        check_offset(space, "line", &offset)?;
        let start = end_frame(robot, theta);
        Self::generated(space, duration, samples, |s| Frame {
            rotation: start.rotation,
            translation: start.translation + offset * s,
        })
    }

    /// `samples` points equally spaced in time over `duration` s along the circular arc that
    /// turns the pose of `robot` at `theta` by `angle` (rad) about the axis through
    /// `start + centre` (m) along `axis`; the orientation turns with it.
    pub fn arc(
        robot: &Robot,
        space: TaskSpace,
        theta: &[f64],
        (centre, axis): (Vector3<f64>, Vector3<f64>),
        angle: f64,
        duration: f64,
        samples: usize,
    ) -> Result<Self> {
        space.check(robot)?;
        check_offset(space, "arc", &centre)?;
        if !(angle.is_finite() && angle != 0.0 && angle.abs() <= std::f64::consts::TAU) {
            return Err(Error::field(
                "arc",
                format!(
                    "the angle must be non-zero and at most 360° in size, got {}",
                    shown(angle.to_degrees())
                ),
            ));
        }
        let norm = axis.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(Error::field("arc", "the axis must be a non-zero vector"));
        }
        let axis = Unit::new_unchecked(axis / norm);
        if space == TaskSpace::Planar && axis.x.hypot(axis.y) > 1e-12 {
            return Err(Error::field(
                "arc",
                "a planar task's arc turns about the z axis",
            ));
        }
        let start = end_frame(robot, theta);
        let pivot = start.translation + centre;
        Self::generated(space, duration, samples, |s| {
            let r = Rotation3::from_axis_angle(&axis, angle * s).into_inner();
            Frame {
                rotation: r * start.rotation,
                translation: pivot + r * (start.translation - pivot),
            }
        })
    }

    fn generated(
        space: TaskSpace,
        duration: f64,
        samples: usize,
        at: impl Fn(f64) -> Frame,
    ) -> Result<Self> {
        if !(duration.is_finite() && duration > 0.0) {
            return Err(Error::field(
                "duration",
                format!(
                    "must be a positive number of seconds, got {}",
                    shown(duration)
                ),
            ));
        }
        if !(2..=MAX_PATH_SAMPLES).contains(&samples) {
            return Err(Error::field(
                "samples",
                format!("must be between 2 and {MAX_PATH_SAMPLES}, got {samples}"),
            ));
        }
        let last = (samples - 1) as f64;
        let t = (0..samples).map(|i| duration * i as f64 / last).collect();
        let frames: Vec<Frame> = (0..samples).map(|i| at(i as f64 / last)).collect();
        Self::new(space, t, &frames)
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Always false: a path holds at least two samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The sample times, s.
    pub fn times(&self) -> &[f64] {
        &self.t
    }

    /// The frame of sample `i`.
    pub fn frame(&self, i: usize) -> Frame {
        let r = &self.rotation[i];
        Frame {
            rotation: Matrix3::from_row_slice(r),
            translation: Vector3::from(self.position[i]),
        }
    }

    /// What the end effector must hold at sample `i`: the pose, or the position (planar and
    /// position tasks; a planar arm's tool height never changes).
    pub fn task(&self, i: usize) -> Task {
        match self.space {
            TaskSpace::Pose => Task::Pose(self.frame(i)),
            TaskSpace::Planar | TaskSpace::Position => {
                Task::Position(Vector3::from(self.position[i]))
            }
        }
    }

    /// Checks that this path fits `robot`: the task space does, and a planar path stays in
    /// the plane of the robot's tool height at `theta`. Errors name `path`.
    pub fn check(&self, robot: &Robot, theta: &[f64]) -> Result<()> {
        self.space.check(robot)?;
        if self.space == TaskSpace::Planar {
            let z = end_frame(robot, theta).translation.z;
            let scale = robot.length_scale().max(1.0);
            if let Some(i) = self
                .position
                .iter()
                .position(|p| (p[2] - z).abs() > 1e-9 * scale)
            {
                return Err(Error::field(
                    "path",
                    format!(
                        "sample {}: a planar task's points lie at the tool height z = {z} m, not at z = {} m",
                        i + 1,
                        self.position[i][2]
                    ),
                ));
            }
        }
        Ok(())
    }
}

fn check_offset(space: TaskSpace, what: &str, v: &Vector3<f64>) -> Result<()> {
    if v.iter().any(|x| !x.is_finite()) {
        return Err(Error::field(
            what,
            "holds a value that is not a finite number",
        ));
    }
    if space == TaskSpace::Planar && v.z != 0.0 {
        return Err(Error::field(
            what,
            format!("a planar task moves in x and y only, but z = {} m", v.z),
        ));
    }
    Ok(())
}
