//! The interior-point optimizer on small published problems: exact Hessians and limited-memory.

use super::*;
use crate::error::EvalError;
use crate::optimize::{run, SilentObserver};

/// Hock–Schittkowski 71 with its exact Hessian: f* = 17.0140173 at
/// (1, 4.7429994, 3.8211503, 1.3794082) (Hock & Schittkowski 1981).
struct Hs071;

impl Nlp for Hs071 {
    fn num_variables(&self) -> usize {
        4
    }
    fn num_constraints(&self) -> usize {
        2
    }
    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![1.0; 4], vec![5.0; 4])
    }
    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![25.0, 40.0], vec![f64::INFINITY, 40.0])
    }
    fn initial_point(&self) -> Vec<f64> {
        vec![1.0, 5.0, 5.0, 1.0]
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        Ok(x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2])
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = x[3] * (2.0 * x[0] + x[1] + x[2]);
        g[1] = x[0] * x[3];
        g[2] = x[0] * x[3] + 1.0;
        g[3] = x[0] * (x[0] + x[1] + x[2]);
        Ok(())
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = x[0] * x[1] * x[2] * x[3];
        g[1] = x.iter().map(|v| v * v).sum();
        Ok(())
    }
    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        (vec![0, 0, 0, 0, 1, 1, 1, 1], vec![0, 1, 2, 3, 0, 1, 2, 3])
    }
    fn jacobian_values(&mut self, x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        v.copy_from_slice(&[
            x[1] * x[2] * x[3],
            x[0] * x[2] * x[3],
            x[0] * x[1] * x[3],
            x[0] * x[1] * x[2],
            2.0 * x[0],
            2.0 * x[1],
            2.0 * x[2],
            2.0 * x[3],
        ]);
        Ok(())
    }
    fn hessian_structure(&self) -> Option<(Vec<usize>, Vec<usize>)> {
        let mut rows = Vec::new();
        let mut cols = Vec::new();
        for i in 0..4 {
            for j in 0..=i {
                rows.push(i);
                cols.push(j);
            }
        }
        Some((rows, cols))
    }
    fn hessian_values(
        &mut self,
        x: &[f64],
        of: f64,
        l: &[f64],
        v: &mut [f64],
    ) -> Result<(), EvalError> {
        // lower triangle, row by row: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3)
        v.copy_from_slice(&[
            of * 2.0 * x[3] + l[1] * 2.0,
            of * x[3] + l[0] * x[2] * x[3],
            l[1] * 2.0,
            of * x[3] + l[0] * x[1] * x[3],
            l[0] * x[0] * x[3],
            l[1] * 2.0,
            of * (2.0 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2],
            of * x[0] + l[0] * x[0] * x[2],
            of * x[0] + l[0] * x[0] * x[1],
            l[1] * 2.0,
        ]);
        Ok(())
    }
}

/// x ≥ 2 and x ≤ 1 as constraints: no feasible point.
struct Infeasible;

impl Nlp for Infeasible {
    fn num_variables(&self) -> usize {
        1
    }
    fn num_constraints(&self) -> usize {
        2
    }
    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![-10.0], vec![10.0])
    }
    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![2.0, f64::NEG_INFINITY], vec![f64::INFINITY, 1.0])
    }
    fn initial_point(&self) -> Vec<f64> {
        vec![0.0]
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        Ok(x[0] * x[0])
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = 2.0 * x[0];
        Ok(())
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = x[0];
        g[1] = x[0];
        Ok(())
    }
    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        (vec![0, 1], vec![0, 0])
    }
    fn jacobian_values(&mut self, _x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        v.copy_from_slice(&[1.0, 1.0]);
        Ok(())
    }
}

fn solve(nlp: &mut dyn Nlp, settings: IpmSettings) -> crate::optimize::OptimizationResult {
    let mut ipm = Ipm::new(settings);
    run(&mut ipm, nlp, &mut SilentObserver)
}

#[test]
fn hs071_with_the_exact_hessian() {
    let r = solve(&mut Hs071, IpmSettings::default());
    assert_eq!(r.status, Status::Converged, "{}", r.message);
    assert!(
        (r.point.objective - 17.014017140224134).abs() < 1e-6,
        "{}",
        r.point.objective
    );
    let want = [1.0, 4.7429994, 3.8211503, 1.3794082];
    for (a, b) in r.point.x.iter().zip(want) {
        assert!((a - b).abs() < 1e-6, "{:?}", r.point.x);
    }
    // IPOPT 3.14 takes 8 iterations on HS071 from this start (../shared/peers/nlp/figures.md)
    assert!(r.iterations <= 10, "{} iterations", r.iterations);
    assert_eq!(r.history.len(), r.iterations + 1);
    assert_eq!(r.multipliers.len(), 2);
}

