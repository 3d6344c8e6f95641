//! The optimization loop: start, step until finished or out of iterations, tell the observer,
//! collect the history, build the result. One place for all optimizers.

use std::io::Write;

use super::{IterationRecord, OptimizationResult, Optimizer, Point, Status, StepOutcome};
use crate::nlp::Nlp;

/// Watches an optimization as it runs.
pub trait Observer {
    /// Called once per iteration (the starting point first) with the optimizer's name.
    fn observe(&mut self, optimizer: &str, record: &IterationRecord);
    /// Called once at the end with the result.
    fn finish(&mut self, _result: &OptimizationResult) {}
}

/// An observer that does nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct SilentObserver;

impl Observer for SilentObserver {
    fn observe(&mut self, _optimizer: &str, _record: &IterationRecord) {}
}

/// An observer that prints an aligned iteration table: a header once, one row per iteration and
/// a closing line with the status. Write errors are ignored (a table is never worth a failure).
pub struct IterationTable {
    out: Box<dyn Write>,
    header_written: bool,
}

impl IterationTable {
    /// A table printed to standard output.
    pub fn stdout() -> Self {
        Self::new(std::io::stdout())
    }

    /// A table written to any writer.
    pub fn new(writer: impl Write + 'static) -> Self {
        Self {
            out: Box::new(writer),
            header_written: false,
        }
    }
}

/// `v` in C's `%.{digits}e` form (`1.70140173e+01`), with NaN and infinities spelled out.
fn sci(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let s = format!("{v:.digits$e}");
    match s.split_once('e') {
        Some((mantissa, exp)) => {
            let (sign, digits) = match exp.strip_prefix('-') {
                Some(d) => ('-', d),
                None => ('+', exp),
            };
            format!("{mantissa}e{sign}{digits:0>2}")
        }
        None => s,
    }
}

impl Observer for IterationTable {
    fn observe(&mut self, optimizer: &str, record: &IterationRecord) {
        if !self.header_written {
            self.header_written = true;
            let _ = writeln!(self.out, "Optimizer: {optimizer}");
            let _ = writeln!(
                self.out,
                "{:>5}  {:>15}  {:>11}  {:>11}  {:>11}  {:>10}",
                "iter", "objective", "violation", "optimality", "step", "alpha"
            );
        }
        let _ = writeln!(
            self.out,
            "{:>5}  {:>15}  {:>11}  {:>11}  {:>11}  {:>10}",
            record.iteration,
            sci(record.objective, 8),
            sci(record.max_violation, 4),
            sci(record.optimality, 4),
            sci(record.step_norm, 4),
            sci(record.alpha, 3),
        );
    }

    fn finish(&mut self, result: &OptimizationResult) {
        let _ = writeln!(
            self.out,
            "Status: {} ({}) after {} iterations, {} function and {} gradient evaluations",
            result.status.as_str(),
            result.message,
            result.iterations,
            result.function_evaluations,
            result.gradient_evaluations,
        );
        let _ = self.out.flush();
    }
}

