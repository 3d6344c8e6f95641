//! Smooth interpolation of a coefficient tabulated on a rectangular
//! (angle of attack, Reynolds number) grid.
//!
//! # Design
//!
//! The interpolant is a **tensor-product bicubic Hermite** surface in
//! `(α, y)` with `y = log10(Re)` (Reynolds numbers spanning 5e4…1e8 are
//! close to evenly spaced in `y`). Each grid cell carries a bicubic patch
//! fixed by the value, `∂f/∂α`, `∂f/∂y` and `∂²f/∂α∂y` at its four corners.
//! Those nodal derivatives are computed once, from the data:
//!
//! * `∂f/∂α`: Akima slopes along α of each Reynolds-number row;
//! * `∂f/∂y`: Akima slopes along y of each α column;
//! * `∂²f/∂α∂y`: the mean of the Akima slopes along y of the `∂f/∂α` columns
//!   and the Akima slopes along α of the `∂f/∂y` rows.
//!
//! Because neighbouring patches share the corner data, the value and both
//! first partial derivatives are continuous across every cell edge: the
//! surface is C¹ on the whole grid, whatever the data. (The "recursive"
//! alternative, an Akima spline along Re through row values that are
//! themselves Akima-interpolated in α, is not guaranteed C¹ in α, since
//! Akima weights are not smooth functions of the data.) Each patch is a
//! polynomial in `(α, y)`, so dual-number evaluation gives the exact
//! derivatives of the interpolant. A function linear in `(α, y)` is
//! reproduced exactly, and grid values are reproduced exactly at the nodes.
//! With a single Reynolds-number row the surface is the 1-D Akima spline in
//! α, constant in Re.
//!
//! # Outside the grid
//!
//! * **Reynolds number:** clamped to the end rows; below the lowest or above
//!   the highest tabulated Re the coefficient is that of the end row and its
//!   Re derivative is zero (the surface is only C⁰ in Re at those two
//!   boundaries).
//! * **Angle of attack:** an error. Tables are meant to be extrapolated to
//!   ±π first ([`crate::viterna`]); points within [`ALPHA_TOLERANCE`] of the
//!   ends (round-off) are accepted and use the end cells.

use crate::akima::{akima_slopes, check_knots};
use crate::error::{PolarError, Result};
use crate::hermite::{hermite_basis, locate};
use crate::scalar::Scalar;

/// Distance (radians) by which an evaluation angle may overshoot the table
/// ends, to absorb round-off in callers computing α near ±π.
pub const ALPHA_TOLERANCE: f64 = 1e-9;

/// A C¹ interpolant `f(α, Re)` on a rectangular grid; see the module docs.
#[derive(Debug, Clone, PartialEq)]
pub struct Spline2D {
    alpha: Vec<f64>,
    re: Vec<f64>,
    log_re: Vec<f64>,
    /// Nodal values, row-major: index `j·n_alpha + i` for `(alpha[i], re[j])`.
    value: Vec<f64>,
    d_alpha: Vec<f64>,
    d_log_re: Vec<f64>,
    d_cross: Vec<f64>,
}

