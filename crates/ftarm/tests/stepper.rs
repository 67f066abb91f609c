//! The eq. 8 stepper: keeps the pose, never lowers ρK + I, holds locked joints, converges.

mod common;

use ftarm::kernel::FaultKernel;
use ftarm::linalg::damped_pinv::damped_solve;
use ftarm::linalg::svd::Svd6;
use ftarm::model::presets::preset;
use ftarm::reference::kinematics::Kinematics;
use ftarm::solvers::{GramSolver, project_svd};
use ftarm::spatial::pose_error::{error_norms, pose_error};
use ftarm::stepper::{
    FAST_SOLVE_SIGMA, Finish, SINGULAR_SIGMA, StepOutcome, Stepper, StepperConfig,
};
use nalgebra::{Dyn, OMatrix, U6, Vector6};
use rand::{Rng, SeedableRng};

#[test]
fn stepper_keeps_the_pose_and_never_lowers_the_objective() {
    let mut rng = common::rng(40);
    for name in ["modified", "optimized", "pa10"] {
        let robot = preset(name).expect("preset");
        for _ in 0..15 {
            let theta = common::random_theta(&mut rng, 7);
            let start_pose = Kinematics::new(&robot, &theta).end_effector;
            let mut s =
                Stepper::new(robot.clone(), theta, &[], StepperConfig::default()).expect("stepper");
            let mut last = s.objective();
            for _ in 0..400 {
                match s.step() {
                    StepOutcome::Moved { objective, length } => {
                        assert!(
                            objective >= last,
                            "{name}: ρK+I fell from {last} to {objective}"
                        );
                        assert!(length > 0.0 && length <= 0.1 + 1e-12);
                        last = objective;
                        let now = Kinematics::new(&robot, s.theta()).end_effector;
                        let (ep, eo) = error_norms(&pose_error(&start_pose, &now));
                        assert!(
                            ep <= 1e-8 && eo <= 1e-8,
                            "{name}: pose drift {ep} m {eo} rad"
                        );
                    }
                    StepOutcome::Finished(f) => {
                        assert!(f.is_converged() || f == Finish::Singular, "{name}: {f:?}");
                        break;
                    }
                }
            }
            let (ep, eo) = s.max_pose_error();
            assert!(ep <= 1e-8 && eo <= 1e-8);
            assert!(s.theta().iter().all(|t| t.is_finite()));
        }
    }
}

#[test]
fn selfmotion_raises_k_on_the_table3_arm_and_converges() {
    let robot = preset("optimized").expect("preset");
    let theta = common::radians(&[10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0]);
    let mut s = Stepper::new(robot, theta, &[], StepperConfig::default()).expect("stepper");
    let k0 = s.measures().k;
    let summary = s.run(10_000, |_| false);
    let finish = summary.finish.expect("converges within 10 000 steps");
    assert!(finish.is_converged(), "{finish:?}");
    assert!(s.measures().k > k0 + 0.02, "K {k0} → {}", s.measures().k);
    // Converged means no further step is accepted.
    assert_eq!(s.step(), StepOutcome::Finished(finish));
}

