//! The velocity ellipsoids drawn at the tool point: the whole arm's (J, eq. 1) and that of ᶠJ
//! (eq. 2) for one failure F — the worst one by default, the one under the pointer while a bar
//! of the fσm chart is hovered, or the one pinned by clicking its bar — the translational or,
//! with the toggle, the rotational part ([`ftarm::reference::velocity_ellipsoid`]).
//!
//! Draw scale: the ellipsoid of velocities a joint speed of norm 1 rad/s reaches in
//! [`DRAW_SECONDS`]: a translational semi-axis σ (m/s) is drawn σ·τ metres long; a rotational
//! one (rad/s) σ·L·τ, one radian shown as the length scale L, so the two compare in the units
//! in which K is measured. The same scale for J and ᶠJ: the smaller one is what is left.

use glam::{Mat3, Vec3};

use crate::state::model::ArmModel;
use crate::view3d::arm_mesh::Instance;
use ftarm::reference::velocity_ellipsoid::{Ellipsoid, Motion, velocity_ellipsoid};

/// τ: the drawn ellipsoid is what 1 rad/s of joint speed reaches in this many seconds.
pub const DRAW_SECONDS: f32 = 0.25;

/// RGBA of the whole arm's ellipsoid (gamma space, translucent).
pub const WHOLE_COLOR: [f32; 4] = [0.55, 0.75, 1.0, 0.22];
/// Opacity of the failure's ellipsoid (its RGB is the failure's bar colour).
pub const FAILURE_ALPHA: f32 = 0.5;

/// What the view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EllipsoidOptions {
    /// Draw the ellipsoids.
    pub show: bool,
    /// The rotational part instead of the translational one.
    pub rotational: bool,
    /// A failure pinned by a click on its bar (0-based), shown instead of the worst.
    pub pinned: Option<usize>,
    /// The failure whose bar the pointer is over this frame (0-based).
    pub hovered: Option<usize>,
}

impl Default for EllipsoidOptions {
    fn default() -> Self {
        Self {
            show: true,
            rotational: false,
            pinned: None,
            hovered: None,
        }
    }
}

impl EllipsoidOptions {
    /// The rows of J shown.
    pub fn motion(&self) -> Motion {
        if self.rotational {
            Motion::Rotational
        } else {
            Motion::Translational
        }
    }

    /// The failure shown for an arm of `dof` joints whose worst failure is `worst`: the
    /// hovered bar, else the pinned one, else the worst (a pin past the arm's last joint, left
    /// from a bigger arm, is ignored).
    pub fn failure(&self, worst: usize, dof: usize) -> Option<usize> {
        let joint = |f: &usize| *f < dof;
        self.hovered
            .filter(joint)
            .or(self.pinned.filter(joint))
            .or(Some(worst).filter(joint))
    }

    /// A click on bar `f`: pins it, or unpins it when it is already pinned.
    pub fn click(&mut self, f: usize) {
        self.pinned = if self.pinned == Some(f) {
            None
        } else {
            Some(f)
        };
    }
}

/// One ellipsoid ready to draw: centre and principal semi-axes (world, metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EllipsoidShape {
    /// The tool point.
    pub centre: Vec3,
    /// Columns: the unit principal directions (a right-handed frame).
    pub directions: Mat3,
    /// The drawn semi-axis lengths (metres), largest first.
    pub semi_axes: [f32; 3],
    /// RGBA, gamma space.
    pub color: [f32; 4],
    /// The failed joint (0-based), `None` for the whole arm.
    pub failure: Option<usize>,
}

/// The whole arm's and failure `f`'s ellipsoids of `model` (`motion` rows of J), in the core's
/// units (see the module docs for the draw scale); `None` when J is not finite or `f` is not a
/// joint.
pub fn ellipsoids(model: &ArmModel, f: usize, motion: Motion) -> Option<(Ellipsoid, Ellipsoid)> {
    let j = model.kinematics().jacobian();
    Some((
        velocity_ellipsoid(&j, None, motion)?,
        velocity_ellipsoid(&j, Some(f), motion)?,
    ))
}

/// The shapes to draw for `model` under `options`, the failure's ellipsoid (coloured
/// `failure_rgb`) first: it lies inside the whole arm's, and translucent surfaces are blended
/// in the order given.
pub fn shapes(
    model: &ArmModel,
    options: &EllipsoidOptions,
    failure_rgb: impl Fn(usize) -> [f32; 3],
) -> Vec<EllipsoidShape> {
    let m = model.report();
    let robot = model.robot();
    let Some(f) = options
        .failure(m.worst(), robot.dof())
        .filter(|_| options.show)
    else {
        return Vec::new();
    };
    let Some((whole, part)) = ellipsoids(model, f, options.motion()) else {
        return Vec::new();
    };
    // Both parts of J are in the units of L (see the module docs): ×L gives metres for the
    // translational part and L metres per radian for the rotational one.
    let scale = robot.length_scale() as f32 * DRAW_SECONDS;
    let p = model.kinematics().end_effector.translation;
    let centre = Vec3::new(p.x as f32, p.y as f32, p.z as f32);
    let shape = |e: &Ellipsoid, color: [f32; 4], failure: Option<usize>| {
        let col = |i: usize| {
            let a = e.axes.column(i);
            Vec3::new(a.x as f32, a.y as f32, a.z as f32)
        };
        EllipsoidShape {
            centre,
            directions: Mat3::from_cols(col(0), col(1), col(2)),
            semi_axes: e.semi_axes.map(|s| s as f32 * scale),
            color,
            failure,
        }
    };
    let [r, g, b] = failure_rgb(f);
    let mut out = vec![shape(&part, [r, g, b, FAILURE_ALPHA], Some(f))];
    out.push(shape(&whole, WHOLE_COLOR, None));
    out.retain(|s| s.directions.is_finite() && s.semi_axes.iter().all(|x| x.is_finite()));
    out
}

impl EllipsoidShape {
    /// The GPU instance (the unit sphere → this ellipsoid), each semi-axis drawn at least
    /// `min_axis` long so that a flat ellipsoid (a lost direction of motion) shows as a disc;
    /// `None` when not finite.
    pub fn instance(&self, min_axis: f32) -> Option<Instance> {
        if !self.semi_axes.iter().all(|s| s.is_finite()) {
            return None;
        }
        let mut model = [[0.0; 4]; 4];
        let mut normal = [[0.0; 4]; 3];
        for i in 0..3 {
            let dir = self.directions.col(i);
            let drawn = self.semi_axes[i].max(min_axis);
            let (m, n) = (dir * drawn, dir / drawn);
            model[i] = [m.x, m.y, m.z, 0.0];
            normal[i] = [n.x, n.y, n.z, 0.0];
        }
        model[3] = [self.centre.x, self.centre.y, self.centre.z, 1.0];
        let finite = model
            .iter()
            .flatten()
            .chain(normal.iter().flatten())
            .all(|x| x.is_finite());
        finite.then_some(Instance {
            model,
            normal,
            color: self.color,
        })
    }
}
