//! The receding-horizon driver on the regulator, against the all-at-once solution of the same
//! phase and against the analytic LQR solution.

mod common;

/// x(t) = cosh(T − t)/cosh(T) for ẋ = u, min ∫ x² + u², x(0) = 1, free end, T = 20 s.
fn exact(t: f64) -> f64 {
    (20.0 - t).cosh() / 20f64.cosh()
}

#[test]
fn receding_horizon_matches_the_all_at_once_solution() {
    let mut rh = common::load("ocp/regulator.yaml", &[]).unwrap();
    let r = rh.run(&Default::default());
    assert_eq!(r.status, "converged", "{}", r.message);
    // the stitched trajectory satisfies the dynamics at every node of the whole phase
    assert!(
        r.metrics["max_defect"].as_f64().unwrap() < 1e-8,
        "{}",
        r.metrics["max_defect"]
    );
    assert_eq!(r.metrics["horizons"].as_array().unwrap().len(), 16);
    // where the time went, summed over the horizons: every one factored its KKT systems at
    // least once an iteration, and the parts do not exceed the solves' wall time
    let t = &r.metrics["time_breakdown"];
    let num = |k: &str| t[k].as_f64().unwrap_or_else(|| panic!("{k}: {t}"));
    assert_eq!(num("solves"), 16.0);
    assert!(num("factorizations") >= r.iterations as f64, "{t}");
    assert!(num("linear_solves") >= num("factorizations"), "{t}");
    for part in [
        "model_time_s",
        "jacobian_time_s",
        "hessian_time_s",
        "factor_time_s",
    ] {
        assert!(num(part) > 0.0, "{part}: {t}");
    }
    assert!(
        num("other_time_s") >= 0.0 && num("other_time_s") < num("wall_time_s"),
        "{t}"
    );
    let (_, rows_rh) = rh.timeseries().map(|t| (t.columns, t.rows)).unwrap();

    let mut all = common::load("ocp/regulator.yaml", &["driver={type: monolithic}"]).unwrap();
    let a = all.run(&Default::default());
    assert_eq!(a.status, "converged", "{}", a.message);
    let (_, rows_all) = all.timeseries().map(|t| (t.columns, t.rows)).unwrap();
    assert_eq!(rows_rh.len(), rows_all.len());

    // Each 5 s horizon ends free, so its solution is cosh(H − τ)/cosh(H) times its initial
    // state: relative to the infinite-horizon e^(−τ) it errs by about e^(−2(H − τ)) over the
    // kept τ ≤ 1 s, i.e. e^(−8) ≈ 3.4e-4 per horizon, compounding on a state that halves every
    // 0.7 s. The largest absolute gap it allows is about 3.4e-4 · max_k k·e^(−k) ≈ 1.3e-4; the
    // test allows 1e-3.
    let mut worst: f64 = 0.0;
    for (p, q) in rows_rh.iter().zip(&rows_all) {
        worst = worst.max((p[1] - q[1]).abs());
        // both agree with the analytic solution where the horizon end does not reach
        if p[0] < 10.0 {
            assert!(
                (q[1] - exact(q[0])).abs() < 1e-6,
                "all-at-once at t = {}",
                q[0]
            );
        }
    }
    assert!(worst < 1e-3, "largest state difference {worst}");
    // the chained cost is within the same bound of tanh(20) = 1
    assert!((r.objective.unwrap().value - 1.0).abs() < 1e-3);
}

#[test]
fn bad_receding_settings_are_a_failed_status() {
    let r = common::run("ocp/regulator.yaml", &["driver.keep=5"]);
    assert_eq!(r.status, "failed");
    assert!(r.message.contains("shift ≤ keep"), "{}", r.message);
}

#[test]
fn held_controls_are_warm_started_and_stitched_by_segment() {
    let set = ["phase.controls.u.hold=true"];
    let mut rh = common::load("ocp/regulator.yaml", &set).unwrap();
    let r = rh.run(&Default::default());
    assert_eq!(r.status, "converged", "{}", r.message);
    assert!(r.metrics["max_defect"].as_f64().unwrap() < 1e-8);
    let mut all = common::load(
        "ocp/regulator.yaml",
        &["phase.controls.u.hold=true", "driver={type: monolithic}"],
    )
    .unwrap();
    let a = all.run(&Default::default());
    assert_eq!(a.status, "converged");
    let (_, p) = rh.timeseries().map(|t| (t.columns, t.rows)).unwrap();
    let (_, q) = all.timeseries().map(|t| (t.columns, t.rows)).unwrap();
    let worst = p
        .iter()
        .zip(&q)
        .map(|(a, b)| (a[1] - b[1]).abs())
        .fold(0.0, f64::max);
    // the same end-effect bound as for node controls (see above)
    assert!(worst < 1e-3, "{worst}");
}

