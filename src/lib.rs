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
pub mod chain_picker;
pub mod compare_panel;
pub mod dh_editor;
pub mod ellipsoids;
pub mod failure_chart;
pub mod file_io;
pub mod joint_panel;
pub mod kernel_bench;
pub mod length_scale_control;
pub mod manifold_glide;
pub mod manifold_panel;
pub mod model;
pub mod pacing;
pub mod palette;
pub mod permalink;
pub mod persistence;
pub mod readouts;
pub mod robot_file;
pub mod robot_panel;
pub mod selfmotion;
pub mod selfmotion_panel;
pub mod shown_text;
pub mod view_picture;
pub mod volume_bench;
pub mod volume_panel;
pub mod volume_view;
pub mod web_status;

use egui::{RichText, Ui};

use self::analysis_panel::AnalysisPanel;
use self::arm_view::ArmView;
use self::compare_panel::ComparePanel;
use self::manifold_panel::ManifoldPanel;
use self::model::ArmModel;
use self::persistence::Stored;
use self::robot_panel::{RobotAction, RobotPanel};
use self::selfmotion::SelfMotion;
use self::web_status::{Status, rect_px};
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;

/// Environment variable: exit after this many frames (native smoke tests under Xvfb).
pub const EXIT_AFTER_ENV: &str = "FTARM_EXIT_AFTER_FRAMES";

/// Environment variable, with [`EXIT_AFTER_ENV`]: the app also waits (drawing) until this
/// file exists before it exits, and says when it has drawn 20 frames, so that a test can take
/// its screenshot of a drawn window on a machine of any speed and then let it go.
pub const EXIT_WHEN_FILE_ENV: &str = "FTARM_EXIT_WHEN_FILE";

/// The application state.
#[derive(Debug)]
pub struct FtApp {
    model: ArmModel,
    selfmotion: SelfMotion,
    view: ArmView,
    robot_panel: RobotPanel,
    analyses: AnalysisPanel,
    manifold: ManifoldPanel,
    compare: ComparePanel,
    analyses_button: Option<egui::Rect>,
    manifold_button: Option<egui::Rect>,
    compare_button: Option<egui::Rect>,
    renderer: String,
    gpu: bool,
    notice: Option<String>,
    frames: u64,
    inputs: web_status::InputStatus,
    kernel_bench: Option<kernel_bench::KernelBench>,
    volume_bench: Option<volume_bench::VolumeBenchRun>,
    exit_after: Option<u64>,
    exit_when_file: Option<std::path::PathBuf>,
    status: Option<Status>,
    link_copied: Option<String>,
    last_ui_ms: f64,
    frame_dt: f64,
    failure_bars: Vec<egui::Rect>,
    /// The 3D view's rectangle last frame (what a PNG of the view crops).
    view_rect: egui::Rect,
    /// The screenshot asked for the PNG of the view, once it arrives.
    picture: std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>,
    /// *Load results…* and *Save PNG…* on screen this frame.
    volume_load: Option<egui::Rect>,
    volume_png: Option<egui::Rect>,
}

