//! `linear_solver: faer` (the default): the interior point's KKT systems factored by faer's
//! sparse symmetric-indefinite factorizations, as a pounce linear-solver backend
//! (`SparseSymLinearSolverInterface`).
//!
//! Why written here: pounce's own backend (FERAL) is a general pivoting multifrontal solver and,
//! with its per-factorization scaling and stability diagnostics, takes 1.5× as long on the
//! SRHALE horizon (same iterations), and no crate offers an inertia-revealing sparse solver
//! behind pounce's interface. faer does the symbolic analysis (and the unpivoted numeric
//! factorization); this module is the adapter: the matrix layout, an ordering that pairs each
//! multiplier row with a variable (`ordering`), the matrix kept in that order between
//! factorizations (`permuted`), the LBLᵀ factorization on faer's analysis and in its layout
//! (`supernodal_factor`), the inertia count, the solves with that factor
//! (`supernodal_solve`), and refinement.
//!
//! Two factorizations:
//! - **LBLᵀ** (`pivoting`, the default): a supernodal factorization with Bunch–Kaufman
//!   pivoting inside each supernode, faer's pivot rule (`supernodal_factor`; faer's own
//!   `factorize_numeric_intranode_lblt` behind `faer_factor`, for the same pivots 1.9× as long
//!   on the SRHALE reference horizon and 2.3× on the full model's horizons).
//!   `P A Pᵀ = L B Lᵀ` is a congruence whatever pivots are taken, so the inertia of the 1×1
//!   and 2×2 blocks of `B` is the matrix's own (Sylvester's law). Pivots are not delayed
//!   across supernodes, so a poor pivot shows as a large backward error, which the refinement
//!   and the `Singular` verdict below catch; the optimizer then re-runs the solve on FERAL.
//!   Measured: the 67 Hock–Schittkowski problems all converge under `ipm` with it (62 in
//!   FERAL's iterations), and the SRHALE horizon takes the same 83.
//! - **LDLᵀ** without pivoting, with faer's dynamic regularization (kept for diagnosis): faster
//!   still, but its inertia is an estimate, described next.
//!
//! **A refused matrix.** A supernode whose diagonal block has no usable pivot (an exact zero
//! where a variable without bounds enters the Lagrangian linearly) is reported `Singular` by
//! default, and pounce perturbs the matrix. `optimizer.refused: reorder` rebuilds the ordering
//! once so that those rows are paired with multipliers (`ordering`), and `feral` also hands what
//! is still refused to FERAL (`fallback`). Measured on 2026-12-14: on the brachistochrone at
//! 1,000 Radau elements either takes FERAL's 25 iterations in 0.31 s, against 34 and 0.50 s
//! perturbed; on the first 2 h of the SRHALE day, perturbing is the fastest (13.4–14.4 s and
//! 2,288 iterations, 203 of 3,263 matrices refused) against 35 s (`reorder`) and 40–42 s
//! (`feral`), so it stays the default.
//!
//! Measured on the SRHALE reference horizon (3,902 rows, 22,557 nonzeros in the lower
//! triangle): 110,312 in L, 1,470 a collocation step where one step's dense block would be
//! 1,352, so the ordering leaves little fill to win. 130 factorizations for 83 iterations (45
//! repeated after a wrong inertia), about 1.6 ms each on faer's kernels and 0.84 ms on
//! `supernodal_factor`'s loops (beside another run, 2026-12-14), and 195 solves: together about
//! a third of the solve's time, which the solve reports in `metrics.linear_solver` (counted
//! here, in [`FaerLdltStats`], and summed over every backend pounce builds).

//! # Data layout
//! pounce hands a CSR-0 *upper* triangle (`EMatrixFormat::CsrFormat0Offset`):
//! `ia` are `dim+1` row pointers, `ja` column indices `>= row`, sorted and
//! de-duplicated (pounce's `TripletToCsrConverter` sums the duplicate triplets
//! of its lower-triangle 1-based triplet matrix into the compressed values).
//! Read column-wise, the same arrays are a CSC *lower* triangle, which is
//! exactly what faer's symbolic/numeric Cholesky take with `Side::Lower`. So
//! `values_array_mut` *is* faer's value array: no conversion per factorization.
//!
//! # Numerics of the unpivoted LDLᵀ
//! faer's sparse LDLᵀ does not pivot. A KKT matrix
//! `[W+Σ+δw I, Jᵀ; J, −δc I]` (pounce order x, s, c, d) has zero or tiny
//! diagonal entries, and a fill-reducing ordering can put a constraint row in
//! front of all of its variables, giving a structurally zero pivot. faer's
//! dynamic regularization takes an expected sign per pivot; a pivot that is
//! `<= eps` where `+` is expected (or `>= -eps` where `-` is expected) is set
//! to `±delta`. We
//! 1. set the signs from pounce's inertia target: the last
//!    `number_of_neg_evals` rows (c and d multipliers) are `-`, the rest `+`;
//! 2. after the factorization, recover for *every* pivot the value it had
//!    before regularization, `d_k = a_kk − Σ_{j<k} L_kj² D_j` (one pass over
//!    L), so every regularized pivot is found exactly (faer's own counter
//!    misses `-` corrections in the dense supernodal kernel);
//! 3. classify a regularized pivot as *tiny* (`|d_k| <= eps`, a near-zero
//!    pivot: harmless static-pivot perturbation of size `<= eps + delta`) or
//!    *flipped* (a pivot of the wrong sign and significant size: the matrix has
//!    the wrong inertia). The inertia reported is that of D with every flipped
//!    pivot given back its original sign;
//! 4. solve with iterative refinement against the *unregularized* matrix and
//!    return `Singular` when the backward error stays above `accept_tol`.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, IntranodeLbltRef, LdltRef,
    SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};
use pounce_common::types::{Index, Number};
use pounce_linsol::{EMatrixFormat, ESymSolverStatus, SparseSymLinearSolverInterface};

use super::settings::RefusedMatrix;
use std::cell::RefCell;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::rc::Rc;
use std::time::Instant;

mod fallback;
mod ordering;
mod permuted;
mod subtrees;
mod supernodal_factor;
mod supernodal_solve;
#[cfg(test)]
mod tests;

pub use ordering::kkt_pair_ordering;
use permuted::Permuted;

/// Fill-reducing ordering used at symbolic time (plain AMD for tests and diagnosis).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(not(test), allow(dead_code))]
pub enum OrderingKind {
    /// faer's AMD on the whole KKT pattern.
    Amd,
    /// [`kkt_pair_ordering`]: AMD on the graph with each multiplier row
    /// merged with a matched primal variable.
    KktPairs,
}

