//! One major iteration of the SQP method: QP subproblem, infeasibility and convergence tests,
//! penalty update, line search with second-order correction, BFGS update.

use super::line_search::{self, Outcome, Search};
use super::problem::{Counter, RowKind, Values};
use super::{qp, qp_dense, QpSolver, SqpSettings, State};
use crate::nlp::Nlp;
use crate::optimize::{IterationRecord, Point, Status, StepOutcome};

/// Largest variable count for which `auto` uses the dense QP solver.
const DENSE_QP_LIMIT: usize = 200;
/// Elastic-mode penalty, relative to `max(1, ‖∇f̃‖∞)`.
const ELASTIC_PENALTY: f64 = 1e4;
/// A step length under which the accepted step counts as heavily cut.
const SHORT_STEP: f64 = 0.02;
/// Relative reduction of the linearized violation under which an elastic step is "no progress".
const NO_PROGRESS: f64 = 1e-6;

/// What one attempt at an iteration concluded (an attempt may be retried after a BFGS reset).
enum Attempt {
    Done(StepOutcome),
    Retry(String),
}

/// Feasible points first, then lower objective; among infeasible points, lower violation.
fn is_better(a: &Point, b: &Point, tolerance: f64) -> bool {
    match (a.max_violation <= tolerance, b.max_violation <= tolerance) {
        (true, false) => true,
        (false, true) => false,
        (true, true) => a.objective < b.objective,
        (false, false) => {
            a.max_violation < b.max_violation
                || (a.max_violation == b.max_violation && a.objective < b.objective)
        }
    }
}

fn inf_norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

impl State {
    pub(super) fn record(&self, optimality: f64, step_norm: f64, alpha: f64) -> IterationRecord {
        IterationRecord {
            iteration: self.iteration,
            objective: self.current.f,
            max_violation: self.current.max_violation,
            optimality,
            step_norm,
            alpha,
        }
    }

    /// Solves the QP at the current point: the plain form first, the elastic form if it fails.
    fn subproblem(&self) -> Result<qp::Step, String> {
        self.solve_qp(&self.current.c, true)
    }

    /// Second-order correction for the step `d` whose trial point gave `trial`: the QP with row
    /// values `c(x + d) − A d`, plain form only.
    fn correction(&self, d: &[f64], trial: &Values) -> Option<Vec<f64>> {
        let n = self.problem.n;
        let values: Vec<f64> = trial
            .c
            .iter()
            .enumerate()
            .map(|(r, &c)| c - dot(&self.derivatives.rows[r * n..(r + 1) * n], d))
            .collect();
        self.solve_qp(&values, false).ok().map(|step| step.d)
    }

    /// Solves the QP at the current point with the given row values.
    fn solve_qp(&self, values: &[f64], elastic: bool) -> Result<qp::Step, String> {
        let xs = &self.current.xs;
        let lower: Vec<f64> = self
            .problem
            .lower
            .iter()
            .zip(xs)
            .map(|(l, x)| l - x)
            .collect();
        let upper: Vec<f64> = self
            .problem
            .upper
            .iter()
            .zip(xs)
            .map(|(u, x)| u - x)
            .collect();
        let equality: Vec<bool> = self
            .problem
            .rows
            .iter()
            .map(|r| r.kind == RowKind::Equality)
            .collect();
        let data = qp::Subproblem {
            hessian: self.bfgs.matrix(),
            gradient: &self.derivatives.grad,
            rows: &self.derivatives.rows,
            values,
            equality: &equality,
            lower: &lower,
            upper: &upper,
        };
        let dense = match self.qp_solver {
            QpSolver::Auto => self.problem.n <= DENSE_QP_LIMIT,
            QpSolver::Dense => true,
            QpSolver::Clarabel => false,
        };
        if dense {
            if let Ok(step) = qp_dense::solve(&data) {
                return Ok(step);
            }
        }
        let plain = match qp::solve(&data, None) {
            Ok(step) => return Ok(step),
            Err(e) => e,
        };
        if self.problem.rows.is_empty() || !elastic {
            return Err(plain);
        }
        let rho = ELASTIC_PENALTY * inf_norm(&self.derivatives.grad).max(1.0);
        qp::solve(&data, Some(rho)).map_err(|e| format!("{plain}; elastic form: {e}"))
    }

