//! The Analyses window: the paper's §III–IV analyses on the current robot, with the current
//! configuration as the design configuration — trajectories (Figs. 4, 7), workspace slices
//! (Figs. 5, 6, 8), the workspace as a 3-D grid drawn in the 3D view
//! ([`crate::panels::volume_panel`]) and the σave table (§III). Runs are seeded, never block the UI (see
//! [`crate::runs::analysis_runner`]), show a progress bar and can be cancelled; results refine as
//! they run and export as CSV. Quick mode picks sample counts that give a rough answer within
//! seconds in the browser.

use egui::{DragValue, ProgressBar, RichText, Ui};

use crate::panels::analysis_views;
use crate::panels::volume_panel::VolumePanel;
use crate::runs::analysis_runner::{AnyJob, Outcome, RunState, Runner, Spec};
use crate::state::file_io::{TextKind, save_text};
use crate::state::model::ArmModel;
use crate::style::palette;
use ftarm::analysis::design_search::SigmaAveConfig;
use ftarm::analysis::slice::{Plane, SliceConfig, SliceQuantity};
use ftarm::analysis::trajectory::{Mode, TrajectoryConfig};
use ftarm::analysis::volume::VolumeConfig;

/// Accessible name of the top bar's button that opens the window.
pub const OPEN: &str = "analyses";
/// Accessible name of the run button.
pub const START: &str = "analysis start";
/// Accessible name of the cancel button.
pub const CANCEL: &str = "analysis cancel";
/// Accessible name of the CSV export button.
pub const EXPORT: &str = "analysis export";
pub use crate::runs::analysis_runner::{FRAME_BUDGET_MS, MAX_FRAME_BUDGET_MS};

/// Which analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Figs. 4 and 7.
    Trajectory,
    /// Figs. 5, 6 and 8.
    Slice,
    /// Figs. 5, 6 and 8 in 3-D.
    Volume,
    /// §III step 1.
    SigmaAve,
}

impl Kind {
    /// Every kind.
    pub const ALL: [Self; 4] = [Self::Trajectory, Self::Slice, Self::Volume, Self::SigmaAve];

    /// Tab label.
    pub fn label(self) -> &'static str {
        match self {
            Self::Trajectory => "Trajectory (Figs. 4, 7)",
            Self::Slice => "Workspace slice (Figs. 5, 6, 8)",
            Self::Volume => "3-D volume",
            Self::SigmaAve => "σave table (§III)",
        }
    }

    /// Short name for the status element.
    pub fn name(self) -> &'static str {
        match self {
            Self::Trajectory => "trajectory",
            Self::Slice => "slice",
            Self::Volume => "volume",
            Self::SigmaAve => "sigma_ave",
        }
    }
}

/// Which modes a slice runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum SliceModes {
    Global,
    Local,
    Both,
}

/// What the last run was for.
#[derive(Debug)]
struct Run {
    kind: Kind,
    runner: Runner,
    label: String,
    /// The tool position at the design configuration, m.
    design_point: [f64; 3],
    /// The robot it runs on.
    robot: ftarm::model::robot::Robot,
}

/// Screen rectangles for the browser tests.
#[derive(Debug, Clone, Copy, Default)]
pub struct PanelRects {
    /// The run button (when the window is open).
    pub start: Option<egui::Rect>,
    /// The cancel button (while a run is going).
    pub cancel: Option<egui::Rect>,
    /// The 3-D volume tab (when the window is open).
    pub volume_tab: Option<egui::Rect>,
}

/// The window's state.
#[derive(Debug)]
pub struct AnalysisPanel {
    /// Whether the window is shown.
    pub open: bool,
    kind: Kind,
    quick: bool,
    trajectory: TrajectoryConfig,
    slice: SliceConfig,
    slice_modes: SliceModes,
    volume_config: VolumeConfig,
    /// The 3-D volume section and what the 3D view draws of it.
    pub volume: VolumePanel,
    quantity: SliceQuantity,
    sigma_configs: usize,
    seed: u64,
    threaded: bool,
    run: Option<Run>,
    /// Runs started so far (a rerun that ends like the last one still counts).
    runs: u64,
    error: Option<String>,
    export: Option<Result<String, String>>,
    rects: PanelRects,
}

