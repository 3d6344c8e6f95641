//! The composed derivatives of a monolithic NLP's substituted outputs.
//!
//! An explicit output outside every coupled block need not be an NLP variable: it is its formula
//! of the variables, through however many components lie between. Its total derivative row is
//! the chain rule over the components' partials, accumulated forward in execution order,
//! `D_y = Σ_j ∂y/∂u_j · D_{u_j}`. The Hessian of the Lagrangian is the second-order chain rule:
//! adjoints propagated backward give each component its output weights `ȳ`, and the component's
//! weighted Hessian `Σ_k ȳ_k ∇²f_k` is pulled back through the rows of its inputs,
//! `H += D_uᵀ (Σ_k ȳ_k ∇²f_k) D_u`.
//!
//! All the structure is worked out once, symbolically; an evaluation replays flat lists of
//! multiply-adds. Written here rather than with a sparse-matrix crate because the operands are
//! many tiny rows (a time-vectorized component's output depends on a handful of variables), for
//! which a product per component edge would cost more in bookkeeping than the arithmetic.

use crate::component::{HessianPattern, Kind};
use crate::model::ModelCore;
use std::collections::HashMap;

/// While the chain is built, the value index of the constant 1 (the derivative of a variable
/// by itself), before its slot after the entries is known; [`Chain::unit`] is that slot.
const PENDING_UNIT: u32 = u32::MAX;

/// How one model value depends on the NLP variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Dep {
    /// A fixed value: an independent that is not a design variable.
    Constant,
    /// NLP variable `v`.
    Variable(usize),
    /// A substituted output, given by formula row `r`.
    Formula(usize),
}

/// `values[target] += factor · partial · values[source]` (the component is its run's).
#[derive(Clone, Copy, Debug)]
struct ChainOp {
    target: u32,
    nz: u32,
    /// The value index ([`Chain::unit`] for a variable's own 1).
    source: u32,
    factor: f64,
}

/// A component's nonzero whose column is a substituted output, for the backward sweep.
#[derive(Clone, Copy, Debug)]
struct AdjointOp {
    nz: u32,
    row: u32,
    column: u32,
    factor: f64,
}

/// The chain rule over a model, in execution order.
#[derive(Debug)]
pub(super) struct Chain {
    /// Components in execution order.
    order: Vec<usize>,
    /// How each global value depends on the variables.
    dep: Vec<Dep>,
    /// Formula row of each output global (`usize::MAX` for independents).
    formula: Vec<usize>,
    /// Start of each formula row's entries (one more than the rows).
    row_start: Vec<usize>,
    /// Variable of each entry.
    row_var: Vec<usize>,
    /// Value of each entry: `∂(row)/∂(variable)`, and one more slot holding 1
    /// ([`Chain::unit`]).
    values: Vec<f64>,
    ops: Vec<ChainOp>,
    /// Consecutive runs of `ops` by component: (component, end of its run).
    runs: Vec<(usize, usize)>,
    /// Each component's rows that are substituted outputs (in execution order's components).
    formula_rows: Vec<Vec<u32>>,
    /// Each component's nonzeros whose column is a substituted output.
    adjoint_ops: Vec<Vec<AdjointOp>>,
    /// Global value and unit factor of each pattern column of each component.
    columns: Vec<Vec<(usize, f64)>>,
}

