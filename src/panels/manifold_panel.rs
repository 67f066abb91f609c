//! The Manifold window: the whole self-motion manifold through the current
//! configuration, traced by the core's [`ManifoldJob`] (§IV's contrast: ∇K tracking on one
//! manifold, eq. 8, against jumps between manifolds). K (eq. 3), I (eq. 7) and ρK + I are
//! plotted against the joint-space arc length s with the current point marked; a click or drag
//! on the plot moves the arm to that traced point, gliding through the traced points between
//! ([`Glide`]: every traced point holds the pose to 1e-10), a button glides to the loop's best
//! K, and the other components of the same pose
//! are listed with their best K and a jump. A pose, robot or lock change makes the trace
//! stale (shown, not silently kept).
//!
//! The trace is the core's resumable [`ManifoldJob`] (the same units as `trace_manifold`, so
//! the same result): natively a thread steps it and publishes the partial curve at most every
//! [`SNAPSHOT_MS`]; in the browser (and with [`ManifoldPanel::set_threaded`]`(false)`) it is
//! stepped on the UI thread for [`crate::runs::analysis_runner::slice_budget_ms`] per frame (half
//! the frame's duration, 12–60 ms), as the Analyses window's runs are. Either way K against s of the
//! points traced so far is drawn while the loop grows ("tracing… N points").

use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex};

use egui::{RichText, Ui};
use egui_plot::{Legend, Line, Plot, PlotPoints, PlotTransform, Points, VLine};

use crate::diagnostics::web_status::ManifoldStatus;
use crate::panels::manifold_glide::Glide;
use crate::runs::analysis_runner::SNAPSHOT_MS;
use crate::state::model::ArmModel;
use crate::style::palette;
use crate::view3d::arm_view::Ghost;
use ftarm::analysis::self_motion_manifold::ManifoldJob;
use ftarm::analysis::self_motion_manifold::{
    Manifold, ManifoldComponent, ManifoldConfig, ManifoldPoint,
};
use ftarm::job::Job as _;
use ftarm::model::robot::Robot;
use ftarm::reference::kinematics::end_frame;
use ftarm::solvers::sampling::config_distance;
use ftarm::spatial::frame::Frame;

/// Accessible name of the top bar's button that opens the window.
pub const OPEN: &str = "manifold";
/// Accessible name of the trace button.
pub const TRACE: &str = "manifold trace";
/// Accessible name of "Go to the best K on this manifold".
pub const BEST: &str = "manifold best";
/// IK starts searching for the other components of the pose.
pub const STARTS: usize = 16;
/// A pose further than this (m, and rotation-matrix entries) from the traced one is stale.
pub const STALE_TOLERANCE: f64 = 1e-7;
/// The current configuration is marked on a component passing within this (rad).
pub const ON_CURVE: f64 = 0.2;

/// Accessible name of the jump button of component `i` (0-based).
pub fn jump_name(i: usize) -> String {
    format!("manifold jump {}", i + 1)
}

/// What a trace publishes: the partial curve so far and, once finished, the result.
#[derive(Debug, Default)]
struct Published {
    partial: Vec<ManifoldPoint>,
    result: Option<Result<Manifold, String>>,
}

type Slot = Arc<Mutex<Published>>;

/// One trace: what it was traced for, the job when time-sliced on the UI thread, the partial
/// curve so far and its result (once there).
#[derive(Debug)]
struct Trace {
    robot: Robot,
    locked: Vec<usize>,
    pose: Frame,
    slot: Slot,
    /// The job, when it is stepped by [`ManifoldPanel::on_frame`] (browser, or not threaded).
    sliced: Option<Box<ManifoldJob>>,
    /// The points traced so far of the curve in progress (the last curve's while the IK
    /// starts run), for drawing.
    partial: Arc<Vec<ManifoldPoint>>,
    done: Option<Result<Arc<Manifold>, String>>,
    cancel: Arc<AtomicBool>,
    started: web_time::Instant,
    seconds: Option<f64>,
}

impl Trace {
    fn result(&self) -> Option<Result<Arc<Manifold>, String>> {
        self.done.clone()
    }
}

