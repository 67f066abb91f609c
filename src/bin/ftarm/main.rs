//! `ftarm`: the command-line interface to ftarm's fault-tolerance core.

mod args;
mod bench;
#[cfg(test)]
mod fuzz;
mod measure;
mod selfmotion;
mod text;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Kinematic fault tolerance of redundant robot arms (Ben-Gharbia, Maciejewski, Roberts, ICRA 2015).
#[derive(Debug, Parser)]
#[command(name = "ftarm", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Measures of a robot at one configuration: J, σ, fσm, K, F, I, σave, eq. 4 bound, ∇K, ∇I, pose.
    Measure(measure::MeasureArgs),
    /// Measures of a raw 6×n Jacobian read from a file (6 rows of n numbers).
    MeasureJacobian(measure::MatrixArgs),
    /// Runs the self-motion stepper of eq. 8 to convergence, holding the end-effector pose.
    Selfmotion(selfmotion::SelfmotionArgs),
    /// Throughput of the fast fault-tolerance kernel, the reference path and the stepper.
    Bench(bench::BenchArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Measure(a) => measure::run(a),
        Command::MeasureJacobian(a) => measure::run_matrix(a),
        Command::Selfmotion(a) => selfmotion::run(a),
        Command::Bench(a) => bench::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
