//! The fast kernel against the reference (`measures::analyze`, `gradients::gradients`): fσm to
//! 1e-10 relative / 1e-12 absolute, the threshold test against K > γ, and the gradients, on
//! thousands of random configurations of the three presets and of random DH arms in both
//! conventions.

use ftarm::kernel::analyze_with_runner_up;
use ftarm::kernel::{FaultKernel, analyze_ascent, analyze_ascent_within};
use ftarm::model::dh::Convention;
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;
use ftarm::model::spec::{JointSpec, RobotSpec, ToolSpec};
use ftarm::reference::gradients::{failure_gradient, gradients};
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

const REL: f64 = 1e-10;
const ABS: f64 = 1e-12;

fn random_theta(rng: &mut SmallRng, n: usize) -> Vec<f64> {
    (0..n)
        .map(|_| rng.random_range(-std::f64::consts::PI..std::f64::consts::PI))
        .collect()
}

fn close(fast: f64, exact: f64) -> bool {
    (fast - exact).abs() <= ABS.max(REL * exact.abs())
}

fn random_robot(rng: &mut SmallRng, n: usize, convention: Convention) -> Robot {
    let alphas = [-90.0, 90.0, 0.0, 45.0, -30.0];
    let joints = (0..n)
        .map(|_| JointSpec {
            alpha_deg: if rng.random_bool(0.7) {
                alphas[rng.random_range(0..alphas.len())]
            } else {
                rng.random_range(-180.0..180.0)
            },
            a: if rng.random_bool(0.5) {
                0.0
            } else {
                rng.random_range(-1.5..1.5)
            },
            d: if rng.random_bool(0.5) {
                0.0
            } else {
                rng.random_range(-1.5..1.5)
            },
            theta_offset_deg: rng.random_range(-90.0..90.0),
            limits_deg: None,
            name: None,
        })
        .collect();
    let tool = rng.random_bool(0.5).then(|| {
        ToolSpec::at([
            rng.random_range(-0.3..0.3),
            rng.random_range(-0.3..0.3),
            rng.random_range(0.0..0.5),
        ])
    });
    let spec = RobotSpec {
        name: "random".into(),
        description: None,
        convention,
        joints,
        base: None,
        tool,
        home_deg: None,
        length_scale: None,
    };
    Robot::new(spec).expect("valid random robot")
}

/// Checks fσm, K and F of one configuration; returns the number of fallbacks.
fn check_failures(robot: &Robot, kernel: &FaultKernel, theta: &[f64]) -> u32 {
    let reference = analyze(&Kinematics::new(robot, theta).jacobian()).measures;
    let fast = kernel.failure_values(theta);
    for (f, (&a, &b)) in fast
        .sigma_fail()
        .iter()
        .zip(&reference.sigma_fail)
        .enumerate()
    {
        assert!(
            close(a, b),
            "{}: f = {f}: fast {a:e} vs SVD {b:e} (diff {:e}) at {theta:?}",
            robot.name(),
            a - b
        );
    }
    assert!(
        close(fast.k, reference.k),
        "K {} vs {}",
        fast.k,
        reference.k
    );
    // Both name the same F, ties included (the shared tie rule): only where a failure's gap
    // to K is within the two paths' disagreement of the tie tolerance itself may they differ.
    use ftarm::reference::measures::{TIE_ABSOLUTE, TIE_RELATIVE};
    let k = reference.k;
    let tie = TIE_RELATIVE * k + TIE_ABSOLUTE;
    let slack = 2.0 * ABS.max(REL * k.abs());
    let ambiguous = reference
        .sigma_fail
        .iter()
        .any(|s| ((s - k) - tie).abs() <= slack);
    if !ambiguous {
        assert_eq!(
            fast.worst,
            reference.worst,
            "{}: F at {theta:?}: {:?}",
            robot.name(),
            reference.sigma_fail
        );
    }
    fast.fallbacks
}

