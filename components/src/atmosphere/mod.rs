//! Atmosphere models.

mod us76;

pub use us76::{Us76, Us76Options};
