//! `propulsion.bem`: a propeller by blade-element momentum theory (the CCBlade method, Ning
//! 2014; `solstice-bem`), vectorized over operating points (the nodes). Its sections read
//! Eppler 212 polars from XFOIL (`polar_data`), corrected for rotation and extrapolated to
//! ±180°.
//!
//! Each node's inflow is the flight speed `V` at the propeller's angle to the flow `alpha` (the
//! propeller sits in line with the wing, so the wing's angle of attack tilts it). The axial
//! component `V cos α` drives the BEM, and the in-plane component `V sin α` reaches a blade at
//! azimuth ψ as `V sin α cos ψ` added to its rotational speed. The loads are averaged over
//! `azimuths` equally spaced blade positions (4 by default), as CCBlade does for a tilted rotor.
//! Reynolds and Mach numbers come from the node's density, viscosity and speed of sound.
//!
//! The rotational correction (Du–Selig lift, Eggers drag) is evaluated once, at the reference
//! geometry in the options, and held while an optimizer moves the chords: the usual practice
//! with AirfoilPrep-prepared polars. Derivatives pass through each section's converged inflow
//! angle by the implicit function theorem (`solstice-bem`).

use super::polar_data::{parse_rows, station_polar, E212};
use integral::BemIntegral;

mod integral;
use crate::options::require_positive;
use schemars::JsonSchema;
use serde::Deserialize;
use solstice_airfoil::{BladeStation, Polar};
use solstice_bem::bem::{
    inflow_root, propeller_coefficients, solve_at_root, thrust_torque, Airfoil, BemScalar,
    OperatingPoint, Quadrature, Rotor, Section,
};
use solstice_engine::component::Staged;
use solstice_engine::prelude::*;
use std::sync::Arc;

/// The paper's Table 4 twist, degrees, hub to tip.
pub(super) const TABLE_4_TWIST_DEG: [f64; 9] = [
    66.95, 56.54, 49.08, 42.99, 38.37, 34.54, 31.69, 29.59, 27.26,
];

/// Options of `propulsion.bem`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct BemOptions {
    /// Number of blades.
    pub blades: usize,
    /// Hub radius, m.
    pub hub_radius: f64,
    /// A polar CSV file (`re, alpha_deg, cl, cd` on a common grid) instead of the shipped
    /// Eppler 212 table.
    pub polar_file: Option<String>,
    /// Correct the polars for rotation (Du–Selig, Eggers) at the reference geometry.
    pub rotational_correction: bool,
    /// Extrapolate the polars to ±180° (Viterna); off for a table that already spans it.
    pub extrapolate: bool,
    /// Reference station radii for the correction, m (one per section; the number of sections).
    pub reference_r: Vec<f64>,
    /// Reference chords for the correction, m.
    pub reference_chord: Vec<f64>,
    /// Reference tip radius for the correction, m.
    pub reference_tip: f64,
    /// Reference tip-speed ratio `ΩR/V` for the correction.
    pub reference_tsr: f64,
    /// Blade aspect ratio for Viterna's `CDmax = 1.11 + 0.018 AR`.
    pub aspect_ratio: f64,
    /// Azimuths the loads are averaged over when the propeller meets the flow at an angle
    /// (`alpha`): 1 takes the axial component `V cos α` only; more add the in-plane component
    /// `V sin α cos ψ` around the disk.
    pub azimuths: usize,
}

