//! `ftarm survive`: would a task have survived one locked-joint failure?
//! ([`ftarm::analysis::survival`]): for each plan, the survival map of failure time × joint,
//! the per-joint survival shares and P(completion | one locked failure).

use std::fmt::Write as _;

use clap::Args;
use nalgebra::Vector3;

use ftarm::analysis::survival::{Plan, Survival, SurvivalConfig, SurvivalResult, SurvivalTask};
use ftarm::error::{Error, Result, shown};
use ftarm::io::task_path_text::{path_from_csv, path_from_json};
use ftarm::model::joint_angles::OutsideLimits;
use ftarm::model::robot::Robot;
use ftarm::solvers::task_path::{MAX_PATH_SAMPLES, TaskPath};
use ftarm::study::merge::Merged;
use ftarm::task_space::TaskSpace;

use crate::args::{DesignArgs, RunOptions, finite_f64, flag_named, print_json};
use crate::out::outln;
use crate::recording::RecordedRun;
use crate::sharding::{Outputs, run_study};
use crate::studies::Rendered;
use crate::svg::{check_plot_path, escape, write_plot};
use crate::theta_list::parse_list;

/// The largest task-path file read (bytes).
const MAX_PATH_BYTES: usize = 64 << 20;

/// Arguments of `ftarm survive`.
#[derive(Debug, Args)]
pub struct SurviveArgs {
    /// Robot and start configuration (default: its home).
    #[command(flatten)]
    pub design: DesignArgs,
    /// The task: a straight line from the start's tool point by "dx,dy,dz" (m).
    #[arg(long, allow_hyphen_values = true)]
    pub line: Option<String>,
    /// The task: a circular arc from the start's tool point, "cx,cy,cz,angle_deg": the centre
    /// relative to the tool point (m) and the angle turned about --arc-axis.
    #[arg(long, allow_hyphen_values = true)]
    pub arc: Option<String>,
    /// The axis of --arc, "ax,ay,az".
    #[arg(long, default_value = "0,0,1", allow_hyphen_values = true)]
    pub arc_axis: String,
    /// --line and --arc: the task's duration, s.
    #[arg(long, default_value = "1", value_parser = finite_f64)]
    pub duration: f64,
    /// --line and --arc: the path's samples (2–100000).
    #[arg(long, default_value_t = 101)]
    pub samples: usize,
    /// The task: a Cartesian path file, CSV (t,x,y,z[,qw,qx,qy,qz]) or JSON; docs/survival.md.
    #[arg(long)]
    pub path: Option<String>,
    /// The task: a recorded run (its tool path; the recorded motion is the plan `recorded`).
    #[command(flatten)]
    pub recorded: RecordedRun,
    /// The task space: planar, position or pose (default: planar for a planar arm, else pose).
    #[arg(long)]
    pub task: Option<String>,
    /// The plans, "pinv,gradient,…" of recorded, pinv, gradient, optimal, or all.
    #[arg(long, default_value = "all")]
    pub plan: String,
    /// Each joint's relative failure probability "p1,…,pn" (default: equal).
    #[arg(long)]
    pub failure_prob: Option<String>,
    /// Failure times, equally spaced over the samples (default: every sample).
    #[arg(long)]
    pub times: Option<usize>,
    /// Joint speed limits "v1,…,vn", °/s (default: none).
    #[arg(long)]
    pub speed_limits_deg: Option<String>,
    /// ρ of the gradient plan's ρK + I (eq. 8).
    #[arg(long, default_value = "1", value_parser = finite_f64)]
    pub rho: f64,
    /// The gradient plan's largest self-motion per sample, degrees.
    #[arg(long, default_value = "1", value_parser = finite_f64)]
    pub gradient_step_deg: f64,
    /// Self-motion points per sample of the optimal plan (1–4096).
    #[arg(long, default_value_t = 64)]
    pub manifold_points: usize,
    /// The optimal plan's largest change of any joint between samples, degrees.
    #[arg(long, default_value = "10", value_parser = finite_f64)]
    pub max_plan_step_deg: f64,
    /// Seed and worker threads.
    #[command(flatten)]
    pub run: RunOptions,
    /// Print the result as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write every map entry (plan, joint, failure time, completed, failed at, reason) to this CSV.
    #[arg(long)]
    pub csv: Option<String>,
    /// Draw the maps as heatmaps (time × joint) side by side, K(t) under each (SVG, or PNG).
    #[arg(long)]
    pub plot: Option<String>,
}