/// Simplicial vs supernodal numeric factorization (forced kinds for tests and diagnosis).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(not(test), allow(dead_code))]
pub enum FactorKind {
    /// faer's flop-ratio heuristic.
    Auto,
    Simplicial,
    Supernodal,
}

/// Tuning knobs. Defaults are what the benchmark measured.
#[derive(Debug, Clone)]
pub struct FaerLdltOptions {
    pub ordering: OrderingKind,
    pub factor: FactorKind,
    /// Pivot threshold: a pivot with `|d| <= pivot_eps` (or of the wrong
    /// sign) is regularized. Absolute.
    pub pivot_eps: f64,
    /// Value a regularized pivot is replaced with (with the expected sign).
    pub pivot_delta: f64,
    /// Maximum number of refinement steps per right-hand side.
    pub max_refine: usize,
    /// Stop refining when the normwise backward error
    /// `‖b−Kx‖∞ / (‖K‖∞‖x‖∞ + ‖b‖∞)` is below this.
    pub refine_tol: f64,
    /// After a fresh factorization, report `Singular` when the backward
    /// error of any right-hand side is still above this.
    pub accept_tol: f64,
    /// Report `Singular` as soon as a tiny pivot had to be regularized
    /// (instead of relying on refinement).
    pub singular_on_tiny_pivot: bool,
    /// Pass the expected pivot signs (last `number_of_neg_evals` rows
    /// negative) to faer, which then also *flips* wrong-signed pivots.
    /// Off by default: without pivoting, a KKT pivot of the "wrong" sign is
    /// legitimate (only the total count is an invariant), and flipping it
    /// factors a different matrix.
    pub sign_regularization: bool,
    /// Factor by Bunch–Kaufman pivoting within each supernode (faer's intranode LBLᵀ) instead
    /// of the unpivoted LDLᵀ. The factorization is then a congruence whatever the pivots, so the
    /// inertia read off the 1×1 and 2×2 blocks is the matrix's own (Sylvester), not an estimate.
    pub pivoting: bool,
    /// LBLᵀ: a 1×1 pivot (or a 2×2 block's smaller eigenvalue, about) at or below this in
    /// magnitude makes the factorization `Singular`. Absolute, as MA57's small-pivot threshold
    /// `CNTL(2)`: an interior-point KKT matrix grows ill-conditioned by design as μ → 0, so a
    /// ratio to its norm would convict healthy systems (1e-27 was measured on the SRHALE
    /// horizon, which converges).
    pub singular_pivot: f64,
    /// After a new system whose first factorization (pounce's trial without a Hessian
    /// perturbation) had the wrong inertia, report the first trial of up to this many next
    /// systems as wrong at once, without factoring it; the one after them is factored again,
    /// as a probe. 0 keeps IPOPT's behaviour (every unperturbed trial factored). See
    /// [`UnperturbedTrials`].
    pub skip_unperturbed_trials: usize,
    /// LBLᵀ: solve with faer's own kernels instead of `supernodal_solve`'s loops (the same
    /// arithmetic, summed in another order; kept for comparison).
    pub faer_solve: bool,
    /// LBLᵀ: factor with faer's own kernels instead of `supernodal_factor`'s loops (the same
    /// pivot rule and layout, summed in another order; kept for comparison).
    pub faer_factor: bool,
    /// LBLᵀ by the loops: the threads a factorization may use. With 2 or more, on a machine
    /// with two cores or more, independent subtrees of the elimination tree are factored on two
    /// threads at once when that is estimated to save time (`subtrees`), to the same bits as on
    /// one.
    pub threads: usize,
    /// What becomes of a matrix the LBLᵀ refuses (a pivot too small to take inside its
    /// supernode, or a solve whose backward error stays too large): reported `Singular`
    /// (`Perturb`); first the ordering rebuilt once to pair the primal rows whose diagonal is
    /// exactly zero with multipliers (`Reorder`); and then what is still refused factored by
    /// FERAL, whose verdict and factor stand for it (`Feral`, module `fallback`).
    pub refused: RefusedMatrix,
    /// Print one line per factorization to stderr.
    pub verbose: bool,
}

impl Default for FaerLdltOptions {
    fn default() -> Self {
        Self {
            ordering: OrderingKind::KktPairs,
            factor: FactorKind::Auto,
            pivot_eps: 1e-12,
            pivot_delta: 1e-8,
            max_refine: 10,
            refine_tol: 1e-15,
            accept_tol: 1e-9,
            singular_on_tiny_pivot: false,
            sign_regularization: false,
            pivoting: true,
            singular_pivot: 1e-20,
            skip_unperturbed_trials: 0,
            faer_solve: false,
            faer_factor: false,
            threads: 2,
            refused: RefusedMatrix::Perturb,
            verbose: false,
        }
    }
}

/// Counters of one backend (for diagnosis).
#[derive(Debug, Clone, Default)]
pub struct FaerLdltStats {
    pub symbolic: usize,
    pub symbolic_secs: f64,
    pub factorizations: usize,
    pub factor_secs: f64,
    pub solves: usize,
    pub solve_secs: f64,
    pub refine_steps: usize,
    /// factorizations that needed at least one tiny-pivot regularization
    pub factors_with_tiny: usize,
    pub tiny_pivots: usize,
    pub flipped_pivots: usize,
    pub wrong_inertia: usize,
    pub singular: usize,
    /// unperturbed trials reported wrong without factoring ([`UnperturbedTrials`])
    pub skipped_trials: usize,
    pub fatal: usize,
    /// matrices factored by FERAL after the LBLᵀ refused them (`fallback`)
    pub feral_factorizations: usize,
    pub max_berr_accepted: f64,
    pub supernodal: bool,
    pub dim: usize,
    pub l_nnz: usize,
    pub a_nnz: usize,
    /// threads the last analysis's factorizations run on
    pub factor_threads: usize,
}

impl FaerLdltStats {
    /// Adds another backend's counters to these; the sizes become the other's (the last
    /// system).
    pub fn absorb(&mut self, o: &FaerLdltStats) {
        self.symbolic += o.symbolic;
        self.symbolic_secs += o.symbolic_secs;
        self.factorizations += o.factorizations;
        self.factor_secs += o.factor_secs;
        self.solves += o.solves;
        self.solve_secs += o.solve_secs;
        self.refine_steps += o.refine_steps;
        self.factors_with_tiny += o.factors_with_tiny;
        self.tiny_pivots += o.tiny_pivots;
        self.flipped_pivots += o.flipped_pivots;
        self.wrong_inertia += o.wrong_inertia;
        self.singular += o.singular;
        self.skipped_trials += o.skipped_trials;
        self.fatal += o.fatal;
        self.feral_factorizations += o.feral_factorizations;
        self.max_berr_accepted = self.max_berr_accepted.max(o.max_berr_accepted);
        if o.dim > 0 {
            self.supernodal = o.supernodal;
            self.dim = o.dim;
            self.l_nnz = o.l_nnz;
            self.a_nnz = o.a_nnz;
            self.factor_threads = o.factor_threads;
        }
    }
}