impl Default for AnalysisPanel {
    fn default() -> Self {
        let mut p = Self {
            open: false,
            kind: Kind::Trajectory,
            quick: true,
            trajectory: TrajectoryConfig::default(),
            slice: SliceConfig::default(),
            slice_modes: SliceModes::Both,
            volume_config: VolumeConfig::default(),
            volume: VolumePanel::default(),
            quantity: SliceQuantity::FaultTolerantGlobal,
            sigma_configs: 0,
            seed: 1,
            threaded: cfg!(not(target_arch = "wasm32")),
            run: None,
            runs: 0,
            error: None,
            export: None,
            rects: PanelRects::default(),
        };
        p.set_quick(true);
        p
    }
}

impl AnalysisPanel {
    /// Sets quick mode: coarse sample counts (a rough answer within seconds in the browser)
    /// or the paper's (CLI defaults).
    pub fn set_quick(&mut self, quick: bool) {
        self.quick = quick;
        let t = TrajectoryConfig::default();
        let s = SliceConfig::default();
        if quick {
            self.trajectory.step = 0.25;
            self.trajectory.starts = 6;
            self.slice.resolution = 16;
            self.slice.orientations = 4;
            self.slice.ik_starts = 3;
            self.volume_config.resolution = 8;
            self.volume_config.orientations = 2;
            self.volume_config.ik_starts = 3;
            self.sigma_configs = 2048;
        } else {
            self.trajectory.step = t.step;
            self.trajectory.starts = t.starts;
            self.slice.resolution = 32;
            self.slice.orientations = s.orientations;
            self.slice.ik_starts = s.ik_starts;
            let v = VolumeConfig::default();
            self.volume_config.resolution = v.resolution;
            self.volume_config.orientations = v.orientations;
            self.volume_config.ik_starts = v.ik_starts;
            self.sigma_configs = 20_000;
        }
    }

    /// The 3-D volume's configuration (tests).
    pub fn volume_config_mut(&mut self) -> &mut VolumeConfig {
        &mut self.volume_config
    }

    /// Runs time-sliced on the UI thread even natively (tests).
    pub fn set_threaded(&mut self, threaded: bool) {
        self.threaded = threaded;
    }

    /// The selected analysis.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// Selects an analysis.
    pub fn set_kind(&mut self, kind: Kind) {
        self.kind = kind;
    }

    /// The slice parameters, mutably.
    pub fn slice_config_mut(&mut self) -> &mut SliceConfig {
        &mut self.slice
    }

    /// The trajectory parameters, mutably.
    pub fn trajectory_config_mut(&mut self) -> &mut TrajectoryConfig {
        &mut self.trajectory
    }

    /// The state of the last run, if any.
    pub fn state(&self) -> Option<RunState> {
        self.run.as_ref().map(|r| r.runner.state())
    }

    /// Runs started so far.
    pub fn runs(&self) -> u64 {
        self.runs
    }

    /// Units done and in all of the last run.
    pub fn progress(&self) -> (usize, usize) {
        self.run.as_ref().map_or((0, 0), |r| r.runner.progress())
    }

    /// The last run's (partial) result.
    pub fn outcome(&self) -> Option<Outcome> {
        self.run.as_ref().and_then(|r| r.runner.outcome())
    }

    /// The error of the last start, if it failed.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// What stopped the last run, if it failed while running (a panic in a unit, no thread).
    pub fn failure(&self) -> Option<String> {
        self.run.as_ref().and_then(|r| r.runner.failure())
    }

    /// Starts `job` as the current run (replacing and stopping the one in progress), as
    /// [`Self::start`] does with the selected analysis; for tests.
    #[doc(hidden)]
    pub fn start_job(&mut self, job: AnyJob, ctx: &egui::Context) {
        self.run = None;
        self.export = None;
        self.error = None;
        self.runs += 1;
        self.run = Some(Run {
            kind: self.kind,
            runner: Runner::start(job, self.threaded, ctx),
            label: "a test job".to_owned(),
            design_point: [0.0; 3],
            robot: ftarm::model::presets::preset("optimized").expect("a preset"),
        });
    }

    /// Where the buttons were drawn last frame (none while the window is closed).
    pub fn rects(&self) -> PanelRects {
        // `show` runs (and refreshes them) only while the window is open.
        if self.open {
            self.rects
        } else {
            PanelRects::default()
        }
    }

    /// The kind of the last run.
    pub fn run_kind(&self) -> Option<Kind> {
        self.run.as_ref().map(|r| r.kind)
    }

