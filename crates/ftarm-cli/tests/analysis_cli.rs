//! The analysis commands of the CLI: bad input exits 2 naming the argument, `--json` is
//! deterministic and reports exactly the core's results.

use ftarm::analysis::Control;
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;

fn robot(name: &str) -> Robot {
    preset(name).expect("preset")
}

fn ftarm_cli(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(args)
        .output()
        .expect("run ftarm")
}

#[test]
fn cli_rejects_bad_input_with_exit_code_2_naming_the_argument() {
    for (args, name) in [
        (&["workspace", "--positions", "0"][..], "--positions"),
        (&["trajectory", "--step", "0"][..], "--step"),
        (&["trajectory", "--plot", "fig.gif"][..], "--plot"),
        (&["optimize", "--starts", "0"][..], "--starts"),
        (&["design-search", "--a-values", "1,-2"][..], "--a-values"),
        (
            &["optimize", "--threads", "0", "--starts", "2"][..],
            "--threads",
        ),
        (
            &[
                "trajectory",
                "--from",
                "0",
                "--to",
                "0",
                "--csv",
                "/nonexistent/t.csv",
            ][..],
            "--csv: cannot write '/nonexistent/t.csv'",
        ),
    ] {
        let out = ftarm_cli(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(name), "{args:?}: {err}");
    }
}

#[test]
fn cli_optimize_json_is_deterministic() {
    let args = [
        "optimize",
        "--starts",
        "3",
        "--max-steps",
        "50",
        "--refine",
        "1",
        "--json",
        "--seed",
        "4",
    ];
    let a = ftarm_cli(&args);
    assert_eq!(a.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&a.stdout).expect("json");
    assert!(
        v["refined_best_k"]["k"].as_f64().expect("k")
            >= v["stepper_best_k"]["k"].as_f64().expect("k")
    );
    let b = ftarm_cli(&args);
    let w: serde_json::Value = serde_json::from_slice(&b.stdout).expect("json");
    assert_eq!(v["refined_best_k"], w["refined_best_k"]);
}

