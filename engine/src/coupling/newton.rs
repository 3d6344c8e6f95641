//! Newton on a block's residuals with the exact block Jacobian.
//!
//! Residuals are in residual form (explicit `y − f(x)`, implicit `R`). The Jacobian comes from the
//! members' AD partials through [`Assembly`]; it is factored by sparse LU whose symbolic
//! factorization is computed on the first iteration and reused after. A backtracking line search
//! on the residual 2-norm (Armijo, halving) guards the step.

use super::{block_values, norm2, set_block_values, within, BlockOutcome, BlockSolver};
use crate::error::EvalError;
use crate::linalg::SparseLu;
use crate::model::{Assembly, ModelCore};
use crate::spec::NewtonSpec;

/// Newton over a block.
#[derive(Debug)]
pub struct Newton {
    settings: NewtonSpec,
    setup: Option<(Assembly, SparseLu)>,
    values: Vec<f64>,
}

impl Newton {
    /// A solver with these settings.
    pub fn new(settings: NewtonSpec) -> Self {
        Self {
            settings,
            setup: None,
            values: Vec::new(),
        }
    }

    fn residuals(
        core: &mut ModelCore,
        members: &[usize],
        r: &mut Vec<f64>,
    ) -> Result<(), EvalError> {
        r.clear();
        for &m in members {
            let n = core.slots[m].output_len;
            let start = r.len();
            r.resize(start + n, 0.0);
            core.component_residuals(m, &mut r[start..])?;
        }
        Ok(())
    }
}

impl BlockSolver for Newton {
    fn name(&self) -> &'static str {
        "newton"
    }

    fn solve(
        &mut self,
        core: &mut ModelCore,
        members: &[usize],
    ) -> Result<BlockOutcome, EvalError> {
        let s = self.settings.clone();
        if self.setup.is_none() {
            let mut unknown_of = vec![None; core.values.len()];
            let mut n = 0;
            for &m in members {
                for g in core.output_range(m) {
                    unknown_of[g] = Some(n);
                    n += 1;
                }
            }
            let none = vec![None; core.values.len()];
            let a = Assembly::new(core, members, &unknown_of, &none, n, 0);
            let lu =
                SparseLu::new(n, &a.rows_u, &a.cols_u).map_err(|e| EvalError::new("newton", e))?;
            self.setup = Some((a, lu));
        }
        let (assembly, lu) = self.setup.as_mut().expect("set above");
        let mut u = Vec::new();
        let mut r = Vec::new();
        let mut trial = Vec::new();
        let mut r_trial = Vec::new();
        let mut history = Vec::new();
        block_values(core, members, &mut u);
        Self::residuals(core, members, &mut r)?;
        let mut norm = norm2(&r);
        let norm0 = norm;
        history.push(norm);
        for it in 0..s.max_iterations {
            if within(norm, norm0, s.atol, s.rtol) {
                return Ok(BlockOutcome::new(true, it, history));
            }
            for &m in members {
                core.linearize_component(m)?;
            }
            assembly.values_u(core, &mut self.values);
            let block_name = members_name(core, members);
            let step_failed = |e: String| EvalError::new(block_name.clone(), e);
            lu.factor(&self.values).map_err(step_failed)?;
            let mut step: Vec<f64> = r.iter().map(|v| -v).collect();
            lu.solve(&mut step).map_err(step_failed)?;
            let mut t = 1.0;
            let mut backtracks = 0;
            loop {
                trial.clear();
                trial.extend(u.iter().zip(&step).map(|(a, d)| a + t * d));
                set_block_values(core, members, &trial);
                let ok = Self::residuals(core, members, &mut r_trial);
                let n_trial = if ok.is_ok() {
                    norm2(&r_trial)
                } else {
                    f64::INFINITY
                };
                let accept = n_trial.is_finite() && n_trial <= (1.0 - 1e-4 * t) * norm;
                if !s.line_search || accept || backtracks >= s.max_backtracks {
                    if !n_trial.is_finite() {
                        set_block_values(core, members, &u);
                        ok?;
                        return Err(step_failed(
                            "the Newton step gave non-finite residuals".into(),
                        ));
                    }
                    break;
                }
                t *= 0.5;
                backtracks += 1;
            }
            std::mem::swap(&mut u, &mut trial);
            std::mem::swap(&mut r, &mut r_trial);
            norm = norm2(&r);
            history.push(norm);
        }
        let converged = within(norm, norm0, s.atol, s.rtol);
        Ok(BlockOutcome::new(converged, s.max_iterations, history))
    }
}

fn members_name(core: &ModelCore, members: &[usize]) -> String {
    let names: Vec<&str> = members
        .iter()
        .map(|&m| core.slots[m].name.as_str())
        .collect();
    format!("newton block [{}]", names.join(", "))
}
