//! Geometry of the arm from its frames (f32, glam): the base frame and the DH frames of the
//! reference kinematics (`ftarm::Kinematics`, world frame), links as cylinders along the DH d
//! and a offsets, each joint as a cylinder along its axis z_{k} coloured by its fσm (eq. 2;
//! worst red → green), the base, a ground grid scaled to the arm, and the end-effector triad
//! (the tool frame).

use bytemuck::{Pod, Zeroable};
use glam::{Mat3, Mat4, Quat, Vec3};

use crate::state::model::ArmModel;
use crate::style::palette;
use ftarm::model::dh::Convention;
use ftarm::spatial::frame::Frame;

/// One cylinder instance for the GPU: model matrix, normal matrix, colour.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct Instance {
    /// Columns of the model matrix (unit cylinder → world).
    pub model: [[f32; 4]; 4],
    /// Columns of the normal matrix (padded to vec4).
    pub normal: [[f32; 4]; 3],
    /// RGBA, gamma space.
    pub color: [f32; 4],
}

/// One box of the volume view ([`crate::view3d::volume_view`]): the unit cube scaled by `size` about
/// its centre, in one colour.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct CellInstance {
    /// Centre (m) and edge length (m).
    pub centre_size: [f32; 4],
    /// RGBA, gamma space.
    pub color: [f32; 4],
}

/// One vertex of a grid line.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct LineVertex {
    /// World position.
    pub pos: [f32; 3],
    /// RGBA, gamma space.
    pub color: [f32; 4],
}

/// One vertex of the unit cylinder.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct MeshVertex {
    /// Position (radius 1, z in 0..1).
    pub pos: [f32; 3],
    /// Outward normal.
    pub normal: [f32; 3],
}

/// What part of the arm a cylinder is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// A link.
    Link,
    /// A joint (0-based index).
    Joint(usize),
    /// A locked joint's collar.
    Collar,
    /// The base pedestal.
    Base,
    /// A frame axis.
    Axis,
}

/// A cylinder from `from` to `to`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder {
    /// Start of the axis.
    pub from: Vec3,
    /// End of the axis.
    pub to: Vec3,
    /// Radius, metres.
    pub radius: f32,
    /// RGB, gamma space.
    pub color: [f32; 3],
    /// Which part this is.
    pub part: Part,
}

impl Cylinder {
    /// The GPU instance of this cylinder, or `None` when it is degenerate.
    pub fn instance(&self) -> Option<Instance> {
        self.translucent(1.0)
    }

    /// The GPU instance with opacity `alpha`, or `None` when it is degenerate.
    pub fn translucent(&self, alpha: f32) -> Option<Instance> {
        let axis = self.to - self.from;
        let len = axis.length();
        if !(len.is_finite() && len > 1e-6 && self.radius > 0.0) {
            return None;
        }
        let rot = Quat::from_rotation_arc(Vec3::Z, axis / len);
        let scale = Vec3::new(self.radius, self.radius, len);
        let model = Mat4::from_scale_rotation_translation(scale, rot, self.from);
        let normal = Mat3::from_quat(rot) * Mat3::from_diagonal(scale.recip());
        let n = normal.to_cols_array_2d();
        let pad = |c: [f32; 3]| [c[0], c[1], c[2], 0.0];
        Some(Instance {
            model: model.to_cols_array_2d(),
            normal: [pad(n[0]), pad(n[1]), pad(n[2])],
            color: [self.color[0], self.color[1], self.color[2], alpha],
        })
    }
}

/// Everything the 3D view draws for one configuration.
#[derive(Debug, Clone, Default)]
pub struct Scene {
    /// Shaded cylinders.
    pub cylinders: Vec<Cylinder>,
    /// Grid lines (pairs of vertices).
    pub lines: Vec<LineVertex>,
    /// The robot's reach (m), the scale of everything.
    pub reach: f32,
}

fn v3(v: &nalgebra::Vector3<f64>) -> Vec3 {
    Vec3::new(v.x as f32, v.y as f32, v.z as f32)
}

fn col(f: &Frame, i: usize) -> Vec3 {
    v3(&f.rotation.column(i).into_owned())
}

/// The robot's reach: the distance from the world origin to the base frame plus the sum of
/// its link lengths, offsets and the tool offset (at least 0.1 m).
pub fn reach(model: &ArmModel) -> f32 {
    let r = model.robot();
    let sum: f64 = r.base().translation.norm()
        + r.joints()
            .iter()
            .map(|j| j.a.abs() + j.d.abs())
            .sum::<f64>()
        + r.tool().norm();
    (sum as f32).max(0.1)
}

