//! Machine-readable status for browser tests: a hidden DOM element `#ftarm-status` whose
//! text is JSON `{k, worst_joint, theta_deg, steps, running, …}` (see docs/app.md, "Status element for tests").

use serde::Serialize;

/// Id of the DOM element holding the status.
pub const ELEMENT_ID: &str = "ftarm-status";

/// A rectangle in CSS pixels `[x, y, width, height]` relative to the canvas.
pub type RectPx = [f32; 4];

/// The published status.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Status {
    /// K (eq. 3).
    pub k: f64,
    /// The length scale L (m) of K, the σ's, σave and the bound.
    pub length_scale: f64,
    /// F, 1-based.
    pub worst_joint: usize,
    /// I (eq. 7).
    pub isotropy: f64,
    /// θ in degrees.
    pub theta_deg: Vec<f64>,
    /// Self-motion steps since the last reset.
    pub steps: usize,
    /// Whether self-motion is playing.
    pub running: bool,
    /// Measured stepper steps per second while playing.
    pub steps_per_s: f64,
    /// The shown self-motion's joint speed limit, rad/s (`null`: fast, steps per frame).
    pub joint_speed: Option<f64>,
    /// Seconds of playing since the last reset (the K(t) plot's x axis).
    pub motion_s: f64,
    /// Mean time of one stepper step while playing, microseconds (stepping only).
    pub step_us: f64,
    /// Duration of the last frame, milliseconds.
    pub frame_ms: f64,
    /// Time the previous frame spent in the app's own code (stepping included), ms.
    pub ui_ms: f64,
    /// Frames drawn (every pass of the app's ui, also the ones eframe runs inside an input
    /// event handler).
    pub frames: u64,
    /// The inputs the app has received so far: tests wait on these counters, not on the clock.
    pub inputs: InputStatus,
    /// Robot name.
    pub robot: String,
    /// The robot's description: its source (a preset's table, an imported URDF file).
    pub robot_source: Option<String>,
    /// Each joint's name (a URDF joint name, or "joint i").
    pub joint_names: Vec<String>,
    /// Each slider's range in degrees (the joint limits, ±360° for unlimited joints).
    pub ranges_deg: Vec<[f64; 2]>,
    /// The permalink hash of the robot, θ and locks (what *Copy link* copies, without `#`).
    pub link: String,
    /// How much of the 3D view the arm fills: the largest |x| or |y| of its points in
    /// normalised device coordinates (1 = the edge of the view).
    pub view_extent: f32,
    /// The URDF chain picker, while it is open.
    pub chain_picker: Option<PickerStatus>,
    /// `"wgpu:<backend>"` or `"none"` (flat fallback).
    pub renderer: String,
    /// Screen rectangles of the joint sliders, in CSS pixels.
    pub sliders: Vec<RectPx>,
    /// Screen rectangle of the play / pause button.
    pub play: Option<RectPx>,
    /// Screen rectangle of the 3D view.
    pub view: Option<RectPx>,
    /// Screen rectangles of the joints' lock toggles.
    pub locks: Vec<RectPx>,
    /// Screen rectangles of the preset buttons.
    pub presets: Vec<RectPx>,
    /// Screen rectangles of the "Load…", "Save JSON…" and "Save as URDF…" buttons.
    pub files: Option<[RectPx; 3]>,
    /// The robot panel's status line (`Ok` text or `Err` text).
    pub file_status: Option<String>,
    /// Kernel throughput, when the page asked for it with `?kernelbench`.
    pub kernel_bench: Option<crate::diagnostics::kernel_bench::KernelBench>,
    /// The volume view's draw cost, when the page asked for it with `?volumebench`.
    pub volume_bench: Option<crate::diagnostics::volume_bench::VolumeBench>,
    /// Notice shown to the user (for example a discarded saved state).
    pub notice: Option<String>,
    /// The self-motion's finish message, once it has finished.
    pub finish: Option<String>,
    /// Screen rectangle of the top bar's "Analyses" button.
    pub analysis_open: Option<RectPx>,
    /// Screen rectangle of the Analyses window's run button (when the window is open).
    pub analysis_start: Option<RectPx>,
    /// Screen rectangle of its cancel button (while a run is going).
    pub analysis_cancel: Option<RectPx>,
    /// Screen rectangle of its 3-D volume tab (when the window is open).
    pub analysis_volume_tab: Option<RectPx>,
    /// The last analysis run, if any.
    pub analysis: Option<AnalysisStatus>,
    /// The Manifold window's last trace: `{state, points, closed, k_max, components, …}`.
    pub manifold: Option<ManifoldStatus>,
    /// Screen rectangle of the top bar's "Compare" button.
    pub compare_open: Option<RectPx>,
    /// Screen rectangle of the Compare window's Run button (when the window is open).
    pub compare_run: Option<RectPx>,
    /// The Compare window: `{open, state, done, total, arms: [{name, k_median, …}]}`.
    pub compare: CompareStatus,
    /// The Manifold toggle in the top bar.
    pub manifold_open: Option<RectPx>,
    /// The Manifold window's Trace button (while the window is open).
    pub manifold_trace: Option<RectPx>,
    /// The Manifold window's plot frame (once traced, while open).
    pub manifold_plot: Option<RectPx>,
    /// The tool point in the world, metres.
    pub tool_position: [f64; 3],
    /// The tool frame's rotation in the world (rows).
    pub tool_rotation: [[f64; 3]; 3],
    /// Each bar of the fσm chart on screen (joint 1 first).
    pub failure_bars: Vec<RectPx>,
    /// The velocity ellipsoids in the 3D view.
    pub ellipsoids: EllipsoidStatus,
    /// The workspace volume in the 3D view, when something is loaded or run.
    pub volume: Option<VolumeStatus>,
    /// The Analyses window's *Load results…* button (its 3-D volume tab, while open).
    pub volume_load: Option<RectPx>,
    /// Its *Save PNG…* button (while a volume is shown).
    pub volume_png: Option<RectPx>,
}

