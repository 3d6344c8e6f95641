//! Sellar discipline 2: `y2 = √|y1| + z1 + z2`.
//!
//! The absolute value follows OpenMDAO's `SellarDis2`, which guards the square root against a
//! negative y1 during early coupling iterations.

use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `sellar.discipline2` (none).
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct Discipline2Options {}

/// Sellar discipline 2.
#[derive(Clone, Debug, Default)]
pub struct Discipline2 {
    handles: Option<(Input, Input, Output)>,
}

impl Discipline2 {
    /// A discipline with these options.
    pub fn new(_options: Discipline2Options) -> Result<Self, String> {
        Ok(Self::default())
    }
}

impl ExplicitComponent for Discipline2 {
    fn setup(&mut self, io: &mut Io) {
        let z = io.add_input(
            "z",
            VarSpec::values(&[5.0, 2.0]).describe("global design variables"),
        );
        let y1 = io.add_input(
            "y1",
            VarSpec::scalar(1.0).describe("coupling from discipline 1"),
        );
        let y2 = io.add_output(
            "y2",
            VarSpec::scalar(1.0).describe("coupling to discipline 1"),
        );
        self.handles = Some((z, y1, y2));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let (z, y1, y2) = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let z = &i[z];
        o.set(y2, i.scalar(y1).abs().sqrt() + z[0] + z[1]);
        Ok(())
    }
}
