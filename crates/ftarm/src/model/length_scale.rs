//! The length scale L that makes the fault-tolerance measures unit-free.
//!
//! The linear rows of the Jacobian (eq. 1) are in metres per radian and the angular rows in
//! radians per radian, so K (eq. 3), fσm (eq. 2), σ, I (eq. 7), σave (eq. 6) and the bound of
//! eq. 4 mix units: K of a 5 m arm and of a 1 m arm cannot be compared. With a length scale L
//! the linear rows of J (and of ∂J/∂θ, eq. 13) are divided by L, which is the same as measuring
//! every length of the arm in units of L. L = 1 m (the default) leaves every number of the paper
//! unchanged, bit for bit (x / 1 = x exactly). Poses, positions, workspaces and trajectories stay
//! in metres; only the measures (and their gradients, eqs. 11, 17) see L.
//!
//! # `auto`: the arm's reach-like length
//!
//! [`auto_length_scale`] = Σ over the joints of √(a_i² + d_i²) plus ‖tool position‖: the length
//! of the chain of link offsets from joint 1's axis to the tool point, an upper bound of the
//! distance from joint 1's axis to the tool point at any configuration (the arm's reach). It is
//! homogeneous of degree 1 in the arm's lengths, so K with L = auto does not change when the
//! whole arm is scaled. Lengths that cannot change J are left out:
//! - the base frame (a rigid translation of the whole arm leaves J unchanged);
//! - joint 1's `d` (standard DH: `Rz(θ₁)·Tz(d₁)` is a translation along joint 1's own axis,
//!   which commutes with the joint's rotation and so is part of the base);
//! - for modified DH also joint 1's `a` (`Rx(α₀)·Tx(a₀)` comes before joint 1 turns: base too).
//!
//! The PA-10's shoulder height d₁ = 0.317 m is therefore not part of its L, as it should be:
//! the same arm on a taller pedestal has the same J.

use crate::error::{Error, Result, shown};
use crate::model::dh::Convention;
use crate::model::robot::Robot;

/// Smallest length scale accepted, metres.
pub const MIN_LENGTH_SCALE: f64 = 1e-6;
/// Largest length scale accepted, metres.
pub const MAX_LENGTH_SCALE: f64 = 1e6;

/// Checks a length scale: finite, in [[`MIN_LENGTH_SCALE`], [`MAX_LENGTH_SCALE`]] metres.
/// `what` names it in the error (`length_scale`, `--length-scale`).
pub fn check_length_scale(what: &str, l: f64) -> Result<f64> {
    if !l.is_finite() {
        return Err(Error::invalid(
            what,
            format!("must be a finite number of metres, got {}", shown(l)),
        ));
    }
    if l <= 0.0 {
        return Err(Error::invalid(
            what,
            format!("must be > 0 m, got {}", shown(l)),
        ));
    }
    if !(MIN_LENGTH_SCALE..=MAX_LENGTH_SCALE).contains(&l) {
        return Err(Error::invalid(
            what,
            format!(
                "{} m is outside [{MIN_LENGTH_SCALE:e}, {MAX_LENGTH_SCALE:e}] m",
                shown(l)
            ),
        ));
    }
    Ok(l)
}

/// The characteristic length of `robot` used by `auto` (see the module docs): Σ √(a_i² + d_i²)
/// over the joints (joint 1's base-like offsets excluded) plus ‖tool position‖, metres.
pub fn auto_length_scale(robot: &Robot) -> f64 {
    let modified = robot.convention() == Convention::Modified;
    let links: f64 = robot
        .joints()
        .iter()
        .enumerate()
        .map(|(i, j)| match (i, modified) {
            (0, true) => 0.0,
            (0, false) => j.a.abs(),
            _ => j.a.hypot(j.d),
        })
        .sum();
    links + robot.tool().norm()
}

/// A length scale as the user gives it: `auto` or a value in metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LengthScale {
    /// [`auto_length_scale`] of each arm.
    Auto,
    /// This many metres.
    Metres(f64),
}

impl LengthScale {
    /// Parses `auto` or a number of metres; `what` names the option in errors.
    pub fn parse(text: &str, what: &str) -> Result<Self> {
        let t = text.trim();
        if t.eq_ignore_ascii_case("auto") {
            return Ok(Self::Auto);
        }
        let l: f64 = t.parse().map_err(|_| {
            Error::invalid(
                what,
                format!("'{text}' is neither 'auto' nor a number of metres"),
            )
        })?;
        check_length_scale(what, l).map(Self::Metres)
    }

    /// `robot` with this length scale; `what` names the option in errors (an `auto` length of
    /// 0 m, an arm without link lengths, is refused).
    pub fn apply(self, robot: &Robot, what: &str) -> Result<Robot> {
        let l = match self {
            Self::Metres(l) => l,
            Self::Auto => {
                let l = auto_length_scale(robot);
                check_length_scale(what, l).map_err(|_| {
                    Error::invalid(
                        what,
                        format!(
                            "auto gives {l} m for '{}' (no link lengths); give a value",
                            robot.name()
                        ),
                    )
                })?
            }
        };
        robot.with_length_scale(l).map_err(|e| match e {
            Error::Invalid { why, .. } => Error::invalid(what, why),
            other => other,
        })
    }
}
