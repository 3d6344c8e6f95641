//! The one scalar bound every generic component is written against.
//!
//! [`Scalar`] is an alias trait over num-dual's [`DualNum`]: `f64` evaluates values, `Dual64`
//! first derivatives, and the second-order types (`HyperDual64`, `Dual2_64`) Hessians. This is
//! the only module that names num-dual's bound, so a component never names a concrete dual type.
//!
//! Physics written against `S: Scalar` branches on [`Scalar::value`] (the real part) and brings
//! constants in with [`Scalar::constant`] or mixed arithmetic with `f64`.

use num_dual::DualNum;

/// A number that carries a value and, for dual types, derivative parts.
pub trait Scalar: DualNum<Primitive = f64> + Copy + Send + Sync + 'static {
    /// The real part (the value of the function, without derivatives).
    fn value(&self) -> f64 {
        self.re()
    }

    /// A constant: the value `c` with every derivative part zero.
    fn constant(c: f64) -> Self {
        Self::from(c)
    }

    /// The smaller of two numbers, compared by value (the derivative follows the branch taken).
    fn min_by_value(self, other: Self) -> Self {
        if self.value() <= other.value() {
            self
        } else {
            other
        }
    }

    /// The larger of two numbers, compared by value (the derivative follows the branch taken).
    fn max_by_value(self, other: Self) -> Self {
        if self.value() >= other.value() {
            self
        } else {
            other
        }
    }
}

impl<T: DualNum<Primitive = f64> + Copy + Send + Sync + 'static> Scalar for T {}

/// Re-exports of the num-dual types the engine seeds; components should not need them.
pub mod dual {
    pub use num_dual::{Dual, Dual64, DualNum, DualStruct};
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::Dual64;

    fn f<S: Scalar>(x: S) -> S {
        x * x * 3.0 + x.sin() + S::constant(2.0)
    }

    #[test]
    fn generic_code_differentiates() {
        let d = f(Dual64::new(0.5, 1.0));
        assert!((d.re - (0.75 + 0.5f64.sin() + 2.0)).abs() < 1e-15);
        assert!((d.eps - (3.0 + 0.5f64.cos())).abs() < 1e-15);
        assert_eq!(f(0.5f64), d.re);
    }

    #[test]
    fn min_max_follow_the_value() {
        let a = Dual64::new(1.0, 1.0);
        let b = Dual64::new(2.0, 5.0);
        assert_eq!(a.min_by_value(b).eps, 1.0);
        assert_eq!(a.max_by_value(b).eps, 5.0);
    }
}
