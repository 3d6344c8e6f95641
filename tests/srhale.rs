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

/// The design day's sun and flux at 20 km, on the 1-minute grid from local midnight, with the
/// columns other tools read.
#[test]
fn solar_day_writes_the_sun_and_flux_columns() {
    let mut p = common::load("srhale/solar_day.yaml", &[]).unwrap();
    let r = p.run(&Default::default());
    assert_eq!(r.status, "converged", "{}", r.message);
    let (cols, rows) = p.timeseries().unwrap();
    assert_eq!(rows.len(), 1441);
    let col = |name: &str| cols.iter().position(|c| c == name).unwrap();
    let (t, z, a, q) = (
        col("local_time_h"),
        col("zenith_deg"),
        col("azimuth_deg"),
        col("dni_w_m2"),
    );
    // local noon: the sun due south near its lowest winter zenith (90 − 35.09 + 23.44 ≈ 58.5°)
    let noon = &rows[720];
    assert_eq!(noon[t], 12.0);
    assert!(
        (noon[z] - 58.5).abs() < 0.2 && (noon[a] - 180.0).abs() < 3.0,
        "{noon:?}"
    );
    // night is dark, the day bright, and the day's DNI energy within 2 % of SMARTS's
    // (the reference folder's 2016-12-21 table sums to 12,531 Wh/m² over its 1441 minutes)
    assert_eq!(rows[0][q], 0.0);
    let wh: f64 = rows.iter().map(|r| r[q] / 60.0).sum();
    assert!((wh - 12531.0).abs() < 0.02 * 12531.0, "{wh} Wh/m²");
    // the state integrates the panel power
    let kwh = r.objective.unwrap().value / 3.6e6;
    assert!(kwh > 40.0 && kwh < 120.0, "{kwh}");
}

#[test]
fn a_bad_site_or_a_time_outside_the_sun_table_is_a_clear_error() {
    let e = common::load(
        "srhale/solar_day.yaml",
        &["phase.components[1].options.latitude=95"],
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("latitude 95") && e.contains("solar_day.yaml:20:16"),
        "{e}"
    );
    let r = common::run("srhale/solar_day.yaml", &["phase.initial_time=90000"]);
    assert_eq!(r.status, "failed");
    assert!(r.message.contains("outside the sun table"), "{}", r.message);
    // a vectorized input is summarized, not printed whole
    assert!(r.message.contains("(1441 values)"), "{}", r.message);
}