impl Drop for Trace {
    fn drop(&mut self) {
        self.cancel
            .store(true, std::sync::atomic::Ordering::Relaxed);
    }
}

/// Units of `job` for up to `budget_ms` (at least one), the partial curve published (when not
/// empty) and the result once finished; a panic in a unit is caught and published as the
/// failure (natively; in wasm a panic aborts). Returns whether units remain.
fn advance(job: &mut ManifoldJob, slot: &Slot, budget_ms: f64) -> bool {
    let t0 = web_time::Instant::now();
    let stepped = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        while job.step() {
            if t0.elapsed().as_secs_f64() * 1e3 >= budget_ms {
                return (true, job.partial());
            }
        }
        (false, Vec::new())
    }));
    let Ok(mut out) = slot.lock() else {
        return false;
    };
    match stepped {
        Ok((true, partial)) => {
            if !partial.is_empty() {
                out.partial = partial;
            }
            true
        }
        Ok((false, _)) => {
            out.result = Some(
                job.result()
                    .cloned()
                    .ok_or_else(|| "the trace ended without a result".to_owned()),
            );
            false
        }
        Err(_) => {
            out.result = Some(Err("the trace failed (panic)".to_owned()));
            false
        }
    }
}

/// Steps `job` to its end on a background thread, publishing the partial curve at most every
/// [`SNAPSHOT_MS`] and asking `ctx` to repaint; stops when `cancel` is raised.
fn spawn(mut job: Box<ManifoldJob>, slot: Slot, cancel: Arc<AtomicBool>, ctx: egui::Context) {
    let failed = slot.clone();
    let body = move || {
        while !cancel.load(std::sync::atomic::Ordering::Relaxed) {
            let more = advance(&mut job, &slot, SNAPSHOT_MS);
            ctx.request_repaint();
            if !more {
                break;
            }
        }
    };
    let spawned = std::thread::Builder::new()
        .name("ftarm-manifold".to_owned())
        .spawn(body);
    if let Err(e) = spawned
        && let Ok(mut s) = failed.lock()
    {
        s.result = Some(Err(format!("cannot start the trace thread: {e}")));
    }
}

/// Ghost arms drawn along the shown component (besides the best one).
pub const GHOSTS: usize = 12;

/// The window.
#[derive(Debug)]
pub struct ManifoldPanel {
    /// Whether the window is shown.
    pub open: bool,
    /// Also plot every ᶠσm.
    pub show_sigma: bool,
    /// Draw ghost arms along the shown component in the 3D view.
    pub show_ghosts: bool,
    threaded: bool,
    /// A fixed budget per frame (tests), else the Analyses window's by frame time.
    frame_budget_ms: Option<f64>,
    trace: Option<Trace>,
    shown: usize,
    transform: Option<PlotTransform>,
    trace_button: Option<egui::Rect>,
    glide: Option<Glide>,
}

impl Default for ManifoldPanel {
    fn default() -> Self {
        Self {
            open: false,
            show_sigma: false,
            show_ghosts: true,
            threaded: cfg!(not(target_arch = "wasm32")),
            frame_budget_ms: None,
            trace: None,
            shown: 0,
            transform: None,
            trace_button: None,
            glide: None,
        }
    }
}

impl ManifoldPanel {
    /// Traces on the UI thread even natively (tests).
    pub fn set_threaded(&mut self, threaded: bool) {
        self.threaded = threaded;
    }

    /// How long a time-sliced trace is stepped per frame, ms (by default
    /// [`crate::runs::analysis_runner::slice_budget_ms`] of the frame time; 0: one unit a frame,
    /// which makes the frames of a trace deterministic for tests; not finite: the default).
    pub fn set_frame_budget_ms(&mut self, ms: f64) {
        self.frame_budget_ms = ms.is_finite().then(|| ms.max(0.0));
    }

