//! The one error type of the crate.
//!
//! Nothing in this crate panics on bad input: every check that can fail
//! returns a [`PolarError`] whose message says what was wrong and where.

use std::fmt;

/// Why a polar could not be built, corrected, extrapolated or evaluated.
#[derive(Debug, Clone, PartialEq)]
pub enum PolarError {
    /// The input data or parameters are inconsistent, non-finite or
    /// non-physical; the message names the offending item.
    InvalidInput(String),
    /// An angle of attack lies outside the tabulated range.
    AlphaOutOfRange {
        /// The requested angle of attack, radians.
        alpha: f64,
        /// Smallest tabulated angle, radians.
        min: f64,
        /// Largest tabulated angle, radians.
        max: f64,
    },
}

impl PolarError {
    /// Shorthand for [`PolarError::InvalidInput`] with a formatted message.
    pub(crate) fn invalid(message: impl Into<String>) -> Self {
        Self::InvalidInput(message.into())
    }
}

impl fmt::Display for PolarError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidInput(message) => write!(f, "invalid polar input: {message}"),
            Self::AlphaOutOfRange { alpha, min, max } => write!(
                f,
                "angle of attack {alpha} rad is outside the table range [{min}, {max}] rad; \
                 extrapolate the polar to ±π first (see `viterna`)"
            ),
        }
    }
}

impl std::error::Error for PolarError {}

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, PolarError>;

/// Fails with a message naming `what` unless `value` is finite.
pub(crate) fn require_finite(value: f64, what: &str) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(PolarError::invalid(format!(
            "{what} must be finite, got {value}"
        )))
    }
}

/// Fails with a message naming `what` unless `value` is finite and > 0.
pub(crate) fn require_positive(value: f64, what: &str) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(PolarError::invalid(format!(
            "{what} must be finite and positive, got {value}"
        )))
    }
}