/// Whether the world origin is the arm's mounting point (a commercial or URDF arm: joint 2 sits
/// well above it) rather than inside its shoulder (the paper's arms, whose frame 0 is at the
/// intersection of joints 1 and 2).
pub fn is_mounted(model: &ArmModel, reach: f32) -> bool {
    model
        .kinematics()
        .axis_points
        .get(1)
        .is_some_and(|p| p.z as f32 > 0.05 * reach)
}

/// The floor's height: the mounting point (z = 0) for a mounted arm, a quarter reach below
/// the shoulder for the paper's arms.
pub fn ground(model: &ArmModel, reach: f32) -> f32 {
    if is_mounted(model, reach) {
        0.0
    } else {
        -0.25 * reach
    }
}

/// Builds the scene of `model`; `frames` adds a small triad at the base frame and at every
/// DH frame.
pub fn build(model: &ArmModel, frames: bool) -> Scene {
    let reach = reach(model);
    let kin = model.kinematics();
    let joint_r = 0.045 * reach;
    let joint_len = 0.11 * reach;
    let mut cyl = Vec::new();
    links(&mut cyl, model, 0.022 * reach);
    let mounted = is_mounted(model, reach);
    let foot = 0.02 * reach;
    joints(&mut cyl, model, joint_r, joint_len, mounted.then_some(foot));
    let ground = ground(model, reach);
    if mounted {
        mount(&mut cyl, model, reach, joint_r);
    } else {
        base(&mut cyl, reach, ground, joint_r, joint_len);
    }
    // End-effector triad (x red, y green, z blue).
    triad(&mut cyl, &kin.end_effector, 0.16 * reach, 0.008 * reach);
    if frames {
        for f in &kin.frames {
            triad(&mut cyl, f, 0.08 * reach, 0.004 * reach);
        }
    }
    Scene {
        cylinders: cyl,
        lines: grid(reach, ground),
        reach,
    }
}

/// A ghost of `model`'s arm: its links and joints (no base, no triads) all in `color`, for
/// translucent drawing (the poses along a traced self-motion manifold).
pub fn ghost(model: &ArmModel, color: [f32; 3]) -> Vec<Cylinder> {
    let reach = reach(model);
    let mut cyl = Vec::new();
    links(&mut cyl, model, 0.022 * reach);
    joints(&mut cyl, model, 0.045 * reach, 0.11 * reach, None);
    cyl.retain(|c| matches!(c.part, Part::Link | Part::Joint(_)));
    for c in &mut cyl {
        c.color = color;
    }
    cyl
}

/// A marker at `p` (the volume's design point): three crossed bars of half-length `size`.
pub fn marker(p: Vec3, size: f32) -> [Cylinder; 3] {
    [Vec3::X, Vec3::Y, Vec3::Z].map(|axis| Cylinder {
        from: p - axis * size,
        to: p + axis * size,
        radius: 0.15 * size,
        color: palette::DESIGN_POINT,
        part: Part::Axis,
    })
}

/// The links, of radius `link_r`, and the tool offset to the end effector.
fn links(cyl: &mut Vec<Cylinder>, model: &ArmModel, link_r: f32) {
    let kin = model.kinematics();
    let robot = model.robot();
    let link = |from: Vec3, to: Vec3| Cylinder {
        from,
        to,
        radius: link_r,
        color: palette::LINK,
        part: Part::Link,
    };
    // Links: along d (z of frame i−1) then a (x of frame i) for standard DH; along a
    // (x of frame i−1) then d (z of frame i) for modified DH.
    for (i, joint) in robot.joints().iter().enumerate() {
        let (f0, f1) = (&kin.frames[i], &kin.frames[i + 1]);
        let start = v3(&f0.translation);
        let end = v3(&f1.translation);
        let mid = match robot.convention() {
            Convention::Standard => start + col(f0, 2) * joint.d as f32,
            Convention::Modified => start + col(f0, 0) * joint.a as f32,
        };
        cyl.push(link(start, mid));
        cyl.push(link(mid, end));
    }
    let last = v3(&kin.frames[kin.frames.len() - 1].translation);
    let ee = v3(&kin.end_effector.translation);
    cyl.push(link(last, ee));
}

