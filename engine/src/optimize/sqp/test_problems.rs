//! Small problems with known solutions, each a struct implementing [`Nlp`], for the tests.

use crate::error::EvalError;
use crate::nlp::{Nlp, NlpScaling};

const INF: f64 = f64::INFINITY;

/// Dense Jacobian structure, row-major.
fn dense(m: usize, n: usize) -> (Vec<usize>, Vec<usize>) {
    (0..m * n).map(|k| (k / n, k % n)).unzip()
}

/// Hock–Schittkowski 71; `scaled` declares x_scaler = 10 and f_scaler = 0.01.
#[derive(Default)]
pub(crate) struct Hs071 {
    pub scaled: bool,
}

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
        (vec![25.0, 40.0], vec![INF, 40.0])
    }
    fn initial_point(&self) -> Vec<f64> {
        vec![1.0, 5.0, 5.0, 1.0]
    }
    fn scaling(&self) -> NlpScaling {
        let mut s = NlpScaling::identity(4, 2);
        if self.scaled {
            s.x_scaler = vec![10.0; 4];
            s.f_scaler = 0.01;
        }
        s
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
        dense(2, 4)
    }
    fn jacobian_values(&mut self, x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        v[0] = x[1] * x[2] * x[3];
        v[1] = x[0] * x[2] * x[3];
        v[2] = x[0] * x[1] * x[3];
        v[3] = x[0] * x[1] * x[2];
        for j in 0..4 {
            v[4 + j] = 2.0 * x[j];
        }
        Ok(())
    }
}

/// Hock–Schittkowski 35: a convex quadratic with one linear inequality, x >= 0.
pub(crate) struct Hs035;

impl Nlp for Hs035 {
    fn num_variables(&self) -> usize {
        3
    }
    fn num_constraints(&self) -> usize {
        1
    }
    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![0.0; 3], vec![INF; 3])
    }
    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![-INF], vec![3.0])
    }
    fn initial_point(&self) -> Vec<f64> {
        vec![0.5; 3]
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        let [a, b, c] = [x[0], x[1], x[2]];
        Ok(9.0 - 8.0 * a - 6.0 * b - 4.0 * c
            + 2.0 * a * a
            + 2.0 * b * b
            + c * c
            + 2.0 * a * b
            + 2.0 * a * c)
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = -8.0 + 4.0 * x[0] + 2.0 * x[1] + 2.0 * x[2];
        g[1] = -6.0 + 4.0 * x[1] + 2.0 * x[0];
        g[2] = -4.0 + 2.0 * x[2] + 2.0 * x[0];
        Ok(())
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = x[0] + x[1] + 2.0 * x[2];
        Ok(())
    }
    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        dense(1, 3)
    }
    fn jacobian_values(&mut self, _x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        v.copy_from_slice(&[1.0, 1.0, 2.0]);
        Ok(())
    }
}

/// The 2-D Rosenbrock function, unconstrained, from (−1.2, 1).
pub(crate) struct Rosenbrock;

impl Nlp for Rosenbrock {
    fn num_variables(&self) -> usize {
        2
    }
    fn num_constraints(&self) -> usize {
        0
    }
    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![-INF; 2], vec![INF; 2])
    }
    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![], vec![])
    }
    fn initial_point(&self) -> Vec<f64> {
        vec![-1.2, 1.0]
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        Ok(100.0 * (x[1] - x[0] * x[0]).powi(2) + (1.0 - x[0]).powi(2))
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = -400.0 * x[0] * (x[1] - x[0] * x[0]) - 2.0 * (1.0 - x[0]);
        g[1] = 200.0 * (x[1] - x[0] * x[0]);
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
}

/// Minimize x² subject to x >= 2 and x <= 1 (two constraints on the same g = x).
pub(crate) struct Contradictory;

impl Nlp for Contradictory {
    fn num_variables(&self) -> usize {
        1
    }
    fn num_constraints(&self) -> usize {
        2
    }
    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![-INF], vec![INF])
    }
    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![2.0, -INF], vec![INF, 1.0])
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

/// Minimize (x − 5)² on [0, 10] from x = 1, where the model fails for x > 3.
#[derive(Default)]
pub(crate) struct Guarded {
    /// Evaluations that failed.
    pub failures: usize,
}

