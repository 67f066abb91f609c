//! What survives a reload (eframe persistence: a file natively, Local Storage on the web):
//! the robot, θ, the locks, the self-motion settings and the camera. Broken or outdated
//! stored state is reported and replaced by the defaults, never a crash.

use serde::{Deserialize, Serialize};

use super::camera::OrbitCamera;
use super::model::ArmModel;
use super::pacing::Pace;
use super::selfmotion::TakeOver;
use ftarm::model::robot::Robot;
use ftarm::model::spec::RobotSpec;

/// Storage key.
pub const KEY: &str = "ftarm.app.v1";
/// Version of [`Stored`]; bump when the format changes.
pub const VERSION: u32 = 1;

/// The persisted state.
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

/// A restored state, validated.
#[derive(Debug, Clone)]
pub struct Restored {
    /// The arm.
    pub model: ArmModel,
    /// The rest of [`Stored`].
    pub stored: Stored,
}

/// Parses and validates stored text.
pub fn parse(text: &str) -> Result<Restored, String> {
    let stored: Stored =
        serde_json::from_str(text).map_err(|e| format!("unreadable saved state ({e})"))?;
    if stored.version != VERSION {
        return Err(format!(
            "saved state has version {}, this app uses version {VERSION}",
            stored.version
        ));
    }
    let robot =
        Robot::new(stored.robot.clone()).map_err(|e| format!("saved robot is invalid: {e}"))?;
    let theta: Vec<f64> = stored.theta_deg.iter().map(|d| d.to_radians()).collect();
    let mut model =
        ArmModel::with_theta(robot, &theta).map_err(|e| format!("saved θ is invalid: {e}"))?;
    if stored.locked.len() != model.robot().dof() {
        return Err("saved lock flags do not match the robot".to_owned());
    }
    if !(stored.rho.is_finite() && stored.rho >= 0.0) {
        return Err("saved ρ is invalid".to_owned());
    }
    model.set_locks(&stored.locked);
    let mut stored = stored;
    stored.camera = stored.camera.sanitized();
    stored.steps_per_frame = stored
        .steps_per_frame
        .clamp(1, super::selfmotion::MAX_STEPS_PER_FRAME);
    stored.pace = stored.pace.sanitized();
    Ok(Restored { model, stored })
}

/// Serialises a state.
pub fn to_text(stored: &Stored) -> String {
    serde_json::to_string(stored).unwrap_or_default()
}
