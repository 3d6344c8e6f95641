//! The components a phase adds to its model: the time grid, the collocation defects and the
//! quadrature of an integral objective. They are ordinary generic components, so their partials
//! and second derivatives come from the same AD as any discipline's.

use super::transcription::Coo;
use crate::component::{
    ComputeError, ExplicitComponent, Input, Inputs, Io, Output, Outputs, Sparsity, VarSpec,
};
use crate::registry::Registry;
use crate::scalar::Scalar;
use schemars::JsonSchema;
use serde::Deserialize;

/// Options of `phase.time`.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct TimeOptions {
    /// Normalized node times in [0, 1].
    pub tau: Vec<f64>,
    /// Time at the phase's start, s.
    pub initial_time: f64,
}

/// `time = t₀ + τ · duration` at every node.
#[derive(Clone, Debug)]
pub struct PhaseTime {
    options: TimeOptions,
    h: Option<(Input, Output)>,
}

impl ExplicitComponent for PhaseTime {
    fn setup(&mut self, io: &mut Io) {
        let d = io.add_input(
            "duration",
            VarSpec::scalar(1.0).units("s").describe("phase duration"),
        );
        let t = io.add_output(
            "time",
            VarSpec::vector(self.options.tau.len(), 0.0)
                .units("s")
                .describe("time at each node"),
        );
        io.declare_constant_partials(t, d, Sparsity::Dense);
        self.h = Some((d, t));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let (d, t) = self.h.ok_or_else(|| ComputeError::new("setup not run"))?;
        let duration = i.scalar(d);
        for (tk, &tau) in o[t].iter_mut().zip(&self.options.tau) {
            *tk = duration * tau + self.options.initial_time;
        }
        Ok(())
    }
}

/// One state of `phase.collocation`: its name and the output that is its rate.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CollocatedState {
    /// State name (an input, one value per node).
    pub state: String,
    /// Rate name (an input, one value per node).
    pub rate: String,
    /// The state's units (its rate's are these per second).
    #[serde(default)]
    pub units: Option<String>,
}

/// Options of `phase.collocation`.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct CollocationOptions {
    /// The states and their rates.
    pub states: Vec<CollocatedState>,
    /// Defect matrix on states.
    pub a: Coo,
    /// Defect matrix on rates, multiplied by the duration.
    pub b: Coo,
}

/// Defects `A X − duration · B F` for every state.
#[derive(Clone, Debug)]
pub struct Collocation {
    options: CollocationOptions,
    h: Vec<(Input, Input, Output)>,
    duration: Option<Input>,
}

fn coo_sparsity(m: &Coo) -> Sparsity {
    Sparsity::Coo {
        rows: m.rows.clone(),
        cols: m.cols.clone(),
    }
}

impl ExplicitComponent for Collocation {
    fn setup(&mut self, io: &mut Io) {
        let (nd, n) = (self.options.a.nrows, self.options.a.ncols);
        let d = io.add_input("duration", VarSpec::scalar(1.0).units("s"));
        self.h.clear();
        for s in &self.options.states {
            let rate_units = s.units.as_ref().map(|u| format!("({u})/s"));
            let x = io.add_input(
                &s.state,
                VarSpec::vector(n, 0.0)
                    .maybe_units(s.units.as_deref())
                    .describe("state at each node"),
            );
            let f = io.add_input(
                &s.rate,
                VarSpec::vector(n, 0.0)
                    .maybe_units(rate_units.as_deref())
                    .describe("its rate at each node"),
            );
            let def = io.add_output(
                &format!("{}_defect", s.state),
                VarSpec::vector(nd, 0.0).describe("collocation defects"),
            );
            // A·X − duration·B·F: constant in X, bilinear in (duration, F)
            io.declare_constant_partials(def, x, coo_sparsity(&self.options.a));
            io.declare_linear_partials(def, f, coo_sparsity(&self.options.b));
            io.declare_linear_partials(def, d, Sparsity::Dense);
            self.h.push((x, f, def));
        }
        self.duration = Some(d);
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let d = self
            .duration
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let duration = i.scalar(d);
        let nd = self.options.a.nrows;
        let mut bf = vec![S::constant(0.0); nd];
        for &(x, f, def) in &self.h {
            self.options.b.apply(&i[f], &mut bf);
            let out = &mut o[def];
            self.options.a.apply(&i[x], out);
            for (dk, bk) in out.iter_mut().zip(&bf) {
                *dk -= duration * *bk;
            }
        }
        Ok(())
    }
}

/// Options of `phase.quadrature`.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct QuadratureOptions {
    /// The integrand's name (an input, one value per node).
    pub integrand: String,
    /// Quadrature weights, multiplied by the duration.
    pub weights: Vec<f64>,
}

