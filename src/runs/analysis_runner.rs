//! Runs an analysis [`Job`] without blocking the UI: natively on a background thread that
//! publishes a snapshot of the partial result after each unit (at most every
//! [`SNAPSHOT_MS`]), in the browser (one thread) time-sliced, a few milliseconds of units per
//! frame. Either way it can be cancelled between units and the partial result stays.

use ftarm::analysis::AnalysisError;
use ftarm::analysis::compare::CompareJob;
use ftarm::analysis::compare::{ArmComparison, CompareConfig};
use ftarm::analysis::design_search::{SigmaAveConfig, SigmaAveJob, SigmaAveTable};
use ftarm::analysis::slice::{SliceConfig, SliceJob, SliceResult};
use ftarm::analysis::trajectory::{TrajectoryConfig, TrajectoryJob, TrajectoryResult};
use ftarm::analysis::volume::{VolumeConfig, VolumeJob, VolumeResult};
use ftarm::job::Job;
use ftarm::model::robot::Robot;

/// The background thread publishes at most this often, ms.
pub const SNAPSHOT_MS: f64 = 30.0;

/// What to run.
#[derive(Debug, Clone, PartialEq)]
pub enum Spec {
    /// §IV.B–C, Figs. 4 and 7.
    Trajectory(TrajectoryConfig),
    /// Figs. 5, 6 and 8.
    Slice(SliceConfig),
    /// Figs. 5, 6 and 8 as a 3-D grid.
    Volume(VolumeConfig),
    /// §III step 1: the σave table (the paper's a ∈ {1, 2, 3}, d7 = 0 … a by default).
    SigmaAve(SigmaAveConfig),
    /// Arms side by side: the robots, in order, each with its length scale.
    Compare(Vec<Robot>, CompareConfig),
}

/// A (partial) comparison: the finished arms' rows and the arm in progress.
#[derive(Debug, Clone, PartialEq)]
pub struct CompareOutcome {
    /// The finished arms, in the order given: exactly `ftarm compare`'s rows.
    pub rows: Vec<ArmComparison>,
    /// A provisional row of the arm in progress, over its samples so far (its `configs`),
    /// before the optimize run ([`CompareJob::provisional`]); not a final result.
    pub provisional: Option<ArmComparison>,
}

/// A (partial) result.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// A trajectory.
    Trajectory(TrajectoryResult),
    /// A slice.
    Slice(SliceResult),
    /// A 3-D grid.
    Volume(VolumeResult),
    /// The σave table.
    SigmaAve(SigmaAveTable),
    /// A comparison of arms.
    Compare(CompareOutcome),
}

impl Outcome {
    /// The result as CSV (the same columns as the CLI's `--csv`).
    pub fn to_csv(&self) -> String {
        match self {
            Self::Trajectory(t) => t.to_csv(),
            Self::Slice(s) => s.to_csv(),
            Self::Volume(v) => v.to_csv(),
            Self::SigmaAve(t) => t.to_csv(),
            Self::Compare(c) => ftarm::analysis::compare::to_csv(&c.rows),
        }
    }

    /// A file name for the CSV.
    pub fn file_name(&self) -> String {
        match self {
            Self::Trajectory(t) => format!("trajectory-{}-{}.csv", t.axis, mode_name(t)),
            Self::Slice(s) => format!(
                "slice-{}-{:+.2}.csv",
                s.plane.label().replace('–', ""),
                s.offset
            ),
            Self::Volume(v) => format!("volume-{}.csv", v.resolution),
            Self::SigmaAve(_) => "sigma-ave.csv".to_owned(),
            Self::Compare(_) => "compare.csv".to_owned(),
        }
    }
}

fn mode_name(t: &TrajectoryResult) -> &'static str {
    match t.mode {
        ftarm::analysis::trajectory::Mode::Global => "global",
        ftarm::analysis::trajectory::Mode::Local => "local",
    }
}

