//! Drivers: who owns the coupling, and the loop around the model.
//!
//! A [`Problem`] is a loaded spec with its built model; [`Problem::run`] hands it to the driver
//! the YAML names (`driver.type`) and returns a [`Report`] whatever the outcome: a run that does
//! not converge or whose evaluations break still reports its status and best point.

mod analysis;
mod atc;
pub mod crossing;
pub mod flight_modes;
mod gauss_seidel;
mod mdf;
mod monolithic;
mod nested;
mod receding;
mod receding_ladder;
pub mod replay;
pub mod replay_bounds;
pub mod replay_check;
pub mod replay_tracking;
mod report;
pub mod scenario;
mod simulate;
pub mod simulated_guess;
mod solve;
pub(crate) mod targets;
mod time_breakdown;

pub use atc::AtcPlan;
pub use gauss_seidel::Subproblem;
pub use mdf::MdfProblem;
pub use monolithic::MonolithicProblem;
pub use report::{ConstraintReport, Counts, NamedDuals, ObjectiveReport, Report, TimeSeries};
pub use simulate::SimulationPlan;
pub use targets::{ConstraintTarget, DesignTarget, ObjectiveTarget, Targets};

use crate::error::SetupError;
use crate::model::{build_model, Model};
use crate::registry::Registry;
use crate::spec::{DriverSpec, ProblemSpec};
use crate::yaml::{load_problem, parse_problem, SourceMap};

/// A problem ready to run.
#[derive(Debug)]
pub struct Problem {
    /// The spec as loaded (overrides applied).
    pub spec: ProblemSpec,
    /// Where each key was written.
    pub source: SourceMap,
    /// The built model.
    pub model: Model,
    /// Design variables, objective and constraints, resolved.
    pub targets: Targets,
    /// The phase's layout, if the problem has one.
    pub phase: Option<crate::phase::PhaseLayout>,
    /// The spec as written, before its phase was expanded (receding horizons re-pose it).
    pub original: ProblemSpec,
    /// The component types it was built with.
    pub registry: Registry,
    /// Multipliers to start the optimizer from (a warm start), matched by name.
    pub initial_duals: Option<NamedDuals>,
    /// The file's sub-problems, resolved (for `gauss_seidel`).
    pub subproblems: Vec<Subproblem>,
    /// The file's ATC hierarchy with each element's analysis built (for `atc`).
    pub atc: Option<AtcPlan>,
    /// The file's simulation (its point model and modes), for `simulate`.
    pub simulation: Option<SimulationPlan>,
}

/// Options of a run.
#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// Print progress (iteration tables) to stdout.
    pub verbose: bool,
}

impl Problem {
    /// Loads a file, applies `--set` overrides, and builds the model.
    pub fn load(file: &str, overrides: &[String], registry: &Registry) -> Result<Self, SetupError> {
        let loaded = load_problem(file, overrides)?;
        Self::from_spec(loaded.spec, loaded.source, registry)
    }

    /// Builds from YAML text (named `file` in messages).
    pub fn from_text(
        file: &str,
        text: &str,
        overrides: &[String],
        registry: &Registry,
    ) -> Result<Self, SetupError> {
        let loaded = parse_problem(file, text, overrides)?;
        Self::from_spec(loaded.spec, loaded.source, registry)
    }

