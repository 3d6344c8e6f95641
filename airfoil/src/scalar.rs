//! The number type the evaluation routines are generic over.

use num_dual::DualNum;

/// A real number or a forward-mode dual number with `f64` parts.
///
/// In num-dual 0.15 the trait `DualNum` carries its primitive type as an
/// associated type, so "`DualNum<f64>`" is spelled `DualNum<Primitive = f64>`.
/// `f64`, `Dual64`, `Dual2_64`, `HyperDual64`, … all implement this trait, so
/// one evaluation routine yields values and exact derivatives alike. Branches
/// (which cell, which formula) are always decided on the real part.
pub trait Scalar: DualNum<Primitive = f64> + Copy {}

impl<T: DualNum<Primitive = f64> + Copy> Scalar for T {}
