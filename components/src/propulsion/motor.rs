//! `motor.dc_first_order`: Drela's first-order model of a brushless DC motor and its controller
//! (Drela 2007, "First-Order DC Electric Motor Model"; ../shared/PAPER_MODELS.md, "Motor and
//! controller").
//!
//! - Current `i = I₀ + Kv·Q` and voltage `v = ω/Kv + i·R₀`, with `Kv` in rad/s/V here.
//! - Electrical power `v·i` and efficiency `Qω/(v·i)`.
//! - Winding resistance from the no-load current, `R₀ = 0.0467·I₀^−1.892`.
//! - Motor mass `2.464·I_max/Kv_rpm + 0.368` kg, with `Kv` in RPM/V in this fit and `I_max` the
//!   largest current over the operating points (the nodes).
//! - Controller mass `P_max/22,059 W/kg` and efficiency 0.97, so the bus supplies `v·i/0.97`.
//!
//! The operating points are the nodes: torque and speed one value per node, `Kv` and `I₀` one
//! value for the motor. The fits' constants are options, with the paper's values as defaults.
//! The peaks are taken by value, so their derivatives follow the node that peaks.

use crate::options::require_positive;
use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `motor.dc_first_order`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct MotorOptions {
    /// Coefficient of the resistance fit `R₀ = c·I₀^e`, Ω.
    pub resistance_coefficient: f64,
    /// Exponent of the resistance fit.
    pub resistance_exponent: f64,
    /// Slope of the mass fit `m = a·I_max/Kv_rpm + b`, kg·(RPM/V)/A.
    pub mass_slope: f64,
    /// Offset of the mass fit, kg.
    pub mass_offset: f64,
    /// Controller specific power, W/kg.
    pub controller_specific_power: f64,
    /// Controller efficiency.
    pub controller_efficiency: f64,
    /// Size the motor and controller: their masses from the peak current and power over the
    /// nodes. Off in a trajectory, where the design is given and a peak over every node would
    /// be a kinked, dense output nobody reads.
    pub sizing: bool,
    /// Size from the rated current and electrical power as inputs (`I_rated`, `P_rated`)
    /// instead of the peak over the nodes. The peak is a kink wherever two nodes tie (as a
    /// multipoint design's operating points do); an optimizer that owns the ratings, with
    /// `current ≤ I_rated` and `P_motor ≤ P_rated` at every node, sizes the motor smoothly
    /// (the epigraph of the peak). Needs `sizing`.
    pub rated: bool,
}

impl Default for MotorOptions {
    fn default() -> Self {
        Self {
            resistance_coefficient: 0.0467,
            resistance_exponent: -1.892,
            mass_slope: 2.464,
            mass_offset: 0.368,
            controller_specific_power: 22_059.0,
            controller_efficiency: 0.97,
            sizing: true,
            rated: false,
        }
    }
}

/// Variable handles.
#[derive(Clone, Copy, Debug)]
struct Handles {
    torque: Input,
    omega: Input,
    kv: Input,
    i0: Input,
    current: Output,
    voltage: Output,
    p_motor: Output,
    efficiency: Output,
    p_propulsion: Output,
    r0: Output,
    /// Motor and controller masses, when sizing.
    masses: Option<(Output, Output)>,
    /// The rated current and power, when sizing from them.
    ratings: Option<(Input, Input)>,
}

/// The motor and its controller.
#[derive(Clone, Debug)]
pub struct Motor {
    options: MotorOptions,
    handles: Option<Handles>,
}

impl Motor {
    /// The model with these options.
    pub fn new(options: MotorOptions) -> Result<Self, String> {
        require_positive(&[
            ("resistance_coefficient", options.resistance_coefficient),
            ("mass_slope", options.mass_slope),
            (
                "controller_specific_power",
                options.controller_specific_power,
            ),
            ("controller_efficiency", options.controller_efficiency),
        ])?;
        if options.controller_efficiency > 1.0 || !options.resistance_exponent.is_finite() {
            return Err(format!(
                "need controller_efficiency ≤ 1 and a finite resistance_exponent, found {} and {}",
                options.controller_efficiency, options.resistance_exponent
            ));
        }
        if options.rated && !options.sizing {
            return Err(
                "`rated` sizes the motor from its ratings, so it needs `sizing: true`".into(),
            );
        }
        if !(options.mass_offset.is_finite() && options.mass_offset >= 0.0) {
            return Err(format!(
                "`mass_offset` must be a mass ≥ 0, found {}",
                options.mass_offset
            ));
        }
        Ok(Self {
            options,
            handles: None,
        })
    }
}