#[test]
fn hs071_with_limited_memory_bfgs() {
    let settings = IpmSettings {
        hessian: HessianMode::LimitedMemory,
        ..Default::default()
    };
    let r = solve(&mut Hs071, settings);
    assert_eq!(r.status, Status::Converged, "{}", r.message);
    assert!((r.point.objective - 17.014017140224134).abs() < 1e-6);
}

#[test]
fn an_infeasible_problem_is_a_status() {
    let r = solve(&mut Infeasible, IpmSettings::default());
    assert!(
        matches!(r.status, Status::Infeasible | Status::Failed),
        "{:?}",
        r.status
    );
}

#[test]
fn an_exact_hessian_that_does_not_exist_is_refused_at_start() {
    let settings = IpmSettings {
        hessian: HessianMode::Exact,
        ..Default::default()
    };
    let r = solve(&mut Infeasible, settings);
    assert_eq!(r.status, Status::Failed);
    assert!(r.message.contains("no exact Hessian"), "{}", r.message);
}

#[test]
fn bad_settings_are_refused() {
    let settings = IpmSettings {
        mu_strategy: "sideways".into(),
        ..Default::default()
    };
    let r = solve(&mut Hs071, settings);
    assert_eq!(r.status, Status::Failed);
    assert!(r.message.contains("mu_strategy"), "{}", r.message);
}

#[test]
fn the_iteration_limit_is_a_status() {
    let settings = IpmSettings {
        max_iterations: 2,
        ..Default::default()
    };
    let r = solve(&mut Hs071, settings);
    assert_eq!(r.status, Status::MaxIterations, "{}", r.message);
}

/// HS071 with a fault: a NaN in its Hessian at one evaluation (the faer backend then refuses
/// the KKT matrix, and the solve is taken again from the start on FERAL, where the Hessian is
/// finite again), or constraints that cannot be evaluated away from the start; or with every
/// variable offset and scaled (scaled = (x + adder)·scaler).
#[derive(Default)]
struct Hs071Variant {
    nan_hessian_at: Option<usize>,
    only_at_start: bool,
    hessians: usize,
    scaling: Option<crate::nlp::NlpScaling>,
}

impl Hs071Variant {
    fn nan_hessian_at(call: usize) -> Self {
        Self {
            nan_hessian_at: Some(call),
            ..Default::default()
        }
    }
    fn unevaluable_away_from_start() -> Self {
        Self {
            only_at_start: true,
            ..Default::default()
        }
    }
    fn offset_and_scaled() -> Self {
        let mut s = crate::nlp::NlpScaling::identity(4, 2);
        s.x_adder = vec![-1.0, -3.0, 2.5, -5.0];
        s.x_scaler = vec![1.0, 0.5, 2.0, 1.0];
        Self {
            scaling: Some(s),
            ..Default::default()
        }
    }
}

impl Nlp for Hs071Variant {
    fn num_variables(&self) -> usize {
        Hs071.num_variables()
    }
    fn num_constraints(&self) -> usize {
        Hs071.num_constraints()
    }
    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        Hs071.variable_bounds()
    }
    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        Hs071.constraint_bounds()
    }
    fn initial_point(&self) -> Vec<f64> {
        Hs071.initial_point()
    }
    fn scaling(&self) -> crate::nlp::NlpScaling {
        self.scaling.clone().unwrap_or_else(|| Hs071.scaling())
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        Hs071.objective(x)
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        Hs071.gradient(x, g)
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        let start = Hs071.initial_point();
        if self.only_at_start && x.iter().zip(&start).any(|(a, b)| (a - b).abs() > 1e-3) {
            return Err(EvalError::new("g", "outside the model's range"));
        }
        Hs071.constraints(x, g)
    }
    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        Hs071.jacobian_structure()
    }
    fn jacobian_values(&mut self, x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        Hs071.jacobian_values(x, v)
    }
    fn hessian_structure(&self) -> Option<(Vec<usize>, Vec<usize>)> {
        Hs071.hessian_structure()
    }
    fn hessian_values(
        &mut self,
        x: &[f64],
        of: f64,
        l: &[f64],
        v: &mut [f64],
    ) -> Result<(), EvalError> {
        self.hessians += 1;
        Hs071.hessian_values(x, of, l, v)?;
        if self.nan_hessian_at == Some(self.hessians) {
            v[0] = f64::NAN;
        }
        Ok(())
    }
}

