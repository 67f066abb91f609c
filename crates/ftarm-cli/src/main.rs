//! `ftarm`: the command-line interface to ftarm's fault-tolerance core.

mod args;
mod bench;
mod compare;
mod compare_plot;
mod design_search;
mod export;
mod ftw;
#[cfg(test)]
mod fuzz;
mod manifold;
mod measure;
mod merge;
mod optimize;
mod out;
mod progress;
mod raster;
mod recording;
mod report;
mod selfmotion;
mod sharding;
mod slice;
mod studies;
mod survive;
mod svg;
mod text;
mod theta_list;
mod trajectory;
mod volume;
mod volume_plot;
mod workspace;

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
    #[command(allow_negative_numbers = true)]
    Measure(measure::MeasureArgs),
    /// Measures of a raw 6×n Jacobian read from a file (6 rows of n numbers).
    #[command(allow_negative_numbers = true)]
    MeasureJacobian(measure::MatrixArgs),
    /// Runs the self-motion stepper of eq. 8 to convergence, holding the end-effector pose.
    #[command(allow_negative_numbers = true)]
    Selfmotion(selfmotion::SelfmotionArgs),
    /// Throughput of the fast fault-tolerance kernel, the reference path and the stepper.
    #[command(allow_negative_numbers = true)]
    Bench(bench::BenchArgs),
    /// Multi-start search for the configuration of maximum K and of rho*K + I (§III).
    #[command(allow_negative_numbers = true)]
    Optimize(optimize::OptimizeArgs),
    /// §III: the sigma_ave table over a and d7, and the best K per d7.
    #[command(allow_negative_numbers = true)]
    DesignSearch(design_search::DesignSearchArgs),
    /// §IV.A, Table IV: Monte Carlo reachable and fault-tolerant workspace volumes.
    #[command(allow_negative_numbers = true)]
    Workspace(workspace::WorkspaceArgs),
    /// Figs. 5, 6, 8: reachable and fault-tolerant orientation volume on a grid over a plane.
    #[command(allow_negative_numbers = true)]
    Slice(slice::SliceArgs),
    /// Figs. 5, 6, 8 in 3-D: reachable and fault-tolerant orientation volume on an N^3 grid of the workspace.
    #[command(allow_negative_numbers = true)]
    Volume(volume::VolumeArgs),
    /// §IV.B-C, Figs. 4 and 7: max K along a line through the design point.
    #[command(allow_negative_numbers = true)]
    Trajectory(trajectory::TrajectoryArgs),
    /// The whole self-motion manifold through a configuration: K along it, other components.
    #[command(allow_negative_numbers = true)]
    Manifold(manifold::ManifoldArgs),
    /// Writes a robot as URDF (for ROS, MoveIt, Pinocchio, the Robotics Toolbox) or robot JSON.
    Export(export::ExportArgs),
    /// Arms side by side: K percentiles, worst joints, structural zeros, best K, sigma_ave, reach.
    #[command(allow_negative_numbers = true)]
    Compare(compare::CompareArgs),
    /// The failure-tolerant workspace under artificial joint limits: W(A), FTW(A), per-joint losses; --optimize the limits.
    #[command(allow_negative_numbers = true)]
    Ftw(ftw::FtwArgs),
    /// K, the worst joint and I along a recorded run: a joint trajectory (CSV, JSON) or a ROS 2 bag.
    Recording(recording::RecordingArgs),
    /// Would a task survive one locked joint? Survival maps (failure time × joint) and P(completion) per plan.
    #[command(allow_negative_numbers = true)]
    Survive(Box<survive::SurviveArgs>),
    /// Merges the partial files of a sharded study (--shard I/N --partial FILE) into the single run's outputs.
    Merge(merge::MergeArgs),
}

fn main() -> ExitCode {
    if let Some(message) = ftarm::cpu::unsupported() {
        eprintln!("error: {message}");
        return ExitCode::FAILURE;
    }
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Measure(a) => measure::run(a),
        Command::MeasureJacobian(a) => measure::run_matrix(a),
        Command::Selfmotion(a) => selfmotion::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Optimize(a) => optimize::run(a),
        Command::DesignSearch(a) => design_search::run(a),
        Command::Workspace(a) => workspace::run(a),
        Command::Slice(a) => slice::run(a),
        Command::Volume(a) => volume::run(a),
        Command::Trajectory(a) => trajectory::run(a),
        Command::Export(a) => export::run(a),
        Command::Manifold(a) => manifold::run(a),
        Command::Recording(a) => recording::run(a),
        Command::Merge(a) => merge::run(a),
        Command::Compare(a) => compare::run(a),
        Command::Ftw(a) => ftw::run(a),
        Command::Survive(a) => survive::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // The core names fields (`base`, `allow_outside_limits`); here they are options.
            eprintln!("error: {}", e.spelled(&args::flag));
            ExitCode::from(2)
        }
    }
}
