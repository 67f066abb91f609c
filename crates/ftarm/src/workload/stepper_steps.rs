//! The stepper workload: up to [`STEPS_PER_START`] eq. 8 steps ([`Stepper::step`]) from each
//! of the first [`STARTS`] configurations, with the default [`StepperConfig`] and no locked
//! joints. Build the steppers with [`steppers`] outside the timed region, then time
//! [`run_steps`]; steps per second is its return value over the time.

use std::hint::black_box;

use crate::model::robot::Robot;
use crate::stepper::{StepOutcome, Stepper, StepperConfig};

/// Starting configurations used.
pub const STARTS: usize = 200;
/// Most steps taken from each start.
pub const STEPS_PER_START: usize = 5;

/// Fresh steppers at the first [`STARTS`] configurations of `thetas` (flattened, `robot.dof()`
/// angles each); configurations the stepper rejects are skipped.
pub fn steppers(robot: &Robot, thetas: &[f64]) -> Vec<Stepper> {
    thetas
        .chunks_exact(robot.dof())
        .take(STARTS)
        .filter_map(|t| Stepper::new(robot.clone(), t.to_vec(), &[], StepperConfig::default()).ok())
        .collect()
}

/// Steps each stepper up to [`STEPS_PER_START`] times, stopping early when it finishes (that
/// last call counts as a step); returns the number of steps.
pub fn run_steps(steppers: &mut [Stepper]) -> usize {
    let mut steps = 0;
    for stepper in steppers {
        for _ in 0..STEPS_PER_START {
            steps += 1;
            if matches!(black_box(stepper.step()), StepOutcome::Finished(_)) {
                break;
            }
        }
    }
    steps
}
