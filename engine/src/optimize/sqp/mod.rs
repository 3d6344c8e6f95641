//! SLSQP-class sequential quadratic programming for small dense problems.
//!
//! Each major iteration (`iteration`) solves the QP subproblem `min ½dᵀBd + ∇f̃ᵀd` subject to
//! the linearized constraints and the variable bounds (`qp`, by Clarabel; an elastic ℓ1 form
//! takes over when the linearization is inconsistent), then backtracks along `d` on the ℓ1 exact
//! penalty with one second-order correction against the Maratos effect (`line_search`), and
//! updates a damped BFGS approximation of the Lagrangian's Hessian (`bfgs`). Everything runs on
//! the scaled problem (`problem`, `kkt`); everything reported is unscaled. Iterates never leave
//! the variable bounds.
//!
//! The penalty μ of the merit function is kept at least 1.1 × the largest QP multiplier and is
//! non-decreasing, with one exception: multipliers computed while B is still the uncalibrated
//! identity scale with it, so a μ set from them is provisional and re-based at the next
//! iteration, once B has seen the problem's curvature (see `iteration`).

mod bfgs;
mod iteration;
mod kkt;
mod line_search;
mod problem;
mod qp;
mod qp_dense;
mod settings;
#[cfg(test)]
pub(crate) mod test_problems;
#[cfg(test)]
mod tests;

pub use settings::{QpSolver, SqpSettings};

use super::{IterationRecord, Optimizer, OptimizerError, Point, Status, StepOutcome};
use crate::nlp::Nlp;
use bfgs::Bfgs;
use problem::{Counter, Derivatives, Scaled, Values};

/// The SQP optimizer (`sqp` in the YAML).
pub struct Sqp {
    settings: SqpSettings,
    state: Option<State>,
    counter: Counter,
}

/// Everything that lives between iterations.
struct State {
    /// Which QP solver the subproblems use.
    qp_solver: QpSolver,
    problem: Scaled,
    current: Values,
    derivatives: Derivatives,
    bfgs: Bfgs,
    /// ℓ1 penalty parameter, non-decreasing once B is calibrated.
    mu: f64,
    /// Whether μ was last set from multipliers of an uncalibrated (identity) B.
    mu_provisional: bool,
    /// Scaled multipliers per constraint.
    lambda: Vec<f64>,
    best: Point,
    iteration: usize,
    /// Consecutive iterations whose accepted step was cut to a small fraction of the QP's.
    short_steps: usize,
    /// Consecutive iterations ending feasible within the acceptable optimality.
    acceptable: usize,
}

impl Sqp {
    /// An optimizer with these settings (validated when it starts).
    pub fn new(settings: SqpSettings) -> Sqp {
        Sqp {
            settings,
            state: None,
            counter: Counter::default(),
        }
    }

    /// The settings it runs with.
    pub fn settings(&self) -> &SqpSettings {
        &self.settings
    }
}

impl Default for Sqp {
    fn default() -> Self {
        Sqp::new(SqpSettings::default())
    }
}

impl Optimizer for Sqp {
    fn name(&self) -> &'static str {
        "sqp"
    }

    fn max_iterations(&self) -> usize {
        self.settings.max_iterations
    }

    fn start(&mut self, nlp: &mut dyn Nlp) -> Result<IterationRecord, OptimizerError> {
        self.state = None;
        self.counter = Counter::default();
        self.settings
            .validate()
            .map_err(|e| OptimizerError::Unsupported(format!("invalid sqp settings: {e}")))?;
        let problem = Scaled::new(nlp).map_err(OptimizerError::Unsupported)?;
        let x0 = nlp.initial_point();
        if x0.len() != problem.n {
            return Err(OptimizerError::Unsupported(format!(
                "the initial point has length {}, expected {}",
                x0.len(),
                problem.n
            )));
        }
        let mut xs = problem.scale_x(&x0);
        problem.project(&mut xs);
        if xs.iter().any(|v| !v.is_finite()) {
            return Err(OptimizerError::Unsupported(format!(
                "the initial point {x0:?} is not finite"
            )));
        }
        let current = problem.evaluate(nlp, &xs, &mut self.counter)?;
        let derivatives = problem.derivatives(nlp, &current.x, &mut self.counter)?;
        let lambda = vec![0.0; problem.m];
        let optimality = problem.stationarity(&current.xs, &derivatives, &lambda);
        let state = State {
            qp_solver: self.settings.qp_solver,
            best: problem.point(&current),
            bfgs: Bfgs::new(problem.n, self.settings.bfgs_damping),
            mu: 0.0,
            mu_provisional: false,
            lambda,
            iteration: 0,
            short_steps: 0,
            acceptable: 0,
            current,
            derivatives,
            problem,
        };
        let record = state.record(optimality, 0.0, 0.0);
        self.state = Some(state);
        Ok(record)
    }

    fn step(&mut self, nlp: &mut dyn Nlp) -> StepOutcome {
        let Sqp {
            settings,
            state,
            counter,
        } = self;
        match state {
            Some(state) => state.step(settings, nlp, counter),
            None => StepOutcome::Finished(
                Status::Failed,
                IterationRecord {
                    iteration: 0,
                    objective: f64::NAN,
                    max_violation: f64::NAN,
                    optimality: f64::NAN,
                    step_norm: 0.0,
                    alpha: 0.0,
                },
                "sqp: step() was called before a successful start()".into(),
            ),
        }
    }

    fn best_point(&self) -> Point {
        match &self.state {
            Some(state) => state.best.clone(),
            None => Point {
                x: Vec::new(),
                objective: f64::NAN,
                constraints: Vec::new(),
                max_violation: f64::NAN,
            },
        }
    }

    fn multipliers(&self) -> Vec<f64> {
        match &self.state {
            Some(state) => state.problem.unscale_multipliers(&state.lambda),
            None => Vec::new(),
        }
    }

    fn evaluation_counts(&self) -> (usize, usize) {
        (self.counter.functions, self.counter.gradients)
    }
}
