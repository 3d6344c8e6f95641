//! The `receding_horizon` driver: a long phase solved as a chain of horizons.
//!
//! Each horizon is the phase re-posed over `horizon` steps from the current state (fixed as its
//! initial value), solved by the monolithic NLP, and warm-started from the previous horizon
//! shifted by `shift` steps. The steps past the previous horizon's end are flown from its last
//! state with its last controls held (`tail: simulate`), so the start satisfies the dynamics;
//! repeating the last node instead (`tail: repeat`) leaves a whole step's change of every
//! state as defects, which on the SRHALE path cost about twice the iterations. The first `keep` steps of each
//! horizon enter the trajectory; the next horizon starts `shift` steps on and overwrites any
//! overlap. Final conditions and final constraints apply to the horizon that reaches the
//! phase's end only. A horizon that fails climbs a ladder of other starts and easier asks
//! (`receding_ladder`: its primal values alone, a simulation with the controls held, the
//! file's guesses, a looser tolerance, its states' `bound_points` dropped, its span cut); one
//! that still fails stops the run with its place in the report, and the trajectory up to it. The
//! stitched trajectory is then evaluated on the whole phase's model, so the report's defects,
//! path constraints and objective are those of the full problem.

use super::receding_ladder::Start;
use super::report::Report;
use super::{Problem, RunOptions};
use crate::spec::{
    DriverSpec, DurationSpec, HorizonTail, HorizonWarmStart, MonolithicStart, ProblemSpec,
    RecedingHorizonSpec, TranscriptionSpec,
};
use serde_json::json;
use std::time::Instant;

fn nodes_per_step(t: &TranscriptionSpec) -> usize {
    match *t {
        TranscriptionSpec::Trapezoidal { .. } => 1,
        TranscriptionSpec::HermiteSimpson { .. } => 2,
        TranscriptionSpec::Radau {
            order, elements, ..
        } => order * elements,
    }
}

/// One horizon's record.
#[derive(Clone, Debug, serde::Serialize)]
struct HorizonRecord {
    index: usize,
    start_time: f64,
    status: String,
    attempts: usize,
    /// The steps it spanned: the horizon's, or fewer when it was cut (the last rung).
    steps: usize,
    iterations: usize,
    wall_time_s: f64,
    /// Whether it was solved with the states' `bound_points` dropped (the ladder's pass after
    /// every rung failed with them): its nodes meet the bounds, the polynomial between them
    /// may not.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    without_bound_points: bool,
    /// The solves that failed before the one that converged, in the order of the ladder.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    failed_attempts: Vec<FailedAttempt>,
}

/// A solve of a horizon that did not converge, and what it cost.
#[derive(Clone, Debug, serde::Serialize)]
struct FailedAttempt {
    /// The ladder's rung, as the failure message names it.
    rung: &'static str,
    /// The steps it spanned (fewer than the horizon's on the cut rung).
    steps: usize,
    /// Whether the states' `bound_points` were dropped for it.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    without_bound_points: bool,
    status: String,
    message: String,
    iterations: usize,
    wall_time_s: f64,
}

