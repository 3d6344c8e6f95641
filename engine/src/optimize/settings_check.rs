//! The checks the optimizers' settings share, each failing with the field's name and a message
//! that names it and what was found (the form a file's loader locates).

/// A failed check: the field's name and the message.
pub(crate) type Failure = (String, String);

/// Every one of `fields` positive and finite.
pub(crate) fn positive(fields: &[(&str, f64)]) -> Result<(), Failure> {
    match fields.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
        Some((name, v)) => Err(failure(
            name,
            format!("{name} must be positive and finite, found {v}"),
        )),
        None => Ok(()),
    }
}

/// Every one of `fields` at least 1.
pub(crate) fn at_least_one(fields: &[(&str, usize)]) -> Result<(), Failure> {
    match fields.iter().find(|(_, v)| *v == 0) {
        Some((name, _)) => Err(failure(name, format!("{name} must be at least 1, found 0"))),
        None => Ok(()),
    }
}

/// The failure of field `name`.
pub(crate) fn failure(name: &str, message: String) -> Failure {
    (name.to_string(), message)
}
