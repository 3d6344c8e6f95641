//! `dynamics.point_mass`: the six rates of a point-mass aircraft with thrust along the velocity
//! (../shared/PAPER_MODELS.md, "Flight dynamics"): x North, y East, h up,
//!
//! ```text
//! ẋ = V cos ψ cos γ      ẏ = V sin ψ cos γ      ḣ = V sin γ
//! V̇ = (T − D)/m − g sin γ
//! γ̇ = (L cos φ − m g cos γ)/(m V)
//! ψ̇ = L sin φ/(m V cos γ)
//! ```
//!
//! Vectorized over nodes with diagonal partials; the mass is one value for the whole phase.

use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `dynamics.point_mass`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PointMassOptions {
    /// Gravitational acceleration, m/s².
    pub g: f64,
}

impl Default for PointMassOptions {
    fn default() -> Self {
        Self { g: 9.80665 }
    }
}

/// The component.
#[derive(Clone, Debug)]
pub struct PointMass {
    options: PointMassOptions,
    handles: Option<([Input; 7], Input, [Output; 6])>,
}

impl PointMass {
    /// The model with these options.
    pub fn new(options: PointMassOptions) -> Result<Self, String> {
        crate::options::require_positive(&[("g", options.g)])?;
        Ok(Self {
            options,
            handles: None,
        })
    }
}

impl ExplicitComponent for PointMass {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let node = |io: &mut Io, name: &str, units: &str, d: f64, what: &str| {
            io.add_input(name, VarSpec::vector(n, d).units(units).describe(what))
        };
        let inputs = [
            node(io, "V", "m/s", 30.0, "airspeed"),
            node(io, "gamma", "rad", 0.0, "flight-path angle"),
            node(io, "psi", "rad", 0.0, "heading, from North clockwise"),
            node(io, "phi", "rad", 0.0, "bank angle"),
            node(io, "thrust", "N", 0.0, "thrust along the velocity"),
            node(io, "lift", "N", 0.0, "lift"),
            node(io, "drag", "N", 0.0, "drag"),
        ];
        let mass = io.add_input(
            "mass",
            VarSpec::scalar(425.0).units("kg").describe("total mass"),
        );
        let rate = |io: &mut Io, name: &str, units: &str, what: &str| {
            io.add_output(name, VarSpec::vector(n, 0.0).units(units).describe(what))
        };
        let outputs = [
            rate(io, "xdot", "m/s", "northward speed"),
            rate(io, "ydot", "m/s", "eastward speed"),
            rate(io, "hdot", "m/s", "climb rate"),
            rate(io, "Vdot", "m/s**2", "acceleration along the path"),
            rate(io, "gammadot", "rad/s", "flight-path angle rate"),
            rate(io, "psidot", "rad/s", "turn rate"),
        ];
        let [v, gamma, psi, phi, thrust, lift, drag] = inputs;
        let deps: [&[Input]; 6] = [
            &[v, gamma, psi],
            &[v, gamma, psi],
            &[v, gamma],
            &[gamma, thrust, drag],
            &[v, gamma, phi, lift],
            &[v, gamma, phi, lift],
        ];
        for (k, (&o, d)) in outputs.iter().zip(deps).enumerate() {
            for &i in d {
                io.declare_partials(o, i, Sparsity::Diagonal);
            }
            if k >= 3 {
                io.declare_partials(o, mass, Sparsity::Dense);
            }
        }
        self.handles = Some((inputs, mass, outputs));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let ([v, gamma, psi, phi, thrust, lift, drag], mass, out) = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let g = self.options.g;
        let m = i.scalar(mass);
        for k in 0..i[v].len() {
            let (vk, gk, pk, fk) = (i[v][k], i[gamma][k], i[psi][k], i[phi][k]);
            if vk.value() <= 0.0 {
                return Err(ComputeError::new(format!(
                    "airspeed {} m/s at node {k}: the point-mass model needs V > 0",
                    vk.value()
                )));
            }
            let (l, cg) = (i[lift][k], gk.cos());
            o[out[0]][k] = vk * pk.cos() * cg;
            o[out[1]][k] = vk * pk.sin() * cg;
            o[out[2]][k] = vk * gk.sin();
            o[out[3]][k] = (i[thrust][k] - i[drag][k]) / m - gk.sin() * g;
            o[out[4]][k] = (l * fk.cos() - m * cg * g) / (m * vk);
            o[out[5]][k] = l * fk.sin() / (m * vk * cg);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::fd_check;

    /// The steady orbit of ../shared/peers/ocp/srhale_horizon.md §2 (its g = 9.81): at
    /// V = 33.0053 m/s, φ = 0.0369981 rad, L = m g / cos φ and T = D, every rate but the
    /// position's vanishes and ψ̇ = V/R with R = 3000 m, ψ̇ = 0.0110018 rad/s.
    #[test]
    fn steady_orbit_of_the_reference_horizon() {
        let mut d =
            AutoDiff::explicit(PointMass::new(PointMassOptions { g: 9.81 }).unwrap()).unwrap();
        let (m, v, phi) = (425.8, 33.0053, 0.0369981f64);
        let lift = m * 9.81 / phi.cos();
        let x = [v, 0.0, 1.0, phi, 82.081, lift, 82.081, m];
        let mut y = [0.0; 6];
        d.solve(&x, &mut y).unwrap();
        assert!(
            y[2].abs() < 1e-15 && y[3].abs() < 1e-12 && y[4].abs() < 1e-12,
            "{y:?}"
        );
        assert!((y[5] - 0.0110018).abs() < 5e-7, "{}", y[5]);
        assert!((y[0] - v * 1f64.cos()).abs() < 1e-12);
    }

    #[test]
    fn partials_match_central_differences() {
        let mut d = AutoDiff::explicit_on(PointMass::new(Default::default()).unwrap(), 2).unwrap();
        let x = [
            33.0, 40.0, 0.03, -0.05, 1.0, 4.0, 0.04, -0.08, 90.0, 150.0, 4200.0, 3900.0, 80.0,
            95.0, 425.0,
        ];
        fd_check(&mut d, &x, 1e-6);
    }
}
