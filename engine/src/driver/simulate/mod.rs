//! The `simulate` driver: a phase flown forward in time under the file's mode logic.
//!
//! The file's `simulation:` names the modes. Each holds some of the phase's controls and solves
//! equations for the rest at every instant (a trim), and each has transitions that fire when a
//! condition becomes true. The driver marches the states from node to node of the phase's grid
//! with a fixed-step integrator (`rk4` by default, `substeps` steps per interval). It locates
//! every transition inside its step and records named events.
//!
//! At the end the trajectory is written into the phase's grid model and evaluated once. The
//! report's objective, path constraints and collocation defects are then the phase's own:
//! the defects measure how far the integrated trajectory is from the transcription's quadrature.
//! The report also gives:
//! - `metrics.modes`: every stretch flown in one mode, with start, end and duration;
//! - `metrics.mode_hours`: the hours flown in each mode;
//! - `metrics.events`: the times of every event;
//! - `metrics.final`: the states and outputs at the end.
//!
//! A `stop` transition ends the run early with status `infeasible` and its reason. A mode whose
//! equations cannot be solved ends it with `failed`, the time and the residuals. Either way the
//! time series holds the trajectory up to that instant.

pub(crate) mod condition;
pub(crate) mod march;
mod plan;

pub use plan::SimulationPlan;

use super::report::{Report, TimeSeries};
use super::{Problem, RunOptions};
use crate::spec::{DurationSpec, SimulateDriverSpec};
use march::{Interrupt, Marcher};
use serde_json::json;

/// Runs the simulation.
pub fn run(problem: &mut Problem, settings: &SimulateDriverSpec, options: &RunOptions) -> Report {
    let fail = |problem: &Problem, message: String| {
        super::mdf::base_report(problem, "none", "failed", message)
    };
    let Some(mut plan) = problem.simulation.take() else {
        return fail(
            problem,
            "the simulate driver needs a `simulation` section: `{initial_mode, modes: {name: {hold, solve, transitions}}}`"
                .into(),
        );
    };
    let report = simulate(problem, &mut plan, settings, options);
    problem.simulation = Some(plan);
    report
}

/// The node times of the problem's phase.
fn node_times(problem: &Problem) -> Result<Vec<f64>, String> {
    let phase = problem.original.phase.as_ref().ok_or("no phase")?;
    let DurationSpec::Fixed(duration) = phase.duration else {
        return Err("the simulate driver needs a fixed phase duration".into());
    };
    let layout = problem.phase.as_ref().ok_or("no phase layout")?;
    Ok(layout
        .tau
        .iter()
        .map(|t| phase.initial_time + t * duration)
        .collect())
}

