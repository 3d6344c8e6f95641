//! The `gauss_seidel` driver over scenarios: a fixed point between whole problem files.
//!
//! Each sweep runs the file's scenarios in order (see [`super::scenario`]); each reads the
//! quantities the ones before it left and adds its own. Sweeps repeat until one changes every
//! quantity named in `driver.coupling` (every numeric quantity when that is empty) by less than
//! `tolerance`, relative to `max(1, |value|)`, with every scenario converged, or until
//! `max_iterations`. A scenario that cannot run (its file does not load, a result is missing)
//! stops the driver as `failed`, with the sweeps so far in the report: later scenarios would
//! otherwise run on stale values. A scenario that runs and fails (a receding horizon that stopped
//! at a horizon) stops the driver as `failed` too, unless `continue_after_failure`. One that
//! runs but does not converge is recorded with its status, and the driver cannot report
//! `converged` after it: `failed` when a scenario failed in the last sweep (when the sweeps go
//! on after failures), `max_iterations` when one stopped at its own limit.
//!
//! `metrics` holds every quantity after the last sweep (lists too), `metrics.iterations` the
//! numeric ones and each scenario's status and time per sweep, and `metrics.scenarios` each
//! scenario's own metrics from the last sweep. The time series is `timeseries_from`'s.

use super::report::{Report, TimeSeries};
use super::scenario::Quantities;
use super::{mdf, Problem, RunOptions};
use crate::spec::GaussSeidelDriverSpec;
use serde_json::{json, Value};

/// The largest relative change of the `watched` quantities (all numeric ones when empty), by
/// the design-variable sweeps' own measure; a quantity without a value on either side (the
/// first sweep) has changed without bound.
fn change(before: &Quantities, after: &Quantities, watched: &[String]) -> f64 {
    let values = |q: &Quantities, name: &str| {
        q.get(name)
            .and_then(super::scenario::numbers)
            .unwrap_or_else(|| vec![f64::NAN])
    };
    let names: Vec<&String> = if watched.is_empty() {
        after
            .iter()
            .filter(|(_, v)| v.is_number() || v.is_array())
            .map(|(k, _)| k)
            .collect()
    } else {
        watched.iter().collect()
    };
    let mut worst: f64 = 0.0;
    for name in names {
        let (b, a) = (values(before, name), values(after, name));
        if a.len() != b.len() || a.iter().chain(&b).any(|v| !v.is_finite()) {
            return f64::INFINITY;
        }
        worst = worst.max(super::gauss_seidel::relative_change(&b, &a));
    }
    worst
}

/// The quantities that are numbers, for the per-sweep record and the metrics.
fn scalars(q: &Quantities) -> serde_json::Map<String, Value> {
    q.iter()
        .filter(|(_, v)| v.is_number() || v.is_null())
        .map(|(k, v)| (k.clone(), v.clone()))
        .collect()
}

/// Evaluates the summary formulas over the final quantities and the first sweep's (as
/// `first_NAME`), in order, each seeing the ones before it (a dotted name `a.b` as `a_b`). A formula that cannot be evaluated
/// (a quantity the run never reached) is null, with the reason in the second list.
fn summarize(
    formulas: &indexmap::IndexMap<String, String>,
    last: &Quantities,
    first: Option<&Quantities>,
) -> (serde_json::Map<String, Value>, Vec<String>) {
    let mut q = last.clone();
    for (k, v) in first.into_iter().flatten() {
        q.insert(format!("first_{k}"), v.clone());
    }
    let mut out = serde_json::Map::new();
    let mut errors = Vec::new();
    for (name, text) in formulas {
        let flat = name.replace('.', "_");
        let value = super::scenario::parse_formula(&flat, text)
            .and_then(|e| super::scenario::evaluate(&e, &q))
            .unwrap_or_else(|e| {
                errors.push(format!("driver.summary.{name}: {e}"));
                Value::Null
            });
        q.insert(flat, value.clone());
        insert_dotted(&mut out, name, value);
    }
    (out, errors)
}