/// One of the jobs.
#[derive(Debug)]
pub enum AnyJob {
    /// A trajectory.
    Trajectory(TrajectoryJob),
    /// A slice.
    Slice(SliceJob),
    /// A 3-D grid.
    Volume(VolumeJob),
    /// The σave table.
    SigmaAve(SigmaAveJob),
    /// A comparison of arms.
    Compare(CompareJob),
    /// A job that panics in its unit number `units` (counted from 0): the tests' way to check
    /// that a panic on the analysis thread is caught and shown ([`AnyJob::panicking_after`]).
    #[doc(hidden)]
    Panicking(Box<AnyJob>, usize),
}

impl AnyJob {
    /// Prepares `spec` for `robot` with design configuration `design` (rad); the jobs refuse
    /// what the configs' `check` refuses, as the CLI does.
    pub fn new(spec: &Spec, robot: &Robot, design: &[f64]) -> Result<Self, AnalysisError> {
        Ok(match spec {
            Spec::Trajectory(c) => Self::Trajectory(TrajectoryJob::new(robot, design, c)?),
            Spec::Slice(c) => Self::Slice(SliceJob::new(robot, design, c)?),
            Spec::Volume(c) => Self::Volume(VolumeJob::new(robot, design, c)?),
            Spec::SigmaAve(c) => Self::SigmaAve(SigmaAveJob::with_config(c)?),
            Spec::Compare(robots, c) => Self::Compare(CompareJob::new(robots.clone(), c)?),
        })
    }

    /// This job, made to panic in unit number `units` (for tests of the panic path).
    #[doc(hidden)]
    #[must_use]
    pub fn panicking_after(self, units: usize) -> Self {
        Self::Panicking(Box::new(self), units)
    }

    /// Runs one unit; false once every unit is done.
    fn step(&mut self) -> bool {
        match self {
            Self::Trajectory(j) => j.step(),
            Self::Slice(j) => j.step(),
            Self::Volume(j) => j.step(),
            Self::SigmaAve(j) => j.step(),
            Self::Compare(j) => j.step(),
            Self::Panicking(j, units) => {
                assert!(*units > 0, "injected failure in an analysis unit");
                *units -= 1;
                j.step()
            }
        }
    }

    fn progress(&self) -> (usize, usize) {
        match self {
            Self::Trajectory(j) => (j.done(), j.total()),
            Self::Slice(j) => (j.done(), j.total()),
            Self::Volume(j) => (j.done(), j.total()),
            Self::SigmaAve(j) => (j.done(), j.total()),
            Self::Compare(j) => (j.done(), j.total()),
            Self::Panicking(j, _) => j.progress(),
        }
    }

    /// The result so far.
    pub fn outcome(&self) -> Outcome {
        match self {
            Self::Trajectory(j) => Outcome::Trajectory(j.result()),
            Self::Slice(j) => Outcome::Slice(j.result().clone()),
            Self::Volume(j) => Outcome::Volume(j.result().clone()),
            Self::SigmaAve(j) => Outcome::SigmaAve(j.table()),
            Self::Compare(j) => Outcome::Compare(CompareOutcome {
                rows: j.results().to_vec(),
                provisional: j.provisional(),
            }),
            Self::Panicking(j, _) => j.outcome(),
        }
    }
}

/// The progress and result so far of `job`; `None` if reading them panics (after a unit
/// panicked, the job may be half-updated).
fn snapshot_caught(job: &AnyJob) -> Option<(usize, usize, Outcome)> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let (done, total) = job.progress();
        (done, total, job.outcome())
    }))
    .ok()
}

/// One unit of `job`, with a panic caught and turned into its message (natively; a panic in
/// wasm aborts and the page shows it).
fn step_caught(job: &mut AnyJob) -> Result<bool, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| job.step())).map_err(|e| {
        let what = e
            .downcast_ref::<&str>()
            .map(|s| (*s).to_owned())
            .or_else(|| e.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".to_owned());
        format!("the analysis failed: {what}")
    })
}

/// Time-sliced runs (the browser) do units for at least this long per frame, ms …
pub const FRAME_BUDGET_MS: f64 = 12.0;
/// … and for up to half the last frame's duration, at most this long: a slow (software)
/// renderer then still gives the work a fair share without stalling the UI.
pub const MAX_FRAME_BUDGET_MS: f64 = 60.0;

