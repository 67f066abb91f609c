//! Self-motion controller: drives the eq. 8 [`Stepper`] (`θ̇ = (I − J⁺J)(ρ∇K + ∇I)`), paced
//! by wall-clock time at a joint speed ([`Pace`], [`crate::state::pacing`]) or flat out at a number
//! of steps per frame, keeps the K(t) and I(t) history and the step rate, and hands the shown
//! θ to the [`ArmModel`] so the sliders and the 3D view follow.

use serde::{Deserialize, Serialize};
use web_time::Instant;

use crate::state::model::ArmModel;
pub use crate::state::pacing::Pace;
use crate::state::pacing::{MAX_FRAME_S, Pacer, frame_budget};
use ftarm::stepper::{Finish, StepOutcome, Stepper, StepperConfig};

/// Most history samples kept for the K(t), I(t) plot.
const HISTORY_CAP: usize = 20_000;
/// Stepping may use at most this share of the previous frame's duration...
const FRAME_SHARE: f64 = 0.5;
/// ...but at least this many seconds per frame...
const MIN_BUDGET_S: f64 = 0.004;
/// ...and at most this many (so the UI keeps responding on slow machines).
const MAX_BUDGET_S: f64 = 0.1;
/// Largest steps-per-frame setting.
pub const MAX_STEPS_PER_FRAME: usize = 2000;

/// What a slider drag does while self-motion runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum TakeOver {
    /// Pause the motion; play resumes from the new pose.
    #[default]
    Pause,
    /// Keep running from the new pose (a new end-effector pose to hold).
    Continue,
}

/// The self-motion's settings, saved with the app's [`crate::state::State`]: ρ, the pace and
/// what a slider drag does.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MotionSettings {
    /// ρ of eq. 8.
    pub rho: f64,
    /// How fast the shown motion runs: a joint speed (default) or flat out.
    pub pace: Pace,
    /// Steps per frame in [`Pace::Fast`] (capped by a time budget).
    pub steps_per_frame: usize,
    /// What a slider drag does while running.
    pub takeover: TakeOver,
}

impl Default for MotionSettings {
    fn default() -> Self {
        Self {
            rho: 1.0,
            pace: Pace::default(),
            steps_per_frame: 2,
            takeover: TakeOver::Pause,
        }
    }
}

/// One sample of the history: motion time, step count, K, I.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Seconds of playing since play was first pressed (frame times, each at most
    /// [`MAX_FRAME_S`]).
    pub t: f64,
    /// Steps since play was first pressed (across restarts).
    pub step: f64,
    /// K (eq. 3).
    pub k: f64,
    /// I (eq. 7).
    pub isotropy: f64,
}

/// Play / pause / step / reset state of the self-motion (its settings are the caller's
/// [`MotionSettings`], part of the saved state).
#[derive(Debug)]
pub struct SelfMotion {
    /// ρ of the stepper running (the settings' when it started), for a restart.
    rho: f64,
    /// Benchmark mode: when the motion converges, start again from the start configuration
    /// (so the stepper keeps running while the app draws).
    pub repeat: bool,
    stepper: Option<Stepper>,
    pacer: Option<Pacer>,
    clock: f64,
    running: bool,
    start_theta: Option<Vec<f64>>,
    history: Vec<Sample>,
    total_steps: usize,
    finish: Option<Finish>,
    notice: Option<String>,
    error: Option<String>,
    rate: RateMeter,
    drift: (f64, f64),
}

impl Default for SelfMotion {
    fn default() -> Self {
        Self {
            rho: MotionSettings::default().rho,
            repeat: false,
            stepper: None,
            pacer: None,
            clock: 0.0,
            running: false,
            start_theta: None,
            history: Vec::new(),
            total_steps: 0,
            finish: None,
            notice: None,
            error: None,
            rate: RateMeter::default(),
            drift: (0.0, 0.0),
        }
    }
}

impl SelfMotion {
    /// Whether it is playing.
    pub fn is_running(&self) -> bool {
        self.running
    }

    /// Steps taken since the last reset.
    pub fn total_steps(&self) -> usize {
        self.total_steps
    }

    /// K(t), I(t) samples.
    pub fn history(&self) -> &[Sample] {
        &self.history
    }

    /// How the last run finished, if it did.
    pub fn finish(&self) -> Option<Finish> {
        self.finish
    }

    /// A notice for the user (for example that a slider drag paused the motion).
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    /// The last error (for example an invalid ρ).
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Largest pose drift of the current run: `(m, rad)`.
    pub fn drift(&self) -> (f64, f64) {
        self.drift
    }

    /// Measured steps per second over the last second of running (wall clock, drawing
    /// included).
    pub fn steps_per_second(&self) -> f64 {
        self.rate.rate
    }

    /// Mean time of one stepper step over the last second of running, microseconds.
    pub fn step_micros(&self) -> f64 {
        self.rate.step_us
    }