    /// Builds from a spec.
    pub fn from_spec(
        mut spec: ProblemSpec,
        source: SourceMap,
        registry: &Registry,
    ) -> Result<Self, SetupError> {
        // a `step` becomes the segment count here, after every `--set`, so that the drivers
        // reading the original phase see the count
        if let Some(phase) = spec.phase.as_mut() {
            phase
                .resolve_step()
                .map_err(|(key, message)| SetupError::Invalid {
                    location: source.locate(&format!("phase.transcription.{key}")),
                    component: None,
                    message,
                })?;
        }
        let sub_optimizers = spec.subproblems.iter().enumerate().filter_map(|(i, sp)| {
            let o = sp.optimizer.as_ref()?;
            Some((format!("subproblems[{i}].optimizer"), o))
        });
        for (at, optimizer) in
            std::iter::once(("optimizer".to_string(), &spec.optimizer)).chain(sub_optimizers)
        {
            optimizer
                .check()
                .map_err(|(key, message)| SetupError::Invalid {
                    location: source.locate(&format!("{at}.{key}")),
                    component: None,
                    message: format!("optimizer `{}`: {message}", optimizer.name()),
                })?;
        }
        let original = spec.clone();
        let phase = crate::phase::expand(&mut spec, &source)?;
        let model = build_model(&spec, registry, &source)?;
        if let Some(layout) = &phase {
            for (state, rate) in &layout.rates {
                let is_output = model.core.source_index(rate).is_some_and(|s| {
                    model.core.sources[s]
                        .owner
                        .is_some_and(|o| model.core.slots[o].kind != "phase.collocation")
                });
                if !is_output {
                    let outputs = model
                        .core
                        .sources
                        .iter()
                        .filter(|s| s.owner.is_some())
                        .map(|s| s.name.as_str());
                    return Err(SetupError::Unknown {
                        location: crate::phase::rate_location(&source, state),
                        what: format!("output for the rate of state `{state}`"),
                        name: rate.clone(),
                        suggestions: crate::error::suggest(rate, outputs),
                    });
                }
            }
        }
        let targets = Targets::resolve(&spec, &model, &source)?;
        let subproblems = gauss_seidel::resolve_subproblems(&spec, &model, &source)?;
        let atc = match &spec.atc {
            Some(_) => Some(AtcPlan::resolve(&spec, registry, &source)?),
            None => None,
        };
        check_plots(&spec, phase.as_ref(), &source)?;
        check_flight_modes(&spec, phase.as_ref(), &source)?;
        check_replay(&original, &model.core, &source)?;
        let simulation = match &original.simulation {
            Some(_) => Some(SimulationPlan::resolve(&original, registry, &source)?),
            None => None,
        };
        let mut model = model;
        // the model starts at the design variables' initial values, so an analysis or a partials
        // check runs where the optimizers will start
        for d in &targets.design {
            if let Some(v) = &d.initial {
                let r = model.core.global_range(&d.var);
                model.core.values[r].copy_from_slice(v);
            }
        }
        Ok(Self {
            spec,
            source,
            model,
            targets,
            phase,
            original,
            registry: registry.clone(),
            initial_duals: None,
            subproblems,
            atc,
            simulation,
        })
    }

    /// The time series of a phase problem: a header and one row per node. Without a phase, the
    /// table of the requested `outputs` when they are vectors of one length (a sweep over the
    /// nodes of multipoint components).
    pub fn timeseries(&self) -> Option<TimeSeries> {
        let Some(layout) = self.phase.as_ref() else {
            return self.output_table();
        };
        let core = &self.model.core;
        let mut columns = layout.columns.clone();
        columns.extend(self.spec.outputs.iter().cloned());
        let series: Vec<Vec<f64>> = columns
            .iter()
            .map(|c| match core.try_resolve(c) {
                Some(r) if r.size == layout.nodes => core.values[core.global_range(&r)].to_vec(),
                _ => vec![f64::NAN; layout.nodes],
            })
            .collect();
        let rows = (0..layout.nodes)
            .map(|k| series.iter().map(|s| s[k]).collect())
            .collect();
        Some(TimeSeries { columns, rows })
    }

