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
    let (cols, rows) = p.timeseries().map(|t| (t.columns, t.rows)).unwrap();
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

/// Issue #5's orbit day: the steady orbit flown 24 h from sunrise under the mode logic.
mod orbit_day {
    use super::common;
    use solstice_components::solar::{spa, PositionOptions};
    use solstice_engine::driver::Report;
    use std::sync::OnceLock;

    fn report() -> &'static Report {
        static R: OnceLock<Report> = OnceLock::new();
        R.get_or_init(|| common::run("srhale/orbit_day.yaml", &[]))
    }

    fn column(r: &Report, name: &str) -> Vec<f64> {
        let ts = r
            .timeseries
            .as_ref()
            .expect("a simulation has a time series");
        let k = ts.columns.iter().position(|c| c == name).expect(name);
        ts.rows.iter().map(|row| row[k]).collect()
    }

    #[test]
    fn flies_the_day_in_the_papers_modes() {
        let r = report();
        assert_eq!(r.status, "converged", "{}", r.message);
        let names: Vec<&str> = r.metrics["modes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m["name"].as_str().unwrap())
            .collect();
        assert_eq!(
            names,
            ["charge", "climb", "descent", "glide", "night", "charge"]
        );
        let hours = &r.metrics["mode_hours"];
        let total: f64 = ["charge", "climb", "cruise", "descent", "glide", "night"]
            .iter()
            .map(|m| hours[m].as_f64().unwrap())
            .sum();
        assert!((total - 24.0).abs() < 1e-9, "{total} h");
        // the night orbit is more than 40 % of the day, as in the paper
        assert!(hours["night"].as_f64().unwrap() > 0.4 * 24.0);
        // the climb uses the surplus only: the battery stays full and the altitude rises
        let (h, soc) = (column(r, "h"), column(r, "soc"));
        let top = h.iter().cloned().fold(f64::MIN, f64::max);
        assert!(top > 19_000.0 && top < 27_432.0, "top {top}");
        let k = h.iter().position(|&v| v == top).unwrap();
        assert!((soc[k] - 1.0).abs() < 1e-6, "soc {}", soc[k]);
        // the circle is held all day
        for d in column(r, "distance") {
            assert!((d - 3000.0).abs() < 15.0, "distance {d}");
        }
    }

    /// The night orbit draws what the steady-orbit optimization (sqp, a different solver over
    /// the same components) found to be the minimum power: 4058 W, to 0.1 %.
    #[test]
    fn the_night_orbit_draws_the_steady_orbits_power() {
        let r = report();
        let so = common::run("srhale/steady_orbit.yaml", &[]);
        let steady = so.objective.unwrap().value;
        let (p_battery, p_solar) = (column(r, "P_battery"), column(r, "P_solar"));
        let night: Vec<f64> = p_battery
            .iter()
            .zip(&p_solar)
            .filter(|(_, s)| **s == 0.0)
            .map(|(b, _)| *b)
            .collect();
        assert!(night.len() > 3000);
        for p in night {
            assert!(
                (p - steady).abs() < 1e-3 * steady,
                "{p} W against {steady} W"
            );
        }
    }

    /// Sunrise and sunset as located events, against NREL SPA root-found directly (geometric
    /// zenith 90° at the site and height of the file) to 5 s.
    #[test]
    fn sunrise_and_sunset_match_spa() {
        let r = report();
        let options = PositionOptions {
            latitude: 35.0,
            longitude: -106.6,
            height: 18288.0,
            ..Default::default()
        };
        let zenith = |t: f64| spa(&options, t).unwrap().0 - 90.0;
        let root = |mut a: f64, mut b: f64| {
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if zenith(a) * zenith(m) <= 0.0 {
                    b = m;
                } else {
                    a = m;
                }
            }
            0.5 * (a + b)
        };
        let sunset = root(12.0 * 3600.0, 20.0 * 3600.0);
        let sunrise = root(28.0 * 3600.0, 34.0 * 3600.0);
        let events = &r.metrics["events"];
        let got_set = events["sunset"][0].as_f64().unwrap();
        let got_rise = events["sunrise"][0].as_f64().unwrap();
        assert!((got_set - sunset).abs() < 5.0, "{got_set} against {sunset}");
        assert!(
            (got_rise - sunrise).abs() < 5.0,
            "{got_rise} against {sunrise}"
        );
    }

    /// The day's captured solar energy agrees with solar_day.yaml's level-flight figure at 20 km
    /// to 2 % (the orbit banks 2.4° and flies 1.7 km lower), and the end-of-day energy is the
    /// start plus the captured energy minus what was drawn and spilled.
    #[test]
    fn the_energy_books_balance() {
        let r = report();
        let f = &r.metrics["final"];
        let captured = f["captured_kwh"].as_f64().unwrap();
        assert!((captured - 69.70).abs() < 0.02 * 69.70, "{captured} kWh");
        let (t, p_total, p_prop) = (
            column(r, "time"),
            column(r, "P_total"),
            column(r, "P_propulsion"),
        );
        // trapezoidal sums of the drawn and spilled power (the rates are smooth but for kinks
        // at the mode changes, so this is good to a few 0.1 %)
        let integral = |p: &[f64]| -> f64 {
            (1..t.len())
                .map(|k| 0.5 * (p[k] + p[k - 1]) * (t[k] - t[k - 1]))
                .sum::<f64>()
                / 3.6e6
        };
        let drawn = integral(&p_prop) + 250.0 * 24.0 / 1000.0;
        let spilled = integral(&p_total);
        let start = 7.5;
        let end = f["E_batt_kwh"].as_f64().unwrap();
        let balance = start + captured - drawn - spilled;
        assert!((end - balance).abs() < 0.2, "{end} against {balance}");
    }

    /// RK4 at 15 s is converged: four substeps change the end-of-day energy by under 1 Wh.
    #[test]
    fn the_15_s_step_is_converged() {
        let fine = common::run("srhale/orbit_day.yaml", &["driver.substeps=4"]);
        let a = report().metrics["final"]["E_batt_kwh"].as_f64().unwrap();
        let b = fine.metrics["final"]["E_batt_kwh"].as_f64().unwrap();
        assert!((a - b).abs() < 1e-3, "{a} against {b}");
    }
}

