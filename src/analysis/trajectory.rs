//! §IV.B–C, Figs. 4 and 7: the end effector moves from the design point along the x, y or z
//! axis at constant orientation; at each point the largest K and the change of configuration
//! ‖Δθ‖ from the previous point are recorded, in two modes:
//!
//! - [`Mode::Global`] (Fig. 4, point-to-point tasks): the largest K over all self-motion
//!   manifolds of the pose — IK from random starts, every loop found traced
//!   ([`super::manifold::global_max_k`]); consecutive maxima may lie on different manifolds,
//!   hence the large ‖Δθ‖ jumps of Fig. 4.
//! - [`Mode::Local`] (Fig. 7, trajectory tasks): the arm starts at the design configuration
//!   and is moved along the line in small substeps by the Newton corrector, following ∇K on
//!   its current manifold after each substep and ascending to the local maximum of K at each
//!   point ([`super::manifold::ascend_k`]); it never jumps manifolds.
//!
//! ‖Δθ‖ uses joint differences wrapped to (−π, π].

use nalgebra::{Rotation3, Vector3};
use serde::Serialize;

use super::ik::{NewtonOptions, Task, end_frame, newton, solve_from_starts};
use super::manifold::{AscentOptions, TraceOptions, ascend_k, loop_maxima};
use super::sampling::{config_distance, wrap_angle};
use super::{AnalysisError, Arm, Control, par_map, rng_for};
use crate::frame::Frame;
use crate::pose_error::rotation_vector;
use crate::robot::Robot;

/// How K is maximised at each point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Over all self-motion manifolds (Fig. 4, Table IV's "global measure").
    Global,
    /// On the current manifold by ∇K following from the design configuration (Fig. 7).
    Local,
}

/// The task at fraction `t` ∈ [0, 1] of the straight path from `a` to `b` (linear in
/// position, geodesic in orientation).
pub fn interpolate(a: &Task, b: &Task, t: f64) -> Task {
    match (a, b) {
        (Task::Pose(fa), Task::Pose(fb)) => {
            let w = rotation_vector(&(fb.rotation * fa.rotation.transpose()));
            let r = Rotation3::from_scaled_axis(w * t).into_inner() * fa.rotation;
            Task::Pose(Frame {
                rotation: r,
                translation: fa.translation.lerp(&fb.translation, t),
            })
        }
        (Task::Position(pa), Task::Position(pb)) => Task::Position(pa.lerp(pb, t)),
        _ => *b,
    }
}

/// Options of [`follow_path`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FollowOptions {
    /// Longest substep in position, m.
    pub substep_m: f64,
    /// Longest substep in orientation, rad.
    pub substep_rad: f64,
    /// ∇K ascent iterations after each substep (the ∇K term of §IV.C).
    pub ascent_per_substep: usize,
}

impl Default for FollowOptions {
    fn default() -> Self {
        Self {
            substep_m: 0.05,
            substep_rad: 0.05,
            ascent_per_substep: 4,
        }
    }
}

/// Moves the arm from `theta` (at task `from`) to task `to` along the straight path, keeping
/// it on the current self-motion manifold while following ∇K; then ascends to the local
/// maximum of K at `to`. `None` if the corrector loses the path (a singularity or a pose out of
/// reach on the way).
pub fn follow_path(
    arm: &Arm,
    theta: &[f64],
    from: &Task,
    to: &Task,
    opts: FollowOptions,
) -> Option<(Vec<f64>, f64)> {
    let (dist, angle) = match (from, to) {
        (Task::Pose(fa), Task::Pose(fb)) => (
            (fb.translation - fa.translation).norm(),
            rotation_vector(&(fb.rotation * fa.rotation.transpose())).norm(),
        ),
        (Task::Position(pa), Task::Position(pb)) => ((pb - pa).norm(), 0.0),
        _ => return None,
    };
    let substeps = ((dist / opts.substep_m).max(angle / opts.substep_rad).ceil() as usize).max(1);
    let mut theta = theta.to_vec();
    let small = AscentOptions {
        max_iterations: opts.ascent_per_substep,
        ..AscentOptions::default()
    };
    for s in 1..=substeps {
        let task = interpolate(from, to, s as f64 / substeps as f64);
        let mut next = newton(arm, &task, theta.clone(), NewtonOptions::CORRECT);
        if next.is_none() {
            // Retry in finer pieces before giving up.
            let prev = interpolate(from, to, (s - 1) as f64 / substeps as f64);
            let mut th = theta.clone();
            let mut ok = true;
            for q in 1..=8 {
                let t = interpolate(&prev, &task, f64::from(q) / 8.0);
                match newton(arm, &t, th.clone(), NewtonOptions::CORRECT) {
                    Some(x) => th = x,
                    None => {
                        ok = false;
                        break;
                    }
                }
            }
            next = ok.then_some(th);
        }
        theta = next?;
        if opts.ascent_per_substep > 0 {
            theta = ascend_k(arm, Some(&task), theta, small, None).theta;
        }
    }
    let fin = ascend_k(arm, Some(to), theta, AscentOptions::default(), None);
    Some((fin.theta, fin.k))
}