    /// The requested outputs as columns, when every one of them is a vector of one length.
    fn output_table(&self) -> Option<TimeSeries> {
        let core = &self.model.core;
        let series: Vec<Vec<f64>> = self
            .spec
            .outputs
            .iter()
            .map(|c| {
                core.resolve(c)
                    .map(|r| core.values[core.global_range(&r)].to_vec())
            })
            .collect::<Result<_, _>>()
            .ok()?;
        let len = series.first()?.len();
        if len < 2 || series.iter().any(|s| s.len() != len) {
            return None;
        }
        let rows = (0..len)
            .map(|k| series.iter().map(|s| s[k]).collect())
            .collect();
        Some(TimeSeries {
            columns: self.spec.outputs.clone(),
            rows,
        })
    }

    /// Runs the driver the spec names.
    pub fn run(&mut self, options: &RunOptions) -> Report {
        let start = std::time::Instant::now();
        let mut report = match self.spec.driver.clone() {
            DriverSpec::Analysis => analysis::run(self),
            DriverSpec::Mdf { totals } => mdf::run(self, totals, options),
            DriverSpec::Monolithic {
                initialize,
                explicit_outputs,
            } => monolithic::run(self, initialize, explicit_outputs, options),
            DriverSpec::RecedingHorizon(rh) => receding::run(self, &rh, options),
            DriverSpec::GaussSeidel(gs) => gauss_seidel::run(self, &gs, options),
            DriverSpec::Atc(a) => atc::run(self, &a, options),
            DriverSpec::Simulate(s) => simulate::run(self, &s, options),
        };
        if let Some(fm) = &self.spec.flight_modes {
            // kept in the report, so the caller writing timeseries.csv does not build it again
            if report.timeseries.is_none() {
                report.timeseries = self.timeseries();
            }
            let modes = report
                .timeseries
                .as_ref()
                .map(|ts| flight_modes::classify(fm, ts));
            let events = report
                .timeseries
                .as_ref()
                .map(|ts| flight_modes::events(fm, ts));
            let value = match (modes, events) {
                (Some(Ok(stretches)), Some(Ok(events))) => {
                    let mut hours = indexmap::IndexMap::<String, f64>::new();
                    for s in &stretches {
                        *hours.entry(s.name.clone()).or_default() += s.hours;
                    }
                    serde_json::json!({ "stretches": stretches, "hours": hours, "events": events })
                }
                (Some(Err(e)), _) | (_, Some(Err(e))) => serde_json::json!({ "error": e }),
                _ => serde_json::json!({ "error": "the run has no time series" }),
            };
            if !report.metrics.is_object() {
                report.metrics = serde_json::json!({});
            }
            report.metrics["flight_modes"] = value;
        }
        report.wall_time_s = start.elapsed().as_secs_f64();
        report.warnings = self.model.warnings.clone();
        // on top of what a driver counted in models of its own (ATC elements)
        let (ce, cl) = self.model.core.counts();
        report.counts.component_evaluations += ce;
        report.counts.component_linearizations += cl;
        report
    }

    /// Values of every named source, promoted names first (for reports).
    pub fn variable_values(&self) -> indexmap::IndexMap<String, Vec<f64>> {
        self.model
            .core
            .sources
            .iter()
            .enumerate()
            .map(|(k, s)| (s.name.clone(), self.model.core.source_values(k).to_vec()))
            .collect()
    }
}

/// The columns a run's time series will have: a phase's, the requested outputs, and a
/// simulation's mode.
fn series_columns(spec: &ProblemSpec, layout: Option<&crate::phase::PhaseLayout>) -> Vec<String> {
    let mut columns: Vec<String> = layout.map(|l| l.columns.clone()).unwrap_or_default();
    columns.extend(spec.outputs.iter().cloned());
    if matches!(spec.driver, DriverSpec::Simulate(_)) {
        columns.push("mode".into());
    }
    columns
}

