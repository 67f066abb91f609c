//! The whole self-motion manifold (issue 16's core): the loop through the paper's design
//! configuration closes with every point on the pose, K along it is ≥ the stepper's optimum,
//! PA-10's loops have K ≡ 0, a locked joint leaves a single point, and other components of the
//! same pose are found and traced.

use ftarm::analysis::Control;
use ftarm::analysis::self_motion_manifold::{
    CurveEnd, ManifoldConfig, ManifoldTask, trace_manifold,
};
use ftarm::solvers::ik::{NewtonOptions, Task, end_frame, newton};
use ftarm::solvers::sampling::{config_distance, wrap_angle};
use ftarm::spatial::pose_error::{error_norms, pose_error};
use ftarm::{Arm, Stepper, StepperConfig, preset};

fn deg(d: &[f64]) -> Vec<f64> {
    d.iter().map(|x| x.to_radians()).collect()
}

const EQ18: [f64; 7] = [0.0, 23.0, 132.0, 316.0, 307.0, 273.0, 114.0];

#[test]
fn the_loop_through_eq_18_closes_on_the_pose_and_holds_the_steppers_optimum() {
    let robot = preset("optimized").expect("preset");
    let start = deg(&EQ18);
    let m = trace_manifold(
        &robot,
        &start,
        &ManifoldConfig::default(),
        Control::silent(),
    )
    .expect("traces");
    assert_eq!(m.nullity, 1);
    let c = &m.components[0];
    assert!(c.closed, "ends {:?}", c.ends);
    assert_eq!(c.ends, [CurveEnd::Closed, CurveEnd::Closed]);
    assert!(c.points.len() > 50, "{} points", c.points.len());
    let pose = end_frame(&robot, &start);
    for p in &c.points {
        let (ep, eo) = error_norms(&pose_error(&pose, &end_frame(&robot, &p.theta)));
        assert!(
            ep < 1e-9 && eo < 1e-9,
            "pose error {ep:e} m, {eo:e} rad at s = {}",
            p.s
        );
    }
    // Consecutive points are steps of at most 0.05 rad, the last closes onto the first.
    for w in c.points.windows(2) {
        assert!(config_distance(&w[0].theta, &w[1].theta) <= 0.05 * 1.5 + 1e-9);
    }
    let (k_max, k_min, k_mean) = c.k_stats();
    assert!(k_max >= 0.366_752 - 1e-6 && k_min <= k_mean && k_mean <= k_max);
    // From several points of the loop, the stepper ends on the loop (to 1e-6, measured from
    // the nearest traced point along the curve and corrected onto the pose) with a K that the
    // loop's own maximum (refined by the max-min ascent down to 1e-10 rad steps) is at least
    // to 1e-9. (With the ascent stopping at 1e-7 rad steps, the stepper's end from the app's
    // default start passed the loop's best by 3.2e-8.)
    let arm = Arm::new(robot.clone());
    let task = Task::Pose(pose);
    for i in (0..c.points.len()).step_by(c.points.len() / 5) {
        let mut stepper = Stepper::new(
            robot.clone(),
            c.points[i].theta.clone(),
            &[],
            StepperConfig::default(),
        )
        .expect("stepper");
        let _ = stepper.run(5000, |_| false);
        let end = stepper.theta().to_vec();
        let k_end = arm.k(&end);
        assert!(
            k_max >= k_end - 1e-9,
            "loop max {k_max} < stepper's {k_end}"
        );
        let (j, _) = c
            .points
            .iter()
            .enumerate()
            .map(|(j, p)| (j, config_distance(&p.theta, &end)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("points");
        let (a, b) = (
            &c.points[j.saturating_sub(1)].theta,
            &c.points[(j + 1).min(c.points.len() - 1)].theta,
        );
        let t: Vec<f64> = a.iter().zip(b).map(|(x, y)| wrap_angle(y - x)).collect();
        let tt: f64 = t.iter().map(|x| x * x).sum();
        // Slide along the curve towards the stepper's end: a chord step, then back onto the
        // pose (Newton's correction is orthogonal to the curve); three rounds converge.
        let mut on = c.points[j].theta.clone();
        for _ in 0..3 {
            let along: f64 = end
                .iter()
                .zip(&on)
                .zip(&t)
                .map(|((e, p), d)| wrap_angle(e - p) * d)
                .sum::<f64>()
                / tt;
            let guess: Vec<f64> = on.iter().zip(&t).map(|(p, d)| p + along * d).collect();
            on = newton(&arm, &task, guess, NewtonOptions::CORRECT).expect("corrects");
        }
        let gap = config_distance(&on, &end);
        assert!(gap < 1e-6, "the stepper's end is {gap:e} rad off the loop");
    }
}

#[test]
fn pa10_loops_have_k_zero_everywhere() {
    let robot = preset("pa10").expect("preset");
    let start = deg(&[10.0, 30.0, -20.0, 70.0, 15.0, -40.0, 25.0]);
    let m = trace_manifold(
        &robot,
        &start,
        &ManifoldConfig::default(),
        Control::silent(),
    )
    .expect("traces");
    let c = &m.components[0];
    assert!(c.points.len() > 20);
    for p in &c.points {
        assert!(p.k.abs() < 1e-12, "K = {} at s = {}", p.k, p.s);
        assert_eq!(p.worst, 3, "the elbow failure");
    }
}

#[test]
fn a_locked_joint_leaves_one_point_and_positions_are_sampled() {
    let robot = preset("optimized").expect("preset");
    let start = deg(&EQ18);
    let locked = ManifoldConfig {
        locked: vec![3],
        ..ManifoldConfig::default()
    };
    let m = trace_manifold(&robot, &start, &locked, Control::silent()).expect("traces");
    assert_eq!(m.nullity, 0);
    assert_eq!(m.components.len(), 1);
    assert_eq!(m.components[0].points.len(), 1);
    assert!(
        m.note
            .as_deref()
            .is_some_and(|n| n.contains("no self-motion"))
    );
    let position = ManifoldConfig {
        task: ManifoldTask::Position,
        max_points: 400,
        ..ManifoldConfig::default()
    };
    let m = trace_manifold(&robot, &start, &position, Control::silent()).expect("samples");
    assert_eq!(m.nullity, 4);
    assert!(m.components[0].sampled && m.components[0].points.len() > 50);
    let p0 = end_frame(&robot, &start).translation;
    for p in &m.components[0].points {
        assert!((end_frame(&robot, &p.theta).translation - p0).norm() < 1e-9);
    }
}

#[test]
fn other_components_of_the_same_pose_are_found_and_traced() {
    let robot = preset("optimized").expect("preset");
    let start = deg(&EQ18);
    let cfg = ManifoldConfig {
        starts: 48,
        ..ManifoldConfig::default()
    };
    let m = trace_manifold(&robot, &start, &cfg, Control::silent()).expect("traces");
    assert!(m.components.len() >= 2, "{} components", m.components.len());
    let pose = end_frame(&robot, &start);
    for (i, c) in m.components.iter().enumerate() {
        for p in &c.points {
            let (ep, eo) = error_norms(&pose_error(&pose, &end_frame(&robot, &p.theta)));
            assert!(ep < 1e-9 && eo < 1e-9, "component {i}");
        }
        // Distinct: no point of a later component lies on an earlier one.
        for earlier in &m.components[..i] {
            let gap = c
                .points
                .iter()
                .flat_map(|p| {
                    earlier
                        .points
                        .iter()
                        .map(|q| config_distance(&p.theta, &q.theta))
                })
                .fold(f64::INFINITY, f64::min);
            assert!(gap > 0.05, "component {i} touches an earlier one ({gap})");
        }
    }
}
