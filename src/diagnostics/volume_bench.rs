//! The draw cost of the volume view: a synthetic grid of about N cells inside the
//! ball (10⁵ by default) with shares that vary smoothly over it is put in the 3D view, and
//! the app measures how long building its boxes takes (filter, colour, sort far to near) and
//! how long frames take with the volume shown and then hidden. The page asks for it with
//! `?volumebench` (or `?volumebench=N`); natively the `FTARM_VOLUME_BENCH` environment
//! variable (N) does, with `FTARM_EXIT_AFTER_FRAMES`. The figures go to the status
//! element (`volume_bench`) and, natively, to standard output.

use std::sync::Arc;

use ftarm::analysis::workspace_cloud::{CloudPoint, CloudSource, WorkspaceCloud};
use serde::Serialize;
use web_time::Instant;

use crate::view3d::volume_view::{VolumeSource, VolumeView};

/// Cells when N is not given.
pub const DEFAULT_CELLS: usize = 100_000;
/// Frames timed with the volume shown, then as many hidden.
pub const FRAMES: usize = 24;

/// N, when the benchmark was asked for.
pub fn requested() -> Option<usize> {
    #[cfg(target_arch = "wasm32")]
    let text = web_sys::window()
        .and_then(|w| w.location().search().ok())
        .filter(|q| q.contains("volumebench"))
        .map(|q| {
            q.split(['?', '&'])
                .find_map(|kv| kv.strip_prefix("volumebench="))
                .unwrap_or_default()
                .to_owned()
        });
    #[cfg(not(target_arch = "wasm32"))]
    let text = std::env::var("FTARM_VOLUME_BENCH").ok();
    text.map(|t| t.parse().unwrap_or(DEFAULT_CELLS).clamp(1, 2_000_000))
}

/// About `n` grid cells inside the ball of `radius` about `centre` (the cube's side is chosen
/// so that the ball holds `n`), each with shares that vary smoothly with the position.
pub fn synthetic_cloud(n: usize, radius: f64, centre: [f64; 3]) -> WorkspaceCloud {
    let side = ((n as f64) * 6.0 / std::f64::consts::PI)
        .cbrt()
        .ceil()
        .max(1.0) as usize;
    let h = 2.0 * radius / side as f64;
    let mut points = Vec::with_capacity(n + n / 8);
    for k in 0..side {
        for j in 0..side {
            for i in 0..side {
                let p = [i, j, k].map(|c| -radius + (c as f64 + 0.5) * h);
                let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() / radius;
                if r > 1.0 {
                    continue;
                }
                let reach = 100.0 * (1.0 - r * r);
                points.push(CloudPoint {
                    position: [p[0] + centre[0], p[1] + centre[1], p[2] + centre[2]],
                    reach_pct: reach,
                    ft_global_pct: Some(reach * (0.5 + 0.5 * (3.0 * p[0] / radius).cos())),
                    ft_local_pct: Some(0.3 * reach),
                    estimated: false,
                });
            }
        }
    }
    WorkspaceCloud {
        source: CloudSource::Volume,
        cell_size: h,
        radius,
        centre,
        orientations: 1,
        threshold: 0.2,
        points,
    }
}

/// The figures.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VolumeBench {
    /// Cells drawn.
    pub cells: usize,
    /// Building the boxes once (filter, colour, sort), ms: the cost when the source, an
    /// option or the view's octant changes.
    pub batch_ms: f64,
    /// Mean frame time with the volume shown, ms.
    pub frame_ms_shown: f64,
    /// Mean frame time with it hidden, ms.
    pub frame_ms_hidden: f64,
    /// Mean time of the app's own ui code per frame with the volume shown, ms.
    pub ui_ms_shown: f64,
    /// The same, hidden.
    pub ui_ms_hidden: f64,
    /// All frames timed.
    pub done: bool,
}

/// A benchmark in progress.
#[derive(Debug, Clone)]
pub struct VolumeBenchRun {
    /// The figures so far.
    pub figures: VolumeBench,
    frame_dt: Vec<f64>,
    ui_ms: Vec<f64>,
}

fn mean(xs: &[f64]) -> f64 {
    xs.iter().sum::<f64>() / xs.len().max(1) as f64
}

impl VolumeBenchRun {
    /// Puts the synthetic grid of about `n` cells in `view` and times its boxes' build.
    pub fn start(view: &mut VolumeView, n: usize, radius: f64, centre: [f64; 3]) -> Self {
        let cloud = synthetic_cloud(n, radius, centre);
        view.show = true;
        view.set_source(VolumeSource {
            cloud: Arc::new(cloud),
            label: format!("draw-cost benchmark, {n} cells"),
            design_point: None,
        });
        // The build is timed from three eyes in different octants (a rebuild each).
        let eyes = [[1.0, 1.0, 1.0], [-1.0, 1.0, 1.0], [-1.0, -1.0, 1.0]];
        let t0 = Instant::now();
        let mut cells = 0;
        for e in eyes {
            let eye = glam::Vec3::from(e) * (10.0 * radius as f32);
            cells = view.batch(eye).map_or(0, |b| b.cells.len());
        }
        let batch_ms = t0.elapsed().as_secs_f64() * 1e3 / eyes.len() as f64;
        Self {
            figures: VolumeBench {
                cells,
                batch_ms,
                frame_ms_shown: 0.0,
                frame_ms_hidden: 0.0,
                ui_ms_shown: 0.0,
                ui_ms_hidden: 0.0,
                done: false,
            },
            frame_dt: Vec::new(),
            ui_ms: Vec::new(),
        }
    }

    /// Records a frame (its duration, s, and the app's ui time, ms); hides the volume after
    /// [`FRAMES`] frames and finishes after as many more.
    pub fn on_frame(&mut self, view: &mut VolumeView, frame_dt: f64, ui_ms: f64) {
        if self.figures.done {
            return;
        }
        self.frame_dt.push(frame_dt * 1e3);
        self.ui_ms.push(ui_ms);
        // The first frame of each half still carries the previous state: skip it.
        let n = self.frame_dt.len();
        if n == FRAMES {
            self.figures.frame_ms_shown = mean(&self.frame_dt[1..]);
            self.figures.ui_ms_shown = mean(&self.ui_ms[1..]);
            view.show = false;
        } else if n == 2 * FRAMES {
            self.figures.frame_ms_hidden = mean(&self.frame_dt[FRAMES + 1..]);
            self.figures.ui_ms_hidden = mean(&self.ui_ms[FRAMES + 1..]);
            self.figures.done = true;
            view.show = true;
        }
    }
}