#[test]
fn locked_joints_do_not_move() {
    let robot = preset("optimized").expect("preset");
    let mut rng = common::rng(41);
    // With one joint locked, 6 free joints of a 6-D task have no self-motion.
    let theta = common::random_theta(&mut rng, 7);
    let mut s = Stepper::new(robot.clone(), theta.clone(), &[3], StepperConfig::default())
        .expect("stepper");
    assert_eq!(s.step(), StepOutcome::Finished(Finish::NoSelfMotion));
    assert_eq!(s.theta(), theta.as_slice());
    // Two or three locked (five or four free columns: rank < 6) is no self-motion too, not
    // a singularity.
    for locked in [&[1, 3][..], &[0, 2, 5][..]] {
        let mut s = Stepper::new(
            robot.clone(),
            theta.clone(),
            locked,
            StepperConfig::default(),
        )
        .expect("stepper");
        assert_eq!(
            s.step(),
            StepOutcome::Finished(Finish::NoSelfMotion),
            "{locked:?}"
        );
        assert_eq!(s.theta(), theta.as_slice());
    }
    // An 8-joint arm with one joint locked still moves, but never the locked joint.
    let mut rng = common::rng(42);
    let arm = common::random_robot(&mut rng, 8, ftarm::model::dh::Convention::Standard);
    let theta = common::random_theta(&mut rng, 8);
    let mut s = Stepper::new(arm, theta.clone(), &[2], StepperConfig::default()).expect("stepper");
    let summary = s.run(200, |_| false);
    assert!(summary.steps > 0);
    assert_eq!(s.theta()[2], theta[2]);
    assert!(s.theta().iter().zip(&theta).any(|(a, b)| a != b));
}

#[test]
fn stepper_stops_cleanly_at_a_singularity() {
    // PA-10 home [0 0 0 −90 0 0 0] has joints 5 and 7 aligned: J is singular.
    let robot = preset("pa10").expect("preset");
    let home = robot.home().to_vec();
    let mut s = Stepper::new(robot, home.clone(), &[], StepperConfig::default()).expect("stepper");
    assert_eq!(s.step(), StepOutcome::Finished(Finish::Singular));
    assert_eq!(s.theta(), home.as_slice());
}

#[test]
fn bad_stepper_arguments_are_rejected() {
    let robot = preset("optimized").expect("preset");
    let home = robot.home().to_vec();
    let err = Stepper::new(robot.clone(), home.clone(), &[7], StepperConfig::default())
        .expect_err("joint 8");
    assert!(err.to_string().contains("joint 8 does not exist"), "{err}");
    let err = Stepper::new(robot.clone(), vec![0.0; 3], &[], StepperConfig::default())
        .expect_err("length");
    assert!(err.to_string().contains("expected 7 joint angles"), "{err}");
    let config = StepperConfig {
        rho: f64::NAN,
        ..StepperConfig::default()
    };
    let err = Stepper::new(robot, home, &[], config).expect_err("rho");
    assert!(err.to_string().starts_with("rho"), "{err}");
}

/// The stepper's fast nullspace projection and Newton solve (Gram matrix, one LDLᵀ) equal the
/// SVD ones wherever it uses them (σ₆ ≥ FAST_SOLVE_SIGMA).
#[test]
fn gram_projection_and_solve_equal_the_svd_ones() {
    let mut rng = common::rng(43);
    let mut checked = 0;
    let mut max_ratio: f64 = 0.0;
    for name in ["modified", "optimized", "pa10"] {
        let robot = preset(name).expect("preset");
        let kernel = FaultKernel::new(&robot);
        for _ in 0..2000 {
            let theta = common::random_theta(&mut rng, 7);
            let eval = kernel.evaluate(&theta);
            let cols = &eval.columns[..7];
            let j = OMatrix::<f64, U6, Dyn>::from_fn(7, |r, c| cols[c][r]);
            let svd = Svd6::new(&j);
            if svd.sigma_min6() < FAST_SOLVE_SIGMA {
                continue;
            }
            let solver = GramSolver::new(cols).expect("positive definite above FAST_SOLVE_SIGMA");
            let g: Vec<f64> = (0..7).map(|_| rng.random_range(-1.0..1.0)).collect();
            let (mut fast, mut exact) = ([0.0; 7], [0.0; 7]);
            solver.project(&g, &mut fast);
            project_svd(&svd, &g, &mut exact);
            let scale = g.iter().map(|x| x * x).sum::<f64>().sqrt();
            let diff = common::max_abs_diff(&fast, &exact);
            assert!(
                diff <= 1e-12 * scale,
                "{name} at {theta:?}: projection differs by {diff:e} (σ₆ {:e})",
                svd.sigma_min6()
            );
            // The projection is idempotent and lands in the nullspace.
            let jd = &j * nalgebra::DVector::from_column_slice(&fast);
            assert!(jd.norm() <= 1e-12 * scale, "J·(I − J⁺J)g = {:e}", jd.norm());
            let e = Vector6::from_fn(|_, _| rng.random_range(-1e-3..1e-3));
            let mut x = [0.0; 7];
            assert!(solver.solve_min_norm(&e.into(), &mut x));
            let reference = damped_solve(&j, &e);
            // The normal equations square the condition number: the error is O(ε·κ²)·‖x‖
            // (the same solve as before the stepper moved onto the kernel).
            let kappa = svd.sigma[0] / svd.sigma_min6();
            let diff = common::max_abs_diff(&x, reference.as_slice());
            let bound = 1e-14 * kappa * kappa * reference.norm();
            assert!(diff <= bound, "solve differs by {diff:e} > {bound:e}");
            max_ratio = max_ratio.max(diff / (kappa * kappa * reference.norm()));
            checked += 1;
        }
    }
    assert!(
        checked > 3000,
        "only {checked} well-conditioned configurations"
    );
    eprintln!("{checked} configurations; max solve error / (κ²‖x‖): {max_ratio:e}");
}

