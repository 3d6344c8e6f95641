//! The sun and solar capture: its position along the trajectory, the wing's obliquity to it,
//! and the panels' power.

mod clear_sky;
mod obliquity;
mod panels;
mod position;

pub use clear_sky::{earth_sun_distance, ClearSky, ClearSkyOptions};
pub use obliquity::{Obliquity, ObliquityOptions};
pub use panels::{Panels, PanelsOptions};
pub use position::{spa, Position, PositionOptions};
