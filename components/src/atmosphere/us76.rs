//! `atmosphere.us76`: the U.S. Standard Atmosphere 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562), from
//! geometric altitude, over its seven layers up to 86 km (84.852 km geopotential).
//!
//! Geometric altitude `h` is first converted to geopotential `H = r₀h/(r₀ + h)`, the trap the
//! reference table catches (feeding `h` as `H` makes the density 0.8 % low at 18,288 m). Then, in
//! the layer with base `H_b`, temperature `T_b`, pressure `p_b` and lapse rate `L`:
//! `T = T_b + L(H − H_b)`; `p = p_b (T_b/T)^(g₀M₀/(R*L))`, or `p_b exp(−g₀M₀(H − H_b)/(R*T_b))`
//! where `L = 0`; `ρ = p/(RT)`; Sutherland's `μ = βT^1.5/(T + S)`; `a = √(γRT)`.
//!
//! Vectorized over time nodes with diagonal partials. Derivatives are exact inside a layer; at a
//! layer base the temperature's slope changes, as in the standard itself.

use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Layer bases (geopotential m) and lapse rates (K/m) of the 1976 standard, Table 4.
const LAYERS: [(f64, f64); 7] = [
    (0.0, -0.0065),
    (11_000.0, 0.0),
    (20_000.0, 0.001),
    (32_000.0, 0.0028),
    (47_000.0, 0.0),
    (51_000.0, -0.0028),
    (71_000.0, -0.002),
];
/// Top of the model (geopotential m).
const TOP: f64 = 84_852.0;

/// Options of `atmosphere.us76`; the defaults are the standard's constants and the paper's
/// gas constant.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct Us76Options {
    /// Sea-level temperature, K.
    pub sea_level_temperature: f64,
    /// Sea-level pressure, Pa.
    pub sea_level_pressure: f64,
    /// Effective Earth radius for geopotential altitude, m.
    pub earth_radius: f64,
    /// `g₀M₀/R*`, the hydrostatic constant, K/m (9.80665 · 0.0289644 / 8.31432).
    pub hydrostatic_constant: f64,
    /// Specific gas constant of air in `ρ = p/(RT)` and the speed of sound, J/(kg K).
    pub gas_constant: f64,
    /// Ratio of specific heats.
    pub gamma: f64,
    /// Sutherland's β, kg/(m s K^½).
    pub sutherland_beta: f64,
    /// Sutherland's S, K.
    pub sutherland_s: f64,
}

impl Default for Us76Options {
    fn default() -> Self {
        Self {
            sea_level_temperature: 288.15,
            sea_level_pressure: 101_325.0,
            earth_radius: 6_356_766.0,
            hydrostatic_constant: 9.80665 * 0.0289644 / 8.31432,
            gas_constant: 287.053,
            gamma: 1.4,
            sutherland_beta: 1.458e-6,
            sutherland_s: 110.4,
        }
    }
}

/// The component.
#[derive(Clone, Debug)]
pub struct Us76 {
    options: Us76Options,
    /// Base temperature and pressure of each layer.
    bases: Vec<(f64, f64)>,
    handles: Option<Handles>,
}

#[derive(Clone, Copy, Debug)]
struct Handles {
    h: Input,
    temperature: Output,
    pressure: Output,
    density: Output,
    viscosity: Output,
    speed_of_sound: Output,
}

impl Us76 {
    /// The atmosphere with these constants.
    pub fn new(options: Us76Options) -> Result<Self, String> {
        crate::options::require_positive(&[
            ("sea_level_temperature", options.sea_level_temperature),
            ("sea_level_pressure", options.sea_level_pressure),
            ("earth_radius", options.earth_radius),
            ("hydrostatic_constant", options.hydrostatic_constant),
            ("gas_constant", options.gas_constant),
            ("gamma", options.gamma),
            ("sutherland_beta", options.sutherland_beta),
        ])?;
        let k = options.hydrostatic_constant;
        let mut bases = vec![(options.sea_level_temperature, options.sea_level_pressure)];
        for w in LAYERS.windows(2) {
            let ((hb, lapse), (ht, _)) = (w[0], w[1]);
            let (tb, pb) = *bases.last().expect("seeded");
            let tt = tb + lapse * (ht - hb);
            let pt = if lapse == 0.0 {
                pb * (-k * (ht - hb) / tb).exp()
            } else {
                pb * (tb / tt).powf(k / lapse)
            };
            bases.push((tt, pt));
        }
        Ok(Self {
            options,
            bases,
            handles: None,
        })
    }

