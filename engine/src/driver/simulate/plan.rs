//! The simulation's point model and its resolved mode logic, built at load so that every name
//! in `simulation:` is checked against the model with a located error.
//!
//! The point model is the phase's components at one node, with the states, the controls and
//! `time` as independent inputs. The phase's grid model (built by the phase expansion) still
//! exists: the driver writes the simulated trajectory into it at the end, so the report's
//! defects, path constraints and objective are those of the same phase.

use super::condition::Condition;
use crate::error::{suggest, SetupError};
use crate::model::{build_model, Model, VarRef};
use crate::registry::Registry;
use crate::spec::{guess_values, Guess, ProblemSpec};
use crate::totals::Totals;
use crate::yaml::SourceMap;

/// A state of the simulation: its input and its rate output in the point model.
#[derive(Clone, Debug)]
pub struct SimState {
    /// Name.
    pub name: String,
    /// The state's input.
    pub var: VarRef,
    /// Its rate.
    pub rate: VarRef,
    /// Value at the start.
    pub initial: f64,
}

/// A control: an input that the active mode either holds or solves for.
#[derive(Clone, Debug)]
pub struct SimControl {
    /// Name.
    pub name: String,
    /// The control's input.
    pub var: VarRef,
    /// Value at the start (its guess at the phase's start), the first Newton guess.
    pub initial: f64,
}

/// Where a transition leads.
#[derive(Clone, Debug, PartialEq)]
pub enum Target {
    /// Another mode, by index.
    Mode(usize),
    /// The end of the run, with the reason.
    Stop(String),
}

/// A resolved transition.
#[derive(Clone, Debug)]
pub struct Transition {
    /// When it fires.
    pub condition: Condition,
    /// Where it leads.
    pub target: Target,
}

/// A resolved mode.
#[derive(Debug)]
pub struct Mode {
    /// Name.
    pub name: String,
    /// Held controls (by index) and their values.
    pub held: Vec<(usize, f64)>,
    /// Controls solved for (by index).
    pub free: Vec<usize>,
    /// The equations: variable and target value.
    pub equations: Vec<(VarRef, f64)>,
    /// Totals of the equations with respect to the free controls (none when nothing is free).
    pub totals: Option<Totals>,
    /// Its transitions, in order.
    pub transitions: Vec<Transition>,
}

/// The simulation, resolved.
#[derive(Debug)]
pub struct SimulationPlan {
    /// The phase's components at one node.
    pub model: Model,
    /// The `time` input, if a component reads time.
    pub time: Option<VarRef>,
    /// States, in the phase's order.
    pub states: Vec<SimState>,
    /// Controls, in the phase's order.
    pub controls: Vec<SimControl>,
    /// Modes, in the file's order.
    pub modes: Vec<Mode>,
    /// The first mode.
    pub initial_mode: usize,
    /// Named events.
    pub events: Vec<(String, Condition)>,
    /// The problem's `outputs` that exist in the point model (time-series columns).
    pub outputs: Vec<VarRef>,
    /// Phase start, s.
    pub initial_time: f64,
}

fn invalid(map: &SourceMap, path: &str, message: String) -> SetupError {
    SetupError::Invalid {
        location: map.locate(path),
        component: None,
        message,
    }
}