#[test]
fn presets_match_the_reference_svd() {
    let mut rng = SmallRng::seed_from_u64(1);
    for key in ["pa10", "modified", "optimized"] {
        let robot = preset(key).expect("preset");
        let kernel = FaultKernel::new(&robot);
        let mut fallbacks = 0;
        let home = robot.home().to_vec();
        fallbacks += check_failures(&robot, &kernel, &home);
        for _ in 0..3000 {
            let theta = random_theta(&mut rng, robot.dof());
            fallbacks += check_failures(&robot, &kernel, &theta);
        }
        eprintln!("{key}: {fallbacks} fallbacks in 3001 configurations");
        // The fallback count is the kernel's own report of the failures it could not certify
        // (and handed to the exact SVD): measured 663 (PA-10, whose K ≡ 0 leaves σ₆ of ᶠJ at
        // round-off), 39 and 34 on these seeded configurations. A band around them holds the
        // counter to what it counts (a counter stuck at 0, or counting lanes past n, fails).
        let measured = match key {
            "pa10" => 663.0,
            "modified" => 39.0,
            _ => 34.0,
        };
        assert!(
            (0.75 * measured..=1.33 * measured).contains(&f64::from(fallbacks)),
            "{key}: {fallbacks} fallbacks, measured {measured}"
        );
    }
}

#[test]
fn pa10_k_stays_zero() {
    let robot = preset("pa10").expect("preset");
    let kernel = FaultKernel::new(&robot);
    let mut rng = SmallRng::seed_from_u64(2);
    for _ in 0..2000 {
        let theta = random_theta(&mut rng, 7);
        let k = kernel.k(&theta);
        assert!(k.abs() <= ABS, "PA-10 K = {k:e} at {theta:?}");
    }
}

#[test]
fn optimized_home_k_is_the_papers() {
    let robot = preset("optimized").expect("preset");
    let kernel = FaultKernel::new(&robot);
    let k = kernel.k(robot.home());
    assert!((k - 0.366752).abs() < 5e-7, "K = {k}");
}

#[test]
fn random_arms_of_both_conventions_match_the_reference_svd() {
    let mut rng = SmallRng::seed_from_u64(3);
    let mut total_fallbacks = 0;
    let mut checked = 0;
    for convention in [Convention::Standard, Convention::Modified] {
        for _ in 0..150 {
            let n = *[3, 6, 7, 7, 7, 8, 9, 12]
                .get(rng.random_range(0..8))
                .unwrap_or(&7);
            let robot = random_robot(&mut rng, n, convention);
            let kernel = FaultKernel::new(&robot);
            for _ in 0..20 {
                let theta = random_theta(&mut rng, n);
                total_fallbacks += check_failures(&robot, &kernel, &theta);
                checked += 1;
            }
        }
    }
    eprintln!("random arms: {total_fallbacks} fallbacks in {checked} configurations");
    // Measured 1187 in 6000 (n = 3 and 6 arms have K ≡ 0: their failures are all uncertain).
    assert!(
        (890..=1580).contains(&total_fallbacks),
        "{total_fallbacks} fallbacks, measured 1187"
    );
}

#[test]
fn near_singular_configurations_match_to_1e_12_absolute() {
    // The modified and optimized arms at the stretched-out configuration (θ = 0) and small
    // perturbations of it are near-singular: J loses rank.
    let mut rng = SmallRng::seed_from_u64(4);
    for key in ["modified", "optimized", "pa10"] {
        let robot = preset(key).expect("preset");
        let kernel = FaultKernel::new(&robot);
        for scale in [0.0, 1e-12, 1e-9, 1e-6, 1e-4, 1e-2] {
            for _ in 0..50 {
                let theta: Vec<f64> = (0..7)
                    .map(|_| scale * rng.random_range(-1.0..1.0))
                    .collect();
                check_failures(&robot, &kernel, &theta);
            }
        }
    }
}