impl Chain {
    /// Symbolic chain rule: every output's formula row over the variables. `var_of` names the
    /// variable of each global (design variables and kept outputs); `substituted` marks the
    /// outputs that are formulas instead. `order` must run producers before consumers, except
    /// within coupled blocks, whose outputs are all variables.
    pub fn new(
        core: &ModelCore,
        order: Vec<usize>,
        var_of: &[Option<usize>],
        substituted: &[bool],
        n_vars: usize,
    ) -> Self {
        let nglob = core.values.len();
        let mut dep: Vec<Dep> = var_of
            .iter()
            .map(|v| v.map_or(Dep::Constant, Dep::Variable))
            .collect();
        let columns: Vec<Vec<(usize, f64)>> = (0..core.slots.len())
            .map(|c| component_columns(core, c))
            .collect();
        let mut formula = vec![usize::MAX; nglob];
        let mut row_start = vec![0];
        let mut row_var = Vec::new();
        let mut ops = Vec::new();
        let mut runs: Vec<(usize, usize)> = Vec::new();
        let mut slot_of = vec![u32::MAX; n_vars];
        for &c in &order {
            let slot = &core.slots[c];
            let p = slot.discipline.pattern();
            let mut by_row: Vec<Vec<usize>> = vec![Vec::new(); slot.output_len];
            for nz in 0..p.nnz() {
                by_row[p.rows[nz]].push(nz);
            }
            for (r, nzs) in by_row.iter().enumerate() {
                let g = slot.output_offset + r;
                let first = row_var.len();
                let mut entry_of = |v: usize, row_var: &mut Vec<usize>| {
                    if slot_of[v] == u32::MAX {
                        slot_of[v] = row_var.len() as u32;
                        row_var.push(v);
                    }
                    slot_of[v]
                };
                for &nz in nzs {
                    let (gc, factor) = columns[c][p.cols[nz]];
                    match dep[gc] {
                        Dep::Constant => {}
                        Dep::Variable(v) => {
                            let target = entry_of(v, &mut row_var);
                            ops.push(ChainOp {
                                target,
                                nz: nz as u32,
                                source: PENDING_UNIT,
                                factor,
                            });
                        }
                        Dep::Formula(q) => {
                            for e in row_start[q]..row_start[q + 1] {
                                let target = entry_of(row_var[e], &mut row_var);
                                ops.push(ChainOp {
                                    target,
                                    nz: nz as u32,
                                    source: e as u32,
                                    factor,
                                });
                            }
                        }
                    }
                }
                for &v in &row_var[first..] {
                    slot_of[v] = u32::MAX;
                }
                formula[g] = row_start.len() - 1;
                row_start.push(row_var.len());
                if substituted[g] {
                    dep[g] = Dep::Formula(formula[g]);
                }
            }
            if runs.last().map_or(0, |&(_, end)| end) < ops.len() {
                runs.push((c, ops.len()));
            }
        }
        // the slot holding 1, after the entries
        let unit_slot = row_var.len() as u32;
        for op in &mut ops {
            if op.source == PENDING_UNIT {
                op.source = unit_slot;
            }
        }
        let mut values = vec![0.0; row_var.len() + 1];
        values[unit_slot as usize] = 1.0;
        let is_formula = |g: usize| g != usize::MAX && matches!(dep[g], Dep::Formula(_));
        let mut formula_rows = vec![Vec::new(); core.slots.len()];
        let mut adjoint_ops = vec![Vec::new(); core.slots.len()];
        for &c in &order {
            let slot = &core.slots[c];
            formula_rows[c] = (0..slot.output_len)
                .filter(|&r| is_formula(slot.output_offset + r))
                .map(|r| r as u32)
                .collect();
            let p = slot.discipline.pattern();
            adjoint_ops[c] = (0..p.nnz())
                .filter_map(|nz| {
                    let (gc, factor) = columns[c][p.cols[nz]];
                    is_formula(gc).then_some(AdjointOp {
                        nz: nz as u32,
                        row: p.rows[nz] as u32,
                        column: gc as u32,
                        factor,
                    })
                })
                .collect();
        }
        Self {
            order,
            dep,
            formula,
            row_start,
            row_var,
            values,
            ops,
            runs,
            formula_rows,
            adjoint_ops,
            columns,
        }
    }

    /// Components in execution order.
    pub fn order(&self) -> &[usize] {
        &self.order
    }

    /// How global `g` depends on the variables.
    pub fn dep(&self, g: usize) -> Dep {
        self.dep[g]
    }

    /// The formula row of output global `g`.
    pub fn formula_of(&self, g: usize) -> usize {
        self.formula[g]
    }

    /// Entries of formula row `r` as (variable, value index).
    pub fn row(&self, r: usize) -> impl Iterator<Item = (usize, u32)> + '_ {
        (self.row_start[r]..self.row_start[r + 1]).map(move |e| (self.row_var[e], e as u32))
    }

    /// Entries of the derivative row of global `g` as (variable, value index).
    pub fn entries(&self, g: usize) -> Vec<(usize, u32)> {
        match self.dep[g] {
            Dep::Constant => Vec::new(),
            Dep::Variable(v) => vec![(v, self.unit())],
            Dep::Formula(r) => self.row(r).collect(),
        }
    }

    /// The value at an index.
    #[inline]
    pub fn value(&self, at: u32) -> f64 {
        self.values[at as usize]
    }

    /// The index of the constant 1, the derivative of a variable by itself.
    pub fn unit(&self) -> u32 {
        (self.values.len() - 1) as u32
    }

    /// Global value and unit factor of each pattern column of component `c`.
    pub fn columns(&self, c: usize) -> &[(usize, f64)] {
        &self.columns[c]
    }

    /// Numeric chain rule from the components' current partials.
    pub fn accumulate(&mut self, core: &ModelCore) {
        let unit = self.values.len() - 1;
        self.values.fill(0.0);
        self.values[unit] = 1.0;
        let mut start = 0;
        for &(c, end) in &self.runs {
            let partials = &core.slots[c].partials;
            for op in &self.ops[start..end] {
                let source = self.values[op.source as usize];
                self.values[op.target as usize] += op.factor * partials[op.nz as usize] * source;
            }
            start = end;
        }
    }

    /// Every value by index (the entries, then [`Chain::unit`]).
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Backward (adjoint) sweep. On entry `ybar` holds the Lagrangian's direct weights on
    /// substituted outputs and `weights[c]` the direct weights on component `c`'s rows (kept
    /// outputs' residuals, an objective formula); on return `weights[c]` is each row's total
    /// weight, the one its second derivatives carry.
    pub fn backward(&self, core: &ModelCore, ybar: &mut [f64], weights: &mut [Vec<f64>]) {
        for &c in self.order.iter().rev() {
            let slot = &core.slots[c];
            let w = &mut weights[c];
            for &r in &self.formula_rows[c] {
                w[r as usize] += ybar[slot.output_offset + r as usize];
            }
            let partials = &slot.partials;
            for op in &self.adjoint_ops[c] {
                let wr = w[op.row as usize];
                if wr != 0.0 {
                    ybar[op.column as usize] += wr * partials[op.nz as usize] * op.factor;
                }
            }
        }
    }
}