/// The joints along their axes, coloured by fσm; a locked joint greyed with a collar. A
/// near-vertical joint that would reach below `floor` (a mounted arm's foot) slides up its
/// axis onto it.
fn joints(
    cyl: &mut Vec<Cylinder>,
    model: &ArmModel,
    joint_r: f32,
    joint_len: f32,
    floor: Option<f32>,
) {
    let kin = model.kinematics();
    let m = model.report();
    let robot = model.robot();
    let max = palette::best_failure(m);
    let mut placed: Vec<(Vec3, Vec3)> = Vec::new();
    for (k, (axis, point)) in kin.axes.iter().zip(&kin.axis_points).enumerate() {
        let a = v3(axis).normalize_or_zero();
        let mut p = v3(point);
        // Two parallel joints on the same spot (PA-10's joints 1 and 3 at home) would hide
        // each other: slide the later one along its own axis, towards its link's d offset.
        let d = robot.joints().get(k).map_or(0.0, |j| j.d);
        let dir = if d < 0.0 { -1.0 } else { 1.0 };
        for _ in 0..3 {
            if placed
                .iter()
                .any(|(q, b)| q.distance(p) < joint_len * 0.9 && a.dot(*b).abs() > 0.95)
            {
                p += a * joint_len * 1.1 * dir;
            }
        }
        if let Some(z) = floor {
            let low = p.z - 0.5 * joint_len * a.z.abs();
            if a.z.abs() > 0.95 && low < z && p.z >= -1e-6 {
                p += a * ((z - low) / a.z);
            }
        }
        placed.push((p, a));
        let s = m.sigma_fail.get(k).copied().unwrap_or(0.0);
        let color = palette::gradient(palette::rank(s, m.k, max));
        let locked = model.locked().get(k).copied().unwrap_or(false);
        let color = if locked { greyed(color) } else { color };
        cyl.push(Cylinder {
            from: p - a * joint_len * 0.5,
            to: p + a * joint_len * 0.5,
            radius: joint_r,
            color,
            part: Part::Joint(k),
        });
        if locked {
            // A dark collar round the middle marks a locked joint.
            cyl.push(Cylinder {
                from: p - a * joint_len * 0.12,
                to: p + a * joint_len * 0.12,
                radius: joint_r * 1.3,
                color: [0.12, 0.14, 0.2],
                part: Part::Collar,
            });
        }
    }
}

/// A locked joint's colour: `color` mixed into the locked grey.
fn greyed(color: [f32; 3]) -> [f32; 3] {
    let grey = palette::LOCKED;
    [
        color[0] * 0.35 + grey[0] * 0.65,
        color[1] * 0.35 + grey[1] * 0.65,
        color[2] * 0.35 + grey[2] * 0.65,
    ]
}

/// A mounted arm's foot on the floor at the world origin, and a post from there to the base
/// frame when the base frame is elsewhere (a URDF's root link below the arm's first joint).
fn mount(cyl: &mut Vec<Cylinder>, model: &ArmModel, reach: f32, joint_r: f32) {
    cyl.push(Cylinder {
        from: Vec3::ZERO,
        to: Vec3::new(0.0, 0.0, 0.02 * reach),
        radius: joint_r * 2.6,
        color: palette::BASE,
        part: Part::Base,
    });
    let base = v3(&model.robot().base().translation);
    if base.length() > 1e-6 {
        cyl.push(Cylinder {
            from: Vec3::ZERO,
            to: base,
            radius: joint_r * 1.1,
            color: palette::BASE,
            part: Part::Base,
        });
    }
}

/// The base pedestal from the `ground` to just under joint 1, on a wide foot.
fn base(cyl: &mut Vec<Cylinder>, reach: f32, ground: f32, joint_r: f32, joint_len: f32) {
    cyl.push(Cylinder {
        from: Vec3::new(0.0, 0.0, ground),
        to: Vec3::new(0.0, 0.0, -joint_len * 0.5),
        radius: joint_r * 1.1,
        color: palette::BASE,
        part: Part::Base,
    });
    cyl.push(Cylinder {
        from: Vec3::new(0.0, 0.0, ground),
        to: Vec3::new(0.0, 0.0, ground + 0.02 * reach),
        radius: joint_r * 2.6,
        color: palette::BASE,
        part: Part::Base,
    });
}

fn triad(cyl: &mut Vec<Cylinder>, f: &Frame, len: f32, r: f32) {
    let o = v3(&f.translation);
    let colors = [[0.9, 0.2, 0.2], [0.2, 0.8, 0.3], [0.25, 0.45, 0.95]];
    for (i, color) in colors.into_iter().enumerate() {
        cyl.push(Cylinder {
            from: o,
            to: o + col(f, i) * len,
            radius: r,
            color,
            part: Part::Axis,
        });
    }
}

/// A "nice" grid spacing (1, 2 or 5 × 10ⁿ) of about an eighth of `reach`: the grid scales
/// with the arm.
pub fn spacing(reach: f32) -> f32 {
    let raw = reach / 8.0;
    let p = 10f32.powf(raw.log10().floor());
    let m = raw / p;
    let nice = if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else {
        5.0
    };
    nice * p
}

