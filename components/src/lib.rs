//! # solstice-components
//!
//! Disciplines and test problems for Solstice, one per file, each registered under its YAML
//! `type:` name by [`register_all`].
#![warn(missing_docs)]

pub mod aero;
pub mod atmosphere;
pub mod dynamics;
pub mod energy;
pub mod expr;
pub mod mission;
mod options;
pub mod propulsion;
pub mod sellar;
pub mod solar;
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
        "dynamics.point_mass",
        "point-mass flight dynamics, thrust along the velocity: the six rates",
        dynamics::PointMass::new,
    );
    registry.register_explicit(
        "energy.balance",
        "power balance P_total = P_solar + P_battery − P_propulsion − P_payload and the battery rate",
        energy::Balance::new,
    );
    registry.register_explicit(
        "battery",
        "battery capacity, state of charge, potential and total energy",
        energy::Battery::new,
    );
    registry.register_explicit(
        "mission.vt_bins",
        "a trajectory's (speed, thrust) pairs binned into a grid and weighted by time share: the operating points of a multipoint propeller design",
        mission::VtBins::new,
    );
    registry.register_explicit(
        "propulsion.actuator_disk",
        "momentum-theory propeller with thrust as the control, and motor efficiency",
        propulsion::ActuatorDisk::new,
    );
    registry.register_discipline(
        "propulsion.bem",
        "propeller by blade-element momentum (CCBlade's method) on E212 XFOIL polars: thrust, torque, power, CT, CQ, CP, η, J, section loads",
        propulsion::Bem::discipline,
    );
    registry.register_explicit(
        "propulsion.performance_table",
        "a propeller design's CT(J), CP(J) and η(J) on a grid, by BEM at a reference rotation rate",
        propulsion::PerformanceTable::new,
    );
    registry.register_explicit(
        "propulsion.propeller_curves",
        "thrust, shaft power and torque of N propellers from their CT(J), CP(J) tables (C¹ spline)",
        propulsion::PropellerCurves::new,
    );
    registry.register_explicit(
        "propulsion.blade_structure",
        "propeller blade flap-wise bending moment and stress from the section loads, and the blades' mass",
        propulsion::BladeStructure::new,
    );
    registry.register_explicit(
        "motor.dc_first_order",
        "Drela's first-order DC motor and its controller: current, voltage, power, efficiency, R0 and masses",
        propulsion::Motor::new,
    );
    registry.register_explicit(
        "solar.obliquity",
        "cosine between the sun and the wing's normal, smoothly clipped at zero",
        solar::Obliquity::new,
    );
    registry.register_explicit(
        "solar.position",
        "sun zenith and azimuth for a site and day (NREL SPA, tabulated and interpolated smoothly in time)",
        solar::Position::new,
    );
    registry.register_explicit(
        "solar.clear_sky",
        "broadband clear-sky direct normal irradiance at altitude (Bird–Hulstrom transmittances)",
        solar::ClearSky::new,
    );
    registry.register_explicit(
        "solar.panels",
        "GaAs panel efficiency and solar power",
        solar::Panels::new,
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
