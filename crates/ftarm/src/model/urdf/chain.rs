//! The serial chain of a URDF tree from a base link to a tip link: the tree is checked (one
//! root, one parent per link, no cycle, no missing link), the chain chosen (the root and the end
//! of the longest chain of turning joints unless named) and checked (only revolute, continuous
//! and fixed joints, no mimic), and its geometry at the zero pose read off: each turning joint's
//! axis line and the tip frame, in the base link's frame.

use std::collections::HashMap;

use nalgebra::Vector3;

use super::document::{JointType, UrdfDocument, UrdfJoint};
use crate::error::{Error, Result, Words};
use crate::spatial::frame::Frame;

/// Which chain of a URDF tree to use: `None` picks the root link and the end of the longest
/// chain of turning joints.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ChainChoice {
    /// The base link (`--base`).
    pub base: Option<String>,
    /// The tip link (`--tip`).
    pub tip: Option<String>,
}

/// A turning joint of the chain at the zero pose, in the base link's frame.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisLine {
    /// The joint's name.
    pub name: String,
    /// The joint frame's origin: a point on the axis.
    pub point: Vector3<f64>,
    /// The unit axis (its sign is the joint's positive sense).
    pub direction: Vector3<f64>,
    /// Limits (rad), `None` when unlimited.
    pub limits: Option<[f64; 2]>,
}

/// The chosen chain of a URDF file.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfChain {
    /// The base link.
    pub base: String,
    /// The tip link.
    pub tip: String,
    /// Every joint from base to tip, fixed ones included, in order.
    pub path: Vec<UrdfJoint>,
    /// The turning joints' axis lines at the zero pose.
    pub axes: Vec<AxisLine>,
    /// The tip link's frame at the zero pose.
    pub tip_frame: Frame,
}

/// A link that could end a chain, with the number of turning joints from the base to it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TipCandidate {
    /// The link's name.
    pub link: String,
    /// Turning joints between the base and this link.
    pub joints: usize,
}

/// The checked tree: each link's parent joint and each link's child joints.
struct Tree<'a> {
    doc: &'a UrdfDocument,
    parent: HashMap<&'a str, &'a UrdfJoint>,
    children: HashMap<&'a str, Vec<&'a UrdfJoint>>,
    root: &'a str,
}

fn joint_at(j: &UrdfJoint) -> String {
    format!("joint '{}' (line {})", j.name, j.line)
}

impl<'a> Tree<'a> {
    fn new(doc: &'a UrdfDocument) -> Result<Self> {
        let mut links: HashMap<&str, ()> = HashMap::new();
        for l in &doc.links {
            if links.insert(l.as_str(), ()).is_some() {
                return Err(Error::invalid(format!("link '{l}'"), "is defined twice"));
            }
        }
        let mut names: HashMap<&str, &UrdfJoint> = HashMap::new();
        let mut parent: HashMap<&str, &UrdfJoint> = HashMap::new();
        let mut children: HashMap<&str, Vec<&UrdfJoint>> = HashMap::new();
        for j in &doc.joints {
            if let Some(first) = names.insert(j.name.as_str(), j) {
                return Err(Error::invalid(
                    joint_at(j),
                    format!("has the same name as the joint on line {}", first.line),
                ));
            }
            for link in [&j.parent, &j.child] {
                if !links.contains_key(link.as_str()) {
                    return Err(Error::invalid(
                        joint_at(j),
                        format!("names a missing link '{link}'"),
                    ));
                }
            }
            if j.parent == j.child {
                return Err(Error::invalid(
                    joint_at(j),
                    format!("connects link '{}' to itself (a cycle)", j.child),
                ));
            }
            if let Some(other) = parent.insert(j.child.as_str(), j) {
                return Err(Error::invalid(
                    format!("link '{}'", j.child),
                    format!(
                        "has two parents: {} and {} (a URDF is a tree)",
                        joint_at(other),
                        joint_at(j)
                    ),
                ));
            }
            children.entry(j.parent.as_str()).or_default().push(j);
        }
        let roots: Vec<&str> = doc
            .links
            .iter()
            .map(String::as_str)
            .filter(|l| !parent.contains_key(l))
            .collect();
        let root = match roots.as_slice() {
            [] if doc.links.is_empty() => {
                return Err(Error::invalid("<robot>", "has no links"));
            }
            [] => {
                return Err(Error::invalid(
                    "joints",
                    "form a cycle: every link has a parent, so there is no root link",
                ));
            }
            [root] => *root,
            many => {
                return Err(Error::invalid(
                    "links",
                    format!(
                        "the tree has {} roots ({}); a URDF has exactly one root link",
                        many.len(),
                        quoted(many.iter().copied())
                    ),
                ));
            }
        };
        let tree = Self {
            doc,
            parent,
            children,
            root,
        };
        let reached = tree.below(root).len();
        if reached < doc.links.len() {
            let unreached: Vec<&str> = doc
                .links
                .iter()
                .map(String::as_str)
                .filter(|l| !tree.is_below(l, root))
                .collect();
            return Err(Error::invalid(
                "joints",
                format!(
                    "form a cycle: links {} cannot be reached from the root '{root}'",
                    quoted(unreached.iter().copied())
                ),
            ));
        }
        Ok(tree)
    }