/// Counters of the inputs the app has received and of the file operations it started, so
/// that a test can tell whether an input arrived (and retry only when it did not) instead of
/// guessing from the clock. Counted in the frame that handled them.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct InputStatus {
    /// The pointer's latest position, CSS pixels (`null` before it first moves in).
    pub pointer: Option<[f32; 2]>,
    /// Primary-button presses.
    pub presses: u64,
    /// Primary-button releases.
    pub releases: u64,
    /// Of those, the ones egui took as clicks (a release soon and close enough to its press).
    pub clicks: u64,
    /// Where the last click was, CSS pixels.
    pub last_click: Option<[f32; 2]>,
    /// Key presses (repeats not counted).
    pub keys: u64,
    /// Files dropped onto the window or the page.
    pub drops: u64,
    /// File pickers (dialogs natively) the app opened.
    pub pickers: u64,
    /// Files that arrived from a picker or a drop and reached the app.
    pub loads: u64,
    /// Files the app offered for saving (browser downloads; save dialogs natively).
    pub downloads: u64,
}

impl InputStatus {
    /// Counts this pass's inputs (`input`: the pass's input state).
    pub fn count(&mut self, input: &egui::InputState) {
        use egui::{Event, PointerButton};
        for event in &input.events {
            match event {
                Event::PointerButton {
                    button: PointerButton::Primary,
                    pressed,
                    ..
                } => {
                    if *pressed {
                        self.presses += 1;
                    } else {
                        self.releases += 1;
                    }
                }
                Event::Key {
                    pressed: true,
                    repeat: false,
                    ..
                } => self.keys += 1,
                _ => {}
            }
        }
        if input.pointer.primary_clicked() {
            self.clicks += 1;
            self.last_click = input.pointer.interact_pos().map(|p| [p.x, p.y]);
        }
        if let Some(p) = input.pointer.latest_pos() {
            self.pointer = Some([p.x, p.y]);
        }
        self.drops += input.raw.dropped_files.len() as u64;
    }

    /// These counts with the file counters of [`crate::state::file_io`] as they stand now (at the
    /// end of a frame, after its ui opened pickers or offered downloads).
    pub fn with_files(mut self) -> Self {
        let files = crate::state::file_io::counts();
        self.pickers = files.pickers;
        self.loads = files.loads;
        self.downloads = files.downloads;
        self
    }
}

/// The workspace volume drawn in the 3D view ([`crate::view3d::volume_view`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VolumeStatus {
    /// Where the points came from (a file name, or the run).
    pub source: String,
    /// "samples", "slice" or "volume".
    pub kind: String,
    /// Points in the source.
    pub points: usize,
    /// Of those, still estimated from coarser cells (a grid in progress, drawn faded).
    pub estimated: usize,
    /// Boxes that pass the threshold and the clipping plane.
    pub drawn: usize,
    /// Boxes drawn in the 3D view last frame (0 when hidden).
    pub cells_drawn: usize,
    /// The quantity shown.
    pub quantity: String,
    /// The threshold, %.
    pub threshold_pct: f64,
    /// The clipping plane, when on: axis ("x", "y", "z") and offset, m.
    pub clip: Option<(String, f64)>,
    /// The last load, refusal or export message.
    pub message: Option<String>,
}

