//! End-to-end tests of the SQP optimizer on problems with known solutions.

use super::test_problems::{Contradictory, Guarded, Hs035, Hs071, Rosenbrock, Sellar};
use super::{Sqp, SqpSettings};
use crate::error::EvalError;
use crate::nlp::{Nlp, NlpScaling};
use crate::optimize::{run, OptimizationResult, Optimizer, SilentObserver, Status};

fn solve(nlp: &mut dyn Nlp) -> OptimizationResult {
    let mut sqp = Sqp::new(SqpSettings::default());
    let result = run(&mut sqp, nlp, &mut SilentObserver);
    eprintln!(
        "status {:?} after {} iterations, {} function / {} gradient evaluations: {} (x = {:?}, f = {})",
        result.status,
        result.iterations,
        result.function_evaluations,
        result.gradient_evaluations,
        result.message,
        result.point.x,
        result.point.objective
    );
    result
}

fn assert_close(found: &[f64], expected: &[f64], tol: f64) {
    assert_eq!(found.len(), expected.len());
    for (f, e) in found.iter().zip(expected) {
        assert!(
            (f - e).abs() <= tol,
            "found {found:?}, expected {expected:?}"
        );
    }
}

/// ‖∇f + Jᵀλ‖ on the free variables, unscaled, from the problem's own derivatives.
fn kkt_residual(nlp: &mut dyn Nlp, r: &OptimizationResult) -> Vec<f64> {
    let (n, m) = (nlp.num_variables(), nlp.num_constraints());
    let x = &r.point.x;
    let mut grad = vec![0.0; n];
    nlp.gradient(x, &mut grad).unwrap();
    let (rows, cols) = nlp.jacobian_structure();
    let mut values = vec![0.0; rows.len()];
    nlp.jacobian_values(x, &mut values).unwrap();
    let jac = crate::nlp::dense_jacobian(m, n, &rows, &cols, &values);
    (0..n)
        .map(|j| {
            grad[j]
                + (0..m)
                    .map(|i| jac[i * n + j] * r.multipliers[i])
                    .sum::<f64>()
        })
        .collect()
}

#[test]
fn hs071() {
    let mut nlp = Hs071::default();
    let r = solve(&mut nlp);
    assert_eq!(r.status, Status::Converged, "{}", r.message);
    assert!((r.point.objective - 17.0140173).abs() < 1e-6);
    assert_close(&r.point.x, &[1.0, 4.7429994, 3.8211503, 1.3794082], 1e-5);
    assert!(r.point.max_violation <= 1e-8);
    // x0 sits on its lower bound, so only the other components must vanish.
    let res = kkt_residual(&mut nlp, &r);
    assert!(res[1..].iter().all(|v| v.abs() < 1e-5), "{res:?}");
    assert!(
        r.multipliers[0] < 0.0,
        "g >= 25 active gives λ <= 0: {:?}",
        r.multipliers
    );
}

#[test]
fn hs071_scaled_converges_to_the_same_point() {
    let mut nlp = Hs071 { scaled: true };
    let r = solve(&mut nlp);
    assert_eq!(r.status, Status::Converged, "{}", r.message);
    assert!((r.point.objective - 17.0140173).abs() < 1e-6);
    assert_close(&r.point.x, &[1.0, 4.7429994, 3.8211503, 1.3794082], 1e-5);
    let plain = solve(&mut Hs071::default());
    assert_close(&r.multipliers, &plain.multipliers, 1e-4);
}

/// HS035 with negative variable and constraint scalers and an adder (bounds swap when scaled).
struct NegativelyScaled(Hs035);

impl Nlp for NegativelyScaled {
    fn num_variables(&self) -> usize {
        self.0.num_variables()
    }
    fn num_constraints(&self) -> usize {
        self.0.num_constraints()
    }
    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        self.0.variable_bounds()
    }
    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        self.0.constraint_bounds()
    }
    fn initial_point(&self) -> Vec<f64> {
        self.0.initial_point()
    }
    fn scaling(&self) -> NlpScaling {
        NlpScaling {
            x_scaler: vec![-2.0, 0.5, -1.0],
            x_adder: vec![1.0, -3.0, 0.25],
            f_scaler: 3.0,
            g_scaler: vec![-0.5],
            g_adder: vec![0.0],
        }
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        self.0.objective(x)
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        self.0.gradient(x, g)
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        self.0.constraints(x, g)
    }
    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        self.0.jacobian_structure()
    }
    fn jacobian_values(&mut self, x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        self.0.jacobian_values(x, v)
    }
}

#[test]
fn negative_scalers_swap_bounds_and_keep_the_solution() {
    let r = solve(&mut NegativelyScaled(Hs035));
    assert_eq!(r.status, Status::Converged, "{}", r.message);
    assert!((r.point.objective - 1.0 / 9.0).abs() < 1e-8);
    assert_close(&r.point.x, &[4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0], 1e-6);
    let plain = solve(&mut Hs035);
    assert_close(&r.multipliers, &plain.multipliers, 1e-6);
    assert!(r.point.x.iter().all(|&x| x >= 0.0));
}

