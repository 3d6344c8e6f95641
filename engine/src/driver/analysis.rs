//! The `analysis` driver: run the model once, coupling solvers included.

use super::report::{Counts, Report};
use super::Problem;
use serde_json::json;

/// Runs the model once and reports every variable.
pub fn run(problem: &mut Problem) -> Report {
    let (status, message, blocks) = match problem.model.run() {
        Ok(r) if r.converged => ("converged", "the model converged".to_string(), r.blocks),
        Ok(r) => (
            "max_iterations",
            "a coupled block did not reach its tolerance".to_string(),
            r.blocks,
        ),
        Err(e) => ("failed", format!("the evaluation failed: {e}"), Vec::new()),
    };
    let iterations = blocks.iter().map(|b| b.iterations).sum();
    let mut report = super::mdf::base_report(problem, "none", status, message);
    report.iterations = iterations;
    report.counts = Counts {
        model_evaluations: 1,
        ..Default::default()
    };
    report.outputs = problem.variable_values();
    report.metrics = json!({ "blocks": blocks });
    report
}
