//! What the end effector must do while a solver moves the arm: reach or hold a full pose
//! (m = 6) or a position only (m = 3), and the residual e that Newton drives to zero (the
//! pose-error term of eq. 8's footnote 1).

use nalgebra::{Rotation3, Vector3, Vector6};

use crate::kernel::ChainEval;
use crate::model::robot::Robot;
use crate::reference::kinematics::end_frame;
use crate::spatial::frame::Frame;
use crate::spatial::pose_error::{pose_error, rotation_vector};

/// The end effector's task: a full pose or a position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Task {
    /// Position and orientation of the end-effector frame.
    Pose(Frame),
    /// Position of the tool point only.
    Position(Vector3<f64>),
}

impl Task {
    /// Task dimension m: the rows of J it constrains (all six, or the three linear ones).
    pub fn dim(&self) -> usize {
        match self {
            Self::Pose(_) => 6,
            Self::Position(_) => 3,
        }
    }

    /// The task `robot` performs at `theta`, of the same kind as `self`.
    #[must_use]
    pub fn at(&self, robot: &Robot, theta: &[f64]) -> Self {
        match self {
            Self::Pose(_) => Self::Pose(end_frame(robot, theta)),
            Self::Position(_) => Self::Position(end_frame(robot, theta).translation),
        }
    }

    /// The task at fraction `t` ∈ [0, 1] of the straight path from `a` to `b` (linear in
    /// position, geodesic in orientation); `b` when the two are of different kinds.
    pub fn between(a: &Self, b: &Self, t: f64) -> Self {
        match (a, b) {
            (Self::Pose(fa), Self::Pose(fb)) => {
                let w = rotation_vector(&(fb.rotation * fa.rotation.transpose()));
                let r = Rotation3::from_scaled_axis(w * t).into_inner() * fa.rotation;
                Self::Pose(Frame {
                    rotation: r,
                    translation: fa.translation.lerp(&fb.translation, t),
                })
            }
            (Self::Position(pa), Self::Position(pb)) => Self::Position(pa.lerp(pb, t)),
            _ => *b,
        }
    }

    /// How far apart `a` and `b` are: (m, rad of the rotation between them); `None` when
    /// they are of different kinds.
    pub fn distance(a: &Self, b: &Self) -> Option<(f64, f64)> {
        match (a, b) {
            (Self::Pose(fa), Self::Pose(fb)) => Some((
                (fb.translation - fa.translation).norm(),
                rotation_vector(&(fb.rotation * fa.rotation.transpose())).norm(),
            )),
            (Self::Position(pa), Self::Position(pb)) => Some(((pb - pa).norm(), 0.0)),
            _ => None,
        }
    }

    /// The residual at an evaluated configuration: `[Δp; ω]` of [`pose_error`] for a pose,
    /// `[Δp; 0]` for a position.
    pub fn residual(&self, eval: &ChainEval) -> Vector6<f64> {
        match self {
            Self::Pose(target) => pose_error(target, &eval.end_effector()),
            Self::Position(p) => Vector6::new(
                p.x - eval.end[0],
                p.y - eval.end[1],
                p.z - eval.end[2],
                0.0,
                0.0,
                0.0,
            ),
        }
    }
}