/// Three numbers "x,y,z" of `what`.
fn vector(text: &str, what: &str) -> Result<Vector3<f64>> {
    let v = parse_list(text, what)?;
    match v.as_slice() {
        &[x, y, z] => Ok(Vector3::new(x, y, z)),
        _ => Err(Error::invalid(
            what,
            format!("expected x,y,z, got {} values", v.len()),
        )),
    }
}

/// The task path, the start configuration and the recorded motion `a` names.
fn task(a: &SurviveArgs, robot: &Robot, theta: Vec<f64>, space: TaskSpace) -> Result<SurvivalTask> {
    let given = [
        a.line.is_some(),
        a.arc.is_some(),
        a.path.is_some(),
        a.recorded.source().is_some(),
    ];
    if given.iter().filter(|g| **g).count() != 1 {
        return Err(Error::invalid(
            "--line",
            "give one task: --line, --arc, --path, --joint-trajectory or --bag",
        ));
    }
    if let Some(text) = &a.line {
        let offset = vector(text, "--line")?;
        let path = TaskPath::line(robot, space, &theta, offset, a.duration, a.samples)?;
        return Ok((path, theta, None));
    }
    if let Some(text) = &a.arc {
        let v = parse_list(text, "--arc")?;
        let &[cx, cy, cz, angle] = v.as_slice() else {
            return Err(Error::invalid(
                "--arc",
                format!("expected cx,cy,cz,angle_deg, got {} values", v.len()),
            ));
        };
        let axis = vector(&a.arc_axis, "--arc-axis")?;
        let path = TaskPath::arc(
            robot,
            space,
            &theta,
            (Vector3::new(cx, cy, cz), axis),
            angle.to_radians(),
            a.duration,
            a.samples,
        )?;
        return Ok((path, theta, None));
    }
    if let Some(file) = &a.path {
        if file.trim().is_empty() {
            return Err(Error::invalid(
                "--path",
                "names no file (the path is empty)",
            ));
        }
        let text = ftarm::file::read_limited(file, "task path", MAX_PATH_BYTES)?;
        let parse = if text.trim_start().starts_with('{') {
            path_from_json
        } else {
            path_from_csv
        };
        return Ok((parse(&text, file, space)?, theta, None));
    }
    let traj = a.recorded.read(robot, OutsideLimits::Refuse)?;
    let path = TaskPath::of_joint_path(robot, space, traj.t(), traj.theta())?;
    let recorded = traj.theta().to_vec();
    Ok((path, recorded[0].clone(), Some(recorded)))
}

/// The option that gave the task path.
fn path_option(a: &SurviveArgs) -> &'static str {
    if a.line.is_some() {
        "--line"
    } else if a.arc.is_some() {
        "--arc"
    } else if a.recorded.joint_trajectory.is_some() {
        "--joint-trajectory"
    } else if a.recorded.bag.is_some() {
        "--bag"
    } else {
        "--path"
    }
}

/// A core error about the field `path` named by the option that gave the path, and one about
/// `start` by `--theta-deg`.
fn path_named(e: Error, a: &SurviveArgs) -> Error {
    if !matches!(e.field_name(), Some("path" | "start")) {
        return e;
    }
    e.spelled(&|f| match f {
        "path" => path_option(a).to_owned(),
        "start" => "--theta-deg".to_owned(),
        other => crate::args::flag(other),
    })
}

/// Everything `run` checks before any work: the outputs, the robot, the task and the
/// configuration.
pub fn prepare(a: &SurviveArgs) -> Result<(SurvivalConfig, Robot, Outputs)> {
    checked(a).map_err(|e| path_named(e, a))
}