#[test]
fn hs035() {
    let r = solve(&mut Hs035);
    assert_eq!(r.status, Status::Converged, "{}", r.message);
    assert!((r.point.objective - 1.0 / 9.0).abs() < 1e-8);
    assert_close(&r.point.x, &[4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0], 1e-6);
    assert!(r.multipliers[0] > 0.0);
}

#[test]
fn rosenbrock() {
    let r = solve(&mut Rosenbrock);
    assert_eq!(r.status, Status::Converged, "{}", r.message);
    assert!(r.point.objective < 1e-10);
    assert_close(&r.point.x, &[1.0, 1.0], 1e-5);
}

#[test]
fn sellar_mdf() {
    let r = solve(&mut Sellar);
    assert_eq!(r.status, Status::Converged, "{}", r.message);
    assert!(
        (r.point.objective - 3.18339395).abs() < 1e-6,
        "{}",
        r.point.objective
    );
    assert_close(&r.point.x, &[1.97763888, 0.0, 0.0], 1e-4);
    assert!(r.point.constraints[0].abs() < 1e-8, "con1 is active");
    // OpenMDAO's SLSQP takes 6 iterations and 7 function evaluations from the same start.
    assert!(r.iterations <= 8, "took {} iterations", r.iterations);
    assert!(
        r.function_evaluations <= 10,
        "took {} evaluations",
        r.function_evaluations
    );
}

#[test]
fn contradictory_constraints_are_infeasible() {
    let r = solve(&mut Contradictory);
    assert_eq!(r.status, Status::Infeasible, "{}", r.message);
    assert!(
        r.point.x[0] >= 1.0 - 1e-6 && r.point.x[0] <= 2.0 + 1e-6,
        "{:?}",
        r.point
    );
    assert!(r.point.max_violation > 0.9);
}

#[test]
fn failing_region_is_backed_off_from() {
    let mut nlp = Guarded::default();
    let r = solve(&mut nlp);
    assert!(
        matches!(r.status, Status::Converged | Status::Failed),
        "{:?}: {}",
        r.status,
        r.message
    );
    assert!(nlp.failures > 0);
    assert!(
        r.point.x[0].is_finite() && r.point.x[0] <= 3.0,
        "{:?}",
        r.point
    );
    assert!(r.point.objective.is_finite());
    if r.status == Status::Failed {
        assert!(r.message.contains("x > 3"), "{}", r.message);
    }
}

#[test]
fn mismatched_problems_fail_to_start_without_panicking() {
    struct Short;
    impl Nlp for Short {
        fn num_variables(&self) -> usize {
            2
        }
        fn num_constraints(&self) -> usize {
            1
        }
        fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
            (vec![0.0], vec![1.0, 1.0])
        }
        fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
            (vec![0.0], vec![1.0])
        }
        fn initial_point(&self) -> Vec<f64> {
            vec![0.5, 0.5]
        }
        fn objective(&mut self, _x: &[f64]) -> Result<f64, crate::error::EvalError> {
            Ok(0.0)
        }
        fn gradient(&mut self, _x: &[f64], _g: &mut [f64]) -> Result<(), crate::error::EvalError> {
            Ok(())
        }
        fn constraints(
            &mut self,
            _x: &[f64],
            _g: &mut [f64],
        ) -> Result<(), crate::error::EvalError> {
            Ok(())
        }
        fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
            (vec![3], vec![0])
        }
        fn jacobian_values(
            &mut self,
            _x: &[f64],
            _v: &mut [f64],
        ) -> Result<(), crate::error::EvalError> {
            Ok(())
        }
    }
    let mut sqp = Sqp::default();
    assert!(sqp.start(&mut Short).is_err());
    let r = run(&mut sqp, &mut Short, &mut SilentObserver);
    assert_eq!(r.status, Status::Failed);
    assert!(r.message.contains("lower bounds"), "{}", r.message);
    // Stepping an optimizer that never started is a status, not a panic.
    assert!(matches!(
        Sqp::default().step(&mut Short),
        crate::optimize::StepOutcome::Finished(Status::Failed, _, _)
    ));
}

/// A tolerance no iterate can meet stands for multipliers that round-off keeps above it: the
/// run then ends at IPOPT's acceptable level, converged, after `acceptable_iterations`
/// feasible iterations within `acceptable_tolerance`, and runs to its limit when that is off.
#[test]
fn an_unreachable_tolerance_ends_at_the_acceptable_level() {
    let settings = SqpSettings {
        tolerance: 1e-300,
        max_iterations: 200,
        ..SqpSettings::default()
    };
    let mut sqp = Sqp::new(settings.clone());
    let r = run(&mut sqp, &mut Hs071::default(), &mut SilentObserver);
    assert_eq!(r.status, Status::Converged, "{}", r.message);
    assert!(r.message.contains("acceptable level"), "{}", r.message);
    assert!(r.iterations < 60, "{} iterations", r.iterations);
    assert!((r.point.objective - 17.0140173).abs() < 1e-5);
    let mut off = Sqp::new(SqpSettings {
        acceptable_iterations: 0,
        ..settings
    });
    let r = run(&mut off, &mut Hs071::default(), &mut SilentObserver);
    assert_ne!(r.status, Status::Converged, "{}", r.message);
}