impl Drop for FaerLdlt {
    fn drop(&mut self) {
        if let Some(sink) = &self.sink {
            sink.borrow_mut().absorb(&self.local);
        }
    }
}

/// Sparse symmetric indefinite backend on faer's LDLᵀ. See the module docs.
pub struct FaerLdlt {
    opts: FaerLdltOptions,
    dim: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    values: Vec<f64>,
    /// position of the diagonal entry of each column in `values`
    diag_pos: Vec<usize>,
    /// The analysis of the permuted matrix, with the ordering already applied (identity).
    symbolic: Option<SymbolicCholesky<usize>>,
    /// The fill-reducing ordering: `fwd[k]` is the original row eliminated k-th.
    fwd: Vec<usize>,
    /// The matrix in that order, refilled at each factorization.
    permuted: Permuted,
    l_values: Vec<f64>,
    /// The LBLᵀ's 2×2 block off-diagonals (zero at a 1×1 pivot) and its intranode pivoting
    /// permutation, forward and inverse.
    subdiag: Vec<f64>,
    pivot_fwd: Vec<usize>,
    pivot_inv: Vec<usize>,
    /// Each supernode's rows below its block in the pivoted order, for the solves
    /// (`supernodal_solve::pivoted_rows_below`).
    below_rows: Vec<usize>,
    /// The matrix's row at each position of the pivoted order, `fwd[pivot_fwd[i]]`.
    matrix_row: Vec<usize>,
    /// The LBLᵀ factorization's schedule over the analysis and its work space.
    lblt: Option<supernodal_factor::SupernodalLblt>,
    mem: Option<MemBuffer>,
    signs: Vec<i8>,
    n_neg_structural: usize,
    n_neg_known: Option<usize>,
    neg_evals: usize,
    have_factor: bool,
    /// multiplier-row count the current ordering was built for
    order_split: usize,
    structure_ok: bool,
    k_row_abs: Vec<f64>,
    /// `‖K‖∞` of the matrix last factored, once a solve has needed it
    k_norm: Option<f64>,
    // work
    rec: Vec<f64>,
    absrec: Vec<f64>,
    piv: Vec<f64>,
    work_x: Vec<f64>,
    work_r: Vec<f64>,
    work_best: Vec<f64>,
    /// a right-hand side in the factorization's order
    work_perm: Vec<f64>,
    /// a supernode's rows below its block, gathered by the solve
    work_gather: Vec<f64>,
    /// a copy of the right-hand sides of a new matrix, for FERAL should the solve be refused
    work_rhs: Vec<f64>,
    /// FERAL for the matrices the LBLᵀ refuses (`fallback`), built with the pattern
    fallback: Option<fallback::Fallback>,
    /// The primal rows whose diagonal was exactly zero when a factorization met a zero pivot:
    /// the ordering matches them to multipliers first ([`kkt_pair_ordering`]).
    /// Empty until then.
    zero_diagonal: Vec<bool>,
    local: FaerLdltStats,
    /// Where the counters go when the backend is dropped (the optimizer's timing breakdown).
    sink: Option<Rc<RefCell<FaerLdltStats>>>,
    trials: UnperturbedTrials,
}

/// Which factorization requests are the first trial of a new KKT system, whether the last one
/// factored had the wrong inertia, and how many have been skipped since.
///
/// pounce (as IPOPT) factors every new system first without a Hessian perturbation (δw = 0)
/// once it has judged the Hessian non-degenerate, and climbs a δw ladder from there when the
/// inertia is wrong. On the SRHALE horizons the Hessian is indefinite for stretches of
/// iterations: on a 2 h chain 39 % of the unperturbed trials had the wrong inertia, and 72 %
/// of those followed one that had, so most of them are predictable, and each costs a whole
/// factorization. Reporting such a trial wrong without factoring it sends pounce straight to
/// its ladder, which starts from its last δw shrunk by a third: IPOPT's own start when it has
/// judged the Hessian degenerate. A request is the first trial of a new system when the
/// matrix's off-diagonal entries (the Hessian's and the Jacobian's) differ from the last
/// factored one's; a retry of the same system changes only the diagonal.
#[derive(Debug, Clone, Default)]
struct UnperturbedTrials {
    /// the last factored matrix's values, for telling a new system from a retry
    last_values: Vec<f64>,
    /// the last factored first trial had the wrong inertia
    last_wrong: bool,
    /// first trials skipped since the last one factored
    skipped: usize,
}

impl std::fmt::Debug for FaerLdlt {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FaerLdlt")
            .field("dim", &self.dim)
            .field("nnz", &self.values.len())
            .field("neg_evals", &self.neg_evals)
            .finish()
    }
}

const NONE: usize = usize::MAX;

/// Whether every value is finite, in one pass without early exit, which the compiler can
/// vectorize (a value is infinite or NaN when its exponent bits are all set). L is scanned
/// after every factorization, and `any(is_finite)` stays a scalar loop.
fn all_finite(values: &[f64]) -> bool {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    values.iter().fold(0u64, |bad, v| {
        bad | u64::from(v.to_bits() & EXPONENT == EXPONENT)
    }) == 0
}

impl FaerLdlt {
    pub fn new(opts: FaerLdltOptions) -> Self {
        Self {
            opts,
            dim: 0,
            col_ptr: vec![0],
            row_idx: Vec::new(),
            values: Vec::new(),
            diag_pos: Vec::new(),
            symbolic: None,
            fwd: Vec::new(),
            permuted: Permuted::default(),
            l_values: Vec::new(),
            subdiag: Vec::new(),
            pivot_fwd: Vec::new(),
            pivot_inv: Vec::new(),
            below_rows: Vec::new(),
            matrix_row: Vec::new(),
            lblt: None,
            mem: None,
            signs: Vec::new(),
            n_neg_structural: 0,
            n_neg_known: None,
            neg_evals: 0,
            have_factor: false,
            order_split: 0,
            structure_ok: false,
            k_row_abs: Vec::new(),
            k_norm: None,
            rec: Vec::new(),
            absrec: Vec::new(),
            piv: Vec::new(),
            work_x: Vec::new(),
            work_r: Vec::new(),
            work_best: Vec::new(),
            work_perm: Vec::new(),
            work_gather: Vec::new(),
            work_rhs: Vec::new(),
            fallback: None,
            zero_diagonal: Vec::new(),
            local: FaerLdltStats::default(),
            sink: None,
            trials: UnperturbedTrials::default(),
        }
    }

    /// The same backend, adding its counters to `sink` when it is dropped.
    pub fn reporting_to(mut self, sink: Rc<RefCell<FaerLdltStats>>) -> Self {
        self.sink = Some(sink);
        self
    }

