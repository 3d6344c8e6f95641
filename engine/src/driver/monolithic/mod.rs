//! The `monolithic` driver: one NLP that owns everything.
//!
//! Its variables are the design variables and the outputs that must be unknowns: those of
//! implicit components and of coupled blocks (the coupling variables). Their residuals
//! (`y − f(x)` for explicit components, `R(x, y)` for implicit ones) are equality constraints,
//! beside the problem's own constraints, so no coupling solver runs inside an evaluation:
//! consistency is the optimizer's to reach, all at once (the SAND form).
//!
//! Every other explicit output is substituted: it is its formula of the variables, and its
//! derivatives come from the chain rule over the components' AD partials ([`chain`]). A phase's
//! NLP is then its states, controls and defects only, the formulation CasADi builds from its
//! expression graph. `explicit_outputs: variables` keeps each read output as a variable instead
//! (plain SAND), which gives the same optimum from a larger NLP.
//!
//! The Jacobian is exact and sparse, and so is the Hessian of the Lagrangian, from each
//! component's second-order AD weighted by its rows' adjoints; if a component has no second
//! derivatives, `hessian_structure` is `None` and the optimizer falls back to quasi-Newton.

mod chain;

use super::report::Report;
use super::{Problem, RunOptions, Targets};
use crate::component::Kind;
use crate::error::EvalError;
use crate::model::{ComponentSplit, Model};
use crate::nlp::{Duals, Nlp, NlpScaling};
use crate::spec::{ExplicitOutputs, MonolithicStart};
use chain::{Chain, Dep, HessianPullback};
use serde_json::json;
use std::collections::HashMap;

/// One contribution to a sparse Jacobian entry: `scale · value(at)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Term {
    entry: usize,
    /// Chain value index (`Chain::unit` for a constant 1).
    at: u32,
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
    fn add(&mut self, row: usize, col: usize, at: u32, scale: f64) {
        let next = self.rows.len();
        let entry = *self.index.entry((row, col)).or_insert(next);
        if entry == next {
            self.rows.push(row);
            self.cols.push(col);
        }
        self.terms.push(Term { entry, at, scale });
    }
}

/// An output that is an NLP variable, with its residual row.
#[derive(Clone, Copy, Debug)]
struct Kept {
    global: usize,
    comp: usize,
    /// Row within the component.
    row: usize,
    explicit: bool,
}

/// What the objective is in terms of the NLP.
#[derive(Clone, Copy, Debug)]
enum Objective {
    /// A variable (a design variable, or an implicit component's state).
    Variable(usize),
    /// A fixed value.
    Constant(usize),
    /// A substituted output's formula.
    Substituted(usize),
    /// A kept explicit output's formula (not its free variable, so the optimizer cannot lower
    /// it by breaking consistency): its global and its residual index.
    KeptFormula(usize, usize),
}

/// The all-at-once NLP of a model and its targets.
#[derive(Debug)]
pub struct MonolithicProblem<'a> {
    model: &'a mut Model,
    targets: &'a Targets,
    chain: Chain,
    /// Global index of each variable.
    globals: Vec<usize>,
    /// Variables that are kept outputs, in residual-row order.
    kept: Vec<Kept>,
    /// Global indices of the constraint elements.
    constraint_globals: Vec<usize>,
    objective: Objective,
    jac: Sparse,
    hess: Option<HessianPullback>,
    hess_buffers: Vec<Vec<f64>>,
    /// The Hessian's adjoints: each component's row weights and each global's `ȳ`, kept
    /// between calls (the globals run to tens of thousands on a horizon).
    adjoint_weights: Vec<Vec<f64>>,
    adjoint_ybar: Vec<f64>,
    /// Residual of each kept output at the current point.
    residual_values: Vec<f64>,
    /// Residual index of each kept output's global.
    residual_of: HashMap<usize, usize>,
    /// Point of the current model values, and of the current partials.
    values_at: Option<Vec<f64>>,
    partials_at: Option<Vec<f64>>,
    x0: Vec<f64>,
    duals: Option<Duals>,
    /// Model evaluations (forward passes).
    pub evaluations: usize,
    /// Jacobian evaluations.
    pub jacobians: usize,
    /// Hessian evaluations.
    pub hessians: usize,
    /// Wall time of the model evaluations (forward passes), s.
    pub model_time: f64,
    /// Wall time of the first derivatives: the components' partials, their chain-rule
    /// accumulation and the Jacobian's assembly, wherever they were asked for (the objective's
    /// gradient usually asks first), s.
    pub jacobian_time: f64,
    /// Wall time of the second derivatives alone (the reverse pass and the components'
    /// weighted Hessians, after the partials), s. From the first Hessian on, the components
    /// keep their second derivatives from the linearization's passes
    /// ([`crate::component::Discipline::fuse_second_order`]), so those passes count in `jacobian_time`.
    pub hessian_time: f64,
    /// Whether the components have been asked to keep their second derivatives.
    fused: bool,
    /// The components' partials and Hessians shared between two threads.
    split: ComponentSplit,
}

