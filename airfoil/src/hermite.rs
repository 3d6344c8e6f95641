//! Cubic Hermite basis on the unit interval and knot-interval lookup, shared
//! by the 1-D and 2-D splines.

use crate::scalar::Scalar;

/// Cubic Hermite basis at `t ∈ [0, 1]`: `[h00, h10, h01, h11]`, so that
/// `p(t) = h00·y0 + h10·(h·s0) + h01·y1 + h11·(h·s1)` interpolates values
/// `y0, y1` and slopes `s0, s1` on an interval of width `h`.
pub(crate) fn hermite_basis<S: Scalar>(t: S) -> [S; 4] {
    let t2 = t * t;
    let t3 = t2 * t;
    [
        t3 * 2.0 - t2 * 3.0 + 1.0,
        t3 - t2 * 2.0 + t,
        t3 * -2.0 + t2 * 3.0,
        t3 - t2,
    ]
}

/// Index `i` of the knot interval `[x_i, x_{i+1}]` that holds `v`, clamped to
/// the first or last interval when `v` is outside. `x` has ≥ 2 knots.
pub(crate) fn locate(x: &[f64], v: f64) -> usize {
    let above = x.partition_point(|&k| k <= v);
    above.saturating_sub(1).min(x.len() - 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basis_end_values() {
        assert_eq!(hermite_basis(0.0), [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(hermite_basis(1.0), [0.0, 0.0, 1.0, 0.0]);
    }

    #[test]
    fn locate_clamps() {
        let x = [0.0, 1.0, 2.0];
        assert_eq!(locate(&x, -1.0), 0);
        assert_eq!(locate(&x, 0.0), 0);
        assert_eq!(locate(&x, 1.0), 1);
        assert_eq!(locate(&x, 2.0), 1);
        assert_eq!(locate(&x, 5.0), 1);
    }
}
