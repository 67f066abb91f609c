//! `ftarm trajectory`: §IV.B–C, Figs. 4 and 7 (see [`ftarm::analysis::trajectory`]).

use crate::out::outln;
use clap::{Args, ValueEnum};

use ftarm::analysis::trajectory::{
    Mode, TrajectoryConfig, TrajectoryPoint, TrajectoryResult, trajectory,
};
use ftarm::error::Result;
use ftarm::study::merge::Merged;
use ftarm::study::trajectory::TrajectoryStudy;

use crate::args::{DesignArgs, RunOptions, finite_f64, flag_named, print_json};
use crate::progress::write_file;
use crate::sharding::{Outputs, run_study};
use crate::studies::Rendered;
use crate::svg::{Series, check_plot_path, line_chart, stack, write_plot};

/// Axis of motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Axis {
    /// Base x axis.
    X,
    /// Base y axis.
    Y,
    /// Base z axis.
    Z,
}

/// Which maximisation of K.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TrajectoryMode {
    /// Over all self-motion manifolds (Fig. 4).
    Global,
    /// ∇K following on the current manifold (Fig. 7).
    Local,
}

/// Arguments of `ftarm trajectory`.
#[derive(Debug, Args)]
pub struct TrajectoryArgs {
    /// Robot and design configuration.
    #[command(flatten)]
    pub design: DesignArgs,
    /// Axis of motion.
    #[arg(long, value_enum, default_value = "x")]
    pub axis: Axis,
    /// Which maximisation of K.
    #[arg(long, value_enum, default_value = "global")]
    pub mode: TrajectoryMode,
    /// First offset from the design point, m.
    #[arg(long, default_value = "-6", allow_hyphen_values = true, value_parser = finite_f64)]
    pub from: f64,
    /// Last offset, m.
    #[arg(long, default_value = "3", allow_hyphen_values = true, value_parser = finite_f64)]
    pub to: f64,
    /// Spacing of the points, m.
    #[arg(long, default_value = "0.1", value_parser = finite_f64)]
    pub step: f64,
    /// Random IK starts per point (global mode).
    #[arg(long, default_value_t = 24)]
    pub starts: usize,
    /// Seed and worker threads.
    #[command(flatten)]
    pub run: RunOptions,
    /// Print a JSON summary (with every point) on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write every point to this CSV file.
    #[arg(long)]
    pub csv: Option<String>,
    /// Draw K and ‖Δθ‖ against the offset (Fig. 4 / Fig. 7) into this file (SVG, or PNG at
    /// twice the size, by its extension).
    #[arg(long)]
    pub plot: Option<String>,
}

/// The core's parameters of `a`, refused by [`TrajectoryConfig::check`] under the option
/// names.
pub fn config(a: &TrajectoryArgs) -> Result<TrajectoryConfig> {
    let config = TrajectoryConfig {
        axis: match a.axis {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        },
        from: a.from,
        to: a.to,
        step: a.step,
        mode: match a.mode {
            TrajectoryMode::Global => Mode::Global,
            TrajectoryMode::Local => Mode::Local,
        },
        starts: a.starts,
        seed: a.run.seed,
        ..TrajectoryConfig::default()
    };
    config.check().map_err(flag_named)?;
    Ok(config)
}

/// K and ‖Δθ‖ against the offset (Fig. 4 / Fig. 7).
fn plot(res: &TrajectoryResult) -> String {
    let k = Series {
        name: format!("K, {} axis", res.axis),
        points: res
            .points
            .iter()
            .map(|p| (p.offset, if p.reachable { p.k } else { f64::NAN }))
            .collect(),
    };
    let d = Series {
        name: format!("|dtheta|, {} axis", res.axis),
        points: res
            .points
            .iter()
            .map(|p| (p.offset, p.delta_theta.unwrap_or(f64::NAN)))
            .collect(),
    };
    let title = format!("max K along the {} axis ({:?} mode)", res.axis, res.mode);
    stack(&[
        line_chart(&title, "distance from the design point [m]", "K", &[k]),
        line_chart(
            "change of configuration",
            "distance from the design point [m]",
            "|dtheta| [rad]",
            &[d],
        ),
    ])
}

/// The summary of a trajectory: the point nearest offset 0, the point of largest K, the
/// largest ‖Δθ‖ and the number of reachable points.
struct Summary<'a> {
    at_zero: Option<&'a TrajectoryPoint>,
    best: Option<&'a TrajectoryPoint>,
    max_dtheta: f64,
    reachable: usize,
}