#[test]
fn threshold_agrees_with_k_above_gamma() {
    let mut rng = SmallRng::seed_from_u64(5);
    for key in ["pa10", "modified", "optimized"] {
        let robot = preset(key).expect("preset");
        let kernel = FaultKernel::new(&robot);
        for gamma in [0.0, 0.05, 0.2, 0.3] {
            let mut passed = 0;
            for _ in 0..2000 {
                let theta = random_theta(&mut rng, 7);
                let k = analyze(&Kinematics::new(&robot, &theta).jacobian())
                    .measures
                    .k;
                // Round-off in λ₆ of the Gram matrix is O(ε·tr G): near K = γ the test is
                // ambiguous within |K² − γ²| ≲ 1e-13 (tr G ≲ 100 for these arms).
                if (k - gamma).abs() <= 1e-9 || (k * k - gamma * gamma).abs() <= 1e-13 {
                    continue;
                }
                let fast = kernel.k_exceeds(&theta, gamma);
                assert_eq!(fast, k > gamma, "{key}: K = {k}, γ = {gamma} at {theta:?}");
                passed += usize::from(fast);
            }
            eprintln!("{key} γ = {gamma}: {passed}/2000 above");
        }
    }
}

fn assert_gradient_close(name: &str, fast: &[f64], exact: &[f64], theta: &[f64]) {
    let norm = exact.iter().map(|g| g * g).sum::<f64>().sqrt().max(1.0);
    for (i, (a, b)) in fast.iter().zip(exact).enumerate() {
        assert!(
            (a - b).abs() <= 1e-7 * norm,
            "{name}[{i}]: fast {a:e} vs reference {b:e} at {theta:?}"
        );
    }
}

#[test]
fn gradients_match_the_reference() {
    let mut rng = SmallRng::seed_from_u64(6);
    let mut robots: Vec<Robot> = ["pa10", "modified", "optimized"]
        .iter()
        .map(|k| preset(k).expect("preset"))
        .collect();
    for convention in [Convention::Standard, Convention::Modified] {
        for _ in 0..10 {
            robots.push(random_robot(&mut rng, 7, convention));
        }
    }
    let mut checked = 0;
    for robot in &robots {
        let kernel = FaultKernel::new(robot);
        for _ in 0..300 {
            let theta = random_theta(&mut rng, robot.dof());
            let kin = Kinematics::new(robot, &theta);
            let analysis = analyze(&kin.jacobian());
            let m = &analysis.measures;
            let mut sorted = m.sigma_fail.clone();
            sorted.sort_by(f64::total_cmp);
            let s = &analysis.svd.sigma;
            // Gradients are defined only where F is unique and σ₆, σ₁ are simple and nonzero.
            if sorted[1] - sorted[0] < 1e-6
                || m.k < 1e-6
                || s[0] - s[1] < 1e-6
                || s[4] - s[5] < 1e-6
                || s[5] < 1e-6
            {
                continue;
            }
            let reference = gradients(&kin, &analysis);
            let fast = kernel.analyze(&theta);
            assert!(
                close(fast.isotropy, m.isotropy),
                "{}: I {} vs {} (σ {s:?}; fast σ1 {} σ6 {}) at {theta:?}",
                robot.name(),
                fast.isotropy,
                m.isotropy,
                fast.sigma_max,
                fast.sigma_min
            );
            assert_gradient_close("∇K", &fast.grad_k[..7], &reference.grad_k, &theta);
            assert_gradient_close("∇I", &fast.grad_i[..7], &reference.grad_i, &theta);
            checked += 1;
        }
    }
    assert!(
        checked > 3000,
        "only {checked} configurations had defined gradients"
    );
}

#[test]
fn short_arms_have_zero_k() {
    let mut rng = SmallRng::seed_from_u64(7);
    for n in 2..=6 {
        let robot = random_robot(&mut rng, n, Convention::Standard);
        let kernel = FaultKernel::new(&robot);
        let theta = random_theta(&mut rng, n);
        let fast = kernel.failure_values(&theta);
        assert_eq!(fast.k, 0.0);
        assert!(!kernel.k_exceeds(&theta, 0.0));
        let reference = analyze(&Kinematics::new(&robot, &theta).jacobian()).measures;
        let a = kernel.analyze(&theta);
        assert!(
            close(a.isotropy, reference.isotropy),
            "n = {n}: I {} vs {}",
            a.isotropy,
            reference.isotropy
        );
    }
}

