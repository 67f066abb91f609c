//! The background runs: studies on a thread natively, time-sliced on the web.

pub mod analysis_runner;