/// Over 10⁴ accepted steps from random starts of the three presets, every accepted pose is
/// within 1e-10 (m and rad) of the held one, measured with the reference kinematics.
#[test]
fn pose_is_held_to_1e_10_over_ten_thousand_steps() {
    let mut rng = common::rng(44);
    let config = StepperConfig {
        ftol: 0.0,
        patience: usize::MAX,
        ..StepperConfig::default()
    };
    let mut total = 0;
    let mut worst: f64 = 0.0;
    'outer: for round in 0.. {
        let name = ["optimized", "modified", "pa10"][round % 3];
        let robot = preset(name).expect("preset");
        let theta = common::random_theta(&mut rng, 7);
        let start = Kinematics::new(&robot, &theta).end_effector;
        let mut s = Stepper::new(robot.clone(), theta, &[], config.clone()).expect("stepper");
        for _ in 0..500 {
            match s.step() {
                StepOutcome::Moved { .. } => {
                    let now = Kinematics::new(&robot, s.theta()).end_effector;
                    let (ep, eo) = error_norms(&pose_error(&start, &now));
                    worst = worst.max(ep).max(eo);
                    assert!(
                        ep <= 1e-10 && eo <= 1e-10,
                        "{name}: drift {ep:e} m {eo:e} rad"
                    );
                    total += 1;
                    if total == 10_000 {
                        break 'outer;
                    }
                }
                StepOutcome::Finished(_) => break,
            }
        }
    }
    assert!(worst <= 1e-10, "worst drift {worst:e}");
}

/// Near a singularity (SINGULAR_SIGMA ≤ σ₆ < FAST_SOLVE_SIGMA) the stepper takes its SVD
/// projection and damped Newton path and still holds the pose and never lowers ρK + I.
#[test]
fn near_singular_configurations_take_the_svd_path_and_still_step() {
    let robot = preset("optimized").expect("preset");
    let mut rng = common::rng(45);
    let h = std::f64::consts::FRAC_PI_2;
    // Exactly singular configurations of the Table III arm (from tests/robustness.rs), nudged.
    let singular = [
        vec![0.0, h, 0.0, 0.0, 0.0, 0.0, 0.0],
        vec![0.0, 0.0, 0.0, -h, 0.0, 0.0, 0.0],
        vec![0.0; 7],
    ];
    let mut exercised = 0;
    for base in &singular {
        for _ in 0..20 {
            let theta: Vec<f64> = base
                .iter()
                .map(|t| t + rng.random_range(-2e-3..2e-3))
                .collect();
            let start = Kinematics::new(&robot, &theta).end_effector;
            let mut s =
                Stepper::new(robot.clone(), theta, &[], StepperConfig::default()).expect("stepper");
            let s6 = s.measures().singular_values[5];
            if !(SINGULAR_SIGMA..FAST_SOLVE_SIGMA).contains(&s6) {
                continue;
            }
            let mut last = s.objective();
            let mut moved = 0;
            for _ in 0..3 {
                match s.step() {
                    StepOutcome::Moved { objective, .. } => {
                        assert!(objective >= last);
                        last = objective;
                        moved += 1;
                        let now = Kinematics::new(&robot, s.theta()).end_effector;
                        let (ep, eo) = error_norms(&pose_error(&start, &now));
                        assert!(ep <= 1e-10 && eo <= 1e-10, "drift {ep:e} m {eo:e} rad");
                    }
                    StepOutcome::Finished(f) => {
                        assert!(f.is_converged() || f == Finish::Singular, "{f:?}");
                        break;
                    }
                }
            }
            exercised += usize::from(moved > 0);
        }
    }
    assert!(
        exercised >= 5,
        "only {exercised} near-singular starts moved"
    );
}