/// Global value and unit factor of each pattern column of component `c`: inputs through their
/// links (unlinked inputs are constants, `usize::MAX`), then an implicit component's states.
fn component_columns(core: &ModelCore, c: usize) -> Vec<(usize, f64)> {
    let slot = &core.slots[c];
    let d = &slot.discipline;
    let n_in = d.io().input_len();
    let mut cols = vec![(usize::MAX, 0.0); n_in];
    for l in &slot.links {
        for e in 0..l.size {
            cols[l.local_offset + e] = (l.global_offset + e, l.conversion.factor);
        }
    }
    if d.kind() == Kind::Implicit {
        cols.extend((0..slot.output_len).map(|r| (slot.output_offset + r, 1.0)));
    }
    cols
}

/// `H[entry] += coef · h_c[k] · value(a) · value(b)`, with the component its run's.
#[derive(Clone, Copy, Debug)]
struct HessOp {
    entry: u32,
    k: u32,
    a: u32,
    b: u32,
    coef: f64,
}

/// The Hessian of the Lagrangian as the components' weighted Hessians pulled back through the
/// rows of their inputs.
#[derive(Debug)]
pub(super) struct HessianPullback {
    /// Row (the larger variable) of each lower-triangle entry.
    pub rows: Vec<usize>,
    /// Column of each entry.
    pub cols: Vec<usize>,
    ops: Vec<HessOp>,
    /// Consecutive runs of `ops` by component: (component, end of its run).
    runs: Vec<(usize, usize)>,
}

impl HessianPullback {
    /// The symbolic pullback, or `None` when a component has no second derivatives.
    pub fn new(core: &ModelCore, chain: &Chain) -> Option<Self> {
        let mut index: HashMap<(usize, usize), u32> = HashMap::new();
        let (mut rows, mut cols, mut ops) = (Vec::new(), Vec::new(), Vec::new());
        let mut runs: Vec<(usize, usize)> = Vec::new();
        let constant = |g: usize| g == usize::MAX;
        for &c in chain.order() {
            let hp: &HessianPattern = core.slots[c].discipline.hessian_pattern()?;
            let columns = chain.columns(c);
            for k in 0..hp.nnz() {
                let (ga, fa) = columns[hp.rows[k]];
                let (gb, fb) = columns[hp.cols[k]];
                if constant(ga) || constant(gb) {
                    continue;
                }
                let (ea, eb) = (chain.entries(ga), chain.entries(gb));
                let diagonal = hp.rows[k] == hp.cols[k];
                for &(va, a) in &ea {
                    for &(vb, b) in &eb {
                        let coef = if diagonal {
                            // both orders of a pair are in the loop; keep the lower one
                            if va < vb {
                                continue;
                            }
                            fa * fb
                        } else if va == vb {
                            2.0 * fa * fb
                        } else {
                            fa * fb
                        };
                        let key = (va.max(vb), va.min(vb));
                        let next = rows.len() as u32;
                        let entry = *index.entry(key).or_insert(next);
                        if entry == next {
                            rows.push(key.0);
                            cols.push(key.1);
                        }
                        ops.push(HessOp {
                            entry,
                            k: k as u32,
                            a,
                            b,
                            coef,
                        });
                    }
                }
            }
            if runs.last().map_or(0, |&(_, end)| end) < ops.len() {
                runs.push((c, ops.len()));
            }
        }
        Some(Self {
            rows,
            cols,
            ops,
            runs,
        })
    }

    /// Assembles the lower triangle from the components' weighted Hessians `h[c]`.
    pub fn assemble(&self, chain: &Chain, h: &[Vec<f64>], out: &mut [f64]) {
        out.fill(0.0);
        let values = chain.values();
        let mut start = 0;
        for &(c, end) in &self.runs {
            let hc = &h[c];
            for op in &self.ops[start..end] {
                let w = hc[op.k as usize];
                if w != 0.0 {
                    out[op.entry as usize] +=
                        op.coef * w * values[op.a as usize] * values[op.b as usize];
                }
            }
            start = end;
        }
    }
}
