//! Property-based fuzzing of the URDF reader, chain checks and DH conversion: byte-level
//! mutations of every committed test file, and generated trees that are mostly valid with a
//! hostile detail or two (bad numbers, zero axes, missing or repeated links, cycles, prismatic
//! or mimic joints, huge or tiny lengths). Nothing may panic; every rejection starts with the
//! file name and says what is wrong; every accepted robot gives finite measures at its home and
//! at a random configuration, and its model equals the file's joint product. The accepted share
//! is counted and asserted, so the last property really runs. `FTARM_FUZZ_CASES` sets the case
//! count (default 100 000 in all, half a property; the long run uses 10⁶).

use std::fmt::Write as _;
use std::sync::atomic::{AtomicU32, Ordering};

use ftarm::model::urdf::{ChainChoice, UrdfChain, UrdfDocument, robot_from_urdf};
use ftarm::{Frame, Kinematics, analyze};
use nalgebra::Vector3;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

fn runner(share: u32) -> TestRunner {
    let cases = std::env::var("FTARM_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000u32);
    TestRunner::new(Config {
        cases: (cases / share).max(1),
        failure_persistence: None,
        ..Config::default()
    })
}

/// Checks one input; returns whether it was accepted.
fn check(text: &str, tip: Option<String>) -> Result<bool, TestCaseError> {
    let choice = ChainChoice { base: None, tip };
    match robot_from_urdf(text, "fuzz.urdf", &choice) {
        Ok(robot) => {
            for theta in [robot.home().to_vec(), vec![0.7; robot.dof()]] {
                let m = analyze(&Kinematics::new(&robot, &theta).jacobian()).measures;
                prop_assert!(m.k.is_finite() && m.isotropy.is_finite() && m.sigma_ave.is_finite());
            }
            // The DH model equals the product of the file's joint transforms (axes within
            // 1e-9 rad of parallel are treated as parallel, hence the tolerance).
            let doc = UrdfDocument::parse(text, "fuzz.urdf").expect("parsed once already");
            let chain = UrdfChain::new(&doc, &choice).expect("chosen once already");
            let q = vec![0.7; robot.dof()];
            let mut t = Frame::identity();
            let mut k = 0;
            for j in &chain.path {
                t = t.compose(&j.origin);
                if j.kind.turns() {
                    t = t.compose(&Frame::rotation_about(&Vector3::from(j.axis), q[k]));
                    k += 1;
                }
            }
            let ee = Kinematics::new(&robot, &q).end_effector;
            let scale = 1.0 + t.translation.norm();
            let err = (ee.translation - t.translation).norm() / scale;
            prop_assert!(err < 1e-9, "model differs from the file by {err:e}");
            Ok(true)
        }
        Err(e) => {
            let msg = e.to_string();
            prop_assert!(msg.starts_with("fuzz.urdf"), "unnamed rejection: {msg}");
            prop_assert!(msg.len() > "fuzz.urdf: ".len() + 5, "empty reason: {msg}");
            Ok(false)
        }
    }
}

fn test_files() -> Vec<String> {
    let dir = format!("{}/tests/data/urdf", env!("CARGO_MANIFEST_DIR"));
    let mut out = Vec::new();
    for d in [dir.clone(), format!("{dir}/bad")] {
        for entry in std::fs::read_dir(&d).expect("test data") {
            let p = entry.expect("entry").path();
            if p.extension().is_some_and(|e| e == "urdf") {
                out.push(std::fs::read_to_string(&p).expect("read"));
            }
        }
    }
    out.sort();
    out
}

const ALPHABET: &[u8] = b"<>/=\"' \n0123456789.-eE+abcdefghijklmnoprstuvxyz_:";

#[test]
fn mutated_test_files_never_panic() {
    let files = test_files();
    let accepted = AtomicU32::new(0);
    let mutation = (
        0..4u8,
        any::<prop::sample::Index>(),
        1..40usize,
        any::<u8>(),
    );
    let strategy = (
        0..files.len(),
        prop::collection::vec(mutation, 1..6),
        prop::option::of("[a-z_0-9/]{1,20}"),
    );
    runner(2)
        .run(&strategy, |(f, edits, tip)| {
            let mut bytes = files[f].clone().into_bytes();
            for (kind, at, len, b) in edits {
                if bytes.is_empty() {
                    break;
                }
                let i = at.index(bytes.len());
                let j = (i + len).min(bytes.len());
                let c = ALPHABET[usize::from(b) % ALPHABET.len()];
                match kind {
                    0 => bytes[i] = c,
                    1 => {
                        bytes.drain(i..j);
                    }
                    2 => bytes.insert(i, c),
                    _ => {
                        let copy = bytes[i..j].to_vec();
                        bytes.splice(i..i, copy);
                    }
                }
            }
            let text = String::from_utf8_lossy(&bytes);
            if check(&text, tip)? {
                accepted.fetch_add(1, Ordering::Relaxed);
            }
            Ok(())
        })
        .expect("no mutated URDF breaks the importer");
    eprintln!(
        "mutated URDF files: {} accepted",
        accepted.load(Ordering::Relaxed)
    );
}

/// A hostile number now and then, an ordinary one mostly.
fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        400 => (-2.0..2.0f64).prop_map(|x| format!("{x}")),
        100 => prop::sample::select(vec!["0", "1", "-1", "1.5707963267948966", "3.1416", "1.5708"]).prop_map(str::to_owned),
        2 => prop::sample::select(vec!["nan", "inf", "1e308", "-1e308", "1e-320", "abc", "", "1 2", "0x10", "1e999"]).prop_map(str::to_owned),
    ]
}