impl Default for BemOptions {
    fn default() -> Self {
        // the paper's Table 4 blade; stations at the centres of nine equal panels
        Self {
            blades: 2,
            hub_radius: 0.1556,
            polar_file: None,
            rotational_correction: true,
            extrapolate: true,
            reference_r: vec![
                0.2000, 0.2889, 0.3778, 0.4666, 0.5555, 0.6444, 0.7333, 0.8221, 0.9110,
            ],
            reference_chord: vec![
                0.0390, 0.2121, 0.2511, 0.2771, 0.2617, 0.2288, 0.1862, 0.0985, 0.0870,
            ],
            reference_tip: 0.9555,
            reference_tsr: 3.5,
            aspect_ratio: 4.1,
            azimuths: 4,
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct Handles {
    v: Input,
    omega: Input,
    rho: Input,
    mu: Input,
    asound: Input,
    alpha: Input,
    r: Input,
    chord: Input,
    twist: Input,
    tip: Input,
    /// The integrated outputs (absent in the loads stage).
    point: Option<PointOutputs>,
    np: Output,
    tp: Output,
}

/// Handles of the outputs integrated over the blade.
#[derive(Clone, Copy, Debug)]
struct PointOutputs {
    thrust: Output,
    torque: Output,
    power: Output,
    ct: Output,
    cq: Output,
    cp: Output,
    eta: Output,
    j: Output,
}

/// One station's polar as the BEM's airfoil; a polar that cannot be evaluated (Re ≤ 0) gives
/// NaN, which the BEM reports as a failed section.
struct StationAirfoil<'a>(&'a Polar);

impl Airfoil for StationAirfoil<'_> {
    fn coefficients<S: BemScalar>(&self, alpha: S, re: S, _mach: S) -> (S, S) {
        self.0
            .coefficients(alpha, re)
            .unwrap_or((S::from(f64::NAN), S::from(f64::NAN)))
    }
}

/// The converged inflow angles of recent operating points, keyed by their real inputs, so that a
/// linearization's derivative passes (at the point just evaluated) skip the bracketing and Brent
/// iterations and only lift the roots. A miss solves afresh; the cache is a speed-up only.
#[derive(Debug, Default)]
struct RootCache(Arc<std::sync::Mutex<Vec<RootEntry>>>);

/// One operating point's real inputs and its sections' roots.
type RootEntry = (Vec<f64>, Vec<Option<f64>>);

impl Clone for RootCache {
    fn clone(&self) -> Self {
        Self::default()
    }
}

impl RootCache {
    /// The same cache, shared (a staged linearization's loads reuse the roots its evaluation
    /// found).
    fn shared(&self) -> Self {
        Self(Arc::clone(&self.0))
    }

    /// Points kept (a multipoint component solves many per evaluation).
    const CAPACITY: usize = 256;

    fn get_or_insert(
        &self,
        key: Vec<f64>,
        solve: impl FnOnce() -> Result<Vec<Option<f64>>, String>,
    ) -> Result<Vec<Option<f64>>, String> {
        let mut entries = self
            .0
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        if let Some((_, roots)) = entries.iter().find(|(k, _)| *k == key) {
            return Ok(roots.clone());
        }
        let roots = solve()?;
        if entries.len() >= Self::CAPACITY {
            entries.remove(0);
        }
        entries.push((key, roots.clone()));
        Ok(roots)
    }
}

/// What a [`Bem`] computes: everything, or (as the first stage of its linearization) the section
/// loads only.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Stage {
    Full,
    Loads,
}

/// The propeller.
#[derive(Clone, Debug)]
pub struct Bem {
    /// Converged inflow angles of the last operating points solved, by their `f64` inputs.
    roots: RootCache,
    stage: Stage,
    options: BemOptions,
    polars: Vec<Arc<Polar>>,
    handles: Option<Handles>,
}

impl Bem {
    /// The propeller with these options (reads and prepares the polars).
    pub fn new(options: BemOptions) -> Result<Self, String> {
        let text = match &options.polar_file {
            Some(path) => {
                std::fs::read_to_string(path).map_err(|e| format!("polar_file `{path}`: {e}"))?
            }
            None => E212.to_string(),
        };
        Self::with_polar_table(options, &text)
    }

    /// The propeller on the polar table `table` (CSV text with `re, alpha_deg, cl, cd`) instead
    /// of the one `polar_file` names.
    pub fn with_polar_table(options: BemOptions, table: &str) -> Result<Self, String> {
        require_positive(&[
            ("hub_radius", options.hub_radius),
            ("reference_tip", options.reference_tip),
            ("reference_tsr", options.reference_tsr),
            ("aspect_ratio", options.aspect_ratio),
        ])?;
        let m = options.reference_r.len();
        if m < 2 || options.reference_chord.len() != m || options.blades == 0 {
            return Err(format!(
                "need at least 2 sections with one reference chord each and a blade, found {m} radii, {} chords, {} blades",
                options.reference_chord.len(),
                options.blades
            ));
        }
        let rows = parse_rows(table)?;
        let cd_max_aspect = options.extrapolate.then_some(options.aspect_ratio);
        // without the rotational correction every station reads the same polar: build it once
        let polars = if options.rotational_correction {
            (0..m)
                .map(|k| {
                    let station = BladeStation {
                        r_over_r: options.reference_r[k] / options.reference_tip,
                        c_over_r: options.reference_chord[k] / options.reference_r[k],
                        tsr: options.reference_tsr,
                    };
                    station_polar(&rows, Some(station), cd_max_aspect)
                        .map(Arc::new)
                        .map_err(|e| format!("polar for section {k}: {e}"))
                })
                .collect::<Result<Vec<_>, _>>()?
        } else {
            let shared = Arc::new(
                station_polar(&rows, None, cd_max_aspect)
                    .map_err(|e| format!("polar for section 0: {e}"))?,
            );
            vec![shared; m]
        };
        Ok(Self {
            roots: RootCache::default(),
            stage: Stage::Full,
            options,
            polars,
            handles: None,
        })
    }
}

