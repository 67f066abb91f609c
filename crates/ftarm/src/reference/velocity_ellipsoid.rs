//! Velocity ellipsoids: the end-effector velocities a unit joint speed can give,
//! {J_p θ̇ : ‖θ̇‖ ≤ 1}, for the translational (J_p = the linear rows of J, eq. 1) or the
//! rotational (the angular rows) part, of the whole arm or of ᶠJ (J with column f removed,
//! eq. 2): what the arm can still do once joint f locks.
//!
//! The set is the ellipsoid xᵀ(J_p J_pᵀ)⁻¹x ≤ 1: its semi-axes are the singular values of J_p
//! (the square roots of the eigenvalues of the 3×3 Gram matrix J_p J_pᵀ) along its left
//! singular vectors. Computed here from the Gram matrix's symmetric eigendecomposition; the
//! tests check it against the SVD of J_p. Lengths are in the units of J: the linear rows are
//! divided by the length scale L ([`crate::model::length_scale`]), so translational semi-axes
//! are in L per second per rad/s and rotational ones in rad/s per rad/s.

use nalgebra::{Matrix3, SymmetricEigen, Vector3};

use super::kinematics::Jacobian;

/// Which rows of J.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Motion {
    /// The linear rows (tool-point velocity).
    Translational,
    /// The angular rows (angular velocity).
    Rotational,
}

impl Motion {
    /// "translational" or "rotational".
    pub fn name(self) -> &'static str {
        match self {
            Self::Translational => "translational",
            Self::Rotational => "rotational",
        }
    }

    fn first_row(self) -> usize {
        match self {
            Self::Translational => 0,
            Self::Rotational => 3,
        }
    }
}

/// An ellipsoid centred at the origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipsoid {
    /// Unit principal directions, a right-handed orthonormal frame (columns), in the order of
    /// [`Ellipsoid::semi_axes`].
    pub axes: Matrix3<f64>,
    /// Semi-axis lengths, largest first (≥ 0).
    pub semi_axes: [f64; 3],
}

impl Ellipsoid {
    /// The volume ratio to the unit ball: the product of the semi-axes (the manipulability
    /// √det(J_p J_pᵀ) of this part).
    pub fn volume_ratio(&self) -> f64 {
        self.semi_axes.iter().product()
    }
}

/// The velocity ellipsoid of the `motion` rows of `j`, with joint `failed` (0-based) locked
/// (its column left out) or none; `None` when `failed` is not a joint of `j` or the Jacobian
/// is not finite.
pub fn velocity_ellipsoid(
    j: &Jacobian,
    failed: Option<usize>,
    motion: Motion,
) -> Option<Ellipsoid> {
    if failed.is_some_and(|f| f >= j.ncols()) || j.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let rows = j.fixed_rows::<3>(motion.first_row());
    let mut gram = Matrix3::zeros();
    for (k, c) in rows.column_iter().enumerate() {
        if Some(k) != failed {
            gram += c * c.transpose();
        }
    }
    let eig = SymmetricEigen::new(gram);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let mut axes = Matrix3::zeros();
    let mut semi_axes = [0.0; 3];
    for (i, &o) in order.iter().enumerate() {
        semi_axes[i] = eig.eigenvalues[o].max(0.0).sqrt();
        axes.set_column(i, &eig.eigenvectors.column(o));
    }
    // A right-handed frame (a reflection would turn the drawn mesh inside out).
    let third: Vector3<f64> = axes.column(0).cross(&axes.column(1));
    axes.set_column(2, &third);
    Some(Ellipsoid { axes, semi_axes })
}
