//! Errors of the headless core. Every variant names what is wrong (a file, a field, an
//! argument) so that the CLI and the app can show one clear message and never panic.

use std::fmt;

/// An error that names the offending input.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Error {
    /// An input value is invalid: `what` names the file, field or argument, `why` says what is wrong.
    Invalid { what: String, why: String },
    /// A file could not be read.
    Io { path: String, why: String },
}

impl Error {
    /// An [`Error::Invalid`] for `what`.
    pub fn invalid(what: impl Into<String>, why: impl Into<String>) -> Self {
        Self::Invalid {
            what: what.into(),
            why: why.into(),
        }
    }

    /// Prefixes the name of the input (for example a file name) to an [`Error::Invalid`].
    #[must_use]
    pub fn within(self, outer: &str) -> Self {
        match self {
            Self::Invalid { what, why } => Self::Invalid {
                what: if what.is_empty() {
                    outer.to_owned()
                } else {
                    format!("{outer}: {what}")
                },
                why,
            },
            other @ Self::Io { .. } => other,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Invalid { what, why } => write!(f, "{what}: {why}"),
            Self::Io { path, why } => write!(f, "cannot read '{path}': {why}"),
        }
    }
}

impl std::error::Error for Error {}

/// Result with the core's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
