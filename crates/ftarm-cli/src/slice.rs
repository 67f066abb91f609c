//! `ftarm slice`: a workspace slice on a grid (Figs. 5, 6, 8; see
//! [`ftarm::analysis::slice`]) — the same computation as the app's Analyses window.

use crate::out::outln;
use clap::{Args, ValueEnum};

use ftarm::analysis::slice::{Plane, SliceConfig, SliceQuantity, SliceResult, slice};
use ftarm::error::Result;
use ftarm::study::merge::Merged;
use ftarm::study::result_file::{ResultBody, ResultFile};
use ftarm::study::slice::SliceStudy;

use crate::args::{DesignArgs, RunOptions, finite_f64, flag_named, print_json};
use crate::sharding::{Outputs, run_study, write_result_outputs};
use crate::studies::Rendered;
use crate::svg::{check_plot_path, heat_scatter, stack, write_plot};
use crate::workspace::WorkspaceMode;

/// The plane of the slice.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PlaneArg {
    /// x–y at z = offset.
    Xy,
    /// x–z at y = offset.
    Xz,
    /// y–z at x = offset.
    Yz,
}

/// Arguments of `ftarm slice`.
#[derive(Debug, Args)]
pub struct SliceArgs {
    /// Robot and design configuration.
    #[command(flatten)]
    pub design: DesignArgs,
    /// The plane.
    #[arg(long, value_enum, default_value = "xz")]
    pub plane: PlaneArg,
    /// Its offset along the normal axis, m.
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = finite_f64)]
    pub offset: f64,
    /// Cells per side of the grid over [−R_max, R_max]² (2–256).
    #[arg(long, default_value_t = 24)]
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
    /// Which maximisation of K.
    #[arg(long, value_enum, default_value = "both")]
    pub mode: WorkspaceMode,
    /// Seed and worker threads.
    #[command(flatten)]
    pub run: RunOptions,
    /// Print a JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write every cell to this CSV.
    #[arg(long)]
    pub csv: Option<String>,
    /// Write the result file (robot, design, configuration and every cell) that the app's
    /// volume view loads to FILE.json.
    #[arg(long, value_name = "FILE.json")]
    pub result: Option<String>,
    /// Draw the slice's heatmaps into this file (SVG, or PNG at twice the size).
    #[arg(long)]
    pub plot: Option<String>,
}

/// The core's parameters of `a`, refused by [`SliceConfig::check`] under the option names.
pub fn config(a: &SliceArgs) -> Result<SliceConfig> {
    let config = SliceConfig {
        plane: match a.plane {
            PlaneArg::Xy => Plane::Xy,
            PlaneArg::Xz => Plane::Xz,
            PlaneArg::Yz => Plane::Yz,
        },
        offset: a.offset,
        resolution: a.resolution,
        orientations: a.orientations,
        ik_starts: a.ik_starts,
        threshold: a.threshold,
        global: a.mode != WorkspaceMode::Local,
        local: a.mode != WorkspaceMode::Global,
        seed: a.run.seed,
        ..SliceConfig::default()
    };
    config.check().map_err(flag_named)?;
    Ok(config)
}

/// The quantities shown: the reachable volume and the fault-tolerant one of each mode run.
fn quantities(config: &SliceConfig) -> Vec<SliceQuantity> {
    SliceQuantity::ALL
        .into_iter()
        .filter(|q| match q {
            SliceQuantity::Reachable => true,
            SliceQuantity::FaultTolerantGlobal => config.global,
            SliceQuantity::FaultTolerantLocal => config.local,
        })
        .collect()
}

/// The names of the plane's two axes and of its normal.
fn axis_names(plane: Plane) -> (char, char, char) {
    let (u, v, normal) = plane.axes();
    (
        Plane::axis_name(u),
        Plane::axis_name(v),
        Plane::axis_name(normal),
    )
}

