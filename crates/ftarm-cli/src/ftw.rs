//! `ftarm ftw`: the failure-tolerant workspace under artificial joint limits
//! ([`ftarm::analysis::ftw`]): W(A), FTW(A), their ratio and per joint the part lost to its
//! failure; `--optimize` searches the limits that maximise FTW(A)
//! ([`ftarm::analysis::ftw_optimize`]).

use std::fmt::Write as _;

use clap::Args;

use ftarm::analysis::ftw::{FtwConfig, FtwResult, ftw, physical_limits_deg};
use ftarm::analysis::ftw_optimize::{FtwOptimizeConfig, FtwOptimum, optimize_limits};
use ftarm::error::{Error, Result};
use ftarm::model::robot::Robot;
use ftarm::study::ftw::FtwStudy;
use ftarm::study::merge::Merged;
use ftarm::task_space::TaskSpace;

use crate::args::{ChainArgs, RunOptions, finite_f64, flag_named, print_json};
use crate::out::outln;
use crate::progress::with_progress;
use crate::sharding::{Outputs, run_study};
use crate::studies::Rendered;
use crate::svg::{check_plot_path, escape, write_plot};

/// Arguments of `ftarm ftw`.
#[derive(Debug, Args)]
pub struct FtwArgs {
    /// A preset (planar3r, panda, iiwa7, …), a robot JSON file or a URDF file.
    #[arg(long, default_value = "planar3r")]
    pub robot: String,
    /// The chain of a URDF robot.
    #[command(flatten)]
    pub chain: ChainArgs,
    /// The task: planar (x, y; every joint axis parallel to z), position (x, y, z) or pose
    /// (default: planar for a planar arm, else position).
    #[arg(long)]
    pub task: Option<String>,
    /// Artificial limits "a1:b1,a2:b2,…" in degrees, one interval per joint, inside the
    /// physical limits (default: the physical limits; [−180, 180] for a continuous joint).
    #[arg(long, allow_hyphen_values = true)]
    pub limits_deg: Option<String>,
    /// Cells per side N (planar: N², 2–2048; position and pose: N³, 2–128; default 128 / 16).
    #[arg(long)]
    pub resolution: Option<usize>,
    /// Lock angles sampled per joint, both ends of A_f included (2–4096).
    #[arg(long, default_value_t = 32)]
    pub lock_samples: usize,
    /// Orientations per cell, Haar-uniform (pose task; 1–1024).
    #[arg(long, default_value_t = 8)]
    pub orientations: usize,
    /// Seeded IK starts per test where no closed form applies (1–1024).
    #[arg(long, default_value_t = 8)]
    pub ik_starts: usize,
    /// Sample the lock angles only; do not search for the critical angle between samples.
    #[arg(long)]
    pub no_refine: bool,
    /// Search the artificial limits that maximise FTW(A), starting from --limits-deg.
    #[arg(long)]
    pub optimize: bool,
    /// --optimize: the first step of the compass search, degrees.
    #[arg(long, default_value = "8", value_parser = finite_f64)]
    pub step_deg: f64,
    /// --optimize: stop once the step is below this, degrees.
    #[arg(long, default_value = "0.5", value_parser = finite_f64)]
    pub min_step_deg: f64,
    /// --optimize: the most FTW runs (1–10000).
    #[arg(long, default_value_t = 200)]
    pub max_evaluations: usize,
    /// Seed and worker threads.
    #[command(flatten)]
    pub run: RunOptions,
    /// Print a JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write every cell (index, centre, in W(A), in FTW(A), lost per joint) to this CSV.
    #[arg(long)]
    pub csv: Option<String>,
    /// Draw W(A), FTW(A) and the per-joint losses (planar: the map; else the layer at the
    /// base's height) into this file (SVG, or PNG at twice the size).
    #[arg(long)]
    pub plot: Option<String>,
}

/// A core error named like the option: `limits_deg[2]` → `--limits-deg`, `task` → `--task`.
fn option_named(e: Error) -> Error {
    match e {
        Error::Invalid { what, why } if what.starts_with("limits_deg") => Error::Invalid {
            what: "--limits-deg".into(),
            why,
        },
        other => flag_named(other),
    }
}

