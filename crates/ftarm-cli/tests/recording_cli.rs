//! `ftarm recording`: K, the worst joint and I along a recorded run (a ROS 2 bag written by
//! `rosbags`, a CSV file), checked sample by sample against the reference path (full SVDs of
//! every fJ, eqs. 2–7); bad input refused by name, exit status 2, nothing written.

use std::process::{Command, Output};

use ftarm::io::joint_trajectory::JointNames;
use ftarm::io::ros2_bag::read_joint_states_at;
use ftarm::model::joint_angles::OutsideLimits;
use ftarm::model::presets::preset;
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;

const BAGS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/bags");
const PANDA_NAMES: &str =
    "panda_joint1,panda_joint2,panda_joint3,panda_joint4,panda_joint5,panda_joint6,panda_joint7";

fn ftarm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(args)
        .output()
        .expect("ftarm runs")
}

fn refused(args: &[&str]) -> String {
    let out = ftarm(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    String::from_utf8(out.stderr).expect("fixture")
}

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("ftarm-recording-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("fixture");
    dir.join(name)
}

#[test]
fn k_along_a_bag_matches_the_reference_at_every_sample() {
    let bag = format!("{BAGS}/panda_run");
    let out = ftarm(&[
        "recording",
        "--robot",
        "panda",
        "--bag",
        &bag,
        "--topic",
        "/joint_states",
        "--joint-names",
        PANDA_NAMES,
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("fixture");
    assert_eq!(v["samples"], 50);
    assert_eq!(v["robot"], "Franka Emika Panda (FER)");
    // 50 messages at 100 Hz.
    assert!((v["duration_s"].as_f64().expect("fixture") - 0.49).abs() < 1e-12);

    let panda = preset("panda").expect("fixture");
    let names = JointNames::Given(PANDA_NAMES.split(',').map(String::from).collect());
    let traj = read_joint_states_at(&bag, "/joint_states")
        .expect("fixture")
        .trajectory(&panda, &names, "bag", OutsideLimits::Refuse)
        .expect("fixture");
    let mut k_min = f64::INFINITY;
    for (s, q) in traj.theta().iter().enumerate() {
        let m = analyze(&Kinematics::new(&panda, q).jacobian()).measures;
        let k = v["k"][s].as_f64().expect("fixture");
        // The kernel's certified eigenvalues against full SVDs: agreement to 1e-12 relative.
        assert!(
            (k - m.k).abs() <= 1e-12 * m.k.max(1e-3),
            "sample {s}: {k} vs {}",
            m.k
        );
        assert_eq!(v["worst_joint"][s], m.worst + 1, "sample {s}");
        let i = v["isotropy"][s].as_f64().expect("fixture");
        assert!((i - m.isotropy).abs() <= 1e-12, "sample {s}");
        k_min = k_min.min(m.k);
        assert_eq!(v["t"][s].as_f64().expect("fixture"), traj.t()[s]);
    }
    assert!((v["k_min"].as_f64().expect("fixture") - k_min).abs() <= 1e-12);
}

#[test]
fn a_csv_trajectory_and_its_csv_output() {
    let input = temp("run.csv");
    std::fs::write(
        &input,
        "t,theta1,theta2,theta3,theta4,theta5,theta6,theta7\n\
         0,0,23,132,316,307,273,114\n0.1,1,23,132,316,307,273,114\n",
    )
    .expect("fixture");
    let out_csv = temp("along.csv");
    let input_s = input.to_str().expect("fixture");
    let out = ftarm(&[
        "recording",
        "--robot",
        "optimized",
        "--joint-trajectory",
        input_s,
        "--csv",
        out_csv.to_str().expect("fixture"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).expect("fixture");
    assert!(
        text.contains("2 samples over 0.1 s of robot 'Optimized (Table III)'"),
        "{text}"
    );
    // Eq. 18's configuration of the Table III arm: K = 0.366752 (`ftarm measure`'s test).
    let rows: Vec<String> = std::fs::read_to_string(&out_csv)
        .expect("fixture")
        .lines()
        .map(String::from)
        .collect();
    assert_eq!(
        rows[0],
        "t,k,worst_joint,isotropy,theta1_deg,theta2_deg,theta3_deg,theta4_deg,theta5_deg,theta6_deg,theta7_deg"
    );
    let k0: f64 = rows[1]
        .split(',')
        .nth(1)
        .expect("fixture")
        .parse()
        .expect("fixture");
    assert!((k0 - 0.366752).abs() < 1e-6, "{k0}");
    // K does not depend on θ1 (a base rotation): both rows have the same K.
    let k1: f64 = rows[2]
        .split(',')
        .nth(1)
        .expect("fixture")
        .parse()
        .expect("fixture");
    assert!((k0 - k1).abs() < 1e-12, "{k0} {k1}");

    // A sample outside the limits: the file is named as given (not spelled as an option) and
    // the switch that allows it as the CLI spells it.
    let outside = temp("my_run.csv");
    std::fs::write(
        &outside,
        "t,theta1,theta2,theta3,theta4,theta5,theta6,theta7\n0,0,0,0,-90,0,90,45\n1,0,0,0,10,0,90,45\n",
    )
    .expect("fixture");
    let outside_s = outside.to_str().expect("fixture");
    let e = refused(&[
        "recording",
        "--robot",
        "panda",
        "--joint-trajectory",
        outside_s,
    ]);
    assert!(
        e.starts_with(&format!(
            "error: {outside_s}: sample 1 (t = 1 s): joint 4 at 10°"
        )),
        "{e}"
    );
    assert!(e.contains("(--allow-outside-limits to analyse"), "{e}");

    // The output may not be the input.
    let e = refused(&[
        "recording",
        "--robot",
        "optimized",
        "--joint-trajectory",
        input_s,
        "--csv",
        input_s,
    ]);
    assert!(e.contains("--csv"), "{e}");
    assert!(
        std::fs::read_to_string(&input)
            .expect("fixture")
            .starts_with("t,theta1")
    );
}

#[test]
fn bad_recordings_are_refused_by_name() {
    let bag = format!("{BAGS}/panda_run");
    let e = refused(&[
        "recording",
        "--robot",
        "panda",
        "--bag",
        &bag,
        "--topic",
        "/joint_states",
    ]);
    assert!(
        e.contains("joint 1 (theta1)") && e.contains("--joint-names"),
        "{e}"
    );
    let e = refused(&[
        "recording",
        "--robot",
        "panda",
        "--bag",
        &bag,
        "--topic",
        "/js",
        "--joint-names",
        PANDA_NAMES,
    ]);
    assert!(
        e.contains("no message on topic '/js'") && e.contains("'/joint_states'"),
        "{e}"
    );
    let e = refused(&[
        "recording",
        "--robot",
        "panda",
        "--bag",
        &bag,
        "--topic",
        "/joint_states",
        "--joint-names",
        "a,b",
    ]);
    assert!(e.contains("--joint-names: expected 7 names"), "{e}");
    let cut = temp("cut.mcap");
    let bytes = std::fs::read(format!("{bag}/panda_run.mcap")).expect("fixture");
    std::fs::write(&cut, &bytes[..bytes.len() / 3]).expect("fixture");
    let out_csv = temp("never.csv");
    let e = refused(&[
        "recording",
        "--robot",
        "panda",
        "--bag",
        cut.to_str().expect("fixture"),
        "--topic",
        "/joint_states",
        "--joint-names",
        PANDA_NAMES,
        "--csv",
        out_csv.to_str().expect("fixture"),
    ]);
    assert!(e.contains("is not a readable MCAP bag"), "{e}");
    assert!(!out_csv.exists(), "nothing written");
}
