//! The `monolithic` driver: one NLP that owns everything.
//!
//! Variables are the design variables' elements and every output of every component; the
//! components' residuals (`y − f(x)` for explicit components, `R(x, y)` for implicit ones) are
//! equality constraints, beside the problem's own constraints. No coupling solver runs inside an
//! evaluation: consistency is the optimizer's to reach, all at once (the SAND form). The
//! Jacobian is assembled from each component's AD partials and the Hessian of the Lagrangian from
//! each component's second-order AD, weighted by its residuals' multipliers, so `ipm` gets exact
//! sparse second derivatives; if a component has none, `hessian_structure` is `None` and the
//! optimizer falls back to quasi-Newton.

use super::report::Report;
use super::{Problem, RunOptions, Targets};
use crate::component::Kind;
use crate::error::EvalError;
use crate::model::Model;
use crate::nlp::{Nlp, NlpScaling};
use crate::spec::MonolithicStart;
use serde_json::json;
use std::collections::HashMap;

/// One contribution to a sparse matrix entry.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Term {
    entry: usize,
    comp: usize,
    /// Index into the component's partial (or Hessian) values; `usize::MAX` for a constant.
    at: usize,
    scale: f64,
}

/// Unique positions with the terms that fill them.
#[derive(Clone, Debug, Default)]
struct Sparse {
    rows: Vec<usize>,
    cols: Vec<usize>,
    index: HashMap<(usize, usize), usize>,
    terms: Vec<Term>,
}

impl Sparse {
    fn add(&mut self, row: usize, col: usize, comp: usize, at: usize, scale: f64) {
        let next = self.rows.len();
        let entry = *self.index.entry((row, col)).or_insert(next);
        if entry == next {
            self.rows.push(row);
            self.cols.push(col);
        }
        self.terms.push(Term {
            entry,
            comp,
            at,
            scale,
        });
    }
}

/// An objective computed by an explicit component: (component, output row, the row's partials as
/// (partial index, variable, unit factor)).
type ObjectiveFormula = (usize, usize, Vec<(usize, usize, f64)>);

/// The all-at-once NLP of a model and its targets.
#[derive(Debug)]
pub struct MonolithicProblem<'a> {
    model: &'a mut Model,
    targets: &'a Targets,
    /// Global index of each variable.
    globals: Vec<usize>,
    /// Variable of each global index.
    var_of: Vec<Option<usize>>,
    first_output: usize,
    n_residuals: usize,
    /// Equation rows of each output (global index): (row, sign of its component's partials).
    eq_rows: Vec<Vec<(usize, f64)>>,
    /// Global indices of the constraint elements.
    constraint_globals: Vec<usize>,
    jac: Sparse,
    hess: Option<Sparse>,
    hess_buffers: Vec<Vec<f64>>,
    /// When the objective is an explicit component's output: that component, its row, and the
    /// row's partials as (partial index, variable, unit factor). The objective is then that
    /// output's formula of its inputs, not its free variable, so the optimizer cannot lower it
    /// by breaking consistency.
    objective_formula: Option<ObjectiveFormula>,
    x0: Vec<f64>,
    /// Model evaluations (residual passes).
    pub evaluations: usize,
    /// Jacobian evaluations.
    pub jacobians: usize,
    /// Hessian evaluations.
    pub hessians: usize,
    /// Wall time spent in Jacobian evaluations, s.
    pub jacobian_time: f64,
    /// Wall time spent in Hessian evaluations, s.
    pub hessian_time: f64,
}