/// Runs the chain of horizons.
pub fn run(problem: &mut Problem, rh: &RecedingHorizonSpec, options: &RunOptions) -> Report {
    let fail = |problem: &Problem, message: String| {
        super::mdf::base_report(problem, problem.spec.optimizer.name(), "failed", message)
    };
    let Some(phase) = problem.original.phase.clone() else {
        return fail(
            problem,
            "the receding_horizon driver needs a `phase`".into(),
        );
    };
    let DurationSpec::Fixed(duration) = phase.duration else {
        return fail(
            problem,
            "the receding_horizon driver needs a fixed phase duration".into(),
        );
    };
    let total = phase.transcription.segments();
    if rh.horizon == 0 || rh.shift == 0 || rh.keep < rh.shift || rh.horizon < rh.keep {
        return fail(
            problem,
            format!(
                "receding_horizon needs 0 < shift ≤ keep ≤ horizon, found shift {}, keep {}, horizon {}",
                rh.shift, rh.keep, rh.horizon
            ),
        );
    }
    let step = duration / total as f64;
    let per = nodes_per_step(&phase.transcription);
    let bound_points = phase.states.values().any(|s| s.bound_points > 0);
    // what the chain stitches: (design variable, values per step, whether it has an end node)
    let mut names: Vec<(String, usize, bool)> = phase
        .states
        .keys()
        .map(|n| (n.clone(), per, true))
        .collect();
    for (n, c) in &phase.controls {
        let radau = matches!(phase.transcription, TranscriptionSpec::Radau { .. });
        names.push(if c.hold {
            (format!("{n}_segments"), 1, false)
        } else if radau {
            // Radau's first node takes the next node's control (see the phase expansion)
            (format!("{n}_values"), per, false)
        } else {
            (n.clone(), per, true)
        });
    }
    let mut stitched: Vec<Vec<f64>> = names
        .iter()
        .map(|(_, u, end)| vec![f64::NAN; total * u + usize::from(*end)])
        .collect();
    let mut current: Vec<f64> = phase
        .states
        .values()
        .map(|s| s.initial.unwrap_or(f64::NAN))
        .collect();
    let mut previous: Option<Vec<Vec<f64>>> = None;
    // the last horizon's step count
    let mut previous_steps: usize = 0;
    // the last horizon's multipliers and its step count
    let mut previous_duals: Option<(super::NamedDuals, usize)> = None;
    let mut records = Vec::new();
    let mut breakdown = super::time_breakdown::TimeBreakdown::default();
    let mut start = 0;
    let mut failure = None;
    let clock = Instant::now();
    let count = if total <= rh.horizon {
        1
    } else {
        (total - rh.horizon).div_ceil(rh.shift) + 1
    };
    for index in 0..count {
        // the full horizon first; if every rung fails, the previous horizon's own remaining
        // span (its solution flies it, so that horizon has a feasible start) with the shifted
        // warm starts: a receding horizon has no terminal condition, and a tail it never had
        // to fly can leave the next horizon without a feasible continuation
        let full = rh.horizon.min(total - start);
        let shortened = previous_steps.saturating_sub(rh.shift);
        let cut = (previous.is_some() && shortened >= rh.keep.max(1)).then_some(shortened);
        let rungs = super::receding_ladder::rungs(rh.attempts, full, cut, bound_points);
        let t0 = Instant::now();
        let mut outcome = None;
        let mut attempts = 0;
        let mut tried: Vec<String> = Vec::new();
        let mut failed_attempts = Vec::new();
        // the simulated tail of the shifted start, flown once for every rung of one span
        let mut tail: Option<Result<indexmap::IndexMap<String, Vec<f64>>, String>> = None;
        let (mut steps, mut last) = (full, start + full == total);
        let mut kept_points = true;
        // the horizon's file for the current span and points, and a span and points that
        // could not be posed (their other rungs are skipped)
        let mut posed: Option<((usize, bool), ProblemSpec)> = None;
        let mut unposed = None;
        for rung in &rungs {
            let key = (rung.steps, rung.bound_points);
            if unposed == Some(key) {
                continue;
            }
            if rung.steps != steps {
                tail = None;
            }
            steps = rung.steps;
            kept_points = rung.bound_points;
            last = start + steps == total;
            let spec = match &mut posed {
                Some((k, spec)) if *k == key => &*spec,
                slot => {
                    let spec = horizon_spec(
                        problem,
                        &phase,
                        (index, start, steps, step),
                        last,
                        rung.bound_points,
                        &current,
                    );
                    &slot.insert((key, spec)).1
                }
            };
            attempts += 1;
            let mut s = spec.clone();
            if rung.start == Start::Looser {
                s.optimizer = s.optimizer.loosened(100.0);
            }
            let simulated = match (rung.start, &previous) {
                (Start::Simulated, Some(prev)) => {
                    let held = held_controls(&phase, &names, prev, Some(rh.shift));
                    let wanted: Vec<String> = names.iter().map(|(n, _, _)| n.clone()).collect();
                    match super::simulated_guess::simulate_horizon(
                        spec,
                        &problem.source,
                        &problem.registry,
                        held,
                        &wanted,
                    ) {
                        Ok(v) => Some(v),
                        Err(e) => {
                            outcome = Some(Err(format!(
                                "horizon {}: no simulated restart ({e})",
                                index + 1
                            )));
                            continue;
                        }
                    }
                }
                (Start::Simulated, None) => {
                    tried.push(format!(
                        "{}: not possible (no previous horizon)",
                        rung.start.name()
                    ));
                    continue;
                }
                _ => None,
            };
            let warm_duals = match (&previous_duals, rung.start) {
                (Some((d, prev_steps)), Start::Shifted)
                    if rh.warm_start == HorizonWarmStart::PrimalDual =>
                {
                    s.optimizer = s.optimizer.warm_started();
                    Some(shift_duals(d, *prev_steps, rh.shift))
                }
                _ => None,
            };
            let mut sub = match Problem::from_spec(s, problem.source.clone(), &problem.registry) {
                Ok(p) => p,
                Err(e) => {
                    outcome = Some(Err(format!(
                        "horizon {} could not be posed: {e}",
                        index + 1
                    )));
                    unposed = Some(key);
                    continue;
                }
            };
            if index > 0 && phase.controls.values().all(|c| c.hold) {
                free_first_node(&mut sub, &phase);
            }
            if rung.start.shifted() {
                if let Some(prev) = &previous {
                    let added = steps.saturating_sub(previous_steps.saturating_sub(rh.shift));
                    if tail.is_none() && rh.tail == HorizonTail::Simulate && added > 0 {
                        let t_end = phase.initial_time
                            + (start + previous_steps).saturating_sub(rh.shift) as f64 * step;
                        tail = Some(simulated_tail(
                            spec,
                            (t_end, step, added),
                            &names,
                            prev,
                            problem,
                        ));
                    }
                    let tail = tail.as_ref().and_then(|t| t.as_ref().ok());
                    warm_start(&mut sub, &names, prev, (rh.shift, previous_steps), tail);
                }
                sub.initial_duals = warm_duals;
            }
            if let Some(values) = &simulated {
                for d in sub.targets.design.iter_mut() {
                    if let Some(v) = values.get(&d.name).filter(|v| v.len() == d.var.size) {
                        let mut guess = v.clone();
                        if d.lower[0] == d.upper[0] {
                            guess[0] = d.lower[0];
                        }
                        d.initial = Some(guess);
                    }
                }
            }
            let report = sub.run(&RunOptions::default());
            breakdown.add(report.wall_time_s, &report.metrics);
            if report.status == "converged" {
                outcome = Some(Ok((sub, report)));
                break;
            }
            failed_attempts.push(FailedAttempt {
                rung: rung.start.name(),
                steps,
                without_bound_points: !rung.bound_points,
                status: report.status.clone(),
                message: report.message.clone(),
                iterations: report.iterations,
                wall_time_s: report.wall_time_s,
            });
            tried.push(format!(
                "{}{}{}: {} ({})",
                if steps < full {
                    format!("cut to {steps} steps, ")
                } else {
                    String::new()
                },
                if rung.bound_points {
                    ""
                } else {
                    "without bound points, "
                },
                rung.start.name(),
                report.status,
                report.message
            ));
            outcome = Some(Err(format!(
                "horizon {} of {count} (from t = {:.1} s) failed every attempt: {}",
                index + 1,
                phase.initial_time + start as f64 * step,
                tried.join("; ")
            )));
        }
        let wall = t0.elapsed().as_secs_f64();
        match outcome {
            Some(Ok((sub, report))) => {
                let values: Vec<Vec<f64>> = names
                    .iter()
                    .map(|(n, _, _)| {
                        let core = &sub.model.core;
                        core.resolve(n)
                            .map(|r| core.values[core.global_range(&r)].to_vec())
                            .unwrap_or_default()
                    })
                    .collect();
                let upto = if last { steps } else { rh.keep.min(steps) };
                for (k, v) in values.iter().enumerate() {
                    let (_, u, end) = &names[k];
                    for j in 0..upto * u + usize::from(*end) {
                        if let (Some(dst), Some(&src)) =
                            (stitched[k].get_mut(start * u + j), v.get(j))
                        {
                            *dst = src;
                        }
                    }
                }
                for (k, cur) in current.iter_mut().enumerate() {
                    if let Some(&v) = values[k].get(rh.shift.min(steps) * per) {
                        *cur = v;
                    }
                }
                records.push(HorizonRecord {
                    index,
                    start_time: phase.initial_time + start as f64 * step,
                    status: report.status.clone(),
                    attempts,
                    steps,
                    without_bound_points: !kept_points,
                    iterations: report.iterations,
                    wall_time_s: wall,
                    failed_attempts: std::mem::take(&mut failed_attempts),
                });
                previous = Some(values);
                previous_steps = steps;
                previous_duals = report.duals.clone().map(|d| (d, steps));
            }
            Some(Err(message)) => {
                failure = Some((index, message));
                break;
            }
            None => {
                failure = Some((index, "no attempt was made".into()));
                break;
            }
        }
        if options.verbose {
            let done = index + 1;
            let elapsed = clock.elapsed().as_secs_f64();
            let left = elapsed / done as f64 * (count - done) as f64;
            let mut cut = if steps < full {
                format!("  (cut to {steps} of {full} steps)")
            } else {
                String::new()
            };
            if !kept_points {
                cut.push_str("  (without bound points)");
            }
            println!(
                "horizon {done}/{count}  t = {:.1} s of {:.1} s  {} iterations  {:.2} s  (about {:.1} s left){cut}",
                phase.initial_time + (start + steps) as f64 * step,
                phase.initial_time + duration,
                records.last().map_or(0, |r| r.iterations),
                wall,
                left
            );
        }
        if last {
            break;
        }
        start += rh.shift;
    }
    let mut report = finish(
        problem,
        &names,
        &stitched,
        records,
        failure,
        (phase.initial_time, step, per),
    );
    if options.verbose {
        println!("time in the horizons' solves: {}", breakdown.summary());
        let m = &report.metrics;
        println!(
            "failed attempts before a horizon converged: {} ({} iterations, {:.1} s)",
            m["failed_attempts"],
            m["failed_attempt_iterations"],
            m["failed_attempt_time_s"].as_f64().unwrap_or(0.0)
        );
    }
    if let Some(metrics) = report.metrics.as_object_mut() {
        metrics.insert("time_breakdown".into(), json!(breakdown));
    }
    if let (Some(settings), Some(metrics)) = (&rh.replay, report.metrics.as_object_mut()) {
        let clock = Instant::now();
        let mut check =
            super::replay_check::replay_check(problem, &names, &stitched, per, settings);
        if let Some(c) = check.as_object_mut() {
            c.insert("wall_time_s".into(), json!(clock.elapsed().as_secs_f64()));
        }
        if options.verbose {
            println!("replay: {}", super::replay_check::summary(&check));
        }
        metrics.insert("replay".into(), check);
    }
    report
}

