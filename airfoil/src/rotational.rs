//! Rotational augmentation: the Du–Selig stall-delay correction on lift and
//! the Eggers correction on drag (the "3-D correction" of AirfoilPrep).
//!
//! With `Λ = tsr/√(1 + tsr²)` and `e = d/(Λ·r/R)` the Du–Selig lift factor is
//!
//! `f_cl = (1/m)·[1.6·(c/r)/0.1267 · (a − (c/r)^e)/(b + (c/r)^e) − 1]`,
//!
//! and with the attached-flow line `cl_lin = m(α − α0)` the corrections are
//!
//! `Δcl = taper(α)·f_cl·(cl_lin − cl)`,
//! `Δcd = Δcl·(sin φ − 0.12 cos φ)/(cos φ + 0.12 sin φ)`.
//!
//! The taper is 1 for |α| ≤ 30°, falls as `((α_m − |α|)/(α_m − 30°))²` to 0
//! at `α_m = atan(1/0.12) − 5°` (≈ 78.2°, short of the angle where the Eggers
//! denominator vanishes) and is 0 beyond. It is continuous but its slope jumps
//! at 30°. For a pre-computed table the inflow angle φ is taken equal to α,
//! as AirfoilPrep does; evaluated inside a BEM solve the true φ is passed.
//!
//! Everything here is written from the plain-words description in the
//! project's `reference/bem/METHOD.md` (§6, "Rotation").

use crate::error::{require_finite, PolarError, Result};
use crate::linear_lift::LinearLift;
use crate::scalar::Scalar;
use crate::table::PolarTable;

/// Chord-to-radius ratio of the Du–Selig reference blade (0.1267).
const REFERENCE_CHORD_RATIO: f64 = 0.1267;
/// Ratio appearing in the Eggers drag formula (0.12).
const EGGERS_RATIO: f64 = 0.12;

/// Angle (radians) up to which the full correction is applied: 30°.
pub fn taper_start() -> f64 {
    30f64.to_radians()
}

/// Angle (radians) beyond which no correction is applied:
/// `atan(1/0.12) − 5°` ≈ 78.16°.
pub fn taper_end() -> f64 {
    (1.0 / EGGERS_RATIO).atan() - 5f64.to_radians()
}

/// Empirical constants `a`, `b`, `d` of the Du–Selig model (all 1 in the
/// original paper, which is the [`Default`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DuSeligConstants {
    /// Constant `a` in the numerator `a − (c/r)^e`.
    pub a: f64,
    /// Constant `b` in the denominator `b + (c/r)^e`.
    pub b: f64,
    /// Constant `d` in the exponent `e = d/(Λ r/R)`.
    pub d: f64,
}

impl Default for DuSeligConstants {
    fn default() -> Self {
        Self {
            a: 1.0,
            b: 1.0,
            d: 1.0,
        }
    }
}

/// Where the section sits on the blade and how fast the blade turns: the
/// three inputs of the Du–Selig model. Generic so that derivatives with
/// respect to the geometry can be carried by dual numbers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BladeStation<S> {
    /// Local radius over tip radius, `r/R` (> 0).
    pub r_over_r: S,
    /// Local chord over local radius, `c/r` (> 0).
    pub c_over_r: S,
    /// Tip-speed ratio `ΩR/V∞` (> 0). Inside a BEM solve with general inflow
    /// this is `(Vy/Vx)·(R/r)`.
    pub tsr: S,
}

impl<S: Scalar> BladeStation<S> {
    /// Builds a station, checking that all three quantities are finite and
    /// positive.
    pub fn new(r_over_r: S, c_over_r: S, tsr: S) -> Result<Self> {
        let station = Self {
            r_over_r,
            c_over_r,
            tsr,
        };
        station.check()?;
        Ok(station)
    }

    fn check(&self) -> Result<()> {
        for (value, what) in [
            (self.r_over_r.re(), "r/R"),
            (self.c_over_r.re(), "c/r"),
            (self.tsr.re(), "tip-speed ratio"),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(PolarError::invalid(format!(
                    "Du–Selig correction: {what} must be finite and positive, got {value}"
                )));
            }
        }
        Ok(())
    }
}

/// Du–Selig lift / Eggers drag correction for one airfoil polar: the model
/// constants plus the polar's own lift line (slope `m`, zero-lift `α0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DuSeligEggers {
    /// Model constants `a`, `b`, `d`.
    pub constants: DuSeligConstants,
    /// Lift line of the 2-D polar; see [`crate::linear_lift`].
    pub lift: LinearLift,
}

