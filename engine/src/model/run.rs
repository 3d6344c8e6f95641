//! Running the model: the execution sequence, with each coupled block handed to its solver.

use super::{ExecutionStep, Model, ModelCore, Slot};
use crate::component::ComputeError;
use crate::error::EvalError;
use serde::Serialize;

/// What one coupled block's solve did. Non-convergence is recorded, not raised.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BlockReport {
    /// Members, by name.
    pub components: Vec<String>,
    /// Solver name.
    pub solver: String,
    /// Whether the tolerance was met.
    pub converged: bool,
    /// Iterations taken.
    pub iterations: usize,
    /// Residual norm after each iteration (the first entry is the initial norm).
    pub residual_history: Vec<f64>,
}

/// What one model run did.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct RunReport {
    /// Whether every block converged.
    pub converged: bool,
    /// One report per coupled block.
    pub blocks: Vec<BlockReport>,
}

impl ModelCore {
    /// Gathers a component's inputs and runs it, writing its outputs into the global vector.
    pub fn run_component(&mut self, c: usize) -> Result<(), EvalError> {
        self.gather(c);
        self.solve_gathered(c)
    }

    /// An explicit component's outputs `f(x)` at the current inputs, written into `out` (the
    /// model's values are left as they are).
    pub fn explicit_values(&mut self, c: usize, out: &mut [f64]) -> Result<(), EvalError> {
        self.gather(c);
        let slot = &mut self.slots[c];
        slot.evaluations += 1;
        let result = slot.discipline.solve(&slot.inputs, out);
        result.map_err(|e| self.eval_error(c, e.message))
    }

    /// Residuals of a component at the current values (explicit: `y − f(x)`).
    pub fn component_residuals(&mut self, c: usize, out: &mut [f64]) -> Result<(), EvalError> {
        self.gather(c);
        let range = self.output_range(c);
        let slot = &mut self.slots[c];
        slot.evaluations += 1;
        let result = slot
            .discipline
            .residuals(&slot.inputs, &self.values[range], out);
        result.map_err(|e| self.eval_error(c, e.message))
    }

    /// Linearizes a component at the current values into its `partials` buffer.
    pub fn linearize_component(&mut self, c: usize) -> Result<(), EvalError> {
        self.gather(c);
        let range = self.output_range(c);
        let result = self.slots[c].linearize_gathered(&self.values[range]);
        result.map_err(|e| self.eval_error(c, e.message))
    }

    /// Runs a component on inputs already gathered (Jacobi sweeps gather all first).
    pub fn solve_gathered(&mut self, c: usize) -> Result<(), EvalError> {
        let range = self.output_range(c);
        let slot = &mut self.slots[c];
        slot.evaluations += 1;
        let result = slot.discipline.solve(&slot.inputs, &mut self.values[range]);
        result.map_err(|e| self.eval_error(c, e.message))
    }

    /// An evaluation error naming the component and its current inputs.
    pub fn eval_error(&self, c: usize, message: String) -> EvalError {
        let slot = &self.slots[c];
        let inputs = slot
            .discipline
            .io()
            .inputs()
            .iter()
            .map(|v| {
                (
                    v.name.clone(),
                    slot.inputs[v.offset..v.offset + v.size()].to_vec(),
                )
            })
            .collect();
        EvalError {
            component: slot.name.clone(),
            message,
            inputs,
        }
    }
}

impl Model {
    /// Runs the execution sequence once. `Err` only for broken evaluations (NaN, failed inner
    /// solves); a block that does not converge is reported in the [`RunReport`].
    pub fn run(&mut self) -> Result<RunReport, EvalError> {
        let mut report = RunReport {
            converged: true,
            blocks: Vec::new(),
        };
        for step in self.sequence.clone() {
            match step {
                ExecutionStep::Component(c) => self.core.run_component(c)?,
                ExecutionStep::Block(k) => {
                    let block = &mut self.blocks[k];
                    let outcome = block.solver.solve(&mut self.core, &block.members)?;
                    report.converged &= outcome.converged;
                    report.blocks.push(BlockReport {
                        components: block
                            .members
                            .iter()
                            .map(|&m| self.core.slots[m].name.clone())
                            .collect(),
                        solver: block.solver.name().to_string(),
                        converged: outcome.converged,
                        iterations: outcome.iterations,
                        residual_history: outcome.residual_history,
                    });
                }
            }
        }
        Ok(report)
    }

    /// Sets the values of an independent source (in its own units).
    pub fn set_source(&mut self, source: usize, values: &[f64]) {
        let s = &self.core.sources[source];
        self.core.values[s.offset..s.offset + s.size].copy_from_slice(values);
    }
}

impl Slot {
    /// Linearizes the discipline on its gathered inputs and its `outputs` into `partials`,
    /// counting the linearization.
    pub(crate) fn linearize_gathered(&mut self, outputs: &[f64]) -> Result<(), ComputeError> {
        self.linearizations += 1;
        self.discipline
            .linearize(&self.inputs, outputs, &mut self.partials)
    }
}