impl<'a> MonolithicProblem<'a> {
    /// Gives the model back with every column's first derivatives: it is the caller's, shared
    /// with whatever runs on it next (another sub-problem's driver, the coupling solvers).
    pub fn release_model(self) {
        for slot in self.model.core.slots.iter_mut() {
            slot.discipline.restrict_first_order(&[]);
            slot.discipline.fuse_second_order(false);
        }
    }

    /// Poses the all-at-once NLP; the output variables start from the model's current values.
    pub fn new(
        model: &'a mut Model,
        targets: &'a Targets,
        form: ExplicitOutputs,
    ) -> Result<Self, String> {
        let Some(objective_target) = &targets.objective else {
            return Err("the monolithic driver needs an `objective`".into());
        };
        let core = &model.core;
        let nglob = core.values.len();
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
        let mut read = vec![false; core.sources.len()];
        for slot in &core.slots {
            for l in &slot.links {
                read[l.source] = true;
            }
        }
        let mut coupled = vec![false; core.slots.len()];
        let mut order = Vec::with_capacity(core.slots.len());
        for step in &model.sequence {
            match *step {
                crate::model::ExecutionStep::Component(c) => order.push(c),
                crate::model::ExecutionStep::Block(k) => {
                    for &c in &model.blocks[k].members {
                        coupled[c] = true;
                        order.push(c);
                    }
                }
            }
        }
        // an explicit output outside coupled blocks is a formula of the variables; with
        // `explicit_outputs: variables`, only when no component reads it
        let mut substituted = vec![false; nglob];
        let mut kept = Vec::new();
        for &c in &order {
            let slot = &core.slots[c];
            let explicit = slot.discipline.kind() == Kind::Explicit;
            for (k, src) in core.sources.iter().enumerate() {
                if src.owner != Some(c) {
                    continue;
                }
                let substitute =
                    explicit && !coupled[c] && (form == ExplicitOutputs::Substitute || !read[k]);
                for g in src.offset..src.offset + src.size {
                    if substitute {
                        substituted[g] = true;
                    } else if var_of[g].is_none() {
                        var_of[g] = Some(globals.len());
                        globals.push(g);
                        kept.push(Kept {
                            global: g,
                            comp: c,
                            row: g - slot.output_offset,
                            explicit,
                        });
                    }
                }
            }
        }
        let chain = Chain::new(core, order, &var_of, &substituted, globals.len());

        // Jacobian: the kept outputs' residual rows, then the constraint rows
        let mut jac = Sparse::default();
        for (i, k) in kept.iter().enumerate() {
            let sign = if k.explicit {
                jac.add(i, var_of[k.global].expect("kept"), chain.unit(), 1.0);
                -1.0
            } else {
                1.0
            };
            for (v, at) in chain.row(chain.formula_of(k.global)) {
                jac.add(i, v, at, sign);
            }
        }
        let constraint_globals: Vec<usize> = targets
            .constraints
            .iter()
            .flat_map(|c| core.global_range(&c.var))
            .collect();
        for (i, &g) in constraint_globals.iter().enumerate() {
            for (v, at) in chain.entries(g) {
                jac.add(kept.len() + i, v, at, 1.0);
            }
        }
        let og = core.global_range(&objective_target.var).start;
        let objective = match chain.dep(og) {
            Dep::Constant => Objective::Constant(og),
            Dep::Formula(_) => Objective::Substituted(og),
            Dep::Variable(v) => match kept.iter().position(|k| k.global == og) {
                Some(i) if kept[i].explicit => Objective::KeptFormula(og, i),
                _ => Objective::Variable(v),
            },
        };
        // second derivatives only where they can count: among the columns that move with the
        // variables (a table input held constant, a propeller's CT(J) in a trajectory, would cost
        // passes for nothing) and in the rows that reach the objective or a constraint (a motor's
        // mass, the peak current over every node, is a dense row a trajectory never reads)
        let mut used = vec![false; nglob];
        used[og] = true;
        for &g in constraint_globals
            .iter()
            .chain(kept.iter().map(|k| &k.global))
        {
            used[g] = true;
        }
        let mut plans: Vec<(usize, Vec<bool>, Vec<bool>)> = Vec::new();
        for &c in chain.order().iter().rev() {
            let slot = &core.slots[c];
            let implicit = slot.discipline.kind() == Kind::Implicit;
            let rows: Vec<bool> = (0..slot.output_len)
                .map(|r| implicit || used[slot.output_offset + r])
                .collect();
            let cols: Vec<bool> = chain
                .columns(c)
                .iter()
                .map(|&(g, _)| g != usize::MAX && !chain.entries(g).is_empty())
                .collect();
            if rows.iter().any(|&r| r) {
                for &(g, _) in chain.columns(c) {
                    if g != usize::MAX {
                        used[g] = true;
                    }
                }
            }
            plans.push((c, cols, rows));
        }
        for (c, cols, rows) in &plans {
            let discipline = &mut model.core.slots[*c].discipline;
            discipline.restrict_first_order(cols);
            discipline.restrict_second_order(cols, rows);
        }
        let core = &model.core;
        let hess = HessianPullback::new(core, &chain);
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
        let adjoint_weights = core.slots.iter().map(|s| vec![0.0; s.output_len]).collect();
        let adjoint_ybar = vec![0.0; core.values.len()];
        let residual_values = vec![0.0; kept.len()];
        let residual_of = kept
            .iter()
            .enumerate()
            .map(|(i, k)| (k.global, i))
            .collect();
        Ok(Self {
            model,
            targets,
            chain,
            globals,
            kept,
            constraint_globals,
            objective,
            jac,
            hess,
            hess_buffers,
            adjoint_weights,
            adjoint_ybar,
            residual_values,
            residual_of,
            values_at: None,
            partials_at: None,
            x0,
            duals: None,
            evaluations: 0,
            jacobians: 0,
            hessians: 0,
            model_time: 0.0,
            jacobian_time: 0.0,
            hessian_time: 0.0,
            fused: false,
            split: ComponentSplit::new(1),
        })
    }

