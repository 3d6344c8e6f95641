//! The `gauss_seidel` driver: the file's sub-problems optimized in turn over one model.
//!
//! Each sub-problem owns a subset of the design variables and has its own objective,
//! constraints and optimizer (the problem's by default). It is solved by its own driver (`mdf`
//! unless it names `monolithic`) with every other design variable held at its latest value; a
//! sweep solves them all in order. Sweeps repeat until one changes every design variable and
//! every declared coupling quantity by less than `tolerance` (relative to `max(1, |value|)`)
//! with every sub-problem converged, or until `max_iterations`. With `relaxation` ω each
//! sub-problem's step is taken ω times. Every sweep is recorded in `metrics.iterations`.
//!
//! This is the point-iteration scheme of the seed paper (battery, then propulsion, then path).
//! It needs no coupling derivatives between sub-problems, and it converges to a point where each
//! sub-problem is optimal with the others fixed, which is the joint optimum only when the
//! sub-problems' objectives agree (as for Sellar's z and x).

use super::report::Report;
use super::{mdf, monolithic, Problem, RunOptions, Targets};
use crate::error::{suggest, SetupError};
use crate::model::{Model, VarRef};
use crate::spec::{DriverSpec, GaussSeidelDriverSpec, OptimizerSpec, ProblemSpec, TotalsMode};
use crate::yaml::SourceMap;
use serde_json::json;

/// A resolved sub-problem.
#[derive(Clone, Debug)]
pub struct Subproblem {
    /// Its name.
    pub name: String,
    /// Its design variables (a subset of the problem's), objective and constraints.
    pub targets: Targets,
    /// Its optimizer.
    pub optimizer: OptimizerSpec,
    /// The driver that solves it.
    pub driver: DriverSpec,
    /// For a scenario, the file it runs (then `targets` is empty and `driver` unused).
    pub scenario: Option<super::scenario::Scenario>,
}

/// Resolves the file's `subproblems` against the model.
pub fn resolve_subproblems(
    spec: &ProblemSpec,
    model: &Model,
    map: &SourceMap,
) -> Result<Vec<Subproblem>, SetupError> {
    let mut owner: indexmap::IndexMap<&str, &str> = indexmap::IndexMap::new();
    let mut out = Vec::new();
    let mut known = spec.quantities.clone();
    let scenarios = spec
        .subproblems
        .iter()
        .filter(|s| s.problem.is_some())
        .count();
    if scenarios > 0 && scenarios < spec.subproblems.len() {
        let k = spec
            .subproblems
            .iter()
            .position(|s| s.problem.is_none())
            .unwrap_or(0);
        return Err(SetupError::Invalid {
            location: map.locate(&format!("subproblems[{k}]")),
            component: None,
            message: "either every sub-problem is a scenario (`problem: FILE`) or none is; \
                      a scenario file can hold design-variable sub-problems of its own"
                .into(),
        });
    }
    for (i, sub) in spec.subproblems.iter().enumerate() {
        let here = format!("subproblems[{i}]");
        if sub.problem.is_some() {
            let scenario = super::scenario::Scenario::resolve(sub, i, map, &mut known)?;
            out.push(Subproblem {
                name: sub.name.clone(),
                targets: Targets::default(),
                optimizer: spec.optimizer.clone(),
                driver: DriverSpec::Analysis,
                scenario: Some(scenario),
            });
            continue;
        }
        if sub.design_variables.is_empty() {
            return Err(SetupError::Invalid {
                location: map.locate(&format!("{here}.design_variables")),
                component: None,
                message: format!("sub-problem `{}` owns no design variables", sub.name),
            });
        }
        let mut s = spec.clone();
        s.design_variables.clear();
        for (j, name) in sub.design_variables.iter().enumerate() {
            let at = format!("{here}.design_variables[{j}]");
            let Some(d) = spec.design_variables.get(name) else {
                return Err(SetupError::Unknown {
                    location: map.locate(&at),
                    what: format!("design variable of sub-problem `{}`", sub.name),
                    name: name.clone(),
                    suggestions: suggest(name, spec.design_variables.keys().map(|k| k.as_str())),
                });
            };
            if let Some(first) = owner.insert(name.as_str(), sub.name.as_str()) {
                return Err(SetupError::Invalid {
                    location: map.locate(&at),
                    component: None,
                    message: format!(
                        "design variable `{name}` belongs to sub-problem `{first}` already; \
                         each design variable has one owner"
                    ),
                });
            }
            s.design_variables.insert(name.clone(), d.clone());
        }
        let objective_path = match &sub.objective {
            Some(o) => {
                s.objective = Some(o.clone());
                format!("{here}.objective")
            }
            None => "objective".to_string(),
        };
        let constraints_path = match &sub.constraints {
            Some(c) => {
                s.constraints = c.clone();
                format!("{here}.constraints")
            }
            None => "constraints".to_string(),
        };
        let targets = Targets::resolve_at(&s, model, map, &objective_path, &constraints_path)?;
        if targets.objective.is_none() {
            return Err(SetupError::Invalid {
                location: map.locate(&here),
                component: None,
                message: format!(
                    "sub-problem `{}` has no objective, and the problem has none to lend it",
                    sub.name
                ),
            });
        }
        let driver = match sub.driver.as_deref() {
            None => DriverSpec::Mdf {
                totals: TotalsMode::Auto,
            },
            Some(d @ (DriverSpec::Mdf { .. } | DriverSpec::Monolithic { .. })) => d.clone(),
            Some(d) => {
                return Err(SetupError::Invalid {
                    location: map.locate(&format!("{here}.driver")),
                    component: None,
                    message: format!(
                        "sub-problem `{}`: driver `{}` cannot solve a sub-problem; use `mdf` or `monolithic`",
                        sub.name,
                        d.name()
                    ),
                });
            }
        };
        out.push(Subproblem {
            name: sub.name.clone(),
            targets,
            optimizer: sub
                .optimizer
                .clone()
                .unwrap_or_else(|| spec.optimizer.clone()),
            driver,
            scenario: None,
        });
    }
    if let DriverSpec::GaussSeidel(gs) = &spec.driver {
        check_summary(gs, &known, map)?;
    }
    Ok(out)
}

