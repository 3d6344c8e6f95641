//! Checks shared by the components' constructors.

/// `Err` naming the first option that is not a finite positive number.
pub(crate) fn require_positive(options: &[(&str, f64)]) -> Result<(), String> {
    match options.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
        Some((name, v)) => Err(format!("`{name}` must be positive, found {v}")),
        None => Ok(()),
    }
}