/// Checks that every flight-mode condition reads columns the time series will have.
fn check_flight_modes(
    spec: &ProblemSpec,
    layout: Option<&crate::phase::PhaseLayout>,
    map: &SourceMap,
) -> Result<(), SetupError> {
    let Some(fm) = &spec.flight_modes else {
        return Ok(());
    };
    flight_modes::validate(fm, &series_columns(spec, layout)).map_err(|(place, message)| {
        let path = match place {
            flight_modes::Place::Mode(m, c) => format!("flight_modes.modes[{m}].when[{c}]"),
            flight_modes::Place::Event(name) => format!("flight_modes.events.{name}"),
        };
        SetupError::Invalid {
            location: map.locate(&path),
            component: None,
            message,
        }
    })
}

/// Checks that the replay's solved and tracked controls are the phase's held controls, and
/// that each output it follows and each variable a tracking gain reads is in the model.
fn check_replay(
    spec: &ProblemSpec,
    core: &crate::model::ModelCore,
    map: &SourceMap,
) -> Result<(), SetupError> {
    let (DriverSpec::RecedingHorizon(rh), Some(phase)) = (&spec.driver, &spec.phase) else {
        return Ok(());
    };
    let Some(replay) = &rh.replay else {
        return Ok(());
    };
    let invalid = |path: String, message: String| SetupError::Invalid {
        location: map.locate(&path),
        component: None,
        message,
    };
    let controls: Vec<&str> = phase.controls.keys().map(String::as_str).collect();
    let known = |name: &str| phase.states.contains_key(name) || core.try_resolve(name).is_some();
    let unknown = |name: &str, what: &str, path: String| {
        let names = phase
            .states
            .keys()
            .map(String::as_str)
            .chain(core.sources.iter().map(|s| s.name.as_str()));
        invalid(
            path,
            format!(
                "{what}; `{name}` is not a state or variable of the phase{}",
                crate::error::did_you_mean(&crate::error::suggest(name, names))
            ),
        )
    };
    let control = |name: &str, path: String| {
        if !phase.controls.contains_key(name) {
            return Err(invalid(
                path,
                format!(
                    "`{name}` is not a control of the phase{}",
                    crate::error::did_you_mean(&crate::error::suggest(
                        name,
                        controls.iter().copied()
                    ))
                ),
            ));
        }
        if !phase.controls[name].hold {
            return Err(invalid(
                path,
                format!("the replay needs held controls; `{name}` is not held (`hold: true`)"),
            ));
        }
        Ok(())
    };
    for (output, name) in &replay.solve {
        let path = format!("driver.replay.solve.{output}");
        if !known(output) {
            return Err(unknown(
                output,
                "the replay follows an output of the phase",
                path,
            ));
        }
        control(name, path)?;
    }
    for (name, law) in &replay.track {
        let here = format!("driver.replay.track.{name}");
        control(name, here.clone())?;
        if replay.solve.values().any(|c| c == name) {
            return Err(invalid(
                here,
                format!(
                    "`{name}` is solved for by `driver.replay.solve`; it cannot also be tracked"
                ),
            ));
        }
        if let (Some(lower), Some(upper)) = (law.lower, law.upper) {
            if lower > upper {
                return Err(invalid(
                    format!("{here}.lower"),
                    format!("the tracking limits are inconsistent: lower {lower} > upper {upper}"),
                ));
            }
        }
        for (output, e) in &law.protect {
            let path = format!("{here}.protect.{output}");
            if !known(output) {
                return Err(unknown(
                    output,
                    "envelope protection keeps an output in bounds",
                    path,
                ));
            }
            if let (Some(lower), Some(upper)) = (e.lower, e.upper) {
                if lower > upper {
                    return Err(invalid(
                        path,
                        format!("the envelope is inconsistent: lower {lower} > upper {upper}"),
                    ));
                }
            }
        }
        for (state, gain) in &law.gains {
            let path = format!("{here}.gains.{state}");
            if !known(state) {
                return Err(unknown(
                    state,
                    "a tracking gain reads a state or an output",
                    path,
                ));
            }
            if !gain.is_finite() {
                return Err(invalid(
                    path,
                    format!("a gain must be finite, found {gain}"),
                ));
            }
        }
    }
    Ok(())
}

