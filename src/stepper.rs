//! The self-motion stepper of eq. 8: `θ̇ = (I − J⁺J)(ρ∇K + ∇I)` on the free joints, with the
//! pose-error correction of footnote 1 so that the end effector does not move.
//!
//! Each [`Stepper::step`]:
//! 1. projects `ρ∇K + ∇I` onto the nullspace of the free joints' Jacobian. Near a kink, where a
//!    second failure f′ is within one step of the worst one F, it uses instead the min-norm
//!    convex combination of the projected gradients of `ρ·fσm + I` for F and f′, a direction
//!    that raises both (the max-min ascent direction), so it does not chatter across the kink;
//! 2. moves a step of length h (rad) along it and restores the start pose with damped
//!    Newton iterations `Δθ = J⁺_λ e` (see [`crate::linalg::damped_pinv`]);
//! 3. accepts only if ρK + I did not decrease, the pose error is ≤ [`POSE_TOLERANCE`] and the
//!    joint limits hold; otherwise halves h and retries (h grows ×1.5 after each success).
//!
//! It converges when the ascent direction vanishes, when no step ≥ `min_step` is accepted,
//! or when `patience` steps in a row each gain less than `ftol` (relative). It stops with a
//! reason when the free joints have no nullspace or the arm is singular (σ₆ of the free
//! joints' Jacobian below [`SINGULAR_SIGMA`]).

use std::sync::OnceLock;

use nalgebra::{DVector, Dyn, OMatrix, U6};

use crate::error::{Error, Result};
use crate::frame::Frame;
use crate::gradients::failure_gradient;
use crate::kernel::{FastAnalysis, FaultKernel};
use crate::kinematics::{Jacobian, Kinematics};
use crate::linalg::damped_pinv::{damped_solve, normal_solve};
use crate::linalg::svd::Svd6;
use crate::measures::{FaultAnalysis, FaultMeasures, analyze};
use crate::pose_error::{error_norms, pose_error};
use crate::robot::Robot;

/// Largest pose error (m and rad) an accepted step may leave.
pub const POSE_TOLERANCE: f64 = 1e-10;
/// Newton iterations stop once both error norms are below this.
const NEWTON_TARGET: f64 = 1e-13;
/// Most Newton iterations per step.
const NEWTON_ITERATIONS: usize = 12;
/// Ascent directions shorter than this count as zero.
const DIRECTION_EPS: f64 = 1e-12;
/// σ₆ of the free joints' Jacobian above which Newton uses the undamped normal equations.
pub const FAST_SOLVE_SIGMA: f64 = 1e-2;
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

/// A configuration with its kinematics and measures: the objective and gradients from the
/// fast kernel ([`crate::kernel`]), the full reference analysis only when asked for.
#[derive(Debug, Clone)]
struct Evaluated {
    theta: Vec<f64>,
    kin: Kinematics,
    jacobian: Jacobian,
    fast: FastAnalysis,
    reference: OnceLock<FaultAnalysis>,
    objective: f64,
    /// `(m, rad)` error from the held pose.
    pose_error: (f64, f64),
}

impl Evaluated {
    fn new(
        kernel: &FaultKernel,
        kin: Kinematics,
        theta: Vec<f64>,
        rho: f64,
        pose_error: (f64, f64),
    ) -> Self {
        let jacobian = kin.jacobian();
        let fast = kernel.analyze(&theta);
        let objective = rho * fast.failures.k + fast.isotropy;
        Self {
            theta,
            kin,
            jacobian,
            fast,
            reference: OnceLock::new(),
            objective,
            pose_error,
        }
    }

    /// The start configuration: it defines the held pose, so its pose error is zero.
    fn start(kernel: &FaultKernel, robot: &Robot, theta: Vec<f64>, rho: f64) -> Self {
        let kin = Kinematics::new(robot, &theta);
        Self::new(kernel, kin, theta, rho, (0.0, 0.0))
    }

