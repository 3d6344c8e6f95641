//! An explicit component's first derivatives in one vector pass of exactly its colour count.
//!
//! The blanket adapter seeds up to eight colours at once on `DualSVec64<8>` numbers. A
//! component with three to seven colours would then carry unused derivative lanes through
//! every operation; this pass sizes the vector to the colour count instead. Each lane is
//! computed on its own, so the partials are the same bits as on the eight-lane pass.

use super::io::{Inputs, Outputs};
use super::traits::{ComputeError, ExplicitComponent};
use nalgebra::{Const, U1};
use num_dual::{Derivative, DualSVec64};

/// Writes the partials of colours `0..seeds.len()` into `values` (nonzero `nz` of colour `k`
/// is read from row `rows[nz]`'s lane `k`); `None` when the colour count is outside `3..=7`,
/// leaving `values` untouched.
pub(crate) fn linearize<C: ExplicitComponent>(
    component: &C,
    inputs: &[f64],
    n_out: usize,
    seeds: &[Vec<usize>],
    reads: &[Vec<usize>],
    rows: &[usize],
    values: &mut [f64],
) -> Option<Result<(), ComputeError>> {
    let run = Run {
        inputs,
        n_out,
        seeds,
        reads,
        rows,
    };
    Some(match seeds.len() {
        3 => run.pass::<C, 3>(component, values),
        4 => run.pass::<C, 4>(component, values),
        5 => run.pass::<C, 5>(component, values),
        6 => run.pass::<C, 6>(component, values),
        7 => run.pass::<C, 7>(component, values),
        _ => return None,
    })
}

/// What one pass reads.
struct Run<'a> {
    inputs: &'a [f64],
    n_out: usize,
    seeds: &'a [Vec<usize>],
    reads: &'a [Vec<usize>],
    rows: &'a [usize],
}

impl Run<'_> {
    fn pass<C: ExplicitComponent, const N: usize>(
        &self,
        component: &C,
        values: &mut [f64],
    ) -> Result<(), ComputeError> {
        let mut input: Vec<DualSVec64<N>> = self
            .inputs
            .iter()
            .map(|&v| DualSVec64::from_re(v))
            .collect();
        for (colour, columns) in self.seeds.iter().enumerate() {
            for &c in columns {
                input[c].eps = Derivative::derivative_generic(Const::<N>, U1, colour);
            }
        }
        let mut output = vec![DualSVec64::<N>::from_re(0.0); self.n_out];
        component.compute(&Inputs::new(&input), &mut Outputs::new(&mut output))?;
        for (colour, nonzeros) in self.reads.iter().enumerate() {
            for &nz in nonzeros {
                let eps = output[self.rows[nz]].eps.unwrap_generic(Const::<N>, U1);
                values[nz] = eps[colour];
            }
        }
        Ok(())
    }
}
