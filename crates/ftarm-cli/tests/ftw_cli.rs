//! `ftarm ftw`: the planar 3R's FTW against the hand-derived annulus (see
//! `crates/ftarm/tests/ftw.rs`), the JSON keys, shards merging to the single run byte for
//! byte, the plot's legend, the CSV, `--optimize`, and refusals that write nothing.

use std::path::{Path, PathBuf};
use std::process::Output;

fn ftarm(args: &[&str], dir: &Path) -> Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run ftarm")
}

fn ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).expect("utf-8")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ftarm-ftw-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

const PLANAR: &[&str] = &[
    "ftw",
    "--robot",
    "planar3r",
    "--limits-deg",
    "-180:180,90:150,90:150",
    "--resolution",
    "64",
    "--lock-samples",
    "9",
    "--no-timings",
];

fn with(args: &[&str], more: &[&str]) -> Vec<String> {
    args.iter().chain(more).map(ToString::to_string).collect()
}

fn run(args: &[String], dir: &Path) -> Output {
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    ftarm(&a, dir)
}

#[test]
fn planar3r_json_holds_the_hand_derived_ftw_and_shards_merge_exactly() {
    let dir = scratch("json");
    let single = ok(&run(
        &with(PLANAR, &["--json", "--csv", "single.csv"]),
        &dir,
    ));
    let v: serde_json::Value = serde_json::from_str(&single).expect("json");
    // A₁ unlimited: ⋂ W₁ = the unit disk; A₂ = A₃ = [90°, 150°]: the annulus
    // max(|2cos 75° − 1|, |2cos 45° − 1|) ≤ r ≤ 2cos 75° + 1; W(A) the unit disk.
    let inner = (2.0 * 75f64.to_radians().cos() - 1.0).abs();
    let expected = std::f64::consts::PI * (1.0 - inner * inner);
    let h = v["cell_size_m"].as_f64().expect("cell size");
    let got = v["ftw_measure"].as_f64().expect("ftw_measure");
    let tol = 2f64.sqrt() * std::f64::consts::TAU * (1.0 + inner) * h;
    assert!((got - expected).abs() < tol, "{got} vs {expected} ± {tol}");
    assert_eq!(v["task"], "planar");
    assert_eq!(v["unit"], "m²");
    assert_eq!(v["cells"], 64 * 64);
    assert_eq!(v["per_joint_lost"].as_array().expect("losses").len(), 3);
    assert_eq!(v["limits_deg"][1][0], 90.0);
    let share = v["ftw_share"].as_f64().expect("share");
    let pre = v["prefailure_measure"].as_f64().expect("W(A)");
    assert!((share - got / pre).abs() < 1e-12);
    let csv = std::fs::read_to_string(dir.join("single.csv")).expect("csv");
    assert_eq!(csv.lines().count(), 1 + 64 * 64);
    for n in [1, 3, 7] {
        let mut parts = Vec::new();
        for i in 0..n {
            let name = format!("p{i}-{n}.json");
            let shard = format!("{i}/{n}");
            ok(&run(
                &with(PLANAR, &["--shard", &shard, "--partial", &name]),
                &dir,
            ));
            parts.push(name);
        }
        let mut args = with(
            &["merge", "--json", "--no-timings", "--csv", "merged.csv"],
            &[],
        );
        args.extend(parts.into_iter().rev());
        assert_eq!(ok(&run(&args, &dir)), single, "{n} shards");
        assert_eq!(
            std::fs::read_to_string(dir.join("merged.csv")).expect("csv"),
            csv
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_plot_has_a_legend_and_the_text_says_when_ftw_is_empty() {
    let dir = scratch("plot");
    ok(&run(&with(PLANAR, &["--plot", "ftw.svg"]), &dir));
    let svg = std::fs::read_to_string(dir.join("ftw.svg")).expect("svg");
    for label in [
        "FTW(A)",
        "lost to joint 1",
        "lost to joint 3",
        "several joints",
    ] {
        assert!(svg.contains(label), "{label}");
    }
    let text = ok(&ftarm(
        &[
            "ftw",
            "--robot",
            "planar3r",
            "--limits-deg",
            "-30:30,-180:180,-180:180",
            "--resolution",
            "32",
        ],
        &dir,
    ));
    assert!(text.contains("FTW(A) is empty"), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn optimize_reports_the_start_and_an_optimum_no_worse() {
    let dir = scratch("opt");
    let out = ok(&ftarm(
        &[
            "ftw",
            "--robot",
            "planar3r",
            "--limits-deg",
            "-20:20,60:100,60:100",
            "--resolution",
            "24",
            "--lock-samples",
            "5",
            "--optimize",
            "--step-deg",
            "16",
            "--min-step-deg",
            "4",
            "--max-evaluations",
            "40",
            "--json",
        ],
        &dir,
    ));
    let v: serde_json::Value = serde_json::from_str(&out).expect("json");
    let start = v["ftw_measure"].as_f64().expect("start");
    let best = v["optimized_ftw_measure"].as_f64().expect("optimum");
    assert!(best >= start, "{best} < {start}");
    assert_eq!(v["start_ftw_measure"].as_f64(), Some(start));
    assert_eq!(
        v["optimized_limits_deg"].as_array().expect("limits").len(),
        3
    );
    assert!(v["evaluations"].as_u64().expect("evaluations") <= 40);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_is_refused_naming_the_option_and_writes_nothing() {
    let dir = scratch("bad");
    let cases: &[(&[&str], &str)] = &[
        (&["--limits-deg", "-10:10,30:10,-10:10"], "--limits-deg"),
        (&["--task", "orbit"], "--task"),
        (&["--robot", "optimized", "--task", "planar"], "--task"),
        (
            &[
                "--robot",
                "panda",
                "--task",
                "position",
                "--limits-deg",
                "-10:10,-10:10,-10:10,-10:10,-10:10,10:90,-10:10",
            ],
            "--limits-deg",
        ),
        (
            &["--optimize", "--shard", "0/2", "--partial", "never.json"],
            "--optimize",
        ),
    ];
    for (args, named) in cases {
        let mut a = vec!["ftw"];
        a.extend_from_slice(args);
        if !args.contains(&"--partial") {
            a.extend(["--csv", "never.csv", "--plot", "never.svg"]);
        }
        let out = ftarm(&a, &dir);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{a:?}: {err}");
        assert!(err.contains(named), "{a:?}: {err}");
        for f in ["never.csv", "never.svg", "never.json"] {
            assert!(!dir.join(f).exists(), "{a:?} wrote {f}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
