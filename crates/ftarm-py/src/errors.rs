//! The core's errors as Python exceptions: an invalid input is a `ValueError` with the core's
//! message (which names the field), a file that is not there a `FileNotFoundError`.

use pyo3::PyErr;
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};

use ftarm::Error;

/// Python's spelling of a core field: the keyword argument (`base`, `tip`), a flag with the
/// value that sets it (`allow_outside_limits=True`).
pub fn keyword(field: &str) -> String {
    match field {
        "allow_outside_limits" | "allow_partial" => format!("{field}=True"),
        // ftarm.survive's start configuration is its `theta=`.
        "start" => "theta".to_owned(),
        other => other.to_owned(),
    }
}

/// The Python exception for a core [`Error`], its fields spelled as keywords ([`keyword`]).
pub fn to_py(e: Error) -> PyErr {
    match e.spelled(&keyword) {
        Error::Invalid { what, why } => PyValueError::new_err(format!("{what}: {why}")),
        e @ Error::Field { .. } => PyValueError::new_err(e.to_string()),
        Error::Io { path, why } => {
            let message = format!("cannot read '{path}': {why}");
            if std::path::Path::new(&path).exists() {
                PyOSError::new_err(message)
            } else {
                PyFileNotFoundError::new_err((2_i32, message, path))
            }
        }
    }
}

/// A `ValueError` "`what`: `why`", worded like the core's messages.
pub fn invalid(what: &str, why: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("{what}: {why}"))
}