#[test]
fn a_solve_that_fails_on_faer_is_taken_again_on_feral() {
    let mut nlp = Hs071Variant::nan_hessian_at(2);
    let r = solve(&mut nlp, IpmSettings::default());
    assert_eq!(r.status, Status::Converged, "{}", r.message);
    assert!(
        r.message.contains("re-solved with linear_solver feral"),
        "{}",
        r.message
    );
    assert!((r.point.objective - 17.014017140224134).abs() < 1e-6);
    // the iterations of both solves are counted, and faer's work before it gave up
    assert!(r.iterations > 8, "{}", r.iterations);
    let ls = r.linear_solver.expect("faer factored before the NaN");
    assert!(ls.factorizations >= 1 && ls.solver == "faer", "{ls:?}");
}

#[test]
fn a_failure_faer_took_no_part_in_is_not_repeated_on_feral() {
    let r = solve(
        &mut Hs071Variant::unevaluable_away_from_start(),
        IpmSettings::default(),
    );
    // a failure, which is what the fallback re-runs when faer refused a matrix
    assert_eq!(r.status, Status::Failed, "{}", r.message);
    assert!(!r.message.contains("re-solved"), "{}", r.message);
    assert!(
        r.message.contains("outside the model's range"),
        "{}",
        r.message
    );
}

/// min (x − 1000.5)² over x ≥ 1000 from x = 1000, with an optional offset `adder` in its
/// scaling; it records where its objective is evaluated.
struct FarBound {
    adder: f64,
    evaluated_at: Vec<f64>,
}

impl Nlp for FarBound {
    fn num_variables(&self) -> usize {
        1
    }
    fn num_constraints(&self) -> usize {
        0
    }
    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![1000.0], vec![f64::INFINITY])
    }
    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![], vec![])
    }
    fn initial_point(&self) -> Vec<f64> {
        vec![1000.0]
    }
    fn scaling(&self) -> crate::nlp::NlpScaling {
        let mut s = crate::nlp::NlpScaling::identity(1, 0);
        s.x_adder[0] = self.adder;
        s
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        self.evaluated_at.push(x[0]);
        Ok((x[0] - 1000.5).powi(2))
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = 2.0 * (x[0] - 1000.5);
        Ok(())
    }
    fn constraints(&mut self, _x: &[f64], _g: &mut [f64]) -> Result<(), EvalError> {
        Ok(())
    }
    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        (vec![], vec![])
    }
    fn jacobian_values(&mut self, _x: &[f64], _v: &mut [f64]) -> Result<(), EvalError> {
        Ok(())
    }
    fn hessian_structure(&self) -> Option<(Vec<usize>, Vec<usize>)> {
        Some((vec![0], vec![0]))
    }
    fn hessian_values(
        &mut self,
        _x: &[f64],
        of: f64,
        _l: &[f64],
        v: &mut [f64],
    ) -> Result<(), EvalError> {
        v[0] = 2.0 * of;
        Ok(())
    }
}

#[test]
fn a_variables_offset_is_what_the_interior_point_sees() {
    // IPOPT pushes a start on a bound inside by bound_push·max(1, |bound|) (its bound is also
    // relaxed by 1e-8 of that): 0.01·1000 = 10 unshifted, 0.01 once the offset −1000 puts the
    // bound at 0
    let mut plain = FarBound {
        adder: 0.0,
        evaluated_at: Vec::new(),
    };
    let mut shifted = FarBound {
        adder: -1000.0,
        evaluated_at: Vec::new(),
    };
    let a = solve(&mut plain, IpmSettings::default());
    let b = solve(&mut shifted, IpmSettings::default());
    for (r, p) in [(&a, &plain), (&b, &shifted)] {
        assert_eq!(r.status, Status::Converged, "{}", r.message);
        assert!((r.point.x[0] - 1000.5).abs() < 1e-7, "{:?}", r.point.x);
        // every point the problem saw is in its own variables, inside its bound
        assert!(
            p.evaluated_at.iter().all(|&x| x >= 1000.0),
            "{:?}",
            p.evaluated_at
        );
    }
    // the first evaluation is the start as given (for the scaling), the second the pushed one
    for (p, want) in [(&plain, 1010.0), (&shifted, 1000.01)] {
        assert_eq!(p.evaluated_at[0], 1000.0, "{:?}", p.evaluated_at);
        assert!(
            (p.evaluated_at[1] - want).abs() < 1e-6,
            "{:?}",
            p.evaluated_at
        );
    }
}

#[test]
fn hs071_with_offsets_and_scalers_reaches_its_optimum() {
    let r = solve(
        &mut Hs071Variant::offset_and_scaled(),
        IpmSettings::default(),
    );
    assert_eq!(r.status, Status::Converged, "{}", r.message);
    assert!((r.point.objective - 17.014017140224134).abs() < 1e-6);
    let want = [1.0, 4.7429994, 3.8211503, 1.3794082];
    for (a, b) in r.point.x.iter().zip(want) {
        assert!((a - b).abs() < 1e-6, "{:?}", r.point.x);
    }
    assert_eq!(r.multipliers.len(), 2);
}