    fn spec(&self) -> Spec {
        match self.kind {
            Kind::Trajectory => Spec::Trajectory(TrajectoryConfig {
                seed: self.seed,
                ..self.trajectory.clone()
            }),
            Kind::Slice => Spec::Slice(SliceConfig {
                seed: self.seed,
                global: self.slice_modes != SliceModes::Local,
                local: self.slice_modes != SliceModes::Global,
                ..self.slice.clone()
            }),
            Kind::Volume => Spec::Volume(VolumeConfig {
                seed: self.seed,
                global: self.slice_modes != SliceModes::Local,
                local: self.slice_modes != SliceModes::Global,
                ..self.volume_config.clone()
            }),
            Kind::SigmaAve => Spec::SigmaAve(SigmaAveConfig {
                configs: self.sigma_configs,
                seed: self.seed,
                ..SigmaAveConfig::default()
            }),
        }
    }

    /// Starts the selected analysis on `model`'s robot from its current configuration;
    /// a run in progress is cancelled first.
    pub fn start(&mut self, model: &ArmModel, ctx: &egui::Context) {
        self.run = None;
        self.export = None;
        match AnyJob::new(&self.spec(), model.robot(), model.theta()) {
            Ok(job) => {
                self.error = None;
                let deg: Vec<String> = model
                    .theta_deg()
                    .iter()
                    .map(|d| format!("{d:.0}"))
                    .collect();
                if self.kind == Kind::Volume {
                    self.volume.run_started();
                }
                self.runs += 1;
                self.run = Some(Run {
                    design_point: model.kinematics().end_effector.translation.into(),
                    robot: model.robot().clone(),
                    kind: self.kind,
                    runner: Runner::start(job, self.threaded, ctx),
                    label: format!(
                        "{} from θ = ({})°, seed {}",
                        model.robot().name(),
                        deg.join(", "),
                        self.seed
                    ),
                });
            }
            Err(e) => self.error = Some(e.to_string()),
        }
    }

    /// Cancels the run in progress.
    pub fn cancel(&mut self) {
        if let Some(r) = &mut self.run {
            r.runner.cancel();
        }
    }

    /// Advances a time-sliced run; called every frame, window open or not, with the last
    /// frame's duration in seconds.
    pub fn on_frame(&mut self, ctx: &egui::Context, frame_dt: f64) {
        if let Some(r) = &mut self.run {
            r.runner.on_frame_dt(ctx, frame_dt);
            let (done, _) = r.runner.progress();
            // The result is copied out of the runner only when it has grown.
            if r.kind == Kind::Volume
                && self.volume.is_stale(done)
                && let Some(Outcome::Volume(v)) = r.runner.outcome()
            {
                let label = format!("3-D grid {}³ of {}", v.resolution, r.label);
                self.volume
                    .show_run(&v, done, label, Some(r.design_point), &r.robot);
            }
        }
    }

    /// Draws the window (when open), first placed over `area` (the 3D view).
    pub fn show(&mut self, ctx: &egui::Context, model: &ArmModel, area: egui::Rect) {
        self.rects = PanelRects::default();
        let mut open = self.open;
        egui::Window::new("Analyses")
            .open(&mut open)
            .default_size([(area.width() - 20.0).clamp(320.0, 540.0), 620.0])
            .default_pos(area.min + egui::vec2(10.0, 10.0))
            .vscroll(true)
            .show(ctx, |ui| self.contents(ui, model));
        self.open = open;
    }

    fn contents(&mut self, ui: &mut Ui, model: &ArmModel) {
        ui.horizontal_wrapped(|ui| {
            for k in Kind::ALL {
                let tab = ui.selectable_value(&mut self.kind, k, k.label());
                if k == Kind::Volume {
                    self.rects.volume_tab = Some(tab.rect);
                }
            }
        });
        ui.separator();
        match self.kind {
            Kind::Trajectory => self.trajectory_controls(ui),
            Kind::Slice => self.slice_controls(ui),
            Kind::Volume => self.volume_controls(ui),
            Kind::SigmaAve => {
                ui.label(
                    "The modified arm of Table II with a2 = a4 = a of 1, 2 or 3 m and d7 = 0 … a; \
                     robot-independent.",
                );
                ui.horizontal(|ui| {
                    ui.label("configurations per robot");
                    ui.add(
                        DragValue::new(&mut self.sigma_configs)
                            .range(2..=1_000_000)
                            .speed(100),
                    );
                });
            }
        }
        ui.horizontal(|ui| {
            ui.label("seed");
            ui.add(DragValue::new(&mut self.seed).speed(1))
                .accessible_name("analysis seed");
            let mut quick = self.quick;
            if ui
                .checkbox(&mut quick, "quick mode")
                .on_hover_text(
                    "coarse sample counts: a rough answer within seconds, refining as it runs",
                )
                .changed()
            {
                self.set_quick(quick);
            }
        });
        self.run_controls(ui, model);
        ui.separator();
        if self.kind == Kind::Volume {
            self.volume.show(ui);
        } else {
            self.results(ui);
        }
    }