    fn bump<F: Fn(&mut FaerLdltStats)>(&mut self, f: F) {
        f(&mut self.local);
    }

    fn fail_structure(&mut self) -> ESymSolverStatus {
        self.structure_ok = false;
        self.symbolic = None;
        self.have_factor = false;
        self.bump(|s| s.fatal += 1);
        ESymSolverStatus::FatalError
    }

    /// Whether the values now in the matrix are a new system rather than a retry of the last
    /// one (some off-diagonal entry changed); remembers them for the next call. Always false
    /// when skipping is off, so that nothing is copied.
    fn is_new_system(&mut self) -> bool {
        if self.opts.skip_unperturbed_trials == 0 {
            return false;
        }
        let last = &self.trials.last_values;
        // an entry is the diagonal of its row's column when that column's diagonal sits there
        let new = last.len() != self.values.len()
            || self.values.iter().zip(last).enumerate().any(|(p, (v, w))| {
                v.to_bits() != w.to_bits() && self.diag_pos[self.row_idx[p]] != p
            });
        self.trials.last_values.clear();
        self.trials.last_values.extend_from_slice(&self.values);
        new
    }

    /// Factor the current `values`. Returns the status to report.
    fn factor(&mut self, check_neg_evals: bool, number_of_neg_evals: Index) -> ESymSolverStatus {
        self.have_factor = false;
        let n = self.dim;
        let t0 = Instant::now();

        // --- value sanity (the norm waits for a solve: a wrong inertia has none) ---
        if !all_finite(&self.values) {
            self.bump(|s| s.fatal += 1);
            return ESymSolverStatus::FatalError;
        }
        self.k_norm = None;

        // --- expected signs ------------------------------------------------
        let n_neg = if check_neg_evals {
            let k = (number_of_neg_evals.max(0) as usize).min(n);
            self.n_neg_known = Some(k);
            if self.opts.ordering == OrderingKind::KktPairs && k != self.order_split {
                // the caller's inertia target disagrees with the structural
                // split the pairing was built for: redo the analysis
                if self.build_symbolic() != ESymSolverStatus::Success {
                    return ESymSolverStatus::FatalError;
                }
            }
            k
        } else {
            self.n_neg_known.unwrap_or(self.n_neg_structural)
        };
        // in the factorization's order: pivot k is original row fwd[k]
        for (s, &i) in self.signs.iter_mut().zip(&self.fwd) {
            *s = if i + n_neg < n { 1 } else { -1 };
        }

        // --- numeric factorization -----------------------------------------
        self.permuted.scatter(&self.values);
        let (Some(symbolic), Some(mut mem)) = (self.symbolic.take(), self.mem.take()) else {
            self.bump(|s| s.fatal += 1);
            return ESymSolverStatus::FatalError;
        };
        let st = self.factor_with(&symbolic, &mut mem, t0, check_neg_evals, n_neg);
        self.symbolic = Some(symbolic);
        self.mem = Some(mem);
        st
    }

