//! Reading a URDF file's kinematics: every `<link>` name and every `<joint>` with its type,
//! parent, child, `<origin>`, `<axis>`, `<limit>` and `<mimic>`. Everything else (visuals,
//! collisions, inertias, meshes, `gazebo`, `transmission`, `ros2_control`, …) is ignored.

use roxmltree::{Document, Node};

use crate::error::{Error, Result};
use crate::spatial::frame::Frame;

/// Largest URDF file accepted, in bytes (real arm descriptions are well below 1 MiB).
pub const MAX_URDF_BYTES: usize = 8 << 20;

/// A URDF joint type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointType {
    /// A hinge with limits.
    Revolute,
    /// A hinge without limits.
    Continuous,
    /// A slider (refused inside the chosen chain).
    Prismatic,
    /// A rigid connection (folded into its neighbours).
    Fixed,
    /// Six free degrees of freedom (refused inside the chain).
    Floating,
    /// Planar motion (refused inside the chain).
    Planar,
}

impl JointType {
    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "revolute" => Self::Revolute,
            "continuous" => Self::Continuous,
            "prismatic" => Self::Prismatic,
            "fixed" => Self::Fixed,
            "floating" => Self::Floating,
            "planar" => Self::Planar,
            _ => return None,
        })
    }

    /// The type's name as written in URDF.
    pub fn name(self) -> &'static str {
        match self {
            Self::Revolute => "revolute",
            Self::Continuous => "continuous",
            Self::Prismatic => "prismatic",
            Self::Fixed => "fixed",
            Self::Floating => "floating",
            Self::Planar => "planar",
        }
    }

    /// Whether the joint turns (revolute or continuous).
    pub fn turns(self) -> bool {
        matches!(self, Self::Revolute | Self::Continuous)
    }
}

/// One `<joint>` of a URDF file.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfJoint {
    /// The `name` attribute.
    pub name: String,
    /// The `type` attribute.
    pub kind: JointType,
    /// `<parent link>`.
    pub parent: String,
    /// `<child link>`.
    pub child: String,
    /// `<origin xyz rpy>`: the joint frame in the parent link's frame.
    pub origin: Frame,
    /// `<axis xyz>`, normalised, in the joint frame; (1, 0, 0) when absent (the URDF default).
    pub axis: [f64; 3],
    /// `<limit lower upper>` in radians; `None` for continuous joints and for absent or 0/0 limits.
    pub limits: Option<[f64; 2]>,
    /// Whether the joint has a `<mimic>` element.
    pub mimic: bool,
    /// Where the element starts, for messages ("line 12").
    pub line: u32,
}

/// The kinematic content of a URDF file.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfDocument {
    /// The `<robot name>`.
    pub name: String,
    /// Every `<link name>`, in file order.
    pub links: Vec<String>,
    /// Every `<joint>`, in file order.
    pub joints: Vec<UrdfJoint>,
}

fn at(joint: &str, line: u32, what: &str) -> String {
    format!("joint '{joint}' (line {line}){what}")
}

/// Parses `n` whitespace-separated finite numbers.
fn numbers<const N: usize>(text: &str, what: &str) -> Result<[f64; N]> {
    let mut out = [0.0; N];
    let mut it = text.split_whitespace();
    for x in &mut out {
        let Some(tok) = it.next() else {
            return Err(Error::invalid(
                what,
                format!("expected {N} numbers, got '{text}'"),
            ));
        };
        *x = match tok.parse::<f64>() {
            Ok(v) if v.is_finite() => v,
            _ => {
                return Err(Error::invalid(
                    what,
                    format!("'{tok}' is not a finite number"),
                ));
            }
        };
    }
    if it.next().is_some() {
        return Err(Error::invalid(
            what,
            format!("expected {N} numbers, got '{text}'"),
        ));
    }
    Ok(out)
}

