//! Errors of the headless core. Every variant names what is wrong (a file, a field, an
//! argument) so that the CLI and the app can show one clear message and never panic.
//!
//! The core names a caller's input by its field (`base`, `tip`, `theta_deg`, `shard`,
//! `allow_outside_limits`), never by a front end's spelling of it: an [`Error::Field`] keeps
//! the field names apart from the words ([`Part::Field`]), and each front end writes them its
//! own way with [`Error::spelled`] (the CLI `--base`, Python `base=`).

use std::fmt;

/// One piece of a message: words, or the name of an input field as the core spells it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Part {
    /// Words, shown as they are.
    Text(String),
    /// A field's name (`base`, `theta_deg`), shown the way the front end spells it.
    Field(String),
}

/// A message of [`Part`]s: words with the field names kept apart.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Words(pub Vec<Part>);

impl Words {
    /// The name of `field` alone.
    pub fn field(field: impl Into<String>) -> Self {
        Self(vec![Part::Field(field.into())])
    }

    /// `text` alone.
    pub fn text(text: impl Into<String>) -> Self {
        Self(vec![Part::Text(text.into())])
    }

    /// These words, then `text`.
    #[must_use]
    pub fn then(mut self, text: impl Into<String>) -> Self {
        self.0.push(Part::Text(text.into()));
        self
    }

    /// These words, then the name of `field`.
    #[must_use]
    pub fn then_field(mut self, field: impl Into<String>) -> Self {
        self.0.push(Part::Field(field.into()));
        self
    }

    /// The first field named.
    pub fn first_field(&self) -> Option<&str> {
        self.0.iter().find_map(|p| match p {
            Part::Field(f) => Some(f.as_str()),
            Part::Text(_) => None,
        })
    }

    /// The words with each field written by `spell`.
    pub fn spelled(&self, spell: &dyn Fn(&str) -> String) -> String {
        self.0
            .iter()
            .map(|p| match p {
                Part::Text(t) => t.clone(),
                Part::Field(f) => spell(f),
            })
            .collect()
    }
}

impl fmt::Display for Words {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.spelled(&|field| field.to_owned()))
    }
}

/// An error that names the offending input.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Error {
    /// An input value is invalid: `what` names the file, field or argument, `why` says what is wrong.
    Invalid { what: String, why: String },
    /// A field of the caller's input is invalid: `what` names it ([`Error::field`]: `base`
    /// then ` 'link'`, `theta_deg`, `shard`) and `why` says what is wrong, naming other fields
    /// where one would help (`allow_outside_limits`). Front ends spell the fields with
    /// [`Error::spelled`]; shown as is, a field is its core name.
    Field { what: Words, why: Words },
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

    /// An [`Error::Field`] for the input field `field`.
    pub fn field(field: impl Into<String>, why: impl Into<String>) -> Self {
        Self::Field {
            what: Words::field(field),
            why: Words::text(why),
        }
    }

    /// An [`Error::Field`] with the words `what` and `why`.
    pub fn field_words(what: Words, why: Words) -> Self {
        Self::Field { what, why }
    }

    /// The input field the error is about, by its core name (`base`, `theta_deg`), if any.
    pub fn field_name(&self) -> Option<&str> {
        match self {
            Self::Field { what, .. } => what.first_field(),
            Self::Invalid { .. } | Self::Io { .. } => None,
        }
    }

    /// The error with every field name written by `spell` (an [`Error::Field`] becomes an
    /// [`Error::Invalid`] in the front end's words); other errors unchanged.
    #[must_use]
    pub fn spelled(self, spell: &dyn Fn(&str) -> String) -> Self {
        match self {
            Self::Field { what, why } => Self::Invalid {
                what: what.spelled(spell),
                why: why.spelled(spell),
            },
            other => other,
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
            Self::Field { mut what, why } => {
                what.0.insert(0, Part::Text(format!("{outer}: ")));
                Self::Field { what, why }
            }
            other @ Self::Io { .. } => other,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Invalid { what, why } => write!(f, "{what}: {why}"),
            Self::Field { what, why } => write!(f, "{what}: {why}"),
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
