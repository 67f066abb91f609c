//! Property-based fuzzing of the CLI's argument parsing and validation, on every command.
//!
//! The argument lists are built from the clap definitions themselves (every option of every
//! subcommand, [`options`]): a case picks a command, gives each of a random subset of its
//! options a value known to be valid ([`good_values`]) and then, in most cases, gives exactly
//! one option a bad value ([`bad_values`]). A case with no bad value must parse and pass the
//! command's validation (the checks its `run` makes before any work, [`validate`]); a case
//! with one bad value must be refused, by clap or by the validation, with a message that names
//! that option (or, for a file, the path). One case in eight is an unstructured vector of
//! real and bogus flags with hostile values, which must not panic and whose refusals must name
//! an argument or a file. The counts are printed and checked: most cases reach validation.
//!
//! `FTARM_FUZZ_CASES` sets the number of cases (default 100 000; the long run uses 10⁶).

use std::collections::BTreeMap;
use std::path::PathBuf;

use clap::{CommandFactory, Parser};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

use crate::progress::check_threads;
use crate::sharding::Outputs;
use crate::svg::check_plot_path;
use crate::{
    Cli, Command, bench, compare, design_search, ftw, manifold, measure, merge, optimize,
    selfmotion,
};
use crate::{slice, trajectory, volume, workspace};

