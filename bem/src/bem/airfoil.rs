//! The airfoil polar interface and an analytic polar.

use super::BemScalar;

/// A polar: lift and drag coefficients at an angle of attack, Reynolds and Mach number.
///
/// The method is generic in the scalar so the same polar serves the `f64` root search, the
/// dual-number derivative pass and the nested `Dual<S>` evaluation of `∂R/∂φ`; derivatives of
/// `cl, cd` with respect to `alpha` (and `re`, `mach` where the polar depends on them) flow through.
pub trait Airfoil {
    /// `(cl, cd)` at angle of attack `alpha` \[rad\], Reynolds number `re` and Mach number `mach`.
    fn coefficients<S: BemScalar>(&self, alpha: S, re: S, mach: S) -> (S, S);
}

impl<A: Airfoil> Airfoil for &A {
    fn coefficients<S: BemScalar>(&self, alpha: S, re: S, mach: S) -> (S, S) {
        (**self).coefficients(alpha, re, mach)
    }
}

/// An analytic polar: `cl = m (α − α0)` clipped to `[cl_min, cl_max]`,
/// `cd = cd0 + cd1·cl + cd2·cl²`; independent of Reynolds and Mach number.
///
/// CCBlade's `SimpleAF` is the case `cd1 = 0`; the aerodynamics4students verification polar is
/// `m = 6.2`, `cd = 0.008 − 0.003 cl + 0.01 cl²`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearPolar {
    /// Lift-curve slope `m` \[1/rad\].
    pub lift_slope: f64,
    /// Zero-lift angle of attack `α0` \[rad\].
    pub alpha0: f64,
    /// Lower clip of `cl` (`−∞` for none).
    pub cl_min: f64,
    /// Upper clip of `cl` (`+∞` for none).
    pub cl_max: f64,
    /// Constant drag term `cd0`.
    pub cd0: f64,
    /// Drag term linear in `cl`.
    pub cd1: f64,
    /// Drag term quadratic in `cl`.
    pub cd2: f64,
}

impl LinearPolar {
    /// An unclipped polar `cl = m(α − α0)`, `cd = cd0 + cd1 cl + cd2 cl²`.
    pub fn new(lift_slope: f64, alpha0: f64, cd0: f64, cd1: f64, cd2: f64) -> Self {
        Self {
            lift_slope,
            alpha0,
            cl_min: f64::NEG_INFINITY,
            cl_max: f64::INFINITY,
            cd0,
            cd1,
            cd2,
        }
    }
}

impl Airfoil for LinearPolar {
    fn coefficients<S: BemScalar>(&self, alpha: S, _re: S, _mach: S) -> (S, S) {
        let linear = (alpha - self.alpha0) * self.lift_slope;
        let cl = if linear.re() > self.cl_max {
            S::from(self.cl_max)
        } else if linear.re() < self.cl_min {
            S::from(self.cl_min)
        } else {
            linear
        };
        let cd = S::from(self.cd0) + cl * self.cd1 + cl * cl * self.cd2;
        (cl, cd)
    }
}
