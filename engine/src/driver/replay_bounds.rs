//! The replay's watch on the phase's bounds between the nodes.
//!
//! A collocation imposes its path constraints and state bounds at its nodes only. Flown with
//! the same held controls, the trajectory between two nodes can leave them: a 3 km circle
//! crossed mid-step, a flight-path angle past its limit in a phugoid swing. The replay checks
//! every bound at the end of every sub-step and keeps, for each, the largest excursion (or,
//! when it held, the closest margin, as a negative excursion), where it happened, when it was
//! first left, and the time spent outside. A bound counts as left when the
//! excursion exceeds its tolerance (a millionth of the bound's scale), so the interior point's
//! own relaxation of about 1e-8 is not reported as a violation.

use super::Problem;
use crate::model::ModelCore;
use serde_json::json;

/// The bounds of `problem`'s phase as its whole-phase NLP poses them: each path constraint and
/// each state's bounds, where they are one value over the nodes after the first (the first
/// node's state is the fixed start). A bound that varies over the nodes has no single value
/// for the replay's point model and is left out.
pub fn phase_bounds(problem: &Problem) -> Vec<Bound> {
    let Some(phase) = problem.original.phase.as_ref() else {
        return Vec::new();
    };
    let one = |values: &[f64]| -> Option<f64> {
        let rest = values.get(1..).filter(|r| !r.is_empty()).unwrap_or(values);
        let first = *rest.first()?;
        rest.iter()
            .all(|v| v.to_bits() == first.to_bits())
            .then_some(first)
    };
    let scale = |scaler: &[f64]| one(scaler).filter(|s| *s > 0.0).map(|s| 1.0 / s);
    let mut bounds = Vec::new();
    for name in phase.states.keys() {
        let Some(d) = problem.targets.design.iter().find(|d| &d.name == name) else {
            continue;
        };
        if let (Some(lower), Some(upper)) = (one(&d.lower), one(&d.upper)) {
            if lower.is_finite() || upper.is_finite() {
                let s = scale(&d.scaler);
                bounds.push(Bound::new(name, BoundKind::State, lower, upper, s));
            }
        }
    }
    for name in phase.path_constraints.keys() {
        let Some(c) = problem.targets.constraints.iter().find(|c| &c.name == name) else {
            continue;
        };
        if let (Some(lower), Some(upper)) = (one(&c.lower), one(&c.upper)) {
            let s = scale(&c.scaler);
            bounds.push(Bound::new(name, BoundKind::PathConstraint, lower, upper, s));
        }
    }
    bounds
}

/// What a bound belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoundKind {
    /// A phase path constraint on an output.
    PathConstraint,
    /// A state's lower or upper bound.
    State,
}

/// One bound to watch, in the variable's own units.
#[derive(Clone, Debug, PartialEq)]
pub struct Bound {
    /// The variable (an output of the point model, or a state).
    pub name: String,
    /// What it belongs to.
    pub kind: BoundKind,
    /// Lower bound (−∞ for none).
    pub lower: f64,
    /// Upper bound (+∞ for none).
    pub upper: f64,
    /// Excursions up to this size are not counted.
    pub tolerance: f64,
}

impl Bound {
    /// A bound with the tolerance a millionth of `scale` (its `ref`), or of the larger finite
    /// bound's size when there is no scale, and at least 1e-12.
    pub fn new(name: &str, kind: BoundKind, lower: f64, upper: f64, scale: Option<f64>) -> Self {
        let size = [lower, upper]
            .iter()
            .filter(|v| v.is_finite())
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let scale = scale.filter(|s| s.is_finite() && *s > 0.0).unwrap_or(size);
        Self {
            name: name.to_string(),
            kind,
            lower,
            upper,
            tolerance: (1e-6 * scale).max(1e-12),
        }
    }

    /// How far `value` lies outside: positive outside, negative inside (minus the margin to
    /// the nearer bound), +∞ for a value that is not finite.
    pub fn excursion(&self, value: f64) -> f64 {
        if !value.is_finite() {
            return f64::INFINITY;
        }
        (self.lower - value).max(value - self.upper)
    }
}

