//! Running an optimizer on a driver's NLP, with the iteration table when asked.

use super::RunOptions;
use crate::nlp::Nlp;
use crate::optimize::{self, IterationTable, Observer, OptimizationResult, SilentObserver};
use crate::spec::OptimizerSpec;

/// Builds the optimizer the spec names and runs it on `nlp`.
pub(super) fn optimize(
    spec: &OptimizerSpec,
    nlp: &mut dyn Nlp,
    options: &RunOptions,
) -> OptimizationResult {
    let mut optimizer = spec.build();
    let mut table;
    let mut silent = SilentObserver;
    let observer: &mut dyn Observer = if options.verbose && spec.print() {
        table = IterationTable::stdout();
        &mut table
    } else {
        &mut silent
    };
    optimize::run(optimizer.as_mut(), nlp, observer)
}