/// The velocity ellipsoids drawn at the tool point ([`crate::view3d::ellipsoids`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EllipsoidStatus {
    /// How many are drawn (0 when off, else 2: ᶠJ's and J's).
    pub shown: usize,
    /// "translational" or "rotational".
    pub motion: String,
    /// The failed joint F of the ᶠJ ellipsoid (1-based).
    pub failure: Option<usize>,
    /// The failure pinned by a click on its bar (1-based).
    pub pinned: Option<usize>,
    /// J's drawn semi-axes, metres, largest first.
    pub semi_axes_m: Option<[f32; 3]>,
    /// ᶠJ's drawn semi-axes, metres, largest first.
    pub failure_semi_axes_m: Option<[f32; 3]>,
}

/// The Compare window and its last run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompareStatus {
    /// Whether the window is shown.
    pub open: bool,
    /// "idle" (no run yet), "running", "finished", "cancelled" or "failed".
    pub state: String,
    /// Units done.
    pub done: usize,
    /// Units in all.
    pub total: usize,
    /// The finished arms, in the order compared.
    pub arms: Vec<CompareArmStatus>,
}

/// One finished arm of the comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompareArmStatus {
    /// The robot's name.
    pub name: String,
    /// Median K (eq. 3) over the samples.
    pub k_median: f64,
    /// Whether K is zero to machine precision at every sample.
    pub structural_zero: bool,
    /// The joint (1-based) whose failure gives that zero.
    pub structural_joint: Option<usize>,
}

/// The URDF chain picker's state.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct PickerStatus {
    /// The URDF file.
    pub file: String,
    /// The chosen base link.
    pub base: String,
    /// The tip links offered, most joints first.
    pub tips: Vec<String>,
    /// The chosen tip link.
    pub tip: Option<String>,
    /// Why the last chosen chain did not load.
    pub error: Option<String>,
}

/// Where the last analysis run stands.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct AnalysisStatus {
    /// "trajectory", "slice" or "sigma_ave".
    pub kind: String,
    /// "running", "finished" or "cancelled".
    pub state: String,
    /// Units done.
    pub done: usize,
    /// Units in all.
    pub total: usize,
    /// Runs started so far: tells a rerun that ended like the last one from no run.
    pub runs: u64,
}

/// A rectangle as [`RectPx`].
pub fn rect_px(r: egui::Rect) -> RectPx {
    [r.min.x, r.min.y, r.width(), r.height()]
}

/// Writes the status into the page (web); does nothing natively.
pub fn publish(status: &Status) {
    #[cfg(target_arch = "wasm32")]
    {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let el = document.get_element_by_id(ELEMENT_ID).or_else(|| {
            let el = document.create_element("pre").ok()?;
            el.set_id(ELEMENT_ID);
            let _ = el.set_attribute("hidden", "");
            document.body()?.append_child(&el).ok()?;
            Some(el)
        });
        if let Some(el) = el {
            el.set_text_content(Some(&serde_json::to_string(status).unwrap_or_default()));
        }
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = status;
    }
}

/// The Manifold window's state for the status element.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ManifoldStatus {
    /// "tracing", "done", "stale" (the pose, robot or locks changed since) or "failed".
    pub state: String,
    /// Points of the component shown (the one through the traced configuration at first).
    pub points: usize,
    /// Whether it is a closed loop.
    pub closed: bool,
    /// Its largest K (refined on the manifold).
    pub k_max: f64,
    /// Its joint-space length, rad.
    pub length: f64,
    /// Components found for the pose.
    pub components: usize,
    /// The shown component (0-based).
    pub shown: usize,
    /// Arc length of the marked current point, when the arm is on the shown component.
    pub current_s: Option<f64>,
    /// Seconds the trace took.
    pub seconds: Option<f64>,
    /// Ghost arms drawn in the 3D view.
    pub ghosts: usize,
    /// Whether the arm is gliding along the manifold to a clicked point.
    pub gliding: bool,
    /// While tracing, the points traced so far of the curve in progress (0 once done).
    pub partial_points: usize,
}
