//! Optimizer `ipm`: a sparse primal-dual interior-point method for large NLPs, by pounce-rs, a
//! pure-Rust port of IPOPT (its filter line search, barrier updates, restoration phase and sparse
//! symmetric indefinite KKT factorization), behind the engine's [`Optimizer`] trait.
//!
//! The algorithm is not written here, by design: pounce reproduces IPOPT's iteration counts on
//! the HS and collocation problems measured for this project (see ../shared/peers/nlp/figures.md).
//! This module poses the engine's [`Nlp`] as pounce's TNLP (bounds, sparse Jacobian, sparse
//! Hessian of the Lagrangian or limited-memory BFGS, user scaling, warm-start multipliers),
//! streams each iteration to the engine's observer, and maps IPOPT's return codes onto the
//! engine's [`Status`].
//!
//! # Figures
//!
//! On the SRHALE reference horizon (`problems/bench/srhale_horizon_reference.yaml`, 1,882
//! variables, the formulation CasADi's script solves), measured on this project's 2-core
//! machine:
//!
//! - With pounce's own defaults and FERAL, its pure-Rust sparse LDLᵀ, it took 83 iterations
//!   and 1.04–1.14 s, against CasADi + IPOPT (MUMPS) at 74 iterations and 0.45 s.
//! - The levers were those the issue named: the KKT solve and the derivatives, not the
//!   algorithm. The faer backend (`faer_kkt`: a KKT-aware ordering, a supernodal LBLᵀ written
//!   as loops, independent subtrees on two threads), `expr` Hessians in one vector pass kept
//!   from the Jacobian's pass, and the CasADi script's own constraint form.
//! - On 2026-12-15: 72 iterations, 0.22 s median, against CasADi's 0.46 s in interleaved runs
//!   (0.48×). Of a 0.22 s solve, the 113 factorizations take 0.057 s, the 144 solves 0.026 s,
//!   the derivatives 0.043 s and the model 0.008 s; the rest, about 0.09 s, is pounce's own
//!   work on its vectors.

mod bridge;
mod faer_kkt;
mod options;
mod settings;

pub use settings::{HessianMode, IpmSettings, LinearSolver, RefusedMatrix};

use super::{
    IterationRecord, LinearSolverCounts, Optimizer, OptimizerError, Point, Status, StepOutcome,
};
use crate::nlp::{Duals, Nlp};
use bridge::Bridge;
use pounce_rs::{ApplicationReturnStatus, IpoptApplication, TNLP};
use std::cell::RefCell;
use std::rc::Rc;

/// The interior-point optimizer.
#[derive(Debug, Default)]
pub struct Ipm {
    settings: IpmSettings,
    point: Option<Point>,
    multipliers: Vec<f64>,
    duals: Option<Duals>,
    counts: (usize, usize),
    /// The faer backends' work, summed over every backend pounce built (its restoration phase
    /// builds its own).
    kkt: Rc<RefCell<faer_kkt::FaerLdltStats>>,
}

impl Ipm {
    /// An optimizer with these settings (validated when it starts).
    pub fn new(settings: IpmSettings) -> Self {
        Self {
            settings,
            ..Default::default()
        }
    }

    /// The multipliers of the last solve (constraint and bound), for warm-starting the next.
    pub fn duals(&self) -> Option<&Duals> {
        self.duals.as_ref()
    }

    fn configure(
        &self,
        app: &mut IpoptApplication,
        exact: bool,
        scaled: bool,
    ) -> Result<(), String> {
        let s = &self.settings;
        let o = app.options_mut();
        let fail = |tag: &str, e: &dyn std::fmt::Debug| format!("ipm option `{tag}`: {e:?}");
        let num =
            |o: &mut pounce_rs::pounce_common::options_list::OptionsList, tag: &str, v: f64| {
                o.set_numeric_value(tag, v, true, false)
                    .map(|_| ())
                    .map_err(|e| fail(tag, &e))
            };
        num(o, "tol", s.tolerance)?;
        num(o, "constr_viol_tol", s.constraint_tolerance)?;
        o.set_integer_value(
            "max_iter",
            s.max_iterations.min(i32::MAX as usize) as i32,
            true,
            false,
        )
        .map_err(|e| fail("max_iter", &e))?;
        o.set_integer_value("print_level", s.print_level, true, false)
            .map_err(|e| fail("print_level", &e))?;
        o.set_string_value("mu_strategy", &s.mu_strategy, true, false)
            .map_err(|e| fail("mu_strategy", &e))?;
        if !exact {
            o.set_string_value("hessian_approximation", "limited-memory", true, false)
                .map_err(|e| fail("hessian_approximation", &e))?;
        } else {
            // IPOPT refines the unreduced Newton system and never the backend's condensed one;
            // pounce's outer refinement does the same, so FERAL's inner loop only repeats it
            // (a fifth of the SRHALE horizon's time). `options: {feral_refine: "yes"}` restores it.
            o.set_string_value("feral_refine", "no", true, false)
                .map_err(|e| fail("feral_refine", &e))?;
        }
        if s.warm_start {
            o.set_string_value("warm_start_init_point", "yes", true, false)
                .map_err(|e| fail("warm_start_init_point", &e))?;
        }
        if scaled {
            o.set_string_value("nlp_scaling_method", "user-scaling", true, false)
                .map_err(|e| fail("nlp_scaling_method", &e))?;
        }
        for (tag, v) in &s.options {
            let r = match options::typed(tag, v).map_err(|m| format!("ipm: {m}"))? {
                options::OptionValue::Text(text) => o.set_string_value(tag, &text, true, false),
                options::OptionValue::Integer(k) => o.set_integer_value(tag, k, true, false),
                options::OptionValue::Number(x) => o.set_numeric_value(tag, x, true, false),
            };
            r.map_err(|e| fail(tag, &e))?;
        }
        Ok(())
    }
}

