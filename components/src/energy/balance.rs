//! `energy.balance` and `battery` (../shared/PAPER_MODELS.md, "Energy").
//!
//! `energy.balance`: `P_total = P_solar + P_battery − P_propulsion − P_payload`, kept ≥ 0 as a
//! path constraint (the surplus may be spilled), and the battery's rate `Ė_batt = −P_battery`.
//!
//! `battery`: `E_max = m_batt · e_batt`, the state of charge `E_batt/E_max`, the potential energy
//! `m g (h − h_min)` and the total `E_batt + E_potential`.

use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `energy.balance`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct BalanceOptions {
    /// Payload power, W.
    pub payload_power: f64,
}

impl Default for BalanceOptions {
    fn default() -> Self {
        Self {
            payload_power: 250.0,
        }
    }
}

/// The power balance.
#[derive(Clone, Debug)]
pub struct Balance {
    options: BalanceOptions,
    handles: Option<([Input; 3], Output, Output)>,
}

impl Balance {
    /// The balance with these options.
    pub fn new(options: BalanceOptions) -> Result<Self, String> {
        if !options.payload_power.is_finite() {
            return Err("`payload_power` must be finite".into());
        }
        Ok(Self {
            options,
            handles: None,
        })
    }
}

impl ExplicitComponent for Balance {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let power = |io: &mut Io, name: &str, what: &str| {
            io.add_input(name, VarSpec::vector(n, 0.0).units("W").describe(what))
        };
        let inputs = [
            power(io, "P_solar", "power from the panels"),
            power(
                io,
                "P_battery",
                "power drawn from the battery (negative while charging)",
            ),
            power(io, "P_propulsion", "electrical power of the propulsion"),
        ];
        let total = io.add_output(
            "P_total",
            VarSpec::vector(n, 0.0)
                .units("W")
                .describe("power surplus, kept ≥ 0"),
        );
        let edot = io.add_output(
            "E_batt_dot",
            VarSpec::vector(n, 0.0)
                .units("W")
                .describe("battery energy rate"),
        );
        for &i in &inputs {
            io.declare_constant_partials(total, i, Sparsity::Diagonal);
        }
        io.declare_constant_partials(edot, inputs[1], Sparsity::Diagonal);
        self.handles = Some((inputs, total, edot));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let ([solar, battery, propulsion], total, edot) = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        for k in 0..i[solar].len() {
            o[total][k] =
                i[solar][k] + i[battery][k] - i[propulsion][k] - self.options.payload_power;
            o[edot][k] = -i[battery][k];
        }
        Ok(())
    }
}

/// Options of `battery`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct BatteryOptions {
    /// Specific energy, Wh/kg (the paper's text says 300; its Table 1 says 350).
    pub specific_energy_wh_per_kg: f64,
    /// Gravitational acceleration, m/s².
    pub g: f64,
    /// Altitude of zero potential energy, m.
    pub h_min: f64,
}

impl Default for BatteryOptions {
    fn default() -> Self {
        Self {
            specific_energy_wh_per_kg: 300.0,
            g: 9.80665,
            h_min: 18_288.0,
        }
    }
}

/// The battery and the aircraft's energies.
#[derive(Clone, Debug)]
pub struct Battery {
    options: BatteryOptions,
    handles: Option<([Input; 4], [Output; 4])>,
}

impl Battery {
    /// The battery with these options.
    pub fn new(options: BatteryOptions) -> Result<Self, String> {
        crate::options::require_positive(&[(
            "specific_energy_wh_per_kg",
            options.specific_energy_wh_per_kg,
        )])?;
        Ok(Self {
            options,
            handles: None,
        })
    }
}

impl ExplicitComponent for Battery {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let m_batt = io.add_input(
            "battery_mass",
            VarSpec::scalar(100.0).units("kg").describe("battery mass"),
        );
        let mass = io.add_input(
            "mass",
            VarSpec::scalar(425.0).units("kg").describe("total mass"),
        );
        let e = io.add_input(
            "E_batt",
            VarSpec::vector(n, 0.0)
                .units("J")
                .describe("battery energy"),
        );
        let h = io.add_input(
            "h",
            VarSpec::vector(n, 18_288.0).units("m").describe("altitude"),
        );
        let e_max = io.add_output(
            "E_max",
            VarSpec::scalar(1.0).units("J").describe("battery capacity"),
        );
        let soc = io.add_output("soc", VarSpec::vector(n, 0.0).describe("state of charge"));
        let e_pot = io.add_output(
            "E_potential",
            VarSpec::vector(n, 0.0)
                .units("J")
                .describe("potential energy above h_min"),
        );
        let e_tot = io.add_output(
            "E_total",
            VarSpec::vector(n, 0.0)
                .units("J")
                .describe("battery plus potential energy"),
        );
        io.declare_constant_partials(e_max, m_batt, Sparsity::Dense);
        io.declare_partials(soc, e, Sparsity::Diagonal);
        io.declare_partials(soc, m_batt, Sparsity::Dense);
        io.declare_partials(e_pot, mass, Sparsity::Dense);
        io.declare_partials(e_pot, h, Sparsity::Diagonal);
        io.declare_constant_partials(e_tot, e, Sparsity::Diagonal);
        io.declare_partials(e_tot, mass, Sparsity::Dense);
        io.declare_partials(e_tot, h, Sparsity::Diagonal);
        self.handles = Some(([m_batt, mass, e, h], [e_max, soc, e_pot, e_tot]));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let ([m_batt, mass, e, h], [e_max, soc, e_pot, e_tot]) = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let opt = &self.options;
        let cap = i.scalar(m_batt) * (opt.specific_energy_wh_per_kg * 3600.0);
        if cap.value() <= 0.0 {
            return Err(ComputeError::new(format!(
                "battery mass {} kg: it must be positive",
                i.scalar(m_batt).value()
            )));
        }
        o.set(e_max, cap);
        let m = i.scalar(mass);
        for k in 0..i[e].len() {
            let pot = m * (i[h][k] - opt.h_min) * opt.g;
            o[soc][k] = i[e][k] / cap;
            o[e_pot][k] = pot;
            o[e_tot][k] = i[e][k] + pot;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::fd_check;

    #[test]
    fn balance_and_battery() {
        let mut b = AutoDiff::explicit_on(Balance::new(Default::default()).unwrap(), 2).unwrap();
        let x = [7000.0, 0.0, -1000.0, 500.0, 3800.0, 3900.0];
        let mut y = [0.0; 4];
        b.solve(&x, &mut y).unwrap();
        // node 0: 7000 − 1000 − 3800 − 250; node 1: 0 + 500 − 3900 − 250
        assert_eq!(&y, &[1950.0, -3650.0, 1000.0, -500.0]);
        fd_check(&mut b, &x, 1e-9);

        // 100 kg at 300 Wh/kg is 30 kWh = 108 MJ; 425 kg 1000 m above h_min stores 4.17 MJ more
        let mut c = AutoDiff::explicit_on(Battery::new(Default::default()).unwrap(), 1).unwrap();
        let x = [100.0, 425.0, 54.0e6, 19_288.0];
        let mut y = [0.0; 4];
        c.solve(&x, &mut y).unwrap();
        assert!((y[0] - 108.0e6).abs() < 1e-6);
        assert!((y[1] - 0.5).abs() < 1e-15);
        assert!((y[2] - 425.0 * 9.80665 * 1000.0).abs() < 1e-6);
        assert!((y[3] - 54.0e6 - y[2]).abs() < 1e-6);
        fd_check(&mut c, &x, 1e-7);
    }
}
