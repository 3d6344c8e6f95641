//! The accuracy check of an optimized trajectory: its held controls replayed from the phase's
//! initial state by the `simulate` driver's integrator, with many sub-steps per control step.
//!
//! A collocation scheme satisfies its dynamics only at its nodes, in its own polynomial. At
//! 15 s steps, close to an aircraft's phugoid period, a coarse transcription can find a path
//! that looks better than it flies. Replaying the same piecewise-constant controls with a fine
//! integrator (RK4 at `substeps` per step) gives the trajectory those controls really fly; the
//! difference at the end (of the battery's energy, say) is the transcription's error, reported
//! beside the collocation's figure. The replay is open loop unless a tracking autopilot is
//! given ([`super::replay_tracking`]): on an unstable mode the open-loop difference grows, and
//! it is reported, not corrected.

use super::replay_bounds::{Bound, BoundWatch, Excursion};
use super::replay_tracking::{Corrections, Pilot, Tracking};
use super::simulate::march::{Interrupt, Marcher};
use super::Problem;
use crate::registry::Registry;
use crate::spec::{
    DriverSpec, DurationSpec, Integrator, ModeSpec, ProblemSpec, SimulateDriverSpec,
    SimulationSpec, TranscriptionSpec,
};
use crate::yaml::SourceMap;
use indexmap::IndexMap;

/// The mode name of the replay's simulation.
const REPLAY: &str = "replay";

/// The replayed trajectory at every control step's boundary.
#[derive(Clone, Debug, Default)]
pub struct Replayed {
    /// Boundary times, s.
    pub time: Vec<f64>,
    /// Each state's values at the boundaries, by name.
    pub states: IndexMap<String, Vec<f64>>,
    /// Each of the problem's `outputs` that the point model has, at the boundaries.
    pub outputs: IndexMap<String, Vec<f64>>,
    /// The boundaries (step indices) where the replay started again from given states; the
    /// values recorded there are the replayed ones, before the restart.
    pub restarts: Vec<usize>,
    /// What the replay saw of each bound it was given, checked at every sub-step's end.
    pub excursions: Vec<Excursion>,
    /// What the tracking autopilot added to each of its controls, by law.
    pub corrections: Vec<Corrections>,
}

/// Where a replay starts again: every `every` steps, from `states` (each state's values at
/// every step boundary, by name).
#[derive(Clone, Copy, Debug)]
pub struct Restarts<'a> {
    /// Steps between restarts.
    pub every: usize,
    /// Each state's values at the step boundaries, by name.
    pub states: &'a IndexMap<String, Vec<f64>>,
}

