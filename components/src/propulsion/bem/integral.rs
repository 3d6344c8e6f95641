//! The second stage of `propulsion.bem`'s linearization: thrust, torque and the propeller
//! coefficients integrated from the section loads (trapezoids with zero load at hub and tip, as
//! CCBlade's `thrusttorque`). It is cheap and linear in the loads, so its many dense columns cost
//! little; the loads' own partials, which need the BEM solve, colour in a few passes.

use super::{point_outputs, PointOutputs};
use solstice_bem::bem::{integrate_loads, propeller_coefficients, Quadrature, Rotor};
use solstice_engine::prelude::*;

#[derive(Clone, Copy, Debug)]
struct Handles {
    v: Input,
    omega: Input,
    rho: Input,
    r: Input,
    tip: Input,
    np: Input,
    tp: Input,
    point: PointOutputs,
}

/// Thrust, torque, power and coefficients of `blades` blades from loads per unit length.
#[derive(Clone, Debug)]
pub(super) struct BemIntegral {
    blades: usize,
    hub_radius: f64,
    stations: usize,
    handles: Option<Handles>,
}

impl BemIntegral {
    /// For a blade of `stations` stations from `hub_radius`.
    pub(super) fn new(blades: usize, hub_radius: f64, stations: usize) -> Self {
        Self {
            blades,
            hub_radius,
            stations,
            handles: None,
        }
    }
}

impl ExplicitComponent for BemIntegral {
    fn setup(&mut self, io: &mut Io) {
        let (n, m) = (io.nodes(), self.stations);
        let mut node = |name: &str| io.add_input(name, VarSpec::vector(n, 1.0));
        let (v, omega, rho) = (node("V"), node("omega"), node("density"));
        let r = io.add_input("r", VarSpec::vector(m, 1.0));
        let tip = io.add_input("Rtip", VarSpec::scalar(1.0));
        let np = io.add_input("Np", VarSpec::matrix(n, m, 0.0));
        let tp = io.add_input("Tp", VarSpec::matrix(n, m, 0.0));
        let point = point_outputs(io);
        let (rows, cols): (Vec<usize>, Vec<usize>) = (0..n * m).map(|k| (k / m, k)).unzip();
        for o in point.all() {
            for i in [v, omega, rho] {
                io.declare_partials(o, i, Sparsity::Diagonal);
            }
            for i in [r, tip] {
                io.declare_partials(o, i, Sparsity::Dense);
            }
            for i in [np, tp] {
                let (rows, cols) = (rows.clone(), cols.clone());
                io.declare_partials(o, i, Sparsity::Coo { rows, cols });
            }
        }
        self.handles = Some(Handles {
            v,
            omega,
            rho,
            r,
            tip,
            np,
            tp,
            point,
        });
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let h = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let m = self.stations;
        let rotor = Rotor::propeller(S::constant(self.hub_radius), i[h.tip][0], self.blades);
        for k in 0..i[h.v].len() {
            let loads = k * m..(k + 1) * m;
            let (thrust, torque) = integrate_loads(
                &rotor,
                &i[h.r],
                &i[h.np][loads.clone()],
                &i[h.tp][loads],
                Quadrature::TrapezoidHubTip,
            )
            .map_err(|e| ComputeError::new(format!("node {k}: {:?}", e.failure)))?;
            let c = propeller_coefficients(
                thrust,
                torque,
                i[h.v][k],
                i[h.omega][k],
                i[h.rho][k],
                &rotor,
            );
            let p = h.point;
            o[p.thrust][k] = thrust;
            o[p.torque][k] = torque;
            o[p.power][k] = c.power;
            o[p.ct][k] = c.ct;
            o[p.cq][k] = c.cq;
            o[p.cp][k] = c.cp;
            o[p.eta][k] = c.eta;
            o[p.j][k] = c.j;
        }
        Ok(())
    }
}
