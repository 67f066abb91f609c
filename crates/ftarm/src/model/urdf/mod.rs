//! URDF in and out: the chain of revolute joints between a base and a tip link read from a
//! URDF file ([`document`], [`chain`]) and written exactly as standard DH rows with base and tool
//! frames ([`to_dh`]), so that it runs on the fast kernel like every DH arm; and any robot
//! written back as a URDF with simple cylinder visuals ([`export`]).
//!
//! Kinematics only: visuals, collisions, inertias and meshes are ignored. θ = 0 is the file's
//! zero pose and each joint turns the way its URDF axis says; limits come from `<limit>`
//! (continuous joints and revolute joints with absent or 0/0 limits are unlimited); fixed joints
//! fold into the neighbouring transforms. xacro files must be expanded first.

pub mod chain;
pub mod document;
pub mod export;
pub mod to_dh;

pub use chain::{ChainChoice, TipCandidate, UrdfChain, tip_candidates};
pub use document::UrdfDocument;
pub use export::to_urdf;

use crate::error::Result;
use crate::model::dh::Convention;
use crate::model::robot::Robot;
use crate::model::spec::{FrameSpec, JointSpec, RobotSpec};
use crate::spatial::frame::{Frame, matrix_rpy};

/// Whether `name` looks like a URDF file (by its extension).
pub fn is_urdf_path(name: &str) -> bool {
    let lower = name.to_ascii_lowercase();
    lower.ends_with(".urdf") || lower.ends_with(".xacro") || lower.ends_with(".urdf.xml")
}

/// A frame as a spec: `None` for the identity, else the position and the rotation as
/// roll–pitch–yaw in degrees — or as the matrix near gimbal lock (|cos pitch| < 10⁻³), where
/// roll and yaw are ill-conditioned and would lose digits.
fn frame_spec(f: &Frame) -> Option<FrameSpec> {
    if f.is_identity() {
        return None;
    }
    let r = &f.rotation;
    let turned = *r != nalgebra::Matrix3::identity();
    let near_lock = r[(0, 0)].hypot(r[(1, 0)]) < 1e-3;
    Some(FrameSpec {
        position: f.translation.into(),
        rpy_deg: (turned && !near_lock).then(|| matrix_rpy(r).map(f64::to_degrees)),
        matrix: (turned && near_lock)
            .then(|| std::array::from_fn(|i| std::array::from_fn(|j| r[(i, j)]))),
    })
}

/// The robot spec of the chosen chain of URDF text; `source` names the file in errors.
pub fn spec_from_urdf(text: &str, source: &str, choice: &ChainChoice) -> Result<RobotSpec> {
    let doc = UrdfDocument::parse(text, source)?;
    let chain = UrdfChain::new(&doc, choice).map_err(|e| e.within(source))?;
    let dh = to_dh::dh_chain_checked(&chain).map_err(|e| e.within(source))?;
    let joints = dh
        .rows
        .iter()
        .zip(&chain.axes)
        .map(|(row, axis)| JointSpec {
            name: Some(axis.name.clone()),
            alpha_deg: row.alpha.to_degrees(),
            a: row.a,
            d: row.d,
            theta_offset_deg: row.offset.to_degrees(),
            limits_deg: axis.limits.map(|l| l.map(f64::to_degrees)),
        })
        .collect();
    let file = std::path::Path::new(source)
        .file_name()
        .map_or(source.to_owned(), |f| f.to_string_lossy().into_owned());
    Ok(RobotSpec {
        name: doc.name.chars().take(256).collect(),
        description: Some(format!(
            "imported from URDF {file} ({} → {}); standard DH by the common-normal construction",
            chain.base, chain.tip
        )),
        convention: Convention::Standard,
        joints,
        base: frame_spec(&dh.base),
        tool: frame_spec(&dh.tool),
        home_deg: None,
        length_scale: None,
    })
}

/// The validated robot of the chosen chain of URDF text; `source` names the file in errors.
pub fn robot_from_urdf(text: &str, source: &str, choice: &ChainChoice) -> Result<Robot> {
    let spec = spec_from_urdf(text, source, choice)?;
    Robot::new(spec).map_err(|e| e.within(source))
}
