//! `propulsion.blade_structure`: the seed paper's propeller structure (Gates et al. 2019, §II.B.4;
//! ../shared/PAPER_MODELS.md, "Blade structure"). The blade is solid carbon prepreg, so every
//! section is the airfoil's shape scaled by its chord.
//!
//! - Flap-wise bending moment at each station from the normal loads outboard of it,
//!   `M(rᵢ) = ∫ᵣᵢ^R N′(r) (r − rᵢ) dr`. The loads are linear between stations and fall to zero
//!   at the tip, as CCBlade integrates them; on each interval the integral is exact.
//! - Bending stress `σ = M·y_max/I`, with `y_max = k_y c` and `I = k_I c⁴`. The ratio
//!   `|σ|/(σ_u/SF)` against unidirectional carbon's 1.5e9 Pa with a safety factor of 10 is the
//!   constraint an optimizer keeps ≤ 1 (its magnitude, so reversed thrust is limited too).
//! - Mass `B·ρ·k_A ∫ c² dr` over the stations (trapezoidal), with `A = k_A c²`.
//!
//! The section constants default to Eppler 212's, computed from its UIUC coordinates (the test
//! recomputes them from the shipped file): `k_A = 0.067823`, `k_I = 4.5644e-5` (about the
//! centroidal chord-wise axis), `k_y = 0.055497` (the farther surface from the centroid).
//! The operating points are the nodes; loads are one row of stations per node.

use crate::options::require_positive;
use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `propulsion.blade_structure`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct BladeStructureOptions {
    /// Number of blade stations.
    pub sections: usize,
    /// Number of blades.
    pub blades: usize,
    /// Material density, kg/m³ (carbon fibre prepreg).
    pub density: f64,
    /// Failure stress of the material, Pa (unidirectional carbon fibre).
    pub failure_stress: f64,
    /// Safety factor on the failure stress.
    pub safety_factor: f64,
    /// Section area over chord², `k_A`.
    pub area_coefficient: f64,
    /// Flap-wise second moment of area over chord⁴, `k_I`.
    pub inertia_coefficient: f64,
    /// Distance of the farthest surface from the centroid over chord, `k_y`.
    pub extreme_fiber: f64,
}

