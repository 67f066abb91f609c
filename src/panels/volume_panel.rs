//! The Analyses window's 3-D volume section: what the 3D view's volume shows — the
//! 3-D grid run from the window, filled coarse to fine as it runs, or a result file loaded
//! with *Load results…* (checked against the current robot and its length scale) — and the
//! exports: the grid as CSV and a PNG of the view.

use std::sync::Arc;

use egui::{RichText, Ui};
use ftarm::analysis::volume::VolumeResult;
use ftarm::analysis::workspace_cloud::WorkspaceCloud;
use ftarm::model::robot::Robot;
use ftarm::solvers::ik::end_frame;
use ftarm::study::result_file::ResultFile;

use crate::state::file_io::{FileIo, Loaded, RESULT_FILES, TextKind, save_text};
use crate::style::palette;
use crate::view3d::volume_view::{VolumeSource, VolumeView};

/// Accessible name of *Load results…*.
pub const LOAD: &str = "volume load results";
/// Accessible name of *Save PNG…*.
pub const PNG: &str = "volume save png";

/// The section's state.
#[derive(Debug)]
pub struct VolumePanel {
    /// What the 3D view draws.
    pub view: VolumeView,
    io: FileIo,
    message: Option<Result<String, String>>,
    png_requested: bool,
    /// Units done of the run last shown (a new snapshot replaces it).
    synced: Option<usize>,
    /// *Load results…* and *Save PNG…* on screen last frame.
    load_rect: Option<egui::Rect>,
    png_rect: Option<egui::Rect>,
    /// The robot (with its length scale) of what is shown.
    for_robot: Option<Robot>,
    /// The run's snapshots are no longer shown (the robot changed since it started).
    ignore_run: bool,
}

impl Default for VolumePanel {
    fn default() -> Self {
        Self {
            view: VolumeView::default(),
            io: FileIo::new(RESULT_FILES),
            message: None,
            png_requested: false,
            synced: None,
            load_rect: None,
            png_rect: None,
            for_robot: None,
            ignore_run: false,
        }
    }
}

/// The tool position at `design` on `robot`, m; `None` for a configuration of another length.
fn design_point(robot: &Robot, design: &[f64]) -> Option<[f64; 3]> {
    (design.len() == robot.dof()).then(|| end_frame(robot, design).translation.into())
}

impl VolumePanel {
    /// Whether a run's snapshot after `done` units is newer than what is shown.
    pub fn is_stale(&self, done: usize) -> bool {
        !self.ignore_run && self.synced != Some(done)
    }

    /// Shows a 3-D grid run's result so far (`done` units; a repeat of the last is ignored):
    /// the cells not yet computed with their coarser cells' shares, drawn faded.
    pub fn show_run(
        &mut self,
        result: &VolumeResult,
        done: usize,
        label: String,
        design: Option<[f64; 3]>,
        robot: &Robot,
    ) {
        if !self.is_stale(done) {
            return;
        }
        self.synced = Some(done);
        self.for_robot = Some(robot.clone());
        self.view.set_source(VolumeSource {
            cloud: Arc::new(WorkspaceCloud::from_volume_filled(result)),
            label,
            design_point: design,
        });
    }

    /// A new run starts: its snapshots replace what is shown.
    pub fn run_started(&mut self) {
        self.synced = None;
        self.message = None;
        self.ignore_run = false;
    }

    /// Loads a result file for `robot`: shown when it is for this robot and length scale,
    /// else refused with a message naming the difference.
    pub fn load(&mut self, loaded: Loaded, robot: &Robot) {
        let parsed = loaded
            .text
            .map_err(|e| format!("cannot read {}: {e}", loaded.name))
            .and_then(|text| ResultFile::parse(&loaded.name, &text).map_err(|e| e.to_string()))
            .and_then(|file| {
                file.check_robot(robot)
                    .map_err(|e| format!("{} not loaded: {e}", loaded.name))?;
                Ok(file)
            });
        match parsed {
            Ok(file) => {
                let cloud = file.cloud();
                let design = file
                    .id
                    .design
                    .as_deref()
                    .and_then(|d| design_point(robot, d));
                let label = format!(
                    "{} ({} result, {} points)",
                    loaded.name,
                    file.body.study(),
                    cloud.points.len()
                );
                self.message = Some(Ok(format!("loaded {label}")));
                self.synced = None;
                self.ignore_run = true;
                self.for_robot = Some(robot.clone());
                self.view.set_source(VolumeSource {
                    cloud: Arc::new(cloud),
                    label,
                    design_point: design,
                });
            }
            Err(e) => self.message = Some(Err(e)),
        }
    }

