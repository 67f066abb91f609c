//! Analytic ∇K (eqs. 11, 13) and ∇I (eq. 17) against central finite differences.

mod common;

use ftarm::model::dh::Convention;
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;
use ftarm::reference::gradients::{failure_gradient, gradients};
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::{TIE_ABSOLUTE, TIE_RELATIVE, analyze, failure_svd, worst_failure};

/// Whether K and I are smooth at θ: unique worst failure and simple extreme singular values.
fn smooth(robot: &Robot, theta: &[f64]) -> bool {
    let j = Kinematics::new(robot, theta).jacobian();
    let a = analyze(&j);
    let m = &a.measures;
    let mut sf = m.sigma_fail.clone();
    sf.sort_by(f64::total_cmp);
    let fs = failure_svd(&j, m.worst).sigma;
    let s = &m.singular_values;
    sf[1] - sf[0] > 1e-3
        && fs[4] - fs[5] > 1e-3
        && s[0] - s[1] > 1e-3
        && s[4] - s[5] > 1e-3
        && m.k > 1e-3
}

fn check(robot: &Robot, theta: &[f64]) {
    let kin = Kinematics::new(robot, theta);
    let a = analyze(&kin.jacobian());
    let g = gradients(&kin, &a);
    let measure = |t: &[f64]| analyze(&Kinematics::new(robot, t).jacobian()).measures;
    let h = 1e-6;
    let fd_k = common::fd_gradient(theta, h, |t| measure(t).k);
    let fd_i = common::fd_gradient(theta, h, |t| measure(t).isotropy);
    let scale = |v: &[f64]| v.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    assert!(
        common::max_abs_diff(&g.grad_k, &fd_k) < 1e-6 * scale(&fd_k),
        "∇K {:?} vs {fd_k:?}",
        g.grad_k
    );
    assert!(
        common::max_abs_diff(&g.grad_i, &fd_i) < 1e-6 * scale(&fd_i),
        "∇I {:?} vs {fd_i:?}",
        g.grad_i
    );
    // The per-failure gradient agrees with ∇K for the worst failure.
    let gf = failure_gradient(&kin, &kin.jacobian(), a.measures.worst);
    assert!(common::max_abs_diff(&gf, &g.grad_k) < 1e-12);
}

#[test]
fn gradients_match_finite_differences_on_the_paper_arms() {
    let mut rng = common::rng(30);
    for name in ["modified", "optimized"] {
        let robot = preset(name).expect("preset");
        let mut checked = 0;
        while checked < 100 {
            let theta = common::random_theta(&mut rng, 7);
            if smooth(&robot, &theta) {
                check(&robot, &theta);
                checked += 1;
            }
        }
    }
    let robot = preset("optimized").expect("preset");
    check(&robot, robot.home());
}

#[test]
fn gradients_match_finite_differences_on_random_arms() {
    let mut rng = common::rng(31);
    let mut checked = 0;
    while checked < 200 {
        let convention = if checked % 2 == 0 {
            Convention::Standard
        } else {
            Convention::Modified
        };
        let n = [7, 8, 10][checked % 3];
        let robot = common::random_robot(&mut rng, n, convention);
        let theta = common::random_theta(&mut rng, n);
        if smooth(&robot, &theta) {
            check(&robot, &theta);
            checked += 1;
        }
    }
}

#[test]
fn gradients_vanish_where_the_measures_are_constant() {
    // θ1 and θ7 never change K or I on the Table II arms.
    let robot = preset("optimized").expect("preset");
    let mut rng = common::rng(32);
    for _ in 0..50 {
        let theta = common::random_theta(&mut rng, 7);
        let kin = Kinematics::new(&robot, &theta);
        let g = gradients(&kin, &analyze(&kin.jacobian()));
        for i in [0, 6] {
            assert!(g.grad_k[i].abs() < 1e-12 && g.grad_i[i].abs() < 1e-12);
        }
    }
}