/// With an active control bound the multipliers carry information: starting each horizon from
/// the last one's (shifted) as well as from its states and controls reaches the same chain in
/// fewer interior-point iterations. The bound also checks Radau's first node: its control enters
/// no defect, and it must not drift to its barrier optimum (it once reached 1e5).
#[test]
fn multipliers_warm_start_the_next_horizon() {
    let bound = "phase.controls.u.lower=-0.6";
    let mut runs = Vec::new();
    for w in ["primal", "primal_dual"] {
        let set = format!("driver.warm_start={w}");
        let mut p = common::load("ocp/regulator.yaml", &[bound, &set]).unwrap();
        let r = p.run(&Default::default());
        assert_eq!(r.status, "converged", "{w}: {}", r.message);
        assert!(r.metrics["max_defect"].as_f64().unwrap() < 1e-8);
        let (_, rows) = p.timeseries().map(|t| (t.columns, t.rows)).unwrap();
        assert_eq!(
            rows[0][2], rows[1][2],
            "{w}: u at t = 0 takes the next node's value"
        );
        assert!(rows.iter().all(|row| row[2] >= -0.6 - 1e-8 && row[2] < 1.0));
        runs.push((r.objective.unwrap().value, r.iterations));
    }
    let (primal, dual) = (runs[0], runs[1]);
    assert!((primal.0 - dual.0).abs() < 1e-8, "{primal:?} {dual:?}");
    assert!(
        dual.1 < primal.1,
        "iterations: primal {}, primal-dual {}",
        primal.1,
        dual.1
    );
    let all = common::run("ocp/regulator.yaml", &[bound, "driver={type: monolithic}"]);
    assert_eq!(all.status, "converged");
    // the same end-effect bound as the unconstrained chain above
    assert!((all.objective.unwrap().value - dual.0).abs() < 1e-3);
}

/// A horizon that cannot be solved stops the chain with where it happened, and the steps never
/// solved are NaN in the report, not the file's guesses posing as a flown trajectory. Before it
/// stops, a horizon whose full span fails is cut to the previous horizon's remaining span.
#[test]
fn a_failed_horizon_stops_the_chain_and_leaves_the_rest_unflown() {
    // the regulator with a constraint that no x meets after t = 10 s
    let text = r#"
name: regulator_wall
phase:
  transcription: { type: radau, segments: 200, order: 3 }
  duration: 20.0
  components:
    - name: dynamics
      type: expr
      options:
        exprs: ["xdot = u", "L = x^2 + u^2", "late = max(time - 10, 0) - 0*x"]
        variables: { time: { units: s } }
  states:
    x: { rate: xdot, initial: 1.0, guess: [1.0, 0.0] }
  controls:
    u: { guess: [-1.0, 0.0] }
  path_constraints:
    late: { upper: 0.0 }
  objective: { integral: L }
outputs: [L]
driver: { type: receding_horizon, horizon: 50, keep: 10, shift: 10, attempts: 2 }
optimizer: { type: ipm, tolerance: 1.0e-10, max_iterations: 200 }
"#;
    let mut p = common::from_text(text).unwrap();
    let r = p.run(&Default::default());
    assert_eq!(r.status, "failed", "{}", r.message);
    // horizon k (from 1) spans k − 1 to k + 4 s. The 7th is the first to reach past t = 10 s:
    // both rungs fail, and it is cut to the 6th's remaining 4 s, which end at 10 s. So are the
    // 8th (3 s), 9th (2 s) and 10th (1 s, the kept span); the 11th has nothing left to cut to
    let failed = r.metrics["failed_horizon"].as_u64().unwrap();
    assert!(
        r.message.contains(&format!("stopped at horizon {failed}")),
        "{}",
        r.message
    );
    assert_eq!(failed, 11, "{}", r.message);
    let horizons = r.metrics["horizons"].as_array().unwrap();
    assert_eq!(horizons.len(), 10);
    assert_eq!(horizons[5]["attempts"], 1);
    assert_eq!(horizons[6]["attempts"], 3);
    // each failed solve is on the record, with its rung, span and cost; one that converged at
    // once has none
    assert!(horizons[5].get("failed_attempts").is_none());
    let failed = horizons[6]["failed_attempts"].as_array().unwrap();
    let rungs: Vec<&str> = failed.iter().map(|f| f["rung"].as_str().unwrap()).collect();
    assert_eq!(
        rungs,
        ["shifted warm start", "shifted primal, fresh barrier"],
        "{failed:?}"
    );
    assert!(failed
        .iter()
        .all(|f| f["steps"] == 50 && f["status"] != "converged"));
    assert!(failed
        .iter()
        .all(|f| f["wall_time_s"].as_f64().unwrap() > 0.0));
    let on_record: usize = horizons
        .iter()
        .map(|h| {
            h.get("failed_attempts")
                .map_or(0, |f| f.as_array().unwrap().len())
        })
        .sum();
    assert_eq!(
        r.metrics["failed_attempts"].as_u64().unwrap() as usize,
        on_record
    );
    assert!(
        on_record >= 2 * 4,
        "horizons 7 to 10 each failed both rungs first"
    );
    assert_eq!(horizons[5]["steps"], 50);
    assert_eq!(horizons[6]["steps"], 40);
    assert_eq!(horizons[9]["steps"], 10);
    let until = r.metrics["flown_until_s"].as_f64().unwrap();
    assert!((until - 10.0).abs() < 1e-9, "flown until {until} s");
    let x = &r.design_variables["x"];
    assert!(
        x[0] == 1.0 && x.last().unwrap().is_nan(),
        "{:?}",
        &x[x.len() - 3..]
    );
    // the time series has the flown part's outputs evaluated, and nothing past it
    let ts = r
        .timeseries
        .as_ref()
        .expect("the report keeps the masked time series");
    let col = |name: &str| ts.columns.iter().position(|c| c == name).unwrap();
    let (t, l, xc) = (col("time"), col("L"), col("x"));
    let flown: Vec<_> = ts.rows.iter().filter(|row| row[t] <= until).collect();
    assert!(flown.len() > 10);
    assert!(flown.iter().all(|row| row[l].is_finite() && row[l] > 0.0));
    let rest: Vec<_> = ts.rows.iter().filter(|row| row[t] > until + 1e-9).collect();
    assert!(
        !rest.is_empty()
            && rest
                .iter()
                .all(|row| row[t].is_finite() && row[xc].is_nan() && row[l].is_nan())
    );
}