impl Bem {
    /// `propulsion.bem` as the engine drives it, over `nodes` operating points. Values and
    /// second derivatives come from the whole model; first derivatives in two stages
    /// ([`Staged`]): the section loads, whose partials are local to a node and a station and so
    /// colour in ten passes whatever the station count, then the cheap integral over the
    /// stations. The fused model alone would take a pass per station column.
    pub fn discipline(options: BemOptions, nodes: usize) -> Result<Box<dyn Discipline>, String> {
        Self::new(options)?.into_discipline(nodes)
    }

    /// As [`Bem::discipline`], for an already built propeller.
    pub fn into_discipline(self, nodes: usize) -> Result<Box<dyn Discipline>, String> {
        let loads = Self {
            roots: self.roots.shared(),
            stage: Stage::Loads,
            ..self.clone()
        };
        let integral = BemIntegral::new(
            self.options.blades,
            self.options.hub_radius,
            self.polars.len(),
        );
        Ok(Box::new(Staged::new(
            Box::new(AutoDiff::explicit_on(self, nodes)?),
            Box::new(AutoDiff::explicit_on(loads, nodes)?),
            Box::new(AutoDiff::explicit_on(integral, nodes)?),
        )?))
    }
}

impl ExplicitComponent for Bem {
    fn setup(&mut self, io: &mut Io) {
        let (n, m) = (io.nodes(), self.options.reference_r.len());
        let node = |io: &mut Io, name: &str, fill: f64, units: &str, what: &str| {
            io.add_input(name, VarSpec::vector(n, fill).units(units).describe(what))
        };
        let v = node(io, "V", 30.0, "m/s", "flight speed");
        let omega = node(io, "omega", 100.0, "rad/s", "rotation rate");
        let rho = node(io, "density", 0.116, "kg/m**3", "air density");
        let mu = node(io, "viscosity", 1.42e-5, "Pa*s", "dynamic viscosity");
        let asound = node(io, "speed_of_sound", 295.1, "m/s", "speed of sound");
        let alpha = node(io, "alpha", 0.0, "rad", "the propeller's angle to the flow");
        let station = |io: &mut Io, name: &str, values: &[f64], units: &str, what: &str| {
            io.add_input(name, VarSpec::values(values).units(units).describe(what))
        };
        let twist0: Vec<f64> = TABLE_4_TWIST_DEG.iter().map(|d| d.to_radians()).collect();
        let twist_default: Vec<f64> = (0..m).map(|k| twist0[k.min(twist0.len() - 1)]).collect();
        let r = station(
            io,
            "r",
            &self.options.reference_r.clone(),
            "m",
            "station radii",
        );
        let chord = station(
            io,
            "chord",
            &self.options.reference_chord.clone(),
            "m",
            "chords",
        );
        let twist = station(io, "twist", &twist_default, "rad", "twist angles");
        let tip = io.add_input(
            "Rtip",
            VarSpec::scalar(self.options.reference_tip)
                .units("m")
                .describe("tip radius"),
        );
        let point = (self.stage == Stage::Full).then(|| point_outputs(io));
        let per_section = |io: &mut Io, name: &str, what: &str| {
            io.add_output(name, VarSpec::matrix(n, m, 0.0).units("N/m").describe(what))
        };
        let np = per_section(
            io,
            "Np",
            "normal (thrust-wise) load per unit length, per node and section",
        );
        let tp = per_section(
            io,
            "Tp",
            "tangential load per unit length, per node and section",
        );
        let node_inputs = [v, omega, rho, mu, asound, alpha];
        let design = [r, chord, twist, tip];
        if let Some(p) = point {
            for o in p.all() {
                for i in node_inputs {
                    io.declare_partials(o, i, Sparsity::Diagonal);
                }
                for i in design {
                    io.declare_partials(o, i, Sparsity::Dense);
                }
            }
        }
        // a section's loads read its node's inflow, its own geometry, and the tip (tip loss)
        let by_node: (Vec<usize>, Vec<usize>) = (0..n * m).map(|k| (k, k / m)).unzip();
        let by_section: (Vec<usize>, Vec<usize>) = (0..n * m).map(|k| (k, k % m)).unzip();
        for o in [np, tp] {
            for i in node_inputs {
                io.declare_partials(
                    o,
                    i,
                    Sparsity::Coo {
                        rows: by_node.0.clone(),
                        cols: by_node.1.clone(),
                    },
                );
            }
            for i in [r, chord, twist] {
                io.declare_partials(
                    o,
                    i,
                    Sparsity::Coo {
                        rows: by_section.0.clone(),
                        cols: by_section.1.clone(),
                    },
                );
            }
            io.declare_partials(o, tip, Sparsity::Dense);
        }
        self.handles = Some(Handles {
            v,
            omega,
            rho,
            mu,
            asound,
            alpha,
            r,
            chord,
            twist,
            tip,
            point,
            np,
            tp,
        });
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let h = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let m = self.polars.len();
        let blade = BladeGeometry {
            r: &i[h.r],
            chord: &i[h.chord],
            twist: &i[h.twist],
            tip: i[h.tip][0],
        };
        for k in 0..i[h.v].len() {
            let point = self
                .operate(
                    &blade,
                    &Inflow {
                        v: i[h.v][k],
                        omega: i[h.omega][k],
                        rho: i[h.rho][k],
                        mu: i[h.mu][k],
                        asound: i[h.asound][k],
                        alpha: i[h.alpha][k],
                    },
                )
                .map_err(|e| ComputeError::new(format!("node {k}: {e}")))?;
            if let Some(p) = h.point {
                o[p.thrust][k] = point.thrust;
                o[p.torque][k] = point.torque;
                o[p.power][k] = point.coefficients.power;
                o[p.ct][k] = point.coefficients.ct;
                o[p.cq][k] = point.coefficients.cq;
                o[p.cp][k] = point.coefficients.cp;
                o[p.eta][k] = point.coefficients.eta;
                o[p.j][k] = point.coefficients.j;
            }
            for s in 0..m {
                o[h.np][k * m + s] = point.np[s];
                o[h.tp][k * m + s] = point.tp[s];
            }
        }
        Ok(())
    }
}

