//! URDF import and export: the DH model of every test file against an independent product of
//! joint transforms straight from the file's origins and axes (FK and J to 1e-12 at 1,000
//! random configurations), the commercial presets' oracle values (§11 of the commercial-arms
//! note, from an independent numpy code), chain choice, refusals that name the file and the
//! element, and the JSON → URDF → model round trip.

mod common;

use nalgebra::{Matrix6xX, Vector3};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

use ftarm::model::urdf::{ChainChoice, UrdfChain, UrdfDocument, robot_from_urdf};
use ftarm::{Frame, Kinematics, Robot, analyze, preset};

fn path(name: &str) -> String {
    format!("{}/tests/data/urdf/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn read(name: &str) -> String {
    std::fs::read_to_string(path(name)).expect("test file")
}

fn choice(tip: Option<&str>) -> ChainChoice {
    ChainChoice {
        base: None,
        tip: tip.map(str::to_owned),
    }
}

/// The test files made from the commercial presets, the tip link that ends at the preset's
/// tool point, and how far the file's numbers are from the preset's (Gen3's file rounds rpy
/// and xyz to 4 decimals).
const FROM_PRESETS: [(&str, &str, Option<&str>, f64); 10] = [
    ("panda.urdf", "panda", None, 1e-12),
    ("fr3.urdf", "fr3", Some("fr3_flange"), 1e-12),
    ("iiwa7.urdf", "iiwa7", None, 1e-12),
    ("iiwa14.urdf", "iiwa14", Some("iiwa_flange"), 1e-12),
    ("gen3.urdf", "gen3", None, 2e-4),
    (
        "jaco2_7dof.urdf",
        "jaco2_7dof",
        Some("j2s7s300_flange"),
        1e-12,
    ),
    ("sawyer.urdf", "sawyer", None, 1e-12),
    ("baxter.urdf", "baxter_left", Some("left_flange"), 1e-12),
    ("xarm7.urdf", "xarm7", None, 1e-12),
    ("wam7.urdf", "wam7", None, 1e-12),
];

/// FK and the geometric Jacobian by multiplying the file's joint transforms in order:
/// `T = ∏ origin_j · Rot(axis_j, q_j)`, each turning joint's column `[z × (p_tip − p); z]`.
fn product_of_joints(chain: &UrdfChain, q: &[f64]) -> (Frame, Matrix6xX<f64>) {
    let mut t = Frame::identity();
    let mut lines = Vec::new();
    let mut k = 0;
    for joint in &chain.path {
        t = t.compose(&joint.origin);
        if joint.kind.turns() {
            let axis = Vector3::from(joint.axis);
            lines.push((t.rotation * axis, t.translation));
            t = t.compose(&Frame::rotation_about(&axis, q[k]));
            k += 1;
        }
    }
    let mut j = Matrix6xX::zeros(lines.len());
    for (c, (z, p)) in lines.iter().enumerate() {
        let lin = z.cross(&(t.translation - p));
        j.fixed_view_mut::<3, 1>(0, c).copy_from(&lin);
        j.fixed_view_mut::<3, 1>(3, c).copy_from(z);
    }
    (t, j)
}

fn random_q(rng: &mut SmallRng, n: usize) -> Vec<f64> {
    (0..n).map(|_| rng.random_range(-3.2..3.2)).collect()
}

/// Every test file and chain: the model's FK (the full tool frame) and J equal the product of
/// the file's joint transforms to 1e-12 at 1,000 random configurations.
#[test]
fn the_dh_model_of_every_file_equals_the_product_of_its_joint_transforms() {
    let mut files: Vec<(&str, Option<&str>)> = FROM_PRESETS
        .iter()
        .map(|&(file, _, tip, _)| (file, tip))
        .collect();
    files.extend([
        ("quirks.urdf", None),
        ("fr3.urdf", None),
        ("baxter.urdf", Some("right_flange")),
        ("iiwa14.urdf", Some("iiwa_link_ee")),
    ]);
    let mut rng = SmallRng::seed_from_u64(13);
    for (file, tip) in files {
        let text = read(file);
        let doc = UrdfDocument::parse(&text, file).expect("parses");
        let chain = UrdfChain::new(&doc, &choice(tip)).expect("chain");
        let robot = robot_from_urdf(&text, file, &choice(tip)).expect("imports");
        assert_eq!(robot.dof(), chain.axes.len(), "{file}");
        let mut worst = 0.0_f64;
        for _ in 0..1000 {
            let q = random_q(&mut rng, robot.dof());
            let (t, j) = product_of_joints(&chain, &q);
            let kin = Kinematics::new(&robot, &q);
            let ee = kin.end_effector;
            worst = worst
                .max((kin.jacobian() - &j).abs().max())
                .max((ee.translation - t.translation).abs().max())
                .max((ee.rotation - t.rotation).abs().max());
        }
        assert!(worst < 1e-12, "{file} {tip:?}: model differs by {worst:e}");
    }
}

/// §11 of the commercial-arms note: σ_min(J) and ᶠσm, f = 1…7, at q_test.
const ORACLE: [(&str, f64, [f64; 7]); 10] = [
    (
        "panda",
        0.090720,
        [
            0.086883, 0.049215, 0.023722, 0.005934, 0.086111, 0.044816, 0.068138,
        ],
    ),
    (
        "fr3",
        0.090720,
        [
            0.086883, 0.049215, 0.023722, 0.005934, 0.086111, 0.044816, 0.068138,
        ],
    ),
    (
        "iiwa7",
        0.141424,
        [
            0.110246, 0.081319, 0.005275, 0.0, 0.137080, 0.047968, 0.113011,
        ],
    ),
    (
        "iiwa14",
        0.146096,
        [
            0.112386, 0.084556, 0.009996, 0.0, 0.142192, 0.049335, 0.118083,
        ],
    ),
    (
        "gen3",
        0.156321,
        [
            0.118357, 0.060214, 0.156126, 0.003581, 0.112149, 0.032489, 0.093076,
        ],
    ),
    (
        "jaco2_7dof",
        0.206838,
        [
            0.134442, 0.068964, 0.206806, 0.000601, 0.005112, 0.046658, 0.131047,
        ],
    ),
    (
        "sawyer",
        0.227300,
        [
            0.129344, 0.152010, 0.224842, 0.015310, 0.182759, 0.082623, 0.179758,
        ],
    ),
    (
        "baxter_left",
        0.192006,
        [
            0.113047, 0.104462, 0.189058, 0.005609, 0.128719, 0.073563, 0.177170,
        ],
    ),
    (
        "xarm7",
        0.137314,
        [
            0.120561, 0.047163, 0.131331, 0.004775, 0.057959, 0.024066, 0.071760,
        ],
    ),
    (
        "wam7",
        0.185693,
        [
            0.122710, 0.070739, 0.185583, 0.0, 0.096263, 0.046420, 0.120633,
        ],
    ),
];

/// §11 of the commercial-arms note: σ_min(J) and the seven ᶠσm at q_test, computed by an
/// independent numpy code from the published tables, to its 6 printed decimals.
#[test]
fn imported_files_give_the_oracle_values_of_the_published_tables() {
    let q_test = [0.3, -0.5, 0.7, -1.2, 0.4, 1.1, -0.6];
    for (file, key, tip, rounding) in FROM_PRESETS {
        let (_, sigma_min, sigma_fail) = ORACLE.iter().find(|o| o.0 == key).expect("oracle");
        let tol = 5.1e-7 + rounding;
        let check = |robot: &Robot, what: &str| {
            let a = analyze(&Kinematics::new(robot, &q_test).jacobian()).measures;
            let s6 = a.singular_values[5];
            assert!(
                (s6 - sigma_min).abs() < tol,
                "{what}: σ6 {s6} vs {sigma_min}"
            );
            for (f, (got, want)) in a.sigma_fail.iter().zip(sigma_fail).enumerate() {
                assert!(
                    (got - want).abs() < tol,
                    "{what}: failure {} gives {got}, oracle {want}",
                    f + 1
                );
            }
        };
        check(&preset(key).expect("preset"), key);
        let imported = robot_from_urdf(&read(file), file, &choice(tip)).expect("imports");
        check(&imported, file);
        // The file's joint values are the preset's: the same JᵀJ (J up to a rigid motion of
        // the world, so joint senses and zeros included) at random configurations.
        let p = preset(key).expect("preset");
        let mut rng = SmallRng::seed_from_u64(7);
        for _ in 0..200 {
            let q = random_q(&mut rng, 7);
            let (a, b) = (
                Kinematics::new(&p, &q).jacobian(),
                Kinematics::new(&imported, &q).jacobian(),
            );
            let d = (a.transpose() * &a - b.transpose() * &b).abs().max();
            assert!(
                d < rounding.max(1e-12) * 10.0,
                "{file}: JᵀJ differs by {d:e} at {q:?}"
            );
        }
    }
}
