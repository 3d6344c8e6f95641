//! `phase.between`: a state's collocation polynomial at points inside each element.
//!
//! The transcription bounds a state at its nodes. Its polynomial through an element's nodes
//! can swing past the bound between them: Radau 3's cubic for a flight-path angle that the
//! optimum rides on its bound, say. Evaluated at a few points inside each element, the
//! polynomial is a fixed linear map of the nodes' states, so the state's bounds there are
//! linear constraints, with constant partials and no second derivatives.

use super::transcription::Coo;
use crate::component::{
    ComputeError, ExplicitComponent, Input, Inputs, Io, Output, Outputs, Sparsity, VarSpec,
};
use crate::registry::Registry;
use crate::scalar::Scalar;
use schemars::JsonSchema;
use serde::Deserialize;

/// Options of `phase.between`.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct BetweenOptions {
    /// The state (an input, one value per node); the output is `<state>_between`.
    pub state: String,
    /// The state's units.
    pub units: Option<String>,
    /// The interpolation rows: one per point, over the nodes.
    pub rows: Coo,
}

/// The state's element polynomials at the points of [`BetweenOptions::rows`].
#[derive(Clone, Debug)]
pub struct Between {
    options: BetweenOptions,
    h: Option<(Input, Output)>,
}

impl ExplicitComponent for Between {
    fn setup(&mut self, io: &mut Io) {
        let o = &self.options;
        let x = io.add_input(
            &o.state,
            VarSpec::vector(o.rows.ncols, 0.0)
                .maybe_units(o.units.as_deref())
                .describe("state at each node"),
        );
        let y = io.add_output(
            &format!("{}_between", o.state),
            VarSpec::vector(o.rows.nrows, 0.0)
                .maybe_units(o.units.as_deref())
                .describe("its collocation polynomial inside each element"),
        );
        io.declare_constant_partials(
            y,
            x,
            Sparsity::Coo {
                rows: o.rows.rows.clone(),
                cols: o.rows.cols.clone(),
            },
        );
        self.h = Some((x, y));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let (x, y) = self.h.ok_or_else(|| ComputeError::new("setup not run"))?;
        self.options.rows.apply(&i[x], &mut o[y]);
        Ok(())
    }
}

/// Registers `phase.between`.
pub fn register(registry: &mut Registry) {
    registry.register_explicit(
        "phase.between",
        "a state's collocation polynomial at points inside each element",
        |options: BetweenOptions| Ok(Between { options, h: None }),
    );
}