impl PointOutputs {
    fn all(&self) -> [Output; 8] {
        [
            self.thrust,
            self.torque,
            self.power,
            self.ct,
            self.cq,
            self.cp,
            self.eta,
            self.j,
        ]
    }
}

/// Declares the outputs integrated over the blade, one per node (`propulsion.bem` and the
/// second stage of its linearization declare the same).
fn point_outputs(io: &mut Io) -> PointOutputs {
    let n = io.nodes();
    let mut out = |name: &str, units: Option<&str>, what: &str| {
        io.add_output(
            name,
            VarSpec::vector(n, 0.0).maybe_units(units).describe(what),
        )
    };
    PointOutputs {
        thrust: out("thrust", Some("N"), "thrust of one propeller"),
        torque: out("torque", Some("N*m"), "shaft torque"),
        power: out("P_shaft", Some("W"), "shaft power QΩ"),
        ct: out("CT", None, "thrust coefficient T/(ρn²D⁴)"),
        cq: out("CQ", None, "torque coefficient Q/(ρn²D⁵)"),
        cp: out("CP", None, "power coefficient 2πCQ"),
        eta: out("eta", None, "propulsive efficiency TV/P"),
        j: out("J", None, "advance ratio V/(nD)"),
    }
}

/// A blade: station radii, chords and twists, and the tip radius.
pub(super) struct BladeGeometry<'a, S> {
    pub r: &'a [S],
    pub chord: &'a [S],
    pub twist: &'a [S],
    pub tip: S,
}

/// The flow at one operating point.
pub(super) struct Inflow<S> {
    pub v: S,
    pub omega: S,
    pub rho: S,
    pub mu: S,
    pub asound: S,
    pub alpha: S,
}

/// One operating point's answer.
pub(super) struct PropellerPoint<S> {
    pub thrust: S,
    pub torque: S,
    pub coefficients: solstice_bem::bem::PropellerCoefficients<S>,
    pub np: Vec<S>,
    pub tp: Vec<S>,
}

impl Bem {
    /// The options it was built with.
    pub(super) fn options(&self) -> &BemOptions {
        &self.options
    }