impl ExplicitComponent for Motor {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let torque = io.add_input(
            "torque",
            VarSpec::vector(n, 10.0)
                .units("N*m")
                .describe("shaft torque"),
        );
        let omega = io.add_input(
            "omega",
            VarSpec::vector(n, 100.0)
                .units("rad/s")
                .describe("shaft speed"),
        );
        let kv = io.add_input(
            "Kv",
            VarSpec::scalar(5.0).describe("speed constant, rad/s per V"),
        );
        let i0 = io.add_input(
            "I0",
            VarSpec::scalar(1.0).units("A").describe("no-load current"),
        );
        let vector = |io: &mut Io, name: &str, units: &str, what: &str| {
            io.add_output(name, VarSpec::vector(n, 0.0).units(units).describe(what))
        };
        let current = vector(io, "current", "A", "motor current");
        let voltage = vector(io, "voltage", "V", "motor voltage");
        let p_motor = vector(io, "P_motor", "W", "motor electrical power v·i");
        let efficiency = io.add_output(
            "motor_efficiency",
            VarSpec::vector(n, 0.0).describe("shaft over electrical power"),
        );
        let p_propulsion = vector(
            io,
            "P_propulsion",
            "W",
            "electrical power drawn from the bus, through the controller",
        );
        let r0 = io.add_output(
            "R0",
            VarSpec::scalar(0.0)
                .units("ohm")
                .describe("winding resistance"),
        );
        let masses = self.options.sizing.then(|| {
            (
                io.add_output(
                    "motor_mass",
                    VarSpec::scalar(0.0).units("kg").describe("motor mass"),
                ),
                io.add_output(
                    "controller_mass",
                    VarSpec::scalar(0.0).units("kg").describe("controller mass"),
                ),
            )
        });
        for o in [current, voltage, p_motor, efficiency, p_propulsion] {
            io.declare_partials(o, torque, Sparsity::Diagonal);
            io.declare_partials(o, omega, Sparsity::Diagonal);
            io.declare_partials(o, kv, Sparsity::Dense);
            io.declare_partials(o, i0, Sparsity::Dense);
        }
        io.declare_partials(r0, i0, Sparsity::Dense);
        let ratings = (self.options.sizing && self.options.rated).then(|| {
            (
                io.add_input(
                    "I_rated",
                    VarSpec::scalar(50.0)
                        .units("A")
                        .describe("rated (peak) current"),
                ),
                io.add_input(
                    "P_rated",
                    VarSpec::scalar(2000.0)
                        .units("W")
                        .describe("rated (peak) electrical power of the motor"),
                ),
            )
        });
        match (masses, ratings) {
            (Some((motor_mass, controller_mass)), Some((i_rated, p_rated))) => {
                io.declare_partials(motor_mass, i_rated, Sparsity::Dense);
                io.declare_partials(motor_mass, kv, Sparsity::Dense);
                io.declare_partials(controller_mass, p_rated, Sparsity::Dense);
            }
            (Some((motor_mass, controller_mass)), None) => {
                for o in [motor_mass, controller_mass] {
                    io.declare_partials(o, torque, Sparsity::Dense);
                    io.declare_partials(o, kv, Sparsity::Dense);
                    io.declare_partials(o, i0, Sparsity::Dense);
                }
                io.declare_partials(controller_mass, omega, Sparsity::Dense);
            }
            _ => {}
        }
        self.handles = Some(Handles {
            torque,
            omega,
            kv,
            i0,
            current,
            voltage,
            p_motor,
            efficiency,
            p_propulsion,
            r0,
            masses,
            ratings,
        });
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let h = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let opt = &self.options;
        let (kv, i0) = (i[h.kv][0], i[h.i0][0]);
        if kv.value() <= 0.0 || i0.value() <= 0.0 {
            return Err(ComputeError::new(format!(
                "the motor needs Kv > 0 and I0 > 0, found Kv = {} rad/s/V and I0 = {} A",
                kv.value(),
                i0.value()
            )));
        }
        let r0 = i0.powf(opt.resistance_exponent) * opt.resistance_coefficient;
        o[h.r0][0] = r0;
        let mut peak_current: Option<S> = None;
        let mut peak_power: Option<S> = None;
        for k in 0..i[h.torque].len() {
            let (q, w) = (i[h.torque][k], i[h.omega][k]);
            let current = i0 + kv * q;
            let voltage = w / kv + current * r0;
            let power = voltage * current;
            // a windmilling propeller (Q < 0) drives the motor as a generator: the same
            // equations hold with the current reversed, so an optimizer's trial point there is a
            // value, not a failure (a path that must not regenerate bounds the torque at zero)
            if !power.value().is_finite() || power.value() == 0.0 {
                return Err(ComputeError::new(format!(
                    "node {k}: the motor's electrical power is {} W (Q = {} N·m, ω = {} rad/s), \
                     so its efficiency is undefined",
                    power.value(),
                    q.value(),
                    w.value()
                )));
            }
            o[h.current][k] = current;
            o[h.voltage][k] = voltage;
            o[h.p_motor][k] = power;
            o[h.efficiency][k] = q * w / power;
            o[h.p_propulsion][k] = power / opt.controller_efficiency;
            peak_current = Some(peak_current.map_or(current, |p| p.max_by_value(current)));
            peak_power = Some(peak_power.map_or(power, |p| p.max_by_value(power)));
        }
        let (Some(mut i_max), Some(mut p_max)) = (peak_current, peak_power) else {
            return Err(ComputeError::new("the motor has no operating points"));
        };
        if let Some((i_rated, p_rated)) = h.ratings {
            (i_max, p_max) = (i[i_rated][0], i[p_rated][0]);
        }
        if let Some((motor_mass, controller_mass)) = h.masses {
            let kv_rpm = kv * (60.0 / (2.0 * std::f64::consts::PI));
            o[motor_mass][0] = i_max / kv_rpm * opt.mass_slope + opt.mass_offset;
            o[controller_mass][0] = p_max / opt.controller_specific_power;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::fd_check;

    /// PAPER_MODELS.md's check of the Drela model: Q = 20 N·m, ω = 100 rad/s, Kv = 5 rad/s/V,
    /// I0 = 1 A give i = 101 A, v = 24.717 V, η = 0.80116 and a motor of 5.580 kg (to the
    /// digits given).
    #[test]
    fn the_papers_check_case() {
        let mut d = AutoDiff::explicit(Motor::new(Default::default()).unwrap()).unwrap();
        let mut y = [0.0; 8];
        d.solve(&[20.0, 100.0, 5.0, 1.0], &mut y).unwrap();
        let [current, voltage, power, eta, bus, r0, mass, controller] = y;
        assert!((current - 101.0).abs() < 1e-12);
        assert!((voltage - 24.717).abs() < 5e-4, "{voltage}");
        assert!((eta - 0.80116).abs() < 5e-6, "{eta}");
        assert!((mass - 5.580).abs() < 5e-4, "{mass}");
        assert!((r0 - 0.0467).abs() < 1e-15);
        assert!((power - voltage * current).abs() < 1e-9);
        assert!((bus - power / 0.97).abs() < 1e-9);
        assert!((controller - power / 22_059.0).abs() < 1e-12);
    }

    #[test]
    fn partials_match_central_differences_with_the_peak_at_either_node() {
        for torques in [[20.0, 12.0], [9.0, 15.0]] {
            let mut d = AutoDiff::explicit_on(Motor::new(Default::default()).unwrap(), 2).unwrap();
            fd_check(
                &mut d,
                &[torques[0], torques[1], 100.0, 140.0, 5.0, 1.3],
                1e-6,
            );
        }
    }

    /// Rated sizing reads its masses from the ratings, by the same fit as the peak: at ratings
    /// equal to the check case's peak the masses are the check case's, and the partials hold.
    #[test]
    fn rated_sizing_gives_the_peak_s_masses_at_the_peak_s_ratings() {
        let rated = MotorOptions {
            rated: true,
            ..Default::default()
        };
        let mut d = AutoDiff::explicit(Motor::new(rated).unwrap()).unwrap();
        let mut y = [0.0; 8];
        // torque, omega, Kv, I0, I_rated, P_rated: the check case's 101 A and v·i
        let p = 24.717_f64 * 101.0;
        d.solve(&[20.0, 100.0, 5.0, 1.0, 101.0, p], &mut y).unwrap();
        assert!((y[6] - 5.580).abs() < 5e-4, "motor mass {}", y[6]);
        assert!(
            (y[7] - p / 22_059.0).abs() < 1e-6,
            "controller mass {}",
            y[7]
        );
        fd_check(&mut d, &[20.0, 100.0, 5.0, 1.0, 120.0, 3000.0], 1e-6);
        let not_sized = MotorOptions {
            rated: true,
            sizing: false,
            ..Default::default()
        };
        assert!(Motor::new(not_sized)
            .unwrap_err()
            .contains("needs `sizing: true`"));
    }

    /// A windmilling propeller drives the motor as a generator: negative current and power,
    /// finite partials (an optimizer's trial point, not a failure). Exactly zero electrical
    /// power leaves the efficiency undefined and is a clear error.
    #[test]
    fn generator_mode_has_values_and_zero_power_is_a_clear_error() {
        let mut d = AutoDiff::explicit(Motor::new(Default::default()).unwrap()).unwrap();
        let mut y = [0.0; 8];
        d.solve(&[-5.0, 100.0, 5.0, 1.0], &mut y).unwrap();
        // i = 1 + 5·(−5) = −24 A, v = 20 + (−24)·0.0467 V, P = v·i < 0
        assert!((y[0] + 24.0).abs() < 1e-12, "current {}", y[0]);
        assert!(y[2] < 0.0, "power {}", y[2]);
        fd_check(&mut d, &[-5.0, 100.0, 5.0, 1.0], 1e-6);
        // Q = −I0/Kv gives i = 0
        let e = d.solve(&[-0.2, 100.0, 5.0, 1.0], &mut y).unwrap_err();
        assert!(
            e.message.contains("efficiency is undefined"),
            "{}",
            e.message
        );
        assert!(Motor::new(MotorOptions {
            controller_efficiency: 1.2,
            ..Default::default()
        })
        .is_err());
    }
}
