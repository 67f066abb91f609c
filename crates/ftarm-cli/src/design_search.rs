//! `ftarm design-search`: §III's σave table and best K per d7 (see
//! [`ftarm::analysis::design_search`]).

use crate::out::outln;
use std::fmt::Write as _;

use clap::{Args, ValueEnum};
use ftarm::analysis::cell_list;
use ftarm::analysis::design_search::{
    BestKConfig, D7Row, DesignSearchConfig, SigmaAveConfig, SigmaAveTable, best_k_search, sigma_ave,
};
use ftarm::analysis::optimize::OptimizeConfig;
use ftarm::error::{Error, Result};
use ftarm::study::design_search::DesignSearchStudy;
use ftarm::study::merge::Merged;

use crate::args::{RunOptions, finite_f64, flag_named, print_json};
use crate::progress::{with_progress, write_file};
use crate::sharding::{Outputs, run_shard};
use crate::studies::Rendered;
use crate::svg::{Series, check_plot_path, line_chart, stack, write_plot};
use crate::theta_list::parse_list;

/// Which parts of §III to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Part {
    /// Step (1): the σave table.
    Sigma,
    /// Step (2): the best K per d7.
    K,
    /// Both.
    Both,
}

/// Arguments of `ftarm design-search`.
#[derive(Debug, Args)]
pub struct DesignSearchArgs {
    /// Which part to run.
    #[arg(long, value_enum, default_value = "both")]
    pub part: Part,
    /// Uniform random configurations for the σave table (the paper: 1 000 000).
    #[arg(long, default_value_t = 100_000)]
    pub configs: usize,
    /// Link lengths a = a2 = a4 of the σave table, m: "1,2,3".
    #[arg(long, default_value = "1,2,3")]
    pub a_values: String,
    /// a for the best-K search, m.
    #[arg(long, default_value = "2", value_parser = finite_f64)]
    pub a: f64,
    /// Largest d7 of the best-K search, m (from 0 in steps of --d7-step).
    #[arg(long, default_value = "2", value_parser = finite_f64)]
    pub d7_max: f64,
    /// Step of d7, m.
    #[arg(long, default_value = "0.1", value_parser = finite_f64)]
    pub d7_step: f64,
    /// Random starts per d7 for the best-K search.
    #[arg(long, default_value_t = 32)]
    pub starts: usize,
    /// How many of the best starts (by K) per d7 the max-min refinement polishes.
    #[arg(long, default_value_t = 64)]
    pub refine: usize,
    /// ρ of ρK + I.
    #[arg(long, default_value = "1", value_parser = finite_f64)]
    pub rho: f64,
    /// Most stepper steps per start.
    #[arg(long, default_value_t = 3000)]
    pub max_steps: usize,
    /// Seed and worker threads.
    #[command(flatten)]
    pub run: RunOptions,
    /// Print a JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write the σave table to this CSV file.
    #[arg(long)]
    pub csv: Option<String>,
    /// Write the best-K-per-d7 table to this CSV file.
    #[arg(long)]
    pub csv_k: Option<String>,
    /// Draw σave against d7/a and the best K against d7 into this file (SVG, or PNG at twice
    /// the size, by its extension).
    #[arg(long)]
    pub plot: Option<String>,
}

/// The core's parameters of the parts `a` runs (`None` for a part not run), refused by
/// [`SigmaAveConfig::check`] and [`BestKConfig::check`] under the option names.
pub fn configs(a: &DesignSearchArgs) -> Result<(Option<SigmaAveConfig>, Option<BestKConfig>)> {
    let a_values = parse_list(&a.a_values, "--a-values")?;
    let sigma = (a.part != Part::K).then(|| SigmaAveConfig {
        a_values,
        configs: a.configs,
        seed: a.run.seed,
        ..SigmaAveConfig::default()
    });
    let best_k = (a.part != Part::Sigma).then_some(BestKConfig {
        a: a.a,
        d7_max: a.d7_max,
        d7_step: a.d7_step,
        optimize: OptimizeConfig {
            starts: a.starts,
            rho: a.rho,
            seed: a.run.seed,
            max_steps: a.max_steps,
            refine: a.refine,
        },
    });
    if let Some(c) = &sigma {
        c.check().map_err(flag_named)?;
    }
    if let Some(c) = &best_k {
        c.check().map_err(flag_named)?;
    }
    Ok((sigma, best_k))
}

