//! FERAL in faer's place for a matrix that faer's factorization refuses.
//!
//! `supernodal_factor` pivots inside each supernode only. When a supernode's diagonal block
//! has no pivot large enough (a state that enters the dynamics linearly has a zero row in the
//! Hessian, and its supernode may hold nothing to pair it with), faer cannot delay the column to
//! a later supernode, as MUMPS, MA57 and FERAL do, and it reports the matrix `Singular`. pounce
//! then perturbs the matrix, and after three such iterations it judges the Hessian degenerate
//! and perturbs every later one: another path than IPOPT's with MUMPS. On the brachistochrone
//! at 1,000 Radau elements (θ in degrees) that was 34 iterations against FERAL's 25.
//!
//! So a refused matrix is factored once more by pounce's FERAL (`FeralSolverInterface`,
//! pivots delayed across supernodes), whose verdict and factor then stand for it: its inertia
//! is what pounce reads, and the solves until the next matrix are FERAL's. The next matrix goes
//! to faer again. The SRHALE horizons never take this path (no refusals there), so their
//! iterates are faer's to the bit.
//!
//! Why here and not pounce's own retry: pounce has one backend per solve, and re-running a
//! whole solve on FERAL after a failure (`Ipm::step_observed`) cannot give back the iterations
//! a perturbed step sent elsewhere.

use pounce_common::types::{Index, Number};
use pounce_feral::{FeralConfig, FeralSolverInterface};
use pounce_linsol::{ESymSolverStatus, SparseSymLinearSolverInterface};

/// FERAL, with the KKT pattern in the triplet form it takes, built when first needed.
pub(super) struct Fallback {
    /// The lower triangle's rows and columns, 1-based, in the order of faer's values.
    rows: Vec<Index>,
    cols: Vec<Index>,
    dim: Index,
    solver: Option<FeralSolverInterface>,
    /// The current matrix is FERAL's: its factor answers the solves.
    active: bool,
}

impl std::fmt::Debug for Fallback {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fallback")
            .field("dim", &self.dim)
            .field("built", &self.solver.is_some())
            .field("active", &self.active)
            .finish()
    }
}

impl Fallback {
    /// The pattern of a CSR upper triangle (0-based; `ja[p]` the column of entry `p`, at or
    /// right of its row), read as the lower triangle's triplets that FERAL takes.
    pub fn new(dim: usize, ia: &[Index], ja: &[Index]) -> Self {
        let nnz = ia.get(dim).map_or(0, |&e| e.max(0) as usize);
        let (mut rows, mut cols) = (Vec::with_capacity(nnz), Vec::with_capacity(nnz));
        for r in 0..dim {
            let (s, e) = (ia[r] as usize, ia[r + 1] as usize);
            for &c in &ja[s..e] {
                // upper (r, c), c ≥ r, is lower (c, r)
                rows.push(c + 1);
                cols.push(r as Index + 1);
            }
        }
        Self {
            rows,
            cols,
            dim: dim as Index,
            solver: None,
            active: false,
        }
    }

    /// Whether FERAL's factor answers the solves of the current matrix.
    pub fn active(&self) -> bool {
        self.active
    }

    /// The next matrix is faer's.
    pub fn release(&mut self) {
        self.active = false;
    }

    /// Factors `values` (in faer's order) with FERAL and solves `rhs` in place; on `Success`
    /// FERAL answers the solves until [`release`](Self::release).
    pub fn factor_and_solve(
        &mut self,
        values: &[f64],
        nrhs: Index,
        rhs: &mut [Number],
        check_neg_evals: bool,
        number_of_neg_evals: Index,
    ) -> ESymSolverStatus {
        self.active = false;
        if self.solver.is_none() {
            // pounce's exact-Hessian setting: its own refinement works on the unreduced system
            let mut feral = FeralSolverInterface::with_config(FeralConfig {
                refine: false,
                ..FeralConfig::default()
            });
            let nnz = self.rows.len() as Index;
            if feral.initialize_structure(self.dim, nnz, &self.rows, &self.cols)
                != ESymSolverStatus::Success
            {
                return ESymSolverStatus::FatalError;
            }
            self.solver = Some(feral);
        }
        let Some(feral) = self.solver.as_mut() else {
            return ESymSolverStatus::FatalError;
        };
        let into = feral.values_array_mut();
        if into.len() != values.len() {
            return ESymSolverStatus::FatalError;
        }
        into.copy_from_slice(values);
        let status = feral.multi_solve(
            true,
            &self.rows,
            &self.cols,
            nrhs,
            rhs,
            check_neg_evals,
            number_of_neg_evals,
        );
        self.active = status == ESymSolverStatus::Success;
        status
    }

    /// Solves with FERAL's factor of the current matrix.
    pub fn solve(&mut self, nrhs: Index, rhs: &mut [Number]) -> ESymSolverStatus {
        match self.solver.as_mut() {
            Some(feral) if self.active => {
                feral.multi_solve(false, &self.rows, &self.cols, nrhs, rhs, false, 0)
            }
            _ => ESymSolverStatus::FatalError,
        }
    }

    /// FERAL's count of negative eigenvalues in its last factorization.
    pub fn number_of_neg_evals(&self) -> Index {
        self.solver.as_ref().map_or(0, |f| f.number_of_neg_evals())
    }
}
