//! Orbit camera of the 3D view (Z up, like the world frame): yaw and pitch about a target, a
//! distance, all relative to the robot's reach so a preset switch keeps a sensible view, and
//! [`OrbitCamera::framing`], which frames a set of points (the whole arm) in the view. The
//! camera's saved pose (its four numbers, their defaults and sanitising) is in
//! [`crate::state::camera`]; this file is its projection and its motion.

use glam::{Mat4, Vec2, Vec3};

/// Vertical field of view, radians.
const FOV_Y: f32 = 0.6;

/// How much of the view a framed arm fills: its farthest point from the centre lies at this
/// fraction of the half-width or half-height.
pub const FILL: f32 = 0.85;

pub use crate::state::camera::OrbitCamera;

impl OrbitCamera {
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

    /// The largest |x| or |y| of the points in normalised device coordinates (1 = the edge
    /// of the view) for a robot of reach `reach` in a view of `aspect`; infinite when a point
    /// is behind the camera.
    pub fn extent(&self, points: &[Vec3], reach: f32, aspect: f32) -> f32 {
        let vp = self.view_proj(reach, aspect);
        points
            .iter()
            .map(|p| {
                let c = vp * p.extend(1.0);
                if c.w <= 1e-6 {
                    f32::INFINITY
                } else {
                    (c.x / c.w).abs().max((c.y / c.w).abs())
                }
            })
            .fold(0.0, f32::max)
    }

    /// The camera that looks at the centre of `points`' bounding box from the default
    /// direction, at the distance where the farthest point lies at [`FILL`] of the view
    /// (a 1 m arm and a 5 m arm fill it alike).
    pub fn framing(points: &[Vec3], reach: f32, aspect: f32) -> Self {
        let d = Self::default();
        let reach = if reach.is_finite() && reach > 0.0 {
            reach
        } else {
            1.0
        };
        let finite: Vec<Vec3> = points.iter().copied().filter(|p| p.is_finite()).collect();
        let Some(first) = finite.first() else {
            return d;
        };
        let (lo, hi) = finite
            .iter()
            .fold((*first, *first), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
        let centre = (lo + hi) * 0.5;
        let radius = finite
            .iter()
            .map(|p| p.distance(centre))
            .fold(0.0, f32::max)
            .max(1e-3 * reach);
        // Start where the bounding sphere fits the narrower field of view, then scale the
        // distance by the measured extent (exact for points at the target's depth).
        let half = (FOV_Y * 0.5).min(((FOV_Y * 0.5).tan() * aspect.max(0.01)).atan());
        let min_distance = 1.05 * radius / reach;
        let mut cam = Self {
            target: (centre / reach).to_array(),
            distance: (radius / half.sin() / reach).max(min_distance),
            ..d
        };
        for _ in 0..8 {
            let e = cam.extent(&finite, reach, aspect);
            let scale = if e.is_finite() { e / FILL } else { 2.0 };
            cam.distance = (cam.distance * scale).max(min_distance);
            if (scale - 1.0).abs() < 1e-3 {
                break;
            }
        }
        cam.distance = cam.distance.clamp(0.2, 30.0);
        cam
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
