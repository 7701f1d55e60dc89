//! The error of a parameter that is not physical and the checks that produce it, shared by the
//! parameters and the trajectory (a leaf module, so neither imports the other for them).

/// A parameter that is not physical, or inconsistent with the others.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParameterError {
    /// A value is NaN or infinite.
    #[error("{name} is {value}: it must be a finite number")]
    NotFinite {
        /// The parameter's name in the project vocabulary.
        name: String,
        /// Its value.
        value: f64,
    },
    /// A value lies outside its physical range.
    #[error("{name} = {value}: {bound}")]
    OutOfRange {
        /// The parameter's name in the project vocabulary.
        name: String,
        /// Its value.
        value: f64,
        /// The range it must lie in, in words with the unit.
        bound: String,
    },
    /// Collections that must have one entry per finger do not.
    #[error("{what}")]
    Inconsistent {
        /// What does not fit.
        what: String,
    },
}

pub(crate) fn ensure_finite(name: &str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ParameterError::NotFinite {
            name: name.into(),
            value,
        })
    }
}

pub(crate) fn ensure_positive(name: &str, value: f64, unit: &str) -> Result<(), ParameterError> {
    ensure_finite(name, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(ParameterError::OutOfRange {
            name: name.into(),
            value,
            bound: format!("must be > 0 {unit}"),
        })
    }
}

pub(crate) fn ensure_non_negative(
    name: &str,
    value: f64,
    unit: &str,
) -> Result<(), ParameterError> {
    ensure_finite(name, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(ParameterError::OutOfRange {
            name: name.into(),
            value,
            bound: format!("must be >= 0 {unit}"),
        })
    }
}