    /// Every link at or below `link`, depth first, with its count of turning joints from `link`.
    fn below(&self, link: &str) -> Vec<(&'a str, usize)> {
        let mut out = Vec::new();
        let Some(link) = self
            .doc
            .links
            .iter()
            .find(|l| *l == link)
            .map(String::as_str)
        else {
            return out;
        };
        let mut stack = vec![(link, 0)];
        while let Some((l, n)) = stack.pop() {
            out.push((l, n));
            if out.len() > self.doc.links.len() {
                break; // a cycle; reported by the caller
            }
            for j in self.children.get(l).into_iter().flatten().rev() {
                stack.push((j.child.as_str(), n + usize::from(j.kind.turns())));
            }
        }
        out
    }

    /// Whether `link` is `ancestor` or below it.
    fn is_below(&self, link: &str, ancestor: &str) -> bool {
        let mut at = link;
        for _ in 0..=self.doc.links.len() {
            if at == ancestor {
                return true;
            }
            match self.parent.get(at) {
                Some(j) => at = j.parent.as_str(),
                None => return false,
            }
        }
        false
    }

    /// Refuses `link` of the field `field` (`base`, `tip`) unless the document has it.
    fn check_link(&self, link: &str, field: &str) -> Result<()> {
        if self.doc.links.iter().any(|l| l == link) {
            Ok(())
        } else {
            Err(Error::field_words(
                Words::field(field).then(format!(" '{link}'")),
                Words::text(format!(
                    "no such link; links: {}",
                    quoted(self.doc.links.iter().map(String::as_str).take(40))
                )),
            ))
        }
    }

    /// The default tip below `base`: the end of the longest chain of turning joints.
    fn default_tip(&self, base: &str) -> Result<&'a str> {
        let all = self.below(base);
        let most = all.iter().map(|&(_, n)| n).max().unwrap_or(0);
        if most == 0 {
            return Err(Error::field_words(
                Words::field("base").then(format!(" '{base}'")),
                Words::text("has no revolute or continuous joint below it"),
            ));
        }
        // Group the deepest links by the last turning joint above them.
        let mut ends: Vec<&'a str> = Vec::new();
        for &(link, n) in &all {
            if n != most {
                continue;
            }
            let mut at = link;
            while let Some(j) = self.parent.get(at) {
                if j.kind.turns() {
                    break;
                }
                at = j.parent.as_str();
            }
            if !ends.contains(&at) {
                ends.push(at);
            }
        }
        let mut tips = Vec::new();
        for end in &ends {
            // Follow fixed joints while the way is unique.
            let mut at = *end;
            loop {
                let fixed: Vec<&UrdfJoint> = self
                    .children
                    .get(at)
                    .into_iter()
                    .flatten()
                    .copied()
                    .filter(|j| j.kind == JointType::Fixed)
                    .collect();
                match fixed.as_slice() {
                    [one] => at = one.child.as_str(),
                    [] => {
                        tips.push(at);
                        break;
                    }
                    many => {
                        tips.push(at);
                        tips.extend(many.iter().map(|j| j.child.as_str()));
                        break;
                    }
                }
            }
        }
        match tips.as_slice() {
            [one] => Ok(one),
            many => Err(Error::field_words(
                Words::text("tip link"),
                Words::text(format!(
                    "not unique: {} links end a chain of {most} turning joints or branch after \
                     it ({}); choose one with ",
                    many.len(),
                    quoted(many.iter().copied())
                ))
                .then_field("tip"),
            )),
        }
    }
}