    /// ℓ1 violation of the linearized rows after the step d.
    fn linearized_violation(&self, d: &[f64]) -> f64 {
        let n = self.problem.n;
        let c: Vec<f64> = self
            .current
            .c
            .iter()
            .enumerate()
            .map(|(r, &c)| c + dot(&self.derivatives.rows[r * n..(r + 1) * n], d))
            .collect();
        self.problem.l1_violation(&c)
    }

    pub(super) fn step(
        &mut self,
        settings: &SqpSettings,
        nlp: &mut dyn Nlp,
        counter: &mut Counter,
    ) -> StepOutcome {
        self.iteration += 1;
        loop {
            match self.attempt(settings, nlp, counter) {
                Attempt::Done(outcome) => return outcome,
                // A curvature model gone bad is the usual culprit: start it over once.
                Attempt::Retry(_) if !self.bfgs.is_fresh() => self.bfgs.reset(),
                Attempt::Retry(why) => {
                    let optimality = self.problem.stationarity(
                        &self.current.xs,
                        &self.derivatives,
                        &self.lambda,
                    );
                    let record = self.record(optimality, 0.0, 0.0);
                    return StepOutcome::Finished(Status::Failed, record, why);
                }
            }
        }
    }

    fn attempt(
        &mut self,
        settings: &SqpSettings,
        nlp: &mut dyn Nlp,
        counter: &mut Counter,
    ) -> Attempt {
        if self.problem.n == 0 {
            let record = self.record(0.0, 0.0, 0.0);
            let outcome = if self.current.max_violation <= settings.constraint_tolerance {
                StepOutcome::Finished(Status::Converged, record, "no variables to vary".into())
            } else {
                let why = "no variables to vary and the constraints are violated".into();
                StepOutcome::Finished(Status::Infeasible, record, why)
            };
            return Attempt::Done(outcome);
        }
        let qp = match self.subproblem() {
            Ok(qp) => qp,
            Err(why) => return Attempt::Retry(format!("the QP subproblem failed: {why}")),
        };
        let d = &qp.d;
        let lambda = self.problem.constraint_multipliers(&qp.lambda);
        let ctol = settings.constraint_tolerance;
        let feasible = self.current.max_violation <= ctol;
        let violation = self.current.violation;
        let linearized = self.linearized_violation(d);
        let stationarity = self
            .problem
            .stationarity(&self.current.xs, &self.derivatives, &lambda);
        if qp.elastic && !feasible && violation - linearized <= NO_PROGRESS * violation {
            self.lambda = lambda;
            let record = self.record(stationarity, 0.0, 0.0);
            let why = format!(
                "the linearized constraints are inconsistent and the violation ({:.3e}) cannot be \
                 reduced further",
                self.current.max_violation
            );
            return Attempt::Done(StepOutcome::Finished(Status::Infeasible, record, why));
        }
        let largest = inf_norm(&qp.lambda);
        if largest.is_finite() {
            // Multipliers computed with an uncalibrated identity scale with it, so a penalty
            // built from them is provisional: it is re-based once B has seen curvature, and is
            // non-decreasing from then on.
            if self.mu_provisional && !self.bfgs.is_fresh() {
                self.mu = 1.1 * largest;
            } else {
                self.mu = self.mu.max(1.1 * largest);
            }
            self.mu_provisional = self.bfgs.is_fresh();
        }
        let scale = self.current.fs.abs().max(1.0);
        if feasible && stationarity <= settings.tolerance * scale {
            self.lambda = lambda;
            let record = self.record(stationarity, 0.0, 0.0);
            let why = format!(
                "KKT conditions satisfied: optimality {stationarity:.3e}, max violation {:.3e}",
                self.current.max_violation
            );
            return Attempt::Done(StepOutcome::Finished(Status::Converged, record, why));
        }

        let mut slope = dot(&self.derivatives.grad, d) + self.mu * (linearized - violation);
        if slope.is_nan() || slope >= 0.0 {
            slope = -0.5 * self.bfgs.quadratic(d);
        }
        let correct = |trial: &Values| self.correction(d, trial);
        let search = Search {
            start: &self.current,
            direction: d,
            mu: self.mu,
            slope,
            armijo: settings.armijo,
            max_backtracks: settings.max_line_search,
            correction: Some(&correct),
        };
        let accepted = match line_search::search(&self.problem, nlp, counter, &search) {
            Outcome::Accepted(a) => a,
            Outcome::Failed { trials, error } => {
                let why = match error {
                    Some(e) => format!(
                        "the line search failed after {trials} trials; the model could not be \
                         evaluated: {e}"
                    ),
                    None if qp.elastic && !feasible => {
                        if self.bfgs.is_fresh() {
                            self.lambda = lambda;
                            let record = self.record(stationarity, 0.0, 0.0);
                            let why = format!(
                                "the constraints cannot be satisfied: the violation \
                                 ({:.3e}) cannot be reduced",
                                self.current.max_violation
                            );
                            return Attempt::Done(StepOutcome::Finished(
                                Status::Infeasible,
                                record,
                                why,
                            ));
                        }
                        format!("the line search failed after {trials} trials")
                    }
                    None => format!(
                        "the line search failed to decrease the merit function after {trials} \
                         trials"
                    ),
                };
                return Attempt::Retry(why);
            }
        };

        let s: Vec<f64> = accepted
            .values
            .xs
            .iter()
            .zip(&self.current.xs)
            .map(|(a, b)| a - b)
            .collect();
        let old = self.problem.lagrangian_gradient(&self.derivatives, &lambda);
        let new = self
            .problem
            .lagrangian_gradient(&accepted.derivatives, &lambda);
        let y: Vec<f64> = new.iter().zip(&old).map(|(a, b)| a - b).collect();
        // A run of heavily cut steps means the curvature model sends the QP far past where the
        // functions agree with it: the iterates then crawl along curved constraints at a
        // thousandth of a step. Start the model over rather than crawl.
        if accepted.alpha < SHORT_STEP {
            self.short_steps += 1;
        } else {
            self.short_steps = 0;
        }
        if settings.bfgs_restart > 0 && self.short_steps >= settings.bfgs_restart {
            self.bfgs.reset();
            self.short_steps = 0;
        } else {
            self.bfgs.update(&s, &y);
        }
        let change = accepted.values.fs - self.current.fs;
        let alpha = accepted.alpha;
        let optimality =
            self.problem
                .stationarity(&accepted.values.xs, &accepted.derivatives, &lambda);
        self.current = accepted.values;
        self.derivatives = accepted.derivatives;
        self.lambda = lambda;
        let point = self.problem.point(&self.current);
        if is_better(&point, &self.best, ctol) {
            self.best = point;
        }
        let record = self.record(optimality, dot(&s, &s).sqrt(), alpha);

        let scale = self.current.fs.abs().max(1.0);
        let tol = settings.tolerance;
        if self.current.max_violation <= ctol {
            if optimality <= tol * scale {
                let why = format!(
                    "KKT conditions satisfied: optimality {optimality:.3e}, max violation {:.3e}",
                    self.current.max_violation
                );
                return Attempt::Done(StepOutcome::Finished(Status::Converged, record, why));
            }
            if inf_norm(d) <= tol && change.abs() <= tol * scale {
                let why = format!(
                    "step {:.3e} and objective change {:.3e} below tolerance, max violation {:.3e}",
                    inf_norm(d),
                    change.abs(),
                    self.current.max_violation
                );
                return Attempt::Done(StepOutcome::Finished(Status::Converged, record, why));
            }
        }
        let acceptable = self.current.max_violation <= ctol
            && optimality <= settings.acceptable_tolerance * scale;
        self.acceptable = if acceptable { self.acceptable + 1 } else { 0 };
        if settings.acceptable_iterations > 0 && self.acceptable >= settings.acceptable_iterations {
            let why = format!(
                "converged to the acceptable level: optimality within {:.1e} (relative) and \
                 feasible for {} iterations in a row, {optimality:.3e} at the last, max \
                 violation {:.3e}",
                settings.acceptable_tolerance, self.acceptable, self.current.max_violation
            );
            return Attempt::Done(StepOutcome::Finished(Status::Converged, record, why));
        }
        Attempt::Done(StepOutcome::Continue(record))
    }
}
