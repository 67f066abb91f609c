//! What only the status JSON, the in-app benchmarks and the smoke test read, kept out of the
//! app's own state: the frame count and times, the inputs received, where the controls went
//! on screen (recorded by the panels as they draw), the benchmarks' runs, the smoke test's
//! exit and the status last published.

use egui::Rect;

use super::kernel_bench::{self, KernelBench};
use super::smoke::Smoke;
use super::volume_bench::{self, VolumeBenchRun};
use super::web_status::{InputStatus, Status};
use crate::view3d::volume_view::VolumeView;
use ftarm::model::robot::Robot;

/// Where this frame's controls went on screen (CSS points), for the status.
#[derive(Debug, Default)]
pub struct Rects {
    /// The joint sliders.
    pub sliders: Vec<Rect>,
    /// The lock toggles.
    pub locks: Vec<Rect>,
    /// The play button.
    pub play: Option<Rect>,
    /// The 3D view.
    pub view: Option<Rect>,
    /// The top bar's *Analyses*, *Manifold* and *Compare* buttons.
    pub analyses_button: Option<Rect>,
    /// See [`Rects::analyses_button`].
    pub manifold_button: Option<Rect>,
    /// See [`Rects::analyses_button`].
    pub compare_button: Option<Rect>,
    /// The fσm chart's bars, joint 1 first.
    pub failure_bars: Vec<Rect>,
    /// *Load results…* and *Save PNG…* of the 3-D volume, when on screen.
    pub volume_load: Option<Rect>,
    /// See [`Rects::volume_load`].
    pub volume_png: Option<Rect>,
}

/// The diagnostics of a running app.
#[derive(Debug)]
pub struct Diagnostics {
    /// Frames drawn (every pass of the app's ui).
    pub frames: u64,
    /// The renderer: `wgpu:vulkan`, `wgpu:gl`, … or `none`.
    pub renderer: String,
    /// The inputs the app received.
    pub inputs: InputStatus,
    /// The last frame's duration, s.
    pub frame_dt: f64,
    /// How long the last frame's ui pass took, ms.
    pub ui_ms: f64,
    /// Where the controls went this frame.
    pub rects: Rects,
    /// `?kernelbench`'s figures, once run.
    pub kernel_bench: Option<KernelBench>,
    /// `?volumebench`'s run.
    pub volume_bench: Option<VolumeBenchRun>,
    /// The smoke test's exit.
    pub smoke: Smoke,
    /// The status as last published.
    pub status: Option<Status>,
}

impl Default for Diagnostics {
    fn default() -> Self {
        Self {
            frames: 0,
            renderer: "none".to_owned(),
            inputs: InputStatus::default(),
            frame_dt: 0.0,
            ui_ms: 0.0,
            rects: Rects::default(),
            kernel_bench: None,
            volume_bench: None,
            smoke: Smoke::default(),
            status: None,
        }
    }
}

impl Diagnostics {
    /// A new frame: counts it and its inputs and keeps its duration.
    pub fn on_frame_start(&mut self, ctx: &egui::Context) {
        self.frames += 1;
        ctx.input(|i| self.inputs.count(i));
        self.frame_dt = f64::from(ctx.input(|i| i.unstable_dt));
        self.rects = Rects::default();
    }

    /// The benchmarks the URL asks for (`?kernelbench`, `?volumebench`): started on the third
    /// frame on `robot` (the volume bench fills `volume`), then the volume bench's frame.
    pub fn benchmarks(&mut self, ctx: &egui::Context, robot: &Robot, volume: &mut VolumeView) {
        if self.frames == 3 && kernel_bench::requested() {
            self.kernel_bench = Some(kernel_bench::run(robot));
        }
        if self.frames == 3
            && let Some(n) = volume_bench::requested()
        {
            let radius = ftarm::solvers::sampling::reach_bound(robot);
            let centre = robot.base().translation.into();
            self.volume_bench = Some(VolumeBenchRun::start(volume, n, radius, centre));
        }
        if let Some(b) = &mut self.volume_bench
            && !b.figures.done
        {
            b.on_frame(volume, self.frame_dt, self.ui_ms);
            ctx.request_repaint();
        }
    }
}