fn simulate(
    problem: &mut Problem,
    plan: &mut SimulationPlan,
    settings: &SimulateDriverSpec,
    options: &RunOptions,
) -> Report {
    let times = match node_times(problem) {
        Ok(t) => t,
        Err(e) => return super::mdf::base_report(problem, "none", "failed", e),
    };
    let substeps = settings.substeps.max(1);
    let mut columns = vec!["time".to_string()];
    columns.extend(plan.states.iter().map(|s| s.name.clone()));
    columns.extend(plan.controls.iter().map(|c| c.name.clone()));
    columns.push("mode".into());
    columns.extend(plan.outputs.iter().map(|r| r.name.clone()));
    let mode_names: Vec<String> = plan.modes.iter().map(|m| m.name.clone()).collect();
    let event_names: Vec<String> = plan.events.iter().map(|(n, _)| n.clone()).collect();
    let mut rows: Vec<Vec<f64>> = Vec::with_capacity(times.len());
    let mut s: Vec<f64> = plan.states.iter().map(|s| s.initial).collect();
    let clock = std::time::Instant::now();
    let mut marcher = Marcher::new(plan, settings);
    let mut interrupt = marcher.enter(marcher.mode, times[0], &s).err();
    if interrupt.is_none() {
        rows.push(row(&marcher, times[0]));
    }
    let mut last_print = 0usize;
    let mut last_mode = marcher.mode;
    if options.verbose {
        println!(
            "simulate: {} nodes from t = {:.0} s, starting in mode `{}`",
            times.len(),
            times[0],
            mode_names[marcher.mode]
        );
    }
    for k in 1..times.len() {
        if interrupt.is_some() {
            break;
        }
        let h = (times[k] - times[k - 1]) / substeps as f64;
        for i in 0..substeps {
            // each substep from its own start, so the last one ends on the node's time exactly
            let t = times[k - 1] + h * i as f64;
            let h_i = if i + 1 == substeps { times[k] - t } else { h };
            match marcher.advance(t, &s, h_i) {
                Ok(next) => s = next,
                Err(e) => {
                    interrupt = Some(e);
                    break;
                }
            }
        }
        if interrupt.is_some() {
            break;
        }
        rows.push(row(&marcher, times[k]));
        if options.verbose {
            if marcher.mode != last_mode {
                let (m, at) = *marcher.history.last().expect("entered a mode");
                println!(
                    "  t = {:8.0} s ({:5.2} h): → {}",
                    at,
                    at / 3600.0,
                    mode_names[m]
                );
                last_mode = marcher.mode;
            }
            let decile = 10 * k / (times.len() - 1);
            if decile > last_print {
                last_print = decile;
                let elapsed = clock.elapsed().as_secs_f64();
                println!(
                    "  {:3}%  t = {:.0} s  mode {}  ({:.1} s, about {:.1} s left)",
                    10 * decile,
                    times[k],
                    mode_names[marcher.mode],
                    elapsed,
                    elapsed * (times.len() - 1 - k) as f64 / k as f64
                );
            }
        }
    }
    let end_time = match &interrupt {
        Some(Interrupt::Stop { time, .. } | Interrupt::Failure { time, .. }) => *time,
        None => *times.last().expect("a grid has nodes"),
    };
    // the state at the interruption, for the final values
    let final_row = row(&marcher, end_time);
    let history = marcher.history.clone();
    let events = marcher.events.clone();
    let (newton, runs, jacobians) = (
        marcher.newton_iterations,
        marcher.model_runs,
        marcher.jacobians,
    );
    drop(marcher);
    // (mode, start, end) of every stretch, and the hours in each mode from them
    let stretches: Vec<(usize, f64, f64)> = history
        .iter()
        .enumerate()
        .map(|(j, &(m, start))| (m, start, history.get(j + 1).map_or(end_time, |h| h.1)))
        .collect();
    let modes: Vec<serde_json::Value> = stretches
        .iter()
        .map(|&(m, start, end)| {
            json!({
                "name": mode_names[m],
                "start_s": start,
                "end_s": end,
                "duration_h": (end - start) / 3600.0,
            })
        })
        .collect();
    let mut hours = vec![0.0; mode_names.len()];
    for &(m, start, end) in &stretches {
        hours[m] += (end - start) / 3600.0;
    }
    let mode_hours: serde_json::Map<String, serde_json::Value> = mode_names
        .iter()
        .zip(&hours)
        .map(|(name, h)| (name.clone(), json!(h)))
        .collect();
    let mut event_times = serde_json::Map::new();
    for (k, name) in event_names.iter().enumerate() {
        let at: Vec<f64> = events.iter().filter(|e| e.0 == k).map(|e| e.1).collect();
        event_times.insert(name.clone(), json!(at));
    }
    // after a failure the model holds a trial stage, not a state of the trajectory
    let failed = matches!(interrupt, Some(Interrupt::Failure { .. }));
    let final_values: serde_json::Map<String, serde_json::Value> = columns
        .iter()
        .zip(&final_row)
        .filter(|(c, _)| c.as_str() != "mode")
        .map(|(c, v)| (c.clone(), if failed { json!(null) } else { json!(v) }))
        .collect();
    let (status, message) = match &interrupt {
        None => (
            "converged",
            format!(
                "simulated {:.0} s over {} nodes with {} mode change(s)",
                end_time - times[0],
                times.len(),
                history.len().saturating_sub(1)
            ),
        ),
        Some(Interrupt::Stop { time, reason }) => (
            "infeasible",
            format!(
                "stopped at t = {time:.1} s ({:.2} h): {reason}",
                time / 3600.0
            ),
        ),
        Some(Interrupt::Failure { time, message }) => (
            "failed",
            format!(
                "failed at t = {time:.1} s ({:.2} h): {message}",
                time / 3600.0
            ),
        ),
    };
    let mut report = if interrupt.is_none() {
        write_into_phase(problem, &columns, &rows);
        match problem.model.run() {
            Ok(_) => super::mdf::base_report(problem, "none", status, message),
            Err(e) => super::mdf::base_report(
                problem,
                "none",
                "failed",
                format!(
                    "{message}, but the phase's grid model does not evaluate the trajectory: {e}"
                ),
            ),
        }
    } else {
        super::mdf::base_report(problem, "none", status, message)
    };
    // the largest collocation defect of each state: how far the integrated trajectory is from
    // the transcription's own quadrature (large only across mode changes, where rates jump)
    let defects: serde_json::Map<String, serde_json::Value> = problem
        .targets
        .constraints
        .iter()
        .filter_map(|c| {
            let state = c.name.strip_suffix("_defect")?;
            let core = &problem.model.core;
            let worst = core.values[core.global_range(&c.var)]
                .iter()
                .fold(0.0f64, |m, v| m.max(v.abs()));
            Some((state.to_string(), json!(worst)))
        })
        .collect();
    report.iterations = newton;
    report.counts.model_evaluations = runs;
    report.counts.linearizations = jacobians;
    report.metrics = json!({
        "modes": modes,
        "mode_hours": mode_hours,
        "events": event_times,
        "final": final_values,
        "end_time_s": end_time,
        "steps": (times.len() - 1) * substeps,
        "newton_iterations": newton,
        "max_defect": if interrupt.is_none() { json!(defects) } else { json!(null) },
        "mode_names": mode_names,
    });
    report.timeseries = Some(TimeSeries { columns, rows });
    report
}

