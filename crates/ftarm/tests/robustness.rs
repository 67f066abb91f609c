//! Numerical robustness: 10⁶ configurations across PA-10 (always singular after the elbow
//! fails), the Table II/III arms, exact singularities and random arms of both conventions give
//! finite measures, gradients and stepper output; a 10⁵-step self-motion soak holds the pose
//! and never lowers ρK + I. `FTARM_SOAK_CONFIGS` / `FTARM_SOAK_STEPS` scale the runs.

mod common;

use ftarm::model::dh::Convention;
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;
use ftarm::reference::gradients::gradients;
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;
use ftarm::spatial::pose_error::{error_norms, pose_error};
use ftarm::stepper::{StepOutcome, Stepper, StepperConfig};
use rand::Rng;
use rayon::prelude::*;

fn env_count(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn assert_finite_everywhere(robot: &Robot, theta: &[f64]) {
    let kin = Kinematics::new(robot, theta);
    let j = kin.jacobian();
    let a = analyze(&j);
    let m = &a.measures;
    let g = gradients(&kin, &a);
    let scalars = [m.k, m.isotropy, m.sigma_ave, m.bound];
    let all = m
        .singular_values
        .iter()
        .chain(&m.sigma_fail)
        .chain(&scalars)
        .chain(&g.grad_k)
        .chain(&g.grad_i);
    for x in all {
        assert!(x.is_finite(), "{} at {theta:?}: {m:?} {g:?}", robot.name());
    }
    assert!(m.k >= 0.0 && (0.0..=1.0 + 1e-12).contains(&m.isotropy));
}

/// Configurations that are exactly singular for the paper's arms.
fn singular_configurations() -> Vec<Vec<f64>> {
    let h = std::f64::consts::FRAC_PI_2;
    vec![
        vec![0.0; 7],
        vec![0.0, h, 0.0, 0.0, 0.0, 0.0, 0.0],
        vec![0.0, 0.0, 0.0, -h, 0.0, 0.0, 0.0],
        vec![0.0, -h, 0.0, -h, 0.0, 0.0, 0.0],
        vec![1.0, 0.0, 2.0, 0.0, 3.0, 0.0, 1.0],
        vec![std::f64::consts::PI; 7],
    ]
}

#[test]
fn a_million_configurations_give_finite_measures_and_gradients() {
    let total = env_count("FTARM_SOAK_CONFIGS", 1_000_000);
    let robots: Vec<Robot> = ["pa10", "modified", "optimized"]
        .iter()
        .map(|p| preset(p).expect("preset"))
        .collect();
    for r in &robots {
        for theta in singular_configurations() {
            assert_finite_everywhere(r, &theta);
        }
    }
    let chunks = 64;
    (0..chunks).into_par_iter().for_each(|chunk| {
        let mut rng = common::rng(1000 + chunk as u64);
        let mut random_arm = common::random_robot(&mut rng, 7, Convention::Standard);
        for i in 0..total / chunks {
            let robot = if i % 4 == 3 {
                if i % 256 == 3 {
                    let n = rng.random_range(2..=32);
                    let conv = if rng.random_bool(0.5) {
                        Convention::Standard
                    } else {
                        Convention::Modified
                    };
                    random_arm = common::random_robot(&mut rng, n, conv);
                }
                &random_arm
            } else {
                &robots[i % 4]
            };
            let mut theta = common::random_theta(&mut rng, robot.dof());
            if i % 97 == 0 {
                // Snap to multiples of π/2: aligned axes and stretched arms.
                for t in &mut theta {
                    *t = (*t / std::f64::consts::FRAC_PI_2).round() * std::f64::consts::FRAC_PI_2;
                }
            }
            assert_finite_everywhere(robot, &theta);
        }
    });
}

#[test]
fn hundred_thousand_step_selfmotion_soak_holds_pose_and_never_lowers_the_objective() {
    let total = env_count("FTARM_SOAK_STEPS", 100_000);
    let robots: Vec<Robot> = ["optimized", "modified", "pa10"]
        .iter()
        .map(|p| preset(p).expect("preset"))
        .collect();
    // Small steps and long patience make each run long; restarts cover many manifolds.
    let config = StepperConfig {
        max_step: 2e-3,
        initial_step: 1e-3,
        patience: 1_000_000,
        ..StepperConfig::default()
    };
    let mut rng = common::rng(77);
    let mut steps = 0;
    let mut runs = 0;
    let mut worst = (0.0f64, 0.0f64);
    while steps < total {
        let robot = &robots[runs % robots.len()];
        runs += 1;
        let theta = common::random_theta(&mut rng, 7);
        let held = Kinematics::new(robot, &theta).end_effector;
        let mut s = Stepper::new(robot.clone(), theta, &[], config.clone()).expect("stepper");
        let mut last = s.objective();
        // ρK + I from the reference analysis (SVDs), sampled every 64 steps: it never falls by
        // more than the kernel's agreement with it, and it equals the stepper's own number.
        let reference = |t: &[f64]| {
            let m = analyze(&Kinematics::new(robot, t).jacobian()).measures;
            config.rho * m.k + m.isotropy
        };
        let mut last_reference = reference(s.theta());
        while let StepOutcome::Moved { objective, .. } = s.step() {
            assert!(objective >= last, "ρK + I fell: {last} → {objective}");
            assert!(objective.is_finite() && s.theta().iter().all(|t| t.is_finite()));
            last = objective;
            steps += 1;
            if steps % 64 == 0 || steps >= total {
                let now = Kinematics::new(robot, s.theta()).end_effector;
                let (ep, eo) = error_norms(&pose_error(&held, &now));
                worst = (worst.0.max(ep), worst.1.max(eo));
                let r = reference(s.theta());
                assert!(
                    (r - objective).abs() <= 1e-9,
                    "reference {r} vs stepper {objective}"
                );
                assert!(
                    r >= last_reference - 1e-9,
                    "reference ρK + I fell: {last_reference} → {r}"
                );
                last_reference = r;
            }
            if steps >= total {
                break;
            }
        }
        let (ep, eo) = s.max_pose_error();
        worst = (worst.0.max(ep), worst.1.max(eo));
        assert!(worst.0 <= 1e-6 && worst.1 <= 1e-6, "pose drift {worst:?}");
    }
    println!(
        "{steps} steps in {runs} runs, worst pose error {:.2e} m, {:.2e} rad",
        worst.0, worst.1
    );
    assert!(worst.0 <= 1e-8 && worst.1 <= 1e-8, "pose drift {worst:?}");
}
