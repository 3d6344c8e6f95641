//! `mission.vt_bins`: a trajectory's (speed, thrust) pairs binned into a grid, each bin weighted
//! by its share of the flight time (../shared/PAPER_MODELS.md, sub-problem 2: a 10 × 10 grid,
//! bins under 0.35 % of the day dropped, about 20 left). These are the operating points a
//! multipoint propeller design is optimized for.
//!
//! The grid spans the samples' own range in each direction, in equal cells. A node's weight is
//! its share of the time, half the interval to each neighbour (trapezoid weights), so unequal
//! collocation nodes count by the time they stand for. A bin's operating point is the
//! weight-averaged speed and thrust of its samples, which represents them better than the cell's
//! centre. The kept bins fill the first `slots` outputs, heaviest first; their weights are
//! renormalized to sum to one. Unused slots hold the heaviest point's speed at zero thrust and
//! zero weight: an operating point the design's disciplines can meet (the propeller near its
//! zero-thrust advance ratio), counted for nothing. Zero thrust, not a copy of the heaviest
//! point, because copies would repeat its active constraints (thrust, stress, motor rating)
//! once per slot, and an optimizer's active set would then be degenerate.
//!
//! Nodes at the end whose speed and thrust are both NaN are the unflown rest of a trajectory
//! that stopped early (a failed receding horizon), and are left out; a NaN among the flown
//! nodes is an error.
//!
//! Binning is a step between sub-problems, not a smooth function: its outputs are treated as
//! constants of the trajectory (no partials).

use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `mission.vt_bins`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct VtBinsOptions {
    /// Cells across the speed range.
    pub speed_bins: usize,
    /// Cells across the thrust range.
    pub thrust_bins: usize,
    /// Bins holding less than this share of the time are dropped.
    pub min_weight: f64,
    /// Operating points written out (the kept bins, heaviest first, then zero-weight,
    /// zero-thrust padding).
    pub slots: usize,
}

