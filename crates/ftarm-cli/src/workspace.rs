//! `ftarm workspace`: §IV.A and Table IV (see [`ftarm::analysis::workspace`]).

use crate::out::outln;
use clap::{Args, ValueEnum};

use ftarm::analysis::workspace::{
    Estimate, PositionSample, WorkspaceConfig, WorkspaceResult, WorkspaceSummary, workspace,
};
use ftarm::error::Result;
use ftarm::study::merge::Merged;
use ftarm::study::result_file::{ResultBody, ResultFile};
use ftarm::study::workspace::WorkspaceStudy;

use crate::args::{DesignArgs, RunOptions, finite_f64, flag_named, print_json};
use crate::sharding::{Outputs, run_study, write_result_outputs};
use crate::studies::Rendered;
use crate::svg::{check_plot_path, heat_scatter, stack, write_plot};

/// Which maximisation of K to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum WorkspaceMode {
    /// Over all self-motion manifolds (point-to-point tasks).
    Global,
    /// ∇K following from the design configuration (trajectory tasks).
    Local,
    /// Both on the same samples.
    Both,
}

/// Arguments of `ftarm workspace`.
#[derive(Debug, Args)]
pub struct WorkspaceArgs {
    /// Robot and design configuration.
    #[command(flatten)]
    pub design: DesignArgs,
    /// γ: a pose is fault tolerant when K > γ.
    #[arg(long, default_value = "0.2", value_parser = finite_f64)]
    pub threshold: f64,
    /// Which maximisation of K.
    #[arg(long, value_enum, default_value = "both")]
    pub mode: WorkspaceMode,
    /// Positions N, uniform in the ball of radius R_max.
    #[arg(long, default_value_t = 200)]
    pub positions: usize,
    /// Orientations M per position, Haar-uniform.
    #[arg(long, default_value_t = 8)]
    pub orientations: usize,
    /// Random IK starts per position, each ascended on the position manifold (global 3D).
    #[arg(long, default_value_t = 32)]
    pub position_starts: usize,
    /// Stop a position's search once this many ascents have reached the best K found (not
    /// above γ, within 1e-4); 0 ascends every start.
    #[arg(long, default_value_t = 8)]
    pub confirmations: usize,
    /// Random IK starts per pose (6D).
    #[arg(long, default_value_t = 6)]
    pub ik_starts: usize,
    /// R_max in metres (default: Σ√(a²+d²) + |tool|, 5.1 m for Table III).
    #[arg(long, value_parser = finite_f64)]
    pub radius: Option<f64>,
    /// Seed and worker threads.
    #[command(flatten)]
    pub run: RunOptions,
    /// Print a JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write every position (with its orientation-volume percentages, for slices) to this CSV.
    #[arg(long)]
    pub csv: Option<String>,
    /// Write the result file (robot, design, configuration and every position) that the app's
    /// volume view loads to FILE.json.
    #[arg(long, value_name = "FILE.json")]
    pub result: Option<String>,
    /// Draw the slice |z| < R_max/8 (x–y plane through the base) coloured by the reachable,
    /// global and local fault-tolerant orientation-volume percentages into this file (SVG, or
    /// PNG at twice the size, by its extension).
    #[arg(long)]
    pub plot: Option<String>,
}

fn fmt(e: Option<Estimate>) -> String {
    e.map_or_else(
        || "      -".to_owned(),
        |e| format!("{:>6.2} ± {:.2}", e.percent, e.se),
    )
}

fn print_summary(s: &WorkspaceSummary) -> Result<()> {
    outln!(
        "{:>6}  {:>14}  {:>14}  {:>14}  {:>14}  {:>14}  {:>14}",
        s.positions,
        fmt(Some(s.reach3)),
        fmt(Some(s.reach6)),
        fmt(s.ft3_global),
        fmt(s.ft6_global),
        fmt(s.ft3_local),
        fmt(s.ft6_local)
    );
    Ok(())
}

/// The core's parameters of `a`, refused by [`WorkspaceConfig::check`] under the option names.
pub fn config(a: &WorkspaceArgs) -> Result<WorkspaceConfig> {
    let config = WorkspaceConfig {
        positions: a.positions,
        orientations: a.orientations,
        ik_starts: a.ik_starts,
        position_starts: a.position_starts,
        confirmations: a.confirmations,
        threshold: a.threshold,
        radius: a.radius,
        global: a.mode != WorkspaceMode::Local,
        local: a.mode != WorkspaceMode::Global,
        seed: a.run.seed,
        ..WorkspaceConfig::default()
    };
    config.check().map_err(flag_named)?;
    Ok(config)
}