    /// Solves the blade at one operating point.
    pub(super) fn operate<S: Scalar>(
        &self,
        blade: &BladeGeometry<S>,
        flow: &Inflow<S>,
    ) -> Result<PropellerPoint<S>, String> {
        let count = self.options.azimuths.max(1);
        // at α = 0 every azimuth sees the same flow, and the average's first derivative in α is
        // zero by symmetry, as the axial-only model's is
        if count == 1 || flow.alpha.value() == 0.0 {
            return self.operate_at(blade, flow, S::constant(0.0));
        }
        // the in-plane component V sin α, seen by the blade as V sin α cos ψ around the disk,
        // averaged over `count` equally spaced azimuths (CCBlade's treatment of a tilted rotor)
        let m = self.polars.len();
        let mut mean = PropellerPoint {
            thrust: S::constant(0.0),
            torque: S::constant(0.0),
            coefficients: propeller_coefficients(
                S::constant(0.0),
                S::constant(1.0),
                flow.v,
                flow.omega,
                flow.rho,
                &Rotor::propeller(S::constant(self.options.hub_radius), blade.tip, 1),
            ),
            np: vec![S::constant(0.0); m],
            tp: vec![S::constant(0.0); m],
        };
        let weight = 1.0 / count as f64;
        for j in 0..count {
            let psi = 2.0 * std::f64::consts::PI * j as f64 / count as f64;
            let in_plane = flow.v * flow.alpha.sin() * psi.cos();
            let p = self.operate_at(blade, flow, in_plane)?;
            mean.thrust += p.thrust * weight;
            mean.torque += p.torque * weight;
            for k in 0..m {
                mean.np[k] += p.np[k] * weight;
                mean.tp[k] += p.tp[k] * weight;
            }
        }
        let rotor = Rotor::propeller(
            S::constant(self.options.hub_radius),
            blade.tip,
            self.options.blades,
        );
        mean.coefficients = propeller_coefficients(
            mean.thrust,
            mean.torque,
            flow.v,
            flow.omega,
            flow.rho,
            &rotor,
        );
        Ok(mean)
    }

