//! The trace of a self-motion manifold ([`super`], §IV) as a resumable
//! [`Job`], so that the app can run it off the UI thread natively and time-sliced in the
//! browser, drawing the curve as it grows ([`ManifoldJob::partial`]).
//!
//! The units, in order (each one [`Job::step`]):
//! - up to [`UNIT_ITERATIONS`] predictor–corrector iterations of the half of the curve in
//!   progress (the half along +t, then, for an open curve, the half along −t; a unit does not
//!   cross from one half to the other); each new point is evaluated (K, I, ρK + I, every
//!   ᶠσm) as it is accepted;
//! - the assembly of the curve: its points end to end with their arc length s;
//! - the refinement of its best point (the max-min ascent of K on the manifold, eq. 8's K);
//! - each IK start searching for another component (one unit each); a start off every known
//!   component begins the tracing of a new one with the units above;
//! - for n − m > 1, up to [`UNIT_ITERATIONS`] steps of the seeded sampling walks.
//!
//! The Table III loop through eq. 18 (393 points) takes 27 units alone (25 of tracing, the
//! assembly, the refinement) and 205 with the app's 16 IK starts (7 components).
//!
//! The same operations run in the same order as one uninterrupted trace, so
//! [`super::trace_manifold`] (which runs this job to its end) gives the
//! same result bit for bit.

use rand::Rng;
use rand::rngs::SmallRng;

use super::{
    CurveEnd, HalfTrace, Manifold, ManifoldComponent, ManifoldConfig, ManifoldPoint, ManifoldTask,
    POSE_TOLERANCE, Tracer,
};
use crate::analysis::{AnalysisError, Arm, rng_for};
use crate::job::Job;
use crate::kernel::ChainEval;
use crate::model::robot::Robot;
use crate::solvers::sampling::{config_distance, uniform_config};
use crate::solvers::{FreeJoints, NewtonOptions, Task, correct};

/// Most predictor–corrector iterations in one unit.
pub const UNIT_ITERATIONS: usize = 16;

/// The sampling walks for n − m > 1.
const WALKS: usize = 16;

/// A curve being traced: its start point and its two halves.
struct CurveWork {
    origin: ManifoldPoint,
    ahead: HalfTrace,
    behind: Option<HalfTrace>,
}

/// The seeded walks along random null directions (n − m > 1).
struct Walks {
    rng: SmallRng,
    started: usize,
    per_walk: usize,
    /// The walk in progress: its configuration, direction and steps left.
    current: Option<(Vec<f64>, Vec<f64>, usize)>,
    points: Vec<ManifoldPoint>,
}

enum Phase {
    Curve(Box<CurveWork>),
    Assembled(Box<ManifoldComponent>),
    Starts,
    Walks(Box<Walks>),
    Done,
}

/// The trace of the self-motion manifold through a configuration, one unit at a time (see the
/// module's documentation for the units).
///
/// [`Job::total`] is an estimate that grows: the units done plus those known to remain (one
/// for the rest of the half in progress, the assembly and the refinement, and one per IK start
/// left); it equals [`Job::done`] exactly when the trace is finished.
pub struct ManifoldJob {
    tracer: Tracer,
    config: ManifoldConfig,
    theta: Vec<f64>,
    rng: SmallRng,
    next_start: usize,
    phase: Phase,
    manifold: Manifold,
    done: usize,
    iterations: usize,
}

impl std::fmt::Debug for ManifoldJob {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ManifoldJob")
            .field("done", &self.done)
            .field("iterations", &self.iterations)
            .field("components", &self.manifold.components.len())
            .field("partial", &self.partial_len())
            .finish_non_exhaustive()
    }
}