/// The slice |z| < R_max/8 as heatmaps of the reachable and the fault-tolerant orientation
/// volumes of the modes run.
fn plot(res: &WorkspaceResult, config: &WorkspaceConfig) -> String {
    let slab = res.radius / 8.0;
    let slice: Vec<_> = res
        .samples
        .iter()
        .filter(|p| p.position[2].abs() < slab)
        .collect();
    let pts = |f: &dyn Fn(&PositionSample) -> f64| {
        slice
            .iter()
            .map(|p| (p.position[0], p.position[1], 100.0 * f(p)))
            .collect::<Vec<_>>()
    };
    type Field = fn(&PositionSample) -> f64;
    let panels: [(bool, &str, Field); 3] = [
        (
            true,
            "reachable orientation volume, % of pi^2 (|z| < R/8)",
            |p| p.orient_reach,
        ),
        (
            config.global,
            "fault-tolerant orientation volume, global",
            |p| p.orient_ft_global,
        ),
        (
            config.local,
            "fault-tolerant orientation volume, local",
            |p| p.orient_ft_local,
        ),
    ];
    let parts: Vec<String> = panels
        .iter()
        .filter(|(on, _, _)| *on)
        .map(|(_, title, f)| heat_scatter(title, "x [m]", "y [m]", &pts(f)))
        .collect();
    stack(&parts)
}

/// The `--json` summary.
fn to_json(
    c: &WorkspaceConfig,
    robot: &str,
    res: &WorkspaceResult,
    secs: f64,
) -> serde_json::Value {
    serde_json::json!({
        "robot": robot,
        "seed": c.seed,
        "radius_m": res.radius,
        "threshold": res.threshold,
        "positions": c.positions,
        "orientations": res.orientations,
        "ik_starts": c.ik_starts,
        "position_starts": c.position_starts,
        "confirmations": c.confirmations,
        "seconds": secs,
        "summary": res.summary,
        "convergence": res.convergence,
    })
}

/// The text report: Table IV's volumes for N/8 … N positions.
fn print_text(c: &WorkspaceConfig, robot: &str, res: &WorkspaceResult, secs: f64) -> Result<()> {
    outln!(
        "robot {}  R_max {:.3} m  K > {}  N = {} positions x M = {} orientations  ({secs:.1} s)",
        robot,
        res.radius,
        res.threshold,
        c.positions,
        c.orientations
    );
    outln!("volumes in % (± standard error); paper: 100, 49, 78, 10, 63, 1.3");
    outln!(
        "{:>6}  {:>14}  {:>14}  {:>14}  {:>14}  {:>14}  {:>14}",
        "N",
        "reach 3D",
        "reach 6D",
        "FT 3D global",
        "FT 6D global",
        "FT 3D local",
        "FT 6D local"
    );
    for s in &res.convergence {
        print_summary(s)?;
    }
    let s = &res.summary;
    outln!(
        "3D with >= 1 of the M sampled orientations fault tolerant: global {}  local {}",
        fmt(s.ft3_global_sampled),
        fmt(s.ft3_local_sampled)
    );
    Ok(())
}

/// Writes the outputs of a workspace result (the run's or the merge's).
fn render(
    out: &Outputs,
    (arm, design): (&ftarm::model::robot::Robot, &[f64]),
    config: &WorkspaceConfig,
    res: &WorkspaceResult,
) -> Result<()> {
    let (robot, length_scale) = (arm.name(), arm.length_scale());
    write_result_outputs(out, || {
        ResultFile::new(arm, design, config, ResultBody::Workspace(res.clone()))
    })?;
    if let Some(path) = &out.plot {
        write_plot(path, &plot(res, config))?;
    }
    if out.json {
        let mut v = to_json(config, robot, res, out.seconds);
        v["length_scale"] = length_scale.into();
        return print_json(&v);
    }
    outln!("{}", crate::args::length_scale_line(arm));
    print_text(config, robot, res, out.seconds)?;
    Ok(())
}

/// Runs `ftarm workspace`: the whole study, or one shard of it into a partial file.
pub fn run(a: &WorkspaceArgs) -> Result<()> {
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
    let study = WorkspaceStudy {
        robot,
        design,
        config,
    };
    let Some(res) = run_study(&study, &a.run, &mut out, |s, c| {
        workspace(&s.robot, &s.design, &s.config, c)
    })?
    else {
        return Ok(());
    };
    render(&out, (&study.robot, &study.design), &study.config, &res)
}

impl Rendered for WorkspaceStudy {
    const RESULT_FILE: bool = true;

    /// The single run's outputs (the estimates of the positions present when shards are
    /// missing).
    fn render_merged(&self, res: WorkspaceResult, _: &Merged, out: &Outputs) -> Result<()> {
        render(out, (&self.robot, &self.design), &self.config, &res)
    }
}
