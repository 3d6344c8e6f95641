//! The `mdf` driver: one NLP over the design variables, the coupling solvers inside every
//! evaluation, and exact totals through the converged blocks.

use super::report::{ConstraintReport, Counts, ObjectiveReport, Report};
use super::{Problem, RunOptions, Targets};
use crate::error::EvalError;
use crate::model::{BlockReport, Model};
use crate::nlp::{Nlp, NlpScaling};
use crate::spec::TotalsMode;
use crate::totals::Totals;
use serde_json::json;

/// The MDF formulation of a problem as an [`Nlp`]: `x` is the design variables' elements,
/// `g` the constraints' elements. Evaluations are cached on `x`.
#[derive(Debug)]
pub struct MdfProblem<'a> {
    model: &'a mut Model,
    targets: &'a Targets,
    totals: Totals,
    mode: TotalsMode,
    n: usize,
    m: usize,
    evaluated_at: Option<Vec<f64>>,
    linearized_at: Option<Vec<f64>>,
    f: f64,
    g: Vec<f64>,
    jac: Vec<f64>,
    /// Full model runs.
    pub model_evaluations: usize,
    /// Total-derivative evaluations.
    pub linearizations: usize,
    /// Coupling iterations, summed over runs.
    pub coupling_iterations: usize,
    /// Runs in which a coupled block missed its tolerance.
    pub unconverged_runs: usize,
    /// The last evaluation error seen.
    pub last_error: Option<EvalError>,
    /// The last run's block reports.
    pub last_blocks: Vec<BlockReport>,
}

impl<'a> MdfProblem<'a> {
    /// Poses the NLP of a model and its targets.
    pub fn new(
        model: &'a mut Model,
        targets: &'a Targets,
        mode: TotalsMode,
    ) -> Result<Self, String> {
        let objective = targets
            .objective
            .as_ref()
            .ok_or("the mdf driver needs an `objective`")?;
        if targets.design.is_empty() {
            return Err("the mdf driver needs at least one design variable".into());
        }
        let design: Vec<_> = targets.design.iter().map(|d| d.var.clone()).collect();
        let mut functions = vec![objective.var.clone()];
        functions.extend(targets.constraints.iter().map(|c| c.var.clone()));
        let totals = Totals::new(&model.core, &design, &functions)?;
        let n = design.iter().map(|d| d.size).sum();
        let m = targets.constraints.iter().map(|c| c.var.size).sum();
        Ok(Self {
            model,
            targets,
            totals,
            mode,
            n,
            m,
            evaluated_at: None,
            linearized_at: None,
            f: 0.0,
            g: vec![0.0; m],
            jac: Vec::new(),
            model_evaluations: 0,
            linearizations: 0,
            coupling_iterations: 0,
            unconverged_runs: 0,
            last_error: None,
            last_blocks: Vec::new(),
        })
    }

    fn set_x(&mut self, x: &[f64]) {
        let mut k = 0;
        for d in &self.targets.design {
            let r = self.model.core.global_range(&d.var);
            let len = r.len();
            self.model.core.values[r].copy_from_slice(&x[k..k + len]);
            k += len;
        }
    }

    fn evaluate(&mut self, x: &[f64]) -> Result<(), EvalError> {
        if self.evaluated_at.as_deref() == Some(x) {
            return Ok(());
        }
        self.evaluated_at = None;
        self.set_x(x);
        self.model_evaluations += 1;
        let report = self.model.run().inspect_err(|e| {
            self.last_error = Some(e.clone());
        })?;
        self.coupling_iterations += report.blocks.iter().map(|b| b.iterations).sum::<usize>();
        if !report.converged {
            self.unconverged_runs += 1;
        }
        self.last_blocks = report.blocks;
        let core = &self.model.core;
        let o = self.targets.objective.as_ref().expect("checked in new");
        let sign = if o.maximize { -1.0 } else { 1.0 };
        self.f = sign * core.values[core.global_range(&o.var).start];
        let mut k = 0;
        for c in &self.targets.constraints {
            for g in core.global_range(&c.var) {
                self.g[k] = core.values[g];
                k += 1;
            }
        }
        self.evaluated_at = Some(x.to_vec());
        Ok(())
    }

