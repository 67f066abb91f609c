//! Robot panel: the presets in two groups (the paper's arms of Tables I–III and ten commercial
//! arms, each with its source), loading robot JSON or URDF (the Load… button or a file dropped
//! onto the window), the URDF chain picker, saving as JSON or URDF, and the DH table editor.

use egui::{RichText, Ui};

use crate::panels::chain_picker::{ChainPicker, PickerAction};
use crate::panels::dh_editor::DhDraft;
use crate::panels::robot_file::{self, Outcome};
use crate::state::file_io::{FileIo, Loaded, TextKind, file_name_as};
use crate::state::presets::preset_specs;
pub use crate::state::presets::{preset_key_of, preset_label};
use crate::style::palette;
use crate::style::shown_text::shown;
use ftarm::model::presets::{PRESETS, Preset, PresetGroup};
use ftarm::model::robot::Robot;
use ftarm::model::urdf::to_urdf;

/// Accessible name (and text) of the load button.
pub const LOAD: &str = "Load…";
/// Accessible name (and text) of the save-as-JSON button.
pub const SAVE_JSON: &str = "Save JSON…";
/// Accessible name (and text) of the save-as-URDF button.
pub const SAVE_URDF: &str = "Save as URDF…";
/// Accessible name (and text) of the button that reopens the chain picker.
pub const CHOOSE_CHAIN: &str = "Choose chain…";

/// The presets of `group`, in their order.
pub fn presets_of(group: PresetGroup) -> impl Iterator<Item = &'static Preset> {
    PRESETS.iter().filter(move |p| p.group == group)
}

/// The text of `robot` as a file of `kind` (what Save JSON… and Save as URDF… write) and its
/// suggested file name.
pub fn robot_file(robot: &Robot, kind: TextKind) -> (String, String) {
    let text = match kind {
        TextKind::Urdf => to_urdf(robot),
        _ => robot.spec().to_json(),
    };
    (file_name_as(robot.name(), kind), text)
}

/// State of the robot panel.
#[derive(Debug)]
pub struct RobotPanel {
    /// The DH editor's draft.
    pub draft: DhDraft,
    files: FileIo,
    status: Option<Result<String, String>>,
    button_rects: Option<[egui::Rect; 3]>,
    preset_rects: Vec<egui::Rect>,
    /// The URDF file of the robot shown (or being chosen from).
    picker: Option<Box<ChainPicker>>,
    picker_open: bool,
}

/// What the robot panel asks the app to do.
#[derive(Debug)]
pub enum RobotAction {
    /// Switch to this robot and go to its home configuration.
    Load(Robot),
    /// The DH editor changed the robot (keep θ when it still fits).
    Edit(Robot),
}

impl RobotPanel {
    /// A panel for `robot`.
    pub fn new(robot: &Robot) -> Self {
        Self {
            draft: DhDraft::from_spec(robot.spec()),
            files: FileIo::default(),
            status: None,
            button_rects: None,
            preset_rects: Vec::new(),
            picker: None,
            picker_open: false,
        }
    }

    /// Shows `robot` in the editor (after a preset switch or a load).
    pub fn sync(&mut self, robot: &Robot) {
        self.draft = DhDraft::from_spec(robot.spec());
    }

    /// The panel's file operations (tests deliver a loaded file through it).
    #[doc(hidden)]
    pub fn files_mut(&mut self) -> &mut FileIo {
        &mut self.files
    }

    /// Where the Load…, Save JSON… and Save as URDF… buttons were drawn last frame.
    pub fn button_rects(&self) -> Option<[egui::Rect; 3]> {
        self.button_rects
    }

    /// Screen rectangles of the preset buttons (for the browser soak test).
    pub fn preset_rects(&self) -> &[egui::Rect] {
        &self.preset_rects
    }

    /// The status line: what was loaded or saved, or why it failed.
    pub fn status(&self) -> Option<&Result<String, String>> {
        self.status.as_ref()
    }

    /// Sets the status line.
    pub fn set_status(&mut self, status: Result<String, String>) {
        self.status = Some(status);
    }

    /// The chain picker, while it is open.
    pub fn picker(&self) -> Option<&ChainPicker> {
        self.picker.as_deref().filter(|_| self.picker_open)
    }

    /// The chain picker, while it is open, mutably.
    pub fn picker_mut(&mut self) -> Option<&mut ChainPicker> {
        let open = self.picker_open;
        self.picker.as_deref_mut().filter(|_| open)
    }

    /// Hands the panel a file read elsewhere (a drop onto the window, a test): it is read on
    /// the next frame exactly like a file from the Load… button.
    pub fn offer(&mut self, loaded: Loaded) {
        self.files.push(loaded);
    }

    /// Reads a file dropped onto the window or the page (the page's bytes arrive later).
    pub fn offer_dropped(&mut self, ctx: &egui::Context, file: &egui::DroppedFileHandle) {
        self.files.push_dropped(ctx, file);
    }

    /// The file received since the last frame (Load…, a drop, a test's `offer`), parsed: the
    /// robot to switch to, if it is one. Called by the app's `logic`, before any ui, so that a
    /// file is read in the frame's state update and the panel only draws.
    pub fn receive_files(&mut self) -> Option<Robot> {
        let loaded = self.files.take_loaded()?;
        self.receive(loaded)
    }