    /// Traces the manifold through `model`'s configuration with ρ = `rho` (replacing a trace
    /// in progress).
    pub fn start(&mut self, model: &ArmModel, rho: f64, ctx: &egui::Context) {
        self.trace = None;
        self.shown = 0;
        let robot = model.robot().clone();
        let theta = model.theta().to_vec();
        let locked = model.locked_indices();
        let config = ManifoldConfig {
            rho,
            starts: STARTS,
            locked: locked.clone(),
            ..ManifoldConfig::default()
        };
        let mut trace = Trace {
            pose: end_frame(&robot, &theta),
            robot: robot.clone(),
            locked,
            slot: Arc::new(Mutex::new(Published::default())),
            sliced: None,
            partial: Arc::new(Vec::new()),
            done: None,
            cancel: Arc::new(AtomicBool::new(false)),
            started: web_time::Instant::now(),
            seconds: None,
        };
        match ManifoldJob::new(&robot, &theta, &config) {
            Err(e) => {
                if let Ok(mut s) = trace.slot.lock() {
                    s.result = Some(Err(e.to_string()));
                }
            }
            Ok(job) if self.threaded && cfg!(not(target_arch = "wasm32")) => spawn(
                Box::new(job),
                trace.slot.clone(),
                trace.cancel.clone(),
                ctx.clone(),
            ),
            Ok(job) => trace.sliced = Some(Box::new(job)),
        }
        self.trace = Some(trace);
        self.poll();
    }

    /// Steps a time-sliced trace for its budget of the last frame's duration `frame_dt`
    /// (seconds) and picks up its partial curve and result (a threaded trace's too); called
    /// every frame.
    pub fn on_frame(&mut self, ctx: &egui::Context, frame_dt: f64) {
        let budget = self
            .frame_budget_ms
            .unwrap_or_else(|| crate::runs::analysis_runner::slice_budget_ms(frame_dt));
        if let Some(t) = &mut self.trace
            && let Some(job) = &mut t.sliced
            && !advance(job, &t.slot, budget)
        {
            t.sliced = None;
        }
        self.poll();
        if self.is_tracing() {
            ctx.request_repaint();
        }
    }

    fn poll(&mut self) {
        let Some(t) = &mut self.trace else {
            return;
        };
        if t.done.is_some() {
            return;
        }
        let Ok(mut s) = t.slot.lock() else {
            return;
        };
        if !s.partial.is_empty() {
            t.partial = Arc::new(std::mem::take(&mut s.partial));
        }
        if let Some(r) = s.result.take() {
            drop(s);
            t.seconds = Some(t.started.elapsed().as_secs_f64());
            t.done = Some(r.map(Arc::new));
            t.partial = Arc::new(Vec::new());
        }
    }

    /// The points traced so far of the curve in progress while tracing (empty otherwise).
    pub fn partial(&self) -> Arc<Vec<ManifoldPoint>> {
        self.trace
            .as_ref()
            .map_or_else(|| Arc::new(Vec::new()), |t| t.partial.clone())
    }

    /// The ghost arms of the shown component while the window is open: [`GHOSTS`] poses
    /// evenly spaced in arc length, and its best K; none while stale or off.
    pub fn ghosts(&self, model: &ArmModel) -> Vec<Ghost> {
        if !(self.open && self.show_ghosts) || self.is_stale(model) {
            return Vec::new();
        }
        let Some(m) = self.manifold() else {
            return Vec::new();
        };
        let Some(c) = m.components.get(self.shown).filter(|c| c.points.len() > 1) else {
            return Vec::new();
        };
        let length = c.length();
        let mut ghosts: Vec<Ghost> = (0..GHOSTS)
            .map(|k| {
                let s = length * k as f64 / GHOSTS as f64;
                let i = c
                    .points
                    .partition_point(|p| p.s < s)
                    .min(c.points.len() - 1);
                Ghost {
                    theta: c.points[i].theta.clone(),
                    best: false,
                }
            })
            .collect();
        ghosts.dedup();
        ghosts.push(Ghost {
            theta: c.best.theta.clone(),
            best: true,
        });
        ghosts
    }

    /// Whether the arm is gliding along the manifold to a clicked point.
    pub fn is_gliding(&self) -> bool {
        self.glide.is_some()
    }

    /// The next configuration of a glide in progress after `dt` seconds, if any; a glide ends
    /// at its point, or when the arm was moved some other way meanwhile (a slider, a preset).
    pub fn advance_glide(&mut self, model: &ArmModel, dt: f64) -> Option<Vec<f64>> {
        let stale = self.is_stale(model);
        let glide = self.glide.as_mut()?;
        if !glide.holds(model.theta()) || stale {
            self.glide = None;
            return None;
        }
        let (theta, done) = glide.advance(dt);
        if done {
            self.glide = None;
        }
        Some(theta)
    }

