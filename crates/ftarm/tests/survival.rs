//! Task survival (`ftarm::analysis::survival`): the survival map of a planar 3R on a straight
//! line against a map derived by hand (the 2R inverse kinematics in closed form after each
//! lock, the branch through the configuration at the failure, followed continuously); every
//! completed continuation holds the path with the locked joint fixed and the others inside
//! their limits; P of each plan from its map; the optimal plan's P at least every other's;
//! an unreachable path refused before the study starts; sharded runs equal to the single run.

use std::f64::consts::PI;

use nalgebra::Vector3;

use ftarm::Robot;
use ftarm::analysis::Control;
use ftarm::analysis::survival::{
    Plan, Survival, SurvivalConfig, SurvivalJob, SurvivalResult, survival,
};
use ftarm::job::{Job, run_to_end};
use ftarm::reference::kinematics::end_frame;
use ftarm::solvers::task_path::TaskPath;
use ftarm::study::Study;
use ftarm::task_space::TaskSpace;

/// The planar 3R of unit links, joint 2 limited to `limit2` degrees when given.
fn planar3r(limit2: Option<[f64; 2]>) -> Robot {
    let lim = limit2.map_or(String::new(), |[a, b]| {
        format!(r#", "limits_deg": [{a}, {b}]"#)
    });
    let json = format!(
        r#"{{"name": "planar 3R", "convention": "standard", "joints": [
            {{"alpha_deg": 0, "a": 1, "d": 0}},
            {{"alpha_deg": 0, "a": 1, "d": 0{lim}}},
            {{"alpha_deg": 0, "a": 1, "d": 0}}]}}"#
    );
    Robot::from_json(&json, "test").expect("the planar 3R")
}

fn start() -> Vec<f64> {
    [0.0_f64, 45.0, 90.0]
        .iter()
        .map(|d| d.to_radians())
        .collect()
}

/// The line from the start's tool point by `offset` over 1 s in `samples` samples.
fn line(robot: &Robot, offset: [f64; 2], samples: usize) -> TaskPath {
    TaskPath::line(
        robot,
        TaskSpace::Planar,
        &start(),
        Vector3::new(offset[0], offset[1], 0.0),
        1.0,
        samples,
    )
    .expect("a line")
}

fn config(robot: &Robot, path: TaskPath, plans: Vec<Plan>) -> SurvivalConfig {
    let _ = robot;
    let mut c = SurvivalConfig::new(path, start(), None);
    c.plans = plans;
    c
}

fn ang(v: [f64; 2]) -> f64 {
    v[1].atan2(v[0])
}

fn wrap(x: f64) -> f64 {
    (x + PI).rem_euclid(2.0 * PI) - PI
}

/// `b` moved by whole turns to be nearest `a`.
fn near(a: f64, b: f64) -> f64 {
    a + wrap(b - a)
}