    /// Polls the file picker, and clears what is shown once the robot (or its length scale)
    /// is no longer the one it was computed for (every frame).
    pub fn poll(&mut self, robot: &Robot) {
        if let Some(old) = self.for_robot.as_ref().filter(|r| *r != robot) {
            self.message = Some(Ok(format!(
                "the volume of '{}' was cleared: the robot or its length scale changed",
                old.name()
            )));
            self.view.clear();
            self.for_robot = None;
            self.ignore_run = true;
        }
        if let Some(loaded) = self.io.take_loaded() {
            self.load(loaded, robot);
        }
    }

    /// Hands `loaded` to the next [`Self::poll`] as if the picker had opened it (tests).
    #[doc(hidden)]
    pub fn deliver(&mut self, loaded: Loaded) {
        self.io.push(loaded);
    }

    /// *Load results…* and *Save PNG…* (while something is shown) on screen, when the
    /// section was shown last frame (and forgets them).
    pub fn take_rects(&mut self) -> (Option<egui::Rect>, Option<egui::Rect>) {
        (self.load_rect.take(), self.png_rect.take())
    }

    /// Whether *Save PNG…* was pressed since the last call.
    pub fn take_png_request(&mut self) -> bool {
        std::mem::take(&mut self.png_requested)
    }

    /// Reports the result of saving the picture.
    pub fn png_saved(&mut self, result: Option<Result<String, String>>) {
        if result.is_some() {
            self.message = result;
        }
    }

    /// The section: sources, display controls and exports.
    pub fn show(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            let load = ui
                .button("Load results…")
                .on_hover_text(
                    "a result file of ftarm volume, slice or workspace (--result FILE.json or \
                     --csv), or of ftarm merge; it must be for this robot and length scale",
                )
                .accessible_name(LOAD);
            self.load_rect = Some(load.rect);
            if load.clicked() {
                self.io.open(ui.ctx());
            }
            let has = self.view.source().is_some();
            if ui
                .add_enabled(has, egui::Button::new("Export grid CSV…"))
                .on_hover_text("every point shown: position and its three shares, %")
                .clicked()
                && let Some(csv) = self.view.to_csv()
            {
                self.message = save_text(TextKind::Csv, "volume.csv", &csv);
            }
            let png = ui
                .add_enabled(has, egui::Button::new("Save PNG…"))
                .on_hover_text("a picture of the 3D view as it is drawn")
                .accessible_name(PNG);
            self.png_rect = has.then_some(png.rect);
            if png.clicked() {
                self.png_requested = true;
            }
            if has && ui.button("Clear").clicked() {
                self.view.clear();
                self.for_robot = None;
                self.ignore_run = true;
            }
        });
        match &self.message {
            Some(Ok(m)) => {
                ui.label(RichText::new(crate::style::shown_text::shown(ui, m)).small());
            }
            Some(Err(e)) => {
                ui.colored_label(palette::WORST, crate::style::shown_text::shown(ui, e));
            }
            None => {}
        }
        self.view.controls(ui);
    }

    /// The section for the status, with the boxes the 3D view drew last frame.
    pub fn status(
        &self,
        cells_drawn: usize,
    ) -> Option<crate::diagnostics::web_status::VolumeStatus> {
        let message = self.message.as_ref().map(|m| match m {
            Ok(t) | Err(t) => t.clone(),
        });
        let v = &self.view;
        let Some(source) = v.source() else {
            // A refusal with nothing shown still reaches the status.
            return message.map(|m| crate::diagnostics::web_status::VolumeStatus {
                source: String::new(),
                kind: String::new(),
                points: 0,
                estimated: 0,
                drawn: 0,
                cells_drawn: 0,
                quantity: v.quantity.label().to_owned(),
                threshold_pct: v.threshold_pct,
                clip: None,
                message: Some(m),
            });
        };
        let (drawn, points) = v.counts();
        Some(crate::diagnostics::web_status::VolumeStatus {
            source: source.label.clone(),
            kind: match source.cloud.source {
                ftarm::analysis::workspace_cloud::CloudSource::Samples => "samples",
                ftarm::analysis::workspace_cloud::CloudSource::Slice => "slice",
                ftarm::analysis::workspace_cloud::CloudSource::Volume => "volume",
            }
            .to_owned(),
            points,
            estimated: v.estimated(),
            drawn,
            cells_drawn,
            quantity: v.quantity.label().to_owned(),
            threshold_pct: v.threshold_pct,
            clip: v.clip.enabled.then(|| {
                (
                    ["x", "y", "z"][v.clip.axis.min(2)].to_owned(),
                    v.clip.offset,
                )
            }),
            message,
        })
    }

    /// The last message (loaded, refused, saved), for tests and the status.
    pub fn message(&self) -> Option<&Result<String, String>> {
        self.message.as_ref()
    }
}