/// The file of one horizon: the phase re-posed over `steps` steps from step `start` (the
/// `index`-th horizon, steps of `step` seconds), from the carried states `current` after the
/// first, its final conditions kept only when it is the `last`, and its states'
/// `bound_points` dropped unless `points`.
fn horizon_spec(
    problem: &Problem,
    phase: &crate::spec::PhaseSpec,
    (index, start, steps, step): (usize, usize, usize, f64),
    last: bool,
    points: bool,
    current: &[f64],
) -> ProblemSpec {
    let mut spec = problem.original.clone();
    let mut ph = phase.clone();
    if !points {
        for s in ph.states.values_mut() {
            s.bound_points = 0;
        }
    }
    ph.transcription = phase.transcription.with_segments(steps);
    ph.duration = DurationSpec::Fixed(steps as f64 * step);
    ph.initial_time = phase.initial_time + start as f64 * step;
    for (k, s) in ph.states.values_mut().enumerate() {
        if index > 0 {
            // the interior point relaxes bounds by about 1e-8 relative (IPOPT's
            // bound_relax_factor), so the carried state may sit just outside its bound; it is
            // put back on it, or the next horizon could not be posed
            let lower = s.lower.unwrap_or(f64::NEG_INFINITY);
            let upper = s.upper.unwrap_or(f64::INFINITY);
            s.initial = Some(if lower <= upper {
                current[k].clamp(lower, upper)
            } else {
                current[k]
            });
        }
        if !last {
            s.r#final = None;
        }
    }
    if index > 0 {
        ph.initial_constraints.clear();
    }
    if !last {
        ph.final_constraints.clear();
    }
    spec.phase = Some(ph);
    spec.driver = DriverSpec::Monolithic {
        initialize: MonolithicStart::Analysis,
        explicit_outputs: Default::default(),
    };
    spec
}