fn cases() -> u32 {
    std::env::var("FTARM_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000)
}

/// One option of a subcommand, as clap defines it.
#[derive(Debug, Clone)]
struct Opt {
    long: String,
    takes_value: bool,
    /// Clap requires it: every case gives it.
    required: bool,
    /// The values of an enum option (empty otherwise).
    possible: Vec<String>,
}

/// Every subcommand with its options (without clap's own `--help` and `--version`).
fn options() -> Vec<(String, Vec<Opt>)> {
    Cli::command()
        .get_subcommands()
        .map(|sub| {
            let opts = sub
                .get_arguments()
                .filter(|a| !matches!(a.get_id().as_str(), "help" | "version"))
                .filter_map(|a| {
                    let takes_value = a.get_action().takes_values();
                    Some(Opt {
                        long: a.get_long()?.to_owned(),
                        takes_value,
                        required: a.is_required_set(),
                        // A switch's "possible values" are clap's true/false: not ours.
                        possible: if takes_value {
                            a.get_possible_values()
                                .iter()
                                .filter(|v| !v.is_hide_set())
                                .map(|v| v.get_name().to_owned())
                                .collect()
                        } else {
                            Vec::new()
                        },
                    })
                })
                .collect();
            (sub.get_name().to_owned(), opts)
        })
        .collect()
}

/// Files the good and bad values point to, written once into a temporary folder.
struct Files {
    dir: PathBuf,
}

impl Files {
    fn new() -> Self {
        let dir = std::env::temp_dir().join(format!("ftarm-fuzz-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let eq5 = "1 0 0 0 0 0 1\n0 1 0 0 0 0 1\n0 0 1 0 0 0 1\n0 0 0 1 0 0 1\n0 0 0 0 1 0 1\n0 0 0 0 0 1 1\n";
        std::fs::write(dir.join("eq5.txt"), eq5).expect("matrix");
        std::fs::write(
            dir.join("five-rows.txt"),
            "1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n",
        )
        .expect("matrix");
        std::fs::write(
            dir.join("thetas.txt"),
            "0 0.4 2.3 5.5 5.4 4.8 2\n0.1 0.2 0.3 0.4 0.5 0.6 0.7\n",
        )
        .expect("configurations");
        std::fs::write(dir.join("thetas-short.txt"), "0 1 2\n").expect("configurations");
        std::fs::write(
            dir.join("run.csv"),
            "t,theta1,theta2,theta3,theta4,theta5,theta6,theta7\n0,0,0,0,0,0,0,0\n0.1,1,1,1,1,1,1,1\n",
        )
        .expect("joint trajectory");
        std::fs::write(
            dir.join("path.csv"),
            "t,x,y,z,qw,qx,qy,qz\n0,0.3,0,0.5,1,0,0,0\n1,0.3,0.1,0.5,1,0,0,0\n",
        )
        .expect("task path");
        std::fs::write(dir.join("broken.json"), "{\"name\": \"x\", \"joints\": [").expect("json");
        std::fs::write(dir.join("arm.urdf"), urdf_arm()).expect("urdf");
        // A real partial file for `merge` (one optimize start, the whole study as one shard).
        std::fs::create_dir_all(dir.join("parts")).expect("parts dir");
        std::fs::create_dir_all(dir.join("empty")).expect("empty dir");
        let part = dir.join("parts").join("optimize.json");
        let args = [
            "ftarm",
            "optimize",
            "--starts",
            "1",
            "--shard",
            "0/1",
            "--partial",
        ];
        let cli = Cli::try_parse_from(args.iter().copied().chain([part.to_str().expect("utf-8")]))
            .expect("partial run arguments");
        let Command::Optimize(a) = &cli.command else {
            unreachable!("parsed as optimize")
        };
        optimize::run(a).expect("the partial file is written");
        Self { dir }
    }

    fn path(&self, name: &str) -> String {
        self.dir.join(name).to_string_lossy().into_owned()
    }
}

/// A 7-joint URDF chain `base` → `l7` of continuous joints (no limits), for `--base`/`--tip`.
fn urdf_arm() -> String {
    let mut s = String::from("<robot name=\"fuzz_arm\">\n<link name=\"base\"/>\n");
    let axes = [
        "0 0 1", "0 1 0", "0 0 1", "0 -1 0", "0 0 1", "0 1 0", "0 0 1",
    ];
    for (i, axis) in axes.iter().enumerate() {
        let parent = if i == 0 {
            "base".to_owned()
        } else {
            format!("l{i}")
        };
        s += &format!(
            "<link name=\"l{}\"/>\n<joint name=\"j{}\" type=\"continuous\">\
             <parent link=\"{parent}\"/><child link=\"l{}\"/>\
             <origin xyz=\"0.05 0 0.3\" rpy=\"0 0 0.2\"/><axis xyz=\"{axis}\"/></joint>\n",
            i + 1,
            i + 1,
            i + 1
        );
    }
    s + "</robot>\n"
}

/// The shipped Table III file, by path (cargo runs the tests in the package folder).
fn asset(name: &str) -> String {
    format!("{}/../../assets/robots/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// Values valid for option `long` in every command that has it, together with any valid
/// values of the other options. `None` for an option this table does not know: the test
/// fails, so a new option cannot go unfuzzed.
fn good_values(opt: &Opt, files: &Files) -> Option<Vec<String>> {
    if !opt.possible.is_empty() {
        return Some(opt.possible.clone());
    }
    let v =
        |xs: &[&str]| -> Option<Vec<String>> { Some(xs.iter().map(|s| (*s).to_owned()).collect()) };
    match opt.long.as_str() {
        "json"
        | "no-timings"
        | "allow-partial"
        | "allow-outside-limits"
        | "no-refine"
        | "optimize" => Some(vec![String::new()]),
        "robot" => Some(vec![
            "pa10".into(),
            "optimized".into(),
            "modified".into(),
            asset("optimized.json"),
        ]),
        "theta-deg" => v(&[
            "0,23,132,316,307,273,114",
            "10,20,30,40,50,60,70",
            "-5,0,5,0,5,0,5",
            "0,-140,150,-60,-170,40,-100",
        ]),
        "seed" => v(&["1", "42"]),
        "threads" => v(&["1", "2"]),
        "configurations" => v(&["10", "100"]),
        "input" => Some(vec![files.path("thetas.txt")]),
        "k-out" => Some(vec![files.path("k.txt")]),
        "gamma" | "threshold" => v(&["0.2", "0"]),
        "min-time" => v(&["0.01", "1"]),
        "configs" => v(&["2", "100"]),
        "a-values" => v(&["1,2,3", "2"]),
        "a" => v(&["2", "1.5"]),
        "d7-max" => v(&["2", "0"]),
        "d7-step" => v(&["0.1", "0.5"]),
        "starts" | "refine" | "ik-starts" | "position-starts" | "positions" => v(&["1", "4"]),
        "confirmations" => v(&["0", "8"]),
        "rho" => v(&["1", "0.5"]),
        "max-steps" => v(&["1", "100"]),
        "lock" => v(&["4", "4,5", "1,7"]),
        "matrix" => Some(vec![files.path("eq5.txt")]),
        "offset" => v(&["0", "0.5", "-0.5"]),
        "resolution" => v(&["2", "8"]),
        "orientations" => v(&["1", "8"]),
        "from" => v(&["-6", "-1"]),
        "to" => v(&["0.5", "3"]),
        "step" => v(&["0.1", "0.25"]),
        "radius" => v(&["1.5", "3"]),
        "csv" | "csv-k" => Some(vec![files.path("out.csv")]),
        "result" => Some(vec![files.path("result.json")]),
        "base" => v(&["base"]),
        "tip" => v(&["l7"]),
        "shard" => v(&["0/1", "1/3"]),
        "partial" => Some(vec![files.path("part.json")]),
        "out" => Some(vec![files.path("out.txt")]),
        "status" => Some(vec![files.path("parts")]),
        "plot" => Some(vec![files.path("plot.svg"), files.path("plot.png")]),
        "length-scale" => v(&["auto", "1", "0.5", "AUTO"]),
        "task" => v(&["position", "pose", "Position"]),
        "limits-deg" => v(&[
            "-10:10,-10:10,-10:10,-10:10,-10:10,-10:10,-10:10",
            "-30:0,0:30,-5:5,20:20,-1:1,-45:45,0:10",
        ]),
        "lock-samples" => v(&["2", "32"]),
        "step-deg" => v(&["8", "2"]),
        "min-step-deg" => v(&["0.5", "1"]),
        "max-evaluations" => v(&["1", "50"]),
        "joint-trajectory" => Some(vec![files.path("run.csv")]),
        "bag" => Some(vec![format!(
            "{}/../../tests/bags/panda_run",
            env!("CARGO_MANIFEST_DIR")
        )]),
        "topic" => v(&["/joint_states"]),
        "joint-names" => v(&["theta1,theta2,theta3,theta4,theta5,theta6,theta7"]),
        "line" => v(&["0.1,0,0", "0,0.05,-0.05"]),
        "arc" => v(&["0,0.1,0,30", "0.05,0,0,-45"]),
        "arc-axis" => v(&["0,0,1", "1,0,0"]),
        "duration" => v(&["1", "2.5"]),
        "samples" => v(&["2", "21"]),
        "path" => Some(vec![files.path("path.csv")]),
        "plan" => v(&["all", "pinv", "pinv,optimal"]),
        "failure-prob" => v(&["1,1,1,1,1,1,1", "0,1,2,3,4,5,6"]),
        "times" => v(&["1", "2"]),
        "speed-limits-deg" => v(&["90,90,90,90,90,90,90"]),
        "gradient-step-deg" => v(&["1", "0.5"]),
        "manifold-points" => v(&["1", "64"]),
        "max-plan-step-deg" => v(&["10", "1"]),
        _ => None,
    }
}

/// Values of `long` that command `cmd` must refuse (clap or its validation); empty for an
/// option whose value is only used after the work (an output file).
fn bad_values(cmd: &str, opt: &Opt, files: &Files) -> Vec<String> {
    let v = |xs: &[&str]| -> Vec<String> { xs.iter().map(|s| (*s).to_owned()).collect() };
    if !opt.possible.is_empty() {
        return v(&["nonsense", ""]);
    }
    if !opt.takes_value {
        return vec![format!("--{}=yes", opt.long)];
    }
    if let Some(bad) = survive_bad_values(&opt.long, files) {
        return bad;
    }
    match (cmd, opt.long.as_str()) {
        (_, "robot") => vec![
            "nonsense".into(),
            "/nonexistent/robot.json".into(),
            files.path("broken.json"),
        ],
        (_, "theta-deg") => v(&[
            "1,2,3",
            "0,0,0,0,0,0,0,0",
            "1,2,3,4,5,6,NaN",
            "a,b,c,d,e,f,g",
            "",
        ]),
        (_, "seed") => v(&["x", "1.5", "99999999999999999999999"]),
        ("bench", "threads") => v(&["0", "2000", "x"]),
        (_, "threads") => v(&["0", "x"]),
        (_, "configurations") => v(&["0", "20000000", "x"]),
        (_, "input") => vec![
            "/nonexistent/thetas.txt".into(),
            files.path("thetas-short.txt"),
        ],
        (_, "gamma" | "threshold" | "offset" | "a" | "d7-max" | "rho" | "radius") => {
            let mut bad: Vec<String> = v(&["NaN", "inf", "x"]);
            match opt.long.as_str() {
                "a" => bad.extend(v(&["0", "101"])),
                "radius" => bad.push("0".into()),
                _ => {}
            }
            if cmd == "workspace" && opt.long == "radius" {
                bad.push("2000".into());
            }
            bad
        }
        (_, "min-time") => v(&["0", "700", "x"]),
        (_, "configs") => v(&["1", "x"]),
        (_, "a-values") => v(&["0", "", "x,1", "101"]),
        // (1e-9 is refused only with a d7-max above 10 µm: not a one-field mistake.)
        (_, "d7-step") => v(&["0", "NaN"]),
        // `manifold --starts 0` is its default: the number of IK starts chosen for the arm.
        ("manifold", "starts") => v(&["x", "-1"]),
        (_, "starts" | "refine" | "ik-starts" | "position-starts" | "positions") => v(&["0", "x"]),
        // Any count is valid (0: every start); only a non-number is refused, by clap.
        (_, "confirmations") => v(&["x", "-1"]),
        ("selfmotion", "max-steps") => v(&["x", "1.5"]),
        (_, "max-steps") => v(&["0", "x"]),
        (_, "lock") => v(&["8", "0", "x", "4,x"]),
        (_, "base" | "tip") => v(&["nolink", ""]),
        (_, "length-scale") => v(&["0", "-1", "NaN", "inf", "x", "", "1e9"]),
        (_, "shard") => v(&["3/3", "x", "0/0", "-1/2"]),
        (_, "status") => vec!["/nonexistent/parts".into(), files.path("empty")],
        (_, "matrix") => vec![
            "/nonexistent/matrix.txt".into(),
            files.path("five-rows.txt"),
        ],
        ("slice", "resolution") => v(&["1", "257", "x"]),
        ("ftw", "resolution") => v(&["1", "129", "x"]),
        (_, "task") => v(&["orbit", "", "planar"]),
        (_, "limits-deg") => v(&[
            "",
            "x",
            "1:2",
            "10:-10,-10:10,-10:10,-10:10,-10:10,-10:10,-10:10",
            "-500:500,-10:10,-10:10,-10:10,-10:10,-10:10,-10:10",
            "-10:10,-10:10,-10:10,-10:10,-10:10,-10:10,NaN:1",
        ]),
        (_, "lock-samples") => v(&["0", "1", "5000", "x"]),
        (_, "step-deg") => v(&["0", "NaN", "400"]),
        (_, "min-step-deg") => v(&["0", "NaN", "x"]),
        (_, "max-evaluations") => v(&["0", "20000", "x"]),
        (_, "joint-trajectory") => vec!["/nonexistent/run.csv".into(), files.path("broken.json")],
        (_, "bag") => vec!["/nonexistent/run.mcap".into(), files.path("five-rows.txt")],
        (_, "joint-names") => v(&[
            "a,b",
            "",
            "theta1,theta1,theta3,theta4,theta5,theta6,theta7",
        ]),
        ("slice", "orientations") => v(&["0", "1025", "x"]),
        ("volume", "resolution") => v(&["1", "65", "x"]),
        ("volume", "orientations") => v(&["0", "1025", "x"]),
        (_, "orientations") => v(&["0", "x"]),
        (_, "from" | "to") => v(&["1e4", "NaN"]),
        (_, "step") => v(&["0", "1e-9", "NaN"]),
        (_, "plot") => vec![
            "/nonexistent/folder/plot.svg".into(),
            files.path("plot.txt"),
        ],
        _ => Vec::new(),
    }
}

/// Bad values of the options only `survive` has.
fn survive_bad_values(long: &str, files: &Files) -> Option<Vec<String>> {
    let v =
        |xs: &[&str]| -> Option<Vec<String>> { Some(xs.iter().map(|s| (*s).to_owned()).collect()) };
    match long {
        "line" => v(&["1,2", "x", "NaN,0,0"]),
        "arc" => v(&["0,0,0", "0,0,0,0", "x,0,0,1"]),
        "duration" => v(&["0", "-1", "NaN"]),
        "samples" => v(&["0", "1", "200000", "x"]),
        "path" => Some(vec![
            "/nonexistent/path.csv".into(),
            files.path("five-rows.txt"),
        ]),
        "plan" => v(&["fastest", "", "pinv,pinv"]),
        "failure-prob" => v(&["1,1", "1,1,1,1,1,1,-1", "0,0,0,0,0,0,0", "x"]),
        "times" => v(&["0", "x"]),
        "speed-limits-deg" => v(&["0,1,1,1,1,1,1", "1,1"]),
        "gradient-step-deg" => v(&["0", "NaN", "90"]),
        "manifold-points" => v(&["0", "5000", "x"]),
        "max-plan-step-deg" => v(&["0", "NaN", "181"]),
        _ => None,
    }
}

/// Options left out when `bad` has the bad value, because they make it irrelevant
/// (`bench --input` replaces `--configurations`).
fn excluded(cmd: &str, bad: &str) -> &'static [&'static str] {
    match (cmd, bad) {
        ("bench", "configurations") => &["input"],
        _ => &[],
    }
}

/// The checks `run` of the parsed command makes before any work, in the same order.
fn validate(command: &Command) -> ftarm::error::Result<()> {
    let outputs = |json: bool, csv: &Option<String>, plot: &Option<String>| Outputs {
        json,
        csv: csv.clone(),
        plot: plot.clone(),
        ..Outputs::default()
    };
    let with_result = |mut o: Outputs, result: &Option<String>| {
        o.result.clone_from(result);
        o
    };
    match command {
        Command::Measure(a) => {
            crate::args::robot_and_theta(&a.robot, &a.chain, &a.theta).map(|_| ())
        }
        Command::MeasureJacobian(a) => measure::read_matrix(&a.matrix).map(|_| ()),
        Command::Selfmotion(a) => selfmotion::prepare(a).map(|_| ()),
        Command::Bench(a) => bench::setup(a).map(|_| ()),
        Command::Optimize(a) => {
            a.chain.load(&a.robot)?;
            optimize::config(a)?;
            a.run.shard.plan(&outputs(a.json, &a.csv, &None))?;
            check_threads(a.run.threads)
        }
        Command::DesignSearch(a) => {
            design_search::configs(a)?;
            check_plot_path(a.plot.as_deref())?;
            if a.run
                .shard
                .plan(&outputs(a.json, &a.csv, &a.plot))?
                .is_some()
                && a.csv_k.is_some()
            {
                return Err(ftarm::error::Error::invalid(
                    "--partial",
                    "give --csv-k to `ftarm merge`",
                ));
            }
            check_threads(a.run.threads)
        }
        Command::Workspace(a) => {
            a.design.load()?;
            workspace::config(a)?;
            check_plot_path(a.plot.as_deref())?;
            let o = with_result(outputs(a.json, &a.csv, &a.plot), &a.result);
            a.run.shard.plan(&o)?;
            check_threads(a.run.threads)
        }
        Command::Slice(a) => {
            a.design.load()?;
            slice::config(a)?;
            check_plot_path(a.plot.as_deref())?;
            let o = with_result(outputs(a.json, &a.csv, &a.plot), &a.result);
            a.run.shard.plan(&o)?;
            check_threads(a.run.threads)
        }
        Command::Volume(a) => {
            a.design.load()?;
            volume::config(a)?;
            check_plot_path(a.plot.as_deref())?;
            let o = with_result(outputs(a.json, &a.csv, &a.plot), &a.result);
            a.run.shard.plan(&o)?;
            check_threads(a.run.threads)
        }
        Command::Trajectory(a) => {
            a.design.load()?;
            trajectory::config(a)?;
            check_plot_path(a.plot.as_deref())?;
            a.run.shard.plan(&outputs(a.json, &a.csv, &a.plot))?;
            check_threads(a.run.threads)
        }
        Command::Manifold(a) => manifold::prepare(a).map(|_| ()),
        Command::Export(a) => a.chain.load(&a.robot).map(|_| ()),
        Command::Compare(a) => compare::prepare(a).map(|_| ()),
        Command::Ftw(a) => ftw::prepare(a).map(|_| ()),
        Command::Recording(a) => crate::recording::prepare(a).map(|_| ()),
        Command::Survive(a) => crate::survive::prepare(a).map(|_| ()),
        Command::Merge(a) => {
            check_plot_path(a.plot.as_deref())?;
            let parts = match &a.status {
                Some(dir) => merge::status_parts(dir, |_| ())?,
                None => ftarm::study::merge::read_parts(&a.parts)?,
            };
            ftarm::study::merge::merge(parts, a.allow_partial || a.status.is_some()).map(|_| ())
        }
    }
}

/// Makes the options that depend on each other agree, leaving the bad option `bad` as it
/// is: `--base`/`--tip` need a URDF robot, `--shard` needs `--partial`, `--partial` refuses
/// the study's outputs (`--json`, `--csv`, `--csv-k`, `--plot`, `--result`), and `merge` needs its
/// partial files unless `--status` is given.
fn agree(command: &str, args: &mut Vec<String>, bad: Option<&str>, files: &Files) {
    let has = |args: &[String], flag: &str| args.iter().any(|a| a == flag);
    let remove = |args: &mut Vec<String>, flag: &str, takes_value: bool| {
        if let Some(i) = args.iter().position(|a| a == flag) {
            args.drain(i..if takes_value { i + 2 } else { i + 1 });
        }
    };
    if (has(args, "--base") || has(args, "--tip")) && bad != Some("--robot") {
        remove(args, "--robot", true);
        args.extend(["--robot".to_owned(), files.path("arm.urdf")]);
    }
    let outputs = [
        ("--json", false),
        ("--csv", true),
        ("--csv-k", true),
        ("--plot", true),
        ("--result", true),
    ];
    let bad_output = outputs.iter().any(|(f, _)| bad == Some(*f));
    if bad_output {
        remove(args, "--shard", true);
        remove(args, "--partial", true);
    }
    if has(args, "--shard") && !has(args, "--partial") {
        args.extend(["--partial".to_owned(), files.path("part.json")]);
    }
    if has(args, "--partial") {
        for (flag, takes_value) in outputs {
            remove(args, flag, takes_value);
        }
    }
    // ftw's default robot is the 3-joint planar3r; the limits fuzzed are of 7-joint arms.
    if command == "ftw" && !has(args, "--robot") {
        args.extend(["--robot".to_owned(), "pa10".to_owned()]);
    }
    if command == "ftw" && has(args, "--partial") && bad != Some("--optimize") {
        remove(args, "--optimize", false);
    }
    // recording reads one input: the fuzzed joint trajectory (7 joints named theta1 … theta7,
    // which every fuzzed robot accepts) unless the bag is the bad value.
    if command == "recording" {
        if bad == Some("--bag") {
            remove(args, "--joint-trajectory", true);
        } else {
            remove(args, "--bag", true);
            if !has(args, "--joint-trajectory") {
                args.extend(["--joint-trajectory".to_owned(), files.path("run.csv")]);
            }
        }
    }
    // survive follows one task: the bad one if a task option is bad, else the first given
    // (a line if none); a recorded task starts where it was recorded (no --theta-deg), and
    // the fuzzed robots do not match the bag's joint names unless the bag is the bad value.
    if command == "survive" {
        let sources = ["--line", "--arc", "--path", "--joint-trajectory", "--bag"];
        let mut keep = sources
            .into_iter()
            .find(|s| bad == Some(*s))
            .or((bad == Some("--joint-names")).then_some("--joint-trajectory"))
            .or_else(|| sources.into_iter().find(|s| has(args, s) && *s != "--bag"));
        let recorded = |k: Option<&str>| matches!(k, Some("--joint-trajectory" | "--bag"));
        if recorded(keep) && bad == Some("--theta-deg") {
            keep = None;
        }
        for s in sources {
            if Some(s) != keep {
                remove(args, s, true);
            }
        }
        match keep {
            None => args.extend(["--line".to_owned(), "0.1,0,0".to_owned()]),
            Some(k) if recorded(Some(k)) => {
                remove(args, "--theta-deg", true);
                if !has(args, k) {
                    args.extend([k.to_owned(), files.path("run.csv")]);
                }
            }
            Some(_) => {}
        }
    }
    if command == "merge" && !has(args, "--status") {
        args.push(files.path("parts/optimize.json"));
    }
}

/// An option with its good and its bad values.
type OptValues = (Opt, Vec<String>, Vec<String>);

/// A structured case: the command, its options with good values (`(flag, value)`, value
/// `None` for a switch) and at most one option with a bad value.
#[derive(Debug, Clone)]
struct Case {
    command: String,
    args: Vec<String>,
    /// The option given a bad value, and the value.
    bad: Option<(String, String)>,
}

fn structured<'a>(
    table: &'a [(String, Vec<OptValues>)],
    files: &'a Files,
) -> impl Strategy<Value = Case> + 'a {
    (0..table.len(), any::<u64>(), 0u8..4).prop_map(move |(c, bits, mode)| {
        let (command, opts) = &table[c];
        let mut state = bits | 1;
        let mut next = |n: usize| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % n.max(1) as u64) as usize
        };
        let badable: Vec<usize> = (0..opts.len()).filter(|&i| !opts[i].2.is_empty()).collect();
        // Three cases in four get one bad value.
        let bad_index = (mode != 0 && !badable.is_empty()).then(|| badable[next(badable.len())]);
        let mut args = vec!["ftarm".to_owned(), command.clone()];
        let mut bad = None;
        let bad_long = bad_index.map(|i| opts[i].0.long.as_str());
        for (i, (opt, good, bads)) in opts.iter().enumerate() {
            let flag = format!("--{}", opt.long);
            if bad_long.is_some_and(|b| excluded(command, b).contains(&opt.long.as_str())) {
                continue;
            }
            if Some(i) == bad_index {
                let value = bads[next(bads.len())].clone();
                if opt.takes_value {
                    args.push(flag.clone());
                    args.push(value.clone());
                } else {
                    args.push(value.clone());
                }
                bad = Some((flag, value));
            } else if opt.required || next(2) == 0 {
                if opt.takes_value {
                    args.push(flag);
                    args.push(good[next(good.len())].clone());
                } else {
                    args.push(flag);
                }
            }
        }
        agree(
            command,
            &mut args,
            bad.as_ref().map(|(f, _): &(String, String)| f.as_str()),
            files,
        );
        Case {
            command: command.clone(),
            args,
            bad,
        }
    })
}

