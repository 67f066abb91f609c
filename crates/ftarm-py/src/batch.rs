//! Batches over an (N, n) array of configurations with the GIL released, spread over the
//! rayon pool of `threads=` by the core's batch API ([`ftarm::kernel::batch`]).

use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray1};
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use ftarm::Arm;
use ftarm::kernel::batch::{k_batch, k_batch_parallel, k_exceeds_batch, k_exceeds_batch_parallel};

use crate::arrays::Configurations;
use crate::measures::Report;
use crate::pools::Workers;

/// K (eq. 3) of every configuration by the fast kernel: an (N,) array, or a float for one
/// configuration of shape (n,).
pub fn k<'py>(
    py: Python<'py>,
    arm: &Arm,
    q: &Configurations,
    workers: &Workers,
) -> PyResult<Bound<'py, PyAny>> {
    let mut out = vec![0.0; q.rows];
    py.detach(|| {
        if workers.single() {
            k_batch(&arm.kernel, &q.data, &mut out);
        } else {
            workers.install(|| k_batch_parallel(&arm.kernel, &q.data, &mut out));
        }
    });
    if q.single {
        return out[0].into_bound_py_any(py);
    }
    Ok(out.into_pyarray(py).into_any())
}

/// Whether K > γ for every configuration (the threshold test, without computing K): a bool
/// (N,) array, or a bool for one configuration.
pub fn k_above<'py>(
    py: Python<'py>,
    arm: &Arm,
    q: &Configurations,
    gamma: f64,
    workers: &Workers,
) -> PyResult<Bound<'py, PyAny>> {
    let mut out = vec![false; q.rows];
    py.detach(|| {
        if workers.single() {
            k_exceeds_batch(&arm.kernel, &q.data, gamma, &mut out);
        } else {
            workers.install(|| k_exceeds_batch_parallel(&arm.kernel, &q.data, gamma, &mut out));
        }
    });
    if q.single {
        return out[0].into_bound_py_any(py);
    }
    Ok(out.into_pyarray(py).into_any())
}

/// The reference measures of every configuration (exactly what `Robot.measure` gives each),
/// as a dict of arrays with a leading axis of N.
pub fn measure_batch<'py>(
    py: Python<'py>,
    arm: &Arm,
    q: &Configurations,
    with_jacobian: bool,
    workers: &Workers,
) -> PyResult<Bound<'py, PyDict>> {
    let n = arm.dof();
    let robot = &arm.robot;
    let reports: Vec<Report> = py.detach(|| {
        if workers.single() {
            return q
                .data
                .chunks(n.max(1))
                .map(|theta| Report::of_robot(robot, theta))
                .collect();
        }
        workers.install(|| {
            q.data
                .par_chunks(n.max(1))
                .with_min_len(64)
                .map(|theta| Report::of_robot(robot, theta))
                .collect()
        })
    });
    let rows = reports.len();
    let d = PyDict::new(py);
    let scalar = |f: fn(&Report) -> f64| reports.iter().map(f).collect::<Vec<f64>>();
    d.set_item("k", scalar(|r| r.k).into_pyarray(py))?;
    let worst: Vec<i64> = reports.iter().map(|r| r.worst_joint as i64).collect();
    d.set_item("worst_joint", PyArray1::from_vec(py, worst))?;
    d.set_item("isotropy", scalar(|r| r.isotropy).into_pyarray(py))?;
    d.set_item("sigma_ave", scalar(|r| r.sigma_ave).into_pyarray(py))?;
    d.set_item("bound", scalar(|r| r.bound).into_pyarray(py))?;
    let per_joint = |f: fn(&Report) -> &[f64]| {
        Array2::from_shape_fn((rows, n), |(c, i)| f(&reports[c])[i]).into_pyarray(py)
    };
    d.set_item("sigma_fail", per_joint(|r| &r.sigma_fail))?;
    d.set_item(
        "grad_k",
        per_joint(|r| r.grad_k.as_deref().unwrap_or_default()),
    )?;
    d.set_item(
        "grad_i",
        per_joint(|r| r.grad_i.as_deref().unwrap_or_default()),
    )?;
    let sv = Array2::from_shape_fn((rows, 6), |(c, i)| reports[c].singular_values[i]);
    d.set_item("singular_values", sv.into_pyarray(py))?;
    let pose = |c: usize| {
        reports[c]
            .pose
            .as_ref()
            .map(|p| (p.position, p.rotation))
            .unwrap_or_default()
    };
    let pos = Array2::from_shape_fn((rows, 3), |(c, i)| pose(c).0[i]);
    d.set_item("position", pos.into_pyarray(py))?;
    let rot = Array3::from_shape_fn((rows, 3, 3), |(c, r, s)| pose(c).1[r][s]);
    d.set_item("rotation", rot.into_pyarray(py))?;
    if with_jacobian {
        let j = Array3::from_shape_fn((rows, 6, n), |(c, r, s)| reports[c].jacobian[r][s]);
        d.set_item("jacobian", j.into_pyarray(py))?;
    }
    Ok(d)
}
