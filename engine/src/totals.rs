//! Exact total derivatives through coupled blocks by the unified derivative equations.
//!
//! With every output an unknown `u` in residual form `R(u, x) = 0` and `x` the design variables,
//! the totals of functions `F` (outputs or design variables) are
//! `dF/dx = ∂F/∂x − ∂F/∂u (∂R/∂u)⁻¹ ∂R/∂x`. Forward mode solves `(∂R/∂u) du = −∂R/∂x` once per
//! design-variable element; adjoint mode solves `(∂R/∂u)ᵀ ψ = ∂F/∂uᵀ` once per function element.
//! [`TotalsMode::Auto`] picks whichever needs fewer solves. The Jacobian `∂R/∂u` is sparse and
//! factored once per linearization; the same factors serve both modes.
//!
//! Only the *relevant* explicit components are linearized again (OpenMDAO's relevance graph):
//! those with an output both downstream of a design variable and upstream of a function. The
//! others' partials cannot change the totals. An output not downstream of `x` has `du = 0`
//! whatever its partials (its rows of `∂R/∂u` are unit-diagonal and read only outputs that are
//! not downstream either), and one not upstream of a function has `ψ = 0` in adjoint mode and
//! feeds no function row in forward mode. They keep the partials of their last linearization
//! (every component is linearized on the first call), so `∂R/∂u` stays the matrix of some
//! point and its factorization stays defined. Implicit components are always linearized: their
//! diagonal blocks are their own partials.

use crate::component::Kind;
use crate::error::EvalError;
use crate::linalg::SparseLu;
use crate::model::{Assembly, ModelCore, VarRef};
use crate::spec::TotalsMode;

/// How a function element depends on the unknowns and design variables directly.
#[derive(Clone, Copy, Debug, PartialEq)]
enum FunctionKind {
    /// An output: its unknown index.
    Unknown(usize),
    /// A design-variable element: its column.
    Design(usize),
    /// An independent that is not a design variable: constant.
    Constant,
}

/// Total-derivative machinery for a fixed set of design variables and functions.
#[derive(Debug)]
pub struct Totals {
    assembly: Assembly,
    lu: SparseLu,
    functions: Vec<FunctionKind>,
    /// For each x column, its entries of ∂R/∂x (positions into the assembly's x triplets).
    x_entries: Vec<Vec<usize>>,
    a_values: Vec<f64>,
    b_values: Vec<f64>,
    /// Per component: whether its partials can reach a total (see the module doc).
    relevant: Vec<bool>,
    /// Whether every component has been linearized once.
    primed: bool,
    /// Linear solves done so far.
    pub solves: usize,
}

impl Totals {
    /// Prepares the totals of `functions` with respect to `design` (each a source range; design
    /// variables must be independents).
    pub fn new(core: &ModelCore, design: &[VarRef], functions: &[VarRef]) -> Result<Self, String> {
        let first_output = core
            .sources
            .get(core.independents)
            .map(|s| s.offset)
            .unwrap_or(core.values.len());
        let n = core.values.len() - first_output;
        let unknown_of: Vec<Option<usize>> = (0..core.values.len())
            .map(|g| g.checked_sub(first_output))
            .collect();
        let mut x_of = vec![None; core.values.len()];
        let mut nx = 0;
        for d in design {
            if d.source >= core.independents {
                return Err(format!(
                    "design variable `{}` is an output; design variables must be inputs no output feeds",
                    d.name
                ));
            }
            for g in core.global_range(d) {
                if x_of[g].is_some() {
                    return Err(format!("design variable `{}` overlaps another", d.name));
                }
                x_of[g] = Some(nx);
                nx += 1;
            }
        }
        let members: Vec<usize> = (0..core.slots.len()).collect();
        let assembly = Assembly::new(core, &members, &unknown_of, &x_of, n, nx);
        let lu = SparseLu::new(n, &assembly.rows_u, &assembly.cols_u)?;
        let mut funcs = Vec::new();
        for f in functions {
            for g in core.global_range(f) {
                funcs.push(match (unknown_of[g], x_of[g]) {
                    (Some(u), _) => FunctionKind::Unknown(u),
                    (None, Some(x)) => FunctionKind::Design(x),
                    (None, None) => FunctionKind::Constant,
                });
            }
        }
        let mut x_entries = vec![Vec::new(); nx];
        for (k, &c) in assembly.cols_x.iter().enumerate() {
            x_entries[c].push(k);
        }
        let relevant = relevance(core, &assembly, &funcs, first_output);
        Ok(Self {
            assembly,
            lu,
            functions: funcs,
            x_entries,
            a_values: Vec::new(),
            b_values: Vec::new(),
            relevant,
            primed: false,
            solves: 0,
        })
    }

    /// Components whose partials are linearized on every call after the first.
    pub fn relevant_components(&self) -> usize {
        self.relevant.iter().filter(|&&r| r).count()
    }

