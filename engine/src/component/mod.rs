//! Components: what users write, once, generic over the scalar.
//!
//! - [`ExplicitComponent`]: `setup` declares inputs and outputs and keeps handles;
//!   `compute<S: Scalar>` writes outputs from inputs.
//! - [`ImplicitComponent`]: `residual<S: Scalar>` over inputs and states.
//!
//! The generic method cannot sit on a trait object, so each kind is paired with the erased
//! [`Discipline`] trait through the blanket adapter [`AutoDiff`], which evaluates in `f64` and
//! linearizes by seeding dual numbers, one pass per column colour of the declared sparsity.

mod autodiff;
mod fused;
mod hessian;
mod inner_solve;
mod io;
mod sparsity;
mod staged;
mod traits;
mod wide_pass;

pub use autodiff::AutoDiff;
pub use hessian::HessianPattern;
pub use inner_solve::{solve_scalar, RootBracket, ScalarResidual};
pub use io::{
    Direction, Input, Inputs, Io, Linearity, Output, Outputs, PartialDecl, PartialWrt, VarSpec,
    Variable,
};
pub use sparsity::{colour_columns, Pattern, Sparsity};
pub use staged::Staged;
pub use traits::{ComputeError, Discipline, ExplicitComponent, ImplicitComponent, Kind};
