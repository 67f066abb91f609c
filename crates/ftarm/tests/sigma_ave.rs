//! The fast σave (eq. 6, `kernel::sigma_ave_of`: Householder tridiagonal + implicit QL on
//! G = JJᵀ) against the path it replaced in the design search (nalgebra's
//! `symmetric_eigenvalues` of the same G) to 1e-12 relative, on thousands of random and
//! near-singular configurations of several Table II robots and the presets; and against the
//! reference SVD of J.

use ftarm::analysis::design_search::modified_arm;
use ftarm::kernel::{Chain, FaultKernel, sigma_ave_of};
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
/// or the arm stretched), each moved by at most 10^-k, k ∈ 2..7.
fn near_singular(rng: &mut SmallRng, n: usize) -> Vec<f64> {
    let scale = 10f64.powi(-rng.random_range(2..7));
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
        let kernel = FaultKernel::new(&robot);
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
            assert_eq!(new.to_bits(), kernel.sigma_ave(&theta).to_bits());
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
