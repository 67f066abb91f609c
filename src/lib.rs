//! The eframe visualiser (native and web): a 3D view of the arm, joint sliders with locks,
//! the fσm failure chart (eqs. 2–4), readouts of K, F, I (eqs. 3, 7), σ₁…σ₆ and σ_ave (eq. 6),
//! the self-motion of eq. 8 and a robot panel with presets, files and a DH table editor.
//!
//! [`FtApp::show`] draws everything into a [`egui::Ui`]; it needs no GPU, so the
//! `egui_kittest` tests drive it headless while [`eframe::App::ui`] adds the wgpu 3D view.

pub mod analysis_panel;
pub mod analysis_runner;
pub mod analysis_views;
pub mod arm_mesh;
pub mod arm_renderer;
pub mod arm_view;
pub mod camera;
pub mod dh_editor;
pub mod failure_chart;
pub mod file_io;
pub mod joint_panel;
pub mod kernel_bench;
pub mod model;
pub mod palette;
pub mod permalink;
pub mod persistence;
pub mod readouts;
pub mod robot_panel;
pub mod selfmotion;
pub mod selfmotion_panel;
pub mod web_status;

use egui::{RichText, Ui};

use self::analysis_panel::AnalysisPanel;
use self::arm_view::ArmView;
use self::model::ArmModel;
use self::persistence::Stored;
use self::robot_panel::{RobotAction, RobotPanel};
use self::selfmotion::SelfMotion;
use self::web_status::{Status, rect_px};
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;

/// Environment variable: exit after this many frames (native smoke tests under Xvfb).
pub const EXIT_AFTER_ENV: &str = "FTARM_EXIT_AFTER_FRAMES";

/// The application state.
#[derive(Debug)]
pub struct FtApp {
    model: ArmModel,
    selfmotion: SelfMotion,
    view: ArmView,
    robot_panel: RobotPanel,
    analyses: AnalysisPanel,
    analyses_button: Option<egui::Rect>,
    renderer: String,
    gpu: bool,
    notice: Option<String>,
    frames: u64,
    kernel_bench: Option<kernel_bench::KernelBench>,
    exit_after: Option<u64>,
    status: Option<Status>,
    link_copied: Option<String>,
    last_ui_ms: f64,
}

/// The robot shown on first start: the optimized arm of Table III.
pub fn default_robot() -> Robot {
    preset("optimized")
        .or_else(|| preset("pa10"))
        .expect("the built-in presets are valid")
}

/// The configuration shown on first start (degrees): away from eq. 18, so that pressing play
/// shows K climbing (0.056 → 0.300); the Table III preset button goes to eq. 18 itself.
pub const DEFAULT_START_DEG: [f64; 7] = [0.0, -140.0, 150.0, -60.0, -170.0, 40.0, -100.0];

impl Default for FtApp {
    fn default() -> Self {
        let robot = default_robot();
        let theta: Vec<f64> = DEFAULT_START_DEG.iter().map(|d| d.to_radians()).collect();
        let model =
            ArmModel::with_theta(robot.clone(), &theta).unwrap_or_else(|_| ArmModel::new(robot));
        Self::with_model(model)
    }
}

impl FtApp {
    /// An app showing `model`, without a GPU renderer (the flat fallback view).
    pub fn with_model(model: ArmModel) -> Self {
        Self {
            robot_panel: RobotPanel::new(model.robot()),
            analyses: AnalysisPanel::default(),
            analyses_button: None,
            model,
            selfmotion: SelfMotion::default(),
            view: ArmView::default(),
            renderer: "none".to_owned(),
            gpu: false,
            notice: None,
            frames: 0,
            kernel_bench: None,
            exit_after: None,
            status: None,
            link_copied: None,
            last_ui_ms: 0.0,
        }
    }