fn child<'a, 'i>(node: Node<'a, 'i>, tag: &str) -> Option<Node<'a, 'i>> {
    node.children()
        .find(|c| c.is_element() && c.tag_name().name() == tag)
}

/// Line numbers of increasing byte offsets, counted once through the text (roxmltree's
/// `text_pos_at` rescans from the start, quadratic over a long file).
struct Lines<'t> {
    text: &'t str,
    at: usize,
    line: u32,
}

impl Lines<'_> {
    fn of(&mut self, pos: usize) -> u32 {
        let pos = pos.min(self.text.len());
        if pos < self.at {
            self.at = 0;
            self.line = 1;
        }
        let newlines = self.text.as_bytes()[self.at..pos]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        self.line = self
            .line
            .saturating_add(u32::try_from(newlines).unwrap_or(u32::MAX));
        self.at = pos;
        self.line
    }
}

/// The namespace of xacro's elements.
const XACRO_NAMESPACE: &str = "http://www.ros.org/wiki/xacro";

/// The one `<tag>` child of `node`, if any; a second one is refused (the first used to win
/// silently, hiding the user's edit of the other).
fn only_child<'a, 'i>(
    node: Node<'a, 'i>,
    tag: &str,
    here: &dyn Fn(&str) -> String,
) -> Result<Option<Node<'a, 'i>>> {
    let mut all = node
        .children()
        .filter(|c| c.is_element() && c.tag_name().name() == tag);
    let first = all.next();
    if all.next().is_some() {
        return Err(Error::invalid(
            here(""),
            format!("has more than one <{tag}> element; a joint has at most one"),
        ));
    }
    Ok(first)
}

/// The non-empty `name` attribute of `node` (a `<joint>` or `<link>` at `line`).
fn name_of<'a>(node: Node<'a, '_>, line: u32) -> Result<&'a str> {
    let tag = node.tag_name().name();
    match node.attribute("name") {
        Some(n) if !n.trim().is_empty() => Ok(n),
        Some(_) => Err(Error::invalid(
            format!("{tag} (line {line})"),
            "has an empty name attribute",
        )),
        None => Err(Error::invalid(
            format!("{tag} (line {line})"),
            "has no name attribute",
        )),
    }
}

fn parse_joint(node: Node<'_, '_>, line: u32) -> Result<UrdfJoint> {
    let name = name_of(node, line)?.to_owned();
    let here = |what: &str| at(&name, line, what);
    for tag in ["parent", "child", "origin", "axis", "limit", "mimic"] {
        only_child(node, tag, &here)?;
    }
    let type_text = node
        .attribute("type")
        .ok_or_else(|| Error::invalid(here(""), "has no type attribute"))?;
    let kind = JointType::parse(type_text).ok_or_else(|| {
        Error::invalid(
            here(".type"),
            format!(
                "'{type_text}' is not a URDF joint type (revolute, continuous, prismatic, fixed, floating, planar)"
            ),
        )
    })?;
    let link_of = |tag: &str| -> Result<String> {
        child(node, tag)
            .and_then(|c| c.attribute("link"))
            .map(str::to_owned)
            .ok_or_else(|| Error::invalid(here(""), format!("has no <{tag} link=\"…\"/>")))
    };
    let parent = link_of("parent")?;
    let child_link = link_of("child")?;
    let origin = match child(node, "origin") {
        Some(o) => {
            let xyz = o
                .attribute("xyz")
                .map_or(Ok([0.0; 3]), |t| numbers::<3>(t, &here(".origin.xyz")))?;
            let rpy = o
                .attribute("rpy")
                .map_or(Ok([0.0; 3]), |t| numbers::<3>(t, &here(".origin.rpy")))?;
            Frame::from_xyz_rpy(xyz, rpy)
        }
        None => Frame::identity(),
    };
    let axis = match child(node, "axis").and_then(|a| a.attribute("xyz")) {
        Some(t) => {
            let v = numbers::<3>(t, &here(".axis.xyz"))?;
            // Scaled first, so that 1e308 does not overflow the norm.
            let big = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            if kind.turns() && big < 1e-9 {
                return Err(Error::invalid(
                    here(".axis.xyz"),
                    format!("'{t}' is not a direction (zero length)"),
                ));
            }
            if big > 0.0 {
                let u = v.map(|x| x / big);
                let norm = u.iter().map(|x| x * x).sum::<f64>().sqrt();
                u.map(|x| x / norm)
            } else {
                v
            }
        }
        None => [1.0, 0.0, 0.0],
    };
    let limits = match (kind, child(node, "limit")) {
        (JointType::Revolute, Some(l)) => {
            let bound = |attr: &str| -> Result<f64> {
                l.attribute(attr).map_or(Ok(0.0), |t| {
                    numbers::<1>(t, &here(&format!(".limit.{attr}"))).map(|[x]| x)
                })
            };
            let (lo, hi) = (bound("lower")?, bound("upper")?);
            if lo == 0.0 && hi == 0.0 {
                None
            } else if lo >= hi {
                return Err(Error::invalid(
                    here(".limit"),
                    format!(
                        "lower {} must be below upper {}",
                        crate::error::shown(lo),
                        crate::error::shown(hi)
                    ),
                ));
            } else {
                Some([lo, hi])
            }
        }
        _ => None,
    };
    Ok(UrdfJoint {
        name,
        kind,
        parent,
        child: child_link,
        origin,
        axis,
        limits,
        mimic: child(node, "mimic").is_some(),
        line,
    })
}