/// Checks the summary formulas at load: each parses and reads only quantities, their
/// `first_` values, or the summary entries before it.
fn check_summary(
    gs: &GaussSeidelDriverSpec,
    known: &super::scenario::Quantities,
    map: &SourceMap,
) -> Result<(), SetupError> {
    let mut names: Vec<String> = known.keys().cloned().collect();
    names.extend(known.keys().map(|k| format!("first_{k}")));
    for (name, text) in &gs.summary {
        let at = format!("driver.summary.{name}");
        // a dotted name (an entry of a metrics object) is `a_b` to the later formulas
        let flat = name.replace('.', "_");
        let e = super::scenario::parse_formula(&flat, text).map_err(|m| SetupError::Invalid {
            location: map.locate(&at),
            component: None,
            message: m,
        })?;
        if let Some(n) = e.inputs().iter().find(|n| !names.contains(n)) {
            return Err(SetupError::Unknown {
                location: map.locate(&at),
                what: "quantity (driver.summary)".into(),
                name: n.to_string(),
                suggestions: suggest(n, names.iter().map(String::as_str)),
            });
        }
        names.push(flat);
    }
    Ok(())
}

/// Values of `refs` in the model, concatenated.
fn snapshot(model: &Model, refs: &[VarRef]) -> Vec<f64> {
    refs.iter()
        .flat_map(|r| model.core.values[model.core.global_range(r)].to_vec())
        .collect()
}

/// The largest change between two snapshots, relative to `max(1, |before|)`.
pub(super) fn relative_change(before: &[f64], after: &[f64]) -> f64 {
    before
        .iter()
        .zip(after)
        .map(|(b, a)| (a - b).abs() / b.abs().max(1.0))
        .fold(0.0, f64::max)
}

