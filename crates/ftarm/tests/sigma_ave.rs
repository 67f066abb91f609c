//! The fast σave (eq. 6, `kernel::sigma_ave_of`: Householder tridiagonal + implicit QL on
//! G = JJᵀ) against the path it replaced in the design search (nalgebra's
//! `symmetric_eigenvalues` of the same G) to 1e-12 relative, on thousands of random and
//! near-singular configurations of several Table II robots and the presets; and against the
//! reference SVD of J.

use ftarm::analysis::design_search::modified_arm;
use ftarm::kernel::{Chain, SigmaAveLanes, sigma_ave_of};
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;
use nalgebra::Matrix6;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

/// The design search's σave before the fast path: nalgebra's eigenvalues of the full G.
fn nalgebra_sigma_ave(chain: &Chain, theta: &[f64]) -> f64 {
    let eval = chain.evaluate(theta);
    let mut g = Matrix6::<f64>::zeros();
    for c in &eval.columns[..eval.n] {
        for r in 0..6 {
            for s in 0..6 {
                g[(r, s)] += c[r] * c[s];
            }
        }
    }
    g.symmetric_eigenvalues()
        .iter()
        .map(|l| l.max(0.0).sqrt())
        .sum::<f64>()
        / 6.0
}

fn robots() -> Vec<Robot> {
    let mut robots: Vec<Robot> = [(1.0, 0.0), (2.0, 0.0), (2.0, 1.0), (3.0, 0.7), (1.0, 1.0)]
        .iter()
        .map(|&(a, d7)| modified_arm(a, d7).expect("a Table II arm"))
        .collect();
    robots.extend(["optimized", "modified", "pa10"].map(|p| preset(p).expect("a preset")));
    robots
}

/// A configuration near a singularity: every joint at a multiple of π/2 (joint axes aligned
/// or the arm stretched), each moved by at most 10^-k, k ∈ 2..7, or (one time in eight) not
/// moved at all.
fn near_singular(rng: &mut SmallRng, n: usize) -> Vec<f64> {
    let k = rng.random_range(2..9);
    let scale = if k > 7 { 0.0 } else { 10f64.powi(-k) };
    (0..n)
        .map(|_| {
            f64::from(rng.random_range(-2..2)) * std::f64::consts::FRAC_PI_2
                + scale * rng.random_range(-1.0..1.0)
        })
        .collect()
}

#[test]
fn fast_sigma_ave_matches_the_nalgebra_path_to_1e_12() {
    let mut rng = SmallRng::seed_from_u64(15);
    let (mut worst, mut worst_ratio, mut cases, mut floored) = (0.0_f64, 1.0_f64, 0, 0);
    for robot in robots() {
        let chain = Chain::new(&robot);
        let n = robot.dof();
        for i in 0..3000 {
            let theta: Vec<f64> = if i % 2 == 0 {
                (0..n)
                    .map(|_| rng.random_range(-std::f64::consts::PI..std::f64::consts::PI))
                    .collect()
            } else {
                near_singular(&mut rng, n)
            };
            let sv = analyze(&Kinematics::new(&robot, &theta).jacobian())
                .measures
                .singular_values;
            let ratio = sv[5] / sv[0];
            let old = nalgebra_sigma_ave(&chain, &theta);
            let eval = chain.evaluate(&theta);
            let new = sigma_ave_of(&eval.columns[..n]);
            let rel = (new - old).abs() / old;
            // Within ~1e-4 (σ₆/σ₁) of a singularity any Gram path has a √(ε·tr G) floor on
            // σ₆ (see `kernel::sigma_ave`); the comparison is held to 1e-12 outside it.
            if ratio >= 1e-4 {
                assert!(
                    rel <= 1e-12,
                    "{}: θ = {theta:?}: fast {new} vs nalgebra {old} ({rel:e}, σ₆/σ₁ = {ratio:e})",
                    robot.name()
                );
                worst = worst.max(rel);
                worst_ratio = worst_ratio.min(ratio);
                cases += 1;
            } else {
                let floor = 6.0 * (f64::EPSILON * sv.iter().map(|s| s * s).sum::<f64>()).sqrt();
                assert!(
                    (new - old).abs() * 6.0 <= floor,
                    "{theta:?}: {new} vs {old}"
                );
                floored += 1;
            }
            let exact = sv.iter().sum::<f64>() / 6.0;
            let bound = 1e-12 + 6.0 * f64::EPSILON * sv[0] * sv[0] / sv[5].max(1e-8);
            assert!(
                (new - exact).abs() <= bound,
                "{theta:?}: {new} vs SVD {exact}"
            );
        }
    }
    assert!(
        cases > 15_000 && floored > 1000,
        "{cases} comparisons, {floored} floored"
    );
    eprintln!(
        "worst relative difference {worst:e} over {cases} (σ₆/σ₁ down to {worst_ratio:e}); {floored} closer to a singularity"
    );
}

#[test]
fn a_batch_gives_every_lane_its_value_alone() {
    let mut rng = SmallRng::seed_from_u64(16);
    let chain = Chain::new(&modified_arm(2.0, 1.0).expect("a Table II arm"));
    let mut lanes = SigmaAveLanes::new();
    for len in 1..=8 {
        let thetas: Vec<Vec<f64>> = (0..len)
            .map(|i| {
                if i % 3 == 2 {
                    near_singular(&mut rng, 7)
                } else {
                    (0..7).map(|_| rng.random_range(-3.0..3.0)).collect()
                }
            })
            .collect();
        for t in &thetas {
            lanes.push(&chain.evaluate(t).columns[..7]);
        }
        assert_eq!(lanes.len(), len);
        let batch = lanes.finish();
        assert!(lanes.is_empty());
        for (t, x) in thetas.iter().zip(batch) {
            let alone = sigma_ave_of(&chain.evaluate(t).columns[..7]);
            assert_eq!(x.to_bits(), alone.to_bits(), "{t:?}");
        }
    }
}
