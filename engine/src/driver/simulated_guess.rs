//! A receding horizon's fallback start: its states flown forward from the horizon's initial
//! state with every control held, by the `simulate` driver's integrator.
//!
//! A horizon whose shifted warm start fails has nothing better in the file: the file's guesses
//! are written for the phase's start, and mid-phase they can be far from any feasible path
//! (a circling aircraft's position, say), so the NLP starts with large defects. Holding the
//! controls where the previous horizon's kept part ended and integrating gives guesses that
//! satisfy the dynamics exactly, so the NLP starts on a consistent trajectory and only has to
//! improve it. This is the simulated restart that Dymos and GEKKO users run by hand.

use super::{Problem, RunOptions};
use crate::registry::Registry;
use crate::spec::{DriverSpec, ModeSpec, ProblemSpec, SimulateDriverSpec, SimulationSpec};
use crate::yaml::SourceMap;
use indexmap::IndexMap;

/// The mode name of the held-controls simulation.
const HELD: &str = "held_controls";

/// Flies `horizon` (a horizon's spec, its initial states set) with each control held at its
/// value in `held`, and returns the values the simulation gives each of `names` (the phase's
/// design variables: states at the nodes, controls per node or per segment). A name the
/// simulation does not give is left out.
pub fn simulate_horizon(
    horizon: &ProblemSpec,
    source: &SourceMap,
    registry: &Registry,
    held: IndexMap<String, f64>,
    names: &[String],
) -> Result<IndexMap<String, Vec<f64>>, String> {
    let mut spec = horizon.clone();
    let mut modes = IndexMap::new();
    modes.insert(
        HELD.to_string(),
        ModeSpec {
            hold: held,
            ..Default::default()
        },
    );
    spec.simulation = Some(SimulationSpec {
        initial_mode: HELD.into(),
        modes,
        events: IndexMap::new(),
    });
    spec.flight_modes = None;
    spec.driver = DriverSpec::Simulate(SimulateDriverSpec::default());
    let mut problem =
        Problem::from_spec(spec, source.clone(), registry).map_err(|e| e.to_string())?;
    let report = problem.run(&RunOptions::default());
    if report.status != "converged" {
        return Err(format!(
            "the held-controls simulation ended {}: {}",
            report.status, report.message
        ));
    }
    let core = &problem.model.core;
    let mut out = IndexMap::new();
    for name in names {
        if let Some(r) = core.try_resolve(name) {
            let values = core.values[core.global_range(&r)].to_vec();
            if values.iter().all(|v| v.is_finite()) {
                out.insert(name.clone(), values);
            }
        }
    }
    Ok(out)
}