    /// Calls of the components' partials or Hessians shared between two threads so far.
    pub fn split_calls(&self) -> usize {
        self.split.split_calls
    }

    /// Lets the components' partials and Hessians use up to `threads` threads (1 at first).
    pub fn set_model_threads(&mut self, threads: usize) {
        self.split = ComponentSplit::new(threads);
    }

    /// The solve's multipliers by name: each design variable's bound multipliers and each
    /// constraint's (consistency rows are left out: they have no name a related problem shares).
    pub fn named_duals(&self, lambda: &[f64], z: &(Vec<f64>, Vec<f64>)) -> super::NamedDuals {
        let mut named = super::NamedDuals::default();
        let mut k = 0;
        for d in &self.targets.design {
            let r = k..k + d.var.size;
            if let (Some(l), Some(u)) = (z.0.get(r.clone()), z.1.get(r)) {
                named
                    .bounds
                    .insert(d.name.clone(), (l.to_vec(), u.to_vec()));
            }
            k += d.var.size;
        }
        let mut k = self.kept.len();
        for c in &self.targets.constraints {
            if let Some(l) = lambda.get(k..k + c.var.size) {
                named.constraints.insert(c.name.clone(), l.to_vec());
            }
            k += c.var.size;
        }
        named
    }

    /// Starts the optimizer from multipliers given by name (missing ones are zero).
    pub fn set_named_duals(&mut self, named: &super::NamedDuals) {
        let (n, m) = (self.num_variables(), self.num_constraints());
        let mut duals = Duals {
            lambda: vec![0.0; m],
            z_lower: vec![0.0; n],
            z_upper: vec![0.0; n],
        };
        let mut k = 0;
        for d in &self.targets.design {
            if let Some((l, u)) = named.bounds.get(&d.name) {
                let e = d.var.size.min(l.len()).min(u.len());
                duals.z_lower[k..k + e].copy_from_slice(&l[..e]);
                duals.z_upper[k..k + e].copy_from_slice(&u[..e]);
            }
            k += d.var.size;
        }
        let mut k = self.kept.len();
        for c in &self.targets.constraints {
            if let Some(l) = named.constraints.get(&c.name) {
                for (dst, &v) in duals.lambda[k..k + c.var.size].iter_mut().zip(l) {
                    *dst = v;
                }
            }
            k += c.var.size;
        }
        self.duals = Some(duals);
    }

