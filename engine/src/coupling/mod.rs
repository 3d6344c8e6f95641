//! Coupling solvers of coupled blocks: Gauss–Seidel (optionally Aitken), Jacobi and Newton.
//!
//! A solver gets the model core and the block's members and brings the block's outputs to a
//! fixed point. Not converging is an outcome with its residual history, not an error; `Err` is
//! for evaluations that broke.

mod gauss_seidel;
mod jacobi;
mod newton;

pub use gauss_seidel::GaussSeidel;
pub use jacobi::Jacobi;
pub use newton::Newton;

use crate::error::EvalError;
use crate::model::ModelCore;
use crate::spec::BlockSolverSpec;

/// How one block solve ended.
#[derive(Clone, Debug, PartialEq)]
pub struct BlockOutcome {
    /// Tolerance met.
    pub converged: bool,
    /// Iterations taken.
    pub iterations: usize,
    /// Residual norms, one per iteration.
    pub residual_history: Vec<f64>,
}

/// A solver of one coupled block.
pub trait BlockSolver: Send {
    /// Its name as the YAML spells it.
    fn name(&self) -> &'static str;
    /// Solves the block in place.
    fn solve(&mut self, core: &mut ModelCore, members: &[usize])
        -> Result<BlockOutcome, EvalError>;
}

/// The solver a spec asks for.
pub fn make_solver(spec: &BlockSolverSpec) -> Box<dyn BlockSolver> {
    match spec {
        BlockSolverSpec::GaussSeidel(s) => Box::new(GaussSeidel::new(s.clone())),
        BlockSolverSpec::Jacobi(s) => Box::new(Jacobi::new(s.clone())),
        BlockSolverSpec::Newton(s) => Box::new(Newton::new(s.clone())),
    }
}

/// The block's outputs, concatenated in member order.
pub(crate) fn block_values(core: &ModelCore, members: &[usize], out: &mut Vec<f64>) {
    out.clear();
    for &m in members {
        out.extend_from_slice(&core.values[core.output_range(m)]);
    }
}

/// Writes concatenated block outputs back.
pub(crate) fn set_block_values(core: &mut ModelCore, members: &[usize], values: &[f64]) {
    let mut k = 0;
    for &m in members {
        let r = core.output_range(m);
        let n = r.len();
        core.values[r].copy_from_slice(&values[k..k + n]);
        k += n;
    }
}

/// Whether a residual norm meets `atol`, or `rtol` relative to the first norm.
pub(crate) fn within(norm: f64, first: f64, atol: f64, rtol: f64) -> bool {
    norm <= atol || norm <= rtol * first
}

impl BlockOutcome {
    pub(crate) fn new(converged: bool, iterations: usize, residual_history: Vec<f64>) -> Self {
        Self {
            converged,
            iterations,
            residual_history,
        }
    }
}

pub(crate) fn norm2(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}
