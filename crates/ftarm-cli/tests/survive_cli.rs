//! `ftarm survive`: the JSON, CSV and plot of a planar 3R line; P the weighed shares of the
//! map; a Cartesian path file and a recorded joint trajectory as tasks (the recorded motion
//! the plan `recorded`); shards merged byte for byte into the single run; a ROS 2 bag as the
//! task; bad inputs refused naming the option, exit status 2, nothing written.

use std::process::{Command, Output};

const BAGS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/bags");
const PANDA_NAMES: &str =
    "panda_joint1,panda_joint2,panda_joint3,panda_joint4,panda_joint5,panda_joint6,panda_joint7";
const LINE: [&str; 9] = [
    "survive",
    "--robot",
    "planar3r",
    "--theta-deg",
    "0,45,90",
    "--line",
    "0.6,0.6,0",
    "--samples",
    "41",
];

fn ftarm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(args)
        .output()
        .expect("ftarm runs")
}

fn ok(args: &[&str]) -> String {
    let out = ftarm(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8")
}

fn json(args: &[&str]) -> serde_json::Value {
    let mut a = args.to_vec();
    a.push("--json");
    serde_json::from_str(&ok(&a)).expect("JSON")
}

fn refused(args: &[&str]) -> String {
    let out = ftarm(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    String::from_utf8(out.stderr).expect("utf-8")
}

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("ftarm-survive-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("fixture");
    dir.join(name)
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().expect("a number")
}

#[test]
fn a_line_gives_maps_whose_weighed_shares_are_p_and_the_optimum_is_highest() {
    let v = json(&LINE);
    let times = v["failure_times"].as_array().expect("times").len();
    assert_eq!(times, 41);
    let mut p = Vec::new();
    for plan in v["plans"].as_array().expect("plans") {
        let map = plan["map"].as_array().expect("map");
        assert_eq!(map.len(), 3);
        let mut total = 0.0;
        for (j, row) in map.iter().enumerate() {
            let row = row.as_array().expect("row");
            assert_eq!(row.len(), times);
            let done = row.iter().filter(|e| e["completed"] == true).count() as f64;
            assert_eq!(f(&plan["per_joint"][j]), done / times as f64);
            for e in row {
                let failed = e["completed"] == false;
                assert_eq!(failed, e["failed_at"].is_number(), "{e}");
                assert_eq!(failed, e["reason"].is_string(), "{e}");
            }
            total += done / times as f64 / 3.0;
        }
        assert!((f(&plan["p_completion"]) - total).abs() < 1e-15);
        assert_eq!(plan["theta_deg"].as_array().expect("theta").len(), 41);
        p.push((
            plan["plan"].as_str().expect("name").to_owned(),
            f(&plan["p_completion"]),
        ));
    }
    let names: Vec<&str> = p.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["pinv", "gradient", "optimal"]);
    assert!(p[2].1 >= p[0].1 && p[2].1 >= p[1].1, "{p:?}");
    assert!(p[2].1 > p[0].1, "{p:?}");
}

#[test]
fn csv_and_plot_are_written_and_the_text_names_each_plan() {
    let (csv, svg) = (temp("map.csv"), temp("map.svg"));
    let mut a = LINE.to_vec();
    let (c, s) = (csv.to_string_lossy(), svg.to_string_lossy());
    a.extend(["--plan", "pinv,optimal", "--csv", &c, "--plot", &s]);
    let text = ok(&a);
    assert!(text.contains("pinv") && text.contains("optimal") && !text.contains("gradient"));
    let rows = std::fs::read_to_string(&csv).expect("csv");
    assert_eq!(rows.lines().count(), 1 + 2 * 3 * 41);
    assert!(rows.starts_with("plan,joint,failure_time_s,completed,failed_at_s,reason\n"));
    let plot = std::fs::read_to_string(&svg).expect("svg");
    assert!(plot.starts_with("<svg") && plot.contains("optimal: P = "));
}

#[test]
fn shards_merge_byte_for_byte_into_the_single_run() {
    let mut whole = LINE.to_vec();
    whole.extend(["--no-timings", "--json"]);
    let single = ok(&whole);
    let parts: Vec<String> = (0..3)
        .map(|i| {
            temp(&format!("part{i}.json"))
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    for (i, part) in parts.iter().enumerate() {
        let shard = format!("{i}/3");
        let mut a = LINE.to_vec();
        a.extend(["--shard", &shard, "--partial", part]);
        ok(&a);
    }
    let mut m = vec!["merge"];
    m.extend(parts.iter().map(String::as_str));
    m.extend(["--no-timings", "--json"]);
    assert_eq!(ok(&m), single);
}

#[test]
fn a_path_file_and_a_joint_trajectory_are_tasks_and_the_recording_is_a_plan() {
    // The pinv plan of the line, written as a joint trajectory and as a Cartesian path.
    let v = json(&[&LINE[..], &["--plan", "pinv"]].concat());
    let theta = v["plans"][0]["theta_deg"].as_array().expect("theta");
    let t: Vec<f64> = v["t"].as_array().expect("t").iter().map(f).collect();
    let mut traj = String::from("t,theta1,theta2,theta3\n");
    for (ti, q) in t.iter().zip(theta) {
        let q: Vec<String> = q
            .as_array()
            .expect("q")
            .iter()
            .map(|x| f(x).to_string())
            .collect();
        traj.push_str(&format!("{ti},{}\n", q.join(",")));
    }
    let file = temp("run.csv");
    std::fs::write(&file, traj).expect("write");
    let r = json(&[
        "survive",
        "--robot",
        "planar3r",
        "--joint-trajectory",
        &file.to_string_lossy(),
        "--plan",
        "all",
    ]);
    let names: Vec<&str> = r["plans"]
        .as_array()
        .expect("plans")
        .iter()
        .map(|p| p["plan"].as_str().expect("name"))
        .collect();
    assert_eq!(names, ["recorded", "pinv", "gradient", "optimal"]);
    let (rec, pinv) = (
        f(&r["plans"][0]["p_completion"]),
        f(&v["plans"][0]["p_completion"]),
    );
    assert!((rec - pinv).abs() <= 1.0 / 123.0 + 1e-12, "{rec} vs {pinv}");
    let x0 = (1.0_f64, 2.0_f64.sqrt());
    let mut path = String::from("# the line\nt,x,y,z\n");
    for (k, ti) in t.iter().enumerate() {
        let s = k as f64 / 40.0;
        path.push_str(&format!("{ti},{},{},0\n", x0.0 + 0.6 * s, x0.1 + 0.6 * s));
    }
    let pf = temp("path.csv");
    std::fs::write(&pf, path).expect("write");
    let p = json(&[
        "survive",
        "--robot",
        "planar3r",
        "--theta-deg",
        "0,45,90",
        "--path",
        &pf.to_string_lossy(),
        "--plan",
        "pinv",
    ]);
    assert!((f(&p["plans"][0]["p_completion"]) - pinv).abs() <= 1.0 / 123.0 + 1e-12);
}

#[test]
fn a_ros2_bag_is_a_task() {
    let bag = format!("{BAGS}/panda_run");
    let v = json(&[
        "survive",
        "--robot",
        "panda",
        "--bag",
        &bag,
        "--joint-names",
        PANDA_NAMES,
        "--plan",
        "recorded,pinv",
        "--times",
        "5",
    ]);
    assert_eq!(v["plans"][0]["plan"], "recorded");
    assert_eq!(v["failure_times"].as_array().expect("times").len(), 5);
    let p = f(&v["plans"][0]["p_completion"]);
    assert!((0.0..=1.0).contains(&p));
}

#[test]
fn bad_inputs_are_refused_naming_the_option_and_nothing_is_written() {
    let csv = temp("never.csv");
    let c = csv.to_string_lossy().into_owned();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["--failure-prob", "1,1"], "--failure-prob"),
        (vec!["--failure-prob", "1,-1,1"], "--failure-prob"),
        (vec!["--plan", "fastest"], "--plan"),
        (vec!["--plan", "recorded"], "--plan"),
        (vec!["--times", "0"], "--times"),
        (vec!["--speed-limits-deg", "10,0,10"], "--speed-limits-deg"),
        (vec!["--max-plan-step-deg", "0"], "--max-plan-step-deg"),
        (vec!["--arc", "0,0,0,90"], "give one task"),
        (vec!["--task", "orbit"], "--task"),
    ];
    for (extra, needle) in cases {
        let mut a = LINE.to_vec();
        a.extend(extra.iter().copied());
        a.extend(["--csv", &c]);
        let err = refused(&a);
        assert!(err.contains(needle), "{extra:?}: {err}");
        assert!(!csv.exists(), "{extra:?} wrote the CSV");
    }
    let err = refused(&[
        "survive",
        "--robot",
        "planar3r",
        "--theta-deg",
        "0,45,90",
        "--line",
        "0.9,1.2,0",
        "--samples",
        "11",
    ]);
    assert!(
        err.contains("--line: sample") && err.contains("out of reach"),
        "{err}"
    );
}