/// Each control's value `shift` steps into the previous horizon (where the next one starts),
/// or at its end for `None`, by the control's name, for a held-controls simulation.
fn held_controls(
    phase: &crate::spec::PhaseSpec,
    names: &[(String, usize, bool)],
    previous: &[Vec<f64>],
    shift: Option<usize>,
) -> indexmap::IndexMap<String, f64> {
    let states = phase.states.len();
    phase
        .controls
        .keys()
        .enumerate()
        .filter_map(|(j, name)| {
            let (_, u, _) = names.get(states + j)?;
            let prev = previous.get(states + j)?;
            let v = match shift {
                Some(shift) => prev.get(shift * u).or(prev.last()),
                None => prev.last(),
            }
            .copied()?;
            v.is_finite().then(|| (name.clone(), v))
        })
        .collect()
}

/// The steps a shifted horizon adds past the previous one's end, flown from its last state
/// with its last controls held: `grid` is the tail's start time, the step and the step count.
/// The values of each of `names` start at the previous horizon's end node.
fn simulated_tail(
    horizon: &ProblemSpec,
    grid: (f64, f64, usize),
    names: &[(String, usize, bool)],
    previous: &[Vec<f64>],
    problem: &Problem,
) -> Result<indexmap::IndexMap<String, Vec<f64>>, String> {
    let (t0, step, added) = grid;
    if added == 0 {
        return Ok(Default::default());
    }
    let mut spec = horizon.clone();
    let Some(ph) = spec.phase.as_mut() else {
        return Err("no phase".into());
    };
    let held = held_controls(ph, names, previous, None);
    ph.transcription = ph.transcription.with_segments(added);
    ph.duration = DurationSpec::Fixed(added as f64 * step);
    ph.initial_time = t0;
    for (k, s) in ph.states.values_mut().enumerate() {
        s.initial = previous.get(k).and_then(|v| v.last()).copied();
        s.r#final = None;
    }
    ph.initial_constraints.clear();
    ph.final_constraints.clear();
    let wanted: Vec<String> = names.iter().map(|(n, _, _)| n.clone()).collect();
    super::simulated_guess::simulate_horizon(
        &spec,
        &problem.source,
        &problem.registry,
        held,
        &wanted,
    )
}

