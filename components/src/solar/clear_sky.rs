//! `solar.clear_sky`: direct normal irradiance at the aircraft, from a broadband clear-sky model
//! in the manner of Bird and Hulstrom (SERI/TR-642-761, 1981).
//!
//! SMARTS, which the paper used, cannot run here. This model multiplies the extraterrestrial
//! irradiance `I₀ (r₀/r)²` by a spectral factor and by broadband transmittances for Rayleigh
//! scattering, ozone, the uniformly mixed gases, water vapour and aerosol. The relative air mass
//! is Kasten's, `AM = 1/(cos Z + 0.15 (93.885 − Z)^−1.25)` with Z in degrees; the Rayleigh and
//! mixed-gas terms use the pressure-corrected `AM·p/1013.25 mbar`, so the altitude enters
//! through the local pressure. The ozone and water columns above the aircraft are inputs.
//!
//! How close it comes, against SMARTS 2.9.5 at 20 km over Albuquerque on 2016-12-21
//! (../shared/reference/smarts/): with the defaults (no spectral truncation, ozone
//! 0.25 atm-cm above the aircraft, 0.0005 cm of water, no aerosol) the daily direct-normal
//! energy is 0.3 % high, and every minute with the sun above 5° is within 0.8 %. Fitting both the
//! spectral factor and the ozone column to that table (0.988 and 0.18 atm-cm) brings it to 0.06 %
//! and 0.09 %. The defaults stay physical instead; the test pins both.
//!
//! Below the horizon (zenith beyond `horizon_zenith`) the flux is zero, as in SMARTS, which steps
//! from zero to about 1,000 W/m² at sunrise at this altitude. The zenith depends on time only,
//! so the step never sits under a decision variable's derivative on a fixed time grid.

use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `solar.clear_sky`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct ClearSkyOptions {
    /// The day, `[year, month, day]`, for the Earth–Sun distance.
    pub date: [i32; 3],
    /// Solar constant at 1 AU, W/m².
    pub solar_constant: f64,
    /// Broadband factor for the spectrum outside the model's range (Bird's 0.9662 for
    /// 0.3–3 µm; 1 for the whole spectrum, as SMARTS integrates it).
    pub spectral_factor: f64,
    /// Aerosol optical depth at 0.38 µm above the aircraft.
    pub aerosol_tau_038: f64,
    /// Aerosol optical depth at 0.5 µm above the aircraft.
    pub aerosol_tau_050: f64,
    /// Zenith beyond which the sun is set, degrees.
    pub horizon_zenith: f64,
}

impl Default for ClearSkyOptions {
    fn default() -> Self {
        Self {
            date: [2017, 12, 21],
            solar_constant: 1367.0,
            spectral_factor: 1.0,
            aerosol_tau_038: 0.0,
            aerosol_tau_050: 0.0,
            horizon_zenith: 90.0,
        }
    }
}

/// Earth–Sun distance in AU at noon UT of a Gregorian date (the Astronomical Almanac's
/// low-precision formula, about 1e-4 AU: 0.02 % in irradiance).
pub fn earth_sun_distance(year: i32, month: i32, day: i32) -> f64 {
    let (y, m) = if month <= 2 {
        (year - 1, month + 12)
    } else {
        (year, month)
    };
    let a = (y as f64 / 100.0).floor();
    let b = 2.0 - a + (a / 4.0).floor();
    let jd = (365.25 * (y as f64 + 4716.0)).floor()
        + (30.6001 * (m as f64 + 1.0)).floor()
        + day as f64
        + b
        - 1524.5
        + 0.5;
    let g = (357.529 + 0.985_600_28 * (jd - 2_451_545.0)).to_radians();
    1.00014 - 0.01671 * g.cos() - 0.00014 * (2.0 * g).cos()
}

