//! The self-motion stepper of eq. 8: `θ̇ = (I − J⁺J)(ρ∇K + ∇I)` on the free joints, with the
//! pose-error correction of footnote 1 so that the end effector does not move.
//!
//! Each [`Stepper::step`]:
//! 1. projects `ρ∇K + ∇I` onto the nullspace of the free joints' Jacobian. Near a kink, where a
//!    second failure f′ is within one step of the worst one F, it uses instead the min-norm
//!    convex combination of the projected gradients of `ρ·fσm + I` for F and f′, a direction
//!    that raises both (the max-min ascent direction), so it does not chatter across the kink;
//! 2. moves a step of length h (rad) along it and restores the start pose with the crate's
//!    Newton corrector `Δθ = J⁺e` ([`crate::solvers::newton`], damped only near singularities);
//! 3. accepts only if ρK + I did not decrease, the pose error is ≤ [`POSE_TOLERANCE`] and the
//!    joint limits hold; otherwise retries shorter (see *Step length*).
//!
//! # Step length
//!
//! Along a direction d the slope of ρK + I is s = ‖d‖ (d is a projected gradient, or the
//! min-norm combination of two, whose inner product with each is ≥ ‖d‖²). Each accepted
//! step of length h and gain Δ fits the curvature c = 2(s·h − Δ)/h² of the model
//! `gain(h) = s·h − c·h²/2`; the next step starts at min(1.5·h, `max_step`, s′/c), the model's
//! best length for the new slope s′ (no cap while the model is not concave). A rejected
//! candidate, Δ below the current value (or at least that far, when the probes' bound
//! rejected it), is retried at the model's maximiser through it, kept within [h/10, h/2];
//! h/2 when Newton or the limits failed. On the Table III arm this takes 1.19 candidates per
//! step instead of 1.48 with plain halving, and converges in fewer steps (docs/benchmarks.md).
//!
//! It converges when the ascent direction vanishes, when no step ≥ `min_step` is accepted,
//! or when `patience` steps in a row each gain less than `ftol` (relative). It stops with a
//! reason when the free joints have no nullspace or the arm is singular (σ₆ of the free
//! joints' Jacobian below [`SINGULAR_SIGMA`]).
//!
//! # Cost
//!
//! A step works on the stack (no heap allocation unless a fallback runs), about 3 µs natively
//! on the Table III arm (docs/benchmarks.md):
//! - FK, J and the end-effector pose come from the kernel's chain ([`Chain`]); the accepted
//!   configuration's last Newton evaluation is the one the kernel analyses.
//! - The projection `(I − J⁺J)` and Newton's `J⁺e` use one LDLᵀ of the free joints' Gram
//!   matrix ([`GramSolver`], the projection applied twice) while σ₆ ≥ [`FAST_SOLVE_SIGMA`];
//!   below that the SVD path ([`crate::solvers::project_svd`], damped solve) runs as before. With locked
//!   joints σ₆ of the free columns still comes from their SVD (the kernel's σ₆ is the whole
//!   arm's).
//! - K, ∇K, I, ∇I, σ₆ of J, the runner-up failure and the probes come from
//!   [`analyze_ascent_within`]: a branch and bound that solves only the failures that can be
//!   the smallest or, within the kink test's window (`kink_reach`), the runner-up, with
//!   vectors certified to 1e-6 in angle (a step direction needs no more; the values are
//!   certified to the kernel's usual tolerance).
//! - Near a well-conditioned configuration the projection reuses the analysis's LDLᵀ of
//!   G = JJᵀ ([`AscentAnalysis::gram`]).
//! - A line-search candidate whose ρK + I is provably below the current value is rejected
//!   without its analysis: the current configuration's singular vectors bound it from above
//!   ([`Probes`], Courant–Fischer), and on a retry so do the rejected farther candidate's and
//!   their blend. Rejection on the bound needs a margin of [`REJECT_MARGIN`] beyond the
//!   kernel's error, so every decision equals the one the analysis would make.

use std::sync::OnceLock;

use crate::error::{Error, Result};
use crate::kernel::chain::{Chain, ChainEval};
use crate::kernel::{AscentAnalysis, Probes, analyze_ascent_within};
use crate::linalg::svd::Svd6;
use crate::model::robot::{MAX_JOINTS, Robot};
use crate::reference::kinematics::Jacobian;
use crate::reference::measures::{FaultAnalysis, FaultMeasures, analyze};
use crate::solvers::free_joints::JointVec;
use crate::solvers::min_norm_hull::min_norm_segment;

