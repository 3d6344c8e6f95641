//! How a problem splits into sub-problems, for the drivers that decompose it (`gauss_seidel`).
//! The decomposition sits beside the problem's own design variables, objective and constraints,
//! so that switching `driver.type` needs no other edit.

use super::{ConstraintSpec, DriverSpec, ObjectiveSpec, OptimizerSpec};
use indexmap::IndexMap;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// One sub-problem: a subset of the design variables with its own objective, constraints and
/// optimizer (each defaulting to the problem's), solved with the others held at their latest
/// values.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SubproblemSpec {
    /// Name (in tables and reports).
    pub name: String,
    /// The problem's design variables this sub-problem owns, by name.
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
}
