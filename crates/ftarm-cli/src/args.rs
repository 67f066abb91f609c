//! Shared argument handling: robots by preset or file, angle lists, finite numbers, the
//! core's field names as option names.

use crate::out::outln;
use crate::theta_list::parse_list;
use ftarm::error::{Error, Result};
use ftarm::io::robot_file::load_robot_with;
use ftarm::model::joint_angles::OutsideLimits;
use ftarm::model::length_scale::LengthScale;
use ftarm::model::robot::Robot;
use ftarm::model::urdf::ChainChoice;

/// The option that sets the length scale.
pub const LENGTH_SCALE: &str = "--length-scale";

/// `csv` behind a first comment line naming the length scale its K values use
/// (`# length scale L = … m`; CSV readers skip it with `comment = '#'`).
pub fn csv_with_length_scale(robot: &Robot, csv: &str) -> String {
    format!("# length scale L = {} m\n{csv}", robot.length_scale())
}

/// The line every text output that prints K gives: which L its numbers use.
pub fn length_scale_line(robot: &Robot) -> String {
    format!(
        "length scale L = {} m (K, sigma in units of L)",
        robot.length_scale()
    )
}

/// A clap value parser for finite f64 (clap's own accepts `NaN` and `inf`).
pub fn finite_f64(s: &str) -> Result<f64, String> {
    let x: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("'{s}' is not finite"))
    }
}

/// Which chain of a URDF `--robot` to use (`--base`, `--tip`).
#[derive(Debug, Clone, Default, clap::Args)]
pub struct ChainArgs {
    /// URDF only: the chain's base link (default: the root link).
    #[arg(long)]
    pub base: Option<String>,
    /// URDF only: the chain's tip link (default: the end of the longest chain of revolute joints).
    #[arg(long)]
    pub tip: Option<String>,
    /// Length scale L: the linear rows of J are divided by L, so K, sigma and I are unit-free.
    /// `auto` (the arm's reach-like length, docs/compare.md) or metres; default: the robot
    /// file's `length_scale`, else 1 m (the paper's numbers).
    #[arg(long, value_name = "auto|METRES", allow_hyphen_values = true)]
    pub length_scale: Option<String>,
}

impl ChainArgs {
    /// The robot `--robot` names (a preset, a robot JSON file or a URDF file) with this chain
    /// and, when `--length-scale` is given, that length scale.
    pub fn load(&self, robot: &str) -> Result<Robot> {
        let robot = load_robot_with(
            robot,
            &ChainChoice {
                base: self.base.clone(),
                tip: self.tip.clone(),
            },
        )?;
        match &self.length_scale {
            Some(text) => LengthScale::parse(text, LENGTH_SCALE)?.apply(&robot, LENGTH_SCALE),
            None => Ok(robot),
        }
    }
}

/// The robot named by `--robot` (and `--base`/`--tip`) and the configuration of `--theta-deg`
/// (rad); the robot's home configuration when `--theta-deg` is absent.
/// Angles past ±360° are reduced modulo 360° and an angle outside its joint's limits is
/// refused unless `--allow-outside-limits` ([`ftarm::model::joint_angles`]).
pub fn robot_and_theta(
    robot: &str,
    chain: &ChainArgs,
    theta: &ThetaArgs,
) -> Result<(Robot, Vec<f64>)> {
    let robot = chain.load(robot)?;
    let theta = match &theta.theta_deg {
        Some(text) => {
            let deg = parse_list(text, "--theta-deg")?;
            let outside = if theta.allow_outside_limits {
                OutsideLimits::Allow
            } else {
                OutsideLimits::Refuse
            };
            robot.admit_theta_deg(&deg, "theta_deg", outside)?
        }
        None => robot.home().to_vec(),
    };
    Ok((robot, theta))
}

/// `--theta-deg` and `--allow-outside-limits`.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct ThetaArgs {
    /// Joint angles in degrees, "t1,...,tn" (default: the robot's home configuration); angles
    /// past ±360° are reduced modulo 360°.
    #[arg(long, allow_hyphen_values = true)]
    pub theta_deg: Option<String>,
    /// Accept --theta-deg outside the robot's joint limits (refused by default).
    #[arg(long)]
    pub allow_outside_limits: bool,
}

/// The robot and design configuration of an analysis (`--robot`, `--theta-deg`).
#[derive(Debug, Clone, clap::Args)]
pub struct DesignArgs {
    /// A preset (pa10, modified, optimized, panda, iiwa7, …), a robot JSON file or a URDF file.
    #[arg(long, default_value = "optimized")]
    pub robot: String,
    /// The chain of a URDF robot.
    #[command(flatten)]
    pub chain: ChainArgs,
    /// Design configuration in degrees (default: the robot's home, eq. 18 for "optimized").
    #[command(flatten)]
    pub theta: ThetaArgs,
}

impl DesignArgs {
    /// The robot and the design configuration (rad), see [`robot_and_theta`].
    pub fn load(&self) -> Result<(Robot, Vec<f64>)> {
        robot_and_theta(&self.robot, &self.chain, &self.theta)
    }
}

/// The CLI's spelling of a core field: `allow_outside_limits` is `--allow-outside-limits`.
pub fn flag(field: &str) -> String {
    format!("--{}", field.replace('_', "-"))
}

/// An error of a core config's `check` named like the CLI option: the field `ik_starts`
/// becomes `--ik-starts`. Other errors, and names that are not field names, pass unchanged.
pub fn flag_named(e: Error) -> Error {
    match e {
        Error::Invalid { what, why }
            if !what.is_empty()
                && what
                    .bytes()
                    .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'_') =>
        {
            Error::Invalid {
                what: flag(&what),
                why,
            }
        }
        other => other,
    }
}

/// Pretty JSON on stdout.
pub fn print_json(value: &impl serde::Serialize) -> Result<()> {
    let text = serde_json::to_string_pretty(value)
        .map_err(|e| Error::invalid("--json", format!("cannot encode the result: {e}")))?;
    outln!("{text}");
    Ok(())
}

/// Options every sampling analysis shares: its seed and its worker threads.
#[derive(Debug, Clone, clap::Args)]
pub struct RunOptions {
    /// Seed of the random samples (results do not depend on --threads).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Sharding: do shard I of N of the work (0 ≤ I < N), see `crate::sharding`.
    #[command(flatten)]
    pub shard: crate::sharding::ShardArgs,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_names_become_option_names() {
        let named = |what: &str| match flag_named(Error::invalid(what, "why")) {
            Error::Invalid { what, .. } => what,
            Error::Field { .. } | Error::Io { .. } => unreachable!(),
        };
        assert_eq!(named("orientations"), "--orientations");
        assert_eq!(named("ik_starts"), "--ik-starts");
        assert_eq!(named("d7_step"), "--d7-step");
        assert_eq!(named("design configuration"), "design configuration");
        assert_eq!(named("--robot"), "--robot");
        assert_eq!(named(""), "");
    }

    #[test]
    fn a_core_field_and_the_fields_its_message_names_are_spelled_as_options() {
        let e = Error::field_words(
            ftarm::error::Words::field("theta_deg").then("[2]"),
            ftarm::error::Words::text("outside (")
                .then_field("allow_outside_limits")
                .then(")"),
        );
        assert_eq!(
            e.spelled(&flag).to_string(),
            "--theta-deg[2]: outside (--allow-outside-limits)"
        );
    }
}