/// The largest weight ρ of K against I (eq. 8): past it ρK + I overflows the objective's
/// digits (ρ = 1e308 made every step look like a singularity).
pub const MAX_RHO: f64 = 1e6;

/// Refuses a ρ that is not a finite number in [0, [`MAX_RHO`]], naming `rho`.
pub fn check_rho(rho: f64) -> Result<()> {
    if !(rho.is_finite() && (0.0..=MAX_RHO).contains(&rho)) {
        return Err(Error::invalid(
            "rho",
            format!(
                "must be a number in [0, {MAX_RHO:e}], got {}",
                crate::error::shown(rho)
            ),
        ));
    }
    Ok(())
}
use crate::solvers::projector::task_matrix;
use crate::solvers::{
    Damping, FreeJoints, GramSolver, NewtonOptions, NullspaceProjector, Task, correct,
};
use crate::spatial::frame::Frame;

/// Largest pose error (m and rad) an accepted step may leave.
pub const POSE_TOLERANCE: f64 = 1e-10;
/// Newton iterations stop once both error norms are below this.
const NEWTON_TARGET: f64 = 1e-13;
/// Most Newton iterations per step.
const NEWTON_ITERATIONS: usize = 12;
/// A line-search candidate is rejected unanalysed when an upper bound of its ρK + I is below
/// the current value by more than this (relative to `(1 + ρ)(1 + |ρK + I|)`), far above the
/// kernel's error in K and I (≲ 1e-10 relative).
pub const REJECT_MARGIN: f64 = 1e-9;
/// Ascent directions shorter than this count as zero.
const DIRECTION_EPS: f64 = 1e-12;
/// σ₆ of the free joints' Jacobian above which Newton uses the undamped normal equations and
/// the nullspace projection uses the Gram matrix ([`GramSolver`]) instead of an SVD.
pub use crate::solvers::projector::FAST_SOLVE_SIGMA;
/// σ₆ of the free joints' Jacobian below which the stepper stops as singular.
pub const SINGULAR_SIGMA: f64 = 1e-7;

/// Parameters of the stepper.
#[derive(Debug, Clone, PartialEq)]
pub struct StepperConfig {
    /// ρ of eq. 8: weight of K against I.
    pub rho: f64,
    /// First step length, rad.
    pub initial_step: f64,
    /// Largest step length, rad.
    pub max_step: f64,
    /// Converged when no step this long (rad) raises ρK + I.
    pub min_step: f64,
    /// Relative gain per step below which a step counts as no progress.
    pub ftol: f64,
    /// Steps in a row without progress before converging.
    pub patience: usize,
}

impl Default for StepperConfig {
    fn default() -> Self {
        Self {
            rho: 1.0,
            initial_step: 0.02,
            max_step: 0.1,
            min_step: 1e-9,
            ftol: 1e-12,
            patience: 25,
        }
    }
}

/// Why the stepper stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Finish {
    /// The projected ascent direction vanished: a stationary point of ρK + I.
    Stationary,
    /// No step of at least `min_step` raises ρK + I: a local maximum (possibly at a kink).
    StepTooSmall,
    /// `patience` steps in a row each gained less than `ftol`.
    NoProgress,
    /// The free joints have no nullspace, so there is no self-motion.
    NoSelfMotion,
    /// The free joints' Jacobian is singular; self-motion is not defined here.
    Singular,
}

impl Finish {
    /// Whether this finish is a convergence (as opposed to a stop).
    pub fn is_converged(self) -> bool {
        matches!(
            self,
            Self::Stationary | Self::StepTooSmall | Self::NoProgress
        )
    }

    /// A one-line description for users.
    pub fn message(self) -> &'static str {
        match self {
            Self::Stationary => "converged: the projected gradient of ρK + I vanished",
            Self::StepTooSmall => "converged: no step raises ρK + I any further (local maximum)",
            Self::NoProgress => "converged: ρK + I no longer improves",
            Self::NoSelfMotion => {
                "stopped: the free joints have no nullspace, so there is no self-motion"
            }
            Self::Singular => "stopped: the arm is at a singularity (σ6 of the free joints ≈ 0)",
        }
    }
}

