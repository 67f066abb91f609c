//! Shared helpers for the integration tests: seeded random arms and configurations, and
//! finite differences.
#![allow(dead_code, reason = "each test binary uses a different subset")]

use ftarm::model::dh::Convention;
use ftarm::model::robot::Robot;
use ftarm::model::spec::{JointSpec, RobotSpec, ToolSpec};
use ftarm::reference::kinematics::Kinematics;
use ftarm::spatial::frame::Frame;
use ftarm::spatial::pose_error::rotation_vector;
use nalgebra::{Matrix6xX, Vector6};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

/// A seeded generator.
pub fn rng(seed: u64) -> SmallRng {
    SmallRng::seed_from_u64(seed)
}

/// Degrees to radians, element-wise.
pub fn radians(deg: &[f64]) -> Vec<f64> {
    deg.iter().map(|d| d.to_radians()).collect()
}

/// A random configuration in (−π, π]ⁿ.
pub fn random_theta(rng: &mut SmallRng, n: usize) -> Vec<f64> {
    (0..n)
        .map(|_| rng.random_range(-std::f64::consts::PI..std::f64::consts::PI))
        .collect()
}

/// A random n-joint arm in the given convention, with random twists, lengths, offsets and tool.
pub fn random_robot(rng: &mut SmallRng, n: usize, convention: Convention) -> Robot {
    let joints = (0..n)
        .map(|_| JointSpec {
            alpha_deg: if rng.random_bool(0.5) {
                [-90.0, 90.0, 0.0][rng.random_range(0..3)]
            } else {
                rng.random_range(-180.0..180.0)
            },
            a: rng.random_range(-1.0..1.0),
            d: rng.random_range(-1.0..1.0),
            theta_offset_deg: rng.random_range(-30.0..30.0),
            limits_deg: None,
            name: None,
        })
        .collect();
    let spec = RobotSpec {
        name: "random".into(),
        description: None,
        convention,
        joints,
        base: None,
        tool: Some(ToolSpec::at([0, 1, 2].map(|_| rng.random_range(-0.5..0.5)))),
        home_deg: None,
        length_scale: None,
    };
    Robot::new(spec).expect("random robot is valid")
}

/// Central finite-difference Jacobian of the end-effector pose (linear rows on top).
pub fn fd_jacobian(robot: &Robot, theta: &[f64], h: f64) -> Matrix6xX<f64> {
    let n = robot.dof();
    let mut j = Matrix6xX::zeros(n);
    for i in 0..n {
        let mut tp = theta.to_vec();
        let mut tm = theta.to_vec();
        tp[i] += h;
        tm[i] -= h;
        let ep: Frame = Kinematics::new(robot, &tp).end_effector;
        let em: Frame = Kinematics::new(robot, &tm).end_effector;
        let dp = (ep.translation - em.translation) / (2.0 * h);
        let w = rotation_vector(&(ep.rotation * em.rotation.transpose())) / (2.0 * h);
        j.set_column(i, &Vector6::new(dp.x, dp.y, dp.z, w.x, w.y, w.z));
    }
    j
}

/// Central finite-difference gradient of a scalar function of θ.
pub fn fd_gradient(theta: &[f64], h: f64, f: impl Fn(&[f64]) -> f64) -> Vec<f64> {
    (0..theta.len())
        .map(|i| {
            let mut tp = theta.to_vec();
            let mut tm = theta.to_vec();
            tp[i] += h;
            tm[i] -= h;
            (f(&tp) - f(&tm)) / (2.0 * h)
        })
        .collect()
}

/// Largest absolute entry-wise difference.
pub fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "length mismatch");
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}