impl<'a> MonolithicProblem<'a> {
    /// Poses the all-at-once NLP; the output variables start from the model's current values.
    pub fn new(model: &'a mut Model, targets: &'a Targets) -> Result<Self, String> {
        if targets.objective.is_none() {
            return Err("the monolithic driver needs an `objective`".into());
        }
        let core = &model.core;
        let nglob = core.values.len();
        let first_output = core
            .sources
            .get(core.independents)
            .map_or(nglob, |s| s.offset);
        let mut var_of = vec![None; nglob];
        let mut globals = Vec::new();
        for d in &targets.design {
            for g in core.global_range(&d.var) {
                if var_of[g].is_some() {
                    return Err(format!("design variable `{}` overlaps another", d.name));
                }
                var_of[g] = Some(globals.len());
                globals.push(g);
            }
        }
        let n_design = globals.len();
        // an explicit component's output that no component reads needs no variable: where it is
        // constrained, its formula is the constraint row itself
        let mut read = vec![false; core.sources.len()];
        for slot in &core.slots {
            for l in &slot.links {
                read[l.source] = true;
            }
        }
        let mut leaf = vec![false; nglob];
        for (k, src) in core.sources.iter().enumerate().skip(core.independents) {
            let explicit = src
                .owner
                .is_some_and(|o| core.slots[o].discipline.kind() == Kind::Explicit);
            if explicit && !read[k] {
                leaf[src.offset..src.offset + src.size].fill(true);
            }
        }
        // equation rows of each output: (row, sign of the component's partials in that row)
        let mut eq_rows: Vec<Vec<(usize, f64)>> = vec![Vec::new(); nglob];
        let mut n_residuals = 0;
        for (g, v) in var_of.iter_mut().enumerate().skip(first_output) {
            if leaf[g] {
                continue;
            }
            *v = Some(globals.len());
            globals.push(g);
            let owner = core
                .sources
                .iter()
                .find(|s| g >= s.offset && g < s.offset + s.size)
                .and_then(|s| s.owner)
                .expect("outputs have owners");
            let sign = match core.slots[owner].discipline.kind() {
                Kind::Implicit => 1.0,
                Kind::Explicit => -1.0,
            };
            eq_rows[g].push((n_residuals, sign));
            n_residuals += 1;
        }
        let constraint_globals: Vec<usize> = targets
            .constraints
            .iter()
            .flat_map(|c| core.global_range(&c.var))
            .collect();
        for (k, &g) in constraint_globals.iter().enumerate() {
            if leaf[g] {
                eq_rows[g].push((n_residuals + k, 1.0));
            }
        }

        // Jacobian: residual rows of non-leaf outputs, then the constraint rows
        let mut jac = Sparse::default();
        let mut hess = Some(Sparse::default());
        for (c, slot) in core.slots.iter().enumerate() {
            let d = &slot.discipline;
            let n_in = d.io().input_len();
            let implicit = d.kind() == Kind::Implicit;
            let mut col_global = vec![(usize::MAX, 0.0); n_in];
            for l in &slot.links {
                for e in 0..l.size {
                    col_global[l.local_offset + e] = (l.global_offset + e, l.conversion.factor);
                }
            }
            let column = |j: usize| {
                if j < n_in {
                    col_global[j]
                } else {
                    (slot.output_offset + j - n_in, 1.0)
                }
            };
            if !implicit {
                for r in 0..slot.output_len {
                    let g = slot.output_offset + r;
                    if let (Some(v), Some(&(row, _))) = (var_of[g], eq_rows[g].first()) {
                        jac.add(row, v, c, usize::MAX, 1.0);
                    }
                }
            }
            let p = d.pattern();
            for nz in 0..p.nnz() {
                let (g, factor) = column(p.cols[nz]);
                if let Some(v) = var_of.get(g).copied().flatten() {
                    for &(row, sign) in &eq_rows[slot.output_offset + p.rows[nz]] {
                        jac.add(row, v, c, nz, sign * factor);
                    }
                }
            }
            match (d.hessian_pattern(), hess.as_mut()) {
                (Some(hp), Some(h)) => {
                    for k in 0..hp.nnz() {
                        let (gj, fj) = column(hp.rows[k]);
                        let (gk, fk) = column(hp.cols[k]);
                        let (Some(vj), Some(vk)) = (
                            var_of.get(gj).copied().flatten(),
                            var_of.get(gk).copied().flatten(),
                        ) else {
                            continue;
                        };
                        let (hi, lo) = if vj >= vk { (vj, vk) } else { (vk, vj) };
                        // an off-diagonal pair that lands on one variable counts twice
                        let twice = if vj == vk && hp.rows[k] != hp.cols[k] {
                            2.0
                        } else {
                            1.0
                        };
                        h.add(hi, lo, c, k, fj * fk * twice);
                    }
                }
                _ => hess = None,
            }
        }
        for (k, &g) in constraint_globals.iter().enumerate() {
            if let Some(v) = var_of[g] {
                jac.add(n_residuals + k, v, usize::MAX, usize::MAX, 1.0);
            }
        }
        let objective_global = {
            let o = targets.objective.as_ref().expect("checked above");
            core.global_range(&o.var).start
        };
        let mut objective_formula = None;
        if objective_global >= first_output {
            if let Some(c) = core
                .sources
                .iter()
                .find(|s| objective_global >= s.offset && objective_global < s.offset + s.size)
                .and_then(|s| s.owner)
            {
                let slot = &core.slots[c];
                if slot.discipline.kind() == Kind::Explicit {
                    let row = objective_global - slot.output_offset;
                    let n_in = slot.discipline.io().input_len();
                    let mut col_global = vec![(usize::MAX, 0.0); n_in];
                    for l in &slot.links {
                        for e in 0..l.size {
                            col_global[l.local_offset + e] =
                                (l.global_offset + e, l.conversion.factor);
                        }
                    }
                    let p = slot.discipline.pattern();
                    let terms = (0..p.nnz())
                        .filter(|&nz| p.rows[nz] == row)
                        .filter_map(|nz| {
                            let (g, f) = col_global[p.cols[nz]];
                            var_of.get(g).copied().flatten().map(|v| (nz, v, f))
                        })
                        .collect();
                    objective_formula = Some((c, row, terms));
                }
            }
        }
        let hess_buffers = core
            .slots
            .iter()
            .map(|s| vec![0.0; s.discipline.hessian_pattern().map_or(0, |h| h.nnz())])
            .collect();
        let x0 = globals
            .iter()
            .enumerate()
            .map(|(i, &g)| {
                if i < n_design {
                    design_start(targets, i).unwrap_or(core.values[g])
                } else {
                    core.values[g]
                }
            })
            .collect();
        Ok(Self {
            model,
            targets,
            globals,
            var_of,
            first_output,
            n_residuals,
            eq_rows,
            constraint_globals,
            jac,
            hess,
            hess_buffers,
            objective_formula,
            x0,
            evaluations: 0,
            jacobians: 0,
            hessians: 0,
            jacobian_time: 0.0,
            hessian_time: 0.0,
        })
    }

