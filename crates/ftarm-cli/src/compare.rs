//! `ftarm compare`: arms side by side (see [`ftarm::analysis::compare`]): K's percentiles over
//! uniform configurations, the fraction above γ, which joint's failure sets K, structural zeros
//! with their reason, the best K of a short optimize run, σave (eq. 6), reach and the length
//! scale L of each arm.

use crate::out::out;
use std::fmt::Write as _;

use clap::Args;

use ftarm::analysis::compare::{ArmComparison, CompareConfig, compare};
use ftarm::error::{Error, Result};
use ftarm::model::robot::Robot;

use crate::args::{ChainArgs, finite_f64, flag_named, print_json};
use crate::compare_plot::compare_figure;
use crate::progress::{check_threads, with_progress, write_file};
use crate::svg::{check_plot_path, write_plot};

/// Arguments of `ftarm compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// An arm to compare (repeat: --robot A --robot B …): a preset, a robot JSON or a URDF file.
    #[arg(long, required = true)]
    pub robot: Vec<String>,
    /// The chain of the URDF robots, and the length scale of every arm.
    #[command(flatten)]
    pub chain: ChainArgs,
    /// Uniform random configurations per arm (inside the joint limits).
    #[arg(long, default_value_t = 2000)]
    pub configs: usize,
    /// gamma: `fraction_above` counts K > gamma.
    #[arg(long, default_value_t = 0.2, value_parser = finite_f64)]
    pub gamma: f64,
    /// Starts of the short optimize run that gives best_k.
    #[arg(long, default_value_t = 16)]
    pub starts: usize,
    /// Seed of the samples (results do not depend on --threads).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Print {"robots": [...]} as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Also write one CSV row per arm to this file.
    #[arg(long)]
    pub csv: Option<String>,
    /// Box plots of K and the worst-joint shares, SVG or PNG by extension.
    #[arg(long)]
    pub plot: Option<String>,
}

/// The comparison's parameters, checked (errors named like the options).
pub fn config(a: &CompareArgs) -> Result<CompareConfig> {
    let c = CompareConfig {
        configs: a.configs,
        gamma: a.gamma,
        seed: a.seed,
        starts: a.starts,
    };
    c.check().map_err(flag_named)?;
    Ok(c)
}

/// The robots (in the order given), each with `--length-scale` when given.
pub fn robots(a: &CompareArgs) -> Result<Vec<Robot>> {
    if a.robot.is_empty() {
        return Err(Error::invalid("--robot", "give at least one robot"));
    }
    a.robot.iter().map(|r| a.chain.load(r)).collect()
}

/// The checks `run` makes before any work, in order: robots, parameters, plot path, threads.
pub fn prepare(a: &CompareArgs) -> Result<(Vec<Robot>, CompareConfig)> {
    let robots = robots(a)?;
    let config = config(a)?;
    check_plot_path(a.plot.as_deref())?;
    check_threads(a.threads)?;
    Ok((robots, config))
}

/// One CSV row per arm: [`ftarm::analysis::compare::to_csv`].
pub use ftarm::analysis::compare::to_csv;

fn opt(x: Option<usize>) -> String {
    x.map_or_else(|| "-".to_owned(), |j| j.to_string())
}

/// The terminal table.
pub fn to_text(rows: &[ArmComparison], seconds: f64) -> String {
    let mut s = String::new();
    let configs = rows.first().map_or(0, |r| r.configs);
    let gamma = rows.first().map_or(0.0, |r| r.gamma);
    let _ = writeln!(
        s,
        "{configs} uniform configurations per arm, gamma = {gamma}  ({seconds:.1} s)"
    );
    let _ = writeln!(
        s,
        "{:<26} {:>3} {:>7} {:>9} {:>9} {:>9} {:>9} {:>7} {:>9} {:>9} {:>7} {:>6}  worst joint shares",
        "robot",
        "n",
        "L [m]",
        "K median",
        "K p90",
        "K p99",
        "K max",
        ">gamma",
        "best K",
        "sigma_ave",
        "reach",
        "K≡0 at"
    );
    for r in rows {
        let shares = r
            .worst_joint_share
            .iter()
            .map(|x| format!("{:.2}", x))
            .collect::<Vec<_>>()
            .join(" ");
        let _ = writeln!(
            s,
            "{:<26} {:>3} {:>7.4} {:>9.5} {:>9.5} {:>9.5} {:>9.5} {:>7.3} {:>9.5} {:>9.5} {:>7.3} {:>6}  {shares}",
            r.name,
            r.dof,
            r.length_scale,
            r.k_median,
            r.k_p90,
            r.k_p99,
            r.k_max,
            r.fraction_above,
            r.best_k,
            r.sigma_ave,
            r.reach,
            if r.structural_zero {
                opt(r.structural_joint)
            } else {
                "no".to_owned()
            },
        );
    }
    for r in rows {
        let _ = writeln!(s, "length scale L = {} m for {}", r.length_scale, r.name);
        if let Some(why) = &r.reason {
            let _ = writeln!(s, "{}: {why}", r.name);
        }
    }
    s
}

/// Runs `ftarm compare`.
pub fn run(a: &CompareArgs) -> Result<()> {
    let (robots, config) = prepare(a)?;
    let t0 = std::time::Instant::now();
    let rows = with_progress("compare", a.threads, |c| compare(&robots, &config, c))?;
    let seconds = t0.elapsed().as_secs_f64();
    if let Some(path) = &a.csv {
        write_file("--csv", path, &to_csv(&rows))?;
    }
    if let Some(path) = &a.plot {
        write_plot(path, &compare_figure(&rows))?;
    }
    if a.json {
        return print_json(&serde_json::json!({ "robots": rows, "seconds": seconds }));
    }
    out!("{}", to_text(&rows, seconds));
    Ok(())
}
