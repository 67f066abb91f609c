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

/// A number for a message: as Rust writes it when that is short, else with at most six
/// decimals (`-166.0031`, not `-166.00310000000002`) or, outside [1e-4, 1e9), in scientific
/// notation (`1e300`, not 301 digits).
pub fn shown(x: f64) -> String {
    let plain = format!("{x}");
    if plain.len() <= 12 || !x.is_finite() {
        return plain;
    }
    let trim = |m: &str| -> String {
        if m.contains('.') {
            m.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            m.to_owned()
        }
    };
    if (1e-4..1e9).contains(&x.abs()) {
        return trim(&format!("{x:.6}"));
    }
    let s = format!("{x:.6e}");
    match s.split_once('e') {
        Some((m, e)) => format!("{}e{e}", trim(m)),
        None => s,
    }
}

/// Result with the core's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::shown;

    #[test]
    fn long_numbers_print_short() {
        assert_eq!(shown(1.5), "1.5");
        assert_eq!(shown(-0.25), "-0.25");
        assert_eq!(shown(1e300), "1e300");
        assert_eq!(shown(0.1 + 0.2), "0.3");
        assert_eq!(shown(-166.003_100_000_000_02), "-166.0031");
        assert_eq!(shown(-123_456.789_012_345), "-123456.789012");
        assert_eq!(shown(1.234_567_890_123e-7), "1.234568e-7");
    }
}