    fn set(&mut self, x: &[f64]) {
        for (&g, &v) in self.globals.iter().zip(x) {
            self.model.core.values[g] = v;
        }
    }

    fn objective_sign(&self) -> f64 {
        match &self.targets.objective {
            Some(o) if o.maximize => -1.0,
            _ => 1.0,
        }
    }

    fn objective_global(&self) -> usize {
        let o = self.targets.objective.as_ref().expect("checked in new");
        self.model.core.global_range(&o.var).start
    }

    /// The largest residual (consistency error) at the model's current values.
    pub fn max_residual(&mut self) -> Result<f64, EvalError> {
        let mut r = vec![0.0; self.n_residuals];
        self.residuals(&mut r)?;
        Ok(r.iter().fold(0.0, |m, v| m.max(v.abs())))
    }

    /// Evaluates every component's residuals, writes leaf outputs' values into the model, and
    /// fills the residual rows of `r` (and, when given, the formula constraint rows of `g`).
    fn evaluate_rows(&mut self, r: &mut [f64], mut g: Option<&mut [f64]>) -> Result<(), EvalError> {
        let core = &mut self.model.core;
        let mut full = vec![0.0; core.values.len() - self.first_output];
        for c in 0..core.slots.len() {
            let range = core.output_range(c);
            let rows = range.start - self.first_output..range.end - self.first_output;
            core.component_residuals(c, &mut full[rows])?;
        }
        for (k, &value) in full.iter().enumerate() {
            let gl = self.first_output + k;
            let rows = &self.eq_rows[gl];
            match rows.first() {
                Some(&(row, _)) if row < self.n_residuals => r[row] = value,
                _ => {
                    // a leaf output: its value is its formula
                    core.values[gl] -= value;
                    if let Some(g) = g.as_deref_mut() {
                        for &(row, _) in rows {
                            g[row - self.n_residuals] = core.values[gl];
                        }
                    }
                }
            }
        }
        self.evaluations += 1;
        Ok(())
    }

    fn residuals(&mut self, r: &mut [f64]) -> Result<(), EvalError> {
        self.evaluate_rows(r, None)
    }

