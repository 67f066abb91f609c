//! The Newton pose corrector: `θ ← θ + J⁺e` on the free joints until the end effector is back
//! on its [`Task`] (the pose-error term of eq. 8's footnote 1). The stepper corrects each
//! candidate step with it, the IK of the studies solves from random starts with it, and the
//! manifold ascent and loop tracing correct their predictor steps with it.
//!
//! J⁺e is the minimum-norm step `Jᵀ(JJᵀ + λ²I)⁻¹e`, orthogonal to the self-motion directions,
//! on the task rows of J ([`GramSolver`] for the normal equations). How λ is chosen is the
//! one thing the callers differ in ([`Damping`]).

use nalgebra::Vector6;

use super::free_joints::{FreeJoints, JointVec};
use super::projector::{GramSolver, task_matrix};
use super::task::Task;
use crate::kernel::{Chain, ChainEval};
use crate::linalg::damped_pinv::damped_solve;
use crate::model::robot::MAX_JOINTS;
use crate::spatial::pose_error::error_norms;

/// How Newton's linear step is damped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Damping {
    /// Levenberg–Marquardt, for IK from far away: λ² = (10⁻¹⁴ + 10⁻⁴·min(‖e‖, 1)²)·tr(JJᵀ)/m,
    /// large while the error is and vanishing with it.
    Levenberg,
    /// Only near singularities, for corrections that start close (the stepper): the undamped
    /// normal equations while `well_conditioned` (σ_min ≥ [`super::projector::FAST_SOLVE_SIGMA`]
    /// where the correction starts), else the damped SVD solve of
    /// [`crate::linalg::damped_pinv::damped_solve`] (λ > 0 only when σ_min < 10⁻³).
    SingularityRobust {
        /// Whether the undamped normal equations may be used.
        well_conditioned: bool,
    },
}

/// Newton options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Most iterations.
    pub max_iterations: usize,
    /// Converged when both the position (m) and orientation (rad) errors are below this.
    pub tolerance: f64,
    /// Largest change of any joint per iteration, rad (the step is scaled down to it).
    pub max_joint_step: f64,
    /// How the linear step is damped.
    pub damping: Damping,
}

impl NewtonOptions {
    /// For IK from arbitrary starts.
    pub const SOLVE: Self = Self {
        max_iterations: 100,
        tolerance: 1e-10,
        max_joint_step: 0.5,
        damping: Damping::Levenberg,
    };
    /// For correcting a configuration that is already close to the task manifold.
    pub const CORRECT: Self = Self {
        max_iterations: 12,
        tolerance: 1e-10,
        max_joint_step: 0.2,
        damping: Damping::Levenberg,
    };
}

/// Newton from `theta` (length n, updated in place) towards `task`, moving only the `free`
/// joints: at most `max_iterations` steps, stopping as soon as both error norms are within
/// the tolerance. Returns the last error norms `(m, rad)` (within the tolerance when it
/// converged; the caller decides what an unconverged error means), with `eval` holding FK and
/// J at the final θ; `None` when the error is not finite or a linear step fails.
#[inline]
pub fn correct(
    chain: &Chain,
    task: &Task,
    free: &FreeJoints,
    theta: &mut [f64],
    eval: &mut ChainEval,
    opts: &NewtonOptions,
) -> Option<(f64, f64)> {
    let m = task.dim();
    let mut iteration = 0;
    loop {
        chain.evaluate_into(theta, eval);
        let e = task.residual(eval);
        let (ep, eo) = error_norms(&e);
        if !(ep.is_finite() && eo.is_finite()) {
            return None;
        }
        if (ep <= opts.tolerance && eo <= opts.tolerance) || iteration == opts.max_iterations {
            return Some((ep, eo));
        }
        // J's linear rows are divided by the length scale L: so is the position error, so that
        // J⁺e is the same step in radians (x · 1 = x: unchanged at L = 1).
        let mut e = e;
        for r in 0..3 {
            e[r] *= eval.inv_length;
        }
        let mut dx = [0.0; MAX_JOINTS];
        if !linear_step(free, eval, m, &e, opts.damping, &mut dx) {
            return None;
        }
        let biggest = dx[..free.len()].iter().fold(0.0_f64, |a, s| a.max(s.abs()));
        let scale = if biggest > opts.max_joint_step {
            opts.max_joint_step / biggest
        } else {
            1.0
        };
        for (d, &i) in dx.iter().zip(free.index()) {
            theta[i] += scale * d;
        }
        iteration += 1;
    }
}

/// `dx = J⁺e` on the free joints' task rows, damped as `damping` says; false if it fails.
#[inline]
fn linear_step(
    free: &FreeJoints,
    eval: &ChainEval,
    m: usize,
    e: &Vector6<f64>,
    damping: Damping,
    dx: &mut JointVec,
) -> bool {
    let e6: [f64; 6] = (*e).into();
    free.with_columns(eval, |cols| {
        let c = cols.len();
        match damping {
            Damping::Levenberg => {
                let relative = 1e-14 + 1e-4 * e.norm().min(1.0).powi(2);
                GramSolver::levenberg(cols, m, relative)
                    .is_some_and(|s| s.solve_min_norm(&e6, &mut dx[..c]))
            }
            Damping::SingularityRobust { well_conditioned } => {
                let fast = well_conditioned
                    && GramSolver::for_rows(cols, m, 0.0)
                        .is_some_and(|s| s.solve_min_norm(&e6, &mut dx[..c]));
                if !fast {
                    let x = damped_solve(&task_matrix(cols, m), e);
                    dx[..c].copy_from_slice(x.as_slice());
                }
                dx[..c].iter().all(|x| x.is_finite())
            }
        }
    })
}
