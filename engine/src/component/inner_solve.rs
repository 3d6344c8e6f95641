//! Scalar root finds inside a component, with derivatives by the implicit function theorem.
//!
//! A component that must solve `r(y, p) = 0` for `y` (an inflow angle, an equilibrium) should not
//! differentiate through the iterations: the iteration count changes with the inputs, and the
//! derivative of a truncated iteration is not the derivative of the root. [`solve_scalar`] finds
//! the root in `f64` by Brent's method (bracketed, superlinear), then lifts it into the caller's
//! scalar type by Newton corrections evaluated in that type. At the exact root one correction
//! carries exact first derivatives (dy/dp = −r_p / r_y); a second makes second derivatives exact
//! for second-order dual types. Brent's method is written here because it is twenty lines and
//! the crates that offer it (argmin, roots) would bring far more than this needs.

use super::traits::ComputeError;
use crate::scalar::Scalar;
use num_dual::Dual;

/// A scalar residual `r(y, p)`, written once, generically.
pub trait ScalarResidual {
    /// The residual at `y` for parameters `params`.
    fn residual<S: Scalar>(&self, y: S, params: &[S]) -> S;
}

/// Where to look for the root, and how precisely.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RootBracket {
    /// One end of the bracket.
    pub lower: f64,
    /// The other end; `r` must change sign between the two.
    pub upper: f64,
    /// Absolute tolerance on `y`.
    pub tolerance: f64,
    /// Iteration limit of the bracketed search.
    pub max_iterations: usize,
}

impl RootBracket {
    /// A bracket with tolerance 1e-14 and 200 iterations.
    pub fn new(lower: f64, upper: f64) -> Self {
        Self {
            lower,
            upper,
            tolerance: 1e-14,
            max_iterations: 200,
        }
    }
}

/// Solves `r(y, p) = 0` in the bracket; the result carries the derivatives of `p`'s scalar type.
pub fn solve_scalar<S: Scalar, R: ScalarResidual>(
    r: &R,
    params: &[S],
    bracket: &RootBracket,
) -> Result<S, ComputeError> {
    let p_re: Vec<f64> = params.iter().map(|p| p.value()).collect();
    let root = brent(|y| r.residual(y, &p_re), bracket)?;
    let lifted: Vec<Dual<S>> = params.iter().map(|&p| Dual::from_re(p)).collect();
    let mut y = S::constant(root);
    let corrections = if S::NDERIV >= 2 { 2 } else { 1 };
    for _ in 0..corrections {
        let rd = r.residual(Dual::new(y, S::one()), &lifted);
        if rd.eps.value() == 0.0 || !rd.eps.value().is_finite() {
            return Err(ComputeError::new(format!(
                "the residual's slope is {} at the root y = {root}: the root is not regular",
                rd.eps.value()
            )));
        }
        y -= rd.re / rd.eps;
    }
    Ok(y)
}

/// Brent's method on `f` over the bracket (Brent 1973, ch. 4).
fn brent(f: impl Fn(f64) -> f64, b: &RootBracket) -> Result<f64, ComputeError> {
    let (mut a, mut bb) = (b.lower, b.upper);
    let (mut fa, mut fb) = (f(a), f(bb));
    if !(fa.is_finite() && fb.is_finite()) {
        return Err(ComputeError::new(format!(
            "the residual is not finite at the bracket [{a}, {bb}]"
        )));
    }
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(bb);
    }
    if fa.signum() == fb.signum() {
        return Err(ComputeError::new(format!(
            "no sign change of the residual in [{a}, {bb}] (r = {fa:.3e}, {fb:.3e})"
        )));
    }
    let (mut c, mut fc) = (a, fa);
    let (mut d, mut e) = (bb - a, bb - a);
    for _ in 0..b.max_iterations {
        if fb.signum() == fc.signum() {
            (c, fc) = (a, fa);
            d = bb - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            (a, fa) = (bb, fb);
            (bb, fb) = (c, fc);
            (c, fc) = (a, fa);
        }
        let tol = 2.0 * f64::EPSILON * bb.abs() + 0.5 * b.tolerance;
        let m = 0.5 * (c - bb);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(bb);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            // inverse quadratic interpolation, or the secant step when only two points differ
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * m * s, 1.0 - s)
            } else {
                let q = fa / fc;
                let r = fb / fc;
                (
                    s * (2.0 * m * q * (q - r) - (bb - a) * (r - 1.0)),
                    (q - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        (a, fa) = (bb, fb);
        bb += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(bb);
        if !fb.is_finite() {
            return Err(ComputeError::new(format!(
                "the residual is not finite at y = {bb}"
            )));
        }
    }
    Err(ComputeError::new(format!(
        "the bracketed root search did not converge in {} iterations",
        b.max_iterations
    )))
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::{Dual64, HyperDual64};

    /// y³ + p0·y − p1 = 0
    struct Cubic;
    impl ScalarResidual for Cubic {
        fn residual<S: Scalar>(&self, y: S, p: &[S]) -> S {
            y * y * y + p[0] * y - p[1]
        }
    }

    #[test]
    fn root_and_first_derivative_match_the_implicit_function_theorem() {
        let b = RootBracket::new(0.0, 10.0);
        let p = [Dual64::new(2.0, 1.0), Dual64::new(12.0, 0.0)];
        let y = solve_scalar(&Cubic, &p, &b).unwrap();
        assert!((y.re - 2.0).abs() < 1e-13); // 8 + 4 − 12 = 0
                                             // dy/dp0 = −r_p0 / r_y = −y / (3y² + p0) = −2/14
        assert!((y.eps + 2.0 / 14.0).abs() < 1e-13);
    }

    #[test]
    fn second_derivatives_are_exact_with_two_corrections() {
        let b = RootBracket::new(0.0, 10.0);
        // d²y/dp1²: y' = 1/(3y²+p0), y'' = −6y y'^3
        let p = [
            HyperDual64::from(2.0),
            HyperDual64::new(12.0, 1.0, 1.0, 0.0),
        ];
        let y = solve_scalar(&Cubic, &p, &b).unwrap();
        let yp = 1.0 / 14.0;
        assert!((y.eps1 - yp).abs() < 1e-13);
        assert!((y.eps1eps2 + 6.0 * 2.0 * yp.powi(3)).abs() < 1e-13);
    }

    #[test]
    fn a_bracket_without_sign_change_is_an_error() {
        let b = RootBracket::new(3.0, 10.0);
        let err = solve_scalar(&Cubic, &[2.0, 12.0], &b).unwrap_err();
        assert!(err.message.contains("no sign change"));
    }
}
