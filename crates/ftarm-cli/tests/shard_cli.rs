//! Sharded studies (`--shard I/N --partial FILE`, `ftarm merge`): for every study, merging 1, 3
//! and 7 shards gives the single run's `--json` and `--csv` byte for byte; the merge refuses
//! (exit 2, naming the problem) parts of different runs, missing and duplicate shards and
//! truncated or corrupt files; `--allow-partial` and `--status` report the shards present.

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

fn refused(out: &Output, needles: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    for n in needles {
        assert!(err.contains(n), "'{n}' not in: {err}");
    }
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ftarm-shard-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn with(args: &[&str], more: &[&str]) -> Vec<String> {
    args.iter().chain(more).map(ToString::to_string).collect()
}

fn run(args: &[String], dir: &Path) -> Output {
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    ftarm(&a, dir)
}

/// Writes the partial files of `n` shards of `study` into `dir`, returns their names.
fn shards(study: &[&str], n: usize, dir: &Path) -> Vec<String> {
    (0..n)
        .map(|i| {
            let name = format!("part-{i}-of-{n}.json");
            let shard = format!("{i}/{n}");
            ok(&run(
                &with(study, &["--shard", &shard, "--partial", &name]),
                dir,
            ));
            name
        })
        .collect()
}

/// The single run's JSON and CSV equal the merge's for 1, 3 and 7 shards.
fn exact(name: &str, study: &[&str]) {
    let dir = scratch(name);
    let single = ok(&run(&with(study, &["--json", "--csv", "single.csv"]), &dir));
    let csv = std::fs::read(dir.join("single.csv")).expect("csv");
    for n in [1, 3, 7] {
        let parts = shards(study, n, &dir);
        let mut args = with(
            &["merge"],
            &["--json", "--no-timings", "--csv", "merged.csv"],
        );
        args.extend(parts.iter().rev().cloned());
        let merged = ok(&run(&args, &dir));
        assert_eq!(merged, single, "{name}: {n} shards");
        assert_eq!(
            std::fs::read(dir.join("merged.csv")).expect("csv"),
            csv,
            "{name}: {n}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

const WORKSPACE: &[&str] = &[
    "workspace",
    "--positions",
    "13",
    "--orientations",
    "2",
    "--position-starts",
    "4",
    "--ik-starts",
    "2",
    "--no-timings",
    "--threads",
    "2",
];

#[test]
fn workspace_shards_merge_to_the_single_run() {
    exact("workspace", WORKSPACE);
}

#[test]
fn slice_shards_merge_to_the_single_run() {
    exact(
        "slice",
        &[
            "slice",
            "--resolution",
            "6",
            "--orientations",
            "2",
            "--ik-starts",
            "2",
            "--no-timings",
        ],
    );
}

#[test]
fn volume_shards_merge_to_the_single_run() {
    exact(
        "volume",
        &[
            "volume",
            "--resolution",
            "6",
            "--orientations",
            "2",
            "--ik-starts",
            "2",
            "--no-timings",
        ],
    );
}

#[test]
fn design_search_shards_merge_to_the_single_run() {
    exact(
        "design",
        &[
            "design-search",
            "--configs",
            "700",
            "--d7-max",
            "0.2",
            "--starts",
            "3",
            "--refine",
            "2",
            "--max-steps",
            "150",
            "--no-timings",
        ],
    );
}

#[test]
fn optimize_shards_merge_to_the_single_run() {
    exact(
        "optimize",
        &[
            "optimize",
            "--starts",
            "9",
            "--refine",
            "4",
            "--max-steps",
            "200",
            "--no-timings",
        ],
    );
}

#[test]
fn trajectory_shards_merge_to_the_single_run() {
    exact(
        "trajectory",
        &[
            "trajectory",
            "--from",
            "-0.3",
            "--to",
            "0.3",
            "--step",
            "0.1",
            "--starts",
            "3",
            "--no-timings",
        ],
    );
    let dir = scratch("trajectory-local");
    let local = [
        "trajectory",
        "--mode",
        "local",
        "--shard",
        "0/2",
        "--partial",
        "x.json",
    ];
    refused(&ftarm(&local, &dir), &["--shard", "cannot be sharded"]);
}

#[test]
fn merge_refuses_mismatched_missing_duplicate_and_broken_parts() {
    let dir = scratch("refusals");
    let parts = shards(WORKSPACE, 3, &dir);
    let merge = |files: &[&str]| {
        let mut a = vec!["merge", "--json"];
        a.extend_from_slice(files);
        ftarm(&a, &dir)
    };
    // A shard of another seed, robot, configuration or study.
    let other = |more: &[&str], file: &str| {
        let mut a = with(WORKSPACE, more);
        a.extend(["--shard", "1/3", "--partial", file].map(String::from));
        ok(&run(&a, &dir));
    };
    other(&["--seed", "2"], "seed.json");
    refused(
        &merge(&[&parts[0], "seed.json", &parts[2]]),
        &["seed.json", "config.seed: 2 vs 1"],
    );
    other(&["--robot", "pa10"], "robot.json");
    refused(
        &merge(&[&parts[0], "robot.json"]),
        &["robot.json", "robot model"],
    );
    other(&["--threshold", "0.3"], "gamma.json");
    refused(
        &merge(&[&parts[0], "gamma.json"]),
        &["gamma.json", "config.threshold"],
    );
    ok(&ftarm(
        &[
            "slice",
            "--resolution",
            "4",
            "--orientations",
            "1",
            "--shard",
            "1/3",
            "--partial",
            "slice.json",
        ],
        &dir,
    ));
    refused(
        &merge(&[&parts[0], "slice.json"]),
        &["slice.json", "study: slice vs workspace"],
    );
    // Another ftarm version.
    let text = std::fs::read_to_string(dir.join(&parts[1])).expect("part");
    let version = format!("\"ftarm_version\":\"{}\"", env!("CARGO_PKG_VERSION"));
    assert!(text.contains(&version));
    std::fs::write(
        dir.join("version.json"),
        text.replace(&version, "\"ftarm_version\":\"0.0.1\""),
    )
    .expect("write");
    refused(
        &merge(&[&parts[0], "version.json"]),
        &["version.json", "ftarm version"],
    );
    // Missing and duplicate shards.
    refused(
        &merge(&[&parts[0], &parts[2]]),
        &["1 of 3 shards missing: 1"],
    );
    refused(&merge(&[&parts[0]]), &["2 of 3 shards missing: 1, 2"]);
    refused(
        &merge(&[&parts[0], &parts[1], &parts[1], &parts[2]]),
        &["duplicate shard 1/3"],
    );
    // Truncated and corrupt files.
    std::fs::write(dir.join("truncated.json"), &text[..text.len() / 2]).expect("write");
    refused(
        &merge(&[&parts[0], "truncated.json", &parts[2]]),
        &["truncated.json", "truncated"],
    );
    let shorter = text.replacen("\"first\":4", "\"first\":5", 1);
    assert_ne!(shorter, text);
    std::fs::write(dir.join("corrupt.json"), shorter).expect("write");
    refused(
        &merge(&[&parts[0], "corrupt.json", &parts[2]]),
        &["corrupt.json", "corrupt"],
    );
    std::fs::write(dir.join("garbage.json"), "{\"format\": 3}").expect("write");
    refused(&merge(&["garbage.json"]), &["garbage.json", "corrupt"]);
    refused(&merge(&["nonexistent.json"]), &["nonexistent.json"]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn partial_merges_and_status_name_the_missing_shards() {
    let dir = scratch("status");
    let parts = shards(WORKSPACE, 3, &dir);
    // Shard 1 holds positions 4..8 of 13: the partial merge estimates from the other 9.
    let out = ftarm(
        &["merge", "--allow-partial", "--json", &parts[0], &parts[2]],
        &dir,
    );
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        err.contains("merged 2 of 3 shards; missing shards: 1"),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_str(&ok(&out)).expect("json");
    assert_eq!(v["summary"]["positions"], 9);
    let se = v["summary"]["reach6"]["se"].as_f64().expect("se");
    assert!(se > 0.0 && se.is_finite());
    std::fs::remove_file(dir.join(&parts[1])).expect("rm");
    let status = ok(&ftarm(&["merge", "--status", "."], &dir));
    assert!(
        status.contains("study workspace: 2 of 3 shards done, 1 missing"),
        "{status}"
    );
    assert!(status.contains("missing: 1\n"), "{status}");
    assert!(status.contains("N = 13 positions"), "{status}");
    // --shard needs --partial; a shard's outputs are the merge's.
    refused(
        &ftarm(&["workspace", "--shard", "0/2"], &dir),
        &["--partial"],
    );
    refused(
        &ftarm(
            &[
                "workspace",
                "--shard",
                "0/2",
                "--partial",
                "p.json",
                "--json",
            ],
            &dir,
        ),
        &["give --json, --csv, --plot and --result to `ftarm merge`"],
    );
    refused(
        &ftarm(
            &["workspace", "--shard", "2/2", "--partial", "p.json"],
            &dir,
        ),
        &["--shard"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}
