//! The `ftarm` binary: JSON outputs and bad-input handling (exit code 2, one clear message).

use std::process::{Command, Output};

fn ftarm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(args)
        .output()
        .expect("ftarm runs")
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = ftarm(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON object")
}

fn temp_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("ftarm-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p.to_string_lossy().into_owned()
}

#[test]
fn measure_json_has_every_key_with_the_paper_values() {
    let v = json(&[
        "measure",
        "--robot",
        "optimized",
        "--theta-deg",
        "0,23,132,316,307,273,114",
        "--json",
    ]);
    for key in [
        "n",
        "theta_deg",
        "jacobian",
        "singular_values",
        "sigma_fail",
        "k",
        "worst_joint",
        "isotropy",
        "sigma_ave",
        "bound",
        "grad_k",
        "grad_i",
        "pose",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["n"], 7);
    assert_eq!(v["worst_joint"], 2);
    assert!((v["k"].as_f64().expect("k") - 0.366752).abs() < 1e-6);
    assert_eq!(v["jacobian"].as_array().expect("rows").len(), 6);
    assert_eq!(v["jacobian"][0].as_array().expect("row").len(), 7);
    assert_eq!(v["pose"]["rotation"].as_array().expect("rot").len(), 3);
    assert_eq!(v["pose"]["position"].as_array().expect("pos").len(), 3);
    assert_eq!(v["grad_k"].as_array().expect("grad").len(), 7);
}

#[test]
fn measure_jacobian_reads_eq5() {
    let path = temp_file(
        "eq5.txt",
        "1, 0.43, 0.75, -0.54, 0.14, 0.33, -0.38\n0 -0.60 0.65 0.46 -0.79 -0.19 -0.81\n\
         0 -0.67 -0.14 -0.70 0.60 -0.93 -0.46\n0 0.77 0.15 0.84 0.58 -0.69 -0.43\n\
         1 -0.15 -0.36 0.33 -0.42 -0.72 0.59\n0 0.62 -0.92 -0.43 -0.69 -0.10 -0.68\n",
    );
    let v = json(&["measure-jacobian", "--matrix", &path, "--json"]);
    assert!((v["k"].as_f64().expect("k") - 0.51803).abs() < 1e-5);
}

#[test]
fn selfmotion_json_reports_start_final_and_drift() {
    let v = json(&[
        "selfmotion",
        "--robot",
        "optimized",
        "--theta-deg",
        "10,20,30,40,50,60,70",
        "--json",
    ]);
    let k0 = v["start"]["k"].as_f64().expect("start k");
    let k1 = v["final"]["k"].as_f64().expect("final k");
    assert!(k1 > k0, "K {k0} → {k1}");
    assert_eq!(v["converged"], true);
    assert!(v["steps"].as_u64().expect("steps") > 0);
    assert!(v["max_pose_error"]["position_m"].as_f64().expect("m") <= 1e-8);
    assert!(
        v["max_pose_error"]["orientation_rad"]
            .as_f64()
            .expect("rad")
            <= 1e-8
    );
    for key in ["k", "worst_joint", "isotropy", "theta_deg", "sigma_fail"] {
        assert!(v["final"].get(key).is_some(), "final lacks {key}");
    }
    let locked = json(&[
        "selfmotion",
        "--robot",
        "optimized",
        "--lock",
        "4",
        "--json",
    ]);
    assert_eq!(locked["steps"], 0);
    assert_eq!(locked["converged"], false);
}

fn fails_with(args: &[&str], needle: &str) {
    let out = ftarm(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: expected '{needle}' in: {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    assert!(out.stdout.is_empty(), "no partial output");
}

#[test]
fn bad_input_exits_2_with_a_message_naming_it() {
    let cases = [
        ("measure --robot nosuch", "--robot 'nosuch': not a preset"),
        (
            "measure --robot pa10 --theta-deg 1,2,3",
            "expected 7 joint angles",
        ),
        (
            "measure --robot pa10 --theta-deg 1,2,x,4,5,6,7",
            "value 3 ('x') is not a number",
        ),
        (
            "measure --robot pa10 --theta-deg 1,2,NaN,4,5,6,7",
            "value 3 ('NaN') is not finite",
        ),
        (
            "measure --robot pa10 --theta-deg 1,2,inf,4,5,6,7",
            "is not finite",
        ),
        ("selfmotion --robot pa10 --rho abc", "--rho"),
        ("selfmotion --robot pa10 --rho nan", "not finite"),
        (
            "selfmotion --robot pa10 --lock 9",
            "--lock: joint 9 does not exist",
        ),
        ("selfmotion --robot pa10 --max-steps many", "--max-steps"),
    ];
    for (args, needle) in cases {
        fails_with(&args.split(' ').collect::<Vec<_>>(), needle);
    }
    let bad = temp_file("bad.json", "{\"name\": \"x\", \"joints\": [");
    fails_with(
        &["measure", "--robot", &bad],
        "bad.json: invalid robot JSON",
    );
    let unknown = temp_file(
        "unknown.json",
        r#"{"name":"x","joints":[{"alpha_deg":0,"a":1,"d":0,"colour":"red"},{"alpha_deg":0,"a":1,"d":0}]}"#,
    );
    fails_with(&["measure", "--robot", &unknown], "unknown field `colour`");
    let long = temp_file(
        "long.json",
        r#"{"name":"x","joints":[{"alpha_deg":0,"a":1,"d":0},{"alpha_deg":0,"a":5000,"d":0}]}"#,
    );
    fails_with(&["measure", "--robot", &long], "joints[1] (joint 2).a");
    let text = temp_file(
        "text.json",
        r#"{"name":"x","joints":[{"alpha_deg":"ninety","a":1,"d":0}]}"#,
    );
    fails_with(
        &["measure", "--robot", &text],
        "invalid type: string \"ninety\", expected f64",
    );
    fails_with(
        &["measure-jacobian", "--matrix", "/nonexistent/m.txt"],
        "cannot read '/nonexistent/m.txt'",
    );
    let m = temp_file("m.txt", "1 2 3\n4 5 x\n");
    fails_with(
        &["measure-jacobian", "--matrix", &m],
        "line 2, entry 3: 'x' is not a number",
    );
}