/// One heatmap per quantity (Figs. 5, 6, 8).
fn plot(res: &SliceResult, quantities: &[SliceQuantity]) -> String {
    let (un, vn, nn) = axis_names(res.plane);
    let parts: Vec<String> = quantities
        .iter()
        .map(|&q| {
            let pts: Vec<(f64, f64, f64)> = res
                .cells
                .iter()
                .filter_map(|c| c.percent(q).map(|p| (c.u, c.v, p)))
                .collect();
            heat_scatter(
                &format!(
                    "{} orientation volume, % ({nn} = {:+.2} m)",
                    q.label(),
                    res.offset
                ),
                &format!("{un} [m]"),
                &format!("{vn} [m]"),
                &pts,
            )
        })
        .collect();
    stack(&parts)
}

/// The `--json` summary, with the mean of each quantity in `means`.
fn to_json(
    config: &SliceConfig,
    robot: &str,
    res: &SliceResult,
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
        "robot": robot,
        "seed": config.seed,
        "plane": res.plane,
        "offset_m": res.offset,
        "radius_m": res.radius,
        "resolution": res.resolution,
        "orientations": res.orientations,
        "threshold": res.threshold,
        "cells_inside": res.cells.iter().filter(|c| c.inside).count(),
        "mean_reach_pct": mean(SliceQuantity::Reachable),
        "mean_ft_global_pct": mean(SliceQuantity::FaultTolerantGlobal),
        "mean_ft_local_pct": mean(SliceQuantity::FaultTolerantLocal),
        "seconds": secs,
    })
}

/// The text report: the slice and the mean of each quantity.
fn print_text(
    robot: &str,
    res: &SliceResult,
    means: &[(SliceQuantity, f64, usize)],
    secs: f64,
) -> Result<()> {
    let (_, _, nn) = axis_names(res.plane);
    outln!(
        "robot {}  {} plane at {nn} = {:+.2} m  R_max {:.3} m  K > {}  {}×{} cells × M = {} \
         orientations  ({secs:.1} s)",
        robot,
        res.plane.label(),
        res.offset,
        res.radius,
        res.threshold,
        res.resolution,
        res.resolution,
        res.orientations
    );
    for (q, m, n) in means {
        outln!(
            "mean over {n} cells inside the ball: {m:6.2} % {}",
            q.label()
        );
    }
    Ok(())
}

/// Writes the outputs of a slice (the run's or the merge's).
fn render(
    out: &Outputs,
    (arm, design): (&ftarm::model::robot::Robot, &[f64]),
    config: &SliceConfig,
    res: &SliceResult,
) -> Result<()> {
    let (robot, length_scale) = (arm.name(), arm.length_scale());
    write_result_outputs(out, || {
        ResultFile::new(arm, design, config, ResultBody::Slice(res.clone()))
    })?;
    let quantities = quantities(config);
    if let Some(path) = &out.plot {
        write_plot(path, &plot(res, &quantities))?;
    }
    let means: Vec<(SliceQuantity, f64, usize)> = quantities
        .iter()
        .map(|&q| {
            let (m, n) = res.mean(q);
            (q, m, n)
        })
        .collect();
    if out.json {
        let mut v = to_json(config, robot, res, &means, out.seconds);
        v["length_scale"] = length_scale.into();
        return print_json(&v);
    }
    outln!("{}", crate::args::length_scale_line(arm));
    print_text(robot, res, &means, out.seconds)?;
    Ok(())
}

/// Runs `ftarm slice`: the whole slice, or one shard of its poses into a partial file.
pub fn run(a: &SliceArgs) -> Result<()> {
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
    let study = SliceStudy {
        robot,
        design,
        config,
    };
    let Some(res) = run_study(&study, &a.run, &mut out, |s, c| {
        slice(&s.robot, &s.design, &s.config, c)
    })?
    else {
        return Ok(());
    };
    render(&out, (&study.robot, &study.design), &study.config, &res)
}

impl Rendered for SliceStudy {
    const RESULT_FILE: bool = true;

    /// The single run's outputs (cells of missing shards incomplete).
    fn render_merged(&self, res: SliceResult, _: &Merged, out: &Outputs) -> Result<()> {
        render(out, (&self.robot, &self.design), &self.config, &res)
    }
}