/// The best-K-per-d7 table as CSV.
fn k_csv(rows: &[D7Row]) -> String {
    let mut s = String::from(
        "d7,stepper_best_k,stepper_best_k_isotropy,stepper_best_objective,refined_best_k,stepper_best_k_theta_deg,refined_theta_deg\n",
    );
    for r in rows {
        let _ = writeln!(
            s,
            "{},{:.6},{:.6},{:.6},{:.6},{},{}",
            r.d7,
            r.stepper_best_k.k,
            r.stepper_best_k.isotropy,
            r.stepper_best_objective.objective,
            r.refined_best_k.k,
            cell_list(&r.stepper_best_k.theta_deg),
            cell_list(&r.refined_best_k.theta_deg)
        );
    }
    s
}

/// σave against d7/a per a, with eq. 5's value, and the best K against d7.
fn plot(
    sigma: Option<(&SigmaAveConfig, &SigmaAveTable)>,
    best_k: Option<(&BestKConfig, &[D7Row])>,
) -> String {
    let mut parts = Vec::new();
    if let Some((config, t)) = sigma {
        let mut series: Vec<Series> = config
            .a_values
            .iter()
            .map(|&av| Series {
                name: format!("a = {av}"),
                points: t
                    .rows
                    .iter()
                    .filter(|r| r.a == av)
                    .map(|r| (r.fraction, r.mean))
                    .collect(),
            })
            .collect();
        series.push(Series {
            name: "eq. 5".to_owned(),
            points: vec![(0.0, t.eq5), (1.0, t.eq5)],
        });
        parts.push(line_chart(
            "mean sigma_ave (eq. 6)",
            "d7 / a",
            "sigma_ave",
            &series,
        ));
    }
    if let Some((config, rows)) = best_k {
        let series = [
            Series {
                name: "stepper best K".to_owned(),
                points: rows.iter().map(|r| (r.d7, r.stepper_best_k.k)).collect(),
            },
            Series {
                name: "refined K".to_owned(),
                points: rows.iter().map(|r| (r.d7, r.refined_best_k.k)).collect(),
            },
        ];
        parts.push(line_chart(
            &format!("best K, a = {}", config.a),
            "d7 [m]",
            "K",
            &series,
        ));
    }
    stack(&parts)
}

/// The text report of the σave table.
fn print_sigma(t: &SigmaAveTable, secs: f64) -> Result<()> {
    outln!(
        "sigma_ave (eq. 6) over {} uniform configurations; eq. 5: {:.5}  ({secs:.1} s)",
        t.configs,
        t.eq5
    );
    outln!("     a   d7/a     d7   mean sigma_ave     se     |diff|");
    for (i, r) in t.rows.iter().enumerate() {
        let mark = if i == t.closest { "  <- closest" } else { "" };
        outln!(
            "{:>6} {:>6.1} {:>6.2} {:>14.5} {:>8.5} {:>10.5}{mark}",
            r.a,
            r.fraction,
            r.d7,
            r.mean,
            r.se,
            r.distance
        );
    }
    Ok(())
}

