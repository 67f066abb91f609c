//! The whole self-motion manifold through a configuration (§IV's contrast between following
//! ∇K on one manifold and jumping between manifolds): for a 7-joint arm holding a 6-D pose, or
//! any arm whose free joints exceed the task by one (n − m = 1), the manifold is a curve — one
//! or a few closed loops, or arcs ending at joint limits or singularities. It is traced whole by
//! predictor–corrector continuation and K, I, ρK + I and every ᶠσm recorded along its arc length.
//!
//! - **Predictor**: the unit null vector t of the free joints' task Jacobian, obtained by the
//!   crate's one projector as `(I − J⁺J) t_prev` (so its sign follows the curve), times a step h.
//! - **Corrector**: the crate's one Newton corrector back to the pose (every point within
//!   [`POSE_TOLERANCE`] of the start pose; Newton's minimum-norm steps are orthogonal to the
//!   curve). A step is taken only if the corrector converges near the predicted point and the
//!   tangent turns by less than 0.3 rad; otherwise h is halved. After an easy step h grows by
//!   1.5 up to [`ManifoldConfig::step`].
//! - **Ends**: the curve is closed when it comes back within 1.5 h of the start heading towards
//!   it (the start point is appended); it ends at a joint limit (the last step is bisected onto
//!   it); at a singularity, where σ_min of the free joints' task rows falls below 1e-7 and the
//!   null direction is no longer unique (ftarm stops there rather than guess a branch); or when
//!   h falls below 1e-7 rad or the point budget is spent. An open curve is traced in both
//!   directions from the start and returned end to end.
//! - **Other components** for the same pose: IK from seeded random starts; a solution within
//!   3·h of a traced curve belongs to it, any other starts a new trace (up to a limit).
//! - For n − m > 1 the manifold is not a curve: ftarm samples it by seeded walks along random
//!   null directions and labels the result as sampled; for n − m = 0 (a joint of seven locked)
//!   it is the start point alone, and says so.
//! - The trace is a resumable job ([`job::ManifoldJob`]) cut into units of a
//!   bounded number of predictor–corrector iterations; [`trace_manifold`] runs it to its end.

mod job;

pub use job::{ManifoldJob, UNIT_ITERATIONS};

use crate::analysis::{AnalysisError, Arm, Control};
use crate::error::Error;
use crate::kernel::ChainEval;
use crate::linalg::svd::Svd6;
use crate::model::robot::Robot;
use crate::solvers::projector::task_matrix;
use crate::solvers::sampling::config_distance;
use crate::solvers::{FreeJoints, NewtonOptions, NullspaceProjector, Task, correct};

/// Every point's pose error (m and rad) is within this of the start pose.
pub const POSE_TOLERANCE: f64 = 1e-10;
/// σ_min of the free joints' task rows below which the null direction is not unique.
pub const SINGULAR_SIGMA: f64 = 1e-7;

/// What the end effector holds while the arm moves on its manifold.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ManifoldTask {
    /// The full 6-D pose (m = 6).
    #[default]
    Pose,
    /// The tool point's position only (m = 3).
    Position,
}

/// Parameters of [`trace_manifold`].
#[derive(Debug, Clone, PartialEq)]
pub struct ManifoldConfig {
    /// Pose or position.
    pub task: ManifoldTask,
    /// ρ of the objective ρK + I recorded along the curve (eq. 8).
    pub rho: f64,
    /// Largest step along the curve, rad (joint-space arc length).
    pub step: f64,
    /// Most points per component.
    pub max_points: usize,
    /// IK starts searching for other components of the same pose (0: only the one through θ).
    pub starts: usize,
    /// Most components traced.
    pub max_components: usize,
    /// Seed of the IK starts and, for n − m > 1, of the sampling walks.
    pub seed: u64,
    /// Locked joints (0-based); they never move.
    pub locked: Vec<usize>,
}

impl Default for ManifoldConfig {
    fn default() -> Self {
        Self {
            task: ManifoldTask::Pose,
            rho: 1.0,
            step: 0.05,
            max_points: 20_000,
            starts: 0,
            max_components: 8,
            seed: 1,
            locked: Vec::new(),
        }
    }
}

