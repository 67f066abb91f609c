//! `ftarm selfmotion`: the eq. 8 stepper run to convergence.

use crate::out::outln;
use clap::Args;
use serde::Serialize;

use crate::report::MeasureReport;
use crate::theta_list::parse_joints;
use ftarm::error::Result;
use ftarm::stepper::{Stepper, StepperConfig};

use crate::args::{finite_f64, print_json, robot_and_theta};

/// Arguments of `ftarm selfmotion`.
#[derive(Debug, Args)]
pub struct SelfmotionArgs {
    /// A preset (pa10, modified, optimized, panda, iiwa7, …), a robot JSON file or a URDF file.
    #[arg(long)]
    pub robot: String,
    /// The chain of a URDF robot.
    #[command(flatten)]
    pub chain: crate::args::ChainArgs,
    /// The configuration.
    #[command(flatten)]
    pub theta: crate::args::ThetaArgs,
    /// Weight ρ of K against I in ρK + I (eq. 8).
    #[arg(long, default_value = "1", value_parser = finite_f64)]
    pub rho: f64,
    /// Most steps to take.
    #[arg(long, default_value_t = 100_000)]
    pub max_steps: usize,
    /// Joints held fixed, 1-based: "4,5".
    #[arg(long)]
    pub lock: Option<String>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Serialize)]
struct PoseDrift {
    position_m: f64,
    orientation_rad: f64,
}

#[derive(Debug, Serialize)]
struct SelfmotionReport {
    start: MeasureReport,
    #[serde(rename = "final")]
    end: MeasureReport,
    steps: usize,
    converged: bool,
    finish: String,
    rho: f64,
    locked_joints: Vec<usize>,
    max_pose_error: PoseDrift,
}

/// Validates the arguments and builds the stepper with its locked joints (0-based).
pub fn prepare(a: &SelfmotionArgs) -> Result<(Stepper, Vec<usize>)> {
    let (robot, theta) = robot_and_theta(&a.robot, &a.chain, &a.theta)?;
    let locked = match &a.lock {
        Some(text) => parse_joints(text, robot.dof(), "--lock")?,
        None => Vec::new(),
    };
    let config = StepperConfig {
        rho: a.rho,
        ..StepperConfig::default()
    };
    let stepper = Stepper::new(robot, theta, &locked, config).map_err(crate::args::flag_named)?;
    Ok((stepper, locked))
}

/// Runs `ftarm selfmotion`.
pub fn run(a: &SelfmotionArgs) -> Result<()> {
    let (mut stepper, locked) = prepare(a)?;
    let start = MeasureReport::of_robot(stepper.robot(), stepper.theta());
    let summary = stepper.run(a.max_steps, |_| false);
    let end = MeasureReport::of_robot(stepper.robot(), stepper.theta());
    let (ep, eo) = stepper.max_pose_error();
    let finish = summary.finish.map_or_else(
        || format!("stopped after the step limit of {}", a.max_steps),
        |f| f.message().to_owned(),
    );
    let report = SelfmotionReport {
        start,
        end,
        steps: summary.steps,
        converged: summary.finish.is_some_and(|f| f.is_converged()),
        finish,
        rho: a.rho,
        locked_joints: locked.iter().map(|l| l + 1).collect(),
        max_pose_error: PoseDrift {
            position_m: ep,
            orientation_rad: eo,
        },
    };
    if a.json {
        return print_json(&report);
    }
    let fmt = |t: &[f64]| {
        t.iter()
            .map(|x| format!("{x:.3}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let (s, e) = (&report.start, &report.end);
    outln!("robot        {}", s.robot.as_deref().unwrap_or(""));
    outln!("{}", crate::args::length_scale_line(stepper.robot()));
    outln!(
        "start        K = {:.6} (F = {})  I = {:.6}  rho*K+I = {:.6}",
        s.k,
        s.worst_joint,
        s.isotropy,
        a.rho * s.k + s.isotropy
    );
    outln!(
        "final        K = {:.6} (F = {})  I = {:.6}  rho*K+I = {:.6}",
        e.k,
        e.worst_joint,
        e.isotropy,
        a.rho * e.k + e.isotropy
    );
    outln!(
        "start theta  [{}] deg",
        fmt(s.theta_deg.as_deref().unwrap_or(&[]))
    );
    outln!(
        "final theta  [{}] deg",
        fmt(e.theta_deg.as_deref().unwrap_or(&[]))
    );
    outln!("steps        {}  ({})", report.steps, report.finish);
    outln!("pose drift   {ep:.3e} m, {eo:.3e} rad (max over all steps)");
    Ok(())
}