    /// Whether there is a start configuration to reset to.
    pub fn can_reset(&self) -> bool {
        self.start_theta.is_some()
    }

    fn ensure_stepper(&mut self, model: &ArmModel, rho: f64) -> bool {
        if self.stepper.is_some() {
            return true;
        }
        self.rho = rho;
        let config = StepperConfig {
            rho,
            ..StepperConfig::default()
        };
        match Stepper::new(
            model.robot().clone(),
            model.theta().to_vec(),
            &model.locked_indices(),
            config,
        ) {
            Ok(s) => {
                if self.start_theta.is_none() {
                    self.start_theta = Some(model.theta().to_vec());
                }
                if self.history.is_empty() {
                    self.push_sample(model);
                }
                self.pacer = Some(Pacer::new(
                    model.robot(),
                    model.theta(),
                    *s.target(),
                    &model.locked_indices(),
                ));
                self.stepper = Some(s);
                self.finish = None;
                self.error = None;
                self.drift = (0.0, 0.0);
                true
            }
            Err(e) => {
                self.error = Some(e.to_string());
                self.running = false;
                false
            }
        }
    }

    fn push_sample(&mut self, model: &ArmModel) {
        if self.history.len() >= HISTORY_CAP {
            // Keep every other sample so the plot still spans the whole run.
            let mut keep = false;
            self.history.retain(|_| {
                keep = !keep;
                keep
            });
        }
        let m = model.report();
        self.history.push(Sample {
            t: self.clock,
            step: self.total_steps as f64,
            k: m.k,
            isotropy: m.isotropy,
        });
    }

    /// Starts (or resumes) playing from the model's θ with ρ = `rho`.
    pub fn play(&mut self, model: &ArmModel, rho: f64) {
        self.notice = None;
        if self.finish.is_some() {
            // A finished stepper never moves again; start a fresh one from here.
            self.stepper = None;
        }
        if self.ensure_stepper(model, rho) {
            self.running = true;
            self.rate.restart();
        }
    }

    /// Pauses.
    pub fn pause(&mut self) {
        self.running = false;
    }

    /// One stepper step (when paused) with ρ = `rho`.
    pub fn single_step(&mut self, model: &mut ArmModel, rho: f64) {
        self.notice = None;
        if self.finish.is_some() {
            self.stepper = None;
        }
        if self.ensure_stepper(model, rho) {
            self.advance_by(model, 1, f64::INFINITY);
        }
    }

    /// Back to the configuration where play was first pressed; clears the history.
    pub fn reset(&mut self, model: &mut ArmModel) {
        if let Some(start) = self.start_theta.take() {
            model.set_theta(&start);
        }
        self.stepper = None;
        self.pacer = None;
        self.running = false;
        self.history.clear();
        self.clock = 0.0;
        self.total_steps = 0;
        self.finish = None;
        self.notice = None;
        self.error = None;
        self.drift = (0.0, 0.0);
    }

    /// Forgets everything (a different robot was loaded).
    pub fn clear(&mut self) {
        *self = Self {
            rho: self.rho,
            repeat: self.repeat,
            ..Self::default()
        };
    }

    /// The configuration, locks or ρ changed outside the stepper: the next step starts a new
    /// stepper there (holding the new end-effector pose).
    pub fn invalidate(&mut self) {
        self.stepper = None;
        self.pacer = None;
    }

    /// Seconds of playing since the last reset (the K(t) plot's x axis).
    pub fn clock(&self) -> f64 {
        self.clock
    }

    /// Joint-space arc length shown since the current stepper started, rad.
    pub fn travelled(&self) -> f64 {
        self.pacer.as_ref().map_or(0.0, Pacer::travelled)
    }

    /// The user moved joint `joint` (0-based) while the motion may be running; `takeover`
    /// says whether that pauses it.
    pub fn user_moved(&mut self, joint: usize, takeover: TakeOver) {
        self.invalidate();
        if self.running {
            match takeover {
                TakeOver::Pause => {
                    self.running = false;
                    self.notice = Some(format!(
                        "Paused: you moved joint {}. Press play to continue from this pose.",
                        joint + 1
                    ));
                }
                TakeOver::Continue => {
                    self.notice = Some(format!(
                        "You moved joint {}: self-motion continues from the new pose.",
                        joint + 1
                    ));
                }
            }
        }
    }

