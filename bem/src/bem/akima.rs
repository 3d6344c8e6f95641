//! Akima's (1970) piecewise-cubic interpolating spline, evaluated generically so that
//! derivatives with respect to the abscissa flow through dual numbers.
//!
//! The variant is the one CCBlade.jl's airfoil tables assume (FLOWMath `Akima` with
//! `delta_x = 0`):
//! * segment slopes `m_i = (y_{i+1} − y_i)/(x_{i+1} − x_i)`, with two ghost slopes at each end
//!   by linear extrapolation (`m_0 = 2m_1 − m_2`, `m_{−1} = 2m_0 − m_1`, likewise at the top);
//! * the slope at knot `i` is `t_i = (w1 m_{i−1} + w2 m_i)/(w1 + w2)` with weights
//!   `w1 = |m_{i+1} − m_i|`, `w2 = |m_{i−1} − m_{i−2}|`, or `(m_{i−1} + m_i)/2` when both
//!   weights are below 1e-30;
//! * each interval is the Hermite cubic through its end values and slopes, and outside the
//!   table the first or last cubic is **extrapolated**.
//!
//! The knots and values are `f64` data; the evaluation point may be any [`BemScalar`].

use super::BemScalar;
use std::fmt;

/// Weights below this count as zero (both zero: average the two neighbouring slopes).
const WEIGHT_EPS: f64 = 1e-30;

/// Why a spline could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum AkimaError {
    /// The abscissa and ordinate have different lengths.
    LengthMismatch {
        /// Number of abscissae.
        x: usize,
        /// Number of ordinates.
        y: usize,
    },
    /// Fewer than two points.
    TooFewPoints(usize),
    /// A value is NaN or infinite (index given).
    NonFinite(usize),
    /// The abscissae are not strictly increasing at this index.
    NotIncreasing(usize),
}

impl fmt::Display for AkimaError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::LengthMismatch { x, y } => write!(f, "{x} abscissae but {y} ordinates"),
            Self::TooFewPoints(n) => write!(f, "an Akima spline needs two points or more, got {n}"),
            Self::NonFinite(i) => write!(f, "point {i} is not finite"),
            Self::NotIncreasing(i) => write!(f, "abscissae are not strictly increasing at {i}"),
        }
    }
}

impl std::error::Error for AkimaError {}

/// An Akima spline through `(x_i, y_i)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Akima {
    /// Knots (strictly increasing).
    x: Vec<f64>,
    /// Per interval: the cubic `c0 + c1 d + c2 d² + c3 d³` with `d = x − x_i`.
    cubics: Vec<[f64; 4]>,
}

impl Akima {
    /// Builds the spline; the knots must be finite and strictly increasing.
    pub fn new(x: &[f64], y: &[f64]) -> Result<Self, AkimaError> {
        let n = x.len();
        if y.len() != n {
            return Err(AkimaError::LengthMismatch { x: n, y: y.len() });
        }
        if n < 2 {
            return Err(AkimaError::TooFewPoints(n));
        }
        if let Some(i) = (0..n).find(|&i| !(x[i].is_finite() && y[i].is_finite())) {
            return Err(AkimaError::NonFinite(i));
        }
        if let Some(i) = (1..n).find(|&i| x[i] <= x[i - 1]) {
            return Err(AkimaError::NotIncreasing(i));
        }
        let slopes = extended_slopes(x, y);
        let knot_slopes: Vec<f64> = (0..n).map(|i| knot_slope(&slopes[i..i + 4])).collect();
        let cubics = (0..n - 1)
            .map(|i| {
                let dx = x[i + 1] - x[i];
                let (m, t0, t1) = (slopes[i + 2], knot_slopes[i], knot_slopes[i + 1]);
                [
                    y[i],
                    t0,
                    (3.0 * m - 2.0 * t0 - t1) / dx,
                    (t0 + t1 - 2.0 * m) / (dx * dx),
                ]
            })
            .collect();
        Ok(Self {
            x: x.to_vec(),
            cubics,
        })
    }

    /// The spline at `x` (extrapolating the end cubics outside the knots).
    pub fn eval<S: BemScalar>(&self, x: S) -> S {
        let j = self.interval(x.re());
        let [c0, c1, c2, c3] = self.cubics[j];
        let d = x - self.x[j];
        let d2 = d * d;
        let d3 = d2 * d;
        S::from(c0) + d * c1 + d2 * c2 + d3 * c3
    }

