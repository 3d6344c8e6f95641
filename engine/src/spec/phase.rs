//! A phase: a time grid, states with their rates, controls, static parameters, path and
//! boundary constraints and an objective, over components vectorized on the nodes.

use super::{ComponentSpec, ConstraintSpec, Values};
use indexmap::IndexMap;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A trajectory phase.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PhaseSpec {
    /// How the dynamics become constraints.
    pub transcription: TranscriptionSpec,
    /// Time at the phase's start, s.
    #[serde(default)]
    pub initial_time: f64,
    /// The duration, s: a number (fixed) or `{lower, upper, initial}` (free).
    pub duration: DurationSpec,
    /// Components vectorized over the nodes (promoted to the model level unless told otherwise).
    pub components: Vec<ComponentSpec>,
    /// States, by name, each with the output that is its rate.
    pub states: IndexMap<String, StateSpec>,
    /// Controls, by name: one value per node.
    #[serde(default)]
    pub controls: IndexMap<String, ControlSpec>,
    /// Static parameters, by name: one value for the whole phase (declare them `shape: []`).
    #[serde(default)]
    pub parameters: IndexMap<String, ParameterSpec>,
    /// Constraints at every node, by output name.
    #[serde(default)]
    pub path_constraints: IndexMap<String, ConstraintSpec>,
    /// Constraints at the first node, by variable name.
    #[serde(default)]
    pub initial_constraints: IndexMap<String, ConstraintSpec>,
    /// Constraints at the last node, by variable name.
    #[serde(default)]
    pub final_constraints: IndexMap<String, ConstraintSpec>,
    /// What to minimize.
    pub objective: PhaseObjective,
}

/// The transcription, chosen by `type`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum TranscriptionSpec {
    /// Trapezoidal collocation.
    Trapezoidal {
        /// Number of equal segments (or give `step`).
        #[serde(default)]
        segments: usize,
        /// The segment length, s, instead of their number: the count follows the duration.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        step: Option<f64>,
    },
    /// Separated Hermite–Simpson collocation.
    HermiteSimpson {
        /// Number of equal segments (or give `step`).
        #[serde(default)]
        segments: usize,
        /// The segment length, s, instead of their number: the count follows the duration.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        step: Option<f64>,
    },
    /// Legendre–Gauss–Radau (Radau IIA) collocation on finite elements.
    Radau {
        /// Number of equal segments (control steps: a held control takes one value in each),
        /// or give `step`.
        #[serde(default)]
        segments: usize,
        /// The segment length, s, instead of their number: the count follows the duration, so
        /// that `--set phase.duration=…` shortens the day at the same step.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        step: Option<f64>,
        /// Collocation points per element (3 or more).
        #[serde(default = "default_order")]
        order: usize,
        /// Collocation elements per segment (1 by default). More refine the dynamics inside a
        /// control step while its held controls stay one value: the transcription then flies
        /// what a fine integrator flies with the same piecewise-constant controls.
        #[serde(default = "one_element")]
        elements: usize,
    },
}

impl PhaseSpec {
    /// Turns the transcription's `step` into its segment count for this phase's duration (see
    /// [`TranscriptionSpec::resolve_step`]).
    pub fn resolve_step(&mut self) -> Result<(), (&'static str, String)> {
        let duration = match self.duration {
            DurationSpec::Fixed(d) => Some(d),
            DurationSpec::Free { .. } => None,
        };
        self.transcription.resolve_step(duration)
    }
}

impl TranscriptionSpec {
    /// The number of segments (control steps).
    pub fn segments(&self) -> usize {
        match *self {
            TranscriptionSpec::Trapezoidal { segments, .. }
            | TranscriptionSpec::HermiteSimpson { segments, .. }
            | TranscriptionSpec::Radau { segments, .. } => segments,
        }
    }

