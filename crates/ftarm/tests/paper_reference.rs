//! The paper's published numbers: eq. 5, Table III at the design configuration (eq. 18),
//! and PA-10's K ≡ 0 (Table I).

mod common;

use ftarm::io::matrix_file::parse_matrix;
use ftarm::model::presets::preset;
use ftarm::reference::kinematics::{Jacobian, Kinematics};
use ftarm::reference::measures::analyze;

/// Eq. 5 exactly as printed (two decimals).
const EQ5: &str = "
 1  0.43  0.75 -0.54  0.14  0.33 -0.38
 0 -0.60  0.65  0.46 -0.79 -0.19 -0.81
 0 -0.67 -0.14 -0.70  0.60 -0.93 -0.46
 0  0.77  0.15  0.84  0.58 -0.69 -0.43
 1 -0.15 -0.36  0.33 -0.42 -0.72  0.59
 0  0.62 -0.92 -0.43 -0.69 -0.10 -0.68";

/// Table III's Jacobian at eq. 18, printed to five decimals in issue #2.
const TABLE3_J: [[f64; 7]; 6] = [
    [
        -0.09900, 0.60890, -0.09113, -0.95908, 0.60281, 0.80426, 0.00000,
    ],
    [
        1.05188, 0.00000, -1.26966, 0.72196, -0.02662, -0.51779, 0.00000,
    ],
    [
        0.00000, -1.05188, 0.03868, -0.59576, -0.91793, 0.54319, 0.00000,
    ],
    [
        0.00000, 0.00000, 0.39073, -0.68407, 0.70893, -0.54876, -0.40531,
    ],
    [
        0.00000, 1.00000, 0.00000, -0.66913, -0.51623, 0.02424, -0.88195,
    ],
    [
        1.00000, 0.00000, 0.92050, 0.29037, 0.48054, 0.83563, -0.24059,
    ],
];

#[test]
fn eq5_printed_matrix_matches_independent_values_and_the_paper() {
    let j = parse_matrix(EQ5, "eq5").expect("eq. 5 parses");
    let m = analyze(&j).measures;
    // Values of the printed (rounded) matrix, from an independent LAPACK SVD.
    assert!((m.k - 0.51803).abs() < 1e-5, "K = {}", m.k);
    assert!(
        (m.singular_values[0] - 1.58810).abs() < 1e-5,
        "σ1 = {}",
        m.singular_values[0]
    );
    assert!(
        (m.singular_values[5] - 1.46930).abs() < 1e-5,
        "σ6 = {}",
        m.singular_values[5]
    );
    // The paper's values come from the unrounded matrix.
    assert!((m.k - 0.5196).abs() < 0.006);
    assert!((m.singular_values[0] - 1.5829).abs() < 0.006);
    assert!((m.singular_values[5] - 1.4726).abs() < 0.006);
    // Eq. 6 as quoted in §III (1.52702) and eq. 4: K below σ1·√(1/7).
    assert!(
        (m.sigma_ave - 1.52702).abs() < 1e-5,
        "σave = {}",
        m.sigma_ave
    );
    assert!(m.k <= m.bound);
}

#[test]
fn table3_design_configuration() {
    let robot = preset("optimized").expect("preset");
    let theta = common::radians(&[0.0, 23.0, 132.0, 316.0, 307.0, 273.0, 114.0]);
    assert_eq!(robot.home(), theta.as_slice());
    let j = Kinematics::new(&robot, &theta).jacobian();
    for (r, row) in TABLE3_J.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            assert!(
                (j[(r, c)] - v).abs() <= 5.1e-6,
                "J[{r}][{c}] = {} vs printed {v}",
                j[(r, c)]
            );
        }
    }
    let m = analyze(&j).measures;
    assert!((m.k - 0.366752).abs() < 1e-6, "K = {}", m.k);
    assert!((m.k - 0.3672).abs() < 5e-4, "paper's K = 0.3672");
    assert_eq!(m.worst + 1, 2, "worst joint F");
}

#[test]
fn pa10_has_zero_fault_tolerance_and_the_elbow_is_worst() {
    let robot = preset("pa10").expect("preset");
    let mut rng = common::rng(10);
    let mut tried = 0;
    while tried < 2000 {
        let theta = common::random_theta(&mut rng, 7);
        let j: Jacobian = Kinematics::new(&robot, &theta).jacobian();
        let m = analyze(&j).measures;
        assert!(m.k <= 1e-12, "K = {} at {theta:?}", m.k);
        if m.singular_values[5] < 1e-3 {
            continue; // J itself singular: every failure ties at 0.
        }
        tried += 1;
        assert_eq!(m.worst + 1, 4, "F at {theta:?}: {:?}", m.sigma_fail);
        let second = m
            .sigma_fail
            .iter()
            .enumerate()
            .filter(|&(f, _)| f != 3)
            .map(|(_, &s)| s)
            .fold(f64::INFINITY, f64::min);
        assert!(second > 1e-9, "only the elbow is irreplaceable");
    }
}
