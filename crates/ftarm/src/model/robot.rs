//! A validated serial chain of revolute joints (2 ≤ n ≤ 32) built from a [`RobotSpec`].

use nalgebra::{Matrix3, Vector3};

use crate::error::{Error, Result, shown};
use crate::model::dh::{Convention, DhJoint};
use crate::model::length_scale::check_length_scale;
use crate::model::spec::{FrameSpec, RobotSpec};
use crate::spatial::frame::{Frame, rpy_matrix};

/// Fewest joints a robot may have.
pub const MIN_JOINTS: usize = 2;
/// Most joints a robot may have.
pub const MAX_JOINTS: usize = 32;
/// Largest |a|, |d| or tool coordinate accepted, metres.
pub const MAX_LENGTH_M: f64 = 1e3;
/// Largest |angle| accepted in a robot file, degrees.
pub const MAX_ANGLE_DEG: f64 = 1e4;

/// Largest deviation of a frame matrix from a rotation (`‖RᵀR − I‖` entries, |det − 1|).
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// A validated robot: DH rows in radians, base and tool frames, home configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    spec: RobotSpec,
    joints: Vec<DhJoint>,
    base: Frame,
    tool: Frame,
    home: Vec<f64>,
    /// L (m): the linear rows of J are divided by it ([`crate::model::length_scale`]).
    length_scale: f64,
}

fn check_length(what: &str, x: f64) -> Result<f64> {
    if !x.is_finite() {
        return Err(Error::invalid(
            what,
            format!("must be a finite number, got {}", shown(x)),
        ));
    }
    if x.abs() > MAX_LENGTH_M {
        return Err(Error::invalid(
            what,
            format!("|{}| m exceeds the limit of {MAX_LENGTH_M} m", shown(x)),
        ));
    }
    Ok(x)
}

fn check_angle(what: &str, deg: f64) -> Result<f64> {
    if !deg.is_finite() {
        return Err(Error::invalid(
            what,
            format!("must be a finite number, got {}", shown(deg)),
        ));
    }
    if deg.abs() > MAX_ANGLE_DEG {
        return Err(Error::invalid(
            what,
            format!("|{}|° exceeds the limit of {MAX_ANGLE_DEG}°", shown(deg)),
        ));
    }
    Ok(deg.to_radians())
}

impl Robot {
    /// Validates a spec: joint count, finite and bounded numbers, ordered limits, home inside limits.
    pub fn new(spec: RobotSpec) -> Result<Self> {
        let n = spec.joints.len();
        if !(MIN_JOINTS..=MAX_JOINTS).contains(&n) {
            return Err(Error::invalid(
                "joints",
                format!("a robot needs {MIN_JOINTS} to {MAX_JOINTS} joints, got {n}"),
            ));
        }
        if spec.name.len() > 256 {
            return Err(Error::invalid("name", "longer than 256 bytes"));
        }
        let mut joints = Vec::with_capacity(n);
        for (i, j) in spec.joints.iter().enumerate() {
            let at = |field: &str| format!("joints[{i}] (joint {}).{field}", i + 1);
            let mut joint = DhJoint::new(
                check_angle(&at("alpha_deg"), j.alpha_deg)?,
                check_length(&at("a"), j.a)?,
                check_length(&at("d"), j.d)?,
            );
            joint.theta_offset = check_angle(&at("theta_offset_deg"), j.theta_offset_deg)?;
            if let Some([lo, hi]) = j.limits_deg {
                let lo_r = check_angle(&at("limits_deg[0]"), lo)?;
                let hi_r = check_angle(&at("limits_deg[1]"), hi)?;
                if lo >= hi {
                    return Err(Error::invalid(
                        at("limits_deg"),
                        format!(
                            "minimum {}° must be below maximum {}°",
                            shown(lo),
                            shown(hi)
                        ),
                    ));
                }
                joint.limits = Some([lo_r, hi_r]);
            }
            joints.push(joint);
        }
        for (i, j) in spec.joints.iter().enumerate() {
            if let Some(name) = &j.name
                && (name.is_empty() || name.len() > 256)
            {
                return Err(Error::invalid(
                    format!("joints[{i}] (joint {}).name", i + 1),
                    "must be 1 to 256 bytes",
                ));
            }
        }
        let base = frame_of(spec.base.as_ref(), "base")?;
        let tool = frame_of(spec.tool.as_ref(), "tool")?;
        let home = match &spec.home_deg {
            Some(h) => {
                if h.len() != n {
                    return Err(Error::invalid(
                        "home_deg",
                        format!("has {} angles but the robot has {n} joints", h.len()),
                    ));
                }
                let mut home = Vec::with_capacity(n);
                for (i, &deg) in h.iter().enumerate() {
                    let what = format!("home_deg[{i}] (joint {})", i + 1);
                    let rad = check_angle(&what, deg)?;
                    if let Some([lo, hi]) = spec.joints[i].limits_deg
                        && !(lo..=hi).contains(&deg)
                    {
                        return Err(Error::invalid(
                            what,
                            format!(
                                "{}° is outside the joint limits [{}°, {}°]",
                                shown(deg),
                                shown(lo),
                                shown(hi)
                            ),
                        ));
                    }
                    home.push(rad);
                }
                home
            }
            None => vec![0.0; n],
        };
        let length_scale = match spec.length_scale {
            Some(l) => check_length_scale("length_scale", l)?,
            None => 1.0,
        };
        Ok(Self {
            spec,
            joints,
            base,
            tool,
            home,
            length_scale,
        })
    }

