//! The errors of the general model: a hand file that cannot be used, and a step or a
//! controller call that cannot be made; with the checks that raise them.

/// A hand file that cannot be used: the message names the key (and the line for syntax and
/// type errors, which the TOML parser locates).
#[derive(Debug, thiserror::Error)]
pub enum HandFileError {
    #[error("cannot read hand file {path}: {source}")]
    Read {
        path: std::path::PathBuf,
        source: std::io::Error,
    },
    #[error("{origin}: {source}")]
    Syntax {
        origin: String,
        source: Box<toml::de::Error>,
    },
    #[error("{origin}: `{key}`: {message}")]
    Invalid {
        origin: String,
        key: String,
        message: String,
    },
}

/// A step, a controller call or a closed-loop period that cannot be made. No call returns a
/// NaN silently: a non-finite input or state is this error.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeneralError {
    #[error("step duration {0} s must be finite and >= 0")]
    InvalidDuration(f64),
    #[error("{what} has {got} values, the hand needs {expected}")]
    WrongLength {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    #[error("{what} is not finite ({value})")]
    NotFinite { what: String, value: f64 },
    #[error("the plant state diverged at t = {time} s (an unstable closed loop leaving the grasp, or a hand stiffer than the integrator resolves within its step limits)")]
    Diverged { time: f64 },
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
    if values.len() != expected {
        return Err(GeneralError::WrongLength {
            what,
            expected,
            got: values.len(),
        });
    }
    if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(GeneralError::NotFinite {
            what: format!("{what}[{}]", index + 1),
            value,
        });
    }
    Ok(())
}
