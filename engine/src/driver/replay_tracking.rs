//! The replay's tracking autopilot: the held controls corrected by state feedback on the
//! flown trajectory's departures from the plan.
//!
//! Flown open loop, a coarse transcription's controls excite what its 15 s steps do not
//! resolve (an aircraft's phugoid), and the replay then measures controls no aircraft would
//! fly blind. An aircraft flies a planned path with an autopilot. Here each tracked control is
//! `u = u_plan + Σ K·(x_plan(t) − x(t))`, kept within the control's bounds, set at every
//! sub-step (a zero-order hold at the sub-step's rate). Each `x` is a state or a scalar
//! output of the phase (a radius from the centre, say). The plan `x_plan(t)` is the
//! collocation's own polynomial through the step's nodes. What the autopilot had to add is
//! reported beside what the flight then did: the corrections' largest and RMS size, and the
//! time spent on a bound.
//!
//! Envelope protection keeps chosen outputs within bounds (CL on its limit, a propeller
//! that must not windmill): where the corrected control would take one outside, the
//! correction is cut back, by regula falsi on its size (`crossing::held_end`), until it holds.
//!
//! The law is linear state feedback with fixed gains, which the problem file gives, as
//! OpenMDAO/Dymos users write a simulation's controller by hand. A gain schedule or an LQR
//! design from the model's Jacobian would fit a wider envelope; fixed gains keep the replay
//! a check that reads off the file.

use super::simulate::march::Marcher;
use crate::model::ModelCore;
use crate::spec::TranscriptionSpec;
use indexmap::IndexMap;
use serde_json::json;

/// One tracked control's law.
#[derive(Clone, Debug, PartialEq)]
pub struct Law {
    /// The control.
    pub control: String,
    /// Each variable's gain (a state's, or a scalar output's), in the control's units per the
    /// variable's.
    pub gains: Vec<(String, f64)>,
    /// The control's bounds, which the corrected value keeps.
    pub lower: f64,
    /// See `lower`.
    pub upper: f64,
    /// Outputs the correction keeps within bounds: `(name, lower, upper)`.
    pub protect: Vec<(String, f64, f64)>,
}

/// The plan the autopilot follows: the collocation's states at every node, and where the
/// nodes sit within a step.
#[derive(Clone, Debug)]
pub struct Tracking<'a> {
    /// Each tracked variable's planned values at every node of the flown steps (`per` nodes a
    /// step after the first), by name.
    pub nodes: &'a IndexMap<String, Vec<f64>>,
    /// The nodes' times within one step, in [0, 1], its first node included.
    pub tau: Vec<f64>,
    /// Nodes of one interpolating polynomial after its first (a Radau element's order; a
    /// whole step for the other transcriptions).
    pub block: usize,
    /// The laws, one per tracked control.
    pub laws: Vec<Law>,
}

impl Tracking<'_> {
    /// Nodes per step.
    pub fn per(&self) -> usize {
        self.tau.len() - 1
    }

    /// The planned value of variable `state` at fraction `tau` of step `step`: the Lagrange polynomial
    /// through the nodes of the element that holds it. `None` past the plan's nodes.
    pub fn planned(&self, state: &str, step: usize, tau: f64) -> Option<f64> {
        let column = self.nodes.get(state)?;
        let per = self.per();
        let blocks = (per / self.block.max(1)).max(1);
        let b = ((tau * blocks as f64).floor() as usize).min(blocks - 1);
        let first = b * self.block;
        let points = &self.tau[first..=first + self.block];
        let values = column.get(step * per + first..=step * per + first + self.block)?;
        Some(lagrange(points, values, tau))
    }
}

/// Where a tracking gain reads the flown value of its variable.
#[derive(Clone, Copy, Debug)]
enum Flown {
    /// A state, by its index in the integration.
    State(usize),
    /// A scalar of the point model, by its global index.
    Value(usize),
}

/// One law bound to the replay's point model.
#[derive(Clone, Debug)]
struct BoundLaw<'a> {
    law: &'a Law,
    /// The control's index among the simulation's controls.
    control: usize,
    /// Where each gain reads its flown value.
    reads: Vec<Flown>,
    /// The global index of each protected output.
    guards: Vec<usize>,
}