    fn factor_with(
        &mut self,
        symbolic: &SymbolicCholesky<usize>,
        mem: &mut MemBuffer,
        t0: Instant,
        check_neg_evals: bool,
        n_neg: usize,
    ) -> ESymSolverStatus {
        if self.opts.pivoting {
            return self.factor_lblt(symbolic, mem, t0, check_neg_evals, n_neg);
        }
        let n = self.dim;
        let eps = self.opts.pivot_eps;
        let delta = self.opts.pivot_delta;
        let col_ptr = &self.permuted.col_ptr;
        let row_idx = &self.permuted.row_idx;
        let values = &self.permuted.values;
        let signs = &self.signs;
        let use_signs = self.opts.sign_regularization;
        let l_values = &mut self.l_values;
        let res = catch_unwind(AssertUnwindSafe(|| {
            let a = SparseColMatRef::new(
                SymbolicSparseColMatRef::new_checked(n, n, col_ptr, None, row_idx),
                values,
            );
            let reg = LdltRegularization {
                dynamic_regularization_signs: if use_signs { Some(signs) } else { None },
                dynamic_regularization_delta: delta,
                dynamic_regularization_epsilon: eps,
            };
            symbolic
                .factorize_numeric_ldlt(
                    l_values,
                    a,
                    Side::Lower,
                    reg,
                    Par::Seq,
                    MemStack::new(mem),
                    Default::default(),
                )
                .map(|_| ())
        }));
        let elapsed = t0.elapsed().as_secs_f64();
        match res {
            Err(_) => {
                self.bump(|s| {
                    s.fatal += 1;
                    s.factorizations += 1;
                    s.factor_secs += elapsed;
                });
                return ESymSolverStatus::FatalError;
            }
            Ok(Err(_zero_pivot)) => {
                self.bump(|s| {
                    s.singular += 1;
                    s.factorizations += 1;
                    s.factor_secs += elapsed;
                });
                return ESymSolverStatus::Singular;
            }
            Ok(Ok(())) => {}
        }

        // --- pivot analysis: D, and each pivot's value before regularization
        self.rec.iter_mut().for_each(|v| *v = 0.0);
        self.absrec.iter_mut().for_each(|v| *v = 0.0);
        let lv = &self.l_values;
        let rec = &mut self.rec;
        let absrec = &mut self.absrec;
        let piv = &mut self.piv;
        let mut finite = true;
        match symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => {
                let cp = s.col_ptr();
                let ri = s.row_idx();
                for j in 0..n {
                    let start = cp[j];
                    let end = cp[j + 1];
                    let dj = lv[start];
                    piv[j] = dj;
                    for p in start + 1..end {
                        let l = lv[p];
                        let i = ri[p];
                        let t = l * l;
                        rec[i] += t * dj;
                        absrec[i] += t * dj.abs();
                    }
                }
            }
            SymbolicCholeskyRaw::Supernodal(s) => {
                let cpv = s.col_ptr_for_val();
                for sn in 0..s.n_supernodes() {
                    let sref = s.supernode(sn);
                    let start = sref.start();
                    let pattern = sref.pattern();
                    let end = s.supernode_end()[sn];
                    let ncols = end - start;
                    let nrows = ncols + pattern.len();
                    let block = &lv[cpv[sn]..cpv[sn + 1]];
                    for jj in 0..ncols {
                        let col = &block[jj * nrows..(jj + 1) * nrows];
                        let dj = col[jj];
                        piv[start + jj] = dj;
                        for ii in jj + 1..ncols {
                            let l = col[ii];
                            let t = l * l;
                            rec[start + ii] += t * dj;
                            absrec[start + ii] += t * dj.abs();
                        }
                        for (pp, &i) in pattern.iter().enumerate() {
                            let l = col[ncols + pp];
                            let t = l * l;
                            rec[i] += t * dj;
                            absrec[i] += t * dj.abs();
                        }
                    }
                }
            }
        }
        let mut neg = 0usize;
        let mut tiny = 0usize;
        let mut flipped = 0usize;
        for k in 0..n {
            let d = piv[k];
            if !d.is_finite() || d == 0.0 {
                finite = false;
                break;
            }
            if d.abs() == delta {
                // regularized: value before = a_kk - Σ_{j<k} L_kj² D_j
                let orig = self.fwd[k];
                let akk = if self.diag_pos[orig] == NONE {
                    0.0
                } else {
                    self.values[self.diag_pos[orig]]
                };
                let before = akk - rec[k];
                let slack = eps + 1e-13 * absrec[k];
                // without sign regularization faer only touches |d| <= eps,
                // so a regularized pivot is tiny by construction (the
                // recovered value only differs by roundoff)
                if !self.opts.sign_regularization || before.abs() <= slack {
                    tiny += 1;
                    if d < 0.0 {
                        neg += 1;
                    }
                } else {
                    flipped += 1;
                    if before < 0.0 {
                        neg += 1;
                    }
                }
            } else if d < 0.0 {
                neg += 1;
            }
        }
        let elapsed = t0.elapsed().as_secs_f64();
        self.bump(|s| {
            s.factorizations += 1;
            s.factor_secs += elapsed;
            s.tiny_pivots += tiny;
            s.flipped_pivots += flipped;
            if tiny > 0 {
                s.factors_with_tiny += 1;
            }
        });
        if !finite {
            self.bump(|s| s.singular += 1);
            return ESymSolverStatus::Singular;
        }
        if self.opts.verbose {
            eprintln!(
                "[faerkkt] n={n} expected_neg={n_neg} neg={neg} tiny={tiny} flipped={flipped} check={check_neg_evals} t={:.3}ms",
                elapsed * 1e3
            );
        }
        if tiny > 0 && self.opts.singular_on_tiny_pivot && !(check_neg_evals && neg != n_neg) {
            self.neg_evals = neg;
            self.bump(|s| s.singular += 1);
            return ESymSolverStatus::Singular;
        }
        self.verdict(neg, check_neg_evals, n_neg)
    }

    /// Records the factor's negative-eigenvalue count and accepts it, or reports the inertia
    /// the caller did not ask for.
    fn verdict(&mut self, neg: usize, check_neg_evals: bool, n_neg: usize) -> ESymSolverStatus {
        self.neg_evals = neg;
        if check_neg_evals && neg != n_neg {
            self.bump(|s| s.wrong_inertia += 1);
            return ESymSolverStatus::WrongInertia;
        }
        self.have_factor = true;
        ESymSolverStatus::Success
    }

    /// The pivoting factorization `P A Pᵀ = L B Lᵀ` and the inertia of `B`.
    fn factor_lblt(
        &mut self,
        symbolic: &SymbolicCholesky<usize>,
        mem: &mut MemBuffer,
        t0: Instant,
        check_neg_evals: bool,
        n_neg: usize,
    ) -> ESymSolverStatus {
        let n = self.dim;
        let pm = &self.permuted;
        let (col_ptr, row_idx, values) = (&pm.col_ptr, &pm.row_idx, &pm.values);
        let (l_values, subdiag) = (&mut self.l_values, &mut self.subdiag);
        let (fwd, inv) = (&mut self.pivot_fwd, &mut self.pivot_inv);
        let loops = self.lblt.as_mut().filter(|_| !self.opts.faer_factor);
        let res = catch_unwind(AssertUnwindSafe(|| {
            if let Some(lblt) = loops {
                return lblt
                    .factor(
                        symbolic, col_ptr, row_idx, values, l_values, subdiag, fwd, inv,
                    )
                    .map(Some);
            }
            let a = SparseColMatRef::new(
                SymbolicSparseColMatRef::new_checked(n, n, col_ptr, None, row_idx),
                values,
            );
            // faer's dense LBLᵀ leaves a pivot's entry as it was when the pivot's row and
            // column are zero in the rest of the diagonal block: a 2×2 block's off-diagonal
            // from an earlier factorization would then survive there
            subdiag.fill(0.0);
            symbolic.factorize_numeric_intranode_lblt(
                l_values,
                subdiag,
                fwd,
                inv,
                a,
                Side::Lower,
                Par::Seq,
                MemStack::new(mem),
                Default::default(),
            );
            // finiteness is checked below
            Some(None)
        }));
        let elapsed = t0.elapsed().as_secs_f64();
        self.bump(|s| {
            s.factorizations += 1;
            s.factor_secs += elapsed;
        });
        let Ok(Some(finite)) = res else {
            self.bump(|s| s.fatal += 1);
            return ESymSolverStatus::FatalError;
        };
        let SymbolicCholeskyRaw::Supernodal(sn) = symbolic.raw() else {
            // the symbolic analysis forces supernodes when pivoting
            self.bump(|s| s.fatal += 1);
            return ESymSolverStatus::FatalError;
        };
        // B's diagonal sits where L's unit diagonal would
        let cpv = sn.col_ptr_for_val();
        for k in 0..sn.n_supernodes() {
            let start = sn.supernode(k).start();
            let ncols = sn.supernode_end()[k] - start;
            let nrows = ncols + sn.supernode(k).pattern().len();
            let block = &self.l_values[cpv[k]..cpv[k + 1]];
            for jj in 0..ncols {
                self.piv[start + jj] = block[jj * nrows + jj];
            }
        }
        let (mut neg, mut singular) = (0usize, false);
        let mut k = 0;
        while k < n {
            let (a, b) = (self.piv[k], self.subdiag[k]);
            let floor = self.opts.singular_pivot;
            if b == 0.0 {
                singular |= !a.is_finite() || a.abs() <= floor;
                neg += usize::from(a < 0.0);
                k += 1;
            } else {
                let c = self.piv.get(k + 1).copied().unwrap_or(f64::NAN);
                let det = a * c - b * b;
                // |det| over the block's size: about its smaller eigenvalue
                let small = det.abs() / (a.abs() + b.abs() + c.abs());
                singular |= !det.is_finite() || small <= floor;
                // a 2×2 block of negative determinant has one eigenvalue of each sign
                neg += if det < 0.0 {
                    1
                } else if a < 0.0 {
                    2
                } else {
                    0
                };
                k += 2;
            }
        }
        if singular || !finite.unwrap_or_else(|| all_finite(&self.l_values)) {
            if self.opts.verbose {
                let smallest = self.piv.iter().fold(f64::INFINITY, |m, v| m.min(v.abs()));
                eprintln!(
                    "[faerkkt] lblt refused: singular={singular} smallest |pivot|={smallest:e}"
                );
            }
            self.bump(|s| s.singular += 1);
            return ESymSolverStatus::Singular;
        }
        if self.opts.verbose {
            eprintln!(
                "[faerkkt] lblt n={n} expected_neg={n_neg} neg={neg} check={check_neg_evals} t={:.3}ms",
                elapsed * 1e3
            );
        }
        let status = self.verdict(neg, check_neg_evals, n_neg);
        if status == ESymSolverStatus::Success && !self.opts.faer_solve {
            // only a factor that is kept is solved with: the wrong inertias skip this
            supernodal_solve::pivoted_rows_below(symbolic, &self.pivot_inv, &mut self.below_rows);
            self.matrix_row.clear();
            self.matrix_row
                .extend(self.pivot_fwd.iter().map(|&p| self.fwd[p]));
        }
        status
    }

    /// Symbolic analysis (ordering + structure of L) for the stored pattern.
    fn build_symbolic(&mut self) -> ESymSolverStatus {
        let n = self.dim;
        let nnz = self.values.len();
        self.symbolic = None;
        self.mem = None;
        self.have_factor = false;
        let t0 = Instant::now();
        let threshold = match self.opts.factor {
            _ if self.opts.pivoting => SupernodalThreshold::FORCE_SUPERNODAL,
            FactorKind::Auto => SupernodalThreshold::AUTO,
            FactorKind::Simplicial => SupernodalThreshold::FORCE_SIMPLICIAL,
            FactorKind::Supernodal => SupernodalThreshold::FORCE_SUPERNODAL,
        };
        let ordering = self.opts.ordering;
        let n_neg_for_order = self.n_neg_known.unwrap_or(self.n_neg_structural);
        self.order_split = n_neg_for_order;
        let col_ptr = &self.col_ptr;
        let row_idx = &self.row_idx;
        let zero_diagonal = &self.zero_diagonal;
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: threshold,
            ..Default::default()
        };
        // the ordering first, then the analysis of the matrix put in that order
        let fwd = catch_unwind(AssertUnwindSafe(|| match ordering {
            OrderingKind::Amd => {
                let a = SymbolicSparseColMatRef::new_checked(n, n, col_ptr, None, row_idx);
                let s = factorize_symbolic_cholesky(a, Side::Lower, SymmetricOrdering::Amd, params)
                    .ok()?;
                Some(match s.perm() {
                    Some(p) => p.arrays().0.to_vec(),
                    None => (0..n).collect(),
                })
            }
            OrderingKind::KktPairs => {
                kkt_pair_ordering(n, col_ptr, row_idx, n_neg_for_order, zero_diagonal)
            }
        }));
        let Ok(Some(fwd)) = fwd else {
            return self.fail_structure();
        };
        if fwd.len() != n {
            return self.fail_structure();
        }
        let mut inv = vec![NONE; n];
        for (k, &i) in fwd.iter().enumerate() {
            if i >= n || inv[i] != NONE {
                return self.fail_structure();
            }
            inv[i] = k;
        }
        let permuted = Permuted::new(n, col_ptr, row_idx, &inv);
        // faer analyses an unpermuted matrix as given, as its upper triangle
        let (upper_ptr, upper_rows) = permuted.upper_pattern();
        let res = catch_unwind(AssertUnwindSafe(|| {
            let a = SymbolicSparseColMatRef::new_checked(n, n, &upper_ptr, None, &upper_rows);
            factorize_symbolic_cholesky(a, Side::Upper, SymmetricOrdering::Identity, params).ok()
        }));
        let symbolic = match res {
            Ok(Some(s)) => s,
            _ => return self.fail_structure(),
        };
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_ldlt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.factorize_numeric_intranode_lblt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        let Ok(mem) = MemBuffer::try_new(req) else {
            return self.fail_structure();
        };
        self.fwd = fwd;
        self.permuted = permuted;
        self.lblt = if self.opts.pivoting {
            supernodal_factor::SupernodalLblt::new(&symbolic, self.opts.threads)
        } else {
            None
        };
        self.l_values = vec![0.0; symbolic.len_val()];
        self.subdiag = vec![0.0; n];
        self.pivot_fwd = vec![0; n];
        self.pivot_inv = vec![0; n];
        let supernodal = matches!(symbolic.raw(), SymbolicCholeskyRaw::Supernodal(_));
        let l_nnz = symbolic.len_val();
        let two = self
            .lblt
            .as_ref()
            .and_then(|l| l.estimated_parallel_ratio());
        let threads = if two.is_some() { 2 } else { 1 };
        self.symbolic = Some(symbolic);
        self.mem = Some(mem);
        let el = t0.elapsed().as_secs_f64();
        self.bump(|s| {
            s.symbolic += 1;
            s.symbolic_secs += el;
            s.supernodal = supernodal;
            s.dim = n;
            s.l_nnz = l_nnz;
            s.factor_threads = threads;
            s.a_nnz = nnz;
        });
        if self.opts.verbose {
            eprintln!(
                "[faerkkt] symbolic n={n} nnz={nnz} supernodal={supernodal} L_len={l_nnz} t={:.3}ms structural_neg={} two_threads={:?}",
                el * 1e3,
                self.n_neg_structural,
                two
            );
        }
        ESymSolverStatus::Success
    }

    /// `y = K x` (K symmetric, lower CSC).
    fn matvec(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        for j in 0..self.dim {
            let xj = x[j];
            let mut acc = 0.0;
            for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                let i = self.row_idx[p];
                let a = self.values[p];
                y[i] += a * xj;
                if i != j {
                    acc += a * x[i];
                }
            }
            y[j] += acc;
        }
    }

    fn raw_solve(&mut self, x: &mut [f64]) -> bool {
        let n = self.dim;
        let (Some(symbolic), Some(mem)) = (self.symbolic.as_ref(), self.mem.as_mut()) else {
            return false;
        };
        if self.opts.pivoting && !self.opts.faer_solve {
            // into the pivoted order and back
            let w = &mut self.work_perm;
            for (wi, &r) in w.iter_mut().zip(&self.matrix_row) {
                *wi = x[r];
            }
            let solved = supernodal_solve::solve_in_place(
                symbolic,
                &self.l_values,
                &self.subdiag,
                &self.below_rows,
                w,
                &mut self.work_gather,
            )
            .is_some();
            for (&wi, &r) in w.iter().zip(&self.matrix_row) {
                x[r] = wi;
            }
            return solved;
        }
        // into the factorization's order and back (the analysis holds no permutation)
        let w = &mut self.work_perm;
        for (wk, &i) in w.iter_mut().zip(&self.fwd) {
            *wk = x[i];
        }
        let lv = &self.l_values;
        let solved = if self.opts.pivoting {
            let (sub, fwd, inv) = (&self.subdiag, &self.pivot_fwd, &self.pivot_inv);
            catch_unwind(AssertUnwindSafe(|| {
                let perm = faer::perm::PermRef::new_checked(fwd, inv, n);
                IntranodeLbltRef::new(symbolic, lv, sub, perm).solve_in_place_with_conj(
                    Conj::No,
                    MatMut::from_column_major_slice_mut(w, n, 1),
                    Par::Seq,
                    MemStack::new(mem),
                );
            }))
            .is_ok()
        } else {
            catch_unwind(AssertUnwindSafe(|| {
                let ldlt = LdltRef::new(symbolic, lv);
                ldlt.solve_in_place_with_conj(
                    Conj::No,
                    MatMut::from_column_major_slice_mut(w, n, 1),
                    Par::Seq,
                    MemStack::new(mem),
                );
            }))
            .is_ok()
        };
        for (&wk, &i) in w.iter().zip(&self.fwd) {
            x[i] = wk;
        }
        solved
    }

    /// After a refused factorization: when primal rows have an exactly zero diagonal and the
    /// ordering has not yet been built to pair them, rebuilds the analysis so that it does
    /// ([`kkt_pair_ordering`]); whether it did. Once per pattern: a perturbed matrix (every
    /// diagonal shifted) shows no zero diagonal, and a later refusal is left to the choice's
    /// next step (FERAL under `Feral`, pounce's perturbation otherwise).
    fn reorder_for_zero_diagonal(&mut self) -> bool {
        if self.opts.refused == RefusedMatrix::Perturb
            || self.opts.ordering != OrderingKind::KktPairs
            || !self.zero_diagonal.is_empty()
        {
            return false;
        }
        let n_pos = self.dim - self.order_split.min(self.dim);
        let zero: Vec<bool> = (0..self.dim)
            .map(|i| {
                i < n_pos && (self.diag_pos[i] == NONE || self.values[self.diag_pos[i]] == 0.0)
            })
            .collect();
        if !zero.iter().any(|&z| z) {
            return false;
        }
        self.zero_diagonal = zero;
        if self.build_symbolic() != ESymSolverStatus::Success {
            return false;
        }
        if self.opts.verbose {
            eprintln!(
                "[faerkkt] reordered for {} zero diagonals",
                self.zero_diagonal.iter().filter(|&&z| z).count()
            );
        }
        true
    }

    /// The current matrix, refused by the LBLᵀ, factored and solved by FERAL instead
    /// (`fallback`); FERAL's verdict and inertia are reported, and its factor answers the
    /// solves until the next matrix.
    fn on_feral(
        &mut self,
        nrhs: usize,
        rhs_vals: &mut [Number],
        check_neg_evals: bool,
        number_of_neg_evals: Index,
    ) -> ESymSolverStatus {
        let n = self.dim;
        let Some(f) = self.fallback.as_mut() else {
            return ESymSolverStatus::Singular;
        };
        self.have_factor = false;
        let t0 = Instant::now();
        let st = f.factor_and_solve(
            &self.values,
            nrhs as Index,
            &mut rhs_vals[..n * nrhs],
            check_neg_evals,
            number_of_neg_evals,
        );
        let neg = f.number_of_neg_evals();
        let el = t0.elapsed().as_secs_f64();
        self.neg_evals = neg.max(0) as usize;
        // the solve of the right-hand sides is FERAL's factorization call too, timed with it
        self.bump(|s| {
            s.feral_factorizations += 1;
            s.factorizations += 1;
            s.factor_secs += el;
            s.solves += nrhs;
            if st == ESymSolverStatus::WrongInertia {
                s.wrong_inertia += 1;
            }
        });
        if self.opts.verbose {
            eprintln!("[faerkkt] refused; FERAL: {st:?}, neg={neg}");
        }
        st
    }

    /// Solve one column in place with refinement; returns the backward error
    /// (or `None` when the solve itself failed).
    /// `‖K‖∞` of the matrix last factored, computed at its first solve.
    fn k_norm(&mut self) -> f64 {
        if let Some(norm) = self.k_norm {
            return norm;
        }
        self.k_row_abs.iter_mut().for_each(|v| *v = 0.0);
        for j in 0..self.dim {
            for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                let (i, v) = (self.row_idx[p], self.values[p].abs());
                self.k_row_abs[i] += v;
                if i != j {
                    self.k_row_abs[j] += v;
                }
            }
        }
        let norm = self.k_row_abs.iter().cloned().fold(0.0, f64::max);
        self.k_norm = Some(norm);
        norm
    }

    fn solve_column(&mut self, b: &mut [f64]) -> Option<f64> {
        let n = self.dim;
        let k_norm = self.k_norm();
        let mut x = std::mem::take(&mut self.work_x);
        let mut r = std::mem::take(&mut self.work_r);
        let mut best = std::mem::take(&mut self.work_best);
        x.copy_from_slice(b);
        let bnorm = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut ok = self.raw_solve(&mut x);
        let mut best_berr = f64::INFINITY;
        let mut steps = 0usize;
        if ok {
            loop {
                if !all_finite(&x) {
                    break;
                }
                self.matvec(&x, &mut r);
                let mut rn = 0.0f64;
                for i in 0..n {
                    r[i] = b[i] - r[i];
                    rn = rn.max(r[i].abs());
                }
                let xn = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let denom = k_norm * xn + bnorm;
                let berr = if denom > 0.0 { rn / denom } else { 0.0 };
                if berr < best_berr {
                    best_berr = berr;
                    best.copy_from_slice(&x);
                } else if berr > 0.5 * best_berr && steps > 0 {
                    // stagnation / divergence
                    break;
                }
                if berr <= self.opts.refine_tol || steps >= self.opts.max_refine {
                    break;
                }
                if !self.raw_solve(&mut r) {
                    ok = false;
                    break;
                }
                for i in 0..n {
                    x[i] += r[i];
                }
                steps += 1;
            }
        }
        if best_berr.is_finite() {
            b.copy_from_slice(&best);
        } else {
            ok = false;
        }
        self.work_x = x;
        self.work_r = r;
        self.work_best = best;
        self.bump(|s| s.refine_steps += steps);
        if ok {
            Some(best_berr)
        } else {
            None
        }
    }
}

