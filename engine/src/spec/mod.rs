//! The problem file's types, as serde structs. `schemas/problem.schema.json` is generated from
//! them (see [`problem_schema`]).
//!
//! Maps keep the YAML's order ([`IndexMap`]), so tables and reports list things as written.

mod coupling;
mod decomposition;
mod driver;
mod phase;
mod simulation;
mod values;

pub use coupling::{BlockSolverSpec, CouplingSpec, GaussSeidelSpec, JacobiSpec, NewtonSpec};
pub use decomposition::{AtcElementSpec, AtcSpec, SubproblemSpec};
pub use driver::{
    AtcDriverSpec, DriverSpec, EnvelopeSpec, ExplicitOutputs, GaussSeidelDriverSpec, HorizonTail,
    HorizonWarmStart, Integrator, MonolithicStart, OptimizerSpec, RecedingHorizonSpec, ReplaySpec,
    SimulateDriverSpec, TotalsMode, TrackSpec,
};
pub use phase::{
    guess_values, ControlSpec, DurationSpec, Guess, ParameterSpec, PhaseObjective, PhaseSpec,
    StateSpec, TranscriptionSpec,
};
pub use simulation::{
    FlightModeSpec, FlightModesSpec, ModeSpec, PlotKind, PlotSource, PlotSpec, SimulationSpec,
    TransitionSpec,
};
pub use values::{ValueSpec, Values};

use indexmap::IndexMap;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A whole problem file.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ProblemSpec {
    /// Problem name, used in reports.
    pub name: String,
    /// What the problem is, in a sentence or two.
    #[serde(default)]
    pub description: String,
    /// The components, in execution-preference order.
    #[serde(default)]
    pub components: Vec<ComponentSpec>,
    /// Explicit connections from outputs to inputs (besides promotions).
    #[serde(default)]
    pub connections: Vec<ConnectionSpec>,
    /// Values of independent variables (inputs no output feeds), by promoted or full name.
    #[serde(default)]
    pub inputs: IndexMap<String, ValueSpec>,
    /// Coupling solvers of coupled blocks.
    #[serde(default)]
    pub coupling: CouplingSpec,
    /// Design variables, by promoted or full name.
    #[serde(default)]
    pub design_variables: IndexMap<String, DesignVariableSpec>,
    /// The objective (minimized).
    #[serde(default)]
    pub objective: Option<ObjectiveSpec>,
    /// Constraints, by promoted or full name of the constrained variable.
    #[serde(default)]
    pub constraints: IndexMap<String, ConstraintSpec>,
    /// The coupling strategy.
    #[serde(default)]
    pub driver: DriverSpec,
    /// The optimizer, for drivers that optimize.
    #[serde(default)]
    pub optimizer: OptimizerSpec,
    /// Extra variables to record in the report.
    #[serde(default)]
    pub outputs: Vec<String>,
    /// A trajectory phase; it adds its components, design variables, defects and objective.
    #[serde(default)]
    pub phase: Option<PhaseSpec>,
    /// Sub-problems, for the `gauss_seidel` driver (ignored by the others).
    #[serde(default)]
    pub subproblems: Vec<SubproblemSpec>,
    /// The ATC hierarchy, for the `atc` driver (ignored by the others).
    #[serde(default)]
    pub atc: Option<AtcSpec>,
    /// The mode logic of a phase flown forward in time (for the `simulate` driver).
    #[serde(default)]
    pub simulation: Option<SimulationSpec>,
    /// PNG figures drawn from the time series after a run.
    #[serde(default)]
    pub plots: Vec<PlotSpec>,
    /// Flight modes classified from the time series after a run (reported in
    /// `metrics.flight_modes`).
    #[serde(default)]
    pub flight_modes: Option<FlightModesSpec>,
    /// Named values the scenarios of a `gauss_seidel` file exchange, with their starting values
    /// (numbers or lists); a scenario's `results` and `derived` add to them.
    #[serde(default)]
    pub quantities: IndexMap<String, serde_json::Value>,
    /// Facts about the problem for tests and reports (published optimum, source).
    #[serde(default)]
    pub metadata: Metadata,
}

/// Facts about a problem: where it comes from and its published solution.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Metadata {
    /// The published optimal objective value.
    #[serde(default)]
    pub known_optimum: Option<f64>,
    /// The published optimal point, by design-variable name.
    #[serde(default)]
    pub known_solution: IndexMap<String, Values>,
    /// `--set` overrides for a quick check of a long run (a shortened day): the test that runs
    /// every shipped problem applies them.
    #[serde(default)]
    pub quick_check: Vec<String>,
    /// Where the problem and its solution are published.
    #[serde(default)]
    pub reference: String,
}

