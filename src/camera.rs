//! Orbit camera of the 3D view (Z up, like the DH base frame): yaw and pitch about a target,
//! a distance, all relative to the robot's reach so a preset switch keeps a sensible view.

use glam::{Mat4, Vec2, Vec3};
use serde::{Deserialize, Serialize};

/// Vertical field of view, radians.
const FOV_Y: f32 = 0.6;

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

    /// Eye position in metres for a robot of reach `reach`.
    pub fn eye(&self, reach: f32) -> Vec3 {
        let dir = Vec3::new(
            self.pitch.cos() * self.yaw.cos(),
            self.pitch.cos() * self.yaw.sin(),
            self.pitch.sin(),
        );
        Vec3::from(self.target) * reach + dir * self.distance * reach
    }

    /// View-projection matrix (wgpu clip space, depth 0..1) for a viewport of `aspect`.
    pub fn view_proj(&self, reach: f32, aspect: f32) -> Mat4 {
        let eye = self.eye(reach);
        let target = Vec3::from(self.target) * reach;
        let view = glam::camera::rh::view::look_at_mat4(eye, target, Vec3::Z);
        let dist = self.distance * reach;
        // wgpu's clip space is DirectX's: depth 0..1, y up.
        let proj = glam::camera::rh::proj::directx::perspective(
            FOV_Y,
            aspect.max(0.01),
            dist * 0.02,
            dist * 20.0,
        );
        proj * view
    }

    /// Orbits by a drag of `delta` points.
    pub fn orbit(&mut self, delta: Vec2) {
        self.yaw -= delta.x * 0.008;
        self.pitch = (self.pitch + delta.y * 0.008).clamp(-1.5, 1.5);
    }

    /// Pans by a drag of `delta` points in a viewport `height` points tall.
    pub fn pan(&mut self, delta: Vec2, height: f32) {
        let scale = 2.0 * self.distance * (FOV_Y * 0.5).tan() / height.max(1.0);
        let forward = -Vec3::new(
            self.pitch.cos() * self.yaw.cos(),
            self.pitch.cos() * self.yaw.sin(),
            self.pitch.sin(),
        );
        let right = forward.cross(Vec3::Z).normalize_or_zero();
        let up = right.cross(forward).normalize_or_zero();
        let t = Vec3::from(self.target) - right * delta.x * scale + up * delta.y * scale;
        self.target = t.to_array();
    }

    /// Zooms by `factor` (> 1 moves closer).
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance / factor).clamp(0.2, 30.0);
        }
    }
}