/// Lifts the path constraints at a later horizon's first node, when every control is held per
/// step. That node's state is the last horizon's kept end, fixed. In the stitched trajectory it
/// closes the last horizon's step and flies that step's control, under which the last horizon
/// already met them. In this horizon it opens the first step and takes that step's control, so
/// its path constraints there would bind a control the trajectory never flies at that node. At
/// a seam on the edge (the sunset dive, at the flight-path angle's bound and the circle's edge),
/// they left the horizon with no feasible point.
fn free_first_node(sub: &mut Problem, phase: &crate::spec::PhaseSpec) {
    for c in sub.targets.constraints.iter_mut() {
        if phase.path_constraints.contains_key(&c.name) {
            if let (Some(l), Some(u)) = (c.lower.first_mut(), c.upper.first_mut()) {
                *l = f64::NEG_INFINITY;
                *u = f64::INFINITY;
            }
        }
    }
}

/// Sets the horizon's state and control guesses to the previous solution shifted by `shift`
/// steps (`steps` long), its steps past the previous end from `tail` (values from the
/// previous end node on), else repeating the last value.
fn warm_start(
    sub: &mut Problem,
    names: &[(String, usize, bool)],
    previous: &[Vec<f64>],
    (shift, steps): (usize, usize),
    tail: Option<&indexmap::IndexMap<String, Vec<f64>>>,
) {
    for ((name, u, _), prev) in names.iter().zip(previous) {
        let offset = shift * u;
        let flown = tail.and_then(|t| t.get(name));
        if let Some(d) = sub.targets.design.iter_mut().find(|d| &d.name == name) {
            let n = d.var.size;
            let guess: Vec<f64> = (0..n)
                .map(|j| {
                    let k = offset + j;
                    prev.get(k)
                        .or_else(|| flown.and_then(|t| t.get(k - steps * u)))
                        .or(prev.last())
                        .copied()
                        .unwrap_or(0.0)
                })
                .collect();
            // the first node is fixed by the initial condition: keep the bounds' value there
            let mut guess = guess;
            if d.lower[0] == d.upper[0] {
                guess[0] = d.lower[0];
            }
            d.initial = Some(guess);
        }
    }
}