impl ManifoldJob {
    /// Prepares the trace of `robot`'s manifold through `theta` (rad) with `config`; refuses
    /// what [`ManifoldConfig::check`] and the robot's configuration check refuse.
    pub fn new(
        robot: &Robot,
        theta: &[f64],
        config: &ManifoldConfig,
    ) -> Result<Self, AnalysisError> {
        config.check(robot)?;
        robot.check_theta(theta, "configuration")?;
        let frame = crate::reference::kinematics::end_frame(robot, theta);
        let task = match config.task {
            ManifoldTask::Pose => Task::Pose(frame),
            ManifoldTask::Position => Task::Position(frame.translation),
        };
        let free = FreeJoints::without(robot.dof(), &config.locked);
        let nullity = free.len().saturating_sub(task.dim());
        let mut tracer = Tracer {
            arm: Arm::new(robot.clone()),
            task,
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
        let mut manifold = Manifold {
            nullity,
            components: Vec::new(),
            note: None,
        };
        let phase = match nullity {
            0 => {
                manifold.components.push(ManifoldComponent {
                    best: tracer.point(theta, 0.0),
                    points: vec![tracer.point(theta, 0.0)],
                    closed: false,
                    ends: [CurveEnd::Singular, CurveEnd::Singular],
                    sampled: false,
                    start: 0,
                });
                manifold.note = Some(format!(
                    "{} free joints for a {}-D task: no self-motion, the manifold is this configuration alone",
                    tracer.free.len(),
                    tracer.task.dim()
                ));
                Phase::Done
            }
            1 => Phase::Curve(Box::new(CurveWork::new(&mut tracer, theta, config))),
            _ => Phase::Walks(Box::new(Walks {
                rng: rng_for(config.seed, 0x5A3, 0),
                started: 0,
                per_walk: (config.max_points / WALKS).clamp(1, 200),
                current: None,
                points: vec![tracer.point(theta, 0.0)],
            })),
        };
        Ok(Self {
            tracer,
            config: config.clone(),
            theta: theta.to_vec(),
            rng: rng_for(config.seed, 0x5E1F, 0),
            next_start: 0,
            phase,
            manifold,
            done: 0,
            iterations: 0,
        })
    }

    /// The manifold, once the trace is finished.
    pub fn result(&self) -> Option<&Manifold> {
        matches!(self.phase, Phase::Done).then_some(&self.manifold)
    }

    /// The manifold, once the trace is finished.
    pub fn into_result(self) -> Option<Manifold> {
        matches!(self.phase, Phase::Done).then_some(self.manifold)
    }

    /// The components finished so far (the one through the start first).
    pub fn components(&self) -> &[ManifoldComponent] {
        &self.manifold.components
    }

    /// Predictor–corrector iterations (and sampling-walk steps) done so far.
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// The points traced so far of the curve in progress, in order along it: the half along
    /// −t (reversed, s < 0), the start (s = 0), the half along +t (s > 0), s being the
    /// joint-space arc length from the start. Empty between curves and for samples. Once the
    /// curve is assembled its points are these, s shifted to start at 0 at the first.
    pub fn partial(&self) -> Vec<ManifoldPoint> {
        let Phase::Curve(w) = &self.phase else {
            return Vec::new();
        };
        let mut out = Vec::with_capacity(self.partial_len());
        if let Some(b) = &w.behind {
            out.extend(b.points.iter().rev().cloned());
        }
        out.push(w.origin.clone());
        out.extend(w.ahead.points.iter().cloned());
        out
    }

    /// How many points [`Self::partial`] holds.
    pub fn partial_len(&self) -> usize {
        match &self.phase {
            Phase::Curve(w) => {
                1 + w.ahead.points.len() + w.behind.as_ref().map_or(0, |b| b.points.len())
            }
            _ => 0,
        }
    }

    fn starts_left(&self) -> usize {
        if self.manifold.components.len() >= self.config.max_components {
            0
        } else {
            self.config.starts.saturating_sub(self.next_start)
        }
    }

    /// Goes on to the next IK start, or ends the trace when none is left.
    fn after_component(&mut self) {
        self.phase = if self.starts_left() > 0 {
            Phase::Starts
        } else {
            Phase::Done
        };
    }

    /// One unit of a curve: iterations of the half in progress, or the assembly.
    fn step_curve(&mut self, mut w: Box<CurveWork>) {
        let cfg = &self.config;
        let half = if w.ahead.end.is_none() {
            Some(&mut w.ahead)
        } else if w.ahead.end == Some(CurveEnd::Closed) {
            None
        } else {
            let theta0 = w.origin.theta.clone();
            let behind = w
                .behind
                .get_or_insert_with(|| HalfTrace::new(&mut self.tracer, &theta0, -1.0, cfg));
            behind.end.is_none().then_some(behind)
        };
        if let Some(half) = half {
            for _ in 0..UNIT_ITERATIONS {
                if half.end.is_some() {
                    break;
                }
                half.iterate(&mut self.tracer, cfg);
                self.iterations += 1;
            }
            self.phase = Phase::Curve(w);
        } else {
            self.phase = Phase::Assembled(Box::new(w.assemble()));
        }
    }

    /// One IK start: a solution off every known component starts a new curve.
    fn step_start(&mut self) {
        self.next_start += 1;
        let robot = &self.tracer.arm.robot;
        let mut start = uniform_config(robot, &mut self.rng);
        for &j in &self.config.locked {
            start[j] = self.theta[j];
        }
        let mut eval = ChainEval::default();
        let solved = correct(
            self.tracer.arm.kernel.chain(),
            &self.tracer.task,
            &self.tracer.free,
            &mut start,
            &mut eval,
            &NewtonOptions {
                tolerance: POSE_TOLERANCE * 0.1,
                ..NewtonOptions::SOLVE
            },
        );
        let on_pose = solved.is_some_and(|(ep, eo)| {
            ep <= POSE_TOLERANCE && eo <= POSE_TOLERANCE && robot.within_limits(&start)
        });
        let known = || {
            self.manifold.components.iter().any(|c| {
                c.points
                    .iter()
                    .any(|p| config_distance(&p.theta, &start) < 3.0 * self.config.step)
            })
        };
        if on_pose && !known() {
            let w = CurveWork::new(&mut self.tracer, &start, &self.config);
            self.phase = Phase::Curve(Box::new(w));
        } else {
            self.after_component();
        }
    }

    /// Up to [`UNIT_ITERATIONS`] steps of the sampling walks; the samples once every walk ended.
    fn step_walks(&mut self, mut w: Box<Walks>) {
        for _ in 0..UNIT_ITERATIONS {
            if w.current.is_none() {
                if w.started == WALKS {
                    self.finish_walks(*w);
                    return;
                }
                w.started += 1;
                let dir: Vec<f64> = (0..self.theta.len())
                    .map(|_| w.rng.random_range(-1.0..1.0))
                    .collect();
                w.current = Some((self.theta.clone(), dir, w.per_walk));
            }
            self.iterations += 1;
            if !walk_step(&mut self.tracer, &self.config, &mut w) {
                w.current = None;
            }
        }
        self.phase = Phase::Walks(w);
    }

    fn finish_walks(&mut self, w: Walks) {
        let nullity = self.manifold.nullity;
        let best = w
            .points
            .iter()
            .max_by(|a, b| a.k.total_cmp(&b.k))
            .cloned()
            .unwrap_or_else(|| self.tracer.point(&self.theta, 0.0));
        self.manifold.components.push(ManifoldComponent {
            points: w.points,
            closed: false,
            ends: [CurveEnd::Budget, CurveEnd::Budget],
            sampled: true,
            start: 0,
            best,
        });
        self.manifold.note = Some(format!(
            "the self-motion manifold is {nullity}-dimensional here: these are samples of seeded walks on it, not a curve"
        ));
        self.phase = Phase::Done;
    }
}

/// One step of the walk in progress; false when the walk ends (its steps spent, a singularity,
/// a failed corrector or a joint limit).
fn walk_step(tracer: &mut Tracer, cfg: &ManifoldConfig, w: &mut Walks) -> bool {
    let Some((th, dir, left)) = &mut w.current else {
        return false;
    };
    if *left == 0 {
        return false;
    }
    *left -= 1;
    let Some(t) = tracer.tangent(th, Some(dir.as_slice())) else {
        return false;
    };
    let Some(next) = tracer.step(th, &t, cfg.step) else {
        return false;
    };
    if !tracer.arm.robot.within_limits(&next) {
        return false;
    }
    w.points.push(tracer.point(&next, 0.0));
    *th = next;
    // Keep the walk going the same way, with a random turn.
    *dir = t
        .iter()
        .map(|x| x + 0.3 * w.rng.random_range(-1.0..1.0))
        .collect();
    true
}

impl CurveWork {
    fn new(tracer: &mut Tracer, theta0: &[f64], cfg: &ManifoldConfig) -> Self {
        Self {
            ahead: HalfTrace::new(tracer, theta0, 1.0, cfg),
            origin: tracer.point(theta0, 0.0),
            behind: None,
        }
    }

