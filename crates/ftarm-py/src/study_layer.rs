//! The studies of the core's study layer ([`ftarm::study::Study`]) from Python: one generic
//! run of every unit ([`run_whole`]: `units`, `run_units` over all of them with progress and
//! Ctrl-C, `result`), so that a binding is the study's configuration and one call. The
//! result is what the CLI's single run (or a merge of its shards) computes.

use pyo3::prelude::*;

use ftarm::analysis::volume::VolumeConfig;
use ftarm::study::Study;
use ftarm::study::volume::VolumeStudy;

use crate::counts;
use crate::errors::{invalid, to_py};
use crate::robot::PyRobot;
use crate::study::run_study;
use crate::to_python::to_python;

/// Every unit of `study`, then its result: the single run of the CLI.
pub fn run_whole<S: Study>(
    py: Python<'_>,
    study: &S,
    threads: Option<usize>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<S::Output>
where
    S::Output: Send,
{
    let total = study.units().map_err(to_py)?;
    let units = run_study(py, threads, progress, |c| study.run_units(0..total, c))?;
    study
        .result(units.into_iter().map(Some).collect())
        .map_err(to_py)
}

/// The 3-D grid of the orientation shares (the volume form of Figs. 5, 6 and 8; `ftarm
/// volume`): the cube [−R, R]³ about DH frame 0 in `resolution`³ cells (R = `radius`, default
/// the reach bound), `orientations` Haar-uniform orientations per cell inside the ball, each
/// pose solved by `ik_starts` IK starts from `design` (default: home), and per cell the share
/// of orientations whose K > `threshold` in the `mode` "global", "local" or "both". Returns
/// {"resolution", "radius", "centre", "orientations", "threshold", "global", "local", "cells"
/// (columns, one row per cell inside the ball)}. K is in units of the robot's length scale.
#[pyfunction]
#[pyo3(signature = (robot, *, design=None, resolution=12, orientations=8, ik_starts=6, threshold=0.2, radius=None, mode="both", seed=1, threads=None, progress=None))]
#[expect(
    clippy::too_many_arguments,
    reason = "the CLI's parameters as keywords"
)]
pub fn volume<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    design: Option<&Bound<'py, PyAny>>,
    #[pyo3(from_py_with = counts::resolution)] resolution: usize,
    #[pyo3(from_py_with = counts::orientations)] orientations: usize,
    #[pyo3(from_py_with = counts::ik_starts)] ik_starts: usize,
    threshold: f64,
    radius: Option<f64>,
    mode: &str,
    #[pyo3(from_py_with = counts::seed)] seed: u64,
    #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let (global, local) = match mode {
        "global" => (true, false),
        "local" => (false, true),
        "both" => (true, true),
        other => {
            return Err(invalid(
                "mode",
                format!("must be 'global', 'local' or 'both', got '{other}'"),
            ));
        }
    };
    let design = match design {
        Some(d) => crate::arrays::configuration(d, robot.arm.dof(), "design")?,
        None => robot.arm.robot.home().to_vec(),
    };
    let config = VolumeConfig {
        resolution,
        orientations,
        ik_starts,
        threshold,
        radius,
        global,
        local,
        seed,
        ..VolumeConfig::default()
    };
    config.check().map_err(to_py)?;
    let study = VolumeStudy {
        robot: robot.arm.robot.clone(),
        design,
        config,
    };
    let out = run_whole(py, &study, threads, progress)?;
    to_python(py, &out)
}
