//! Phases (trajectories): a phase in the YAML becomes ordinary model pieces.
//!
//! [`expand`] turns a [`PhaseSpec`](crate::spec::PhaseSpec) into components vectorized over the transcription's nodes,
//! the built-in time, collocation and quadrature components, design variables for every state
//! and control at every node (fixed ends as equal bounds), defect equality constraints, path and
//! boundary constraints, and the objective. The result is solved like any other problem; the
//! `monolithic` driver with `ipm` gets exact sparse Jacobians and Hessians of all of it.

mod between;
mod builtins;
mod expand;
pub mod transcription;

pub use builtins::register;
pub(crate) use expand::rate_location;
pub use expand::{expand, PhaseLayout};
