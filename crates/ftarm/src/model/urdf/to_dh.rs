//! A chain of revolute axes written exactly as standard DH rows plus a base and a tool frame,
//! by the common-normal construction (Spong's rules), so that URDF arms run on the same DH
//! kernel, stepper and studies as the paper's arms.
//!
//! Given the axis lines L_1 … L_n at the zero pose (a point and a unit direction each, the
//! direction being the joint's positive sense) and the tip frame:
//! - **frame 0**: z₀ along L_1, origin the point of L_1 nearest the base link's origin, x₀ the
//!   base x axis made perpendicular to z₀ (the base y axis if x is within 30° of z₀). The base frame of
//!   the model is frame 0, so an arm whose first axis is the base z axis gets the identity.
//! - **frame i** (1 ≤ i < n): z_i along L_{i+1}. If L_i and L_{i+1} are not parallel, x_i is
//!   z_{i−1} × z_i / ‖·‖ and the origin is the foot on L_{i+1} of their common normal (intersecting
//!   axes give a_i = 0). If they are parallel (sin of their angle ≤ [`PARALLEL_SIN`]), the
//!   common normal is not unique: ftarm takes the one through the previous origin (d_i = 0),
//!   and, for coincident axes, x_i = x_{i−1} and a_i = 0.
//! - **frame n**: z_n = z_{n−1} (α_n = 0); the origin is the tip point's foot on L_n moved out
//!   to the tip point (a_n its distance from L_n, x_n pointing at it; x_n = x_{n−1} when the tip
//!   is on the axis). The tool frame is frame n's inverse times the tip frame.
//!
//! Then d_i and a_i are the components of O_i − O_{i−1} along z_{i−1} and x_i, α_i is the angle
//! from z_{i−1} to z_i about x_i and the θ offset the angle from x_{i−1} to x_i about z_{i−1}, so
//! θ = 0 is the file's zero pose and θ turns the same way as the URDF joint. Values within
//! 1e-15 m of 0 and angles within 1e-14 rad of a multiple of 90° are snapped to them.

use nalgebra::{Matrix3, Vector3};

use super::chain::AxisLine;
use crate::spatial::frame::Frame;

/// Consecutive axes whose angle has a sine at most this are treated as parallel; the model then
/// differs from the file by at most that angle times the arm's reach.
pub const PARALLEL_SIN: f64 = 1e-9;

/// One standard DH row (radians and metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DhRow {
    /// Link twist α_i.
    pub alpha: f64,
    /// Link length a_i.
    pub a: f64,
    /// Link offset d_i.
    pub d: f64,
    /// θ offset: θ_i = q_i + offset.
    pub offset: f64,
}

/// A chain as standard DH rows with its base and tool frames.
#[derive(Debug, Clone, PartialEq)]
pub struct DhChain {
    /// The rows, base to tip.
    pub rows: Vec<DhRow>,
    /// Frame 0 in the base link's frame.
    pub base: Frame,
    /// The tip frame in frame n.
    pub tool: Frame,
}

fn snap_length(x: f64) -> f64 {
    if x.abs() < 1e-15 { 0.0 } else { x }
}

fn snap_angle(x: f64) -> f64 {
    let quarter = std::f64::consts::FRAC_PI_2;
    let k = (x / quarter).round();
    if (x - k * quarter).abs() < 1e-14 {
        // Exact multiples: 0, ±π/2, ±π (and the rare ±3π/2 folded onto ∓π/2).
        match k as i64 {
            0 => 0.0,
            1 | -3 => quarter,
            -1 | 3 => -quarter,
            _ => std::f64::consts::PI,
        }
    } else {
        x
    }
}

/// The signed angle from `a` to `b` about the unit `axis` (both perpendicular to it).
fn angle_about(a: &Vector3<f64>, b: &Vector3<f64>, axis: &Vector3<f64>) -> f64 {
    a.cross(b).dot(axis).atan2(a.dot(b))
}