/// The autopilot of one replay: its laws bound to the point model, and what they added.
#[derive(Clone, Debug)]
pub struct Pilot<'a> {
    plan: &'a Tracking<'a>,
    laws: Vec<BoundLaw<'a>>,
    /// What each law added to its control so far.
    pub corrections: Vec<Corrections>,
}

impl<'a> Pilot<'a> {
    /// Binds `plan`'s laws to a point model with these controls and states (by name) and
    /// this core: each gain reads a state of the integration, else a scalar of the model.
    pub fn new(
        plan: &'a Tracking<'a>,
        controls: &[&str],
        states: &[String],
        core: &ModelCore,
    ) -> Result<Self, String> {
        let scalar = |name: &str, what: &str| {
            core.resolve(name)
                .map(|r| core.global_range(&r).start)
                .map_err(|_| format!("the replay's point model has no `{name}` to {what}"))
        };
        let mut laws = Vec::new();
        for law in &plan.laws {
            let control = controls
                .iter()
                .position(|c| *c == law.control)
                .ok_or_else(|| {
                    format!("the replay cannot track `{}`: it is not held", law.control)
                })?;
            let mut reads = Vec::new();
            for (name, _) in &law.gains {
                reads.push(match states.iter().position(|n| n == name) {
                    Some(k) => Flown::State(k),
                    None => Flown::Value(scalar(name, "track")?),
                });
            }
            let guards = law
                .protect
                .iter()
                .map(|(name, _, _)| scalar(name, "protect"))
                .collect::<Result<_, _>>()?;
            laws.push(BoundLaw {
                law,
                control,
                reads,
                guards,
            });
        }
        let corrections = vec![Corrections::default(); laws.len()];
        Ok(Self {
            plan,
            laws,
            corrections,
        })
    }

    /// Sets every tracked control for the sub-step of `h` seconds that starts at fraction
    /// `tau` of step `k`, at time `t` and states `s`: its planned value (`planned[control][k]`)
    /// corrected by its law, cut back where it would leave the law's envelope.
    pub fn steer(
        &mut self,
        marcher: &mut Marcher,
        planned: &[Vec<f64>],
        (k, tau): (usize, f64),
        (t, s): (f64, &[f64]),
        h: f64,
    ) -> Result<(), String> {
        for (seen, b) in self.corrections.iter_mut().zip(&self.laws) {
            let values = &marcher.plan().model.core.values;
            let departure = |g: usize| {
                let flown = match b.reads[g] {
                    Flown::State(at) => s[at],
                    Flown::Value(at) => values[at],
                };
                Some(self.plan.planned(&b.law.gains[g].0, k, tau)? - flown)
            };
            let planned = planned[b.control][k];
            let (value, mut delta, mut cut) = correct(b.law, planned, departure);
            marcher.hold(b.control, value);
            if !b.guards.is_empty() && delta != 0.0 {
                let outside = margin(marcher, b, value, (t, s))?;
                if outside < 0.0 {
                    // the largest part of the correction that keeps the envelope; none of it
                    // when the planned value is itself outside
                    let at_plan = margin(marcher, b, planned, (t, s))?;
                    let kept = if at_plan < 0.0 {
                        0.0
                    } else {
                        // to 1e-9 of the margin's change over the whole correction
                        let change = at_plan - outside;
                        let tolerance = if change.is_finite() {
                            1e-9 * change
                        } else {
                            0.0
                        };
                        super::crossing::held_end(
                            |f| margin(marcher, b, planned + f * delta, (t, s)),
                            at_plan,
                            outside,
                            tolerance,
                        )?
                    };
                    delta *= kept;
                    cut = true;
                    marcher.hold(b.control, planned + delta);
                }
            }
            seen.record(delta, cut, h);
        }
        Ok(())
    }
}