    /// Whether a trace is running.
    pub fn is_tracing(&self) -> bool {
        self.trace.as_ref().is_some_and(|t| t.done.is_none())
    }

    /// The traced manifold, once there.
    pub fn manifold(&self) -> Option<Arc<Manifold>> {
        self.trace.as_ref()?.result()?.ok()
    }

    /// Seconds the last trace took.
    pub fn seconds(&self) -> Option<f64> {
        self.trace.as_ref()?.seconds
    }

    /// Whether the arm's pose, robot or locks differ from the traced ones.
    pub fn is_stale(&self, model: &ArmModel) -> bool {
        self.trace.as_ref().is_some_and(|t| {
            if t.robot != *model.robot() || t.locked != model.locked_indices() {
                return true;
            }
            let now = end_frame(model.robot(), model.theta());
            (now.translation - t.pose.translation).amax() > STALE_TOLERANCE
                || (now.rotation - t.pose.rotation).amax() > STALE_TOLERANCE
        })
    }

    /// Where the Trace button and the plot's frame were last drawn (for the status; `None`
    /// while the window is closed or before a trace).
    pub fn rects(&self) -> (Option<egui::Rect>, Option<egui::Rect>) {
        if !self.open {
            return (None, None);
        }
        (
            self.trace_button,
            self.transform.as_ref().map(|t| *t.frame()),
        )
    }

    /// The screen position of the plot point (s, y) as last drawn (tests click there).
    pub fn screen_pos(&self, s: f64, y: f64) -> Option<egui::Pos2> {
        self.transform
            .as_ref()
            .map(|t| t.position_from_point(&egui_plot::PlotPoint::new(s, y)))
    }

    /// The status, once a trace was started; `ghosts_drawn` is the 3D view's count of this
    /// frame's ghost arms (computed once, by the view).
    pub fn status(&self, model: &ArmModel, ghosts_drawn: usize) -> Option<ManifoldStatus> {
        let t = self.trace.as_ref()?;
        let result = t.result();
        let state = match (&result, self.is_stale(model)) {
            (None, _) => "tracing",
            (Some(Err(_)), _) => "failed",
            (Some(Ok(_)), true) => "stale",
            (Some(Ok(_)), false) => "done",
        };
        let m = result.and_then(Result::ok);
        let c = m.as_ref().and_then(|m| m.components.get(self.shown));
        Some(ManifoldStatus {
            state: state.to_owned(),
            points: c.map_or(0, |c| c.points.len()),
            closed: c.is_some_and(|c| c.closed),
            k_max: c.map_or(0.0, |c| c.k_stats().0),
            length: c.map_or(0.0, ManifoldComponent::length),
            components: m.as_ref().map_or(0, |m| m.components.len()),
            shown: self.shown,
            current_s: m
                .as_ref()
                .and_then(|m| nearest(m, model.theta()))
                .filter(|&(c, _, _)| c == self.shown)
                .map(|(c, i, _)| m.as_ref().map_or(0.0, |m| m.components[c].points[i].s)),
            seconds: t.seconds,
            ghosts: ghosts_drawn,
            gliding: self.is_gliding(),
            partial_points: t.partial.len(),
        })
    }

    /// Draws the window (when open) over `area`; returns a configuration to move the arm to
    /// (a traced point: same pose).
    pub fn show(
        &mut self,
        ctx: &egui::Context,
        model: &ArmModel,
        rho: f64,
        area: egui::Rect,
    ) -> Option<Vec<f64>> {
        let mut open = self.open;
        let mut target = None;
        egui::Window::new("Self-motion manifold")
            .open(&mut open)
            .default_size([(area.width() - 20.0).clamp(320.0, 540.0), 560.0])
            .default_pos(area.min + egui::vec2(20.0, 30.0))
            .vscroll(true)
            .show(ctx, |ui| target = self.contents(ui, model, rho));
        self.open = open;
        target
    }

