//! The app's saved state: the arm (robot, θ, locks), the self-motion's settings and the 3D
//! view's camera and frame triads. [`crate::app::FtApp`] owns one [`State`] and lends its
//! parts to the panels and the view; it serialises as the version-1 [`Stored`] document that
//! eframe keeps under [`super::persistence::KEY`] (a file natively, Local Storage on the web),
//! so a state saved by an older build loads unchanged.

use serde::{Deserialize, Serialize};

use super::camera::OrbitCamera;
use super::model::ArmModel;
use super::persistence::{Stored, VERSION};
use super::selfmotion::{MAX_STEPS_PER_FRAME, MotionSettings};
use ftarm::model::robot::Robot;

/// The 3D view's saved settings.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ViewSettings {
    /// The orbit camera.
    pub camera: OrbitCamera,
    /// Draw a triad at every DH frame.
    pub show_frames: bool,
}

/// What survives a reload.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "Stored", into = "Stored")]
pub struct State {
    /// The arm: robot, θ, locks (and its measures).
    pub model: ArmModel,
    /// ρ, the pace and what a slider drag does.
    pub motion: MotionSettings,
    /// The camera and the frame triads.
    pub view: ViewSettings,
}

impl State {
    /// `model` with the default settings.
    pub fn new(model: ArmModel) -> Self {
        Self {
            model,
            motion: MotionSettings::default(),
            view: ViewSettings::default(),
        }
    }
}

impl TryFrom<Stored> for State {
    type Error = String;

    /// Validates a stored document: its version, the robot, θ and the locks against the
    /// robot, ρ; the camera, the steps per frame and the pace are brought into range.
    fn try_from(stored: Stored) -> Result<Self, String> {
        if stored.version != VERSION {
            return Err(format!(
                "saved state has version {}, this app uses version {VERSION}",
                stored.version
            ));
        }
        let robot = Robot::new(stored.robot).map_err(|e| format!("saved robot is invalid: {e}"))?;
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
        Ok(Self {
            model,
            motion: MotionSettings {
                rho: stored.rho,
                pace: stored.pace.sanitized(),
                steps_per_frame: stored.steps_per_frame.clamp(1, MAX_STEPS_PER_FRAME),
                takeover: stored.takeover,
            },
            view: ViewSettings {
                camera: stored.camera.sanitized(),
                show_frames: stored.show_frames,
            },
        })
    }
}

impl From<State> for Stored {
    fn from(s: State) -> Self {
        Self {
            version: VERSION,
            robot: s.model.robot().spec().clone(),
            theta_deg: s.model.theta_deg(),
            locked: s.model.locked().to_vec(),
            rho: s.motion.rho,
            steps_per_frame: s.motion.steps_per_frame,
            pace: s.motion.pace,
            takeover: s.motion.takeover,
            camera: s.view.camera,
            show_frames: s.view.show_frames,
        }
    }
}