/// Replays `schedule` (each control's value per step, by name; every control of the phase
/// must be there) over its steps from the phase's start, `substeps` RK4 steps each, on the
/// problem `spec`'s phase model at one node. `solve` frees controls instead: each entry is an
/// output, the control solved so that the output follows its values (one per step), and those
/// values (a battery's power left free so that the surplus follows the optimum's, say).
/// With `restarts`, the states are set back to the given ones at every `every`-th boundary.
/// Each of `bounds` is checked at the end of every sub-step ([`Replayed::excursions`]). With
/// `tracking`, its laws correct their controls at every sub-step ([`Replayed::corrections`]).
#[allow(clippy::too_many_arguments)]
pub fn replay(
    spec: &ProblemSpec,
    source: &SourceMap,
    registry: &Registry,
    schedule: &IndexMap<String, Vec<f64>>,
    solve: &[(String, String, Vec<f64>)],
    substeps: usize,
    restarts: Option<Restarts>,
    bounds: &[Bound],
    tracking: Option<&Tracking>,
) -> Result<Replayed, String> {
    let phase = spec.phase.as_ref().ok_or("no phase to replay")?;
    let DurationSpec::Fixed(duration) = phase.duration else {
        return Err("the replay needs a fixed phase duration".into());
    };
    let segments = phase.transcription.segments();
    let steps = schedule.values().map(Vec::len).min().unwrap_or(0);
    if steps == 0 || steps > segments {
        return Err(format!(
            "the replay needs between 1 and {segments} control steps, found {steps}"
        ));
    }
    let step = duration / segments as f64;
    let mut held = IndexMap::new();
    let mut equations = IndexMap::new();
    for (output, _, targets) in solve {
        let first = targets
            .first()
            .copied()
            .ok_or_else(|| format!("the replay's target for `{output}` has no values"))?;
        equations.insert(output.clone(), first);
    }
    for name in phase.controls.keys() {
        if solve.iter().any(|(_, c, _)| c == name) {
            continue;
        }
        let values = schedule
            .get(name)
            .ok_or_else(|| format!("the replay has no schedule for control `{name}`"))?;
        held.insert(name.clone(), values[0]);
    }
    // the point model is what is integrated; the grid model is kept small
    let mut spec = spec.clone();
    if let Some(ph) = spec.phase.as_mut() {
        ph.transcription = TranscriptionSpec::Trapezoidal {
            segments: 1,
            step: None,
        };
    }
    let mut modes = IndexMap::new();
    modes.insert(
        REPLAY.to_string(),
        ModeSpec {
            hold: held,
            solve: equations,
            ..Default::default()
        },
    );
    spec.simulation = Some(SimulationSpec {
        initial_mode: REPLAY.into(),
        modes,
        events: IndexMap::new(),
    });
    spec.flight_modes = None;
    let settings = SimulateDriverSpec {
        integrator: Integrator::Rk4,
        substeps: substeps.max(1),
        ..Default::default()
    };
    spec.driver = DriverSpec::Simulate(settings.clone());
    let every = restarts.map_or(0, |r| r.every);
    // restarted windows are independent: the halves of the day from the restart nearest its
    // middle are replayed on two threads (always as two parts, so that the result does not
    // depend on the machine's cores)
    let middle = if every > 0 {
        (((steps as f64 / 2.0) / every as f64).round() as usize * every).min(steps)
    } else {
        0
    };
    let flight = Flight {
        spec: &spec,
        source,
        registry,
        settings: &settings,
        schedule,
        solve,
        step,
        restarts,
        bounds,
        tracking,
    };
    let part = |range: std::ops::Range<usize>| march(&flight, range);
    if middle == 0 || middle >= steps {
        return part(0..steps);
    }
    let two = std::thread::available_parallelism().is_ok_and(|n| n.get() >= 2);
    let (first, second) = if two {
        std::thread::scope(|scope| {
            let later = scope.spawn(|| part(middle..steps));
            let first = part(0..middle);
            let second = later
                .join()
                .unwrap_or_else(|_| Err("the replay's second half panicked".into()));
            (first, second)
        })
    } else {
        (part(0..middle), part(middle..steps))
    };
    let (mut out, second) = (first?, second?);
    out.time.extend(second.time);
    for (name, values) in second.states {
        out.states.entry(name).or_default().extend(values);
    }
    for (name, values) in second.outputs {
        out.outputs.entry(name).or_default().extend(values);
    }
    out.restarts.extend(second.restarts);
    for (seen, later) in out.excursions.iter_mut().zip(&second.excursions) {
        seen.merge(later);
    }
    for (seen, later) in out.corrections.iter_mut().zip(&second.corrections) {
        seen.merge(later);
    }
    Ok(out)
}

/// What every part of a replay flies: the replay's spec (its point model and mode), the
/// integrator's settings, and [`replay`]'s arguments.
struct Flight<'a> {
    spec: &'a ProblemSpec,
    source: &'a SourceMap,
    registry: &'a Registry,
    settings: &'a SimulateDriverSpec,
    schedule: &'a IndexMap<String, Vec<f64>>,
    solve: &'a [(String, String, Vec<f64>)],
    /// A control step, s.
    step: f64,
    restarts: Option<Restarts<'a>>,
    bounds: &'a [Bound],
    tracking: Option<&'a Tracking<'a>>,
}