    /// The knots.
    pub fn knots(&self) -> &[f64] {
        &self.x
    }

    /// Index of the interval used at `x`: the last knot `≤ x`, clamped to the first and last
    /// intervals (a NaN goes to the first, and evaluates to NaN).
    fn interval(&self, x: f64) -> usize {
        let at_or_below = self.x.partition_point(|&k| k <= x);
        at_or_below.saturating_sub(1).min(self.cubics.len() - 1)
    }
}

/// Segment slopes with two ghost slopes at each end: `n + 3` entries, the segment slopes at
/// indices `2..=n`.
fn extended_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut m = vec![0.0; n + 3];
    for i in 0..n - 1 {
        m[i + 2] = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
    }
    if n == 2 {
        // One segment: the straight line (linear extrapolation of a single slope).
        let s = m[2];
        m.iter_mut().for_each(|v| *v = s);
        return m;
    }
    m[1] = 2.0 * m[2] - m[3];
    m[0] = 2.0 * m[1] - m[2];
    m[n + 1] = 2.0 * m[n] - m[n - 1];
    m[n + 2] = 2.0 * m[n + 1] - m[n];
    m
}

/// Akima's slope at a knot from the four surrounding segment slopes `[m1, m2, m3, m4]`
/// (the knot sits between `m2` and `m3`).
fn knot_slope(m: &[f64]) -> f64 {
    let (m1, m2, m3, m4) = (m[0], m[1], m[2], m[3]);
    let w1 = (m4 - m3).abs();
    let w2 = (m2 - m1).abs();
    if w1 < WEIGHT_EPS && w2 < WEIGHT_EPS {
        0.5 * (m2 + m3)
    } else {
        (w1 * m2 + w2 * m3) / (w1 + w2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::Dual64;

    #[test]
    fn reproduces_knots_and_lines() {
        let x = [0.0, 1.0, 2.5, 3.0, 4.0];
        let y = [1.0, -2.0, 0.5, 0.5, 3.0];
        let s = Akima::new(&x, &y).unwrap();
        for (xi, yi) in x.iter().zip(&y) {
            assert!((s.eval(*xi) - yi).abs() < 1e-14);
        }
        // Collinear data: the spline is the line, inside and outside the table.
        let line = Akima::new(&x, &x.map(|v| 2.0 * v - 1.0)).unwrap();
        for xv in [-3.0f64, 0.3, 1.7, 3.9, 6.0] {
            assert!((line.eval(xv) - (2.0 * xv - 1.0)).abs() < 1e-13);
        }
        let two = Akima::new(&[0.0, 2.0], &[1.0, 5.0]).unwrap();
        assert!((two.eval(3.0f64) - 7.0).abs() < 1e-14);
    }

    #[test]
    fn derivative_flows_and_is_continuous() {
        let x = [0.0, 0.5, 1.0, 2.0, 3.5, 4.0];
        let y = [0.0, 0.4, 0.2, 1.0, 0.9, 0.0];
        let s = Akima::new(&x, &y).unwrap();
        for xv in [0.2f64, 0.77, 1.5, 3.0, 4.5] {
            let d = s.eval(Dual64::new(xv, 1.0)).eps;
            let h = 1e-6;
            let fd = (s.eval(xv + h) - s.eval(xv - h)) / (2.0 * h);
            assert!((d - fd).abs() < 1e-7, "{xv}: {d} vs {fd}");
        }
        // C1 at an interior knot.
        let left = s.eval(Dual64::new(2.0 - 1e-12, 1.0)).eps;
        let right = s.eval(Dual64::new(2.0, 1.0)).eps;
        assert!((left - right).abs() < 1e-9);
    }

    #[test]
    fn rejects_bad_data() {
        assert_eq!(
            Akima::new(&[0.0], &[1.0]).unwrap_err(),
            AkimaError::TooFewPoints(1)
        );
        assert_eq!(
            Akima::new(&[0.0, 0.0], &[1.0, 2.0]).unwrap_err(),
            AkimaError::NotIncreasing(1)
        );
        assert_eq!(
            Akima::new(&[0.0, f64::NAN], &[1.0, 2.0]).unwrap_err(),
            AkimaError::NonFinite(1)
        );
        assert!(Akima::new(&[0.0, 1.0], &[1.0]).is_err());
        let s = Akima::new(&[0.0, 1.0, 2.0], &[0.0, 1.0, 0.0]).unwrap();
        assert!(s.eval(f64::NAN).is_nan());
    }
}