    /// Outputs substituted by their formulas (not NLP variables).
    pub fn num_substituted(&self) -> usize {
        let n_out = self.model.core.values.len() - self.first_output();
        n_out - self.kept.len()
    }

    fn first_output(&self) -> usize {
        let core = &self.model.core;
        core.sources
            .get(core.independents)
            .map_or(core.values.len(), |s| s.offset)
    }

    /// Number of residual (consistency) rows.
    pub fn num_residuals(&self) -> usize {
        self.kept.len()
    }

    /// The largest residual (consistency error) at the last evaluated point.
    pub fn max_residual(&mut self) -> Result<f64, EvalError> {
        if self.values_at.is_none() {
            let x = self.x0.clone();
            self.forward(&x)?;
        }
        Ok(self.residual_values.iter().fold(0.0, |m, v| m.max(v.abs())))
    }

    /// Brings the model's values to `x`: variables set, substituted outputs computed in
    /// execution order, kept outputs' residuals recorded.
    fn forward(&mut self, x: &[f64]) -> Result<(), EvalError> {
        if self.values_at.as_deref() == Some(x) {
            return Ok(());
        }
        let clock = std::time::Instant::now();
        let result = self.evaluate(x);
        self.model_time += clock.elapsed().as_secs_f64();
        result
    }

    /// The forward pass of [`Self::forward`], untimed.
    fn evaluate(&mut self, x: &[f64]) -> Result<(), EvalError> {
        self.values_at = None;
        self.partials_at = None;
        let core = &mut self.model.core;
        for (&g, &v) in self.globals.iter().zip(x) {
            core.values[g] = v;
        }
        let mut buf = Vec::new();
        for &c in self.chain.order() {
            let range = core.output_range(c);
            buf.resize(range.len(), 0.0);
            let explicit = core.slots[c].discipline.kind() == Kind::Explicit;
            if explicit {
                core.explicit_values(c, &mut buf)?;
            } else {
                core.component_residuals(c, &mut buf)?;
            }
            for (r, &value) in buf.iter().enumerate() {
                let g = range.start + r;
                if matches!(self.chain.dep(g), Dep::Formula(_)) {
                    core.values[g] = value;
                } else if let Some(&i) = self.residual_of.get(&g) {
                    self.residual_values[i] = if explicit {
                        core.values[g] - value
                    } else {
                        value
                    };
                }
            }
        }
        self.evaluations += 1;
        self.values_at = Some(x.to_vec());
        Ok(())
    }