impl Spline2D {
    /// Builds the interpolant from `rows[j][i] = f(alpha[i], re[j])`.
    ///
    /// `alpha` (radians) needs ≥ 2 strictly increasing values, `re` ≥ 1
    /// strictly increasing positive values, one row per Reynolds number,
    /// each as long as `alpha`; everything finite.
    pub fn new<R: AsRef<[f64]>>(alpha: &[f64], re: &[f64], rows: &[R]) -> Result<Self> {
        check_knots(alpha, "spline angles of attack")?;
        if re.is_empty() {
            return Err(PolarError::invalid(
                "spline needs at least one Reynolds number",
            ));
        }
        if let Some(j) = re.iter().position(|r| !(r.is_finite() && *r > 0.0)) {
            return Err(PolarError::invalid(format!(
                "Reynolds number {j} must be finite and positive, got {}",
                re[j]
            )));
        }
        if re.len() > 1 {
            check_knots(re, "spline Reynolds numbers")?;
        }
        if rows.len() != re.len() {
            return Err(PolarError::invalid(format!(
                "spline has {} Reynolds numbers but {} rows",
                re.len(),
                rows.len()
            )));
        }
        let (na, nr) = (alpha.len(), re.len());
        let log_re: Vec<f64> = re.iter().map(|r| r.log10()).collect();
        let mut value = Vec::with_capacity(na * nr);
        let mut d_alpha = Vec::with_capacity(na * nr);
        for (j, row) in rows.iter().enumerate() {
            let row = row.as_ref();
            if row.len() != na {
                return Err(PolarError::invalid(format!(
                    "spline row {j} (Re = {}) has {} values, expected {na}",
                    re[j],
                    row.len()
                )));
            }
            d_alpha.extend(akima_slopes(alpha, row)?);
            value.extend_from_slice(row);
        }
        let (d_log_re, d_cross) = if nr == 1 {
            (vec![0.0; na], vec![0.0; na])
        } else {
            let along_re = |field: &[f64]| -> Result<Vec<f64>> {
                let mut out = vec![0.0; na * nr];
                for i in 0..na {
                    let column: Vec<f64> = (0..nr).map(|j| field[j * na + i]).collect();
                    for (j, s) in akima_slopes(&log_re, &column)?.into_iter().enumerate() {
                        out[j * na + i] = s;
                    }
                }
                Ok(out)
            };
            let d_log_re = along_re(&value)?;
            let cross_re_of_alpha = along_re(&d_alpha)?;
            let mut d_cross = Vec::with_capacity(na * nr);
            for j in 0..nr {
                let alpha_of_re = akima_slopes(alpha, &d_log_re[j * na..(j + 1) * na])?;
                for (i, s) in alpha_of_re.into_iter().enumerate() {
                    d_cross.push(0.5 * (s + cross_re_of_alpha[j * na + i]));
                }
            }
            (d_log_re, d_cross)
        };
        Ok(Self {
            alpha: alpha.to_vec(),
            re: re.to_vec(),
            log_re,
            value,
            d_alpha,
            d_log_re,
            d_cross,
        })
    }

    /// Tabulated angles of attack, radians.
    pub fn alpha(&self) -> &[f64] {
        &self.alpha
    }

    /// Tabulated Reynolds numbers.
    pub fn reynolds(&self) -> &[f64] {
        &self.re
    }

    /// Value at `(alpha, re)`; see the module docs for the behaviour outside
    /// the grid. Errors on a non-finite input, `re ≤ 0`, or `alpha` outside
    /// the tabulated range.
    pub fn eval<S: Scalar>(&self, alpha: S, re: S) -> Result<S> {
        let a = alpha.re();
        let (lo, hi) = (self.alpha[0], self.alpha[self.alpha.len() - 1]);
        if !(a >= lo - ALPHA_TOLERANCE && a <= hi + ALPHA_TOLERANCE) {
            return Err(PolarError::AlphaOutOfRange {
                alpha: a,
                min: lo,
                max: hi,
            });
        }
        if !(re.re().is_finite() && re.re() > 0.0) {
            return Err(PolarError::invalid(format!(
                "Reynolds number must be finite and positive, got {}",
                re.re()
            )));
        }
        let na = self.alpha.len();
        let i = locate(&self.alpha, a);
        let hx = self.alpha[i + 1] - self.alpha[i];
        let [v0, d0, v1, d1] = hermite_basis((alpha - self.alpha[i]) / hx);
        // Weights of the two α-corners: on values and on α-slopes.
        let wv = [(i, v0), (i + 1, v1)];
        let wd = [(i, d0 * hx), (i + 1, d1 * hx)];

        if self.re.len() == 1 {
            let mut f = S::zero();
            for k in 0..2 {
                f += wv[k].1 * self.value[wv[k].0] + wd[k].1 * self.d_alpha[wd[k].0];
            }
            return Ok(f);
        }

        let nr = self.log_re.len();
        let (ylo, yhi) = (self.log_re[0], self.log_re[nr - 1]);
        let y = re.log10();
        let y = if y.re() <= ylo {
            S::from(ylo)
        } else if y.re() >= yhi {
            S::from(yhi)
        } else {
            y
        };
        let j = locate(&self.log_re, y.re());
        let hy = self.log_re[j + 1] - self.log_re[j];
        let [u0, e0, u1, e1] = hermite_basis((y - self.log_re[j]) / hy);
        let uv = [(j, u0), (j + 1, u1)];
        let ud = [(j, e0 * hy), (j + 1, e1 * hy)];

        let mut f = S::zero();
        for (jj, (row, gv)) in uv.iter().enumerate() {
            let gd = ud[jj].1;
            for k in 0..2 {
                let n = row * na + wv[k].0;
                f += wv[k].1 * (*gv * self.value[n] + gd * self.d_log_re[n])
                    + wd[k].1 * (*gv * self.d_alpha[n] + gd * self.d_cross[n]);
            }
        }
        Ok(f)
    }
}
