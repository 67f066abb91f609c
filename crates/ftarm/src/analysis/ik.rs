//! Damped Newton inverse kinematics to a 6D pose or a 3D position (§IV.A decides reachability
//! by IK), and the same Newton iteration as the corrector that keeps a configuration on a
//! self-motion manifold (the pose-error term of eq. 8's footnote 1).
//!
//! Each iteration solves `(J Jᵀ + λ² I) y = e`, `Δθ = Jᵀ y` with J the task rows of the
//! geometric Jacobian (all six for a pose, the three linear rows for a position) and e the
//! [`crate::spatial::pose_error`] residual: the minimum-norm Newton step, orthogonal to the self-motion
//! directions, damped far from the solution and undamped (λ² = 10⁻¹⁴·tr/m) near it.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
use rand::Rng;

use super::Arm;
use super::sampling::{config_distance, uniform_config};
use crate::kernel::ChainEval;
use crate::model::robot::Robot;
use crate::spatial::frame::Frame;
use crate::spatial::pose_error::{error_norms, pose_error};

/// What the end effector must do: reach a full pose (m = 6) or a position only (m = 3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Task {
    /// Position and orientation of the end-effector frame.
    Pose(Frame),
    /// Position of the tool point only.
    Position(Vector3<f64>),
}

impl Task {
    /// Task dimension m.
    pub fn dim(&self) -> usize {
        match self {
            Self::Pose(_) => 6,
            Self::Position(_) => 3,
        }
    }

    /// The task `robot` performs at `theta`, of the same kind as `self`.
    #[must_use]
    pub fn at(&self, robot: &Robot, theta: &[f64]) -> Self {
        match self {
            Self::Pose(_) => Self::Pose(end_frame(robot, theta)),
            Self::Position(_) => Self::Position(end_frame(robot, theta).translation),
        }
    }
}

/// The end-effector frame (rotation of frame n, origin at the tool point) without allocation.
pub fn end_frame(robot: &Robot, theta: &[f64]) -> Frame {
    let conv = robot.convention();
    let mut f = Frame::identity();
    for (j, &t) in robot.joints().iter().zip(theta) {
        f = f.compose(&j.transform(conv, t));
    }
    Frame {
        rotation: f.rotation,
        translation: f.transform_point(robot.tool()),
    }
}

/// The residual of `task` at an evaluated configuration (zeros below for a position task) and
/// its position and orientation norms.
pub fn residual(arm: &Arm, task: &Task, theta: &[f64], eval: &ChainEval) -> Vector6<f64> {
    match task {
        Task::Pose(target) => pose_error(target, &end_frame(&arm.robot, theta)),
        Task::Position(p) => Vector6::new(
            p.x - eval.end[0],
            p.y - eval.end[1],
            p.z - eval.end[2],
            0.0,
            0.0,
            0.0,
        ),
    }
}

/// `(J Jᵀ)` of the task rows, padded with the identity below for a position task.
fn task_gram(eval: &ChainEval, m: usize) -> Matrix6<f64> {
    let mut g = Matrix6::zeros();
    for c in &eval.columns[..eval.n] {
        for r in 0..m {
            for s in r..m {
                g[(r, s)] += c[r] * c[s];
            }
        }
    }
    for r in 0..6 {
        for s in 0..r {
            g[(r, s)] = g[(s, r)];
        }
        if r >= m {
            g[(r, r)] = 1.0;
        }
    }
    g
}

/// `Jᵀ (J Jᵀ + λ² I)⁻¹ e` on the task rows; `None` if the system is not positive definite.
pub fn min_norm_step(
    eval: &ChainEval,
    m: usize,
    e: &Vector6<f64>,
    damping: f64,
) -> Option<Vec<f64>> {
    let mut g = task_gram(eval, m);
    let tr: f64 = (0..m).map(|r| g[(r, r)]).sum();
    let lambda2 = damping * tr / m as f64;
    for r in 0..m {
        g[(r, r)] += lambda2;
    }
    let y = if m == 3 {
        let g3: Matrix3<f64> = g.fixed_view::<3, 3>(0, 0).into_owned();
        let y3 = g3.cholesky()?.solve(&Vector3::new(e[0], e[1], e[2]));
        Vector6::new(y3.x, y3.y, y3.z, 0.0, 0.0, 0.0)
    } else {
        g.cholesky()?.solve(e)
    };
    Some(
        eval.columns[..eval.n]
            .iter()
            .map(|c| (0..m).map(|r| c[r] * y[r]).sum())
            .collect(),
    )
}