#[test]
fn arms_of_fewer_than_six_joints_get_zero_gradients() {
    // K ≡ 0 and I ≡ 0 when n < 6 (J has fewer than six singular values): both gradients are
    // zeros of length n, not a panic on the missing σ₆ nor NaNs (found by mutating the guard).
    let mut rng = common::rng(33);
    for n in 2..6 {
        for conv in [Convention::Standard, Convention::Modified] {
            let robot = common::random_robot(&mut rng, n, conv);
            let theta = common::random_theta(&mut rng, n);
            let kin = Kinematics::new(&robot, &theta);
            let a = analyze(&kin.jacobian());
            assert_eq!((a.measures.k, a.measures.isotropy), (0.0, 0.0), "n = {n}");
            let g = gradients(&kin, &a);
            assert_eq!(g.grad_k, vec![0.0; n], "∇K for n = {n}");
            assert_eq!(g.grad_i, vec![0.0; n], "∇I for n = {n}");
        }
    }
    // n = 6: K ≡ 0 (any failure leaves five columns) but I > 0 has a gradient.
    let robot = common::random_robot(&mut rng, 6, Convention::Standard);
    let theta = common::random_theta(&mut rng, 6);
    let kin = Kinematics::new(&robot, &theta);
    let g = gradients(&kin, &analyze(&kin.jacobian()));
    assert_eq!(g.grad_k, vec![0.0; 6]);
    assert!(g.grad_i.iter().any(|x| x.abs() > 1e-6) && g.grad_i.iter().all(|x| x.is_finite()));
}

/// All seven failures of the isotropic eq.-4 optimum tie (|n_f| all equal; their fσm differ
/// in the last bits): F is joint 1 by the tie rule, whatever the rounding.
#[test]
fn an_exact_tie_of_all_failures_goes_to_joint_1() {
    use ftarm::reference::kinematics::Jacobian;
    let j = Jacobian::from_fn(7, |r, c| {
        // Rows of an orthonormal 6×7 frame orthogonal to (1,…,1)/√7 (Helmert basis).
        let k = r + 1;
        let norm = ((k * (k + 1)) as f64).sqrt();
        if c < k {
            1.0 / norm
        } else if c == k {
            -(k as f64) / norm
        } else {
            0.0
        }
    });
    let m = analyze(&j).measures;
    let spread = m
        .sigma_fail
        .iter()
        .fold(0.0f64, |a, &s| a.max((s - m.k).abs()));
    assert!(spread < 1e-12, "all failures tie: {:?}", m.sigma_fail);
    assert!(
        (m.k - (1.0f64 / 7.0).sqrt()).abs() < 1e-12,
        "eq. 4 holds with equality"
    );
    assert_eq!(m.worst, 0, "{:?}", m.sigma_fail);
    assert_eq!(worst_failure(&m.sigma_fail), 0);
    // The rule itself: within TIE_RELATIVE·K + TIE_ABSOLUTE a tie, beyond it not.
    let k = 0.5;
    let inside = k + 0.9 * (TIE_RELATIVE * k + TIE_ABSOLUTE);
    let outside = k + 1.1 * (TIE_RELATIVE * k + TIE_ABSOLUTE);
    assert_eq!(worst_failure(&[1.0, inside, 2.0, k]), 1);
    assert_eq!(worst_failure(&[1.0, outside, 2.0, k]), 3);
    assert_eq!(worst_failure(&[f64::NAN, 2.0, k]), 2);
}