#[test]
fn cli_slice_reports_the_core_slice() {
    use ftarm::analysis::slice::{Plane, SliceConfig, SliceQuantity, slice};
    let out = ftarm_cli(&[
        "slice",
        "--plane",
        "xy",
        "--resolution",
        "6",
        "--orientations",
        "2",
        "--ik-starts",
        "2",
        "--seed",
        "11",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    let r = robot("optimized");
    let cfg = SliceConfig {
        plane: Plane::Xy,
        resolution: 6,
        orientations: 2,
        ik_starts: 2,
        seed: 11,
        ..SliceConfig::default()
    };
    let core = slice(&r, r.home(), &cfg, Control::silent()).expect("slice");
    assert_eq!(v["cells_inside"], 32);
    for (key, q) in [
        ("mean_reach_pct", SliceQuantity::Reachable),
        ("mean_ft_global_pct", SliceQuantity::FaultTolerantGlobal),
        ("mean_ft_local_pct", SliceQuantity::FaultTolerantLocal),
    ] {
        let got = v[key].as_f64().expect(key);
        assert!((got - core.mean(q).0).abs() < 1e-12, "{key}: {got}");
    }
    let bad = ftarm_cli(&["slice", "--resolution", "1"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--resolution"));
}

/// `ftarm args` exits 2 with exactly the error of the core's `check`, its field named like
/// the option (`ik_starts` → `--ik-starts`).
fn refuses_like_the_core(args: &[&str], check: ftarm::error::Result<()>) {
    let expected = match check.expect_err("the core refuses it") {
        ftarm::error::Error::Invalid { what, why } => {
            format!("error: --{}: {why}", what.replace('_', "-"))
        }
        other => panic!("not a field error: {other}"),
    };
    let out = ftarm_cli(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim_end(), expected, "{args:?}");
    assert!(out.stdout.is_empty(), "{args:?}");
}

#[test]
fn cli_workspace_and_slice_refuse_what_their_checks_refuse() {
    use ftarm::analysis::slice::SliceConfig;
    use ftarm::analysis::workspace::WorkspaceConfig;
    let w = WorkspaceConfig::default;
    let s = SliceConfig::default;
    refuses_like_the_core(
        &["workspace", "--positions", "0"],
        WorkspaceConfig {
            positions: 0,
            ..w()
        }
        .check(),
    );
    refuses_like_the_core(
        &["workspace", "--position-starts", "0"],
        WorkspaceConfig {
            position_starts: 0,
            ..w()
        }
        .check(),
    );
    refuses_like_the_core(
        &["workspace", "--threshold=-0.5"],
        WorkspaceConfig {
            threshold: -0.5,
            ..w()
        }
        .check(),
    );
    refuses_like_the_core(
        &["workspace", "--radius", "2000"],
        WorkspaceConfig {
            radius: Some(2000.0),
            ..w()
        }
        .check(),
    );
    refuses_like_the_core(
        &["slice", "--orientations", "0"],
        SliceConfig {
            orientations: 0,
            ..s()
        }
        .check(),
    );
    refuses_like_the_core(
        &["slice", "--resolution", "300"],
        SliceConfig {
            resolution: 300,
            ..s()
        }
        .check(),
    );
    refuses_like_the_core(
        &["slice", "--ik-starts", "0"],
        SliceConfig {
            ik_starts: 0,
            ..s()
        }
        .check(),
    );
}

#[test]
fn cli_trajectory_and_optimize_refuse_what_their_checks_refuse() {
    use ftarm::analysis::optimize::OptimizeConfig;
    use ftarm::analysis::trajectory::TrajectoryConfig;
    let t = TrajectoryConfig::default;
    let o = OptimizeConfig::default;
    refuses_like_the_core(
        &["trajectory", "--step", "0"],
        TrajectoryConfig { step: 0.0, ..t() }.check(),
    );
    refuses_like_the_core(
        &["trajectory", "--from", "1", "--to", "0"],
        TrajectoryConfig {
            from: 1.0,
            to: 0.0,
            ..t()
        }
        .check(),
    );
    refuses_like_the_core(
        &["trajectory", "--starts", "0"],
        TrajectoryConfig { starts: 0, ..t() }.check(),
    );
    refuses_like_the_core(
        &["optimize", "--starts", "0"],
        OptimizeConfig { starts: 0, ..o() }.check(),
    );
    refuses_like_the_core(
        &["optimize", "--max-steps", "0"],
        OptimizeConfig {
            max_steps: 0,
            ..o()
        }
        .check(),
    );
    refuses_like_the_core(
        &["optimize", "--refine", "0"],
        OptimizeConfig { refine: 0, ..o() }.check(),
    );
    refuses_like_the_core(
        &["optimize", "--rho=-1"],
        OptimizeConfig { rho: -1.0, ..o() }.check(),
    );
}

#[test]
fn cli_design_search_refuses_what_its_checks_refuse() {
    use ftarm::analysis::design_search::{BestKConfig, SigmaAveConfig};
    use ftarm::analysis::optimize::OptimizeConfig;
    let k = BestKConfig::default;
    refuses_like_the_core(
        &["design-search", "--a-values", "1,200"],
        SigmaAveConfig {
            a_values: vec![1.0, 200.0],
            ..SigmaAveConfig::default()
        }
        .check(),
    );
    refuses_like_the_core(
        &["design-search", "--configs", "1"],
        SigmaAveConfig {
            configs: 1,
            ..SigmaAveConfig::default()
        }
        .check(),
    );
    refuses_like_the_core(
        &["design-search", "--part", "k", "--a", "0"],
        BestKConfig { a: 0.0, ..k() }.check(),
    );
    refuses_like_the_core(
        &["design-search", "--part", "k", "--d7-step", "0.0001"],
        BestKConfig {
            d7_step: 0.0001,
            ..k()
        }
        .check(),
    );
    refuses_like_the_core(
        &["design-search", "--part", "k", "--max-steps", "0"],
        BestKConfig {
            optimize: OptimizeConfig {
                max_steps: 0,
                ..k().optimize
            },
            ..k()
        }
        .check(),
    );
}

#[test]
fn manifold_json_has_the_loop_and_the_steppers_end() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(["manifold", "--robot", "optimized", "--json"])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let c = &v["components"][0];
    assert_eq!(c["closed"], true);
    assert!(c["points"].as_u64().expect("points") > 50);
    let k_max = c["k_max"].as_f64().expect("k_max");
    assert!(k_max >= 0.366_752 && c["length"].as_f64().expect("length") > 1.0);
    assert_eq!(c["theta_deg_at_k_max"].as_array().map(Vec::len), Some(7));
    let stepper = v["stepper"]["k"].as_f64().expect("stepper k");
    assert!(k_max >= stepper - 1e-7, "{k_max} vs {stepper}");
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(["manifold", "--robot", "optimized", "--step", "2"])
        .output()
        .expect("runs");
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--step"));
}