    fn linearize(&mut self, x: &[f64]) -> Result<(), EvalError> {
        self.evaluate(x)?;
        if self.linearized_at.as_deref() == Some(x) {
            return Ok(());
        }
        self.linearizations += 1;
        self.jac = self
            .totals
            .compute(&mut self.model.core, self.mode)
            .inspect_err(|e| self.last_error = Some(e.clone()))?;
        if self.targets.objective.as_ref().is_some_and(|o| o.maximize) {
            for v in &mut self.jac[..self.n] {
                *v = -*v;
            }
        }
        self.linearized_at = Some(x.to_vec());
        Ok(())
    }

    /// The totals' mode after `auto` is resolved.
    pub fn resolved_mode(&self) -> TotalsMode {
        self.totals.resolve_mode(self.mode)
    }

    /// The dense Jacobian of [objective; constraints] at `x` (rows × n, row-major).
    pub fn total_jacobian(&mut self, x: &[f64]) -> Result<Vec<f64>, EvalError> {
        self.linearize(x)?;
        Ok(self.jac.clone())
    }

    /// Objective (as minimized) and constraints at `x`.
    pub fn functions(&mut self, x: &[f64]) -> Result<Vec<f64>, EvalError> {
        self.evaluate(x)?;
        let mut v = vec![self.f];
        v.extend_from_slice(&self.g);
        Ok(v)
    }
}

impl Nlp for MdfProblem<'_> {
    fn num_variables(&self) -> usize {
        self.n
    }

    fn num_constraints(&self) -> usize {
        self.m
    }

    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let lower = self
            .targets
            .design
            .iter()
            .flat_map(|d| d.lower.clone())
            .collect();
        let upper = self
            .targets
            .design
            .iter()
            .flat_map(|d| d.upper.clone())
            .collect();
        (lower, upper)
    }

    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let lower = self
            .targets
            .constraints
            .iter()
            .flat_map(|c| c.lower.clone())
            .collect();
        let upper = self
            .targets
            .constraints
            .iter()
            .flat_map(|c| c.upper.clone())
            .collect();
        (lower, upper)
    }

    fn initial_point(&self) -> Vec<f64> {
        let core = &self.model.core;
        self.targets
            .design
            .iter()
            .flat_map(|d| match &d.initial {
                Some(v) => v.clone(),
                None => core.values[core.global_range(&d.var)].to_vec(),
            })
            .collect()
    }

    fn scaling(&self) -> NlpScaling {
        NlpScaling {
            x_scaler: self
                .targets
                .design
                .iter()
                .flat_map(|d| d.scaler.clone())
                .collect(),
            x_adder: self
                .targets
                .design
                .iter()
                .flat_map(|d| d.adder.clone())
                .collect(),
            f_scaler: self.targets.objective.as_ref().map_or(1.0, |o| o.scaler),
            g_scaler: self
                .targets
                .constraints
                .iter()
                .flat_map(|c| c.scaler.clone())
                .collect(),
            g_adder: self
                .targets
                .constraints
                .iter()
                .flat_map(|c| c.adder.clone())
                .collect(),
        }
    }

    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        self.evaluate(x)?;
        Ok(self.f)
    }

    fn gradient(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError> {
        self.linearize(x)?;
        grad.copy_from_slice(&self.jac[..self.n]);
        Ok(())
    }

    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        self.evaluate(x)?;
        g.copy_from_slice(&self.g);
        Ok(())
    }

    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        let rows = (0..self.m)
            .flat_map(|i| std::iter::repeat_n(i, self.n))
            .collect();
        let cols = (0..self.m).flat_map(|_| 0..self.n).collect();
        (rows, cols)
    }

    fn jacobian_values(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError> {
        self.linearize(x)?;
        values.copy_from_slice(&self.jac[self.n..]);
        Ok(())
    }

    fn variable_names(&self) -> Vec<String> {
        self.targets
            .design
            .iter()
            .flat_map(|d| (0..d.var.size).map(move |k| format!("{}[{k}]", d.name)))
            .collect()
    }

    fn constraint_names(&self) -> Vec<String> {
        self.targets
            .constraints
            .iter()
            .flat_map(|c| (0..c.var.size).map(move |k| format!("{}[{k}]", c.name)))
            .collect()
    }
}