/// `∫ L dt ≈ duration · Σ wₖ Lₖ`, written to `<integrand>_integral`.
#[derive(Clone, Debug)]
pub struct Quadrature {
    options: QuadratureOptions,
    h: Option<(Input, Input, Output)>,
}

impl ExplicitComponent for Quadrature {
    fn setup(&mut self, io: &mut Io) {
        let d = io.add_input("duration", VarSpec::scalar(1.0).units("s"));
        let l = io.add_input(
            &self.options.integrand,
            VarSpec::vector(self.options.weights.len(), 0.0),
        );
        let j = io.add_output(
            &format!("{}_integral", self.options.integrand),
            VarSpec::scalar(0.0),
        );
        // duration · Σ wₖ Lₖ: bilinear
        io.declare_linear_partials(j, d, Sparsity::Dense);
        io.declare_linear_partials(j, l, Sparsity::Dense);
        self.h = Some((d, l, j));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let (d, l, j) = self.h.ok_or_else(|| ComputeError::new("setup not run"))?;
        let mut sum = S::constant(0.0);
        for (&w, &v) in self.options.weights.iter().zip(&i[l]) {
            sum += v * w;
        }
        o.set(j, sum * i.scalar(d));
        Ok(())
    }
}

/// Options of `phase.hold`.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct HoldOptions {
    /// The control's name (its per-segment input is `<control>_segments`).
    pub control: String,
    /// Units of the control.
    pub units: Option<String>,
    /// Number of segments.
    pub segments: usize,
    /// The segment whose value applies at each node.
    pub segment_of_node: Vec<usize>,
    /// Name of the per-segment input (default `<control>_segments`).
    pub input: Option<String>,
}

/// A control held constant over each segment: node values from segment values.
#[derive(Clone, Debug)]
pub struct Hold {
    options: HoldOptions,
    h: Option<(Input, Output)>,
}

impl ExplicitComponent for Hold {
    fn setup(&mut self, io: &mut Io) {
        let o = &self.options;
        let input = o
            .input
            .clone()
            .unwrap_or_else(|| format!("{}_segments", o.control));
        let u = io.add_input(
            &input,
            VarSpec::vector(o.segments, 0.0)
                .units("*")
                .describe("one value per segment"),
        );
        let y = io.add_output(
            &o.control,
            VarSpec::vector(o.segment_of_node.len(), 0.0)
                .maybe_units(o.units.as_deref())
                .describe("the held control at each node"),
        );
        if let Some(bad) = o.segment_of_node.iter().find(|&&k| k >= o.segments) {
            io.error(format!("segment {bad} of {} does not exist", o.segments));
        }
        io.declare_constant_partials(
            y,
            u,
            Sparsity::Coo {
                rows: (0..o.segment_of_node.len()).collect(),
                cols: o.segment_of_node.clone(),
            },
        );
        self.h = Some((u, y));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let (u, y) = self.h.ok_or_else(|| ComputeError::new("setup not run"))?;
        let segs = &i[u];
        for (yk, &k) in o[y].iter_mut().zip(&self.options.segment_of_node) {
            *yk = segs[k];
        }
        Ok(())
    }
}

/// Registers the phase's components.
pub fn register(registry: &mut Registry) {
    super::between::register(registry);
    registry.register_explicit(
        "phase.hold",
        "a control held constant over each segment of a phase",
        |options: HoldOptions| Ok(Hold { options, h: None }),
    );
    registry.register_explicit(
        "phase.objective",
        "a phase objective plus control-rate penalty terms",
        |options: PhaseObjectiveOptions| Ok(PhaseObjectiveSum { options, h: None }),
    );
    registry.register_explicit(
        "phase.rate_penalty",
        "the terms w·(u_{k+1} − u_k)²/(duration·Δτ_k) of a control-rate penalty w·∫u̇² dt",
        |options: RatePenaltyOptions| Ok(RatePenalty { options, h: None }),
    );
    registry.register_explicit(
        "phase.time",
        "time at each node of a phase: t₀ + τ·duration",
        |options: TimeOptions| Ok(PhaseTime { options, h: None }),
    );
    registry.register_explicit(
        "phase.collocation",
        "collocation defects A·X − duration·B·F of a phase's states",
        |options: CollocationOptions| {
            if options.a.nrows != options.b.nrows || options.a.ncols != options.b.ncols {
                return Err("the defect matrices differ in shape".into());
            }
            Ok(Collocation {
                options,
                h: Vec::new(),
                duration: None,
            })
        },
    );
    registry.register_explicit(
        "phase.quadrature",
        "an integral over a phase: duration·Σ wₖ Lₖ",
        |options: QuadratureOptions| Ok(Quadrature { options, h: None }),
    );
}

