//! The length scale L: an arm with L measures like the same arm with every length divided by L
//! and L = 1 (reference and fast kernel, values and gradients), gradients match finite
//! differences, the stepper holds the pose, L = 1 is bit-identical to no L, bad L is refused.

mod common;

use ftarm::kernel::FaultKernel;
use ftarm::model::dh::Convention;
use ftarm::model::length_scale::{LengthScale, auto_length_scale};
use ftarm::model::presets::{PRESETS, preset};
use ftarm::model::robot::Robot;
use ftarm::model::spec::RobotSpec;
use ftarm::reference::gradients::gradients;
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;
use ftarm::spatial::pose_error::{error_norms, pose_error};
use ftarm::stepper::{StepOutcome, Stepper, StepperConfig};

/// `robot` with every length (a, d, tool and base positions) divided by `l`, and L = 1.
fn shrunk(robot: &Robot, l: f64) -> Robot {
    let mut spec: RobotSpec = robot.spec().clone();
    spec.length_scale = None;
    for j in &mut spec.joints {
        j.a /= l;
        j.d /= l;
    }
    for f in [&mut spec.base, &mut spec.tool].into_iter().flatten() {
        for x in &mut f.position {
            *x /= l;
        }
    }
    Robot::new(spec).expect("shrunk arm is valid")
}

fn arms() -> Vec<Robot> {
    let mut rng = common::rng(77);
    let mut arms: Vec<Robot> = PRESETS
        .iter()
        .map(|p| preset(p.key).expect("preset"))
        .collect();
    for (n, c) in [
        (7, Convention::Standard),
        (7, Convention::Modified),
        (8, Convention::Standard),
    ] {
        arms.push(common::random_robot(&mut rng, n, c));
    }
    arms
}

fn close(a: f64, b: f64, scale: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-12 * scale.max(a.abs()).max(b.abs()),
        "{what}: {a:e} vs {b:e}"
    );
}

#[test]
fn an_arm_with_l_measures_like_the_arm_shrunk_by_l() {
    let mut rng = common::rng(5);
    for robot in arms() {
        for l in [0.37, 2.5, auto_length_scale(&robot)] {
            let with_l = robot.with_length_scale(l).expect("L");
            let small = shrunk(&robot, l);
            let (kl, ks) = (FaultKernel::new(&with_l), FaultKernel::new(&small));
            for _ in 0..20 {
                let theta = common::random_theta(&mut rng, robot.dof());
                let what = format!("{} L = {l}", robot.name());
                let kin_l = Kinematics::new(&with_l, &theta);
                let kin_s = Kinematics::new(&small, &theta);
                let (al, as_) = (analyze(&kin_l.jacobian()), analyze(&kin_s.jacobian()));
                let (ml, ms) = (&al.measures, &as_.measures);
                let s1 = ms.singular_values[0];
                close(ml.k, ms.k, s1, &format!("{what} K"));
                for (x, y) in ml.sigma_fail.iter().zip(&ms.sigma_fail) {
                    close(*x, *y, s1, &format!("{what} fσm"));
                }
                for (x, y) in ml.singular_values.iter().zip(&ms.singular_values) {
                    close(*x, *y, s1, &format!("{what} σ"));
                }
                close(ml.isotropy, ms.isotropy, 1.0, &format!("{what} I"));
                close(ml.sigma_ave, ms.sigma_ave, s1, &format!("{what} σave"));
                close(ml.bound, ms.bound, s1, &format!("{what} eq. 4"));
                // Fast kernel against the shrunk arm's kernel.
                let (fl, fs) = (kl.analyze(&theta), ks.analyze(&theta));
                close(
                    fl.failures.k,
                    fs.failures.k,
                    s1,
                    &format!("{what} kernel K"),
                );
                for (x, y) in fl.failures.sigma_fail().iter().zip(&ms.sigma_fail) {
                    close(*x, *y, 1e3 * s1, &format!("{what} kernel fσm vs reference"));
                }
                close(
                    kl.k(&theta),
                    fs.failures.k,
                    1e3 * s1,
                    &format!("{what} kernel k_only"),
                );
                close(fl.isotropy, fs.isotropy, 1.0, &format!("{what} kernel I"));
                // Gradients where K is differentiable: a clear worst failure, K > 0.
                let mut sorted = ms.sigma_fail.clone();
                sorted.sort_by(f64::total_cmp);
                let separated = ms.k > 1e-6 * s1 && sorted[1] - sorted[0] > 1e-6 * s1;
                let (gl, gs) = (gradients(&kin_l, &al), gradients(&kin_s, &as_));
                let gscale = 1.0 + gs.grad_i.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
                for (x, y) in gl.grad_i.iter().zip(&gs.grad_i) {
                    close(*x, *y, 1e2 * gscale, &format!("{what} ∇I"));
                }
                for (x, y) in fl.grad_i.iter().zip(&fs.grad_i).take(robot.dof()) {
                    close(*x, *y, 1e2 * gscale, &format!("{what} kernel ∇I"));
                }
                if separated && robot.dof() > 6 {
                    let kscale = 1.0 + gs.grad_k.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
                    for (x, y) in gl.grad_k.iter().zip(&gs.grad_k) {
                        close(*x, *y, 1e2 * kscale, &format!("{what} ∇K"));
                    }
                    for (x, y) in fl.grad_k.iter().zip(&fs.grad_k).take(robot.dof()) {
                        close(*x, *y, 1e2 * kscale, &format!("{what} kernel ∇K"));
                    }
                }
            }
        }
    }
}

