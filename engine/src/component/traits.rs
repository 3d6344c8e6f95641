//! The user-facing component traits and the erased trait the engine drives.

use super::io::{Inputs, Io, Outputs};
use super::sparsity::Pattern;
use crate::scalar::Scalar;

/// A component evaluation that could not produce a result (an inner solve failed, an input is
/// outside the model's validity range). The engine adds the component's name and inputs.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct ComputeError {
    /// What went wrong.
    pub message: String,
}

impl ComputeError {
    /// An error with a message.
    pub fn new(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
        }
    }
}

impl From<String> for ComputeError {
    fn from(message: String) -> Self {
        Self { message }
    }
}

/// A discipline that computes its outputs directly from its inputs.
///
/// ```
/// use solstice_engine::prelude::*;
///
/// /// y = a·x², vectorized: element i of y depends on element i of x only.
/// struct Square { n: usize, a: f64, x: Option<Input>, y: Option<Output> }
///
/// impl ExplicitComponent for Square {
///     fn setup(&mut self, io: &mut Io) {
///         let x = io.add_input("x", VarSpec::vector(self.n, 1.0).units("m"));
///         let y = io.add_output("y", VarSpec::vector(self.n, 0.0).units("m*m"));
///         io.declare_partials(y, x, Sparsity::Diagonal);
///         (self.x, self.y) = (Some(x), Some(y));
///     }
///     fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
///         let (x, y) = (self.x.unwrap(), self.y.unwrap());
///         for (yk, &xk) in o[y].iter_mut().zip(&i[x]) {
///             *yk = xk * xk * self.a;
///         }
///         Ok(())
///     }
/// }
///
/// let mut d = AutoDiff::explicit(Square { n: 1000, a: 3.0, x: None, y: None }).unwrap();
/// assert_eq!(d.dual_passes(), 1); // diagonal: one pass whatever n is
/// let x = vec![2.0; 1000];
/// let mut jac = vec![0.0; d.pattern().nnz()];
/// d.linearize(&x, &[], &mut jac).unwrap();
/// assert_eq!(jac[0], 12.0);
/// ```
pub trait ExplicitComponent: Send + 'static {
    /// Declares inputs, outputs and partials, keeping the handles.
    fn setup(&mut self, io: &mut Io);
    /// Writes outputs from inputs, generically over the scalar.
    fn compute<S: Scalar>(
        &self,
        inputs: &Inputs<S>,
        outputs: &mut Outputs<S>,
    ) -> Result<(), ComputeError>;

    /// Whether the second derivatives should come from one vector pass over every colour pair
    /// (num-dual's `Dual2SVec64`) instead of one hyper-dual pass per pair. `false` by default:
    /// for compiled physics the hyper-dual passes' lighter arithmetic wins. A component whose
    /// every run carries a fixed cost that does not depend on the seeds (an interpreter's
    /// dispatch, as `expr` has) says `true`; up to eight colours are served, more keep the
    /// hyper-dual passes. The two give the same Hessian up to rounding.
    fn hessian_in_one_pass(&self) -> bool {
        false
    }
}

/// A discipline defined by residuals `R(inputs, states) = 0`, one residual per state element.
pub trait ImplicitComponent: Send + 'static {
    /// Declares inputs, states (as outputs) and partials, keeping the handles.
    fn setup(&mut self, io: &mut Io);
    /// Writes the residuals (laid out like the states) from inputs and states.
    fn residual<S: Scalar>(
        &self,
        inputs: &Inputs<S>,
        states: &Inputs<S>,
        residuals: &mut Outputs<S>,
    ) -> Result<(), ComputeError>;
    /// Residual tolerance (max norm) of the component's own Newton solve.
    fn tolerance(&self) -> f64 {
        1e-12
    }
    /// Iteration limit of the component's own Newton solve.
    fn max_iterations(&self) -> usize {
        50
    }
}

