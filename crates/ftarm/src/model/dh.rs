//! Denavit–Hartenberg joint transforms in the standard (distal) and modified (Craig)
//! conventions, as used by the paper's Tables I–III (standard).

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::spatial::frame::Frame;

/// Which DH convention a robot's rows follow.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Convention {
    /// `T_i = Rz(θ_i + offset_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)`; joint i turns about z of frame i−1.
    #[default]
    Standard,
    /// `T_i = Rx(α_{i−1}) · Tx(a_{i−1}) · Rz(θ_i + offset_i) · Tz(d_i)`; joint i turns about z of frame i.
    Modified,
}

impl Convention {
    /// Lower-case name as used in robot files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::Modified => "modified",
        }
    }
}

/// One revolute joint's DH row (lengths in metres, angles in radians).
///
/// In the modified convention `alpha` and `a` hold α_{i−1} and a_{i−1} of row i.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DhJoint {
    /// Link twist α (rad).
    pub alpha: f64,
    /// Link length a (m).
    pub a: f64,
    /// Link offset d (m).
    pub d: f64,
    /// Constant offset added to the joint variable θ (rad).
    pub theta_offset: f64,
    /// Joint limits `[min, max]` (rad), if any.
    pub limits: Option<[f64; 2]>,
}

impl DhJoint {
    /// A joint with no offset and no limits.
    pub fn new(alpha: f64, a: f64, d: f64) -> Self {
        Self {
            alpha,
            a,
            d,
            theta_offset: 0.0,
            limits: None,
        }
    }

    /// The joint's transform `T_i` for joint variable `theta` (rad).
    pub fn transform(&self, convention: Convention, theta: f64) -> Frame {
        let (st, ct) = (theta + self.theta_offset).sin_cos();
        let (sa, ca) = self.alpha.sin_cos();
        match convention {
            Convention::Standard => Frame {
                rotation: Matrix3::new(ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca),
                translation: Vector3::new(self.a * ct, self.a * st, self.d),
            },
            Convention::Modified => Frame {
                rotation: Matrix3::new(ct, -st, 0.0, st * ca, ct * ca, -sa, st * sa, ct * sa, ca),
                translation: Vector3::new(self.a, -self.d * sa, self.d * ca),
            },
        }
    }
}
