//! Backtracking Armijo line search on the ℓ1 exact penalty `φ = f̃ + μ·Σ|violations|`.
//!
//! A trial whose evaluation fails (NaN in the model, a broken inner solve) is treated as "too far":
//! the step is halved and tried again. A trial that evaluates but does not decrease φ enough is
//! shortened by safeguarded quadratic interpolation. When the full step is rejected because it
//! raised the violation (the Maratos effect of curved constraints), a second-order correction is
//! tried once before backtracking: the caller re-solves the QP with the constraint values seen at
//! the trial point, and the corrected point is accepted on the same sufficient-decrease test.

use super::problem::{Counter, Derivatives, Scaled, Values};
use crate::error::EvalError;
use crate::nlp::Nlp;

/// Relative slack granted to the sufficient-decrease test against rounding in φ.
const ROUNDING: f64 = 4.0 * f64::EPSILON;

/// The ℓ1 merit of some values.
pub(super) fn merit(v: &Values, mu: f64) -> f64 {
    v.fs + mu * v.violation
}

/// A second-order correction: from the values at the rejected full step, a corrected step.
pub(super) type Correction<'a> = &'a dyn Fn(&Values) -> Option<Vec<f64>>;

/// What the search needs to know besides the problem.
pub(super) struct Search<'a> {
    /// The current point.
    pub start: &'a Values,
    /// The search direction (scaled).
    pub direction: &'a [f64],
    /// The penalty parameter μ.
    pub mu: f64,
    /// Directional derivative estimate of φ along the direction (negative).
    pub slope: f64,
    /// Sufficient-decrease constant.
    pub armijo: f64,
    /// Backtracks allowed after the first trial.
    pub max_backtracks: usize,
    /// Second-order correction: from the values at the rejected full step, a corrected step.
    pub correction: Option<Correction<'a>>,
}

/// An accepted trial.
pub(super) struct Accepted {
    /// The step length.
    pub alpha: f64,
    /// Values at the new point.
    pub values: Values,
    /// Derivatives at the new point.
    pub derivatives: Derivatives,
}

/// How a search ended.
pub(super) enum Outcome {
    /// A point with sufficient decrease was found.
    Accepted(Box<Accepted>),
    /// Every trial was rejected; the last evaluation error, if any trial failed to evaluate.
    Failed {
        /// Trials made.
        trials: usize,
        /// The last evaluation error met.
        error: Option<EvalError>,
    },
}

/// Backtracks along the direction until φ decreases sufficiently.
pub(super) fn search(
    problem: &Scaled,
    nlp: &mut dyn Nlp,
    counter: &mut Counter,
    s: &Search<'_>,
) -> Outcome {
    let phi0 = merit(s.start, s.mu);
    let mut alpha = 1.0_f64;
    let mut error = None;
    let trials = s.max_backtracks + 1;
    for _ in 0..trials {
        let mut xt: Vec<f64> = s
            .start
            .xs
            .iter()
            .zip(s.direction)
            .map(|(x, d)| x + alpha * d)
            .collect();
        problem.project(&mut xt);
        let values = match problem.evaluate(nlp, &xt, counter) {
            Ok(v) => v,
            Err(e) => {
                error = Some(e);
                alpha *= 0.5;
                continue;
            }
        };
        let phi = merit(&values, s.mu);
        let sufficient =
            |phi: f64, alpha: f64| phi <= phi0 + s.armijo * alpha * s.slope + ROUNDING * phi0.abs();
        if sufficient(phi, alpha) {
            match problem.derivatives(nlp, &values.x, counter) {
                Ok(derivatives) => {
                    return Outcome::Accepted(Box::new(Accepted {
                        alpha,
                        values,
                        derivatives,
                    }))
                }
                Err(e) => {
                    error = Some(e);
                    alpha *= 0.5;
                    continue;
                }
            }
        }
        let corrected = match s.correction {
            Some(correct) if alpha == 1.0 && values.violation > s.start.violation => {
                correct(&values)
            }
            _ => None,
        };
        if let Some(step) = corrected {
            if let Some(accepted) = try_point(problem, nlp, counter, s, &step, &sufficient) {
                return Outcome::Accepted(Box::new(accepted));
            }
        }
        // Minimizer of the quadratic through φ(0), φ'(0) and φ(α), kept within [α/10, α/2].
        let curvature = 2.0 * (phi - phi0 - alpha * s.slope);
        let next = if curvature > 0.0 {
            -s.slope * alpha * alpha / curvature
        } else {
            0.5 * alpha
        };
        alpha = if next.is_finite() {
            next.max(0.1 * alpha).min(0.5 * alpha)
        } else {
            0.5 * alpha
        };
    }
    Outcome::Failed { trials, error }
}

