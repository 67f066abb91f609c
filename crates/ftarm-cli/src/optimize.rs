//! `ftarm optimize`: multi-start maximisation of K and ρK + I (§III; see
//! [`ftarm::analysis::optimize`]).

use std::fmt::Write as _;

use clap::Args;

use ftarm::analysis::optimize::{Candidate, OptimizeConfig, OptimizeResult, optimize};
use ftarm::error::Result;

use crate::args::{RunOptions, finite_f64, flag_named, print_json};
use ftarm::analysis::cell_list;

use crate::progress::{with_progress, write_file};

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

/// Runs `ftarm optimize`.
pub fn run(a: &OptimizeArgs) -> Result<()> {
    let robot = a.chain.load(&a.robot)?;
    let config = config(a)?;
    let t0 = std::time::Instant::now();
    let res = with_progress("optimize", a.run.threads, |c| optimize(&robot, &config, c))?;
    let secs = t0.elapsed().as_secs_f64();
    if let Some(path) = &a.csv {
        write_file("--csv", path, &to_csv(&res))?;
    }
    if a.json {
        let v = serde_json::json!({
            "robot": robot.name(),
            "rho": res.rho,
            "starts": a.starts,
            "seed": a.run.seed,
            "seconds": secs,
            "stepper_best_k": res.stepper_best_k,
            "stepper_best_objective": res.stepper_best_objective,
            "refined_best_k": res.refined_best_k,
            "converged_starts": res.starts.iter().filter(|s| s.converged).count(),
        });
        return print_json(&v);
    }
    println!(
        "robot {}  starts {}  rho {}  ({secs:.1} s)",
        robot.name(),
        a.starts,
        a.rho
    );
    println!("{}", line("stepper best K", &res.stepper_best_k));
    println!(
        "{}",
        line("stepper best rho*K+I", &res.stepper_best_objective)
    );
    println!("{}", line("refined best K", &res.refined_best_k));
    Ok(())
}