    /// The app started by eframe: installs the wgpu renderer, restores the saved state (or
    /// the URL hash on the web), and reports a broken saved state as a notice.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let mut app = Self::default();
        if let Some(rs) = cc.wgpu_render_state.as_ref() {
            arm_view::install(rs);
            app.gpu = true;
            app.renderer = format!("wgpu:{:?}", rs.adapter.get_info().backend).to_lowercase();
        }
        if let Some(text) = cc.storage.and_then(|s| s.get_string(persistence::KEY)) {
            match persistence::parse(&text) {
                Ok(r) => app.restore(r),
                Err(e) => {
                    app.notice = Some(format!("Saved state discarded, using defaults: {e}"));
                }
            }
        }
        let hash = permalink::current_hash().or_else(|| std::env::args().nth(1));
        if let Some(hash) = hash.filter(|h| !h.trim_start_matches('#').is_empty()) {
            match permalink::decode(&hash) {
                Ok(Some(link)) => {
                    let (speed, play, repeat) = (link.speed, link.play, link.repeat);
                    app.set_model(permalink::to_model(link));
                    if let Some(s) = speed {
                        app.selfmotion.steps_per_frame = s;
                    }
                    app.selfmotion.repeat = repeat;
                    if play {
                        app.selfmotion.play(&app.model);
                    }
                }
                Ok(None) => {}
                Err(e) => app.notice = Some(format!("Link ignored: {e}")),
            }
        }
        app.exit_after = std::env::var(EXIT_AFTER_ENV)
            .ok()
            .and_then(|v| v.parse().ok());
        app
    }

    fn restore(&mut self, r: persistence::Restored) {
        self.set_model(r.model);
        let s = r.stored;
        self.selfmotion.rho = s.rho;
        self.selfmotion.steps_per_frame = s.steps_per_frame;
        self.selfmotion.takeover = s.takeover;
        self.view.camera = s.camera;
        self.view.show_frames = s.show_frames;
    }

    /// What would be saved now.
    pub fn stored(&self) -> Stored {
        Stored {
            version: persistence::VERSION,
            robot: self.model.robot().spec().clone(),
            theta_deg: self.model.theta_deg(),
            locked: self.model.locked().to_vec(),
            rho: self.selfmotion.rho,
            steps_per_frame: self.selfmotion.steps_per_frame,
            takeover: self.selfmotion.takeover,
            camera: self.view.camera,
            show_frames: self.view.show_frames,
        }
    }

    fn set_model(&mut self, model: ArmModel) {
        self.robot_panel.sync(model.robot());
        self.model = model;
        self.selfmotion.clear();
    }

    /// The arm.
    pub fn model(&self) -> &ArmModel {
        &self.model
    }

    /// The arm, mutably (tests set a start configuration this way).
    pub fn model_mut(&mut self) -> &mut ArmModel {
        self.selfmotion.invalidate();
        &mut self.model
    }

    /// The self-motion controller.
    pub fn selfmotion(&self) -> &SelfMotion {
        &self.selfmotion
    }

    /// The self-motion controller, mutably.
    pub fn selfmotion_mut(&mut self) -> &mut SelfMotion {
        &mut self.selfmotion
    }

    /// The robot panel (its DH draft).
    pub fn robot_panel(&self) -> &RobotPanel {
        &self.robot_panel
    }

    /// The Analyses window.
    pub fn analyses(&self) -> &AnalysisPanel {
        &self.analyses
    }

    /// The Analyses window, mutably.
    pub fn analyses_mut(&mut self) -> &mut AnalysisPanel {
        &mut self.analyses
    }

    /// The notice shown at the top, if any.
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    /// The status as last published (updated every frame).
    pub fn status(&self) -> Option<&Status> {
        self.status.as_ref()
    }

    /// Draws the whole app into `ui` (the root ui of the window).
    pub fn show(&mut self, ui: &mut Ui) {
        let t_start = web_time::Instant::now();
        self.frames += 1;
        if self.frames == 3 && kernel_bench::requested() {
            self.kernel_bench = Some(kernel_bench::run(self.model.robot()));
        }
        let dt = f64::from(ui.input(|i| i.unstable_dt));
        self.selfmotion.on_frame(&mut self.model, dt);
        if self.selfmotion.is_running() {
            ui.ctx().request_repaint();
        }
        self.analyses.on_frame(ui.ctx(), dt);
        let mut edits = joint_panel::JointEdits::default();
        let mut play_rect = None;
        egui::Panel::top("top_bar").show(ui, |ui| self.top_bar(ui));
        egui::Panel::left("left_panel")
            .resizable(true)
            .default_size(400.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    ui.heading("Joints");
                    edits = joint_panel::show(ui, &mut self.model, self.selfmotion.is_running());
                    ui.separator();
                    ui.heading("Self-motion (eq. 8)");
                    play_rect = Some(selfmotion_panel::show(
                        ui,
                        &mut self.selfmotion,
                        &mut self.model,
                    ));
                });
            });
        if let Some(j) = edits.moved {
            self.selfmotion.user_moved(j);
        }
        if edits.locks_changed {
            self.selfmotion.invalidate();
        }
        egui::Panel::right("right_panel")
            .resizable(true)
            .default_size(480.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    ui.heading("Failure tolerance fσm (eqs. 2–4)");
                    failure_chart::show(ui, self.model.measures(), 200.0);
                    readouts::show(ui, self.model.measures());
                    ui.separator();
                    ui.heading("Robot");
                    match self.robot_panel.show(ui, self.model.robot()) {
                        Some(RobotAction::Load(r)) => {
                            self.set_model(ArmModel::new(r));
                        }
                        Some(RobotAction::Edit(r)) => {
                            self.model.replace_robot(r);
                            self.selfmotion.clear();
                        }
                        None => {}
                    }
                });
            });
        let mut view_rect = None;
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                view_rect = Some(ui.available_rect_before_wrap());
                self.view.show(ui, &self.model, self.gpu);
            });
        if self.analyses.open {
            let area = view_rect.unwrap_or_else(|| ui.max_rect());
            self.analyses.show(ui.ctx(), &self.model, area);
        }
        let analysis_rects = self.analyses.rects();
        let m = self.model.measures();
        let status = Status {
            k: finite(m.k),
            worst_joint: m.worst + 1,
            isotropy: finite(m.isotropy),
            theta_deg: self.model.theta_deg(),
            steps: self.selfmotion.total_steps(),
            running: self.selfmotion.is_running(),
            steps_per_s: self.selfmotion.steps_per_second(),
            step_us: self.selfmotion.step_micros(),
            frame_ms: dt * 1e3,
            ui_ms: self.last_ui_ms,
            frames: self.frames,
            robot: self.model.robot().name().to_owned(),
            renderer: self.renderer.clone(),
            sliders: edits.slider_rects.iter().map(|r| rect_px(*r)).collect(),
            play: play_rect.map(rect_px),
            view: view_rect.map(rect_px),
            locks: edits.lock_rects.iter().map(|r| rect_px(*r)).collect(),
            presets: self
                .robot_panel
                .preset_rects()
                .iter()
                .map(|r| rect_px(*r))
                .collect(),
            files: self.robot_panel.button_rects().map(|r| r.map(rect_px)),
            file_status: self.robot_panel.status().map(|r| match r {
                Ok(s) => s.clone(),
                Err(e) => format!("error: {e}"),
            }),
            notice: self.notice.clone(),
            kernel_bench: self.kernel_bench,
            finish: self.selfmotion.finish().map(|f| f.message().to_owned()),
            analysis_open: self.analyses_button.map(rect_px),
            analysis_start: analysis_rects.start.map(rect_px),
            analysis_cancel: analysis_rects.cancel.map(rect_px),
            analysis: self.analyses.state().map(|state| {
                let (done, total) = self.analyses.progress();
                web_status::AnalysisStatus {
                    kind: self.analyses.run_kind().map_or("", |k| k.name()).to_owned(),
                    state: state.name().to_owned(),
                    done,
                    total,
                }
            }),
        };
        web_status::publish(&status);
        self.status = Some(status);
        self.last_ui_ms = t_start.elapsed().as_secs_f64() * 1e3;
        if self.exit_after.is_some() {
            // Smoke-test mode: keep drawing, report the first frame and exit after n.
            ui.ctx().request_repaint();
            if self.frames == 2 {
                println!("ftarm-app: first frame drawn (renderer {})", self.renderer);
            }
        }
        if let Some(n) = self.exit_after
            && self.frames >= n
        {
            println!(
                "ftarm-app: drew {} frames with renderer {}, K = {:.4}, self-motion {} steps \
                 ({:.0} steps/s while drawing, {:.0} µs per step)",
                self.frames,
                self.renderer,
                m.k,
                self.selfmotion.total_steps(),
                self.selfmotion.steps_per_second(),
                self.selfmotion.step_micros()
            );
            ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
            self.exit_after = None;
        }
    }

    fn top_bar(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.strong("ftarm");
            ui.label("— kinematic fault tolerance (Ben-Gharbia, Maciejewski, Roberts, ICRA 2015)");
            ui.separator();
            ui.label(RichText::new(readouts::k_text(self.model.measures())).strong());
            ui.separator();
            if ui
                .button("Copy link")
                .on_hover_text("copy a permalink to this robot, θ and locks")
                .clicked()
            {
                let url = permalink::publish(&permalink::encode(&self.model));
                ui.ctx().copy_text(url.clone());
                self.link_copied = Some(url);
            }
            let analyses = ui
                .selectable_label(self.analyses.open, "Analyses")
                .on_hover_text("trajectories, workspace slices and the σave table (§III–IV)")
                .accessible_name(analysis_panel::OPEN);
            if analyses.clicked() {
                self.analyses.open = !self.analyses.open;
            }
            self.analyses_button = Some(analyses.rect);
            if let Some(url) = &self.link_copied {
                ui.label(RichText::new(format!("copied: {url}")).small());
            }
        });
        if let Some(n) = self.notice.clone() {
            ui.horizontal(|ui| {
                ui.colored_label(palette::K_LINE, format!("Note: {n}"));
                if ui.small_button("dismiss").clicked() {
                    self.notice = None;
                }
            });
        }
    }
}

fn finite(x: f64) -> f64 {
    if x.is_finite() { x } else { 0.0 }
}

impl eframe::App for FtApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(persistence::KEY, persistence::to_text(&self.stored()));
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}

/// Window / canvas options shared by native and web: a depth buffer for the 3D view.
pub const DEPTH_BITS: u8 = arm_renderer::DEPTH_BITS;