/// One component: a registered type with its options.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ComponentSpec {
    /// Unique name; variables are addressed as `name.variable`.
    pub name: String,
    /// Registered type, e.g. `sellar.discipline1` or `expr`.
    #[serde(rename = "type")]
    pub kind: String,
    /// Options of the type (see `solstice components`).
    #[serde(default)]
    pub options: serde_json::Value,
    /// Variables to promote to the model level: names, or `"*"` for all.
    #[serde(default)]
    pub promotes: Vec<String>,
    /// Nodes the component is vectorized over: a phase sets its time nodes; set it by hand for a
    /// multipoint analysis (a sweep of operating points). 1 otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nodes: Option<usize>,
    /// Where the component was written, when not at `components[i]` (a phase's components).
    #[serde(skip)]
    #[schemars(skip)]
    pub origin: Option<String>,
}

/// A connection from an output to an input.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ConnectionSpec {
    /// The source output (promoted or `component.variable`).
    pub from: String,
    /// The target input (promoted or `component.variable`).
    pub to: String,
}

/// A design variable.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DesignVariableSpec {
    /// Lower bound (one value for all elements, or one per element).
    #[serde(default)]
    pub lower: Option<Values>,
    /// Upper bound.
    #[serde(default)]
    pub upper: Option<Values>,
    /// Starting value; otherwise the `inputs:` value or the component default.
    #[serde(default)]
    pub initial: Option<Values>,
    /// Units the bounds and initial value are written in; default the variable's own.
    #[serde(default)]
    pub units: Option<String>,
    /// Scaling multiplier, as OpenMDAO's `scaler` (scaled = (value + adder) · scaler).
    #[serde(default)]
    pub scaler: Option<Values>,
    /// Scaling offset, as OpenMDAO's `adder`.
    #[serde(default)]
    pub adder: Option<Values>,
    /// Reference value that scales to 1 (OpenMDAO's `ref`), with `ref0` scaling to 0.
    #[serde(default, rename = "ref")]
    pub reference: Option<Values>,
    /// Reference value that scales to 0.
    #[serde(default)]
    pub ref0: Option<Values>,
}

/// The objective.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum ObjectiveSpec {
    /// Just the variable's name.
    Name(String),
    /// The variable with options.
    Full(ObjectiveOptions),
}

/// The objective with options.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveOptions {
    /// Promoted or full name of a scalar variable (or `name[i]` for one element).
    pub name: String,
    /// Scaling multiplier.
    #[serde(default)]
    pub scaler: Option<f64>,
    /// Reference value that scales to 1.
    #[serde(default, rename = "ref")]
    pub reference: Option<f64>,
    /// Maximize instead of minimize.
    #[serde(default)]
    pub maximize: bool,
}

impl ObjectiveSpec {
    /// The objective's options, whichever form was written.
    pub fn options(&self) -> ObjectiveOptions {
        match self {
            ObjectiveSpec::Name(n) => ObjectiveOptions {
                name: n.clone(),
                ..Default::default()
            },
            ObjectiveSpec::Full(o) => o.clone(),
        }
    }
}

/// A constraint on a variable: `lower ≤ value ≤ upper`, or `value = equals`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ConstraintSpec {
    /// Lower bound.
    #[serde(default)]
    pub lower: Option<Values>,
    /// Upper bound.
    #[serde(default)]
    pub upper: Option<Values>,
    /// Equality target.
    #[serde(default)]
    pub equals: Option<Values>,
    /// Units the bounds are written in; default the variable's own.
    #[serde(default)]
    pub units: Option<String>,
    /// Scaling multiplier, as OpenMDAO's `scaler` (scaled = (value + adder) · scaler).
    #[serde(default)]
    pub scaler: Option<Values>,
    /// Scaling offset, as OpenMDAO's `adder`, applied to the value and its bounds alike.
    #[serde(default)]
    pub adder: Option<Values>,
    /// Reference value that scales to 1 (OpenMDAO's `ref`), with `ref0` scaling to 0.
    #[serde(default, rename = "ref")]
    pub reference: Option<Values>,
    /// Reference value that scales to 0. An interior point pushes each inequality's slack off
    /// its bound by a fraction of the scaled bound's size, so `ref0` at the bound (the scaled
    /// bound 0) starts the slack where a constraint written `g − bound ≤ 0` would.
    #[serde(default)]
    pub ref0: Option<Values>,
}

/// The JSON Schema of the problem format.
pub fn problem_schema() -> serde_json::Value {
    let schema = schemars::schema_for!(ProblemSpec);
    serde_json::to_value(schema).unwrap_or(serde_json::Value::Null)
}