/// Parameters of [`trajectory`].
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryConfig {
    /// Axis of motion: 0 = x, 1 = y, 2 = z.
    pub axis: usize,
    /// First offset from the design point, m (the paper: −6).
    pub from: f64,
    /// Last offset, m (the paper: 3).
    pub to: f64,
    /// Spacing of the points, m.
    pub step: f64,
    /// Global or local maximisation.
    pub mode: Mode,
    /// Random IK starts per point (global mode).
    pub starts: usize,
    /// Seed.
    pub seed: u64,
    /// Path following (local mode).
    pub follow: FollowOptions,
}

impl Default for TrajectoryConfig {
    fn default() -> Self {
        Self {
            axis: 0,
            from: -6.0,
            to: 3.0,
            step: 0.1,
            mode: Mode::Global,
            starts: 24,
            seed: 1,
            follow: FollowOptions::default(),
        }
    }
}

/// One point of a trajectory.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrajectoryPoint {
    /// Signed distance from the design point along the axis, m.
    pub offset: f64,
    /// End-effector position, m.
    pub position: [f64; 3],
    /// Whether a configuration was found (global: IK succeeded; local: the path was kept).
    pub reachable: bool,
    /// Largest K found (0 when unreachable).
    pub k: f64,
    /// ‖Δθ‖ to the previous point (towards the design point for local mode), rad.
    pub delta_theta: Option<f64>,
    /// The configuration, degrees (wrapped), empty when unreachable.
    pub theta_deg: Vec<f64>,
    /// Distinct IK solutions found (global mode).
    pub solutions: usize,
}

/// Result of [`trajectory`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrajectoryResult {
    /// Axis name.
    pub axis: char,
    /// Mode.
    pub mode: Mode,
    /// K at the design configuration itself (before any ascent).
    pub design_k: f64,
    /// Points in increasing offset.
    pub points: Vec<TrajectoryPoint>,
}

/// The offsets of `config`: multiples of `step` from `from` to `to` (0 is always included
/// when from ≤ 0 ≤ to).
pub fn offsets(config: &TrajectoryConfig) -> Vec<f64> {
    let step = config.step.abs().max(1e-6);
    let lo = (config.from / step - 1e-9).ceil() as i64;
    let hi = (config.to / step + 1e-9).floor() as i64;
    (lo..=hi).map(|i| i as f64 * step).collect()
}

/// Loop maxima within this of the best K count as ties in global mode.
pub const TIE: f64 = 1e-6;

fn nearest_zero(offs: &[f64]) -> usize {
    offs.iter()
        .enumerate()
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .map_or(0, |(i, _)| i)
}

/// Of `maxima`, those within [`TIE`] of the largest K; the one nearest `prev` (or the best).
fn pick(maxima: &[(f64, Vec<f64>)], prev: Option<&[f64]>) -> Option<Vec<f64>> {
    let best = maxima.iter().map(|m| m.0).fold(f64::NEG_INFINITY, f64::max);
    let ties = maxima.iter().filter(|m| m.0 >= best - TIE);
    match prev {
        Some(p) => ties
            .min_by(|a, b| config_distance(&a.1, p).total_cmp(&config_distance(&b.1, p)))
            .map(|m| m.1.clone()),
        None => ties.max_by(|a, b| a.0.total_cmp(&b.0)).map(|m| m.1.clone()),
    }
}

