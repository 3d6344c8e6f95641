//! Propulsion.

mod actuator_disk;

pub use actuator_disk::{ActuatorDisk, ActuatorDiskOptions};