#[test]
fn parallel_batches_equal_sequential_ones() {
    use ftarm::kernel::batch::{
        count_exceeding_parallel, k_batch, k_batch_parallel, k_exceeds_batch_parallel,
    };
    let robot = preset("optimized").expect("preset");
    let kernel = FaultKernel::new(&robot);
    let mut rng = SmallRng::seed_from_u64(9);
    let count = 1500;
    let thetas: Vec<f64> = (0..count * 7)
        .map(|_| rng.random_range(-std::f64::consts::PI..std::f64::consts::PI))
        .collect();
    let mut seq = vec![0.0; count];
    let mut par = vec![0.0; count];
    k_batch(&kernel, &thetas, &mut seq);
    k_batch_parallel(&kernel, &thetas, &mut par);
    assert_eq!(seq, par);
    let above = seq.iter().filter(|&&k| k > 0.05).count();
    assert_eq!(count_exceeding_parallel(&kernel, &thetas, 0.05), above);
    let mut flags = vec![false; count];
    k_exceeds_batch_parallel(&kernel, &thetas, 0.05, &mut flags);
    let per_config: Vec<bool> = thetas
        .chunks_exact(7)
        .map(|t| kernel.k_exceeds(t, 0.05))
        .collect();
    assert_eq!(flags, per_config);
    assert_eq!(flags.iter().filter(|&&b| b).count(), above);
}

/// The runner-up failure f′ (the stepper's kink partner) and ∇(f′σm) equal the reference's
/// second-smallest fσm and `gradients::failure_gradient`; the analysis equals `analyze`.
#[test]
fn runner_up_and_its_gradient_match_the_reference() {
    let mut rng = SmallRng::seed_from_u64(7);
    let mut robots: Vec<Robot> = ["pa10", "modified", "optimized"]
        .iter()
        .map(|k| preset(k).expect("preset"))
        .collect();
    for convention in [Convention::Standard, Convention::Modified] {
        for _ in 0..5 {
            robots.push(random_robot(&mut rng, 8, convention));
        }
    }
    let mut checked = 0;
    for robot in &robots {
        let kernel = FaultKernel::new(robot);
        let n = robot.dof();
        for _ in 0..300 {
            let theta = random_theta(&mut rng, n);
            let eval = kernel.evaluate(&theta);
            let (fast, runner_up, _) = analyze_with_runner_up(&eval);
            assert_eq!(fast, kernel.analyze(&theta));
            let second = runner_up.expect("n > 6 has a runner-up");
            assert_ne!(second.failure, fast.failures.worst);
            assert_eq!(second.sigma, fast.failures.sigma_fail[second.failure]);
            let kin = Kinematics::new(robot, &theta);
            let j = kin.jacobian();
            let m = analyze(&j).measures;
            let mut sorted = m.sigma_fail.clone();
            sorted.sort_by(f64::total_cmp);
            assert!(
                close(second.sigma, sorted[1]),
                "f′σm {} vs {}",
                second.sigma,
                sorted[1]
            );
            // The gradient is defined where f′ is unique and its σ₆ simple and nonzero.
            let mut fsvd = ftarm::reference::measures::failure_svd(&j, second.failure).sigma;
            fsvd.truncate(6);
            if sorted[2] - sorted[1] < 1e-6
                || sorted[1] - sorted[0] < 1e-6
                || sorted[1] < 1e-6
                || fsvd[4] - fsvd[5] < 1e-6
            {
                continue;
            }
            let reference = failure_gradient(&kin, &j, second.failure);
            let g = second.gradient(&eval);
            assert_gradient_close("∇f′σm", &g[..n], &reference, &theta);
            assert!(g[n..].iter().all(|&x| x == 0.0));
            checked += 1;
        }
    }
    assert!(checked > 2000, "only {checked} configurations checked");
}