/// The outcome of one [`Stepper::step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// The configuration moved; ρK + I did not decrease.
    Moved {
        /// ρK + I after the step.
        objective: f64,
        /// Joint-space length of the step, rad.
        length: f64,
    },
    /// The stepper has finished and will not move again.
    Finished(Finish),
}

/// A configuration with its FK and Jacobian ([`ChainEval`]) and its measures: the objective
/// and gradients from the fast kernel ([`crate::kernel`]), the full reference analysis only
/// when asked for.
#[derive(Debug, Clone)]
struct Evaluated {
    /// θ (entries `n..` zero).
    theta: JointVec,
    eval: ChainEval,
    /// K, I, their gradients, the runner-up failure and the probes that bound ρK + I at
    /// the line-search candidates around this configuration.
    ascent: AscentAnalysis,
    reference: OnceLock<FaultAnalysis>,
    objective: f64,
    /// `(m, rad)` error from the held pose.
    pose_error: (f64, f64),
}

impl Evaluated {
    /// The start configuration: it defines the held pose, so its pose error is zero. `reach`
    /// as in [`Self::analyze`].
    fn start(chain: &Chain, theta: &[f64], rho: f64, reach: f64) -> Self {
        let mut th = [0.0; MAX_JOINTS];
        th[..theta.len()].copy_from_slice(theta);
        let eval = chain.evaluate(theta);
        let ascent = analyze_ascent_within(&eval, reach);
        Self {
            theta: th,
            objective: rho * ascent.k + ascent.isotropy,
            eval,
            ascent,
            reference: OnceLock::new(),
            pose_error: (0.0, 0.0),
        }
    }

    /// Analyses `self.eval` (already evaluated at `self.theta`) and stores the results; the
    /// runner-up failure is looked for within `reach`·‖∇K‖ of K, the window of the kink test
    /// in [`Stepper::directions`] if this configuration becomes the current one.
    fn analyze(&mut self, rho: f64, pose_error: (f64, f64), reach: f64) {
        self.ascent = analyze_ascent_within(&self.eval, reach);
        self.objective = rho * self.ascent.k + self.ascent.isotropy;
        self.reference = OnceLock::new();
        self.pose_error = pose_error;
    }

    fn analysis(&self) -> &FaultAnalysis {
        self.reference.get_or_init(|| {
            let e = &self.eval;
            analyze(&Jacobian::from_fn(e.n, |r, c| e.columns[c][r]))
        })
    }
}

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// The kink test's window per unit of ‖∇K‖ at step length h: a runner-up failure within
/// 2h·‖∇K‖ of K can overtake F within one step, so the max-min direction is tried.
fn kink_reach(h: f64) -> f64 {
    2.0 * h
}

/// What became of a line-search candidate ([`Stepper::corrected`]).
enum Trial {
    /// Newton failed, the pose error or a joint limit is violated, or ρK + I is not finite.
    Infeasible,
    /// Rejected unanalysed: ρK + I is provably below the current value; the upper bound.
    Below(f64),
    /// Analysed: its objective is in the scratch configuration.
    Analysed,
}

/// The step length to retry after a candidate at `h` was rejected: the maximiser
/// `s·h²/(2(s·h + loss))` of the quadratic through the current value (slope `s`) and the
/// candidate's, `loss` below it, kept within [h/10, h/2]; h/2 when the loss is unknown.
fn retry_length(h: f64, slope: f64, loss: Option<f64>) -> f64 {
    let best = loss.map_or(f64::NAN, |loss| slope * h * h / (2.0 * (slope * h + loss)));
    if best.is_finite() {
        best.clamp(0.1 * h, 0.5 * h)
    } else {
        0.5 * h
    }
}

/// Summary of a [`Stepper::run`].
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// Steps taken.
    pub steps: usize,
    /// How it finished; `None` if it hit the step limit or was cancelled.
    pub finish: Option<Finish>,
}