    fn volume_controls(&mut self, ui: &mut Ui) {
        let v = &mut self.volume_config;
        ui.label(
            "The workspace on a 3-D grid of cells over the cube [−R_max, R_max]³ (the cells \
             inside the ball): the percentage of the orientation volume (M Haar-uniform \
             orientations per cell) that is reachable or fault tolerant, drawn in the 3D view; \
             cells fill in coarse to fine.",
        );
        ui.horizontal(|ui| {
            ui.label("grid");
            ui.add(DragValue::new(&mut v.resolution).range(2..=64).suffix("³"))
                .accessible_name("volume grid");
            ui.label("orientations");
            ui.add(DragValue::new(&mut v.orientations).range(1..=256))
                .accessible_name("volume orientations");
            ui.label("IK starts");
            ui.add(DragValue::new(&mut v.ik_starts).range(1..=64))
                .accessible_name("volume IK starts");
            ui.label("γ");
            ui.add(
                DragValue::new(&mut v.threshold)
                    .range(0.0..=2.0)
                    .speed(0.01),
            )
            .accessible_name("volume gamma");
        });
        ui.horizontal(|ui| {
            ui.label("modes");
            ui.radio_value(&mut self.slice_modes, SliceModes::Global, "global");
            ui.radio_value(&mut self.slice_modes, SliceModes::Local, "local");
            ui.radio_value(&mut self.slice_modes, SliceModes::Both, "both");
        });
    }

    fn trajectory_controls(&mut self, ui: &mut Ui) {
        let t = &mut self.trajectory;
        ui.label(
            "The end effector moves from the current configuration's pose along an axis at \
             constant orientation; at each point the largest K.",
        );
        ui.horizontal(|ui| {
            ui.label("axis");
            for (i, name) in ["x", "y", "z"].iter().enumerate() {
                ui.radio_value(&mut t.axis, i, *name);
            }
            ui.separator();
            ui.radio_value(&mut t.mode, Mode::Global, "global (Fig. 4)")
                .on_hover_text("largest K over all self-motion manifolds of each pose");
            ui.radio_value(&mut t.mode, Mode::Local, "local (Fig. 7)")
                .on_hover_text("following the gradient of K on the current manifold");
        });
        ui.horizontal(|ui| {
            ui.label("from");
            ui.add(
                DragValue::new(&mut t.from)
                    .range(-20.0..=0.0)
                    .speed(0.1)
                    .suffix(" m"),
            );
            ui.label("to");
            ui.add(
                DragValue::new(&mut t.to)
                    .range(0.0..=20.0)
                    .speed(0.1)
                    .suffix(" m"),
            );
            ui.label("step");
            ui.add(
                DragValue::new(&mut t.step)
                    .range(0.01..=2.0)
                    .speed(0.01)
                    .suffix(" m"),
            );
            ui.label("IK starts");
            ui.add(DragValue::new(&mut t.starts).range(1..=256));
        });
    }