/// The intervals of `--limits-deg` "a1:b1,a2:b2,…".
fn parse_limits(text: &str) -> Result<Vec<[f64; 2]>> {
    let bad = |why: String| Error::invalid("--limits-deg", why);
    if text.len() > 64 * 1024 {
        return Err(bad("is longer than 64 KiB".into()));
    }
    text.split(',')
        .enumerate()
        .map(|(i, part)| {
            let (a, b) = part.split_once(':').ok_or_else(|| {
                bad(format!(
                    "interval {} '{}' is not a:b",
                    i + 1,
                    part.trim().escape_debug()
                ))
            })?;
            let num = |s: &str| {
                s.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| {
                        bad(format!(
                            "interval {}: '{}' is not a finite number",
                            i + 1,
                            s.trim().escape_debug()
                        ))
                    })
            };
            Ok([num(a)?, num(b)?])
        })
        .collect()
}

/// The core's configuration of `a` on `robot`, refused under the option names.
pub fn config(a: &FtwArgs, robot: &Robot) -> Result<FtwConfig> {
    let task = match &a.task {
        Some(t) => TaskSpace::parse(t).map_err(option_named)?,
        None if TaskSpace::Planar.check(robot).is_ok() => TaskSpace::Planar,
        None => TaskSpace::Position,
    };
    let limits = match &a.limits_deg {
        Some(t) => parse_limits(t)?,
        None => physical_limits_deg(robot),
    };
    let base = FtwConfig::new(task, limits);
    let c = FtwConfig {
        resolution: a.resolution.unwrap_or(base.resolution),
        lock_samples: a.lock_samples,
        orientations: a.orientations,
        ik_starts: a.ik_starts,
        refine: !a.no_refine,
        seed: a.run.seed,
        ..base
    };
    c.check(robot).map_err(option_named)?;
    Ok(c)
}

/// The `--json` summary.
fn to_json(
    robot: &Robot,
    config: &FtwConfig,
    res: &FtwResult,
    opt: Option<&FtwOptimum>,
    secs: f64,
) -> serde_json::Value {
    let mut v = serde_json::json!({
        "robot": robot.name(),
        "task": config.task.name(),
        "unit": res.unit(),
        "prefailure_measure": res.prefailure_measure,
        "ftw_measure": res.ftw_measure,
        "ftw_share": res.ftw_share,
        "ftw_empty": res.is_empty(),
        "per_joint_lost": res.per_joint_lost,
        "limits_deg": res.limits_deg,
        "cells": res.cells.len(),
        "cells_in_w": res.cells.iter().flatten().filter(|c| c.reach > 0).count(),
        "cells_in_ftw": res.cells.iter().flatten().filter(|c| c.ftw > 0).count(),
        "cells_computed": res.cells_computed,
        "resolution": config.resolution,
        "cell_size_m": res.grid.cell_size(),
        "half_width_m": res.grid.half_width,
        "lock_samples": config.lock_samples,
        "orientations": config.poses_per_cell(),
        "refined": config.refine,
        "seed": config.seed,
        "seconds": secs,
    });
    if let Some(o) = opt {
        v["start_limits_deg"] = serde_json::json!(o.start_limits_deg);
        v["start_ftw_measure"] = serde_json::json!(o.start_measure);
        v["optimized_limits_deg"] = serde_json::json!(o.limits_deg);
        v["optimized_ftw_measure"] = serde_json::json!(o.measure);
        v["evaluations"] = serde_json::json!(o.evaluations);
    }
    v
}

/// The CSV of every cell.
fn to_csv(res: &FtwResult, n: usize) -> String {
    let mut s = String::from("index,x_m,y_m,z_m,computed,reach,ftw");
    for f in 1..=n {
        let _ = write!(s, ",lost_joint{f}");
    }
    s.push('\n');
    for (i, c) in res.cells.iter().enumerate() {
        let p = res.grid.cell_centre(i);
        let _ = write!(s, "{i},{:.6},{:.6},{:.6}", p[0], p[1], p[2]);
        match c {
            Some(c) => {
                let _ = write!(s, ",1,{},{}", c.reach, c.ftw);
                for l in &c.lost {
                    let _ = write!(s, ",{l}");
                }
            }
            None => {
                s.push_str(",0,,");
                s.push_str(&",".repeat(n));
            }
        }
        s.push('\n');
    }
    s
}

