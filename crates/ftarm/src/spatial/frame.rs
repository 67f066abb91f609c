//! A rigid transform (rotation and translation) in f64, composed along the DH chain.

use nalgebra::{Matrix3, Vector3};

/// A rigid body transform `x ↦ R x + t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Rotation; its columns are the frame's x, y, z axes in the base frame.
    pub rotation: Matrix3<f64>,
    /// Origin of the frame in the base frame.
    pub translation: Vector3<f64>,
}

impl Frame {
    /// The identity transform (the base frame).
    pub fn identity() -> Self {
        Self {
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
        }
    }

    /// `self · other`.
    #[must_use]
    pub fn compose(&self, other: &Self) -> Self {
        Self {
            rotation: self.rotation * other.rotation,
            translation: self.rotation * other.translation + self.translation,
        }
    }

    /// The frame's z axis (a joint axis in DH frames).
    pub fn z_axis(&self) -> Vector3<f64> {
        self.rotation.column(2).into_owned()
    }

    /// Maps a point given in this frame into the base frame.
    pub fn transform_point(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.rotation * p + self.translation
    }
}