/// The stepper's analysis (branch and bound for the two smallest fσm, secular iteration)
/// equals the lane analysis: K, F, the runner-up, σ₁, σ₆ and I to the kernel's tolerance, and
/// ∇K, ∇I to 1e-5 (its vectors are certified to 1e-6 in angle) where they are defined.
#[test]
fn ascent_analysis_matches_the_lane_analysis() {
    let mut rng = SmallRng::seed_from_u64(10);
    let mut robots: Vec<Robot> = ["pa10", "modified", "optimized"]
        .iter()
        .map(|k| preset(k).expect("preset"))
        .collect();
    for convention in [Convention::Standard, Convention::Modified] {
        for n in [6, 7, 7, 8, 9] {
            robots.push(random_robot(&mut rng, n, convention));
        }
    }
    let (mut values, mut gradients_checked) = (0, 0);
    for robot in &robots {
        let kernel = FaultKernel::new(robot);
        let n = robot.dof();
        for _ in 0..400 {
            let theta = random_theta(&mut rng, n);
            let eval = kernel.evaluate(&theta);
            let (full, runner_up, _) = analyze_with_runner_up(&eval);
            let a = analyze_ascent(&eval);
            let name = robot.name();
            assert!(
                close(a.k, full.failures.k),
                "{name}: K {} vs {}",
                a.k,
                full.failures.k
            );
            assert!(close(a.sigma_max, full.sigma_max), "{name}: σ1");
            assert!(close(a.sigma_min, full.sigma_min), "{name}: σ6");
            assert!(close(a.isotropy, full.isotropy), "{name}: I");
            let sorted = {
                let mut s = full.failures.sigma_fail().to_vec();
                s.sort_by(f64::total_cmp);
                s
            };
            match (a.runner_up, runner_up) {
                (Some(mine), Some(lane)) => {
                    assert!(close(mine.sigma, lane.sigma), "{name}: f′σm");
                    assert!(
                        mine.failure == lane.failure || sorted[2] - sorted[1] < 1e-9,
                        "{name}: f′ {} vs {}",
                        mine.failure,
                        lane.failure
                    );
                }
                (None, None) => assert!(n <= 6),
                other => panic!("{name}: runner-up {other:?}"),
            }
            if n > 6 {
                assert!(
                    a.worst == full.failures.worst || sorted[1] - sorted[0] < 1e-9,
                    "{name}: F {} vs {}",
                    a.worst,
                    full.failures.worst
                );
            }
            values += 1;
            let analysis = analyze(&Kinematics::new(robot, &theta).jacobian());
            let sv = &analysis.svd.sigma;
            if n <= 6
                || sorted[1] - sorted[0] < 1e-6
                || sorted[0] < 1e-6
                || sv[0] - sv[1] < 1e-6
                || sv[4] - sv[5] < 1e-6
                || sv[5] < 1e-6
            {
                continue;
            }
            let close_gradient = |what: &str, mine: &[f64], lane: &[f64]| {
                let norm = lane.iter().map(|g| g * g).sum::<f64>().sqrt().max(1.0);
                for (i, (x, y)) in mine.iter().zip(lane).enumerate() {
                    assert!(
                        (x - y).abs() <= 1e-5 * norm,
                        "{name}: {what}[{i}] {x:e} vs {y:e} at {theta:?}"
                    );
                }
            };
            close_gradient("∇K", &a.grad_k, &full.grad_k);
            close_gradient("∇I", &a.grad_i, &full.grad_i);
            gradients_checked += 1;
        }
    }
    assert!(
        values >= 5000 && gradients_checked > 2500,
        "{values} / {gradients_checked}"
    );
}

/// The kernel's FK gives the same end-effector frame as the reference kinematics.
#[test]
fn chain_end_effector_matches_the_reference_kinematics() {
    let mut rng = SmallRng::seed_from_u64(8);
    for convention in [Convention::Standard, Convention::Modified] {
        for _ in 0..20 {
            let robot = random_robot(&mut rng, 7, convention);
            let kernel = FaultKernel::new(&robot);
            for _ in 0..50 {
                let theta = random_theta(&mut rng, 7);
                let fast = kernel.evaluate(&theta).end_effector();
                let exact = Kinematics::new(&robot, &theta).end_effector;
                let dr = (fast.rotation - exact.rotation).abs().max();
                let dp = (fast.translation - exact.translation).abs().max();
                assert!(
                    dr <= 1e-14 && dp <= 1e-13,
                    "ΔR {dr:e} Δp {dp:e} at {theta:?}"
                );
            }
        }
    }
}