/// The ladder's simulated restart: ẋ = u with u held at 2 from x(0) = 1 gives the guesses
/// x = 1 + 2t at the nodes, and the control 2 everywhere.
#[test]
fn a_held_control_flies_the_states_forward() {
    let text = r#"
name: ramp
phase:
  transcription: { type: radau, segments: 4, order: 3 }
  duration: 2.0
  components:
    - name: dynamics
      type: expr
      options: { exprs: ["xdot = u"] }
  states:
    x: { rate: xdot, initial: 1.0, guess: [0.0] }
  controls:
    u: { hold: true, guess: [0.0] }
  objective: { final: x }
driver: { type: monolithic }
"#;
    let loaded = solstice_engine::yaml::parse_problem("ramp.yaml", text, &[]).unwrap();
    let registry = solstice_components::registry();
    let held = [("u".to_string(), 2.0)].into_iter().collect();
    let names = [
        "x".to_string(),
        "u_segments".to_string(),
        "nothing".to_string(),
    ];
    let v = solstice_engine::driver::simulated_guess::simulate_horizon(
        &loaded.spec,
        &loaded.source,
        &registry,
        held,
        &names,
    )
    .unwrap();
    assert!(!v.contains_key("nothing"));
    assert_eq!(v["u_segments"], vec![2.0; 4]);
    let x = &v["x"];
    assert_eq!(x.len(), 13);
    assert!(
        (x[0] - 1.0).abs() < 1e-12 && (x[12] - 5.0).abs() < 1e-9,
        "{x:?}"
    );
    assert!(x.windows(2).all(|w| w[1] > w[0]), "{x:?}");
}

/// The steps a shifted horizon adds past the last one's end are flown with the last controls
/// held. On a tracking problem whose optimum is the ramp x = t, u = 1, that tail is the optimum
/// itself, so every warm-started horizon converges at its first iteration; repeating the last
/// node instead freezes x over the added steps and costs the interior point several more.
/// The warm start's pushes are set to 1e-9 here: the defaults (1e-2, better on real chains,
/// whose shifted starts are never optimal) move even an optimal start off its optimum.
#[test]
fn the_simulated_tail_continues_the_trajectory() {
    let text = r#"
name: track
phase:
  transcription: { type: radau, segments: 60, order: 3 }
  duration: 6.0
  components:
    - name: dynamics
      type: expr
      options:
        exprs: ["xdot = u", "L = (x - time/(1.0))^2 + (u - 1)^2"]
        variables: { time: { units: s } }
  states:
    x: { rate: xdot, initial: 0.0, guess: "t" }
  controls:
    u: { hold: true, lower: -3.0, upper: 3.0, guess: [1.0] }
  objective: { integral: L }
driver: { type: receding_horizon, horizon: 20, keep: 10, shift: 10 }
optimizer:
  type: ipm
  tolerance: 1.0e-10
  options:
    warm_start_bound_push: 1.0e-9
    warm_start_bound_frac: 1.0e-9
    warm_start_slack_bound_push: 1.0e-9
    warm_start_slack_bound_frac: 1.0e-9
    warm_start_mult_bound_push: 1.0e-9
"#;
    let registry = solstice_components::registry();
    let mut per_horizon = Vec::new();
    for tail in ["simulate", "repeat"] {
        let set = format!("driver.tail={tail}");
        let mut p =
            solstice_engine::driver::Problem::from_text("track.yaml", text, &[set], &registry)
                .unwrap();
        let r = p.run(&Default::default());
        assert_eq!(r.status, "converged", "{tail}: {}", r.message);
        assert!(r.objective.unwrap().value.abs() < 1e-12, "{tail}");
        let horizons = r.metrics["horizons"].as_array().unwrap().clone();
        assert_eq!(horizons.len(), 5);
        let warm: Vec<u64> = horizons[1..]
            .iter()
            .map(|h| h["iterations"].as_u64().unwrap())
            .collect();
        per_horizon.push(warm);
    }
    assert!(per_horizon[0].iter().all(|&n| n == 1), "{per_horizon:?}");
    assert!(per_horizon[1].iter().all(|&n| n > 1), "{per_horizon:?}");
}