    fn slice_controls(&mut self, ui: &mut Ui) {
        let s = &mut self.slice;
        ui.label(
            "Percentage of the orientation volume (M Haar-uniform orientations per cell) that \
             is reachable or fault tolerant (K > γ), on a grid over a plane through the base.",
        );
        ui.horizontal(|ui| {
            ui.label("plane");
            for p in Plane::ALL {
                ui.radio_value(&mut s.plane, p, p.label());
            }
            let normal = Plane::axis_name(s.plane.axes().2);
            ui.label(format!("at {normal} ="));
            ui.add(
                DragValue::new(&mut s.offset)
                    .range(-20.0..=20.0)
                    .speed(0.05)
                    .suffix(" m"),
            );
        });
        ui.horizontal(|ui| {
            ui.label("grid");
            ui.add(DragValue::new(&mut s.resolution).range(2..=128));
            ui.label("orientations");
            ui.add(DragValue::new(&mut s.orientations).range(1..=256));
            ui.label("IK starts");
            ui.add(DragValue::new(&mut s.ik_starts).range(1..=64));
            ui.label("γ");
            ui.add(
                DragValue::new(&mut s.threshold)
                    .range(0.0..=2.0)
                    .speed(0.01),
            );
        });
        ui.horizontal(|ui| {
            ui.label("modes");
            ui.radio_value(&mut self.slice_modes, SliceModes::Global, "global");
            ui.radio_value(&mut self.slice_modes, SliceModes::Local, "local");
            ui.radio_value(&mut self.slice_modes, SliceModes::Both, "both");
            ui.separator();
            ui.label("show");
            for q in SliceQuantity::ALL {
                ui.radio_value(&mut self.quantity, q, q.label());
            }
        });
    }

    fn run_controls(&mut self, ui: &mut Ui, model: &ArmModel) {
        let running = self.state() == Some(RunState::Running);
        ui.horizontal(|ui| {
            let start = ui
                .add_enabled(!running, egui::Button::new("Run"))
                .on_hover_text("run the selected analysis from the current configuration")
                .accessible_name(START);
            self.rects.start = Some(start.rect);
            if start.clicked() {
                self.start(model, ui.ctx());
            }
            if running {
                let cancel = ui.button("Cancel").accessible_name(CANCEL);
                self.rects.cancel = Some(cancel.rect);
                if cancel.clicked() {
                    self.cancel();
                }
            }
            // The result is copied out of the runner only when it is exported.
            if ui
                .add_enabled(self.run.is_some(), egui::Button::new("Export CSV…"))
                .accessible_name(EXPORT)
                .clicked()
                && let Some(o) = self.outcome()
            {
                self.export = save_text(TextKind::Csv, &o.file_name(), &o.to_csv());
            }
        });
        if let Some(e) = &self.error {
            ui.colored_label(palette::WORST, e);
        }
        if let Some(run) = &self.run {
            let (done, total) = run.runner.progress();
            let state = run.runner.state();
            let secs = run.runner.elapsed_s();
            let frac = if total == 0 {
                1.0
            } else {
                done as f32 / total as f32
            };
            let eta = if state == RunState::Running && done > 0 {
                format!(
                    ", about {:.0} s left",
                    secs * (total - done) as f64 / done as f64
                )
            } else {
                String::new()
            };
            ui.add(
                ProgressBar::new(frac)
                    .show_percentage()
                    .animate(state == RunState::Running),
            );
            ui.label(
                RichText::new(format!(
                    "{}: {} — {done} of {total} units in {secs:.1} s{eta}",
                    run.kind.name(),
                    state.name()
                ))
                .small(),
            );
            ui.label(RichText::new(crate::style::shown_text::shown(ui, &run.label)).small());
            if let Some(failure) = run.runner.failure() {
                ui.colored_label(palette::WORST, failure);
            }
        }
        match &self.export {
            Some(Ok(m)) => {
                ui.label(RichText::new(m).small());
            }
            Some(Err(e)) => {
                ui.colored_label(palette::WORST, e);
            }
            None => {}
        }
    }

    fn results(&self, ui: &mut Ui) {
        match self.outcome() {
            Some(Outcome::Trajectory(t)) => analysis_views::trajectory(ui, &t),
            Some(Outcome::Slice(s)) => {
                let q = match self.quantity {
                    SliceQuantity::FaultTolerantGlobal if !s.global => {
                        SliceQuantity::FaultTolerantLocal
                    }
                    SliceQuantity::FaultTolerantLocal if !s.local => {
                        SliceQuantity::FaultTolerantGlobal
                    }
                    q => q,
                };
                analysis_views::slice(ui, &s, q);
            }
            Some(Outcome::SigmaAve(t)) => analysis_views::sigma_ave(ui, &t),
            Some(Outcome::Volume(_)) => {
                ui.label("The 3-D volume is drawn in the 3D view (its tab has the controls).");
            }
            Some(Outcome::Compare(_)) => {
                ui.label("Comparisons of arms are shown in the Compare window.");
            }
            None => {
                ui.label("No results yet: choose an analysis and press Run.");
            }
        }
    }
}
