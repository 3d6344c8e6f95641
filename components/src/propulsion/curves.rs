//! The propeller's "condensed physics" (the seed paper's §III.A): its thrust and power
//! coefficients tabulated against the advance ratio J once per design, and splined, so that a
//! trajectory reads `T = N·CT(J)·ρn²D⁴` and `P = N·CP(J)·ρn³D⁵` without a BEM solve per node.
//!
//! - `propulsion.performance_table` runs the BEM (`propulsion.bem`'s blade) at every J of a grid,
//!   at a reference rotation rate and air, and outputs the tables.
//! - `propulsion.propeller_curves` reads the tables and interpolates them at each node's J with
//!   a cubic Hermite spline. Its node slopes are three-point differences of the tabulated
//!   values, so the spline has continuous first derivatives in J and is smooth in the table
//!   values too, and derivatives flow to both. (An Akima spline's slopes are not smooth in the
//!   values, which matters when an optimizer moves the design behind the table.)
//!
//! A J outside the grid is, by default, an error naming the node, the J and the grid. With
//! `outside: linear` the spline goes on as the straight line of its end slope (continuous in
//! value and slope, as CasADi's linear interpolants extrapolate). An optimizer needs that: an
//! interior-point method's trial points may leave the table while its iterates do not. A path's
//! `torque ≥ 0` constraint keeps its optima inside the table, since CP crosses zero at a J well
//! inside the default grid's end (about 1.25 for the Table 4 blade, against 1.6).

use super::bem::{BladeGeometry, Inflow};
use super::{Bem, BemOptions};
use crate::options::require_positive;
use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::memo::Memo;
use solstice_engine::prelude::*;
use std::sync::Arc;

fn default_grid() -> Vec<f64> {
    (0..=28).map(|k| 0.2 + 0.05 * k as f64).collect()
}

fn check_grid(grid: &[f64]) -> Result<(), String> {
    let increasing = grid.windows(2).all(|w| w[1] > w[0]);
    if grid.len() < 3 || !increasing || grid.iter().any(|v| !v.is_finite()) || grid[0] <= 0.0 {
        return Err(format!(
            "`j_grid` needs 3 or more increasing advance ratios above 0, found {grid:?}"
        ));
    }
    Ok(())
}

/// Slope at each node from three-point differences (one-sided at the ends).
fn node_slopes<S: Scalar>(x: &[f64], y: &[S]) -> Vec<S> {
    let n = x.len();
    (0..n)
        .map(|i| {
            let (a, b) = match i {
                0 => (0, 1),
                _ if i == n - 1 => (n - 2, n - 1),
                _ => (i - 1, i + 1),
            };
            if i == 0 || i == n - 1 {
                (y[b] - y[a]) / (x[b] - x[a])
            } else {
                // the derivative of the parabola through the three points
                let (h0, h1) = (x[i] - x[a], x[b] - x[i]);
                (y[i] - y[a]) * (h1 / (h0 * (h0 + h1))) + (y[b] - y[i]) * (h0 / (h1 * (h0 + h1)))
            }
        })
        .collect()
}

/// The cubic Hermite interpolant of `(x, y)` at `t`. Outside the grid it is `None`, or with
/// `linear` the line through the end point with the end slope.
fn hermite<S: Scalar>(x: &[f64], y: &[S], slopes: &[S], t: S, linear: bool) -> Option<S> {
    let v = t.value();
    let last = x.len() - 1;
    if !(v >= x[0] && v <= x[last]) {
        if !linear || !v.is_finite() {
            return None;
        }
        let end = if v < x[0] { 0 } else { last };
        return Some(y[end] + slopes[end] * (t - x[end]));
    }
    let i = x
        .partition_point(|&k| k <= v)
        .saturating_sub(1)
        .min(x.len() - 2);
    let h = x[i + 1] - x[i];
    let s = (t - x[i]) / h;
    let (s2, s3) = (s * s, s * s * s);
    let h00 = s3 * 2.0 - s2 * 3.0 + 1.0;
    let h10 = s3 - s2 * 2.0 + s;
    let h01 = s3 * -2.0 + s2 * 3.0;
    let h11 = s3 - s2;
    Some(h00 * y[i] + h10 * slopes[i] * h + h01 * y[i + 1] + h11 * slopes[i + 1] * h)
}

/// Options of `propulsion.performance_table`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PerformanceTableOptions {
    /// Advance ratios to tabulate.
    pub j_grid: Vec<f64>,
    /// The blade's BEM options (sections, polars, corrections).
    pub propeller: BemOptions,
}