/// Runs the sweeps.
pub fn run(problem: &mut Problem, gs: &GaussSeidelDriverSpec, options: &RunOptions) -> Report {
    let optimizer_name = problem.spec.optimizer.name();
    let fail = |problem: &Problem, message: String| {
        mdf::base_report(problem, optimizer_name, "failed", message)
    };
    let subs = problem.subproblems.clone();
    if subs.first().is_some_and(|s| s.scenario.is_some()) {
        return super::nested::run(problem, gs, options);
    }
    if subs.is_empty() {
        return fail(
            problem,
            "the `gauss_seidel` driver needs `subproblems`: a list of `{name, design_variables: [...]}`, \
             each owning some of the problem's design variables (optionally with its own objective, \
             constraints, optimizer and driver); this file has none"
                .into(),
        );
    }
    if !(gs.relaxation > 0.0 && gs.relaxation <= 2.0) {
        return fail(
            problem,
            format!(
                "driver.relaxation must be in (0, 2], found {}",
                gs.relaxation
            ),
        );
    }
    let mut watched = Vec::new();
    for name in gs.coupling.iter().chain(&gs.metrics) {
        match problem.model.core.resolve(name) {
            Ok(r) => watched.push(r),
            Err(m) => return fail(problem, format!("driver `gauss_seidel`: {m}")),
        }
    }
    let (coupling, metric_refs) = watched.split_at(gs.coupling.len());
    let design_refs: Vec<VarRef> = problem
        .targets
        .design
        .iter()
        .map(|d| d.var.clone())
        .collect();
    let full_targets = problem.targets.clone();
    let full_optimizer = problem.spec.optimizer.clone();
    let quiet = RunOptions::default();
    let mut history = Vec::new();
    let mut status = "max_iterations";
    let mut message = format!("{} sweeps without a fixed point", gs.max_iterations);
    let mut model_evaluations = 0;
    let mut sweeps = 0;
    if let Err(e) = problem.model.run() {
        return fail(
            problem,
            format!("the starting point does not evaluate: {e}"),
        );
    }
    for iteration in 1..=gs.max_iterations {
        sweeps = iteration;
        let mut before = snapshot(&problem.model, &design_refs);
        before.extend(snapshot(&problem.model, coupling));
        let mut records = Vec::new();
        let mut all_converged = true;
        for sub in &subs {
            let refs: Vec<VarRef> = sub.targets.design.iter().map(|d| d.var.clone()).collect();
            let old = snapshot(&problem.model, &refs);
            let mut targets = sub.targets.clone();
            for (d, r) in targets.design.iter_mut().zip(&refs) {
                d.initial =
                    Some(problem.model.core.values[problem.model.core.global_range(r)].to_vec());
            }
            problem.targets = targets;
            problem.spec.optimizer = sub.optimizer.clone();
            let report = match &sub.driver {
                DriverSpec::Monolithic {
                    initialize,
                    explicit_outputs,
                } => monolithic::run(problem, *initialize, *explicit_outputs, &quiet),
                DriverSpec::Mdf { totals } => mdf::run(problem, *totals, &quiet),
                _ => unreachable!("resolve_subproblems admits mdf and monolithic only"),
            };
            model_evaluations += report.counts.model_evaluations;
            if gs.relaxation != 1.0 {
                let new = snapshot(&problem.model, &refs);
                let mut k = 0;
                for r in &refs {
                    let range = problem.model.core.global_range(r);
                    for g in range {
                        problem.model.core.values[g] = old[k] + gs.relaxation * (new[k] - old[k]);
                        k += 1;
                    }
                }
                let _ = problem.model.run();
            }
            all_converged &= report.status == "converged";
            records.push(json!({
                "name": sub.name,
                "status": report.status,
                "message": report.message,
                "objective": report.objective.as_ref().map(|o| o.value),
                "iterations": report.iterations,
                "model_evaluations": report.counts.model_evaluations,
                "design_variables": report.design_variables,
            }));
            if options.verbose {
                println!(
                    "gauss_seidel sweep {iteration}  {:<16} {:<14} objective {:.10e}  ({} iterations)",
                    sub.name,
                    report.status,
                    report.objective.as_ref().map_or(f64::NAN, |o| o.value),
                    report.iterations
                );
            }
        }
        problem.targets = full_targets.clone();
        problem.spec.optimizer = full_optimizer.clone();
        let mut after = snapshot(&problem.model, &design_refs);
        after.extend(snapshot(&problem.model, coupling));
        let change = relative_change(&before, &after);
        let metrics: indexmap::IndexMap<&str, Vec<f64>> = gs
            .metrics
            .iter()
            .zip(metric_refs)
            .map(|(n, r)| {
                let core = &problem.model.core;
                (n.as_str(), core.values[core.global_range(r)].to_vec())
            })
            .collect();
        history.push(json!({
            "iteration": iteration,
            "change": change,
            "subproblems": records,
            "metrics": metrics,
        }));
        if options.verbose {
            println!("gauss_seidel sweep {iteration}  change {change:.3e}");
        }
        if all_converged && change < gs.tolerance {
            status = "converged";
            message = format!(
                "a sweep changed the design by {change:.2e} (< {:.1e}) after {iteration} sweeps",
                gs.tolerance
            );
            break;
        }
        if !all_converged && iteration == gs.max_iterations {
            status = "failed";
            message = "a sub-problem did not converge in the last sweep".into();
        }
    }
    problem.targets = full_targets;
    problem.spec.optimizer = full_optimizer;
    let _ = problem.model.run();
    let mut report = mdf::base_report(problem, optimizer_name, status, message);
    report.iterations = sweeps;
    report.counts.model_evaluations = model_evaluations;
    report.metrics = json!({
        "iterations": history,
        "subproblems": subs.iter().map(|s| s.name.clone()).collect::<Vec<_>>(),
    });
    report
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn change_is_relative_above_one_and_absolute_below() {
        assert_eq!(relative_change(&[100.0, 0.1], &[101.0, 0.1]), 0.01);
        assert_eq!(relative_change(&[100.0, 0.1], &[100.0, 0.6]), 0.5);
    }
}
