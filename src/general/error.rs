//! The errors of the general model: a hand file that cannot be used, and a step or a
//! controller call that cannot be made; with the checks that raise them.

/// A hand file that cannot be used: the message names the key (and the line for syntax and
/// type errors, which the TOML parser locates).
#[derive(Debug, thiserror::Error)]
pub enum HandFileError {
    /// The file cannot be read.
    #[error("cannot read hand file {path}: {source}")]
    Read {
        /// The file.
        path: std::path::PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The file is not TOML of the expected keys and types.
    #[error("{origin}: {source}")]
    Syntax {
        /// The file (or text) the hand came from.
        origin: String,
        /// The underlying error.
        source: Box<toml::de::Error>,
    },
    /// A value is not valid for a hand.
    #[error("{origin}: `{key}`: {message}")]
    Invalid {
        /// The file (or text) the hand came from.
        origin: String,
        /// The key, as written in the file.
        key: String,
        /// What is wrong with it.
        message: String,
    },
}

/// A step, a controller call or a closed-loop period that cannot be made. No call returns a
/// NaN silently: a non-finite input or state is this error.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeneralError {
    /// The step duration (s) is negative or not finite.
    #[error("step duration {0} s must be finite and >= 0")]
    InvalidDuration(f64),
    /// An input slice has the wrong length for the hand.
    #[error("{what} has {got} values, the hand needs {expected}")]
    WrongLength {
        /// Which input.
        what: &'static str,
        /// How many values the hand needs.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// An input or state is NaN or infinite.
    #[error("{what} is not finite ({value})")]
    NotFinite {
        /// Which input or state value.
        what: String,
        /// The value.
        value: f64,
    },
    /// A finger index (0-based) beyond the hand's fingers.
    #[error("finger {finger} does not exist: the hand has fingers 0 to {}", .count - 1)]
    FingerIndex {
        /// The index asked for.
        finger: usize,
        /// How many fingers the hand has.
        count: usize,
    },
    /// The plant state diverged.
    #[error("the plant state diverged at t = {time} s (an unstable closed loop leaving the grasp, or a hand stiffer than the integrator resolves within its step limits)")]
    Diverged {
        /// When the state stopped being finite (s).
        time: f64,
    },
    /// The lanes' instruction set asked for (`SOFTFINGER_LANES_ISA`) is unknown or not
    /// available on this CPU.
    #[error("lanes instruction set `{value}` cannot be used: {reason}")]
    InstructionSet {
        /// The set asked for.
        value: String,
        /// Why it cannot be used.
        reason: String,
    },
}

/// A hand-file error at `key`.
pub(crate) fn invalid(
    origin: &str,
    key: impl Into<String>,
    message: impl Into<String>,
) -> HandFileError {
    HandFileError::Invalid {
        origin: origin.to_owned(),
        key: key.into(),
        message: message.into(),
    }
}

/// Checks that `values` has `expected` entries, all finite.
pub(crate) fn ensure_length(
    what: &'static str,
    values: &[f64],
    expected: usize,
) -> Result<(), GeneralError> {
    ensure_count(what, values.len(), expected)?;
    if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(GeneralError::NotFinite {
            what: format!("{what}[{}]", index + 1),
            value,
        });
    }
    Ok(())
}

/// Checks that a slice (an output, or not of numbers) has `expected` entries.
pub(crate) fn ensure_count(
    what: &'static str,
    got: usize,
    expected: usize,
) -> Result<(), GeneralError> {
    if got != expected {
        return Err(GeneralError::WrongLength {
            what,
            expected,
            got,
        });
    }
    Ok(())
}