impl Default for PerformanceTableOptions {
    fn default() -> Self {
        Self {
            j_grid: default_grid(),
            propeller: BemOptions::default(),
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct TableHandles {
    r: Input,
    chord: Input,
    twist: Input,
    tip: Input,
    omega: Input,
    rho: Input,
    mu: Input,
    asound: Input,
    ct: Output,
    cp: Output,
    eta: Output,
    grid: Output,
}

/// CT(J), CP(J) and η(J) of a propeller design.
#[derive(Clone, Debug)]
pub struct PerformanceTable {
    grid: Vec<f64>,
    bem: Bem,
    handles: Option<TableHandles>,
}

impl PerformanceTable {
    /// The table with these options.
    pub fn new(options: PerformanceTableOptions) -> Result<Self, String> {
        check_grid(&options.j_grid)?;
        Ok(Self {
            grid: options.j_grid,
            bem: Bem::new(options.propeller)?,
            handles: None,
        })
    }

    /// The tables `(CT, CP)` of the default (Table 4) blade at 18,288 m and 80 rad/s, kept per
    /// grid: every receding horizon builds its `propeller_curves` anew, and these are only their
    /// inputs' defaults, a BEM sweep each time for the same numbers.
    fn table_4(grid: &[f64]) -> Result<(Vec<f64>, Vec<f64>), String> {
        type Tables = Arc<(Vec<f64>, Vec<f64>)>;
        static KEPT: Memo<Vec<u64>, Tables> = Memo::new(16);
        let key: Vec<u64> = grid.iter().map(|j| j.to_bits()).collect();
        let tables =
            KEPT.get_or_try_insert_with(key, |_| Self::sweep_table_4(grid).map(Arc::new))?;
        Ok((tables.0.clone(), tables.1.clone()))
    }

    /// The BEM sweep behind [`PerformanceTable::table_4`].
    fn sweep_table_4(grid: &[f64]) -> Result<(Vec<f64>, Vec<f64>), String> {
        let bem = Bem::new(BemOptions::default())?;
        let o = BemOptions::default();
        let twist: Vec<f64> = super::bem::TABLE_4_TWIST_DEG
            .iter()
            .map(|d| d.to_radians())
            .collect();
        let blade = BladeGeometry {
            r: &o.reference_r,
            chord: &o.reference_chord,
            twist: &twist,
            tip: o.reference_tip,
        };
        let mut ct = Vec::new();
        let mut cp = Vec::new();
        for &j in grid {
            let omega = 80.0;
            let v = j * omega / std::f64::consts::PI * o.reference_tip;
            let p = bem.operate(
                &blade,
                &Inflow {
                    v,
                    omega,
                    rho: 0.116_276,
                    mu: 1.4216e-5,
                    asound: 295.07,
                    alpha: 0.0,
                },
            )?;
            ct.push(p.coefficients.ct);
            cp.push(p.coefficients.cp);
        }
        Ok((ct, cp))
    }
}

impl ExplicitComponent for PerformanceTable {
    fn setup(&mut self, io: &mut Io) {
        let g = self.grid.len();
        // the defaults are the blade the BEM's options describe (its reference geometry)
        let o = self.bem.options();
        let m = o.reference_r.len();
        let twist: Vec<f64> = (0..m)
            .map(|k| super::bem::TABLE_4_TWIST_DEG[k.min(8)].to_radians())
            .collect();
        let station = |io: &mut Io, name: &str, v: &[f64], units: &str, what: &str| {
            io.add_input(name, VarSpec::values(v).units(units).describe(what))
        };
        let r = station(io, "r", &o.reference_r, "m", "station radii");
        let chord = station(io, "chord", &o.reference_chord, "m", "chords");
        let twist = station(io, "twist", &twist, "rad", "twist angles");
        let scalar = |io: &mut Io, name: &str, v: f64, units: &str, what: &str| {
            io.add_input(name, VarSpec::scalar(v).units(units).describe(what))
        };
        let tip = scalar(io, "Rtip", o.reference_tip, "m", "tip radius");
        let omega = scalar(
            io,
            "omega_ref",
            80.0,
            "rad/s",
            "rotation rate of the tabulation",
        );
        let rho = scalar(
            io,
            "density_ref",
            0.116_276,
            "kg/m**3",
            "air density of the tabulation",
        );
        let mu = scalar(
            io,
            "viscosity_ref",
            1.4216e-5,
            "Pa*s",
            "viscosity of the tabulation",
        );
        let asound = scalar(
            io,
            "speed_of_sound_ref",
            295.07,
            "m/s",
            "speed of sound of the tabulation",
        );
        let table = |io: &mut Io, name: &str, what: &str| {
            io.add_output(name, VarSpec::vector(g, 0.0).describe(what))
        };
        let ct = table(io, "CT_table", "thrust coefficient at each J of the grid");
        let cp = table(io, "CP_table", "power coefficient at each J of the grid");
        let eta = table(io, "eta_table", "efficiency at each J of the grid");
        // the grid itself, so that a report can draw the tables against it (no partials: it
        // is the option's)
        let grid = table(io, "J_table", "advance ratios of the grid");
        for out in [ct, cp, eta] {
            for i in [r, chord, twist, tip, omega, rho, mu, asound] {
                io.declare_partials(out, i, Sparsity::Dense);
            }
        }
        self.handles = Some(TableHandles {
            r,
            chord,
            twist,
            tip,
            omega,
            rho,
            mu,
            asound,
            ct,
            cp,
            eta,
            grid,
        });
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let h = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let blade = BladeGeometry {
            r: &i[h.r],
            chord: &i[h.chord],
            twist: &i[h.twist],
            tip: i[h.tip][0],
        };
        let omega = i[h.omega][0];
        for (k, &j) in self.grid.iter().enumerate() {
            // V = J n D with n = Ω/2π and D = 2 Rtip
            let v = omega * blade.tip * (j / std::f64::consts::PI);
            let p = self
                .bem
                .operate(
                    &blade,
                    &Inflow {
                        v,
                        omega,
                        rho: i[h.rho][0],
                        mu: i[h.mu][0],
                        asound: i[h.asound][0],
                        alpha: S::constant(0.0),
                    },
                )
                .map_err(|e| ComputeError::new(format!("J = {j}: {e}")))?;
            o[h.ct][k] = p.coefficients.ct;
            o[h.cp][k] = p.coefficients.cp;
            o[h.eta][k] = p.coefficients.eta;
            o[h.grid][k] = S::constant(j);
        }
        Ok(())
    }
}

/// What `propulsion.propeller_curves` does at a J outside its table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum OutsideTable {
    /// An error naming the node, its J and the table's range.
    #[default]
    Error,
    /// The straight line of the end slope, continuous in value and slope.
    Linear,
}

/// Options of `propulsion.propeller_curves`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PropellerCurvesOptions {
    /// Advance ratios the tables are given at.
    pub j_grid: Vec<f64>,
    /// Number of propellers (thrust and power are the total).
    pub propellers: usize,
    /// A J outside the table: an error, or the linear extension of the spline.
    pub outside: OutsideTable,
}

impl Default for PropellerCurvesOptions {
    fn default() -> Self {
        Self {
            j_grid: default_grid(),
            propellers: 4,
            outside: OutsideTable::Error,
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct CurveHandles {
    ct_table: Input,
    cp_table: Input,
    v: Input,
    omega: Input,
    rho: Input,
    tip: Input,
    j: Output,
    ct: Output,
    cp: Output,
    thrust: Output,
    power: Output,
    torque: Output,
}

/// Thrust and shaft power of the propellers from their tabulated curves.
#[derive(Clone, Debug)]
pub struct PropellerCurves {
    options: PropellerCurvesOptions,
    defaults: (Vec<f64>, Vec<f64>),
    handles: Option<CurveHandles>,
}

impl PropellerCurves {
    /// The curves with these options; the tables default to the paper's Table 4 blade at
    /// 18,288 m and 80 rad/s.
    pub fn new(options: PropellerCurvesOptions) -> Result<Self, String> {
        check_grid(&options.j_grid)?;
        require_positive(&[("propellers", options.propellers as f64)])?;
        let defaults = PerformanceTable::table_4(&options.j_grid)?;
        Ok(Self {
            options,
            defaults,
            handles: None,
        })
    }
}

impl ExplicitComponent for PropellerCurves {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let ct_table = io.add_input(
            "CT_table",
            VarSpec::values(&self.defaults.0).describe("CT at each J of the grid"),
        );
        let cp_table = io.add_input(
            "CP_table",
            VarSpec::values(&self.defaults.1).describe("CP at each J of the grid"),
        );
        let node = |io: &mut Io, name: &str, fill: f64, units: &str, what: &str| {
            io.add_input(name, VarSpec::vector(n, fill).units(units).describe(what))
        };
        let v = node(io, "V", 30.0, "m/s", "flight speed");
        let omega = node(io, "omega", 80.0, "rad/s", "rotation rate");
        let rho = node(io, "density", 0.116, "kg/m**3", "air density");
        let tip = io.add_input(
            "Rtip",
            VarSpec::scalar(0.9555).units("m").describe("tip radius"),
        );
        let out = |io: &mut Io, name: &str, units: Option<&str>, what: &str| {
            io.add_output(
                name,
                VarSpec::vector(n, 0.0).maybe_units(units).describe(what),
            )
        };
        let j = out(io, "J", None, "advance ratio V/(nD)");
        let ct = out(io, "CT", None, "thrust coefficient");
        let cp = out(io, "CP", None, "power coefficient");
        let thrust = out(io, "thrust", Some("N"), "thrust of all the propellers");
        let power = out(
            io,
            "P_shaft",
            Some("W"),
            "shaft power of all the propellers",
        );
        let torque = out(io, "torque", Some("N*m"), "torque of one propeller");
        for o in [j, ct, cp, thrust, power, torque] {
            for i in [v, omega] {
                io.declare_partials(o, i, Sparsity::Diagonal);
            }
            io.declare_partials(o, tip, Sparsity::Dense);
        }
        for o in [ct, cp, thrust, power, torque] {
            io.declare_partials(o, ct_table, Sparsity::Dense);
            io.declare_partials(o, cp_table, Sparsity::Dense);
        }
        for o in [thrust, power, torque] {
            io.declare_partials(o, rho, Sparsity::Diagonal);
        }
        self.handles = Some(CurveHandles {
            ct_table,
            cp_table,
            v,
            omega,
            rho,
            tip,
            j,
            ct,
            cp,
            thrust,
            power,
            torque,
        });
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let h = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let grid = &self.options.j_grid;
        let (ct_t, cp_t) = (&i[h.ct_table], &i[h.cp_table]);
        let (ct_s, cp_s) = (node_slopes(grid, ct_t), node_slopes(grid, cp_t));
        let d = i[h.tip][0] * 2.0;
        let count = self.options.propellers as f64;
        let linear = self.options.outside == OutsideTable::Linear;
        for k in 0..i[h.v].len() {
            let (v, omega, rho) = (i[h.v][k], i[h.omega][k], i[h.rho][k]);
            if omega.value() <= 0.0 {
                return Err(ComputeError::new(format!(
                    "node {k}: the propeller needs Ω > 0, found {} rad/s",
                    omega.value()
                )));
            }
            let n = omega / (2.0 * std::f64::consts::PI);
            let j = v / (n * d);
            let outside = || {
                ComputeError::new(format!(
                    "node {k}: J = {:.4} (V = {} m/s, Ω = {} rad/s) is outside the propeller's table, J ∈ [{}, {}]",
                    j.value(),
                    v.value(),
                    omega.value(),
                    grid[0],
                    grid[grid.len() - 1]
                ))
            };
            let ct = hermite(grid, ct_t, &ct_s, j, linear).ok_or_else(outside)?;
            let cp = hermite(grid, cp_t, &cp_s, j, linear).ok_or_else(outside)?;
            let q = rho * n * n;
            let thrust_one = ct * q * d.powi(4);
            let power_one = cp * q * n * d.powi(5);
            o[h.j][k] = j;
            o[h.ct][k] = ct;
            o[h.cp][k] = cp;
            o[h.thrust][k] = thrust_one * count;
            o[h.power][k] = power_one * count;
            o[h.torque][k] = power_one / omega;
        }
        Ok(())
    }

    /// Each run rebuilds both tables' slopes and searches each node's J interval, whatever
    /// the seeds: one wide pass does that once (a cold `path_horizon.yaml` Hessian of this
    /// component: 167 → 90 µs, medians over its 108 calls; every other SRHALE component was
    /// as fast or faster on the hyper-dual passes).
    fn hessian_in_one_pass(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{fd_check, fd_hessian_check};

    /// The spline through the tabulated curve reproduces the BEM between the grid points: the
    /// Table 4 blade at J = 1.225 (between nodes) against a direct BEM solve, to 0.5 % in CT
    /// and CP, and exactly at a node.
    #[test]
    fn the_curves_follow_the_bem_between_grid_points() {
        let grid = default_grid();
        let mut curves =
            AutoDiff::explicit(PropellerCurves::new(Default::default()).unwrap()).unwrap();
        let (ct_t, cp_t) = PerformanceTable::table_4(&grid).unwrap();
        for (jv, tol) in [(1.2, 1e-12), (1.225, 5e-3), (0.825, 5e-3)] {
            let (ct_b, cp_b) = PerformanceTable::table_4(&[jv]).unwrap();
            let omega: f64 = 80.0;
            let v = jv * omega / std::f64::consts::PI * 0.9555;
            let mut x = ct_t.clone();
            x.extend(&cp_t);
            x.extend([v, omega, 0.116_276, 0.9555]);
            let mut y = vec![0.0; 6];
            curves.solve(&x, &mut y).unwrap();
            assert!((y[0] - jv).abs() < 1e-12);
            assert!(
                (y[1] - ct_b[0]).abs() <= tol * ct_b[0].abs(),
                "CT {} vs {}",
                y[1],
                ct_b[0]
            );
            assert!(
                (y[2] - cp_b[0]).abs() <= tol * cp_b[0].abs(),
                "CP {} vs {}",
                y[2],
                cp_b[0]
            );
        }
    }

    #[test]
    fn partials_match_central_differences() {
        let grid = default_grid();
        let (ct_t, cp_t) = PerformanceTable::table_4(&grid).unwrap();
        let mut curves =
            AutoDiff::explicit_on(PropellerCurves::new(Default::default()).unwrap(), 2).unwrap();
        let mut x = ct_t;
        x.extend(&cp_t);
        x.extend([29.0, 33.0, 80.0, 85.0, 0.116, 0.11, 0.9555]);
        fd_check(&mut curves, &x, 1e-6);
        // second derivatives over the moving inputs, as in a phase whose tables are held: one
        // vector pass (`hessian_in_one_pass`) over their 4 colours
        let held = 2 * grid.len();
        let moving: Vec<bool> = (0..x.len()).map(|c| c >= held).collect();
        curves.restrict_second_order(&moving, &[]);
        assert!(curves.second_order_passes() <= 36);
        let w: Vec<f64> = (0..12).map(|k| 0.3 + 0.1 * k as f64).collect();
        fd_hessian_check(&mut curves, &x, &w, 1e-5);
        let mut table = AutoDiff::explicit(
            PerformanceTable::new(PerformanceTableOptions {
                j_grid: vec![0.6, 1.0, 1.3],
                ..Default::default()
            })
            .unwrap(),
        )
        .unwrap();
        let o = BemOptions::default();
        let mut x: Vec<f64> = o.reference_r.clone();
        x.extend(&o.reference_chord);
        x.extend(
            super::super::bem::TABLE_4_TWIST_DEG
                .iter()
                .map(|d| d.to_radians()),
        );
        x.extend([o.reference_tip, 80.0, 0.116_276, 1.4216e-5, 295.07]);
        fd_check(&mut table, &x, 1e-5);
    }

    #[test]
    fn a_j_outside_the_table_is_an_error_or_the_straight_end_line() {
        let mut curves =
            AutoDiff::explicit(PropellerCurves::new(Default::default()).unwrap()).unwrap();
        let (ct_t, cp_t) = PerformanceTable::table_4(&default_grid()).unwrap();
        let mut x = ct_t;
        x.extend(&cp_t);
        x.extend([90.0, 80.0, 0.116, 0.9555]);
        let mut y = vec![0.0; 6];
        let e = curves.solve(&x, &mut y).unwrap_err();
        assert!(
            e.message.contains("outside the propeller's table"),
            "{}",
            e.message
        );
        // extended linearly instead, the curve goes on along its end slope, and the partials
        // agree with differences out there too
        let options = PropellerCurvesOptions {
            outside: OutsideTable::Linear,
            ..Default::default()
        };
        let grid = default_grid();
        let last = grid.len() - 1;
        let mut linear =
            AutoDiff::explicit(PropellerCurves::new(options.clone()).unwrap()).unwrap();
        linear.solve(&x, &mut y).unwrap();
        let end_slope = node_slopes(&grid, &x[..grid.len()])[last];
        let expected = x[last] + end_slope * (y[0] - grid[last]);
        assert!(y[0] > 2.0 && (y[1] - expected).abs() < 1e-12, "{y:?}");
        let mut linear = AutoDiff::explicit_on(PropellerCurves::new(options).unwrap(), 2).unwrap();
        let mut x2 = x[..2 * grid.len()].to_vec();
        // one node below the table, one above
        x2.extend([5.0, 90.0, 200.0, 80.0, 0.116, 0.11, 0.9555]);
        fd_check(&mut linear, &x2, 1e-6);
        assert!(PropellerCurves::new(PropellerCurvesOptions {
            j_grid: vec![1.0, 0.5, 2.0],
            ..Default::default()
        })
        .is_err());
    }
}
