//! Integer keyword arguments (`threads`, `starts`, `positions`, …, `seed`, `locked`), read by
//! `#[pyo3(from_py_with = …)]` so that every refusal names the argument: a bool (True is
//! not a count, though Python's bool is an int) or a non-integer is a `TypeError`, a negative
//! or too large value a `ValueError`. Any object with `__index__` (numpy integers too) is
//! accepted. PyO3's own `usize` extraction would raise an `OverflowError` naming nothing.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyString};

use crate::errors::invalid;
use crate::pools::MAX_THREADS;

/// Whether `obj` is a Python bool or a numpy bool scalar.
pub fn is_bool(obj: &Bound<'_, PyAny>) -> bool {
    if obj.is_instance_of::<PyBool>() {
        return true;
    }
    let ty = obj.get_type();
    ty.module().is_ok_and(|m| m == "numpy") && ty.name().is_ok_and(|n| n == "bool" || n == "bool_")
}

/// A short description of `obj` for messages: "bool (True)".
pub fn described(obj: &Bound<'_, PyAny>) -> String {
    let ty = obj
        .get_type()
        .name()
        .map_or_else(|_| "?".to_owned(), |n| n.to_string());
    let repr = obj
        .repr()
        .map_or_else(|_| "?".to_owned(), |r| r.to_string());
    let repr = if repr.chars().count() > 40 {
        format!("{}…", repr.chars().take(40).collect::<String>())
    } else {
        repr
    };
    format!("{ty} ({repr})")
}

/// `obj` as a Python int (by `__index__`), refusing bools and non-integers with a `TypeError`.
fn integer<'py>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Bound<'py, PyAny>> {
    if is_bool(obj) {
        return Err(PyTypeError::new_err(format!(
            "{name}: expected an integer, got {}",
            described(obj)
        )));
    }
    let index = obj.py().import("operator")?.getattr("index")?;
    index.call1((obj,)).map_err(|_| {
        PyTypeError::new_err(format!(
            "{name}: expected an integer, got {}",
            described(obj)
        ))
    })
}

/// A count ≥ 0 named `name` in errors.
pub fn count(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<usize> {
    let i = integer(obj, name)?;
    if i.lt(0)? {
        return Err(invalid(name, format!("must be ≥ 0, got {i}")));
    }
    i.extract::<usize>()
        .map_err(|_| invalid(name, format!("{i} is too large")))
}

/// `threads`: None (every core) or 1 ..= 1024 worker threads.
pub fn threads(obj: &Bound<'_, PyAny>) -> PyResult<Option<usize>> {
    if obj.is_none() {
        return Ok(None);
    }
    let i = integer(obj, "threads")?;
    match i.extract::<usize>() {
        Ok(t) if (1..=MAX_THREADS).contains(&t) => Ok(Some(t)),
        _ => Err(invalid(
            "threads",
            format!("must be between 1 and {MAX_THREADS} (or None for every core), got {i}"),
        )),
    }
}

/// `seed`: an integer from 0 to 2⁶⁴ − 1.
pub fn seed(obj: &Bound<'_, PyAny>) -> PyResult<u64> {
    let i = integer(obj, "seed")?;
    i.extract::<u64>()
        .map_err(|_| invalid("seed", format!("must be from 0 to 2^64 − 1, got {i}")))
}

/// `locked`: a sequence of 0-based joint indices (checked against the robot by the core).
pub fn locked(obj: &Bound<'_, PyAny>) -> PyResult<Vec<usize>> {
    let not_a_sequence = || {
        PyTypeError::new_err(format!(
            "locked: expected a sequence of joint indices, got {}",
            described(obj)
        ))
    };
    if obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(not_a_sequence());
    }
    let items = obj.try_iter().map_err(|_| not_a_sequence())?;
    let mut out = Vec::new();
    for (k, item) in items.enumerate() {
        let item = item?;
        let i = integer(&item, &format!("locked[{k}]"))?;
        if i.lt(0)? {
            return Err(invalid(
                "locked",
                format!("joint indices are 0-based and ≥ 0, got {i}"),
            ));
        }
        out.push(
            i.extract::<usize>()
                .map_err(|_| invalid(&format!("locked[{k}]"), format!("{i} is too large")))?,
        );
    }
    Ok(out)
}

/// One extractor per count keyword, so that the message names it.
macro_rules! named_counts {
    ($($f:ident),* $(,)?) => {
        $(
            #[doc = concat!("The count `", stringify!($f), "` (≥ 0; the study's `check()` bounds it).")]
            pub fn $f(obj: &Bound<'_, PyAny>) -> PyResult<usize> {
                count(obj, stringify!($f))
            }
        )*
    };
}

named_counts!(
    starts,
    max_steps,
    refine,
    positions,
    orientations,
    position_starts,
    confirmations,
    ik_starts,
    configs,
    resolution,
    max_points,
    max_components,
);
