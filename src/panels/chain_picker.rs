//! The URDF chain picker: a URDF tree holds many serial chains (two arms, fingers, two flange
//! children); this lists the base links (every link with at least two revolute joints below
//! it, the root first) and, for the chosen base, the tip candidates of the core's
//! [`tip_candidates`] (most joints first), and imports the chosen chain.

use std::collections::HashMap;

use egui::{RichText, Ui};

use ftarm::model::robot::Robot;
use ftarm::model::urdf::{
    ChainChoice, TipCandidate, UrdfChain, UrdfDocument, robot_from_urdf, tip_candidates,
};

use crate::style::palette;
use crate::style::shown_text::shown;

/// Accessible name of the picker's load button.
pub const LOAD: &str = "Load chain";
/// Accessible name of the picker's close button.
pub const CLOSE: &str = "Close chain picker";
/// Accessible name of the base link selector.
pub const BASE: &str = "URDF base link";

/// The label of a tip candidate in the list.
pub fn tip_label(c: &TipCandidate) -> String {
    format!("{} ({} joints)", c.link, c.joints)
}

/// A URDF file's chains and the one being chosen.
#[derive(Debug, Clone)]
pub struct ChainPicker {
    file: String,
    text: String,
    doc: UrdfDocument,
    bases: Vec<String>,
    base: String,
    tips: Vec<TipCandidate>,
    tip: Option<String>,
    error: Option<String>,
}

/// What the user did in the picker this frame.
#[derive(Debug)]
pub enum PickerAction {
    /// Load this robot (the chosen chain).
    Load(Box<Robot>),
    /// Close the picker.
    Close,
}

/// Every link with at least two turning joints on some path below it, in depth-first order
/// from the root (which comes first). `doc` must be a checked tree (one root, one parent per
/// link, no cycle).
fn base_links(doc: &UrdfDocument) -> Vec<String> {
    let mut children: HashMap<&str, Vec<(&str, bool)>> = HashMap::new();
    let mut has_parent: HashMap<&str, ()> = HashMap::new();
    for j in &doc.joints {
        children
            .entry(j.parent.as_str())
            .or_default()
            .push((j.child.as_str(), j.kind.turns()));
        has_parent.insert(j.child.as_str(), ());
    }
    let Some(root) = doc
        .links
        .iter()
        .map(String::as_str)
        .find(|l| !has_parent.contains_key(l))
    else {
        return Vec::new();
    };
    // Depth-first preorder without recursion (a chain can be long).
    let mut order = Vec::with_capacity(doc.links.len());
    let mut stack = vec![root];
    while let Some(l) = stack.pop() {
        order.push(l);
        if let Some(c) = children.get(l) {
            stack.extend(c.iter().rev().map(|&(c, _)| c));
        }
    }
    // Most turning joints on a path below each link, children before parents.
    let mut most: HashMap<&str, usize> = HashMap::with_capacity(order.len());
    for &l in order.iter().rev() {
        let m = children.get(l).map_or(0, |c| {
            c.iter()
                .map(|&(c, turns)| most.get(c).copied().unwrap_or(0) + usize::from(turns))
                .max()
                .unwrap_or(0)
        });
        most.insert(l, m);
    }
    order
        .into_iter()
        .filter(|l| most.get(l).copied().unwrap_or(0) >= 2)
        .map(str::to_owned)
        .collect()
}

impl ChainPicker {
    /// A picker over the chains of `doc`, parsed from `text` of file `file`; starts at the
    /// root link with the deepest tip selected.
    pub fn new(file: String, text: String, doc: &UrdfDocument) -> Self {
        let bases = base_links(doc);
        let base = bases.first().cloned().unwrap_or_default();
        let mut picker = Self {
            file,
            text,
            doc: doc.clone(),
            bases,
            base: String::new(),
            tips: Vec::new(),
            tip: None,
            error: None,
        };
        picker.set_base(&base);
        picker
    }

