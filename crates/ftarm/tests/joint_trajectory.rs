//! Recorded joint trajectories: ROS 2 bags written by a real bag writer (`rosbags`, by
//! `tests/bags/make_bags.py`, which also wrote each bag's `expected.json` from the same float64
//! values) read back bit for bit; zero-order hold over messages with some joints; log times
//! where stamps are zero; names matched to the robot's or refused by name; truncated and
//! corrupt bags refused; the CSV and JSON forms.

use std::collections::HashMap;

use ftarm::io::joint_trajectory::{JointNames, JointTrajectory};
use ftarm::io::joint_trajectory_text::{from_csv, from_json};
use ftarm::io::ros2_bag::{Recording, read_joint_states, read_joint_states_at};
use ftarm::model::joint_angles::OutsideLimits;
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;

/// The committed bags, or those `tests/bags/fresh.sh` has just written with `rosbags` into
/// `FTARM_BAGS_DIR`.
fn bag(name: &str) -> String {
    let dir = std::env::var("FTARM_BAGS_DIR")
        .unwrap_or_else(|_| concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/bags").to_owned());
    format!("{dir}/{name}")
}

/// `expected.json`: (t_ns, name → position) per sample, the positions parsed from Python's
/// `repr` (shortest round trip, so the same bits).
fn expected(name: &str) -> Vec<(u64, HashMap<String, f64>)> {
    let text = std::fs::read_to_string(format!("{}/expected.json", bag(name))).expect("fixture");
    let doc: serde_json::Value = serde_json::from_str(&text).expect("fixture");
    doc["samples"]
        .as_array()
        .expect("fixture")
        .iter()
        .map(|s| {
            let pos = s["position"]
                .as_object()
                .expect("fixture")
                .iter()
                .map(|(n, p)| {
                    (
                        n.clone(),
                        p.as_str()
                            .expect("fixture")
                            .parse::<f64>()
                            .expect("fixture"),
                    )
                })
                .collect();
            (s["t_ns"].as_u64().expect("fixture"), pos)
        })
        .collect()
}

/// Checks a recording against its `expected.json`, bit for bit.
fn check_bitwise(rec: &Recording, name: &str) {
    let want = expected(name);
    assert_eq!(rec.t.len(), want.len(), "{name}: samples");
    let t0 = want[0].0;
    assert_eq!(rec.start_ns, t0, "{name}: start");
    for (k, (t_ns, pos)) in want.iter().enumerate() {
        assert_eq!(rec.t[k], (t_ns - t0) as f64 * 1e-9, "{name}: t[{k}]");
        for (i, n) in rec.names.iter().enumerate() {
            let got = rec.position[k][i];
            match pos.get(n) {
                Some(&p) => assert_eq!(got.to_bits(), p.to_bits(), "{name}: sample {k} {n}"),
                None => assert!(got.is_nan(), "{name}: sample {k} {n} not yet recorded"),
            }
        }
        assert_eq!(
            pos.len(),
            rec.names.iter().filter(|n| pos.contains_key(*n)).count()
        );
    }
}

fn panda_names() -> JointNames {
    JointNames::Given((1..=7).map(|i| format!("panda_joint{i}")).collect())
}

#[test]
fn a_real_bag_reads_back_bit_for_bit() {
    for name in ["panda_run", "panda_run_zstd"] {
        let rec = read_joint_states_at(&bag(name), "/joint_states").expect("fixture");
        assert!(!rec.log_times);
        assert_eq!(rec.names.len(), 9);
        assert_eq!(rec.names[0], "panda_joint1");
        assert_eq!(rec.names[8], "panda_finger_joint2");
        check_bitwise(&rec, name);
    }
}

#[test]
fn the_folder_and_the_file_read_the_same() {
    let folder = read_joint_states_at(&bag("panda_run"), "/joint_states").expect("fixture");
    let file = read_joint_states_at(
        &format!("{}/panda_run.mcap", bag("panda_run")),
        "/joint_states",
    )
    .expect("fixture");
    assert_eq!(folder, file);
}

#[test]
fn joints_recorded_at_different_rates_are_held() {
    let rec = read_joint_states_at(&bag("split_rates"), "/joint_states").expect("fixture");
    check_bitwise(&rec, "split_rates");
    // The fingers appear only in the third message: NaN before, held after.
    let finger = rec
        .names
        .iter()
        .position(|n| n == "panda_finger_joint1")
        .expect("fixture");
    assert!(rec.position[0][finger].is_nan());
    // Only the robot's joints count: the arm is complete from the first sample.
    let panda = preset("panda").expect("fixture");
    let traj = rec
        .trajectory(&panda, &panda_names(), "split_rates", OutsideLimits::Refuse)
        .expect("fixture");
    assert_eq!(traj.len(), rec.t.len());
    // The other topic's joints are not mixed in.
    assert!(!rec.names.iter().any(|n| n == "wheel"));
    let other = read_joint_states_at(&bag("split_rates"), "/other/joint_states").expect("fixture");
    assert_eq!(other.names, ["wheel"]);
    assert_eq!(other.position[3][0], 1.5);
}

#[test]
fn zero_stamps_fall_back_to_log_times() {
    let rec = read_joint_states_at(&bag("zero_stamps"), "/joint_states").expect("fixture");
    assert!(rec.log_times);
    check_bitwise(&rec, "zero_stamps");
}

#[test]
fn the_trajectory_takes_the_robots_joints_in_its_order() {
    let rec = read_joint_states_at(&bag("panda_run"), "/joint_states").expect("fixture");
    let panda = preset("panda").expect("fixture");
    // Given in reverse order: columns follow the names, not the recording's order.
    let mut reversed: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
    reversed.reverse();
    let traj = rec
        .trajectory(
            &panda,
            &JointNames::Given(reversed),
            "bag",
            OutsideLimits::Allow,
        )
        .expect("fixture");
    let want = expected("panda_run");
    for (k, q) in traj.theta().iter().enumerate() {
        for (i, &qi) in q.iter().enumerate() {
            assert_eq!(
                qi.to_bits(),
                want[k].1[&format!("panda_joint{}", 7 - i)].to_bits()
            );
        }
    }
}

#[test]
fn names_that_do_not_match_are_refused_by_name() {
    let rec = read_joint_states_at(&bag("panda_run"), "/joint_states").expect("fixture");
    let panda = preset("panda").expect("fixture");
    // The preset names no joints: the message says so and asks for the names.
    let e = rec
        .trajectory(
            &panda,
            &JointNames::Robot,
            "run.mcap",
            OutsideLimits::Refuse,
        )
        .expect_err("refused")
        .to_string();
    assert!(e.contains("run.mcap"), "{e}");
    assert!(e.contains("joint 1 (theta1)"), "{e}");
    assert!(e.contains("'panda_joint1'"), "{e}");
    assert!(e.contains("joint_names"), "{e}");
    // One wrong name: that joint is named, the others are not.
    let mut names: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
    names[3] = "fr3_joint4".into();
    let e = rec
        .trajectory(
            &panda,
            &JointNames::Given(names),
            "run.mcap",
            OutsideLimits::Refuse,
        )
        .expect_err("refused")
        .to_string();
    assert!(e.contains("joint 4 (fr3_joint4)"), "{e}");
    assert!(!e.contains("joint 3 ("), "{e}");
    // A robot whose file names its joints matches by those names.
    let mut spec = panda.spec().clone();
    for (i, j) in spec.joints.iter_mut().enumerate() {
        j.name = Some(format!("panda_joint{}", i + 1));
    }
    let named = Robot::new(spec).expect("fixture");
    let traj = rec
        .trajectory(
            &named,
            &JointNames::Robot,
            "run.mcap",
            OutsideLimits::Refuse,
        )
        .expect("fixture");
    assert_eq!(traj.len(), 50);
}

#[test]
fn a_wrong_topic_names_the_topics_there() {
    let e = read_joint_states_at(&bag("split_rates"), "/joint_state")
        .expect_err("refused")
        .to_string();
    assert!(e.contains("'/joint_state'"), "{e}");
    assert!(
        e.contains("'/joint_states'") && e.contains("'/other/joint_states'"),
        "{e}"
    );
}

#[test]
fn truncated_and_corrupt_bags_are_refused() {
    let file = format!("{}/panda_run_zstd.mcap", bag("panda_run_zstd"));
    let bytes = std::fs::read(&file).expect("fixture");
    for cut in [0, 7, 100, bytes.len() / 2, bytes.len() - 9] {
        let e = read_joint_states(&bytes[..cut], "cut.mcap", "/joint_states")
            .expect_err("refused")
            .to_string();
        assert!(e.starts_with("cut.mcap"), "cut at {cut}: {e}");
    }
    // Every flipped byte: an error or a recording, never a panic (rosbags writes no CRCs, so
    // a flip in the index may go unnoticed, but a flip in the magic or the chunk's compressed
    // data may not).
    for i in (0..bytes.len()).step_by(5) {
        let mut b = bytes.clone();
        b[i] ^= 0x5a;
        if let Ok(rec) = read_joint_states(&b, "flip.mcap", "/joint_states") {
            assert!(rec.t.len() <= 50);
        }
    }
    for i in [0, 3, 7, bytes.len() - 1] {
        let mut b = bytes.clone();
        b[i] ^= 0x5a;
        assert!(
            read_joint_states(&b, "flip.mcap", "/joint_states").is_err(),
            "flip at {i}"
        );
    }
    let e = read_joint_states(b"not a bag at all", "x.mcap", "/joint_states").expect_err("refused");
    assert!(e.to_string().contains("is not a readable MCAP bag"), "{e}");
}

#[test]
fn every_flipped_byte_of_an_uncompressed_bag_is_handled() {
    // Uncompressed messages carry no CRC: a flip inside a message decodes to other values or
    // to an error — never a panic or an unbounded allocation (lengths are checked).
    let file = format!("{}/panda_run.mcap", bag("panda_run"));
    let bytes = std::fs::read(&file).expect("fixture");
    for i in (0..bytes.len()).step_by(3) {
        let mut b = bytes.clone();
        b[i] ^= 0xff;
        let _ = read_joint_states(&b, "flip.mcap", "/joint_states");
    }
}

#[test]
fn csv_by_joint_names_in_any_order() {
    let panda = preset("panda").expect("fixture");
    let csv = "# a recorded run\nt,theta2,theta1,theta3,theta4,theta5,theta6,theta7\n\
               0,10,0,0,-90,0,90,45\n0.5, 20 ,5,0,-90,0,90,45\n\n1.0,30,10,0,-90,0,90,45\n";
    let traj = from_csv(
        csv,
        "run.csv",
        &panda,
        &JointNames::Robot,
        OutsideLimits::Refuse,
    )
    .expect("fixture");
    assert_eq!(traj.t(), [0.0, 0.5, 1.0]);
    assert_eq!(traj.theta()[1][0], 5f64.to_radians());
    assert_eq!(traj.theta()[1][1], 20f64.to_radians());
    assert_eq!(traj.duration(), 1.0);
}

#[test]
fn csv_and_json_errors_name_the_place() {
    let panda = preset("panda").expect("fixture");
    let r = |csv: &str| {
        from_csv(
            csv,
            "run.csv",
            &panda,
            &JointNames::Robot,
            OutsideLimits::Refuse,
        )
        .expect_err("refused")
        .to_string()
    };
    let head = "t,theta1,theta2,theta3,theta4,theta5,theta6,theta7\n";
    assert!(r("").contains("is empty"));
    assert!(r("time,theta1\n").contains("line 1: the first column must be 't'"));
    let e = r("t,theta1,theta2,theta3,theta4,theta5,theta6\n0,0,0,0,0,0,0\n");
    assert!(e.contains("joint 7 (theta7)"), "{e}");
    let e = r("t,theta1,theta2,theta3,theta4,theta5,theta6,theta7,theta8\n");
    assert!(e.contains("column 'theta8' names no joint"), "{e}");
    let e = r("t,theta1,theta1,theta3,theta4,theta5,theta6,theta7\n");
    assert!(e.contains("repeats the name 'theta1'"), "{e}");
    let e = r(&format!(
        "{head}0,0,0,0,-90,0,90,45\n0.1,0,0,0,-90,0,x,45\n"
    ));
    assert!(
        e.contains("line 3: column 'theta6': 'x' is not a number"),
        "{e}"
    );
    let e = r(&format!("{head}0,0,0,0,-90,0,90,45\n0.1,0,0,0,-90,0,90\n"));
    assert!(
        e.contains("line 3: 7 values, but the header has 8 columns"),
        "{e}"
    );
    let e = r(&format!("{head}0,0,0,0,-90,0,90,45\n0,0,0,0,-90,0,90,45\n"));
    assert!(e.contains("sample 1 (t = 0 s): times must increase"), "{e}");
    let e = r(&format!("{head}0,0,0,0,-90,0,90,45\n"));
    assert!(e.contains("needs at least 2"), "{e}");
    // Joint 4 of the Panda stops at -4°: 10° is outside, and no whole turn brings it in.
    let e = r(&format!("{head}0,0,0,0,-90,0,90,45\n1,0,0,0,10,0,90,45\n"));
    assert!(
        e.contains("sample 1 (t = 1 s)") && e.contains("joint 4"),
        "{e}"
    );

    let j = |json: &str| {
        from_json(
            json,
            "run.json",
            &panda,
            &JointNames::Robot,
            OutsideLimits::Refuse,
        )
    };
    let ok =
        j(r#"{"t":[0,1],"theta_deg":[[0,0,0,-90,0,90,45],[1,0,0,-90,0,90,45]]}"#).expect("fixture");
    assert_eq!(ok.theta()[1][0], 1f64.to_radians());
    let e = j(r#"{"t":[0,1],"theta_deg":[[0,0,0,-90,0,90,45],[1,0,0,-90,0,90]]}"#)
        .expect_err("refused");
    assert!(
        e.to_string()
            .contains("run.json: theta_deg[1]: holds 6 angles, expected 7"),
        "{e}"
    );
    let e = j(r#"{"t":[0,1],"theta":[]}"#)
        .expect_err("refused")
        .to_string();
    assert!(e.contains("run.json") && e.contains("theta"), "{e}");
    let named = j(
        r#"{"t":[0,1],"joints":["theta7","theta6","theta5","theta4","theta3","theta2","theta1"],
                     "theta_deg":[[45,90,0,-90,0,0,0],[45,90,0,-90,0,0,2]]}"#,
    )
    .expect("fixture");
    assert_eq!(named.theta()[1][0], 2f64.to_radians());
}

#[test]
fn given_names_are_checked() {
    let panda = preset("panda").expect("fixture");
    let few = JointNames::Given(vec!["a".into(); 3]);
    assert!(
        few.check(&panda)
            .expect_err("refused")
            .to_string()
            .contains("expected 7 names")
    );
    let dup = JointNames::Given(
        ["a", "b", "c", "d", "e", "f", "a"]
            .map(String::from)
            .to_vec(),
    );
    let e = dup.check(&panda).expect_err("refused").to_string();
    assert!(
        e.contains("joint_names[6]: 'a' is also joint_names[0]"),
        "{e}"
    );
    let t = JointTrajectory::new(
        &panda,
        vec![0.0],
        &[vec![0.0; 7]],
        "x",
        OutsideLimits::Allow,
    );
    assert!(t.is_err());
}
