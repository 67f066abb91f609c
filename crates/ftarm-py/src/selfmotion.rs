//! `Robot.selfmotion`: the core's eq. 8 stepper run with the GIL released, in slices of steps
//! between which Ctrl-C (KeyboardInterrupt) is honoured, recording K and I after every step.

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use ftarm::{Robot, StepOutcome, Stepper, StepperConfig};

use crate::errors::to_py;

/// Steps between two checks for a pending KeyboardInterrupt (≈ 3 ms of stepping).
const SLICE: usize = 1024;

/// Runs the stepper from `theta` (rad) and returns the dict documented on `Robot.selfmotion`.
pub fn run<'py>(
    py: Python<'py>,
    robot: &Robot,
    theta: Vec<f64>,
    rho: f64,
    max_steps: usize,
    locked: &[usize],
) -> PyResult<Bound<'py, PyDict>> {
    let config = StepperConfig {
        rho,
        ..StepperConfig::default()
    };
    let mut stepper =
        Stepper::new(robot.clone(), theta, locked, config).map_err(|e| to_py(rename_lock(e)))?;
    let (k0, i0) = stepper.k_and_isotropy();
    let (mut ks, mut is) = (vec![k0], vec![i0]);
    let mut finish = None;
    while finish.is_none() && stepper.steps() < max_steps {
        let budget = SLICE.min(max_steps - stepper.steps());
        finish = py.detach(|| {
            for _ in 0..budget {
                match stepper.step() {
                    StepOutcome::Moved { .. } => {
                        let (k, i) = stepper.k_and_isotropy();
                        ks.push(k);
                        is.push(i);
                    }
                    StepOutcome::Finished(f) => return Some(f),
                }
            }
            None
        });
        py.check_signals()?;
    }
    let d = PyDict::new(py);
    d.set_item("q", stepper.theta().to_vec().into_pyarray(py))?;
    d.set_item("k", ks.into_pyarray(py))?;
    d.set_item("isotropy", is.into_pyarray(py))?;
    d.set_item("steps", stepper.steps())?;
    d.set_item("converged", finish.is_some_and(|f| f.is_converged()))?;
    let message = finish.map_or_else(
        || format!("stopped after the step limit of {max_steps}"),
        |f| f.message().to_owned(),
    );
    d.set_item("finish", message)?;
    d.set_item("max_pose_error", stepper.max_pose_error())?;
    Ok(d)
}

/// The core names the locked joints "lock" (the CLI's option); here they are `locked`.
fn rename_lock(e: ftarm::Error) -> ftarm::Error {
    match e {
        ftarm::Error::Invalid { what, why } if what == "lock" => ftarm::Error::Invalid {
            what: "locked".to_owned(),
            why,
        },
        ftarm::Error::Invalid { what, why } if what == "theta" => ftarm::Error::Invalid {
            what: "q".to_owned(),
            why,
        },
        other => other,
    }
}