/// The accuracy check replays the held controls by RK4. On ẋ = u·x with u held at 1 over 1 s,
/// four trapezoidal steps give x(1) = (1.125/0.875)⁴ = 2.7326 while the flight gives e: the
/// replay must find e (to RK4's error at 50 sub-steps) and report the difference.
#[test]
fn the_replay_flies_the_held_controls_accurately() {
    let text = r#"
name: growth
phase:
  transcription: { type: trapezoidal, segments: 4 }
  duration: 1.0
  components:
    - name: dynamics
      type: expr
      options: { exprs: ["xdot = u*x"] }
  states:
    x: { rate: xdot, initial: 1.0, guess: [1.0, 3.0] }
  controls:
    u: { hold: true, lower: 1.0, upper: 1.0, guess: [1.0] }
  objective: { final: x }
driver: { type: receding_horizon, horizon: 4, keep: 4, shift: 4, replay: { substeps: 50 } }
optimizer: { type: ipm, tolerance: 1.0e-12 }
"#;
    let registry = solstice_components::registry();
    let mut p =
        solstice_engine::driver::Problem::from_text("growth.yaml", text, &[], &registry).unwrap();
    let r = p.run(&Default::default());
    assert_eq!(r.status, "converged", "{}", r.message);
    let x = &r.metrics["replay"]["states"]["x"];
    let trapezoid = (1.125f64 / 0.875).powi(4);
    let collocation = x["collocation"].as_f64().unwrap();
    let replayed = x["replayed"].as_f64().unwrap();
    assert!((collocation - trapezoid).abs() < 1e-8, "{x}");
    assert!((replayed - std::f64::consts::E).abs() < 1e-9, "{x}");
    assert!((x["difference"].as_f64().unwrap() - (replayed - collocation)).abs() < 1e-12);
    assert_eq!(r.metrics["replay"]["steps"], 4);
    assert_eq!(x["accumulated_difference"], x["difference"]);

    // restarted from the collocation at every step, each window is one step's error alone:
    // x_k·(e^0.25 − 9/7) from x_k = (9/7)^k, summed
    let restarted = text.replace("substeps: 50 }", "substeps: 50, restart_every: 1 }");
    let mut p =
        solstice_engine::driver::Problem::from_text("growth.yaml", &restarted, &[], &registry)
            .unwrap();
    let r = p.run(&Default::default());
    assert_eq!(r.metrics["replay"]["restarts"], 3);
    let x = &r.metrics["replay"]["states"]["x"];
    let ratio = 1.125f64 / 0.875;
    let windows: f64 = (0..4)
        .map(|k| ratio.powi(k) * (0.25f64.exp() - ratio))
        .sum();
    let accumulated = x["accumulated_difference"].as_f64().unwrap();
    assert!(
        (accumulated - windows).abs() < 1e-9,
        "{accumulated} against {windows}"
    );
    // the last window's end alone is the end difference
    let last = x["difference"].as_f64().unwrap();
    assert!(
        (last - ratio.powi(3) * (0.25f64.exp() - ratio)).abs() < 1e-9,
        "{last}"
    );

    // a control that is not held per step has no replay, and says why
    let free = text.replace("hold: true, ", "");
    let mut p =
        solstice_engine::driver::Problem::from_text("growth.yaml", &free, &[], &registry).unwrap();
    let r = p.run(&Default::default());
    let why = r.metrics["replay"]["error"].as_str().unwrap();
    assert!(why.contains("`u` is not held"), "{why}");
}

