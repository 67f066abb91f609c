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

use rand::Rng;

use super::sampling::{config_distance, uniform_config};
use super::{AnalysisError, Arm, Control, rng_for};
use crate::error::Error;
use crate::kernel::ChainEval;
use crate::linalg::svd::Svd6;
use crate::model::robot::Robot;
use crate::solvers::projector::task_matrix;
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
        if !(self.rho.is_finite() && self.rho >= 0.0) {
            return Err(Error::invalid(
                "rho",
                format!("must be a finite number ≥ 0, got {}", self.rho),
            ));
        }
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
    /// manifold ([`super::manifold::ascend_k`]; the best point itself when joints are locked).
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

/// Scratch of one trace.
struct Tracer<'a> {
    arm: &'a Arm,
    task: Task,
    free: FreeJoints,
    rho: f64,
    eval: ChainEval,
    newton: NewtonOptions,
}

impl Tracer<'_> {
    fn point(&self, theta: &[f64], s: f64) -> ManifoldPoint {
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
    fn tangent(&mut self, theta: &[f64], prev: Option<&[f64]>) -> Option<Vec<f64>> {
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
    fn step(&mut self, theta: &[f64], t: &[f64], h: f64) -> Option<Vec<f64>> {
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

    /// Traces from `theta0` along `dir`·t until an end; the points after the start, and the end.
    fn half(
        &mut self,
        theta0: &[f64],
        dir: f64,
        cfg: &ManifoldConfig,
    ) -> (Vec<Vec<f64>>, CurveEnd) {
        let robot = &self.arm.robot;
        let Some(t0) = self.tangent(theta0, None) else {
            return (Vec::new(), CurveEnd::Singular);
        };
        let mut t: Vec<f64> = t0.iter().map(|x| x * dir).collect();
        let mut theta = theta0.to_vec();
        let mut h = cfg.step * 0.5;
        let mut travelled = 0.0;
        let mut out = Vec::new();
        loop {
            if out.len() >= cfg.max_points {
                return (out, CurveEnd::Budget);
            }
            let Some(next) = self.step(&theta, &t, h) else {
                h *= 0.5;
                if h < 1e-7 {
                    return (out, CurveEnd::StepTooSmall);
                }
                continue;
            };
            let Some(t_next) = self.tangent(&next, Some(&t)) else {
                return (out, CurveEnd::Singular);
            };
            let turn = dot(&t, &t_next).clamp(-1.0, 1.0).acos();
            if turn > 0.3 {
                h *= 0.5;
                if h < 1e-7 {
                    return (out, CurveEnd::StepTooSmall);
                }
                continue;
            }
            if !robot.within_limits(&next) {
                // Bisect the step onto the limit, then end there.
                let (mut lo, mut hi) = (0.0, h);
                let mut last = None;
                for _ in 0..30 {
                    let mid = 0.5 * (lo + hi);
                    match self.step(&theta, &t, mid) {
                        Some(p) if robot.within_limits(&p) => {
                            lo = mid;
                            last = Some(p);
                        }
                        _ => hi = mid,
                    }
                }
                let joint = violated_joint(robot, &next);
                if let Some(p) = last {
                    out.push(p);
                }
                return (out, CurveEnd::JointLimit(joint));
            }
            travelled += config_distance(&next, &theta);
            let back = config_distance(&next, theta0);
            let heading: f64 = theta0
                .iter()
                .zip(&next)
                .zip(&t_next)
                .map(|((a, b), d)| super::sampling::wrap_angle(a - b) * d)
                .sum();
            out.push(next.clone());
            if travelled > 3.0 * cfg.step && back < 1.5 * h.max(cfg.step * 0.5) && heading > 0.0 {
                out.push(theta0.to_vec());
                return (out, CurveEnd::Closed);
            }
            theta = next;
            t = t_next;
            h = (h * 1.5).min(cfg.step);
        }
    }

    /// The whole curve through `theta0`.
    fn curve(&mut self, theta0: &[f64], cfg: &ManifoldConfig) -> ManifoldComponent {
        let (ahead, end_a) = self.half(theta0, 1.0, cfg);
        let (configs, ends, start) = if end_a == CurveEnd::Closed {
            let mut all = vec![theta0.to_vec()];
            all.extend(ahead);
            (all, [CurveEnd::Closed, CurveEnd::Closed], 0)
        } else {
            let (behind, end_b) = self.half(theta0, -1.0, cfg);
            let start = behind.len();
            let mut all: Vec<Vec<f64>> = behind.into_iter().rev().collect();
            all.push(theta0.to_vec());
            all.extend(ahead);
            (all, [end_b, end_a], start)
        };
        let mut s = 0.0;
        let mut points = Vec::with_capacity(configs.len());
        for (i, th) in configs.iter().enumerate() {
            if i > 0 {
                s += config_distance(th, &configs[i - 1]);
            }
            points.push(self.point(th, s));
        }
        let mut component = ManifoldComponent {
            best: points[0].clone(),
            points,
            closed: ends[0] == CurveEnd::Closed,
            ends,
            sampled: false,
            start,
        };
        component.best = self.refine(&component);
        component
    }

    /// The component's best sample, raised to the local maximum of K on the manifold.
    fn refine(&self, c: &ManifoldComponent) -> ManifoldPoint {
        let sample = &c.points[c.argmax_k()];
        if !self.free.is_all() {
            return sample.clone();
        }
        let up = super::manifold::ascend_k(
            self.arm,
            Some(&self.task),
            sample.theta.clone(),
            super::manifold::AscentOptions {
                min_step: 1e-10,
                ..super::manifold::AscentOptions::default()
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
/// and, with `config.starts` > 0, the other components of the same pose.
pub fn trace_manifold(
    robot: &Robot,
    theta: &[f64],
    config: &ManifoldConfig,
    control: Control<'_>,
) -> Result<Manifold, AnalysisError> {
    config.check(robot)?;
    robot.check_theta(theta, "configuration")?;
    let arm = Arm::new(robot.clone());
    let task_kind = match config.task {
        ManifoldTask::Pose => Task::Pose(crate::reference::kinematics::end_frame(robot, theta)),
        ManifoldTask::Position => {
            Task::Position(crate::reference::kinematics::end_frame(robot, theta).translation)
        }
    };
    let free = FreeJoints::without(robot.dof(), &config.locked);
    let nullity = free.len().saturating_sub(task_kind.dim());
    let mut tracer = Tracer {
        arm: &arm,
        task: task_kind,
        free,
        rho: config.rho,
        eval: ChainEval::default(),
        newton: NewtonOptions {
            max_iterations: 10,
            tolerance: POSE_TOLERANCE * 0.1,
            max_joint_step: 0.2,
            damping: crate::solvers::Damping::Levenberg,
        },
    };
    if nullity == 0 {
        let only = ManifoldComponent {
            best: tracer.point(theta, 0.0),
            points: vec![tracer.point(theta, 0.0)],
            closed: false,
            ends: [CurveEnd::Singular, CurveEnd::Singular],
            sampled: false,
            start: 0,
        };
        return Ok(Manifold {
            nullity,
            components: vec![only],
            note: Some(format!(
                "{} free joints for a {}-D task: no self-motion, the manifold is this configuration alone",
                tracer.free.len(),
                tracer.task.dim()
            )),
        });
    }
    if nullity > 1 {
        return Ok(sampled(&mut tracer, theta, config, nullity));
    }
    let mut components = vec![tracer.curve(theta, config)];
    if config.starts > 0 {
        let mut rng = rng_for(config.seed, 0x5E1F, 0);
        for i in 0..config.starts {
            if control.cancelled() {
                return Err(AnalysisError::Cancelled);
            }
            (control.progress)(i + 1, config.starts);
            if components.len() >= config.max_components {
                break;
            }
            let mut start = uniform_config(robot, &mut rng);
            for &j in &config.locked {
                start[j] = theta[j];
            }
            let mut eval = ChainEval::default();
            let Some((ep, eo)) = correct(
                arm.kernel.chain(),
                &tracer.task,
                &tracer.free,
                &mut start,
                &mut eval,
                &NewtonOptions {
                    tolerance: POSE_TOLERANCE * 0.1,
                    ..NewtonOptions::SOLVE
                },
            ) else {
                continue;
            };
            if ep > POSE_TOLERANCE || eo > POSE_TOLERANCE || !robot.within_limits(&start) {
                continue;
            }
            let known = components.iter().any(|c| {
                c.points
                    .iter()
                    .any(|p| config_distance(&p.theta, &start) < 3.0 * config.step)
            });
            if !known {
                components.push(tracer.curve(&start, config));
            }
        }
    }
    Ok(Manifold {
        nullity,
        components,
        note: None,
    })
}

/// Seeded walks along random null directions, for n − m > 1.
fn sampled(
    tracer: &mut Tracer<'_>,
    theta: &[f64],
    cfg: &ManifoldConfig,
    nullity: usize,
) -> Manifold {
    let mut rng = rng_for(cfg.seed, 0x5A3, 0);
    let mut configs = vec![theta.to_vec()];
    let walks = 16;
    let per_walk = (cfg.max_points / walks).clamp(1, 200);
    for _ in 0..walks {
        let mut th = theta.to_vec();
        let mut dir: Vec<f64> = (0..theta.len())
            .map(|_| rng.random_range(-1.0..1.0))
            .collect();
        for _ in 0..per_walk {
            let Some(t) = tracer.tangent(&th, Some(&dir)) else {
                break;
            };
            let Some(next) = tracer.step(&th, &t, cfg.step) else {
                break;
            };
            if !tracer.arm.robot.within_limits(&next) {
                break;
            }
            th = next;
            configs.push(th.clone());
            // Keep the walk going the same way, with a random turn.
            dir = t
                .iter()
                .map(|x| x + 0.3 * rng.random_range(-1.0..1.0))
                .collect();
        }
    }
    let points: Vec<ManifoldPoint> = configs.iter().map(|c| tracer.point(c, 0.0)).collect();
    let best = points
        .iter()
        .max_by(|a, b| a.k.total_cmp(&b.k))
        .cloned()
        .unwrap_or_else(|| tracer.point(theta, 0.0));
    Manifold {
        nullity,
        components: vec![ManifoldComponent {
            points,
            closed: false,
            ends: [CurveEnd::Budget, CurveEnd::Budget],
            sampled: true,
            start: 0,
            best,
        }],
        note: Some(format!(
            "the self-motion manifold is {nullity}-dimensional here: these are samples of seeded walks on it, not a curve"
        )),
    }
}