    /// Parses and validates robot JSON; `source` names the file in errors.
    pub fn from_json(text: &str, source: &str) -> Result<Self> {
        let spec = RobotSpec::from_json(text, source)?;
        Self::new(spec).map_err(|e| e.within(source))
    }

    /// The spec this robot was built from (degrees, as written).
    pub fn spec(&self) -> &RobotSpec {
        &self.spec
    }

    /// Display name.
    pub fn name(&self) -> &str {
        &self.spec.name
    }

    /// DH convention.
    pub fn convention(&self) -> Convention {
        self.spec.convention
    }

    /// Number of joints n.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The DH rows in radians.
    pub fn joints(&self) -> &[DhJoint] {
        &self.joints
    }

    /// Tool point in the last frame (m): the origin of [`Self::tool_frame`].
    pub fn tool(&self) -> &Vector3<f64> {
        &self.tool.translation
    }

    /// The end-effector frame in the last DH frame (the spec's `tool`; identity when absent).
    pub fn tool_frame(&self) -> &Frame {
        &self.tool
    }

    /// The first DH frame (frame 0) in the world (the spec's `base`; identity when absent).
    pub fn base(&self) -> &Frame {
        &self.base
    }

    /// Joint `i`'s display name (0-based): the spec's name, or "joint i+1".
    pub fn joint_name(&self, i: usize) -> String {
        self.spec
            .joints
            .get(i)
            .and_then(|j| j.name.clone())
            .unwrap_or_else(|| format!("joint {}", i + 1))
    }

    /// The length scale L in metres (1 when the spec has none): the linear rows of J, and so
    /// K, fσm, σ, I and their gradients, are in units of L ([`crate::model::length_scale`]).
    pub fn length_scale(&self) -> f64 {
        self.length_scale
    }

    /// This robot with length scale `l` (m, checked as the spec's `length_scale`).
    pub fn with_length_scale(&self, l: f64) -> Result<Self> {
        let mut spec = self.spec.clone();
        spec.length_scale = Some(check_length_scale("length_scale", l)?);
        let mut robot = self.clone();
        robot.length_scale = l;
        robot.spec = spec;
        Ok(robot)
    }

    /// Home configuration (rad).
    pub fn home(&self) -> &[f64] {
        &self.home
    }

    /// Checks a configuration (rad): length n, finite values. Limits are not enforced here.
    /// `what` describes the configuration ("design configuration").
    pub fn check_theta(&self, theta: &[f64], what: &str) -> Result<()> {
        self.theta_problem(theta)
            .map_or(Ok(()), |why| Err(Error::invalid(what, why)))
    }

