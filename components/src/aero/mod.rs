//! Aerodynamics.

mod srhale_wing;

pub use srhale_wing::{SrhaleWing, SrhaleWingOptions};
