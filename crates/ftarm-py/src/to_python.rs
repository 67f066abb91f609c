//! A study's result (the core's `Serialize` structs) as Python data, numpy-first: a list of
//! records becomes a dict of columns, a list of numbers a 1-D array (int64, float64 or bool),
//! a list of number lists a 2-D array (rows padded with NaN where their lengths differ, as
//! for the empty θ of an unreachable trajectory point), `None` a NaN inside a number column.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::{Map, Value};

use crate::errors::invalid;

/// `value` serialised and converted by the rules of the module docs.
pub fn to_python<'py>(
    py: Python<'py>,
    value: &impl serde::Serialize,
) -> PyResult<Bound<'py, PyAny>> {
    let v = serde_json::to_value(value).map_err(|e| invalid("result", e))?;
    convert(py, &v)
}

/// One JSON value.
pub fn convert<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    match v {
        Value::Null => Ok(py.None().into_bound(py)),
        Value::Bool(b) => b.into_bound_py_any(py),
        Value::Number(x) => match (x.as_i64(), x.as_f64()) {
            (Some(i), _) if !x.is_f64() => i.into_bound_py_any(py),
            (_, Some(f)) => f.into_bound_py_any(py),
            _ => f64::NAN.into_bound_py_any(py),
        },
        Value::String(s) => s.into_bound_py_any(py),
        Value::Array(items) => array(py, items),
        Value::Object(map) => object(py, map),
    }
}

fn object<'py>(py: Python<'py>, map: &Map<String, Value>) -> PyResult<Bound<'py, PyAny>> {
    let d = PyDict::new(py);
    for (k, v) in map {
        d.set_item(k, convert(py, v)?)?;
    }
    Ok(d.into_any())
}

fn number(v: &Value) -> Option<f64> {
    match v {
        Value::Number(x) => x.as_f64(),
        Value::Null => Some(f64::NAN),
        _ => None,
    }
}

fn array<'py>(py: Python<'py>, items: &[Value]) -> PyResult<Bound<'py, PyAny>> {
    if items.is_empty() {
        return Ok(PyArray1::<f64>::zeros(py, 0, false).into_any());
    }
    if items.iter().all(Value::is_null) {
        return Ok(py.None().into_bound(py));
    }
    if items.iter().all(|v| v.is_i64() || v.is_u64()) {
        let xs: Vec<i64> = items.iter().filter_map(Value::as_i64).collect();
        if xs.len() == items.len() {
            return Ok(PyArray1::from_vec(py, xs).into_any());
        }
    }
    if items.iter().all(Value::is_boolean) {
        let xs: Vec<bool> = items.iter().filter_map(Value::as_bool).collect();
        return Ok(PyArray1::from_vec(py, xs).into_any());
    }
    if let Some(xs) = items.iter().map(number).collect::<Option<Vec<f64>>>() {
        return Ok(xs.into_pyarray(py).into_any());
    }
    if let Some(rows) = number_rows(items) {
        return Ok(rows.into_pyarray(py).into_any());
    }
    if let Some(columns) = records(py, items)? {
        return Ok(columns);
    }
    let list = PyList::empty(py);
    for v in items {
        list.append(convert(py, v)?)?;
    }
    Ok(list.into_any())
}

/// A list of number lists as a 2-D array padded with NaN.
fn number_rows(items: &[Value]) -> Option<Array2<f64>> {
    let rows: Vec<Vec<f64>> = items
        .iter()
        .map(|v| {
            v.as_array()?
                .iter()
                .map(number)
                .collect::<Option<Vec<f64>>>()
        })
        .collect::<Option<_>>()?;
    let width = rows.iter().map(Vec::len).max().unwrap_or(0);
    Some(Array2::from_shape_fn((rows.len(), width), |(r, c)| {
        rows[r].get(c).copied().unwrap_or(f64::NAN)
    }))
}

/// A list of objects with one set of keys as a dict of columns.
fn records<'py>(py: Python<'py>, items: &[Value]) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Some(first) = items[0].as_object() else {
        return Ok(None);
    };
    let same_keys = items.iter().all(|v| {
        v.as_object()
            .is_some_and(|m| m.len() == first.len() && m.keys().all(|k| first.contains_key(k)))
    });
    if !same_keys {
        return Ok(None);
    }
    let d = PyDict::new(py);
    for key in first.keys() {
        let column: Vec<Value> = items.iter().map(|v| v[key].clone()).collect();
        d.set_item(key, array(py, &column)?)?;
    }
    Ok(Some(d.into_any()))
}