/// The probes' bound on ρK + I holds at nearby configurations (it may only be larger than the
/// kernel's value, by no less than the kernel's own error), and is tight at the probes' own
/// configuration: the stepper's line search rejects on it without an analysis. Both analyses'
/// probes: the lane path's and the stepper's (`analyze_ascent`, which keeps fewer failures).
#[test]
fn probe_bound_is_an_upper_bound_of_the_objective_nearby() {
    for ascent in [false, true] {
        probe_bound_holds(ascent);
    }
}

fn probe_bound_holds(ascent: bool) {
    let probes_of = |eval: &ftarm::kernel::ChainEval| {
        if ascent {
            analyze_ascent(eval).probes
        } else {
            analyze_with_runner_up(eval).2
        }
    };
    let mut rng = SmallRng::seed_from_u64(9);
    let mut robots: Vec<Robot> = ["pa10", "modified", "optimized"]
        .iter()
        .map(|k| preset(k).expect("preset"))
        .collect();
    for convention in [Convention::Standard, Convention::Modified] {
        for _ in 0..4 {
            robots.push(random_robot(&mut rng, 8, convention));
        }
    }
    let (mut tight, mut proved_lower) = (0, 0);
    for robot in &robots {
        let kernel = FaultKernel::new(robot);
        let n = robot.dof();
        for _ in 0..200 {
            let theta = random_theta(&mut rng, n);
            let rho = [0.0, 1.0, 5.0][rng.random_range(0..3)];
            let eval = kernel.evaluate(&theta);
            let fast = kernel.analyze(&theta);
            let Some(probes) = probes_of(&eval) else {
                continue;
            };
            let objective = |a: &ftarm::kernel::FastAnalysis| rho * a.failures.k + a.isotropy;
            let here = probes.objective_upper_bound(&eval.columns[..n], rho);
            let at = objective(&fast);
            assert!(
                here >= at - 1e-12 * (1.0 + rho),
                "bound {here} < {at} at the probes"
            );
            tight += usize::from(here - at <= 1e-9 * (1.0 + rho));
            for h in [1e-4, 1e-3, 1e-2, 0.05, 0.1] {
                let mut t2 = theta.clone();
                for t in &mut t2 {
                    *t += h * rng.random_range(-1.0..1.0);
                }
                let e2 = kernel.evaluate(&t2);
                let bound = probes.objective_upper_bound(&e2.columns[..n], rho);
                let value = objective(&kernel.analyze(&t2));
                // The exact objective is ≤ bound; the kernel's is within 1e-10 of it.
                assert!(
                    bound >= value - 1e-10 * (1.0 + rho) * (1.0 + value.abs()),
                    "{}: bound {bound} < objective {value} (h = {h}) at {t2:?}",
                    robot.name()
                );
                proved_lower += usize::from(bound < at);
                // Probes blended with the far end's (the line search's retry at half the step)
                // bound the objective at the midpoint too.
                if let Some(far) = probes_of(&e2) {
                    let mid: Vec<f64> = theta.iter().zip(&t2).map(|(a, b)| 0.5 * (a + b)).collect();
                    let em = kernel.evaluate(&mid);
                    let value = objective(&kernel.analyze(&mid));
                    let bound = probes
                        .interpolated(&far, 0.5)
                        .objective_upper_bound(&em.columns[..n], rho);
                    assert!(
                        bound >= value - 1e-10 * (1.0 + rho) * (1.0 + value.abs()),
                        "{}: blended bound {bound} < objective {value} (h = {h})",
                        robot.name()
                    );
                }
            }
        }
    }
    eprintln!(
        "tight at the probes: {tight}; nearby bounds below the start objective: {proved_lower}"
    );
    assert!(
        tight > 1500,
        "the bound is tight at the probes' configuration only {tight} times"
    );
}

