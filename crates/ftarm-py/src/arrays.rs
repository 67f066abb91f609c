//! numpy inputs: any array-like of numbers (float64 or not, contiguous or not, a list) becomes
//! row-major f64 configurations of the robot's n joints, checked for shape and finiteness.

use numpy::{AllowTypeChange, PyArrayLikeDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;

use crate::errors::invalid;

/// Configurations copied out of a numpy array (so that no Python thread can change them
/// while the GIL is released): configuration c is `data[c·n .. (c+1)·n]`.
pub struct Configurations {
    /// Row-major angles, rad.
    pub data: Vec<f64>,
    /// Number of configurations.
    pub rows: usize,
    /// Whether the input was one configuration of shape (n,) rather than (N, n).
    pub single: bool,
}

fn shape_text(shape: &[usize]) -> String {
    match shape {
        [one] => format!("({one},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// `q` as configurations of `n` joints: shape (N, n), or (n,) when `allow_single`.
pub fn configurations(
    q: &Bound<'_, PyAny>,
    n: usize,
    what: &str,
    allow_single: bool,
) -> PyResult<Configurations> {
    let array: PyArrayLikeDyn<'_, f64, AllowTypeChange> = q.extract().map_err(|e| {
        invalid(
            what,
            format!("expected an array of joint angles (rad): {e}"),
        )
    })?;
    let shape = array.shape().to_vec();
    let expected = if allow_single {
        format!("must have shape (N, {n}) or ({n},)")
    } else {
        format!("must have shape (N, {n})")
    };
    let (rows, single) = match shape.as_slice() {
        [len] if allow_single && *len == n => (1, true),
        [rows, cols] if *cols == n => (*rows, false),
        _ => {
            return Err(invalid(
                what,
                format!(
                    "{expected} for this {n}-joint robot, got shape {}",
                    shape_text(&shape)
                ),
            ));
        }
    };
    let view = array.as_array();
    let data: Vec<f64> = view.iter().copied().collect();
    if let Some(i) = data.iter().position(|x| !x.is_finite()) {
        let at = if single {
            format!("{what}[{i}]")
        } else {
            format!("{what}[{}, {}]", i / n, i % n)
        };
        return Err(invalid(&at, format!("{} is not finite", data[i])));
    }
    Ok(Configurations { data, rows, single })
}

/// One configuration of `n` joints (shape (n,)).
pub fn configuration(q: &Bound<'_, PyAny>, n: usize, what: &str) -> PyResult<Vec<f64>> {
    let array: PyArrayLikeDyn<'_, f64, AllowTypeChange> = q.extract().map_err(|e| {
        invalid(
            what,
            format!("expected an array of joint angles (rad): {e}"),
        )
    })?;
    if array.shape() != [n] {
        return Err(invalid(
            what,
            format!(
                "must have shape ({n},) for this {n}-joint robot, got shape {}",
                shape_text(array.shape())
            ),
        ));
    }
    let theta: Vec<f64> = array.as_array().iter().copied().collect();
    if let Some(i) = theta.iter().position(|x| !x.is_finite()) {
        return Err(invalid(
            &format!("{what}[{i}]"),
            format!("{} is not finite", theta[i]),
        ));
    }
    Ok(theta)
}

/// A sequence of `len` finite numbers (a DH column), named `what` in errors.
pub fn numbers(q: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    let array: PyArrayLikeDyn<'_, f64, AllowTypeChange> = q
        .extract()
        .map_err(|e| invalid(what, format!("expected a sequence of numbers: {e}")))?;
    if array.ndim() != 1 {
        return Err(invalid(
            what,
            format!(
                "must be one-dimensional, got shape {}",
                shape_text(array.shape())
            ),
        ));
    }
    let xs: Vec<f64> = array.as_array().iter().copied().collect();
    if let Some(i) = xs.iter().position(|x| !x.is_finite()) {
        return Err(invalid(
            &format!("{what}[{i}]"),
            format!("{} is not finite", xs[i]),
        ));
    }
    Ok(xs)
}