/// Inserts `value` at a dotted `name`, making the objects on the way (`a.b` is `{a: {b: …}}`);
/// a plain value already where an object is needed is replaced by the object.
fn insert_dotted(map: &mut serde_json::Map<String, Value>, name: &str, value: Value) {
    match name.split_once('.') {
        None => {
            map.insert(name.to_string(), value);
        }
        Some((head, rest)) => {
            let slot = map
                .entry(head.to_string())
                .or_insert_with(|| Value::Object(Default::default()));
            if !slot.is_object() {
                *slot = Value::Object(Default::default());
            }
            if let Value::Object(inner) = slot {
                insert_dotted(inner, rest, value);
            }
        }
    }
}

/// Runs the sweeps over the scenarios.
pub fn run(problem: &mut Problem, gs: &GaussSeidelDriverSpec, options: &RunOptions) -> Report {
    let subs = problem.subproblems.clone();
    let registry = problem.registry.clone();
    let mut q = problem.spec.quantities.clone();
    let mut history = Vec::new();
    let mut status = "max_iterations";
    let mut message = format!("{} sweeps without a fixed point", gs.max_iterations);
    let mut model_evaluations = 0;
    let mut sweeps = 0;
    let mut sweep_timeseries = Vec::new();
    let mut scenario_metrics = serde_json::Map::new();
    if let Some(name) = &gs.timeseries_from {
        if !subs.iter().any(|s| &s.name == name) {
            let names: Vec<&str> = subs.iter().map(|s| s.name.as_str()).collect();
            let r = mdf::base_report(
                problem,
                "none",
                "failed",
                format!(
                    "driver.timeseries_from: no scenario `{name}`{}",
                    crate::error::did_you_mean(&crate::error::suggest(name, names))
                ),
            );
            return r;
        }
    }
    // the quantities after the first sweep, for the summary's `first_NAME`
    let mut first: Option<Quantities> = None;
    'sweeps: for iteration in 1..=gs.max_iterations {
        sweeps = iteration;
        let before = q.clone();
        let mut records = Vec::new();
        let mut all_converged = true;
        let mut any_failed = false;
        // the time series this sweep drew (the last wanted scenario's)
        let mut this_sweep: Option<TimeSeries> = None;
        for sub in &subs {
            let Some(scenario) = &sub.scenario else {
                continue;
            };
            if options.verbose {
                println!(
                    "gauss_seidel sweep {iteration}/{}  scenario `{}` ({})",
                    gs.max_iterations, scenario.name, scenario.file
                );
            }
            let start = std::time::Instant::now();
            // why the sweeps stop after this scenario, if they do (the message's tail)
            let stop = match scenario.run(&mut q, &registry, options) {
                Ok(report) => {
                    all_converged &= report.status == "converged";
                    any_failed |= report.status == "failed";
                    model_evaluations += report.counts.model_evaluations;
                    let seconds = start.elapsed().as_secs_f64();
                    if options.verbose {
                        println!(
                            "gauss_seidel sweep {iteration}/{}  scenario `{}`: {} in {seconds:.1} s ({})",
                            gs.max_iterations, scenario.name, report.status, report.message
                        );
                    }
                    records.push(json!({
                        "name": scenario.name,
                        "status": report.status,
                        "message": report.message,
                        "iterations": report.iterations,
                        "objective": report.objective.as_ref().map(|o| o.value),
                        "wall_time_s": seconds,
                    }));
                    let wanted = gs.timeseries_from.as_ref().is_none_or(|n| n == &sub.name);
                    if wanted && report.timeseries.is_some() {
                        this_sweep = report.timeseries.clone();
                    }
                    scenario_metrics.insert(scenario.name.clone(), report.metrics);
                    let broken = matches!(report.status.as_str(), "failed" | "infeasible");
                    (broken && !gs.continue_after_failure).then(|| {
                        format!(
                            " failed: {} (the sweeps stop here; `driver.continue_after_failure: \
                             true` goes on)",
                            report.message
                        )
                    })
                }
                Err(e) => {
                    records
                        .push(json!({ "name": scenario.name, "status": "failed", "message": e }));
                    Some(format!(": {e}"))
                }
            };
            if let Some(why) = stop {
                history.push(json!({
                    "iteration": iteration,
                    "subproblems": records,
                    "quantities": scalars(&q),
                }));
                status = "failed";
                message = format!("sweep {iteration}, scenario `{}`{why}", scenario.name);
                // what this sweep flew before the failure is still the run's time series
                sweep_timeseries.extend(this_sweep);
                break 'sweeps;
            }
        }
        sweep_timeseries.extend(this_sweep);
        if first.is_none() {
            first = Some(q.clone());
        }
        let change = change(&before, &q, &gs.coupling);
        history.push(json!({
            "iteration": iteration,
            "change": if change.is_finite() { json!(change) } else { Value::Null },
            "subproblems": records,
            "quantities": scalars(&q),
        }));
        if options.verbose {
            println!(
                "gauss_seidel sweep {iteration}/{}  change {change:.3e}",
                gs.max_iterations
            );
        }
        if all_converged && change < gs.tolerance {
            status = "converged";
            message = format!(
                "a sweep changed the quantities by {change:.2e} (< {:.1e}) after {iteration} sweeps",
                gs.tolerance
            );
            break;
        }
        if any_failed && iteration == gs.max_iterations {
            status = "failed";
            message = "a scenario failed in the last sweep".into();
        } else if !all_converged && iteration == gs.max_iterations {
            message = format!(
                "{} sweeps without a fixed point, and a scenario stopped at its own limit in the last",
                gs.max_iterations
            );
        }
    }
    let mut report = mdf::base_report(problem, "none", status, message);
    report.iterations = sweeps;
    report.counts.model_evaluations = model_evaluations;
    // every quantity, lists too, so that a file including this one can read them back
    let mut metrics: serde_json::Map<String, Value> =
        q.iter().map(|(k, v)| (k.clone(), v.clone())).collect();
    let (summary, errors) = summarize(&gs.summary, &q, first.as_ref());
    metrics.extend(summary);
    if !errors.is_empty() {
        metrics.insert("summary_errors".into(), json!(errors));
    }
    metrics.insert("iterations".into(), Value::Array(history));
    metrics.insert(
        "subproblems".into(),
        json!(subs.iter().map(|s| s.name.clone()).collect::<Vec<_>>()),
    );
    metrics.insert("scenarios".into(), Value::Object(scenario_metrics));
    report.metrics = Value::Object(metrics);
    report.timeseries = sweep_timeseries.last().cloned();
    report.sweep_timeseries = sweep_timeseries;
    report
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn change_watches_named_quantities_and_counts_a_first_value_as_unbounded() {
        let mut a = Quantities::new();
        a.insert("m".into(), json!(100.0));
        a.insert("v".into(), json!([0.1, 0.2]));
        let mut b = a.clone();
        b.insert("m".into(), json!(101.0));
        assert_eq!(change(&a, &b, &["m".into()]), 0.01);
        assert_eq!(change(&a, &b, &["v".into()]), 0.0);
        assert_eq!(change(&a, &b, &[]), 0.01);
        b.insert("new".into(), json!(1.0));
        assert_eq!(change(&a, &b, &[]), f64::INFINITY);
    }

    #[test]
    fn dotted_summary_names_nest_into_objects() {
        let mut q = Quantities::new();
        q.insert("Kv".into(), json!(0.5));
        q.insert("chord".into(), json!([0.1, 0.2]));
        let formulas: indexmap::IndexMap<String, String> = [
            ("propulsion.Kv", "Kv"),
            ("propulsion.blade.chord", "chord"),
            ("doubled", "2*propulsion_Kv"),
        ]
        .into_iter()
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .collect();
        let (out, errors) = summarize(&formulas, &q, None);
        assert!(errors.is_empty(), "{errors:?}");
        assert_eq!(
            Value::Object(out),
            json!({ "propulsion": { "Kv": 0.5, "blade": { "chord": [0.1, 0.2] } }, "doubled": 1 })
        );
    }
}
