//! The paper's studies (§III–IV) as Python functions with the CLI's parameters and defaults:
//! each builds the core's config, refuses it by `check()` (the field names are the keyword
//! names), runs it with [`run_study`] and returns its result as dicts of numpy arrays.
//! Counts and `seed` are read by [`counts`] (a negative one is a `ValueError` naming the
//! keyword, a bool a `TypeError`) and `design` by [`crate::arrays`] (real numbers only).

use pyo3::prelude::*;

use ftarm::analysis::design_search::{BestKConfig, SigmaAveConfig, best_k_search, sigma_ave};
use ftarm::analysis::optimize::{OptimizeConfig, optimize as run_optimize};
use ftarm::analysis::slice::{Plane, SliceConfig, slice};
use ftarm::analysis::trajectory::{Mode, TrajectoryConfig, trajectory as run_trajectory};
use ftarm::analysis::workspace::{WorkspaceConfig, workspace as run_workspace};

use crate::arrays::{configuration, numbers};
use crate::counts;
use crate::errors::{invalid, to_py};
use crate::robot::PyRobot;
use crate::study::run_study;
use crate::to_python::to_python;

/// The design configuration (rad): `design`, or the robot's home.
fn design_of(robot: &PyRobot, design: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<f64>> {
    match design {
        Some(d) => configuration(d, robot.arm.dof(), "design"),
        None => Ok(robot.arm.robot.home().to_vec()),
    }
}

/// (global, local) for a mode name.
fn modes(mode: &str, both: bool) -> PyResult<(bool, bool)> {
    match mode {
        "global" => Ok((true, false)),
        "local" => Ok((false, true)),
        "both" if both => Ok((true, true)),
        other => Err(invalid(
            "mode",
            if both {
                format!("must be 'global', 'local' or 'both', got '{other}'")
            } else {
                format!("must be 'global' or 'local', got '{other}'")
            },
        )),
    }
}

/// Multi-start maximisation of K (eq. 3) and of ρK + I (eq. 8) over the configuration (§III;
/// `ftarm optimize`): `starts` uniform random configurations each moved by the eq. 8 stepper
/// (at most `max_steps` steps), then the `refine` best by K polished by the max-min ascent.
/// Returns {"rho", "stepper_best_k", "stepper_best_objective", "refined_best_k" (each with
/// "theta_deg", "k", "isotropy", "objective", "worst_joint"), "starts" (columns: "index",
/// "end", "steps", "converged")}.
#[pyfunction]
#[pyo3(signature = (robot, *, starts=64, rho=1.0, max_steps=3000, refine=4, seed=1, threads=None, progress=None))]
#[expect(
    clippy::too_many_arguments,
    reason = "the CLI's parameters as keywords"
)]
pub fn optimize<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    #[pyo3(from_py_with = counts::starts)] starts: usize,
    rho: f64,
    #[pyo3(from_py_with = counts::max_steps)] max_steps: usize,
    #[pyo3(from_py_with = counts::refine)] refine: usize,
    #[pyo3(from_py_with = counts::seed)] seed: u64,
    #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let config = OptimizeConfig {
        starts,
        rho,
        seed,
        max_steps,
        refine,
    };
    config.check().map_err(to_py)?;
    let r = &robot.arm.robot;
    let res = run_study(py, threads, progress, |c| run_optimize(r, &config, c))?;
    to_python(py, &res)
}

