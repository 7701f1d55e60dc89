//! The one error type of the command-line program: a message for the user, printed as
//! `error: ...` with exit code 2.

use std::fmt;
use std::path::Path;

use softfinger::ScenarioError;

/// Why a command failed, in words that name the file, key or value at fault.
#[derive(Debug)]
pub struct CliError(String);

/// The result of a command.
pub type CliResult<T> = Result<T, CliError>;

impl CliError {
    /// An error with a complete message.
    pub fn new(message: impl Into<String>) -> CliError {
        CliError(message.into())
    }

    /// A failure to `action` (e.g. "write") the file at `path`.
    pub fn file(action: &str, path: &Path, cause: impl fmt::Display) -> CliError {
        CliError(format!("cannot {action} {}: {cause}", path.display()))
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(&self.0)
    }
}

impl From<ScenarioError> for CliError {
    fn from(error: ScenarioError) -> CliError {
        CliError(error.to_string())
    }
}