/// The work a time-sliced run gets in a frame, ms: half the last frame's duration `frame_dt`
/// (seconds), between [`FRAME_BUDGET_MS`] and [`MAX_FRAME_BUDGET_MS`] — a slow (software)
/// renderer then still gives the work a fair share without stalling the UI.
pub fn slice_budget_ms(frame_dt: f64) -> f64 {
    let budget = (0.5 * frame_dt * 1e3).clamp(FRAME_BUDGET_MS, MAX_FRAME_BUDGET_MS);
    if budget.is_finite() {
        budget
    } else {
        FRAME_BUDGET_MS
    }
}

/// Where a run stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunState {
    /// Units remain.
    Running,
    /// Every unit is done.
    Finished,
    /// Stopped by the user; the partial result stays.
    Cancelled,
    /// Stopped by an error (a panic in a unit, or no thread could be started); the partial
    /// result stays and [`Runner::failure`] says what went wrong.
    Failed,
}

impl RunState {
    /// "running", "finished" or "cancelled".
    pub fn name(self) -> &'static str {
        match self {
            Self::Running => "running",
            Self::Finished => "finished",
            Self::Cancelled => "cancelled",
            Self::Failed => "failed",
        }
    }
}

#[derive(Debug)]
struct Snapshot {
    done: usize,
    total: usize,
    outcome: Outcome,
    state: RunState,
    failure: Option<String>,
}

impl Snapshot {
    fn fail(&mut self, message: String) {
        log::error!("{message}");
        self.state = RunState::Failed;
        self.failure = Some(message);
    }
}

#[derive(Debug)]
enum Backend {
    /// Stepped by [`Runner::on_frame`] on the UI thread.
    Sliced(Box<AnyJob>),
    /// Stepped by a background thread.
    #[cfg(not(target_arch = "wasm32"))]
    Thread(std::sync::Arc<std::sync::atomic::AtomicBool>),
}

/// A running (or finished) analysis.
#[derive(Debug)]
pub struct Runner {
    backend: Backend,
    shared: std::sync::Arc<std::sync::Mutex<Snapshot>>,
    started: web_time::Instant,
    elapsed_s: Option<f64>,
}