/// The replay checks the phase's bounds between the nodes. With u held at 1, x = t, and the
/// output w = sin(πx) is 0 at every node (t = 0, 1, 2), where the path constraint |w| ≤ 0.5
/// holds; flown, w leaves it over (1/6, 5/6) and (7/6, 11/6), 4/3 s in all, by 0.5 at most.
/// At 50 sub-steps a step the time outside is counted to a sub-step (0.02 s) per stretch. The
/// state bound x ≤ 2.5 holds, by 0.5 at the end. Replayed in two halves (restarted every
/// step), the same figures. The flight-mode analysis's events read the same trajectory: x
/// passes 0.5 between the nodes at t = 0 and 1, at t = 0.5 by linear interpolation.
#[test]
fn the_replay_reports_bounds_left_between_the_nodes() {
    let text = r#"
name: arches
phase:
  transcription: { type: trapezoidal, segments: 2 }
  duration: 2.0
  components:
    - name: dynamics
      type: expr
      options: { exprs: ["xdot = u", "w = sin(pi*x)"] }
  states:
    x: { rate: xdot, initial: 0.0, upper: 2.5, guess: [0.0, 2.0] }
  controls:
    u: { hold: true, lower: 1.0, upper: 1.0, guess: [1.0] }
  path_constraints:
    w: { lower: -0.5, upper: 0.5 }
  objective: { final: x }
flight_modes:
  modes: [{ name: flight }]
  events: { past_half: "x >= 0.5", never: "x >= 5" }
driver: { type: receding_horizon, horizon: 2, keep: 2, shift: 2, replay: { substeps: 50 } }
optimizer: { type: ipm, tolerance: 1.0e-10 }
"#;
    let registry = solstice_components::registry();
    let h = 2.0 / 100.0;
    for restarted in [false, true] {
        let text = if restarted {
            text.replace("substeps: 50 }", "substeps: 50, restart_every: 1 }")
        } else {
            text.to_string()
        };
        let mut p =
            solstice_engine::driver::Problem::from_text("arches.yaml", &text, &[], &registry)
                .unwrap();
        let r = p.run(&Default::default());
        assert_eq!(r.status, "converged", "{}", r.message);
        let bounds = &r.metrics["replay"]["bounds"];
        let w = &bounds["path_constraints"]["w"];
        assert_eq!(w["held"], false, "{w}");
        let outside = w["time_outside_s"].as_f64().unwrap();
        assert!((outside - 4.0 / 3.0).abs() <= 2.0 * h, "{w}");
        let worst = w["worst_excursion"].as_f64().unwrap();
        assert!((worst - 0.5).abs() < 1e-9, "{w}");
        let at = w["worst_at_s"].as_f64().unwrap();
        assert!((at - 0.5).abs() < 1e-9 || (at - 1.5).abs() < 1e-9, "{w}");
        let first = w["first_outside_s"].as_f64().unwrap();
        assert!(first > 1.0 / 6.0 && first <= 1.0 / 6.0 + h, "{w}");
        let x = &bounds["states"]["x"];
        assert_eq!(x["held"], true, "{x}");
        assert_eq!(x["upper"], 2.5, "{x}");
        // the closest it came, as a negative excursion, at the end
        let margin = x["worst_excursion"].as_f64().unwrap();
        assert!((margin + 0.5).abs() < 1e-9, "{x}");
        assert!(
            (x["worst_at_s"].as_f64().unwrap() - 2.0).abs() < 1e-9,
            "{x}"
        );
        let events = &r.metrics["flight_modes"]["events"];
        let past = events["past_half"].as_array().unwrap();
        assert_eq!(past.len(), 1, "{events}");
        assert!((past[0].as_f64().unwrap() - 0.5).abs() < 1e-9, "{events}");
        assert_eq!(events["never"], serde_json::json!([]), "{events}");
    }
}

