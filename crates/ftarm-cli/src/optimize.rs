//! `ftarm optimize`: multi-start maximisation of K and ρK + I (§III; see
//! [`ftarm::analysis::optimize`]).

use crate::out::outln;
use std::fmt::Write as _;

use clap::Args;

use ftarm::analysis::optimize::{Candidate, OptimizeConfig, OptimizeResult, optimize};
use ftarm::error::Result;
use ftarm::study::merge::Merged;
use ftarm::study::optimize::OptimizeStudy;

use crate::args::{RunOptions, finite_f64, flag_named, length_scale_line, print_json};
use ftarm::analysis::cell_list;
use ftarm::model::robot::Robot;

use crate::progress::write_file;
use crate::sharding::{Outputs, run_study};
use crate::studies::Rendered;

/// Arguments of `ftarm optimize`.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// A preset (pa10, modified, optimized, panda, iiwa7, …), a robot JSON file or a URDF file.
    #[arg(long, default_value = "optimized")]
    pub robot: String,
    /// The chain of a URDF robot.
    #[command(flatten)]
    pub chain: crate::args::ChainArgs,
    /// Uniform random starts.
    #[arg(long, default_value_t = 64)]
    pub starts: usize,
    /// Weight ρ of K against I in ρK + I (eq. 8).
    #[arg(long, default_value = "1", value_parser = finite_f64)]
    pub rho: f64,
    /// Most stepper steps per start.
    #[arg(long, default_value_t = 3000)]
    pub max_steps: usize,
    /// How many of the best starts (by K) the max-min refinement polishes.
    #[arg(long, default_value_t = 4)]
    pub refine: usize,
    /// Seed and worker threads.
    #[command(flatten)]
    pub run: RunOptions,
    /// Print a JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write every start to this CSV file.
    #[arg(long)]
    pub csv: Option<String>,
}

fn line(name: &str, c: &Candidate) -> String {
    format!(
        "{name:<22} K = {:.6} (F = {})  I = {:.6}  rho*K+I = {:.6}  theta = [{}] deg",
        c.k,
        c.worst_joint,
        c.isotropy,
        c.objective,
        c.theta_deg
            .iter()
            .map(|t| format!("{t:.2}"))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// The core's parameters of `a`, refused by [`OptimizeConfig::check`] under the option names.
pub fn config(a: &OptimizeArgs) -> Result<OptimizeConfig> {
    let config = OptimizeConfig {
        starts: a.starts,
        rho: a.rho,
        seed: a.run.seed,
        max_steps: a.max_steps,
        refine: a.refine,
    };
    config.check().map_err(flag_named)?;
    Ok(config)
}

/// Every start as CSV.
fn to_csv(res: &OptimizeResult) -> String {
    let mut s = String::from("start,k,isotropy,objective,worst_joint,steps,converged,theta_deg\n");
    for st in &res.starts {
        let _ = writeln!(
            s,
            "{},{:.9},{:.9},{:.9},{},{},{},{}",
            st.index,
            st.end.k,
            st.end.isotropy,
            st.end.objective,
            st.end.worst_joint,
            st.steps,
            st.converged,
            cell_list(&st.end.theta_deg)
        );
    }
    s
}

/// Writes the outputs of an optimisation (the run's or the merge's).
fn render(
    out: &Outputs,
    robot: &Robot,
    config: &OptimizeConfig,
    res: &OptimizeResult,
) -> Result<()> {
    let secs = out.seconds;
    if let Some(path) = &out.csv {
        write_file(
            "--csv",
            path,
            &crate::args::csv_with_length_scale(robot, &to_csv(res)),
        )?;
    }
    if out.json {
        let v = serde_json::json!({
            "robot": robot.name(),
            "length_scale": robot.length_scale(),
            "rho": res.rho,
            "starts": config.starts,
            "seed": config.seed,
            "seconds": secs,
            "stepper_best_k": res.stepper_best_k,
            "stepper_best_objective": res.stepper_best_objective,
            "refined_best_k": res.refined_best_k,
            "converged_starts": res.starts.iter().filter(|s| s.converged).count(),
        });
        return print_json(&v);
    }
    outln!(
        "robot {}  starts {}  rho {}  ({secs:.1} s)",
        robot.name(),
        config.starts,
        config.rho
    );
    outln!("{}", length_scale_line(robot));
    outln!("{}", line("stepper best K", &res.stepper_best_k));
    outln!(
        "{}",
        line("stepper best rho*K+I", &res.stepper_best_objective)
    );
    outln!("{}", line("refined best K", &res.refined_best_k));
    Ok(())
}

/// Runs `ftarm optimize`: every start, or one shard of the starts (with its best `--refine`
/// refined) into a partial file.
pub fn run(a: &OptimizeArgs) -> Result<()> {
    let robot = a.chain.load(&a.robot)?;
    let config = config(a)?;
    let mut out = Outputs {
        json: a.json,
        csv: a.csv.clone(),
        ..Outputs::default()
    };
    let study = OptimizeStudy { robot, config };
    let Some(res) = run_study(&study, &a.run, &mut out, |s, c| {
        optimize(&s.robot, &s.config, c)
    })?
    else {
        return Ok(());
    };
    render(&out, &study.robot, &study.config, &res)
}

impl Rendered for OptimizeStudy {
    const PLOT: bool = false;

    /// The single run's outputs (the starts present otherwise).
    fn render_merged(&self, res: OptimizeResult, _: &Merged, out: &Outputs) -> Result<()> {
        render(out, &self.robot, &self.config, &res)
    }
}