/// The component.
#[derive(Clone, Debug)]
pub struct ClearSky {
    options: ClearSkyOptions,
    /// Extraterrestrial irradiance on the day, W/m².
    extraterrestrial: f64,
    handles: Option<([Input; 4], Output, Output)>,
}

impl ClearSky {
    /// The model for these options.
    pub fn new(options: ClearSkyOptions) -> Result<Self, String> {
        let [y, m, d] = options.date;
        if !(1..=12).contains(&m) || !(1..=31).contains(&d) {
            return Err(format!("date {y}-{m}-{d} is not a calendar date"));
        }
        crate::options::require_positive(&[
            ("solar_constant", options.solar_constant),
            ("spectral_factor", options.spectral_factor),
        ])?;
        let r = earth_sun_distance(y, m, d);
        Ok(Self {
            extraterrestrial: options.solar_constant / (r * r),
            options,
            handles: None,
        })
    }

    /// Direct normal irradiance (W/m²) and air mass at zenith `z` (rad), pressure `p` (Pa),
    /// ozone and water columns (cm).
    pub fn dni<S: Scalar>(&self, z: S, p: S, ozone: S, water: S) -> (S, S) {
        let zd = z * (180.0 / std::f64::consts::PI);
        if zd.value() >= self.options.horizon_zenith {
            return (S::constant(0.0), S::constant(0.0));
        }
        let am = (z.cos() + (-zd + 93.885).powf(-1.25) * 0.15).recip();
        let amp = am * p / 101_325.0;
        let rayleigh = (-(amp.powf(0.84) * (amp + 1.0 - amp.powf(1.01))) * 0.0903).exp();
        let x = ozone * am;
        let t_ozone = -(x * 0.1611) * (x * 139.48 + 1.0).powf(-0.3035) + 1.0
            - x * 0.002715 / (x * 0.044 + x * x * 0.0003 + 1.0);
        let mixed = (-(amp.powf(0.26)) * 0.0127).exp();
        let xw = water * am;
        let t_water = -(xw * 2.4959) / ((xw * 79.034 + 1.0).powf(0.6828) + xw * 6.385) + 1.0;
        let tau = 0.2758 * self.options.aerosol_tau_038 + 0.35 * self.options.aerosol_tau_050;
        let t_aerosol = if tau > 0.0 {
            (-(am.powf(0.9108)) * (tau.powf(0.873) * (1.0 + tau - tau.powf(0.7088)))).exp()
        } else {
            S::constant(1.0)
        };
        let i = rayleigh
            * t_ozone
            * mixed
            * t_water
            * t_aerosol
            * (self.extraterrestrial * self.options.spectral_factor);
        (i, am)
    }
}

