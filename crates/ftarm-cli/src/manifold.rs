//! `ftarm manifold`: the whole self-motion manifold through a configuration (see
//! [`ftarm::analysis::self_motion_manifold`]), with K along it, the other components of the same
//! pose and, for comparison, where the eq. 8 stepper ends from the same start.

use crate::out::outln;
use std::fmt::Write as _;

use clap::{Args, ValueEnum};

use ftarm::analysis::self_motion_manifold::{
    Manifold, ManifoldComponent, ManifoldConfig, ManifoldTask, trace_manifold,
};
use ftarm::error::Result;
use ftarm::{Robot, Stepper, StepperConfig};

use crate::args::{DesignArgs, finite_f64, flag_named, print_json};
use crate::progress::{with_progress, write_file};
use crate::svg::{Series, check_plot_path, line_chart, stack, write_plot};
use crate::theta_list::parse_joints;

/// What the end effector holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TaskArg {
    /// The full 6-D pose.
    Pose,
    /// The tool point's position.
    Position,
}

/// Arguments of `ftarm manifold`.
#[derive(Debug, Args)]
pub struct ManifoldArgs {
    /// Robot and start configuration (default: its home).
    #[command(flatten)]
    pub design: DesignArgs,
    /// What the end effector holds.
    #[arg(long, value_enum, default_value = "pose")]
    pub task: TaskArg,
    /// IK starts searching for the other components of the same pose.
    #[arg(long, default_value_t = 0)]
    pub starts: usize,
    /// ρ of ρK + I.
    #[arg(long, default_value = "1", value_parser = finite_f64)]
    pub rho: f64,
    /// Largest step along the curve, rad.
    #[arg(long, default_value = "0.05", value_parser = finite_f64)]
    pub step: f64,
    /// Locked joints, 1-based (e.g. 4 or 4,5).
    #[arg(long)]
    pub lock: Option<String>,
    /// Seed of the IK starts.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Print a JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write every point of every component to this CSV file.
    #[arg(long)]
    pub csv: Option<String>,
    /// Draw K and every fσm along the first component (SVG, or PNG by the extension).
    #[arg(long)]
    pub plot: Option<String>,
}

fn deg(theta: &[f64]) -> Vec<f64> {
    theta.iter().map(|t| t.to_degrees()).collect()
}

fn component_json(c: &ManifoldComponent) -> serde_json::Value {
    let (k_max, k_min, k_mean) = c.k_stats();
    let best = &c.best;
    serde_json::json!({
        "closed": c.closed,
        "sampled": c.sampled,
        "ends": c.ends.map(|e| e.describe()),
        "points": c.points.len(),
        "length": c.length(),
        "k_max": k_max,
        "k_min": k_min,
        "k_mean": k_mean,
        "theta_deg_at_k_max": deg(&best.theta),
        "s_at_k_max": best.s,
        "k_at_start": c.points[c.start].k,
    })
}

fn to_csv(m: &Manifold) -> String {
    let n = m.components[0].points[0].theta.len();
    let mut out = String::from("component,s,k,isotropy,objective,worst_joint");
    for f in 1..=n {
        let _ = write!(out, ",sigma_fail_{f}");
    }
    for j in 1..=n {
        let _ = write!(out, ",theta{j}_deg");
    }
    out.push('\n');
    for (i, c) in m.components.iter().enumerate() {
        for p in &c.points {
            let _ = write!(
                out,
                "{i},{},{},{},{},{}",
                p.s,
                p.k,
                p.isotropy,
                p.objective,
                p.worst + 1
            );
            for x in p.sigma_fail.iter().chain(&deg(&p.theta)) {
                let _ = write!(out, ",{x}");
            }
            out.push('\n');
        }
    }
    out
}