/// Every step of `stepper` until it finishes (at most `max`): the configurations after each
/// accepted step, checking that ρK + I never falls and the pose holds.
fn accepted_steps(stepper: &mut Stepper, max: usize) -> Vec<Vec<f64>> {
    let start_pose = Kinematics::new(stepper.robot(), stepper.theta()).end_effector;
    let mut last = stepper.objective();
    let mut out = Vec::new();
    for _ in 0..max {
        match stepper.step() {
            StepOutcome::Moved { objective, .. } => {
                assert!(objective >= last, "ρK+I fell from {last} to {objective}");
                last = objective;
                let now = Kinematics::new(stepper.robot(), stepper.theta()).end_effector;
                let (ep, eo) = error_norms(&pose_error(&start_pose, &now));
                assert!(ep <= 1e-8 && eo <= 1e-8, "pose drift {ep} m {eo} rad");
                out.push(stepper.theta().to_vec());
            }
            StepOutcome::Finished(_) => break,
        }
    }
    out
}

/// Joint limits bind: on the Table III arm from the app's start, the unlimited self-motion
/// moves the joint that travels furthest past a limit placed 40 % of the way along its
/// excursion; with that limit in the robot, every accepted step stays within every limit,
/// the run comes close to the limit and still raises K.
#[test]
fn joint_limits_bind_and_every_accepted_step_respects_them() {
    let robot = preset("optimized").expect("preset");
    let start_deg = [0.0, -140.0, 150.0, -60.0, -170.0, 40.0, -100.0];
    let start = common::radians(&start_deg);
    let mut unlimited =
        Stepper::new(robot.clone(), start.clone(), &[], StepperConfig::default()).expect("stepper");
    let path = accepted_steps(&mut unlimited, 5000);
    assert!(
        path.len() > 5,
        "the unlimited run moved {} steps",
        path.len()
    );
    // The joint with the largest excursion from the start, and which way it goes.
    let (joint, excursion) = (0..7)
        .map(|j| {
            let e = path
                .iter()
                .map(|t| t[j] - start[j])
                .max_by(|a, b| a.abs().total_cmp(&b.abs()))
                .unwrap_or(0.0);
            (j, e)
        })
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .expect("seven joints");
    assert!(
        excursion.abs() > 0.2,
        "joint {} moved only {excursion} rad",
        joint + 1
    );
    let limit = start[joint] + 0.4 * excursion;
    let far = start[joint] - 0.4 * excursion;
    let (lo, hi) = (limit.min(far), limit.max(far));
    let mut spec = robot.spec().clone();
    spec.joints[joint].limits_deg = Some([lo.to_degrees(), hi.to_degrees()]);
    spec.home_deg = Some(start_deg.to_vec());
    let limited_robot = ftarm::Robot::new(spec).expect("limits contain the start");
    assert!(
        path.iter().any(|t| !limited_robot.within_limits(t)),
        "the unlimited run must cross the limit"
    );
    let mut limited = Stepper::new(
        limited_robot.clone(),
        start.clone(),
        &[],
        StepperConfig::default(),
    )
    .expect("stepper");
    let k0 = limited.measures().k;
    let steps = accepted_steps(&mut limited, 5000);
    assert!(!steps.is_empty());
    for t in &steps {
        assert!(
            limited_robot.within_limits(t),
            "joint {} at {}",
            joint + 1,
            t[joint]
        );
    }
    let closest = steps
        .iter()
        .map(|t| (t[joint] - limit).abs())
        .fold(f64::INFINITY, f64::min);
    assert!(
        closest < 0.05,
        "the limit did not bind: closest {closest} rad"
    );
    assert!(
        limited.measures().k > k0,
        "K {} → {}",
        k0,
        limited.measures().k
    );
}

