//! The nonlinear program every driver poses and every optimizer consumes.
//!
//! ```text
//! minimize    f(x)
//! subject to  x_lower <= x <= x_upper
//!             g_lower <= g(x) <= g_upper     (g_lower == g_upper is an equality)
//! ```
//!
//! Bounds use `f64::INFINITY` / `f64::NEG_INFINITY` for "none". The constraint Jacobian is sparse,
//! given once as a structure (row, column pairs) and then as values in that order, in the manner of
//! IPOPT's TNLP. Evaluations may fail (a component returned NaN, a coupling solve broke down): the
//! optimizer then backs off its step or stops, keeping the best point found.

use crate::error::EvalError;

/// Scaling the optimizer applies to the problem it sees (OpenMDAO's `ref`/`ref0` in the form
/// `scaled = (value + adder) * scaler`).
#[derive(Clone, Debug, PartialEq)]
pub struct NlpScaling {
    /// Per design variable: multiplier.
    pub x_scaler: Vec<f64>,
    /// Per design variable: added before the multiplier.
    pub x_adder: Vec<f64>,
    /// Objective multiplier.
    pub f_scaler: f64,
    /// Per constraint: multiplier.
    pub g_scaler: Vec<f64>,
    /// Per constraint: added before the multiplier, to the value and its bounds alike. An
    /// active-set method sees the same subproblems with or without it; to an interior point it
    /// moves the bound a slack is pushed off, by a fraction of the bound's size (`ipm` applies it).
    pub g_adder: Vec<f64>,
}

impl NlpScaling {
    /// No scaling for `n` variables and `m` constraints.
    pub fn identity(n: usize, m: usize) -> Self {
        Self {
            x_scaler: vec![1.0; n],
            x_adder: vec![0.0; n],
            f_scaler: 1.0,
            g_scaler: vec![1.0; m],
            g_adder: vec![0.0; m],
        }
    }
}

/// Multipliers of a previous solve, for a warm start.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Duals {
    /// Constraint multipliers, length m.
    pub lambda: Vec<f64>,
    /// Lower-bound multipliers of x (≥ 0), length n.
    pub z_lower: Vec<f64>,
    /// Upper-bound multipliers of x (≥ 0), length n.
    pub z_upper: Vec<f64>,
}

/// A nonlinear program with a sparse constraint Jacobian and, optionally, a sparse Hessian of
/// the Lagrangian `σ ∇²f + Σ λᵢ ∇²gᵢ`.
pub trait Nlp {
    /// Number of variables `n`.
    fn num_variables(&self) -> usize;
    /// Number of constraints `m`.
    fn num_constraints(&self) -> usize;
    /// Lower and upper bounds on x, each of length n.
    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>);
    /// Lower and upper bounds on g(x), each of length m.
    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>);
    /// The starting point, length n.
    fn initial_point(&self) -> Vec<f64>;
    /// Scaling to apply; identity unless the problem declares one.
    fn scaling(&self) -> NlpScaling {
        NlpScaling::identity(self.num_variables(), self.num_constraints())
    }
    /// Objective value f(x).
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError>;
    /// Gradient of f, written into `grad` (length n).
    fn gradient(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError>;
    /// Constraint values g(x), written into `g` (length m).
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError>;
    /// The Jacobian's nonzero positions as (rows, cols), fixed for the problem's life.
    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>);
    /// The Jacobian's values at x, in the order of [`Nlp::jacobian_structure`].
    fn jacobian_values(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError>;
    /// The Hessian of the Lagrangian's nonzeros in the lower triangle (row ≥ column), or `None`
    /// when the problem has no exact second derivatives (optimizers then use quasi-Newton).
    fn hessian_structure(&self) -> Option<(Vec<usize>, Vec<usize>)> {
        None
    }
    /// Values of `σ ∇²f(x) + Σ λᵢ ∇²gᵢ(x)` in the order of [`Nlp::hessian_structure`].
    fn hessian_values(
        &mut self,
        _x: &[f64],
        _objective_factor: f64,
        _lambda: &[f64],
        _values: &mut [f64],
    ) -> Result<(), EvalError> {
        Err(EvalError::new("", "this problem has no exact Hessian"))
    }
    /// Multipliers to warm-start from, if the problem keeps them.
    fn initial_duals(&self) -> Option<Duals> {
        None
    }
    /// Names of the variables (for tables and reports); defaults to `x[i]`.
    fn variable_names(&self) -> Vec<String> {
        (0..self.num_variables())
            .map(|i| format!("x[{i}]"))
            .collect()
    }
    /// Names of the constraints; defaults to `g[i]`.
    fn constraint_names(&self) -> Vec<String> {
        (0..self.num_constraints())
            .map(|i| format!("g[{i}]"))
            .collect()
    }
}

/// Fills a dense row-major `m × n` matrix from a sparse Jacobian (for small dense optimizers).
pub fn dense_jacobian(
    m: usize,
    n: usize,
    rows: &[usize],
    cols: &[usize],
    values: &[f64],
) -> Vec<f64> {
    let mut dense = vec![0.0; m * n];
    for ((&r, &c), &v) in rows.iter().zip(cols).zip(values) {
        dense[r * n + c] += v;
    }
    dense
}