impl DuSeligEggers {
    /// Correction with the paper's constants `a = b = d = 1`.
    pub fn new(lift: LinearLift) -> Result<Self> {
        Self::with_constants(DuSeligConstants::default(), lift)
    }

    /// Correction with explicit model constants.
    ///
    /// Errors if a constant or the lift line is non-finite, `b ≤ 0` (the
    /// denominator `b + (c/r)^e` could vanish) or the slope is zero.
    pub fn with_constants(constants: DuSeligConstants, lift: LinearLift) -> Result<Self> {
        require_finite(constants.a, "Du–Selig constant a")?;
        require_finite(constants.d, "Du–Selig constant d")?;
        if !(constants.b.is_finite() && constants.b > 0.0) {
            return Err(PolarError::invalid(format!(
                "Du–Selig constant b must be finite and positive, got {}",
                constants.b
            )));
        }
        require_finite(lift.alpha0, "zero-lift angle alpha0")?;
        if !(lift.slope.is_finite() && lift.slope != 0.0) {
            return Err(PolarError::invalid(format!(
                "lift-curve slope must be finite and non-zero, got {}",
                lift.slope
            )));
        }
        Ok(Self { constants, lift })
    }

    /// The Du–Selig factor `f_cl` at a blade station (independent of α).
    pub fn lift_factor<S: Scalar>(&self, station: &BladeStation<S>) -> Result<S> {
        station.check()?;
        let DuSeligConstants { a, b, d } = self.constants;
        let tsr = station.tsr;
        let lambda = tsr / (tsr * tsr + 1.0).sqrt();
        let exponent = (lambda * station.r_over_r).recip() * d;
        let q = station.c_over_r.powd(exponent);
        let ratio = (q * -1.0 + a) / (q + b);
        let f = (station.c_over_r * (1.6 / REFERENCE_CHORD_RATIO) * ratio - 1.0) / self.lift.slope;
        if f.re().is_finite() {
            Ok(f)
        } else {
            Err(PolarError::invalid(format!(
                "Du–Selig lift factor is not finite at r/R = {}, c/r = {}, tsr = {}",
                station.r_over_r.re(),
                station.c_over_r.re(),
                station.tsr.re()
            )))
        }
    }

    /// Corrects one point `(alpha, cl, cd)` of a 2-D polar, with inflow angle
    /// `phi` (pass `phi = alpha` for a pre-computed table). Returns the
    /// rotating-blade `(cl, cd)`.
    ///
    /// Errors on an invalid station, non-finite inputs, or if the Eggers
    /// denominator `cos φ + 0.12 sin φ` vanishes while a lift increment is
    /// being applied.
    pub fn correct<S: Scalar>(
        &self,
        station: &BladeStation<S>,
        alpha: S,
        cl: S,
        cd: S,
        phi: S,
    ) -> Result<(S, S)> {
        for (v, what) in [
            (alpha.re(), "alpha"),
            (cl.re(), "cl"),
            (cd.re(), "cd"),
            (phi.re(), "phi"),
        ] {
            require_finite(v, what)?;
        }
        let f_cl = self.lift_factor(station)?;
        let taper = stall_delay_taper(alpha);
        if taper.re() == 0.0 {
            return Ok((cl, cd));
        }
        let cl_linear = (alpha - self.lift.alpha0) * self.lift.slope;
        let delta_cl = taper * f_cl * (cl_linear - cl);
        let (sin_phi, cos_phi) = phi.sin_cos();
        let denominator = cos_phi + sin_phi * EGGERS_RATIO;
        if denominator.re().abs() < 1e-12 {
            return Err(PolarError::invalid(format!(
                "Eggers drag correction is singular at phi = {} rad (cos φ + 0.12 sin φ = 0)",
                phi.re()
            )));
        }
        let delta_cd = delta_cl * (sin_phi - cos_phi * EGGERS_RATIO) / denominator;
        Ok((cl + delta_cl, cd + delta_cd))
    }