#[test]
fn gradients_of_a_scaled_arm_match_finite_differences() {
    let mut rng = common::rng(9);
    let robot = preset("optimized")
        .expect("preset")
        .with_length_scale(3.0)
        .expect("L");
    let kernel = FaultKernel::new(&robot);
    let k_of = |t: &[f64]| analyze(&Kinematics::new(&robot, t).jacobian()).measures.k;
    let i_of = |t: &[f64]| {
        analyze(&Kinematics::new(&robot, t).jacobian())
            .measures
            .isotropy
    };
    let mut checked = 0;
    for _ in 0..40 {
        let theta = common::random_theta(&mut rng, 7);
        let kin = Kinematics::new(&robot, &theta);
        let a = analyze(&kin.jacobian());
        let mut sorted = a.measures.sigma_fail.clone();
        sorted.sort_by(f64::total_cmp);
        if sorted[1] - sorted[0] < 1e-3 || a.measures.k < 1e-3 {
            continue;
        }
        let g = gradients(&kin, &a);
        let fast = kernel.analyze(&theta);
        let (fd_k, fd_i) = (
            common::fd_gradient(&theta, 1e-6, k_of),
            common::fd_gradient(&theta, 1e-6, i_of),
        );
        let ek = common::max_abs_diff(&g.grad_k, &fd_k);
        let ei = common::max_abs_diff(&g.grad_i, &fd_i);
        assert!(ek < 1e-7 && ei < 1e-7, "∇K off by {ek:e}, ∇I by {ei:e}");
        assert!(common::max_abs_diff(&fast.grad_k[..7], &fd_k) < 1e-7);
        assert!(common::max_abs_diff(&fast.grad_i[..7], &fd_i) < 1e-7);
        checked += 1;
    }
    assert!(checked >= 20, "only {checked} differentiable samples");
}

#[test]
fn the_stepper_with_l_keeps_the_pose_and_never_lowers_rho_k_plus_i() {
    let mut rng = common::rng(11);
    for (name, l) in [("optimized", 5.1), ("panda", 0.25), ("pa10", 2.0)] {
        let robot = preset(name)
            .expect("preset")
            .with_length_scale(l)
            .expect("L");
        for _ in 0..5 {
            let theta = common::random_theta(&mut rng, 7);
            let theta: Vec<f64> = if robot.within_limits(&theta) {
                theta
            } else {
                robot.home().to_vec()
            };
            let start = Kinematics::new(&robot, &theta).end_effector;
            let mut s =
                Stepper::new(robot.clone(), theta, &[], StepperConfig::default()).expect("stepper");
            let mut last = s.objective();
            let mut moved = 0;
            for _ in 0..200 {
                match s.step() {
                    StepOutcome::Moved { objective, .. } => {
                        assert!(objective >= last, "{name}: {last} → {objective}");
                        last = objective;
                        moved += 1;
                        let now = Kinematics::new(&robot, s.theta()).end_effector;
                        let (ep, eo) = error_norms(&pose_error(&start, &now));
                        assert!(
                            ep <= 1e-9 && eo <= 1e-9,
                            "{name}: pose error {ep:e} m, {eo:e}"
                        );
                    }
                    _ => break,
                }
            }
            // ρK + I is the scaled arm's: the stepper's objective equals the reference's.
            let m = analyze(&Kinematics::new(&robot, s.theta()).jacobian()).measures;
            close(
                s.objective(),
                m.k + m.isotropy,
                1e2,
                &format!("{name} objective"),
            );
            assert!(moved > 0 || name == "pa10", "{name}: the stepper moved");
        }
    }
}