impl SimulationPlan {
    /// Builds the point model of `original` (the spec before its phase was expanded) and
    /// resolves its `simulation` section.
    pub fn resolve(
        original: &ProblemSpec,
        registry: &Registry,
        map: &SourceMap,
    ) -> Result<Self, SetupError> {
        let sim = original
            .simulation
            .as_ref()
            .ok_or_else(|| invalid(map, "simulation", "no `simulation` section".into()))?;
        let phase = original.phase.as_ref().ok_or_else(|| {
            invalid(
                map,
                "simulation",
                "a simulation flies a `phase`: the file needs one, with its states and controls"
                    .into(),
            )
        })?;
        let mut spec = original.clone();
        spec.phase = None;
        spec.design_variables.clear();
        spec.constraints.clear();
        spec.objective = None;
        for (j, c) in phase.components.iter().enumerate() {
            let mut c = c.clone();
            c.nodes = None;
            c.origin = Some(format!("phase.components[{j}]"));
            if c.promotes.is_empty() {
                c.promotes = vec!["*".into()];
            }
            spec.components.push(c);
        }
        // a state or control that no component reads (a pure integral, or one read only by the
        // mode logic) still needs an input to live in: one small `expr` reads them all
        let probe = build_model(&spec, registry, map)?;
        let unread: Vec<&String> = phase
            .states
            .keys()
            .chain(phase.controls.keys())
            .filter(|n| probe.core.try_resolve(n).is_none())
            .collect();
        if !unread.is_empty() {
            let exprs: Vec<String> = unread.iter().map(|n| format!("{n}__read = {n}")).collect();
            spec.components.push(crate::spec::ComponentSpec {
                name: "simulation_reads".into(),
                kind: "expr".into(),
                options: serde_json::json!({ "exprs": exprs }),
                promotes: unread.iter().map(|n| n.to_string()).collect(),
                nodes: None,
                origin: Some("simulation".into()),
            });
        }
        let mut model = if unread.is_empty() {
            probe
        } else {
            build_model(&spec, registry, map)?
        };
        let core = &model.core;
        let input = |name: &str, path: &str| -> Result<VarRef, SetupError> {
            let r = core.resolve(name).map_err(|_| SetupError::Unknown {
                location: map.locate_key(path),
                what: "input of the phase's components".into(),
                name: name.to_string(),
                suggestions: suggest(
                    name,
                    core.sources[..core.independents]
                        .iter()
                        .map(|s| s.name.as_str()),
                ),
            })?;
            if r.source >= core.independents {
                return Err(invalid(
                    map,
                    path,
                    format!("`{name}` is an output; a simulated state or control must be an input no output feeds"),
                ));
            }
            if r.size != 1 {
                return Err(invalid(
                    map,
                    path,
                    format!("`{name}` has {} elements at one node; a state or control is one value per node", r.size),
                ));
            }
            Ok(r)
        };
        let start_value = |guess: &Option<Guess>, path: &str| -> Result<Option<f64>, SetupError> {
            match guess {
                None => Ok(None),
                Some(g) => guess_values(g, &[0.0], phase.initial_time, 1.0)
                    .map(|v| match v {
                        crate::spec::Values::One(x) => Some(x),
                        crate::spec::Values::Many(x) => x.first().copied(),
                    })
                    .map_err(|e| invalid(map, path, e)),
            }
        };
        let mut states = Vec::new();
        for (name, s) in &phase.states {
            let path = format!("phase.states.{name}");
            let var = input(name, &path)?;
            let rate = core.resolve(&s.rate).map_err(|_| SetupError::Unknown {
                location: map.locate(&format!("{path}.rate")),
                what: format!("output for the rate of state `{name}`"),
                name: s.rate.clone(),
                suggestions: suggest(&s.rate, core.sources.iter().map(|s| s.name.as_str())),
            })?;
            let initial = match s.initial {
                Some(v) => v,
                None => start_value(&s.guess, &format!("{path}.guess"))?.ok_or_else(|| {
                    invalid(
                        map,
                        &path,
                        format!("state `{name}` needs an `initial` value to be simulated"),
                    )
                })?,
            };
            states.push(SimState {
                name: name.clone(),
                var,
                rate,
                initial,
            });
        }
        let mut controls = Vec::new();
        for (name, c) in &phase.controls {
            let path = format!("phase.controls.{name}");
            let var = input(name, &path)?;
            let initial = match start_value(&c.guess, &format!("{path}.guess"))? {
                Some(v) => v,
                None => core.values[core.global_range(&var).start],
            };
            controls.push(SimControl {
                name: name.clone(),
                var,
                initial,
            });
        }
        let time = core
            .resolve("time")
            .ok()
            .filter(|r| r.source < core.independents);
        let mode_index = |name: &str, path: &str| -> Result<usize, SetupError> {
            sim.modes
                .get_index_of(name)
                .ok_or_else(|| SetupError::Unknown {
                    location: map.locate(path),
                    what: "mode".into(),
                    name: name.to_string(),
                    suggestions: suggest(name, sim.modes.keys().map(|k| k.as_str())),
                })
        };
        if sim.modes.is_empty() {
            return Err(invalid(
                map,
                "simulation.modes",
                "a simulation needs at least one mode".into(),
            ));
        }
        let initial_mode = mode_index(&sim.initial_mode, "simulation.initial_mode")?;
        let mut modes = Vec::new();
        for (mode_name, m) in &sim.modes {
            let here = format!("simulation.modes.{mode_name}");
            let mut held = Vec::new();
            for (name, &value) in &m.hold {
                let path = format!("{here}.hold.{name}");
                let k = phase
                    .controls
                    .get_index_of(name)
                    .ok_or_else(|| SetupError::Unknown {
                        location: map.locate_key(&path),
                        what: format!("control held by mode `{mode_name}`"),
                        name: name.clone(),
                        suggestions: suggest(name, phase.controls.keys().map(|k| k.as_str())),
                    })?;
                if !value.is_finite() {
                    return Err(invalid(map, &path, format!("`{name}` is held at {value}")));
                }
                held.push((k, value));
            }
            let free: Vec<usize> = (0..controls.len())
                .filter(|k| !held.iter().any(|(h, _)| h == k))
                .collect();
            let mut equations = Vec::new();
            for (name, &value) in &m.solve {
                let path = format!("{here}.solve.{name}");
                let r = core.resolve(name).map_err(|_| SetupError::Unknown {
                    location: map.locate_key(&path),
                    what: format!("variable in mode `{mode_name}`'s equations"),
                    name: name.clone(),
                    suggestions: suggest(name, core.sources.iter().map(|s| s.name.as_str())),
                })?;
                if r.size != 1 {
                    return Err(invalid(
                        map,
                        &path,
                        format!(
                            "`{name}` has {} elements; an equation sets one value",
                            r.size
                        ),
                    ));
                }
                equations.push((r, value));
            }
            if equations.len() != free.len() {
                let names: Vec<&str> = free.iter().map(|&k| controls[k].name.as_str()).collect();
                return Err(invalid(
                    map,
                    &here,
                    format!(
                        "mode `{mode_name}` leaves {} control(s) free ({}) but has {} equation(s) in `solve`; \
                         hold a control or add an equation until they match",
                        free.len(),
                        names.join(", "),
                        equations.len()
                    ),
                ));
            }
            let totals = if free.is_empty() {
                None
            } else {
                let design: Vec<VarRef> = free.iter().map(|&k| controls[k].var.clone()).collect();
                let functions: Vec<VarRef> = equations.iter().map(|(r, _)| r.clone()).collect();
                Some(
                    Totals::new(core, &design, &functions)
                        .map_err(|e| invalid(map, &here, format!("mode `{mode_name}`: {e}")))?,
                )
            };
            let mut transitions = Vec::new();
            for (j, t) in m.transitions.iter().enumerate() {
                let path = format!("{here}.transitions[{j}]");
                let condition = Condition::parse(&t.when, core)
                    .map_err(|e| invalid(map, &format!("{path}.when"), e))?;
                let target = match (&t.to, &t.stop) {
                    (Some(to), None) => Target::Mode(mode_index(to, &format!("{path}.to"))?),
                    (None, Some(reason)) => Target::Stop(reason.clone()),
                    _ => {
                        return Err(invalid(
                            map,
                            &path,
                            "a transition has either `to` (the next mode) or `stop` (a reason to end the run)"
                                .into(),
                        ))
                    }
                };
                transitions.push(Transition { condition, target });
            }
            modes.push(Mode {
                name: mode_name.clone(),
                held,
                free,
                equations,
                totals,
                transitions,
            });
        }
        let mut events = Vec::new();
        for (name, text) in &sim.events {
            let condition = Condition::parse(text, core)
                .map_err(|e| invalid(map, &format!("simulation.events.{name}"), e))?;
            events.push((name.clone(), condition));
        }
        let outputs = original
            .outputs
            .iter()
            .filter_map(|n| core.try_resolve(n).filter(|r| r.size == 1))
            .collect();
        // the model starts at the initial states and controls
        for s in &states {
            let g = model.core.global_range(&s.var).start;
            model.core.values[g] = s.initial;
        }
        for c in &controls {
            let g = model.core.global_range(&c.var).start;
            model.core.values[g] = c.initial;
        }
        Ok(Self {
            model,
            time,
            states,
            controls,
            modes,
            initial_mode,
            events,
            outputs,
            initial_time: phase.initial_time,
        })
    }
}