    /// Brings the partials and the chain's derivative rows to `x`.
    fn linearize(&mut self, x: &[f64]) -> Result<(), EvalError> {
        self.forward(x)?;
        if self.partials_at.as_deref() == Some(x) {
            return Ok(());
        }
        let clock = std::time::Instant::now();
        let core = &mut self.model.core;
        core.linearize_components(self.chain.order(), &mut self.split)?;
        self.chain.accumulate(core);
        self.partials_at = Some(x.to_vec());
        self.jacobian_time += clock.elapsed().as_secs_f64();
        Ok(())
    }

    fn objective_sign(&self) -> f64 {
        match &self.targets.objective {
            Some(o) if o.maximize => -1.0,
            _ => 1.0,
        }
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
        self.kept.len() + self.constraint_globals.len()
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
        let mut lower = vec![0.0; self.kept.len()];
        let mut upper = vec![0.0; self.kept.len()];
        for c in &self.targets.constraints {
            lower.extend_from_slice(&c.lower);
            upper.extend_from_slice(&c.upper);
        }
        (lower, upper)
    }

    fn initial_point(&self) -> Vec<f64> {
        self.x0.clone()
    }

    fn initial_duals(&self) -> Option<Duals> {
        self.duals.clone()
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
        let mut r = self.kept.len();
        for c in &self.targets.constraints {
            for (&v, &a) in c.scaler.iter().zip(&c.adder) {
                s.g_scaler[r] = v;
                s.g_adder[r] = a;
                r += 1;
            }
        }
        s
    }

    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        self.forward(x)?;
        let values = &self.model.core.values;
        let f = match self.objective {
            Objective::Variable(v) => x[v],
            Objective::Constant(g) | Objective::Substituted(g) => values[g],
            Objective::KeptFormula(g, i) => values[g] - self.residual_values[i],
        };
        Ok(self.objective_sign() * f)
    }

    fn gradient(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError> {
        grad.fill(0.0);
        let sign = self.objective_sign();
        match self.objective {
            Objective::Variable(v) => grad[v] = sign,
            Objective::Constant(_) => {}
            Objective::Substituted(g) | Objective::KeptFormula(g, _) => {
                self.linearize(x)?;
                for (v, at) in self.chain.row(self.chain.formula_of(g)) {
                    grad[v] += sign * self.chain.value(at);
                }
            }
        }
        Ok(())
    }

    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        self.forward(x)?;
        let (residual_rows, constraint_rows) = g.split_at_mut(self.kept.len());
        residual_rows.copy_from_slice(&self.residual_values);
        for (row, &gl) in constraint_rows.iter_mut().zip(&self.constraint_globals) {
            *row = self.model.core.values[gl];
        }
        Ok(())
    }

    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        (self.jac.rows.clone(), self.jac.cols.clone())
    }

    fn jacobian_values(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError> {
        self.linearize(x)?;
        let clock = std::time::Instant::now();
        self.jacobians += 1;
        values.fill(0.0);
        for t in &self.jac.terms {
            values[t.entry] += t.scale * self.chain.value(t.at);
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
        if !self.fused {
            // Hessians are asked for: from the next linearization on, its passes keep the
            // second derivatives for the Hessian at the same point
            for slot in self.model.core.slots.iter_mut() {
                slot.discipline.fuse_second_order(true);
            }
            self.fused = true;
        }
        self.linearize(x)?;
        let clock = std::time::Instant::now();
        let sigma = objective_factor * self.objective_sign();
        let core = &mut self.model.core;
        let mut weights = std::mem::take(&mut self.adjoint_weights);
        let mut ybar = std::mem::take(&mut self.adjoint_ybar);
        weights.iter_mut().for_each(|w| w.fill(0.0));
        ybar.fill(0.0);
        for (k, &l) in self.kept.iter().zip(lambda) {
            weights[k.comp][k.row] += if k.explicit { -l } else { l };
        }
        for (&g, &l) in self
            .constraint_globals
            .iter()
            .zip(&lambda[self.kept.len()..])
        {
            if matches!(self.chain.dep(g), Dep::Formula(_)) {
                ybar[g] += l;
            }
        }
        match self.objective {
            Objective::Substituted(g) => ybar[g] += sigma,
            Objective::KeptFormula(_, i) => {
                let k = self.kept[i];
                weights[k.comp][k.row] += sigma;
            }
            Objective::Variable(_) | Objective::Constant(_) => {}
        }
        self.chain.backward(core, &mut ybar, &mut weights);
        let mut weighed = Vec::with_capacity(self.chain.order().len());
        for &c in self.chain.order() {
            let buffer = &mut self.hess_buffers[c];
            if buffer.is_empty() {
                continue;
            }
            if weights[c].iter().all(|&w| w == 0.0) {
                buffer.fill(0.0);
                continue;
            }
            weighed.push(c);
        }
        let evaluated = core.weighted_hessian_components(
            &weighed,
            &weights,
            &mut self.hess_buffers,
            &mut self.split,
        );
        // the buffers go back before any error is returned
        self.adjoint_weights = weights;
        self.adjoint_ybar = ybar;
        evaluated?;
        self.hessians += 1;
        let h = self.hess.as_ref().expect("checked above");
        h.assemble(&self.chain, &self.hess_buffers, values);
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
pub fn run(
    problem: &mut Problem,
    initialize: MonolithicStart,
    form: ExplicitOutputs,
    options: &RunOptions,
) -> Report {
    let clock = std::time::Instant::now();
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
    let mut nlp = match MonolithicProblem::new(&mut problem.model, &targets, form) {
        Ok(n) => n,
        Err(e) => return super::mdf::base_report(problem, name, "failed", e),
    };
    if let Some(named) = problem.initial_duals.take() {
        nlp.set_named_duals(&named);
    }
    if let crate::spec::OptimizerSpec::Ipm(ipm) = &spec {
        nlp.set_model_threads(ipm.model_threads);
    }
    let exact = nlp.hessian_structure().is_some();
    let (n, m) = (nlp.num_variables(), nlp.num_constraints());
    // posing the NLP (the initial analysis, sparsity and colouring) against solving it: a
    // comparison with another tool's solve call alone takes the second
    let setup_time = clock.elapsed().as_secs_f64();
    let clock = std::time::Instant::now();
    let result = super::solve::optimize(&spec, &mut nlp, options);
    let optimizer_time = clock.elapsed().as_secs_f64();
    let _ = nlp.objective(&result.point.x);
    let consistency = nlp.max_residual().unwrap_or(f64::NAN);
    let (evals, jacs, hessians, nres, nsub) = (
        nlp.evaluations,
        nlp.jacobians,
        nlp.hessians,
        nlp.num_residuals(),
        nlp.num_substituted(),
    );
    let (model_time, jac_time, hess_time) = (nlp.model_time, nlp.jacobian_time, nlp.hessian_time);
    let split_calls = nlp.split_calls();
    let duals = result
        .bound_multipliers
        .as_ref()
        .map(|z| nlp.named_duals(&result.multipliers, z));
    nlp.release_model();
    let mut report = super::mdf::base_report(
        problem,
        name,
        result.status.as_str(),
        result.message.clone(),
    );
    report.duals = duals;
    report.iterations = result.iterations;
    report.counts.model_evaluations = evals;
    report.counts.linearizations = jacs;
    report.metrics = json!({
        "variables": n,
        "constraints": m,
        "consistency_constraints": nres,
        "substituted_outputs": nsub,
        "max_consistency_residual": consistency,
        "exact_hessian": exact,
        "hessian_evaluations": hessians,
        "model_time_s": model_time,
        "jacobian_time_s": jac_time,
        "hessian_time_s": hess_time,
        "model_split_calls": split_calls,
        "setup_time_s": setup_time,
        "optimizer_time_s": optimizer_time,
        "linear_solver": result.linear_solver,
        "start": start_note,
        "optimizer_history": result.history,
        "function_evaluations": result.function_evaluations,
        "gradient_evaluations": result.gradient_evaluations,
    });
    report
}