    /// Number of residual (consistency) rows.
    pub fn num_residuals(&self) -> usize {
        self.n_residuals
    }
}

fn design_start(targets: &Targets, mut i: usize) -> Option<f64> {
    for d in &targets.design {
        if i < d.var.size {
            return d.initial.as_ref().map(|v| v[i]);
        }
        i -= d.var.size;
    }
    None
}

impl Nlp for MonolithicProblem<'_> {
    fn num_variables(&self) -> usize {
        self.globals.len()
    }

    fn num_constraints(&self) -> usize {
        self.n_residuals + self.constraint_globals.len()
    }

    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let n = self.globals.len();
        let mut lower = vec![f64::NEG_INFINITY; n];
        let mut upper = vec![f64::INFINITY; n];
        let mut k = 0;
        for d in &self.targets.design {
            for e in 0..d.var.size {
                lower[k] = d.lower[e];
                upper[k] = d.upper[e];
                k += 1;
            }
        }
        (lower, upper)
    }

    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let mut lower = vec![0.0; self.n_residuals];
        let mut upper = vec![0.0; self.n_residuals];
        for c in &self.targets.constraints {
            lower.extend_from_slice(&c.lower);
            upper.extend_from_slice(&c.upper);
        }
        (lower, upper)
    }

    fn initial_point(&self) -> Vec<f64> {
        self.x0.clone()
    }

    fn scaling(&self) -> NlpScaling {
        let n = self.globals.len();
        let mut s = NlpScaling::identity(n, self.num_constraints());
        let mut k = 0;
        for d in &self.targets.design {
            for e in 0..d.var.size {
                s.x_scaler[k] = d.scaler[e];
                s.x_adder[k] = d.adder[e];
                k += 1;
            }
        }
        s.f_scaler = self.targets.objective.as_ref().map_or(1.0, |o| o.scaler);
        let mut r = self.n_residuals;
        for c in &self.targets.constraints {
            for &v in &c.scaler {
                s.g_scaler[r] = v;
                r += 1;
            }
        }
        s
    }

    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        self.set(x);
        let sign = self.objective_sign();
        let g = self.objective_global();
        let core = &mut self.model.core;
        match &self.objective_formula {
            Some((c, row, _)) => {
                let mut r = vec![0.0; core.slots[*c].output_len];
                core.component_residuals(*c, &mut r)?;
                Ok(sign * (core.values[g] - r[*row]))
            }
            None => Ok(sign * core.values[g]),
        }
    }

    fn gradient(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError> {
        grad.fill(0.0);
        let sign = self.objective_sign();
        self.set(x);
        match &self.objective_formula {
            Some((c, _, terms)) => {
                let core = &mut self.model.core;
                core.linearize_component(*c)?;
                for &(nz, v, factor) in terms {
                    grad[v] += sign * factor * core.slots[*c].partials[nz];
                }
            }
            None => {
                if let Some(v) = self.var_of[self.objective_global()] {
                    grad[v] = sign;
                }
            }
        }
        Ok(())
    }

    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        self.set(x);
        let nr = self.n_residuals;
        let (residual_rows, constraint_rows) = g.split_at_mut(nr);
        self.evaluate_rows(residual_rows, Some(constraint_rows))?;
        for (k, &gl) in self.constraint_globals.iter().enumerate() {
            if self.var_of[gl].is_some() || gl < self.first_output {
                constraint_rows[k] = self.model.core.values[gl];
            }
        }
        Ok(())
    }

    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        (self.jac.rows.clone(), self.jac.cols.clone())
    }

    fn jacobian_values(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError> {
        let clock = std::time::Instant::now();
        self.set(x);
        let core = &mut self.model.core;
        for c in 0..core.slots.len() {
            core.linearize_component(c)?;
        }
        self.jacobians += 1;
        values.fill(0.0);
        for t in &self.jac.terms {
            values[t.entry] += if t.at == usize::MAX {
                t.scale
            } else {
                t.scale * core.slots[t.comp].partials[t.at]
            };
        }
        self.jacobian_time += clock.elapsed().as_secs_f64();
        Ok(())
    }

    fn hessian_structure(&self) -> Option<(Vec<usize>, Vec<usize>)> {
        self.hess.as_ref().map(|h| (h.rows.clone(), h.cols.clone()))
    }

    fn hessian_values(
        &mut self,
        x: &[f64],
        objective_factor: f64,
        lambda: &[f64],
        values: &mut [f64],
    ) -> Result<(), EvalError> {
        if self.hess.is_none() {
            return Err(EvalError::new("", "a component has no second derivatives"));
        }
        let clock = std::time::Instant::now();
        self.set(x);
        let objective_row = self
            .objective_formula
            .as_ref()
            .map(|(c, row, _)| (*c, *row, objective_factor * self.objective_sign()));
        let core = &mut self.model.core;
        for c in 0..core.slots.len() {
            let range = core.output_range(c);
            let mut w: Vec<f64> = range
                .map(|gl| {
                    self.eq_rows[gl]
                        .iter()
                        .map(|&(row, sign)| sign * lambda[row])
                        .sum()
                })
                .collect();
            if let Some((oc, row, weight)) = objective_row {
                if oc == c {
                    w[row] += weight;
                }
            }
            core.weighted_hessian_component(c, &w, &mut self.hess_buffers[c])?;
        }
        self.hessians += 1;
        values.fill(0.0);
        let h = self.hess.as_ref().expect("checked above");
        for t in &h.terms {
            values[t.entry] += t.scale * self.hess_buffers[t.comp][t.at];
        }
        self.hessian_time += clock.elapsed().as_secs_f64();
        Ok(())
    }

    fn variable_names(&self) -> Vec<String> {
        let core = &self.model.core;
        self.globals
            .iter()
            .map(|&g| {
                let s = core
                    .sources
                    .iter()
                    .find(|s| g >= s.offset && g < s.offset + s.size)
                    .expect("every global belongs to a source");
                format!("{}[{}]", s.name, g - s.offset)
            })
            .collect()
    }
}

