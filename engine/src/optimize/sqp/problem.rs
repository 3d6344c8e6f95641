//! The problem as the SQP iteration sees it: scaled variables, objective and constraints, with
//! every constraint side turned into a *row* `c_r(x) <= 0` (or `= 0` for an equality).
//!
//! Scaled quantities follow [`NlpScaling`](crate::nlp::NlpScaling): `x̃ = (x + adder)·scaler`,
//! `f̃ = f·f_scaler`, `g̃ = g·g_scaler`. A negative scaler swaps the bounds it scales.

use crate::error::EvalError;
use crate::nlp::{dense_jacobian, Nlp};
use crate::optimize::Point;

/// A distance to a bound (relative to `max(1, |bound|)`) under which an iterate sits on it.
const ON_BOUND: f64 = 1e-9;

/// Which side of a constraint a row stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum RowKind {
    /// `g̃ - b = 0`.
    Equality,
    /// `g̃ - b <= 0`.
    Upper,
    /// `b - g̃ <= 0`.
    Lower,
}

/// One linearizable condition of the scaled problem.
#[derive(Clone, Copy, Debug)]
pub(super) struct Row {
    /// The constraint it belongs to.
    pub con: usize,
    /// The side.
    pub kind: RowKind,
    /// The scaled bound.
    pub bound: f64,
}

impl Row {
    /// +1 when the row grows with g̃, -1 when it shrinks.
    pub fn sign(&self) -> f64 {
        if self.kind == RowKind::Lower {
            -1.0
        } else {
            1.0
        }
    }

    /// How far a row value `c` is from being satisfied.
    pub fn violation(&self, c: f64) -> f64 {
        match self.kind {
            RowKind::Equality => c.abs(),
            _ => c.max(0.0),
        }
    }
}

/// Evaluation counters.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Counter {
    /// Objective (and constraint) evaluations.
    pub functions: usize,
    /// Gradient (and Jacobian) evaluations.
    pub gradients: usize,
}

/// Values of the problem at one point.
#[derive(Clone, Debug)]
pub(super) struct Values {
    /// Scaled variables.
    pub xs: Vec<f64>,
    /// Unscaled variables.
    pub x: Vec<f64>,
    /// Unscaled objective.
    pub f: f64,
    /// Unscaled constraints.
    pub g: Vec<f64>,
    /// Scaled objective.
    pub fs: f64,
    /// Row values `c_r`.
    pub c: Vec<f64>,
    /// ℓ1 sum of the row violations (scaled).
    pub violation: f64,
    /// Largest constraint or bound violation (unscaled).
    pub max_violation: f64,
}

/// Derivatives of the scaled problem at one point.
#[derive(Clone, Debug)]
pub(super) struct Derivatives {
    /// ∇f̃ with respect to x̃.
    pub grad: Vec<f64>,
    /// Dense row-major `m × n` Jacobian of g̃ with respect to x̃.
    pub jac: Vec<f64>,
    /// Dense row-major `rows × n` gradients of the row values.
    pub rows: Vec<f64>,
}

/// The scaled problem.
#[derive(Clone, Debug)]
pub(super) struct Scaled {
    /// Number of variables.
    pub n: usize,
    /// Number of constraints.
    pub m: usize,
    x_scaler: Vec<f64>,
    x_adder: Vec<f64>,
    /// Objective scaler.
    pub f_scaler: f64,
    /// Constraint scalers.
    pub g_scaler: Vec<f64>,
    x_lower: Vec<f64>,
    x_upper: Vec<f64>,
    g_lower: Vec<f64>,
    g_upper: Vec<f64>,
    /// Scaled lower bounds of x̃.
    pub lower: Vec<f64>,
    /// Scaled upper bounds of x̃.
    pub upper: Vec<f64>,
    /// The constraint rows.
    pub rows: Vec<Row>,
    jac_rows: Vec<usize>,
    jac_cols: Vec<usize>,
}

fn check_len(what: &str, len: usize, expected: usize) -> Result<(), String> {
    if len == expected {
        Ok(())
    } else {
        Err(format!("{what} has length {len}, expected {expected}"))
    }
}

fn check_bounds(what: &str, lower: &[f64], upper: &[f64]) -> Result<(), String> {
    for (i, (&l, &u)) in lower.iter().zip(upper).enumerate() {
        if l.is_nan() || u.is_nan() || l > u || l == f64::INFINITY || u == f64::NEG_INFINITY {
            return Err(format!(
                "{what} {i} has unusable bounds [{l}, {u}] (expected lower <= upper, no NaN)"
            ));
        }
    }
    Ok(())
}

