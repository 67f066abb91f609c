//! The eq. 8 stepper: keeps the pose, never lowers ρK + I, holds locked joints, converges.

mod common;

use ftarm::kinematics::Kinematics;
use ftarm::pose_error::{error_norms, pose_error};
use ftarm::presets::preset;
use ftarm::stepper::{Finish, StepOutcome, Stepper, StepperConfig};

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
    // An 8-joint arm with one joint locked still moves, but never the locked joint.
    let mut rng = common::rng(42);
    let arm = common::random_robot(&mut rng, 8, ftarm::dh::Convention::Standard);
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
