//! Property-based fuzzing of the robot JSON parser and validator: arbitrary JSON trees,
//! byte-level mutations of the presets, structured specs with hostile numbers, and
//! mostly-valid specs with exactly one bad field. Nothing may panic; every rejection starts
//! with the source name (or the field) and says what is wrong; a bad field is refused by its
//! own name; every accepted robot yields finite measures. `FTARM_FUZZ_CASES` (default
//! 100 000; the long run uses 10⁶) is split evenly over the four properties, a quarter each.
//! The arbitrary trees and the hostile specs are almost never valid robots; the accepted
//! robots come from the mutated presets and from the valid quarter of the one-bad-field
//! property (each test prints its counts).

use ftarm::model::dh::Convention;
use ftarm::model::presets::PRESETS;
use ftarm::model::robot::Robot;
use ftarm::model::spec::{FrameSpec, JointSpec, RobotSpec, ToolSpec};
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use serde_json::Value;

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

/// Parses and validates `text`; counts an accepted robot in `accepted`.
fn check(text: &str, accepted: &std::cell::Cell<u32>) -> Result<(), TestCaseError> {
    match Robot::from_json(text, "fuzz.json") {
        Ok(robot) => {
            let m = analyze(&Kinematics::new(&robot, robot.home()).jacobian()).measures;
            prop_assert!(m.k.is_finite() && m.isotropy.is_finite() && m.sigma_ave.is_finite());
            accepted.set(accepted.get() + 1);
        }
        Err(e) => {
            let msg = e.to_string();
            prop_assert!(msg.starts_with("fuzz.json: "), "unnamed rejection: {msg}");
            prop_assert!(msg.len() > "fuzz.json: ".len() + 5, "empty reason: {msg}");
        }
    }
    Ok(())
}

fn json_value() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<f64>()
            .prop_filter("finite", |x| x.is_finite())
            .prop_map(|x| serde_json::json!(x)),
        any::<i64>().prop_map(|x| serde_json::json!(x)),
        "[a-z_]{0,12}".prop_map(Value::String),
    ];
    leaf.prop_recursive(4, 64, 8, |inner| {
        let key = prop_oneof![
            Just("name".to_owned()),
            Just("joints".to_owned()),
            Just("alpha_deg".to_owned()),
            Just("a".to_owned()),
            Just("d".to_owned()),
            Just("limits_deg".to_owned()),
            Just("home_deg".to_owned()),
            Just("tool".to_owned()),
            Just("position".to_owned()),
            Just("convention".to_owned()),
            "[a-z]{1,6}",
        ];
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..8).prop_map(Value::Array),
            prop::collection::btree_map(key, inner, 0..8)
                .prop_map(|m| Value::Object(m.into_iter().collect())),
        ]
    })
}

#[test]
fn arbitrary_json_trees_never_panic() {
    let accepted = std::cell::Cell::new(0);
    let mut runner = runner(4);
    let cases = runner.config().cases;
    runner
        .run(&json_value(), |v| check(&v.to_string(), &accepted))
        .expect("no panics");
    eprintln!("{cases} JSON trees, {} accepted", accepted.get());
}

#[test]
fn mutated_presets_never_panic() {
    let edits = prop::collection::vec((any::<prop::sample::Index>(), 0u8..4, any::<u8>()), 1..8);
    let accepted = std::cell::Cell::new(0);
    let mut runner = runner(4);
    let cases = runner.config().cases;
    runner
        .run(&(0..PRESETS.len(), edits), |(p, edits)| {
            let mut bytes = PRESETS[p].json.as_bytes().to_vec();
            for (at, kind, byte) in edits {
                let i = at.index(bytes.len().max(1)).min(bytes.len());
                match kind {
                    0 if i < bytes.len() => bytes[i] = byte,
                    1 => bytes.insert(i, byte),
                    2 if i < bytes.len() => {
                        bytes.remove(i);
                    }
                    _ => bytes.truncate(i),
                }
            }
            check(&String::from_utf8_lossy(&bytes), &accepted)
        })
        .expect("no panics");
    eprintln!("{cases} mutated presets, {} accepted", accepted.get());
    assert!(accepted.get() > 0, "some mutations leave a valid robot");
}

