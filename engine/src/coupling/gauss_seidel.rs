//! Nonlinear block Gauss–Seidel with optional relaxation and Aitken acceleration.
//!
//! Each sweep runs the members in declaration order, each reading the latest outputs. The
//! residual is the 2-norm of the change of the block's outputs over a sweep. With Aitken the
//! update is `u ← u + θ Δ`, with `θ` from the Irons–Tuck form of Aitken's Δ² process
//! (`θₖ = θₖ₋₁ (1 − (Δₖ − Δₖ₋₁)·Δₖ / ‖Δₖ − Δₖ₋₁‖²)`), clipped to the configured limits.

use super::{block_values, norm2, set_block_values, within, BlockOutcome, BlockSolver};
use crate::error::EvalError;
use crate::model::ModelCore;
use crate::spec::GaussSeidelSpec;

/// Gauss–Seidel over a block.
#[derive(Clone, Debug)]
pub struct GaussSeidel {
    settings: GaussSeidelSpec,
    before: Vec<f64>,
    after: Vec<f64>,
    delta: Vec<f64>,
    previous_delta: Vec<f64>,
}

impl GaussSeidel {
    /// A solver with these settings.
    pub fn new(settings: GaussSeidelSpec) -> Self {
        Self {
            settings,
            before: Vec::new(),
            after: Vec::new(),
            delta: Vec::new(),
            previous_delta: Vec::new(),
        }
    }
}

impl BlockSolver for GaussSeidel {
    fn name(&self) -> &'static str {
        "gauss_seidel"
    }

    fn solve(
        &mut self,
        core: &mut ModelCore,
        members: &[usize],
    ) -> Result<BlockOutcome, EvalError> {
        let s = self.settings.clone();
        let mut history = Vec::new();
        let mut theta = s.relaxation;
        let mut first = None;
        block_values(core, members, &mut self.before);
        for it in 1..=s.max_iterations {
            for &m in members {
                core.run_component(m)?;
            }
            block_values(core, members, &mut self.after);
            self.delta.clear();
            self.delta
                .extend(self.after.iter().zip(&self.before).map(|(a, b)| a - b));
            let norm = norm2(&self.delta);
            history.push(norm);
            let norm0 = *first.get_or_insert(norm);
            if within(norm, norm0, s.atol, s.rtol) {
                return Ok(BlockOutcome::new(true, it, history));
            }
            if s.aitken && it > 1 {
                let mut num = 0.0;
                let mut den = 0.0;
                for (d, p) in self.delta.iter().zip(&self.previous_delta) {
                    num += (d - p) * d;
                    den += (d - p) * (d - p);
                }
                if den > 0.0 {
                    theta = (theta * (1.0 - num / den)).clamp(s.aitken_min, s.aitken_max);
                }
            }
            if theta != 1.0 {
                for ((a, b), d) in self.after.iter_mut().zip(&self.before).zip(&self.delta) {
                    *a = b + theta * d;
                }
                set_block_values(core, members, &self.after);
            }
            std::mem::swap(&mut self.before, &mut self.after);
            std::mem::swap(&mut self.previous_delta, &mut self.delta);
        }
        Ok(BlockOutcome::new(false, s.max_iterations, history))
    }
}