fn check_scaler(what: &str, value: f64) -> Result<(), String> {
    if value.is_finite() && value != 0.0 {
        Ok(())
    } else {
        Err(format!("{what} must be finite and nonzero, found {value}"))
    }
}

fn scaled_interval(l: f64, u: f64, adder: f64, scaler: f64) -> (f64, f64) {
    let (a, b) = ((l + adder) * scaler, (u + adder) * scaler);
    if scaler < 0.0 {
        (b, a)
    } else {
        (a, b)
    }
}

fn not_finite(what: &str) -> EvalError {
    EvalError::new("", format!("the {what} is not finite (NaN or infinity)"))
}

impl Scaled {
    /// Reads sizes, bounds, scaling and Jacobian structure, checking that they agree.
    pub fn new(nlp: &dyn Nlp) -> Result<Self, String> {
        let (n, m) = (nlp.num_variables(), nlp.num_constraints());
        let (x_lower, x_upper) = nlp.variable_bounds();
        check_len("the variables' lower bounds", x_lower.len(), n)?;
        check_len("the variables' upper bounds", x_upper.len(), n)?;
        check_bounds("variable", &x_lower, &x_upper)?;
        let (g_lower, g_upper) = nlp.constraint_bounds();
        check_len("the constraints' lower bounds", g_lower.len(), m)?;
        check_len("the constraints' upper bounds", g_upper.len(), m)?;
        check_bounds("constraint", &g_lower, &g_upper)?;
        let scaling = nlp.scaling();
        check_len("x_scaler", scaling.x_scaler.len(), n)?;
        check_len("x_adder", scaling.x_adder.len(), n)?;
        check_len("g_scaler", scaling.g_scaler.len(), m)?;
        for (i, (&s, &a)) in scaling.x_scaler.iter().zip(&scaling.x_adder).enumerate() {
            check_scaler(&format!("x_scaler[{i}]"), s)?;
            if !a.is_finite() {
                return Err(format!("x_adder[{i}] must be finite, found {a}"));
            }
        }
        check_scaler("f_scaler", scaling.f_scaler)?;
        for (i, &s) in scaling.g_scaler.iter().enumerate() {
            check_scaler(&format!("g_scaler[{i}]"), s)?;
        }
        let (jac_rows, jac_cols) = nlp.jacobian_structure();
        check_len("the Jacobian's column list", jac_cols.len(), jac_rows.len())?;
        if let Some((k, (&r, &c))) = jac_rows
            .iter()
            .zip(&jac_cols)
            .enumerate()
            .find(|(_, (&r, &c))| r >= m || c >= n)
        {
            return Err(format!(
                "Jacobian entry {k} at ({r}, {c}) lies outside the {m} × {n} matrix"
            ));
        }
        let mut lower = Vec::with_capacity(n);
        let mut upper = Vec::with_capacity(n);
        for j in 0..n {
            let (l, u) = scaled_interval(
                x_lower[j],
                x_upper[j],
                scaling.x_adder[j],
                scaling.x_scaler[j],
            );
            lower.push(l);
            upper.push(u);
        }
        let mut rows = Vec::new();
        for i in 0..m {
            let (l, u) = scaled_interval(g_lower[i], g_upper[i], 0.0, scaling.g_scaler[i]);
            if g_lower[i] == g_upper[i] {
                rows.push(Row {
                    con: i,
                    kind: RowKind::Equality,
                    bound: l,
                });
                continue;
            }
            if l.is_finite() {
                rows.push(Row {
                    con: i,
                    kind: RowKind::Lower,
                    bound: l,
                });
            }
            if u.is_finite() {
                rows.push(Row {
                    con: i,
                    kind: RowKind::Upper,
                    bound: u,
                });
            }
        }
        Ok(Self {
            n,
            m,
            x_scaler: scaling.x_scaler,
            x_adder: scaling.x_adder,
            f_scaler: scaling.f_scaler,
            g_scaler: scaling.g_scaler,
            x_lower,
            x_upper,
            g_lower,
            g_upper,
            lower,
            upper,
            rows,
            jac_rows,
            jac_cols,
        })
    }

    /// Unscaled → scaled variables.
    pub fn scale_x(&self, x: &[f64]) -> Vec<f64> {
        x.iter()
            .zip(self.x_adder.iter().zip(&self.x_scaler))
            .map(|(&x, (&a, &s))| (x + a) * s)
            .collect()
    }

    /// Scaled → unscaled variables, kept inside the unscaled bounds against rounding.
    pub fn unscale_x(&self, xs: &[f64]) -> Vec<f64> {
        (0..self.n)
            .map(|j| {
                let x = xs[j] / self.x_scaler[j] - self.x_adder[j];
                x.max(self.x_lower[j]).min(self.x_upper[j])
            })
            .collect()
    }

