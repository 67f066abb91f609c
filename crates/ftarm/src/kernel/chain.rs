//! Allocation-free DH forward kinematics (end-effector pose included) and the 6×n geometric
//! Jacobian (eq. 1, its linear rows divided by the robot's length scale L) on fixed-size
//! arrays, with the same frame conventions as [`crate::reference::kinematics::Kinematics`].
//!
//! The n `sin_cos` are evaluated eight at a time ([`crate::linalg::sincos`]); each joint then costs a
//! closed-form update of the running frame: for the
//! standard convention `R ← R·Rz(θ)·Rx(α)`, `p ← p + a·x′ + d·z` (x′ the new x axis, z the
//! old z axis); for the modified convention `R ← R·Rx(α)·Rz(θ)`, `p ← p + a·x + d·z′`.

use nalgebra::{Matrix3, Vector3};

use crate::linalg::lanes::{F8, LANES};
use crate::linalg::sincos::sin_cos;
use crate::model::dh::Convention;
use crate::model::robot::{MAX_JOINTS, Robot};
use crate::spatial::frame::Frame;

/// A 3-vector.
pub type Vec3 = [f64; 3];
/// A Jacobian column `[z_k × p_k; z_k]` (linear rows on top, eq. 12's ordering).
pub use crate::linalg::Column;

/// One DH row with the twist's sine and cosine precomputed.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Row {
    sin_alpha: f64,
    cos_alpha: f64,
    a: f64,
    d: f64,
    offset: f64,
}

/// A robot's DH chain prepared for repeated evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    n: usize,
    convention: Convention,
    rows: [Row; MAX_JOINTS],
    /// Frame 0 in the world: the columns of its rotation and its origin.
    base_axes: [Vec3; 3],
    base_origin: Vec3,
    tool: Vec3,
    /// The tool frame's rotation (columns), when it is not the identity.
    tool_axes: Option<[Vec3; 3]>,
    /// 1/L, L the robot's length scale: levers and the linear rows of J are multiplied by it.
    inv_length: f64,
}

/// FK and Jacobian at one configuration: joint axes z_k, levers p_k (eq. 12) and columns.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainEval {
    /// Number of joints n.
    pub n: usize,
    /// Unit axis z_k of joint k in the world frame (entries `n..` are zero).
    pub axes: [Vec3; MAX_JOINTS],
    /// p_k / L: from a point on joint k's axis to the end effector, in units of the robot's
    /// length scale L (metres at L = 1).
    pub levers: [Vec3; MAX_JOINTS],
    /// Jacobian columns j_k = `[z_k × p_k / L; z_k]` (the linear rows divided by L).
    pub columns: [Column; MAX_JOINTS],
    /// 1/L: what the linear rows of a residual in metres must be multiplied by to pair with
    /// [`Self::columns`] (Newton's `J⁺e`).
    pub inv_length: f64,
    /// End-effector position (the tool point) in the world frame.
    pub end: Vec3,
    /// End-effector orientation: the x, y and z axes of the tool frame in the world (the
    /// columns of its rotation matrix).
    pub rotation: [Vec3; 3],
}

impl Default for ChainEval {
    fn default() -> Self {
        Self {
            n: 0,
            axes: [[0.0; 3]; MAX_JOINTS],
            levers: [[0.0; 3]; MAX_JOINTS],
            columns: [[0.0; 6]; MAX_JOINTS],
            inv_length: 1.0,
            end: [0.0; 3],
            rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        }
    }
}

impl ChainEval {
    /// The end-effector frame: frame n composed with the tool frame (as
    /// [`crate::reference::kinematics::Kinematics::end_effector`]).
    pub fn end_effector(&self) -> Frame {
        let [x, y, z] = self.rotation;
        Frame {
            rotation: Matrix3::new(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]),
            translation: Vector3::from(self.end),
        }
    }
}

#[inline(always)]
fn axpby(a: f64, x: &Vec3, b: f64, y: &Vec3) -> Vec3 {
    [
        a * x[0] + b * y[0],
        a * x[1] + b * y[1],
        a * x[2] + b * y[2],
    ]
}