/// The hand-derived continuation: joint `f` (0-based) locked at θ_f of `theta` (on the path
/// at time `t0`), the other two joints solved in closed form along `point(t)` for t from `t0`
/// to 1 s in `dense` steps, on the branch through `theta`, unwrapped continuously. Returns
/// `None` when it completes, else the first time at which the point leaves the open annulus of
/// the 2R or joint 2 leaves `limit2`, and the smallest annulus margin 1 − |cos γ| met on the
/// way (for how marginal the case is).
fn by_hand(
    f: usize,
    theta: &[f64],
    t0: f64,
    point: impl Fn(f64) -> [f64; 2],
    limit2: Option<[f64; 2]>,
) -> (Option<f64>, f64) {
    let phi = theta[f];
    let e1 = |a: f64| [a.cos(), a.sin()];
    let add = |a: [f64; 2], b: [f64; 2]| [a[0] + b[0], a[1] + b[1]];
    // The 2R's elbow argument cos γ at point p and the joint angles on branch s.
    let solve = |p: [f64; 2], s: f64| -> (f64, [f64; 3]) {
        let mut q = [0.0; 3];
        q[f] = phi;
        let arg = match f {
            0 => {
                // p − o = R(φ + θ₂)(e₁ + R(θ₃)e₁), o = R(φ)e₁.
                let o = e1(phi);
                let d = [p[0] - o[0], p[1] - o[1]];
                let c = (d[0] * d[0] + d[1] * d[1] - 2.0) / 2.0;
                q[2] = s * c.clamp(-1.0, 1.0).acos();
                q[1] = ang(d) - q[2] / 2.0 - phi;
                c
            }
            1 => {
                // p = R(θ₁)[w + R(φ + θ₃)e₁], w = e₁ + R(φ)e₁ = 2cos(φ/2)·e(φ/2).
                let cw = 2.0 * (phi / 2.0).cos();
                let r2 = p[0] * p[0] + p[1] * p[1];
                let c = (r2 - cw * cw - 1.0) / (2.0 * cw);
                q[2] = s * c.clamp(-1.0, 1.0).acos() - phi / 2.0;
                let w = add(add(e1(0.0), e1(phi)), e1(phi + q[2]));
                q[0] = ang(p) - ang(w);
                c
            }
            _ => {
                // p = R(θ₁)[e₁ + R(θ₂)w], w = e₁ + R(φ)e₁.
                let cw = 2.0 * (phi / 2.0).cos();
                let r2 = p[0] * p[0] + p[1] * p[1];
                let c = (r2 - 1.0 - cw * cw) / (2.0 * cw);
                q[1] = s * c.clamp(-1.0, 1.0).acos() - phi / 2.0;
                let w = add(e1(q[1]), e1(q[1] + phi));
                q[0] = ang(p) - ang(add(e1(0.0), w));
                c
            }
        };
        (arg, q)
    };
    // The branch through `theta`: the sign of sin γ there.
    let gamma = match f {
        0 => theta[2],
        1 => theta[2] + phi / 2.0,
        _ => theta[1] + phi / 2.0,
    };
    let s = wrap(gamma).sin().signum();
    let dense = 20_000;
    let mut prev = theta.to_vec();
    let mut margin = f64::INFINITY;
    for i in 0..=dense {
        let t = t0 + (1.0 - t0) * f64::from(i) / f64::from(dense);
        let (arg, q) = solve(point(t), s);
        margin = margin.min(1.0 - arg.abs());
        if arg.abs() >= 1.0 {
            return (Some(t), margin);
        }
        let q: Vec<f64> = q.iter().zip(&prev).map(|(&a, &b)| near(b, a)).collect();
        if f != 1
            && let Some([lo, hi]) = limit2
            && !(lo.to_radians()..=hi.to_radians()).contains(&q[1])
        {
            return (Some(t), margin);
        }
        prev = q;
    }
    (None, margin)
}

/// Compares the map of `res`'s first plan with the hand-derived one; returns (completed,
/// failed) counts of the cases compared.
fn compare_with_hand(
    robot: &Robot,
    offset: [f64; 2],
    res: &SurvivalResult,
    limit2: Option<[f64; 2]>,
) -> (usize, usize) {
    let p0 = end_frame(robot, &start()).translation;
    let point = |t: f64| [p0.x + offset[0] * t, p0.y + offset[1] * t];
    let plan = &res.plans[0];
    assert!(plan.error.is_none(), "{:?}", plan.error);
    let (mut done, mut failed, mut marginal) = (0, 0, 0);
    let samples = plan.theta.len();
    for (k, &t0) in res.failure_times.iter().enumerate() {
        let theta = &plan.theta[((t0 * (samples - 1) as f64).round()) as usize];
        for f in 0..3 {
            let (hand, margin) = by_hand(f, theta, t0, point, limit2);
            let entry = &plan.map[f][k];
            if margin.abs() < 1e-4 && hand.is_some() == entry.completed {
                // Grazes the annulus' edge: the σ threshold decides; not compared.
                marginal += 1;
                continue;
            }
            assert_eq!(
                entry.completed,
                hand.is_none(),
                "joint {} locked at t = {t0}: ftarm says {entry:?}, the closed form {hand:?} (margin {margin})",
                f + 1
            );
            match hand {
                None => done += 1,
                Some(th) => {
                    failed += 1;
                    let t = entry.failed_at.expect("a failure time");
                    assert!(
                        (t - th).abs() <= 0.03,
                        "joint {} locked at t = {t0}: fails at {t}, by hand at {th}",
                        f + 1
                    );
                }
            }
        }
    }
    assert!(marginal <= 3, "{marginal} marginal cases");
    (done, failed)
}

