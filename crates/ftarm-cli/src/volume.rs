//! `ftarm volume`: the reachable and fault-tolerant orientation volume on a 3-D grid of the
//! workspace (§IV.A, Figs. 5, 6, 8 in 3-D; see [`ftarm::analysis::volume`]).

use crate::out::outln;
use clap::Args;

use ftarm::analysis::slice::SliceQuantity;
use ftarm::analysis::volume::{VolumeConfig, VolumeResult, volume};
use ftarm::error::Result;
use ftarm::model::robot::Robot;
use ftarm::study::merge::Merged;
use ftarm::study::result_file::{ResultBody, ResultFile};
use ftarm::study::volume::VolumeStudy;

use crate::args::{DesignArgs, RunOptions, finite_f64, flag_named, print_json};
use crate::sharding::{Outputs, run_study, write_result_outputs};
use crate::studies::Rendered;
use crate::svg::{check_plot_path, write_plot};
use crate::workspace::WorkspaceMode;

/// Arguments of `ftarm volume`.
#[derive(Debug, Args)]
pub struct VolumeArgs {
    /// Robot and design configuration.
    #[command(flatten)]
    pub design: DesignArgs,
    /// Cells per side N of the grid over [−R_max, R_max]³ (2–64); the cells whose centre is
    /// inside the ball are computed.
    #[arg(long, default_value_t = 12)]
    pub resolution: usize,
    /// Orientations M per cell, Haar-uniform (1–1024).
    #[arg(long, default_value_t = 8)]
    pub orientations: usize,
    /// Random IK starts per pose.
    #[arg(long, default_value_t = 6)]
    pub ik_starts: usize,
    /// γ: a pose is fault tolerant when K > γ.
    #[arg(long, default_value = "0.2", value_parser = finite_f64)]
    pub threshold: f64,
    /// R_max in metres (default: Σ√(a²+d²) + |tool|, 5.1 m for Table III).
    #[arg(long, value_parser = finite_f64)]
    pub radius: Option<f64>,
    /// Which maximisation of K.
    #[arg(long, value_enum, default_value = "both")]
    pub mode: WorkspaceMode,
    /// Seed and worker threads.
    #[command(flatten)]
    pub run: RunOptions,
    /// Print a JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write every cell inside the ball to this CSV.
    #[arg(long)]
    pub csv: Option<String>,
    /// Write the result file (robot, design, configuration and every cell) that the app's
    /// volume view loads to FILE.json.
    #[arg(long, value_name = "FILE.json")]
    pub result: Option<String>,
    /// Draw the z-layers of the grid (up to 16) as heatmaps, one row per quantity, into this
    /// file (SVG, or PNG at twice the size).
    #[arg(long)]
    pub plot: Option<String>,
}

/// The core's parameters of `a`, refused by [`VolumeConfig::check`] under the option names.
pub fn config(a: &VolumeArgs) -> Result<VolumeConfig> {
    let config = VolumeConfig {
        resolution: a.resolution,
        orientations: a.orientations,
        ik_starts: a.ik_starts,
        threshold: a.threshold,
        radius: a.radius,
        global: a.mode != WorkspaceMode::Local,
        local: a.mode != WorkspaceMode::Global,
        seed: a.run.seed,
        ..VolumeConfig::default()
    };
    config.check().map_err(flag_named)?;
    Ok(config)
}

/// The quantities shown: the reachable volume and the fault-tolerant one of each mode run.
pub fn quantities(res: &VolumeResult) -> Vec<SliceQuantity> {
    SliceQuantity::ALL
        .into_iter()
        .filter(|&q| res.has(q))
        .collect()
}

/// The `--json` summary, with the mean of each quantity in `means`.
fn to_json(
    config: &VolumeConfig,
    robot: &Robot,
    res: &VolumeResult,
    means: &[(SliceQuantity, f64, usize)],
    secs: f64,
) -> serde_json::Value {
    let mean = |q: SliceQuantity| {
        means
            .iter()
            .find(|m| m.0 == q)
            .map(|m| serde_json::json!(m.1))
    };
    serde_json::json!({
        "robot": robot.name(),
        "seed": config.seed,
        "radius_m": res.radius,
        "centre_m": res.centre,
        "resolution": res.resolution,
        "cell_size_m": res.cell_size(),
        "orientations": res.orientations,
        "threshold": res.threshold,
        "cells_inside": res.cells.len(),
        "cells_complete": res.cells.iter().filter(|c| res.complete(c)).count(),
        "mean_reach_pct": mean(SliceQuantity::Reachable),
        "mean_ft_global_pct": mean(SliceQuantity::FaultTolerantGlobal),
        "mean_ft_local_pct": mean(SliceQuantity::FaultTolerantLocal),
        "seconds": secs,
        "length_scale": robot.length_scale(),
    })
}

/// The text report: the grid and the mean of each quantity.
fn print_text(
    robot: &Robot,
    res: &VolumeResult,
    means: &[(SliceQuantity, f64, usize)],
    secs: f64,
) -> Result<()> {
    let n = res.resolution;
    outln!(
        "robot {}  {n}×{n}×{n} grid over [−R_max, R_max]³, cell {:.3} m  R_max {:.3} m  K > {}  \
         {} cells inside the ball × M = {} orientations  ({secs:.1} s)",
        robot.name(),
        res.cell_size(),
        res.radius,
        res.threshold,
        res.cells.len(),
        res.orientations
    );
    for (q, m, c) in means {
        outln!(
            "mean over {c} cells inside the ball: {m:6.2} % {} (share of the orientation volume π²)",
            q.label()
        );
    }
    Ok(())
}

/// Writes the outputs of a volume (the run's or the merge's).
fn render(
    out: &Outputs,
    (robot, design): (&Robot, &[f64]),
    config: &VolumeConfig,
    res: &VolumeResult,
) -> Result<()> {
    write_result_outputs(out, || {
        ResultFile::new(robot, design, config, ResultBody::Volume(res.clone()))
    })?;
    let quantities = quantities(res);
    if let Some(path) = &out.plot {
        write_plot(path, &crate::volume_plot::layers(res, &quantities))?;
    }
    let means: Vec<(SliceQuantity, f64, usize)> = quantities
        .iter()
        .map(|&q| {
            let (m, n) = res.mean(q);
            (q, m, n)
        })
        .collect();
    if out.json {
        return print_json(&to_json(config, robot, res, &means, out.seconds));
    }
    outln!("{}", crate::args::length_scale_line(robot));
    print_text(robot, res, &means, out.seconds)?;
    Ok(())
}

/// Runs `ftarm volume`: the whole grid, or one shard of its poses into a partial file.
pub fn run(a: &VolumeArgs) -> Result<()> {
    let (robot, design) = a.design.load()?;
    let config = config(a)?;
    check_plot_path(a.plot.as_deref())?;
    let mut out = Outputs {
        json: a.json,
        csv: a.csv.clone(),
        plot: a.plot.clone(),
        result: a.result.clone(),
        ..Outputs::default()
    };
    let study = VolumeStudy {
        robot,
        design,
        config,
    };
    let Some(res) = run_study(&study, &a.run, &mut out, |s, c| {
        volume(&s.robot, &s.design, &s.config, c)
    })?
    else {
        return Ok(());
    };
    render(&out, (&study.robot, &study.design), &study.config, &res)
}

impl Rendered for VolumeStudy {
    const RESULT_FILE: bool = true;

    /// The single run's outputs (cells of missing shards incomplete).
    fn render_merged(&self, res: VolumeResult, _: &Merged, out: &Outputs) -> Result<()> {
        render(out, (&self.robot, &self.design), &self.config, &res)
    }
}