fn violation(nlp: &dyn Nlp, x: &[f64], g: &[f64]) -> f64 {
    let (xl, xu) = nlp.variable_bounds();
    let (gl, gu) = nlp.constraint_bounds();
    let over = |v: f64, l: f64, u: f64| (l - v).max(v - u).max(0.0);
    let vx = x
        .iter()
        .zip(xl.iter().zip(&xu))
        .map(|(&v, (&l, &u))| over(v, l, u));
    let vg = g
        .iter()
        .zip(gl.iter().zip(&gu))
        .map(|(&v, (&l, &u))| over(v, l, u));
    vx.chain(vg).fold(0.0, f64::max)
}

fn status_of(code: ApplicationReturnStatus) -> Status {
    use ApplicationReturnStatus as A;
    match code {
        A::SolveSucceeded | A::SolvedToAcceptableLevel => Status::Converged,
        A::MaximumIterationsExceeded | A::MaximumCpuTimeExceeded | A::MaximumWallTimeExceeded => {
            Status::MaxIterations
        }
        A::InfeasibleProblemDetected => Status::Infeasible,
        _ => Status::Failed,
    }
}

impl Optimizer for Ipm {
    fn name(&self) -> &'static str {
        "ipm"
    }

    fn max_iterations(&self) -> usize {
        self.settings.max_iterations
    }

    fn start(&mut self, nlp: &mut dyn Nlp) -> Result<IterationRecord, OptimizerError> {
        self.settings
            .validate()
            .map_err(|e| OptimizerError::Unsupported(format!("invalid ipm settings: {e}")))?;
        if matches!(self.settings.hessian, HessianMode::Exact) && nlp.hessian_structure().is_none()
        {
            return Err(OptimizerError::Unsupported(
                "ipm: `hessian: exact` was asked for, but this problem has no exact Hessian".into(),
            ));
        }
        let x = nlp.initial_point();
        let objective = nlp.objective(&x)?;
        let mut g = vec![0.0; nlp.num_constraints()];
        nlp.constraints(&x, &mut g)?;
        self.counts = (1, 0);
        let max_violation = violation(nlp, &x, &g);
        self.multipliers = vec![0.0; g.len()];
        self.point = Some(Point {
            x,
            objective,
            constraints: g,
            max_violation,
        });
        Ok(IterationRecord {
            iteration: 0,
            objective,
            max_violation,
            optimality: f64::NAN,
            step_norm: 0.0,
            alpha: 0.0,
        })
    }

    fn step(&mut self, nlp: &mut dyn Nlp) -> StepOutcome {
        self.step_observed(nlp, &mut |_| {})
    }

    fn step_observed(
        &mut self,
        nlp: &mut dyn Nlp,
        observe: &mut dyn FnMut(IterationRecord),
    ) -> StepOutcome {
        let solver = self.settings.linear_solver;
        let refused = |s: &faer_kkt::FaerLdltStats| s.singular + s.fatal;
        let before = refused(&self.kkt.borrow());
        let (outcome, code) = self.solve_with(nlp, observe, solver);
        // faer pivots within supernodes only; a solve that failed after faer refused a matrix
        // (singular or unusable) is re-run on FERAL, which also delays pivots across them. A
        // failure that faer took no part in (a restoration phase that found no feasible
        // point, an evaluation error) would only repeat on FERAL, so it is reported as it is.
        let implicated = refused(&self.kkt.borrow()) > before
            || matches!(code, Some(ApplicationReturnStatus::ErrorInStepComputation));
        match outcome {
            StepOutcome::Concluded {
                status: Status::Failed,
                message,
                iterations,
            } if solver == LinearSolver::Faer && implicated => {
                match self.solve_with(nlp, observe, LinearSolver::Feral).0 {
                    StepOutcome::Concluded {
                        status,
                        message: again,
                        iterations: more,
                    } => StepOutcome::Concluded {
                        status,
                        message: format!(
                            "{again} (re-solved with linear_solver feral after faer's solve ended: {message})"
                        ),
                        iterations: iterations + more,
                    },
                    other => other,
                }
            }
            other => other,
        }
    }

    fn best_point(&self) -> Point {
        self.point.clone().unwrap_or(Point {
            x: Vec::new(),
            objective: f64::NAN,
            constraints: Vec::new(),
            max_violation: f64::NAN,
        })
    }

    fn multipliers(&self) -> Vec<f64> {
        self.multipliers.clone()
    }

    fn bound_multipliers(&self) -> Option<(Vec<f64>, Vec<f64>)> {
        self.duals
            .as_ref()
            .map(|d| (d.z_lower.clone(), d.z_upper.clone()))
    }

    fn linear_solver(&self) -> Option<LinearSolverCounts> {
        let s = self.kkt.borrow();
        (s.factorizations > 0).then(|| LinearSolverCounts {
            solver: "faer",
            analyses: s.symbolic,
            analysis_time_s: s.symbolic_secs,
            factorizations: s.factorizations,
            factor_time_s: s.factor_secs,
            solves: s.solves,
            solve_time_s: s.solve_secs,
            refinement_steps: s.refine_steps,
            wrong_inertia: s.wrong_inertia,
            skipped_trials: s.skipped_trials,
            refused: s.singular,
            feral_factorizations: s.feral_factorizations,
            dimension: s.dim,
            factor_nonzeros: s.l_nnz,
            factor_threads: s.factor_threads,
        })
    }

    fn evaluation_counts(&self) -> (usize, usize) {
        self.counts
    }
}

