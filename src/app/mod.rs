//! The application: [`FtApp`] holds the arm, the panels and the 3D view; each frame is
//! `logic` (stepper, runs, files received) → `ui` (panels) → status (`frame.rs`, `status.rs`).

mod frame;
mod status;

use crate::diagnostics::record::Diagnostics;
use crate::diagnostics::smoke::Smoke;
use crate::diagnostics::web_status::Status;
use crate::panels::analysis_panel::AnalysisPanel;
use crate::panels::compare_panel::ComparePanel;
use crate::panels::manifold_panel::ManifoldPanel;
use crate::panels::robot_panel::RobotPanel;
use crate::state::State;
use crate::state::model::ArmModel;
use crate::state::persistence::{self, Stored};
use crate::state::selfmotion::SelfMotion;
use crate::state::{pacing, permalink};
use crate::view3d::arm_view::{self, ArmView};
use crate::view3d::view_picture::PendingPicture;
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;

/// The application: the arm and its settings, the panels (each with its transient UI state),
/// the 3D view and the runners inside them, and the diagnostics the status is built from.
#[derive(Debug)]
pub struct FtApp {
    /// What survives a reload: the arm, the self-motion's settings, the camera.
    state: State,
    /// The self-motion's run (the stepper, its pacing and history).
    selfmotion: SelfMotion,
    view: ArmView,
    robot_panel: RobotPanel,
    analyses: AnalysisPanel,
    manifold: ManifoldPanel,
    compare: ComparePanel,
    /// Whether the wgpu renderer is installed (else the flat fallback view).
    gpu: bool,
    /// The notice shown at the top, if any.
    notice: Option<String>,
    /// The permalink last copied, shown in the top bar.
    link_copied: Option<String>,
    /// A PNG of the 3D view asked for by *Save PNG…*.
    picture: PendingPicture,
    /// What only the status, the benchmarks and the smoke test read.
    diagnostics: Diagnostics,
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
            state: State::new(model),
            selfmotion: SelfMotion::default(),
            view: ArmView::framing(),
            gpu: false,
            notice: None,
            link_copied: None,
            picture: PendingPicture::default(),
            diagnostics: Diagnostics::default(),
        }
    }

    /// The app started by eframe: installs the wgpu renderer, restores the saved state (or
    /// the URL hash on the web), and reports a broken saved state as a notice.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let mut app = Self::default();
        if let Some(rs) = cc.wgpu_render_state.as_ref() {
            arm_view::install(rs);
            app.gpu = true;
            app.diagnostics.renderer =
                format!("wgpu:{:?}", rs.adapter.get_info().backend).to_lowercase();
        }
        if let Some(text) = cc.storage.and_then(|s| s.get_string(persistence::KEY)) {
            app.load_saved(&text);
        }
        let hash = permalink::current_hash().or_else(|| std::env::args().nth(1));
        if let Some(hash) = hash {
            app.open_link(&hash);
        }
        app.diagnostics.smoke = Smoke::from_env();
        app
    }

    /// Restores the saved state `text` (eframe storage); unreadable or outdated state leaves
    /// the defaults and shows a notice.
    pub fn load_saved(&mut self, text: &str) {
        match persistence::parse(text) {
            Ok(state) => self.restore(state),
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
                let motion = &mut self.state.motion;
                if let Some(s) = speed {
                    motion.steps_per_frame = s;
                    motion.pace = pacing::Pace::Fast;
                }
                if let Some(p) = pace {
                    motion.pace = p;
                }
                self.selfmotion.repeat = repeat;
                if play {
                    self.selfmotion
                        .play(&self.state.model, self.state.motion.rho);
                }
            }
            Ok(None) => {}
            Err(e) => self.notice = Some(format!("Link ignored: {e}")),
        }
    }

    /// Takes over a restored `state`: its robot in the editor, no run, its camera kept.
    fn restore(&mut self, state: State) {
        self.robot_panel.sync(state.model.robot());
        self.state = state;
        self.selfmotion.clear();
        self.view.cancel_fit();
    }

    /// What would be saved now (the stored form of [`FtApp::state`]).
    pub fn stored(&self) -> Stored {
        Stored::from(self.state.clone())
    }

    /// The saved state: the arm, the self-motion's settings, the camera and triads.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The saved state, mutably (tests change a setting this way).
    pub fn state_mut(&mut self) -> &mut State {
        self.selfmotion.invalidate();
        &mut self.state
    }

    /// Switches to `model` (a load, a preset, a permalink): the editor shows its robot and the
    /// camera frames it.
    fn set_model(&mut self, model: ArmModel) {
        self.robot_panel.sync(model.robot());
        self.state.model = model;
        self.selfmotion.clear();
        self.view.request_fit();
    }

    /// The arm.
    pub fn model(&self) -> &ArmModel {
        &self.state.model
    }

    /// The arm, mutably (tests set a start configuration this way).
    pub fn model_mut(&mut self) -> &mut ArmModel {
        self.selfmotion.invalidate();
        &mut self.state.model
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
        self.diagnostics.status.as_ref()
    }
}

impl eframe::App for FtApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        let text = serde_json::to_string(&self.state).unwrap_or_default();
        storage.set_string(persistence::KEY, text);
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