/// Options of `phase.objective`.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PhaseObjectiveOptions {
    /// The base objective's name (a scalar input).
    pub base: String,
    /// Element of the base to use (e.g. the last node for a final value).
    pub base_index: usize,
    /// Number of elements of the base input.
    pub base_size: usize,
    /// Units of the base input.
    pub base_units: Option<String>,
    /// The penalized controls (each read as its `<control>_rate_penalty` terms).
    pub penalties: Vec<String>,
    /// Number of nodes.
    pub nodes: usize,
}

/// `J = base + Σ_c Σ_k r_c,k`, the base objective plus the rate-penalty terms of
/// `phase.rate_penalty`: linear, so it adds nothing to the Hessian (a penalty written as one
/// dense row of every control value would take a second-order pass per pair of them).
#[derive(Clone, Debug)]
pub struct PhaseObjectiveSum {
    options: PhaseObjectiveOptions,
    h: Option<(Input, Vec<Input>, Output)>,
}

impl ExplicitComponent for PhaseObjectiveSum {
    fn setup(&mut self, io: &mut Io) {
        let terms = self.options.nodes.saturating_sub(1);
        let base = io.add_input(
            &self.options.base,
            VarSpec::vector(self.options.base_size.max(1), 0.0)
                .maybe_units(self.options.base_units.as_deref()),
        );
        let penalties: Vec<Input> = self
            .options
            .penalties
            .iter()
            .map(|c| io.add_input(&format!("{c}_rate_penalty"), VarSpec::vector(terms, 0.0)))
            .collect();
        let j = io.add_output(
            "phase_objective",
            VarSpec::scalar(0.0).describe("objective with control-rate penalties"),
        );
        let at = self.options.base_index;
        io.declare_constant_partials(
            j,
            base,
            Sparsity::Coo {
                rows: vec![0],
                cols: vec![at],
            },
        );
        for &p in &penalties {
            io.declare_constant_partials(j, p, Sparsity::Dense);
        }
        self.h = Some((base, penalties, j));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let (base, penalties, j) = self
            .h
            .as_ref()
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let mut total = i[*base][self.options.base_index];
        for &p in penalties {
            for &r in &i[p] {
                total += r;
            }
        }
        o.set(*j, total);
        Ok(())
    }
}

/// Options of `phase.rate_penalty`.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct RatePenaltyOptions {
    /// The control.
    pub control: String,
    /// Weight `w` of `w ∫ u̇² dt`, with `u` in the control's units.
    pub weight: f64,
    /// Normalized node times in [0, 1].
    pub tau: Vec<f64>,
}

/// The terms `w (u_{k+1} − u_k)² / (duration · Δτ_k)` of a control-rate penalty, the integral of
/// `u̇²` by differences between nodes (zero across a repeated node). Each term reads two
/// neighbouring values, so its second derivatives colour in a few passes whatever the node count.
#[derive(Clone, Debug)]
pub struct RatePenalty {
    options: RatePenaltyOptions,
    h: Option<(Input, Input, Output)>,
}

impl ExplicitComponent for RatePenalty {
    fn setup(&mut self, io: &mut Io) {
        let n = self.options.tau.len();
        let terms = n.saturating_sub(1);
        let d = io.add_input("duration", VarSpec::scalar(1.0).units("s"));
        let u = io.add_input(&self.options.control, VarSpec::vector(n, 0.0).units("*"));
        let r = io.add_output(
            &format!("{}_rate_penalty", self.options.control),
            VarSpec::vector(terms, 0.0).describe("rate-penalty terms, one per node interval"),
        );
        let (rows, cols): (Vec<usize>, Vec<usize>) =
            (0..terms).flat_map(|k| [(k, k), (k, k + 1)]).unzip();
        io.declare_partials(r, u, Sparsity::Coo { rows, cols });
        io.declare_partials(r, d, Sparsity::Dense);
        self.h = Some((d, u, r));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let (d, u, r) = self.h.ok_or_else(|| ComputeError::new("setup not run"))?;
        let duration = i.scalar(d);
        let (tau, w) = (&self.options.tau, self.options.weight);
        let u = &i[u];
        for k in 0..u.len().saturating_sub(1) {
            let dt = tau[k + 1] - tau[k];
            o[r][k] = if dt > 0.0 {
                let du = u[k + 1] - u[k];
                du * du / (duration * dt) * w
            } else {
                S::constant(0.0)
            };
        }
        Ok(())
    }
}