/// §IV.A and Table IV (`ftarm workspace`): Monte Carlo reachable and fault-tolerant (K >
/// `threshold`) volumes over `positions` uniform positions × `orientations` Haar-uniform
/// orientations, `mode` "global", "local" or "both", from the design configuration `design`
/// (rad; the robot's home when None); a position's search stops once `confirmations` ascents
/// have reached the best K found (0: every one of `position_starts`). Returns {"radius",
/// "threshold", "orientations", "summary", "convergence", "samples" (columns per position)};
/// volumes in percent.
#[pyfunction]
#[pyo3(signature = (robot, *, design=None, threshold=0.2, mode="both", positions=200, orientations=8, position_starts=32, confirmations=8, ik_starts=6, radius=None, seed=1, threads=None, progress=None))]
#[expect(
    clippy::too_many_arguments,
    reason = "the CLI's parameters as keywords"
)]
pub fn workspace<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    design: Option<&Bound<'py, PyAny>>,
    threshold: f64,
    mode: &str,
    #[pyo3(from_py_with = counts::positions)] positions: usize,
    #[pyo3(from_py_with = counts::orientations)] orientations: usize,
    #[pyo3(from_py_with = counts::position_starts)] position_starts: usize,
    #[pyo3(from_py_with = counts::confirmations)] confirmations: usize,
    #[pyo3(from_py_with = counts::ik_starts)] ik_starts: usize,
    radius: Option<f64>,
    #[pyo3(from_py_with = counts::seed)] seed: u64,
    #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let design = design_of(robot, design)?;
    let (global, local) = modes(mode, true)?;
    let config = WorkspaceConfig {
        positions,
        orientations,
        position_starts,
        confirmations,
        ik_starts,
        threshold,
        radius,
        global,
        local,
        seed,
        ..WorkspaceConfig::default()
    };
    config.check().map_err(to_py)?;
    let r = &robot.arm.robot;
    let res = run_study(py, threads, progress, |c| {
        run_workspace(r, &design, &config, c)
    })?;
    to_python(py, &res)
}

/// §III's design search on the Table II arm (`ftarm design-search`): `part` "sigma" (the mean
/// σave of eq. 6 over `configs` uniform configurations for every a in `a_values` and d7 =
/// 0 … 100 % of a), "k" (the best K per d7 = 0 … `d7_max` in steps of `d7_step` for a = `a`,
/// by `optimize` with `starts`, `refine`, `rho`, `max_steps`) or "both". Returns {"sigma":
/// the table or None, "k": the rows or None}.
#[pyfunction]
#[pyo3(signature = (*, part="both", configs=100_000, a_values=None, a=2.0, d7_max=2.0, d7_step=0.1, starts=32, refine=64, rho=1.0, max_steps=3000, seed=1, threads=None, progress=None))]
#[expect(
    clippy::too_many_arguments,
    reason = "the CLI's parameters as keywords"
)]
pub fn design_search<'py>(
    py: Python<'py>,
    part: &str,
    #[pyo3(from_py_with = counts::configs)] configs: usize,
    a_values: Option<&Bound<'py, PyAny>>,
    a: f64,
    d7_max: f64,
    d7_step: f64,
    #[pyo3(from_py_with = counts::starts)] starts: usize,
    #[pyo3(from_py_with = counts::refine)] refine: usize,
    rho: f64,
    #[pyo3(from_py_with = counts::max_steps)] max_steps: usize,
    #[pyo3(from_py_with = counts::seed)] seed: u64,
    #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let (do_sigma, do_k) = match part {
        "sigma" => (true, false),
        "k" => (false, true),
        "both" => (true, true),
        other => {
            return Err(invalid(
                "part",
                format!("must be 'sigma', 'k' or 'both', got '{other}'"),
            ));
        }
    };
    let sigma_config = SigmaAveConfig {
        a_values: match a_values {
            Some(v) => numbers(v, "a_values")?,
            None => SigmaAveConfig::default().a_values,
        },
        configs,
        seed,
        ..SigmaAveConfig::default()
    };
    let k_config = BestKConfig {
        a,
        d7_max,
        d7_step,
        optimize: OptimizeConfig {
            starts,
            rho,
            seed,
            max_steps,
            refine,
        },
    };
    if do_sigma {
        sigma_config.check().map_err(to_py)?;
    }
    if do_k {
        k_config.check().map_err(to_py)?;
    }
    let out = pyo3::types::PyDict::new(py);
    let table = if do_sigma {
        let t = run_study(py, threads, progress, |c| sigma_ave(&sigma_config, c))?;
        to_python(py, &t)?
    } else {
        py.None().into_bound(py)
    };
    out.set_item("sigma", table)?;
    let rows = if do_k {
        let rows = run_study(py, threads, progress, |c| best_k_search(&k_config, c))?;
        to_python(py, &rows)?
    } else {
        py.None().into_bound(py)
    };
    out.set_item("k", rows)?;
    Ok(out.into_any())
}

