//! `ftarm.ftw`: the failure-tolerant workspace under artificial joint limits
//! ([`ftarm::analysis::ftw`]) and, with `optimize=True`, the limits that maximise it
//! ([`ftarm::analysis::ftw_optimize`]); the cells come back as numpy columns.

use pyo3::prelude::*;
use serde_json::json;

use ftarm::analysis::ftw::{FtwConfig, FtwResult, ftw as run_ftw, physical_limits_deg};
use ftarm::analysis::ftw_optimize::{FtwOptimizeConfig, optimize_limits};
use ftarm::task_space::TaskSpace;

use crate::counts;
use crate::errors::to_py;
use crate::robot::PyRobot;
use crate::study::run_study;
use crate::to_python::convert;

fn lock_samples(obj: &Bound<'_, PyAny>) -> PyResult<usize> {
    counts::count(obj, "lock_samples")
}

fn max_evaluations(obj: &Bound<'_, PyAny>) -> PyResult<usize> {
    counts::count(obj, "max_evaluations")
}

fn resolution(obj: &Bound<'_, PyAny>) -> PyResult<Option<usize>> {
    if obj.is_none() {
        return Ok(None);
    }
    counts::count(obj, "resolution").map(Some)
}

/// The cells of `res` as columns: centre (m), in W(A), in FTW(A) (counts of poses), and the
/// (cells, n) array of poses lost per joint.
fn cells(res: &FtwResult) -> serde_json::Value {
    let mut x = Vec::new();
    let mut y = Vec::new();
    let mut z = Vec::new();
    let mut reach = Vec::new();
    let mut ftw = Vec::new();
    let mut lost = Vec::new();
    for (i, c) in res.cells.iter().enumerate() {
        let Some(c) = c else { continue };
        let p = res.grid.cell_centre(i);
        x.push(p[0]);
        y.push(p[1]);
        z.push(p[2]);
        reach.push(c.reach);
        ftw.push(c.ftw);
        lost.push(c.lost.clone());
    }
    json!({ "x": x, "y": y, "z": z, "reach": reach, "ftw": ftw, "lost": lost })
}

/// The failure-tolerant workspace (`ftarm ftw`): `task` "planar", "position" or "pose"
/// (default: planar for a planar arm, else position), `limits_deg` the artificial limits
/// [(a1, b1), …] (default: the physical ones). Returns {"task", "unit",
/// "prefailure_measure", "ftw_measure", "ftw_share", "per_joint_lost", "limits_deg",
/// "cell_size_m", "cells": {"x", "y", "z", "reach", "ftw", "lost"}}; with `optimize=True`
/// also "optimized_limits_deg", "optimized_ftw_measure" and "evaluations".
#[pyfunction]
#[pyo3(signature = (robot, *, task=None, limits_deg=None, resolution=None, lock_samples=32, orientations=8, ik_starts=8, refine=true, optimize=false, step_deg=8.0, min_step_deg=0.5, max_evaluations=200, seed=1, threads=None, progress=None))]
#[expect(
    clippy::too_many_arguments,
    reason = "the CLI's parameters as keywords"
)]
pub fn ftw<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    task: Option<&str>,
    limits_deg: Option<Vec<(f64, f64)>>,
    #[pyo3(from_py_with = resolution)] resolution: Option<usize>,
    #[pyo3(from_py_with = lock_samples)] lock_samples: usize,
    #[pyo3(from_py_with = counts::orientations)] orientations: usize,
    #[pyo3(from_py_with = counts::ik_starts)] ik_starts: usize,
    refine: bool,
    optimize: bool,
    step_deg: f64,
    min_step_deg: f64,
    #[pyo3(from_py_with = max_evaluations)] max_evaluations: usize,
    #[pyo3(from_py_with = counts::seed)] seed: u64,
    #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let r = &robot.arm.robot;
    let task = match task {
        Some(t) => TaskSpace::parse(t).map_err(to_py)?,
        None if TaskSpace::Planar.check(r).is_ok() => TaskSpace::Planar,
        None => TaskSpace::Position,
    };
    let limits = match limits_deg {
        Some(l) => l.into_iter().map(|(a, b)| [a, b]).collect(),
        None => physical_limits_deg(r),
    };
    let base = FtwConfig::new(task, limits);
    let config = FtwConfig {
        resolution: resolution.unwrap_or(base.resolution),
        lock_samples,
        orientations,
        ik_starts,
        refine,
        seed,
        ..base
    };
    let oc = FtwOptimizeConfig {
        step_deg,
        min_step_deg,
        max_evaluations,
        ..FtwOptimizeConfig::new(config.clone())
    };
    oc.check(r).map_err(to_py)?;
    let (res, opt) = run_study(py, threads, progress, |c| {
        let opt = if optimize {
            Some(optimize_limits(r, &oc, c)?)
        } else {
            None
        };
        Ok((run_ftw(r, &config, c)?, opt))
    })?;
    let mut v = json!({
        "task": task.name(),
        "unit": res.unit(),
        "prefailure_measure": res.prefailure_measure,
        "ftw_measure": res.ftw_measure,
        "ftw_share": res.ftw_share,
        "ftw_empty": res.is_empty(),
        "per_joint_lost": res.per_joint_lost,
        "limits_deg": res.limits_deg,
        "resolution": config.resolution,
        "cell_size_m": res.grid.cell_size(),
        "cells": cells(&res),
    });
    if let Some(o) = opt {
        v["optimized_limits_deg"] = json!(o.limits_deg);
        v["optimized_ftw_measure"] = json!(o.measure);
        v["evaluations"] = json!(o.evaluations);
    }
    convert(py, &v)
}