impl Runner {
    /// Starts `job`: on a background thread natively when `threaded` (the UI is asked to
    /// repaint after each snapshot through `ctx`), else time-sliced by [`Runner::on_frame`].
    pub fn start(job: AnyJob, threaded: bool, ctx: &egui::Context) -> Self {
        let (done, total) = job.progress();
        let shared = std::sync::Arc::new(std::sync::Mutex::new(Snapshot {
            done,
            total,
            outcome: job.outcome(),
            state: RunState::Running,
            failure: None,
        }));
        #[cfg(not(target_arch = "wasm32"))]
        let backend = if threaded {
            Self::spawn(job, &shared, ctx.clone())
        } else {
            Backend::Sliced(Box::new(job))
        };
        #[cfg(target_arch = "wasm32")]
        let backend = {
            let _ = (threaded, ctx);
            Backend::Sliced(Box::new(job))
        };
        Self {
            backend,
            shared,
            started: web_time::Instant::now(),
            elapsed_s: None,
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn spawn(
        mut job: AnyJob,
        shared: &std::sync::Arc<std::sync::Mutex<Snapshot>>,
        ctx: egui::Context,
    ) -> Backend {
        use std::sync::atomic::{AtomicBool, Ordering};
        let cancel = std::sync::Arc::new(AtomicBool::new(false));
        let (flag, out) = (cancel.clone(), shared.clone());
        let body = move || {
            let mut last = web_time::Instant::now();
            loop {
                if flag.load(Ordering::Relaxed) {
                    if let Ok(mut s) = out.lock() {
                        s.state = RunState::Cancelled;
                    }
                    break;
                }
                let more = match step_caught(&mut job) {
                    Ok(more) => more,
                    Err(message) => {
                        let partial = snapshot_caught(&job);
                        if let Ok(mut s) = out.lock() {
                            if let Some((done, total, outcome)) = partial {
                                (s.done, s.total, s.outcome) = (done, total, outcome);
                            }
                            s.fail(message);
                        }
                        ctx.request_repaint();
                        break;
                    }
                };
                if !more || last.elapsed().as_secs_f64() * 1e3 >= SNAPSHOT_MS {
                    last = web_time::Instant::now();
                    let (done, total) = job.progress();
                    let outcome = job.outcome();
                    if let Ok(mut s) = out.lock() {
                        (s.done, s.total, s.outcome) = (done, total, outcome);
                        if !more {
                            s.state = RunState::Finished;
                        }
                    }
                    ctx.request_repaint();
                }
                if !more {
                    break;
                }
            }
        };
        if let Err(e) = std::thread::Builder::new()
            .name("ftarm-analysis".to_owned())
            .spawn(body)
        {
            // No thread: a failed run with the reason, rather than blocking the UI.
            if let Ok(mut s) = shared.lock() {
                s.fail(format!("cannot start the analysis thread: {e}"));
            }
        }
        Backend::Thread(cancel)
    }

    /// Advances a time-sliced run by units for up to `budget_ms` (at least one unit); a
    /// threaded run needs nothing.
    pub fn on_frame(&mut self, budget_ms: f64) {
        let running = self.state() == RunState::Running;
        if let Backend::Sliced(job) = &mut self.backend
            && running
        {
            let t0 = web_time::Instant::now();
            let mut more = Ok(true);
            while more == Ok(true) {
                more = step_caught(job);
                if t0.elapsed().as_secs_f64() * 1e3 >= budget_ms {
                    break;
                }
            }
            let partial = snapshot_caught(job);
            if let Ok(mut s) = self.shared.lock() {
                if let Some((done, total, outcome)) = partial {
                    (s.done, s.total, s.outcome) = (done, total, outcome);
                }
                match more {
                    Ok(true) => {}
                    Ok(false) => s.state = RunState::Finished,
                    Err(message) => s.fail(message),
                }
            }
        }
        if self.elapsed_s.is_none() && self.state() != RunState::Running {
            self.elapsed_s = Some(self.started.elapsed().as_secs_f64());
        }
    }

    /// A frame of a time-sliced run: units for [`slice_budget_ms`] of the last frame's
    /// duration `frame_dt` (seconds), and another frame asked for while it runs (threaded runs
    /// ask from their thread).
    pub fn on_frame_dt(&mut self, ctx: &egui::Context, frame_dt: f64) {
        self.on_frame(slice_budget_ms(frame_dt));
        if self.state() == RunState::Running {
            ctx.request_repaint();
        }
    }

    /// Stops the run after the unit in progress.
    pub fn cancel(&mut self) {
        match &self.backend {
            Backend::Sliced(_) => {
                if let Ok(mut s) = self.shared.lock()
                    && s.state == RunState::Running
                {
                    s.state = RunState::Cancelled;
                }
            }
            #[cfg(not(target_arch = "wasm32"))]
            Backend::Thread(flag) => flag.store(true, std::sync::atomic::Ordering::Relaxed),
        }
    }

    /// Where the run stands.
    pub fn state(&self) -> RunState {
        self.shared.lock().map_or(RunState::Cancelled, |s| s.state)
    }

    /// What stopped a [`RunState::Failed`] run.
    pub fn failure(&self) -> Option<String> {
        self.shared.lock().ok().and_then(|s| s.failure.clone())
    }

    /// Units done and in all.
    pub fn progress(&self) -> (usize, usize) {
        self.shared.lock().map_or((0, 0), |s| (s.done, s.total))
    }

    /// The latest (partial) result.
    pub fn outcome(&self) -> Option<Outcome> {
        self.shared.lock().ok().map(|s| s.outcome.clone())
    }

    /// Seconds since the start (frozen once the run ends).
    pub fn elapsed_s(&self) -> f64 {
        self.elapsed_s
            .unwrap_or_else(|| self.started.elapsed().as_secs_f64())
    }
}

impl Drop for Runner {
    fn drop(&mut self) {
        // A replaced or discarded run stops its thread.
        self.cancel();
    }
}
