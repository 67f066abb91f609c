//! The benchmark workloads that `ftarm bench` (native) and the app's `?kernelbench` (wasm in
//! the browser) both time, defined once so that their figures compare like with like. The
//! callers do the timing: these functions only build the inputs and do the work.

pub mod configurations;
pub mod stepper_steps;

pub use configurations::random_configurations;
pub use stepper_steps::{STARTS, STEPS_PER_START, run_steps, steppers};