/// Evaluates `start + step` and returns it with its derivatives if it decreases φ enough (α = 1).
fn try_point(
    problem: &Scaled,
    nlp: &mut dyn Nlp,
    counter: &mut Counter,
    s: &Search<'_>,
    step: &[f64],
    sufficient: &dyn Fn(f64, f64) -> bool,
) -> Option<Accepted> {
    if step.len() != s.start.xs.len() || step.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let mut xt: Vec<f64> = s.start.xs.iter().zip(step).map(|(x, d)| x + d).collect();
    problem.project(&mut xt);
    let values = problem.evaluate(nlp, &xt, counter).ok()?;
    if !sufficient(merit(&values, s.mu), 1.0) {
        return None;
    }
    let derivatives = problem.derivatives(nlp, &values.x, counter).ok()?;
    Some(Accepted {
        alpha: 1.0,
        values,
        derivatives,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimize::sqp::test_problems::Guarded;

    fn start(problem: &Scaled, nlp: &mut dyn Nlp, x: f64) -> Values {
        let mut c = Counter::default();
        problem
            .evaluate(nlp, &problem.scale_x(&[x]), &mut c)
            .unwrap()
    }

    #[test]
    fn full_step_is_taken_when_it_decreases_enough() {
        let mut nlp = Guarded::default();
        let problem = Scaled::new(&nlp).unwrap();
        let v = start(&problem, &mut nlp, 1.0);
        let mut counter = Counter::default();
        let s = Search {
            start: &v,
            direction: &[1.0],
            mu: 0.0,
            slope: -8.0,
            armijo: 1e-4,
            max_backtracks: 5,
            correction: None,
        };
        match search(&problem, &mut nlp, &mut counter, &s) {
            Outcome::Accepted(a) => assert_eq!(a.alpha, 1.0),
            Outcome::Failed { .. } => panic!("rejected a good step"),
        }
        assert_eq!((counter.functions, counter.gradients), (1, 1));
    }

    #[test]
    fn failing_evaluations_halve_the_step() {
        let mut nlp = Guarded::default();
        let problem = Scaled::new(&nlp).unwrap();
        let v = start(&problem, &mut nlp, 1.0);
        let mut counter = Counter::default();
        // x = 1 + 8α fails for α > 1/4: 1, ½, ¼ → accepted at ¼ (x = 3).
        let s = Search {
            start: &v,
            direction: &[8.0],
            mu: 0.0,
            slope: -64.0,
            armijo: 1e-4,
            max_backtracks: 5,
            correction: None,
        };
        match search(&problem, &mut nlp, &mut counter, &s) {
            Outcome::Accepted(a) => {
                assert_eq!(a.alpha, 0.25);
                assert_eq!(a.values.x, vec![3.0]);
            }
            Outcome::Failed { .. } => panic!("gave up too early"),
        }
    }

    #[test]
    fn a_search_that_only_meets_errors_reports_the_error() {
        let mut nlp = Guarded::default();
        let problem = Scaled::new(&nlp).unwrap();
        let v = start(&problem, &mut nlp, 3.0);
        let mut counter = Counter::default();
        let s = Search {
            start: &v,
            direction: &[2.0],
            mu: 0.0,
            slope: -8.0,
            armijo: 1e-4,
            max_backtracks: 3,
            correction: None,
        };
        match search(&problem, &mut nlp, &mut counter, &s) {
            Outcome::Accepted(_) => panic!("accepted a failing point"),
            Outcome::Failed { trials, error } => {
                assert_eq!(trials, 4);
                assert!(error.unwrap().message.contains("x > 3"));
            }
        }
    }
}
