//! The task x(θ) a measure or a study is about: `planar` (x, y of the tool point, for an arm
//! whose joint axes are all parallel to the world z axis), `position` (x, y, z) or `pose`
//! (position and orientation). K and I of a task are the paper's measures (eqs. 3, 7) on the
//! task's rows of J: the 2 × n Jacobian of (x, y), the 3 × n one of the position, or the
//! whole 6 × n J (linear rows divided by the length scale L, as everywhere).
//!
//! Two paths: [`task_measures`] is the reference (full SVDs of every ᶠJ), [`fast_measures`]
//! the fast one: for `planar` and `position` the closed-form eigenvalues of the 2 × 2 or
//! 3 × 3 Gram matrix ᶠJᶠJᵀ = JJᵀ − j_f j_fᵀ, for `pose` the crate's fault kernel.

use nalgebra::{DMatrix, Matrix3};

use crate::error::{Error, Result};
use crate::kernel::{ChainEval, FaultKernel};
use crate::model::robot::Robot;
use crate::reference::kinematics::Kinematics;

/// Largest |sin α| of a planar arm's DH twist, and largest tilt of its base z axis.
pub const PLANAR_TOLERANCE: f64 = 1e-12;

/// Which task x(θ) is meant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TaskSpace {
    /// x, y of the tool point of an arm whose joint axes are all parallel to the world z axis.
    Planar,
    /// x, y, z of the tool point.
    Position,
    /// The tool frame's position and orientation.
    Pose,
}

impl TaskSpace {
    /// Every task, in the order of the CLI's help.
    pub const ALL: [Self; 3] = [Self::Planar, Self::Position, Self::Pose];

    /// The task's name (`planar`, `position`, `pose`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Planar => "planar",
            Self::Position => "position",
            Self::Pose => "pose",
        }
    }

    /// The task named `s`; an unknown name is refused naming `task`.
    pub fn parse(s: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|t| t.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| {
                Error::invalid(
                    "task",
                    format!(
                        "unknown task '{}': expected planar, position or pose",
                        s.chars().take(40).collect::<String>().escape_debug()
                    ),
                )
            })
    }

    /// m: the rows of J the task constrains (2, 3 or 6).
    pub fn rows(self) -> usize {
        match self {
            Self::Planar => 2,
            Self::Position => 3,
            Self::Pose => 6,
        }
    }

    /// Whether `robot` can do this task: a `planar` task needs every joint axis parallel to
    /// the world z axis (every DH twist α ≡ 0 mod π and the base's z axis vertical), refused
    /// naming `task`. `position` and `pose` fit any arm.
    pub fn check(self, robot: &Robot) -> Result<()> {
        if self != Self::Planar {
            return Ok(());
        }
        if let Some(i) = robot
            .joints()
            .iter()
            .position(|j| j.alpha.sin().abs() > PLANAR_TOLERANCE)
        {
            return Err(Error::invalid(
                "task",
                format!(
                    "a planar task needs every joint axis parallel to the base z axis, but joint {} of '{}' has α = {:.6}°",
                    i + 1,
                    robot.name(),
                    robot.joints()[i].alpha.to_degrees()
                ),
            ));
        }
        let z = robot.base().rotation.column(2);
        if z[0].hypot(z[1]) > PLANAR_TOLERANCE {
            return Err(Error::invalid(
                "task",
                format!(
                    "a planar task needs the base z axis vertical; the base of '{}' tilts it",
                    robot.name()
                ),
            ));
        }
        Ok(())
    }

    /// The task's rows of J (linear rows divided by L) at `theta`: m × n.
    pub fn jacobian(self, robot: &Robot, theta: &[f64]) -> DMatrix<f64> {
        let j = Kinematics::new(robot, theta).jacobian();
        let m = self.rows();
        DMatrix::from_fn(m, j.ncols(), |r, c| j[(r, c)])
    }
}

/// The measures of a task at one configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskMeasures {
    /// ᶠσm: the m-th singular value of J's task rows without column f (0 when n − 1 < m).
    pub sigma_fail: Vec<f64>,
    /// K = min_f ᶠσm (eq. 3 on the task rows).
    pub k: f64,
    /// F = argmin_f ᶠσm, 0-based (the lowest index on a tie).
    pub worst: usize,
    /// I = σm/σ1 of the task rows (eq. 7); 0 for n < m or J = 0.
    pub isotropy: f64,
}

