//! `ftarm bench`: the JSON report has the keys issue 5 names, reads configuration files, writes
//! K values that match the reference, and rejects bad input.

use std::process::Command;

use ftarm::model::presets::preset;
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;

fn ftarm(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(args)
        .output()
        .expect("ftarm runs")
}

#[test]
fn json_report_has_every_key() {
    let out = ftarm(&[
        "bench",
        "--json",
        "--configurations",
        "50",
        "--min-time",
        "0.01",
        "--threads",
        "2",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    for key in [
        "k_eval_single",
        "k_eval_all_threads",
        "threshold_single",
        "grad_single",
        "stepper_step_single",
        "manifold_trace_ms",
    ] {
        let x = v[key].as_f64().unwrap_or(-1.0);
        assert!(x > 0.0, "{key} = {x}");
    }
    assert_eq!(v["threads"], 2);
    assert_eq!(v["configurations"], 50);
}

#[test]
fn configuration_file_gives_the_reference_k() {
    let dir = std::env::temp_dir().join(format!("ftarm-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let input = dir.join("configurations.txt");
    let k_out = dir.join("k.txt");
    let home = [0.0_f64, 23.0, 132.0, 316.0, 307.0, 273.0, 114.0].map(f64::to_radians);
    let other = [0.3, -1.2, 2.0, 0.5, -0.7, 1.1, 0.0];
    let text = format!(
        "# two configurations\n{}\n{}\n",
        home.map(|x| format!("{x:.17e}")).join(" "),
        other.map(|x| x.to_string()).join(",")
    );
    std::fs::write(&input, text).expect("write");
    let out = ftarm(&[
        "bench",
        "--json",
        "--min-time",
        "0.01",
        "--input",
        input.to_str().expect("path"),
        "--k-out",
        k_out.to_str().expect("path"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let ks: Vec<f64> = std::fs::read_to_string(&k_out)
        .expect("k file")
        .lines()
        .map(|l| l.trim().parse().expect("number"))
        .collect();
    let robot = preset("optimized").expect("preset");
    for (k, theta) in ks.iter().zip([home.to_vec(), other.to_vec()]) {
        let reference = analyze(&Kinematics::new(&robot, &theta).jacobian())
            .measures
            .k;
        assert!((k - reference).abs() < 1e-12, "{k} vs {reference}");
    }
    assert!((ks[0] - 0.366752).abs() < 5e-7);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_input_is_an_error() {
    let dir = std::env::temp_dir().join(format!("ftarm-bench-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let input = dir.join("short.txt");
    std::fs::write(&input, "1 2 3\n").expect("write");
    let path = input.to_str().expect("path");
    // Each bad input exits 2 (the README's promise) with one message naming it.
    for (args, named) in [
        (vec!["bench", "--input", path], path),
        (
            vec!["bench", "--input", "/nonexistent/thetas.txt"],
            "/nonexistent/thetas.txt",
        ),
        (vec!["bench", "--configurations", "0"], "--configurations"),
        (
            vec!["bench", "--configurations", "20000000"],
            "--configurations",
        ),
        (vec!["bench", "--threads", "0"], "--threads"),
        (vec!["bench", "--threads", "5000"], "--threads"),
        (vec!["bench", "--min-time", "0"], "--min-time"),
        (vec!["bench", "--min-time", "NaN"], "--min-time"),
        (vec!["bench", "--gamma", "inf"], "--gamma"),
        (vec!["bench", "--robot", "nosuch"], "--robot"),
        (vec!["bench", "--clock", "sundial"], "--clock"),
    ] {
        let out = ftarm(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?} should exit 2");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(named), "{args:?}: {stderr}");
        assert!(stderr.starts_with("error:"), "{args:?}: {stderr}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