impl Guarded {
    fn check(&mut self, x: &[f64]) -> Result<(), EvalError> {
        if x[0] > 3.0 {
            self.failures += 1;
            let mut e = EvalError::new("guarded", "the model is undefined for x > 3");
            e.inputs.push(("x".into(), vec![x[0]]));
            return Err(e);
        }
        Ok(())
    }
}

impl Nlp for Guarded {
    fn num_variables(&self) -> usize {
        1
    }
    fn num_constraints(&self) -> usize {
        0
    }
    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![0.0], vec![10.0])
    }
    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![], vec![])
    }
    fn initial_point(&self) -> Vec<f64> {
        vec![1.0]
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        self.check(x)?;
        Ok((x[0] - 5.0).powi(2))
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        self.check(x)?;
        g[0] = 2.0 * (x[0] - 5.0);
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
}

/// The Sellar problem, MDF: variables (z1, z2, x); the coupling y1 ⇄ y2 is converged by
/// fixed-point iteration, totals come from the implicit function theorem.
pub(crate) struct Sellar;

/// Coupling variables and their totals with respect to (z1, z2, x).
struct Coupled {
    y1: f64,
    y2: f64,
    dy1: [f64; 3],
    dy2: [f64; 3],
}

fn sellar_solve(v: &[f64]) -> Result<Coupled, EvalError> {
    let (z1, z2, x) = (v[0], v[1], v[2]);
    let (mut y1, mut y2) = (1.0_f64, 1.0_f64);
    let mut converged = false;
    for _ in 0..200 {
        let n1 = z1 * z1 + z2 + x - 0.2 * y2;
        if n1 < 0.0 {
            return Err(EvalError::new("sellar.d2", "sqrt of a negative y1"));
        }
        let n2 = n1.sqrt() + z1 + z2;
        let change = (n1 - y1).abs().max((n2 - y2).abs());
        (y1, y2) = (n1, n2);
        if change <= 1e-14 * y1.abs().max(y2.abs()).max(1.0) {
            converged = true;
            break;
        }
    }
    if !converged || y1 <= 0.0 {
        return Err(EvalError::new("sellar", "the coupling did not converge"));
    }
    // R1 = y1 − z1² − z2 − x + 0.2 y2, R2 = y2 − √y1 − z1 − z2; dy/dv = −(∂R/∂y)⁻¹ ∂R/∂v.
    let (a, b, c, d) = (1.0, 0.2, -0.5 / y1.sqrt(), 1.0);
    let det = a * d - b * c;
    let r1 = [-2.0 * z1, -1.0, -1.0];
    let r2 = [-1.0, -1.0, 0.0];
    let mut dy1 = [0.0; 3];
    let mut dy2 = [0.0; 3];
    for k in 0..3 {
        dy1[k] = -(d * r1[k] - b * r2[k]) / det;
        dy2[k] = -(-c * r1[k] + a * r2[k]) / det;
    }
    Ok(Coupled { y1, y2, dy1, dy2 })
}

impl Nlp for Sellar {
    fn num_variables(&self) -> usize {
        3
    }
    fn num_constraints(&self) -> usize {
        2
    }
    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![-10.0, 0.0, 0.0], vec![10.0, 10.0, 10.0])
    }
    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![-INF; 2], vec![0.0; 2])
    }
    fn initial_point(&self) -> Vec<f64> {
        vec![5.0, 2.0, 1.0]
    }
    fn objective(&mut self, v: &[f64]) -> Result<f64, EvalError> {
        let s = sellar_solve(v)?;
        Ok(v[2] * v[2] + v[1] + s.y1 + (-s.y2).exp())
    }
    fn gradient(&mut self, v: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        let s = sellar_solve(v)?;
        let explicit = [0.0, 1.0, 2.0 * v[2]];
        for k in 0..3 {
            g[k] = explicit[k] + s.dy1[k] - (-s.y2).exp() * s.dy2[k];
        }
        Ok(())
    }
    fn constraints(&mut self, v: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        let s = sellar_solve(v)?;
        g[0] = 3.16 - s.y1;
        g[1] = s.y2 - 24.0;
        Ok(())
    }
    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        dense(2, 3)
    }
    fn jacobian_values(&mut self, v: &[f64], out: &mut [f64]) -> Result<(), EvalError> {
        let s = sellar_solve(v)?;
        for k in 0..3 {
            out[k] = -s.dy1[k];
            out[3 + k] = s.dy2[k];
        }
        Ok(())
    }
}
