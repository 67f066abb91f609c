//! The geometric Jacobian against finite differences of FK, DH conventions against each
//! other, and eq. 13 against finite differences of J.

mod common;

use ftarm::model::dh::Convention;
use ftarm::model::robot::Robot;
use ftarm::model::spec::{JointSpec, RobotSpec, ToolSpec};
use ftarm::reference::jacobian_derivative::{column_derivative, contract};
use ftarm::reference::kinematics::Kinematics;
use nalgebra::{Rotation3, Vector3, Vector6};
use rand::Rng;

#[test]
fn jacobian_matches_finite_differences_in_both_conventions() {
    let mut rng = common::rng(1);
    for convention in [Convention::Standard, Convention::Modified] {
        for n in [2, 3, 6, 7, 9, 32] {
            for _ in 0..20 {
                let robot = common::random_robot(&mut rng, n, convention);
                let theta = common::random_theta(&mut rng, n);
                let j = Kinematics::new(&robot, &theta).jacobian();
                let fd = common::fd_jacobian(&robot, &theta, 1e-6);
                let err = (j - &fd).abs().max();
                assert!(
                    err < 1e-7 * fd.abs().max().max(1.0),
                    "{convention:?} n={n}: {err}"
                );
            }
        }
    }
}

#[test]
fn standard_robot_and_its_modified_rewrite_have_the_same_jacobian() {
    let mut rng = common::rng(2);
    for _ in 0..50 {
        let std_robot = common::random_robot(&mut rng, 7, Convention::Standard);
        let s = std_robot.spec();
        // Row i of the modified table holds α_{i−1}, a_{i−1}, d_i; the last α_n, a_n move
        // into the tool: p_tool' = Tx(a_n) Rx(α_n) p_tool.
        let mut joints = Vec::new();
        for i in 0..7 {
            let (alpha_deg, a) = if i == 0 {
                (0.0, 0.0)
            } else {
                (s.joints[i - 1].alpha_deg, s.joints[i - 1].a)
            };
            joints.push(JointSpec {
                alpha_deg,
                a,
                ..s.joints[i].clone()
            });
        }
        let last = &s.joints[6];
        let tool = s.tool.map_or([0.0; 3], |t| t.position);
        let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), last.alpha_deg.to_radians());
        let t = rx * Vector3::from(tool) + Vector3::new(last.a, 0.0, 0.0);
        let mod_robot = Robot::new(RobotSpec {
            convention: Convention::Modified,
            joints,
            tool: Some(ToolSpec::at([t.x, t.y, t.z])),
            ..s.clone()
        })
        .expect("valid");
        let theta = common::random_theta(&mut rng, 7);
        let a = Kinematics::new(&std_robot, &theta);
        let b = Kinematics::new(&mod_robot, &theta);
        let err = (a.jacobian() - b.jacobian()).abs().max();
        assert!(err < 1e-12, "J differs by {err}");
        let dp = (a.end_effector.translation - b.end_effector.translation).norm();
        assert!(dp < 1e-12, "end effector differs by {dp}");
    }
}

#[test]
fn eq13_matches_finite_differences_of_the_jacobian() {
    let mut rng = common::rng(3);
    for convention in [Convention::Standard, Convention::Modified] {
        for _ in 0..20 {
            let robot = common::random_robot(&mut rng, 7, convention);
            let theta = common::random_theta(&mut rng, 7);
            let kin = Kinematics::new(&robot, &theta);
            let h = 1e-6;
            for i in 0..7 {
                let mut tp = theta.clone();
                let mut tm = theta.clone();
                tp[i] += h;
                tm[i] -= h;
                let fd = (Kinematics::new(&robot, &tp).jacobian()
                    - Kinematics::new(&robot, &tm).jacobian())
                    / (2.0 * h);
                for k in 0..7 {
                    let d = column_derivative(&kin, i, k);
                    let err = (d - fd.column(k)).abs().max();
                    assert!(err < 1e-7, "∂j_{k}/∂θ_{i}: {err}");
                }
            }
        }
    }
}

#[test]
fn linear_time_contraction_equals_the_sum_over_eq13() {
    let mut rng = common::rng(4);
    for n in [2, 7, 12] {
        let robot = common::random_robot(&mut rng, n, Convention::Standard);
        let theta = common::random_theta(&mut rng, n);
        let kin = Kinematics::new(&robot, &theta);
        let u = Vector6::from_fn(|_, _| rng.random_range(-1.0..1.0));
        let w: Vec<f64> = (0..n).map(|_| rng.random_range(-1.0..1.0)).collect();
        let mut fast = vec![0.0; n];
        contract(&kin, &u, &w, &mut fast);
        let slow: Vec<f64> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|k| w[k] * u.dot(&column_derivative(&kin, i, k)))
                    .sum()
            })
            .collect();
        assert!(common::max_abs_diff(&fast, &slow) < 1e-12);
    }
}

#[test]
fn joint_axes_are_unit_vectors_and_frames_are_rotations() {
    let mut rng = common::rng(5);
    let robot = common::random_robot(&mut rng, 7, Convention::Modified);
    let kin = Kinematics::new(&robot, &common::random_theta(&mut rng, 7));
    for z in &kin.axes {
        assert!((z.norm() - 1.0).abs() < 1e-14);
    }
    for f in &kin.frames {
        let e = (f.rotation.transpose() * f.rotation - nalgebra::Matrix3::identity())
            .abs()
            .max();
        assert!(e < 1e-14);
    }
}