    /// The blade at one operating point with an extra in-plane inflow `in_plane` added to each
    /// section's rotational speed.
    fn operate_at<S: Scalar>(
        &self,
        blade: &BladeGeometry<S>,
        flow: &Inflow<S>,
        in_plane: S,
    ) -> Result<PropellerPoint<S>, String> {
        let m = self.polars.len();
        let rotor = Rotor::propeller(
            S::constant(self.options.hub_radius),
            blade.tip,
            self.options.blades,
        );
        let airfoils: Vec<StationAirfoil> = self.polars.iter().map(|p| StationAirfoil(p)).collect();
        let sections: Vec<Section<S, &StationAirfoil>> = (0..m)
            .map(|k| Section::new(blade.r[k], blade.chord[k], blade.twist[k], &airfoils[k]))
            .collect();
        let (v, omega) = (flow.v, flow.omega);
        let radii: Vec<f64> = std::iter::once(self.options.hub_radius)
            .chain(blade.r.iter().map(|r| r.value()))
            .chain(std::iter::once(blade.tip.value()))
            .collect();
        if let Some(k) = (1..radii.len()).find(|&k| radii[k] < radii[k - 1]) {
            return Err(format!(
                "the stations must run from the hub ({} m) out to the tip ({} m) in order; station {} at {} m comes after {} m",
                self.options.hub_radius,
                blade.tip.value(),
                k - 1,
                radii[k],
                radii[k - 1]
            ));
        }
        if v.value() <= 0.0 || omega.value() <= 0.0 {
            return Err(format!(
                "the propeller needs V > 0 and Ω > 0, found V = {} m/s, Ω = {} rad/s",
                v.value(),
                omega.value()
            ));
        }
        let vx = v * flow.alpha.cos();
        let ops: Vec<OperatingPoint<S>> = sections
            .iter()
            .map(|s| OperatingPoint {
                vx,
                vy: omega * s.r + in_plane,
                rho: flow.rho,
                pitch: S::constant(0.0),
                mu: flow.mu,
                asound: flow.asound,
            })
            .collect();
        let failed = |section: usize, failure: &dyn std::fmt::Debug| {
            format!(
                "V = {} m/s, Ω = {} rad/s: BEM section {section}: {failure:?}",
                v.value(),
                omega.value(),
            )
        };
        // the roots in f64 once per point, whatever scalar this pass carries
        let key: Vec<f64> = [
            v,
            omega,
            flow.rho,
            flow.mu,
            flow.asound,
            flow.alpha,
            blade.tip,
            in_plane,
        ]
        .iter()
        .chain(blade.r)
        .chain(blade.chord)
        .chain(blade.twist)
        .map(|x| x.value())
        .collect();
        let roots = self.roots.get_or_insert(key, || {
            let rotor_re = rotor.map(|x| x.value());
            (0..m)
                .map(|k| {
                    inflow_root(
                        &rotor_re,
                        &sections[k].map(|x| x.value()),
                        &ops[k].map(|x| x.value()),
                    )
                    .map_err(|e| failed(k, &e))
                })
                .collect()
        })?;
        let loads = (0..m)
            .map(|k| {
                solve_at_root(&rotor, &sections[k], &ops[k], roots[k]).map_err(|e| failed(k, &e))
            })
            .collect::<Result<Vec<_>, String>>()?;
        let (thrust, torque) =
            thrust_torque(&rotor, &sections, &loads, Quadrature::TrapezoidHubTip)
                .map_err(|e| format!("{:?}", e.failure))?;
        Ok(PropellerPoint {
            thrust,
            torque,
            coefficients: propeller_coefficients(thrust, torque, v, omega, flow.rho, &rotor),
            np: loads.iter().map(|l| l.np).collect(),
            tp: loads.iter().map(|l| l.tp).collect(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::fd_check;

    /// The APC thin-electric 10×5 (the `apc` fixture) over the advance ratios `js` (the case's
    /// own when `None`), with its inputs and the case's JSON.
    fn apc(js: Option<&[f64]>) -> (Box<dyn Discipline>, Vec<f64>, serde_json::Value) {
        let case: serde_json::Value =
            serde_json::from_str(include_str!("../../../../bem/tests/data/cases.json")).unwrap();
        let apc = case["cases"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["id"] == "apc_thin_electric_10x5_tutorial")
            .unwrap()
            .clone();
        let js: Vec<f64> = match js {
            Some(js) => js.to_vec(),
            None => apc["operating"]["J"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect(),
        };
        let (bem, x) = crate::propulsion::apc::apc_10x5(&js).unwrap();
        let d = bem.into_discipline(js.len()).unwrap();
        (d, x, apc)
    }

    /// CCBlade.jl's propeller tutorial (../shared/reference/bem/cases.json
    /// `apc_thin_electric_10x5_tutorial`): 18 stations, 5400 RPM, J from 0.1 to 0.6. η, CT and
    /// CP to 1e-6 (the case's tolerance), through the component (one node per J).
    #[test]
    fn reproduces_ccblades_apc_propeller_tutorial() {
        let (mut d, x, apc) = apc(None);
        let n = apc["operating"]["J"].as_array().unwrap().len();
        let mut y = vec![0.0; d.io().output_len()];
        d.solve(&x, &mut y).unwrap();
        let out = |k: usize| &y[k * n..(k + 1) * n];
        for (name, got) in [("CT", out(3)), ("CP", out(5)), ("eta", out(6))] {
            let want = apc["expected"][name].as_array().unwrap();
            for (g, w) in got.iter().zip(want) {
                let w = w.as_f64().unwrap();
                assert!((g - w).abs() < 1e-6, "{name}: {g} against {w}");
            }
        }
    }

    /// The same propeller against the UIUC wind-tunnel points (UIUC propeller database vol. 1,
    /// apce_10x5, as cases.json lists them), over the whole measured range J = 0.11 … 0.58: the
    /// efficiency within 7.5 % of every point and 5 % on average. The model over-predicts by
    /// 2–7 % (worst near J = 0.35), as CCBlade's own tutorial plot shows: this component
    /// reproduces CCBlade to 1e-6, so the gap is the BEM model's and the polar's, not the code's.
    #[test]
    fn apc_efficiency_is_within_a_few_percent_of_the_uiuc_tunnel_data() {
        let rows: Vec<Vec<f64>> = {
            let (_, _, apc) = apc(Some(&[0.3]));
            apc["experimental_UIUC"]["rows"]
                .as_array()
                .unwrap()
                .iter()
                .map(|r| {
                    r.as_array()
                        .unwrap()
                        .iter()
                        .map(|v| v.as_f64().unwrap())
                        .collect()
                })
                .collect()
        };
        let js: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        let (mut d, x, _) = apc(Some(&js));
        let n = js.len();
        let mut y = vec![0.0; d.io().output_len()];
        d.solve(&x, &mut y).unwrap();
        println!("    J     η UIUC   η BEM    error");
        let mut total = 0.0;
        for (k, row) in rows.iter().enumerate() {
            let eta = y[6 * n + k];
            let error = (eta - row[3]) / row[3];
            println!(
                "{:6.3}  {:7.3}  {:7.3}  {:+6.1} %",
                row[0],
                row[3],
                eta,
                100.0 * error
            );
            assert!(
                error.abs() < 0.075,
                "J = {}: η {eta} against {}",
                row[0],
                row[3]
            );
            total += error.abs();
        }
        let mean = total / rows.len() as f64;
        assert!(mean < 0.05, "mean error {mean}");
    }

    /// The shipped Eppler 212 polars at the paper's Table 4 blade, one night-orbit point
    /// (30 m/s, 18,288 m): AD partials against central differences, across the design inputs.
    #[test]
    fn partials_match_central_differences_on_the_table_4_blade() {
        let mut d = Bem::discipline(Default::default(), 2).unwrap();
        let o = BemOptions::default();
        let twist: Vec<f64> = [
            66.95, 56.54, 49.08, 42.99, 38.37, 34.54, 31.69, 29.59, 27.26,
        ]
        .iter()
        .map(|v: &f64| v.to_radians())
        .collect();
        let mut x = vec![30.0, 34.0, 110.0, 120.0, 0.1163, 0.1163, 1.42e-5, 1.42e-5];
        x.extend([295.1, 295.1, 0.04, 0.05]);
        x.extend(&o.reference_r);
        x.extend(&o.reference_chord);
        x.extend(&twist);
        x.push(o.reference_tip);
        fd_check(d.as_mut(), &x, 1e-5);
    }

    /// The staged linearization (loads, then the integral) gives the fused model's partials, at
    /// a tilted inflow (azimuth averaging) over three nodes, whether or not the outputs are given.
    #[test]
    fn staged_partials_equal_the_fused_models() {
        let o = BemOptions::default();
        let mut fused = AutoDiff::explicit_on(Bem::new(o.clone()).unwrap(), 3).unwrap();
        let mut staged = Bem::discipline(o.clone(), 3).unwrap();
        let mut x = vec![28.0, 30.0, 33.0, 75.0, 80.0, 90.0];
        for v in [0.1163, 1.42e-5, 295.1] {
            x.extend([v; 3]);
        }
        x.extend([0.03, 0.0, -0.05]);
        x.extend(&o.reference_r);
        x.extend(&o.reference_chord);
        x.extend(TABLE_4_TWIST_DEG.iter().map(|d| d.to_radians()));
        x.push(o.reference_tip);
        let mut y = vec![0.0; fused.io().output_len()];
        fused.solve(&x, &mut y).unwrap();
        let mut a = vec![0.0; fused.pattern().nnz()];
        let mut b = a.clone();
        fused.linearize(&x, &y, &mut a).unwrap();
        staged.linearize(&x, &y, &mut b).unwrap();
        let mut c = a.clone();
        staged.linearize(&x, &[], &mut c).unwrap();
        for k in 0..a.len() {
            let scale = a[k].abs().max(1e-8);
            assert!(
                (a[k] - b[k]).abs() <= 1e-10 * scale,
                "entry {k}: {} against {}",
                b[k],
                a[k]
            );
            assert_eq!(b[k], c[k], "entry {k}: outputs given or computed");
        }
    }
}

#[cfg(test)]
mod bad_input {
    use super::*;

    fn table_4(nodes: usize) -> (Box<dyn Discipline>, Vec<f64>) {
        let d = Bem::discipline(Default::default(), nodes).unwrap();
        let o = BemOptions::default();
        let mut x = vec![30.0; nodes];
        for v in [80.0, 0.1163, 1.42e-5, 295.1, 0.0] {
            x.extend(std::iter::repeat_n(v, nodes));
        }
        x.extend(&o.reference_r);
        x.extend(&o.reference_chord);
        x.extend(TABLE_4_TWIST_DEG.iter().map(|d| d.to_radians()));
        x.push(o.reference_tip);
        (d, x)
    }

    fn error_with(edit: impl Fn(&mut Vec<f64>)) -> String {
        let (mut d, mut x) = table_4(1);
        edit(&mut x);
        let mut y = vec![0.0; d.io().output_len()];
        d.solve(&x, &mut y).unwrap_err().message
    }

    #[test]
    fn zero_or_negative_geometry_and_speed_are_clear_errors() {
        // inputs: V, Ω, ρ, μ, a, α (one node), then r[9], chord[9], twist[9], Rtip
        let e = error_with(|x| x[1] = 0.0);
        assert!(e.contains("Ω > 0"), "{e}");
        let e = error_with(|x| x[1] = -50.0);
        assert!(e.contains("Ω > 0"), "{e}");
        let e = error_with(|x| x[6 + 9 + 3] = 0.0);
        assert!(e.contains("section 3"), "{e}");
        let e = error_with(|x| x[6 + 2] = -0.3);
        assert!(e.contains("station 2 at -0.3 m"), "{e}");
        // hub at or beyond the tip
        let e = error_with(|x| x[6 + 27] = 0.1);
        assert!(e.contains("out to the tip (0.1 m) in order"), "{e}");
    }

    #[test]
    fn a_polar_file_off_a_common_grid_is_a_clear_error() {
        let dir = std::env::temp_dir();
        let write = |name: &str, text: &str| {
            let p = dir.join(format!("{name}-{}.csv", std::process::id()));
            std::fs::write(&p, text).unwrap();
            p.to_string_lossy().to_string()
        };
        let mut rows = String::from("re,alpha_deg,cl,cd\n");
        for re in [1e5, 1e6] {
            for a in [-8.0, -4.0, 0.0, 4.0, 8.0, 12.0, 16.0] {
                rows.push_str(&format!("{re},{a},{},{}\n", 0.1 * a, 0.01 + 1e-4 * a * a));
            }
        }
        // one Reynolds number lacks an angle
        let missing: String = rows
            .lines()
            .filter(|l| *l != "1000000,16,1.6,0.0356")
            .map(|l| format!("{l}\n"))
            .collect();
        let bad = |path: String| {
            Bem::new(BemOptions {
                polar_file: Some(path),
                rotational_correction: false,
                ..Default::default()
            })
            .unwrap_err()
        };
        let e = bad(write("missing-angle", &missing));
        assert!(e.contains("does not share the angle grid"), "{e}");
        // an angle out of order within one Reynolds number
        let shuffled = rows.replacen("100000,-4,", "100000,-9,", 1);
        let e = bad(write("unordered", &shuffled));
        assert!(e.contains("polar for section 0"), "{e}");
        assert!(e.contains("does not share the angle grid"), "{e}");
        let e = bad("/nonexistent/polar.csv".into());
        assert!(e.contains("polar_file `/nonexistent/polar.csv`"), "{e}");
    }
}

#[cfg(test)]
mod tilted_inflow {
    use super::*;
    use crate::testing::fd_check;

    fn model(azimuths: usize) -> Box<dyn Discipline> {
        let bem = Bem::new(BemOptions {
            azimuths,
            ..Default::default()
        })
        .unwrap();
        bem.into_discipline(1).unwrap()
    }

    fn inputs(alpha: f64) -> Vec<f64> {
        let o = BemOptions::default();
        let mut x = vec![30.0, 80.0, 0.1163, 1.42e-5, 295.1, alpha];
        x.extend(&o.reference_r);
        x.extend(&o.reference_chord);
        x.extend(TABLE_4_TWIST_DEG.iter().map(|d| d.to_radians()));
        x.push(o.reference_tip);
        x
    }

    /// At a small tilt the azimuth-averaged thrust stays within 1 % of the axial-only model's
    /// (the in-plane flow's effect is second order in sin α), differs from it, and is smooth:
    /// the partials, α included, match central differences.
    #[test]
    fn the_in_plane_flow_is_averaged_around_the_disk() {
        let (mut axial, mut averaged) = (model(1), model(4));
        let x = inputs(4f64.to_radians());
        let mut ya = vec![0.0; axial.io().output_len()];
        let mut yb = ya.clone();
        axial.solve(&x, &mut ya).unwrap();
        averaged.solve(&x, &mut yb).unwrap();
        let (ta, tb) = (ya[0], yb[0]);
        assert!(
            (ta - tb).abs() < 0.01 * ta.abs() && ta != tb,
            "{ta} against {tb}"
        );
        fd_check(averaged.as_mut(), &x, 1e-5);
        // the in-plane term is even in sin α to second order: α and −α average alike
        let mut yc = ya.clone();
        averaged
            .solve(&inputs(-4f64.to_radians()), &mut yc)
            .unwrap();
        assert!(
            (yc[0] - tb).abs() < 1e-9 * tb.abs(),
            "{} against {tb}",
            yc[0]
        );
    }
}