/// Whether `msg` names the bad option `flag` (or, for a file, its path `value`).
fn names(msg: &str, flag: &str, value: &str) -> bool {
    let flag_name = flag.split('=').next().unwrap_or(flag);
    msg.contains(flag_name) || (value.len() > 3 && value.contains('/') && msg.contains(value))
}

/// Counts of one command's cases.
#[derive(Debug, Default, Clone, Copy)]
struct Counts {
    cases: usize,
    accepted: usize,
    refused_by_clap: usize,
    reached_validation: usize,
    refused_by_validation: usize,
}

#[test]
fn every_command_validates_good_arguments_and_names_the_one_bad_one() {
    let files = Files::new();
    let table: Vec<(String, Vec<OptValues>)> = options()
        .into_iter()
        .map(|(cmd, opts)| {
            let entries = opts
                .into_iter()
                .map(|o| {
                    let mut good = good_values(&o, &files)
                        .unwrap_or_else(|| panic!("no good values for {cmd} --{}", o.long));
                    // Both parts, so that every option of design-search is checked.
                    if cmd == "design-search" && o.long == "part" {
                        good = vec!["both".to_owned()];
                    }
                    let bad = bad_values(&cmd, &o, &files);
                    (o, good, bad)
                })
                .collect();
            (cmd, entries)
        })
        .collect();
    assert_eq!(table.len(), 17, "every command is fuzzed");
    let counts = std::cell::RefCell::new(BTreeMap::<String, Counts>::new());
    let mut runner = TestRunner::new(Config {
        cases: cases() * 7 / 8,
        failure_persistence: None,
        ..Config::default()
    });
    runner
        .run(&structured(&table, &files), |case| {
            let mut counts = counts.borrow_mut();
            let c = counts.entry(case.command.clone()).or_default();
            c.cases += 1;
            let result = match Cli::try_parse_from(&case.args) {
                Err(e) => {
                    c.refused_by_clap += 1;
                    let msg = e.to_string();
                    let Some((flag, value)) = &case.bad else {
                        return Err(TestCaseError::fail(format!(
                            "good arguments refused by clap: {:?}: {msg}",
                            case.args
                        )));
                    };
                    prop_assert!(
                        names(&msg, flag, value),
                        "clap's refusal of {flag} {value:?} does not name it: {msg}"
                    );
                    return Ok(());
                }
                Ok(cli) => {
                    c.reached_validation += 1;
                    validate(&cli.command)
                }
            };
            match (&case.bad, result) {
                (None, Ok(())) => c.accepted += 1,
                (None, Err(e)) => {
                    return Err(TestCaseError::fail(format!(
                        "good arguments refused: {:?}: {e}",
                        case.args
                    )));
                }
                (Some((flag, value)), Ok(())) => {
                    return Err(TestCaseError::fail(format!(
                        "{flag} {value:?} accepted: {:?}",
                        case.args
                    )));
                }
                (Some((flag, value)), Err(e)) => {
                    c.refused_by_validation += 1;
                    let msg = e.spelled(&crate::args::flag).to_string();
                    prop_assert!(
                        names(&msg, flag, value),
                        "the refusal of {flag} {value:?} does not name it: {msg}"
                    );
                }
            }
            Ok(())
        })
        .expect("good arguments pass, the one bad one is named");
    let counts = counts.into_inner();
    let total: Counts = counts.values().fold(Counts::default(), |a, c| Counts {
        cases: a.cases + c.cases,
        accepted: a.accepted + c.accepted,
        refused_by_clap: a.refused_by_clap + c.refused_by_clap,
        reached_validation: a.reached_validation + c.reached_validation,
        refused_by_validation: a.refused_by_validation + c.refused_by_validation,
    });
    for (cmd, c) in &counts {
        eprintln!("{cmd}: {c:?}");
        assert!(
            c.accepted > 0 && c.refused_by_validation > 0,
            "{cmd}: every command has accepted cases and validation refusals: {c:?}"
        );
    }
    eprintln!("all: {total:?}");
    assert_eq!(counts.len(), 17);
    assert!(
        total.reached_validation * 2 > total.cases,
        "most cases reach validation: {total:?}"
    );
}

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("pa10".to_owned()),
        Just("optimized".to_owned()),
        Just("0,23,132,316,307,273,114".to_owned()),
        Just("1,2,3".to_owned()),
        Just("NaN".to_owned()),
        Just("-inf".to_owned()),
        Just("1e309".to_owned()),
        Just("4,5".to_owned()),
        Just("0".to_owned()),
        Just("99".to_owned()),
        Just(String::new()),
        Just("/nonexistent/file.json".to_owned()),
        prop::collection::vec(-1e4f64..1e4, 0..10).prop_map(|v| v
            .iter()
            .map(f64::to_string)
            .collect::<Vec<_>>()
            .join(",")),
        "[ -~]{0,24}",
        any::<String>(),
    ]
}