/// What the replay saw of one bound.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Excursion {
    /// The largest excursion: negative when the bound always held (the closest margin).
    pub worst: f64,
    /// The variable's value there.
    pub worst_value: f64,
    /// Where it was, s.
    pub worst_at: Option<f64>,
    /// The first sub-step end outside by more than the tolerance, s.
    pub first_outside_at: Option<f64>,
    /// The time outside by more than the tolerance, s (sub-steps ending outside, summed).
    pub time_outside: f64,
    /// Whether the point model has the variable (a bound on a variable it lacks is not checked).
    pub checked: bool,
}

impl Excursion {
    /// Keeps excursion `e` of `value` at `t` if it is the largest yet.
    fn consider(&mut self, e: f64, value: f64, t: f64) {
        if e > self.worst || self.worst_at.is_none() {
            self.worst = e;
            self.worst_value = value;
            self.worst_at = Some(t);
        }
    }

    /// Adds `later`, a replay of later steps.
    pub fn merge(&mut self, later: &Excursion) {
        if let Some(t) = later.worst_at {
            self.consider(later.worst, later.worst_value, t);
        }
        self.first_outside_at = self.first_outside_at.or(later.first_outside_at);
        self.time_outside += later.time_outside;
        self.checked |= later.checked;
    }
}

/// The bounds of a replay and what it saw of them.
#[derive(Clone, Debug)]
pub struct BoundWatch<'a> {
    bounds: &'a [Bound],
    /// Each bound's variable in the point model's values, if it has it (scalar only).
    at: Vec<Option<usize>>,
    /// What was seen, per bound.
    pub seen: Vec<Excursion>,
}

impl<'a> BoundWatch<'a> {
    /// Resolves `bounds` on the point model `core`.
    pub fn new(bounds: &'a [Bound], core: &ModelCore) -> Self {
        let at: Vec<Option<usize>> = bounds
            .iter()
            .map(|b| {
                core.resolve(&b.name)
                    .ok()
                    .filter(|r| r.size == 1)
                    .map(|r| core.global_range(&r).start)
            })
            .collect();
        let seen = at
            .iter()
            .map(|a| Excursion {
                checked: a.is_some(),
                ..Default::default()
            })
            .collect();
        Self { bounds, at, seen }
    }

    /// Checks every bound on the model as settled at time `t`, the end of a sub-step of `h`.
    pub fn observe(&mut self, core: &ModelCore, t: f64, h: f64) {
        for ((b, at), seen) in self.bounds.iter().zip(&self.at).zip(&mut self.seen) {
            let Some(g) = *at else { continue };
            let value = core.values[g];
            let e = b.excursion(value);
            seen.consider(e, value, t);
            if e > b.tolerance {
                seen.time_outside += h;
                seen.first_outside_at.get_or_insert(t);
            }
        }
    }
}

/// The report of `bounds` with what a replay saw of them (`seen`, one per bound), by name in
/// two groups: `states` and `path_constraints`. A bound not checked (its variable is not a
/// scalar of the point model, or the replay failed) has every figure null.
pub fn report(bounds: &[Bound], seen: &[Excursion]) -> serde_json::Value {
    let mut states = serde_json::Map::new();
    let mut path = serde_json::Map::new();
    for (b, s) in bounds.iter().zip(seen) {
        let finite = |v: f64| v.is_finite().then_some(v);
        // an unchecked bound has every figure a caller may read, as null
        let seen = |v: Option<f64>| v.filter(|_| s.checked);
        let entry = json!({
            "lower": finite(b.lower),
            "upper": finite(b.upper),
            "tolerance": b.tolerance,
            "worst_excursion": seen(finite(s.worst)),
            "worst_value": seen(finite(s.worst_value)),
            "worst_at_s": seen(s.worst_at),
            "first_outside_s": seen(s.first_outside_at),
            "time_outside_s": seen(Some(s.time_outside)),
            "held": s.checked.then_some(s.first_outside_at.is_none()),
            "checked": s.checked,
        });
        match b.kind {
            BoundKind::State => states.insert(b.name.clone(), entry),
            BoundKind::PathConstraint => path.insert(b.name.clone(), entry),
        };
    }
    json!({"states": states, "path_constraints": path})
}