impl ManifoldConfig {
    /// Checks the parameters, naming the bad one.
    pub fn check(&self, robot: &Robot) -> Result<(), Error> {
        crate::stepper::check_rho(self.rho)?;
        if !(self.step.is_finite() && self.step > 1e-6 && self.step <= 0.5) {
            return Err(Error::invalid(
                "step",
                format!("must be in (1e-6, 0.5] rad, got {}", self.step),
            ));
        }
        if !(10..=1_000_000).contains(&self.max_points) {
            return Err(Error::invalid(
                "max_points",
                format!("must be between 10 and 1000000, got {}", self.max_points),
            ));
        }
        if self.starts > 100_000 {
            return Err(Error::invalid(
                "starts",
                format!("must be at most 100000, got {}", self.starts),
            ));
        }
        if !(1..=64).contains(&self.max_components) {
            return Err(Error::invalid(
                "max_components",
                format!("must be between 1 and 64, got {}", self.max_components),
            ));
        }
        if let Some(&j) = self.locked.iter().find(|&&j| j >= robot.dof()) {
            return Err(Error::invalid(
                "locked",
                format!(
                    "joint {} does not exist (the robot has {})",
                    j + 1,
                    robot.dof()
                ),
            ));
        }
        Ok(())
    }
}

/// Why a traced curve ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveEnd {
    /// It came back to where it started.
    Closed,
    /// Joint `0` (0-based) reached a limit.
    JointLimit(usize),
    /// The free joints' task Jacobian became singular: the null direction is not unique.
    Singular,
    /// The corrector failed with the smallest step.
    StepTooSmall,
    /// The point budget was spent.
    Budget,
}

impl CurveEnd {
    /// A short description.
    pub fn describe(self) -> String {
        match self {
            Self::Closed => "closed".into(),
            Self::JointLimit(j) => format!("joint {} at its limit", j + 1),
            Self::Singular => "singular (the self-motion direction is not unique)".into(),
            Self::StepTooSmall => "the corrector failed at the smallest step".into(),
            Self::Budget => "point budget spent".into(),
        }
    }
}

/// One point of a curve.
#[derive(Debug, Clone, PartialEq)]
pub struct ManifoldPoint {
    /// Joint-space arc length from the curve's first point, rad.
    pub s: f64,
    /// Configuration, rad.
    pub theta: Vec<f64>,
    /// K (eq. 3).
    pub k: f64,
    /// I = σ₆/σ₁ (eq. 7).
    pub isotropy: f64,
    /// ρK + I.
    pub objective: f64,
    /// ᶠσm for every joint f (eq. 2).
    pub sigma_fail: Vec<f64>,
    /// The worst failure F (0-based).
    pub worst: usize,
}

/// One connected piece of the self-motion manifold.
#[derive(Debug, Clone, PartialEq)]
pub struct ManifoldComponent {
    /// Its points, in order along the curve (for a closed curve the last is the first again).
    pub points: Vec<ManifoldPoint>,
    /// Whether it is a closed loop.
    pub closed: bool,
    /// How each end came about (both [`CurveEnd::Closed`] for a loop).
    pub ends: [CurveEnd; 2],
    /// Whether the points are samples of a higher-dimensional manifold, not a curve.
    pub sampled: bool,
    /// Index into `points` of the configuration the trace started from.
    pub start: usize,
    /// The largest K on the component: its best point refined by the max-min ascent on the
    /// manifold ([`crate::solvers::manifold::ascend_k`]; the best point itself when joints are locked).
    pub best: ManifoldPoint,
}

impl ManifoldComponent {
    /// Joint-space length, rad.
    pub fn length(&self) -> f64 {
        self.points.last().map_or(0.0, |p| p.s)
    }

    /// Index of the largest K.
    pub fn argmax_k(&self) -> usize {
        self.points
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.k.total_cmp(&b.1.k))
            .map_or(0, |(i, _)| i)
    }

    /// The largest (refined, [`Self::best`]), smallest and arc-length mean K (trapezoids; the
    /// plain mean for samples or a single point).
    pub fn k_stats(&self) -> (f64, f64, f64) {
        let ks = self.points.iter().map(|p| p.k);
        let max = ks.clone().fold(self.best.k, f64::max);
        let min = ks.fold(f64::INFINITY, f64::min);
        let len = self.length();
        let mean = if self.sampled || len <= 0.0 {
            self.points.iter().map(|p| p.k).sum::<f64>() / self.points.len().max(1) as f64
        } else {
            self.points
                .windows(2)
                .map(|w| 0.5 * (w[0].k + w[1].k) * (w[1].s - w[0].s))
                .sum::<f64>()
                / len
        };
        (max, min, mean)
    }
}

/// The self-motion manifold through a configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct Manifold {
    /// n_free − m: 1 for a curve.
    pub nullity: usize,
    /// The component through the start first, then the others found by IK.
    pub components: Vec<ManifoldComponent>,
    /// What is special about this manifold, if anything (a single point, samples).
    pub note: Option<String>,
}

/// Scratch of one trace; owns its [`Arm`] so that a [`job::ManifoldJob`] can
/// keep it between units (and move to a thread).
pub(crate) struct Tracer {
    pub(crate) arm: Arm,
    pub(crate) task: Task,
    pub(crate) free: FreeJoints,
    pub(crate) rho: f64,
    pub(crate) eval: ChainEval,
    pub(crate) newton: NewtonOptions,
}

