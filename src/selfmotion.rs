//! Self-motion controller: drives the eq. 8 [`Stepper`] (`θ̇ = (I − J⁺J)(ρ∇K + ∇I)`) a few
//! steps per frame, keeps the K(t) and I(t) history and the step rate, and hands the new θ to
//! the [`ArmModel`] so the sliders and the 3D view follow.

use serde::{Deserialize, Serialize};
use web_time::Instant;

use super::model::ArmModel;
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

/// One sample of the history: step count, K, I.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Steps since play was first pressed (across restarts).
    pub step: f64,
    /// K (eq. 3).
    pub k: f64,
    /// I (eq. 7).
    pub isotropy: f64,
}

/// Play / pause / step / reset state of the self-motion.
#[derive(Debug)]
pub struct SelfMotion {
    /// ρ of eq. 8.
    pub rho: f64,
    /// Steps per frame while playing (capped by a time budget).
    pub steps_per_frame: usize,
    /// What a slider drag does while running.
    pub takeover: TakeOver,
    /// Benchmark mode: when the motion converges, start again from the start configuration
    /// (so the stepper keeps running while the app draws).
    pub repeat: bool,
    stepper: Option<Stepper>,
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
            rho: 1.0,
            steps_per_frame: 2,
            takeover: TakeOver::Pause,
            repeat: false,
            stepper: None,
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

    fn ensure_stepper(&mut self, model: &ArmModel) -> bool {
        if self.stepper.is_some() {
            return true;
        }
        let config = StepperConfig {
            rho: self.rho,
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
        let m = model.measures();
        self.history.push(Sample {
            step: self.total_steps as f64,
            k: m.k,
            isotropy: m.isotropy,
        });
    }

    /// Starts (or resumes) playing from the model's θ.
    pub fn play(&mut self, model: &ArmModel) {
        self.notice = None;
        if self.finish.is_some() {
            // A finished stepper never moves again; start a fresh one from here.
            self.stepper = None;
        }
        if self.ensure_stepper(model) {
            self.running = true;
            self.rate.restart();
        }
    }

    /// Pauses.
    pub fn pause(&mut self) {
        self.running = false;
    }

    /// One stepper step (when paused).
    pub fn single_step(&mut self, model: &mut ArmModel) {
        self.notice = None;
        if self.finish.is_some() {
            self.stepper = None;
        }
        if self.ensure_stepper(model) {
            self.advance_by(model, 1, f64::INFINITY);
        }
    }

    /// Back to the configuration where play was first pressed; clears the history.
    pub fn reset(&mut self, model: &mut ArmModel) {
        if let Some(start) = self.start_theta.take() {
            model.set_theta(&start);
        }
        self.stepper = None;
        self.running = false;
        self.history.clear();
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
            steps_per_frame: self.steps_per_frame,
            takeover: self.takeover,
            repeat: self.repeat,
            ..Self::default()
        };
    }

    /// The configuration, locks or ρ changed outside the stepper: the next step starts a new
    /// stepper there (holding the new end-effector pose).
    pub fn invalidate(&mut self) {
        self.stepper = None;
    }

    /// The user moved joint `joint` (0-based) while the motion may be running.
    pub fn user_moved(&mut self, joint: usize) {
        self.invalidate();
        if self.running {
            match self.takeover {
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

    /// Called once per frame: while playing, takes up to `steps_per_frame` steps within a
    /// time budget of half the previous frame's duration `frame_dt` (seconds), so stepping
    /// keeps pace whether the display runs at 60 fps or, with a software renderer, at 4.
    pub fn on_frame(&mut self, model: &mut ArmModel, frame_dt: f64) {
        if !self.running {
            return;
        }
        if !self.ensure_stepper(model) {
            return;
        }
        let dt = if frame_dt.is_finite() { frame_dt } else { 0.0 };
        let budget = (dt * FRAME_SHARE).clamp(MIN_BUDGET_S, MAX_BUDGET_S);
        self.advance_by(model, self.steps_per_frame.max(1), budget);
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
                    if let Some(start) = self.start_theta.clone() {
                        model.set_theta(&start);
                    }
                    self.stepper = None;
                    if !self.ensure_stepper(model) {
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