fn checked(a: &SurviveArgs) -> Result<(SurvivalConfig, Robot, Outputs)> {
    if let Some(out) = &a.csv {
        let inputs: Vec<&str> = [a.path.as_deref(), a.recorded.source()]
            .into_iter()
            .flatten()
            .collect();
        ftarm::file::refuse_overwriting_inputs(&[("--csv", out.as_str())], &inputs)?;
    }
    check_plot_path(a.plot.as_deref())?;
    crate::progress::check_threads(a.run.threads)?;
    if a.duration <= 0.0 {
        return Err(Error::invalid(
            "--duration",
            format!(
                "must be a positive number of seconds, got {}",
                shown(a.duration)
            ),
        ));
    }
    if !(2..=MAX_PATH_SAMPLES).contains(&a.samples) {
        return Err(Error::invalid(
            "--samples",
            format!(
                "must be between 2 and {MAX_PATH_SAMPLES}, got {}",
                a.samples
            ),
        ));
    }
    let (robot, theta) = a.design.load()?;
    if a.recorded.source().is_some() && a.design.theta.theta_deg.is_some() {
        return Err(Error::invalid(
            "--theta-deg",
            "a recorded run starts where it was recorded; leave --theta-deg out",
        ));
    }
    let space = match &a.task {
        Some(t) => TaskSpace::parse(t).map_err(flag_named)?,
        None if TaskSpace::Planar.check(&robot).is_ok() => TaskSpace::Planar,
        None => TaskSpace::Pose,
    };
    let (path, start, recorded) = task(a, &robot, theta, space).map_err(flag_named)?;
    let per_joint = |text: &Option<String>, what: &str| -> Result<Option<Vec<f64>>> {
        text.as_deref().map(|t| parse_list(t, what)).transpose()
    };
    let config = SurvivalConfig {
        plans: Plan::parse_list(&a.plan, recorded.is_some())?,
        failure_prob: per_joint(&a.failure_prob, "--failure-prob")?,
        times: a.times,
        speed_limits_deg: per_joint(&a.speed_limits_deg, "--speed-limits-deg")?,
        rho: a.rho,
        gradient_step_deg: a.gradient_step_deg,
        manifold_points: a.manifold_points,
        max_plan_step_deg: a.max_plan_step_deg,
        seed: a.run.seed,
        ..SurvivalConfig::new(path, start, recorded)
    };
    config.check(&robot).map_err(flag_named)?;
    let out = Outputs {
        json: a.json,
        csv: a.csv.clone(),
        plot: a.plot.clone(),
        ..Outputs::default()
    };
    a.run.shard.plan(&out)?;
    Ok((config, robot, out))
}

/// Runs `ftarm survive`.
pub fn run(a: &SurviveArgs) -> Result<()> {
    let t0 = std::time::Instant::now();
    let (config, robot, mut out) = prepare(a)?;
    let study = crate::progress::with_progress("survive: plans", a.run.threads, |c| {
        Survival::prepare(robot, config, c)
    })
    .map_err(|e| path_named(flag_named(e), a))?;
    let Some(res) = run_study(&study, &a.run, &mut out, |s, c| s.whole(c))? else {
        return Ok(());
    };
    // The plans' preparation counts too.
    out.seconds = a.run.shard.seconds(t0);
    render(&out, &study, &res)
}

impl Rendered for Survival {
    const LABEL: &'static str = "survive";

    fn render_merged(&self, res: SurvivalResult, _: &Merged, out: &Outputs) -> Result<()> {
        render(out, self, &res)
    }
}

/// θ in degrees.
fn degrees(theta: &[Vec<f64>]) -> Vec<Vec<f64>> {
    theta
        .iter()
        .map(|q| q.iter().map(|x| x.to_degrees()).collect())
        .collect()
}

/// The `--json` document.
fn to_json(run: &Survival, res: &SurvivalResult, seconds: f64) -> serde_json::Value {
    let plans: Vec<serde_json::Value> = res
        .plans
        .iter()
        .map(|p| {
            let mut v = serde_json::json!({
                "plan": p.plan.name(),
                "p_completion": p.p_completion,
                "per_joint": p.per_joint,
                "map": p.map,
                "theta_deg": degrees(&p.theta),
                "k": p.k,
            });
            if let Some(e) = &p.error {
                v["error"] = serde_json::json!(e);
            }
            v
        })
        .collect();
    let path = &run.config.path;
    serde_json::json!({
        "robot": run.arm.robot.name(),
        "task": path.space.name(),
        "samples": path.len(),
        "t": path.times(),
        "failure_times": res.failure_times,
        "failure_weights": res.weights,
        "plans": plans,
        "seconds": seconds,
    })
}

/// Every map entry, one row each.
fn to_csv(res: &SurvivalResult) -> String {
    let mut s = String::from("plan,joint,failure_time_s,completed,failed_at_s,reason\n");
    for p in &res.plans {
        for (f, row) in p.map.iter().enumerate() {
            for (e, t) in row.iter().zip(&res.failure_times) {
                let _ = writeln!(
                    s,
                    "{},{},{t},{},{},\"{}\"",
                    p.plan.name(),
                    f + 1,
                    u8::from(e.completed),
                    e.failed_at.map_or(String::new(), |x| x.to_string()),
                    e.reason.as_deref().unwrap_or_default().replace('"', "'")
                );
            }
        }
    }
    s
}

