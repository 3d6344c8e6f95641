//! Where the time of many solves went: the model, its first and second derivatives, and the
//! KKT linear solver, summed over the sub-solves of a driver that runs many (the receding
//! horizon's horizons and their retries), from each solve's `metrics`.

use serde::Serialize;
use serde_json::Value;

/// The summed timing of a driver's sub-solves, s, with the linear solver's counts.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct TimeBreakdown {
    /// Solves added, failed retries included.
    pub solves: usize,
    /// Wall time of the solves themselves, s.
    pub wall_time_s: f64,
    /// Model evaluations (forward passes), s.
    pub model_time_s: f64,
    /// First derivatives: partials, chain rule and Jacobian assembly, s.
    pub jacobian_time_s: f64,
    /// Second derivatives, s.
    pub hessian_time_s: f64,
    /// Symbolic analyses of the KKT systems' pattern, and their wall time, s.
    pub analyses: usize,
    pub analysis_time_s: f64,
    /// Numeric factorizations of the KKT systems.
    pub factorizations: usize,
    /// Their wall time, s.
    pub factor_time_s: f64,
    /// Unperturbed trials taken as wrong without a factorization (`skip_unperturbed_trials`).
    pub skipped_trials: usize,
    /// Matrices the faer LBLᵀ refused, and of those the ones FERAL factored in its place.
    pub refused: usize,
    pub feral_factorizations: usize,
    /// Solves with the factors.
    pub linear_solves: usize,
    /// Their wall time, s.
    pub linear_solve_time_s: f64,
    /// What is left of the wall time: the optimizer's own work (its vectors, line search and
    /// barrier updates), posing the problem, and the linear solves of a fallback solver, s.
    pub other_time_s: f64,
}

impl TimeBreakdown {
    /// Adds one solve, from its wall time and its report's metrics (a solve without the
    /// figures, as an optimizer that has no linear solver, adds zeros for them).
    pub fn add(&mut self, wall_time_s: f64, metrics: &Value) {
        let f = |key: &str| metrics.get(key).and_then(Value::as_f64).unwrap_or(0.0);
        let ls = |key: &str| metrics.pointer(&format!("/linear_solver/{key}"));
        let count = |key: &str| ls(key).and_then(Value::as_u64).unwrap_or(0) as usize;
        let secs = |key: &str| ls(key).and_then(Value::as_f64).unwrap_or(0.0);
        self.solves += 1;
        self.wall_time_s += wall_time_s;
        self.model_time_s += f("model_time_s");
        self.jacobian_time_s += f("jacobian_time_s");
        self.hessian_time_s += f("hessian_time_s");
        self.analyses += count("analyses");
        self.analysis_time_s += secs("analysis_time_s");
        self.factorizations += count("factorizations");
        self.factor_time_s += secs("factor_time_s");
        self.skipped_trials += count("skipped_trials");
        self.refused += count("refused");
        self.feral_factorizations += count("feral_factorizations");
        self.linear_solves += count("solves");
        self.linear_solve_time_s += secs("solve_time_s");
        self.other_time_s = self.wall_time_s
            - self.model_time_s
            - self.jacobian_time_s
            - self.hessian_time_s
            - self.analysis_time_s
            - self.factor_time_s
            - self.linear_solve_time_s;
    }

    /// One line: the wall time and each part's share of it.
    pub fn summary(&self) -> String {
        let share = |t: f64| {
            if self.wall_time_s > 0.0 {
                100.0 * t / self.wall_time_s
            } else {
                0.0
            }
        };
        format!(
            "{:.1} s over {} solves: KKT analyses {:.0} % ({}), factorizations {:.0} % ({}), \
             solves {:.0} %, \
             Jacobians {:.0} %, Hessians {:.0} %, model {:.0} %, the optimizer and setup {:.0} %",
            self.wall_time_s,
            self.solves,
            share(self.analysis_time_s),
            self.analyses,
            share(self.factor_time_s),
            self.factorizations,
            share(self.linear_solve_time_s),
            share(self.jacobian_time_s),
            share(self.hessian_time_s),
            share(self.model_time_s),
            share(self.other_time_s),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn solves_add_up_and_the_rest_is_what_the_parts_leave() {
        let mut t = TimeBreakdown::default();
        let one = json!({
            "model_time_s": 0.1, "jacobian_time_s": 0.2, "hessian_time_s": 0.3,
            "linear_solver": {"factorizations": 4, "factor_time_s": 0.15, "solves": 6,
                              "solve_time_s": 0.05, "skipped_trials": 3, "refused": 2,
                              "feral_factorizations": 1}
        });
        t.add(1.0, &one);
        // a solve by an optimizer without a linear solver adds its wall time only
        t.add(0.5, &json!({"model_time_s": 0.1, "linear_solver": null}));
        assert_eq!((t.solves, t.factorizations, t.linear_solves), (2, 4, 6));
        assert_eq!(
            (t.skipped_trials, t.refused, t.feral_factorizations),
            (3, 2, 1)
        );
        assert!((t.model_time_s - 0.2).abs() < 1e-12);
        assert!((t.other_time_s - (1.5 - 0.2 - 0.2 - 0.3 - 0.15 - 0.05)).abs() < 1e-12);
        let line = t.summary();
        assert!(
            line.starts_with("1.5 s over 2 solves: KKT analyses 0 % (0), factorizations 10 % (4)"),
            "{line}"
        );
    }
}
