//! The stored form of the app's [`State`] (eframe persistence: a file natively, Local Storage
//! on the web): the robot, θ, the locks, the self-motion settings and the camera, version 1.
//! Broken or outdated stored state is reported and replaced by the defaults, never a crash.

use serde::{Deserialize, Serialize};

use crate::state::camera::OrbitCamera;
use crate::state::pacing::Pace;
use crate::state::saved::State;
use crate::state::selfmotion::TakeOver;
use ftarm::model::spec::RobotSpec;

/// Storage key.
pub const KEY: &str = "ftarm.app.v1";
/// Version of [`Stored`]; bump when the format changes.
pub const VERSION: u32 = 1;

/// The persisted document (what [`State`] serialises as).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stored {
    /// Format version ([`VERSION`]).
    pub version: u32,
    /// The robot.
    pub robot: RobotSpec,
    /// Joint angles, degrees.
    pub theta_deg: Vec<f64>,
    /// Lock flags.
    pub locked: Vec<bool>,
    /// ρ of eq. 8.
    pub rho: f64,
    /// Self-motion steps per frame (fast pace).
    pub steps_per_frame: usize,
    /// How fast the shown self-motion runs (absent in older saved states: the default).
    #[serde(default)]
    pub pace: Pace,
    /// What a slider drag does while running.
    pub takeover: TakeOver,
    /// Camera.
    pub camera: OrbitCamera,
    /// Frame triads on or off.
    pub show_frames: bool,
}

/// Parses and validates stored text into the app's [`State`].
pub fn parse(text: &str) -> Result<State, String> {
    let stored: Stored =
        serde_json::from_str(text).map_err(|e| format!("unreadable saved state ({e})"))?;
    State::try_from(stored)
}

/// Serialises a stored document.
pub fn to_text(stored: &Stored) -> String {
    serde_json::to_string(stored).unwrap_or_default()
}