/// Where this frame's controls went on screen (for the status).
#[derive(Debug)]
struct FrameRects {
    sliders: Vec<egui::Rect>,
    locks: Vec<egui::Rect>,
    play: egui::Rect,
    view: egui::Rect,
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
            manifold: ManifoldPanel::default(),
            compare: ComparePanel::default(),
            analyses_button: None,
            manifold_button: None,
            compare_button: None,
            model,
            selfmotion: SelfMotion::default(),
            view: ArmView::framing(),
            renderer: "none".to_owned(),
            gpu: false,
            notice: None,
            frames: 0,
            inputs: web_status::InputStatus::default(),
            kernel_bench: None,
            volume_bench: None,
            exit_after: None,
            exit_when_file: None,
            status: None,
            link_copied: None,
            last_ui_ms: 0.0,
            frame_dt: 0.0,
            failure_bars: Vec::new(),
            view_rect: egui::Rect::NOTHING,
            picture: std::sync::Arc::default(),
            volume_load: None,
            volume_png: None,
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
            app.load_saved(&text);
        }
        let hash = permalink::current_hash().or_else(|| std::env::args().nth(1));
        if let Some(hash) = hash {
            app.open_link(&hash);
        }
        app.exit_after = std::env::var(EXIT_AFTER_ENV)
            .ok()
            .and_then(|v| v.parse().ok());
        app.exit_when_file = std::env::var_os(EXIT_WHEN_FILE_ENV).map(std::path::PathBuf::from);
        app
    }

    /// Restores the saved state `text` (eframe storage); unreadable or outdated state leaves
    /// the defaults and shows a notice.
    pub fn load_saved(&mut self, text: &str) {
        match persistence::parse(text) {
            Ok(r) => self.restore(r),
            Err(e) => {
                self.notice = Some(format!("Saved state discarded, using defaults: {e}"));
            }
        }
    }

    /// Opens a permalink hash (it wins over the saved state); a malformed one is ignored with
    /// a notice, and an empty one does nothing.
    pub fn open_link(&mut self, hash: &str) {
        if hash.trim_start_matches('#').is_empty() {
            return;
        }
        match permalink::decode(hash) {
            Ok(Some(link)) => {
                let (speed, pace, play, repeat) = (link.speed, link.pace, link.play, link.repeat);
                self.set_model(permalink::to_model(link));
                if let Some(s) = speed {
                    self.selfmotion.steps_per_frame = s;
                    self.selfmotion.pace = pacing::Pace::Fast;
                }
                if let Some(p) = pace {
                    self.selfmotion.pace = p;
                }
                self.selfmotion.repeat = repeat;
                if play {
                    self.selfmotion.play(&self.model);
                }
            }
            Ok(None) => {}
            Err(e) => self.notice = Some(format!("Link ignored: {e}")),
        }
    }

    fn restore(&mut self, r: persistence::Restored) {
        self.set_model(r.model);
        let s = r.stored;
        self.selfmotion.rho = s.rho;
        self.selfmotion.steps_per_frame = s.steps_per_frame;
        self.selfmotion.pace = s.pace;
        self.selfmotion.takeover = s.takeover;
        self.view.camera = s.camera;
        self.view.cancel_fit();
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
            pace: self.selfmotion.pace,
            takeover: self.selfmotion.takeover,
            camera: self.view.camera,
            show_frames: self.view.show_frames,
        }
    }

    /// Switches to `model` (a load, a preset, a permalink): the editor shows its robot and the
    /// camera frames it.
    fn set_model(&mut self, model: ArmModel) {
        self.robot_panel.sync(model.robot());
        self.model = model;
        self.selfmotion.clear();
        self.view.request_fit();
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

    /// The robot panel, mutably (tests hand it files this way, as a drop does).
    #[doc(hidden)]
    pub fn robot_panel_mut(&mut self) -> &mut RobotPanel {
        &mut self.robot_panel
    }

    /// The 3D view (camera and options).
    pub fn view(&self) -> &ArmView {
        &self.view
    }

    /// The 3D view, mutably.
    pub fn view_mut(&mut self) -> &mut ArmView {
        &mut self.view
    }

    /// The Analyses window.
    pub fn analyses(&self) -> &AnalysisPanel {
        &self.analyses
    }

    /// The Analyses window, mutably.
    pub fn analyses_mut(&mut self) -> &mut AnalysisPanel {
        &mut self.analyses
    }

    /// The Manifold window.
    pub fn manifold(&self) -> &ManifoldPanel {
        &self.manifold
    }

    /// The Manifold window, mutably.
    pub fn manifold_mut(&mut self) -> &mut ManifoldPanel {
        &mut self.manifold
    }

    /// The Compare window.
    pub fn compare(&self) -> &ComparePanel {
        &self.compare
    }

    /// The Compare window, mutably.
    pub fn compare_mut(&mut self) -> &mut ComparePanel {
        &mut self.compare
    }

    /// The notice shown at the top, if any.
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    /// The status as last published (updated every frame).
    pub fn status(&self) -> Option<&Status> {
        self.status.as_ref()
    }

    /// Runs one frame into `ui` (the root ui of the window): the state updates (stepper,
    /// analyses), then the panels, then the status and the smoke-test exit.
    pub fn show(&mut self, ui: &mut Ui) {
        let t_start = web_time::Instant::now();
        self.logic(ui.ctx());
        let rects = self.ui(ui);
        self.view_rect = rects.view;
        let status = self.build_status(&rects);
        web_status::publish(&status);
        self.status = Some(status);
        self.last_ui_ms = t_start.elapsed().as_secs_f64() * 1e3;
        self.exit_after_frames(ui.ctx());
    }

    /// The frame's state updates, before any ui: frame count, the kernel bench, the
    /// self-motion stepper on its time budget and the analyses' polling.
    ///
    /// Not [`eframe::App::logic`]: eframe also calls that while the window is hidden.
    fn logic(&mut self, ctx: &egui::Context) {
        self.frames += 1;
        ctx.input(|i| self.inputs.count(i));
        if self.frames == 3 && kernel_bench::requested() {
            self.kernel_bench = Some(kernel_bench::run(self.model.robot()));
        }
        if self.frames == 3
            && let Some(n) = volume_bench::requested()
        {
            let robot = self.model.robot();
            let radius = ftarm::solvers::sampling::reach_bound(robot);
            let centre = robot.base().translation.into();
            let view = &mut self.analyses.volume.view;
            self.volume_bench = Some(volume_bench::VolumeBenchRun::start(view, n, radius, centre));
        }
        let dt = f64::from(ctx.input(|i| i.unstable_dt));
        self.frame_dt = dt;
        if let Some(b) = &mut self.volume_bench
            && !b.figures.done
        {
            b.on_frame(&mut self.analyses.volume.view, dt, self.last_ui_ms);
            ctx.request_repaint();
        }
        // The shown motion is paced by the stable frame time (egui's prediction after an
        // idle gap), so pressing play after a pause does not jump.
        let motion_dt = f64::from(ctx.input(|i| i.stable_dt));
        self.selfmotion.on_frame(&mut self.model, motion_dt);
        if self.selfmotion.is_running() {
            ctx.request_repaint();
        }
        self.analyses.on_frame(ctx, dt);
        self.manifold.on_frame(ctx, dt);
        if let Some(theta) = self.manifold.advance_glide(&self.model, motion_dt) {
            // Gliding along the traced manifold (a click on its plot): the pose is held.
            self.selfmotion.pause();
            self.selfmotion.invalidate();
            self.model.set_theta(&theta);
            ctx.request_repaint();
        }
        self.compare.on_frame(ctx, dt);
        self.analyses.volume.poll(self.model.robot());
        self.picture(ctx);
        // A robot file dropped onto the window or the page loads like one from Load….
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        if let Some(file) = dropped.first() {
            self.robot_panel.offer_dropped(ctx, file);
            if dropped.len() > 1 {
                self.notice = Some(format!(
                    "{} files dropped; loading the first only",
                    dropped.len()
                ));
            }
        }
    }

    /// The PNG of the 3D view: *Save PNG…* asks for a screenshot of the window, which arrives
    /// in a later frame's events; the view's part of it is saved (a file dialog natively, a
    /// download in the browser).
    fn picture(&mut self, ctx: &egui::Context) {
        if self.analyses.volume.take_png_request() {
            let slot = self.picture.clone();
            let repaint = ctx.clone();
            ctx.request_screenshot(move |image| {
                if let Ok(mut s) = slot.lock() {
                    *s = Some(image);
                }
                repaint.request_repaint();
            });
        }
        let shot = self.picture.lock().ok().and_then(|mut s| s.take());
        if let Some(image) = shot {
            let ppp = ctx.pixels_per_point();
            let saved = match view_picture::png_of(&image, self.view_rect, ppp) {
                Ok(png) => file_io::save_bytes(file_io::TextKind::Png, "ftarm-view.png", &png),
                Err(e) => Some(Err(e)),
            };
            self.analyses.volume.png_saved(saved);
        }
    }

    /// Lays out the panels, the 3D view and the Analyses window; applies the user's edits.
    fn ui(&mut self, ui: &mut Ui) -> FrameRects {
        egui::Panel::top("top_bar").show(ui, |ui| self.top_bar(ui));
        let (edits, play) = egui::Panel::left("left_panel")
            .resizable(true)
            .default_size(400.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .show(ui, |ui| self.left_panel(ui))
                    .inner
            })
            .inner;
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
                egui::ScrollArea::vertical().show(ui, |ui| self.right_panel(ui));
            });
        self.view.ghosts = self.manifold.ghosts(&self.model);
        let view = egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                let rect = ui.available_rect_before_wrap();
                self.view
                    .show(ui, &self.model, self.gpu, &mut self.analyses.volume.view);
                if ui.input(|i| !i.raw.hovered_files.is_empty()) {
                    ui.painter().text(
                        rect.center(),
                        egui::Align2::CENTER_CENTER,
                        "Drop a robot JSON or URDF file to load it",
                        egui::FontId::proportional(22.0),
                        egui::Color32::WHITE,
                    );
                }
                rect
            })
            .inner;
        if self.analyses.open {
            self.analyses.show(ui.ctx(), &self.model, view);
        }
        (self.volume_load, self.volume_png) = self.analyses.volume.take_rects();
        if self.manifold.open
            && let Some(theta) =
                self.manifold
                    .show(ui.ctx(), &self.model, self.selfmotion.rho, view)
        {
            // A traced point holds the pose: the arm moves along its manifold.
            self.selfmotion.pause();
            self.selfmotion.invalidate();
            self.model.set_theta(&theta);
        }
        if self.compare.open
            && let Some(robot) = self.compare.show(ui.ctx(), self.model.robot(), view)
        {
            // "Open": the compared arm (with its length scale) replaces the main view's.
            self.set_model(ArmModel::new(robot));
        }
        FrameRects {
            sliders: edits.slider_rects,
            locks: edits.lock_rects,
            play,
            view,
        }
    }

    /// The joints and the self-motion; returns the joint edits and the play button.
    fn left_panel(&mut self, ui: &mut Ui) -> (joint_panel::JointEdits, egui::Rect) {
        ui.heading("Joints");
        let edits = joint_panel::show(ui, &mut self.model, self.selfmotion.is_running());
        ui.separator();
        ui.heading("Self-motion (eq. 8)");
        let play = selfmotion_panel::show(ui, &mut self.selfmotion, &mut self.model);
        (edits, play)
    }

    /// The failure chart, the readouts and the robot panel.
    fn right_panel(&mut self, ui: &mut Ui) {
        ui.heading("Failure tolerance fσm (eqs. 2–4)");
        let chart = failure_chart::show(ui, self.model.measures(), self.model.robot(), 200.0);
        // A hovered bar shows that failure's ellipsoid; a click pins it (again: unpins).
        self.view.ellipsoids.hovered = chart.hovered;
        if let Some(f) = chart.clicked {
            self.view.ellipsoids.click(f);
        }
        self.failure_bars = chart.bars;
        readouts::show(ui, self.model.measures());
        if let Some(l) = length_scale_control::show(ui, self.model.robot()) {
            match self.model.robot().with_length_scale(l) {
                Ok(r) => {
                    // The DH editor's draft keeps the new L for later edits.
                    self.robot_panel.sync(&r);
                    self.model.replace_robot(r);
                    self.selfmotion.clear();
                }
                Err(e) => self.notice = Some(e.to_string()),
            }
        }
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
    }

    /// The status of the frame just drawn, from the state and `rects`.
    fn build_status(&self, rects: &FrameRects) -> Status {
        let analysis_rects = self.analyses.rects();
        let m = self.model.measures();
        let robot = self.model.robot();
        Status {
            k: finite(m.k),
            length_scale: robot.length_scale(),
            worst_joint: m.worst + 1,
            isotropy: finite(m.isotropy),
            theta_deg: self.model.theta_deg(),
            steps: self.selfmotion.total_steps(),
            running: self.selfmotion.is_running(),
            steps_per_s: self.selfmotion.steps_per_second(),
            joint_speed: match self.selfmotion.pace {
                pacing::Pace::JointSpeed(v) => Some(v),
                pacing::Pace::Fast => None,
            },
            motion_s: self.selfmotion.clock(),
            step_us: self.selfmotion.step_micros(),
            frame_ms: self.frame_dt * 1e3,
            ui_ms: self.last_ui_ms,
            frames: self.frames,
            inputs: self.inputs.with_files(),
            robot: robot.name().to_owned(),
            robot_source: robot.spec().description.clone(),
            joint_names: (0..robot.dof()).map(|i| robot.joint_name(i)).collect(),
            ranges_deg: (0..robot.dof()).map(|i| self.model.range_deg(i)).collect(),
            link: permalink::encode(&self.model),
            view_extent: self.view.extent(),
            chain_picker: self.robot_panel.picker().map(|p| web_status::PickerStatus {
                file: p.file().to_owned(),
                base: p.base().to_owned(),
                tips: p.tips().iter().map(|t| t.link.clone()).collect(),
                tip: p.tip().map(str::to_owned),
                error: p.error().map(str::to_owned),
            }),
            renderer: self.renderer.clone(),
            sliders: rects.sliders.iter().map(|r| rect_px(*r)).collect(),
            play: Some(rect_px(rects.play)),
            view: Some(rect_px(rects.view)),
            locks: rects.locks.iter().map(|r| rect_px(*r)).collect(),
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
            volume_bench: self.volume_bench.as_ref().map(|b| b.figures),
            finish: self.selfmotion.finish().map(|f| f.message().to_owned()),
            analysis_open: self.analyses_button.map(rect_px),
            analysis_start: analysis_rects.start.map(rect_px),
            analysis_cancel: analysis_rects.cancel.map(rect_px),
            analysis_volume_tab: analysis_rects.volume_tab.map(rect_px),
            analysis: self.analysis_status(),
            manifold: self.manifold.status(&self.model, self.view.ghosts_drawn()),
            compare_open: self.compare_button.map(rect_px),
            compare_run: self.compare.run_rect().map(rect_px),
            compare: self.compare.status(),
            manifold_open: self.manifold_button.map(rect_px),
            manifold_trace: self.manifold.rects().0.map(rect_px),
            manifold_plot: self.manifold.rects().1.map(rect_px),
            tool_position: self.model.kinematics().end_effector.translation.into(),
            tool_rotation: {
                let r = &self.model.kinematics().end_effector.rotation;
                [0, 1, 2].map(|i| [0, 1, 2].map(|k| r[(i, k)]))
            },
            failure_bars: self.failure_bars.iter().map(|r| rect_px(*r)).collect(),
            ellipsoids: self.ellipsoid_status(),
            volume: self.analyses.volume.status(self.view.cells_drawn()),
            volume_load: self.volume_load.map(rect_px),
            volume_png: self.volume_png.map(rect_px),
        }
    }

    /// The ellipsoids drawn last frame, for the status.
    fn ellipsoid_status(&self) -> web_status::EllipsoidStatus {
        let shown = self.view.shown_ellipsoids();
        let axes = |whole: bool| {
            shown
                .iter()
                .find(|e| e.failure.is_none() == whole)
                .map(|e| e.semi_axes)
        };
        let o = &self.view.ellipsoids;
        web_status::EllipsoidStatus {
            shown: shown.len(),
            motion: o.motion().name().to_owned(),
            failure: shown.iter().find_map(|e| e.failure).map(|f| f + 1),
            pinned: o.pinned.map(|f| f + 1),
            semi_axes_m: axes(true),
            failure_semi_axes_m: axes(false),
        }
    }

    /// Where the last analysis run stands, for the status.
    fn analysis_status(&self) -> Option<web_status::AnalysisStatus> {
        self.analyses.state().map(|state| {
            let (done, total) = self.analyses.progress();
            web_status::AnalysisStatus {
                kind: self.analyses.run_kind().map_or("", |k| k.name()).to_owned(),
                state: state.name().to_owned(),
                done,
                total,
                runs: self.analyses.runs(),
            }
        })
    }

    /// Smoke-test mode ([`EXIT_AFTER_ENV`]): keeps drawing, reports the first frame and the
    /// 20th, and closes the window after n frames (and once the [`EXIT_WHEN_FILE_ENV`] file
    /// exists, if set).
    fn exit_after_frames(&mut self, ctx: &egui::Context) {
        let Some(n) = self.exit_after else { return };
        ctx.request_repaint();
        if self.frames == 2 {
            println!("ftarm-app: first frame drawn (renderer {})", self.renderer);
        }
        if self.frames == 20 {
            println!("ftarm-app: 20 frames drawn");
        }
        let released = self.exit_when_file.as_ref().is_none_or(|f| f.exists());
        if self.frames >= n && released {
            println!(
                "ftarm-app: drew {} frames with renderer {}, K = {:.4}, self-motion {} steps \
                 ({:.0} steps/s while drawing, {:.0} µs per step)",
                self.frames,
                self.renderer,
                self.model.measures().k,
                self.selfmotion.total_steps(),
                self.selfmotion.steps_per_second(),
                self.selfmotion.step_micros()
            );
            if let Some(b) = &self.volume_bench {
                println!(
                    "ftarm-app: volume bench: {}",
                    serde_json::to_string(&b.figures).unwrap_or_default()
                );
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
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
            let manifold = ui
                .selectable_label(self.manifold.open, "Manifold")
                .on_hover_text("the whole self-motion manifold of this pose, K along it (§IV)")
                .accessible_name(manifold_panel::OPEN);
            if manifold.clicked() {
                self.manifold.open = !self.manifold.open;
            }
            self.manifold_button = Some(manifold.rect);
            let compare = ui
                .selectable_label(self.compare.open, "Compare")
                .on_hover_text(
                    "arms side by side: K's distribution, structural zeros, best K (issue 14)",
                )
                .accessible_name(compare_panel::OPEN);
            if compare.clicked() {
                self.compare.open = !self.compare.open;
            }
            self.compare_button = Some(compare.rect);
            if let Some(url) = &self.link_copied {
                ui.label(RichText::new(format!("copied: {url}")).small());
            }
        });
        if let Some(n) = self.notice.clone() {
            ui.horizontal(|ui| {
                let n = shown_text::shown(ui, &n);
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