/// Replays steps `range` of `flight`: from the phase's initial state when the range starts at
/// 0 (recording that start), otherwise from the restart states at its first boundary.
fn march(flight: &Flight, range: std::ops::Range<usize>) -> Result<Replayed, String> {
    let Flight {
        spec,
        source,
        registry,
        settings,
        schedule,
        solve,
        step,
        restarts,
        bounds,
        tracking,
    } = *flight;
    let mut problem =
        Problem::from_spec(spec.clone(), source.clone(), registry).map_err(|e| e.to_string())?;
    let mut plan = problem
        .simulation
        .take()
        .ok_or("the replay's simulation was not built")?;
    let t0 = plan.initial_time;
    let columns: Vec<Vec<f64>> = plan
        .controls
        .iter()
        .map(|c| schedule[&c.name].clone())
        .collect();
    let state_names: Vec<String> = plan.states.iter().map(|s| s.name.clone()).collect();
    let output_names: Vec<String> = plan.outputs.iter().map(|r| r.name.clone()).collect();
    let mut s: Vec<f64> = plan.states.iter().map(|s| s.initial).collect();
    let mut out = Replayed::default();
    // the given states at boundary `k`, where it has them
    let restart_at = |s: &mut [f64], r: Restarts, k: usize| {
        for (value, name) in s.iter_mut().zip(&state_names) {
            if let Some(&v) = r.states.get(name).and_then(|v| v.get(k)) {
                *value = v;
            }
        }
    };
    if range.start > 0 {
        let r = restarts.ok_or("the replay can start later only at a restart")?;
        restart_at(&mut s, r, range.start);
        out.restarts.push(range.start);
    }
    let controls: Vec<&str> = plan.controls.iter().map(|c| c.name.as_str()).collect();
    let mut pilot = tracking
        .map(|t| Pilot::new(t, &controls, &state_names, &plan.model.core))
        .transpose()?;
    let mut watch = BoundWatch::new(bounds, &plan.model.core);
    let mut marcher = Marcher::new(&mut plan, settings);
    let record = |marcher: &Marcher, out: &mut Replayed, t: f64| {
        let plan = marcher.plan();
        let core = &plan.model.core;
        let at = |r: &crate::model::VarRef| core.values[core.global_range(r).start];
        out.time.push(t);
        for (name, st) in state_names.iter().zip(&plan.states) {
            out.states
                .entry(name.clone())
                .or_default()
                .push(at(&st.var));
        }
        for (name, r) in output_names.iter().zip(&plan.outputs) {
            out.outputs.entry(name.clone()).or_default().push(at(r));
        }
    };
    let failure = |t: f64, e: Interrupt| match e {
        Interrupt::Failure { time, message } => {
            format!("the replay failed at t = {time:.1} s: {message}")
        }
        Interrupt::Stop { time, reason } => {
            format!("the replay stopped at t = {time:.1} s ({reason}), from t = {t:.1} s")
        }
    };
    for k in range.clone() {
        for (c, values) in columns.iter().enumerate() {
            marcher.hold(c, values[k]);
        }
        for (e, (_, _, targets)) in solve.iter().enumerate() {
            marcher.set_target(e, targets.get(k).copied().unwrap_or(f64::NAN));
        }
        let start = t0 + k as f64 * step;
        if k == range.start {
            marcher
                .enter(marcher.mode, start, &s)
                .map_err(|e| failure(start, e))?;
            if k == 0 {
                record(&marcher, &mut out, start);
            }
        }
        let h = step / settings.substeps as f64;
        for i in 0..settings.substeps {
            let t = start + h * i as f64;
            if let Some(pilot) = pilot.as_mut() {
                let tau = i as f64 / settings.substeps as f64;
                pilot.steer(&mut marcher, &columns, (k, tau), (t, &s), h)?;
            }
            s = marcher.advance(t, &s, h).map_err(|e| failure(t, e))?;
            watch.observe(&marcher.plan().model.core, t + h, h);
        }
        record(&marcher, &mut out, start + step);
        if let Some(r) = restarts.filter(|r| r.every > 0 && (k + 1) % r.every == 0) {
            if k + 1 < range.end {
                restart_at(&mut s, r, k + 1);
                out.restarts.push(k + 1);
                marcher
                    .enter(marcher.mode, start + step, &s)
                    .map_err(|e| failure(start + step, e))?;
            }
        }
    }
    out.excursions = watch.seen;
    out.corrections = pilot.map(|p| p.corrections).unwrap_or_default();
    Ok(out)
}