impl<'a> Summary<'a> {
    fn of(res: &'a TrajectoryResult) -> Self {
        Self {
            at_zero: res
                .points
                .iter()
                .min_by(|x, y| x.offset.abs().total_cmp(&y.offset.abs())),
            best: res.points.iter().max_by(|x, y| x.k.total_cmp(&y.k)),
            max_dtheta: res
                .points
                .iter()
                .filter_map(|p| p.delta_theta)
                .fold(0.0_f64, f64::max),
            reachable: res.points.iter().filter(|p| p.reachable).count(),
        }
    }
}

/// The `--json` summary, with every point.
fn to_json(
    config: &TrajectoryConfig,
    robot: &str,
    res: &TrajectoryResult,
    secs: f64,
) -> serde_json::Value {
    let s = Summary::of(res);
    serde_json::json!({
        "robot": robot,
        "seed": config.seed,
        "seconds": secs,
        "axis": res.axis,
        "mode": res.mode,
        "design_k": res.design_k,
        "k_at_design_point": s.at_zero.map(|p| p.k),
        "max_k": s.best.map(|p| p.k),
        "max_k_offset": s.best.map(|p| p.offset),
        "max_delta_theta": s.max_dtheta,
        "reachable_points": s.reachable,
        "points": res.points,
    })
}

/// The text report: the summary, then K and ‖Δθ‖ at every point.
fn print_text(robot: &str, res: &TrajectoryResult, secs: f64) -> Result<()> {
    let s = Summary::of(res);
    outln!(
        "robot {}  axis {}  mode {:?}  {} points, {} reachable  ({secs:.1} s)",
        robot,
        res.axis,
        res.mode,
        res.points.len(),
        s.reachable
    );
    outln!(
        "K at the design configuration {:.6}; K at offset 0 {:.6}; max K {:.6} at offset {:.2} m; max |dtheta| {:.3} rad",
        res.design_k,
        s.at_zero.map_or(0.0, |p| p.k),
        s.best.map_or(0.0, |p| p.k),
        s.best.map_or(0.0, |p| p.offset),
        s.max_dtheta
    );
    outln!("offset      K   |dtheta|");
    for p in &res.points {
        outln!(
            "{:>6.2} {:>8.5} {:>8}",
            p.offset,
            p.k,
            p.delta_theta
                .map_or_else(|| "-".to_owned(), |d| format!("{d:.4}"))
        );
    }
    Ok(())
}

/// Writes the outputs of a trajectory (the run's or the merge's).
fn render(
    out: &Outputs,
    arm: &ftarm::model::robot::Robot,
    config: &TrajectoryConfig,
    res: &TrajectoryResult,
) -> Result<()> {
    let (robot, length_scale) = (arm.name(), arm.length_scale());
    if let Some(path) = &out.csv {
        write_file(
            "--csv",
            path,
            &crate::args::csv_with_length_scale(arm, &res.to_csv()),
        )?;
    }
    if let Some(path) = &out.plot {
        write_plot(path, &plot(res))?;
    }
    if out.json {
        let mut v = to_json(config, robot, res, out.seconds);
        v["length_scale"] = length_scale.into();
        return print_json(&v);
    }
    outln!("{}", crate::args::length_scale_line(arm));
    print_text(robot, res, out.seconds)?;
    Ok(())
}

/// Runs `ftarm trajectory`: the whole line, or (global mode) one shard of its points into a
/// partial file.
pub fn run(a: &TrajectoryArgs) -> Result<()> {
    let (robot, design) = a.design.load()?;
    let config = config(a)?;
    check_plot_path(a.plot.as_deref())?;
    let mut out = Outputs {
        json: a.json,
        csv: a.csv.clone(),
        plot: a.plot.clone(),
        ..Outputs::default()
    };
    let study = TrajectoryStudy {
        robot,
        design,
        config,
    };
    let Some(res) = run_study(&study, &a.run, &mut out, |s, c| {
        trajectory(&s.robot, &s.design, &s.config, c)
    })?
    else {
        return Ok(());
    };
    render(&out, &study.robot, &study.config, &res)
}

impl Rendered for TrajectoryStudy {
    /// The single run's outputs (missing points left out).
    fn render_merged(&self, res: TrajectoryResult, _: &Merged, out: &Outputs) -> Result<()> {
        render(out, &self.robot, &self.config, &res)
    }
}