    /// The same transcription on `n` segments (and no `step`).
    pub fn with_segments(&self, n: usize) -> Self {
        let mut t = self.clone();
        match &mut t {
            TranscriptionSpec::Trapezoidal { segments, step }
            | TranscriptionSpec::HermiteSimpson { segments, step }
            | TranscriptionSpec::Radau { segments, step, .. } => {
                *segments = n;
                *step = None;
            }
        }
        t
    }

    /// Turns a `step` into the segment count for a phase of `duration` s (`None` when the
    /// duration is free). On an error, the offending key (`segments` or `step`) and what is
    /// wrong.
    pub fn resolve_step(&mut self, duration: Option<f64>) -> Result<(), (&'static str, String)> {
        let (segments, step) = match self {
            TranscriptionSpec::Trapezoidal { segments, step }
            | TranscriptionSpec::HermiteSimpson { segments, step }
            | TranscriptionSpec::Radau { segments, step, .. } => (segments, step),
        };
        let Some(h) = *step else {
            if *segments == 0 {
                return Err((
                    "segments",
                    "the transcription needs `segments: N` (a positive count) or `step: seconds`"
                        .into(),
                ));
            }
            return Ok(());
        };
        let Some(d) = duration else {
            return Err((
                "step",
                "`step` needs a fixed duration; with a free duration give `segments`".into(),
            ));
        };
        if !(h.is_finite() && h > 0.0) {
            return Err((
                "step",
                format!("a step must be a positive number of seconds, found {h}"),
            ));
        }
        let n = (d / h).round();
        if n < 1.0 || (n * h - d).abs() > 1e-9 * d.abs().max(1.0) {
            return Err((
                "step",
                format!(
                    "the duration {d} s is not a whole number of {h} s steps ({:.4}); \
                     change the duration or the step",
                    d / h
                ),
            ));
        }
        let n = n as usize;
        if *segments != 0 && *segments != n {
            return Err((
                "segments",
                format!(
                    "`segments: {segments}` and `step: {h}` disagree: {d} s at {h} s is {n} \
                     segments; give one of the two"
                ),
            ));
        }
        *segments = n;
        *step = None;
        Ok(())
    }
}

fn default_order() -> usize {
    3
}

fn one_element() -> usize {
    1
}

/// A fixed or free duration.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum DurationSpec {
    /// Fixed, s.
    Fixed(f64),
    /// Free, s.
    Free {
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
        /// Starting value.
        initial: f64,
        /// Scaling reference, s: the duration that scales to 1 (Dymos's `duration_ref`). None
        /// by default, so the optimizer sees seconds, as Dymos's and CasADi's do.
        #[serde(default, rename = "ref", skip_serializing_if = "Option::is_none")]
        reference: Option<f64>,
    },
}

/// A state.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StateSpec {
    /// The output (of a phase component) that is this state's time derivative.
    pub rate: String,
    /// Lower bound at every node.
    #[serde(default)]
    pub lower: Option<f64>,
    /// Upper bound at every node.
    #[serde(default)]
    pub upper: Option<f64>,
    /// Fixed value at the first node (free if absent).
    #[serde(default)]
    pub initial: Option<f64>,
    /// Fixed value at the last node (free if absent).
    #[serde(default)]
    pub r#final: Option<f64>,
    /// Starting guess: `[first, last]`, linear between, or a formula in time `t`, s
    /// (default: from initial and final).
    #[serde(default)]
    pub guess: Option<Guess>,
    /// Units of the state.
    #[serde(default)]
    pub units: Option<String>,
    /// Scaling reference (the state's typical magnitude): the value that scales to 1.
    #[serde(default, rename = "ref")]
    pub reference: Option<f64>,
    /// The value that scales to 0 (Dymos's and OpenMDAO's `ref0`; `ref` is then 1 unless
    /// given). The state is optimized as `(value − ref0)/(ref − ref0)`, and its defects are
    /// scaled by `ref − ref0`. An offset matters to an interior point, whose push off a bound
    /// is relative to the bound's scaled magnitude.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ref0: Option<f64>,
    /// The scale of the state's defect constraints (Dymos's `defect_ref`; default `ref − ref0`,
    /// or `ref`, or none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub defect_ref: Option<f64>,
    /// Points inside each collocation element, equally spaced, where the state's collocation
    /// polynomial must keep its bounds as well as at the nodes (0, the default: the nodes
    /// only). A cubic through four nodes can swing past a bound between them; these are
    /// linear constraints on the nodes' states, `{state}_between`.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub bound_points: usize,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// A control.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ControlSpec {
    /// Lower bound at every node.
    #[serde(default)]
    pub lower: Option<f64>,
    /// Upper bound at every node.
    #[serde(default)]
    pub upper: Option<f64>,
    /// Starting guess: `[first, last]`, linear between, or a formula in time `t`, s.
    #[serde(default)]
    pub guess: Option<Guess>,
    /// Held constant over each segment (one value per segment) instead of one per node.
    #[serde(default)]
    pub hold: bool,
    /// Units the bounds and guess are written in.
    #[serde(default)]
    pub units: Option<String>,
    /// Scaling reference: the value that scales to 1.
    #[serde(default, rename = "ref")]
    pub reference: Option<f64>,
    /// The value that scales to 0 (as a state's `ref0`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ref0: Option<f64>,
    /// Weight `w` of a penalty `w ∫ u̇² dt` on the control's rate, added to the objective, with
    /// `u` in the control's `units`.
    #[serde(default)]
    pub rate_penalty: Option<f64>,
}