fn quoted<'s>(names: impl Iterator<Item = &'s str>) -> String {
    names
        .map(|n| format!("'{n}'"))
        .collect::<Vec<_>>()
        .join(", ")
}

impl UrdfChain {
    /// Chooses and checks the chain of `doc`.
    pub fn new(doc: &UrdfDocument, choice: &ChainChoice) -> Result<Self> {
        let tree = Tree::new(doc)?;
        let base = match &choice.base {
            Some(b) => {
                tree.check_link(b, "base")?;
                b.as_str()
            }
            None => tree.root,
        };
        let tip = match &choice.tip {
            Some(t) => {
                tree.check_link(t, "tip")?;
                if !tree.is_below(t, base) {
                    return Err(Error::field_words(
                        Words::field("tip").then(format!(" '{t}'")),
                        Words::text(format!("is not below the base link '{base}'")),
                    ));
                }
                t.as_str()
            }
            None => tree.default_tip(base)?,
        };
        let mut path = Vec::new();
        let mut at = tip;
        while at != base {
            let Some(j) = tree.parent.get(at) else {
                break;
            };
            path.push((*j).clone());
            at = j.parent.as_str();
        }
        path.reverse();
        let mut axes = Vec::new();
        let mut frame = Frame::identity();
        for j in &path {
            match j.kind {
                JointType::Fixed => {}
                JointType::Revolute | JointType::Continuous if j.mimic => {
                    return Err(Error::field_words(
                        Words::text(joint_at(j)),
                        Words::text(
                            "is a mimic joint inside the chain; ftarm needs independent joints \
                             (a gripper's finger? end the chain before it: ",
                        )
                        .then_field("tip")
                        .then(format!(" '{}')", j.parent)),
                    ));
                }
                JointType::Revolute | JointType::Continuous => {}
                other => {
                    return Err(Error::field_words(
                        Words::text(joint_at(j)),
                        Words::text(format!(
                            "is {} inside the chain from '{base}' to '{tip}'; ftarm models \
                             chains of revolute joints (choose another chain with ",
                            other.name()
                        ))
                        .then_field("base")
                        .then("/")
                        .then_field("tip")
                        .then(")"),
                    ));
                }
            }
            frame = frame.compose(&j.origin);
            if j.kind.turns() {
                axes.push(AxisLine {
                    name: j.name.clone(),
                    point: frame.translation,
                    direction: frame.rotation * Vector3::from(j.axis),
                    limits: j.limits,
                });
            }
        }
        Ok(Self {
            base: base.to_owned(),
            tip: tip.to_owned(),
            path,
            axes,
            tip_frame: frame,
        })
    }
}

/// Every link below `base` (the root when `None`) reached through at least two turning joints,
/// most joints first: the tips a chain picker offers.
pub fn tip_candidates(doc: &UrdfDocument, base: Option<&str>) -> Result<Vec<TipCandidate>> {
    let tree = Tree::new(doc)?;
    let base = match base {
        Some(b) => {
            tree.check_link(b, "base")?;
            b
        }
        None => tree.root,
    };
    let mut out: Vec<TipCandidate> = tree
        .below(base)
        .into_iter()
        .filter(|&(_, n)| n >= 2)
        .map(|(link, joints)| TipCandidate {
            link: link.to_owned(),
            joints,
        })
        .collect();
    out.sort_by_key(|c| std::cmp::Reverse(c.joints));
    Ok(out)
}