impl Tracer {
    pub(crate) fn point(&self, theta: &[f64], s: f64) -> ManifoldPoint {
        let a = self.arm.kernel.analyze(theta);
        let n = theta.len();
        ManifoldPoint {
            s,
            theta: theta.to_vec(),
            k: a.failures.k,
            isotropy: a.isotropy,
            objective: self.rho * a.failures.k + a.isotropy,
            sigma_fail: a.failures.sigma_fail[..n].to_vec(),
            worst: a.failures.worst,
        }
    }

    /// The unit null direction at `theta` closest to `prev` (free joints, full length n), or
    /// `None` at a singularity.
    pub(crate) fn tangent(&mut self, theta: &[f64], prev: Option<&[f64]>) -> Option<Vec<f64>> {
        self.arm.kernel.chain().evaluate_into(theta, &mut self.eval);
        let m = self.task.dim();
        let n = theta.len();
        let index = self.free.index().to_vec();
        let eval = &self.eval;
        self.free.with_columns(eval, |cols| {
            let svd = Svd6::new(&task_matrix(cols, m));
            if svd.sigma.len() < m || svd.sigma[m - 1] < SINGULAR_SIGMA {
                return None;
            }
            let projector = NullspaceProjector::certified(cols, m);
            let c = cols.len();
            let mut best = vec![0.0; c];
            match prev {
                Some(p) => {
                    let g: Vec<f64> = index.iter().map(|&i| p[i]).collect();
                    projector.project(&g, &mut best);
                }
                None => {
                    // The null vector n: P e_j = n_j n, largest for the largest |n_j|.
                    let mut out = vec![0.0; c];
                    for j in 0..c {
                        let mut e = vec![0.0; c];
                        e[j] = 1.0;
                        projector.project(&e, &mut out);
                        if norm(&out) > norm(&best) {
                            best.copy_from_slice(&out);
                        }
                    }
                }
            }
            let len = norm(&best);
            if len < 1e-9 {
                return None;
            }
            let mut t = vec![0.0; n];
            for (k, &i) in index.iter().enumerate() {
                t[i] = best[k] / len;
            }
            Some(t)
        })
    }

    /// θ + h·t corrected back onto the pose; `None` when Newton fails.
    pub(crate) fn step(&mut self, theta: &[f64], t: &[f64], h: f64) -> Option<Vec<f64>> {
        let mut next: Vec<f64> = theta.iter().zip(t).map(|(x, d)| x + h * d).collect();
        let predicted = next.clone();
        let (ep, eo) = correct(
            self.arm.kernel.chain(),
            &self.task,
            &self.free,
            &mut next,
            &mut self.eval,
            &self.newton,
        )?;
        let converged = ep <= POSE_TOLERANCE && eo <= POSE_TOLERANCE;
        (converged && config_distance(&next, &predicted) <= 0.2 * h).then_some(next)
    }

    /// The component's best sample, raised to the local maximum of K on the manifold.
    pub(crate) fn refine(&self, c: &ManifoldComponent) -> ManifoldPoint {
        let sample = &c.points[c.argmax_k()];
        if !self.free.is_all() {
            return sample.clone();
        }
        let up = crate::solvers::manifold::ascend_k(
            &self.arm,
            Some(&self.task),
            sample.theta.clone(),
            crate::solvers::manifold::AscentOptions {
                min_step: 1e-10,
                ..crate::solvers::manifold::AscentOptions::default()
            },
            None,
        );
        if up.k > sample.k {
            self.point(&up.theta, sample.s)
        } else {
            sample.clone()
        }
    }
}

/// One half of a curve traced from `theta0` along ±t, resumable one predictor–corrector
/// iteration ([`HalfTrace::iterate`]) at a time, with every new point evaluated as it comes
/// (so the part traced so far can be drawn).
pub(crate) struct HalfTrace {
    theta0: Vec<f64>,
    sign: f64,
    t: Vec<f64>,
    theta: Vec<f64>,
    h: f64,
    travelled: f64,
    s: f64,
    /// The configurations after the start, in the order traced.
    pub(crate) out: Vec<Vec<f64>>,
    /// Their points; `s` is the arc length from `theta0`, negative for the half traced
    /// along −t.
    pub(crate) points: Vec<ManifoldPoint>,
    /// How the half ended, once it has.
    pub(crate) end: Option<CurveEnd>,
}