/// `solstice run` on the orbit day writes the report, the time series and the file's PNG plots
/// (altitude, state of charge, total energy, ground track).
#[test]
fn orbit_day_writes_its_plots() {
    let dir = std::env::temp_dir().join(format!("solstice-orbit-day-{}", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_solstice"))
        .args([
            "run",
            &common::problem_path("srhale/orbit_day.yaml"),
            "--quiet",
            "--out",
        ])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for file in [
        "altitude.png",
        "state_of_charge.png",
        "energy.png",
        "ground_track.png",
        "ground_track_modes.png",
        "path_3d.png",
    ] {
        let bytes = std::fs::read(dir.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert!(
            bytes.starts_with(b"\x89PNG\r\n\x1a\n") && bytes.len() > 10_000,
            "{file}"
        );
    }
    let csv = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for column in ["time", "h", "soc", "E_total_kwh", "mode"] {
        assert!(
            header.split(',').any(|c| c == column),
            "{column} in {header}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// The path sub-problem on the full SRHALE model (issue #7): one 75-step horizon, and a short
/// receding-horizon chain of them.
mod path {
    use super::common;

    /// One horizon from the steady orbit at dawn converges with every bound and path constraint
    /// met, and its energy balance closes: the controls are held over each 15 s step, so the
    /// battery's energy at each step's end is the start's less the sum of the held powers
    /// times 15 s, to the collocation's accuracy (exact for a constant rate).
    #[test]
    fn one_horizon_converges_inside_every_bound_and_closes_its_energy_balance() {
        let r = common::run("srhale/path_horizon.yaml", &[]);
        assert_eq!(r.status, "converged", "{}", r.message);
        for (name, c) in &r.constraints {
            assert!(c.satisfied, "{name} violated: {:?}", c.value);
        }
        let e = &r.design_variables["E_batt"];
        let p = &r.design_variables["P_battery_segments"];
        assert_eq!((e.len(), p.len()), (226, 75));
        let mut expected = e[0];
        for (k, &pk) in p.iter().enumerate() {
            expected -= pk * 15.0;
            let got = e[3 * (k + 1)];
            // 1e-6 of the battery's 135 MJ capacity
            assert!(
                (got - expected).abs() < 135.0,
                "step {k}: {got} J against {expected} J"
            );
        }
        // the battery stays between empty and full, the altitude inside its band
        let e_max = 125.0 * 300.0 * 3600.0;
        assert!(e.iter().all(|&v| (0.0..=e_max).contains(&v)));
        assert!(r.design_variables["h"]
            .iter()
            .all(|&h| (18_288.0 - 1e-3..=27_432.0).contains(&h)));
    }

    /// Four receding horizons over 25 minutes: each converges, the stitched trajectory meets
    /// the dynamics at every node and starts from the steady orbit.
    #[test]
    fn a_short_receding_horizon_chain_stitches_a_flyable_path() {
        let r = common::run("srhale/path_day.yaml", &["phase.duration=1500"]);
        assert_eq!(r.status, "converged", "{}", r.message);
        let horizons = r.metrics["horizons"].as_array().unwrap();
        assert_eq!(horizons.len(), 4);
        // the stitched trajectory, evaluated on the whole phase's model: every defect and
        // path constraint within the optimizer's tolerance (scaled)
        for (name, c) in &r.constraints {
            assert!(c.satisfied, "{name} violated: {:?}", c.value);
        }
        assert_eq!(r.design_variables["h"][0], 18_288.0);
        assert_eq!(r.design_variables["E_batt"][0], 2.7e7);
        assert_eq!(r.design_variables["h"].len(), 301);
    }
}

/// The paper's battery sizing (sub-problem 1) and the combined scheme around it.
mod combined {
    use super::common;

    /// Sized on the uncapped orbit, the battery then just fills when flown with its real
    /// capacity: the orbit's peak state of charge is 1 (to the 15 s step), and it reaches it
    /// only at the end of the day's charging.
    #[test]
    fn the_sized_battery_just_fills_on_the_steady_orbit() {
        let sizing = common::run("srhale/battery_sizing.yaml", &[]);
        assert_eq!(sizing.status, "converged", "{}", sizing.message);
        let m = sizing.metrics["battery_mass"].as_f64().unwrap();
        let total = 213.0 + 40.0 + m;
        // near the paper's first iteration, 127 kg (our clear-sky flux, polars and masses)
        assert!((110.0..150.0).contains(&m), "battery {m} kg");
        let capacity = m * 300.0 * 3600.0;
        let mass = format!("inputs.mass={total}");
        let battery = format!("inputs.battery_mass={m}");
        let charge = format!("phase.states.E_batt.initial={}", 0.2 * capacity);
        let orbit = common::run(
            "srhale/baseline_day.yaml",
            &["phase.duration=35400", &mass, &battery, &charge],
        );
        assert_eq!(orbit.status, "converged", "{}", orbit.message);
        let ts = orbit.timeseries.as_ref().unwrap();
        let soc = ts.columns.iter().position(|c| c == "soc").unwrap();
        let peak = ts.rows.iter().map(|r| r[soc]).fold(0.0, f64::max);
        assert!(
            (0.999..1.001).contains(&peak),
            "peak state of charge {peak}"
        );
        // a battery 2 % smaller would fill early and climb; 2 % larger would never fill
        let smaller = format!("inputs.battery_mass={}", 0.98 * m);
        let early = common::run(
            "srhale/baseline_day.yaml",
            &["phase.duration=35400", &mass, &smaller, &charge],
        );
        let modes = early.metrics.to_string();
        assert!(modes.contains("climb"), "{modes}");
    }

    /// The combined scheme, shortened to two sweeps of a 25-minute day: every scenario runs,
    /// and the quantities flow between them (the propulsion designs run to convergence, so
    /// that the second one's warm start shows in its iteration count). The first propulsion
    /// design (for the steady orbit) is lighter than the starting estimate, so the second
    /// sweep's battery is resized for it; the path and the baseline fly the designed propeller
    /// at the resized mass.
    #[test]
    fn the_shortened_combined_run_passes_the_design_between_the_scenarios() {
        let r = common::run(
            "srhale/combined_gauss_seidel.yaml",
            &[
                "quantities.day_s=1500",
                "quantities.propulsion_iterations=1000",
                "driver.max_iterations=2",
            ],
        );
        assert_ne!(r.status, "failed", "{}", r.message);
        let sweeps = r.metrics["iterations"].as_array().unwrap();
        assert_eq!(sweeps.len(), 2);
        for s in sweeps {
            let names: Vec<&str> = s["subproblems"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x["name"].as_str().unwrap())
                .collect();
            assert_eq!(names, ["battery", "propulsion", "path", "baseline"]);
        }
        let q = |k: usize, name: &str| sweeps[k]["quantities"][name].as_f64().unwrap();
        // the orbit's propeller and motor weigh less than the 40 kg the sizing started from...
        let propulsion = q(0, "propulsion_mass");
        assert!(propulsion > 1.0 && propulsion < 40.0, "{propulsion} kg");
        // ...so the second sizing, at the lighter mass, stores more and takes a larger battery
        assert!(q(1, "battery_mass") > q(0, "battery_mass") + 1.0);
        let total = q(1, "total_mass");
        assert!((total - (213.0 + q(1, "battery_mass") + q(1, "propulsion_mass"))).abs() < 1e-9);
        // the path flew the designed propeller: its time series came back for the next design
        assert!(q(0, "design_nodes") > 100.0);
        // the second design starts from the first one's blade and motor, not from Table 4's
        // (measured: 703 iterations for the orbit's design, then 200 from it, against 379 from
        // Table 4 again)
        let design_iterations = |k: usize| sweeps[k]["subproblems"][1]["iterations"].as_f64();
        let (first, second) = (design_iterations(0).unwrap(), design_iterations(1).unwrap());
        assert!(second < 0.4 * first, "{first} then {second} iterations");
        let m = &r.metrics;
        let path = m["end_of_day_energy_kwh"].as_f64().unwrap();
        let base = m["baseline_end_of_day_energy_kwh"].as_f64().unwrap();
        let gain = m["energy_gain_percent"].as_f64().unwrap();
        // the paper's measure: points of the battery's state of charge
        let capacity = m["battery_capacity_kwh"].as_f64().unwrap();
        assert!((capacity - q(1, "battery_mass") * 0.3).abs() < 1e-9);
        assert!((gain - 100.0 * (path - base) / capacity).abs() < 1e-9);
        // 25 minutes after sunrise the optimized path already holds more than the orbit
        assert!(path > base, "path {path} kWh, orbit {base} kWh");
        // the summary measures against the first sweep's orbit, flown with the first design
        let first_base = q(0, "baseline_end_of_day_energy_kwh");
        let combined = m["combined_gain_percent"].as_f64().unwrap();
        assert!((combined - 100.0 * (path - first_base) / capacity).abs() < 1e-9);
        let night = m["night_power_w"].as_f64().unwrap();
        let hours = m["flight_time_gain_h"].as_f64().unwrap();
        assert!((hours - (path - first_base) / (night / 1000.0)).abs() < 1e-9);
        assert!(m.get("summary_errors").is_none(), "{}", m["summary_errors"]);
        // the replay flew the same controls: restarted every 10 steps, the morning's energy
        // agrees to a fraction of 1 % of the battery's capacity, and the error against the
        // collected energy is the same difference on the other scale
        let replay = m["replay_error_of_capacity_percent"].as_f64().unwrap();
        assert!(replay.abs() < 1.0, "{replay} %");
        let difference = m["replayed_energy_difference_j"].as_f64().unwrap();
        let solar = m["solar_energy_kwh"].as_f64().unwrap();
        assert!(
            solar > 0.0 && solar < 1500.0 * 6.0 / 3600.0,
            "{solar} kWh in 25 minutes"
        );
        let of_day = m["replay_error_percent"].as_f64().unwrap();
        assert!((of_day - 100.0 * difference / 3.6e6 / solar).abs() < 1e-9);
        // the figure quoted is the one that flies: the collocation's last node (the time
        // series' E_total) corrected by the tracked replay, and the gains follow it; the
        // open-loop replay's and the collocation's own figures are kept beside them
        let ts = r.timeseries.as_ref().unwrap();
        let e_total = ts.columns.iter().position(|c| c == "E_total").unwrap();
        let last = ts
            .rows
            .iter()
            .rev()
            .map(|row| row[e_total])
            .find(|v| v.is_finite());
        let collocation = m["collocation_end_of_day_energy_kwh"].as_f64().unwrap();
        assert!((collocation - last.unwrap() / 3.6e6).abs() < 1e-9);
        let tracked = m["tracked_energy_difference_j"].as_f64().unwrap();
        assert!((path - (collocation + tracked / 3.6e6)).abs() < 1e-9);
        let open_loop = m["open_loop_end_of_day_energy_kwh"].as_f64().unwrap();
        assert!((open_loop - (collocation + difference / 3.6e6)).abs() < 1e-9);
        let open_gain = m["open_loop_energy_gain_percent"].as_f64().unwrap();
        assert!((open_gain - 100.0 * (open_loop - base) / capacity).abs() < 1e-9);
        // the autopilot corrected its controls, by a fraction of a degree of alpha
        let alpha = m["tracked_alpha_correction_rad"].as_f64().unwrap();
        assert!(alpha > 0.0 && alpha < 0.02, "{alpha} rad");
        let collocation_gain = m["collocation_energy_gain_percent"].as_f64().unwrap();
        assert!((collocation_gain - 100.0 * (collocation - base) / capacity).abs() < 1e-9);
        let collocation_combined = m["collocation_combined_gain_percent"].as_f64().unwrap();
        assert!(
            (collocation_combined - 100.0 * (collocation - first_base) / capacity).abs() < 1e-9
        );
        assert_eq!(r.metrics["scenarios"]["path"]["replay"]["restarts"], 9);
        assert!(m["flight_modes"]["stretches"]
            .as_array()
            .is_some_and(|s| !s.is_empty()));
        assert_eq!(m["flown_until_s"].as_f64().unwrap(), 26160.0 + 1500.0);
        // the replay's check of the bounds between the nodes reaches the sweep's quantities:
        // times outside are counted (never negative), and the largest excursion of h is at
        // least the margin it had at some node (finite)
        for name in [
            "gamma_outside_s",
            "h_outside_s",
            "radius_outside_s",
            "P_total_outside_s",
            "tracked_gamma_outside_s",
            "tracked_h_outside_s",
            "tracked_radius_outside_s",
        ] {
            let t = m[name]
                .as_f64()
                .unwrap_or_else(|| panic!("{name}: {}", m[name]));
            assert!((0.0..=1500.0).contains(&t), "{name} = {t}");
        }
        assert!(m["h_excursion_m"].as_f64().is_some_and(f64::is_finite));
        // 25 minutes after sunrise no battery has run out: the events are empty, and the
        // endurance figures are not known (null) rather than an error
        let events = &m["scenarios"]["path"]["flight_modes"]["events"];
        assert_eq!(events["battery_empty"], serde_json::json!([]), "{events}");
        assert!(
            m["battery_lasts_longer_h"].is_null(),
            "{}",
            m["battery_lasts_longer_h"]
        );
        assert!(ts.columns.iter().any(|c| c == "E_batt") && ts.rows.len() > 100);
        assert_eq!(m["CT_table"].as_array().unwrap().len(), 29);
        // the figures' data: every sweep's path (Fig. 7), the final design's bins (Fig. 2) and
        // its efficiency table against the grid (Fig. 12)
        assert_eq!(r.sweep_timeseries.len(), 2);
        assert_eq!(r.sweep_timeseries[1].rows.len(), ts.rows.len());
        let list = |name: &str| -> Vec<f64> {
            m[name]
                .as_array()
                .unwrap_or_else(|| panic!("{name}"))
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect()
        };
        let weights = list("bin_weights");
        assert_eq!(weights.len(), list("bin_V").len());
        assert!(
            (weights.iter().sum::<f64>() - 1.0).abs() < 1e-9,
            "{weights:?}"
        );
        assert_eq!(list("J_table").len(), 29);
        assert!(list("J_table").windows(2).all(|w| w[1] > w[0]));
        let eta = list("eta_table");
        assert!(eta.iter().cloned().fold(0.0, f64::max) > 0.7, "{eta:?}");
        // the motor's peaks over the path against the ratings the design sized it for: the
        // ratios are the path's peak current and motor power over the design's ratings
        for (ratio, peak, rating) in [
            ("peak_current_over_rated", "peak_current_a", "I_rated"),
            ("peak_power_over_rated", "peak_motor_power_w", "P_rated"),
        ] {
            let (ratio, peak, rating) = (
                m[ratio].as_f64().unwrap(),
                m[peak].as_f64().unwrap(),
                m[rating].as_f64().unwrap(),
            );
            assert!(peak > 0.0 && rating > 0.0, "{peak}, {rating}");
            assert!((ratio - peak / rating).abs() < 1e-12, "{ratio}");
        }
        let current = ts.columns.iter().position(|c| c == "current").unwrap();
        let flown_peak = ts
            .rows
            .iter()
            .map(|row| row[current])
            .filter(|v| v.is_finite())
            .fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(m["peak_current_a"].as_f64().unwrap(), flown_peak);
        // the propulsion design as one object
        let p = &m["propulsion"];
        assert_eq!(p["Kv"], m["Kv"]);
        assert_eq!(p["chord"].as_array().unwrap().len(), 9);
        for key in ["I0", "R0", "Rtip", "twist", "mass_kg"] {
            assert!(!p[key].is_null(), "propulsion.{key} in {p}");
        }
    }
}

/// The paper's propulsion design (sub-problem 2), standalone: the first iteration's design, for
/// the steady orbit.
mod propulsion {
    use super::common;

    #[test]
    fn the_orbit_design_meets_its_constraints_and_beats_table_4_there() {
        let r = common::run("srhale/propulsion_design.yaml", &[]);
        assert_eq!(r.status, "converged", "{}", r.message);
        for (name, c) in &r.constraints {
            assert!(c.satisfied, "{name}: {:?}", c.value);
        }
        // the orbit is one bin: all of the day, at its speed and thrust
        assert_eq!(r.outputs["bins.bins_kept"][0], 1.0);
        assert!((r.outputs["bins.bin_weights"][0] - 1.0).abs() < 1e-12);
        // Table 4 at the same point (one propeller's 90.6/4 N at 33.4 m/s, Kv 2, I0 1) draws more
        let table4 = common::run(
            "srhale/propeller_point.yaml",
            &[
                "inputs.V=33.4",
                "constraints.thrust.equals=22.65",
                "inputs.Kv=2.0",
                "inputs.I0=1.0",
            ],
        );
        assert_eq!(table4.status, "converged", "{}", table4.message);
        let (designed, original) = (
            r.outputs["P_propulsion"][0],
            table4.outputs["P_propulsion"][0],
        );
        assert!(
            designed < 0.95 * original,
            "designed {designed} W, Table 4 {original} W"
        );
        // the CT(J) table the trajectory reads agrees with the BEM at the design point (linear
        // interpolation on the 0.05 grid; the table is at 80 rad/s, the point near it)
        let (j, ct) = (r.outputs["J"][0], r.outputs["CT"][0]);
        let table = &r.outputs["CT_table"];
        let k = ((j - 0.2) / 0.05).floor() as usize;
        let f = (j - (0.2 + 0.05 * k as f64)) / 0.05;
        let interpolated = table[k] * (1.0 - f) + table[k + 1] * f;
        assert!(
            (interpolated - ct).abs() < 0.02 * ct.abs(),
            "CT table {interpolated} vs BEM {ct} at J = {j}"
        );
    }
}