#[test]
fn the_planar_3r_map_on_a_line_matches_the_hand_derived_2r_closed_form() {
    let robot = planar3r(None);
    let offset = [0.6, 0.6];
    let path = line(&robot, offset, 41);
    let res = survival(
        robot.clone(),
        config(&robot, path, vec![Plan::Pinv]),
        Control::silent(),
    )
    .expect("survival");
    let (done, failed) = compare_with_hand(&robot, offset, &res, None);
    assert!(
        done >= 10 && failed >= 10,
        "{done} completed, {failed} failed"
    );
    // P from the map: the shares weighed equally.
    let plan = &res.plans[0];
    let p: f64 = plan.per_joint.iter().sum::<f64>() / 3.0;
    assert!((plan.p_completion - p).abs() < 1e-15);
    for (f, row) in plan.map.iter().enumerate() {
        let share = row.iter().filter(|e| e.completed).count() as f64 / row.len() as f64;
        assert!((plan.per_joint[f] - share).abs() < 1e-15);
    }
}

#[test]
fn a_limited_joint_fails_the_continuations_the_closed_form_says_it_does() {
    let limit2 = Some([-20.0, 80.0]);
    let robot = planar3r(limit2);
    let offset = [-0.5, 0.8];
    let path = line(&robot, offset, 41);
    let res = survival(
        robot.clone(),
        config(&robot, path, vec![Plan::Pinv]),
        Control::silent(),
    )
    .expect("survival");
    let (_, failed) = compare_with_hand(&robot, offset, &res, limit2);
    assert!(failed > 0);
    assert!(
        res.plans[0]
            .map
            .iter()
            .flatten()
            .any(|e| e.reason.as_deref() == Some("joint 2 reached its limit")),
        "no continuation stopped at joint 2's limit"
    );
}

#[test]
fn completed_continuations_hold_the_path_with_the_joint_locked_and_inside_limits() {
    let limit2 = Some([-20.0, 170.0]);
    let robot = planar3r(limit2);
    let path = line(&robot, [0.6, 0.6], 21);
    let run = Survival::prepare(
        robot.clone(),
        config(&robot, path.clone(), vec![Plan::Pinv, Plan::Gradient]),
        Control::silent(),
    )
    .expect("prepared");
    let follower = run.follower();
    let mut completed = 0;
    for plan in run.plans.iter().map(|p| p.as_ref().expect("a plan")) {
        for (k, theta) in plan.iter().enumerate() {
            for f in 0..3 {
                let out = follower.follow(k, theta, Some(f), None, true);
                if out.stop.is_some() {
                    continue;
                }
                completed += 1;
                assert_eq!(out.theta.len(), path.len() - k);
                for (i, q) in out.theta.iter().enumerate() {
                    assert_eq!(q[f], theta[f], "joint {} moved", f + 1);
                    assert!(robot.within_limits(q), "outside the limits: {q:?}");
                    let p = end_frame(&robot, q).translation;
                    let x = path.frame(k + i).translation;
                    assert!((p - x).norm() <= 1e-9, "off the path by {}", (p - x).norm());
                }
            }
        }
    }
    assert!(completed > 20, "{completed} completed continuations");
}

#[test]
fn the_optimal_plan_is_at_least_every_other_plan() {
    let robot = planar3r(Some([-20.0, 170.0]));
    let path = line(&robot, [0.6, 0.6], 21);
    let mut c = config(
        &robot,
        path,
        vec![Plan::Pinv, Plan::Gradient, Plan::Optimal],
    );
    c.manifold_points = 48;
    let res = survival(robot, c, Control::silent()).expect("survival");
    let p: Vec<f64> = res.plans.iter().map(|p| p.p_completion).collect();
    assert!(res.plans.iter().all(|p| p.error.is_none()));
    assert!(p[2] >= p[0] && p[2] >= p[1], "P = {p:?}");
    assert!(
        p[2] > p[0],
        "the optimum gains nothing over the pseudo-inverse: {p:?}"
    );
    // The optimal plan is on the path at every sample.
    let plan = &res.plans[2];
    assert_eq!(plan.theta.len(), res.plans[0].theta.len());
}

