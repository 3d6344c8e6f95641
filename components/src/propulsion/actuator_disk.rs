//! `propulsion.actuator_disk`: momentum-theory propulsion with thrust as the control, as in the
//! seed paper's predecessor (Martin et al. 2019): the ideal disk efficiency
//! `η_disk = 2/(1 + √(T/(½ρV²A) + 1))`, `A = πR²`, shaft power `TV/η_disk`, and electrical power
//! through the motor's efficiency. The simple propulsion option, and the one the flight and
//! energy disciplines are tested with before the BEM propeller lands.

use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `propulsion.actuator_disk`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct ActuatorDiskOptions {
    /// Propeller radius, m.
    pub radius: f64,
    /// Motor (and controller) efficiency.
    pub motor_efficiency: f64,
}

impl Default for ActuatorDiskOptions {
    fn default() -> Self {
        Self {
            radius: 2.0,
            motor_efficiency: 0.95,
        }
    }
}

/// The component.
#[derive(Clone, Debug)]
pub struct ActuatorDisk {
    options: ActuatorDiskOptions,
    handles: Option<([Input; 3], [Output; 3])>,
}

impl ActuatorDisk {
    /// The propulsion with these options.
    pub fn new(options: ActuatorDiskOptions) -> Result<Self, String> {
        if !(options.radius > 0.0
            && options.motor_efficiency > 0.0
            && options.motor_efficiency <= 1.0)
        {
            return Err(format!(
                "need radius > 0 and 0 < motor_efficiency ≤ 1, found {} and {}",
                options.radius, options.motor_efficiency
            ));
        }
        Ok(Self {
            options,
            handles: None,
        })
    }
}

impl ExplicitComponent for ActuatorDisk {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let thrust = io.add_input(
            "thrust",
            VarSpec::vector(n, 100.0).units("N").describe("thrust"),
        );
        let v = io.add_input(
            "V",
            VarSpec::vector(n, 30.0).units("m/s").describe("airspeed"),
        );
        let rho = io.add_input(
            "density",
            VarSpec::vector(n, 0.12)
                .units("kg/m**3")
                .describe("air density"),
        );
        let eta = io.add_output(
            "eta_disk",
            VarSpec::vector(n, 1.0).describe("ideal propulsive efficiency"),
        );
        let shaft = io.add_output(
            "P_shaft",
            VarSpec::vector(n, 0.0).units("W").describe("shaft power"),
        );
        let elec = io.add_output(
            "P_propulsion",
            VarSpec::vector(n, 0.0)
                .units("W")
                .describe("electrical power"),
        );
        for o in [eta, shaft, elec] {
            for i in [thrust, v, rho] {
                io.declare_partials(o, i, Sparsity::Diagonal);
            }
        }
        self.handles = Some(([thrust, v, rho], [eta, shaft, elec]));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let ([thrust, v, rho], [eta, shaft, elec]) = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let area = std::f64::consts::PI * self.options.radius * self.options.radius;
        for k in 0..i[thrust].len() {
            let (t, vk) = (i[thrust][k], i[v][k]);
            let q_a = i[rho][k] * vk * vk * (0.5 * area);
            if q_a.value() <= 0.0 || t.value() / q_a.value() <= -1.0 {
                return Err(ComputeError::new(format!(
                    "actuator disk at V = {} m/s, T = {} N: needs V > 0 and T > −½ρV²A",
                    vk.value(),
                    t.value()
                )));
            }
            let e = ((t / q_a + 1.0).sqrt() + 1.0).recip() * 2.0;
            let p = t * vk / e;
            o[eta][k] = e;
            o[shaft][k] = p;
            o[elec][k] = p / self.options.motor_efficiency;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::fd_check;

    /// Issue #5's steady orbit at 425 kg: V = 35.2 m/s, T = 100.5 N, P = 4.08 kW with the 250 W
    /// payload, at 18,288 m (US76 ρ = 0.1162758). The disk alone must give that power to 1 %.
    #[test]
    fn steady_orbit_power() {
        let mut d = AutoDiff::explicit(ActuatorDisk::new(Default::default()).unwrap()).unwrap();
        let mut y = [0.0; 3];
        d.solve(&[100.5, 35.2, 0.1162758], &mut y).unwrap();
        let total = y[2] + 250.0;
        assert!((total - 4080.0).abs() < 0.01 * 4080.0, "{total}");
        // momentum theory: the ideal efficiency falls as the disk loading rises
        let mut z = [0.0; 3];
        d.solve(&[300.0, 35.2, 0.1162758], &mut z).unwrap();
        assert!(z[0] < y[0] && y[0] < 1.0);
    }

    #[test]
    fn partials_match_central_differences() {
        let mut d =
            AutoDiff::explicit_on(ActuatorDisk::new(Default::default()).unwrap(), 2).unwrap();
        fd_check(&mut d, &[100.0, 10.0, 35.0, 28.0, 0.116, 0.09], 1e-6);
    }
}
