//! `solar.panels`: the GaAs panels' efficiency and power (../shared/PAPER_MODELS.md):
//! with `G = μ·flux`,
//! `η(G) = η₀[1 − β(T_air − T_ref + (T_noct − 20)G/G_noct) + γ_s log₁₀(G + 0.01)]` and
//! `P_solar = μ·η(G)·S·flux`.

use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `solar.panels`; the defaults are the paper's fit at −50 °C.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PanelsOptions {
    /// Panel area, m².
    pub area: f64,
    /// η₀.
    pub eta0: f64,
    /// Temperature coefficient β, 1/K.
    pub beta: f64,
    /// Reference temperature, K.
    pub t_ref: f64,
    /// Irradiance coefficient γ_s.
    pub gamma_s: f64,
    /// Nominal operating cell temperature parameter T_noct.
    pub t_noct: f64,
    /// Irradiance at nominal operating conditions, in the fit's units.
    pub g_noct: f64,
    /// Air temperature at the panels, K.
    pub t_air: f64,
}

impl Default for PanelsOptions {
    fn default() -> Self {
        Self {
            area: 60.0,
            eta0: 0.12,
            beta: 0.0021888986107182,
            t_ref: 298.15,
            gamma_s: 0.413220518404272,
            t_noct: 20.0310337470507,
            g_noct: 0.519455027587048,
            t_air: 216.66,
        }
    }
}

/// The component.
#[derive(Clone, Debug)]
pub struct Panels {
    options: PanelsOptions,
    handles: Option<(Input, Input, Output, Output)>,
}

impl Panels {
    /// The panels with these options.
    pub fn new(options: PanelsOptions) -> Result<Self, String> {
        crate::options::require_positive(&[("area", options.area)])?;
        Ok(Self {
            options,
            handles: None,
        })
    }

    /// η at irradiance `g` (W/m²).
    pub fn efficiency<S: Scalar>(&self, g: S) -> S {
        let o = &self.options;
        let heat = g * ((o.t_noct - 20.0) / o.g_noct) + (o.t_air - o.t_ref);
        (-(heat * o.beta) + (g + 0.01).log10() * o.gamma_s + 1.0) * o.eta0
    }
}

impl ExplicitComponent for Panels {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let mu = io.add_input("mu", VarSpec::vector(n, 1.0).describe("obliquity"));
        let flux = io.add_input(
            "flux",
            VarSpec::vector(n, 1000.0)
                .units("W/m**2")
                .describe("direct normal irradiance"),
        );
        let eta = io.add_output(
            "eta_panel",
            VarSpec::vector(n, 0.2).describe("panel efficiency"),
        );
        let p = io.add_output(
            "P_solar",
            VarSpec::vector(n, 0.0)
                .units("W")
                .describe("electrical power from the panels"),
        );
        for o in [eta, p] {
            io.declare_partials(o, mu, Sparsity::Diagonal);
            io.declare_partials(o, flux, Sparsity::Diagonal);
        }
        self.handles = Some((mu, flux, eta, p));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let (mu, flux, eta, p) = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        for k in 0..i[mu].len() {
            let g = i[mu][k] * i[flux][k];
            if g.value() <= -0.01 {
                return Err(ComputeError::new(format!(
                    "irradiance on the panels is {} W/m² (μ = {}, flux = {}): it must be ≥ 0",
                    g.value(),
                    i[mu][k].value(),
                    i[flux][k].value()
                )));
            }
            let e = self.efficiency(g);
            o[eta][k] = e;
            o[p][k] = g * e * self.options.area;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::fd_check;

    #[test]
    fn efficiency_matches_the_check_values() {
        // PAPER_MODELS.md: η(100) = 0.23901, η(1000) = 0.27447 (five digits)
        let p = Panels::new(Default::default()).unwrap();
        assert!((p.efficiency(100.0f64) - 0.23901).abs() < 5e-6);
        assert!((p.efficiency(1000.0f64) - 0.27447).abs() < 5e-6);
    }

    #[test]
    fn power_and_partials() {
        let mut d = AutoDiff::explicit_on(Panels::new(Default::default()).unwrap(), 2).unwrap();
        let x = [0.5, 0.9, 1200.0, 300.0];
        let mut y = [0.0; 4];
        d.solve(&x, &mut y).unwrap();
        let p = Panels::new(Default::default()).unwrap();
        assert!((y[2] - 600.0 * p.efficiency(600.0) * 60.0).abs() < 1e-9);
        fd_check(&mut d, &x, 1e-6);
        assert!(d.solve(&[-0.5, 0.9, 1200.0, 300.0], &mut y).is_err());
    }
}