/// A real tie on the Table III arm: bisecting along a line of configurations where the worst
/// failure switches from p to q until fσm_p and fσm_q agree to a few ulps, and taking the end
/// of the bracket where the higher index is smaller by rounding. Both the reference analysis
/// and the fast kernel name the lower index, ∇K is that failure's gradient (eq. 11, matching
/// its finite differences) and differs from the other failure's: the one-sided derivative the
/// README promises, not a choice made by rounding.
#[test]
fn a_real_tie_gives_the_lowest_index_failure_and_its_gradient() {
    let robot = preset("optimized").expect("preset");
    let kernel = ftarm::kernel::FaultKernel::new(&robot);
    let mut rng = common::rng(33);
    let sigma = |t: &[f64]| analyze(&Kinematics::new(&robot, t).jacobian()).measures;
    let mut ties = 0;
    let mut attempts = 0;
    while ties < 20 {
        attempts += 1;
        assert!(attempts < 2000, "only {ties} ties found");
        let a = common::random_theta(&mut rng, 7);
        let b: Vec<f64> = a.iter().map(|x| x + 0.05 * (rng_unit(&mut rng))).collect();
        let (ma, mb) = (sigma(&a), sigma(&b));
        if ma.worst == mb.worst || ma.k < 1e-2 || mb.k < 1e-2 {
            continue;
        }
        let (p, q) = (ma.worst.min(mb.worst), ma.worst.max(mb.worst));
        let point =
            |s: f64| -> Vec<f64> { a.iter().zip(&b).map(|(x, y)| x + s * (y - x)).collect() };
        let gap = |s: f64| {
            let m = sigma(&point(s));
            m.sigma_fail[p] - m.sigma_fail[q]
        };
        let (mut lo, mut hi) = (0.0, 1.0);
        let (glo, ghi) = (gap(lo), gap(hi));
        if glo.signum() == ghi.signum() {
            continue;
        }
        for _ in 0..70 {
            let mid = 0.5 * (lo + hi);
            if gap(mid).signum() == glo.signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        // The end where fσm_q < fσm_p: a strict-minimum rule would name q.
        let s = if gap(lo) > 0.0 { lo } else { hi };
        let theta = point(s);
        let kin = Kinematics::new(&robot, &theta);
        let j = kin.jacobian();
        let analysis = analyze(&j);
        let m = &analysis.measures;
        let mut sorted = m.sigma_fail.clone();
        sorted.sort_by(f64::total_cmp);
        // Only a tie of the two smallest failures counts (the switch may go through a third).
        let excess = m.sigma_fail[p] - m.sigma_fail[q];
        let real_tie = excess > 0.0
            && excess < 1e-13
            && sorted[0] == m.sigma_fail[q]
            && sorted[2] - sorted[1] > 1e-6;
        if !real_tie {
            continue;
        }
        assert_eq!(m.worst, p, "reference: {:?}", m.sigma_fail);
        assert_eq!(m.k, m.sigma_fail[q], "K is still the minimum");
        let fast = kernel.analyze(&theta);
        assert_eq!(
            fast.failures.worst,
            p,
            "kernel: {:?}",
            fast.failures.sigma_fail()
        );
        assert_eq!(kernel.failure_values(&theta).worst, p);
        let g = gradients(&kin, &analysis);
        let gp = failure_gradient(&kin, &j, p);
        let gq = failure_gradient(&kin, &j, q);
        assert!(common::max_abs_diff(&g.grad_k, &gp) < 1e-12);
        assert!(
            common::max_abs_diff(&gp, &gq) > 1e-3,
            "the two failures' gradients differ: {gp:?} {gq:?}"
        );
        assert!(common::max_abs_diff(&fast.grad_k[..7], &gp) < 1e-8);
        let fd = common::fd_gradient(&theta, 1e-6, |t| {
            failure_svd(&Kinematics::new(&robot, t).jacobian(), p).sigma_min6()
        });
        let scale = fd.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        assert!(common::max_abs_diff(&g.grad_k, &fd) < 1e-6 * scale);
        ties += 1;
    }
    eprintln!("{ties} ties in {attempts} attempts");
}

fn rng_unit(rng: &mut rand::rngs::SmallRng) -> f64 {
    use rand::Rng as _;
    rng.random_range(-1.0..1.0)
}

/// The kernel's per-failure gradients (the max-min ascent's bundle) equal the reference's
/// ∇(fσm) from the SVD of ᶠJ, for every failure f, where fσm is simple.
#[test]
fn kernel_failure_gradients_match_the_reference() {
    use ftarm::kernel::{FaultKernel, analyze_with_failure_vectors};
    use ftarm::solvers::sampling::uniform_config;
    use rand::SeedableRng;
    let mut rng = rand::rngs::SmallRng::seed_from_u64(11);
    let mut compared = 0;
    for name in ["optimized", "panda", "iiwa14"] {
        let robot = preset(name).expect("preset");
        let kernel = FaultKernel::new(&robot);
        for _ in 0..300 {
            let theta = uniform_config(&robot, &mut rng);
            let eval = kernel.evaluate(&theta);
            let (_, vectors) = analyze_with_failure_vectors(&eval);
            let vectors = vectors.expect("7 joints");
            let kin = Kinematics::new(&robot, &theta);
            let j = kin.jacobian();
            for f in 0..7 {
                let s = failure_svd(&j, f).sigma;
                if s[4] - s[5] < 1e-3 || s[5] < 1e-3 {
                    continue;
                }
                let reference = failure_gradient(&kin, &j, f);
                let fast = vectors.gradient(&eval, f);
                let scale = reference.iter().fold(1.0f64, |m, x| m.max(x.abs()));
                assert!(
                    common::max_abs_diff(&fast[..7], &reference) < 1e-9 * scale,
                    "{name} f = {f}: {:?} vs {reference:?}",
                    &fast[..7]
                );
                compared += 1;
            }
            assert_eq!(
                vectors.gradient(&eval, 7),
                [0.0; ftarm::model::robot::MAX_JOINTS]
            );
        }
    }
    assert!(compared > 5000, "only {compared} simple failures compared");
}