/// Removes from `g` its component in the row space of the task Jacobian: `(I − J⁺J) g`.
pub fn project_nullspace(eval: &ChainEval, m: usize, g: &[f64]) -> Option<Vec<f64>> {
    let mut jg = Vector6::zeros();
    for (c, gi) in eval.columns[..eval.n].iter().zip(g) {
        for r in 0..m {
            jg[r] += c[r] * gi;
        }
    }
    let corr = min_norm_step(eval, m, &jg, 1e-15)?;
    Some(g.iter().zip(&corr).map(|(a, b)| a - b).collect())
}

/// Newton options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Most iterations.
    pub max_iterations: usize,
    /// Converged when both the position (m) and orientation (rad) errors are below this.
    pub tolerance: f64,
    /// Largest change of any joint per iteration, rad.
    pub max_joint_step: f64,
}

impl NewtonOptions {
    /// For IK from arbitrary starts.
    pub const SOLVE: Self = Self {
        max_iterations: 100,
        tolerance: 1e-10,
        max_joint_step: 0.5,
    };
    /// For correcting a configuration that is already close to the task manifold.
    pub const CORRECT: Self = Self {
        max_iterations: 12,
        tolerance: 1e-10,
        max_joint_step: 0.2,
    };
}

/// Damped Newton from `theta` towards `task`; `Some(θ)` within tolerance and the joint limits.
pub fn newton(
    arm: &Arm,
    task: &Task,
    mut theta: Vec<f64>,
    opts: NewtonOptions,
) -> Option<Vec<f64>> {
    let m = task.dim();
    let mut eval = ChainEval::default();
    for _ in 0..=opts.max_iterations {
        arm.kernel.chain().evaluate_into(&theta, &mut eval);
        let e = residual(arm, task, &theta, &eval);
        let (ep, eo) = error_norms(&e);
        if !(ep.is_finite() && eo.is_finite()) {
            return None;
        }
        if ep <= opts.tolerance && eo <= opts.tolerance {
            return arm.robot.within_limits(&theta).then_some(theta);
        }
        // Levenberg-style damping that vanishes as the error does.
        let size = e.norm();
        let damping = 1e-14 + 1e-4 * size.min(1.0).powi(2);
        let step = min_norm_step(&eval, m, &e, damping)?;
        let biggest = step.iter().fold(0.0_f64, |a, s| a.max(s.abs()));
        let scale = if biggest > opts.max_joint_step {
            opts.max_joint_step / biggest
        } else {
            1.0
        };
        for (t, s) in theta.iter_mut().zip(&step) {
            *t += scale * s;
        }
    }
    None
}

/// IK from `starts` uniform random configurations drawn from `rng` (plus `extra` starts
/// first): every distinct solution found (solutions closer than `distinct` rad in wrapped joint
/// distance count as one).
pub fn solve_from_starts(
    arm: &Arm,
    task: &Task,
    extra: &[Vec<f64>],
    starts: usize,
    rng: &mut impl Rng,
    distinct: f64,
) -> Vec<Vec<f64>> {
    let mut found: Vec<Vec<f64>> = Vec::new();
    let randoms: Vec<Vec<f64>> = (0..starts)
        .map(|_| uniform_config(&arm.robot, rng))
        .collect();
    for start in extra.iter().chain(&randoms) {
        if let Some(sol) = newton(arm, task, start.clone(), NewtonOptions::SOLVE)
            && found.iter().all(|f| config_distance(f, &sol) > distinct)
        {
            found.push(sol);
        }
    }
    found
}
