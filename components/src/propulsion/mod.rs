//! Propulsion: the propeller models and the motor that drives them.

mod actuator_disk;
mod motor;

pub use actuator_disk::{ActuatorDisk, ActuatorDiskOptions};
pub use motor::{Motor, MotorOptions};