/// A static parameter: a design variable of one value.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ParameterSpec {
    /// Lower bound.
    #[serde(default)]
    pub lower: Option<f64>,
    /// Upper bound.
    #[serde(default)]
    pub upper: Option<f64>,
    /// Starting value.
    #[serde(default)]
    pub initial: Option<f64>,
    /// Fixed instead of optimized.
    #[serde(default)]
    pub fixed: bool,
}

/// A phase's objective: one of `final` or `integral`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PhaseObjective {
    /// Minimize this variable's value at the last node (`time` for minimum time).
    #[serde(default)]
    pub r#final: Option<String>,
    /// Minimize the integral of this output over the phase.
    #[serde(default)]
    pub integral: Option<String>,
    /// Maximize instead.
    #[serde(default)]
    pub maximize: bool,
    /// Scaling reference (the objective's typical magnitude).
    #[serde(default, rename = "ref")]
    pub reference: Option<f64>,
}

/// A starting guess over a phase.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum Guess {
    /// `[first, last]` (linear between), or one value.
    Ends(Vec<f64>),
    /// A formula in time `t` (s), in the `expr` language, e.g. `"3000*cos(0.011*t)"`.
    Formula(String),
}

/// The values of a guess at normalized times `tau` of a phase from `t0` lasting `duration`.
pub fn guess_values(guess: &Guess, tau: &[f64], t0: f64, duration: f64) -> Result<Values, String> {
    match guess {
        Guess::Ends(ends) => Ok(match ends.as_slice() {
            [a, b] => Values::Many(tau.iter().map(|t| a + (b - a) * t).collect()),
            [a] => Values::One(*a),
            _ => Values::Many(ends.to_vec()),
        }),
        Guess::Formula(text) => {
            let e = crate::expr::Expression::parse(&format!("guess = {text}"))
                .map_err(|e| format!("guess formula: {e}"))?;
            if let Some(other) = e.inputs().iter().find(|n| n.as_str() != "t") {
                return Err(format!("a guess formula may use only `t`, found `{other}`"));
            }
            let t: Vec<f64> = tau.iter().map(|s| t0 + duration * s).collect();
            let mut out = vec![0.0; t.len()];
            if e.inputs().is_empty() {
                let mut one = [0.0];
                e.evaluate::<f64>(&[], &mut one);
                out.fill(one[0]);
            } else {
                e.evaluate::<f64>(&[&t], &mut out);
            }
            if out.iter().any(|v| !v.is_finite()) {
                return Err(format!(
                    "the guess formula `{text}` is not finite on the phase"
                ));
            }
            Ok(Values::Many(out))
        }
    }
}
