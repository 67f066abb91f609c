//! DH table editor: the robot's rows (α, a, d, θ offset, limits) as text fields, the
//! convention switch and the tool offset, validated as you type. A draft that does not parse
//! or does not validate shows its errors inline and leaves the last valid robot in place.

use egui::{Grid, RichText, TextEdit, Ui};

use crate::style::palette;
use ftarm::model::dh::Convention;
use ftarm::model::robot::{MAX_JOINTS, MIN_JOINTS, Robot};
use ftarm::model::spec::{JointSpec, RobotSpec, ToolSpec};

/// Column names of a DH row, as shown and as used in accessible names.
pub const COLUMNS: [&str; 6] = ["α°", "a", "d", "θ offset°", "min°", "max°"];

/// Accessible name of the cell in `row` (0-based) and `col` (index into [`COLUMNS`]).
pub fn cell_name(row: usize, col: usize) -> String {
    format!("joint {} {}", row + 1, COLUMNS[col])
}

/// The editable text of a robot.
#[derive(Debug, Clone, PartialEq)]
pub struct DhDraft {
    name: String,
    description: Option<String>,
    convention: Convention,
    rows: Vec<[String; 6]>,
    tool: [String; 3],
    home_deg: Option<Vec<f64>>,
    /// `(row, col, message)` of each field that does not parse.
    field_errors: Vec<(usize, usize, String)>,
    /// Why the parsed draft is not a valid robot.
    robot_error: Option<String>,
    /// The spec the draft was last loaded from or applied as.
    source: RobotSpec,
}

fn num(x: f64) -> String {
    format!("{x}")
}

fn parse_field(text: &str, what: &str) -> Result<f64, String> {
    let t = text.trim();
    if t.is_empty() {
        return Err(format!("{what}: empty"));
    }
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("{what}: must be finite")),
        Err(_) => Err(format!("{what}: '{t}' is not a number")),
    }
}

impl DhDraft {
    /// A draft showing `spec`.
    pub fn from_spec(spec: &RobotSpec) -> Self {
        let rows = spec
            .joints
            .iter()
            .map(|j| {
                let (lo, hi) = match j.limits_deg {
                    Some([lo, hi]) => (num(lo), num(hi)),
                    None => (String::new(), String::new()),
                };
                [
                    num(j.alpha_deg),
                    num(j.a),
                    num(j.d),
                    num(j.theta_offset_deg),
                    lo,
                    hi,
                ]
            })
            .collect();
        let tool = spec.tool.map_or([0.0; 3], |t| t.position);
        Self {
            name: spec.name.clone(),
            description: spec.description.clone(),
            convention: spec.convention,
            rows,
            tool: tool.map(num),
            home_deg: spec.home_deg.clone(),
            field_errors: Vec::new(),
            robot_error: None,
            source: spec.clone(),
        }
    }

    /// The spec this draft came from (the last valid robot it knows about).
    pub fn source(&self) -> &RobotSpec {
        &self.source
    }

    /// Whether the draft has errors.
    pub fn has_errors(&self) -> bool {
        !self.field_errors.is_empty() || self.robot_error.is_some()
    }

    /// All error messages, one a line.
    pub fn errors(&self) -> Vec<String> {
        let mut out: Vec<String> = self
            .field_errors
            .iter()
            .map(|(_, _, m)| m.clone())
            .collect();
        out.extend(self.robot_error.clone());
        out
    }

    /// Parses the draft into a spec, recording field errors.
    fn parse(&mut self) -> Option<RobotSpec> {
        self.field_errors.clear();
        let mut joints = Vec::with_capacity(self.rows.len());
        for (r, row) in self.rows.iter().enumerate() {
            let mut vals = [0.0; 4];
            for (c, v) in vals.iter_mut().enumerate() {
                match parse_field(&row[c], &cell_name(r, c)) {
                    Ok(x) => *v = x,
                    Err(e) => self.field_errors.push((r, c, e)),
                }
            }
            let limits = match (row[4].trim().is_empty(), row[5].trim().is_empty()) {
                (true, true) => None,
                _ => {
                    let lo = parse_field(&row[4], &cell_name(r, 4));
                    let hi = parse_field(&row[5], &cell_name(r, 5));
                    match (lo, hi) {
                        (Ok(lo), Ok(hi)) => Some([lo, hi]),
                        (lo, hi) => {
                            for (c, res) in [(4, lo), (5, hi)] {
                                if let Err(e) = res {
                                    self.field_errors.push((r, c, e));
                                }
                            }
                            None
                        }
                    }
                }
            };
            joints.push(JointSpec {
                // Names and the base and tool orientation are not edited here: they stay
                // as loaded (by row, for the names).
                name: self.source.joints.get(r).and_then(|j| j.name.clone()),
                alpha_deg: vals[0],
                a: vals[1],
                d: vals[2],
                theta_offset_deg: vals[3],
                limits_deg: limits,
            });
        }
        let mut tool = [0.0; 3];
        for (k, t) in tool.iter_mut().enumerate() {
            match parse_field(&self.tool[k], &format!("tool {}", ["x", "y", "z"][k])) {
                Ok(x) => *t = x,
                Err(e) => self.field_errors.push((usize::MAX, k, e)),
            }
        }
        if !self.field_errors.is_empty() {
            return None;
        }
        let home_deg = self.home_deg.clone().filter(|h| h.len() == joints.len());
        Some(RobotSpec {
            name: self.name.clone(),
            description: self.description.clone(),
            convention: self.convention,
            joints,
            base: self.source.base,
            tool: match self.source.tool {
                Some(t) => Some(ToolSpec {
                    position: tool,
                    ..t
                }),
                None => (tool != [0.0; 3]).then_some(ToolSpec::at(tool)),
            },
            home_deg,
            length_scale: self.source.length_scale,
        })
    }

