//! The robot JSON file format: DH rows in metres and degrees, exactly as the user wrote them.
//!
//! ```json
//! { "name": "PA-10", "convention": "standard",
//!   "joints": [ { "alpha_deg": -90, "a": 0, "d": 0, "theta_offset_deg": 0, "limits_deg": [-177, 177] } ],
//!   "base": { "position": [0, 0, 0.5], "rpy_deg": [0, 0, 90] },
//!   "tool": { "position": [0, 0, 0.1], "matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 1]] },
//!   "home_deg": [0, 0, 0, 0, 0, 0, 0], "length_scale": 1.0 }
//! ```
//! `length_scale` (optional, metres, default 1) is the characteristic length L that the
//! linear rows of J are divided by ([`crate::model::length_scale`]).
//! `base` places the first DH frame in the world; `tool` is the end-effector frame in the last
//! DH frame. Each is a position (m) and at most one rotation: `rpy_deg` (URDF's roll–pitch–yaw,
//! `R = Rz(yaw)·Ry(pitch)·Rx(roll)`) or a 3×3 `matrix` (rows). Both are optional; absent means the
//! identity. Unknown keys are an error. [`crate::model::robot::Robot::new`] validates a spec.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::model::dh::Convention;

/// Largest robot file accepted, in bytes.
pub const MAX_FILE_BYTES: usize = 1 << 20;

/// A robot as stored in a file (lengths in metres, angles in degrees).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// Display name.
    pub name: String,
    /// Free text (source of the parameters, for example).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// DH convention of the rows; standard when absent.
    #[serde(default)]
    pub convention: Convention,
    /// One DH row per revolute joint, base to tip.
    pub joints: Vec<JointSpec>,
    /// Pose of the first DH frame (frame 0) in the world frame.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<FrameSpec>,
    /// End-effector (tool) frame in the last DH frame.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool: Option<ToolSpec>,
    /// Home configuration in degrees (zeros when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub home_deg: Option<Vec<f64>>,
    /// Length scale L in metres (1 m when absent): the linear rows of J are divided by L, so
    /// K, fσm, σ, I and the bound of eq. 4 are unit-free (see
    /// [`crate::model::length_scale`]). Poses and positions stay in metres. URDF export
    /// ignores it (URDF has no such field).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_scale: Option<f64>,
}

/// One DH row of a [`RobotSpec`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointSpec {
    /// The joint's name (a URDF joint name, say); "joint i" in displays when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Link twist α in degrees (α_{i−1} for modified DH).
    pub alpha_deg: f64,
    /// Link length a in metres (a_{i−1} for modified DH).
    pub a: f64,
    /// Link offset d in metres.
    pub d: f64,
    /// Constant added to θ, degrees.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub theta_offset_deg: f64,
    /// Joint limits `[min, max]` in degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits_deg: Option<[f64; 2]>,
}

/// A rigid frame of a [`RobotSpec`] (`base`, `tool`): a position and at most one rotation.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrameSpec {
    /// Origin, metres.
    #[serde(default)]
    pub position: [f64; 3],
    /// Rotation as URDF roll, pitch, yaw in degrees: `R = Rz(yaw)·Ry(pitch)·Rx(roll)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rpy_deg: Option<[f64; 3]>,
    /// Rotation as a 3×3 matrix, by rows (orthonormal with determinant +1 to 1e-6).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub matrix: Option<[[f64; 3]; 3]>,
}

impl FrameSpec {
    /// A pure translation.
    pub fn at(position: [f64; 3]) -> Self {
        Self {
            position,
            ..Self::default()
        }
    }
}

/// The tool frame of a [`RobotSpec`]: the tool point (and, optionally, its orientation) in the
/// last DH frame.
pub type ToolSpec = FrameSpec;

#[expect(
    clippy::trivially_copy_pass_by_ref,
    reason = "serde's skip_serializing_if signature"
)]
fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

impl RobotSpec {
    /// Parses robot JSON; `source` (a file or preset name) prefixes every error.
    pub fn from_json(text: &str, source: &str) -> Result<Self> {
        if text.len() > MAX_FILE_BYTES {
            return Err(Error::invalid(
                source,
                format!(
                    "file is {} bytes; robot files are limited to {MAX_FILE_BYTES} bytes (1 MiB)",
                    text.len()
                ),
            ));
        }
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let de = &mut serde_json::Deserializer::from_str(text);
        let spec: Self = serde_path_to_error::deserialize(&mut *de).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner();
            if path == "." {
                Error::invalid(source, format!("invalid robot JSON: {inner}"))
            } else {
                Error::invalid(source, format!("{path}: invalid robot JSON: {inner}"))
            }
        })?;
        de.end().map_err(|e| {
            Error::invalid(
                source,
                format!("invalid robot JSON: text after the robot's object ({e})"),
            )
        })?;
        Ok(spec)
    }

    /// Pretty JSON of this spec.
    pub fn to_json(&self) -> String {
        // Serialising plain data with finite numbers cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}