    /// The curve end to end (both halves ended), its arc length from its first point.
    fn assemble(self) -> ManifoldComponent {
        let Self {
            origin,
            ahead,
            behind,
        } = self;
        let end_a = ahead.end.unwrap_or(CurveEnd::Budget);
        let (mut points, ends, start) = match behind {
            Some(b) if end_a != CurveEnd::Closed => {
                let start = b.points.len();
                let mut all: Vec<ManifoldPoint> = b.points.into_iter().rev().collect();
                all.push(origin);
                all.extend(ahead.points);
                (all, [b.end.unwrap_or(CurveEnd::Budget), end_a], start)
            }
            _ => {
                let mut all = vec![origin];
                all.extend(ahead.points);
                (all, [CurveEnd::Closed, CurveEnd::Closed], 0)
            }
        };
        let mut s = 0.0;
        for i in 0..points.len() {
            if i > 0 {
                s += config_distance(&points[i].theta, &points[i - 1].theta);
            }
            points[i].s = s;
        }
        ManifoldComponent {
            best: points[0].clone(),
            points,
            closed: ends[0] == CurveEnd::Closed,
            ends,
            sampled: false,
            start,
        }
    }
}

impl Job for ManifoldJob {
    fn total(&self) -> usize {
        let rest = match &self.phase {
            Phase::Done => return self.done,
            Phase::Curve(_) => 3,
            Phase::Assembled(_) => 1,
            Phase::Starts => 0,
            Phase::Walks(w) => 1 + WALKS - w.started,
        };
        self.done + (rest + self.starts_left()).max(1)
    }

    fn done(&self) -> usize {
        self.done
    }

    fn step(&mut self) -> bool {
        match std::mem::replace(&mut self.phase, Phase::Done) {
            Phase::Done => return false,
            Phase::Curve(w) => self.step_curve(w),
            Phase::Assembled(mut c) => {
                c.best = self.tracer.refine(&c);
                self.manifold.components.push(*c);
                self.after_component();
            }
            Phase::Starts => self.step_start(),
            Phase::Walks(w) => self.step_walks(w),
        }
        self.done += 1;
        !matches!(self.phase, Phase::Done)
    }
}
