//! Robot panel: the presets (PA-10 of Table I, the modified arm of Table II, the optimized
//! arm of Table III), loading and saving robot JSON, and the DH table editor.

use egui::{RichText, Ui};

use super::dh_editor::DhDraft;
use super::file_io::{FileIo, file_name};
use super::palette;
use ftarm::model::presets::PRESETS;
use ftarm::model::robot::Robot;

/// Display names of the presets, by key.
pub fn preset_label(key: &str) -> &'static str {
    match key {
        "pa10" => "PA-10 (Table I)",
        "modified" => "Modified (Table II)",
        "optimized" => "Optimized (Table III)",
        _ => "preset",
    }
}

/// The key of the preset whose spec equals `robot`'s, if any.
pub fn preset_key_of(robot: &Robot) -> Option<&'static str> {
    PRESETS.iter().find_map(|p| {
        ftarm::model::presets::preset(p.key)
            .filter(|r| r.spec() == robot.spec())
            .map(|_| p.key)
    })
}

/// State of the robot panel.
#[derive(Debug)]
pub struct RobotPanel {
    /// The DH editor's draft.
    pub draft: DhDraft,
    files: FileIo,
    status: Option<Result<String, String>>,
    button_rects: Option<[egui::Rect; 2]>,
    preset_rects: Vec<egui::Rect>,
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

    /// Where the load and save buttons were drawn last frame.
    pub fn button_rects(&self) -> Option<[egui::Rect; 2]> {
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

    /// Draws the panel; returns the robot to switch to, if any.
    pub fn show(&mut self, ui: &mut Ui, robot: &Robot) -> Option<RobotAction> {
        let mut action = None;
        if let Some(loaded) = self.files.take_loaded() {
            match loaded
                .text
                .map_err(|e| format!("{}: {e}", loaded.name))
                .and_then(|t| Robot::from_json(&t, &loaded.name).map_err(|e| e.to_string()))
            {
                Ok(r) => {
                    self.status = Some(Ok(format!("loaded {}", loaded.name)));
                    action = Some(RobotAction::Load(r));
                }
                Err(e) => self.status = Some(Err(e)),
            }
        }
        let current = preset_key_of(robot);
        self.preset_rects.clear();
        ui.horizontal_wrapped(|ui| {
            for p in PRESETS {
                let resp = ui.selectable_label(current == Some(p.key), preset_label(p.key));
                self.preset_rects.push(resp.rect);
                if resp.clicked()
                    && let Some(r) = ftarm::model::presets::preset(p.key)
                {
                    self.status = None;
                    action = Some(RobotAction::Load(r));
                }
            }
        });
        ui.horizontal(|ui| {
            let load = ui.button("Load JSON…");
            if load.clicked() {
                self.files.open(ui.ctx());
            }
            let save = ui.button("Save JSON…");
            if save.clicked()
                && let Some(s) = self
                    .files
                    .save(&file_name(robot.name()), &robot.spec().to_json())
            {
                self.status = Some(s);
            }
            self.button_rects = Some([load.rect, save.rect]);
        });
        ui.label(
            RichText::new(format!(
                "{} — {} joints, {} DH",
                robot.name(),
                robot.dof(),
                robot.convention().name()
            ))
            .small(),
        );
        match &self.status {
            Some(Ok(s)) => {
                ui.label(RichText::new(s).small());
            }
            Some(Err(e)) => {
                ui.colored_label(palette::WORST, format!("Error: {e}"));
            }
            None => {}
        }
        ui.separator();
        egui::CollapsingHeader::new("DH table")
            .default_open(true)
            .show(ui, |ui| {
                if let Some(r) = self.draft.show(ui) {
                    action = Some(RobotAction::Edit(r));
                }
            });
        action
    }
}