impl ExplicitComponent for ClearSky {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let z = io.add_input(
            "zenith",
            VarSpec::vector(n, 1.0)
                .units("rad")
                .describe("solar zenith"),
        );
        let p = io.add_input(
            "pressure",
            VarSpec::vector(n, 5_529.0)
                .units("Pa")
                .describe("static pressure at the aircraft"),
        );
        let o3 = io.add_input(
            "ozone_column",
            VarSpec::vector(n, 0.25).describe("ozone above the aircraft, atm-cm"),
        );
        let w = io.add_input(
            "water_column",
            VarSpec::vector(n, 0.0005).describe("precipitable water above the aircraft, cm"),
        );
        let dni = io.add_output(
            "flux",
            VarSpec::vector(n, 0.0)
                .units("W/m**2")
                .describe("direct normal irradiance"),
        );
        let am = io.add_output(
            "air_mass",
            VarSpec::vector(n, 1.0).describe("relative air mass"),
        );
        for o in [dni, am] {
            for i in [z, p, o3, w] {
                io.declare_partials(o, i, Sparsity::Diagonal);
            }
        }
        self.handles = Some(([z, p, o3, w], dni, am));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let ([z, p, o3, w], dni, am) = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        for k in 0..i[z].len() {
            if i[p][k].value() <= 0.0 || i[o3][k].value() < 0.0 || i[w][k].value() < 0.0 {
                return Err(ComputeError::new(format!(
                    "clear sky at node {k}: pressure {} Pa must be positive and the columns ({}, {}) non-negative",
                    i[p][k].value(),
                    i[o3][k].value(),
                    i[w][k].value()
                )));
            }
            let (flux, mass) = self.dni(i[z][k], i[p][k], i[o3][k], i[w][k]);
            o[dni][k] = flux;
            o[am][k] = mass;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{fd_check, Table};

    /// Against SMARTS at 20 km (US76 pressure 5529.3 Pa), minute by minute on its own zeniths:
    /// the issue asks for 2 % in daily energy and 3 % per minute above 5° elevation.
    fn compare(model: &ClearSky, ozone: f64) -> (f64, f64) {
        let table = Table::parse(include_str!(
            "../../data/reference/smarts_albuquerque_20km_2016_12_21.csv"
        ));
        let (zen, q) = (
            table.column("Solar Zenith (deg)"),
            table.column("Direct Tracking"),
        );
        let (mut e_ref, mut e_model, mut worst) = (0.0, 0.0, 0.0f64);
        for (z, q) in zen.iter().zip(&q) {
            if *q <= 0.0 {
                continue;
            }
            let (flux, _) = model.dni(z.to_radians(), 5529.31, ozone, 0.0005);
            e_ref += q;
            e_model += flux;
            if 90.0 - z > 5.0 {
                worst = worst.max((flux - q).abs() / q);
            }
        }
        (e_model / e_ref - 1.0, worst)
    }

    #[test]
    fn close_to_smarts_at_20_km() {
        let model = ClearSky::new(ClearSkyOptions {
            date: [2016, 12, 21],
            ..Default::default()
        })
        .unwrap();
        let (daily, worst) = compare(&model, 0.25);
        assert!(daily.abs() < 0.005, "daily energy off by {daily}");
        assert!(worst < 0.01, "worst minute off by {worst}");
        // fitted to the table: spectral factor 0.988, ozone 0.18 atm-cm
        let fitted = ClearSky::new(ClearSkyOptions {
            date: [2016, 12, 21],
            spectral_factor: 0.988,
            ..Default::default()
        })
        .unwrap();
        let (daily, worst) = compare(&fitted, 0.18);
        assert!(daily.abs() < 0.001 && worst < 0.002, "{daily} {worst}");
    }

    #[test]
    fn earth_sun_distance_near_perihelion_and_aphelion() {
        // 2017's perihelion (January 4, 0.98331 AU) and aphelion (July 3, 1.01668 AU), and the
        // SPA paper's case (2003-10-17: R = 0.9965423 AU)
        assert!((earth_sun_distance(2017, 1, 4) - 0.98331).abs() < 2e-4);
        assert!((earth_sun_distance(2017, 7, 3) - 1.01668).abs() < 2e-4);
        assert!((earth_sun_distance(2003, 10, 17) - 0.99654).abs() < 3e-4);
    }

    #[test]
    fn partials_and_bad_input() {
        let mut d = AutoDiff::explicit_on(ClearSky::new(Default::default()).unwrap(), 2).unwrap();
        let x = [1.0, 1.4, 5500.0, 8000.0, 0.25, 0.2, 0.0005, 0.001];
        fd_check(&mut d, &x, 1e-6);
        let mut y = [0.0; 4];
        // the sun below the horizon gives no flux
        d.solve(&[1.6, 1.0, 5500.0, 5500.0, 0.25, 0.25, 0.0, 0.0], &mut y)
            .unwrap();
        assert_eq!(y[0], 0.0);
        assert!(y[1] > 1000.0);
        assert!(d
            .solve(&[1.0, 1.0, -1.0, 5500.0, 0.25, 0.25, 0.0, 0.0], &mut y)
            .is_err());
    }
}