impl TaskMeasures {
    fn from_parts(sigma_fail: Vec<f64>, isotropy: f64) -> Self {
        let (worst, k) =
            sigma_fail
                .iter()
                .copied()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |b, (i, s)| if s < b.1 { (i, s) } else { b },
                );
        Self {
            sigma_fail,
            k,
            worst,
            isotropy,
        }
    }
}

/// The m-th singular value of `j` (m = its rows), 0 when it has fewer columns than rows.
fn sigma_m(j: &DMatrix<f64>) -> f64 {
    if j.ncols() < j.nrows() {
        return 0.0;
    }
    j.singular_values()
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
}

/// K, F, every ᶠσm and I of `task` at `theta`, by full SVDs (the reference path).
pub fn task_measures(robot: &Robot, theta: &[f64], task: TaskSpace) -> TaskMeasures {
    let j = task.jacobian(robot, theta);
    let n = j.ncols();
    let sigma_fail = (0..n)
        .map(|f| sigma_m(&j.clone().remove_column(f)))
        .collect();
    let isotropy = if n < j.nrows() {
        0.0
    } else {
        let s = j.singular_values();
        let max = s.iter().copied().fold(0.0, f64::max);
        if max > 0.0 { sigma_m(&j) / max } else { 0.0 }
    };
    TaskMeasures::from_parts(sigma_fail, isotropy)
}

/// The eigenvalues of the symmetric 3 × 3 `g`, ascending (the trigonometric closed form).
fn eigen3(g: &Matrix3<f64>) -> [f64; 3] {
    let p1 = g[(0, 1)].powi(2) + g[(0, 2)].powi(2) + g[(1, 2)].powi(2);
    let q = g.trace() / 3.0;
    let p2 = (g[(0, 0)] - q).powi(2) + (g[(1, 1)] - q).powi(2) + (g[(2, 2)] - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    if p == 0.0 {
        return [q; 3];
    }
    let b = (g - Matrix3::identity() * q) / p;
    let r = (b.determinant() / 2.0).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    let hi = q + 2.0 * p * phi.cos();
    let lo = q + 2.0 * p * (phi + 2.0 * std::f64::consts::FRAC_PI_3).cos();
    [lo, 3.0 * q - hi - lo, hi]
}

/// The smallest and largest eigenvalue of the Gram matrix of the task rows `m` (2 or 3) of
/// `cols`, skipping column `skip`.
fn gram_extremes(cols: &[[f64; 6]], m: usize, skip: Option<usize>) -> (f64, f64) {
    let mut g = Matrix3::zeros();
    for (k, c) in cols.iter().enumerate() {
        if Some(k) == skip {
            continue;
        }
        for r in 0..m {
            for s in 0..m {
                g[(r, s)] += c[r] * c[s];
            }
        }
    }
    if m == 2 {
        let (a, b, d): (f64, f64, f64) = (g[(0, 0)], g[(0, 1)], g[(1, 1)]);
        let h = ((a - d) / 2.0).hypot(b);
        ((a + d) / 2.0 - h, (a + d) / 2.0 + h)
    } else {
        let e = eigen3(&g);
        (e[0], e[2])
    }
}

/// The fast path of [`task_measures`]: `planar` and `position` from the closed-form
/// eigenvalues of the Gram matrices (σ = √λ, so a ᶠσm below √ε·σ1 carries an absolute
/// error of about √ε·σ1), `pose` from [`FaultKernel`]. `eval` is scratch space.
pub fn fast_measures(
    kernel: &FaultKernel,
    theta: &[f64],
    task: TaskSpace,
    eval: &mut ChainEval,
) -> TaskMeasures {
    let n = kernel.dof();
    if task == TaskSpace::Pose {
        let a = kernel.analyze(theta);
        let sigma_fail = if n > 6 {
            a.failures.sigma_fail[..n].to_vec()
        } else {
            vec![0.0; n]
        };
        return TaskMeasures::from_parts(sigma_fail, a.isotropy);
    }
    kernel.chain().evaluate_into(theta, eval);
    let m = task.rows();
    let cols = &eval.columns[..n];
    let sigma_fail = (0..n)
        .map(|f| {
            if n - 1 < m {
                0.0
            } else {
                gram_extremes(cols, m, Some(f)).0.max(0.0).sqrt()
            }
        })
        .collect();
    let isotropy = if n < m {
        0.0
    } else {
        let (lo, hi) = gram_extremes(cols, m, None);
        if hi > 0.0 {
            (lo.max(0.0) / hi).sqrt()
        } else {
            0.0
        }
    };
    TaskMeasures::from_parts(sigma_fail, isotropy)
}
