//! Properties of the fault-tolerance measures (eqs. 2–7) and invariants of the Table II arms.

mod common;

use ftarm::model::presets::preset;
use ftarm::reference::kinematics::{Jacobian, Kinematics};
use ftarm::reference::measures::analyze;
use nalgebra::{DMatrix, Matrix6};
use rand::Rng;

fn random_orthogonal(rng: &mut rand::rngs::SmallRng, n: usize) -> DMatrix<f64> {
    let a = DMatrix::from_fn(n, n, |_, _| rng.random_range(-1.0..1.0));
    a.qr().q()
}

#[test]
fn isotropic_jacobian_failure_values_are_sigma_times_null_vector_entries() {
    let mut rng = common::rng(20);
    for _ in 0..100 {
        let s = rng.random_range(0.1..3.0);
        let u = random_orthogonal(&mut rng, 6);
        let v = random_orthogonal(&mut rng, 7);
        // J = s · U [I 0] Vᵀ: all six singular values equal s; v₇ spans the nullspace.
        let j = Jacobian::from_fn(7, |r, c| {
            s * (0..6).map(|k| u[(r, k)] * v[(c, k)]).sum::<f64>()
        });
        let m = analyze(&j).measures;
        for f in 0..7 {
            let expected = s * v[(f, 6)].abs();
            assert!(
                (m.sigma_fail[f] - expected).abs() < 1e-12,
                "f={f}: {} vs {expected}",
                m.sigma_fail[f]
            );
        }
        assert!(m.isotropy > 1.0 - 1e-12);
        // Eq. 4: K ≤ σ√((n−m)/n) since Σ n_f² = 1.
        assert!(m.k <= s * (1.0f64 / 7.0).sqrt() + 1e-12);
        assert!((m.bound - s * (1.0f64 / 7.0).sqrt()).abs() < 1e-12);
    }
}

#[test]
fn failure_values_lie_between_sigma6_and_sigma1_times_null_entries_and_k_below_bound() {
    let mut rng = common::rng(21);
    for _ in 0..2000 {
        let j = Jacobian::from_fn(7, |_, _| rng.random_range(-1.0..1.0));
        let m = analyze(&j).measures;
        let null =
            DMatrix::from_fn(7, 7, |r, c| if r < 6 { j[(r, c)] } else { 0.0 }).svd(false, true);
        let vt = null.v_t.expect("v");
        let imin = (0..7)
            .min_by(|&a, &b| null.singular_values[a].total_cmp(&null.singular_values[b]))
            .expect("7 values");
        for f in 0..7 {
            let nf = vt[(imin, f)].abs();
            let sf = m.sigma_fail[f];
            assert!(sf >= m.singular_values[5] * nf - 1e-12);
            assert!(sf <= m.singular_values[0] * nf + 1e-12);
            // Removing a column never raises σ_m (interlacing).
            assert!(sf <= m.singular_values[5] + 1e-12);
        }
        assert!(
            m.k <= m.bound + 1e-12,
            "K = {} above eq. 4 bound {}",
            m.k,
            m.bound
        );
        assert_eq!(m.k, m.sigma_fail[m.worst]);
        assert!(m.sigma_fail.iter().all(|&s| s >= m.k));
    }
}

#[test]
fn the_bound_of_eq4_holds_for_any_number_of_joints() {
    // K ≤ σ·√((n − m)/n) (eq. 4, m = 6) for random 6×n Jacobians, n = 6…12; the bound is
    // computed here from the SVD's σ₁ (the paper's σ for an isotropic J). n = 7 alone cannot
    // tell n − 6 from n / 6; n ≥ 8 can.
    let mut rng = common::rng(22);
    for n in 6..=12 {
        for _ in 0..200 {
            let j = Jacobian::from_fn(n, |_, _| rng.random_range(-1.0..1.0));
            let m = analyze(&j).measures;
            let s1 = DMatrix::from_fn(6, n, |r, c| j[(r, c)])
                .singular_values()
                .max();
            let bound = s1 * ((n as f64 - 6.0) / n as f64).sqrt();
            assert!(
                (m.bound - bound).abs() <= 1e-12 * s1,
                "n = {n}: {} vs {bound}",
                m.bound
            );
            assert!(
                m.k <= m.bound + 1e-12,
                "n = {n}: K = {} above {}",
                m.k,
                m.bound
            );
        }
    }
}

#[test]
fn k_is_invariant_to_theta1_and_theta7_on_table2_arms() {
    let mut rng = common::rng(22);
    for name in ["modified", "optimized"] {
        let robot = preset(name).expect("preset");
        for _ in 0..200 {
            let theta = common::random_theta(&mut rng, 7);
            let base = analyze(&Kinematics::new(&robot, &theta).jacobian()).measures;
            let mut moved = theta.clone();
            moved[0] = rng.random_range(-3.0..3.0);
            moved[6] = rng.random_range(-3.0..3.0);
            let m = analyze(&Kinematics::new(&robot, &moved).jacobian()).measures;
            assert!(
                (m.k - base.k).abs() < 1e-12,
                "{name}: K {} vs {}",
                m.k,
                base.k
            );
            assert!((m.isotropy - base.isotropy).abs() < 1e-12);
            assert!(common::max_abs_diff(&m.sigma_fail, &base.sigma_fail) < 1e-12);
        }
    }
}

#[test]
fn measures_of_short_and_degenerate_matrices_are_finite() {
    let zero = Jacobian::zeros(7);
    let m = analyze(&zero).measures;
    assert_eq!(m.k, 0.0);
    assert_eq!(m.isotropy, 0.0);
    let j6 = Jacobian::from_column_slice(Matrix6::<f64>::identity().as_slice());
    let m = analyze(&j6).measures;
    assert_eq!(m.k, 0.0, "a 6-joint arm cannot tolerate a failure");
    assert!((m.isotropy - 1.0).abs() < 1e-15);
    assert_eq!(m.bound, 0.0);
    let j2 = Jacobian::from_fn(2, |r, c| f64::from(u8::from(r == c)));
    let m = analyze(&j2).measures;
    assert_eq!(m.singular_values, [1.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(m.isotropy, 0.0);
}
