//! `Failure`: the error of a command, one line with the case key it names (if any). A leaf of
//! the CLI's modules.

/// Why a command produced no result: the one-line message the CLI prints after `error: `, the
/// case key or command-line flag it names, and whether it is about the input (a case or an
/// argument that is wrong) rather than a computation that failed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Failure {
    /// The one-line message (prefixed with the case file's label where the CLI prefixes it).
    pub message: String,
    /// The dotted case key (`flight.speed`) or the flag (`--alpha-deg`) the message names.
    pub key: Option<String>,
    /// `true` when the case text or an argument is wrong; `false` for a failed computation or
    /// file IO.
    pub input: bool,
}

impl Failure {
    /// A case that does not parse (or fails its checks), `label` put in front of the message.
    pub fn case(label: &str, e: &wingrock_case::CaseError) -> Self {
        Self {
            message: format!("{label}: {e}"),
            key: e.key(),
            input: true,
        }
    }

    /// A command-line argument out of its domain: `flag` (`--phi0-deg`) and the message.
    pub fn flag(flag: &str, message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            key: Some(flag.to_string()),
            input: true,
        }
    }
}

impl From<String> for Failure {
    fn from(message: String) -> Self {
        Self {
            message,
            key: None,
            input: false,
        }
    }
}

impl From<&str> for Failure {
    fn from(message: &str) -> Self {
        message.to_string().into()
    }
}

impl From<Failure> for String {
    fn from(f: Failure) -> Self {
        f.message
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Failure {}
