//! Property-based fuzzing of the robot JSON parser and validator: arbitrary JSON trees,
//! byte-level mutations of the presets, and structured specs with hostile numbers. Nothing
//! may panic; every rejection starts with the source name and says what is wrong; every
//! accepted robot yields finite measures. `FTARM_FUZZ_CASES` sets the case count (default
//! 100 000 per property; the long run uses 10⁶).

use ftarm::model::dh::Convention;
use ftarm::model::presets::PRESETS;
use ftarm::model::robot::Robot;
use ftarm::model::spec::{JointSpec, RobotSpec, ToolSpec};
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

fn check(text: &str) -> Result<(), TestCaseError> {
    match Robot::from_json(text, "fuzz.json") {
        Ok(robot) => {
            let m = analyze(&Kinematics::new(&robot, robot.home()).jacobian()).measures;
            prop_assert!(m.k.is_finite() && m.isotropy.is_finite() && m.sigma_ave.is_finite());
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
    runner(4)
        .run(&json_value(), |v| check(&v.to_string()))
        .expect("no panics");
}

#[test]
fn mutated_presets_never_panic() {
    let edits = prop::collection::vec((any::<prop::sample::Index>(), 0u8..4, any::<u8>()), 1..8);
    runner(4)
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
            check(&String::from_utf8_lossy(&bytes))
        })
        .expect("no panics");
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
        });
    runner(2)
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