/// How far inside its envelope `b`'s protected outputs are with its control at `value`, the
/// point model settled at `(t, s)`: the least distance of one from its nearer bound,
/// negative when one is outside (minus infinity when one is not a number).
fn margin(
    marcher: &mut Marcher,
    b: &BoundLaw,
    value: f64,
    (t, s): (f64, &[f64]),
) -> Result<f64, String> {
    marcher.hold(b.control, value);
    marcher
        .settle(t, s)
        .map_err(|e| format!("the replay's envelope protection failed at t = {t:.1} s: {e}"))?;
    let v = &marcher.plan().model.core.values;
    Ok(b.law
        .protect
        .iter()
        .zip(&b.guards)
        .map(|((_, lo, hi), &g)| {
            let d = (v[g] - lo).min(hi - v[g]);
            // an output that cannot be evaluated is outside
            if d.is_nan() {
                f64::NEG_INFINITY
            } else {
                d
            }
        })
        .fold(f64::INFINITY, f64::min))
}

/// The node times within one step of transcription `t` and the nodes of one polynomial after
/// its first: Radau elements of `order` nodes, one Hermite–Simpson quadratic, one trapezoidal
/// line.
pub fn step_nodes(t: &TranscriptionSpec) -> (Vec<f64>, usize) {
    use crate::phase::transcription;
    match *t {
        TranscriptionSpec::Trapezoidal { .. } => (vec![0.0, 1.0], 1),
        TranscriptionSpec::HermiteSimpson { .. } => (vec![0.0, 0.5, 1.0], 2),
        TranscriptionSpec::Radau {
            order, elements, ..
        } => (
            transcription::radau(elements.max(1), order.max(1)).tau,
            order.max(1),
        ),
    }
}

/// The polynomial through `(points, values)` at `x`.
fn lagrange(points: &[f64], values: &[f64], x: f64) -> f64 {
    let mut sum = 0.0;
    for (r, (&pr, &vr)) in points.iter().zip(values).enumerate() {
        let mut basis = 1.0;
        for (m, &pm) in points.iter().enumerate() {
            if m != r {
                basis *= (x - pm) / (pr - pm);
            }
        }
        sum += basis * vr;
    }
    sum
}

/// What one law added to its control over a replay.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Corrections {
    /// The largest correction applied, in the control's units (after the bounds).
    pub max_abs: f64,
    /// ∫ correction² dt.
    pub square_integral: f64,
    /// Time the corrected control sat on a bound, s.
    pub saturated_s: f64,
    /// Time flown under the law, s.
    pub flown_s: f64,
}

impl Corrections {
    /// Records a correction `delta` held for `h` seconds, `saturated` if the bounds cut it.
    pub fn record(&mut self, delta: f64, saturated: bool, h: f64) {
        self.max_abs = self.max_abs.max(delta.abs());
        self.square_integral += delta * delta * h;
        self.flown_s += h;
        if saturated {
            self.saturated_s += h;
        }
    }

    /// Folds in a later part of the same replay.
    pub fn merge(&mut self, later: &Corrections) {
        self.max_abs = self.max_abs.max(later.max_abs);
        self.square_integral += later.square_integral;
        self.saturated_s += later.saturated_s;
        self.flown_s += later.flown_s;
    }

    /// The root-mean-square correction over the time flown.
    pub fn rms(&self) -> f64 {
        if self.flown_s > 0.0 {
            (self.square_integral / self.flown_s).sqrt()
        } else {
            0.0
        }
    }
}

/// The corrected value of a law's control from its planned value `planned` and the flown
/// departures from the plan, by gain (its index in `law.gains`): `(value, correction applied,
/// whether a bound cut it)`. A departure the plan cannot give (past its nodes) adds nothing.
fn correct(law: &Law, planned: f64, departure: impl Fn(usize) -> Option<f64>) -> (f64, f64, bool) {
    let wanted = planned
        + law
            .gains
            .iter()
            .enumerate()
            .filter_map(|(g, (_, gain))| departure(g).map(|d| gain * d))
            .sum::<f64>();
    let value = wanted.clamp(law.lower, law.upper);
    (value, value - planned, value != wanted)
}

/// `metrics.replay.tracking`: each law's gains and corrections.
pub fn report(laws: &[Law], seen: &[Corrections]) -> serde_json::Value {
    let mut out = serde_json::Map::new();
    for (law, c) in laws.iter().zip(seen) {
        let gains: serde_json::Map<String, serde_json::Value> = law
            .gains
            .iter()
            .map(|(s, g)| (s.clone(), json!(g)))
            .collect();
        out.insert(
            law.control.clone(),
            json!({
                "gains": gains,
                "max_abs_correction": c.max_abs,
                "rms_correction": c.rms(),
                "saturated_s": c.saturated_s,
                "flown_s": c.flown_s,
            }),
        );
    }
    serde_json::Value::Object(out)
}