impl Default for VtBinsOptions {
    fn default() -> Self {
        Self {
            speed_bins: 10,
            thrust_bins: 10,
            min_weight: 0.0035,
            slots: 30,
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct Handles {
    time: Input,
    v: Input,
    thrust: Input,
    v_bin: Output,
    thrust_bin: Output,
    weight: Output,
    kept: Output,
}

/// The binning component.
#[derive(Clone, Debug)]
pub struct VtBins {
    options: VtBinsOptions,
    handles: Option<Handles>,
}

impl VtBins {
    /// With these options.
    pub fn new(options: VtBinsOptions) -> Result<Self, String> {
        if options.speed_bins == 0 || options.thrust_bins == 0 || options.slots == 0 {
            return Err("`speed_bins`, `thrust_bins` and `slots` must be at least 1".into());
        }
        if !(0.0..1.0).contains(&options.min_weight) {
            return Err(format!(
                "`min_weight` is a share of the time in [0, 1), found {}",
                options.min_weight
            ));
        }
        Ok(Self {
            options,
            handles: None,
        })
    }
}

/// One kept bin: its time share and weighted sums of speed and thrust.
#[derive(Clone, Copy, Debug, Default)]
struct Cell {
    weight: f64,
    v: f64,
    t: f64,
}

/// The kept operating points `(V, T, weight)`, heaviest first, weights summing to one.
pub(crate) fn bin(
    time: &[f64],
    v: &[f64],
    thrust: &[f64],
    o: &VtBinsOptions,
) -> Result<Vec<(f64, f64, f64)>, String> {
    let n = v.len();
    if n < 2 || time.len() != n || thrust.len() != n {
        return Err(format!(
            "binning needs two or more nodes of time, speed and thrust alike, found {}, {} and {}",
            time.len(),
            n,
            thrust.len()
        ));
    }
    // a trajectory that stopped early (a failed receding horizon) ends in unflown nodes, NaN
    // in speed and thrust: the binning covers the flown part
    let flown = |k: usize| v[k].is_finite() && thrust[k].is_finite();
    let unflown_tail = (0..n)
        .rev()
        .take_while(|&k| v[k].is_nan() && thrust[k].is_nan())
        .count();
    let n = n - unflown_tail;
    if let Some(k) = (0..n).find(|&k| !flown(k)) {
        return Err(format!(
            "node {k}: V = {} and T = {} cannot be binned",
            v[k], thrust[k]
        ));
    }
    if n < 2 {
        return Err(format!("binning needs two or more flown nodes, found {n}"));
    }
    let (time, v, thrust) = (&time[..n], &v[..n], &thrust[..n]);
    let span = time[n - 1] - time[0];
    if span.is_nan() || span <= 0.0 || time.windows(2).any(|w| w[1] < w[0]) {
        return Err("the nodes' times must increase".into());
    }
    let range = |x: &[f64]| {
        let lo = x.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = x.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let cell_of = |x: f64, (lo, hi): (f64, f64), cells: usize| {
        if hi > lo {
            (((x - lo) / (hi - lo) * cells as f64) as usize).min(cells - 1)
        } else {
            0
        }
    };
    let (rv, rt) = (range(v), range(thrust));
    let mut cells = vec![Cell::default(); o.speed_bins * o.thrust_bins];
    for k in 0..n {
        let before = if k > 0 { time[k] - time[k - 1] } else { 0.0 };
        let after = if k + 1 < n {
            time[k + 1] - time[k]
        } else {
            0.0
        };
        let w = 0.5 * (before + after) / span;
        let c = &mut cells[cell_of(v[k], rv, o.speed_bins) * o.thrust_bins
            + cell_of(thrust[k], rt, o.thrust_bins)];
        c.weight += w;
        c.v += w * v[k];
        c.t += w * thrust[k];
    }
    let mut kept: Vec<(f64, f64, f64)> = cells
        .iter()
        .filter(|c| c.weight >= o.min_weight && c.weight > 0.0)
        .map(|c| (c.v / c.weight, c.t / c.weight, c.weight))
        .collect();
    kept.sort_by(|a, b| b.2.total_cmp(&a.2));
    if kept.len() > o.slots {
        kept.truncate(o.slots);
    }
    let total: f64 = kept.iter().map(|p| p.2).sum();
    for p in &mut kept {
        p.2 /= total;
    }
    Ok(kept)
}

impl ExplicitComponent for VtBins {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let s = self.options.slots;
        let time = io.add_input(
            "time",
            VarSpec::vector(n, 0.0)
                .units("s")
                .describe("the nodes' times"),
        );
        let v = io.add_input(
            "V",
            VarSpec::vector(n, 30.0)
                .units("m/s")
                .describe("flight speed"),
        );
        let thrust = io.add_input(
            "thrust",
            VarSpec::vector(n, 80.0).units("N").describe("thrust"),
        );
        let v_bin = io.add_output(
            "V_bins",
            VarSpec::vector(s, 0.0)
                .units("m/s")
                .describe("speed of each operating point, heaviest first"),
        );
        let thrust_bin = io.add_output(
            "thrust_bins",
            VarSpec::vector(s, 0.0)
                .units("N")
                .describe("thrust of each operating point"),
        );
        let weight = io.add_output(
            "bin_weights",
            VarSpec::vector(s, 0.0).describe("share of the time of each operating point"),
        );
        let kept = io.add_output(
            "bins_kept",
            VarSpec::scalar(0.0).describe("operating points with nonzero weight"),
        );
        // constants of the trajectory: no partials
        io.declare_piecewise_constant();
        self.handles = Some(Handles {
            time,
            v,
            thrust,
            v_bin,
            thrust_bin,
            weight,
            kept,
        });
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let h = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let real = |x: &[S]| x.iter().map(|v| v.value()).collect::<Vec<f64>>();
        let points = bin(
            &real(&i[h.time]),
            &real(&i[h.v]),
            &real(&i[h.thrust]),
            &self.options,
        )
        .map_err(ComputeError::new)?;
        let v0 = points[0].0;
        for k in 0..self.options.slots {
            let (vk, tk, wk) = points.get(k).copied().unwrap_or((v0, 0.0, 0.0));
            o[h.v_bin][k] = S::constant(vk);
            o[h.thrust_bin][k] = S::constant(tk);
            o[h.weight][k] = S::constant(wk);
        }
        o[h.kept][0] = S::constant(points.len() as f64);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A day of two operating points: 70 % of the time at (30 m/s, 80 N), 29.8 % at
    /// (38 m/s, 140 N) and 0.2 % at a third that the 0.35 % threshold drops.
    #[test]
    fn bins_weigh_by_time_and_drop_the_rare_ones() {
        let n = 1001;
        let time: Vec<f64> = (0..n).map(|k| 86.4 * k as f64).collect();
        let (mut v, mut t) = (vec![30.0; n], vec![80.0; n]);
        for k in 700..998 {
            (v[k], t[k]) = (38.0, 140.0);
        }
        for k in 998..n {
            (v[k], t[k]) = (45.0, 200.0);
        }
        let o = VtBinsOptions::default();
        let p = bin(&time, &v, &t, &o).unwrap();
        assert_eq!(p.len(), 2, "{p:?}");
        let close =
            |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9;
        assert!(close((p[0].0, p[0].1), (30.0, 80.0)), "{p:?}");
        assert!(close((p[1].0, p[1].1), (38.0, 140.0)), "{p:?}");
        let w: f64 = p.iter().map(|q| q.2).sum();
        assert!((w - 1.0).abs() < 1e-12);
        // before renormalizing, the heavy bin holds 699.5 of 1000 intervals
        assert!(
            (p[0].2 - 0.6995 / (0.6995 + 0.298)).abs() < 1e-9,
            "{}",
            p[0].2
        );
        // through the component: padding is the heaviest point's speed at zero thrust and weight
        let mut d = AutoDiff::explicit_on(VtBins::new(o).unwrap(), n).unwrap();
        let mut x = time.clone();
        x.extend(&v);
        x.extend(&t);
        let mut y = vec![0.0; d.io().output_len()];
        d.solve(&x, &mut y).unwrap();
        assert!((y[0] - 30.0).abs() < 1e-9 && (y[1] - 38.0).abs() < 1e-9 && y[2] == y[0]);
        assert!((y[30] - 80.0).abs() < 1e-9 && y[30 + 2] == 0.0);
        assert_eq!(y[60 + 2], 0.0);
        assert_eq!(y[90], 2.0);
    }

    #[test]
    fn bad_options_and_samples_are_clear_errors() {
        let bad = VtBins::new(VtBinsOptions {
            slots: 0,
            ..Default::default()
        });
        assert!(bad.unwrap_err().contains("at least 1"));
        let e = bin(
            &[0.0, 1.0],
            &[30.0, f64::NAN],
            &[80.0, 80.0],
            &Default::default(),
        );
        assert!(e.unwrap_err().contains("node 1"));
        // an unflown tail is left out: the same bins as the flown part alone
        let time: Vec<f64> = (0..6).map(|k| k as f64).collect();
        let (v, t) = ([30.0, 31.0, 30.0, 31.0, f64::NAN, f64::NAN], [80.0; 6]);
        let mut t = t.to_vec();
        t[4] = f64::NAN;
        t[5] = f64::NAN;
        let tail = bin(&time, &v, &t, &Default::default()).unwrap();
        let flown = bin(&time[..4], &v[..4], &t[..4], &Default::default()).unwrap();
        assert_eq!(tail, flown);
        let gap = bin(
            &time,
            &[30.0, f64::NAN, 30.0, 31.0, 30.0, 31.0],
            &[80.0; 6],
            &Default::default(),
        );
        assert!(gap.unwrap_err().contains("node 1"));
        let e = bin(
            &[1.0, 0.0],
            &[30.0, 31.0],
            &[80.0, 80.0],
            &Default::default(),
        );
        assert!(e.unwrap_err().contains("increase"));
    }
}