fn grid(reach: f32, z: f32) -> Vec<LineVertex> {
    let step = spacing(reach);
    let n = ((1.2 * reach) / step).ceil() as i32;
    let ext = n as f32 * step;
    let mut out = Vec::with_capacity(8 * (n as usize + 1));
    for i in -n..=n {
        let t = i as f32 * step;
        let a = if i == 0 { 0.55 } else { 0.3 };
        let color = [0.6, 0.62, 0.66, a];
        out.push(LineVertex {
            pos: [t, -ext, z],
            color,
        });
        out.push(LineVertex {
            pos: [t, ext, z],
            color,
        });
        out.push(LineVertex {
            pos: [-ext, t, z],
            color,
        });
        out.push(LineVertex {
            pos: [ext, t, z],
            color,
        });
    }
    out
}

/// The unit cylinder (radius 1, z from 0 to 1) with caps, as a triangle list.
pub fn unit_cylinder(segments: usize) -> Vec<MeshVertex> {
    let mut v = Vec::with_capacity(segments * 12);
    let ring = |i: usize| {
        let a = i as f32 / segments as f32 * std::f32::consts::TAU;
        (a.cos(), a.sin())
    };
    for i in 0..segments {
        let (c0, s0) = ring(i);
        let (c1, s1) = ring(i + 1);
        let side = |c: f32, s: f32, z: f32| MeshVertex {
            pos: [c, s, z],
            normal: [c, s, 0.0],
        };
        v.extend([
            side(c0, s0, 0.0),
            side(c1, s1, 0.0),
            side(c1, s1, 1.0),
            side(c0, s0, 0.0),
            side(c1, s1, 1.0),
            side(c0, s0, 1.0),
        ]);
        let cap = |c: f32, s: f32, z: f32, nz: f32| MeshVertex {
            pos: [c, s, z],
            normal: [0.0, 0.0, nz],
        };
        v.extend([
            cap(0.0, 0.0, 1.0, 1.0),
            cap(c0, s0, 1.0, 1.0),
            cap(c1, s1, 1.0, 1.0),
            cap(0.0, 0.0, 0.0, -1.0),
            cap(c1, s1, 0.0, -1.0),
            cap(c0, s0, 0.0, -1.0),
        ]);
    }
    v
}

/// The cube [−½, ½]³ as 12 triangles with face normals, wound counter-clockwise seen from
/// outside (front faces outward, as [`unit_sphere`]).
pub fn unit_cube() -> Vec<MeshVertex> {
    let mut v = Vec::with_capacity(36);
    for axis in 0..3 {
        for sign in [-1.0_f32, 1.0] {
            let mut normal = [0.0; 3];
            normal[axis] = sign;
            // (u, w) span the face so that u × w = normal.
            let (u, w) = ((axis + 1) % 3, (axis + 2) % 3);
            let corner = |a: f32, b: f32| {
                let mut p = [0.0; 3];
                p[axis] = 0.5 * sign;
                p[u] = a * sign;
                p[w] = b;
                MeshVertex { pos: p, normal }
            };
            let quad = [
                corner(-0.5, -0.5),
                corner(0.5, -0.5),
                corner(0.5, 0.5),
                corner(-0.5, 0.5),
            ];
            for i in [0, 1, 2, 0, 2, 3] {
                v.push(quad[i]);
            }
        }
    }
    v
}

/// The unit sphere (radius 1, centre 0) as a triangle list, `stacks` × `slices` quads wound
/// counter-clockwise seen from outside, normals outward.
pub fn unit_sphere(stacks: usize, slices: usize) -> Vec<MeshVertex> {
    let point = |i: usize, k: usize| {
        let polar = i as f32 / stacks as f32 * std::f32::consts::PI;
        let azimuth = k as f32 / slices as f32 * std::f32::consts::TAU;
        let p = [
            polar.sin() * azimuth.cos(),
            polar.sin() * azimuth.sin(),
            polar.cos(),
        ];
        MeshVertex { pos: p, normal: p }
    };
    let mut v = Vec::with_capacity(stacks * slices * 6);
    for i in 0..stacks {
        for k in 0..slices {
            let (a, b) = (point(i, k), point(i + 1, k));
            let (c, d) = (point(i + 1, k + 1), point(i, k + 1));
            // From outside, going down the polar angle then along the azimuth is
            // counter-clockwise: (a, b, c) and (a, c, d); the pole quads lose one triangle's area.
            v.extend([a, b, c, a, c, d]);
        }
    }
    v
}