/// The colour of joint f's loss (a qualitative palette), FTW's and "several joints".
const PALETTE: [&str; 8] = [
    "#e6194b", "#4363d8", "#f58231", "#911eb4", "#42d4f4", "#f032e6", "#bfef45", "#9a6324",
];
const FTW_COLOUR: &str = "#2e8b57";
const SEVERAL_COLOUR: &str = "#555555";

/// The map: planar cells, or the layer of a 3-D grid at the base's height.
fn plot(robot: &Robot, res: &FtwResult) -> String {
    let n = res.grid.resolution;
    let size = 560.0;
    let px = size / n as f64;
    let (left, top) = (60.0, 50.0);
    let legend_x = left + size + 24.0;
    let mut s = String::new();
    let title = format!(
        "{}: W(A) {:.4} and FTW(A) {:.4} {} ({:.1} % kept)",
        robot.name(),
        res.prefailure_measure,
        res.ftw_measure,
        res.unit(),
        100.0 * res.ftw_share
    );
    crate::svg::open(
        &mut s,
        legend_x + 240.0,
        top + size + 60.0,
        (left + size) / 2.0,
        &title,
    );
    let layer = n / 2;
    for (i, c) in res.cells.iter().enumerate() {
        let Some(c) = c else { continue };
        if c.reach == 0 || (res.grid.dims == 3 && i / (n * n) != layer) {
            continue;
        }
        let (ix, iy) = (i % n, (i / n) % n);
        let lost: Vec<usize> = (0..c.lost.len()).filter(|&f| c.lost[f] > 0).collect();
        let colour = if c.ftw == c.reach {
            FTW_COLOUR
        } else if lost.len() == 1 {
            PALETTE[lost[0] % PALETTE.len()]
        } else {
            SEVERAL_COLOUR
        };
        let _ = writeln!(
            s,
            r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="{colour}"/>"#,
            left + ix as f64 * px,
            top + size - (iy as f64 + 1.0) * px,
            px + 0.05,
            px + 0.05
        );
    }
    let _ = writeln!(
        s,
        r#"<rect x="{left}" y="{top}" width="{size}" height="{size}" fill="none" stroke="black"/>"#
    );
    let hw = res.grid.half_width;
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">x from {:.2} to {:.2} m{}</text>"#,
        left + size / 2.0,
        top + size + 20.0,
        res.grid.centre[0] - hw,
        res.grid.centre[0] + hw,
        if res.grid.dims == 3 {
            format!(
                ", the layer z = {:.2} m",
                res.grid.cell_centre(layer * n * n)[2]
            )
        } else {
            String::new()
        }
    );
    let _ = writeln!(
        s,
        r#"<text x="18" y="{0}" text-anchor="middle" transform="rotate(-90 18 {0})">y from {1:.2} to {2:.2} m</text>"#,
        top + size / 2.0,
        res.grid.centre[1] - hw,
        res.grid.centre[1] + hw
    );
    let mut entries = vec![(
        FTW_COLOUR.to_owned(),
        "FTW(A): kept after any one lock".to_owned(),
    )];
    for f in 0..res.per_joint_lost.len() {
        entries.push((
            PALETTE[f % PALETTE.len()].to_owned(),
            format!("W(A) lost to joint {} only", f + 1),
        ));
    }
    entries.push((
        SEVERAL_COLOUR.to_owned(),
        "W(A) lost to several joints".into(),
    ));
    for (k, (colour, label)) in entries.iter().enumerate() {
        let y = top + 10.0 + 22.0 * k as f64;
        let _ = writeln!(
            s,
            r#"<rect x="{legend_x}" y="{y}" width="14" height="14" fill="{colour}"/><text x="{}" y="{}">{}</text>"#,
            legend_x + 20.0,
            y + 12.0,
            escape(label)
        );
    }
    s.push_str("</svg>\n");
    s
}