/// A report with the problem's current objective, design variables and constraints filled in.
pub(super) fn base_report(
    problem: &Problem,
    optimizer: &str,
    status: &str,
    message: String,
) -> Report {
    let core = &problem.model.core;
    let tol = problem.spec.optimizer.constraint_tolerance();
    let t = &problem.targets;
    let objective = t.objective.as_ref().map(|o| ObjectiveReport {
        name: o.name.clone(),
        value: core.values[core.global_range(&o.var).start],
    });
    let design_variables = t
        .design
        .iter()
        .map(|d| {
            (
                d.name.clone(),
                core.values[core.global_range(&d.var)].to_vec(),
            )
        })
        .collect();
    let constraints = t
        .constraints
        .iter()
        .map(|c| {
            let value = core.values[core.global_range(&c.var)].to_vec();
            let finite = |v: f64| v.is_finite().then_some(v);
            let satisfied = value
                .iter()
                .enumerate()
                // the optimizer's tolerance applies to the scaled constraint; an interior
                // point also relaxes each bound by 1e-8 of its size (IPOPT's bound_relax_factor)
                .all(|(k, &v)| {
                    let t = tol / c.scaler[k].abs().max(f64::MIN_POSITIVE);
                    let relax = |b: f64| t + 1e-8 * b.abs().max(1.0);
                    v >= c.lower[k] - relax(c.lower[k]) && v <= c.upper[k] + relax(c.upper[k])
                });
            (
                c.name.clone(),
                ConstraintReport {
                    value,
                    lower: c.lower.iter().map(|&v| finite(v)).collect(),
                    upper: c.upper.iter().map(|&v| finite(v)).collect(),
                    satisfied,
                },
            )
        })
        .collect();
    let outputs = problem
        .spec
        .outputs
        .iter()
        .filter_map(|n| {
            core.resolve(n)
                .ok()
                .map(|r| (n.clone(), core.values[core.global_range(&r)].to_vec()))
        })
        .collect();
    Report {
        problem: problem.spec.name.clone(),
        driver: problem.spec.driver.name().to_string(),
        optimizer: optimizer.to_string(),
        status: status.to_string(),
        message,
        objective,
        design_variables,
        constraints,
        iterations: 0,
        counts: Counts::default(),
        wall_time_s: 0.0,
        outputs,
        metrics: json!({}),
        warnings: Vec::new(),
        duals: None,
        timeseries: None,
        sweep_timeseries: Vec::new(),
    }
}

/// Runs the MDF optimization.
pub fn run(problem: &mut Problem, mode: TotalsMode, options: &RunOptions) -> Report {
    let spec = problem.spec.optimizer.clone();
    let name = spec.name();
    let targets = problem.targets.clone();
    let mut nlp = match MdfProblem::new(&mut problem.model, &targets, mode) {
        Ok(n) => n,
        Err(e) => return base_report(problem, name, "failed", e),
    };
    let result = super::solve::optimize(&spec, &mut nlp, options);
    // leave the model at the reported point
    let x = result.point.x.clone();
    let _ = nlp.objective(&x);
    let (evals, lins, coupling, unconverged, mode_used) = (
        nlp.model_evaluations,
        nlp.linearizations,
        nlp.coupling_iterations,
        nlp.unconverged_runs,
        nlp.resolved_mode(),
    );
    let error = nlp.last_error.clone();
    drop(nlp);
    let mut message = result.message.clone();
    if let (Some(e), crate::optimize::Status::Failed) = (&error, result.status) {
        if !message.contains(&e.message) {
            message = format!("{message}; last evaluation error: {e}");
        }
    }
    let mut report = base_report(problem, name, result.status.as_str(), message);
    report.iterations = result.iterations;
    report.counts.model_evaluations = evals;
    report.counts.linearizations = lins;
    report.metrics = json!({
        "optimizer_history": result.history,
        "multipliers": result.multipliers,
        "coupling_iterations": coupling,
        "unconverged_model_runs": unconverged,
        "totals_mode": match mode_used { TotalsMode::Adjoint => "adjoint", _ => "forward" },
        "function_evaluations": result.function_evaluations,
        "gradient_evaluations": result.gradient_evaluations,
    });
    report
}
