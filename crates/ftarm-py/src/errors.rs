//! The core's errors as Python exceptions: an invalid input is a `ValueError` with the core's
//! message (which names the field), a file that is not there a `FileNotFoundError`.

use pyo3::PyErr;
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};

use ftarm::Error;

/// The Python exception for a core [`Error`].
pub fn to_py(e: Error) -> PyErr {
    match e {
        Error::Invalid { .. } => PyValueError::new_err(e.to_string()),
        Error::Io { ref path, .. } if !std::path::Path::new(path).exists() => {
            PyFileNotFoundError::new_err((2_i32, e.to_string(), path.clone()))
        }
        Error::Io { .. } => PyOSError::new_err(e.to_string()),
    }
}

/// A `ValueError` "`what`: `why`", worded like the core's messages.
pub fn invalid(what: &str, why: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("{what}: {why}"))
}
