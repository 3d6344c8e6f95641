//! The receding horizon's accuracy check: the stitched day's held controls flown again by
//! [`super::replay`], open loop and, with a tracking autopilot, closed loop
//! ([`super::replay_tracking`]), each compared with the collocation at every step boundary.

use super::Problem;
use serde_json::json;

/// The replay's lines: its end differences, the bounds it left between the nodes, and, when
/// it was also flown tracked, the same for that flight and the autopilot's corrections.
pub fn summary(check: &serde_json::Value) -> String {
    if let Some(e) = check.get("error").and_then(|e| e.as_str()) {
        return e.to_string();
    }
    let mut parts = Vec::new();
    for group in ["states", "outputs"] {
        if let Some(m) = check.get(group).and_then(|g| g.as_object()) {
            for (name, v) in m {
                parts.push(format!(
                    "{name} {:+.4e}",
                    v["difference"].as_f64().unwrap_or(f64::NAN)
                ));
            }
        }
    }
    let mut lines = format!(
        "end differences (replayed − collocation): {}\nreplay: {}",
        parts.join(", "),
        super::replay_bounds::summary(&check["bounds"])
    );
    if let Some(tracked) = check.get("tracked") {
        lines.push_str("\ntracked replay: ");
        lines.push_str(&summary(tracked).replace("\nreplay: ", "\ntracked replay: "));
        lines.push_str("\ntracked replay: ");
        lines.push_str(&super::replay_tracking::summary(&tracked["tracking"]));
    }
    lines
}