/// Several collocation elements per control step refine the dynamics while the held control
/// keeps one value per step: on ẋ = u·x with Radau of order 1 (implicit Euler), four steps
/// give x(1) = (4/3)⁴ = 3.1605 against e, and four elements in each give (16/15)¹⁶ = 2.8084.
/// The chain of two-step horizons stitches the four nodes of each step, and the replay of the
/// same four held values finds e both times.
#[test]
fn elements_per_step_refine_a_held_control_step() {
    let text = |elements: usize| {
        format!(
            r#"
name: growth
phase:
  transcription: {{ type: radau, segments: 4, order: 1, elements: {elements} }}
  duration: 1.0
  components:
    - name: dynamics
      type: expr
      options: {{ exprs: ["xdot = u*x"] }}
  states:
    x: {{ rate: xdot, initial: 1.0, guess: [1.0, 3.0] }}
  controls:
    u: {{ hold: true, lower: 1.0, upper: 1.0, guess: [1.0] }}
  objective: {{ final: x }}
driver: {{ type: receding_horizon, horizon: 2, keep: 2, shift: 2, replay: {{ substeps: 50 }} }}
optimizer: {{ type: ipm, tolerance: 1.0e-12 }}
"#
        )
    };
    let registry = solstice_components::registry();
    let mut errors = Vec::new();
    for (elements, exact) in [(1, (4.0f64 / 3.0).powi(4)), (4, (16.0f64 / 15.0).powi(16))] {
        let mut p = solstice_engine::driver::Problem::from_text(
            "growth.yaml",
            &text(elements),
            &[],
            &registry,
        )
        .unwrap();
        let r = p.run(&Default::default());
        assert_eq!(r.status, "converged", "{}", r.message);
        let x = &r.metrics["replay"]["states"]["x"];
        let collocation = x["collocation"].as_f64().unwrap();
        assert!((collocation - exact).abs() < 1e-8, "{elements}: {x}");
        let replayed = x["replayed"].as_f64().unwrap();
        assert!((replayed - std::f64::consts::E).abs() < 1e-9, "{x}");
        assert_eq!(r.metrics["replay"]["steps"], 4);
        assert_eq!(r.design_variables["u_segments"].len(), 4);
        assert_eq!(r.design_variables["x"].len(), 4 * elements + 1);
        errors.push(x["difference"].as_f64().unwrap().abs());
    }
    // first order: four times the elements, about a quarter of the error
    assert!(errors[1] < 0.25 * errors[0], "{errors:?}");
    // a segment of no elements is a clear error at its YAML location
    let e = solstice_engine::driver::Problem::from_text("growth.yaml", &text(0), &[], &registry)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("elements") && e.contains("growth.yaml:4:"),
        "{e}"
    );
}

/// A state that rides its bound ends a horizon a hair outside it (the interior point relaxes
/// bounds by about 1e-8); the next horizon is still posed, starting from it. Here x = 1 runs
/// down to its bound 0 and stays there.
#[test]
fn a_state_on_its_bound_carries_into_the_next_horizon() {
    let text = r#"
name: bound
phase:
  transcription: { type: radau, segments: 60, order: 3 }
  duration: 6.0
  components:
    - name: dynamics
      type: expr
      options: { exprs: ["xdot = u", "L = 10*x + u^2"] }
  states:
    x: { rate: xdot, initial: 1.0, lower: 0.0, guess: [1.0, 0.0] }
  controls:
    u: { hold: true, guess: [-1.0] }
  objective: { integral: L }
driver: { type: receding_horizon, horizon: 20, keep: 10, shift: 10 }
optimizer: { type: ipm, tolerance: 1.0e-8 }
"#;
    let registry = solstice_components::registry();
    let mut p =
        solstice_engine::driver::Problem::from_text("bound.yaml", text, &[], &registry).unwrap();
    let r = p.run(&Default::default());
    assert_eq!(r.status, "converged", "{}", r.message);
    assert_eq!(r.metrics["horizons"].as_array().unwrap().len(), 5);
    let x = &r.design_variables["x"];
    assert!(x.iter().all(|&v| v > -1e-7), "{x:?}");
    assert!(x.last().unwrap().abs() < 1e-6, "{x:?}");
    assert!(r.metrics["max_defect"].as_f64().unwrap() < 1e-6);
}

/// A later horizon's first node is the last horizon's kept end, where the stitched trajectory
/// flies the last horizon's step control. Radau gives that node the new horizon's first step
/// control instead, so its path constraints there must not bind it. Here the speed limit dips
/// to 1 at t = 1 s alone, the end of the 10th step (and the seam between the first two
/// horizons), and is 3 everywhere else: the all-at-once optimum flies u = 1 in the 10th step and
/// 3 in the 11th. With the first node's constraints kept, the second horizon would cap the 11th
/// at 1 as well.
#[test]
fn a_later_horizons_first_node_does_not_bind_its_first_control() {
    let text = r#"
name: seam
phase:
  transcription: { type: radau, segments: 30, order: 3 }
  duration: 3.0
  components:
    - name: dynamics
      type: expr
      options:
        exprs: ["xdot = u", "margin = 3 - 2*exp(-(time - 1)^2/1e-5) - u"]
        variables: { time: { units: s } }
  states:
    x: { rate: xdot, initial: 0.0, guess: [0.0, 6.0] }
  controls:
    u: { hold: true, lower: 0.0, upper: 5.0, guess: [2.0] }
  path_constraints:
    margin: { lower: 0.0 }
  objective: { final: x, maximize: true }
optimizer: { type: ipm, tolerance: 1.0e-10 }
"#;
    let registry = solstice_components::registry();
    let mut u = Vec::new();
    for driver in [
        "driver: { type: receding_horizon, horizon: 20, keep: 10, shift: 10 }",
        "driver: { type: monolithic }",
    ] {
        let text = format!("{text}{driver}\n");
        let mut p = solstice_engine::driver::Problem::from_text("seam.yaml", &text, &[], &registry)
            .unwrap();
        let r = p.run(&Default::default());
        assert_eq!(r.status, "converged", "{driver}: {}", r.message);
        u.push(r.design_variables["u_segments"].clone());
    }
    let (receding, all_at_once) = (&u[0], &u[1]);
    assert!((all_at_once[9] - 1.0).abs() < 1e-6, "{all_at_once:?}");
    assert!((all_at_once[10] - 3.0).abs() < 1e-6, "{all_at_once:?}");
    for (k, (a, b)) in receding.iter().zip(all_at_once).enumerate() {
        assert!((a - b).abs() < 1e-6, "step {k}: {a} against {b}");
    }
}

