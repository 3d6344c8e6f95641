//! Akima's (1970) node slopes and the 1-D Akima spline.
//!
//! An Akima spline is the piecewise cubic Hermite interpolant whose slope at
//! node `i` is a weighted mean of the two neighbouring segment slopes,
//!
//! `t_i = (w₁·m_{i−1} + w₂·m_i)/(w₁ + w₂)`, `w₁ = |m_{i+1} − m_i|`,
//! `w₂ = |m_{i−1} − m_{i−2}|`,
//!
//! where `m_k` is the slope of segment `[x_k, x_{k+1}]`. Where both weights
//! are below 1e-30 (locally straight data) the plain mean `(m_{i−1} + m_i)/2`
//! is used. Two ghost segment slopes at each end come from linear
//! extrapolation of the segment slopes (`m_{−1} = 2m_0 − m_1`,
//! `m_{−2} = 2m_{−1} − m_0`, and likewise at the top end). These are the
//! conventions of the CCBlade.jl airfoil splines, so a 1-D table evaluated
//! here matches CCBlade.jl's `AlphaAF` inside the table.
//!
//! The interpolant is C¹ (value and slope continuous at every node) and
//! reproduces straight lines exactly; it does not overshoot near steps the
//! way a natural cubic spline does.

use crate::error::{PolarError, Result};
use crate::hermite::{hermite_basis, locate};
use crate::scalar::Scalar;

/// Weight threshold below which the two-sided mean slope is used.
const WEIGHT_EPS: f64 = 1e-30;

/// Akima node slopes `t_i` for data `(x_i, y_i)`.
///
/// `x` must be strictly increasing with at least two points and `y` the same
/// length; all values finite.
pub fn akima_slopes(x: &[f64], y: &[f64]) -> Result<Vec<f64>> {
    check_knots(x, "Akima abscissae")?;
    if y.len() != x.len() {
        return Err(PolarError::invalid(format!(
            "Akima spline: {} abscissae but {} ordinates",
            x.len(),
            y.len()
        )));
    }
    if let Some(i) = y.iter().position(|v| !v.is_finite()) {
        return Err(PolarError::invalid(format!(
            "Akima spline: ordinate {i} is not finite ({})",
            y[i]
        )));
    }
    let n = x.len();
    let segments: Vec<f64> = (0..n - 1)
        .map(|k| (y[k + 1] - y[k]) / (x[k + 1] - x[k]))
        .collect();
    if n == 2 {
        return Ok(vec![segments[0]; 2]);
    }
    // Extended segment slopes: ext[k + 2] = segments[k], two ghosts per end.
    let mut ext = vec![0.0; n + 3];
    ext[2..n + 1].copy_from_slice(&segments);
    ext[1] = 2.0 * ext[2] - ext[3];
    ext[0] = 2.0 * ext[1] - ext[2];
    ext[n + 1] = 2.0 * ext[n] - ext[n - 1];
    ext[n + 2] = 2.0 * ext[n + 1] - ext[n];
    Ok((0..n)
        .map(|i| {
            // ext[i..i + 4] = m_{i−2}, m_{i−1}, m_i, m_{i+1}
            let (m0, m1, m2, m3) = (ext[i], ext[i + 1], ext[i + 2], ext[i + 3]);
            let w1 = (m3 - m2).abs();
            let w2 = (m1 - m0).abs();
            if w1 < WEIGHT_EPS && w2 < WEIGHT_EPS {
                0.5 * (m1 + m2)
            } else {
                (w1 * m1 + w2 * m2) / (w1 + w2)
            }
        })
        .collect())
}

/// Checks that knots are finite, strictly increasing and at least two.
pub(crate) fn check_knots(x: &[f64], what: &str) -> Result<()> {
    if x.len() < 2 {
        return Err(PolarError::invalid(format!(
            "{what}: need at least 2 points, got {}",
            x.len()
        )));
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(PolarError::invalid(format!(
            "{what}: value {i} is not finite ({})",
            x[i]
        )));
    }
    if let Some(i) = x.windows(2).position(|w| w[1] <= w[0]) {
        return Err(PolarError::invalid(format!(
            "{what}: must be strictly increasing, but x[{}] = {} follows x[{i}] = {}",
            i + 1,
            x[i + 1],
            x[i]
        )));
    }
    Ok(())
}