#[inline(always)]
fn cross(a: &Vec3, b: &Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl Chain {
    /// Prepares `robot`'s chain.
    pub fn new(robot: &Robot) -> Self {
        let mut rows = [Row::default(); MAX_JOINTS];
        for (row, j) in rows.iter_mut().zip(robot.joints()) {
            let (sin_alpha, cos_alpha) = j.alpha.sin_cos();
            *row = Row {
                sin_alpha,
                cos_alpha,
                a: j.a,
                d: j.d,
                offset: j.theta_offset,
            };
        }
        let columns = |m: &Matrix3<f64>| [0, 1, 2].map(|c| [m[(0, c)], m[(1, c)], m[(2, c)]]);
        let base = robot.base();
        let tool = robot.tool_frame();
        let t = tool.translation;
        Self {
            n: robot.dof(),
            convention: robot.convention(),
            rows,
            base_axes: columns(&base.rotation),
            base_origin: base.translation.into(),
            tool: [t.x, t.y, t.z],
            tool_axes: (tool.rotation != Matrix3::identity()).then(|| columns(&tool.rotation)),
            inv_length: 1.0 / robot.length_scale(),
        }
    }

    /// Number of joints n.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// The robot's length scale L, m.
    pub fn length_scale(&self) -> f64 {
        1.0 / self.inv_length
    }

    /// Evaluates FK and the Jacobian at `theta` (rad, length n) into `out`.
    pub fn evaluate_into(&self, theta: &[f64], out: &mut ChainEval) {
        let n = self.n;
        debug_assert_eq!(theta.len(), n, "theta has the wrong length");
        out.n = n;
        out.inv_length = self.inv_length;
        // Columns of the running rotation R and its origin p. The origins p_k are kept in
        // `out.levers` until the end effector is known (no scratch arrays to zero).
        let [mut x, mut y, mut z] = self.base_axes;
        let mut p = self.base_origin;
        let standard = self.convention == Convention::Standard;
        for k0 in (0..n).step_by(LANES) {
            let m = LANES.min(n - k0);
            let mut angles = F8::splat(0.0);
            for l in 0..m {
                angles.0[l] = theta[k0 + l] + self.rows[k0 + l].offset;
            }
            let (sines, cosines) = sin_cos(angles);
            for (l, row) in self.rows[k0..k0 + m].iter().enumerate() {
                let k = k0 + l;
                let (st, ct) = (sines.0[l], cosines.0[l]);
                let (sa, ca) = (row.sin_alpha, row.cos_alpha);
                if standard {
                    out.axes[k] = z;
                    out.levers[k] = p;
                    // R·Rz(θ): x′ = c x + s y, y′ = −s x + c y; then ·Rx(α) on (y′, z).
                    let xn = axpby(ct, &x, st, &y);
                    let yr = axpby(-st, &x, ct, &y);
                    let yn = axpby(ca, &yr, sa, &z);
                    let zn = axpby(-sa, &yr, ca, &z);
                    p = [
                        p[0] + row.a * xn[0] + row.d * z[0],
                        p[1] + row.a * xn[1] + row.d * z[1],
                        p[2] + row.a * xn[2] + row.d * z[2],
                    ];
                    (x, y, z) = (xn, yn, zn);
                } else {
                    // R·Rx(α) on (y, z), then ·Rz(θ) on (x, y″).
                    let yr = axpby(ca, &y, sa, &z);
                    let zn = axpby(-sa, &y, ca, &z);
                    p = [
                        p[0] + row.a * x[0] + row.d * zn[0],
                        p[1] + row.a * x[1] + row.d * zn[1],
                        p[2] + row.a * x[2] + row.d * zn[2],
                    ];
                    let xn = axpby(ct, &x, st, &yr);
                    let yn = axpby(-st, &x, ct, &yr);
                    (x, y, z) = (xn, yn, zn);
                    out.axes[k] = z;
                    out.levers[k] = p;
                }
            }
        }
        let tl = &self.tool;
        let end = [
            p[0] + x[0] * tl[0] + y[0] * tl[1] + z[0] * tl[2],
            p[1] + x[1] * tl[0] + y[1] * tl[1] + z[1] * tl[2],
            p[2] + x[2] * tl[0] + y[2] * tl[1] + z[2] * tl[2],
        ];
        out.end = end;
        out.rotation = match &self.tool_axes {
            None => [x, y, z],
            Some(r) => r.map(|c| {
                let xy = axpby(c[0], &x, c[1], &y);
                axpby(1.0, &xy, c[2], &z)
            }),
        };
        // x · 1 = x exactly: at L = 1 every lever and column is the unscaled one, bit for bit.
        let s = self.inv_length;
        for k in 0..n {
            let point = out.levers[k];
            let lever = [
                (end[0] - point[0]) * s,
                (end[1] - point[1]) * s,
                (end[2] - point[2]) * s,
            ];
            let zk = out.axes[k];
            let lin = cross(&zk, &lever);
            out.levers[k] = lever;
            out.columns[k] = [lin[0], lin[1], lin[2], zk[0], zk[1], zk[2]];
        }
    }

    /// FK and the Jacobian at `theta` (rad, length n).
    pub fn evaluate(&self, theta: &[f64]) -> ChainEval {
        let mut out = ChainEval::default();
        self.evaluate_into(theta, &mut out);
        out
    }
}