    fn analysis(&self) -> &FaultAnalysis {
        self.reference.get_or_init(|| analyze(&self.jacobian))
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
    kernel: FaultKernel,
    config: StepperConfig,
    free: Vec<usize>,
    target: Frame,
    current: Evaluated,
    step_length: f64,
    steps: usize,
    no_progress: usize,
    finish: Option<Finish>,
    max_position_error: f64,
    max_orientation_error: f64,
}

fn select_columns(j: &Jacobian, cols: &[usize]) -> OMatrix<f64, U6, Dyn> {
    OMatrix::<f64, U6, Dyn>::from_fn(cols.len(), |r, c| j[(r, cols[c])])
}

/// Removes from `g` its component in the row space of `svd`'s matrix: `(I − J⁺J) g`.
fn project_nullspace(svd: &Svd6, g: &DVector<f64>) -> DVector<f64> {
    let tol = svd.sigma.first().copied().unwrap_or(0.0) * 1e-12;
    let mut d = g.clone();
    for (i, &s) in svd.sigma.iter().enumerate() {
        if s > tol {
            let v = svd.v.column(i);
            let c = v.dot(g);
            d.axpy(-c, &v, 1.0);
        }
    }
    d
}

impl Stepper {
    /// A stepper at `theta` (rad) that holds the current end-effector pose; `locked` lists
    /// 0-based joints that must not move.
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
        if !config.rho.is_finite() || config.rho < 0.0 {
            return Err(Error::invalid(
                "rho",
                format!("must be a finite number ≥ 0, got {}", config.rho),
            ));
        }
        let free: Vec<usize> = (0..n).filter(|i| !locked.contains(i)).collect();
        let kernel = FaultKernel::new(&robot);
        let current = Evaluated::start(&kernel, &robot, theta, config.rho);
        Ok(Self {
            kernel,
            target: current.kin.end_effector,
            step_length: config.initial_step,
            robot,
            config,
            free,
            current,
            steps: 0,
            no_progress: 0,
            finish: None,
            max_position_error: 0.0,
            max_orientation_error: 0.0,
        })
    }

    /// Current configuration (rad).
    pub fn theta(&self) -> &[f64] {
        &self.current.theta
    }

    /// Measures at the current configuration (the reference analysis of
    /// [`crate::measures::analyze`], computed on first use after each step).
    pub fn measures(&self) -> &FaultMeasures {
        &self.current.analysis().measures
    }

    /// ρK + I at the current configuration.
    pub fn objective(&self) -> f64 {
        self.current.objective
    }