/// K and every fσm along the first component; the worst failure's band is where its fσm is K.
fn plot(m: &Manifold, robot: &Robot) -> String {
    let c = &m.components[0];
    let xs = |f: &dyn Fn(&ftarm::analysis::self_motion_manifold::ManifoldPoint) -> f64| {
        c.points.iter().map(|p| (p.s, f(p))).collect::<Vec<_>>()
    };
    let k = Series {
        name: "K".into(),
        points: xs(&|p| p.k),
    };
    let objective = Series {
        name: "rho K + I".into(),
        points: xs(&|p| p.objective),
    };
    let mut failures = vec![Series {
        name: "K".into(),
        points: xs(&|p| p.k),
    }];
    for f in 0..robot.dof() {
        failures.push(Series {
            name: format!("{} locked", robot.joint_name(f)),
            points: xs(&|p| p.sigma_fail[f]),
        });
    }
    let kind = if c.closed { "closed loop" } else { "open arc" };
    stack(&[
        line_chart(
            &format!(
                "K along the self-motion manifold ({kind}, {} points)",
                c.points.len()
            ),
            "joint-space arc length s [rad]",
            "K",
            &[k, objective],
        ),
        line_chart(
            "every fsigma_m along it (K is the lowest)",
            "joint-space arc length s [rad]",
            "fsigma_m",
            &failures,
        ),
    ])
}

/// The robot, the configuration and the checked tracing parameters (every check `run` makes
/// before any work).
pub fn prepare(a: &ManifoldArgs) -> Result<(Robot, Vec<f64>, ManifoldConfig)> {
    let (robot, theta) = a.design.load()?;
    let locked = match &a.lock {
        Some(text) => parse_joints(text, robot.dof(), "--lock")?,
        None => Vec::new(),
    };
    let config = ManifoldConfig {
        task: match a.task {
            TaskArg::Pose => ManifoldTask::Pose,
            TaskArg::Position => ManifoldTask::Position,
        },
        rho: a.rho,
        step: a.step,
        starts: a.starts,
        seed: a.seed,
        locked,
        ..ManifoldConfig::default()
    };
    config.check(&robot).map_err(flag_named)?;
    check_plot_path(a.plot.as_deref())?;
    Ok((robot, theta, config))
}

/// Runs `ftarm manifold`.
pub fn run(a: &ManifoldArgs) -> Result<()> {
    let (robot, theta, config) = prepare(a)?;
    let locked = config.locked.clone();
    let t0 = std::time::Instant::now();
    let m = with_progress("manifold", None, |c| {
        trace_manifold(&robot, &theta, &config, c)
    })?;
    let secs = t0.elapsed().as_secs_f64();
    let mut stepper = Stepper::new(
        robot.clone(),
        theta.clone(),
        &locked,
        StepperConfig {
            rho: a.rho,
            ..StepperConfig::default()
        },
    )
    .map_err(flag_named)?;
    let _ = stepper.run(100_000, |_| false);
    let stepper_k = stepper.measures().k;
    let stepper_theta = deg(stepper.theta());
    if let Some(path) = &a.csv {
        write_file(
            "--csv",
            path,
            &crate::args::csv_with_length_scale(&robot, &to_csv(&m)),
        )?;
    }
    if let Some(path) = &a.plot {
        write_plot(path, &plot(&m, &robot))?;
    }
    if a.json {
        return print_json(&serde_json::json!({
            "robot": robot.name(),
            "length_scale": robot.length_scale(),
            "theta_deg": deg(&theta),
            "nullity": m.nullity,
            "note": m.note,
            "seconds": secs,
            "components": m.components.iter().map(component_json).collect::<Vec<_>>(),
            "stepper": { "k": stepper_k, "theta_deg": stepper_theta },
        }));
    }
    outln!(
        "robot {}  self-motion manifold of dimension {}  ({secs:.3} s)",
        robot.name(),
        m.nullity
    );
    outln!("{}", crate::args::length_scale_line(&robot));
    if let Some(note) = &m.note {
        outln!("{note}");
    }
    for (i, c) in m.components.iter().enumerate() {
        let (k_max, k_min, k_mean) = c.k_stats();
        let best = &c.best;
        outln!(
            "component {i}: {} ({} points, length {:.3} rad)  K max {k_max:.6} min {k_min:.6} mean {k_mean:.6}; best at θ = [{}]°",
            if c.closed {
                "closed loop".to_owned()
            } else if c.sampled {
                "samples".to_owned()
            } else {
                format!(
                    "open arc: {} … {}",
                    c.ends[0].describe(),
                    c.ends[1].describe()
                )
            },
            c.points.len(),
            c.length(),
            deg(&best.theta)
                .iter()
                .map(|d| format!("{d:.1}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    outln!(
        "the eq. 8 stepper from the same start ends at K = {stepper_k:.6}, θ = [{}]°",
        stepper_theta
            .iter()
            .map(|d| format!("{d:.1}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    Ok(())
}