/// Runs an optimizer to the end: start, then step until it finishes or reaches its iteration
/// limit ([`Status::MaxIterations`]), calling the observer each iteration and collecting the
/// history. The result holds the optimizer's best point. If the start fails, the result has
/// [`Status::Failed`], the initial point and the reason.
pub fn run(
    optimizer: &mut dyn Optimizer,
    nlp: &mut dyn Nlp,
    observer: &mut dyn Observer,
) -> OptimizationResult {
    let name = optimizer.name();
    let first = match optimizer.start(nlp) {
        Ok(record) => record,
        Err(e) => {
            let (function_evaluations, gradient_evaluations) = optimizer.evaluation_counts();
            let m = nlp.num_constraints();
            let result = OptimizationResult {
                status: Status::Failed,
                message: format!("{name} could not start: {e}"),
                point: Point {
                    x: nlp.initial_point(),
                    objective: f64::NAN,
                    constraints: vec![f64::NAN; m],
                    max_violation: f64::NAN,
                },
                multipliers: vec![0.0; m],
                bound_multipliers: None,
                iterations: 0,
                history: Vec::new(),
                function_evaluations,
                gradient_evaluations,
                linear_solver: optimizer.linear_solver(),
            };
            observer.finish(&result);
            return result;
        }
    };
    observer.observe(name, &first);
    let mut history = vec![first];
    let limit = optimizer.max_iterations();
    let mut status = Status::MaxIterations;
    let mut message = format!("reached the iteration limit ({limit})");
    let mut iterations = 0;
    while iterations < limit {
        let mut inner = Vec::new();
        let outcome = optimizer.step_observed(nlp, &mut |record| {
            observer.observe(name, &record);
            inner.push(record);
        });
        history.append(&mut inner);
        iterations += 1;
        match outcome {
            StepOutcome::Concluded {
                status: s,
                message: m,
                iterations: taken,
            } => {
                status = s;
                message = m;
                iterations = taken;
                break;
            }
            StepOutcome::Continue(record) => {
                observer.observe(name, &record);
                history.push(record);
            }
            StepOutcome::Finished(s, record, m) => {
                observer.observe(name, &record);
                history.push(record);
                status = s;
                message = m;
                break;
            }
        }
    }
    let (function_evaluations, gradient_evaluations) = optimizer.evaluation_counts();
    let result = OptimizationResult {
        status,
        message,
        point: optimizer.best_point(),
        multipliers: optimizer.multipliers(),
        bound_multipliers: optimizer.bound_multipliers(),
        iterations,
        history,
        function_evaluations,
        gradient_evaluations,
        linear_solver: optimizer.linear_solver(),
    };
    observer.finish(&result);
    result
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimize::sqp::test_problems::{Hs071, Rosenbrock};
    use crate::optimize::{Sqp, SqpSettings};
    use std::cell::RefCell;
    use std::rc::Rc;

    /// A writer the test can read back after the table is done with it.
    #[derive(Clone, Default)]
    struct Shared(Rc<RefCell<Vec<u8>>>);

    impl Write for Shared {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.0.borrow_mut().extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn iteration_limit_gives_max_iterations_with_the_start_in_the_history() {
        let mut sqp = Sqp::new(SqpSettings {
            max_iterations: 2,
            ..SqpSettings::default()
        });
        let result = run(&mut sqp, &mut Rosenbrock, &mut SilentObserver);
        assert_eq!(result.status, Status::MaxIterations);
        assert_eq!(result.iterations, 2);
        assert_eq!(result.history.len(), 3);
        let numbers: Vec<usize> = result.history.iter().map(|r| r.iteration).collect();
        assert_eq!(numbers, vec![0, 1, 2]);
        assert!(result.message.contains("iteration limit"));
        assert!(result.point.objective < 24.2, "{:?}", result.point);
    }

    #[test]
    fn table_has_a_header_and_one_row_per_iteration() {
        let buffer = Shared::default();
        let mut table = IterationTable::new(buffer.clone());
        let mut sqp = Sqp::new(SqpSettings::default());
        let result = run(&mut sqp, &mut Hs071::default(), &mut table);
        assert_eq!(result.status, Status::Converged);
        let text = String::from_utf8(buffer.0.borrow().clone()).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "Optimizer: sqp");
        assert!(lines[1].contains("iter") && lines[1].contains("objective"));
        let rows = &lines[2..lines.len() - 1];
        assert_eq!(rows.len(), result.history.len());
        for (row, record) in rows.iter().zip(&result.history) {
            let first = row.split_whitespace().next().unwrap();
            assert_eq!(first, record.iteration.to_string());
            assert_eq!(
                row.len(),
                lines[1].len(),
                "rows are aligned with the header"
            );
        }
        assert!(lines[0..].iter().any(|l| l.contains("1.60000000e+01")));
        assert!(lines.last().unwrap().starts_with("Status: converged"));
    }

    #[test]
    fn a_failed_start_is_a_failed_result() {
        struct Broken;
        impl Nlp for Broken {
            fn num_variables(&self) -> usize {
                1
            }
            fn num_constraints(&self) -> usize {
                0
            }
            fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
                (vec![0.0], vec![1.0])
            }
            fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
                (vec![], vec![])
            }
            fn initial_point(&self) -> Vec<f64> {
                vec![0.5]
            }
            fn objective(&mut self, _x: &[f64]) -> Result<f64, crate::error::EvalError> {
                Err(crate::error::EvalError::new("broken", "always NaN"))
            }
            fn gradient(
                &mut self,
                _x: &[f64],
                _g: &mut [f64],
            ) -> Result<(), crate::error::EvalError> {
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
                (vec![], vec![])
            }
            fn jacobian_values(
                &mut self,
                _x: &[f64],
                _v: &mut [f64],
            ) -> Result<(), crate::error::EvalError> {
                Ok(())
            }
        }
        let buffer = Shared::default();
        let mut table = IterationTable::new(buffer.clone());
        let result = run(&mut Sqp::default(), &mut Broken, &mut table);
        assert_eq!(result.status, Status::Failed);
        assert_eq!(result.point.x, vec![0.5]);
        assert!(result.message.contains("always NaN"), "{}", result.message);
        assert!(result.history.is_empty());
        let text = String::from_utf8(buffer.0.borrow().clone()).unwrap();
        assert!(text.starts_with("Status: failed"), "{text}");
    }

    #[test]
    fn scientific_format_matches_c() {
        assert_eq!(sci(17.0140173, 8), "1.70140173e+01");
        assert_eq!(sci(0.000125, 3), "1.250e-04");
        assert_eq!(sci(0.0, 2), "0.00e+00");
        assert_eq!(sci(f64::NAN, 2), "NaN");
    }
}
