//! §IV.B–C, Figs. 4 and 7: the end effector moves from the design point along the x, y or z
//! axis at constant orientation; at each point the largest K and the change of configuration
//! ‖Δθ‖ from the previous point are recorded, in two modes:
//!
//! - [`Mode::Global`] (Fig. 4, point-to-point tasks): the largest K over all self-motion
//!   manifolds of the pose — IK from random starts, every loop found traced
//!   ([`crate::solvers::manifold::global_max_k`]); consecutive maxima may lie on different manifolds,
//!   hence the large ‖Δθ‖ jumps of Fig. 4.
//! - [`Mode::Local`] (Fig. 7, trajectory tasks): the arm starts at the design configuration
//!   and is moved along the line in small substeps by the Newton corrector, following ∇K on
//!   its current manifold after each substep and ascending to the local maximum of K at each
//!   point ([`crate::solvers::manifold::ascend_k`]); it never jumps manifolds.
//!
//! ‖Δθ‖ uses joint differences wrapped to (−π, π].

use std::fmt::Write as _;
use std::ops::Range;

use nalgebra::Vector3;
use serde::Serialize;

use super::{AnalysisError, Arm, Control, MAX_IK_STARTS, in_range, par_map, rng_for};
use crate::error::Error;
use crate::job::{Job, coarse_to_fine, run_to_end};
use crate::model::robot::Robot;
use crate::solvers::ik::{NewtonOptions, Task, end_frame, newton, solve_from_starts};
use crate::solvers::manifold::{AscentOptions, TraceOptions, ascend_k, loop_maxima};
use crate::solvers::sampling::{config_distance, wrap_angle};
use crate::spatial::frame::Frame;

/// How K is maximised at each point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Over all self-motion manifolds (Fig. 4, Table IV's "global measure").
    Global,
    /// On the current manifold by ∇K following from the design configuration (Fig. 7).
    Local,
}

