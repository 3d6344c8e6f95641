//! How a problem splits into sub-problems, for the drivers that decompose it (`gauss_seidel`).
//! The decomposition sits beside the problem's own design variables, objective and constraints,
//! so that switching `driver.type` needs no other edit.

use super::{ConstraintSpec, DriverSpec, ObjectiveSpec, OptimizerSpec};
use indexmap::IndexMap;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// One sub-problem. Either a subset of the design variables with its own objective, constraints
/// and optimizer (each defaulting to the problem's), solved with the others held at their latest
/// values; or a scenario: another problem file, run by its own driver with values from the
/// file's `quantities` written into it (`set`) and values read back from its report
/// (`results`, then `derived`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SubproblemSpec {
    /// Name (in tables and reports).
    pub name: String,
    /// The problem's design variables this sub-problem owns, by name (none for a scenario).
    #[serde(default)]
    pub design_variables: Vec<String>,
    /// Its objective; the problem's when absent.
    #[serde(default)]
    pub objective: Option<ObjectiveSpec>,
    /// Its constraints; the problem's when absent (`{}` for none).
    #[serde(default)]
    pub constraints: Option<IndexMap<String, ConstraintSpec>>,
    /// Its optimizer; the problem's when absent.
    #[serde(default)]
    pub optimizer: Option<OptimizerSpec>,
    /// The driver that solves it (`mdf` or `monolithic`); `mdf` when absent.
    #[serde(default)]
    pub driver: Option<Box<DriverSpec>>,
    /// A scenario: the problem file this sub-problem runs (relative to this file), with whatever
    /// driver that file names.
    #[serde(default)]
    pub problem: Option<String>,
    /// For a scenario: dotted paths in its file (as `--set` takes them) and what to write there,
    /// a literal or an expression over the quantities (a bare quantity name passes lists too).
    #[serde(default)]
    pub set: IndexMap<String, serde_json::Value>,
    /// For a scenario: quantities read from its report by path (`metrics.flown_until_s`,
    /// `design_variables.x`, `timeseries.E_batt`), optionally reduced (`max(timeseries.E_batt)`;
    /// also `min`, `first`, `last`, `sum`, `mean`, `len`), after `finite` if wanted.
    #[serde(default)]
    pub results: IndexMap<String, String>,
    /// Quantities computed after the results, in order, each an expression over the quantities.
    #[serde(default)]
    pub derived: IndexMap<String, String>,
}

/// The hierarchy of analytical target cascading, for the `atc` driver.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AtcSpec {
    /// The elements; exactly one has no parent (the top).
    pub elements: Vec<AtcElementSpec>,
}

/// One element of an ATC hierarchy: its own components (its analysis), local design variables,
/// objective and constraints, and the quantities it exchanges with its parent.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AtcElementSpec {
    /// Name.
    pub name: String,
    /// Its parent's name; none for the top element.
    #[serde(default)]
    pub parent: Option<String>,
    /// The problem's components that make up its analysis, by name.
    pub components: Vec<String>,
    /// Its local design variables (the problem's, by name; their bounds apply).
    #[serde(default)]
    pub design_variables: Vec<String>,
    /// Its objective, if it has one (usually only the top).
    #[serde(default)]
    pub objective: Option<ObjectiveSpec>,
    /// Its local constraints, on its own components' outputs.
    #[serde(default)]
    pub constraints: IndexMap<String, ConstraintSpec>,
    /// Linking quantities shared with the parent, by name. Each is a response the element
    /// computes (an output of its components) or a copy it chooses (an input of them); the
    /// parent holds a target for each, as one of its own inputs or as a free variable.
    #[serde(default)]
    pub links: Vec<String>,
}
