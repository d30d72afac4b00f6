//! `CaseError`: every way a case text can be wrong, each naming the key, the value it had and
//! what was expected, in one line.

use thiserror::Error;

/// A case-file problem. `Display` is one readable line; the CLI prefixes the file name.
#[derive(Debug, Error)]
pub enum CaseError {
    /// The text is not TOML, or a value has the wrong type or an unknown key (serde's
    /// `deny_unknown_fields`), located by line, column and dotted key.
    #[error("{0}")]
    Toml(TomlError),
    /// A required key is absent.
    #[error("missing key {key}: expected {expected}")]
    MissingKey {
        /// Dotted key (`flight.speed`).
        key: String,
        /// What the key should hold.
        expected: String,
    },
    /// A required table is absent.
    #[error("missing table [{table}]: expected {expected}")]
    MissingTable {
        /// Table name without brackets.
        table: String,
        /// What it should hold, or which command needs it.
        expected: String,
    },
    /// A value outside its domain.
    #[error("invalid {key} = {value}: expected {expected}")]
    Invalid {
        /// Dotted key, or a command-line flag (`--alpha-deg`).
        key: String,
        /// The value as given (numbers in [`num`] form).
        value: String,
        /// The admissible values.
        expected: String,
    },
    /// A key that the schema does not have where it was written (keys checked by hand: the
    /// derivative table, α ranges, configuration patches).
    #[error("unknown key {key}: expected {expected}")]
    UnknownKey {
        /// Dotted key.
        key: String,
        /// The keys allowed there.
        expected: String,
    },
    /// A key that is valid in the schema but means nothing in this context (a planform key
    /// another planform does not use, a lattice key with user derivatives).
    #[error("key {key} is not used {context}: expected {expected}")]
    NotUsedHere {
        /// Dotted key or table.
        key: String,
        /// Where it is not used (`by planform = "delta"`).
        context: String,
        /// What is used there instead.
        expected: String,
    },
    /// Keys that exclude each other were given together.
    #[error("{given} given: expected {expected}")]
    Conflict {
        /// The keys or tables, in words (`both [geometry] and [derivatives]`).
        given: String,
        /// What the schema allows.
        expected: String,
    },
    /// A quantity derived from several keys overflows (or underflows to 0) in `f64`.
    #[error("invalid case: {quantity} = {value:?} {problem} (from {keys}): expected {expected}")]
    Range {
        /// The derived quantity (`q-bar = density speed^2 / 2`).
        quantity: String,
        /// Its value.
        value: f64,
        /// `overflows` or `underflows to 0`.
        problem: &'static str,
        /// The case keys it comes from.
        keys: String,
        /// What would be admissible.
        expected: &'static str,
    },
    /// The `[uncertainty]` table is inconsistent (docs/uncertainty.md).
    #[error("{0}")]
    Uncertainty(#[source] wingrock_sweep::SweepError),
    /// `geometry.avl`: the AVL file could not be read or mapped, or other geometry keys were
    /// given beside it (one line, naming the file or the key).
    #[error("{0}")]
    Avl(String),
    /// The planform or fin is not a valid geometry (self-intersecting, zero chord, ...).
    #[error("geometry: {0}")]
    Geometry(#[source] wingrock_aero::AeroError),
    /// The `[vortex_lift]` effect options are inconsistent.
    #[error("vortex_lift: {0}")]
    VortexLift(#[source] wingrock_aero::AeroError),
    /// The `[unsteady]` options or motion are rejected by the unsteady lattice.
    #[error("unsteady: {0}")]
    Unsteady(#[from] wingrock_unsteady::UnsteadyError),
    /// A problem inside one part of the case (a `[[sweep.configuration]]` patch).
    #[error("{at}: {source}")]
    In {
        /// The part (`sweep.configuration[2]`).
        at: String,
        /// The problem.
        source: Box<CaseError>,
    },
}

impl CaseError {
    pub(crate) fn missing(key: impl Into<String>, expected: impl Into<String>) -> Self {
        Self::MissingKey {
            key: key.into(),
            expected: expected.into(),
        }
    }

    pub(crate) fn missing_table(table: impl Into<String>, expected: impl Into<String>) -> Self {
        Self::MissingTable {
            table: table.into(),
            expected: expected.into(),
        }
    }

    pub(crate) fn invalid(key: impl Into<String>, value: impl std::fmt::Display, expected: impl Into<String>) -> Self {
        Self::Invalid {
            key: key.into(),
            value: value.to_string(),
            expected: expected.into(),
        }
    }

    pub(crate) fn invalid_number(key: impl Into<String>, value: f64, expected: impl Into<String>) -> Self {
        Self::invalid(key, num(value), expected)
    }

    pub(crate) fn unknown(key: impl Into<String>, expected: impl Into<String>) -> Self {
        Self::UnknownKey {
            key: key.into(),
            expected: expected.into(),
        }
    }

    pub(crate) fn conflict(given: impl Into<String>, expected: impl Into<String>) -> Self {
        Self::Conflict {
            given: given.into(),
            expected: expected.into(),
        }
    }

    pub(crate) fn not_used(key: impl Into<String>, context: impl Into<String>, expected: impl Into<String>) -> Self {
        Self::NotUsedHere {
            key: key.into(),
            context: context.into(),
            expected: expected.into(),
        }
    }

    /// This error, inside part `at` of the case.
    pub(crate) fn at(self, at: impl Into<String>) -> Self {
        Self::In {
            at: at.into(),
            source: Box::new(self),
        }
    }

    /// The dotted case key (or command-line flag) this error names, when it names exactly one:
    /// the key of a missing, invalid, unknown or misplaced value, the table of a missing table,
    /// the key a TOML error points at, the key inside a configuration patch. `None` for errors
    /// about several keys at once (conflicts, derived quantities) or about a file or geometry.
    /// Inside a part of the case the key is joined to the part's path
    /// (`sweep.configuration[2].geometry.sweep_deg`).
    pub fn key(&self) -> Option<String> {
        match self {
            Self::Toml(t) => t.key.clone(),
            Self::MissingKey { key, .. }
            | Self::Invalid { key, .. }
            | Self::UnknownKey { key, .. }
            | Self::NotUsedHere { key, .. } => Some(key.clone()),
            Self::MissingTable { table, .. } => Some(table.clone()),
            Self::Uncertainty(wingrock_sweep::SweepError::Uncertainty { field, .. }) => Some(field.clone()),
            Self::In { at, source } => source.key().map(|k| format!("{at}.{k}")),
            Self::Conflict { .. }
            | Self::Range { .. }
            | Self::Uncertainty(_)
            | Self::Avl(_)
            | Self::Geometry(_)
            | Self::VortexLift(_)
            | Self::Unsteady(_) => None,
        }
    }

    /// The same error with `note` appended to what was expected (`(required for model.dof = 3)`).
    pub(crate) fn expecting_also(self, note: &str) -> Self {
        match self {
            Self::MissingKey { key, expected } => Self::MissingKey {
                key,
                expected: format!("{expected} {note}"),
            },
            Self::Invalid { key, value, expected } => Self::Invalid {
                key,
                value,
                expected: format!("{expected} {note}"),
            },
            other => other,
        }
    }
}

/// A TOML syntax or type error on one line: where it is and the dotted key if the span points
/// at one.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TomlError {
    /// 1-based line and column, when the parser gave a span.
    pub location: Option<(usize, usize)>,
    /// The dotted key on that line (`flight.speed`), when there is one.
    pub key: Option<String>,
    /// The parser's message, on one line.
    pub message: String,
}

impl std::fmt::Display for TomlError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some((line, column)) = self.location {
            write!(f, "line {line}, column {column}: ")?;
        }
        if let Some(k) = &self.key {
            write!(f, "{k}: ")?;
        }
        f.write_str(&self.message)
    }
}

impl TomlError {
    /// The one TOML-error formatter of wingrock. toml's errors span several lines (a source
    /// excerpt with a caret) and do not always name the key; this keeps the line, the column,
    /// the dotted key the span points at (the table header above it and the key left of `=`)
    /// and the message.
    pub fn new(e: &toml::de::Error, text: &str) -> Self {
        let message = e.message().trim().replace('\n', " ");
        let Some(span) = e.span() else {
            return Self {
                location: None,
                key: None,
                message,
            };
        };
        let start = span.start.min(text.len());
        // a span inside a multi-byte character would make the slices below panic
        let start = (0..=start).rev().find(|&i| text.is_char_boundary(i)).unwrap_or(0);
        let line_no = text[..start].matches('\n').count() + 1;
        let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
        let column = text[line_start..start].chars().count() + 1;
        let line = text[line_start..].lines().next().unwrap_or("");
        let key = line
            .split_once('=')
            .map(|(k, _)| k.trim())
            .filter(|k| !k.is_empty() && !k.starts_with('['));
        let table = text[..line_start]
            .lines()
            .rev()
            .map(str::trim)
            .find(|l| l.starts_with('[') && l.ends_with(']'))
            .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim());
        let key = match (table, key) {
            (Some(t), Some(k)) => Some(format!("{t}.{k}")),
            (None, Some(k)) => Some(k.to_string()),
            _ => None,
        };
        Self {
            location: Some((line_no, column)),
            key,
            message,
        }
    }
}

/// A number for a message: plain for ordinary magnitudes, in exponent form outside
/// [1e-4, 1e9) so that `1e-300` is not printed with 300 digits.
pub fn num(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-4..1e9).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}