/// Runs the trajectory from `design` (rad) of `robot`; see the module docs.
pub fn trajectory(
    robot: &Robot,
    design: &[f64],
    config: &TrajectoryConfig,
    control: Control<'_>,
) -> Result<TrajectoryResult, AnalysisError> {
    robot.check_theta(design, "design configuration")?;
    let arm = Arm::new(robot.clone());
    let home = end_frame(robot, design);
    let offs = offsets(config);
    let mut dir = Vector3::zeros();
    dir[config.axis.min(2)] = 1.0;
    let task_at = |o: f64| {
        Task::Pose(Frame {
            rotation: home.rotation,
            translation: home.translation + dir * o,
        })
    };
    let mut points: Vec<TrajectoryPoint> = offs
        .iter()
        .map(|&o| {
            let p = home.translation + dir * o;
            TrajectoryPoint {
                offset: o,
                position: [p.x, p.y, p.z],
                reachable: false,
                k: 0.0,
                delta_theta: None,
                theta_deg: Vec::new(),
                solutions: 0,
            }
        })
        .collect();
    let mut thetas: Vec<Option<Vec<f64>>> = vec![None; offs.len()];
    match config.mode {
        Mode::Global => {
            let res = par_map(offs.len(), control, |i| {
                let task = task_at(offs[i]);
                let mut rng = rng_for(config.seed, 0x7A0 + config.axis as u64, i as u64);
                let sols = solve_from_starts(
                    &arm,
                    &task,
                    &[design.to_vec()],
                    config.starts,
                    &mut rng,
                    1e-3,
                );
                let maxima = loop_maxima(&arm, &task, &sols, TraceOptions::default(), None);
                (sols.len(), maxima)
            })?;
            let mut maxima: Vec<Vec<(f64, Vec<f64>)>> = Vec::with_capacity(res.len());
            for (i, (nsol, m)) in res.into_iter().enumerate() {
                points[i].solutions = nsol;
                maxima.push(m);
            }
            // Several loops often share the largest K (the arm's symmetries); of those within
            // TIE of the best, take the one nearest the previous point's choice, walking out
            // from the design point, so ‖Δθ‖ shows real manifold jumps only.
            let zero = nearest_zero(&offs);
            let mut prev: Option<Vec<f64>> = Some(design.to_vec());
            for i in zero..offs.len() {
                prev = pick(&maxima[i], prev.as_deref());
                thetas[i].clone_from(&prev);
            }
            prev = thetas[zero].clone();
            for i in (0..zero).rev() {
                prev = pick(&maxima[i], prev.as_deref());
                thetas[i].clone_from(&prev);
            }
            for i in 0..offs.len() {
                if let Some(th) = &thetas[i] {
                    points[i].reachable = true;
                    points[i].k = arm.k(th);
                }
            }
        }
        Mode::Local => {
            let zero = nearest_zero(&offs);
            let total = offs.len();
            let mut done = 0;
            let start_task = Task::Pose(home);
            // Walk outwards from the point nearest the design point, both ways.
            let mut walk = |indices: Vec<usize>, done: &mut usize| -> Result<(), AnalysisError> {
                let mut cur: Option<(Vec<f64>, Task)> = Some((design.to_vec(), start_task));
                for i in indices {
                    if control.cancelled() {
                        return Err(AnalysisError::Cancelled);
                    }
                    let task = task_at(offs[i]);
                    if let Some((th, from)) = cur.take()
                        && let Some((th2, k)) = follow_path(&arm, &th, &from, &task, config.follow)
                    {
                        points[i].reachable = true;
                        points[i].k = k;
                        thetas[i] = Some(th2.clone());
                        cur = Some((th2, task));
                    }
                    *done += 1;
                    (control.progress)(*done, total);
                }
                Ok(())
            };
            walk((zero..offs.len()).collect(), &mut done)?;
            walk((0..zero).rev().collect(), &mut done)?;
        }
    }
    for i in 0..points.len() {
        if let Some(th) = &thetas[i] {
            points[i].theta_deg = th.iter().map(|t| wrap_angle(*t).to_degrees()).collect();
        }
    }
    // Δθ between neighbours: towards the design point, so local mode measures its own path.
    let zero_off = points
        .iter()
        .map(|p| p.offset.abs())
        .fold(f64::INFINITY, f64::min);
    for i in 0..points.len() {
        let o = points[i].offset;
        if o.abs() <= zero_off {
            continue;
        }
        let j = if o > 0.0 {
            i.checked_sub(1)
        } else {
            Some(i + 1)
        };
        if let Some(j) = j.filter(|&j| j < points.len())
            && let (Some(a), Some(b)) = (&thetas[i], &thetas[j])
        {
            points[i].delta_theta = Some(config_distance(a, b));
        }
    }
    Ok(TrajectoryResult {
        axis: ['x', 'y', 'z'][config.axis.min(2)],
        mode: config.mode,
        design_k: arm.k(design),
        points,
    })
}
