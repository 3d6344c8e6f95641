//! An explicit component's derivatives in one pass over all its colours at once.
//!
//! - **Second derivatives.** The hyper-dual passes of [`super::hessian`] seed one pair of
//!   colours each, so a component with `C` colours runs its code `C(C+1)/2` times, and every
//!   run repeats the work that does not depend on the seeds: an interpreter's dispatch, each
//!   `sin` and `exp` of a value, table searches. num-dual's `Dual2SVec64<C>` carries a whole
//!   gradient and Hessian in the `C` colour directions, so one run gives every pair's
//!   `∂²rᵢ/∂a∂b`, read from the same plan (pass `(a, b)`'s entry is the Hessian part's `(a, b)`
//!   element). The arithmetic is about the same; what is saved is everything else, so a
//!   component asks for it ([`ExplicitComponent::hessian_in_one_pass`]).
//! - **Both at once.** A linearization that keeps its second derivatives for a Hessian to
//!   follow ([`super::fused`]) runs the same pass and reads the partials from its first-order
//!   part as well.
//! - **First derivatives.** The blanket adapter seeds up to eight colours at once on
//!   `DualSVec64<8>` numbers; a component with three to seven colours gets a pass exactly that
//!   wide instead, without unused lanes. Each lane is computed on its own, so the partials are
//!   the same bits as on the eight-lane pass.
//!
//! The width is a type parameter, so the widths served are listed; other colour counts return
//! `None` and keep the adapter's own passes.

use super::hessian::Pass;
use super::io::{Inputs, Outputs};
use super::traits::{ComputeError, ExplicitComponent};
use nalgebra::{Const, U1};
use num_dual::{Derivative, Dual2SVec64, DualSVec64};

/// `Some(f::<C, w>(args…))` for the listed width `w` equal to `n`, else `None`.
macro_rules! at_width {
    ($n:expr, $c:ty, [$($w:literal),*], $f:ident $args:tt) => {
        match $n {
            $($w => Some($f::<$c, $w> $args),)*
            _ => None,
        }
    };
}

/// The colour counts served by the one second-order pass.
pub(crate) const ONE_PASS_WIDTHS: std::ops::RangeInclusive<usize> = 2..=8;

/// What a pass reads: the component's inputs, its output count and the columns seeded per
/// colour.
pub(crate) struct Seeding<'a> {
    pub inputs: &'a [f64],
    pub n_out: usize,
    pub seeds: &'a [Vec<usize>],
}

/// Adds `Σᵢ wᵢ ∂²rᵢ` into `values` (laid out by the plan's entries) from one pass; `None`
/// when the colour count is outside `2..=8`, leaving `values` untouched.
pub(crate) fn weighted_hessian<C: ExplicitComponent>(
    component: &C,
    seeding: &Seeding,
    passes: &[Pass],
    weights: &[f64],
    values: &mut [f64],
) -> Option<Result<(), ComputeError>> {
    at_width!(
        seeding.seeds.len(),
        C,
        [2, 3, 4, 5, 6, 7, 8],
        second_order(component, seeding, passes, weights, values)
    )
}

/// Where the one vector pass of a linearization that keeps its second derivatives
/// ([`super::fused`]) writes: the partials into `partials` (nonzero `nz` read from row
/// `rows[nz]`'s first-order lane `colour`, for each `(nz, colour)` of `reads`), and every
/// pass's reads, unweighted and in order, into `seconds`.
pub(crate) struct Kept<'a> {
    pub reads: &'a [(usize, usize)],
    pub rows: &'a [usize],
    pub partials: &'a mut [f64],
    pub seconds: &'a mut [f64],
}

/// The one vector pass that fills `kept`; `None` when the colour count is outside `2..=8`.
pub(crate) fn fused<C: ExplicitComponent>(
    component: &C,
    seeding: &Seeding,
    passes: &[Pass],
    kept: Kept,
) -> Option<Result<(), ComputeError>> {
    at_width!(
        seeding.seeds.len(),
        C,
        [2, 3, 4, 5, 6, 7, 8],
        second_order_kept(component, seeding, passes, kept)
    )
}