    /// [`Self::check_theta`] of the caller's input field `field` ([`Error::field`]).
    pub fn check_theta_field(&self, theta: &[f64], field: &str) -> Result<()> {
        self.theta_problem(theta)
            .map_or(Ok(()), |why| Err(Error::field(field, why)))
    }

    /// What is wrong with `theta` (rad) as a configuration: its length or a value not finite.
    fn theta_problem(&self, theta: &[f64]) -> Option<String> {
        if theta.len() != self.dof() {
            return Some(format!(
                "expected {} joint angles for robot '{}', got {}",
                self.dof(),
                self.name(),
                theta.len()
            ));
        }
        let i = theta.iter().position(|t| !t.is_finite())?;
        Some(format!(
            "angle {} (joint {}) is not finite",
            theta[i],
            i + 1
        ))
    }

    /// Whether `theta` (rad) lies inside every joint's limits.
    pub fn within_limits(&self, theta: &[f64]) -> bool {
        self.joints
            .iter()
            .zip(theta)
            .all(|(j, &t)| j.limits.is_none_or(|[lo, hi]| (lo..=hi).contains(&t)))
    }
}

/// Validates a [`FrameSpec`] named `what` (`base`, `tool`) into a [`Frame`].
fn frame_of(spec: Option<&FrameSpec>, what: &str) -> Result<Frame> {
    let Some(f) = spec else {
        return Ok(Frame::identity());
    };
    let mut translation = Vector3::zeros();
    for (k, &x) in f.position.iter().enumerate() {
        translation[k] = check_length(&format!("{what}.position[{k}]"), x)?;
    }
    let rotation = match (f.rpy_deg, f.matrix) {
        (Some(_), Some(_)) => {
            return Err(Error::invalid(
                what,
                "give the rotation as rpy_deg or as matrix, not both",
            ));
        }
        (Some(rpy), None) => {
            let mut rad = [0.0; 3];
            for (k, &deg) in rpy.iter().enumerate() {
                rad[k] = check_angle(&format!("{what}.rpy_deg[{k}]"), deg)?;
            }
            rpy_matrix(rad)
        }
        (None, Some(rows)) => rotation_of(&rows, &format!("{what}.matrix"))?,
        (None, None) => Matrix3::identity(),
    };
    Ok(Frame {
        rotation,
        translation,
    })
}

/// Checks that `rows` is a rotation matrix to [`ROTATION_TOLERANCE`].
fn rotation_of(rows: &[[f64; 3]; 3], what: &str) -> Result<Matrix3<f64>> {
    if let Some(x) = rows.iter().flatten().find(|x| !x.is_finite()) {
        return Err(Error::invalid(
            what,
            format!("must hold finite numbers, got {}", shown(*x)),
        ));
    }
    let r = Matrix3::from_fn(|i, j| rows[i][j]);
    let off = (r.transpose() * r - Matrix3::identity()).abs().max();
    let det = r.determinant();
    if off > ROTATION_TOLERANCE || (det - 1.0).abs() > ROTATION_TOLERANCE {
        return Err(Error::invalid(
            what,
            format!(
                "is not a rotation (|RᵀR − I| = {off:.2e}, det = {det:.6}; tolerance {ROTATION_TOLERANCE:e})"
            ),
        ));
    }
    Ok(nearest_rotation(r))
}

/// The rotation nearest to an almost-orthonormal `r` (the polar factor, by Newton's iteration
/// `R ← (R + R⁻ᵀ)/2`, quadratic from `‖RᵀR − I‖ ≤ 1e-6`); an exact rotation is kept as it is.
fn nearest_rotation(mut r: Matrix3<f64>) -> Matrix3<f64> {
    for _ in 0..4 {
        if r.transpose() * r == Matrix3::identity() {
            break;
        }
        let Some(inv) = r.try_inverse() else { break };
        r = (r + inv.transpose()) * 0.5;
    }
    r
}