impl Ipm {
    /// One whole interior-point solve on the KKT backend `solver`, with pounce's return code
    /// (none when the solver could not be set up).
    fn solve_with(
        &mut self,
        nlp: &mut dyn Nlp,
        observe: &mut dyn FnMut(IterationRecord),
        solver: LinearSolver,
    ) -> (StepOutcome, Option<ApplicationReturnStatus>) {
        let exact = match self.settings.hessian {
            HessianMode::LimitedMemory => false,
            _ => nlp.hessian_structure().is_some(),
        };
        // iteration 0 was reported by `start`
        let mut forward = |r: IterationRecord| {
            if r.iteration > 0 {
                observe(r)
            }
        };
        // SAFETY: `detach` is called below, before `nlp` and `forward` are used again or dropped.
        let bridge = unsafe { Bridge::attach(nlp, &mut forward, exact, self.settings.warm_start) };
        let scaled = bridge.scaled();
        let has_hessian = bridge.has_hessian();
        let shared = Rc::new(RefCell::new(bridge));
        let mut app = IpoptApplication::new();
        if solver == LinearSolver::Faer {
            let sink = Rc::clone(&self.kkt);
            let options = faer_kkt::FaerLdltOptions {
                skip_unperturbed_trials: self.settings.skip_unperturbed_trials,
                threads: self.settings.factor_threads,
                refused: self.settings.refused,
                ..Default::default()
            };
            app.set_linear_backend_factory(Box::new(move |_choice| {
                Box::new(faer_kkt::FaerLdlt::new(options.clone()).reporting_to(Rc::clone(&sink)))
            }));
        }
        let setup = app
            .initialize()
            .map_err(|e| format!("ipm: the solver did not initialize: {e:?}"))
            .and_then(|_| self.configure(&mut app, has_hessian, scaled));
        let code = match setup {
            Ok(()) => Some(app.optimize_tnlp(Rc::clone(&shared) as Rc<RefCell<dyn TNLP>>)),
            Err(e) => {
                shared.borrow_mut().detach();
                let failed = StepOutcome::Concluded {
                    status: Status::Failed,
                    message: e,
                    iterations: 0,
                };
                return (failed, None);
            }
        };
        drop(app);
        let mut bridge = shared.borrow_mut();
        bridge.detach();
        self.counts.0 += bridge.function_evaluations;
        self.counts.1 += bridge.gradient_evaluations;
        let code = code.unwrap_or(ApplicationReturnStatus::InternalError);
        let mut message = format!("ipm: {code:?} after {} iterations", bridge.iterations);
        if let (Some(e), false) = (
            &bridge.last_error,
            matches!(code, ApplicationReturnStatus::SolveSucceeded),
        ) {
            message = format!("{message}; last evaluation error: {e}");
        }
        let iterations = bridge.iterations;
        if let Some(f) = bridge.final_iterate.take() {
            let max_violation = violation(nlp, &f.x, &f.g);
            self.multipliers = f.lambda.clone();
            self.duals = Some(Duals {
                lambda: f.lambda,
                z_lower: f.z_lower,
                z_upper: f.z_upper,
            });
            self.point = Some(Point {
                x: f.x,
                objective: f.objective,
                constraints: f.g,
                max_violation,
            });
        }
        let outcome = StepOutcome::Concluded {
            status: status_of(code),
            message,
            iterations,
        };
        (outcome, Some(code))
    }
}

#[cfg(test)]
mod tests;
