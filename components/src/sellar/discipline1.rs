//! Sellar discipline 1: `y1 = z1² + z2 + x − c·y2`, with `c = 0.2` in the original problem.

use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `sellar.discipline1`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct Discipline1Options {
    /// Coupling coefficient on y2 (0.2 in Sellar et al.).
    pub coupling: f64,
}

impl Default for Discipline1Options {
    fn default() -> Self {
        Self { coupling: 0.2 }
    }
}

/// Sellar discipline 1.
#[derive(Clone, Debug)]
pub struct Discipline1 {
    options: Discipline1Options,
    handles: Option<(Input, Input, Input, Output)>,
}

impl Discipline1 {
    /// A discipline with these options.
    pub fn new(options: Discipline1Options) -> Result<Self, String> {
        if !options.coupling.is_finite() {
            return Err("`coupling` must be finite".into());
        }
        Ok(Self {
            options,
            handles: None,
        })
    }
}

impl ExplicitComponent for Discipline1 {
    fn setup(&mut self, io: &mut Io) {
        let z = io.add_input(
            "z",
            VarSpec::values(&[5.0, 2.0]).describe("global design variables"),
        );
        let x = io.add_input("x", VarSpec::scalar(1.0).describe("local design variable"));
        let y2 = io.add_input(
            "y2",
            VarSpec::scalar(1.0).describe("coupling from discipline 2"),
        );
        let y1 = io.add_output(
            "y1",
            VarSpec::scalar(1.0).describe("coupling to discipline 2"),
        );
        self.handles = Some((z, x, y2, y1));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let (z, x, y2, y1) = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let z = &i[z];
        o.set(
            y1,
            z[0] * z[0] + z[1] + i.scalar(x) - i.scalar(y2) * self.options.coupling,
        );
        Ok(())
    }
}
