//! Solar capture: the wing's obliquity to the sun and the panels' power.

mod obliquity;
mod panels;

pub use obliquity::{Obliquity, ObliquityOptions};
pub use panels::{Panels, PanelsOptions};