/// Whether a discipline computes outputs or holds residuals.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Outputs computed from inputs.
    Explicit,
    /// States defined by residuals.
    Implicit,
}

/// The erased, object-safe discipline the engine drives (evaluations in `f64`).
///
/// Partials are in the discipline's natural form, on [`Discipline::pattern`]: rows are outputs
/// (residuals); columns are inputs, then, for an implicit discipline, states.
/// Explicit: `∂f/∂x`. Implicit: `∂R/∂x` and `∂R/∂y`.
pub trait Discipline: Send {
    /// The declared variables.
    fn io(&self) -> &Io;
    /// Explicit or implicit.
    fn kind(&self) -> Kind;
    /// The partials' pattern and its column colouring.
    fn pattern(&self) -> &Pattern;
    /// Dual passes one linearization takes (the colour count).
    fn dual_passes(&self) -> usize {
        self.pattern().colours
    }
    /// Explicit: writes `outputs = f(inputs)`. Implicit: solves `R = 0` for the states, starting
    /// from the values in `outputs`.
    fn solve(&mut self, inputs: &[f64], outputs: &mut [f64]) -> Result<(), ComputeError>;
    /// Residuals: explicit `outputs − f(inputs)`, implicit `R(inputs, outputs)`.
    fn residuals(
        &mut self,
        inputs: &[f64],
        outputs: &[f64],
        residuals: &mut [f64],
    ) -> Result<(), ComputeError>;
    /// Lower-triangle pattern of second derivatives in the column space of
    /// [`Discipline::pattern`], or `None` when the discipline cannot give them.
    fn hessian_pattern(&self) -> Option<&super::HessianPattern> {
        None
    }
    /// Limits the second derivatives to pairs of the columns marked in `columns`, in the rows
    /// (outputs, or residuals) marked in `rows`: the caller holds the other columns constant and
    /// gives the other rows zero weight, so their second derivatives would be computed and thrown
    /// away. The [`Discipline::hessian_pattern`] then covers only what is left. It replans from
    /// the whole pattern each time; call it before reading the pattern. A discipline without the
    /// notion ignores it.
    fn restrict_second_order(&mut self, _columns: &[bool], _rows: &[bool]) {}
    /// Limits the first derivatives to the columns marked in `columns`: the caller holds the
    /// other columns constant (OpenMDAO's relevance), so their partials are written as zero
    /// and cost no dual passes. The pattern is unchanged, so the values keep their layout. A
    /// discipline without the notion ignores it and computes them all.
    fn restrict_first_order(&mut self, _columns: &[bool]) {}
    /// Asks that each linearization also keep the unweighted second derivatives at its inputs,
    /// from the same passes, so that a [`Discipline::weighted_hessian`] at those inputs only
    /// weighs them. An interior point asks for the Jacobian and then the Hessian at every
    /// iterate; a caller that never asks for Hessians leaves it off, since second-order
    /// passes cost more than first-order ones. A discipline without the notion ignores it.
    fn fuse_second_order(&mut self, _on: bool) {}
    /// Hyper-dual passes one weighted Hessian takes.
    fn second_order_passes(&self) -> usize {
        0
    }
    /// `Σᵢ wᵢ ∇² rᵢ` over the columns, where `r` is the outputs `f(x)` (explicit) or the residuals
    /// (implicit), in the order of [`Discipline::hessian_pattern`].
    fn weighted_hessian(
        &mut self,
        _inputs: &[f64],
        _outputs: &[f64],
        _weights: &[f64],
        _values: &mut [f64],
    ) -> Result<(), ComputeError> {
        Err(ComputeError::new(
            "this discipline has no second derivatives",
        ))
    }
    /// Partials at (inputs, outputs), values in the order of [`Discipline::pattern`].
    fn linearize(
        &mut self,
        inputs: &[f64],
        outputs: &[f64],
        values: &mut [f64],
    ) -> Result<(), ComputeError>;
}
