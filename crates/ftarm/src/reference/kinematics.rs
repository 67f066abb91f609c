//! Forward kinematics of every DH frame and the 6×n geometric Jacobian in the world frame,
//! linear rows on top and angular rows below (the ordering of eq. 12). The robot's base frame
//! places DH frame 0 in the world and its tool frame the end effector in frame n; neither
//! changes a singular value (a base rotation turns both row blocks of J alike).

use nalgebra::{Matrix6xX, Vector3};

use crate::model::dh::Convention;
use crate::model::robot::Robot;
use crate::spatial::frame::Frame;

/// The 6×n geometric Jacobian: `[z_k × p_k; z_k]` per column (eq. 1).
pub type Jacobian = Matrix6xX<f64>;

/// Forward kinematics at one configuration: every frame, every joint axis, the end effector.
#[derive(Debug, Clone)]
pub struct Kinematics {
    /// `T_0 … T_n`: the base frame followed by the pose of each DH frame (world frame).
    pub frames: Vec<Frame>,
    /// Unit rotation axis z_k of joint k (world frame).
    pub axes: Vec<Vector3<f64>>,
    /// A point on the axis of joint k (world frame).
    pub axis_points: Vec<Vector3<f64>>,
    /// End-effector frame: frame n composed with the robot's tool frame.
    pub end_effector: Frame,
    /// The robot's length scale L (m): [`Self::jacobian`]'s linear rows are divided by it.
    pub length_scale: f64,
}

impl Kinematics {
    /// FK of `robot` at `theta` (rad, length n; the caller checks it with [`Robot::check_theta`]).
    pub fn new(robot: &Robot, theta: &[f64]) -> Self {
        let n = robot.dof();
        debug_assert_eq!(theta.len(), n, "theta has the wrong length");
        let convention = robot.convention();
        let mut frames = Vec::with_capacity(n + 1);
        let mut axes = Vec::with_capacity(n);
        let mut axis_points = Vec::with_capacity(n);
        let mut current = *robot.base();
        frames.push(current);
        for (joint, &t) in robot.joints().iter().zip(theta) {
            if convention == Convention::Standard {
                axes.push(current.z_axis());
                axis_points.push(current.translation);
            }
            current = current.compose(&joint.transform(convention, t));
            if convention == Convention::Modified {
                axes.push(current.z_axis());
                axis_points.push(current.translation);
            }
            frames.push(current);
        }
        let end_effector = current.compose(robot.tool_frame());
        Self {
            frames,
            axes,
            axis_points,
            end_effector,
            length_scale: robot.length_scale(),
        }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.axes.len()
    }

    /// p_k: the vector from a point on joint k's axis to the end effector (eq. 12).
    pub fn lever(&self, k: usize) -> Vector3<f64> {
        self.end_effector.translation - self.axis_points[k]
    }

    /// p_k / L: the lever in units of the length scale, as J and ∂J/∂θ (eq. 13) use it.
    pub fn scaled_lever(&self, k: usize) -> Vector3<f64> {
        self.lever(k) / self.length_scale
    }

    /// The geometric Jacobian in the world frame, its linear rows divided by the length
    /// scale L (unchanged, bit for bit, at L = 1).
    pub fn jacobian(&self) -> Jacobian {
        let n = self.dof();
        let mut j = Jacobian::zeros(n);
        for k in 0..n {
            let z = self.axes[k];
            let lin = z.cross(&self.scaled_lever(k));
            j.fixed_view_mut::<3, 1>(0, k).copy_from(&lin);
            j.fixed_view_mut::<3, 1>(3, k).copy_from(&z);
        }
        j
    }
}

/// The end-effector frame in the world (base · T_1 ⋯ T_n · tool) by composing the DH
/// transforms, without allocation.
pub fn end_frame(robot: &Robot, theta: &[f64]) -> Frame {
    let conv = robot.convention();
    let mut f = *robot.base();
    for (j, &t) in robot.joints().iter().zip(theta) {
        f = f.compose(&j.transform(conv, t));
    }
    f.compose(robot.tool_frame())
}
