//! The orbit camera's pose, as saved: yaw and pitch about a target and a distance, in units of
//! the robot's reach (Z up). Its projection, framing and motion are in
//! [`crate::view3d::camera`].

use serde::{Deserialize, Serialize};

/// An orbit camera. Lengths are in units of the robot's reach.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OrbitCamera {
    /// Azimuth about +Z, radians.
    pub yaw: f32,
    /// Elevation above the XY plane, radians.
    pub pitch: f32,
    /// Distance from the target, in reaches.
    pub distance: f32,
    /// The point looked at, in reaches.
    pub target: [f32; 3],
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self {
            yaw: -0.75,
            pitch: 0.32,
            distance: 3.3,
            target: [0.0, 0.0, 0.3],
        }
    }
}

impl OrbitCamera {
    fn sane(mut self) -> Self {
        let d = Self::default();
        if !(self.yaw.is_finite() && self.pitch.is_finite()) {
            self.yaw = d.yaw;
            self.pitch = d.pitch;
        }
        if !(self.distance.is_finite() && self.distance > 0.05) {
            self.distance = d.distance;
        }
        if !self.target.iter().all(|t| t.is_finite()) {
            self.target = d.target;
        }
        self
    }

    /// The camera with any non-finite or degenerate value replaced by the default.
    #[must_use]
    pub fn sanitized(self) -> Self {
        self.sane()
    }
}