/// Unstructured vectors: any subcommand, real flags of any command and bogus ones, hostile
/// values. No panic; a refusal after parsing names an argument or one of the values (a file).
#[test]
fn unstructured_argument_vectors_never_panic() {
    let subs: Vec<String> = options()
        .into_iter()
        .map(|(c, _)| c)
        .chain(["nonsense".to_owned()])
        .collect();
    let mut flags: Vec<String> = options()
        .into_iter()
        .flat_map(|(_, o)| o.into_iter().map(|o| format!("--{}", o.long)))
        .collect();
    flags.sort();
    flags.dedup();
    flags.extend(["--help", "--bogus", "-x"].map(str::to_owned));
    let strategy = (
        prop::sample::select(subs),
        prop::collection::vec((prop::sample::select(flags), value()), 0..6),
    );
    let mut runner = TestRunner::new(Config {
        cases: (cases() / 8).max(1),
        failure_persistence: None,
        ..Config::default()
    });
    let validated = std::cell::Cell::new(0usize);
    runner
        .run(&strategy, |(sub, pairs)| {
            let mut args = vec!["ftarm".to_owned(), sub];
            for (f, x) in &pairs {
                args.push(f.clone());
                args.push(x.clone());
            }
            let Ok(cli) = Cli::try_parse_from(&args) else {
                return Ok(());
            };
            // Keep the unstructured run cheap: no benchmark set-up of a million configurations.
            if matches!(&cli.command, Command::Bench(a) if a.configurations > 10_000) {
                return Ok(());
            }
            validated.set(validated.get() + 1);
            if let Err(e) = validate(&cli.command) {
                let msg = e.spelled(&crate::args::flag).to_string();
                // An option, or a file: "PATH: …" or "… 'PATH' …" (merge's positional PART).
                let named = msg.starts_with("--")
                    || msg.starts_with("PART:")
                    || pairs.iter().any(|(_, x)| {
                        !x.is_empty()
                            && (msg.starts_with(&format!("{x}:"))
                                || msg.contains(&format!("'{x}'")))
                    });
                prop_assert!(named, "rejection does not name its argument: {msg}");
            }
            Ok(())
        })
        .expect("no panics, every rejection named");
    let validated = validated.get();
    eprintln!(
        "unstructured: {validated} of {} cases reached validation",
        (cases() / 8).max(1)
    );
}

#[test]
fn clap_definition_is_consistent() {
    Cli::command().debug_assert();
}
