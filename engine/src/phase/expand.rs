//! From a phase to components, design variables, constraints and an objective.

use super::transcription::{self, Grid};
use crate::error::{Location, SetupError};
use crate::spec::{
    guess_values, ComponentSpec, ConstraintSpec, DesignVariableSpec, DriverSpec, DurationSpec,
    Guess, MonolithicStart, ObjectiveOptions, ObjectiveSpec, PhaseSpec, ProblemSpec,
    TranscriptionSpec, ValueSpec, Values,
};
use crate::yaml::SourceMap;
use serde_json::json;

/// What the report and the time series need to know about an expanded phase.
#[derive(Clone, Debug, PartialEq)]
pub struct PhaseLayout {
    /// Number of nodes.
    pub nodes: usize,
    /// Normalized node times.
    pub tau: Vec<f64>,
    /// Columns of the time series: `time`, the states, the controls.
    pub columns: Vec<String>,
    /// States and the outputs that are their rates (for checks).
    pub rates: Vec<(String, String)>,
}

fn bad(map: &SourceMap, path: &str, message: String) -> SetupError {
    SetupError::Invalid {
        location: map.locate(path),
        component: None,
        message,
    }
}

fn grid(t: &TranscriptionSpec, map: &SourceMap) -> Result<Grid, SetupError> {
    let (segments, g) = match *t {
        TranscriptionSpec::Trapezoidal { segments, .. } => {
            (segments, transcription::trapezoidal(segments.max(1)))
        }
        TranscriptionSpec::HermiteSimpson { segments, .. } => {
            (segments, transcription::hermite_simpson(segments.max(1)))
        }
        TranscriptionSpec::Radau {
            segments,
            order,
            elements,
            ..
        } => {
            if !(1..=12).contains(&order) {
                return Err(bad(
                    map,
                    "phase.transcription.order",
                    format!("Radau order must be between 1 and 12, found {order}"),
                ));
            }
            if elements == 0 {
                return Err(bad(
                    map,
                    "phase.transcription.elements",
                    "a segment needs at least one collocation element, found 0".into(),
                ));
            }
            // the segments' elements side by side: a segment is `elements` equal elements,
            // and the held controls (one value per segment) span them all
            (
                segments,
                transcription::radau(segments.max(1) * elements, order),
            )
        }
    };
    if segments == 0 {
        return Err(bad(
            map,
            "phase.transcription.segments",
            "a phase needs at least one segment, found 0".into(),
        ));
    }
    Ok(g)
}

fn bounds_check(
    map: &SourceMap,
    path: &str,
    name: &str,
    lower: &[f64],
    upper: &[f64],
) -> Result<(), SetupError> {
    if let Some(k) = (0..lower.len()).find(|&k| lower[k] > upper[k]) {
        return Err(bad(
            map,
            path,
            format!(
                "`{name}`: lower bound {} is above upper bound {} (node {k}); check its bounds against its fixed initial or final value",
                lower[k], upper[k]
            ),
        ));
    }
    Ok(())
}

/// Adds `phase.between` for state `name` and the constraint that its collocation polynomial
/// keeps the state's bounds at `bound_points` points inside each element.
fn between(
    spec: &mut ProblemSpec,
    map: &SourceMap,
    transcription: &TranscriptionSpec,
    tau: &[f64],
    name: &str,
    s: &crate::spec::StateSpec,
) -> Result<(), SetupError> {
    if s.lower.is_none() && s.upper.is_none() {
        return Err(bad(
            map,
            &format!("phase.states.{name}.bound_points"),
            format!("state `{name}` has no bounds to keep between the nodes"),
        ));
    }
    // the node intervals of one element polynomial
    let block = match *transcription {
        TranscriptionSpec::Trapezoidal { .. } => 1,
        TranscriptionSpec::HermiteSimpson { .. } => 2,
        TranscriptionSpec::Radau { order, .. } => order,
    };
    let rows = transcription::interior_points(tau, block, s.bound_points);
    spec.components.push(ComponentSpec {
        name: format!("phase_between_{name}"),
        kind: "phase.between".into(),
        options: json!({ "state": name, "units": s.units, "rows": rows }),
        promotes: vec!["*".into()],
        nodes: None,
        origin: Some("phase".into()),
    });
    spec.constraints.insert(
        format!("{name}_between"),
        ConstraintSpec {
            lower: s.lower.map(Values::One),
            upper: s.upper.map(Values::One),
            reference: span(s.reference, s.ref0).map(Values::One),
            ..Default::default()
        },
    );
    Ok(())
}

