//! One ATC element's NLP: its own optimization (MDF over its analysis) plus the augmented
//! Lagrangian penalty `φ(c) = vᵀc + ‖w ∘ c‖²` on every inconsistency `c = t − r` it takes part
//! in: as a parent, over its targets `t` with its children's responses `r` held; as a child,
//! over its responses `r` with its parent's targets `t` held.

use crate::driver::MdfProblem;
use crate::error::EvalError;
use crate::nlp::{Nlp, NlpScaling};

/// Where a penalized quantity lives in the element's NLP.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Place {
    /// Variables `x[start..start + size]`.
    Variables(usize),
    /// Rows `start..` of the inner problem's monitored outputs (after its constraints).
    Rows(usize),
}

/// One penalized link: `c = t − r`, of which this element moves one side.
#[derive(Clone, Debug)]
pub(super) struct Penalty {
    /// The side this element moves.
    pub place: Place,
    /// `true` when it moves the target (it is the parent), `false` for the response.
    pub moves_target: bool,
    /// The other side's values, held.
    pub other: Vec<f64>,
    /// Multipliers.
    pub v: Vec<f64>,
    /// Weights.
    pub w: Vec<f64>,
}

impl Penalty {
    /// `c` from this side's values.
    fn inconsistency(&self, mine: &[f64]) -> Vec<f64> {
        mine.iter()
            .zip(&self.other)
            .map(|(&m, &o)| if self.moves_target { m - o } else { o - m })
            .collect()
    }
}

/// The element NLP.
pub(super) struct ElementNlp<'a> {
    pub inner: MdfProblem<'a>,
    /// The inner objective's weight (0 when the element has none of its own).
    pub objective_weight: f64,
    /// Constraint rows of the element (the inner problem's first rows; the rest are monitored).
    pub constraints: usize,
    /// Free target variables, beyond the inner problem's: (lower, upper, start value).
    pub extra: Vec<(f64, f64, f64)>,
    pub penalties: Vec<Penalty>,
}

impl ElementNlp<'_> {
    fn n_inner(&self) -> usize {
        self.inner.num_variables()
    }

    /// Values of one penalized side at `x` (the inner rows must be evaluated in `g`).
    fn side(&self, p: &Penalty, x: &[f64], g: &[f64]) -> Vec<f64> {
        let n = p.other.len();
        match p.place {
            Place::Variables(s) => x[s..s + n].to_vec(),
            Place::Rows(s) => g[self.constraints + s..self.constraints + s + n].to_vec(),
        }
    }

    fn inner_rows(&mut self, x: &[f64]) -> Result<Vec<f64>, EvalError> {
        let mut g = vec![0.0; self.inner.num_constraints()];
        let n = self.n_inner();
        self.inner.constraints(&x[..n], &mut g)?;
        Ok(g)
    }

    /// The penalty's value at `x`.
    pub fn penalty(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        let g = self.inner_rows(x)?;
        Ok(self
            .penalties
            .iter()
            .map(|p| {
                let c = p.inconsistency(&self.side(p, x, &g));
                c.iter()
                    .zip(&p.v)
                    .zip(&p.w)
                    .map(|((c, v), w)| v * c + (w * c) * (w * c))
                    .sum::<f64>()
            })
            .sum())
    }
}

impl Nlp for ElementNlp<'_> {
    fn num_variables(&self) -> usize {
        self.n_inner() + self.extra.len()
    }

    fn num_constraints(&self) -> usize {
        self.constraints
    }

    fn variable_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let (mut lower, mut upper) = self.inner.variable_bounds();
        lower.extend(self.extra.iter().map(|e| e.0));
        upper.extend(self.extra.iter().map(|e| e.1));
        (lower, upper)
    }

    fn constraint_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let (mut lower, mut upper) = self.inner.constraint_bounds();
        lower.truncate(self.constraints);
        upper.truncate(self.constraints);
        (lower, upper)
    }

    fn initial_point(&self) -> Vec<f64> {
        let mut x = self.inner.initial_point();
        x.extend(self.extra.iter().map(|e| e.2));
        x
    }

    fn scaling(&self) -> NlpScaling {
        NlpScaling::identity(self.num_variables(), self.constraints)
    }

    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        let n = self.n_inner();
        let f = self.inner.objective(&x[..n])?;
        Ok(self.objective_weight * f + self.penalty(x)?)
    }

    fn gradient(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError> {
        let n = self.n_inner();
        grad.fill(0.0);
        self.inner.gradient(&x[..n], &mut grad[..n])?;
        for v in grad[..n].iter_mut() {
            *v *= self.objective_weight;
        }
        let g = self.inner_rows(x)?;
        let rows = self.inner.num_constraints();
        let mut jac = vec![0.0; rows * n];
        if self
            .penalties
            .iter()
            .any(|p| matches!(p.place, Place::Rows(_)))
        {
            self.inner.jacobian_values(&x[..n], &mut jac)?;
        }
        for p in &self.penalties {
            let c = p.inconsistency(&self.side(p, x, &g));
            // dφ/dc, then dc/d(own side) = +1 for a target, −1 for a response
            let sign = if p.moves_target { 1.0 } else { -1.0 };
            for (k, ((c, v), w)) in c.iter().zip(&p.v).zip(&p.w).enumerate() {
                let d = sign * (v + 2.0 * w * w * c);
                match p.place {
                    Place::Variables(s) => grad[s + k] += d,
                    Place::Rows(s) => {
                        let row = self.constraints + s + k;
                        for j in 0..n {
                            grad[j] += d * jac[row * n + j];
                        }
                    }
                }
            }
        }
        Ok(())
    }

    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        let all = self.inner_rows(x)?;
        g.copy_from_slice(&all[..self.constraints]);
        Ok(())
    }

    fn jacobian_structure(&self) -> (Vec<usize>, Vec<usize>) {
        let n = self.n_inner();
        let rows = (0..self.constraints)
            .flat_map(|i| std::iter::repeat_n(i, n))
            .collect();
        let cols = (0..self.constraints).flat_map(|_| 0..n).collect();
        (rows, cols)
    }

    fn jacobian_values(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError> {
        let n = self.n_inner();
        let mut jac = vec![0.0; self.inner.num_constraints() * n];
        self.inner.jacobian_values(&x[..n], &mut jac)?;
        values.copy_from_slice(&jac[..self.constraints * n]);
        Ok(())
    }
}