/// §IV.B–C, Figs. 4 and 7 (`ftarm trajectory`): the largest K along the line through the
/// design point (`design`, rad; the home when None) along `axis` "x", "y" or "z" from offset
/// `from_` to `to` (m) every `step` m, `mode` "global" (over all self-motion manifolds, with
/// `starts` IK starts per point) or "local" (∇K following). Returns {"axis", "mode",
/// "design_k", "points" (columns: "offset", "position", "reachable", "k", "delta_theta",
/// "theta_deg", "solutions")}.
#[pyfunction]
#[pyo3(signature = (robot, *, design=None, axis="x", mode="global", from_=-6.0, to=3.0, step=0.1, starts=24, seed=1, threads=None, progress=None))]
#[pyo3(
    text_signature = "(robot, *, design=None, axis='x', mode='global', from_=-6.0, to=3.0, step=0.1, starts=24, seed=1, threads=None, progress=None)"
)]
#[expect(
    clippy::too_many_arguments,
    reason = "the CLI's parameters as keywords"
)]
pub fn trajectory<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    design: Option<&Bound<'py, PyAny>>,
    axis: &str,
    mode: &str,
    from_: f64,
    to: f64,
    step: f64,
    #[pyo3(from_py_with = counts::starts)] starts: usize,
    #[pyo3(from_py_with = counts::seed)] seed: u64,
    #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let design = design_of(robot, design)?;
    let axis = match axis {
        "x" => 0,
        "y" => 1,
        "z" => 2,
        other => {
            return Err(invalid(
                "axis",
                format!("must be 'x', 'y' or 'z', got '{other}'"),
            ));
        }
    };
    let mode = match modes(mode, false)? {
        (true, _) => Mode::Global,
        _ => Mode::Local,
    };
    let config = TrajectoryConfig {
        axis,
        from: from_,
        to,
        step,
        mode,
        starts,
        seed,
        ..TrajectoryConfig::default()
    };
    config.check().map_err(|e| {
        to_py(match e {
            ftarm::Error::Invalid { what, why } if what == "from" => ftarm::Error::Invalid {
                what: "from_".to_owned(),
                why,
            },
            other => other,
        })
    })?;
    let r = &robot.arm.robot;
    let res = run_study(py, threads, progress, |c| {
        run_trajectory(r, &design, &config, c)
    })?;
    to_python(py, &res)
}

/// Figs. 5, 6 and 8 (`ftarm slice`): the reachable and fault-tolerant share of the
/// orientation volume on a `resolution` × `resolution` grid over the `plane` "xy", "xz" or
/// "yz" at `offset` (m), `orientations` per cell, `mode` "global", "local" or "both".
/// Returns {"plane", "offset", "resolution", "radius", …, "cells" (columns per cell)}.
#[pyfunction]
#[pyo3(signature = (robot, *, design=None, plane="xz", offset=0.0, resolution=24, orientations=8, ik_starts=6, threshold=0.2, mode="both", radius=None, seed=1, threads=None, progress=None))]
#[expect(
    clippy::too_many_arguments,
    reason = "the CLI's parameters as keywords"
)]
pub fn workspace_slice<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    design: Option<&Bound<'py, PyAny>>,
    plane: &str,
    offset: f64,
    #[pyo3(from_py_with = counts::resolution)] resolution: usize,
    #[pyo3(from_py_with = counts::orientations)] orientations: usize,
    #[pyo3(from_py_with = counts::ik_starts)] ik_starts: usize,
    threshold: f64,
    mode: &str,
    radius: Option<f64>,
    #[pyo3(from_py_with = counts::seed)] seed: u64,
    #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let design = design_of(robot, design)?;
    let plane = match plane {
        "xy" => Plane::Xy,
        "xz" => Plane::Xz,
        "yz" => Plane::Yz,
        other => {
            return Err(invalid(
                "plane",
                format!("must be 'xy', 'xz' or 'yz', got '{other}'"),
            ));
        }
    };
    let (global, local) = modes(mode, true)?;
    let config = SliceConfig {
        plane,
        offset,
        resolution,
        orientations,
        ik_starts,
        threshold,
        radius,
        global,
        local,
        seed,
        ..SliceConfig::default()
    };
    config.check().map_err(to_py)?;
    let r = &robot.arm.robot;
    let res = run_study(py, threads, progress, |c| slice(r, &design, &config, c))?;
    to_python(py, &res)
}