/// Nullspace stepper state (eq. 8).
#[derive(Debug, Clone)]
pub struct Stepper {
    robot: Robot,
    chain: Chain,
    config: StepperConfig,
    free: FreeJoints,
    target: Frame,
    current: Box<Evaluated>,
    /// Where line-search candidates are built; swapped with `current` on acceptance.
    scratch: Box<Evaluated>,
    step_length: f64,
    /// Curvature `c` of ρK + I along the last accepted step, from the quadratic model
    /// `gain(h) = s·h − c·h²/2` (s the slope along the step's direction); `None` until a
    /// step is accepted or when the model is not concave.
    curvature: Option<f64>,
    steps: usize,
    /// Line-search candidates built (each a move, a Newton correction and an analysis or a
    /// bound), accepted or not.
    candidates: usize,
    no_progress: usize,
    finish: Option<Finish>,
    max_position_error: f64,
    max_orientation_error: f64,
}

impl Stepper {
    /// A stepper at `theta` (rad) that holds the current end-effector pose; `locked` lists
    /// 0-based joints that must not move.
    #[expect(
        clippy::needless_pass_by_value,
        reason = "the public signature predates the stack-allocated state"
    )]
    pub fn new(
        robot: Robot,
        theta: Vec<f64>,
        locked: &[usize],
        config: StepperConfig,
    ) -> Result<Self> {
        robot.check_theta(&theta, "theta")?;
        let n = robot.dof();
        if let Some(&bad) = locked.iter().find(|&&l| l >= n) {
            return Err(Error::invalid(
                "lock",
                format!(
                    "joint {} does not exist (the robot has {n} joints)",
                    bad + 1
                ),
            ));
        }
        check_rho(config.rho)?;
        let free = FreeJoints::without(n, locked);
        let chain = Chain::new(&robot);
        let current = Box::new(Evaluated::start(
            &chain,
            &theta,
            config.rho,
            kink_reach(config.initial_step),
        ));
        Ok(Self {
            chain,
            target: current.eval.end_effector(),
            scratch: current.clone(),
            step_length: config.initial_step,
            curvature: None,
            robot,
            config,
            free,
            current,
            steps: 0,
            candidates: 0,
            no_progress: 0,
            finish: None,
            max_position_error: 0.0,
            max_orientation_error: 0.0,
        })
    }

    /// Current configuration (rad).
    pub fn theta(&self) -> &[f64] {
        &self.current.theta[..self.chain.dof()]
    }

    /// Measures at the current configuration (the reference analysis of
    /// [`crate::reference::measures::analyze`], computed on first use after each step).
    pub fn measures(&self) -> &FaultMeasures {
        &self.current.analysis().measures
    }

    /// K (eq. 3) and I (eq. 7) at the current configuration, from the fast kernel: the two
    /// parts of the objective ρK + I, without the reference analysis of [`Self::measures`].
    pub fn k_and_isotropy(&self) -> (f64, f64) {
        (self.current.ascent.k, self.current.ascent.isotropy)
    }

    /// ρK + I at the current configuration.
    pub fn objective(&self) -> f64 {
        self.current.objective
    }

    /// Steps taken so far.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Line-search candidates built so far, accepted or rejected: the line search's cost.
    pub fn candidates(&self) -> usize {
        self.candidates
    }

    /// How the stepper finished, once it has.
    pub fn finish(&self) -> Option<Finish> {
        self.finish
    }

    /// The pose being held.
    pub fn target(&self) -> &Frame {
        &self.target
    }

    /// Largest pose error of any accepted configuration so far: `(m, rad)`.
    pub fn max_pose_error(&self) -> (f64, f64) {
        (self.max_position_error, self.max_orientation_error)
    }

    /// The robot being moved.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// Candidate ascent directions on the free joints (step 1 of the module docs), at most
    /// two, written to `out`; returns how many: the max-min direction first when a runner-up
    /// failure is within one step of K, then the projected gradient of the worst failure's
    /// ρ·fσm + I.
    fn directions(&self, projector: &NullspaceProjector<'_>, out: &mut [JointVec; 2]) -> usize {
        let cur = &*self.current;
        let n = self.chain.dof();
        let m = self.free.len();
        let a = &cur.ascent;
        let (grad_k, grad_i) = (&a.grad_k[..n], &a.grad_i[..n]);
        let rho = self.config.rho;
        let mut d_worst = [0.0; MAX_JOINTS];
        projector.project(
            &self.free.restrict(rho, grad_k, grad_i)[..m],
            &mut d_worst[..m],
        );
        let mut count = 0;
        if let Some(second) = &a.runner_up
            && rho > 0.0
        {
            let slope = norm(grad_k);
            if second.sigma - a.k <= kink_reach(self.step_length) * slope {
                let g2 = second.gradient(&cur.eval);
                let mut d_second = [0.0; MAX_JOINTS];
                projector.project(
                    &self.free.restrict(rho, &g2[..n], grad_i)[..m],
                    &mut d_second[..m],
                );
                let combined = &mut out[count];
                *combined = [0.0; MAX_JOINTS];
                if min_norm_segment(&d_worst[..m], &d_second[..m], &mut combined[..m])
                    && norm(&combined[..m]) > DIRECTION_EPS
                {
                    count += 1;
                }
            }
        }
        let nw = norm(&d_worst[..m]);
        if nw > DIRECTION_EPS || !nw.is_finite() {
            out[count] = d_worst;
            count += 1;
        }
        count
    }

    /// Moves the free joints by `delta` from the current configuration and restores the held
    /// pose, building the candidate in `self.scratch`; false if Newton fails, the pose error
    /// stays above [`POSE_TOLERANCE`], a joint limit is violated or the objective is not
    /// finite. `well_conditioned` (σ₆ of the free joints ≥ [`FAST_SOLVE_SIGMA`] at the
    /// current θ) allows the undamped normal-equations solve; otherwise the damped SVD solve
    /// is used.
    /// `farther`: the probes of an analysed (and rejected) candidate farther along the same
    /// ray, with this candidate's fraction of its distance, to tighten the rejection bound.
    fn corrected(
        &mut self,
        delta: &[f64],
        well_conditioned: bool,
        farther: Option<(&Probes, f64)>,
    ) -> Trial {
        // If accepted, the next step's kink test runs at the grown step length (`accept`).
        let reach = kink_reach((self.step_length * 1.5).min(self.config.max_step));
        let Self {
            chain,
            free,
            target,
            current,
            scratch,
            robot,
            config,
            ..
        } = self;
        let n = chain.dof();
        let next = &mut **scratch;
        next.theta = current.theta;
        for (d, &i) in delta.iter().zip(free.index()) {
            next.theta[i] += d;
        }
        let newton = NewtonOptions {
            max_iterations: NEWTON_ITERATIONS,
            tolerance: NEWTON_TARGET,
            max_joint_step: f64::INFINITY,
            damping: Damping::SingularityRobust { well_conditioned },
        };
        let task = Task::Pose(*target);
        let Some(err) = correct(
            chain,
            &task,
            free,
            &mut next.theta[..n],
            &mut next.eval,
            &newton,
        ) else {
            return Trial::Infeasible;
        };
        let theta = &next.theta[..n];
        if err.0 > POSE_TOLERANCE
            || err.1 > POSE_TOLERANCE
            || theta.iter().any(|t| !t.is_finite())
            || !robot.within_limits(theta)
        {
            return Trial::Infeasible;
        }
        // A candidate whose objective is provably below the current one is rejected without
        // its analysis: the same decision the analysis would lead to (the margin covers the
        // kernel's error), at a fraction of the cost.
        if let Some(probes) = &current.ascent.probes {
            let columns = &next.eval.columns[..n];
            let margin = REJECT_MARGIN * (1.0 + config.rho) * (1.0 + current.objective.abs());
            let proved = |p: &Probes| {
                let bound = p.objective_upper_bound(columns, config.rho);
                (bound + margin < current.objective).then_some(bound)
            };
            let mut bound = proved(probes);
            if bound.is_none()
                && let Some((far, t)) = farther
            {
                bound = proved(far).or_else(|| proved(&probes.interpolated(far, t)));
            }
            if let Some(bound) = bound {
                return Trial::Below(bound);
            }
        }
        next.analyze(config.rho, err, reach);
        if next.objective.is_finite() {
            Trial::Analysed
        } else {
            Trial::Infeasible
        }
    }

    /// One step of eq. 8 with step control; see the module docs.
    pub fn step(&mut self) -> StepOutcome {
        if let Some(f) = self.finish {
            return StepOutcome::Finished(f);
        }
        let outcome = self.try_step();
        if let StepOutcome::Finished(f) = outcome {
            self.finish = Some(f);
        }
        outcome
    }

    fn try_step(&mut self) -> StepOutcome {
        let cur = &*self.current;
        // Six free joints or fewer have no nullspace in a 6-D task, singular or not.
        if self.free.len() <= 6 {
            return StepOutcome::Finished(Finish::NoSelfMotion);
        }
        // σ₆ of the free joints: the kernel's σ₆ of J when every joint is free, else an SVD
        // of the free columns (which then also serves the projection).
        let (sigma6, svd) = if self.free.is_all() {
            (cur.ascent.sigma_min, None)
        } else {
            let svd = self
                .free
                .with_columns(&cur.eval, |cols| Svd6::new(&task_matrix(cols, 6)));
            (svd.sigma_min6(), Some(svd))
        };
        if sigma6.is_nan() || sigma6 < SINGULAR_SIGMA {
            return StepOutcome::Finished(Finish::Singular);
        }
        let well_conditioned = sigma6 >= FAST_SOLVE_SIGMA;
        let mut candidates = [[0.0; MAX_JOINTS]; 2];
        let factors = cur.ascent.gram.filter(|_| self.free.is_all());
        let count = self.free.with_columns(&cur.eval, |cols| {
            let gram = match (well_conditioned, factors) {
                (false, _) => None,
                (true, Some(ldlt)) => Some(GramSolver::with_factors(cols, ldlt)),
                (true, None) => GramSolver::new(cols),
            };
            let projector = match (gram, svd) {
                (Some(g), _) => NullspaceProjector::Gram(g),
                (None, Some(svd)) => NullspaceProjector::Svd(svd),
                (None, None) => NullspaceProjector::Svd(Svd6::new(&task_matrix(cols, 6))),
            };
            self.directions(&projector, &mut candidates)
        });
        let m = self.free.len();
        let candidates = &candidates[..count];
        if candidates.iter().any(|d| !norm(&d[..m]).is_finite()) {
            return StepOutcome::Finished(Finish::Singular);
        }
        if candidates.is_empty() {
            return StepOutcome::Finished(Finish::Stationary);
        }
        let initial = self.step_length;
        for d in candidates {
            let nd = norm(&d[..m]);
            // The slope along d̂ is ‖d‖; the last step's curvature predicts the best length
            // s/c (module docs, *Step length*).
            let predicted = self.curvature.map_or(f64::INFINITY, |c| nd / c);
            let mut unit = [0.0; MAX_JOINTS];
            for c in 0..m {
                unit[c] = d[c] / nd;
            }
            self.step_length = initial.min(predicted).max(self.config.min_step);
            // Probes and step length of the last analysed, rejected candidate on this ray.
            let mut farther: Option<(Probes, f64)> = None;
            while self.step_length >= self.config.min_step {
                let mut delta = [0.0; MAX_JOINTS];
                for c in 0..m {
                    delta[c] = unit[c] * self.step_length;
                }
                let far = farther.as_ref().map(|(p, h)| (p, self.step_length / h));
                // How far below the current objective the candidate is (a lower bound when
                // only its upper bound is known), for the retry's step length.
                self.candidates += 1;
                let loss = match self.corrected(&delta[..m], well_conditioned, far) {
                    Trial::Analysed => {
                        if self.scratch.objective >= self.current.objective {
                            return self.accept(norm(&delta[..m]), nd);
                        }
                        if let Some(p) = self.scratch.ascent.probes {
                            farther = Some((p, self.step_length));
                        }
                        Some(self.current.objective - self.scratch.objective)
                    }
                    Trial::Below(bound) => Some(self.current.objective - bound),
                    Trial::Infeasible => None,
                };
                self.step_length = retry_length(self.step_length, nd, loss);
            }
        }
        StepOutcome::Finished(Finish::StepTooSmall)
    }

    /// Makes the candidate in `self.scratch` the current configuration; `slope` is ρK + I's
    /// slope along the step's direction (for the curvature fit).
    fn accept(&mut self, length: f64, slope: f64) -> StepOutcome {
        std::mem::swap(&mut self.current, &mut self.scratch);
        let gain = self.current.objective - self.scratch.objective;
        let h = self.step_length;
        let c = 2.0 * (slope * h - gain) / (h * h);
        self.curvature = (c > 0.0 && c.is_finite()).then_some(c);
        let (ep, eo) = self.current.pose_error;
        self.max_position_error = self.max_position_error.max(ep);
        self.max_orientation_error = self.max_orientation_error.max(eo);
        self.steps += 1;
        self.step_length = (self.step_length * 1.5).min(self.config.max_step);
        if gain <= self.config.ftol * self.current.objective.abs().max(1.0) {
            self.no_progress += 1;
            if self.no_progress >= self.config.patience {
                return StepOutcome::Finished(Finish::NoProgress);
            }
        } else {
            self.no_progress = 0;
        }
        StepOutcome::Moved {
            objective: self.current.objective,
            length,
        }
    }

    /// Steps until finished, `max_steps` reached or `cancel()` returns true.
    pub fn run(&mut self, max_steps: usize, mut cancel: impl FnMut(&Self) -> bool) -> RunSummary {
        let start = self.steps;
        while self.steps - start < max_steps && !cancel(self) {
            if let StepOutcome::Finished(f) = self.step() {
                return RunSummary {
                    steps: self.steps - start,
                    finish: Some(f),
                };
            }
        }
        RunSummary {
            steps: self.steps - start,
            finish: self.finish,
        }
    }
}