/// `analyze_ascent_within` (the stepper's analysis) finds the same runner-up as
/// `analyze_ascent` whenever that one lies within the window reach·‖∇K‖ of K, and otherwise
/// reports none or one that is also outside it; K, F, the gradients and I are unchanged.
#[test]
fn windowed_runner_up_is_the_runner_up_inside_the_window() {
    let mut rng = SmallRng::seed_from_u64(12);
    let mut robots: Vec<Robot> = ["modified", "optimized"]
        .iter()
        .map(|k| preset(k).expect("preset"))
        .collect();
    for n in [7, 8, 9] {
        robots.push(random_robot(&mut rng, n, Convention::Standard));
    }
    let (mut inside, mut outside) = (0, 0);
    for robot in &robots {
        let kernel = FaultKernel::new(robot);
        for _ in 0..300 {
            let eval = kernel.evaluate(&random_theta(&mut rng, robot.dof()));
            let all = analyze_ascent(&eval);
            let second = all.runner_up.expect("n > 6 has a runner-up");
            let slope = all.grad_k.iter().map(|g| g * g).sum::<f64>().sqrt();
            for reach in [0.0, 0.01, 0.04, 0.2, 1.0] {
                let windowed = analyze_ascent_within(&eval, reach);
                assert_eq!(windowed.k, all.k);
                assert_eq!(windowed.worst, all.worst);
                assert_eq!(windowed.grad_k, all.grad_k);
                assert_eq!(windowed.isotropy, all.isotropy);
                assert_eq!(windowed.grad_i, all.grad_i);
                let window = reach * slope;
                if second.sigma - all.k <= window {
                    inside += 1;
                    let found = windowed.runner_up.expect("runner-up inside the window");
                    assert_eq!(found.failure, second.failure, "{}", robot.name());
                    assert_eq!(found.sigma, second.sigma);
                } else {
                    outside += 1;
                    if let Some(found) = windowed.runner_up {
                        assert!(found.sigma - all.k > window, "{}", robot.name());
                    }
                }
            }
        }
    }
    assert!(
        inside > 200 && outside > 200,
        "inside {inside}, outside {outside}"
    );
}

/// The branch and bound of the ascent analysis prunes: on seeded configurations of the Table
/// III arm and the Panda it computes σ₆ for only part of the seven failures (the rest proven
/// above K or above the runner-up window without a factorisation of their own): 1.49 and 1.40
/// of 7 per analysis, measured. A ±15 % band holds the pruning to them (a margin or window
/// that stops the pruning, or solves twice, fails), and no analysis solves more than n.
#[test]
fn the_ascent_analysis_prunes_most_failures() {
    for (key, measured) in [("optimized", MEAN_SOLVES[0]), ("panda", MEAN_SOLVES[1])] {
        let robot = preset(key).expect("preset");
        let kernel = FaultKernel::new(&robot);
        let mut rng = SmallRng::seed_from_u64(17);
        let (mut solves, mut count) = (0usize, 0usize);
        for _ in 0..2000 {
            let theta: Vec<f64> = robot
                .joints()
                .iter()
                .map(|j| match j.limits {
                    Some([lo, hi]) => rng.random_range(lo..hi),
                    None => rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
                })
                .collect();
            let a = analyze_ascent_within(&kernel.evaluate(&theta), 0.05);
            assert!(
                a.solved >= 1 && a.solved <= robot.dof(),
                "{key}: {} solves",
                a.solved
            );
            solves += a.solved;
            count += 1;
        }
        let mean = solves as f64 / count as f64;
        eprintln!("{key}: {mean:.3} failures solved per ascent analysis (of 7)");
        assert!(
            (0.85 * measured..=1.15 * measured).contains(&mean),
            "{key}: {mean:.3} solves per analysis, measured {measured}"
        );
    }
}

/// Mean failures solved per ascent analysis (window 0.05, 2000 seeded configurations), Table
/// III arm and Panda, measured 2026-12-18.
const MEAN_SOLVES: [f64; 2] = [1.490, 1.400];