impl SparseSymLinearSolverInterface for FaerLdlt {
    fn initialize_structure(
        &mut self,
        dim: Index,
        nonzeros: Index,
        ia: &[Index],
        ja: &[Index],
    ) -> ESymSolverStatus {
        self.symbolic = None;
        self.mem = None;
        self.have_factor = false;
        self.n_neg_known = None;
        self.structure_ok = false;
        if dim < 0 || nonzeros < 0 {
            return self.fail_structure();
        }
        let n = dim as usize;
        let nnz = nonzeros as usize;
        if ia.len() < n + 1 || ja.len() < nnz || ia[0] != 0 || ia[n] as usize != nnz {
            return self.fail_structure();
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::with_capacity(nnz);
        let mut diag_pos = vec![NONE; n];
        let mut last_coupled = None::<usize>;
        col_ptr.push(0usize);
        for j in 0..n {
            let (s, e) = (ia[j], ia[j + 1]);
            if s < 0 || e < s || e as usize > nnz {
                return self.fail_structure();
            }
            let mut prev: Option<usize> = None;
            for (p, &i) in ja.iter().enumerate().take(e as usize).skip(s as usize) {
                if i < j as Index || i as usize >= n {
                    return self.fail_structure();
                }
                let i = i as usize;
                if let Some(q) = prev {
                    if i <= q {
                        return self.fail_structure();
                    }
                }
                prev = Some(i);
                if i == j {
                    diag_pos[j] = p;
                } else {
                    last_coupled = Some(j);
                }
                row_idx.push(i);
            }
            col_ptr.push(e as usize);
        }
        self.n_neg_structural = match last_coupled {
            Some(j) => n - (j + 1),
            None => 0,
        };
        self.dim = n;
        self.col_ptr = col_ptr;
        self.row_idx = row_idx;
        self.diag_pos = diag_pos;
        self.values = vec![0.0; nnz];
        self.signs = vec![1; n];
        self.k_row_abs = vec![0.0; n];
        self.rec = vec![0.0; n];
        self.absrec = vec![0.0; n];
        self.piv = vec![0.0; n];
        self.work_x = vec![0.0; n];
        self.work_r = vec![0.0; n];
        self.work_best = vec![0.0; n];
        self.work_perm = vec![0.0; n];
        self.work_gather = vec![0.0; n];
        self.fallback =
            (self.opts.refused == RefusedMatrix::Feral).then(|| fallback::Fallback::new(n, ia, ja));
        self.zero_diagonal.clear();
        self.structure_ok = true;
        if n == 0 {
            return ESymSolverStatus::Success;
        }
        self.build_symbolic()
    }

    fn values_array_mut(&mut self) -> &mut [Number] {
        &mut self.values
    }

    fn multi_solve(
        &mut self,
        new_matrix: bool,
        _ia: &[Index],
        _ja: &[Index],
        nrhs: Index,
        rhs_vals: &mut [Number],
        check_neg_evals: bool,
        number_of_neg_evals: Index,
    ) -> ESymSolverStatus {
        let n = self.dim;
        if !self.structure_ok {
            self.bump(|s| s.fatal += 1);
            return ESymSolverStatus::FatalError;
        }
        if n == 0 {
            self.neg_evals = 0;
            return ESymSolverStatus::Success;
        }
        if self.symbolic.is_none() {
            self.bump(|s| s.fatal += 1);
            return ESymSolverStatus::FatalError;
        }
        let nrhs = nrhs.max(0) as usize;
        if rhs_vals.len() < n * nrhs {
            self.bump(|s| s.fatal += 1);
            return ESymSolverStatus::FatalError;
        }
        if new_matrix {
            if let Some(f) = self.fallback.as_mut() {
                f.release();
            }
            let first_trial = check_neg_evals && self.is_new_system();
            if first_trial
                && self.trials.last_wrong
                && self.trials.skipped < self.opts.skip_unperturbed_trials
            {
                self.trials.skipped += 1;
                self.have_factor = false;
                self.neg_evals = number_of_neg_evals.max(0) as usize + 1;
                self.bump(|s| s.skipped_trials += 1);
                return ESymSolverStatus::WrongInertia;
            }
            let mut st = self.factor(check_neg_evals, number_of_neg_evals);
            if st == ESymSolverStatus::Singular && self.reorder_for_zero_diagonal() {
                st = self.factor(check_neg_evals, number_of_neg_evals);
            }
            let on_feral = st == ESymSolverStatus::Singular && self.fallback.is_some();
            if on_feral {
                st = self.on_feral(nrhs, rhs_vals, check_neg_evals, number_of_neg_evals);
            }
            // the trial's verdict is the one reported, whoever factored it
            if first_trial {
                self.trials.skipped = 0;
                self.trials.last_wrong = st == ESymSolverStatus::WrongInertia;
            }
            if on_feral || st != ESymSolverStatus::Success {
                return st;
            }
        } else if let Some(f) = self.fallback.as_mut().filter(|f| f.active()) {
            let t0 = Instant::now();
            let st = f.solve(nrhs as Index, &mut rhs_vals[..n * nrhs]);
            let el = t0.elapsed().as_secs_f64();
            self.bump(|s| {
                s.solves += nrhs;
                s.solve_secs += el;
            });
            return st;
        } else if !self.have_factor {
            self.bump(|s| s.fatal += 1);
            return ESymSolverStatus::FatalError;
        }
        if self.fallback.is_some() {
            self.work_rhs.clear();
            self.work_rhs.extend_from_slice(&rhs_vals[..n * nrhs]);
        }
        let t0 = Instant::now();
        let mut worst = 0.0f64;
        let mut failed = false;
        for c in 0..nrhs {
            match self.solve_column(&mut rhs_vals[c * n..(c + 1) * n]) {
                Some(b) => worst = worst.max(b),
                None => failed = true,
            }
        }
        let el = t0.elapsed().as_secs_f64();
        self.bump(|s| {
            s.solves += nrhs;
            s.solve_secs += el;
        });
        if failed || (new_matrix && worst > self.opts.accept_tol) {
            if self.opts.verbose {
                eprintln!("[faerkkt] solve rejected: berr={worst:e} failed={failed}");
            }
            self.have_factor = false;
            self.bump(|s| s.singular += 1);
            if self.fallback.is_some() {
                rhs_vals[..n * nrhs].copy_from_slice(&self.work_rhs);
                // a later solve's failure: the inertia was already accepted for this matrix
                let check = new_matrix && check_neg_evals;
                return self.on_feral(nrhs, rhs_vals, check, number_of_neg_evals);
            }
            return ESymSolverStatus::Singular;
        }
        self.bump(|s| s.max_berr_accepted = s.max_berr_accepted.max(worst));
        ESymSolverStatus::Success
    }

    fn number_of_neg_evals(&self) -> Index {
        self.neg_evals as Index
    }

    fn increase_quality(&mut self) -> bool {
        false
    }

    fn provides_inertia(&self) -> bool {
        true
    }

    fn multi_solve_matches_single_solve(&self, _nrhs: usize) -> bool {
        true
    }

    fn matrix_format(&self) -> EMatrixFormat {
        EMatrixFormat::CsrFormat0Offset
    }

    fn as_any(&self) -> Option<&dyn std::any::Any> {
        Some(self)
    }
}