#[cfg(test)]
mod tests {
    use rand::rngs::SmallRng;
    use rand::{Rng as _, SeedableRng as _};

    use super::{FAST_SOLVE_SIGMA, Stepper, StepperConfig, kink_reach, norm, retry_length};
    use crate::model::robot::MAX_JOINTS;
    use crate::solvers::min_norm_hull::min_norm_segment;
    use crate::solvers::{GramSolver, NullspaceProjector};

    fn dot(a: &[f64], b: &[f64]) -> f64 {
        a.iter().zip(b).map(|(x, y)| x * y).sum()
    }

    /// Near a kink (the runner-up failure f′ within the kink window of K) the first candidate
    /// direction d is the max-min one: ⟨P∇(ρσ + I), d⟩ ≥ ‖d‖² for both F and f′, so both
    /// rise at first order, also where the worst failure's own gradient would lower f′.
    #[test]
    fn near_a_kink_the_first_direction_raises_both_failures() {
        let robot = crate::model::presets::preset("optimized").expect("preset");
        let mut rng = SmallRng::seed_from_u64(5);
        let (mut kinks, mut conflicts) = (0, 0);
        for _ in 0..3000 {
            let theta: Vec<f64> = (0..7)
                .map(|_| rng.random_range(-std::f64::consts::PI..std::f64::consts::PI))
                .collect();
            let s =
                Stepper::new(robot.clone(), theta, &[], StepperConfig::default()).expect("stepper");
            let cur = &*s.current;
            let a = &cur.ascent;
            let Some(second) = &a.runner_up else { continue };
            let window = kink_reach(s.step_length) * norm(&a.grad_k[..7]);
            if second.sigma - a.k > window || a.sigma_min < FAST_SOLVE_SIGMA {
                continue;
            }
            let Some(gram) = GramSolver::new(&cur.eval.columns[..7]) else {
                continue;
            };
            let projector = NullspaceProjector::Gram(gram);
            let mut out = [[0.0; MAX_JOINTS]; 2];
            let count = s.directions(&projector, &mut out);
            let (mut p1, mut p2) = ([0.0; 7], [0.0; 7]);
            projector.project(&s.free.restrict(1.0, &a.grad_k, &a.grad_i)[..7], &mut p1);
            let g2 = second.gradient(&cur.eval);
            projector.project(&s.free.restrict(1.0, &g2, &a.grad_i)[..7], &mut p2);
            let mut hull = [0.0; 7];
            if !min_norm_segment(&p1, &p2, &mut hull) || norm(&hull) <= 1e-12 {
                // A Clarke-stationary kink: nothing raises both, and the stepper tries the
                // worst failure's direction alone.
                continue;
            }
            assert_eq!(count, 2, "at a kink the max-min direction is tried first");
            let d = &out[0][..7];
            let dd = dot(d, d);
            for (name, p) in [("F", &p1), ("f′", &p2)] {
                let slope = dot(p, d);
                assert!(
                    slope >= dd * (1.0 - 1e-9) - 1e-15,
                    "{name}: ⟨P∇, d⟩ = {slope:e} < ‖d‖² = {dd:e} (count {count})"
                );
            }
            // Where ⟨P∇σ_f′, P∇σ_F⟩ < ‖P∇σ_F‖², the worst failure's own direction would fail
            // the test above: only the max-min combination passes it.
            if dot(&p1, &p2) < dot(&p1, &p1) {
                conflicts += 1;
            }
            kinks += 1;
        }
        // Seed 5 gives 624 kinks, 277 of them where the worst failure alone would not do.
        assert!(
            kinks >= 300 && conflicts >= 100,
            "{kinks} kinks, {conflicts} conflicts"
        );
    }

