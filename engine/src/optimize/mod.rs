//! Optimizers behind the [`Nlp`](crate::nlp::Nlp) interface.
//!
//! An optimizer is a *step* ([`Optimizer::start`], then [`Optimizer::step`] once per major
//! iteration), in the manner of argmin's `Solver::next_iter`. The loop, the iteration limit, the
//! observers and the history live in one place, [`run`].

mod executor;
mod ipm;
mod settings_check;
mod sqp;

pub use executor::{run, IterationTable, Observer, SilentObserver};
pub use ipm::{HessianMode, Ipm, IpmSettings, RefusedMatrix};
pub use sqp::{QpSolver, Sqp, SqpSettings};

use serde::Serialize;

/// How an optimization ended. Non-convergence is a status, not an error.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum Status {
    /// First-order optimality and feasibility reached within tolerance.
    Converged,
    /// The iteration limit was reached first.
    MaxIterations,
    /// The constraints could not be satisfied (the linearization stayed infeasible).
    Infeasible,
    /// The optimizer could not make progress (failed evaluations, line search breakdown).
    Failed,
}

impl Status {
    /// The status as the report spells it.
    pub fn as_str(&self) -> &'static str {
        match self {
            Status::Converged => "converged",
            Status::MaxIterations => "max_iterations",
            Status::Infeasible => "infeasible",
            Status::Failed => "failed",
        }
    }
}

/// One row of the iteration history.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct IterationRecord {
    /// Major iteration number (0 is the starting point).
    pub iteration: usize,
    /// Objective value (unscaled).
    pub objective: f64,
    /// Largest constraint or bound violation (unscaled).
    pub max_violation: f64,
    /// First-order optimality measure (scaled problem), if known.
    pub optimality: f64,
    /// Length of the step taken to reach this point (scaled variables).
    pub step_norm: f64,
    /// Line-search step length.
    pub alpha: f64,
}

/// What one major iteration concluded.
#[derive(Clone, Debug, PartialEq)]
pub enum StepOutcome {
    /// The iteration moved to a new point; keep going.
    Continue(IterationRecord),
    /// The optimizer stopped with this status after this iteration.
    Finished(Status, IterationRecord, String),
    /// The optimizer ran to its end within this step (an interior-point solve that is not
    /// steppable from outside), having reported each iteration through the step's observer.
    Concluded {
        /// How it ended.
        status: Status,
        /// Why, in words.
        message: String,
        /// Major iterations taken.
        iterations: usize,
    },
}

/// A point of the problem with its values.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Point {
    /// Variables (unscaled).
    pub x: Vec<f64>,
    /// Objective (unscaled).
    pub objective: f64,
    /// Constraints (unscaled).
    pub constraints: Vec<f64>,
    /// Largest constraint or bound violation.
    pub max_violation: f64,
}

/// The optimizer's answer.
#[derive(Clone, Debug, Serialize)]
pub struct OptimizationResult {
    /// How it ended.
    pub status: Status,
    /// A human-readable reason.
    pub message: String,
    /// The final point (the best found if the run failed).
    pub point: Point,
    /// Lagrange multipliers of the constraints at the final point (sign: ∇f + Jᵀλ = 0 on active).
    pub multipliers: Vec<f64>,
    /// Multipliers of the variables' lower and upper bounds, from optimizers that keep them
    /// (`ipm`), for warm-starting a related solve.
    pub bound_multipliers: Option<(Vec<f64>, Vec<f64>)>,
    /// Major iterations taken.
    pub iterations: usize,
    /// Every iteration, starting point first.
    pub history: Vec<IterationRecord>,
    /// Objective evaluations requested.
    pub function_evaluations: usize,
    /// Gradient/Jacobian evaluations requested.
    pub gradient_evaluations: usize,
    /// The KKT linear solver's work, from optimizers that factor sparse systems (`ipm`).
    pub linear_solver: Option<LinearSolverCounts>,
}

/// The work of an optimizer's sparse KKT solver over one run, for the timing breakdown beside
/// the model's (IPOPT's `print_timing_statistics` in spirit).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct LinearSolverCounts {
    /// Which solver did the work (`faer`).
    pub solver: &'static str,
    /// Symbolic analyses (ordering and elimination tree).
    pub analyses: usize,
    /// Their wall time, s.
    pub analysis_time_s: f64,
    /// Numeric factorizations, the inertia corrections' repeats included.
    pub factorizations: usize,
    /// Wall time of the numeric factorizations, s.
    pub factor_time_s: f64,
    /// Solves with the factors (each right-hand side and refinement step).
    pub solves: usize,
    /// Wall time of the solves, s.
    pub solve_time_s: f64,
    /// Iterative-refinement steps inside the solves (each one more solve with the factors and a
    /// product with the matrix), summed over the right-hand sides.
    pub refinement_steps: usize,
    /// Factorizations whose inertia was not the one asked for, so the optimizer perturbed the
    /// matrix and factored again.
    pub wrong_inertia: usize,
    /// Unperturbed trials taken as wrong without factoring them (`skip_unperturbed_trials`).
    pub skipped_trials: usize,
    /// Matrices the LBLᵀ refused (a pivot too small to take inside its supernode, or a solve
    /// whose backward error stayed too large).
    pub refused: usize,
    /// Of those, the ones factored by FERAL in its place (counted in `factorizations`).
    pub feral_factorizations: usize,
    /// Order of the last system factored.
    pub dimension: usize,
    /// Nonzeros of its factor L.
    pub factor_nonzeros: usize,
    /// Threads its factorizations ran on: 2 when its elimination tree was split between two.
    pub factor_threads: usize,
}

/// Error that stops an optimizer before it can take its first step.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OptimizerError {
    /// The starting point could not be evaluated.
    #[error("the starting point could not be evaluated: {0}")]
    StartFailed(#[from] crate::error::EvalError),
    /// The problem is not one this optimizer handles.
    #[error("{0}")]
    Unsupported(String),
}

/// An optimization algorithm as a step; the loop belongs to [`run`].
pub trait Optimizer {
    /// The optimizer's name as the YAML spells it.
    fn name(&self) -> &'static str;
    /// Iteration limit from its settings.
    fn max_iterations(&self) -> usize;
    /// Evaluates the starting point and prepares the state; returns iteration 0's record.
    fn start(&mut self, nlp: &mut dyn crate::nlp::Nlp) -> Result<IterationRecord, OptimizerError>;
    /// Takes one major iteration.
    fn step(&mut self, nlp: &mut dyn crate::nlp::Nlp) -> StepOutcome;
    /// Takes a step, reporting any iterations it makes inside to `observe` (for optimizers whose
    /// step runs many iterations). The default is [`Optimizer::step`].
    fn step_observed(
        &mut self,
        nlp: &mut dyn crate::nlp::Nlp,
        _observe: &mut dyn FnMut(IterationRecord),
    ) -> StepOutcome {
        self.step(nlp)
    }
    /// The best point found so far (feasible points first, then lowest objective).
    fn best_point(&self) -> Point;
    /// The current multiplier estimates of the constraints.
    fn multipliers(&self) -> Vec<f64>;
    /// Lower- and upper-bound multipliers at the final point, if the method has them.
    fn bound_multipliers(&self) -> Option<(Vec<f64>, Vec<f64>)> {
        None
    }
    /// (function evaluations, gradient evaluations) so far.
    fn evaluation_counts(&self) -> (usize, usize);
    /// The KKT linear solver's work so far, from methods that factor sparse systems.
    fn linear_solver(&self) -> Option<LinearSolverCounts> {
        None
    }
}