/// Runs the monolithic optimization.
pub fn run(problem: &mut Problem, initialize: MonolithicStart, options: &RunOptions) -> Report {
    let spec = problem.spec.optimizer.clone();
    let name = spec.name();
    // design variables at their starting values, then (optionally) one analysis
    for d in &problem.targets.design {
        if let Some(v) = &d.initial {
            let r = problem.model.core.global_range(&d.var);
            problem.model.core.values[r].copy_from_slice(v);
        }
    }
    let mut start_note = "outputs start from their defaults";
    if initialize == MonolithicStart::Analysis {
        let saved = problem.model.core.values.clone();
        match problem.model.run() {
            Ok(_) => start_note = "outputs start from one analysis at the initial design",
            Err(_) => {
                problem.model.core.values = saved;
                start_note = "the initial analysis failed; outputs start from their defaults";
            }
        }
    }
    let targets = problem.targets.clone();
    let mut nlp = match MonolithicProblem::new(&mut problem.model, &targets) {
        Ok(n) => n,
        Err(e) => return super::mdf::base_report(problem, name, "failed", e),
    };
    let exact = nlp.hessian_structure().is_some();
    let (n, m) = (nlp.num_variables(), nlp.num_constraints());
    let result = super::solve::optimize(&spec, &mut nlp, options);
    let _ = nlp.objective(&result.point.x);
    let consistency = nlp.max_residual().unwrap_or(f64::NAN);
    let (evals, jacs, hessians, nres) = (
        nlp.evaluations,
        nlp.jacobians,
        nlp.hessians,
        nlp.num_residuals(),
    );
    let (jac_time, hess_time) = (nlp.jacobian_time, nlp.hessian_time);
    drop(nlp);
    let mut report = super::mdf::base_report(
        problem,
        name,
        result.status.as_str(),
        result.message.clone(),
    );
    report.iterations = result.iterations;
    report.counts.model_evaluations = evals;
    report.counts.linearizations = jacs;
    report.metrics = json!({
        "variables": n,
        "constraints": m,
        "consistency_constraints": nres,
        "max_consistency_residual": consistency,
        "exact_hessian": exact,
        "hessian_evaluations": hessians,
        "jacobian_time_s": jac_time,
        "hessian_time_s": hess_time,
        "start": start_note,
        "optimizer_history": result.history,
        "function_evaluations": result.function_evaluations,
        "gradient_evaluations": result.gradient_evaluations,
    });
    report
}
