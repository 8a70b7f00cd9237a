//! The one error type of the crate: every bad input becomes one of these, never a panic.

use std::fmt;

/// What went wrong, with a message meant for a person.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Error {
    /// Grid dimensions that are zero or too large, or a size that does not match.
    Size(String),
    /// A start or goal outside the grid or on a blocked cell.
    Point(String),
    /// A planner or map parameter out of range (obstacle rate, ω, c_min, …).
    Parameter(String),
    /// Malformed Moving AI text: the 1-based line and what was expected there.
    Parse {
        /// 1-based line number in the input.
        line: usize,
        /// What was wrong on that line.
        message: String,
    },
    /// A file that could not be read or written.
    Io(String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Size(m) | Error::Point(m) | Error::Parameter(m) | Error::Io(m) => f.write_str(m),
            Error::Parse { line, message } => write!(f, "line {line}: {message}"),
        }
    }
}

impl std::error::Error for Error {}

/// Shorthand for results whose error is [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// Finds the item of `all` called `s`, or an error listing the names. It lives here, at
/// the bottom of the crate, because every layer names things: the heuristics, the
/// search's tie-breaks and filter modes, the planners and the experiment.
pub(crate) fn parse_name<T: Copy>(
    s: &str,
    what: &str,
    all: &[T],
    name: impl Fn(T) -> &'static str,
) -> Result<T> {
    all.iter().copied().find(|&t| name(t) == s).ok_or_else(|| {
        let names: Vec<&str> = all.iter().map(|&t| name(t)).collect();
        Error::Parameter(format!(
            "unknown {what} `{s}`: expected one of {}",
            names.join(", ")
        ))
    })
}