impl Default for BladeStructureOptions {
    fn default() -> Self {
        Self {
            sections: 9,
            blades: 2,
            density: 1440.0,
            failure_stress: 1.5e9,
            safety_factor: 10.0,
            area_coefficient: 0.067_823,
            inertia_coefficient: 4.5644e-5,
            extreme_fiber: 0.055_497,
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct Handles {
    r: Input,
    tip: Input,
    chord: Input,
    loads: Input,
    moment: Output,
    stress: Output,
    ratio: Output,
    mass: Output,
}

/// The blade's bending and mass.
#[derive(Clone, Debug)]
pub struct BladeStructure {
    options: BladeStructureOptions,
    handles: Option<Handles>,
}

impl BladeStructure {
    /// The structure with these options.
    pub fn new(options: BladeStructureOptions) -> Result<Self, String> {
        require_positive(&[
            ("density", options.density),
            ("failure_stress", options.failure_stress),
            ("safety_factor", options.safety_factor),
            ("area_coefficient", options.area_coefficient),
            ("inertia_coefficient", options.inertia_coefficient),
            ("extreme_fiber", options.extreme_fiber),
        ])?;
        if options.sections < 2 || options.blades == 0 {
            return Err(format!(
                "need at least 2 sections and 1 blade, found {} and {}",
                options.sections, options.blades
            ));
        }
        Ok(Self {
            options,
            handles: None,
        })
    }
}

impl ExplicitComponent for BladeStructure {
    fn setup(&mut self, io: &mut Io) {
        let (n, m) = (io.nodes(), self.options.sections);
        let r = io.add_input(
            "r",
            VarSpec::vector(m, 0.5)
                .units("m")
                .describe("station radii, hub to tip"),
        );
        let tip = io.add_input(
            "Rtip",
            VarSpec::scalar(1.0).units("m").describe("tip radius"),
        );
        let chord = io.add_input(
            "chord",
            VarSpec::vector(m, 0.2)
                .units("m")
                .describe("chord at each station"),
        );
        let loads = io.add_input(
            "Np",
            VarSpec::matrix(n, m, 0.0)
                .units("N/m")
                .describe("normal (thrust-wise) load per unit length, one row per node"),
        );
        let per_station = |io: &mut Io, name: &str, units: Option<&str>, what: &str| {
            io.add_output(
                name,
                VarSpec::matrix(n, m, 0.0).maybe_units(units).describe(what),
            )
        };
        let moment = per_station(
            io,
            "bending_moment",
            Some("N*m"),
            "flap-wise bending moment",
        );
        let stress = per_station(io, "bending_stress", Some("Pa"), "flap-wise bending stress");
        let ratio = per_station(
            io,
            "stress_ratio",
            None,
            "bending stress over the allowed stress (failure over safety factor)",
        );
        let mass = io.add_output(
            "blades_mass",
            VarSpec::scalar(0.0)
                .units("kg")
                .describe("mass of all the blades"),
        );
        // a station's moment reads the stations outboard of it, on its own node's row
        let (mut rows, mut cols) = (Vec::new(), Vec::new());
        for k in 0..n {
            for i in 0..m {
                for j in i..m {
                    rows.push(k * m + i);
                    cols.push(k * m + j);
                }
            }
        }
        for o in [moment, stress, ratio] {
            io.declare_partials(o, r, Sparsity::Dense);
            io.declare_partials(o, tip, Sparsity::Dense);
            io.declare_partials(
                o,
                loads,
                Sparsity::Coo {
                    rows: rows.clone(),
                    cols: cols.clone(),
                },
            );
        }
        for o in [stress, ratio] {
            let (rows, cols): (Vec<usize>, Vec<usize>) = (0..n * m).map(|k| (k, k % m)).unzip();
            io.declare_partials(o, chord, Sparsity::Coo { rows, cols });
        }
        io.declare_partials(mass, r, Sparsity::Dense);
        io.declare_partials(mass, chord, Sparsity::Dense);
        self.handles = Some(Handles {
            r,
            tip,
            chord,
            loads,
            moment,
            stress,
            ratio,
            mass,
        });
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let h = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let opt = &self.options;
        let m = opt.sections;
        let (r, chord, tip) = (&i[h.r], &i[h.chord], i[h.tip][0]);
        for j in 0..m {
            let outer = if j + 1 < m { r[j + 1] } else { tip };
            if !(r[j].value() > 0.0 && outer.value() > r[j].value() && chord[j].value() > 0.0) {
                return Err(ComputeError::new(format!(
                    "station {j}: need 0 < r increasing to the tip and a positive chord, \
                     found r = {}, next = {}, chord = {}",
                    r[j].value(),
                    outer.value(),
                    chord[j].value()
                )));
            }
        }
        let allowed = opt.failure_stress / opt.safety_factor;
        let nodes = i[h.loads].len() / m;
        for k in 0..nodes {
            let np = &i[h.loads][k * m..(k + 1) * m];
            for s in 0..m {
                // ∫ N′(r)(r − r_s) dr over each interval outboard of s, N′ linear, 0 at the tip
                let mut total = S::constant(0.0);
                for j in s..m {
                    let (a, b) = (r[j], if j + 1 < m { r[j + 1] } else { tip });
                    let (fa, fb) = (
                        np[j],
                        if j + 1 < m {
                            np[j + 1]
                        } else {
                            S::constant(0.0)
                        },
                    );
                    let (da, db) = (a - r[s], b - r[s]);
                    let len = b - a;
                    // exact for a linear load times the linear arm: len/6·(2fa·da + fa·db + fb·da + 2fb·db)
                    total += len / 6.0 * (fa * da * 2.0 + fa * db + fb * da + fb * db * 2.0);
                }
                let c = chord[s];
                let sigma = total * c * opt.extreme_fiber / (c.powi(4) * opt.inertia_coefficient);
                o[h.moment][k * m + s] = total;
                o[h.stress][k * m + s] = sigma;
                // either face may be the one in tension: reversed thrust bends the blade back
                o[h.ratio][k * m + s] = sigma.abs() / allowed;
            }
        }
        let mut area_integral = S::constant(0.0);
        for j in 0..m - 1 {
            area_integral += (r[j + 1] - r[j]) * (chord[j].powi(2) + chord[j + 1].powi(2)) * 0.5;
        }
        o[h.mass][0] = area_integral * (opt.density * opt.area_coefficient * opt.blades as f64);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::fd_check;

    fn model(sections: usize, nodes: usize) -> Box<dyn Discipline> {
        let s = BladeStructure::new(BladeStructureOptions {
            sections,
            ..Default::default()
        })
        .unwrap();
        Box::new(AutoDiff::explicit_on(s, nodes).unwrap())
    }

    /// The section constants from Eppler 212's coordinates (UIUC airfoil database, Selig format,
    /// as shipped in aerosandbox 4.2.10): the polygon's area, centroid and centroidal second
    /// moment by the shoelace formulas, to the digits of the defaults.
    #[test]
    fn section_constants_are_eppler_212s() {
        let text = include_str!("../../data/reference/e212_uiuc_selig.dat");
        let pts: Vec<(f64, f64)> = text
            .lines()
            .skip(1)
            .filter_map(|l| {
                let mut it = l.split_whitespace().map(|v| v.parse::<f64>());
                Some((it.next()?.ok()?, it.next()?.ok()?))
            })
            .collect();
        let n = pts.len();
        let (mut a, mut cy, mut ixx) = (0.0, 0.0, 0.0);
        for k in 0..n {
            let ((x0, y0), (x1, y1)) = (pts[k], pts[(k + 1) % n]);
            let cross = x0 * y1 - x1 * y0;
            a += cross / 2.0;
            cy += (y0 + y1) * cross;
            ixx += (y0 * y0 + y0 * y1 + y1 * y1) * cross / 12.0;
        }
        cy /= 6.0 * a;
        let i_c = ixx - a * cy * cy;
        let y_max = pts.iter().map(|p| (p.1 - cy).abs()).fold(0.0, f64::max);
        let d = BladeStructureOptions::default();
        assert!((a - d.area_coefficient).abs() < 1e-6, "{a}");
        assert!((i_c - d.inertia_coefficient).abs() < 1e-9, "{i_c}");
        assert!((y_max - d.extreme_fiber).abs() < 1e-6, "{y_max}");
    }

    /// Statics of a cantilever, in closed form: a load of w over [0.2, 0.6] and a triangle from
    /// w to 0 over [0.6, 1.0] give M(0.6) = w·0.4²/6 (the triangle's resultant w·0.2 at 0.4/3)
    /// and M(0.2) = w·0.4²/2 + w·0.2·(0.4 + 0.4/3).
    #[test]
    fn moments_match_beam_theory() {
        let mut d = model(2, 1);
        // stations 0.2 and 0.6, tip 1.0, load 100 N/m at both stations, 0 at the tip
        let x = [0.2, 0.6, 1.0, 0.1, 0.1, 100.0, 100.0];
        let mut y = vec![0.0; 7];
        d.solve(&x, &mut y).unwrap();
        // M(0.6): triangle from 100 to 0 over [0.6, 1.0]: ∫ 100(1 − t/0.4)(t) dt, t ∈ [0, 0.4]
        let m1 = 100.0 * (0.4f64.powi(2) / 2.0 - 0.4f64.powi(3) / (3.0 * 0.4));
        // M(0.2): uniform 100 over [0.2, 0.6] plus the triangle, arms from 0.2
        let m0 = 100.0 * 0.4f64.powi(2) / 2.0 + 100.0 * 0.4 / 2.0 * (0.4 + 0.4 / 3.0);
        assert!((y[1] - m1).abs() < 1e-12, "{} vs {m1}", y[1]);
        assert!((y[0] - m0).abs() < 1e-12, "{} vs {m0}", y[0]);
        // σ = M·k_y·c / (k_I·c⁴), ratio against 1.5e8 Pa
        let o = BladeStructureOptions::default();
        let sigma = m0 * o.extreme_fiber * 0.1 / (o.inertia_coefficient * 1e-4);
        assert!((y[2] - sigma).abs() < 1e-6 * sigma);
        assert!((y[4] - sigma / 1.5e8).abs() < 1e-12 * sigma);
        // two blades of constant section 0.1 m over 0.4 m
        let mass = 2.0 * 1440.0 * o.area_coefficient * 0.01 * 0.4;
        assert!((y[6] - mass).abs() < 1e-12, "{}", y[6]);
    }

    #[test]
    fn partials_match_central_differences() {
        let mut d = model(3, 2);
        let x = [
            0.2, 0.5, 0.8, 1.0, // r, tip
            0.12, 0.25, 0.09, // chord
            150.0, 300.0, 220.0, 90.0, 180.0, 140.0, // loads, two nodes
        ];
        fd_check(d.as_mut(), &x, 1e-6);
    }

    #[test]
    fn stations_out_of_order_are_a_clear_error() {
        let mut d = model(2, 1);
        let mut y = vec![0.0; 7];
        let e = d
            .solve(&[0.6, 0.2, 1.0, 0.1, 0.1, 100.0, 100.0], &mut y)
            .unwrap_err();
        assert!(e.message.contains("station 0"), "{}", e.message);
    }
}