/// Whether the problem's time series comes from a nested problem file (a scenario).
fn from_scenario_file(spec: &ProblemSpec) -> bool {
    spec.subproblems.iter().any(|s| s.problem.is_some())
}

/// Checks that every plot draws columns the time series will have.
fn check_plots(
    spec: &ProblemSpec,
    layout: Option<&crate::phase::PhaseLayout>,
    map: &SourceMap,
) -> Result<(), SetupError> {
    if spec.plots.is_empty() {
        return Ok(());
    }
    // a phase's time series, or the table of the requested outputs (a sweep)
    let mut columns: Vec<&str> = layout
        .map(|l| l.columns.iter().map(String::as_str).collect())
        .unwrap_or_default();
    columns.extend(spec.outputs.iter().map(String::as_str));
    if matches!(spec.driver, DriverSpec::Simulate(_)) {
        columns.push("mode");
    }
    for (i, plot) in spec.plots.iter().enumerate() {
        let here = format!("plots[{i}]");
        if !plot.file.ends_with(".png") || plot.file.contains('/') {
            return Err(SetupError::Invalid {
                location: map.locate(&format!("{here}.file")),
                component: None,
                message: format!(
                    "`{}`: a plot is a PNG file name in the output folder (`name.png`)",
                    plot.file
                ),
            });
        }
        if plot.y.is_empty() {
            return Err(SetupError::Invalid {
                location: map.locate(&format!("{here}.y")),
                component: None,
                message: "a plot needs at least one column in `y`".into(),
            });
        }
        let invalid = |key: &str, message: &str| SetupError::Invalid {
            location: map.locate(&format!("{here}.{key}")),
            component: None,
            message: message.into(),
        };
        let path3d = plot.kind == crate::spec::PlotKind::Path3d;
        if path3d && plot.z.is_none() {
            return Err(invalid(
                "kind",
                "a `kind: path3d` plot needs `z`, its vertical column",
            ));
        }
        if path3d && plot.y.len() != 1 {
            return Err(invalid(
                "y",
                "a `kind: path3d` plot draws one path: `y` names one column",
            ));
        }
        if !path3d && plot.z.is_some() {
            return Err(invalid("z", "`z` belongs to a `kind: path3d` plot"));
        }
        if plot.by_mode && (plot.each_iteration || plot.source == crate::spec::PlotSource::Metrics)
        {
            return Err(invalid(
                "by_mode",
                "`by_mode` splits the final time series by flight mode; it cannot be combined \
                 with `each_iteration` or `source: metrics`",
            ));
        }
        let has_modes = spec.flight_modes.is_some()
            || matches!(spec.driver, DriverSpec::Simulate(_))
            || from_scenario_file(spec);
        if plot.by_mode && !has_modes {
            return Err(invalid(
                "by_mode",
                "`by_mode` needs flight modes to split by: the problem's `flight_modes`, or a \
                 simulation's modes",
            ));
        }
        let named = std::iter::once((format!("{here}.x"), &plot.x))
            .chain(
                plot.y
                    .iter()
                    .enumerate()
                    .map(|(j, y)| (format!("{here}.y[{j}]"), y)),
            )
            .chain(plot.z.iter().map(|z| (format!("{here}.z"), z)));
        // a scenario file's time series is a nested file's, known only when it has run: a
        // column it lacks is reported when the plot is drawn
        let from_scenario = from_scenario_file(spec);
        for (path, name) in named {
            if !from_scenario && !columns.contains(&name.as_str()) {
                return Err(SetupError::Unknown {
                    location: map.locate(&path),
                    what: "time-series column (time, a state, a control, or a name in `outputs`)"
                        .into(),
                    name: name.clone(),
                    suggestions: crate::error::suggest(name, columns.iter().copied()),
                });
            }
        }
    }
    Ok(())
}
