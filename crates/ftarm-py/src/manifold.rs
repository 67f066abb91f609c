//! `Robot.manifold`: the self-motion manifold through a configuration (`ftarm manifold`; the
//! core's [`ftarm::analysis::self_motion_manifold::trace_manifold`]): every component of the
//! configurations with the same end-effector pose (or position), traced as curves with K
//! (eq. 3), I (eq. 7), ρK + I and every fσm (eq. 2) along them, and each one's best K.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use ftarm::analysis::self_motion_manifold::{
    ManifoldComponent, ManifoldConfig, ManifoldPoint, ManifoldTask, trace_manifold,
};

use crate::errors::{invalid, to_py};
use crate::study::run_study;

/// Points as columns: "s" (P,), "q" (P, n), "k", "isotropy", "objective" (P,), "fsigma"
/// (P, n), "worst" (P,) 0-based.
fn points<'py>(py: Python<'py>, ps: &[ManifoldPoint], n: usize) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let col = |f: fn(&ManifoldPoint) -> f64| {
        PyArray1::from_vec(py, ps.iter().map(f).collect::<Vec<f64>>())
    };
    d.set_item("s", col(|p| p.s))?;
    let q = Array2::from_shape_fn((ps.len(), n), |(i, j)| ps[i].theta[j]);
    d.set_item("q", q.into_pyarray(py))?;
    d.set_item("k", col(|p| p.k))?;
    d.set_item("isotropy", col(|p| p.isotropy))?;
    d.set_item("objective", col(|p| p.objective))?;
    let fs = Array2::from_shape_fn((ps.len(), n), |(i, j)| ps[i].sigma_fail[j]);
    d.set_item("fsigma", fs.into_pyarray(py))?;
    let worst: Vec<i64> = ps.iter().map(|p| p.worst as i64).collect();
    d.set_item("worst", PyArray1::from_vec(py, worst))?;
    Ok(d)
}

/// One component as a dict (see [`trace`]).
fn component<'py>(
    py: Python<'py>,
    c: &ManifoldComponent,
    n: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let d = points(py, &c.points, n)?;
    d.set_item("closed", c.closed)?;
    d.set_item("sampled", c.sampled)?;
    d.set_item("start", c.start)?;
    d.set_item("ends", c.ends.map(|e| e.describe()).to_vec())?;
    d.set_item("length", c.length())?;
    let (k_max, k_min, k_mean) = c.k_stats();
    d.set_item("k_max", k_max)?;
    d.set_item("k_min", k_min)?;
    d.set_item("k_mean", k_mean)?;
    let best = PyDict::new(py);
    best.set_item("q", PyArray1::from_slice(py, &c.best.theta))?;
    best.set_item("k", c.best.k)?;
    best.set_item("isotropy", c.best.isotropy)?;
    best.set_item("objective", c.best.objective)?;
    best.set_item("fsigma", PyArray1::from_slice(py, &c.best.sigma_fail))?;
    best.set_item("worst", c.best.worst)?;
    d.set_item("best", best)?;
    Ok(d)
}

/// Traces the manifold of `robot` through `theta` (checked by the caller) and converts it.
#[expect(clippy::too_many_arguments, reason = "the CLI's parameters")]
pub fn trace<'py>(
    py: Python<'py>,
    robot: &ftarm::Robot,
    theta: &[f64],
    task: &str,
    rho: f64,
    step: f64,
    starts: usize,
    max_points: usize,
    max_components: usize,
    locked: Vec<usize>,
    seed: u64,
    threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let task = match task {
        "pose" => ManifoldTask::Pose,
        "position" => ManifoldTask::Position,
        other => {
            return Err(invalid(
                "task",
                format!("must be 'pose' or 'position', got '{other}'"),
            ));
        }
    };
    let config = ManifoldConfig {
        task,
        rho,
        step,
        max_points,
        starts,
        max_components,
        seed,
        locked,
    };
    config.check(robot).map_err(to_py)?;
    let m = run_study(py, threads, progress, |c| {
        trace_manifold(robot, theta, &config, c)
    })?;
    let n = robot.dof();
    let d = PyDict::new(py);
    d.set_item("nullity", m.nullity)?;
    d.set_item("note", m.note.clone())?;
    let comps = PyList::empty(py);
    for c in &m.components {
        comps.append(component(py, c, n)?)?;
    }
    d.set_item("components", comps)?;
    d.set_item("length_scale", robot.length_scale())?;
    Ok(d)
}