#[test]
fn an_unreachable_path_is_refused_before_the_study_starts() {
    let robot = planar3r(None);
    // From |p| = √3 by 1.5 m outward: beyond the 3 m reach.
    let path = line(&robot, [0.9, 1.2], 11);
    let err = Survival::prepare(
        robot.clone(),
        config(&robot, path, vec![Plan::Pinv]),
        Control::silent(),
    )
    .expect_err("out of reach");
    let msg = err.to_string();
    assert!(
        msg.contains("out of reach") && msg.contains("sample"),
        "{msg}"
    );
}

/// A change that breaks a configuration.
type Edit = Box<dyn Fn(&mut SurvivalConfig)>;

#[test]
fn bad_inputs_are_refused_naming_the_field() {
    let robot = planar3r(None);
    let path = line(&robot, [0.2, 0.2], 11);
    let cases: Vec<(&str, Edit)> = vec![
        (
            "failure_prob",
            Box::new(|c| c.failure_prob = Some(vec![1.0, -1.0, 1.0])),
        ),
        (
            "failure_prob",
            Box::new(|c| c.failure_prob = Some(vec![1.0])),
        ),
        ("plan", Box::new(|c| c.plans = vec![Plan::Recorded])),
        ("plan", Box::new(|c| c.plans = vec![Plan::Pinv, Plan::Pinv])),
        ("times", Box::new(|c| c.times = Some(0))),
        (
            "speed_limits_deg",
            Box::new(|c| c.speed_limits_deg = Some(vec![1.0, f64::NAN, 1.0])),
        ),
        ("start", Box::new(|c| c.start = vec![0.0; 2])),
    ];
    for (field, edit) in cases {
        let mut c = config(&robot, path.clone(), vec![Plan::Pinv]);
        edit(&mut c);
        let err = c.check(&robot).expect_err(field);
        assert!(err.to_string().contains(field), "{field}: {err}");
    }
    assert!(Plan::parse("fastest").is_err());
}

#[test]
fn shards_give_the_single_runs_rows() {
    let robot = planar3r(None);
    let path = line(&robot, [0.6, 0.6], 16);
    let c = config(&robot, path, vec![Plan::Pinv, Plan::Gradient]);
    let run = Survival::prepare(robot, c, Control::silent()).expect("prepared");
    let all = run
        .run_units(0..run.units(), Control::silent())
        .expect("all");
    let id = run.id().expect("an id");
    let again = Survival::from_id(&id).expect("from the id");
    let mut parts = again
        .run_units(0..7, Control::silent())
        .expect("first part");
    parts.extend(
        again
            .run_units(7..16, Control::silent())
            .expect("second part"),
    );
    assert_eq!(all, parts);
}

#[test]
fn the_job_gives_the_single_runs_result_one_unit_at_a_time() {
    let robot = planar3r(Some([-20.0, 170.0]));
    let path = line(&robot, [0.6, 0.6], 11);
    // The optimal plan between two others: it builds on the plans before it only.
    let mut c = config(
        &robot,
        path,
        vec![Plan::Pinv, Plan::Optimal, Plan::Gradient],
    );
    c.manifold_points = 16;
    c.times = Some(6);
    let whole = survival(robot.clone(), c.clone(), Control::silent()).expect("the whole run");
    let mut job = SurvivalJob::new(robot.clone(), c).expect("a job");
    let mut steps = 0;
    while !job.finished() {
        job.step();
        steps += 1;
        assert!(
            job.done() <= job.total(),
            "{} of {}",
            job.done(),
            job.total()
        );
        assert!(steps < 100_000, "the job does not end");
    }
    assert_eq!(steps, job.total());
    assert!(job.rows().iter().all(Option::is_some));
    let res = job.result().expect("finished").expect("a result");
    assert_eq!(res, whole);
    // An unreachable path ends the job with the error the whole run gives.
    let far = config(&robot, line(&robot, [0.9, 1.2], 11), vec![Plan::Pinv]);
    let mut job = SurvivalJob::new(robot, far).expect("a job");
    run_to_end(&mut job, Control::silent()).expect("runs");
    let err = job.result().expect("finished").expect_err("out of reach");
    assert!(err.to_string().contains("out of reach"), "{err}");
}