    /// Reads a loaded file: a robot to switch to, a picker to open, or an error to show.
    fn receive(&mut self, loaded: Loaded) -> Option<Robot> {
        match robot_file::read(loaded) {
            Outcome::Robot {
                robot,
                status,
                picker,
            } => {
                self.status = Some(Ok(status));
                self.picker = picker;
                self.picker_open = false;
                Some(*robot)
            }
            Outcome::Pick { error, picker } => {
                self.status = Some(Err(format!("{error} — choose the chain below")));
                self.picker = Some(picker);
                self.picker_open = true;
                None
            }
            Outcome::Error(e) => {
                self.status = Some(Err(e));
                None
            }
        }
    }

    /// Draws the panel; returns the robot to switch to, if any.
    pub fn show(&mut self, ui: &mut Ui, robot: &Robot) -> Option<RobotAction> {
        let mut action = None;
        if let Some(r) = self.presets(ui, robot) {
            action = Some(RobotAction::Load(r));
        }
        self.file_buttons(ui, robot);
        ui.label(
            RichText::new(format!(
                "{} — {} joints, {} DH",
                shown(ui, robot.name()),
                robot.dof(),
                robot.convention().name()
            ))
            .small(),
        );
        if let Some(d) = &robot.spec().description {
            ui.label(
                RichText::new(format!("Source: {}", shown(ui, d)))
                    .small()
                    .weak(),
            );
        }
        match &self.status {
            Some(Ok(s)) => {
                ui.label(RichText::new(shown(ui, s)).small());
            }
            Some(Err(e)) => {
                ui.colored_label(palette::WORST, format!("Error: {}", shown(ui, e)));
            }
            None => {}
        }
        if self.picker_open
            && let Some(p) = self.picker.as_mut()
        {
            ui.group(|ui| match p.show(ui) {
                Some(PickerAction::Load(r)) => {
                    self.status = Some(Ok(robot_file::urdf_status(p.file(), &r)));
                    self.picker_open = false;
                    action = Some(RobotAction::Load(*r));
                }
                Some(PickerAction::Close) => self.picker_open = false,
                None => {}
            });
        }
        ui.separator();
        egui::CollapsingHeader::new("DH table")
            .default_open(true)
            .show(ui, |ui| {
                if robot.spec().base.is_some() {
                    ui.label(
                        RichText::new(
                            "The base frame (and the tool's orientation) are kept as loaded.",
                        )
                        .small()
                        .weak(),
                    );
                }
                if let Some(r) = self.draft.show(ui) {
                    action = Some(RobotAction::Edit(r));
                }
            });
        action
    }

    /// The preset buttons, grouped; returns the preset clicked.
    fn presets(&mut self, ui: &mut Ui, robot: &Robot) -> Option<Robot> {
        let current = preset_key_of(robot);
        let mut chosen = None;
        self.preset_rects.clear();
        for group in [PresetGroup::Paper, PresetGroup::Commercial] {
            ui.label(RichText::new(group.name()).strong())
                .on_hover_text(match group {
                    PresetGroup::Paper => {
                        "the arms of Ben-Gharbia, Maciejewski, Roberts (Tables I–III) and the planar 3R of the failure-tolerant workspace papers"
                    }
                    PresetGroup::Commercial => {
                        "commercial 7-joint arms from their published kinematics"
                    }
                });
            ui.horizontal_wrapped(|ui| {
                for p in presets_of(group) {
                    let source = preset_specs()
                        .iter()
                        .find(|(q, _)| q.key == p.key)
                        .and_then(|(_, s)| s.description.as_deref())
                        .map(|d| shown(ui, d))
                        .unwrap_or_default();
                    let resp = ui
                        .selectable_label(current == Some(p.key), preset_label(p.key))
                        .on_hover_text(source);
                    self.preset_rects.push(resp.rect);
                    if resp.clicked()
                        && let Some(r) = ftarm::model::presets::preset(p.key)
                    {
                        chosen = Some(r);
                    }
                }
            });
        }
        if chosen.is_some() {
            self.status = None;
            self.picker = None;
            self.picker_open = false;
        }
        chosen
    }

    /// Load…, Save JSON…, Save as URDF… and, for a URDF robot, Choose chain….
    fn file_buttons(&mut self, ui: &mut Ui, robot: &Robot) {
        ui.horizontal_wrapped(|ui| {
            let load = ui
                .button(LOAD)
                .on_hover_text("a robot JSON or a URDF file (or drop one onto the window)");
            if load.clicked() {
                self.files.open(ui.ctx());
            }
            let mut save = |ui: &mut Ui, label: &str, kind: TextKind| {
                let resp = ui.button(label);
                if resp.clicked() {
                    let (name, text) = robot_file(robot, kind);
                    if let Some(s) = self.files.save(kind, &name, &text) {
                        self.status = Some(s);
                    }
                }
                resp.rect
            };
            let json = save(ui, SAVE_JSON, TextKind::RobotJson);
            let urdf = save(ui, SAVE_URDF, TextKind::Urdf);
            self.button_rects = Some([load.rect, json, urdf]);
            if self.picker.is_some()
                && !self.picker_open
                && ui
                    .button(CHOOSE_CHAIN)
                    .on_hover_text("import another chain of the same URDF file")
                    .clicked()
            {
                self.picker_open = true;
            }
        });
    }
}
