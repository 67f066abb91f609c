//! `ftarm volume` (the 3-D grid of the workspace) and `--result` files: the text, JSON, CSV
//! and plot of a small grid agree with each other and with an independent count of the cells
//! inside the ball; the merge of its shards writes the single run's result file; the
//! `--result` files (and CSVs) of workspace, slice and volume parse back with their study's
//! body and the same cloud.

use std::path::{Path, PathBuf};
use std::process::Output;

use ftarm::study::result_file::{ResultBody, ResultFile};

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
    let d = std::env::temp_dir().join(format!("ftarm-volume-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

const SMALL: &[&str] = &[
    "volume",
    "--resolution",
    "6",
    "--orientations",
    "2",
    "--ik-starts",
    "2",
    "--threads",
    "2",
    "--no-timings",
];

/// `ftarm` with the small volume's arguments and `more`.
fn small(more: &[&str], dir: &Path) -> Output {
    let mut v = SMALL.to_vec();
    v.extend_from_slice(more);
    ftarm(&v, dir)
}

/// Cells of an n³ grid over [−1, 1]³ whose centre lies in the unit ball.
fn inside(n: usize) -> usize {
    let c = |i: usize| -1.0 + (i as f64 + 0.5) * 2.0 / n as f64;
    (0..n * n * n)
        .filter(|&f| {
            let (i, j, k) = (f % n, (f / n) % n, f / (n * n));
            c(i).powi(2) + c(j).powi(2) + c(k).powi(2) <= 1.0
        })
        .count()
}

#[test]
fn volume_text_json_csv_and_plot_agree() {
    let dir = scratch("outputs");
    let cells = inside(6);
    assert_eq!(cells, 136);
    let text = ok(&small(&["--csv", "v.csv", "--plot", "v.svg"], &dir));
    assert!(text.contains("length scale L = 1 m"), "{text}");
    assert!(text.contains("6×6×6 grid"), "{text}");
    assert!(
        text.contains(&format!("mean over {cells} cells inside the ball")),
        "{text}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&ok(&small(&["--json"], &dir))).expect("json");
    assert_eq!(json["cells_inside"], cells);
    assert_eq!(json["resolution"], 6);
    assert_eq!(json["length_scale"], 1.0);
    assert_eq!(json["robot"], "Optimized (Table III)");
    // The JSON's means are the means of the CSV's cells.
    let csv = std::fs::read_to_string(dir.join("v.csv")).expect("csv");
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("# ftarm-result volume v1"));
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip_while(|l| l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().expect("number")).collect())
        .collect();
    assert_eq!(rows.len(), cells);
    for (col, key) in [
        (7, "mean_reach_pct"),
        (8, "mean_ft_global_pct"),
        (9, "mean_ft_local_pct"),
    ] {
        let mean = rows.iter().map(|r| r[col]).sum::<f64>() / cells as f64;
        let want = json[key].as_f64().expect(key);
        assert!((mean - want).abs() < 1e-3, "{key}: {mean} vs {want}");
    }
    assert!(json["mean_reach_pct"].as_f64().expect("reach") > 10.0);
    // Six layers, one row of tiles per quantity: 18 tiles; the global mode alone: 12.
    let svg = std::fs::read_to_string(dir.join("v.svg")).expect("svg");
    assert_eq!(svg.matches(r#"class="tile""#).count(), 18);
    assert_eq!(svg.matches("z = ").count(), 18);
    assert!(svg.contains("z = -4.25 m") && svg.contains("z = +4.25 m"));
    ok(&small(&["--mode", "global", "--plot", "g.svg"], &dir));
    let svg = std::fs::read_to_string(dir.join("g.svg")).expect("svg");
    assert_eq!(svg.matches(r#"class="tile""#).count(), 12);
    assert!(!svg.contains("fault tolerant, local"));
    // A PNG at twice the size.
    ok(&small(&["--plot", "v.png"], &dir));
    let png = std::fs::read(dir.join("v.png")).expect("png");
    assert_eq!(&png[1..4], b"PNG");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn volume_refuses_bad_sizes_and_outputs_of_a_shard() {
    let dir = scratch("refuse");
    for (args, needle) in [
        (vec!["volume", "--resolution", "65"], "--resolution"),
        (vec!["volume", "--resolution", "1"], "--resolution"),
        (vec!["volume", "--orientations", "0"], "--orientations"),
        (
            vec![
                "volume",
                "--shard",
                "0/2",
                "--partial",
                "p.json",
                "--result",
                "r.json",
            ],
            "--partial",
        ),
    ] {
        let out = ftarm(&args, &dir);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(err.contains(needle), "{needle}: {err}");
    }
    // `merge --result` is for workspace, slice and volume studies only.
    ok(&ftarm(
        &[
            "optimize",
            "--starts",
            "2",
            "--refine",
            "1",
            "--max-steps",
            "20",
            "--shard",
            "0/1",
            "--partial",
            "o.json",
        ],
        &dir,
    ));
    let out = ftarm(&["merge", "--result", "r.json", "o.json"], &dir);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--result") && err.contains("'optimize'"),
        "{err}"
    );
    assert!(!dir.join("r.json").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn merged_volume_shards_write_the_single_runs_result_file() {
    let dir = scratch("merge");
    ok(&small(&["--result", "single.json"], &dir));
    let mut parts = Vec::new();
    for i in 0..3 {
        let (shard, name) = (format!("{i}/3"), format!("p{i}.json"));
        ok(&small(&["--shard", &shard, "--partial", &name], &dir));
        parts.push(name);
    }
    let mut args = vec!["merge", "--no-timings", "--result", "merged.json"];
    args.extend(parts.iter().map(String::as_str));
    ok(&ftarm(&args, &dir));
    assert_eq!(
        std::fs::read(dir.join("merged.json")).expect("merged"),
        std::fs::read(dir.join("single.json")).expect("single")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn result_files_of_workspace_slice_and_volume_parse_back() {
    let dir = scratch("results");
    let studies: [&[&str]; 3] = [
        &[
            "workspace",
            "--positions",
            "4",
            "--orientations",
            "2",
            "--position-starts",
            "2",
            "--ik-starts",
            "2",
        ],
        &[
            "slice",
            "--resolution",
            "5",
            "--orientations",
            "2",
            "--ik-starts",
            "2",
        ],
        &SMALL[..7],
    ];
    for study in studies {
        let name = study[0];
        let (json, csv) = (format!("{name}.json"), format!("{name}.csv"));
        let mut args = study.to_vec();
        args.extend(["--result", &json, "--csv", &csv]);
        ok(&ftarm(&args, &dir));
        let path = dir.join(&json);
        let file = ResultFile::read(path.to_str().expect("path")).expect("result file");
        let kind = match &file.body {
            ResultBody::Workspace(r) => {
                assert_eq!(r.samples.len(), 4);
                "workspace"
            }
            ResultBody::Slice(r) => {
                assert_eq!(r.cells.len(), 25);
                "slice"
            }
            ResultBody::Volume(r) => {
                assert_eq!(r.cells.len(), 136);
                "volume"
            }
        };
        assert_eq!((kind, file.id.study.as_str()), (name, name));
        let text = std::fs::read_to_string(dir.join(&csv)).expect("csv");
        let from_csv = ResultFile::parse(&csv, &text).expect("csv result");
        assert_eq!(from_csv.id, file.id, "{name}");
        assert_eq!(from_csv.cloud(), file.cloud(), "{name}");
        assert!(!file.cloud().points.is_empty(), "{name}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