fn triple() -> impl Strategy<Value = String> {
    prop_oneof![
        200 => (number(), number(), number()).prop_map(|(a, b, c)| format!("{a} {b} {c}")),
        1 => Just("0 0 0".to_owned()),
        1 => Just("1 2".to_owned()),
    ]
}

/// One joint: (parent offset, type, origin xyz, rpy, axis, limits, mimic).
type JointParts = (
    usize,
    u8,
    String,
    String,
    String,
    Option<(String, String)>,
    bool,
);

fn joint() -> impl Strategy<Value = JointParts> {
    (
        prop_oneof![40 => Just(0usize), 1 => Just(1usize), 1 => Just(2usize)],
        prop_oneof![120 => Just(0u8), 30 => Just(1u8), 30 => Just(2u8), 1 => Just(3u8), 1 => Just(4u8)],
        triple(),
        triple(),
        triple(),
        prop::option::of(prop_oneof![
            30 => (-3.0..0.0f64, 0.01..3.0f64).prop_map(|(lo, w)| (format!("{lo}"), format!("{}", lo + w))),
            1 => (number(), number()),
        ]),
        prop::bool::weighted(0.005),
    )
}

/// A URDF text from generated parts: a chain that sometimes branches (parent offset > 0),
/// sometimes names a missing link or repeats one, sometimes has no root.
fn urdf_text(joints: &[JointParts], flaw: u8) -> String {
    let n = joints.len();
    let mut s = String::from("<?xml version=\"1.0\"?>\n<robot name=\"fuzz\">\n");
    for i in 0..=n {
        let _ = writeln!(s, "  <link name=\"l{i}\"/>");
    }
    if flaw == 1 {
        s.push_str("  <link name=\"l0\"/>\n");
    }
    for (i, (back, kind, xyz, rpy, axis, limits, mimic)) in joints.iter().enumerate() {
        let parent = i.saturating_sub(*back);
        let parent = if flaw == 2 && i == n / 2 {
            n + 5
        } else {
            parent
        };
        let child = if flaw == 3 && i == n - 1 { 0 } else { i + 1 };
        let kind = ["revolute", "continuous", "fixed", "prismatic", "floating"][usize::from(*kind)];
        let _ = write!(
            s,
            "  <joint name=\"j{i}\" type=\"{kind}\"><parent link=\"l{parent}\"/><child link=\"l{child}\"/><origin xyz=\"{xyz}\" rpy=\"{rpy}\"/><axis xyz=\"{axis}\"/>"
        );
        if let Some((lo, hi)) = limits {
            let _ = write!(
                s,
                "<limit lower=\"{lo}\" upper=\"{hi}\" effort=\"1\" velocity=\"1\"/>"
            );
        }
        if *mimic {
            s.push_str("<mimic joint=\"j0\"/>");
        }
        s.push_str("</joint>\n");
    }
    s.push_str("</robot>\n");
    s
}

#[test]
fn generated_trees_never_panic_and_mostly_import() {
    let accepted = AtomicU32::new(0);
    let total = AtomicU32::new(0);
    let strategy = (
        prop::collection::vec(joint(), 1..14),
        prop_oneof![40 => Just(0u8), 1 => Just(1u8), 1 => Just(2u8), 1 => Just(3u8)],
    );
    runner(2)
        .run(&strategy, |(joints, flaw)| {
            total.fetch_add(1, Ordering::Relaxed);
            if check(&urdf_text(&joints, flaw), None)? {
                accepted.fetch_add(1, Ordering::Relaxed);
            }
            Ok(())
        })
        .expect("no generated URDF breaks the importer");
    let (a, t) = (
        accepted.load(Ordering::Relaxed),
        total.load(Ordering::Relaxed),
    );
    eprintln!("generated URDF trees: {a} of {t} accepted");
    assert!(
        f64::from(a) >= 0.2 * f64::from(t),
        "only {a} of {t} generated trees were accepted: the accepted-robot property barely runs"
    );
}

/// A case the generated trees once found: two coaxial joints whose first axis is 2.5e-6 rad
/// from the base x axis (rpy pitch 1.5708). Frame 0's x axis was then the base x made
/// perpendicular to z₀ — a difference of nearly equal vectors — and its roll–pitch–yaw, next
/// to gimbal lock, amplified the lost digits into a model 3e-5 off the file. Now the model
/// equals the file's joint product to round-off.
#[test]
fn a_first_axis_next_to_the_base_x_axis_keeps_the_model_exact() {
    let joints = vec![
        (
            0,
            0,
            "0 0 0".into(),
            "1 1.5708 1".into(),
            "0 0 1.4013785281813624".into(),
            None,
            false,
        ),
        (
            0,
            0,
            "0 0 -1.4280109466664457".into(),
            "0 0 0".into(),
            "0 0 -0.5514774539161382".into(),
            None,
            false,
        ),
    ];
    let accepted = check(&urdf_text(&joints, 0), None).map_err(|e| e.to_string());
    assert_eq!(accepted, Ok(true));
    // Near gimbal lock as well: every pitch within 1e-4 of ±90° and a first axis along x.
    for (rpy, axis) in [
        ("0.3 1.5707 -2", "1 0 0"),
        ("2 -1.5708 0.5", "0 0 1"),
        ("0 1.57079 0", "1 0.2 0"),
    ] {
        let joints = vec![
            (0, 0, "0.1 0 0".into(), rpy.into(), axis.into(), None, false),
            (
                0,
                0,
                "0 0.4 0.2".into(),
                "0 0 0".into(),
                "0 1 0".into(),
                None,
                false,
            ),
        ];
        let accepted = check(&urdf_text(&joints, 0), None).map_err(|e| e.to_string());
        assert_eq!(accepted, Ok(true), "rpy {rpy}, axis {axis}");
    }
}
