//! `report.json`: the contract other tools read (see DESIGN.md). Names are the YAML's own.

use indexmap::IndexMap;
use serde::Serialize;

/// The objective's name and value.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ObjectiveReport {
    /// As written in the YAML.
    pub name: String,
    /// Its value (unscaled, not negated for maximization).
    pub value: f64,
}

/// One constraint's final state.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ConstraintReport {
    /// Values.
    pub value: Vec<f64>,
    /// Lower bounds (`null` for none).
    pub lower: Vec<Option<f64>>,
    /// Upper bounds (`null` for none).
    pub upper: Vec<Option<f64>>,
    /// Every element within bounds, to the optimizer's constraint tolerance.
    pub satisfied: bool,
}

/// Evaluation counts.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct Counts {
    /// Full model runs (coupling solves included).
    pub model_evaluations: usize,
    /// Total-derivative evaluations.
    pub linearizations: usize,
    /// Component evaluations, summed over components.
    pub component_evaluations: usize,
    /// Component linearizations, summed over components.
    pub component_linearizations: usize,
}

/// The whole report.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    /// Problem name.
    pub problem: String,
    /// Driver name.
    pub driver: String,
    /// Optimizer name (`none` for analysis).
    pub optimizer: String,
    /// `converged`, `max_iterations`, `infeasible` or `failed`.
    pub status: String,
    /// Why it ended, in words.
    pub message: String,
    /// The objective, if the problem has one.
    pub objective: Option<ObjectiveReport>,
    /// Final design-variable values.
    pub design_variables: IndexMap<String, Vec<f64>>,
    /// Final constraint values and bounds.
    pub constraints: IndexMap<String, ConstraintReport>,
    /// Driver iterations.
    pub iterations: usize,
    /// Evaluation counts.
    pub counts: Counts,
    /// Wall time of the run, seconds.
    pub wall_time_s: f64,
    /// Values of requested outputs (and of every promoted variable for analysis).
    pub outputs: IndexMap<String, Vec<f64>>,
    /// Driver- and problem-specific figures.
    pub metrics: serde_json::Value,
    /// Setup warnings.
    pub warnings: Vec<String>,
    /// The final multipliers by name, when the optimizer keeps them (not written to the file:
    /// a receding horizon warm-starts the next NLP from them).
    #[serde(skip)]
    pub duals: Option<NamedDuals>,
    /// The time series, when the driver made its own (a simulation) or a flight-mode analysis
    /// read it; otherwise the CLI reads the phase's grid (not written to `report.json`: it goes
    /// to `timeseries.csv`).
    #[serde(skip)]
    pub timeseries: Option<TimeSeries>,
    /// A fixed point over scenarios: the `timeseries_from` scenario's time series of every
    /// sweep, in order, for plots drawn per iteration (not written to `report.json`).
    #[serde(skip)]
    pub sweep_timeseries: Vec<TimeSeries>,
}

/// A table over time: named columns, one row per node.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TimeSeries {
    /// Column names.
    pub columns: Vec<String>,
    /// Rows, each with one value per column.
    pub rows: Vec<Vec<f64>>,
}

/// Multipliers of a solve by design-variable and constraint name, so that a related problem
/// (the next receding horizon) can start from them after its own re-indexing.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NamedDuals {
    /// Lower- and upper-bound multipliers of each design variable's elements.
    pub bounds: IndexMap<String, (Vec<f64>, Vec<f64>)>,
    /// Multipliers of each constraint's elements.
    pub constraints: IndexMap<String, Vec<f64>>,
}
