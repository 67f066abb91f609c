//! Analytic ∇K (eqs. 11, 13) and ∇I (eq. 17) against central finite differences.

mod common;

use ftarm::model::dh::Convention;
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;
use ftarm::reference::gradients::{failure_gradient, gradients};
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::{analyze, failure_svd};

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
fn tie_subgradient_is_the_lowest_index_failure() {
    // Build an exact tie: the isotropic eq.-4 optimum has all |n_f| equal, so every fσm ties.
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
    assert_eq!(
        m.worst,
        m.sigma_fail
            .iter()
            .position(|&s| s == m.k)
            .expect("min exists")
    );
}
