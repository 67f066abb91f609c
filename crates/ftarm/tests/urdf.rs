//! URDF import and export: the DH model of every test file against an independent product of
//! joint transforms straight from the file's origins and axes (FK and J to 1e-12 at 1,000
//! random configurations), the commercial presets' oracle values (§11 of the commercial-arms
//! note, from an independent numpy code), chain choice, refusals that name the file and the
//! element, and the JSON → URDF → model round trip.

mod common;

use nalgebra::{Matrix6xX, Vector3};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

use ftarm::model::urdf::to_urdf;
use ftarm::model::urdf::{ChainChoice, UrdfChain, UrdfDocument, robot_from_urdf};
use ftarm::{Frame, Kinematics, PRESETS, Robot, analyze, preset};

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

/// A random arm of either convention with a random base and a random tool frame.
fn random_framed_robot(rng: &mut SmallRng, convention: ftarm::Convention) -> Robot {
    let mut spec = common::random_robot(rng, 7, convention).spec().clone();
    let frame = |rng: &mut SmallRng| ftarm::model::spec::FrameSpec {
        position: [0, 1, 2].map(|_| rng.random_range(-0.5..0.5)),
        rpy_deg: Some([0, 1, 2].map(|_| rng.random_range(-180.0..180.0))),
        matrix: None,
    };
    spec.base = Some(frame(rng));
    spec.tool = Some(frame(rng));
    for j in &mut spec.joints {
        if rng.random_bool(0.5) {
            j.limits_deg = Some([-150.0, 120.0]);
        }
    }
    Robot::new(spec).expect("valid")
}

/// Any robot written as URDF and read back is the same robot: the same world FK (tool frame
/// included) and J to 1e-12 at 1,000 configurations, the same limits and names.
#[test]
fn every_robot_round_trips_through_urdf() {
    let mut rng = SmallRng::seed_from_u64(19);
    let mut robots: Vec<Robot> = PRESETS
        .iter()
        .map(|p| preset(p.key).expect("preset"))
        .collect();
    for c in [ftarm::Convention::Standard, ftarm::Convention::Modified] {
        for _ in 0..4 {
            robots.push(random_framed_robot(&mut rng, c));
        }
    }
    for robot in robots {
        let text = to_urdf(&robot);
        let again = robot_from_urdf(&text, "exported.urdf", &ChainChoice::default())
            .unwrap_or_else(|e| panic!("{}: {e}", robot.name()));
        assert_eq!(again.dof(), robot.dof());
        let mut worst = 0.0_f64;
        for _ in 0..1000 {
            let q = random_q(&mut rng, robot.dof());
            let (a, b) = (Kinematics::new(&robot, &q), Kinematics::new(&again, &q));
            worst = worst
                .max((a.jacobian() - b.jacobian()).abs().max())
                .max(
                    (a.end_effector.translation - b.end_effector.translation)
                        .abs()
                        .max(),
                )
                .max(
                    (a.end_effector.rotation - b.end_effector.rotation)
                        .abs()
                        .max(),
                );
        }
        assert!(
            worst < 1e-12,
            "{}: round trip differs by {worst:e}",
            robot.name()
        );
        for (i, (x, y)) in robot.joints().iter().zip(again.joints()).enumerate() {
            match (x.limits, y.limits) {
                (None, None) => {}
                (Some(l), Some(m)) => {
                    assert!((l[0] - m[0]).abs() < 1e-12 && (l[1] - m[1]).abs() < 1e-12);
                }
                other => panic!("{}: joint {i} limits {other:?}", robot.name()),
            }
        }
    }
}