/// A unit vector perpendicular to `z`: `hint` made perpendicular, or another axis when `hint`
/// is within 30° of `z`. (Closer, `hint − z(z·hint)` loses digits to cancellation: at 2.5e-6
/// rad its direction was off by 2e-5 in one fuzzed file, and the base frame's roll–pitch–yaw,
/// then next to gimbal lock, amplified that into a 3e-5 error of the model.)
fn perpendicular(z: &Vector3<f64>, hint: &Vector3<f64>) -> Vector3<f64> {
    for h in [*hint, Vector3::x(), Vector3::y(), Vector3::z()] {
        let v = h - z * z.dot(&h);
        let n = v.norm();
        if n > 0.5 {
            return v / n;
        }
    }
    Vector3::x() // unreachable for a unit z: two of x, y, z are at least 45° from it
}

fn frame(x: Vector3<f64>, z: Vector3<f64>, origin: Vector3<f64>) -> Frame {
    let y = z.cross(&x);
    Frame {
        rotation: Matrix3::from_columns(&[x, y, z]),
        translation: origin,
    }
}

/// Writes `axes` (at least one) and the tip frame as standard DH rows and base and tool frames.
pub fn dh_chain(axes: &[AxisLine], tip: &Frame) -> DhChain {
    let n = axes.len();
    let z0 = axes[0].direction;
    let o0 = axes[0].point - z0 * z0.dot(&axes[0].point);
    let x0 = perpendicular(&z0, &Vector3::x());
    let base = frame(x0, z0, o0);
    let (mut x_prev, mut z_prev, mut o_prev) = (x0, z0, o0);
    let mut rows = Vec::with_capacity(n);
    for i in 0..n {
        let (x, z, o) = if i + 1 < n {
            let (p, u) = (axes[i + 1].point, axes[i + 1].direction);
            let c = z_prev.cross(&u);
            let s = c.norm();
            if s > PARALLEL_SIN {
                // Feet of the common normal: o_prev + t z_prev on L_i, p + r u on L_{i+1}.
                let w = o_prev - p;
                let (b, d, e) = (z_prev.dot(&u), z_prev.dot(&w), u.dot(&w));
                let denom = 1.0 - b * b;
                let r = (e - b * d) / denom;
                (c / s, u, p + u * r)
            } else {
                let foot = p + u * u.dot(&(o_prev - p));
                let v = foot - o_prev;
                let perp = v - z_prev * z_prev.dot(&v);
                let x = if perp.norm() > 1e-12 {
                    perp.normalize()
                } else {
                    x_prev
                };
                (x, u, o_prev + perp)
            }
        } else {
            let v = tip.translation - o_prev;
            let perp = v - z_prev * z_prev.dot(&v);
            let x = if perp.norm() > 1e-12 {
                perp.normalize()
            } else {
                x_prev
            };
            (x, z_prev, tip.translation)
        };
        let step = o - o_prev;
        rows.push(DhRow {
            alpha: snap_angle(angle_about(&z_prev, &z, &x)),
            a: snap_length(step.dot(&x)),
            d: snap_length(step.dot(&z_prev)),
            offset: snap_angle(angle_about(&x_prev, &x, &z_prev)),
        });
        (x_prev, z_prev, o_prev) = (x, z, o);
    }
    let last = frame(x_prev, z_prev, o_prev);
    DhChain {
        rows,
        base,
        tool: last.inverse().compose(tip),
    }
}

/// [`dh_chain`] of a URDF chain, refusing one without turning joints.
pub fn dh_chain_checked(chain: &super::chain::UrdfChain) -> crate::error::Result<DhChain> {
    if chain.axes.is_empty() {
        return Err(crate::error::Error::invalid(
            format!("chain '{}' → '{}'", chain.base, chain.tip),
            "has no revolute or continuous joint",
        ));
    }
    Ok(dh_chain(&chain.axes, &chain.tip_frame))
}