/// The maps side by side (rows: joints; columns: failure times; green completed, red failed),
/// K(t) of each plan under its map.
fn plot(run: &Survival, res: &SurvivalResult) -> String {
    let n = run.arm.dof();
    let (cw, mh, kh, gap, left, top) = (260.0, 24.0 * n as f64, 120.0, 40.0, 60.0, 60.0);
    let count = res.plans.len() as f64;
    let width = left + count * (cw + gap) + 20.0;
    let height = top + mh + 40.0 + kh + 60.0;
    let mut s = String::new();
    let title = format!(
        "{}: survival of one locked joint along the {} task",
        run.arm.robot.name(),
        run.config.path.space.name()
    );
    crate::svg::open(&mut s, width, height, width / 2.0, &title);
    let times = &res.failure_times;
    let t = run.config.path.times();
    let (t0, t1) = (t[0], t[t.len() - 1]);
    for (p, plan) in res.plans.iter().enumerate() {
        let x0 = left + p as f64 * (cw + gap);
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{}: P = {:.3}</text>"#,
            x0 + cw / 2.0,
            top - 10.0,
            escape(plan.plan.name()),
            plan.p_completion
        );
        if let Some(e) = &plan.error {
            let _ = writeln!(
                s,
                r#"<text x="{x0}" y="{}" font-size="10">{}</text>"#,
                top + 14.0,
                escape(&e.chars().take(60).collect::<String>())
            );
            continue;
        }
        let w = cw / times.len() as f64;
        for (f, row) in plan.map.iter().enumerate() {
            for (k, e) in row.iter().enumerate() {
                let colour = if e.completed { "#4575b4" } else { "#f08a24" };
                let _ = writeln!(
                    s,
                    r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="22" fill="{colour}"/>"#,
                    x0 + k as f64 * w,
                    top + 24.0 * f as f64,
                    w + 0.05
                );
            }
            if p == 0 {
                let _ = writeln!(
                    s,
                    r#"<text x="{}" y="{}" text-anchor="end">joint {}</text>"#,
                    x0 - 6.0,
                    top + 24.0 * f as f64 + 15.0,
                    f + 1
                );
            }
        }
        // K(t) under the map.
        let ky = top + mh + 40.0;
        let kmax = plan.k.iter().copied().fold(0.0, f64::max).max(1e-12);
        let pts: Vec<String> = plan
            .k
            .iter()
            .zip(t)
            .map(|(k, ti)| {
                format!(
                    "{:.2},{:.2}",
                    x0 + cw * (ti - t0) / (t1 - t0),
                    ky + kh * (1.0 - k / kmax)
                )
            })
            .collect();
        let _ = writeln!(
            s,
            r##"<rect x="{x0}" y="{ky}" width="{cw}" height="{kh}" fill="none" stroke="black"/><polyline fill="none" stroke="#1f77b4" stroke-width="1.5" points="{}"/>"##,
            pts.join(" ")
        );
        let _ = writeln!(
            s,
            r#"<text x="{x0}" y="{}" font-size="10">K(t), max {kmax:.4}; t from {} to {} s</text>"#,
            ky + kh + 16.0,
            shown(t0),
            shown(t1)
        );
    }
    let ly = height - 24.0;
    let _ = writeln!(
        s,
        r##"<rect x="{left}" y="{}" width="14" height="14" fill="#4575b4"/><text x="{}" y="{ly}">completed</text><rect x="{}" y="{}" width="14" height="14" fill="#f08a24"/><text x="{}" y="{ly}">failed (joint locked at that time)</text>"##,
        ly - 12.0,
        left + 20.0,
        left + 110.0,
        ly - 12.0,
        left + 130.0
    );
    s.push_str("</svg>\n");
    s
}

/// Writes the outputs of a run (or a merge).
fn render(out: &Outputs, run: &Survival, res: &SurvivalResult) -> Result<()> {
    if let Some(path) = &out.csv {
        crate::progress::write_file("--csv", path, &to_csv(res))?;
    }
    if let Some(path) = &out.plot {
        write_plot(path, &plot(run, res))?;
    }
    if out.json {
        return print_json(&to_json(run, res, out.seconds));
    }
    let path = &run.config.path;
    outln!(
        "robot {}  task {}  {} samples over {} s  {} failure times × {} joints  ({:.1} s)",
        run.arm.robot.name(),
        path.space.name(),
        path.len(),
        shown(path.times()[path.len() - 1] - path.times()[0]),
        res.failure_times.len(),
        run.arm.dof(),
        out.seconds
    );
    for p in &res.plans {
        if let Some(e) = &p.error {
            outln!("{:<9} {e}", p.plan.name());
            continue;
        }
        let shares: Vec<String> = p.per_joint.iter().map(|s| format!("{s:.3}")).collect();
        outln!(
            "{:<9} P(completion | one locked failure) = {:.4}   per joint: {}",
            p.plan.name(),
            p.p_completion,
            shares.join(" ")
        );
    }
    Ok(())
}