    /// Corrects every point of a table with `phi = alpha` (AirfoilPrep's
    /// pre-computed 3-D polar). The angles are unchanged.
    pub fn correct_table(
        &self,
        station: &BladeStation<f64>,
        table: &PolarTable,
    ) -> Result<PolarTable> {
        let n = table.len();
        let mut cl = Vec::with_capacity(n);
        let mut cd = Vec::with_capacity(n);
        for i in 0..n {
            let alpha = table.alpha()[i];
            let (l, d) = self.correct(station, alpha, table.cl()[i], table.cd()[i], alpha)?;
            cl.push(l);
            cd.push(d);
        }
        PolarTable::new(table.alpha().to_vec(), cl, cd)
    }
}

/// The weight that fades the correction out at high angles: 1 for
/// |α| ≤ 30°, `((α_m − |α|)/(α_m − 30°))²` up to `α_m` ([`taper_end`]),
/// 0 beyond.
pub fn stall_delay_taper<S: Scalar>(alpha: S) -> S {
    let magnitude = alpha.abs();
    let (start, end) = (taper_start(), taper_end());
    if magnitude.re() <= start {
        S::one()
    } else if magnitude.re() < end {
        let x = (magnitude * -1.0 + end) / (end - start);
        x * x
    } else {
        S::zero()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::Dual64;

    fn model() -> DuSeligEggers {
        DuSeligEggers::new(LinearLift {
            slope: 6.0,
            alpha0: -0.03,
        })
        .unwrap()
    }

    #[test]
    fn taper_is_continuous() {
        let s = taper_start();
        let e = taper_end();
        assert_eq!(stall_delay_taper(s), 1.0);
        assert!((stall_delay_taper(s + 1e-9) - 1.0).abs() < 1e-7);
        assert!(stall_delay_taper(e - 1e-9) < 1e-15);
        assert_eq!(stall_delay_taper(e), 0.0);
        assert_eq!(stall_delay_taper(-0.5), stall_delay_taper(0.5));
    }

    #[test]
    fn no_change_on_the_lift_line_or_at_high_angle() {
        let st = BladeStation::new(0.5, 0.2, 5.0).unwrap();
        let m = model();
        let alpha: f64 = 0.05;
        let cl = 6.0 * (alpha + 0.03);
        let (l, d) = m.correct(&st, alpha, cl, 0.01, alpha).unwrap();
        assert!((l - cl).abs() < 1e-15 && (d - 0.01).abs() < 1e-15);
        let (l, d) = m.correct(&st, 1.5f64, 0.3, 1.2, 1.5).unwrap();
        assert_eq!((l, d), (0.3, 1.2));
    }

    #[test]
    fn dual_derivative_matches_finite_difference() {
        let m = model();
        let f = |c_over_r: f64| {
            let st = BladeStation::new(0.4, c_over_r, 6.0).unwrap();
            m.correct(&st, 0.3, 1.0, 0.05, 0.3).unwrap()
        };
        let st = BladeStation::new(
            Dual64::from(0.4),
            Dual64::from(0.25).derivative(),
            Dual64::from(6.0),
        )
        .unwrap();
        let c = Dual64::from;
        let (l, d) = m.correct(&st, c(0.3), c(1.0), c(0.05), c(0.3)).unwrap();
        let h = 1e-6;
        let (lp, dp) = f(0.25 + h);
        let (lm, dm) = f(0.25 - h);
        assert!((l.eps - (lp - lm) / (2.0 * h)).abs() < 1e-7 * l.eps.abs().max(1.0));
        assert!((d.eps - (dp - dm) / (2.0 * h)).abs() < 1e-7 * d.eps.abs().max(1.0));
    }

    #[test]
    fn bad_inputs_are_errors() {
        assert!(BladeStation::new(0.0, 0.2, 5.0).is_err());
        assert!(BladeStation::new(0.5, -0.2, 5.0).is_err());
        assert!(BladeStation::new(0.5, 0.2, f64::NAN).is_err());
        let bad = BladeStation {
            r_over_r: 0.5,
            c_over_r: 0.2,
            tsr: 0.0,
        };
        assert!(model().correct(&bad, 0.1, 0.5, 0.01, 0.1).is_err());
        assert!(DuSeligEggers::new(LinearLift {
            slope: 0.0,
            alpha0: 0.0
        })
        .is_err());
        let st = BladeStation::new(0.5, 0.2, 5.0).unwrap();
        let singular = -(1.0 / EGGERS_RATIO).atan();
        assert!(model().correct(&st, 0.2, 0.5, 0.01, singular).is_err());
    }
}