    /// Temperature and pressure at geopotential altitude `big_h` (m).
    fn temperature_pressure<S: Scalar>(&self, big_h: S) -> (S, S) {
        let hv = big_h.value();
        let layer = LAYERS.iter().rposition(|&(hb, _)| hv >= hb).unwrap_or(0);
        let (hb, lapse) = LAYERS[layer];
        let (tb, pb) = self.bases[layer];
        let k = self.options.hydrostatic_constant;
        let dh = big_h - hb;
        if lapse == 0.0 {
            (S::constant(tb), (dh * (-k / tb)).exp() * pb)
        } else {
            let t = dh * lapse + tb;
            (t, (t / tb).powf(-k / lapse) * pb)
        }
    }
}

impl ExplicitComponent for Us76 {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let h = io.add_input(
            "h",
            VarSpec::vector(n, 0.0)
                .units("m")
                .describe("geometric altitude"),
        );
        let out = |io: &mut Io, name: &str, units: &str, what: &str| {
            let o = io.add_output(name, VarSpec::vector(n, 1.0).units(units).describe(what));
            io.declare_partials(o, h, Sparsity::Diagonal);
            o
        };
        let temperature = out(io, "temperature", "K", "static temperature");
        let pressure = out(io, "pressure", "Pa", "static pressure");
        let density = out(io, "density", "kg/m**3", "air density");
        let viscosity = out(io, "viscosity", "Pa*s", "dynamic viscosity (Sutherland)");
        let speed_of_sound = out(io, "speed_of_sound", "m/s", "speed of sound");
        self.handles = Some(Handles {
            h,
            temperature,
            pressure,
            density,
            viscosity,
            speed_of_sound,
        });
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let hd = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let opt = &self.options;
        let r0 = opt.earth_radius;
        for (k, &h) in i[hd.h].iter().enumerate() {
            let big_h = h * r0 / (h + r0);
            if !(big_h.value() > -5_000.0 && big_h.value() <= TOP) {
                return Err(ComputeError::new(format!(
                    "altitude {} m is outside the 1976 standard (-5 km to 86 km)",
                    h.value()
                )));
            }
            let (t, p) = self.temperature_pressure(big_h);
            o[hd.temperature][k] = t;
            o[hd.pressure][k] = p;
            o[hd.density][k] = p / (t * opt.gas_constant);
            o[hd.viscosity][k] = t.powf(1.5) * opt.sutherland_beta / (t + opt.sutherland_s);
            o[hd.speed_of_sound][k] = (t * (opt.gamma * opt.gas_constant)).sqrt();
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{fd_check, Table};

    /// ../shared/reference/atmosphere/us76.csv: the 1976 standard at 11 geometric altitudes
    /// (`ambiance`, cross-checked by an independent implementation to 4e-6). The README asks
    /// for 1e-5 relative; the table's speed of sound uses R = 287.05287 where the paper's 287.053
    /// differs by 4e-7.
    const TABLE: &str = include_str!("../../data/reference/us76.csv");

    #[test]
    fn matches_the_standard_table() {
        let table = Table::parse(TABLE);
        let h = table.column("h_geometric_m");
        let n = h.len();
        let mut d = AutoDiff::explicit_on(Us76::new(Default::default()).unwrap(), n).unwrap();
        let mut out = vec![0.0; 5 * n];
        d.solve(&h, &mut out).unwrap();
        for (k, name) in [
            "temperature_K",
            "pressure_Pa",
            "density_kg_m3",
            "dyn_viscosity_Pa_s",
            "speed_of_sound_m_s",
        ]
        .iter()
        .enumerate()
        {
            for (j, want) in table.column(name).iter().enumerate() {
                let got = out[k * n + j];
                assert!(
                    (got - want).abs() <= 1e-5 * want.abs(),
                    "{name} at h = {} m: {got} vs {want}",
                    h[j]
                );
            }
        }
    }

    #[test]
    fn partials_match_central_differences_inside_every_layer() {
        // one point inside each layer, away from the kinks at the bases
        let h = [
            5_000.0, 15_000.0, 18_288.0, 25_000.0, 40_000.0, 49_000.0, 60_000.0, 80_000.0,
        ];
        let mut d = AutoDiff::explicit_on(Us76::new(Default::default()).unwrap(), h.len()).unwrap();
        fd_check(&mut d, &h, 1e-6);
    }

    #[test]
    fn altitudes_outside_the_standard_are_errors() {
        let mut d = AutoDiff::explicit(Us76::new(Default::default()).unwrap()).unwrap();
        let mut out = vec![0.0; 5];
        let e = d.solve(&[90_000.0], &mut out).unwrap_err();
        assert!(
            e.message.contains("outside the 1976 standard"),
            "{}",
            e.message
        );
        assert!(Us76::new(Us76Options {
            gas_constant: -1.0,
            ..Default::default()
        })
        .is_err());
    }
}