/// Writes the partials into `values` (nonzero `nz` of colour `k` read from row `rows[nz]`'s
/// lane `k`); `None` when the colour count is outside `3..=7`, leaving `values` untouched.
pub(crate) fn linearize<C: ExplicitComponent>(
    component: &C,
    seeding: &Seeding,
    reads: &[Vec<usize>],
    rows: &[usize],
    values: &mut [f64],
) -> Option<Result<(), ComputeError>> {
    at_width!(
        seeding.seeds.len(),
        C,
        [3, 4, 5, 6, 7],
        first_order(component, seeding, reads, rows, values)
    )
}

/// The component run once on `Dual2SVec64<N>` numbers seeded per colour.
fn second_order_run<C: ExplicitComponent, const N: usize>(
    component: &C,
    seeding: &Seeding,
) -> Result<Vec<Dual2SVec64<N>>, ComputeError> {
    let mut input: Vec<Dual2SVec64<N>> = seeding
        .inputs
        .iter()
        .map(|&v| Dual2SVec64::from_re(v))
        .collect();
    for (colour, columns) in seeding.seeds.iter().enumerate() {
        for &c in columns {
            input[c].v1 = Derivative::derivative_generic(U1, Const::<N>, colour);
        }
    }
    let mut output = vec![Dual2SVec64::<N>::from_re(0.0); seeding.n_out];
    component.compute(&Inputs::new(&input), &mut Outputs::new(&mut output))?;
    Ok(output)
}

/// Row `row`'s second derivative in the colours of `pass`, read in place: `unwrap_generic`
/// would copy the whole N×N part for one entry.
fn second_of<const N: usize>(output: &[Dual2SVec64<N>], row: usize, pass: &Pass) -> f64 {
    output[row]
        .v2
        .0
        .as_ref()
        .map_or(0.0, |h| h[(pass.first, pass.second)])
}

fn second_order<C: ExplicitComponent, const N: usize>(
    component: &C,
    seeding: &Seeding,
    passes: &[Pass],
    weights: &[f64],
    values: &mut [f64],
) -> Result<(), ComputeError> {
    let output = second_order_run::<C, N>(component, seeding)?;
    for pass in passes {
        for &(row, entry) in &pass.reads {
            values[entry] += weights[row] * second_of(&output, row, pass);
        }
    }
    Ok(())
}

fn second_order_kept<C: ExplicitComponent, const N: usize>(
    component: &C,
    seeding: &Seeding,
    passes: &[Pass],
    kept: Kept,
) -> Result<(), ComputeError> {
    let output = second_order_run::<C, N>(component, seeding)?;
    let reads = passes
        .iter()
        .flat_map(|pass| pass.reads.iter().map(move |&(row, _)| (row, pass)));
    for (slot, (row, pass)) in kept.seconds.iter_mut().zip(reads) {
        *slot = second_of(&output, row, pass);
    }
    for &(nz, colour) in kept.reads {
        kept.partials[nz] = output[kept.rows[nz]]
            .v1
            .0
            .as_ref()
            .map_or(0.0, |d| d[colour]);
    }
    Ok(())
}

fn first_order<C: ExplicitComponent, const N: usize>(
    component: &C,
    seeding: &Seeding,
    reads: &[Vec<usize>],
    rows: &[usize],
    values: &mut [f64],
) -> Result<(), ComputeError> {
    let mut input: Vec<DualSVec64<N>> = seeding
        .inputs
        .iter()
        .map(|&v| DualSVec64::from_re(v))
        .collect();
    for (colour, columns) in seeding.seeds.iter().enumerate() {
        for &c in columns {
            input[c].eps = Derivative::derivative_generic(Const::<N>, U1, colour);
        }
    }
    let mut output = vec![DualSVec64::<N>::from_re(0.0); seeding.n_out];
    component.compute(&Inputs::new(&input), &mut Outputs::new(&mut output))?;
    for (colour, nonzeros) in reads.iter().enumerate() {
        for &nz in nonzeros {
            values[nz] = output[rows[nz]].eps.0.as_ref().map_or(0.0, |d| d[colour]);
        }
    }
    Ok(())
}
