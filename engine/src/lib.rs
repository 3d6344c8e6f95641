//! # solstice-engine
//!
//! The framework of Solstice, a declarative MDO engine: components written once over a generic
//! scalar with AD partials, units, a model graph with coupled blocks and their solvers, exact
//! total derivatives, optimizers behind one NLP interface, and drivers that decide who owns the
//! coupling. It knows no physics: disciplines live in `solstice-components`.
#![warn(missing_docs)]
// Setup errors carry their YAML location and context by value; they are built once, on a cold
// path, so their size does not matter.
#![allow(clippy::result_large_err)]

pub mod check;
pub mod component;
pub mod coupling;
pub mod driver;
pub mod error;
pub mod expr;
mod helper;
pub mod linalg;
pub mod memo;
pub mod model;
pub mod nlp;
pub mod optimize;
pub mod phase;
pub mod registry;
pub mod scalar;
pub mod spec;
#[cfg(test)]
mod test_random;
pub mod totals;
pub mod units;
pub mod yaml;

/// The curated surface for component authors.
pub mod prelude {
    pub use crate::component::{
        AutoDiff, ComputeError, Discipline, ExplicitComponent, ImplicitComponent, Input, Inputs,
        Io, Output, Outputs, Sparsity, VarSpec,
    };
    pub use crate::registry::Registry;
    pub use crate::scalar::Scalar;
}