    /// Steps taken so far.
    pub fn steps(&self) -> usize {
        self.steps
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

    /// Candidate ascent directions on the free joints (step 1 of the module docs): the
    /// max-min direction first when a runner-up failure is within one step of K, then the
    /// projected gradient of the worst failure's ρ·fσm + I.
    fn directions(&self, free_svd: &Svd6) -> Vec<DVector<f64>> {
        let cur = &self.current;
        let n = cur.theta.len();
        let fv = &cur.fast.failures;
        let (grad_k, grad_i) = (&cur.fast.grad_k[..n], &cur.fast.grad_i[..n]);
        let rho = self.config.rho;
        let restrict = |g_k: &[f64]| {
            DVector::from_iterator(
                self.free.len(),
                self.free.iter().map(|&i| rho * g_k[i] + grad_i[i]),
            )
        };
        let d_worst = project_nullspace(free_svd, &restrict(grad_k));
        let mut out = Vec::with_capacity(2);
        let runner_up = fv
            .sigma_fail()
            .iter()
            .enumerate()
            .filter(|&(f, _)| f != fv.worst)
            .min_by(|a, b| a.1.total_cmp(b.1));
        if let Some((second, &s2)) = runner_up
            && rho > 0.0
        {
            let slope = grad_k.iter().map(|g| g * g).sum::<f64>().sqrt();
            if s2 - fv.k <= 2.0 * self.step_length * slope {
                let g2 = failure_gradient(&cur.kin, &cur.jacobian, second);
                let d_second = project_nullspace(free_svd, &restrict(&g2));
                let diff = &d_worst - &d_second;
                let dd = diff.norm_squared();
                if dd > 0.0 {
                    let t = (d_worst.dot(&diff) / dd).clamp(0.0, 1.0);
                    let combined = &d_worst - diff * t;
                    if combined.norm() > DIRECTION_EPS {
                        out.push(combined);
                    }
                }
            }
        }
        if d_worst.norm() > DIRECTION_EPS || !d_worst.norm().is_finite() {
            out.push(d_worst);
        }
        out
    }

    /// Moves the free joints by `delta` and restores the held pose; `None` if Newton fails.
    /// `well_conditioned` (σ₆ of the free joints ≥ [`FAST_SOLVE_SIGMA`] at the current θ)
    /// allows the undamped normal-equations solve; otherwise the damped SVD solve is used.
    fn corrected(&self, delta: &DVector<f64>, well_conditioned: bool) -> Option<Evaluated> {
        let mut theta = self.current.theta.clone();
        for (c, &i) in self.free.iter().enumerate() {
            theta[i] += delta[c];
        }
        let mut converged = None;
        for _ in 0..NEWTON_ITERATIONS {
            let kin = Kinematics::new(&self.robot, &theta);
            let e = pose_error(&self.target, &kin.end_effector);
            let (ep, eo) = error_norms(&e);
            if !(ep.is_finite() && eo.is_finite()) {
                return None;
            }
            if ep <= NEWTON_TARGET && eo <= NEWTON_TARGET {
                converged = Some((kin, (ep, eo)));
                break;
            }
            let jf = select_columns(&kin.jacobian(), &self.free);
            let dx = if well_conditioned {
                normal_solve(&jf, &e).unwrap_or_else(|| damped_solve(&jf, &e))
            } else {
                damped_solve(&jf, &e)
            };
            for (c, &i) in self.free.iter().enumerate() {
                theta[i] += dx[c];
            }
        }
        let (kin, err) = match converged {
            Some(found) => found,
            None => {
                let kin = Kinematics::new(&self.robot, &theta);
                let err = error_norms(&pose_error(&self.target, &kin.end_effector));
                (kin, err)
            }
        };
        if err.0 > POSE_TOLERANCE
            || err.1 > POSE_TOLERANCE
            || theta.iter().any(|t| !t.is_finite())
            || !self.robot.within_limits(&theta)
        {
            return None;
        }
        let eval = Evaluated::new(&self.kernel, kin, theta, self.config.rho, err);
        eval.objective.is_finite().then_some(eval)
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
        let free_j = select_columns(&self.current.jacobian, &self.free);
        let free_svd = Svd6::new(&free_j);
        if free_svd.sigma.len() < 6 || free_svd.sigma[5] < SINGULAR_SIGMA {
            return StepOutcome::Finished(Finish::Singular);
        }
        if self.free.len() <= 6 {
            return StepOutcome::Finished(Finish::NoSelfMotion);
        }
        let candidates = self.directions(&free_svd);
        if candidates.iter().any(|d| !d.norm().is_finite()) {
            return StepOutcome::Finished(Finish::Singular);
        }
        if candidates.is_empty() {
            return StepOutcome::Finished(Finish::Stationary);
        }
        let well_conditioned = free_svd.sigma[5] >= FAST_SOLVE_SIGMA;
        let initial = self.step_length;
        for d in candidates {
            let unit = &d / d.norm();
            self.step_length = initial;
            while self.step_length >= self.config.min_step {
                let delta = &unit * self.step_length;
                match self.corrected(&delta, well_conditioned) {
                    Some(next) if next.objective >= self.current.objective => {
                        return self.accept(next, delta.norm());
                    }
                    _ => self.step_length *= 0.5,
                }
            }
        }
        StepOutcome::Finished(Finish::StepTooSmall)
    }

    fn accept(&mut self, next: Evaluated, length: f64) -> StepOutcome {
        let gain = next.objective - self.current.objective;
        let (ep, eo) = next.pose_error;
        self.max_position_error = self.max_position_error.max(ep);
        self.max_orientation_error = self.max_orientation_error.max(eo);
        self.current = next;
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