/// Writes the outputs of a run (or a merge).
fn render(
    out: &Outputs,
    robot: &Robot,
    config: &FtwConfig,
    res: &FtwResult,
    opt: Option<&FtwOptimum>,
) -> Result<()> {
    if let Some(path) = &out.csv {
        crate::progress::write_file("--csv", path, &to_csv(res, robot.dof()))?;
    }
    if let Some(path) = &out.plot {
        write_plot(path, &plot(robot, res))?;
    }
    if out.json {
        return print_json(&to_json(robot, config, res, opt, out.seconds));
    }
    let n = config.resolution;
    let grid = if res.grid.dims == 2 {
        format!("{n}×{n}")
    } else {
        format!("{n}×{n}×{n}")
    };
    outln!(
        "robot {}  task {}  {grid} cells of {:.4} m  {} lock angles per joint ({})  ({:.1} s)",
        robot.name(),
        config.task.name(),
        res.grid.cell_size(),
        config.lock_samples,
        if config.refine {
            "critical angles refined"
        } else {
            "sampled only"
        },
        out.seconds
    );
    let limits: Vec<String> = res
        .limits_deg
        .iter()
        .map(|[a, b]| format!("[{a}, {b}]"))
        .collect();
    outln!("artificial limits (°): {}", limits.join(" "));
    let u = res.unit();
    outln!("W(A)    {:.6} {u}", res.prefailure_measure);
    outln!(
        "FTW(A)  {:.6} {u}  ({:.2} % of W(A))",
        res.ftw_measure,
        100.0 * res.ftw_share
    );
    if res.is_empty() {
        outln!("FTW(A) is empty on this grid: no cell stays reachable after every single lock");
    }
    for (f, l) in res.per_joint_lost.iter().enumerate() {
        outln!("lost to a lock of joint {}: {l:.6} {u}", f + 1);
    }
    if let Some(o) = opt {
        let show = |l: &[[f64; 2]]| {
            l.iter()
                .map(|[a, b]| format!("[{a}, {b}]"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        outln!(
            "optimised limits (°): {}  FTW(A) {:.6} {u} (start {:.6} {u} at {}; {} FTW runs)",
            show(&o.limits_deg),
            o.measure,
            o.start_measure,
            show(&o.start_limits_deg),
            o.evaluations
        );
    }
    Ok(())
}

/// Everything `run` checks before any work: the robot, the configuration, the optimiser's
/// settings (checked with or without `--optimize`), the plot path, the threads and the
/// sharding options.
pub fn prepare(a: &FtwArgs) -> Result<(Robot, FtwConfig, FtwOptimizeConfig, Outputs)> {
    let robot = a.chain.load(&a.robot)?;
    let config = config(a, &robot)?;
    let oc = FtwOptimizeConfig {
        step_deg: a.step_deg,
        min_step_deg: a.min_step_deg,
        max_evaluations: a.max_evaluations,
        ..FtwOptimizeConfig::new(config.clone())
    };
    oc.check(&robot).map_err(option_named)?;
    check_plot_path(a.plot.as_deref())?;
    crate::progress::check_threads(a.run.threads)?;
    let out = Outputs {
        json: a.json,
        csv: a.csv.clone(),
        plot: a.plot.clone(),
        ..Outputs::default()
    };
    a.run.shard.plan(&out)?;
    if a.optimize && a.run.shard.partial.is_some() {
        return Err(Error::invalid(
            "--optimize",
            "an optimisation runs whole; it cannot be sharded (--shard/--partial)",
        ));
    }
    Ok((robot, config, oc, out))
}

/// Runs `ftarm ftw`.
pub fn run(a: &FtwArgs) -> Result<()> {
    let (robot, config, oc, mut out) = prepare(a)?;
    if a.optimize {
        let t0 = std::time::Instant::now();
        let opt = with_progress("ftw --optimize", a.run.threads, |c| {
            optimize_limits(&robot, &oc, c)
        })?;
        // The outputs describe the starting design; the optimum is added to them.
        let res = with_progress("ftw", a.run.threads, |c| ftw(&robot, &config, c))?;
        out.seconds = a.run.shard.seconds(t0);
        return render(&out, &robot, &config, &res, Some(&opt));
    }
    let study = FtwStudy { robot, config };
    let Some(res) = run_study(&study, &a.run, &mut out, |s, c| ftw(&s.robot, &s.config, c))? else {
        return Ok(());
    };
    render(&out, &study.robot, &study.config, &res, None)
}

impl Rendered for FtwStudy {
    /// The single run's outputs (cells of missing shards not computed).
    fn render_merged(&self, res: FtwResult, _: &Merged, out: &Outputs) -> Result<()> {
        render(out, &self.robot, &self.config, &res, None)
    }
}
