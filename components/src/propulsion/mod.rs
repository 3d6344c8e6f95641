//! Propulsion: the propeller models and the motor that drives them.

mod actuator_disk;
pub mod apc;
mod bem;
mod blade_structure;
mod curves;
mod motor;
mod polar_data;

pub use actuator_disk::{ActuatorDisk, ActuatorDiskOptions};
pub use bem::{Bem, BemOptions};
pub use blade_structure::{BladeStructure, BladeStructureOptions};
pub use curves::{
    OutsideTable, PerformanceTable, PerformanceTableOptions, PropellerCurves,
    PropellerCurvesOptions,
};
pub use motor::{Motor, MotorOptions};