/// Replays the flown steps' held controls and compares the replay with the collocation at
/// every step boundary: for each state and output, the end values, their difference and the
/// largest difference on the way. A control that is not held per step is an error entry.
/// With tracking laws, the flight under them is compared the same way, in `tracked`.
pub fn replay_check(
    problem: &Problem,
    names: &[(String, usize, bool)],
    stitched: &[Vec<f64>],
    per: usize,
    settings: &crate::spec::ReplaySpec,
) -> serde_json::Value {
    let substeps = settings.substeps;
    let Some(phase) = problem.original.phase.as_ref() else {
        return json!({"error": "no phase"});
    };
    let states = phase.states.len();
    // the flown steps: the first state's finite end nodes
    let flown = stitched
        .first()
        .and_then(|v| v.iter().rposition(|x| x.is_finite()))
        .map_or(0, |k| k / per);
    let mut schedule = indexmap::IndexMap::new();
    for (j, (control, spec)) in phase.controls.iter().enumerate() {
        if !spec.hold {
            return json!({"error": format!("the replay needs held controls; `{control}` is not held")});
        }
        let values = &stitched[states + j];
        schedule.insert(control.clone(), values[..flown.min(values.len())].to_vec());
    }
    // an output the replay follows: its mean over each step's nodes after the first
    let core = &problem.model.core;
    let mut solve = Vec::new();
    for (output, control) in &settings.solve {
        let Ok(v) = core.resolve(output) else {
            return json!({"error": format!("the replay follows `{output}`, which is not a variable of the phase")});
        };
        if !phase.controls.contains_key(control) {
            return json!({"error": format!("the replay solves for `{control}`, which is not a control")});
        }
        let values = &core.values[core.global_range(&v)];
        let means: Vec<f64> = (0..flown)
            .map(|k| {
                let nodes = values.get(k * per + 1..=(k + 1) * per).unwrap_or(&[]);
                nodes.iter().sum::<f64>() / nodes.len().max(1) as f64
            })
            .collect();
        solve.push((output.clone(), control.clone(), means));
    }
    // the collocation's states at the step boundaries, where a restarted replay starts again
    let boundary_states: indexmap::IndexMap<String, Vec<f64>> = names
        .iter()
        .take(states)
        .zip(stitched)
        .map(|((name, _, _), column)| {
            let at: Vec<f64> = (0..=flown)
                .map(|b| column.get(b * per).copied().unwrap_or(f64::NAN))
                .collect();
            (name.clone(), at)
        })
        .collect();
    let restarts = settings.restart_every.map(|every| super::replay::Restarts {
        every,
        states: &boundary_states,
    });
    let bounds = super::replay_bounds::phase_bounds(problem);
    let laws = match tracking_laws(problem, settings) {
        Ok(laws) => laws,
        Err(e) => return json!({ "error": e }),
    };
    // the tracking autopilot's plan: every variable its gains read, at every flown node (a
    // state's stitched column, or an output's values over the whole phase)
    let mut node_states: indexmap::IndexMap<String, Vec<f64>> = indexmap::IndexMap::new();
    for (name, _) in laws.iter().flat_map(|l| &l.gains) {
        let column = match names.iter().take(states).position(|n| &n.0 == name) {
            Some(k) => stitched[k].as_slice(),
            None => match core.resolve(name) {
                Ok(v) if core.global_range(&v).len() == stitched[0].len() => {
                    &core.values[core.global_range(&v)]
                }
                _ => {
                    return json!({"error": format!("the replay tracks `{name}`, which has no value at every node of the phase")})
                }
            },
        };
        let end = (flown * per + 1).min(column.len());
        node_states.insert(name.clone(), column[..end].to_vec());
    }
    let (tau, block) = super::replay_tracking::step_nodes(&phase.transcription);
    let tracking = super::replay_tracking::Tracking {
        nodes: &node_states,
        tau,
        block,
        laws,
    };
    let fly = |tracked: Option<&super::replay_tracking::Tracking>| {
        let laws = tracked.map_or(&[][..], |t| &t.laws[..]);
        let replayed = match super::replay::replay(
            &problem.original,
            &problem.source,
            &problem.registry,
            &schedule,
            &solve,
            substeps,
            restarts,
            &bounds,
            tracked,
        ) {
            Ok(r) => r,
            Err(e) => {
                // every figure a caller may read is there, as null (NaN), beside the reason
                let blank = |list: Vec<String>| -> serde_json::Map<String, serde_json::Value> {
                    list.into_iter()
                    .map(|n| (n, json!({"collocation": null, "replayed": null, "difference": null, "max_abs_difference": null})))
                    .collect()
                };
                let state_names = names.iter().take(states).map(|n| n.0.clone()).collect();
                let unchecked = vec![super::replay_bounds::Excursion::default(); bounds.len()];
                return json!({
                    "error": e,
                    "states": blank(state_names),
                    "outputs": blank(problem.spec.outputs.clone()),
                    "bounds": super::replay_bounds::report(&bounds, &unchecked),
                    "tracking": super::replay_tracking::report(laws, &vec![Default::default(); laws.len()]),
                });
            }
        };
        // the end difference of each window between restarts, summed (the end difference itself
        // without restarts)
        let compare = |replay: &[f64], at_boundary: &dyn Fn(usize) -> Option<f64>| {
            let mut largest = 0.0f64;
            let mut accumulated = 0.0;
            let mut end = json!(null);
            for (k, &r) in replay.iter().enumerate() {
                if let Some(c) = at_boundary(k) {
                    largest = largest.max((r - c).abs());
                    if replayed.restarts.binary_search(&k).is_ok() {
                        accumulated += r - c;
                    }
                    end = json!({"collocation": c, "replayed": r, "difference": r - c});
                }
            }
            if let Some(e) = end.as_object_mut() {
                let last = e["difference"].as_f64().unwrap_or(f64::NAN);
                e.insert("max_abs_difference".into(), json!(largest));
                e.insert("accumulated_difference".into(), json!(accumulated + last));
            }
            end
        };
        let mut state_checks = serde_json::Map::new();
        for (k, (name, _, _)) in names.iter().take(states).enumerate() {
            if let Some(r) = replayed.states.get(name) {
                let column = &stitched[k];
                state_checks.insert(name.clone(), compare(r, &|b| column.get(b * per).copied()));
            }
        }
        let mut output_checks = serde_json::Map::new();
        for (name, r) in &replayed.outputs {
            let Ok(v) = core.resolve(name) else { continue };
            let values = &core.values[core.global_range(&v)];
            if values.len() != stitched[0].len() {
                continue;
            }
            output_checks.insert(name.clone(), compare(r, &|b| values.get(b * per).copied()));
        }
        json!({
            "substeps": substeps,
            "restarts": replayed.restarts.len(),
            "steps": flown,
            "until_s": replayed.time.last(),
            "states": state_checks,
            "outputs": output_checks,
            "bounds": super::replay_bounds::report(&bounds, &replayed.excursions),
            "tracking": super::replay_tracking::report(laws, &replayed.corrections),
        })
    };
    let mut check = fly(None);
    if !tracking.laws.is_empty() {
        let tracked = fly(Some(&tracking));
        if let Some(c) = check.as_object_mut() {
            c.insert("tracked".into(), tracked);
        }
    }
    check
}

/// The replay's tracking laws, each control's bounds read off the phase's NLP (the file's
/// names are checked when the problem is built).
fn tracking_laws(
    problem: &Problem,
    settings: &crate::spec::ReplaySpec,
) -> Result<Vec<super::replay_tracking::Law>, String> {
    settings
        .track
        .iter()
        .map(|(control, law)| {
            // a held control's design variable is its per-segment values
            let held = format!("{control}_segments");
            let d = problem
                .targets
                .design
                .iter()
                .find(|d| d.name == held)
                .ok_or_else(|| {
                    format!("the replay tracks `{control}`, which is not a held control")
                })?;
            Ok(super::replay_tracking::Law {
                control: control.clone(),
                gains: law.gains.iter().map(|(s, g)| (s.clone(), *g)).collect(),
                lower: d
                    .lower
                    .first()
                    .copied()
                    .unwrap_or(f64::NEG_INFINITY)
                    .max(law.lower.unwrap_or(f64::NEG_INFINITY)),
                upper: d
                    .upper
                    .first()
                    .copied()
                    .unwrap_or(f64::INFINITY)
                    .min(law.upper.unwrap_or(f64::INFINITY)),
                protect: law
                    .protect
                    .iter()
                    .map(|(output, e)| {
                        (
                            output.clone(),
                            e.lower.unwrap_or(f64::NEG_INFINITY),
                            e.upper.unwrap_or(f64::INFINITY),
                        )
                    })
                    .collect(),
            })
        })
        .collect()
}
