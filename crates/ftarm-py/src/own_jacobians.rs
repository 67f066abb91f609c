//! A caller's own Jacobians (Pinocchio's, MuJoCo's, Drake's, …): an array-like of real
//! numbers of shape (6, n) or (N, 6, n), 1 ≤ n ≤ 32, linear rows on top (the order of eq. 1
//! and of `Robot.jacobian`), copied out as row-major 6×n blocks and checked for finiteness.

use numpy::PyUntypedArrayMethods;
use pyo3::prelude::*;

use ftarm::model::robot::MAX_JOINTS;

use crate::arrays::{real_array, shape_text};
use crate::errors::invalid;

/// Jacobians copied out of a numpy array: block c is `data[c·6n .. (c+1)·6n]`, row-major.
pub struct Jacobians {
    /// Row-major 6×n blocks.
    pub data: Vec<f64>,
    /// Columns n.
    pub n: usize,
    /// Whether the input was one (6, n) matrix rather than (N, 6, n).
    pub single: bool,
}

/// `j` as 6×n Jacobians; `what` names it in errors.
pub fn jacobians(j: &Bound<'_, PyAny>, what: &str) -> PyResult<Jacobians> {
    let array = real_array(j, what, Some("a Jacobian"))?;
    let shape = array.shape().to_vec();
    let (n, single) = match shape.as_slice() {
        [6, n] => (*n, true),
        [_, 6, n] => (*n, false),
        _ => {
            return Err(invalid(
                what,
                format!(
                    "must have shape (6, n) or (N, 6, n) (six task rows, linear on top; one \
                     column per joint), got shape {}",
                    shape_text(&shape)
                ),
            ));
        }
    };
    if !(1..=MAX_JOINTS).contains(&n) {
        return Err(invalid(
            what,
            format!("must have 1 to {MAX_JOINTS} columns (joints), got {n}"),
        ));
    }
    let data: Vec<f64> = array.as_array().iter().copied().collect();
    if let Some(i) = data.iter().position(|x| !x.is_finite()) {
        let (c, rest) = (i / (6 * n), i % (6 * n));
        let at = if single {
            format!("{what}[{}, {}]", rest / n, rest % n)
        } else {
            format!("{what}[{c}, {}, {}]", rest / n, rest % n)
        };
        return Err(invalid(&at, format!("{} is not finite", data[i])));
    }
    Ok(Jacobians { data, n, single })
}

/// K = min_f fσm (eq. 3) of your own Jacobian(s) `j` by the fast kernel: (6, n) → a float,
/// (N, 6, n) → an (N,) array. Linear rows on top, in the units you want K in (divide them by
/// a length scale L for a unit-free K). For J = `robot.jacobian(Q)` (N ≥ 1 rows) the result
/// equals `robot.k(Q)` bit for bit. GIL released; `threads` as for `Robot.k`.
#[pyfunction]
#[pyo3(signature = (j, threads=None))]
pub fn k_of_jacobian<'py>(
    py: Python<'py>,
    j: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = crate::counts::threads)] threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let workers = crate::pools::Workers::new(threads)?;
    let js = jacobians(j, "j")?;
    crate::batch_measures::k(
        py,
        crate::batch_measures::Source::Jacobians(js.n),
        &js.data,
        js.single,
        &workers,
    )
}

/// The fast measures of your own Jacobian(s) `j` ((6, n) or (N, 6, n)): the dict of
/// `Robot.measures` — "k", "worst" (0-based F), "isotropy" (eq. 7), "sigma_ave" (eq. 6),
/// "sigma" (σ₁ ≥ … ≥ σ₆) and "fsigma" (every fσm, eq. 2). For J = `robot.jacobian(Q)` it
/// equals `robot.measures(Q)` bit for bit. GIL released.
#[pyfunction]
#[pyo3(signature = (j, threads=None))]
pub fn measures_of_jacobian<'py>(
    py: Python<'py>,
    j: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = crate::counts::threads)] threads: Option<usize>,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    let workers = crate::pools::Workers::new(threads)?;
    let js = jacobians(j, "j")?;
    crate::batch_measures::measures(
        py,
        crate::batch_measures::Source::Jacobians(js.n),
        &js.data,
        js.single,
        &workers,
    )
}