/// The previous horizon's multipliers shifted by `shift` steps, the tail repeating the last
/// step's values. Every array holds a whole number of values per step (defects and held
/// controls), possibly with one end node (states, path constraints).
fn shift_duals(previous: &super::NamedDuals, steps: usize, shift: usize) -> super::NamedDuals {
    let shifted = |v: &[f64]| -> Vec<f64> {
        let per = v.len() / steps.max(1);
        let offset = (shift * per).min(v.len());
        let tail = v.len() - per.min(v.len());
        (0..v.len())
            .map(|j| {
                let k = offset + j;
                if k < v.len() {
                    v[k]
                } else {
                    v[tail + (k - v.len()) % per.max(1)]
                }
            })
            .collect()
    };
    super::NamedDuals {
        bounds: previous
            .bounds
            .iter()
            .map(|(n, (l, u))| (n.clone(), (shifted(l), shifted(u))))
            .collect(),
        constraints: previous
            .constraints
            .iter()
            .map(|(n, l)| (n.clone(), shifted(l)))
            .collect(),
    }
}

/// Evaluates the stitched trajectory on the whole phase's model and reports it; `grid` is the
/// phase's start time, its step and the state nodes per step.
fn finish(
    problem: &mut Problem,
    names: &[(String, usize, bool)],
    stitched: &[Vec<f64>],
    records: Vec<HorizonRecord>,
    failure: Option<(usize, String)>,
    grid: (f64, f64, usize),
) -> Report {
    // the time the stitched trajectory reaches: its first state's last solved node, which is
    // a step boundary (the failed horizon's start)
    let flown_until = stitched.first().and_then(|v| {
        let k = v.iter().rposition(|x| x.is_finite())?;
        Some(grid.0 + (k / grid.2) as f64 * grid.1)
    });
    // after a failure the model is evaluated on the flown part with its last values held over
    // the rest (NaN would stop the evaluation at the first component and leave every output
    // unset); the unsolved steps are then NaN again, in the report and the time series, so the
    // file's guesses cannot pass for a flown trajectory
    let write = |problem: &mut Problem, hold: bool| {
        for ((name, _, _), values) in names.iter().zip(stitched) {
            if let Some(r) = problem.model.core.try_resolve(name) {
                let g = problem.model.core.global_range(&r);
                let mut last = f64::NAN;
                for (dst, &v) in problem.model.core.values[g].iter_mut().zip(values) {
                    if v.is_finite() {
                        last = v;
                        *dst = v;
                    } else if failure.is_some() {
                        *dst = if hold && last.is_finite() { last } else { v };
                    }
                }
            }
        }
    };
    write(problem, true);
    let evaluation = problem.model.run();
    let timeseries = match (&failure, flown_until) {
        (Some(_), Some(until)) => problem.timeseries().map(|mut ts| {
            let time = ts.columns.iter().position(|c| c == "time");
            for row in &mut ts.rows {
                if time.is_some_and(|k| row[k] > until + 1e-9 * until.abs().max(1.0)) {
                    for (j, v) in row.iter_mut().enumerate() {
                        if Some(j) != time {
                            *v = f64::NAN;
                        }
                    }
                }
            }
            ts
        }),
        _ => None,
    };
    if failure.is_some() {
        write(problem, false);
    }
    let (status, message) = match (&failure, &evaluation) {
        (Some((index, m)), _) => (
            "failed".to_string(),
            format!("stopped at horizon {}: {m}", index + 1),
        ),
        (None, Err(e)) => (
            "failed".to_string(),
            format!("the stitched trajectory does not evaluate: {e}"),
        ),
        (None, Ok(_)) => (
            "converged".to_string(),
            format!("{} horizons converged", records.len()),
        ),
    };
    let max_defect = problem
        .targets
        .constraints
        .iter()
        .filter(|c| c.name.ends_with("_defect"))
        .flat_map(|c| {
            let core = &problem.model.core;
            core.values[core.global_range(&c.var)].to_vec()
        })
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let iterations = records.iter().map(|r| r.iterations).sum();
    let failed: Vec<&FailedAttempt> = records.iter().flat_map(|r| &r.failed_attempts).collect();
    let mut report =
        super::mdf::base_report(problem, problem.spec.optimizer.name(), &status, message);
    report.iterations = iterations;
    report.counts.model_evaluations = records.len();
    report.metrics = json!({
        "horizons": records,
        "max_defect": max_defect,
        // counted from 1, as the progress line counts
        "failed_horizon": failure.as_ref().map(|f| f.0 + 1),
        "flown_until_s": flown_until,
        // what the ladder cost: the converged horizons' failed solves (a horizon that failed
        // every rung is in the failure message)
        "failed_attempts": failed.len(),
        "failed_attempt_iterations": failed.iter().map(|f| f.iterations).sum::<usize>(),
        "failed_attempt_time_s": failed.iter().map(|f| f.wall_time_s).sum::<f64>(),
        // the horizons solved with the states' bound points dropped (by the ladder)
        "horizons_without_bound_points": records.iter().filter(|r| r.without_bound_points).count(),
    });
    report.timeseries = timeseries;
    report
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multipliers_shift_by_whole_steps_and_repeat_the_last_step() {
        let mut d = super::super::NamedDuals::default();
        // 3 steps of 2 values with an end node, and 3 steps of 2 values without
        d.bounds
            .insert("x".into(), (vec![0., 1., 2., 3., 4., 5., 6.], vec![0.0; 7]));
        d.constraints
            .insert("x_defect".into(), vec![10., 11., 12., 13., 14., 15.]);
        let s = shift_duals(&d, 3, 1);
        assert_eq!(s.bounds["x"].0, vec![2., 3., 4., 5., 6., 5., 6.]);
        assert_eq!(
            s.constraints["x_defect"],
            vec![12., 13., 14., 15., 14., 15.]
        );
    }
}