    /// Moves scaled variables into their bounds, snapping those within rounding of a bound onto it.
    pub fn project(&self, xs: &mut [f64]) {
        for ((x, &l), &u) in xs.iter_mut().zip(&self.lower).zip(&self.upper) {
            if l.is_finite() && (*x - l).abs() <= ON_BOUND * l.abs().max(1.0) {
                *x = l;
            }
            if u.is_finite() && (*x - u).abs() <= ON_BOUND * u.abs().max(1.0) {
                *x = u;
            }
            *x = x.max(l).min(u);
        }
    }

    /// Row values at scaled constraints `gs`.
    fn row_values(&self, gs: &[f64]) -> Vec<f64> {
        self.rows
            .iter()
            .map(|r| r.sign() * (gs[r.con] - r.bound))
            .collect()
    }

    /// ℓ1 violation of row values.
    pub fn l1_violation(&self, c: &[f64]) -> f64 {
        self.rows.iter().zip(c).map(|(r, &c)| r.violation(c)).sum()
    }

    /// Largest violation of the unscaled constraints and bounds.
    fn max_violation(&self, x: &[f64], g: &[f64]) -> f64 {
        let mut worst: f64 = 0.0;
        for (j, &x) in x.iter().enumerate() {
            worst = worst.max(self.x_lower[j] - x).max(x - self.x_upper[j]);
        }
        for (i, &g) in g.iter().enumerate() {
            let (l, u) = (self.g_lower[i], self.g_upper[i]);
            worst = worst.max(if l == u {
                (g - l).abs()
            } else {
                (l - g).max(g - u)
            });
        }
        worst
    }

    /// Evaluates objective and constraints at scaled variables `xs` (already within bounds).
    pub fn evaluate(
        &self,
        nlp: &mut dyn Nlp,
        xs: &[f64],
        counter: &mut Counter,
    ) -> Result<Values, EvalError> {
        let x = self.unscale_x(xs);
        counter.functions += 1;
        let f = nlp.objective(&x)?;
        if !f.is_finite() {
            return Err(not_finite("objective"));
        }
        let mut g = vec![0.0; self.m];
        if self.m > 0 {
            nlp.constraints(&x, &mut g)?;
        }
        if g.iter().any(|v| !v.is_finite()) {
            return Err(not_finite("constraint vector"));
        }
        let gs: Vec<f64> = g.iter().zip(&self.g_scaler).map(|(g, s)| g * s).collect();
        let c = self.row_values(&gs);
        Ok(Values {
            xs: xs.to_vec(),
            violation: self.l1_violation(&c),
            max_violation: self.max_violation(&x, &g),
            fs: f * self.f_scaler,
            x,
            f,
            g,
            c,
        })
    }

    /// Evaluates the scaled gradient, Jacobian and row gradients at unscaled variables `x`.
    pub fn derivatives(
        &self,
        nlp: &mut dyn Nlp,
        x: &[f64],
        counter: &mut Counter,
    ) -> Result<Derivatives, EvalError> {
        let n = self.n;
        counter.gradients += 1;
        let mut grad = vec![0.0; n];
        nlp.gradient(x, &mut grad)?;
        if grad.iter().any(|v| !v.is_finite()) {
            return Err(not_finite("objective gradient"));
        }
        let mut values = vec![0.0; self.jac_rows.len()];
        if !values.is_empty() {
            nlp.jacobian_values(x, &mut values)?;
        }
        if values.iter().any(|v| !v.is_finite()) {
            return Err(not_finite("constraint Jacobian"));
        }
        let mut jac = dense_jacobian(self.m, n, &self.jac_rows, &self.jac_cols, &values);
        for (j, g) in grad.iter_mut().enumerate() {
            *g *= self.f_scaler / self.x_scaler[j];
        }
        for i in 0..self.m {
            for j in 0..n {
                jac[i * n + j] *= self.g_scaler[i] / self.x_scaler[j];
            }
        }
        let mut rows = vec![0.0; self.rows.len() * n];
        for (r, row) in self.rows.iter().enumerate() {
            for j in 0..n {
                rows[r * n + j] = row.sign() * jac[row.con * n + j];
            }
        }
        Ok(Derivatives { grad, jac, rows })
    }

    /// The unscaled point of some values.
    pub fn point(&self, v: &Values) -> Point {
        Point {
            x: v.x.clone(),
            objective: v.f,
            constraints: v.g.clone(),
            max_violation: v.max_violation,
        }
    }
}