    /// Outside the kink window — the runner-up more than 2h·‖∇K‖ above K (the README's "one
    /// step"), h the current step length — the only candidate is the worst failure's own
    /// projected gradient, bit for bit: the max-min direction is not tried. Together with the
    /// test above this pins the window's size (a wider or narrower window fails one of them).
    #[test]
    fn outside_the_kink_window_the_worst_failures_direction_alone_is_taken() {
        let robot = crate::model::presets::preset("optimized").expect("preset");
        let mut rng = SmallRng::seed_from_u64(6);
        let mut outside = 0;
        for _ in 0..3000 {
            let theta: Vec<f64> = (0..7)
                .map(|_| rng.random_range(-std::f64::consts::PI..std::f64::consts::PI))
                .collect();
            let s =
                Stepper::new(robot.clone(), theta, &[], StepperConfig::default()).expect("stepper");
            let cur = &*s.current;
            let a = &cur.ascent;
            let Some(second) = &a.runner_up else { continue };
            let window = 2.0 * s.step_length * norm(&a.grad_k[..7]);
            let gap = second.sigma - a.k;
            // Just outside: within 50 windows, where a wider window would take it as a kink.
            if gap <= window * (1.0 + 1e-9) || gap > 50.0 * window || a.sigma_min < FAST_SOLVE_SIGMA
            {
                continue;
            }
            let Some(gram) = GramSolver::new(&cur.eval.columns[..7]) else {
                continue;
            };
            let projector = NullspaceProjector::Gram(gram);
            let mut out = [[0.0; MAX_JOINTS]; 2];
            let count = s.directions(&projector, &mut out);
            let mut p1 = [0.0; 7];
            projector.project(&s.free.restrict(1.0, &a.grad_k, &a.grad_i)[..7], &mut p1);
            assert_eq!(count, 1, "gap {gap:e} > window {window:e}: one direction");
            assert_eq!(&out[0][..7], &p1[..], "the worst failure's own direction");
            outside += 1;
        }
        assert!(
            outside >= 100,
            "only {outside} starts just outside the window"
        );
    }

