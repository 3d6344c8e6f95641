//! Nonlinear block Jacobi: every member runs on the outputs of the previous sweep.

use super::{block_values, norm2, within, BlockOutcome, BlockSolver};
use crate::error::EvalError;
use crate::model::ModelCore;
use crate::spec::JacobiSpec;

/// Jacobi over a block.
#[derive(Clone, Debug)]
pub struct Jacobi {
    settings: JacobiSpec,
    before: Vec<f64>,
    after: Vec<f64>,
}

impl Jacobi {
    /// A solver with these settings.
    pub fn new(settings: JacobiSpec) -> Self {
        Self {
            settings,
            before: Vec::new(),
            after: Vec::new(),
        }
    }
}

impl BlockSolver for Jacobi {
    fn name(&self) -> &'static str {
        "jacobi"
    }

    fn solve(
        &mut self,
        core: &mut ModelCore,
        members: &[usize],
    ) -> Result<BlockOutcome, EvalError> {
        let s = self.settings.clone();
        let mut history = Vec::new();
        let mut first = None;
        block_values(core, members, &mut self.before);
        for it in 1..=s.max_iterations {
            for &m in members {
                core.gather(m);
            }
            for &m in members {
                core.solve_gathered(m)?;
            }
            block_values(core, members, &mut self.after);
            let d: Vec<f64> = self
                .after
                .iter()
                .zip(&self.before)
                .map(|(a, b)| a - b)
                .collect();
            let norm = norm2(&d);
            history.push(norm);
            let norm0 = *first.get_or_insert(norm);
            if within(norm, norm0, s.atol, s.rtol) {
                return Ok(BlockOutcome::new(true, it, history));
            }
            std::mem::swap(&mut self.before, &mut self.after);
        }
        Ok(BlockOutcome::new(false, s.max_iterations, history))
    }
}