impl UrdfDocument {
    /// Parses URDF text; `source` (the file name) prefixes every error.
    pub fn parse(text: &str, source: &str) -> Result<Self> {
        Self::parse_inner(text).map_err(|e| e.within(source))
    }

    fn parse_inner(text: &str) -> Result<Self> {
        if text.len() > MAX_URDF_BYTES {
            return Err(Error::invalid(
                "",
                format!(
                    "file is {} bytes; URDF files are limited to {MAX_URDF_BYTES} bytes (8 MiB)",
                    text.len()
                ),
            ));
        }
        let xacro = || {
            Error::invalid(
                "",
                "this is a xacro file (it has <xacro:…> elements): expand it with xacro first \
                 (`xacro FILE.urdf.xacro > FILE.urdf`, or `ros2 run xacro xacro …`)",
            )
        };
        // xacro's elements, not the text: an expanded file may keep `xmlns:xacro` and
        // `<xacro:…>` inside comments. An undeclared `xacro:` prefix fails the XML parse.
        let doc = Document::parse(text).map_err(|e| {
            if text.contains("<xacro:") && e.to_string().contains("xacro") {
                xacro()
            } else {
                Error::invalid("", format!("not valid XML: {e}"))
            }
        })?;
        if doc.descendants().any(|n| {
            n.is_element()
                && (n.tag_name().namespace() == Some(XACRO_NAMESPACE)
                    || n.tag_name().name().starts_with("xacro:"))
        }) {
            return Err(xacro());
        }
        let root = doc.root_element();
        let mut lines = Lines {
            text,
            at: 0,
            line: 1,
        };
        if root.tag_name().name() != "robot" {
            return Err(Error::invalid(
                "",
                format!(
                    "the root element is <{}>, a URDF file has <robot>",
                    root.tag_name().name()
                ),
            ));
        }
        let name = root.attribute("name").unwrap_or("URDF robot").to_owned();
        let mut links = Vec::new();
        let mut joints = Vec::new();
        for node in root.children().filter(Node::is_element) {
            match node.tag_name().name() {
                "link" => {
                    let line = lines.of(node.range().start);
                    links.push(name_of(node, line)?.to_owned());
                }
                "joint" => joints.push(parse_joint(node, lines.of(node.range().start))?),
                _ => {}
            }
        }
        Ok(Self {
            name,
            links,
            joints,
        })
    }
}