/// One time-series row at the model's settled point.
fn row(marcher: &Marcher, t: f64) -> Vec<f64> {
    let plan = marcher.plan();
    let core = &plan.model.core;
    let at = |r: &crate::model::VarRef| core.values[core.global_range(r).start];
    let mut row = vec![t];
    row.extend(plan.states.iter().map(|s| at(&s.var)));
    row.extend(plan.controls.iter().map(|c| at(&c.var)));
    row.push(marcher.mode as f64);
    row.extend(plan.outputs.iter().map(at));
    row
}

/// Writes the simulated states and controls into the phase's grid model (nodes, per-segment
/// holds, or Radau's values after the first node).
fn write_into_phase(problem: &mut Problem, columns: &[String], rows: &[Vec<f64>]) {
    let Some(phase) = problem.original.phase.clone() else {
        return;
    };
    let segments = phase.transcription.segments().max(1);
    let nodes = rows.len();
    let per = (nodes - 1) / segments;
    let core = &mut problem.model.core;
    for (c, name) in columns.iter().enumerate().skip(1) {
        let column: Vec<f64> = rows.iter().map(|r| r[c]).collect();
        let candidates = [
            (name.clone(), column.clone()),
            (format!("{name}_values"), column[1..].to_vec()),
            (
                format!("{name}_segments"),
                (0..segments).map(|j| column[j * per]).collect(),
            ),
        ];
        for (n, values) in candidates {
            if let Some(r) = core.try_resolve(&n) {
                if r.size == values.len() && r.source < core.independents {
                    let g = core.global_range(&r);
                    core.values[g].copy_from_slice(&values);
                    break;
                }
            }
        }
    }
}