/// The base and tool frames move and turn the poses but change no singular value, and the fast
/// kernel's end-effector frame equals the reference FK with both frames.
#[test]
fn base_and_tool_frames_move_the_pose_but_not_k() {
    let mut rng = SmallRng::seed_from_u64(23);
    for c in [ftarm::Convention::Standard, ftarm::Convention::Modified] {
        let framed = random_framed_robot(&mut rng, c);
        let mut bare_spec = framed.spec().clone();
        bare_spec.base = None;
        bare_spec.tool = Some(ftarm::ToolSpec::at((*framed.tool()).into()));
        let bare = Robot::new(bare_spec).expect("valid");
        let kernel = ftarm::FaultKernel::new(&framed);
        for _ in 0..200 {
            let q = random_q(&mut rng, 7);
            let (a, b) = (Kinematics::new(&framed, &q), Kinematics::new(&bare, &q));
            let (ma, mb) = (
                analyze(&a.jacobian()).measures,
                analyze(&b.jacobian()).measures,
            );
            assert!((ma.k - mb.k).abs() < 1e-12 && (ma.isotropy - mb.isotropy).abs() < 1e-12);
            // world pose = base · (bare pose) · tool rotation.
            let expect = framed.base().compose(&Frame {
                rotation: b.end_effector.rotation * framed.tool_frame().rotation,
                translation: b.end_effector.translation,
            });
            assert!(
                (a.end_effector.translation - expect.translation)
                    .abs()
                    .max()
                    < 1e-12
            );
            assert!((a.end_effector.rotation - expect.rotation).abs().max() < 1e-12);
            let fast = kernel.chain().evaluate(&q).end_effector();
            assert!((fast.translation - a.end_effector.translation).abs().max() < 1e-12);
            assert!((fast.rotation - a.end_effector.rotation).abs().max() < 1e-12);
        }
    }
}

#[test]
fn the_default_chain_is_the_longest_and_ambiguity_names_the_candidates() {
    let tip = |file: &str| {
        let doc = UrdfDocument::parse(&read(file), file).expect("parses");
        UrdfChain::new(&doc, &ChainChoice::default()).map(|c| (c.base, c.tip, c.axes.len()))
    };
    assert_eq!(
        tip("fr3.urdf").expect("unique"),
        ("world".into(), "fr3_hand_tcp".into(), 7),
        "fixed joints after the last joint are followed while the way is unique; the prismatic fingers are ignored"
    );
    assert_eq!(
        tip("sawyer.urdf").expect("unique"),
        ("right_link0".into(), "right_flange".into(), 7),
        "the one-joint head_pan branch is not the longest chain"
    );
    for (file, names) in [
        (
            "iiwa14.urdf",
            &["'iiwa_flange'", "'iiwa_link_ee_kuka'", "'iiwa_link_ee'"][..],
        ),
        ("baxter.urdf", &["'left_flange'", "'right_flange'"][..]),
        (
            "jaco2_7dof.urdf",
            &[
                "'j2s7s300_link_finger_tip_1'",
                "'j2s7s300_link_finger_tip_3'",
            ][..],
        ),
    ] {
        let msg = tip(file).expect_err("ambiguous").to_string();
        for n in names {
            assert!(msg.contains(n), "{file}: {msg}");
        }
    }
    // The picker's list: every link with ≥ 2 turning joints above it, most first.
    let doc = UrdfDocument::parse(&read("jaco2_7dof.urdf"), "j").expect("parses");
    let c = ftarm::model::urdf::tip_candidates(&doc, None).expect("tree");
    assert_eq!(c[0].joints, 9);
    assert!(
        c.iter()
            .any(|t| t.link == "j2s7s300_flange" && t.joints == 7)
    );
}

#[test]
fn limits_names_and_axes_come_from_the_file() {
    let r = robot_from_urdf(&read("quirks.urdf"), "quirks.urdf", &ChainChoice::default())
        .expect("imports");
    assert_eq!(r.dof(), 4);
    let names: Vec<String> = (0..4).map(|i| r.joint_name(i)).collect();
    assert_eq!(names, ["arm/j1", "arm/j2", "arm/j3", "arm/j4"]);
    let limits: Vec<Option<[f64; 2]>> = r.joints().iter().map(|j| j.limits).collect();
    // No <limit>, a 0/0 <limit> and a continuous joint are unlimited; j4 keeps its radians.
    assert_eq!(&limits[..3], &[None, None, None]);
    let [lo, hi] = limits[3].expect("limited");
    assert!((lo + 2.0).abs() < 1e-15 && (hi - 1.5).abs() < 1e-15);
    let spec = r.spec();
    assert!(spec.base.is_some() && spec.tool.is_some());
    assert!(
        spec.description
            .as_deref()
            .is_some_and(|d| d.contains("world → arm/tcp"))
    );
}