/// A 1-D Akima spline `y(x)`, evaluated only inside `[x_0, x_{n−1}]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Akima {
    x: Vec<f64>,
    y: Vec<f64>,
    slope: Vec<f64>,
}

impl Akima {
    /// Builds the spline; see [`akima_slopes`] for the requirements.
    pub fn new(x: &[f64], y: &[f64]) -> Result<Self> {
        let slope = akima_slopes(x, y)?;
        Ok(Self {
            x: x.to_vec(),
            y: y.to_vec(),
            slope,
        })
    }

    /// Value at `x`; errors outside the knot range.
    pub fn eval<S: Scalar>(&self, x: S) -> Result<S> {
        let xr = x.re();
        let (lo, hi) = (self.x[0], self.x[self.x.len() - 1]);
        if !(xr >= lo && xr <= hi) {
            return Err(PolarError::invalid(format!(
                "Akima spline evaluated at {xr}, outside [{lo}, {hi}]"
            )));
        }
        let i = locate(&self.x, xr);
        let h = self.x[i + 1] - self.x[i];
        let [v0, d0, v1, d1] = hermite_basis((x - self.x[i]) / h);
        Ok(v0 * self.y[i]
            + d0 * (h * self.slope[i])
            + v1 * self.y[i + 1]
            + d1 * (h * self.slope[i + 1]))
    }

    /// Value at `x`, extrapolating the end cubics outside the knots (as CCBlade's tables do, so
    /// a value just past ±180° does not fail).
    pub fn eval_extrapolating<S: Scalar>(&self, x: S) -> S {
        let i = locate(&self.x, x.re());
        let h = self.x[i + 1] - self.x[i];
        let [v0, d0, v1, d1] = hermite_basis((x - self.x[i]) / h);
        v0 * self.y[i]
            + d0 * (h * self.slope[i])
            + v1 * self.y[i + 1]
            + d1 * (h * self.slope[i + 1])
    }

    /// The knots.
    pub fn knots(&self) -> &[f64] {
        &self.x
    }

    /// Node slopes.
    pub fn slopes(&self) -> &[f64] {
        &self.slope
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_line_is_exact() {
        let x = [0.0, 0.3, 0.5, 1.2, 2.0];
        let y: Vec<f64> = x.iter().map(|v| 2.0 - 3.0 * v).collect();
        let s = akima_slopes(&x, &y).unwrap();
        assert!(s.iter().all(|v| (v + 3.0).abs() < 1e-14));
        let sp = Akima::new(&x, &y).unwrap();
        assert!((sp.eval(0.77f64).unwrap() - (2.0 - 3.0 * 0.77)).abs() < 1e-14);
    }

    #[test]
    fn interior_slope_matches_hand_computation() {
        // m = [1, 2, 0, 0]; at node 2: w1 = |0 − 0| = 0, w2 = |2 − 1| = 1 → t = m_2 = 0.
        let x = [0.0, 1.0, 2.0, 3.0, 4.0];
        let y = [0.0, 1.0, 3.0, 3.0, 3.0];
        let s = akima_slopes(&x, &y).unwrap();
        assert_eq!(s[2], 0.0);
        // node 1: ghost m_{−1} = 2·1 − 2 = 0; w1 = |0 − 2| = 2, w2 = |1 − 0| = 1,
        // so t_1 = (2·1 + 1·2)/3 = 4/3.
        assert!((s[1] - 4.0 / 3.0).abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_knots_and_range() {
        assert!(akima_slopes(&[0.0, 0.0], &[1.0, 2.0]).is_err());
        assert!(akima_slopes(&[0.0], &[1.0]).is_err());
        assert!(akima_slopes(&[0.0, 1.0], &[1.0]).is_err());
        let sp = Akima::new(&[0.0, 1.0, 2.0], &[0.0, 1.0, 0.0]).unwrap();
        assert!(sp.eval(2.5).is_err());
        assert!(sp.eval(f64::NAN).is_err());
    }
}
