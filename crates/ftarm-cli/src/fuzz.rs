//! Property-based fuzzing of the CLI's argument parsing and validation: random argument
//! vectors drawn from the real flags, plausible and hostile values. Parsing and validation
//! must never panic, and every rejection must name the argument it rejects.
//!
//! `FTARM_FUZZ_CASES` sets the number of cases (default 100 000; the long run uses 10⁶).

use clap::Parser;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

use crate::{Cli, Command, measure, selfmotion};

fn cases() -> u32 {
    std::env::var("FTARM_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000)
}

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("pa10".to_owned()),
        Just("optimized".to_owned()),
        Just("modified".to_owned()),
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
        Just("assets/robots/pa10.json".to_owned()),
        prop::collection::vec(-1e4f64..1e4, 0..10).prop_map(|v| v
            .iter()
            .map(f64::to_string)
            .collect::<Vec<_>>()
            .join(",")),
        "[ -~]{0,24}",
        any::<String>(),
    ]
}

fn flag() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("--robot"),
        Just("--theta-deg"),
        Just("--rho"),
        Just("--max-steps"),
        Just("--lock"),
        Just("--json"),
        Just("--matrix"),
        Just("--help"),
        Just("--bogus"),
        Just("-x"),
    ]
    .prop_map(str::to_owned)
}

fn argv() -> impl Strategy<Value = Vec<String>> {
    let sub = prop_oneof![
        Just("measure"),
        Just("selfmotion"),
        Just("measure-jacobian"),
        Just("nonsense"),
    ];
    (sub, prop::collection::vec((flag(), value()), 0..6)).prop_map(|(s, pairs)| {
        let mut v = vec!["ftarm".to_owned(), s.to_owned()];
        for (f, x) in pairs {
            v.push(f);
            v.push(x);
        }
        v
    })
}

#[test]
fn argument_parsing_and_validation_never_panic() {
    let mut runner = TestRunner::new(Config {
        cases: cases(),
        failure_persistence: None,
        ..Config::default()
    });
    runner
        .run(&argv(), |args| {
            let Ok(cli) = Cli::try_parse_from(&args) else {
                return Ok(());
            };
            let result = match &cli.command {
                Command::Measure(a) => ftarm_args_check(&a.robot, a.theta_deg.as_deref()),
                Command::Selfmotion(a) => selfmotion::prepare(a).map(|_| ()),
                Command::MeasureJacobian(a) => measure::read_matrix(&a.matrix).map(|_| ()),
                _ => Ok(()),
            };
            if let Err(e) = result {
                let msg = e.to_string();
                prop_assert!(
                    msg.starts_with("--") || msg.contains("cannot read") || msg.contains(".json"),
                    "rejection does not name its argument: {msg}"
                );
            }
            Ok(())
        })
        .expect("no panics, every rejection named");
}

fn ftarm_args_check(robot: &str, theta: Option<&str>) -> ftarm::error::Result<()> {
    crate::args::robot_and_theta(robot, &crate::args::ChainArgs::default(), theta).map(|_| ())
}

#[test]
fn clap_definition_is_consistent() {
    use clap::CommandFactory;
    Cli::command().debug_assert();
}
