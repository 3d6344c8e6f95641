//! Driver (coupling strategy) and optimizer selection.

use crate::optimize::SqpSettings;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The coupling strategy, chosen by `type`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum DriverSpec {
    /// Run the model once, coupling solvers included.
    #[default]
    Analysis,
    /// One optimization over the design variables, with coupling solvers in every evaluation.
    Mdf {
        /// Total-derivative mode.
        #[serde(default)]
        totals: TotalsMode,
    },
}

impl DriverSpec {
    /// The driver's name as the YAML spells it.
    pub fn name(&self) -> &'static str {
        match self {
            DriverSpec::Analysis => "analysis",
            DriverSpec::Mdf { .. } => "mdf",
        }
    }
}

/// How total derivatives are solved.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum TotalsMode {
    /// Forward or adjoint, whichever needs fewer solves.
    #[default]
    Auto,
    /// One solve per design-variable element.
    Forward,
    /// One solve per objective or constraint element.
    Adjoint,
}

/// The optimizer, chosen by `type`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum OptimizerSpec {
    /// SLSQP-class sequential quadratic programming (small dense problems).
    Sqp(SqpSettings),
}

impl Default for OptimizerSpec {
    fn default() -> Self {
        OptimizerSpec::Sqp(SqpSettings::default())
    }
}

impl OptimizerSpec {
    /// The optimizer's name as the YAML spells it.
    pub fn name(&self) -> &'static str {
        match self {
            OptimizerSpec::Sqp(_) => "sqp",
        }
    }
}