    /// On an exactly quadratic objective `gain(h) = s·h − c·h²/2`, the retry after a loss at
    /// h lands on its maximiser s/c, and the curvature fitted from any accepted step is c.
    #[test]
    fn retry_length_is_the_maximiser_of_the_quadratic_model() {
        let (s, c) = (0.8, 40.0);
        let gain = |h: f64| s * h - c * h * h / 2.0;
        for h in [0.045, 0.06, 0.1, 0.2] {
            let loss = -gain(h);
            assert!(loss > 0.0);
            let best = (s / c).clamp(0.1 * h, 0.5 * h);
            let got = retry_length(h, s, Some(loss));
            assert!((got - best).abs() <= 1e-15, "h {h}: {got} vs {best}");
        }
        // The fit of the accepted-step rule, c = 2(s·h − Δ)/h², recovers c exactly.
        let h = 0.01;
        let fitted = 2.0 * (s * h - gain(h)) / (h * h);
        assert!((fitted - c).abs() <= 1e-9 * c, "{fitted}");
        // Unknown loss (Newton or a limit failed): halve. A loss of NaN cannot steer it.
        assert_eq!(retry_length(0.1, s, None), 0.05);
        assert_eq!(retry_length(0.1, s, Some(f64::NAN)), 0.05);
        // A huge loss is clamped to a tenth, a tiny one to a half.
        assert_eq!(retry_length(0.1, s, Some(1e9)), 0.1 * 0.1);
        assert_eq!(retry_length(0.1, s, Some(1e-30)), 0.05);
    }
}
