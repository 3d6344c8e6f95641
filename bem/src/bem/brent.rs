//! Brent's bracketed root finder (Brent 1973, ch. 4), with the stopping rule of SciPy's `brentq`
//! that CCBlade.jl's reference numbers were produced with.
//!
//! The search keeps a bracket `[x, x_blk]` with a sign change, tries inverse quadratic
//! interpolation (or the secant step when only two points are distinct), and falls back to
//! bisection when the trial step is not short enough. It stops when half the bracket is below
//! `(atol + rtol·|x|)/2` or the residual is exactly zero.

/// Tolerances and iteration limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrentOptions {
    /// Absolute tolerance on the root.
    pub atol: f64,
    /// Relative tolerance on the root.
    pub rtol: f64,
    /// Iteration limit; when reached the last iterate (still inside the bracket) is returned.
    pub max_iter: usize,
}

impl Default for BrentOptions {
    /// CCBlade.jl's values: `atol = 2e-12`, `rtol = 4ε`, 100 iterations.
    fn default() -> Self {
        Self {
            atol: 2e-12,
            rtol: 4.0 * f64::EPSILON,
            max_iter: 100,
        }
    }
}

/// A root of `f` between `a` and `b`, or `None` if `f(a)` and `f(b)` have the same strict sign
/// (or either is NaN).
pub fn brent(f: impl Fn(f64) -> f64, a: f64, b: f64, opts: &BrentOptions) -> Option<f64> {
    // `x` is the current best estimate, `x_prev` the previous one, `x_blk` the far end of the
    // bracket; `step` the step just taken and `step_prev` the one before.
    let (mut x_prev, mut x) = (a, b);
    let (mut f_prev, mut fx) = (f(x_prev), f(x));
    if f_prev.is_nan() || fx.is_nan() || f_prev * fx > 0.0 {
        return None;
    }
    if f_prev == 0.0 {
        return Some(x_prev);
    }
    if fx == 0.0 {
        return Some(x);
    }
    let (mut x_blk, mut f_blk) = (0.0, 0.0);
    let (mut step_prev, mut step) = (0.0, 0.0);

    for _ in 0..opts.max_iter {
        if f_prev * fx < 0.0 {
            // The sign change is between the last two iterates: restart the bracket there.
            x_blk = x_prev;
            f_blk = f_prev;
            step = x - x_prev;
            step_prev = step;
        }
        if f_blk.abs() < fx.abs() {
            // Keep the smaller residual as the current estimate.
            (x_prev, x, x_blk) = (x, x_blk, x);
            (f_prev, fx, f_blk) = (fx, f_blk, fx);
        }

        let tol = (opts.atol + opts.rtol * x.abs()) / 2.0;
        let bisect = (x_blk - x) / 2.0;
        if fx == 0.0 || bisect.abs() < tol {
            return Some(x);
        }

        let mut take_bisection = true;
        if step_prev.abs() > tol && fx.abs() < f_prev.abs() {
            let trial = if x_prev == x_blk {
                // Secant through the two distinct points.
                -fx * (x - x_prev) / (fx - f_prev)
            } else {
                // Inverse quadratic interpolation through three points.
                let d_prev = (f_prev - fx) / (x_prev - x);
                let d_blk = (f_blk - fx) / (x_blk - x);
                -fx * (f_blk * d_blk - f_prev * d_prev) / (d_blk * d_prev * (f_blk - f_prev))
            };
            if 2.0 * trial.abs() < step_prev.abs().min(3.0 * bisect.abs() - tol) {
                step_prev = step;
                step = trial;
                take_bisection = false;
            }
        }
        if take_bisection {
            step_prev = bisect;
            step = bisect;
        }

        x_prev = x;
        f_prev = fx;
        x += if step.abs() > tol {
            step
        } else if bisect > 0.0 {
            tol
        } else {
            -tol
        };
        fx = f(x);
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_roots() {
        let o = BrentOptions::default();
        let r = brent(|x| x * x - 2.0, 0.0, 2.0, &o).unwrap();
        assert!((r - 2f64.sqrt()).abs() < 1e-12);
        let r = brent(|x| x.cos() - x, 1.0, 0.0, &o).unwrap();
        assert!((r - 0.739_085_133_215_160_6).abs() < 1e-12);
        // A step function: converges onto the jump.
        let r = brent(|x| if x < 0.3 { -1.0 } else { 1.0 }, 0.0, 1.0, &o).unwrap();
        assert!((r - 0.3).abs() < 1e-11);
        assert_eq!(brent(|x| x, 0.0, 1.0, &o), Some(0.0));
    }

    #[test]
    fn refuses_a_non_bracket() {
        let o = BrentOptions::default();
        assert_eq!(brent(|x| x * x + 1.0, -1.0, 1.0, &o), None);
        assert_eq!(brent(|_| f64::NAN, -1.0, 1.0, &o), None);
    }
}