impl SimulationPlan {
    /// One line per mode: what it holds, what it solves for, and where it goes.
    pub fn describe(&self) -> Vec<String> {
        let mut lines = vec![format!(
            "simulation: {} modes from `{}`",
            self.modes.len(),
            self.modes[self.initial_mode].name
        )];
        for m in &self.modes {
            let held: Vec<String> = m
                .held
                .iter()
                .map(|(k, v)| format!("{} = {v}", self.controls[*k].name))
                .collect();
            let free: Vec<&str> = m
                .free
                .iter()
                .map(|&k| self.controls[k].name.as_str())
                .collect();
            let equations: Vec<String> = m
                .equations
                .iter()
                .map(|(r, v)| format!("{} = {v}", r.name))
                .collect();
            let next: Vec<String> = m
                .transitions
                .iter()
                .map(|t| match &t.target {
                    Target::Mode(k) => format!("{} when {}", self.modes[*k].name, t.condition.text),
                    Target::Stop(reason) => format!("stop ({reason}) when {}", t.condition.text),
                })
                .collect();
            lines.push(format!(
                "  mode {}: holds [{}]; solves [{}] for [{}]; then {}",
                m.name,
                held.join(", "),
                equations.join(", "),
                free.join(", "),
                if next.is_empty() {
                    "stays".to_string()
                } else {
                    next.join("; ")
                }
            ));
        }
        lines
    }
}
