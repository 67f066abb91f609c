//! numpy inputs: an array-like of real numbers (an ndarray of any integer or floating dtype,
//! contiguous or not, or a list) becomes row-major f64 configurations of the robot's n
//! joints, checked for type, shape and finiteness.
//!
//! Only real numbers are angles: an array whose dtype is not an integer or floating one (bool,
//! complex, str/bytes — numpy would parse "1.5" —, object, datetime64, timedelta64,
//! structured) is a `TypeError` naming the argument and the dtype, and so is a bool inside a
//! list (numpy would turn `[True, 0.5]` into floats). A masked array is accepted only when
//! nothing is masked (its data is then used); one with masked entries is a `TypeError`, since
//! ftarm does not skip entries.

use numpy::{
    AllowTypeChange, PyArrayDescrMethods, PyArrayLikeDyn, PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyInt, PyList, PyTuple};

use crate::counts::{described, is_bool};
use crate::errors::invalid;

/// Nesting past which the scan for bools stops (numpy refuses more dimensions anyway).
const MAX_NESTING: usize = 64;

/// Whether an ndarray's dtype is an integer or floating one (kinds 'i', 'u', 'f').
fn real_dtype(array: &Bound<'_, PyUntypedArray>) -> bool {
    matches!(array.dtype().kind(), b'i' | b'u' | b'f')
}

/// Refuses a bool, or an ndarray of a non-real dtype, anywhere inside nested lists and tuples.
fn no_bool_inside(obj: &Bound<'_, PyAny>, what: &str, at: &mut Vec<usize>) -> PyResult<()> {
    if obj.is_exact_instance_of::<PyFloat>() || obj.is_exact_instance_of::<PyInt>() {
        return Ok(());
    }
    let place = || {
        if at.is_empty() {
            what.to_owned()
        } else {
            let index: Vec<String> = at.iter().map(ToString::to_string).collect();
            format!("{what}[{}]", index.join(", "))
        }
    };
    if is_bool(obj) {
        return Err(PyTypeError::new_err(format!(
            "{}: expected a real number (int or float), got {}",
            place(),
            described(obj)
        )));
    }
    if let Ok(array) = obj.cast::<PyUntypedArray>() {
        if !real_dtype(array) {
            return Err(PyTypeError::new_err(format!(
                "{}: expected real numbers (int or float), got an array of dtype {}",
                place(),
                array.dtype()
            )));
        }
        return Ok(());
    }
    if at.len() < MAX_NESTING && (obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>())
    {
        for (i, item) in obj.try_iter()?.enumerate() {
            at.push(i);
            no_bool_inside(&item?, what, at)?;
            at.pop();
        }
    }
    Ok(())
}

/// `q` as an f64 array, refusing every input that is not real numbers (see the module docs);
/// `noun` says what the numbers are ("joint angles (rad)"), when there is more to say.
pub(crate) fn real_array<'py>(
    q: &Bound<'py, PyAny>,
    what: &str,
    noun: Option<&str>,
) -> PyResult<PyArrayLikeDyn<'py, f64, AllowTypeChange>> {
    let py = q.py();
    let as_noun = noun.map_or_else(String::new, |n| format!(" as {n}"));
    let numpy = py.import("numpy")?;
    let array = match q.cast::<PyUntypedArray>() {
        Ok(array) => {
            let masked = !array.is_exact_instance(&numpy.getattr("ndarray")?)
                && numpy
                    .getattr("ma")?
                    .call_method1("isMaskedArray", (array,))?
                    .is_truthy()?;
            if masked {
                let count: usize = numpy
                    .getattr("ma")?
                    .call_method1("count_masked", (array,))?
                    .extract()?;
                if count > 0 {
                    return Err(PyTypeError::new_err(format!(
                        "{what}: a masked array with {count} masked {} (ftarm does not skip \
                         entries): pass {what}.filled(value), or drop the masked rows first",
                        if count == 1 { "entry" } else { "entries" }
                    )));
                }
                array.getattr("data")?
            } else {
                array.clone().into_any()
            }
        }
        Err(_) => {
            no_bool_inside(q, what, &mut Vec::new())?;
            numpy.call_method1("asarray", (q,)).map_err(|e| {
                let why = format!(
                    "expected an array of real numbers{as_noun}: {}",
                    e.value(py)
                );
                if e.is_instance_of::<PyValueError>(py) {
                    invalid(what, why)
                } else {
                    PyTypeError::new_err(format!("{what}: {why}"))
                }
            })?
        }
    };
    let untyped = array.cast::<PyUntypedArray>()?;
    if !real_dtype(untyped) {
        return Err(PyTypeError::new_err(format!(
            "{what}: expected real numbers (int or float){as_noun}, got dtype {}",
            untyped.dtype()
        )));
    }
    array.extract().map_err(|e: PyErr| {
        PyTypeError::new_err(format!(
            "{what}: expected real numbers{as_noun}: {}",
            e.value(py)
        ))
    })
}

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

pub(crate) fn shape_text(shape: &[usize]) -> String {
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
    let array = real_array(q, what, Some("joint angles (rad)"))?;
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
    let array = real_array(q, what, Some("joint angles (rad)"))?;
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
    let array = real_array(q, what, None)?;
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