/// One line of the corrections: each control's largest and RMS correction and time on a bound.
pub fn summary(tracking: &serde_json::Value) -> String {
    let Some(m) = tracking.as_object().filter(|m| !m.is_empty()) else {
        return "open loop".into();
    };
    let parts: Vec<String> = m
        .iter()
        .map(|(control, v)| {
            let f = |k: &str| v[k].as_f64().unwrap_or(f64::NAN);
            format!(
                "{control} corrected by up to {:.3e} (RMS {:.3e}), {:.0} s on a bound",
                f("max_abs_correction"),
                f("rms_correction"),
                f("saturated_s")
            )
        })
        .collect();
    format!("tracked: {}", parts.join("; "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_plan_is_the_collocation_polynomial_of_its_element() {
        // Radau 3 on two elements a step: each element's cubic reproduces a cubic exactly
        let spec = TranscriptionSpec::Radau {
            segments: 4,
            order: 3,
            elements: 2,
            step: None,
        };
        let (tau, block) = step_nodes(&spec);
        assert_eq!((tau.len(), block), (7, 3));
        let f = |t: f64| 1.0 + t - 2.0 * t * t + 0.5 * t.powi(3);
        // two steps of the plan, node times k + tau
        let column: Vec<f64> = (0..2)
            .flat_map(|k| {
                let tau = &tau;
                let skip = usize::from(k > 0);
                tau.iter().skip(skip).map(move |t| f(k as f64 + t))
            })
            .collect();
        // the first node once, then 6 a step
        assert_eq!(column.len(), 13);
        // element polynomials are cubics only within an element: f is one cubic in t, so
        // every element reproduces it
        let mut nodes = IndexMap::new();
        nodes.insert("x".to_string(), column);
        let plan = Tracking {
            nodes: &nodes,
            tau: tau.clone(),
            block,
            laws: Vec::new(),
        };
        for (k, t) in [
            (0, 0.1),
            (0, 0.49),
            (0, 0.73),
            (1, 0.0),
            (1, 0.5),
            (1, 0.99),
        ] {
            let got = plan.planned("x", k, t).unwrap();
            assert!((got - f(k as f64 + t)).abs() < 1e-12, "{k} {t}: {got}");
        }
        assert_eq!(plan.planned("x", 2, 0.5), None);
        assert_eq!(plan.planned("y", 0, 0.5), None);
    }

    #[test]
    fn a_correction_keeps_the_control_bounds_and_is_counted() {
        let law = Law {
            control: "alpha".into(),
            gains: vec![("gamma".into(), 0.5), ("h".into(), 1e-3)],
            lower: -0.1,
            upper: 0.1,
            protect: Vec::new(),
        };
        let dep = |d_gamma: f64, d_h: f64| move |g: usize| [d_gamma, d_h].get(g).copied();
        let (v, d, cut) = correct(&law, 0.05, dep(0.02, 10.0));
        assert!((v - 0.07).abs() < 1e-15 && (d - 0.02).abs() < 1e-15 && !cut);
        let (v, d, cut) = correct(&law, 0.05, dep(0.2, 0.0));
        assert!(v == 0.1 && (d - 0.05).abs() < 1e-15 && cut);
        let mut c = Corrections::default();
        c.record(0.02, false, 1.0);
        let mut later = Corrections::default();
        later.record(-0.05, true, 3.0);
        c.merge(&later);
        assert_eq!((c.max_abs, c.saturated_s, c.flown_s), (0.05, 3.0, 4.0));
        let rms = ((0.02f64.powi(2) + 3.0 * 0.05f64.powi(2)) / 4.0).sqrt();
        assert!((c.rms() - rms).abs() < 1e-15);
        let line = summary(&report(&[law], &[c]));
        assert!(line.contains("alpha corrected by up to 5.000e-2"), "{line}");
        assert!(line.contains("3 s on a bound"), "{line}");
        assert_eq!(summary(&json!({})), "open loop");
    }
}
