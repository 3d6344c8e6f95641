//! Conditions of the mode logic: `lhs >= rhs` or `lhs <= rhs`, two formulas in the `expr`
//! language over the model's scalar variables, kept as one function `g` that is true where
//! `g ≥ 0`, so that an instant where it becomes true can be located between two samples.

use crate::expr::Expression;
use crate::model::{ModelCore, VarRef};

/// `lhs >= rhs` (or `lhs <= rhs`) as the expression `g` that is ≥ 0 where it holds.
pub(crate) fn comparison(text: &str) -> Result<Expression, String> {
    let (lhs, rhs, flip) = match (text.find(">="), text.find("<=")) {
        (Some(k), None) => (&text[..k], &text[k + 2..], false),
        (None, Some(k)) => (&text[..k], &text[k + 2..], true),
        _ => {
            return Err(format!(
                "`{text}` must compare two formulas with exactly one `>=` or `<=`"
            ))
        }
    };
    if rhs.contains(">=") || rhs.contains("<=") {
        return Err(format!(
            "`{text}` must compare two formulas with exactly one `>=` or `<=`"
        ));
    }
    let formula = if flip {
        format!("g = ({rhs}) - ({lhs})")
    } else {
        format!("g = ({lhs}) - ({rhs})")
    };
    Expression::parse(&formula).map_err(|e| format!("`{text}`: {e}"))
}

/// Where a condition's `g` becomes true between `(t0, g0)` and `(t1, g1)`: from below zero to
/// zero or above, at the linear interpolation of its zero (`None` when it does not).
pub(crate) fn crossing(t0: f64, g0: f64, t1: f64, g1: f64) -> Option<f64> {
    (g0 < 0.0 && g1 >= 0.0).then(|| t0 + (t1 - t0) * g0 / (g0 - g1))
}

/// A compiled condition.
#[derive(Clone, Debug)]
pub struct Condition {
    /// As written.
    pub text: String,
    expression: Expression,
    args: Vec<VarRef>,
}

impl Condition {
    /// Parses `text` and resolves its variables in `core` (each a scalar).
    pub fn parse(text: &str, core: &ModelCore) -> Result<Self, String> {
        let expression = comparison(text)?;
        let mut args = Vec::new();
        for name in expression.inputs() {
            let r = core.resolve(name).map_err(|e| format!("`{text}`: {e}"))?;
            if r.size != 1 {
                return Err(format!(
                    "`{text}`: `{name}` has {} elements; a condition reads scalars (write `{name}[0]`)",
                    r.size
                ));
            }
            args.push(r);
        }
        Ok(Self {
            text: text.to_string(),
            expression,
            args,
        })
    }

    /// `g` at the model's current values: the condition holds where it is ≥ 0.
    pub fn value(&self, core: &ModelCore) -> f64 {
        let values: Vec<[f64; 1]> = self
            .args
            .iter()
            .map(|r| [core.values[core.global_range(r).start]])
            .collect();
        let slices: Vec<&[f64]> = values.iter().map(|v| v.as_slice()).collect();
        let mut out = [0.0];
        self.expression.evaluate(&slices, &mut out);
        out[0]
    }
}
