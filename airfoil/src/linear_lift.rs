//! Lift-curve slope and zero-lift angle from the linear range of a polar
//! (AirfoilPrep/CCBlade call this `linearliftcoeff`).

use crate::error::{PolarError, Result};

/// The attached-flow lift line `cl = slope · (alpha − alpha0)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearLift {
    /// Lift-curve slope `m`, per radian.
    pub slope: f64,
    /// Zero-lift angle of attack `alpha0`, radians.
    pub alpha0: f64,
}

/// Which points of a polar make up its linear range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LinearFitRange {
    /// The first `n` points of the table (in table order). This is what the
    /// Du–Selig test cases use (`nfit` = 3 or 4).
    FirstPoints(usize),
    /// From the first point with `alpha > alpha_min` up to **and including**
    /// the first point with `alpha > alpha_max` (radians). With
    /// `alpha_min = −2°` and `alpha_max = 5°` this is the default used when a
    /// whole table is fitted (see [`LinearFitRange::default`]). If no point
    /// lies above `alpha_max` the range runs to the end of the table.
    Window {
        /// Lower bound, radians (exclusive).
        alpha_min: f64,
        /// Upper bound, radians; the first point above it is still included.
        alpha_max: f64,
    },
}

impl Default for LinearFitRange {
    /// `Window { alpha_min: −2°, alpha_max: 5° }`.
    fn default() -> Self {
        Self::Window {
            alpha_min: (-2.0f64).to_radians(),
            alpha_max: 5.0f64.to_radians(),
        }
    }
}

impl LinearFitRange {
    /// Index range `[start, end)` of the table points this range selects.
    pub fn select(&self, alpha: &[f64]) -> Result<std::ops::Range<usize>> {
        match *self {
            Self::FirstPoints(n) => {
                if n < 2 || n > alpha.len() {
                    return Err(PolarError::invalid(format!(
                        "linear fit over the first {n} points needs 2 ≤ n ≤ {} (table length)",
                        alpha.len()
                    )));
                }
                Ok(0..n)
            }
            Self::Window {
                alpha_min,
                alpha_max,
            } => {
                if !(alpha_min.is_finite() && alpha_max.is_finite() && alpha_min < alpha_max) {
                    return Err(PolarError::invalid(format!(
                        "linear fit window needs finite alpha_min < alpha_max, got [{alpha_min}, {alpha_max}]"
                    )));
                }
                let start = alpha.iter().position(|&a| a > alpha_min);
                // Without any point above alpha_max the range runs to the table end.
                let end = alpha
                    .iter()
                    .position(|&a| a > alpha_max)
                    .map_or(alpha.len(), |l| l + 1);
                match start {
                    Some(s) if end >= s + 2 => Ok(s..end),
                    _ => Err(PolarError::invalid(format!(
                        "the table has fewer than 2 points from the first alpha > {alpha_min} rad \
                         to the first alpha > {alpha_max} rad"
                    ))),
                }
            }
        }
    }
}

/// Least-squares straight line `cl = slope·alpha + b` through all given
/// points; returns the slope and `alpha0 = −b/slope`.
///
/// Errors if the lengths differ, fewer than two points are given, a value is
/// non-finite, all angles coincide, or the fitted slope is zero (no
/// zero-lift angle).
pub fn fit_linear_lift(alpha: &[f64], cl: &[f64]) -> Result<LinearLift> {
    if alpha.len() != cl.len() {
        return Err(PolarError::invalid(format!(
            "linear lift fit: alpha and cl lengths differ ({} vs {})",
            alpha.len(),
            cl.len()
        )));
    }
    if alpha.len() < 2 {
        return Err(PolarError::invalid(
            "linear lift fit needs at least 2 points",
        ));
    }
    if alpha.iter().chain(cl).any(|v| !v.is_finite()) {
        return Err(PolarError::invalid(
            "linear lift fit: non-finite alpha or cl",
        ));
    }
    // Centred sums keep the normal equations well conditioned.
    let n = alpha.len() as f64;
    let alpha_mean = alpha.iter().sum::<f64>() / n;
    let cl_mean = cl.iter().sum::<f64>() / n;
    let (mut sxx, mut sxy) = (0.0, 0.0);
    for (&a, &c) in alpha.iter().zip(cl) {
        sxx += (a - alpha_mean) * (a - alpha_mean);
        sxy += (a - alpha_mean) * (c - cl_mean);
    }
    if sxx <= 0.0 {
        return Err(PolarError::invalid(
            "linear lift fit: all angles of attack are equal",
        ));
    }
    let slope = sxy / sxx;
    if slope == 0.0 || !slope.is_finite() {
        return Err(PolarError::invalid(format!(
            "linear lift fit: slope is {slope}, so there is no zero-lift angle"
        )));
    }
    let intercept = cl_mean - slope * alpha_mean;
    Ok(LinearLift {
        slope,
        alpha0: -intercept / slope,
    })
}

/// Fits the lift line through the points of a table that `range` selects.
pub fn fit_linear_range(alpha: &[f64], cl: &[f64], range: LinearFitRange) -> Result<LinearLift> {
    if alpha.len() != cl.len() {
        return Err(PolarError::invalid(format!(
            "linear lift fit: alpha and cl lengths differ ({} vs {})",
            alpha.len(),
            cl.len()
        )));
    }
    let idx = range.select(alpha)?;
    fit_linear_lift(&alpha[idx.clone()], &cl[idx])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_line_is_recovered() {
        let alpha: Vec<f64> = (0..5).map(|i| -0.05 + 0.02 * i as f64).collect();
        let cl: Vec<f64> = alpha.iter().map(|a| 6.0 * (a + 0.03)).collect();
        let fit = fit_linear_lift(&alpha, &cl).unwrap();
        assert!((fit.slope - 6.0).abs() < 1e-12);
        assert!((fit.alpha0 + 0.03).abs() < 1e-12);
    }

    #[test]
    fn window_includes_first_point_past_upper_bound() {
        let alpha: Vec<f64> = (-6..=10).map(|d| (d as f64).to_radians()).collect();
        let r = LinearFitRange::default().select(&alpha).unwrap();
        // first alpha > −2° is −1° (index 5); first alpha > 5° is 6° (index 12).
        assert_eq!(r, 5..13);
    }

    #[test]
    fn bad_inputs_are_errors() {
        assert!(fit_linear_lift(&[0.1, 0.1], &[0.0, 1.0]).is_err());
        assert!(fit_linear_lift(&[0.1, 0.2], &[0.5, 0.5]).is_err());
        assert!(fit_linear_lift(&[0.1], &[0.5]).is_err());
        assert!(LinearFitRange::FirstPoints(5).select(&[0.0, 1.0]).is_err());
        let high = [0.2, 0.3];
        assert!(LinearFitRange::default().select(&high).is_err());
    }
}