/// One line naming the bounds a replay's [`report`] says were left, or saying none was.
pub fn summary(report: &serde_json::Value) -> String {
    let entries: Vec<(&String, &serde_json::Value)> = ["states", "path_constraints"]
        .iter()
        .filter_map(|group| report[*group].as_object())
        .flat_map(|m| m.iter())
        .collect();
    let left: Vec<String> = entries
        .iter()
        .filter(|(_, e)| e["held"] == json!(false))
        .map(|(name, e)| {
            format!(
                "{name} {:.1} s outside, worst {:.4e} past at t = {:.0} s",
                e["time_outside_s"].as_f64().unwrap_or(f64::NAN),
                e["worst_excursion"].as_f64().unwrap_or(f64::INFINITY),
                e["worst_at_s"].as_f64().unwrap_or(f64::NAN)
            )
        })
        .collect();
    if left.is_empty() {
        let checked = entries
            .iter()
            .filter(|(_, e)| e["held"] == json!(true))
            .count();
        format!("every bound held between the nodes ({checked} checked)")
    } else {
        format!("bounds left between the nodes: {}", left.join("; "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn excursion_measures_the_distance_outside() {
        let b = Bound::new("w", BoundKind::PathConstraint, 0.0, 0.5, None);
        assert_eq!(b.excursion(0.125), -0.125);
        assert_eq!(b.excursion(0.75), 0.25);
        assert_eq!(b.excursion(-0.5), 0.5);
        assert_eq!(b.excursion(f64::NAN), f64::INFINITY);
        assert_eq!(b.tolerance, 5e-7);
        // a bound at zero with a scale takes its tolerance from the scale
        let p = Bound::new(
            "P",
            BoundKind::PathConstraint,
            0.0,
            f64::INFINITY,
            Some(1e3),
        );
        assert_eq!(p.tolerance, 1e-3);
        let z = Bound::new("z", BoundKind::State, 0.0, f64::INFINITY, None);
        assert_eq!(z.tolerance, 1e-12);
    }

    #[test]
    fn merging_keeps_the_worst_the_first_and_the_total() {
        let mut a = Excursion {
            worst: 0.1,
            worst_value: 0.6,
            worst_at: Some(1.0),
            first_outside_at: Some(0.5),
            time_outside: 2.0,
            checked: true,
        };
        let b = Excursion {
            worst: 0.3,
            worst_value: 0.8,
            worst_at: Some(9.0),
            first_outside_at: Some(8.0),
            time_outside: 1.5,
            checked: true,
        };
        a.merge(&b);
        assert_eq!((a.worst, a.worst_value, a.worst_at), (0.3, 0.8, Some(9.0)));
        assert_eq!(a.first_outside_at, Some(0.5));
        assert_eq!(a.time_outside, 3.5);
    }

    #[test]
    fn the_summary_names_the_bounds_left() {
        let bounds = [
            Bound::new("gamma", BoundKind::State, -0.1, 0.1, Some(0.1)),
            Bound::new(
                "radius2",
                BoundKind::PathConstraint,
                f64::NEG_INFINITY,
                9.0,
                None,
            ),
        ];
        let left = Excursion {
            worst: 0.02,
            worst_value: 0.12,
            worst_at: Some(300.0),
            first_outside_at: Some(290.0),
            time_outside: 15.0,
            checked: true,
        };
        let held = Excursion {
            worst: -0.5,
            worst_value: 8.5,
            worst_at: Some(10.0),
            checked: true,
            ..Default::default()
        };
        let r = report(&bounds, &[left.clone(), held.clone()]);
        assert_eq!(r["states"]["gamma"]["held"], false);
        assert_eq!(
            r["path_constraints"]["radius2"]["lower"],
            serde_json::Value::Null
        );
        let line = summary(&r);
        assert!(line.contains("gamma 15.0 s outside"), "{line}");
        assert!(!line.contains("radius2"), "{line}");
        let r = report(&bounds, &[held.clone(), held]);
        assert_eq!(
            summary(&r),
            "every bound held between the nodes (2 checked)"
        );
    }
}