    /// Trace and the display options.
    fn controls(&mut self, ui: &mut Ui, model: &ArmModel, rho: f64) {
        ui.horizontal(|ui| {
            let trace = ui
                .add_enabled(!self.is_tracing(), egui::Button::new("Trace"))
                .on_hover_text("trace the manifold through the current configuration")
                .accessible_name(TRACE);
            self.trace_button = Some(trace.rect);
            if trace.clicked() {
                self.start(model, rho, ui.ctx());
            }
            ui.checkbox(&mut self.show_sigma, "every fσm");
            ui.checkbox(&mut self.show_ghosts, "ghost arms")
                .on_hover_text(format!(
                    "{GHOSTS} translucent poses along the loop in the 3D view, the best K in green"
                ));
        });
    }

    fn contents(&mut self, ui: &mut Ui, model: &ArmModel, rho: f64) -> Option<Vec<f64>> {
        ui.label(
            "Every configuration with the end effector's current pose: one or a few loops for a \
             7-joint arm. Click or drag on the plot to move the arm along the loop (§IV).",
        );
        self.controls(ui, model, rho);
        let Some(trace) = &self.trace else {
            ui.label("Not traced yet.");
            return None;
        };
        let Some(result) = trace.result() else {
            let (partial, secs) = (trace.partial.clone(), trace.started.elapsed().as_secs_f64());
            ui.horizontal(|ui| {
                ui.add(egui::Spinner::new());
                ui.label(format!("tracing… {} points ({secs:.1} s)", partial.len()));
            });
            partial_plot(ui, &partial);
            return None;
        };
        let manifold = match result {
            Ok(m) => m,
            Err(e) => {
                ui.colored_label(palette::WORST, e);
                return None;
            }
        };
        let stale = self.is_stale(model);
        if stale {
            ui.colored_label(
                palette::WORST,
                "stale: the pose (or robot, or locks) changed since this trace; press Trace \
                 (moves to its points are off until then)",
            );
        }
        if let Some(note) = &manifold.note {
            ui.label(RichText::new(note).small());
        }
        let here = nearest(&manifold, model.theta()).filter(|_| !stale);
        if let Some((c, _, _)) = here {
            self.shown = c;
        }
        self.shown = self.shown.min(manifold.components.len().saturating_sub(1));
        let mut target = None;
        let c = manifold.components.get(self.shown)?;
        let (k_max, k_min, k_mean) = c.k_stats();
        ui.label(format!(
            "component {} of {}: {}, {} points, {:.2} rad; K from {:.4} to {:.6} (mean {:.4}); \
             traced in {:.0} ms",
            self.shown + 1,
            manifold.components.len(),
            if c.closed {
                "closed loop".to_owned()
            } else {
                format!(
                    "open arc ({}; {})",
                    c.ends[0].describe(),
                    c.ends[1].describe()
                )
            },
            c.points.len(),
            c.length(),
            k_min,
            k_max,
            k_mean,
            trace.seconds.unwrap_or(0.0) * 1e3
        ));
        let current = here
            .filter(|&(ci, _, _)| ci == self.shown)
            .map(|(_, i, _)| i);
        // From a point of the shown component the arm glides there along the manifold; from
        // elsewhere (another component) it jumps.
        let mut chosen = self
            .plot(ui, c, current)
            .map(|i| (i, c.points[i].theta.clone()));
        if ui
            .button(format!("Go to the best K on this manifold ({k_max:.6})"))
            .accessible_name(BEST)
            .clicked()
        {
            chosen = Some((c.argmax_k(), c.best.theta.clone()));
        }
        if let Some((to, end)) = chosen {
            match current {
                Some(from) if !stale => self.glide = Some(Glide::new(c, from, to, end)),
                _ => target = Some(end),
            }
        }
        if let Some(jump) = self.components_list(ui, &manifold) {
            target = Some(jump);
        }
        // A stale trace's points hold the old pose: moving there would change the pose.
        target.filter(|_| !stale)
    }

