//! The robot JSON file format: DH rows in metres and degrees, exactly as the user wrote them.
//!
//! ```json
//! { "name": "PA-10", "convention": "standard",
//!   "joints": [ { "alpha_deg": -90, "a": 0, "d": 0, "theta_offset_deg": 0, "limits_deg": [-177, 177] } ],
//!   "tool": { "position": [0, 0, 0] },
//!   "home_deg": [0, 0, 0, 0, 0, 0, 0] }
//! ```
//! Unknown keys are an error. [`crate::model::robot::Robot::new`] validates a spec.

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
    /// Tool offset from the last frame's origin.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool: Option<ToolSpec>,
    /// Home configuration in degrees (zeros when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub home_deg: Option<Vec<f64>>,
}

/// One DH row of a [`RobotSpec`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointSpec {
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

/// Tool offset of a [`RobotSpec`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ToolSpec {
    /// Tool point in the last DH frame, metres.
    pub position: [f64; 3],
}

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
        serde_json::from_str(text)
            .map_err(|e| Error::invalid(source, format!("invalid robot JSON: {e}")))
    }

    /// Pretty JSON of this spec.
    pub fn to_json(&self) -> String {
        // Serialising plain data with finite numbers cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}
