//! # solstice-components
//!
//! Disciplines and test problems for Solstice, one per file, each registered under its YAML
//! `type:` name by [`register_all`].
#![warn(missing_docs)]

pub mod aero;
pub mod atmosphere;
pub mod expr;
pub mod sellar;
#[cfg(test)]
mod testing;

use solstice_engine::registry::Registry;

/// Registers every component type of this crate.
pub fn register_all(registry: &mut Registry) {
    solstice_engine::phase::register(registry);
    registry.register_explicit(
        "expr",
        "outputs computed from formulas over the inputs (like OpenMDAO's ExecComp)",
        expr::ExprComponent::new,
    );
    registry.register_explicit(
        "aero.srhale_wing",
        "SRHALE wing: CL(α), parasitic drag fit in (α, Re), Oswald factor, lift and drag",
        aero::SrhaleWing::new,
    );
    registry.register_explicit(
        "atmosphere.us76",
        "U.S. Standard Atmosphere 1976 from geometric altitude: temperature, pressure, density, Sutherland viscosity, speed of sound",
        atmosphere::Us76::new,
    );
    registry.register_explicit(
        "sellar.discipline1",
        "Sellar discipline 1: y1 = z1² + z2 + x − 0.2·y2",
        sellar::Discipline1::new,
    );
    registry.register_explicit(
        "sellar.discipline2",
        "Sellar discipline 2: y2 = √|y1| + z1 + z2",
        sellar::Discipline2::new,
    );
}

/// A registry with every component type of this crate.
pub fn registry() -> Registry {
    let mut r = Registry::new();
    register_all(&mut r);
    r
}