/// ρK + I of the whole arm at θ from the reference analysis (SVDs), independent of the
/// stepper's fast kernel.
fn reference_objective(robot: &ftarm::Robot, theta: &[f64], rho: f64) -> f64 {
    let m = ftarm::reference::measures::analyze(&Kinematics::new(robot, theta).jacobian()).measures;
    rho * m.k + m.isotropy
}

/// "Never lowers ρK + I", recomputed with the reference `analyze` after every accepted step
/// (not the stepper's own number): the reference objective never falls by more than the
/// kernel's agreement with it (1e-10 relative), and it equals the stepper's report.
#[test]
fn the_reference_objective_never_falls_along_a_run() {
    let mut rng = common::rng(46);
    let mut checked = 0;
    for name in ["modified", "optimized", "pa10"] {
        let robot = preset(name).expect("preset");
        for rho in [1.0, 0.25] {
            for _ in 0..4 {
                let theta = common::random_theta(&mut rng, 7);
                let config = StepperConfig {
                    rho,
                    ..StepperConfig::default()
                };
                let mut s =
                    Stepper::new(robot.clone(), theta.clone(), &[], config).expect("stepper");
                let mut last = reference_objective(&robot, &theta, rho);
                for _ in 0..300 {
                    match s.step() {
                        StepOutcome::Moved { objective, .. } => {
                            let now = reference_objective(&robot, s.theta(), rho);
                            assert!(
                                (now - objective).abs() <= 1e-9 * now.abs().max(1.0),
                                "{name}: stepper {objective} vs reference {now}"
                            );
                            assert!(
                                now >= last - 1e-9 * last.abs().max(1.0),
                                "{name}: reference ρK+I fell from {last} to {now}"
                            );
                            last = now;
                            checked += 1;
                        }
                        StepOutcome::Finished(_) => break,
                    }
                }
            }
        }
    }
    assert!(checked > 400, "only {checked} accepted steps");
}

