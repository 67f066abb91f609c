//! `ftarm compare` and `--length-scale`: the JSON shape, the same numbers as the core, bad
//! input exits 2 naming the option, every command takes `--length-scale`.

use ftarm::analysis::Control;
use ftarm::analysis::compare::{CompareConfig, compare};
use ftarm::model::presets::preset;

fn ftarm_cli(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(args)
        .output()
        .expect("run ftarm")
}

fn json_of(args: &[&str]) -> serde_json::Value {
    let out = ftarm_cli(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

const KEYS: [&str; 17] = [
    "name",
    "dof",
    "length_scale",
    "configs",
    "k_median",
    "k_p90",
    "k_p99",
    "k_max",
    "fraction_above",
    "gamma",
    "worst_joint_share",
    "structural_zero",
    "structural_joint",
    "reason",
    "best_k",
    "sigma_ave",
    "reach",
];

#[test]
fn json_has_one_object_per_arm_in_order_with_the_issue_keys() {
    let v = json_of(&[
        "compare",
        "--robot",
        "optimized",
        "--robot",
        "pa10",
        "--configs",
        "200",
        "--starts",
        "2",
        "--threads",
        "2",
        "--json",
    ]);
    let robots = v["robots"].as_array().expect("robots");
    assert_eq!(robots.len(), 2);
    for r in robots {
        for key in KEYS {
            assert!(r.get(key).is_some(), "missing {key}: {r}");
        }
        let shares: f64 = r["worst_joint_share"]
            .as_array()
            .expect("shares")
            .iter()
            .map(|x| x.as_f64().expect("number"))
            .sum();
        assert!((shares - 1.0).abs() < 1e-12);
    }
    assert_eq!(robots[0]["name"], "Optimized (Table III)");
    assert_eq!(robots[0]["structural_zero"], false);
    assert!(robots[0]["structural_joint"].is_null());
    assert_eq!(robots[1]["structural_zero"], true);
    assert_eq!(robots[1]["structural_joint"], 4);
    // The core's numbers, exactly (the JSON prints f64 round-trip).
    let core = compare(
        &[preset("optimized").expect("preset")],
        &CompareConfig {
            configs: 200,
            gamma: 0.2,
            seed: 1,
            starts: 2,
        },
        Control::silent(),
    )
    .expect("compare");
    assert_eq!(robots[0]["k_median"].as_f64(), Some(core[0].k_median));
    assert_eq!(robots[0]["best_k"].as_f64(), Some(core[0].best_k));
}

#[test]
fn the_length_scale_is_applied_and_reported() {
    let args = |l: &str| {
        json_of(&[
            "compare",
            "--robot",
            "optimized",
            "--configs",
            "50",
            "--starts",
            "1",
            "--length-scale",
            l,
            "--json",
        ])
    };
    let (one, auto) = (args("1"), args("auto"));
    assert_eq!(one["robots"][0]["length_scale"].as_f64(), Some(1.0));
    let l = auto["robots"][0]["length_scale"].as_f64().expect("L");
    assert!((l - 5.1).abs() < 1e-12, "Table III auto L = {l}");
    assert_eq!(
        one["robots"][0]["reach"], auto["robots"][0]["reach"],
        "positions stay in metres"
    );
    // measure reports L in JSON and text, and K divides consistently.
    let m1 = json_of(&["measure", "--robot", "optimized", "--json"]);
    let m2 = json_of(&[
        "measure",
        "--robot",
        "optimized",
        "--length-scale",
        "2",
        "--json",
    ]);
    assert_eq!(m1["length_scale"].as_f64(), Some(1.0));
    assert_eq!(m2["length_scale"].as_f64(), Some(2.0));
    assert_eq!(m1["pose"], m2["pose"], "the pose stays in metres");
    assert_ne!(m1["k"], m2["k"]);
    let text = ftarm_cli(&["measure", "--robot", "optimized", "--length-scale", "auto"]);
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(text.contains("length scale L = 5.1 m"), "{text}");
}

#[test]
fn bad_input_exits_2_naming_the_option() {
    for (args, name) in [
        (
            &["compare", "--robot", "optimized", "--configs", "1"][..],
            "--configs",
        ),
        (
            &["compare", "--robot", "optimized", "--gamma", "-1"][..],
            "--gamma",
        ),
        (
            &["compare", "--robot", "optimized", "--starts", "0"][..],
            "--starts",
        ),
        (&["compare", "--robot", "nonsense"][..], "nonsense"),
        (&["compare"][..], "--robot"),
        (
            &["compare", "--robot", "optimized", "--plot", "fig.gif"][..],
            "--plot",
        ),
        (
            &["compare", "--robot", "optimized", "--threads", "0"][..],
            "--threads",
        ),
        (
            &["compare", "--robot", "optimized", "--length-scale", "0"][..],
            "--length-scale",
        ),
        (
            &["measure", "--robot", "pa10", "--length-scale", "-2"][..],
            "--length-scale",
        ),
        (
            &["optimize", "--robot", "pa10", "--length-scale", "NaN"][..],
            "--length-scale",
        ),
        (
            &["selfmotion", "--robot", "pa10", "--length-scale", "inf"][..],
            "--length-scale",
        ),
        (
            &["workspace", "--robot", "pa10", "--length-scale", "x"][..],
            "--length-scale",
        ),
    ] {
        let out = ftarm_cli(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(name), "{args:?}: {err}");
    }
}

#[test]
fn csv_and_plot_are_written() {
    let dir = std::env::temp_dir().join(format!("ftarm-compare-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let (csv, svg) = (dir.join("c.csv"), dir.join("c.svg"));
    let out = ftarm_cli(&[
        "compare",
        "--robot",
        "optimized",
        "--robot",
        "iiwa7",
        "--configs",
        "50",
        "--starts",
        "1",
        "--csv",
        csv.to_str().expect("utf-8"),
        "--plot",
        svg.to_str().expect("utf-8"),
    ]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("length scale L = 1 m"), "{text}");
    assert!(text.contains("S-R-S"), "{text}");
    let csv = std::fs::read_to_string(&csv).expect("csv");
    assert_eq!(csv.lines().count(), 3);
    assert!(csv.starts_with("name,dof,length_scale,"));
    let svg = std::fs::read_to_string(&svg).expect("svg");
    assert!(svg.starts_with("<svg") && svg.contains("K≡0") && svg.contains("joint 4"));
}

#[test]
fn optimize_reports_the_length_scale_in_json_and_text() {
    let v = json_of(&[
        "optimize",
        "--robot",
        "optimized",
        "--starts",
        "1",
        "--refine",
        "1",
        "--max-steps",
        "20",
        "--length-scale",
        "2",
        "--json",
    ]);
    assert_eq!(v["length_scale"].as_f64(), Some(2.0));
    assert_eq!(
        v["robot"], "Optimized (Table III)",
        "existing keys unchanged"
    );
    let out = ftarm_cli(&[
        "optimize",
        "--robot",
        "optimized",
        "--starts",
        "1",
        "--refine",
        "1",
        "--max-steps",
        "20",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("length scale L = 1 m"), "{text}");
}

#[test]
fn csv_outputs_name_the_length_scale_in_a_first_comment_line() {
    let path = std::env::temp_dir().join(format!("ftarm-l-{}.csv", std::process::id()));
    let out = ftarm_cli(&[
        "trajectory",
        "--from",
        "0",
        "--to",
        "0",
        "--length-scale",
        "2",
        "--csv",
        path.to_str().expect("utf-8"),
    ]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("length scale L = 2 m"), "{text}");
    let csv = std::fs::read_to_string(&path).expect("csv");
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("# length scale L = 2 m"));
    assert!(lines.next().is_some_and(|h| h.starts_with("offset,")));
}