/// The replay's tracking autopilot flies the plan. With x' = u − x, x(0) = 0 and u held at
/// its optimum 1, one trapezoidal step of 1 s plans x(t) = 2t/3, and open loop the flight
/// ends at 1 − 1/e, 0.0345 short of the plan's 2/3. Flying x = 2t/3 exactly needs u = (2 + 2t)/3,
/// a correction of (2t − 1)/3: up to 1/3 in size, RMS √(1/27) = 0.19245. With a gain of 1000
/// the autopilot holds x to the plan within about (1/3)/1001 and applies that correction to
/// within two thousandths (it applies 1000/1001 of it, 1/1001 s late); a gain of 500 on the output y = 2x is the same law. An upper limit of
/// 1.2 cuts the correction at 0.2, where (2t − 1)/3 > 0.2: over t > 0.8, 0.2 s (the largest
/// correction is still the uncut −1/3 at the start); envelope protection on an output w = u
/// cuts it the same.
#[test]
fn the_tracking_autopilot_flies_the_plan() {
    let text = r#"
name: lag
phase:
  transcription: { type: trapezoidal, segments: 1 }
  duration: 1.0
  components:
    - name: dynamics
      type: expr
      options: { exprs: ["xdot = u - x", "y = 2*x", "cost = (u - 1)^2", "w = u"] }
  states:
    x: { rate: xdot, initial: 0.0, guess: [0.0, 0.6] }
  controls:
    u: { hold: true, lower: -5.0, upper: 5.0, guess: [0.5] }
  objective: { integral: cost }
driver: { type: receding_horizon, horizon: 1, keep: 1, shift: 1, replay: { substeps: 2000 } }
optimizer: { type: ipm, tolerance: 1.0e-12 }
"#;
    let registry = solstice_components::registry();
    let run = |replay: &str| {
        let text = text.replace("replay: { substeps: 2000 }", replay);
        let mut p =
            solstice_engine::driver::Problem::from_text("lag.yaml", &text, &[], &registry).unwrap();
        let r = p.run(&Default::default());
        assert_eq!(r.status, "converged", "{}", r.message);
        r.metrics["replay"].clone()
    };
    let open = run("replay: { substeps: 2000 }");
    let x = &open["states"]["x"];
    assert!(
        (x["collocation"].as_f64().unwrap() - 2.0 / 3.0).abs() < 1e-9,
        "{x}"
    );
    let open_difference = x["difference"].as_f64().unwrap();
    let expected = (1.0 - (-1.0f64).exp()) - 2.0 / 3.0;
    assert!((open_difference - expected).abs() < 1e-9, "{x}");
    assert_eq!(open["tracking"], serde_json::json!({}));
    assert!(open.get("tracked").is_none());

    let rms = (1.0f64 / 27.0).sqrt();
    for law in ["{ gains: { x: 1000.0 } }", "{ gains: { y: 500.0 } }"] {
        let both = run(&format!(
            "replay: {{ substeps: 2000, track: {{ u: {law} }} }}"
        ));
        // the open-loop check stays where it was, the tracked flight beside it
        assert_eq!(
            both["states"]["x"]["difference"],
            open["states"]["x"]["difference"]
        );
        let tracked = &both["tracked"];
        let d = tracked["states"]["x"]["difference"].as_f64().unwrap();
        assert!(d.abs() < 4e-4 && d.abs() > 1e-5, "{law}: {d}");
        let u = &tracked["tracking"]["u"];
        let max = u["max_abs_correction"].as_f64().unwrap();
        assert!((max - 1.0 / 3.0).abs() < 2e-3, "{u}");
        assert!(
            (u["rms_correction"].as_f64().unwrap() - rms).abs() < 1e-3,
            "{u}"
        );
        assert_eq!(u["saturated_s"], 0.0, "{u}");
        assert!((u["flown_s"].as_f64().unwrap() - 1.0).abs() < 1e-9, "{u}");
    }

    let mut limits = Vec::new();
    // the same cut by envelope protection on the output w = u, bisected on the correction
    for law in [
        "{ gains: { x: 1000.0 }, upper: 1.2 }",
        "{ gains: { x: 1000.0 }, protect: { w: { upper: 1.2 } } }",
    ] {
        let limited = run(&format!(
            "replay: {{ substeps: 2000, track: {{ u: {law} }} }}"
        ));
        let u = &limited["tracked"]["tracking"]["u"];
        // its start lags by the loop's 1 ms time constant, where the wanted correction moves on
        assert!(
            (u["max_abs_correction"].as_f64().unwrap() - 1.0 / 3.0).abs() < 5e-3,
            "{u}"
        );
        let saturated = u["saturated_s"].as_f64().unwrap();
        assert!((saturated - 0.2).abs() < 5e-3, "{law}: {u}");
        let end = limited["tracked"]["states"]["x"]["replayed"]
            .as_f64()
            .unwrap();
        limits.push(end);
    }
    // both fly the same: x ends short of the plan by what the cut correction could not add
    assert!((limits[0] - limits[1]).abs() < 1e-6, "{limits:?}");
    assert!(limits[0] < 2.0 / 3.0 - 1e-3, "{limits:?}");
}