/// The patience/ftol rule: the run finishes with `NoProgress` exactly when `patience`
/// accepted steps in a row each gained at most ftol·max(|ρK + I|, 1), and not before.
#[test]
fn patience_and_ftol_stop_the_run_exactly_when_the_rule_says() {
    let robot = preset("optimized").expect("preset");
    let start = common::radians(&[0.0, -140.0, 150.0, -60.0, -170.0, 40.0, -100.0]);
    let mut finished_by_rule = 0;
    // ρ = 4 puts ρK + I above 1, where the threshold ftol·|ρK + I| differs from ftol.
    for (ftol, patience, rho) in [
        (1e-4, 3, 1.0),
        (1e-3, 5, 1.0),
        (1.0, 4, 1.0),
        (1e-6, 2, 1.0),
        (1e-3, 3, 4.0),
        (6e-4, 2, 4.0),
    ] {
        let config = StepperConfig {
            ftol,
            patience,
            rho,
            ..StepperConfig::default()
        };
        let mut s = Stepper::new(robot.clone(), start.clone(), &[], config).expect("stepper");
        let mut objectives = vec![s.objective()];
        let finish = loop {
            match s.step() {
                StepOutcome::Moved { objective, .. } => objectives.push(objective),
                StepOutcome::Finished(f) => break f,
            }
            assert!(objectives.len() < 20_000, "no finish");
        };
        // The step that finished the run was accepted too: its objective is the current one.
        if finish == Finish::NoProgress {
            objectives.push(s.objective());
        }
        let small: Vec<bool> = objectives
            .windows(2)
            .map(|w| w[1] - w[0] <= ftol * w[1].abs().max(1.0))
            .collect();
        // Where the rule first holds: the end of the first run of `patience` small gains.
        let first = (patience..=small.len()).find(|&e| small[e - patience..e].iter().all(|&b| b));
        match finish {
            Finish::NoProgress => {
                assert_eq!(first, Some(small.len()), "ftol {ftol}, patience {patience}");
                assert_eq!(s.steps(), small.len());
                finished_by_rule += 1;
            }
            other => {
                assert!(other.is_converged(), "{other:?}");
                assert_eq!(
                    first, None,
                    "ftol {ftol}: the rule held but the run went on"
                );
            }
        }
    }
    assert!(
        finished_by_rule >= 3,
        "{finished_by_rule} runs stopped by the rule"
    );
    // With ftol = 0 and infinite patience the rule never fires.
    let config = StepperConfig {
        ftol: 0.0,
        patience: usize::MAX,
        ..StepperConfig::default()
    };
    let mut s = Stepper::new(robot, start, &[], config).expect("stepper");
    let summary = s.run(20_000, |_| false);
    assert_ne!(summary.finish, Some(Finish::NoProgress));
}

/// The line search's cost: from 40 seeded starts on the Table III arm and the Panda, the runs
/// to convergence take at most the measured numbers of accepted steps and line-search
/// candidates (plus 3 %) and reach at least the measured objectives (less 1e-9). The pose and
/// monotonicity tests cannot see the step-length heuristics (the curvature fit, the predicted
/// first length, the retry length, the growth factor): a worse heuristic accepts the same kind
/// of steps, only more slowly. Measured 2026-12-15; a better heuristic lowers the counts —
/// then lower the budget with it.
#[test]
fn the_line_search_converges_within_its_measured_budget() {
    let budget = [
        ("optimized", 931usize, 1408usize, 7.572_378_062_072f64),
        ("panda", 637, 1172, 2.852_391_520_764),
    ];
    for (name, max_steps, max_candidates, min_objective) in budget {
        let robot = preset(name).expect("preset");
        let mut rng = rand::rngs::SmallRng::seed_from_u64(17);
        let (mut steps, mut candidates, mut objective) = (0, 0, 0.0);
        for _ in 0..40 {
            let theta: Vec<f64> = robot
                .joints()
                .iter()
                .map(|j| {
                    let [lo, hi] = j.limits.unwrap_or([-3.0, 3.0]);
                    rng.random_range(lo.max(-3.0)..hi.min(3.0))
                })
                .collect();
            let mut s =
                Stepper::new(robot.clone(), theta, &[], StepperConfig::default()).expect("stepper");
            let _ = s.run(5000, |_| false);
            steps += s.steps();
            candidates += s.candidates();
            objective += s.objective();
        }
        eprintln!("{name}: {steps} steps, {candidates} candidates, Σ objective {objective:.12}");
        // Every accepted step was a candidate first.
        assert!(
            candidates >= steps,
            "{name}: {candidates} candidates < {steps} steps"
        );
        assert!(
            steps <= max_steps * 103 / 100,
            "{name}: {steps} steps > {max_steps} + 3 %"
        );
        assert!(
            candidates <= max_candidates * 103 / 100,
            "{name}: {candidates} candidates > {max_candidates} + 3 %"
        );
        assert!(
            objective >= min_objective - 1e-9,
            "{name}: Σ ρK + I = {objective}"
        );
    }
}