    /// Whether the file has no chain of at least two revolute joints.
    pub fn is_empty(&self) -> bool {
        self.bases.is_empty()
    }

    /// The file's name.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// The base links offered, the root first.
    pub fn bases(&self) -> &[String] {
        &self.bases
    }

    /// The chosen base link.
    pub fn base(&self) -> &str {
        &self.base
    }

    /// The tips offered for the chosen base, most joints first.
    pub fn tips(&self) -> &[TipCandidate] {
        &self.tips
    }

    /// The chosen tip link, if any.
    pub fn tip(&self) -> Option<&str> {
        self.tip.as_deref()
    }

    /// Why the last chain did not load, if it did not.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Shows `error` (why the default chain failed) until the next load.
    pub fn set_error(&mut self, error: String) {
        self.error = Some(error);
    }

    /// Chooses the base link (one of [`Self::bases`]); the tip becomes the core's default tip
    /// for it (the end of the longest chain, through fixed joints while the way is unique)
    /// when there is one, else unset.
    pub fn set_base(&mut self, base: &str) {
        base.clone_into(&mut self.base);
        self.tips = tip_candidates(&self.doc, Some(base)).unwrap_or_default();
        let default = ChainChoice {
            base: Some(base.to_owned()),
            tip: None,
        };
        self.tip = UrdfChain::new(&self.doc, &default).ok().map(|c| c.tip);
        self.error = None;
    }

    /// Chooses the tip link.
    pub fn set_tip(&mut self, tip: &str) {
        self.tip = Some(tip.to_owned());
        self.error = None;
    }

    /// The chain chosen, as `--base` / `--tip` would name it.
    pub fn choice(&self) -> ChainChoice {
        ChainChoice {
            base: Some(self.base.clone()),
            tip: self.tip.clone(),
        }
    }

    /// Imports the chosen chain; an error is kept to be shown.
    pub fn load(&mut self) -> Result<Robot, String> {
        let result =
            robot_from_urdf(&self.text, &self.file, &self.choice()).map_err(|e| e.to_string());
        self.error = result.as_ref().err().cloned();
        result
    }

    /// Draws the picker; returns what the user asked for.
    pub fn show(&mut self, ui: &mut Ui) -> Option<PickerAction> {
        let mut action = None;
        ui.label(RichText::new(format!("Chain of {}", shown(ui, &self.file))).strong());
        ui.horizontal(|ui| {
            ui.label("base link");
            let mut chosen = None;
            egui::ComboBox::from_id_salt("urdf_base")
                .selected_text(shown(ui, &self.base))
                .width(220.0)
                .show_ui(ui, |ui| {
                    for b in &self.bases {
                        if ui.selectable_label(*b == self.base, shown(ui, b)).clicked() {
                            chosen = Some(b.clone());
                        }
                    }
                })
                .response
                .accessible_name(BASE);
            if let Some(b) = chosen {
                self.set_base(&b);
            }
        });
        ui.label("tip link (revolute joints from the base):");
        let mut chosen = None;
        egui::ScrollArea::vertical()
            .id_salt("urdf_tips")
            .max_height(170.0)
            .show(ui, |ui| {
                for c in &self.tips {
                    let on = self.tip.as_deref() == Some(c.link.as_str());
                    if ui.selectable_label(on, shown(ui, &tip_label(c))).clicked() {
                        chosen = Some(c.link.clone());
                    }
                }
            });
        if let Some(t) = chosen {
            self.set_tip(&t);
        }
        ui.horizontal(|ui| {
            let load = ui.add_enabled(self.tip.is_some(), egui::Button::new(LOAD));
            if load.clicked()
                && let Ok(robot) = self.load()
            {
                action = Some(PickerAction::Load(Box::new(robot)));
            }
            if ui.button("Close").accessible_name(CLOSE).clicked() {
                action = Some(PickerAction::Close);
            }
        });
        if let Some(e) = &self.error {
            ui.colored_label(palette::WORST, format!("Error: {}", shown(ui, e)));
        }
        action
    }
}
