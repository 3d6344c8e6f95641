//! Propulsion: the propeller models and the motor that drives them.

mod actuator_disk;
mod blade_structure;
mod motor;

pub use actuator_disk::{ActuatorDisk, ActuatorDiskOptions};
pub use blade_structure::{BladeStructure, BladeStructureOptions};
pub use motor::{Motor, MotorOptions};
