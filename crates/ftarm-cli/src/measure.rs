//! `ftarm measure` and `ftarm measure-jacobian`.

use crate::out::out;
use clap::Args;

use crate::report::MeasureReport;
use ftarm::error::Result;
use ftarm::file::read_limited;
use ftarm::io::matrix_file::parse_matrix;
use ftarm::reference::kinematics::Jacobian;

use crate::args::{print_json, robot_and_theta};
use crate::text::measure_text;

/// Arguments of `ftarm measure`.
#[derive(Debug, Args)]
pub struct MeasureArgs {
    /// A preset (pa10, modified, optimized, panda, iiwa7, …), a robot JSON file or a URDF file.
    #[arg(long)]
    pub robot: String,
    /// The chain of a URDF robot.
    #[command(flatten)]
    pub chain: crate::args::ChainArgs,
    /// The configuration.
    #[command(flatten)]
    pub theta: crate::args::ThetaArgs,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `ftarm measure-jacobian`.
#[derive(Debug, Args)]
pub struct MatrixArgs {
    /// Text file with 6 rows of n numbers (spaces or commas).
    #[arg(long)]
    pub matrix: String,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Runs `ftarm measure`.
pub fn run(a: &MeasureArgs) -> Result<()> {
    let (robot, theta) = robot_and_theta(&a.robot, &a.chain, &a.theta)?;
    emit(&MeasureReport::of_robot(&robot, &theta), a.json)
}

/// Reads and parses the `--matrix` file (at most 1 MiB).
pub fn read_matrix(path: &str) -> Result<Jacobian> {
    let text =
        read_limited(path, "matrix", ftarm::model::spec::MAX_FILE_BYTES).map_err(|e| match e {
            ftarm::error::Error::Io { .. } => {
                ftarm::error::Error::invalid("--matrix", e.to_string())
            }
            other => other,
        })?;
    parse_matrix(&text, path)
}

/// Runs `ftarm measure-jacobian`.
pub fn run_matrix(a: &MatrixArgs) -> Result<()> {
    let j = read_matrix(&a.matrix)?;
    emit(&MeasureReport::of_jacobian(&j), a.json)
}

fn emit(report: &MeasureReport, json: bool) -> Result<()> {
    if json {
        print_json(report)
    } else {
        out!("{}", measure_text(report));
        Ok(())
    }
}
