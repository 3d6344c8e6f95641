//! Assembling the residual-form Jacobian of a set of components.
//!
//! Every component is seen in residual form: explicit `R = y − f(x)`, implicit `R(x, y)`. For a
//! chosen set of *unknowns* (a block's outputs, or all outputs for totals) and of *columns* `x`
//! (design variables), the assembly maps each component partial to a position in `∂R/∂u` or
//! `∂R/∂x`, once at setup; each later assembly is a pass over the partial buffers.

use super::ModelCore;
use crate::component::Kind;

/// Where one partial goes.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Term {
    /// `+1` on an explicit output's own row.
    Identity,
    /// `sign · factor · partials[nz]` of component `comp`.
    Partial { comp: usize, nz: usize, scale: f64 },
}

/// The fixed structure of `∂R/∂u` (square) and `∂R/∂x`, with the recipe to fill them.
#[derive(Clone, Debug, PartialEq)]
pub struct Assembly {
    /// Number of unknowns.
    pub n: usize,
    /// Number of `x` columns.
    pub nx: usize,
    /// Rows of `∂R/∂u` entries.
    pub rows_u: Vec<usize>,
    /// Columns of `∂R/∂u` entries.
    pub cols_u: Vec<usize>,
    terms_u: Vec<Term>,
    /// Rows of `∂R/∂x` entries.
    pub rows_x: Vec<usize>,
    /// Columns of `∂R/∂x` entries.
    pub cols_x: Vec<usize>,
    terms_x: Vec<Term>,
    /// The components involved.
    pub members: Vec<usize>,
}

impl Assembly {
    /// Builds the structure. `unknown_of[g]` / `x_of[g]` give, for a global index `g`, its
    /// unknown or `x` column. Every output of every member must be an unknown.
    pub fn new(
        core: &ModelCore,
        members: &[usize],
        unknown_of: &[Option<usize>],
        x_of: &[Option<usize>],
        n: usize,
        nx: usize,
    ) -> Self {
        let mut a = Self {
            n,
            nx,
            rows_u: Vec::new(),
            cols_u: Vec::new(),
            terms_u: Vec::new(),
            rows_x: Vec::new(),
            cols_x: Vec::new(),
            terms_x: Vec::new(),
            members: members.to_vec(),
        };
        for &c in members {
            let slot = &core.slots[c];
            let d = &slot.discipline;
            let n_in = d.io().input_len();
            let implicit = d.kind() == Kind::Implicit;
            let sign = if implicit { 1.0 } else { -1.0 };
            // input column → (global index, unit factor)
            let mut col_global = vec![(usize::MAX, 0.0); n_in];
            for l in &slot.links {
                for e in 0..l.size {
                    col_global[l.local_offset + e] = (l.global_offset + e, l.conversion.factor);
                }
            }
            let row_of =
                |r: usize| unknown_of[slot.output_offset + r].expect("member outputs are unknowns");
            if !implicit {
                for r in 0..slot.output_len {
                    let u = row_of(r);
                    a.rows_u.push(u);
                    a.cols_u.push(u);
                    a.terms_u.push(Term::Identity);
                }
            }
            let p = d.pattern();
            for nz in 0..p.nnz() {
                let row = row_of(p.rows[nz]);
                let col = p.cols[nz];
                let (global, factor) = if col < n_in {
                    col_global[col]
                } else {
                    (slot.output_offset + col - n_in, 1.0)
                };
                let term = Term::Partial {
                    comp: c,
                    nz,
                    scale: sign * factor,
                };
                if let Some(u) = unknown_of[global] {
                    a.rows_u.push(row);
                    a.cols_u.push(u);
                    a.terms_u.push(term);
                } else if let Some(x) = x_of[global] {
                    a.rows_x.push(row);
                    a.cols_x.push(x);
                    a.terms_x.push(term);
                }
            }
        }
        a
    }

    fn fill(terms: &[Term], core: &ModelCore, out: &mut Vec<f64>) {
        out.clear();
        out.extend(terms.iter().map(|t| match *t {
            Term::Identity => 1.0,
            Term::Partial { comp, nz, scale } => scale * core.slots[comp].partials[nz],
        }));
    }

    /// Values of `∂R/∂u` from the members' current partial buffers.
    pub fn values_u(&self, core: &ModelCore, out: &mut Vec<f64>) {
        Self::fill(&self.terms_u, core, out)
    }

    /// Values of `∂R/∂x` from the members' current partial buffers.
    pub fn values_x(&self, core: &ModelCore, out: &mut Vec<f64>) {
        Self::fill(&self.terms_x, core, out)
    }
}
