//! A deadline for the app's headless tests that draw frames until a run ends: it
//! passes only when both its seconds (times `FTARM_WAIT_SCALE`, default 1) and its frames
//! have passed, so a busy machine, which draws fewer frames a second and does less of a
//! time-sliced run per frame, gets more time, and a run that never ends still fails.

use std::time::Instant;

/// See the module.
pub struct Deadline {
    what: &'static str,
    t0: Instant,
    seconds: f64,
    frames: u64,
    drawn: u64,
}

impl Deadline {
    /// A deadline for `what` of `seconds` and `frames`, starting now.
    pub fn new(what: &'static str, seconds: u64, frames: u64) -> Self {
        let scale = std::env::var("FTARM_WAIT_SCALE")
            .ok()
            .and_then(|v| v.parse::<f64>().ok())
            .filter(|s| *s > 0.0)
            .unwrap_or(1.0);
        Self {
            what,
            t0: Instant::now(),
            seconds: seconds as f64 * scale,
            frames,
            drawn: 0,
        }
    }

    /// Counts a frame drawn; panics, naming what was awaited, once both the seconds and the
    /// frames have passed.
    pub fn frame(&mut self) {
        self.drawn += 1;
        let elapsed = self.t0.elapsed().as_secs_f64();
        assert!(
            elapsed < self.seconds || self.drawn < self.frames,
            "{}: not done after {elapsed:.1} s and {} frames (deadline {} s and {} frames)",
            self.what,
            self.drawn,
            self.seconds,
            self.frames
        );
    }
}
