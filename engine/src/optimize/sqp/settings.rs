//! Settings of the SQP optimizer, as the YAML spells them.

use serde::{Deserialize, Serialize};

/// Settings of [`Sqp`](super::Sqp). Every field has a default, unknown keys are rejected.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct SqpSettings {
    /// Iteration limit (major iterations).
    pub max_iterations: usize,
    /// KKT optimality tolerance on the scaled problem (relative to `max(1, |f|)`).
    pub tolerance: f64,
    /// Largest acceptable constraint violation, absolute, on the unscaled constraints.
    pub constraint_tolerance: f64,
    /// IPOPT's "acceptable level": a feasible iterate whose optimality is within this
    /// tolerance (relative, as `tolerance`) for `acceptable_iterations` iterations in a row
    /// ends the run as converged, when round-off keeps the multipliers from reaching
    /// `tolerance` and the steps have shrunk to nothing.
    pub acceptable_tolerance: f64,
    /// Iterations in a row at the acceptable level that end the run (0: never; IPOPT's 15).
    pub acceptable_iterations: usize,
    /// Backtracks allowed in one line search before the optimizer gives up.
    pub max_line_search: usize,
    /// Sufficient-decrease (Armijo) constant of the line search, in (0, 1).
    pub armijo: f64,
    /// Powell damping threshold of the BFGS update, in [0, 1).
    pub bfgs_damping: f64,
    /// Accepted steps in a row cut below 2 % of the QP step after which the BFGS model starts
    /// over from the identity (0: never). A stale model on curved constraints otherwise makes
    /// the iterates crawl at a thousandth of each step.
    pub bfgs_restart: usize,
    /// Whether the caller should print the iteration table (stored, not used by the optimizer).
    pub print: bool,
    /// QP subproblem solver: `auto` (dense active set up to 200 variables, Clarabel beyond and
    /// as the fallback), `dense`, or `clarabel`.
    pub qp_solver: QpSolver,
}

/// The solver of the QP subproblems.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum QpSolver {
    /// Dense Goldfarb–Idnani for small problems, Clarabel otherwise; Clarabel whenever the dense
    /// solve fails (infeasible or degenerate linearization, elastic mode).
    #[default]
    Auto,
    /// Dense Goldfarb–Idnani first whatever the size, Clarabel as the fallback.
    Dense,
    /// Clarabel only.
    Clarabel,
}

impl Default for SqpSettings {
    fn default() -> Self {
        Self {
            max_iterations: 100,
            tolerance: 1e-8,
            constraint_tolerance: 1e-8,
            acceptable_tolerance: 1e-6,
            acceptable_iterations: 15,
            max_line_search: 20,
            armijo: 1e-4,
            bfgs_damping: 0.2,
            bfgs_restart: 10,
            print: true,
            qp_solver: QpSolver::Auto,
        }
    }
}

impl SqpSettings {
    /// Checks that every value is usable; the message names the field and what was found.
    pub fn validate(&self) -> Result<(), String> {
        self.check().map_err(|(_, message)| message)
    }

    /// As [`validate`](Self::validate), with the failing field's name, so that a file's loader
    /// can point at it.
    pub fn check(&self) -> Result<(), (String, String)> {
        use crate::optimize::settings_check::{at_least_one, failure, positive};
        positive(&[
            ("tolerance", self.tolerance),
            ("constraint_tolerance", self.constraint_tolerance),
            ("acceptable_tolerance", self.acceptable_tolerance),
        ])?;
        at_least_one(&[("max_line_search", self.max_line_search)])?;
        if !(self.armijo > 0.0 && self.armijo < 1.0) {
            return Err(failure(
                "armijo",
                format!("armijo must lie in (0, 1), found {}", self.armijo),
            ));
        }
        if !(self.bfgs_damping >= 0.0 && self.bfgs_damping < 1.0) {
            return Err(failure(
                "bfgs_damping",
                format!(
                    "bfgs_damping must lie in [0, 1), found {}",
                    self.bfgs_damping
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::de::value::{Error as ValueError, MapDeserializer};

    fn from_pairs(pairs: Vec<(&'static str, f64)>) -> Result<SqpSettings, ValueError> {
        SqpSettings::deserialize(MapDeserializer::new(pairs.into_iter()))
    }

    #[test]
    fn defaults_are_valid() {
        let s = SqpSettings::default();
        assert_eq!(s.max_iterations, 100);
        assert_eq!(s.tolerance, 1e-8);
        assert_eq!(s.max_line_search, 20);
        assert_eq!(s.bfgs_restart, 10);
        assert!(s.print);
        assert!(s.validate().is_ok());
    }

    #[test]
    fn missing_keys_take_defaults_and_unknown_keys_are_rejected() {
        let s = from_pairs(vec![("tolerance", 1e-6)]).unwrap();
        assert_eq!(s.tolerance, 1e-6);
        assert_eq!(s.armijo, 1e-4);
        let err = from_pairs(vec![("tolerence", 1e-6)]).unwrap_err();
        assert!(err.to_string().contains("tolerence"), "{err}");
    }

    #[test]
    fn bad_values_are_named() {
        let mut s = SqpSettings {
            tolerance: -1.0,
            ..SqpSettings::default()
        };
        assert!(s.validate().unwrap_err().contains("tolerance"));
        s.tolerance = 1e-8;
        s.armijo = 1.5;
        assert!(s.validate().unwrap_err().contains("armijo"));
        s.armijo = 1e-4;
        s.bfgs_damping = f64::NAN;
        assert!(s.validate().unwrap_err().contains("bfgs_damping"));
        s.bfgs_damping = 0.2;
        s.max_line_search = 0;
        assert!(s.validate().unwrap_err().contains("max_line_search"));
    }
}
