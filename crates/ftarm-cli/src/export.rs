//! `ftarm export`: any robot (a preset, a robot JSON or a URDF file) written as URDF (for ROS,
//! MoveIt, Pinocchio, Drake or the Robotics Toolbox) or as ftarm's robot JSON.

use crate::out::out;
use ftarm::error::Result;
use ftarm::model::urdf::to_urdf;

use crate::args::ChainArgs;

/// Output format of `ftarm export`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// URDF with one revolute joint per DH row and cylinder visuals.
    Urdf,
    /// ftarm's robot JSON (DH rows in degrees, base and tool frames).
    Json,
}

/// Arguments of `ftarm export`.
#[derive(Debug, clap::Args)]
pub struct ExportArgs {
    /// A preset (pa10, modified, optimized, panda, iiwa7, …), a robot JSON file or a URDF file.
    #[arg(long)]
    pub robot: String,
    /// The chain of a URDF robot.
    #[command(flatten)]
    pub chain: ChainArgs,
    /// What to write.
    #[arg(long, value_enum)]
    pub format: Format,
    /// Write to this file instead of standard output.
    #[arg(long)]
    pub out: Option<String>,
}

/// Runs `ftarm export`.
pub fn run(a: &ExportArgs) -> Result<()> {
    let robot = a.chain.load(&a.robot)?;
    let text = match a.format {
        Format::Urdf => to_urdf(&robot),
        Format::Json => robot.spec().to_json() + "\n",
    };
    match &a.out {
        Some(path) => {
            crate::progress::write_file("--out", path, &text)?;
            eprintln!("wrote {path}");
        }
        None => out!("{text}"),
    }
    Ok(())
}
