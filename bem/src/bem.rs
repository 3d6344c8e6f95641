//! Blade-element momentum theory: the one-unknown (inflow angle φ) residual method of
//! Ning (2014, Wind Energy 17(9), doi:10.1002/we.1636) as extended in CCBlade.jl
//! (Ning 2021, Struct. Multidisc. Optim. 64(2), doi:10.1007/s00158-021-02883-6).
//!
//! # Method
//! Each blade section is solved on its own. For a trial inflow angle φ (measured from the rotor
//! plane) the section's angle of attack `α = θ + pitch − φ` gives `cl, cd` from the airfoil, the
//! blade-element forces give the axial and tangential induction `a`, `a'` (momentum region, or
//! Buhl's empirical high-thrust relation, see [`HighThrust`]), and the residual
//! `R(φ) = sinφ/(1 + a) − (Vx/Vy)·cosφ/(1 − a')` says whether φ is consistent with the inflow it
//! implies ([`residual()`]). Hover (`Vx = 0`) and parked (`Vy = 0`) sections use their own residuals.
//! The root is bracketed by scanning ten points in each of four φ "quadrants" in an order set by
//! the signs of `Vx` and `Vy` (first sign change wins) and then polished by Brent's method.
//!
//! # Conventions
//! The internal convention is a **propeller**: `x` is axial, `y` tangential; the axial induced
//! velocity `u = a·Vx` adds to `Vx` and the tangential one `v = a'·Vy` subtracts from `Vy`, so a
//! thrusting propeller has `a > 0`. For a propeller `Vx = V∞` and `Vy = Ω r` ([`SimpleInflow`]).
//! A wind turbine ([`Rotor::turbine`]) is the same physics with the polar mirrored (evaluated at
//! `−α` with `cl` negated) and the signed outputs negated, see [`Outputs`].
//!
//! # Scalars and derivatives
//! Everything that carries a derivative is generic over `S:` [`BemScalar`], which is exactly
//! `num_dual::DualNum<Primitive = f64> + Copy` (the host's `Scalar` implies it): `f64` for values,
//! `Dual64` (or any other num-dual type) for derivatives. The root φ* is found in `f64` — the
//! iteration count of a bracketed search depends on the inputs, and differentiating through it
//! would not give the derivative of the root. The root is then lifted into `S` by the implicit
//! function theorem ([`solve()`]): the residual is evaluated once more in the nested dual type
//! `Dual<S>` at φ*, which yields `R` with its input derivatives (`∂R/∂x`) and `∂R/∂φ`, and one
//! Newton step `φ = φ* − (R − R(φ*)) / (∂R/∂φ)` is taken in `S`. Subtracting the `f64` value
//! `R(φ*)` keeps the value of φ exactly the `f64` root (the other outputs then agree with the
//! `f64` ones to rounding: num-dual divides by multiplying with a reciprocal), and the
//! derivative part of φ is exactly `−(∂R/∂x)/(∂R/∂φ)`. For second-order scalar types
//! (`S::NDERIV ≥ 2`) a second Newton step makes second derivatives exact as well. All outputs are
//! then recomputed in `S` at that φ. This is what CCBlade.jl does through ImplicitAD.
//!
//! # Root finding
//! Brent's method is written here ([`brent`], about sixty lines) rather than taken from a crate:
//! the reference numbers (1e-8 regression tests) were made with SciPy's `brentq` stopping rule,
//! which CCBlade.jl's FLOWMath `brent` follows (absolute tolerance 2e-12, relative 4·ε, 100
//! iterations), and a dependency would have to be checked and pinned to reproduce exactly that
//! rule; general crates that offer Brent (`roots`, `argmin`) also bring far more than this needs.
//!
//! # Failures
//! Nothing here panics on bad input. A section whose residual has no sign change in any quadrant
//! is an error carrying the section index and operating point ([`BemError`]); CCBlade.jl instead
//! warns and returns zero loads for that section, which [`solve_rotor_zero_on_failure`] reproduces
//! (returning the errors as the warnings).
//!
//! # Submodules
//! [`airfoil`] and [`airfoil_table`] (polars, splined by `solstice-airfoil`'s Akima), [`inflow`] (velocity
//! transformations), [`mod@residual`] (the residual), [`brent`], [`mod@solve`] (bracketing and the
//! implicit-function lift), [`integrate`] (thrust, torque and coefficients).

pub mod airfoil;
pub mod airfoil_table;
pub mod brent;
pub mod inflow;
pub mod integrate;
pub mod residual;
pub mod solve;
pub mod types;

pub use airfoil::{Airfoil, LinearPolar};
pub use airfoil_table::{AirfoilTable, AirfoilTableError, AngleUnit};
pub use inflow::{SimpleInflow, WindTurbineInflow};
pub use integrate::{
    helicopter_coefficients, integrate_loads, propeller_coefficients, thrust_torque,
    turbine_coefficients, HelicopterCoefficients, PropellerCoefficients, Quadrature,
    TurbineCoefficients,
};
pub use residual::residual;
pub use solve::{
    inflow_root, solve, solve_at_root, solve_rotor, solve_rotor_zero_on_failure, BemError,
    SectionFailure,
};
pub use types::{HighThrust, OperatingPoint, Outputs, Rotor, Section, TipLoss};

use num_dual::DualNum;

/// The scalar bound of this module: a num-dual number over `f64` that is `Copy`.
///
/// `f64` evaluates values, `Dual64` first derivatives; the nested `Dual<S>` used for `∂R/∂φ`
/// satisfies it whenever `S` does. Implemented for every such type.
pub trait BemScalar: DualNum<Primitive = f64> + Copy {}

impl<T: DualNum<Primitive = f64> + Copy> BemScalar for T {}