/// The text report of the best K per d7.
fn print_best_k(c: &BestKConfig, rows: &[D7Row], secs: f64) -> Result<()> {
    outln!(
        "best K per d7 (a = {}, {} starts, {} refined, rho = {})  ({secs:.1} s)",
        c.a,
        c.optimize.starts,
        c.optimize.refine,
        c.optimize.rho
    );
    outln!(
        "    d7   K(stepper best)     I   rho*K+I best   K(refined)  theta of stepper best [deg]"
    );
    for r in rows {
        outln!(
            "{:>6.2} {:>17.5} {:>6.3} {:>14.5} {:>12.5}  [{}]",
            r.d7,
            r.stepper_best_k.k,
            r.stepper_best_k.isotropy,
            r.stepper_best_objective.objective,
            r.refined_best_k.k,
            r.stepper_best_k
                .theta_deg
                .iter()
                .map(|t| format!("{t:.1}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(())
}

/// The results of a design search, with the seconds of each part.
struct Found {
    sigma: Option<SigmaAveTable>,
    rows: Option<Vec<D7Row>>,
    t_sigma: f64,
    t_k: f64,
}

/// Refuses an output of a part that is not run: `--csv` is the σave table (part sigma),
/// `--csv-k` the best-K table (part k).
fn check_outputs(a: &Outputs, config: &DesignSearchConfig) -> Result<()> {
    if a.csv.is_some() && config.sigma.is_none() {
        return Err(Error::invalid(
            "--csv",
            "writes the sigma_ave table of part sigma, which this run does not have (--csv-k writes part k's table)",
        ));
    }
    if a.csv_k.is_some() && config.best_k.is_none() {
        return Err(Error::invalid(
            "--csv-k",
            "writes the best-K table of part k, which this run does not have (--csv writes part sigma's table)",
        ));
    }
    Ok(())
}

/// Writes the outputs of a design search (the run's or the merge's).
fn render(a: &Outputs, config: &DesignSearchConfig, f: &Found) -> Result<()> {
    check_outputs(a, config)?;
    // The design arms of §III (`modified_arm`) keep the preset's L = 1 m: the paper's units.
    let length_scale =
        ftarm::analysis::design_search::modified_arm(1.0, 0.0).map_or(1.0, |r| r.length_scale());
    let with_l = |csv: String| format!("# length scale L = {length_scale} m\n{csv}");
    if let (Some(path), Some(t)) = (&a.csv, &f.sigma) {
        write_file("--csv", path, &with_l(t.to_csv()))?;
    }
    if let (Some(path), Some(rows)) = (&a.csv_k, &f.rows) {
        write_file("--csv-k", path, &with_l(k_csv(rows)))?;
    }
    if let Some(path) = &a.plot {
        let svg = plot(
            config.sigma.as_ref().zip(f.sigma.as_ref()),
            config.best_k.as_ref().zip(f.rows.as_deref()),
        );
        write_plot(path, &svg)?;
    }
    let seed = config
        .sigma
        .as_ref()
        .map(|c| c.seed)
        .or(config.best_k.as_ref().map(|c| c.optimize.seed))
        .unwrap_or_default();
    let k = config.best_k.as_ref();
    if a.json {
        let v = serde_json::json!({
            "length_scale": length_scale,
            "seed": seed,
            "sigma_ave": f.sigma,
            "sigma_seconds": f.t_sigma,
            "best_k_per_d7": f.rows,
            "best_k_seconds": f.t_k,
            "starts": k.map(|k| k.optimize.starts),
            "refine": k.map(|k| k.optimize.refine),
            "rho": k.map(|k| k.optimize.rho),
        });
        return print_json(&v);
    }
    outln!("length scale L = {length_scale} m (sigma_ave, K in units of L: the paper's)");
    if let Some(t) = &f.sigma {
        print_sigma(t, f.t_sigma)?;
    }
    if let (Some(rows), Some(k)) = (&f.rows, k) {
        print_best_k(k, rows, f.t_k)?;
    }
    Ok(())
}

/// Runs `ftarm design-search`: the whole search, or one shard of its units (σave chunks,
/// then d7 rows) into a partial file.
pub fn run(a: &DesignSearchArgs) -> Result<()> {
    let (sigma_config, k_config) = configs(a)?;
    check_plot_path(a.plot.as_deref())?;
    let config = DesignSearchConfig {
        sigma: sigma_config,
        best_k: k_config,
    };
    let out = Outputs {
        json: a.json,
        csv: a.csv.clone(),
        plot: a.plot.clone(),
        csv_k: a.csv_k.clone(),
        ..Outputs::default()
    };
    check_outputs(&out, &config)?;
    let t0 = std::time::Instant::now();
    if a.csv_k.is_some() && a.run.shard.plan(&out)?.is_some() {
        return Err(Error::invalid("--partial", "give --csv-k to `ftarm merge`"));
    }
    let study = DesignSearchStudy { config };
    if run_shard(&study, &a.run, &out)? {
        return Ok(());
    }
    let config = &study.config;
    let sigma = match &config.sigma {
        Some(c) => Some(with_progress("sigma_ave", a.run.threads, |ctl| {
            sigma_ave(c, ctl)
        })?),
        None => None,
    };
    let t_sigma = a.run.shard.seconds(t0);
    let rows = match &config.best_k {
        Some(c) => Some(with_progress("best K per d7", a.run.threads, |ctl| {
            best_k_search(c, ctl)
        })?),
        None => None,
    };
    let t_k = a.run.shard.seconds(t0) - t_sigma;
    let found = Found {
        sigma,
        rows,
        t_sigma,
        t_k,
    };
    render(&out, config, &found)
}

impl Rendered for DesignSearchStudy {
    const LABEL: &'static str = "design search";
    const CSV_K: bool = true;

    /// The single run's outputs, each step's time the sum of the shards'.
    fn render_merged(
        &self,
        (sigma, rows): (Option<SigmaAveTable>, Option<Vec<D7Row>>),
        m: &Merged,
        out: &Outputs,
    ) -> Result<()> {
        let t = |i: usize| {
            if out.seconds > 0.0 {
                m.part_seconds.get(i).copied().unwrap_or(0.0)
            } else {
                0.0
            }
        };
        let found = Found {
            sigma,
            rows,
            t_sigma: t(0),
            t_k: t(1),
        };
        render(out, &self.config, &found)
    }
}
