//! URDF robots on the command line: `--robot FILE.urdf [--base LINK] [--tip LINK]` on every
//! command, `ftarm export`, and every bad file refused with exit 2 and a message naming the
//! file and the element.

use std::process::{Command, Output};

fn ftarm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(args)
        .output()
        .expect("ftarm runs")
}

fn data(name: &str) -> String {
    format!(
        "{}/../ftarm/tests/data/urdf/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn temp_path(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("ftarm-urdf-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name).to_string_lossy().into_owned()
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = ftarm(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON object")
}

/// The command fails with exit 2 and a one-line message containing every `needle`.
fn refused(args: &[&str], needles: &[&str]) {
    let out = ftarm(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: '{err}' does not name '{n}'");
    }
    assert!(!err.contains("panicked"), "{err}");
}

fn sigma_fail(v: &serde_json::Value) -> Vec<f64> {
    v["sigma_fail"]
        .as_array()
        .expect("sigma_fail")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

/// A configuration of every arm here; outside some joints' limits (the measures compare the
/// kinematics, `--allow-outside-limits`).
const Q: &str = "17.2,-28.6,40.1,-68.8,22.9,63.0,-34.4";

#[test]
fn a_urdf_robot_gives_the_measures_of_its_preset() {
    let preset = json(&[
        "measure",
        "--robot",
        "panda",
        "--theta-deg",
        Q,
        "--allow-outside-limits",
        "--json",
    ]);
    let file = json(&[
        "measure",
        "--robot",
        &data("panda.urdf"),
        "--theta-deg",
        Q,
        "--allow-outside-limits",
        "--json",
    ]);
    for (a, b) in sigma_fail(&preset).iter().zip(sigma_fail(&file)) {
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }
    // An ambiguous chain names its candidates; --tip picks one.
    let baxter = data("baxter.urdf");
    refused(
        &[
            "measure",
            "--robot",
            &baxter,
            "--theta-deg",
            Q,
            "--allow-outside-limits",
        ],
        &[&baxter, "'left_flange'", "'right_flange'", "--tip"],
    );
    let left = json(&[
        "measure",
        "--robot",
        &baxter,
        "--tip",
        "left_flange",
        "--theta-deg",
        Q,
        "--allow-outside-limits",
        "--json",
    ]);
    let reference = json(&[
        "measure",
        "--robot",
        "baxter_left",
        "--theta-deg",
        Q,
        "--allow-outside-limits",
        "--json",
    ]);
    for (a, b) in sigma_fail(&reference).iter().zip(sigma_fail(&left)) {
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }
    refused(
        &["measure", "--robot", &baxter, "--tip", "nowhere"],
        &["--tip 'nowhere'", "no such link"],
    );
    refused(
        &[
            "measure",
            "--robot",
            &baxter,
            "--base",
            "left_link3",
            "--tip",
            "right_flange",
        ],
        &[
            "--tip 'right_flange'",
            "not below the base link 'left_link3'",
        ],
    );
    refused(
        &["measure", "--robot", "panda", "--tip", "x"],
        &["--base/--tip", "URDF files"],
    );
}

#[test]
fn every_command_takes_a_urdf_robot() {
    let panda = data("panda.urdf");
    let sm = json(&[
        "selfmotion",
        "--robot",
        &panda,
        "--theta-deg",
        "0,-40,0,-130,0,100,40",
        "--json",
    ]);
    assert!(sm["final"]["k"].as_f64().expect("k") >= sm["start"]["k"].as_f64().expect("k"));
    let out = ftarm(&[
        "bench",
        "--robot",
        &panda,
        "--configurations",
        "20",
        "--min-time",
        "0.01",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for args in [
        vec!["optimize", "--starts", "2", "--max-steps", "5"],
        vec!["workspace", "--positions", "4", "--orientations", "2"],
        vec!["slice", "--resolution", "3", "--orientations", "2"],
        vec![
            "trajectory",
            "--from",
            "-0.1",
            "--to",
            "0.1",
            "--step",
            "0.1",
            "--starts",
            "2",
        ],
    ] {
        let mut full = args.clone();
        full.extend(["--robot", &panda, "--json"]);
        let out = ftarm(&full);
        assert!(
            out.status.success(),
            "{full:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn export_round_trips_through_urdf_and_json() {
    for robot in ["optimized", "pa10", "gen3", "sawyer", "xarm7"] {
        let urdf = temp_path(&format!("{robot}.urdf"));
        let out = ftarm(&[
            "export", "--robot", robot, "--format", "urdf", "--out", &urdf,
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let json_path = temp_path(&format!("{robot}-again.json"));
        let out = ftarm(&[
            "export", "--robot", &urdf, "--format", "json", "--out", &json_path,
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let a = json(&[
            "measure",
            "--robot",
            robot,
            "--theta-deg",
            Q,
            "--allow-outside-limits",
            "--json",
        ]);
        for path in [&urdf, &json_path] {
            let b = json(&[
                "measure",
                "--robot",
                path,
                "--theta-deg",
                Q,
                "--allow-outside-limits",
                "--json",
            ]);
            for (x, y) in sigma_fail(&a).iter().zip(sigma_fail(&b)) {
                assert!((x - y).abs() < 1e-12, "{robot} via {path}: {x} vs {y}");
            }
        }
    }
    let out = ftarm(&["export", "--robot", "optimized", "--format", "json"]);
    let spec: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(spec["joints"].as_array().map(Vec::len), Some(7));
}

#[test]
fn bad_urdf_files_are_refused_by_file_and_element() {
    let cases: [(&str, &[&str]); 15] = [
        (
            "prismatic_in_chain.urdf",
            &["joint 'slide' (line 5)", "prismatic inside the chain"],
        ),
        ("mimic_in_chain.urdf", &["joint 'j2' (line 5)", "mimic"]),
        ("floating_in_chain.urdf", &["joint 'float'", "floating"]),
        (
            "two_parents.urdf",
            &["link 'l1'", "two parents", "'j1'", "'back'"],
        ),
        ("cycle.urdf", &["cycle", "'b'", "'c'"]),
        ("two_roots.urdf", &["2 roots", "'l0'", "'stray'"]),
        (
            "missing_link.urdf",
            &["joint 'j2' (line 5)", "missing link 'l9'"],
        ),
        ("not_xml.urdf", &["not valid XML"]),
        ("xacro.urdf", &["xacro", "expand it with xacro first"]),
        (
            "bad_number.urdf",
            &[
                "joint 'j2' (line 5).origin.xyz",
                "'abc' is not a finite number",
            ],
        ),
        (
            "zero_axis.urdf",
            &["joint 'j2' (line 5).axis.xyz", "zero length"],
        ),
        (
            "inverted_limits.urdf",
            &[
                "joint 'j2' (line 5).limit",
                "lower 1 must be below upper -1",
            ],
        ),
        ("no_revolute.urdf", &["no revolute or continuous joint"]),
        ("not_robot.urdf", &["<model>", "<robot>"]),
        ("truncated.urdf", &["not valid XML"]),
    ];
    for (file, needles) in cases {
        let p = data(&format!("bad/{file}"));
        let mut all = vec![p.as_str()];
        all.extend(needles.iter().copied());
        refused(&["measure", "--robot", &p], &all);
    }
    // A 10 MB file is refused by its size before it is read.
    let big = temp_path("big.urdf");
    let mut text = String::from("<?xml version=\"1.0\"?>\n<robot name=\"big\">\n");
    while text.len() < 10_000_000 {
        text.push_str(
            "  <link name=\"padding\"><!-- ........................................ --></link>\n",
        );
    }
    text.push_str("</robot>\n");
    std::fs::write(&big, text).expect("write");
    refused(
        &["measure", "--robot", &big],
        &[&big, "URDF files are limited to 8 MiB"],
    );
    std::fs::remove_file(&big).ok();
    // A 5 MB chain of 30,000 joints is read in one pass (line numbers are counted once, not
    // rescanned per element) and refused by its joint count.
    let long = temp_path("long.urdf");
    let mut text = String::from("<?xml version=\"1.0\"?>\n<robot name=\"long\">\n");
    for i in 0..=30_000 {
        text.push_str(&format!("<link name=\"l{i}\"/>\n"));
    }
    for i in 0..30_000 {
        text.push_str(&format!(
            "<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{i}\"/><child link=\"l{}\"/><origin xyz=\"0.01 0 0\" rpy=\"0.3 0 0\"/><axis xyz=\"0 0 1\"/></joint>\n",
            i + 1
        ));
    }
    text.push_str("</robot>\n");
    std::fs::write(&long, text).expect("write");
    refused(
        &["measure", "--robot", &long],
        &[&long, "2 to 32 joints, got 30000"],
    );
    std::fs::remove_file(&long).ok();
}

#[test]
fn json_errors_name_the_field_and_negative_values_reach_their_rule() {
    let bad = temp_path("ninety.json");
    std::fs::write(
        &bad,
        r#"{"name": "x", "joints": [{"alpha_deg": "ninety", "a": 0, "d": 0}, {"alpha_deg": 0, "a": 1, "d": 0}]}"#,
    )
    .expect("write");
    refused(
        &["measure", "--robot", &bad],
        &[&bad, "joints[0].alpha_deg", "ninety"],
    );
    let bad_base = temp_path("base.json");
    std::fs::write(
        &bad_base,
        r#"{"name": "x", "joints": [{"alpha_deg": 0, "a": 1, "d": 0}, {"alpha_deg": 0, "a": 1, "d": 0}], "base": {"matrix": [[1, 0, 0], [0, 2, 0], [0, 0, 1]]}}"#,
    )
    .expect("write");
    refused(
        &["measure", "--robot", &bad_base],
        &["base.matrix", "is not a rotation"],
    );
    refused(
        &["selfmotion", "--robot", "optimized", "--rho", "-1"],
        &["--rho: must be a number in [0, 1e6]"],
    );
}
