//! `kernel::fast_measures` (the measures of a batch of Jacobians on the fast path) against the
//! reference SVDs (`measures::analyze`): every fσm, K, σ₆ and I to 1e-10 relative / 1e-12
//! absolute, σ₁…σ₅ to 64·ε·tr(JJᵀ)/σᵢ (eigenvalues of the Gram matrix), σave to 1e-12
//! relative; the fσm bit-equal to `FaultKernel::failure_values`; a Jacobian in a batch of eight
//! equal to the same Jacobian alone; `k_of_columns` bit-equal to `FaultKernel::k`.

use ftarm::kernel::{
    Chain, Column, FastMeasures, FaultKernel, fast_measures, fast_measures_lanes, k_of_columns,
};
use ftarm::model::presets::preset;
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

const REL: f64 = 1e-10;
const ABS: f64 = 1e-12;

fn close(fast: f64, exact: f64) -> bool {
    (fast - exact).abs() <= ABS.max(REL * exact.abs())
}

fn columns(chain: &Chain, theta: &[f64]) -> Vec<Column> {
    let eval = chain.evaluate(theta);
    eval.columns[..eval.n].to_vec()
}

fn check(name: &str, cols: &[Column], m: &FastMeasures, theta: &[f64]) {
    let j = nalgebra::Matrix6xX::from_fn(cols.len(), |r, c| cols[c][r]);
    let reference = analyze(&j).measures;
    for (f, (&a, &b)) in m
        .failures
        .sigma_fail()
        .iter()
        .zip(&reference.sigma_fail)
        .enumerate()
    {
        assert!(
            close(a, b),
            "{name}: fσm f = {f}: {a:e} vs {b:e} at {theta:?}"
        );
    }
    assert!(
        close(m.failures.k, reference.k),
        "{name}: K {} vs {}",
        m.failures.k,
        reference.k
    );
    let s = reference.singular_values;
    let trace: f64 = s.iter().map(|x| x * x).sum();
    for (i, (&fast, &exact)) in m.sigma.iter().zip(&s).take(5).enumerate() {
        let tol = 64.0 * f64::EPSILON * trace / exact.max(1e-300);
        assert!(
            (fast - exact).abs() <= tol,
            "{name}: σ{} {fast} vs {exact}",
            i + 1
        );
    }
    assert!(
        close(m.sigma[5], s[5]),
        "{name}: σ6 {} vs {}",
        m.sigma[5],
        s[5]
    );
    assert!(
        close(m.isotropy, reference.isotropy),
        "{name}: I {} vs {}",
        m.isotropy,
        reference.isotropy
    );
    assert_eq!(
        m.sigma_ave,
        m.sigma.iter().sum::<f64>() / 6.0,
        "{name}: σave is eq. 6's mean"
    );
    if s[5] * s[5] >= 1e-4 * trace {
        // Away from a singularity every σᵢ is good to ~1e-13 relative, so is their mean.
        assert!(
            (m.sigma_ave - reference.sigma_ave).abs() <= 1e-12 * reference.sigma_ave,
            "{name}: σave {} vs {}",
            m.sigma_ave,
            reference.sigma_ave
        );
    }
}

#[test]
fn presets_match_the_reference_and_batches_equal_single_jacobians() {
    let mut rng = SmallRng::seed_from_u64(7);
    let mut checked = 0;
    for key in ["pa10", "modified", "optimized", "panda", "iiwa7", "sawyer"] {
        let robot = preset(key).expect("preset");
        let kernel = FaultKernel::new(&robot);
        for _ in 0..125 {
            let thetas: Vec<Vec<f64>> = (0..8)
                .map(|_| {
                    (0..robot.dof())
                        .map(|_| rng.random_range(-3.1..3.1))
                        .collect()
                })
                .collect();
            let cols: Vec<Vec<Column>> =
                thetas.iter().map(|t| columns(kernel.chain(), t)).collect();
            let slices: Vec<&[Column]> = cols.iter().map(Vec::as_slice).collect();
            let mut batch = [fast_measures(&cols[0]); 8];
            fast_measures_lanes(&slices, &mut batch);
            for ((theta, c), m) in thetas.iter().zip(&cols).zip(&batch) {
                check(key, c, m, theta);
                assert_eq!(
                    *m,
                    fast_measures(c),
                    "{key}: a lane of a batch differs from alone"
                );
                let fv = kernel.failure_values(theta);
                assert_eq!(
                    m.failures.sigma_fail(),
                    fv.sigma_fail(),
                    "{key}: not the kernel's fσm"
                );
                assert_eq!(
                    k_of_columns(c).to_bits(),
                    kernel.k(theta).to_bits(),
                    "{key}: K"
                );
                // The chain's J is the reference J to round-off (levers ≲ 5 m).
                let reference = Kinematics::new(&robot, theta).jacobian();
                for (k, col) in c.iter().enumerate() {
                    for r in 0..6 {
                        assert!((col[r] - reference[(r, k)]).abs() < 1e-14, "{key}: J");
                    }
                }
                checked += 1;
            }
        }
    }
    eprintln!("{checked} configurations checked");
    assert_eq!(checked, 6 * 1000);
}

#[test]
fn fewer_columns_than_six_give_zero_failures_and_the_svd_singular_values() {
    let mut rng = SmallRng::seed_from_u64(8);
    for n in 1..=6 {
        for _ in 0..200 {
            let cols: Vec<Column> = (0..n)
                .map(|_| std::array::from_fn(|_| rng.random_range(-1.0..1.0)))
                .collect();
            let m = fast_measures(&cols);
            assert_eq!(m.failures.k, 0.0);
            assert!(m.failures.sigma_fail().iter().all(|&s| s == 0.0));
            check(&format!("n = {n}"), &cols, &m, &[]);
        }
    }
}