/// A horizon that no rung solves with its states' `bound_points` is solved without them,
/// and the record says so. The double integrator x'' = u from x = −0.07, v = 0.4, with x ≤ 0
/// and u ∈ [−1, 1] held over 1 s steps, is then on x(t) = −0.07 + 0.4t + u·t²/2. At mid-step
/// that is ≤ 0 only for u ≤ −1.04, so with one bound point a step the first horizon is
/// infeasible. At the Radau nodes ((4 ∓ √6)/10 and 1 s) it is ≤ 0 for u ≤ −0.904, so without
/// the point it is feasible, and min ∫u² flies that limit. The next horizons start with
/// v ≈ −0.5 and keep their points.
#[test]
fn a_horizon_that_cannot_keep_its_bound_points_drops_them() {
    let text = r#"
name: wall_between_nodes
phase:
  transcription: { type: radau, segments: 8, order: 3 }
  duration: 8.0
  components:
    - name: dynamics
      type: expr
      options:
        exprs: ["xdot = v", "vdot = u", "L = u^2"]
  states:
    x: { rate: xdot, initial: -0.07, upper: 0.0, bound_points: 1, guess: [-0.07, -0.5] }
    v: { rate: vdot, initial: 0.4, guess: [0.4, -0.5] }
  controls:
    u: { hold: true, lower: -1.0, upper: 1.0, guess: [-1.0] }
  objective: { integral: L }
driver: { type: receding_horizon, horizon: 4, keep: 2, shift: 2, attempts: 2 }
optimizer: { type: ipm, tolerance: 1.0e-9, max_iterations: 300 }
"#;
    let mut p = common::from_text(text).unwrap();
    let r = p.run(&Default::default());
    assert_eq!(r.status, "converged", "{}", r.message);
    assert_eq!(r.metrics["horizons_without_bound_points"], 1);
    let horizons = r.metrics["horizons"].as_array().unwrap();
    assert_eq!(horizons.len(), 3);
    assert_eq!(horizons[0]["without_bound_points"], true);
    assert_eq!(horizons[0]["steps"], 4, "dropped before it is cut");
    let failed = horizons[0]["failed_attempts"].as_array().unwrap();
    // both rungs with the points failed, then the first without them converged
    assert_eq!(failed.len(), 2, "{failed:?}");
    assert!(failed
        .iter()
        .all(|f| f.get("without_bound_points").is_none()));
    for h in &horizons[1..] {
        assert!(h.get("without_bound_points").is_none(), "{h}");
        assert!(h.get("failed_attempts").is_none(), "{h}");
    }
    // the first step flies the nodes' limit, whose polynomial crosses x = 0 at mid-step
    let t2 = (4.0 + 6f64.sqrt()) / 10.0;
    let limit = (0.07 - 0.4 * t2) / (t2 * t2 / 2.0);
    let u = &r.design_variables["u_segments"];
    assert!((u[0] - limit).abs() < 1e-5, "{} against {limit}", u[0]);
    assert!(-0.07 + 0.4 * 0.5 + u[0] * 0.125 > 0.01);
    let x = &r.design_variables["x"];
    assert!(x.iter().all(|&v| v <= 1e-7), "{x:?}");
    // past the first step nothing binds: x falls away from the wall with u = 0
    assert!(u[1..].iter().all(|v| v.abs() < 1e-5), "{u:?}");
}