/// Options of `follow_path`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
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
pub(crate) fn follow_path(
    arm: &Arm,
    theta: &[f64],
    from: &Task,
    to: &Task,
    opts: FollowOptions,
) -> Option<(Vec<f64>, f64)> {
    let (dist, angle) = Task::distance(from, to)?;
    let substeps = ((dist / opts.substep_m).max(angle / opts.substep_rad).ceil() as usize).max(1);
    let mut theta = theta.to_vec();
    let small = AscentOptions {
        max_iterations: opts.ascent_per_substep,
        ..AscentOptions::default()
    };
    for s in 1..=substeps {
        let task = Task::between(from, to, s as f64 / substeps as f64);
        let mut next = newton(arm, &task, theta.clone(), NewtonOptions::CORRECT);
        if next.is_none() {
            // Retry in finer pieces before giving up.
            let prev = Task::between(from, to, (s - 1) as f64 / substeps as f64);
            let mut th = theta.clone();
            let mut ok = true;
            for q in 1..=8 {
                let t = Task::between(&prev, &task, f64::from(q) / 8.0);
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
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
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

impl TrajectoryConfig {
    /// Checks the line: an axis 0–2, step > 0, from ≤ to within ±1000 m, at most 100 000
    /// points, and 1 to [`MAX_IK_STARTS`] IK starts.
    pub fn check(&self) -> Result<(), Error> {
        if self.axis > 2 {
            return Err(Error::invalid("axis", "must be 0 (x), 1 (y) or 2 (z)"));
        }
        if self.step.is_nan() || self.step <= 0.0 {
            return Err(Error::invalid("step", "must be > 0"));
        }
        if self.from.is_nan() || self.from.abs() > 1e3 {
            return Err(Error::invalid("from", "must lie within ±1000 m"));
        }
        if self.to.is_nan() || self.to.abs() > 1e3 {
            return Err(Error::invalid("to", "must lie within ±1000 m"));
        }
        if self.from > self.to {
            return Err(Error::invalid("from", "must be ≤ to"));
        }
        if (self.to - self.from) / self.step > 100_000.0 {
            return Err(Error::invalid(
                "step",
                "gives more than 100 000 points from `from` to `to`",
            ));
        }
        in_range("starts", self.starts, 1, MAX_IK_STARTS)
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

impl TrajectoryResult {
    /// Every point as CSV: offset, position, reachable, K, ‖Δθ‖ (empty at the first point
    /// and where unknown), IK solutions found and θ in degrees (`;`-separated).
    pub fn to_csv(&self) -> String {
        let mut s = String::from("offset,x,y,z,reachable,k,delta_theta,solutions,theta_deg\n");
        for p in &self.points {
            let _ = writeln!(
                s,
                "{:.4},{:.5},{:.5},{:.5},{},{:.6},{},{},{}",
                p.offset,
                p.position[0],
                p.position[1],
                p.position[2],
                u8::from(p.reachable),
                p.k,
                p.delta_theta
                    .map_or_else(String::new, |d| format!("{d:.6}")),
                p.solutions,
                super::cell_list(&p.theta_deg)
            );
        }
        s
    }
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

/// The trajectory as a resumable [`Job`]: one point per unit. Global mode computes the
/// points in coarse-to-fine order of offset (each point is independent) and picks among tied
/// loop maxima once all are known; local mode walks outwards from the design point, first
/// towards larger offsets, then towards smaller ones.
#[derive(Debug)]
pub struct TrajectoryJob {
    arm: Arm,
    design: Vec<f64>,
    config: TrajectoryConfig,
    home: Frame,
    dir: Vector3<f64>,
    offs: Vec<f64>,
    points: Vec<TrajectoryPoint>,
    thetas: Vec<Option<Vec<f64>>>,
    computed: Vec<bool>,
    /// Global mode: the loop maxima of each computed point.
    maxima: Vec<Vec<(f64, Vec<f64>)>>,
    /// The order of the units.
    order: Vec<usize>,
    /// Index of the point nearest the design point.
    zero: usize,
    /// Local mode: the configuration and task the walk is at.
    cur: Option<(Vec<f64>, Task)>,
    done: usize,
    finalized: bool,
}

impl TrajectoryJob {
    /// Prepares the trajectory from `design` (rad) of `robot`.
    pub fn new(
        robot: &Robot,
        design: &[f64],
        config: &TrajectoryConfig,
    ) -> Result<Self, AnalysisError> {
        config.check()?;
        robot.check_theta(design, "design configuration")?;
        let arm = Arm::new(robot.clone());
        let home = end_frame(robot, design);
        let offs = offsets(config);
        let mut dir = Vector3::zeros();
        dir[config.axis] = 1.0;
        let points = offs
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
        let n = offs.len();
        let zero = nearest_zero(&offs);
        let order = match config.mode {
            Mode::Global => coarse_to_fine(n),
            Mode::Local => (zero..n).chain((0..zero).rev()).collect(),
        };
        Ok(Self {
            arm,
            design: design.to_vec(),
            config: config.clone(),
            home,
            dir,
            offs,
            points,
            thetas: vec![None; n],
            computed: vec![false; n],
            maxima: vec![Vec::new(); n],
            order,
            zero,
            cur: Some((design.to_vec(), Task::Pose(home))),
            done: 0,
            finalized: false,
        })
    }

    fn task_at(&self, i: usize) -> Task {
        Task::Pose(Frame {
            rotation: self.home.rotation,
            translation: self.home.translation + self.dir * self.offs[i],
        })
    }

    /// Global mode, point `i`: the IK solutions found and the maxima of K on their loops.
    fn point_maxima(&self, i: usize) -> (usize, Vec<(f64, Vec<f64>)>) {
        let task = self.task_at(i);
        let mut rng = rng_for(self.config.seed, 0x7A0 + self.config.axis as u64, i as u64);
        let sols = solve_from_starts(
            &self.arm,
            &task,
            std::slice::from_ref(&self.design),
            self.config.starts,
            &mut rng,
            1e-3,
        );
        let maxima = loop_maxima(&self.arm, &task, &sols, TraceOptions::default(), None);
        (sols.len(), maxima)
    }

    fn record_global(&mut self, i: usize, (nsol, maxima): (usize, Vec<(f64, Vec<f64>)>)) {
        let p = &mut self.points[i];
        p.solutions = nsol;
        p.reachable = !maxima.is_empty();
        p.k = maxima.iter().map(|m| m.0).fold(0.0, f64::max);
        self.maxima[i] = maxima;
        self.computed[i] = true;
    }

    /// Local mode: the next point of the walk.
    fn walk_to(&mut self, i: usize) {
        if i + 1 == self.zero {
            // The walk turns back to the design point for the smaller offsets.
            self.cur = Some((self.design.clone(), Task::Pose(self.home)));
        }
        let task = self.task_at(i);
        if let Some((th, from)) = self.cur.take()
            && let Some((th2, k)) = follow_path(&self.arm, &th, &from, &task, self.config.follow)
        {
            self.points[i].reachable = true;
            self.points[i].k = k;
            self.thetas[i] = Some(th2.clone());
            self.cur = Some((th2, task));
        }
        self.computed[i] = true;
    }

    /// Picks the configurations (global mode), fills θ and ‖Δθ‖ once every point is done.
    fn finalize(&mut self) {
        if self.finalized {
            return;
        }
        self.finalized = true;
        let n = self.offs.len();
        if self.config.mode == Mode::Global {
            // Several loops often share the largest K (the arm's symmetries); of those within
            // TIE of the best, take the one nearest the previous point's choice, walking out
            // from the design point, so ‖Δθ‖ shows real manifold jumps only.
            let zero = self.zero;
            let mut prev: Option<Vec<f64>> = Some(self.design.clone());
            for i in zero..n {
                prev = pick(&self.maxima[i], prev.as_deref());
                self.thetas[i].clone_from(&prev);
            }
            prev = self.thetas.get(zero).cloned().flatten();
            for i in (0..zero).rev() {
                prev = pick(&self.maxima[i], prev.as_deref());
                self.thetas[i].clone_from(&prev);
            }
            for i in 0..n {
                if let Some(th) = &self.thetas[i] {
                    self.points[i].reachable = true;
                    self.points[i].k = self.arm.k(th);
                }
            }
        }
        let points = &mut self.points;
        for (p, th) in points.iter_mut().zip(&self.thetas) {
            if let Some(th) = th {
                p.theta_deg = th.iter().map(|t| wrap_angle(*t).to_degrees()).collect();
            }
        }
        // Δθ between neighbours: towards the design point, so local mode measures its own
        // path.
        let zero_off = points
            .iter()
            .map(|p| p.offset.abs())
            .fold(f64::INFINITY, f64::min);
        let thetas = &self.thetas;
        for (i, p) in points.iter_mut().enumerate() {
            let o = p.offset;
            if o.abs() <= zero_off {
                continue;
            }
            let j = if o > 0.0 {
                i.checked_sub(1)
            } else {
                Some(i + 1)
            };
            if let Some(j) = j.filter(|&j| j < n)
                && let (Some(a), Some(b)) = (&thetas[i], &thetas[j])
            {
                p.delta_theta = Some(config_distance(a, b));
            }
        }
    }

    /// The points computed so far, in increasing offset (all of them, with θ and ‖Δθ‖, once
    /// the job is finished; before that, K of the best loop found at each computed point).
    pub fn result(&self) -> TrajectoryResult {
        TrajectoryResult {
            axis: ['x', 'y', 'z'][self.config.axis],
            mode: self.config.mode,
            design_k: self.arm.k(&self.design),
            points: self
                .points
                .iter()
                .zip(&self.computed)
                .filter(|(_, c)| **c)
                .map(|(p, _)| p.clone())
                .collect(),
        }
    }
}

impl Job for TrajectoryJob {
    fn total(&self) -> usize {
        self.offs.len()
    }

    fn done(&self) -> usize {
        self.done
    }

    fn step(&mut self) -> bool {
        if let Some(&i) = self.order.get(self.done) {
            match self.config.mode {
                Mode::Global => {
                    let r = self.point_maxima(i);
                    self.record_global(i, r);
                }
                Mode::Local => self.walk_to(i),
            }
            self.done += 1;
        }
        if self.done >= self.offs.len() {
            self.finalize();
            false
        } else {
            true
        }
    }
}

/// Runs the trajectory from `design` (rad) of `robot`; see the module docs. Global mode
/// computes the points in parallel (`par_map`); the result is the same as stepping a
/// [`TrajectoryJob`] to the end.
pub fn trajectory(
    robot: &Robot,
    design: &[f64],
    config: &TrajectoryConfig,
    control: Control<'_>,
) -> Result<TrajectoryResult, AnalysisError> {
    let mut job = TrajectoryJob::new(robot, design, config)?;
    match config.mode {
        Mode::Global => {
            let res = par_map(job.total(), control, |i| job.point_maxima(i))?;
            for (i, r) in res.into_iter().enumerate() {
                job.record_global(i, r);
            }
            job.done = job.total();
            job.finalize();
        }
        Mode::Local => run_to_end(&mut job, control)?,
    }
    Ok(job.result())
}

/// The IK solutions found at one point of a global-mode trajectory and the maxima of K on
/// their loops (K, configuration): the unit of a sharded trajectory.
pub type PointMaxima = (usize, Vec<(f64, Vec<f64>)>);

/// Refuses a local-mode trajectory: one walk, each point started from the previous one.
fn global_only(config: &TrajectoryConfig) -> Result<(), Error> {
    if config.mode == Mode::Local {
        return Err(Error::field(
            "shard",
            "a local-mode trajectory is one walk along the line (each point starts from the \
             previous one) and cannot be sharded; run it whole",
        ));
    }
    Ok(())
}

/// The points of a global-mode trajectory (its units).
pub fn trajectory_units(config: &TrajectoryConfig) -> Result<usize, Error> {
    config.check()?;
    global_only(config)?;
    Ok(offsets(config).len())
}

/// Global mode, the points `range` (a shard's units, [`crate::study::shard`]): each seeded by its
/// index, the single run's values.
pub fn trajectory_maxima(
    robot: &Robot,
    design: &[f64],
    config: &TrajectoryConfig,
    range: Range<usize>,
    control: Control<'_>,
) -> Result<Vec<PointMaxima>, AnalysisError> {
    global_only(config)?;
    let job = TrajectoryJob::new(robot, design, config)?;
    if range.end > job.total() {
        return Err(Error::invalid("range", "beyond the trajectory's points").into());
    }
    let start = range.start;
    par_map(range.len(), control, |k| job.point_maxima(start + k))
}

/// The global-mode trajectory of the points' maxima `maxima` (one per point, `None` where not
/// computed: such points are left out).
pub fn trajectory_result(
    robot: &Robot,
    design: &[f64],
    config: &TrajectoryConfig,
    maxima: Vec<Option<PointMaxima>>,
) -> Result<TrajectoryResult, AnalysisError> {
    global_only(config)?;
    let mut job = TrajectoryJob::new(robot, design, config)?;
    if maxima.len() != job.total() {
        return Err(Error::invalid(
            "points",
            format!(
                "{} for a trajectory of {} points",
                maxima.len(),
                job.total()
            ),
        )
        .into());
    }
    for (i, m) in maxima.into_iter().enumerate() {
        if let Some(m) = m {
            job.record_global(i, m);
        }
    }
    job.done = job.total();
    job.finalize();
    Ok(job.result())
}
