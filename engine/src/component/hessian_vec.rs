//! All second-order colour pairs of an explicit component in one vector pass.
//!
//! The hyper-dual passes of [`super::hessian`] seed one pair of colours each, so a component
//! with `C` colours runs its code `C(C+1)/2` times, and every run repeats the work that does not
//! depend on the seeds: the interpreter's dispatch, each `sin` and `exp` of a value, the
//! branches. num-dual's `Dual2SVec64<C>` carries a whole gradient and Hessian in the `C`
//! colour directions, so one run gives every pair's `∂²rᵢ/∂a∂b` at once, read from the same
//! plan: the entry for pass `(a, b)` is the Hessian part's `(a, b)` element. The arithmetic is
//! about the same (a product costs `O(C²)` instead of `C(C+1)/2` products of four numbers); what
//! is saved is everything else. The colour count is a type parameter, so the sizes served are
//! listed (2 to 8); a component with more colours keeps the hyper-dual passes.

use super::hessian::Pass;
use super::io::{Inputs, Outputs};
use super::traits::{ComputeError, ExplicitComponent};
use nalgebra::{Const, U1};
use num_dual::{Derivative, Dual2SVec64};

/// Adds `Σᵢ wᵢ ∂²rᵢ` into `values` (laid out by the plan's entries) from one vector pass; `None`
/// when the colour count is not served (outside `2..=8`), leaving `values` untouched.
pub(crate) fn weighted_hessian<C: ExplicitComponent>(
    component: &C,
    inputs: &[f64],
    n_out: usize,
    seeds: &[Vec<usize>],
    passes: &[Pass],
    weights: &[f64],
    values: &mut [f64],
) -> Option<Result<(), ComputeError>> {
    let run = Run {
        inputs,
        n_out,
        seeds,
        passes,
        weights,
    };
    Some(match seeds.len() {
        2 => run.pass::<C, 2>(component, values),
        3 => run.pass::<C, 3>(component, values),
        4 => run.pass::<C, 4>(component, values),
        5 => run.pass::<C, 5>(component, values),
        6 => run.pass::<C, 6>(component, values),
        7 => run.pass::<C, 7>(component, values),
        8 => run.pass::<C, 8>(component, values),
        _ => return None,
    })
}

/// What one pass reads.
struct Run<'a> {
    inputs: &'a [f64],
    n_out: usize,
    seeds: &'a [Vec<usize>],
    passes: &'a [Pass],
    weights: &'a [f64],
}

impl Run<'_> {
    fn pass<C: ExplicitComponent, const N: usize>(
        &self,
        component: &C,
        values: &mut [f64],
    ) -> Result<(), ComputeError> {
        let mut input: Vec<Dual2SVec64<N>> = self
            .inputs
            .iter()
            .map(|&v| Dual2SVec64::from_re(v))
            .collect();
        for (colour, columns) in self.seeds.iter().enumerate() {
            for &c in columns {
                input[c].v1 = Derivative::derivative_generic(U1, Const::<N>, colour);
            }
        }
        let mut output = vec![Dual2SVec64::<N>::from_re(0.0); self.n_out];
        component.compute(&Inputs::new(&input), &mut Outputs::new(&mut output))?;
        for pass in self.passes {
            for &(row, entry) in &pass.reads {
                let second = output[row].v2.unwrap_generic(Const::<N>, Const::<N>);
                values[entry] += self.weights[row] * second[(pass.first, pass.second)];
            }
        }
        Ok(())
    }
}