    /// Re-validates the draft; returns the new robot when it is valid and differs from the
    /// last one.
    pub fn revalidate(&mut self) -> Option<Robot> {
        let spec = self.parse()?;
        match Robot::new(spec.clone()) {
            Ok(robot) => {
                self.robot_error = None;
                if spec == self.source {
                    None
                } else {
                    self.source = spec;
                    Some(robot)
                }
            }
            Err(e) => {
                self.robot_error = Some(e.to_string());
                None
            }
        }
    }

    /// Sets one cell's text (for tests and programmatic edits) and re-validates.
    pub fn set_cell(&mut self, row: usize, col: usize, text: &str) -> Option<Robot> {
        if let Some(cell) = self.rows.get_mut(row).and_then(|r| r.get_mut(col)) {
            text.clone_into(cell);
        }
        self.revalidate()
    }

    fn has_field_error(&self, row: usize, col: usize) -> bool {
        self.field_errors
            .iter()
            .any(|&(r, c, _)| r == row && c == col)
    }

    /// Draws the editor; returns a new valid robot when an edit produced one.
    pub fn show(&mut self, ui: &mut Ui) -> Option<Robot> {
        let mut changed = false;
        ui.horizontal(|ui| {
            ui.label("name");
            changed |= ui
                .add(TextEdit::singleline(&mut self.name).desired_width(180.0))
                .accessible_name("robot name")
                .changed();
        });
        ui.horizontal(|ui| {
            ui.label("convention");
            for c in [Convention::Standard, Convention::Modified] {
                changed |= ui.radio_value(&mut self.convention, c, c.name()).changed();
            }
        });
        let mut remove = None;
        Grid::new("dh_grid")
            .striped(true)
            .num_columns(8)
            .show(ui, |ui| {
                ui.label("joint");
                for c in COLUMNS {
                    ui.label(RichText::new(c).strong());
                }
                ui.label("");
                ui.end_row();
                for r in 0..self.rows.len() {
                    ui.label(format!("{}", r + 1));
                    for c in 0..6 {
                        let bad = self.has_field_error(r, c);
                        let mut edit =
                            TextEdit::singleline(&mut self.rows[r][c]).desired_width(52.0);
                        if c >= 4 {
                            edit = edit.hint_text("–");
                        }
                        if bad {
                            edit = edit.text_color(palette::WORST);
                        }
                        let resp = ui.add(edit).accessible_name(cell_name(r, c));
                        changed |= resp.changed();
                    }
                    if self.rows.len() > MIN_JOINTS
                        && ui
                            .small_button("remove")
                            .on_hover_text("remove this joint")
                            .accessible_name(format!("remove joint {}", r + 1))
                            .clicked()
                    {
                        remove = Some(r);
                    }
                    ui.end_row();
                }
            });
        if let Some(r) = remove {
            self.rows.remove(r);
            changed = true;
        }
        ui.horizontal(|ui| {
            if self.rows.len() < MAX_JOINTS && ui.button("+ joint").clicked() {
                self.rows
                    .push(["0", "0", "0", "0", "", ""].map(str::to_owned));
                changed = true;
            }
            ui.label("tool");
            for k in 0..3 {
                let bad = self.has_field_error(usize::MAX, k);
                let mut edit = TextEdit::singleline(&mut self.tool[k]).desired_width(44.0);
                if bad {
                    edit = edit.text_color(palette::WORST);
                }
                changed |= ui
                    .add(edit)
                    .accessible_name(format!("tool {}", ["x", "y", "z"][k]))
                    .changed();
            }
        });
        let applied = if changed { self.revalidate() } else { None };
        for e in self.errors() {
            ui.colored_label(palette::WORST, format!("Error: {e}"));
        }
        if self.has_errors() {
            ui.label(
                RichText::new("The arm shown is the last valid robot.")
                    .italics()
                    .small(),
            );
        }
        applied
    }
}