    /// The other components of the pose with their best K and a jump; returns where to jump.
    fn components_list(&mut self, ui: &mut Ui, manifold: &Manifold) -> Option<Vec<f64>> {
        let mut target = None;
        if manifold.components.len() > 1 {
            ui.separator();
            ui.label("Components of this pose (IK from seeded starts):");
            for (i, other) in manifold.components.iter().enumerate() {
                ui.horizontal(|ui| {
                    ui.label(format!(
                        "{}: {} points, {}, best K {:.6}",
                        i + 1,
                        other.points.len(),
                        if other.closed { "closed" } else { "open" },
                        other.best.k
                    ));
                    if ui
                        .add_enabled(i != self.shown, egui::Button::new("jump"))
                        .accessible_name(jump_name(i))
                        .clicked()
                    {
                        target = Some(other.best.theta.clone());
                        self.shown = i;
                    }
                });
            }
        }
        target
    }

    /// K, I, ρK + I (and every ᶠσm) against s, the current point marked; returns the index of
    /// the point clicked or dragged to.
    fn plot(
        &mut self,
        ui: &mut Ui,
        c: &ManifoldComponent,
        current: Option<usize>,
    ) -> Option<usize> {
        let line = |f: &dyn Fn(&ManifoldPoint) -> f64| {
            c.points
                .iter()
                .map(|p| [p.s, finite(f(p))])
                .collect::<PlotPoints<'_>>()
        };
        let show_sigma = self.show_sigma;
        let n = c.points.first().map_or(0, |p| p.sigma_fail.len());
        let r = Plot::new("manifold_plot")
            .height(220.0)
            .legend(Legend::default())
            .include_y(0.0)
            .x_axis_label("arc length s (rad)")
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .show(ui, |p| {
                if show_sigma {
                    for f in 0..n {
                        p.line(
                            Line::new(format!("{}σm", f + 1), line(&|q| q.sigma_fail[f]))
                                .color(egui::Color32::from_gray(110))
                                .width(0.8),
                        );
                    }
                }
                p.line(
                    Line::new("K", line(&|q| q.k))
                        .color(palette::K_LINE)
                        .width(2.0),
                );
                p.line(
                    Line::new("I", line(&|q| q.isotropy))
                        .color(palette::BOUND_LINE)
                        .width(1.5),
                );
                p.line(
                    Line::new("ρK + I", line(&|q| q.objective))
                        .color(palette::BEST)
                        .width(1.0),
                );
                if let Some(i) = current {
                    let q = &c.points[i];
                    p.vline(VLine::new("here", q.s).color(palette::WORST));
                    p.points(
                        Points::new("here K", vec![[q.s, finite(q.k)]])
                            .radius(5.0)
                            .color(palette::WORST),
                    );
                }
            });
        self.transform = Some(r.transform);
        let pressed = r.response.clicked() || r.response.dragged();
        let pos = r.response.interact_pointer_pos().filter(|_| pressed)?;
        let s = r.transform.value_from_position(pos).x;
        c.points
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1.s - s).abs().total_cmp(&(b.1.s - s).abs()))
            .map(|(i, _)| i)
    }
}

/// K against s of the points traced so far (while tracing; no interaction).
fn partial_plot(ui: &mut Ui, partial: &[ManifoldPoint]) {
    let k: PlotPoints<'_> = partial.iter().map(|p| [p.s, finite(p.k)]).collect();
    Plot::new("manifold_partial_plot")
        .height(220.0)
        .legend(Legend::default())
        .include_y(0.0)
        .x_axis_label("arc length s from the start (rad)")
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .show(ui, |p| {
            p.line(
                Line::new(format!("K, tracing… {} points", partial.len()), k)
                    .color(palette::K_LINE)
                    .width(2.0),
            );
        });
}

/// The component and point nearest `theta` (angles wrapped), within [`ON_CURVE`].
fn nearest(m: &Manifold, theta: &[f64]) -> Option<(usize, usize, f64)> {
    let mut best: Option<(usize, usize, f64)> = None;
    for (ci, c) in m.components.iter().enumerate() {
        for (i, p) in c.points.iter().enumerate() {
            let d = config_distance(&p.theta, theta);
            if best.is_none_or(|b| d < b.2) {
                best = Some((ci, i, d));
            }
        }
    }
    best.filter(|b| b.2 <= ON_CURVE)
}

fn finite(x: f64) -> f64 {
    if x.is_finite() { x } else { 0.0 }
}