    /// Called once per frame with the frame's duration `frame_dt` (s): while playing, moves
    /// the shown configuration by `speed · dt` along the stepper's path ([`Pace::JointSpeed`],
    /// dt at most [`MAX_FRAME_S`]), or takes up to `steps_per_frame` steps ([`Pace::Fast`]).
    /// Stepping uses at most half the frame's duration (4–100 ms), so the UI keeps pace
    /// whether the display runs at 144 fps or, with a software renderer, at 4.
    pub fn on_frame(&mut self, model: &mut ArmModel, settings: &MotionSettings, frame_dt: f64) {
        if !self.running {
            return;
        }
        if !self.ensure_stepper(model, settings.rho) {
            return;
        }
        let dt = if frame_dt.is_finite() {
            frame_dt.max(0.0)
        } else {
            0.0
        };
        self.clock += dt.min(MAX_FRAME_S);
        let budget = (dt * FRAME_SHARE).clamp(MIN_BUDGET_S, MAX_BUDGET_S);
        match settings.pace {
            Pace::Fast => self.advance_by(model, settings.steps_per_frame.max(1), budget),
            Pace::JointSpeed(v) => self.advance_paced(model, frame_budget(v, dt), budget),
        }
    }

    /// Moves the shown configuration `distance` rad along the stepper's waypoints, stepping
    /// (for at most `budget_s` seconds) whenever it catches up with them; the run finishes
    /// when the shown configuration reaches the stepper's last one.
    fn advance_paced(&mut self, model: &mut ArmModel, distance: f64, budget_s: f64) {
        let t0 = Instant::now();
        let mut taken = 0;
        let mut finished = None;
        let (Some(stepper), Some(pacer)) = (self.stepper.as_mut(), self.pacer.as_mut()) else {
            return;
        };
        let moved = pacer.advance(distance, || {
            if t0.elapsed().as_secs_f64() > budget_s {
                return None;
            }
            match stepper.step() {
                StepOutcome::Moved { .. } => {
                    taken += 1;
                    Some(stepper.theta().to_vec())
                }
                StepOutcome::Finished(f) => {
                    finished = Some(f);
                    None
                }
            }
        });
        self.drift = stepper.max_pose_error();
        let shown = pacer.shown().to_vec();
        model.set_theta(&shown);
        self.total_steps += taken;
        self.rate.add(taken, t0.elapsed().as_secs_f64());
        if let Some(f) = finished {
            self.finish = Some(f);
            if self.repeat {
                self.restart(model);
            } else {
                self.running = false;
            }
        }
        if moved > 0.0 || taken > 0 || finished.is_some() {
            self.push_sample(model);
        }
    }

    /// Benchmark mode: a fresh stepper from the start configuration.
    fn restart(&mut self, model: &mut ArmModel) -> bool {
        if let Some(start) = self.start_theta.clone() {
            model.set_theta(&start);
        }
        self.stepper = None;
        self.pacer = None;
        self.ensure_stepper(model, self.rho)
    }

    fn advance_by(&mut self, model: &mut ArmModel, steps: usize, budget_s: f64) {
        let t0 = Instant::now();
        let mut taken = 0;
        while taken < steps {
            let Some(stepper) = self.stepper.as_mut() else {
                break;
            };
            match stepper.step() {
                StepOutcome::Moved { .. } => taken += 1,
                StepOutcome::Finished(f) => {
                    self.finish = Some(f);
                    self.drift = stepper.max_pose_error();
                    if !(self.repeat && self.running) {
                        self.running = false;
                        break;
                    }
                    // Benchmark mode: start again from the start configuration.
                    if !self.restart(model) {
                        break;
                    }
                }
            }
            if t0.elapsed().as_secs_f64() > budget_s {
                break;
            }
        }
        if let Some(stepper) = self.stepper.as_ref() {
            let theta = stepper.theta().to_vec();
            self.drift = stepper.max_pose_error();
            model.set_theta(&theta);
            if let Some(pacer) = self.pacer.as_mut() {
                pacer.jump_to(theta);
            }
        }
        self.total_steps += taken;
        self.rate.add(taken, t0.elapsed().as_secs_f64());
        if taken > 0 || self.finish.is_some() {
            self.push_sample(model);
        }
    }
}

/// Steps-per-second meter over a sliding window of about one second of stepping time
/// plus the frames in between.
#[derive(Debug, Default)]
struct RateMeter {
    window_start: Option<Instant>,
    steps: usize,
    busy_s: f64,
    rate: f64,
    step_us: f64,
}

impl RateMeter {
    fn restart(&mut self) {
        self.window_start = None;
        self.steps = 0;
        self.busy_s = 0.0;
    }

    fn add(&mut self, steps: usize, busy_s: f64) {
        let now = Instant::now();
        let start = *self.window_start.get_or_insert(now);
        self.steps += steps;
        self.busy_s += busy_s;
        let elapsed = now.duration_since(start).as_secs_f64();
        if elapsed >= 1.0 {
            self.rate = self.steps as f64 / elapsed;
            if self.steps > 0 {
                self.step_us = self.busy_s / self.steps as f64 * 1e6;
            }
            self.window_start = Some(now);
            self.steps = 0;
            self.busy_s = 0.0;
        }
    }
}