fn hostile_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        -2.0f64..2.0,
        -1e4f64..1e4,
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(-f64::INFINITY),
        Just(1e300),
        Just(-1e-300),
        Just(1000.0),
        Just(1_000.000_001),
        Just(0.0),
    ]
}

#[test]
fn structured_specs_with_hostile_numbers_are_validated() {
    let joint = (
        hostile_number(),
        hostile_number(),
        hostile_number(),
        hostile_number(),
        prop::option::of((hostile_number(), hostile_number())),
    )
        .prop_map(|(alpha_deg, a, d, theta_offset_deg, limits)| JointSpec {
            alpha_deg,
            a,
            d,
            theta_offset_deg,
            limits_deg: limits.map(|(lo, hi)| [lo, hi]),
            name: None,
        });
    let spec = (
        prop::collection::vec(joint, 0..36),
        prop::option::of((hostile_number(), hostile_number(), hostile_number())),
        prop::option::of(prop::collection::vec(hostile_number(), 0..36)),
        any::<bool>(),
    )
        .prop_map(|(joints, tool, home_deg, modified)| RobotSpec {
            name: "fuzz".into(),
            description: None,
            convention: if modified {
                Convention::Modified
            } else {
                Convention::Standard
            },
            joints,
            base: None,
            tool: tool.map(|(x, y, z)| ToolSpec::at([x, y, z])),
            home_deg,
            length_scale: None,
        });
    runner(4)
        .run(&spec, |spec| {
            match Robot::new(spec) {
                Ok(robot) => {
                    let kin = Kinematics::new(&robot, robot.home());
                    let m = analyze(&kin.jacobian()).measures;
                    prop_assert!(m.k.is_finite() && m.isotropy.is_finite());
                    prop_assert!(kin.end_effector.translation.iter().all(|x| x.is_finite()));
                }
                Err(e) => {
                    let msg = e.to_string();
                    let named = ["joints", "tool.position", "home_deg", "name"]
                        .iter()
                        .any(|f| msg.starts_with(f));
                    prop_assert!(named, "rejection does not name the field: {msg}");
                }
            }
            Ok(())
        })
        .expect("no panics");
}

