//! A rigid transform (rotation and translation) in f64, composed along the DH chain.

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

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

    /// A translation by `t` followed by the URDF roll–pitch–yaw rotation (radians):
    /// `R = Rz(yaw)·Ry(pitch)·Rx(roll)`, the `<origin xyz rpy>` of a URDF joint.
    pub fn from_xyz_rpy(t: [f64; 3], rpy: [f64; 3]) -> Self {
        Self {
            rotation: rpy_matrix(rpy),
            translation: Vector3::from(t),
        }
    }

    /// A pure rotation by `angle` (rad) about the unit vector `axis`.
    pub fn rotation_about(axis: &Vector3<f64>, angle: f64) -> Self {
        Self {
            rotation: Rotation3::from_axis_angle(&Unit::new_normalize(*axis), angle).into_inner(),
            translation: Vector3::zeros(),
        }
    }

    /// The inverse transform `x ↦ Rᵀ (x − t)`.
    #[must_use]
    pub fn inverse(&self) -> Self {
        let rt = self.rotation.transpose();
        Self {
            rotation: rt,
            translation: -(rt * self.translation),
        }
    }

    /// Whether this is exactly the identity (no rounding allowed).
    pub fn is_identity(&self) -> bool {
        self.rotation == Matrix3::identity() && self.translation == Vector3::zeros()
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

/// URDF's roll–pitch–yaw (radians) as a matrix: `Rz(yaw)·Ry(pitch)·Rx(roll)`.
pub fn rpy_matrix([roll, pitch, yaw]: [f64; 3]) -> Matrix3<f64> {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    Matrix3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

/// The roll–pitch–yaw angles (radians) of a rotation matrix, the inverse of [`rpy_matrix`]
/// (pitch in [−π/2, π/2]; at pitch = ±π/2 the roll is taken as 0).
pub fn matrix_rpy(r: &Matrix3<f64>) -> [f64; 3] {
    let pitch = (-r[(2, 0)]).atan2(r[(0, 0)].hypot(r[(1, 0)]));
    if r[(0, 0)].hypot(r[(1, 0)]) < 1e-12 {
        // Gimbal lock: only roll ∓ yaw is defined.
        let yaw = (-r[(0, 1)]).atan2(r[(1, 1)]);
        return [0.0, pitch, yaw];
    }
    let roll = r[(2, 1)].atan2(r[(2, 2)]);
    let yaw = r[(1, 0)].atan2(r[(0, 0)]);
    [roll, pitch, yaw]
}
