//! The SRHALE disciplines composed: the steady orbit of issue #5's check case.

mod common;

/// Issue #5: at 425 kg with the actuator disk (R = 2 m, η_m = 0.95), the minimum-power 3 km
/// orbit at 18,288 m comes out near V = 35.2 m/s, T = 100.5 N and P = 4.08 kW (with the
/// 250 W payload), from an independent computation of the same models, to within 1 %.
#[test]
fn steady_orbit_matches_the_independent_check_to_one_percent() {
    let r = common::run("srhale/steady_orbit.yaml", &[]);
    assert_eq!(r.status, "converged", "{}", r.message);
    let v = r.design_variables["V"][0];
    let t = r.design_variables["thrust"][0];
    let p = r.objective.unwrap().value;
    for (name, got, want) in [("V", v, 35.2), ("T", t, 100.5), ("P", p, 4080.0)] {
        assert!(
            (got - want).abs() < 0.01 * want,
            "{name} = {got}, expected about {want}"
        );
    }
    // the equilibrium holds and the bank stays inside ±5°
    let phi = r.design_variables["phi"][0];
    assert!(phi > 0.0 && phi < 5f64.to_radians());
    for c in ["Vdot", "gammadot", "radius_error"] {
        assert!(r.constraints[c].satisfied, "{c}");
    }
}

#[test]
fn an_altitude_outside_the_atmosphere_is_a_clear_error() {
    let r = common::run("srhale/steady_orbit.yaml", &["inputs.h=95000.0"]);
    assert_eq!(r.status, "failed");
    assert!(
        r.message.contains("outside the 1976 standard"),
        "{}",
        r.message
    );
}