/// A valid spec: 2–32 joints with lengths and angles well inside the limits, optional joint
/// limits that contain the home configuration, an optional tool.
fn valid_spec() -> impl Strategy<Value = RobotSpec> {
    let joint = (
        -180.0f64..180.0,
        -2.0f64..2.0,
        -2.0f64..2.0,
        -90.0f64..90.0,
        prop::option::of(10.0f64..300.0),
    );
    (
        prop::collection::vec((joint, -5.0f64..5.0), 2..=32),
        prop::option::of((-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)),
        prop::option::of((-180.0f64..180.0, -90.0f64..90.0, -180.0f64..180.0)),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(|(rows, tool, base_rpy, modified, with_home)| {
            let joints: Vec<JointSpec> = rows
                .iter()
                .map(|((alpha_deg, a, d, theta_offset_deg, half), _)| JointSpec {
                    alpha_deg: *alpha_deg,
                    a: *a,
                    d: *d,
                    theta_offset_deg: *theta_offset_deg,
                    limits_deg: half.map(|h| [-h, h]),
                    name: None,
                })
                .collect();
            RobotSpec {
                name: "fuzz".into(),
                description: None,
                convention: if modified {
                    Convention::Modified
                } else {
                    Convention::Standard
                },
                joints,
                tool: tool.map(|(x, y, z)| ToolSpec::at([x, y, z])),
                base: base_rpy.map(|(r, p, y)| FrameSpec {
                    position: [0.1, -0.2, 0.3],
                    rpy_deg: Some([r, p, y]),
                    matrix: None,
                }),
                home_deg: with_home.then(|| rows.iter().map(|(_, h)| *h).collect()),
                length_scale: None,
            }
        })
}

/// One field of `spec` made invalid; returns the field's name as the error must give it and
/// whether the bad value survives a trip through JSON (NaN and ±∞ do not).
fn break_one_field(spec: &mut RobotSpec, kind: u8, at: usize, pick: usize) -> (String, bool) {
    let n = spec.joints.len();
    let i = at % n;
    let joint = |f: &str| format!("joints[{i}] (joint {}).{f}", i + 1);
    let lengths = [f64::NAN, f64::INFINITY, 1000.5, -1e300, 2e3];
    let angles = [f64::NAN, -f64::INFINITY, 10_000.5, -2e4, 1e300];
    let length = lengths[pick % lengths.len()];
    let angle = angles[pick % angles.len()];
    let finite = |x: f64| x.is_finite();
    match kind % 12 {
        0 => {
            spec.joints[i].a = length;
            (joint("a"), finite(length))
        }
        1 => {
            spec.joints[i].d = length;
            (joint("d"), finite(length))
        }
        2 => {
            spec.joints[i].alpha_deg = angle;
            (joint("alpha_deg"), finite(angle))
        }
        3 => {
            spec.joints[i].theta_offset_deg = angle;
            (joint("theta_offset_deg"), finite(angle))
        }
        4 | 5 => {
            let k = usize::from(kind % 12 == 5);
            let mut limits = spec.joints[i].limits_deg.unwrap_or([-170.0, 170.0]);
            limits[k] = angle;
            spec.joints[i].limits_deg = Some(limits);
            (joint(&format!("limits_deg[{k}]")), finite(angle))
        }
        6 => {
            let lo = 10.0 * (pick % 7) as f64;
            spec.joints[i].limits_deg = Some([lo, lo - 1.0 - (pick % 3) as f64]);
            (joint("limits_deg"), true)
        }
        7 => {
            let k = pick % 3;
            match (pick / 3) % 3 {
                0 => {
                    let mut tool = spec.tool.unwrap_or_default();
                    tool.position[k] = length;
                    spec.tool = Some(tool);
                    (format!("tool.position[{k}]"), finite(length))
                }
                1 => {
                    let mut base = spec.base.unwrap_or_default();
                    base.position[k] = length;
                    spec.base = Some(base);
                    (format!("base.position[{k}]"), finite(length))
                }
                _ => {
                    let mut base = spec.base.unwrap_or_default();
                    let mut rpy = base.rpy_deg.unwrap_or_default();
                    rpy[k] = angle;
                    base.rpy_deg = Some(rpy);
                    base.matrix = None;
                    spec.base = Some(base);
                    (format!("base.rpy_deg[{k}]"), finite(angle))
                }
            }
        }
        8 => {
            let len = if pick.is_multiple_of(2) {
                n + 1 + pick % 3
            } else {
                n - 1
            };
            spec.home_deg = Some(vec![0.0; len]);
            ("home_deg".to_owned(), true)
        }
        9 => {
            let mut home = spec.home_deg.clone().unwrap_or_else(|| vec![0.0; n]);
            home[i] = angle;
            spec.home_deg = Some(home);
            (format!("home_deg[{i}] (joint {})", i + 1), finite(angle))
        }
        10 => {
            let mut home = spec.home_deg.clone().unwrap_or_else(|| vec![0.0; n]);
            spec.joints[i].limits_deg = Some([-10.0, 10.0]);
            home[i] = if pick.is_multiple_of(2) { 10.5 } else { -45.0 };
            spec.home_deg = Some(home);
            (format!("home_deg[{i}] (joint {})", i + 1), true)
        }
        _ => {
            if pick.is_multiple_of(3) {
                spec.name = "x".repeat(257);
                ("name".to_owned(), true)
            } else {
                let count = if pick % 3 == 1 { 1 } else { 33 };
                let row = spec.joints[0].clone();
                spec.joints = vec![row; count];
                spec.home_deg = None;
                ("joints".to_owned(), true)
            }
        }
    }
}

/// Mostly-valid specs with exactly one bad field (three cases in four; the fourth is valid):
/// the bad field is refused with its own name, by `Robot::new` and, where the value can be
/// written as JSON, by `Robot::from_json` too; a valid spec is accepted (as a spec and as
/// JSON) with finite K, I and pose at its home and at a random configuration. Counts are
/// printed: about a quarter of the cases are accepted robots of 2–32 joints.
#[test]
fn one_bad_field_is_refused_by_its_name() {
    use std::cell::Cell;
    let (accepted, refused, via_json) = (Cell::new(0u32), Cell::new(0u32), Cell::new(0u32));
    let strategy = (
        valid_spec(),
        0u8..16,
        any::<usize>(),
        any::<usize>(),
        prop::collection::vec(-7.0f64..7.0, 32),
    );
    let mut runner = runner(4);
    let cases = runner.config().cases;
    runner
        .run(&strategy, |(mut spec, kind, at, pick, theta)| {
            if kind >= 12 {
                let json = spec.to_json();
                let robot = Robot::new(spec).expect("a valid spec is accepted");
                let from_json = Robot::from_json(&json, "fuzz.json").expect("and as JSON");
                prop_assert_eq!(from_json.dof(), robot.dof());
                for t in [robot.home().to_vec(), theta[..robot.dof()].to_vec()] {
                    let kin = Kinematics::new(&robot, &t);
                    let m = analyze(&kin.jacobian()).measures;
                    prop_assert!(m.k.is_finite() && m.isotropy.is_finite());
                    prop_assert!(kin.end_effector.translation.iter().all(|x| x.is_finite()));
                }
                accepted.set(accepted.get() + 1);
                return Ok(());
            }
            let (field, json_ok) = break_one_field(&mut spec, kind, at, pick);
            let wanted = format!("{field}: ");
            let msg = Robot::new(spec.clone())
                .expect_err("one bad field is refused")
                .to_string();
            prop_assert!(msg.starts_with(&wanted), "expected {wanted:?}, got {msg:?}");
            if json_ok {
                let msg = Robot::from_json(&spec.to_json(), "fuzz.json")
                    .expect_err("refused as JSON too")
                    .to_string();
                prop_assert!(
                    msg.starts_with(&format!("fuzz.json: {wanted}")),
                    "expected fuzz.json: {wanted:?}, got {msg:?}"
                );
                via_json.set(via_json.get() + 1);
            }
            refused.set(refused.get() + 1);
            Ok(())
        })
        .expect("every bad field named");
    let (a, r, j) = (accepted.get(), refused.get(), via_json.get());
    eprintln!("{cases} cases: {a} valid robots accepted, {r} bad fields named ({j} also as JSON)");
    assert!(
        a > cases / 5 && r > cases / 2,
        "{a} accepted, {r} refused of {cases}"
    );
}

/// JSON-level mistakes in an otherwise valid file: an unknown key, a missing key and a value
/// of the wrong type. serde names the key for the first two; for a wrong type it gives the
/// line and column (not the field path), which is what the README says.
#[test]
fn json_level_mistakes_name_the_key_or_the_position() {
    let base: Value =
        serde_json::from_str(PRESETS[0].json).expect("the first preset is valid JSON");
    let mut unknown = base.clone();
    unknown["joints"][2]["lenght"] = serde_json::json!(1.0);
    let msg = Robot::from_json(&unknown.to_string(), "fuzz.json")
        .expect_err("unknown key")
        .to_string();
    assert!(
        msg.starts_with("fuzz.json: ") && msg.contains("`lenght`"),
        "{msg}"
    );
    let mut missing = base.clone();
    missing["joints"][3]
        .as_object_mut()
        .expect("an object")
        .remove("d");
    let msg = Robot::from_json(&missing.to_string(), "fuzz.json")
        .expect_err("missing key")
        .to_string();
    assert!(msg.contains("missing field `d`"), "{msg}");
    let mut wrong = base;
    wrong["joints"][1]["a"] = serde_json::json!("0.5");
    let text = serde_json::to_string_pretty(&wrong).expect("json");
    let msg = Robot::from_json(&text, "fuzz.json")
        .expect_err("wrong type")
        .to_string();
    assert!(
        msg.contains("invalid type") && msg.contains("line "),
        "{msg}"
    );
}
