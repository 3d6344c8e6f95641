//! Numbers as the YAML writes them: one value, a list, or a value with units.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// One number or a list of numbers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum Values {
    /// One value (broadcast over every element).
    One(f64),
    /// One value per element.
    Many(Vec<f64>),
}

impl Values {
    /// The values for a variable of `n` elements, broadcasting a single value.
    pub fn expand(&self, n: usize) -> Result<Vec<f64>, String> {
        match self {
            Values::One(v) => Ok(vec![*v; n]),
            Values::Many(v) if v.len() == n => Ok(v.clone()),
            Values::Many(v) if v.len() == 1 => Ok(vec![v[0]; n]),
            Values::Many(v) => Err(format!("expected {n} values, found {}", v.len())),
        }
    }
}

/// An independent variable's value: numbers, or `{value, units}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum ValueSpec {
    /// Numbers in the variable's own units.
    Plain(Values),
    /// Numbers in the given units.
    WithUnits {
        /// The numbers.
        value: Values,
        /// Their units.
        units: String,
    },
}

impl ValueSpec {
    /// The numbers and the units they are written in (if any).
    pub fn parts(&self) -> (&Values, Option<&str>) {
        match self {
            ValueSpec::Plain(v) => (v, None),
            ValueSpec::WithUnits { value, units } => (value, Some(units.as_str())),
        }
    }
}
