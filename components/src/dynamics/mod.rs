//! Flight dynamics.

mod point_mass;

pub use point_mass::{PointMass, PointMassOptions};