/// Expands the problem's phase (if any) in place; returns the phase's layout.
pub fn expand(spec: &mut ProblemSpec, map: &SourceMap) -> Result<Option<PhaseLayout>, SetupError> {
    let Some(phase) = spec.phase.take() else {
        return Ok(None);
    };
    let phase: PhaseSpec = phase;
    if phase.states.is_empty() {
        return Err(bad(
            map,
            "phase.states",
            "a phase needs at least one state".into(),
        ));
    }
    let g = grid(&phase.transcription, map)?;
    let n = g.tau.len();
    let last = n - 1;

    for (j, c) in phase.components.iter().enumerate() {
        let mut c = c.clone();
        c.nodes = Some(n);
        c.origin = Some(format!("phase.components[{j}]"));
        if c.promotes.is_empty() {
            c.promotes = vec!["*".into()];
        }
        spec.components.push(c);
    }
    let builtin = |name: &str, kind: &str, options: serde_json::Value| ComponentSpec {
        name: name.into(),
        kind: kind.into(),
        options,
        promotes: vec!["*".into()],
        nodes: None,
        origin: Some("phase".into()),
    };
    spec.components.push(builtin(
        "phase_time",
        "phase.time",
        json!({ "tau": g.tau, "initial_time": phase.initial_time }),
    ));
    let states: Vec<_> = phase
        .states
        .iter()
        .map(|(name, s)| json!({ "state": name, "rate": s.rate, "units": s.units }))
        .collect();
    spec.components.push(builtin(
        "phase_collocation",
        "phase.collocation",
        json!({ "states": states, "a": g.a, "b": g.b }),
    ));

    let duration_guess = match phase.duration {
        DurationSpec::Fixed(v) => v,
        DurationSpec::Free { initial, .. } => initial,
    };
    match phase.duration {
        DurationSpec::Fixed(v) => {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(
                    map,
                    "phase.duration",
                    format!("the duration must be positive, found {v}"),
                ));
            }
            spec.inputs
                .insert("duration".into(), ValueSpec::Plain(Values::One(v)));
        }
        DurationSpec::Free {
            lower,
            upper,
            initial,
            reference,
        } => {
            if !(lower > 0.0 && lower <= initial && initial <= upper) {
                return Err(bad(
                    map,
                    "phase.duration",
                    format!("the duration needs 0 < lower ≤ initial ≤ upper, found {lower}, {initial}, {upper}"),
                ));
            }
            if let Some(r) = reference.filter(|r| !(r.is_finite() && *r > 0.0)) {
                return Err(bad(
                    map,
                    "phase.duration.ref",
                    format!("the duration's scaling reference must be positive, found {r}"),
                ));
            }
            spec.design_variables.insert(
                "duration".into(),
                DesignVariableSpec {
                    lower: Some(Values::One(lower)),
                    upper: Some(Values::One(upper)),
                    initial: Some(Values::One(initial)),
                    reference: reference.map(Values::One),
                    ..Default::default()
                },
            );
        }
    }

    let mut columns = vec!["time".to_string()];
    let mut rates = Vec::new();
    for (name, s) in &phase.states {
        let path = format!("phase.states.{name}");
        check_span(map, &path, "state", name, s.reference, s.ref0)?;
        if let Some(d) = s.defect_ref.filter(|d| !(d.is_finite() && *d > 0.0)) {
            return Err(bad(
                map,
                &format!("{path}.defect_ref"),
                format!("state `{name}`: `defect_ref` must be positive and finite, found {d}"),
            ));
        }
        let mut lower = vec![s.lower.unwrap_or(f64::NEG_INFINITY); n];
        let mut upper = vec![s.upper.unwrap_or(f64::INFINITY); n];
        if let Some(v) = s.initial {
            lower[0] = v;
            upper[0] = v;
        }
        if let Some(v) = s.r#final {
            lower[last] = v;
            upper[last] = v;
        }
        if s.lower.zip(s.upper).is_some_and(|(l, u)| l > u) {
            return Err(bad(
                map,
                &format!("{path}.lower"),
                format!("state `{name}`: lower bound above upper bound"),
            ));
        }
        for (which, v) in [("initial", s.initial), ("final", s.r#final)] {
            if let Some(v) = v {
                if s.lower.is_some_and(|l| v < l) || s.upper.is_some_and(|u| v > u) {
                    return Err(bad(
                        map,
                        &format!("{path}.{which}"),
                        format!("state `{name}`: its {which} value {v} is outside its bounds"),
                    ));
                }
            }
        }
        bounds_check(map, &path, name, &lower, &upper)?;
        let guess = match &s.guess {
            Some(v) => v.clone(),
            None => {
                let a = s.initial.or(s.r#final).unwrap_or(0.0);
                Guess::Ends(vec![a, s.r#final.unwrap_or(a)])
            }
        };
        let initial =
            guess_values(&guess, &g.tau, phase.initial_time, duration_guess).map_err(|m| {
                bad(
                    map,
                    &format!("{path}.guess"),
                    format!("state `{name}`: {m}"),
                )
            })?;
        spec.design_variables.insert(
            name.clone(),
            DesignVariableSpec {
                lower: Some(Values::Many(lower)),
                upper: Some(Values::Many(upper)),
                initial: Some(initial),
                reference: s.reference.map(Values::One),
                ref0: s.ref0.map(Values::One),
                ..Default::default()
            },
        );
        spec.constraints.insert(
            format!("{name}_defect"),
            ConstraintSpec {
                equals: Some(Values::One(0.0)),
                reference: s.defect_ref.or(span(s.reference, s.ref0)).map(Values::One),
                ..Default::default()
            },
        );
        if s.bound_points > 0 {
            between(spec, map, &phase.transcription, &g.tau, name, s)?;
        }
        columns.push(name.clone());
        rates.push((name.clone(), s.rate.clone()));
    }
    let segments = phase.transcription.segments().max(1);
    let per = (n - 1) / segments;
    let midpoints: Vec<f64> = (0..segments)
        .map(|k| (k as f64 + 0.5) / segments as f64)
        .collect();
    for (name, c) in &phase.controls {
        let path = format!("phase.controls.{name}");
        check_span(map, &path, "control", name, c.reference, c.ref0)?;
        // a held control is one value per segment, spread to the nodes by `phase.hold`
        let radau = matches!(phase.transcription, TranscriptionSpec::Radau { .. });
        let (dv, size, at) = if c.hold {
            let segment_of_node: Vec<usize> = (0..n)
                .map(|j| if j == 0 { 0 } else { (j - 1) / per })
                .collect();
            spec.components.push(builtin(
                &format!("phase_hold_{name}"),
                "phase.hold",
                json!({ "control": name, "units": c.units, "segments": segments,
                        "segment_of_node": segment_of_node, "input": format!("{name}_segments") }),
            ));
            (format!("{name}_segments"), segments, midpoints.as_slice())
        } else if radau {
            // Radau collocates every node but the phase's first, so a control there would
            // enter nothing but path constraints and drift free (to its one bound's barrier
            // optimum, far away): it takes the next node's value instead
            let value_of_node: Vec<usize> = (0..n).map(|j| j.saturating_sub(1)).collect();
            spec.components.push(builtin(
                &format!("phase_hold_{name}"),
                "phase.hold",
                json!({ "control": name, "units": c.units, "segments": n - 1,
                        "segment_of_node": value_of_node, "input": format!("{name}_values") }),
            ));
            (format!("{name}_values"), n - 1, &g.tau[1..])
        } else {
            (name.clone(), n, g.tau.as_slice())
        };
        let lower = vec![c.lower.unwrap_or(f64::NEG_INFINITY); size];
        let upper = vec![c.upper.unwrap_or(f64::INFINITY); size];
        bounds_check(map, &path, name, &lower, &upper)?;
        let guess = c.guess.clone().unwrap_or_else(|| {
            let mid = match (c.lower, c.upper) {
                (Some(l), Some(u)) => 0.5 * (l + u),
                (Some(l), None) => l,
                (None, Some(u)) => u,
                (None, None) => 0.0,
            };
            Guess::Ends(vec![mid])
        });
        let initial =
            guess_values(&guess, at, phase.initial_time, duration_guess).map_err(|m| {
                bad(
                    map,
                    &format!("{path}.guess"),
                    format!("control `{name}`: {m}"),
                )
            })?;
        spec.design_variables.insert(
            dv,
            DesignVariableSpec {
                lower: Some(Values::Many(lower)),
                upper: Some(Values::Many(upper)),
                initial: Some(initial),
                units: c.units.clone(),
                reference: c.reference.map(Values::One),
                ref0: c.ref0.map(Values::One),
                ..Default::default()
            },
        );
        columns.push(name.clone());
    }
    for (name, p) in &phase.parameters {
        if p.fixed {
            spec.inputs.insert(
                name.clone(),
                ValueSpec::Plain(Values::One(p.initial.unwrap_or(0.0))),
            );
        } else {
            spec.design_variables.insert(
                name.clone(),
                DesignVariableSpec {
                    lower: p.lower.map(Values::One),
                    upper: p.upper.map(Values::One),
                    initial: p.initial.map(Values::One),
                    ..Default::default()
                },
            );
        }
    }
    for (kind, list, size) in [
        ("path_constraints", &phase.path_constraints, n),
        ("initial_constraints", &phase.initial_constraints, 1),
        ("final_constraints", &phase.final_constraints, 1),
    ] {
        for (name, c) in list {
            check_constraint_scaling(map, &format!("phase.{kind}.{name}"), name, size, c)?;
        }
    }
    for (name, c) in &phase.path_constraints {
        spec.constraints.insert(name.clone(), c.clone());
    }
    for (name, c) in &phase.initial_constraints {
        spec.constraints.insert(format!("{name}[0]"), c.clone());
    }
    for (name, c) in &phase.final_constraints {
        spec.constraints
            .insert(format!("{name}[{last}]"), c.clone());
    }
    let o = &phase.objective;
    let (base, base_index, base_size) = match (&o.r#final, &o.integral) {
        (Some(v), None) => (v.clone(), last, n),
        (None, Some(l)) => (format!("{l}_integral"), 0, 1),
        _ => (String::new(), 0, 0),
    };
    let mut name = match (&o.r#final, &o.integral) {
        (Some(v), None) => format!("{v}[{last}]"),
        (None, Some(l)) => {
            spec.components.push(builtin(
                "phase_integral",
                "phase.quadrature",
                json!({ "integrand": l, "weights": g.weights }),
            ));
            format!("{l}_integral")
        }
        _ => {
            return Err(bad(
                map,
                "phase.objective",
                "a phase objective names exactly one of `final` or `integral`".into(),
            ))
        }
    };
    let penalties: Vec<(String, f64)> = phase
        .controls
        .iter()
        .filter_map(|(c, spec)| spec.rate_penalty.map(|w| (c.clone(), w)))
        .collect();
    if let Some((c, w)) = penalties
        .iter()
        .find(|(_, w)| !(w.is_finite() && *w >= 0.0))
    {
        return Err(bad(
            map,
            &format!("phase.controls.{c}.rate_penalty"),
            format!("the rate penalty of `{c}` must be a nonnegative number, found {w}"),
        ));
    }
    let base_units = match o.r#final.as_deref() {
        Some("time") => Some("s".to_string()),
        Some(v) => phase.states.get(v).and_then(|s| s.units.clone()),
        None => None,
    };
    if !penalties.is_empty() {
        for (c, w) in &penalties {
            spec.components.push(builtin(
                &format!("phase_rate_penalty_{c}"),
                "phase.rate_penalty",
                json!({ "control": c, "weight": w, "tau": g.tau }),
            ));
        }
        let names: Vec<&String> = penalties.iter().map(|(c, _)| c).collect();
        spec.components.push(builtin(
            "phase_objective",
            "phase.objective",
            json!({ "base": base, "base_index": base_index, "base_size": base_size,
                    "base_units": base_units, "penalties": names, "nodes": g.tau.len() }),
        ));
        name = "phase_objective".into();
    }
    spec.objective = Some(ObjectiveSpec::Full(ObjectiveOptions {
        name,
        scaler: None,
        reference: o.reference,
        maximize: o.maximize,
    }));
    if spec.driver == DriverSpec::Analysis {
        spec.driver = DriverSpec::Monolithic {
            initialize: MonolithicStart::Defaults,
            explicit_outputs: Default::default(),
        };
    }
    Ok(Some(PhaseLayout {
        nodes: n,
        tau: g.tau,
        columns,
        rates,
    }))
}

/// Where a phase state's rate is declared (for "no such output" errors).
pub(crate) fn rate_location(map: &SourceMap, state: &str) -> Location {
    map.locate(&format!("phase.states.{state}.rate"))
}

/// The scale of a difference of a quantity scaled by `ref` and `ref0` (its defects, and the
/// polynomial's values between the nodes, whose constraints take no offset): `ref − ref0`,
/// `ref` alone when there is no `ref0`, and `1 − ref0` when there is no `ref`, as OpenMDAO
/// defaults `ref` to 1.
fn span(reference: Option<f64>, ref0: Option<f64>) -> Option<f64> {
    match ref0 {
        None => reference,
        Some(z) => Some(reference.unwrap_or(1.0) - z),
    }
}

/// A phase constraint's scaling, checked by the same rule as every constraint's
/// ([`scaling`](crate::driver::targets::scaling)) over its `n` elements, but refused where it is
/// written: the expanded constraint's own check could only point at the phase as a whole.
fn check_constraint_scaling(
    map: &SourceMap,
    path: &str,
    name: &str,
    n: usize,
    c: &crate::spec::ConstraintSpec,
) -> Result<(), SetupError> {
    crate::driver::targets::scaling(n, &c.scaler, &c.adder, &c.reference, &c.ref0)
        .map(|_| ())
        .map_err(|m| {
            let at = match (&c.ref0, &c.scaler, &c.adder) {
                (Some(_), None, None) => format!("{path}.ref0"),
                _ => path.to_string(),
            };
            bad(map, &at, format!("constraint `{name}`: {m}"))
        })
}

/// A `ref0` that leaves nothing to scale by (equal to `ref`, or not finite) is refused where
/// it is written.
fn check_span(
    map: &SourceMap,
    path: &str,
    kind: &str,
    name: &str,
    reference: Option<f64>,
    ref0: Option<f64>,
) -> Result<(), SetupError> {
    match (ref0, span(reference, ref0)) {
        (Some(z), Some(d)) if !(d != 0.0 && d.is_finite() && z.is_finite()) => Err(bad(
            map,
            &format!("{path}.ref0"),
            format!(
                "{kind} `{name}`: `ref` and `ref0` must differ and be finite, found ref = {}, ref0 = {z}",
                reference.unwrap_or(1.0)
            ),
        )),
        _ => Ok(()),
    }
}
