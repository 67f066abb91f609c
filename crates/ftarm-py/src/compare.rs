//! `ftarm.compare`: arms side by side (`ftarm compare`; the core's
//! [`ftarm::analysis::compare`]): the distribution of K (eq. 3) over uniform random
//! configurations, which joint's failure sets it, structural zeros and why, the best K, σave
//! (eq. 6) and the reach, one row per arm.

use pyo3::prelude::*;

use ftarm::analysis::compare::{CompareConfig, compare as run_compare};
use ftarm::model::length_scale::LengthScale;

use crate::counts;
use crate::errors::{invalid, to_py};
use crate::robot::PyRobot;
use crate::study::run_study;
use crate::to_python::to_python;

/// The robots of `robots`: `Robot` objects or preset names.
fn robots_of(robots: &Bound<'_, PyAny>) -> PyResult<Vec<ftarm::Robot>> {
    if robots.is_instance_of::<pyo3::types::PyString>() || robots.cast::<PyRobot>().is_ok() {
        return Err(invalid(
            "robots",
            "must be a list of Robot objects or preset names, not a single one",
        ));
    }
    let mut out = Vec::new();
    for (i, item) in robots.try_iter()?.enumerate() {
        let item = item?;
        if let Ok(r) = item.cast::<PyRobot>() {
            out.push(r.get().arm.robot.clone());
        } else if let Ok(name) = item.extract::<String>() {
            out.push(ftarm::preset(&name).ok_or_else(|| {
                invalid(
                    &format!("robots[{i}]"),
                    format!(
                        "'{name}' is not a preset; the presets are {}",
                        ftarm::model::presets::preset_names()
                    ),
                )
            })?);
        } else {
            return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "robots[{i}]: expected a Robot or a preset name, got {}",
                counts::described(&item)
            )));
        }
    }
    Ok(out)
}

/// Compares `robots` (a list of `Robot` objects or preset names, in that order) as `ftarm
/// compare` does: `configs` configurations per arm uniform inside its joint limits (seeded by
/// `seed`, identical for any thread count) measured on the reference SVD path, and a short
/// optimize run of `starts` starts for the best K. `length_scale` (metres or "auto"; None: each
/// robot's own) is applied to every arm first, as the CLI's `--length-scale`: give arms of
/// different sizes the same L, or "auto", to compare them. Returns a dict of columns, one row
/// per arm: "name", "dof", "length_scale", "configs", "k_min", "k_p25", "k_median", "k_p75",
/// "k_p90", "k_p99", "k_max", "fraction_above" (K > `gamma`), "gamma", "worst_joint_share"
/// (rows of n shares, padded with NaN), "structural_zero", "structural_joint", "reason",
/// "best_k", … (every field of `ftarm compare --json`).
#[pyfunction]
#[pyo3(signature = (robots, *, configs=2000, gamma=0.2, starts=16, seed=1, length_scale=None, threads=None, progress=None))]
#[expect(
    clippy::too_many_arguments,
    reason = "the CLI's parameters as keywords"
)]
pub fn compare<'py>(
    py: Python<'py>,
    robots: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = counts::configs)] configs: usize,
    gamma: f64,
    #[pyo3(from_py_with = counts::starts)] starts: usize,
    #[pyo3(from_py_with = counts::seed)] seed: u64,
    length_scale: Option<&Bound<'py, PyAny>>,
    #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut arms = robots_of(robots)?;
    if let Some(l) = length_scale {
        let scale = match l.extract::<String>() {
            Ok(text) => LengthScale::parse(&text, "length_scale").map_err(to_py)?,
            Err(_) if counts::is_bool(l) => {
                return Err(pyo3::exceptions::PyTypeError::new_err(
                    "length_scale: expected a number of metres or 'auto', got a bool",
                ));
            }
            Err(_) => LengthScale::Metres(
                ftarm::model::length_scale::check_length_scale("length_scale", l.extract()?)
                    .map_err(to_py)?,
            ),
        };
        arms = arms
            .iter()
            .map(|r| scale.apply(r, "length_scale"))
            .collect::<ftarm::Result<_>>()
            .map_err(to_py)?;
    }
    let config = CompareConfig {
        configs,
        gamma,
        seed,
        starts,
    };
    config.check().map_err(to_py)?;
    let rows = run_study(py, threads, progress, |c| run_compare(&arms, &config, c))?;
    to_python(py, &rows)
}
