//! Airfoil polar preparation for Solstice's BEM analyses, in the manner of
//! NREL's AirfoilPrep: rotational (3-D) correction, extrapolation to ±180°,
//! and a smooth interpolant in angle of attack and Reynolds number that
//! forward-mode automatic differentiation (num-dual) can pass through.
//!
//! Pipeline ([`Polar::from_rows`]):
//!
//! 1. rows `(Re, α, cl, cd)` on a common grid are grouped into one
//!    [`PolarTable`] per Reynolds number;
//! 2. optionally each table gets the Du–Selig lift / Eggers drag correction
//!    ([`rotational`]), with the lift slope and zero-lift angle fitted to its
//!    linear range ([`linear_lift`]);
//! 3. each table is extended to ±180° with the Viterna–Corrigan model
//!    ([`viterna`]);
//! 4. cl and cd are interpolated by a C¹ bicubic Hermite surface in
//!    `(α, log10 Re)` with Akima node slopes ([`spline2d`], [`akima`]).
//!
//! Angles are in radians throughout. No function panics on bad input; all
//! return [`PolarError`].
#![deny(missing_docs)]

pub mod akima;
pub mod error;
mod hermite;
pub mod linear_lift;
pub mod polar;
pub mod rotational;
pub mod scalar;
pub mod spline2d;
pub mod table;
pub mod viterna;

pub use error::{PolarError, Result};
pub use linear_lift::{fit_linear_lift, fit_linear_range, LinearFitRange, LinearLift};
pub use polar::{Extrapolation, Polar, PolarOptions, PolarRow, RotationSettings};
pub use rotational::{BladeStation, DuSeligConstants, DuSeligEggers};
pub use scalar::Scalar;
pub use spline2d::Spline2D;
pub use table::PolarTable;
pub use viterna::{CdMax, StallPoint, StallSelection, Viterna, ViternaOptions};