    /// Number of design-variable elements.
    pub fn num_design(&self) -> usize {
        self.assembly.nx
    }

    /// Number of function elements.
    pub fn num_functions(&self) -> usize {
        self.functions.len()
    }

    /// The mode `Auto` resolves to.
    pub fn resolve_mode(&self, mode: TotalsMode) -> TotalsMode {
        match mode {
            TotalsMode::Auto => {
                let outputs = self
                    .functions
                    .iter()
                    .filter(|f| matches!(f, FunctionKind::Unknown(_)))
                    .count();
                if self.assembly.nx <= outputs {
                    TotalsMode::Forward
                } else {
                    TotalsMode::Adjoint
                }
            }
            m => m,
        }
    }

    /// Linearizes every component at the current (converged) values and returns the dense
    /// row-major `functions × design` Jacobian.
    pub fn compute(
        &mut self,
        core: &mut ModelCore,
        mode: TotalsMode,
    ) -> Result<Vec<f64>, EvalError> {
        for c in 0..core.slots.len() {
            let implicit = core.slots[c].discipline.kind() == Kind::Implicit;
            if !self.primed || implicit || self.relevant.get(c).copied().unwrap_or(true) {
                core.linearize_component(c)?;
            }
        }
        self.primed = true;
        self.assembly.values_u(core, &mut self.a_values);
        self.assembly.values_x(core, &mut self.b_values);
        let fail = |e: String| EvalError::new("", format!("total derivatives: {e}"));
        self.lu.factor(&self.a_values).map_err(fail)?;
        let (n, nx, nf) = (self.assembly.n, self.assembly.nx, self.functions.len());
        let mut jac = vec![0.0; nf * nx];
        for (i, f) in self.functions.iter().enumerate() {
            if let FunctionKind::Design(j) = f {
                jac[i * nx + j] = 1.0;
            }
        }
        let mut rhs = vec![0.0; n];
        match self.resolve_mode(mode) {
            TotalsMode::Adjoint => {
                for (i, f) in self.functions.iter().enumerate() {
                    let FunctionKind::Unknown(u) = *f else {
                        continue;
                    };
                    rhs.fill(0.0);
                    rhs[u] = 1.0;
                    self.lu.solve_transpose(&mut rhs).map_err(fail)?;
                    self.solves += 1;
                    for (j, entries) in self.x_entries.iter().enumerate() {
                        let s: f64 = entries
                            .iter()
                            .map(|&k| rhs[self.assembly.rows_x[k]] * self.b_values[k])
                            .sum();
                        jac[i * nx + j] -= s;
                    }
                }
            }
            _ => {
                for (j, entries) in self.x_entries.iter().enumerate() {
                    rhs.fill(0.0);
                    for &k in entries {
                        rhs[self.assembly.rows_x[k]] -= self.b_values[k];
                    }
                    self.lu.solve(&mut rhs).map_err(fail)?;
                    self.solves += 1;
                    for (i, f) in self.functions.iter().enumerate() {
                        if let FunctionKind::Unknown(u) = *f {
                            jac[i * nx + j] += rhs[u];
                        }
                    }
                }
            }
        }
        Ok(jac)
    }
}

/// Per component, whether an output of it is both downstream of a design variable (through the
/// structure of `∂R/∂x` and `∂R/∂u`) and upstream of a function unknown.
fn relevance(
    core: &ModelCore,
    assembly: &Assembly,
    functions: &[FunctionKind],
    first_output: usize,
) -> Vec<bool> {
    let n = assembly.n;
    // u_j → u_i for every entry (i, j) of ∂R/∂u off the diagonal
    let mut consumers = vec![Vec::new(); n];
    let mut sources = vec![Vec::new(); n];
    for (&i, &j) in assembly.rows_u.iter().zip(&assembly.cols_u) {
        if i != j {
            consumers[j].push(i);
            sources[i].push(j);
        }
    }
    let reach = |seeds: Vec<usize>, next: &[Vec<usize>]| {
        let mut seen = vec![false; n];
        let mut stack = seeds;
        while let Some(u) = stack.pop() {
            if u < n && !seen[u] {
                seen[u] = true;
                stack.extend(next[u].iter().copied().filter(|&v| !seen[v]));
            }
        }
        seen
    };
    let downstream = reach(assembly.rows_x.clone(), &consumers);
    let upstream = reach(
        functions
            .iter()
            .filter_map(|f| match *f {
                FunctionKind::Unknown(u) => Some(u),
                _ => None,
            })
            .collect(),
        &sources,
    );
    core.slots
        .iter()
        .map(|s| {
            (s.output_offset..s.output_offset + s.output_len)
                .filter_map(|g| g.checked_sub(first_output))
                .any(|u| u < n && downstream[u] && upstream[u])
        })
        .collect()
}