#[test]
fn l_equal_to_one_is_bit_identical_to_no_l() {
    let mut rng = common::rng(3);
    for robot in arms() {
        let one = robot.with_length_scale(1.0).expect("L = 1");
        assert_eq!(one.length_scale(), 1.0);
        let (k0, k1) = (FaultKernel::new(&robot), FaultKernel::new(&one));
        for _ in 0..10 {
            let theta = common::random_theta(&mut rng, robot.dof());
            let (a, b) = (
                Kinematics::new(&robot, &theta),
                Kinematics::new(&one, &theta),
            );
            assert_eq!(a.jacobian(), b.jacobian());
            let (ma, mb) = (analyze(&a.jacobian()), analyze(&b.jacobian()));
            assert_eq!(ma.measures, mb.measures);
            assert_eq!(gradients(&a, &ma), gradients(&b, &mb));
            assert_eq!(k0.analyze(&theta), k1.analyze(&theta));
            assert_eq!(k0.k(&theta).to_bits(), k1.k(&theta).to_bits());
            assert_eq!(k0.evaluate(&theta), k1.evaluate(&theta));
        }
    }
}

#[test]
fn bad_length_scales_are_refused_by_name() {
    let robot = preset("optimized").expect("preset");
    for l in [
        0.0,
        -1.0,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e-9,
        1e9,
    ] {
        let e = robot.with_length_scale(l).expect_err("refused");
        assert!(e.to_string().starts_with("length_scale"), "{l}: {e}");
        let mut spec = robot.spec().clone();
        spec.length_scale = Some(l);
        let e = Robot::new(spec).expect_err("refused");
        assert!(e.to_string().contains("length_scale"), "{l}: {e}");
    }
    for text in ["0", "-1", "NaN", "inf", "x", ""] {
        let e = LengthScale::parse(text, "--length-scale").expect_err("refused");
        assert!(e.to_string().starts_with("--length-scale"), "{text:?}: {e}");
    }
    assert_eq!(
        LengthScale::parse("auto", "--length-scale").expect("auto"),
        LengthScale::Auto
    );
    assert_eq!(
        LengthScale::parse(" 0.5 ", "--length-scale").expect("0.5"),
        LengthScale::Metres(0.5)
    );
    let json = robot
        .spec()
        .to_json()
        .replacen('{', "{\"length_scale\": 0,", 1);
    let e = Robot::from_json(&json, "arm.json").expect_err("refused");
    assert!(e.to_string().contains("length_scale"), "{e}");
}

#[test]
fn robot_json_keeps_the_length_scale() {
    let robot = preset("panda")
        .expect("preset")
        .with_length_scale(0.85)
        .expect("L");
    let back = Robot::from_json(&robot.spec().to_json(), "panda.json").expect("round trip");
    assert_eq!(back.length_scale(), 0.85);
    assert_eq!(back, robot);
    let plain = preset("panda").expect("preset");
    assert!(
        !plain.spec().to_json().contains("length_scale"),
        "absent at 1"
    );
}

#[test]
fn auto_is_the_reach_like_length_and_scales_with_the_arm() {
    // Table III: a₂ = a₃ = 2 m, tool 1.1 m: the R_max = 5.1 m of §IV.A.
    let t3 = preset("optimized").expect("preset");
    let expected: f64 = t3
        .joints()
        .iter()
        .enumerate()
        .map(|(i, j)| if i == 0 { j.a.abs() } else { j.a.hypot(j.d) })
        .sum::<f64>()
        + t3.tool().norm();
    assert_eq!(auto_length_scale(&t3), expected);
    assert!(
        (expected - 5.1).abs() < 1e-12,
        "Table III auto = {expected}"
    );
    // Panda (modified DH): its shoulder height d₁ = 0.333 m (a base offset along joint 1's
    // axis) is left out.
    let panda = preset("panda").expect("preset");
    let d1 = panda.joints()[0].d;
    assert!(d1 > 0.3);
    let with_d1: f64 =
        panda.joints().iter().map(|j| j.a.hypot(j.d)).sum::<f64>() + panda.tool().norm();
    assert!((auto_length_scale(&panda) - (with_d1 - d1)).abs() < 1e-15);
    // Homogeneous of degree 1: K with L = auto does not change when the arm is scaled.
    let mut rng = common::rng(21);
    for robot in arms() {
        let big = shrunk(&robot, 0.25);
        let (la, lb) = (auto_length_scale(&robot), auto_length_scale(&big));
        close(lb, 4.0 * la, 1.0, &format!("{} auto", robot.name()));
        let a = LengthScale::Auto
            .apply(&robot, "--length-scale")
            .expect("auto");
        let b = LengthScale::Auto
            .apply(&big, "--length-scale")
            .expect("auto");
        for _ in 0..5 {
            let theta = common::random_theta(&mut rng, robot.dof());
            let ka = analyze(&Kinematics::new(&a, &theta).jacobian()).measures;
            let kb = analyze(&Kinematics::new(&b, &theta).jacobian()).measures;
            close(
                ka.k,
                kb.k,
                ka.singular_values[0],
                &format!("{} K(auto)", robot.name()),
            );
        }
    }
}