impl HalfTrace {
    /// Starts the half from `theta0` along `dir` (±1) times the null direction; it has ended
    /// already (singular) when there is no unique null direction at `theta0`.
    pub(crate) fn new(tracer: &mut Tracer, theta0: &[f64], dir: f64, cfg: &ManifoldConfig) -> Self {
        let t0 = tracer.tangent(theta0, None);
        let end = t0.is_none().then_some(CurveEnd::Singular);
        let t = t0.map_or_else(
            || vec![0.0; theta0.len()],
            |t0| t0.iter().map(|x| x * dir).collect(),
        );
        Self {
            theta0: theta0.to_vec(),
            sign: dir,
            t,
            theta: theta0.to_vec(),
            h: cfg.step * 0.5,
            travelled: 0.0,
            s: 0.0,
            out: Vec::new(),
            points: Vec::new(),
            end,
        }
    }

    fn push(&mut self, tracer: &Tracer, c: Vec<f64>) {
        let d = config_distance(&c, self.out.last().unwrap_or(&self.theta0));
        self.s += d;
        self.points.push(tracer.point(&c, self.sign * self.s));
        self.out.push(c);
    }

    /// One predictor–corrector iteration (a predictor step and its corrector, or on leaving
    /// the joint limits the bisection of that step onto them); sets [`Self::end`] when the
    /// half ends. Does nothing once ended.
    pub(crate) fn iterate(&mut self, tracer: &mut Tracer, cfg: &ManifoldConfig) {
        if self.end.is_none() {
            self.end = self.advance(tracer, cfg);
        }
    }

    fn shrink(&mut self) -> Option<CurveEnd> {
        self.h *= 0.5;
        (self.h < 1e-7).then_some(CurveEnd::StepTooSmall)
    }

    fn advance(&mut self, tracer: &mut Tracer, cfg: &ManifoldConfig) -> Option<CurveEnd> {
        if self.out.len() >= cfg.max_points {
            return Some(CurveEnd::Budget);
        }
        let Some(next) = tracer.step(&self.theta, &self.t, self.h) else {
            return self.shrink();
        };
        let Some(t_next) = tracer.tangent(&next, Some(&self.t)) else {
            return Some(CurveEnd::Singular);
        };
        let turn = dot(&self.t, &t_next).clamp(-1.0, 1.0).acos();
        if turn > 0.3 {
            return self.shrink();
        }
        if !tracer.arm.robot.within_limits(&next) {
            return Some(self.onto_limit(tracer, &next));
        }
        self.travelled += config_distance(&next, &self.theta);
        let back = config_distance(&next, &self.theta0);
        let heading: f64 = self
            .theta0
            .iter()
            .zip(&next)
            .zip(&t_next)
            .map(|((a, b), d)| crate::solvers::sampling::wrap_angle(a - b) * d)
            .sum();
        self.push(tracer, next.clone());
        if self.travelled > 3.0 * cfg.step
            && back < 1.5 * self.h.max(cfg.step * 0.5)
            && heading > 0.0
        {
            let theta0 = self.theta0.clone();
            self.push(tracer, theta0);
            return Some(CurveEnd::Closed);
        }
        self.theta = next;
        self.t = t_next;
        self.h = (self.h * 1.5).min(cfg.step);
        None
    }

    /// Bisects the step to `next` (outside the limits) onto the limit and ends there.
    fn onto_limit(&mut self, tracer: &mut Tracer, next: &[f64]) -> CurveEnd {
        let (mut lo, mut hi) = (0.0, self.h);
        let mut last = None;
        for _ in 0..30 {
            let mid = 0.5 * (lo + hi);
            match tracer.step(&self.theta, &self.t, mid) {
                Some(p) if tracer.arm.robot.within_limits(&p) => {
                    lo = mid;
                    last = Some(p);
                }
                _ => hi = mid,
            }
        }
        let joint = violated_joint(&tracer.arm.robot, next);
        if let Some(p) = last {
            self.push(tracer, p);
        }
        CurveEnd::JointLimit(joint)
    }
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn violated_joint(robot: &Robot, theta: &[f64]) -> usize {
    robot
        .joints()
        .iter()
        .zip(theta)
        .position(|(j, &t)| j.limits.is_some_and(|[lo, hi]| !(lo..=hi).contains(&t)))
        .unwrap_or(0)
}

/// Traces the self-motion manifold of `robot` through `theta` (rad) at its pose (or position),
/// and, with `config.starts` > 0, the other components of the same pose: a
/// [`ManifoldJob`] run to its end, with progress and the
/// cancel flag checked between its units.
pub fn trace_manifold(
    robot: &Robot,
    theta: &[f64],
    config: &ManifoldConfig,
    control: Control<'_>,
) -> Result<Manifold, AnalysisError> {
    let mut job = ManifoldJob::new(robot, theta, config)?;
    crate::job::run_to_end(&mut job, control)?;
    // A finished job always has its result.
    job.into_result().ok_or(AnalysisError::Cancelled)
}
