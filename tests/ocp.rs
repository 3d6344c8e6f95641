//! Optimal control: the brachistochrone under every transcription, and bad phase input.

mod common;

/// The known optimum (Dymos documentation; CasADi+IPOPT gives 1.8016031 on Radau N = 10 here).
const TF: f64 = 1.8016;

/// t_f on 100 Radau elements of degree 3 by IPOPT 3.14 through CasADi 3.8.2
/// (`../shared/peers/ocp/brach_casadi.py --N 100`, 2026-12-14).
const TF_RADAU_100_CASADI: f64 = 1.801603122385355;

fn tf(set: &[&str]) -> (f64, serde_json::Value) {
    let r = common::run("ocp/brachistochrone.yaml", set);
    assert_eq!(r.status, "converged", "{set:?}: {}", r.message);
    (r.objective.unwrap().value, r.metrics)
}

#[test]
fn brachistochrone_under_every_transcription() {
    for t in [
        "phase.transcription={type: radau, segments: 10, order: 3}",
        "phase.transcription={type: radau, segments: 5, order: 5}",
        "phase.transcription={type: trapezoidal, segments: 100}",
        "phase.transcription={type: hermite_simpson, segments: 30}",
    ] {
        let (f, m) = tf(&[t]);
        assert!((f - TF).abs() < 1e-3, "{t}: t_f = {f}");
        assert!(
            m["max_consistency_residual"].as_f64().unwrap() < 1e-6,
            "{t}"
        );
        assert_eq!(m["exact_hessian"], true);
    }
    // Radau at 10 elements of degree 3 is high order: it matches CasADi's 1.8016031 closely
    let (f, _) = tf(&[]);
    assert!((f - 1.8016031).abs() < 1e-6, "{f}");
}

/// `optimizer.linear_solver: faer` (the default: faer's supernodal LBLᵀ) reaches FERAL's
/// optimum on the brachistochrone, trapezoidal at 100 nodes and Radau, in as many iterations to
/// within two, and reports its work in `metrics.linear_solver`.
#[test]
fn the_faer_kkt_solver_reaches_ferals_optimum() {
    for t in [
        "phase.transcription={type: trapezoidal, segments: 100}",
        "phase.transcription={type: radau, segments: 10, order: 3}",
    ] {
        let feral = common::run(
            "ocp/brachistochrone.yaml",
            &[t, "optimizer.linear_solver=feral"],
        );
        assert_eq!(feral.status, "converged", "{t}: {}", feral.message);
        let faer = common::run(
            "ocp/brachistochrone.yaml",
            &[t, "optimizer.linear_solver=faer"],
        );
        assert_eq!(faer.status, "converged", "{t}: {}", faer.message);
        // FERAL's work is pounce's own and not counted; faer's is, an iteration at least one
        // factorization
        assert!(feral.metrics["linear_solver"].is_null());
        let ls = &faer.metrics["linear_solver"];
        assert_eq!(ls["solver"], "faer", "{ls}");
        assert!(ls["factorizations"].as_u64().unwrap() as usize >= faer.iterations);
        assert!(ls["factor_time_s"].as_f64().unwrap() > 0.0, "{ls}");
        let (a, b) = (
            feral.objective.unwrap().value,
            faer.objective.unwrap().value,
        );
        assert!((a - b).abs() < 1e-8 * a, "{t}: {a} against {b}");
        assert!(feral.iterations.abs_diff(faer.iterations) <= 2, "{t}");
    }
}

#[test]
fn the_time_series_has_one_row_per_node() {
    let mut p = common::load("ocp/brachistochrone.yaml", &[]).unwrap();
    let r = p.run(&Default::default());
    assert_eq!(r.status, "converged");
    let (cols, rows) = p.timeseries().map(|t| (t.columns, t.rows)).unwrap();
    assert_eq!(cols, vec!["time", "x", "y", "v", "theta"]);
    assert_eq!(rows.len(), 31);
    // the boundary conditions hold at the ends
    let (first, last) = (&rows[0], &rows[30]);
    assert_eq!(
        (first[0], first[1], first[2], first[3]),
        (0.0, 0.0, 10.0, 0.0)
    );
    assert!((last[1] - 10.0).abs() < 1e-9 && (last[2] - 5.0).abs() < 1e-9);
}

fn phase_error(edit: &str, with: &str) -> String {
    let path = common::problem_path("ocp/brachistochrone.yaml");
    let text = std::fs::read_to_string(path).unwrap().replace(edit, with);
    match common::from_text(&text) {
        Ok(_) => panic!("expected an error after replacing `{edit}`"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_phase_input_is_located() {
    let e = phase_error(
        "type: radau, segments: 10, order: 3",
        "type: radau2, segments: 10",
    );
    assert!(
        e.contains("unknown type `radau2`") && e.contains("radau"),
        "{e}"
    );
    assert!(e.contains("test.yaml:8"), "{e}");

    let e = phase_error("x: { rate: xdot,", "x: { rate: xdott,");
    assert!(
        e.contains("`xdott`") && e.contains("did you mean") && e.contains("xdot"),
        "{e}"
    );
    assert!(e.contains("test.yaml:22"), "{e}");

    let e = phase_error(
        "v: { rate: vdot, initial: 0.0,",
        "v: { rate: vdot, initial: 0.0, lower: 1.0,",
    );
    assert!(
        e.contains("state `v`") && e.contains("outside its bounds"),
        "{e}"
    );

    let e = phase_error(
        "theta: { lower: 0.01, upper: 179.9,",
        "theta: { lower: 0.01, upper: -1.0,",
    );
    assert!(
        e.contains("`theta`") && e.contains("above upper bound"),
        "{e}"
    );

    let text = "name: t\nphase:\n  transcription: { type: trapezoidal, segments: 4 }\n  duration: 1.0\n  components: []\n  states: {}\n  objective: { final: time }\n";
    let e = common::from_text(text).unwrap_err().to_string();
    assert!(
        e.contains("at least one state") && e.contains("test.yaml:6"),
        "{e}"
    );
}

#[test]
fn a_floor_and_a_rate_penalty_shape_the_brachistochrone() {
    let mut p = common::load("ocp/brachistochrone_wall.yaml", &[]).unwrap();
    let r = p.run(&Default::default());
    assert_eq!(r.status, "converged", "{}", r.message);
    let (cols, rows) = p.timeseries().map(|t| (t.columns, t.rows)).unwrap();
    let (iy, it) = (
        cols.iter().position(|c| c == "y").unwrap(),
        cols.iter().position(|c| c == "time").unwrap(),
    );
    let lowest = rows.iter().map(|r| r[iy]).fold(f64::INFINITY, f64::min);
    assert!(
        lowest >= 5.0 - 1e-7,
        "the path constraint holds at every node: {lowest}"
    );
    let tf = rows.last().unwrap()[it];
    // the free optimum dips below y = 5, so the floor must cost time, but little
    assert!(tf > TF + 1e-4 && tf < TF + 0.01, "t_f = {tf}");
    // the penalty is small, positive, and enters the objective
    let j = r.objective.unwrap().value;
    assert!(j > tf && j < tf + 0.01, "J = {j}, t_f = {tf}");
    // a second transcription agrees on the constrained optimum
    let trap = common::run(
        "ocp/brachistochrone_wall.yaml",
        &["phase.transcription={type: hermite_simpson, segments: 40}"],
    );
    assert_eq!(trap.status, "converged");
    assert!((trap.objective.unwrap().value - j).abs() < 2e-3);
}

/// `step` instead of `segments`: the count follows the duration, also when `--set` changes the
/// duration; a step that does not divide the duration, that disagrees with `segments`, or that
/// meets a free duration is an error at `phase.transcription`.
#[test]
fn a_step_sets_the_segment_count_from_the_duration() {
    let by_step = "phase.transcription={type: radau, step: 0.1, order: 3}";
    let monolithic = "driver={type: monolithic}";
    let count = common::run("ocp/regulator.yaml", &[monolithic]);
    let step = common::run("ocp/regulator.yaml", &[monolithic, by_step]);
    assert_eq!(step.status, "converged", "{}", step.message);
    // 200 segments of 3 Radau nodes, plus the first node
    assert_eq!(step.design_variables["x"].len(), 601);
    let (a, b) = (
        count.objective.unwrap().value,
        step.objective.unwrap().value,
    );
    assert_eq!(a, b);
    // a shorter phase at the same step: 100 segments
    let short = common::run(
        "ocp/regulator.yaml",
        &[monolithic, by_step, "phase.duration=10.0"],
    );
    assert_eq!(short.design_variables["x"].len(), 301);

    let error = |set: &[&str]| match common::load("ocp/regulator.yaml", set) {
        Ok(_) => panic!("{set:?} was accepted"),
        Err(e) => e.to_string(),
    };
    let e = error(&["phase.transcription={type: radau, step: 0.3, order: 3}"]);
    assert!(
        e.contains("not a whole number of 0.3 s steps") && e.contains("phase.transcription"),
        "{e}"
    );
    let e = error(&["phase.transcription.step=0.2"]);
    assert!(
        e.contains("`segments: 200` and `step: 0.2` disagree") && e.contains("100 segments"),
        "{e}"
    );
    let e = error(&["phase.transcription={type: radau, order: 3}"]);
    assert!(e.contains("needs `segments: N`"), "{e}");
    let e = common::load(
        "ocp/brachistochrone.yaml",
        &["phase.transcription={type: radau, step: 0.1}"],
    )
    .err()
    .map(|e| e.to_string())
    .unwrap_or_default();
    assert!(e.contains("needs a fixed duration"), "{e}");
}

/// `bound_points` holds a state's collocation polynomial within its bounds between the nodes.
/// The minimum-time double integrator (x' = v, v' = u, |u| ≤ 1, from rest at 0 to rest at 1)
/// with v ≤ 0.3 accelerates to the cap, coasts and brakes: t_f = 0.6 + 0.91/0.3 = 3.6333 s.
/// Radau 3 on 20 elements keeps v ≤ 0.3 at its nodes, but the cubic through the nodes of the
/// element where v reaches the cap swings past it. With three points inside each element it
/// keeps the cap there too (`v_between`), swings less, and the time can only grow.
#[test]
fn bound_points_keep_the_polynomial_inside_a_state_bound() {
    use solstice_engine::phase::transcription::{interior_points, radau};
    let text = "name: capped_double_integrator
phase:
  transcription: { type: radau, segments: 20, order: 3 }
  duration: { lower: 1.0, upper: 10.0, initial: 4.0 }
  components:
    - { name: eom, type: expr, options: { exprs: [\"xdot = v\", \"vdot = u\"] } }
  states:
    x: { rate: xdot, initial: 0.0, final: 1.0, guess: [0.0, 1.0] }
    v: { rate: vdot, initial: 0.0, final: 0.0, upper: 0.3, guess: [0.2] }
  controls:
    u: { lower: -1.0, upper: 1.0, guess: [0.0] }
  objective: { final: time }
driver: { type: monolithic, initialize: defaults }
optimizer: { type: ipm, tolerance: 1.0e-9 }
";
    let run = |text: &str| {
        let mut p = common::from_text(text).unwrap();
        let r = p.run(&Default::default());
        assert_eq!(r.status, "converged", "{}", r.message);
        let (cols, rows) = p.timeseries().map(|t| (t.columns, t.rows)).unwrap();
        let iv = cols.iter().position(|c| c == "v").unwrap();
        let v: Vec<f64> = rows.iter().map(|row| row[iv]).collect();
        (r.objective.unwrap().value, v, r.constraints)
    };
    // the cubics at 19 points inside each element
    let fine = interior_points(&radau(20, 3).tau, 3, 19);
    let peak = |v: &[f64]| {
        let mut y = vec![0.0; fine.nrows];
        fine.apply(v, &mut y);
        y.iter().copied().fold(f64::NEG_INFINITY, f64::max)
    };
    let (free_tf, free_v, _) = run(text);
    assert!((free_tf - 3.6333).abs() < 2e-3, "t_f = {free_tf}");
    assert!(free_v.iter().all(|&x| x <= 0.3 + 1e-7));
    let swing = peak(&free_v);
    assert!(swing > 0.31, "the cubic peaks at {swing}");

    let (tf, v, constraints) = run(&text.replace("upper: 0.3,", "upper: 0.3, bound_points: 3,"));
    let between = &constraints["v_between"];
    assert_eq!(between.value.len(), 60);
    assert!(between.satisfied, "{between:?}");
    assert!(
        between.value.iter().all(|&x| x <= 0.3 + 1e-7),
        "{between:?}"
    );
    let held = peak(&v);
    assert!(held - 0.3 < 0.5 * (swing - 0.3), "{held} against {swing}");
    assert!(
        tf >= free_tf - 1e-9 && tf < free_tf + 0.01,
        "{tf} against {free_tf}"
    );
    // a state with no bounds has none to keep
    let e = phase_error("x: { rate: xdot,", "x: { bound_points: 2, rate: xdot,");
    assert!(e.contains("no bounds to keep between the nodes"), "{e}");
    assert!(e.contains("test.yaml:22"), "{e}");
}

/// `ref0` on a state and a control (Dymos's offset: scaled = (value − ref0)/(ref − ref0)) moves
/// what the interior point sees, not the optimum; `ref0` equal to `ref` is refused where it
/// is written.
#[test]
fn an_offset_in_the_scaling_keeps_the_brachistochrones_optimum() {
    let (plain, _) = tf(&[]);
    let (offset, _) = tf(&[
        "phase.states.y={rate: ydot, initial: 10.0, final: 5.0, guess: [10.0, 5.0], ref0: 5.0, ref: 10.0}",
        "phase.controls.theta={lower: 0.01, upper: 179.9, units: deg, guess: [5.0, 100.5], ref0: 90.0, ref: 180.0}",
    ]);
    assert!((offset - plain).abs() < 1e-7, "{offset} against {plain}");
    let e = common::load_error(
        "ocp/brachistochrone.yaml",
        &["phase.states.v={rate: vdot, initial: 0.0, guess: [0.0, 9.9], ref0: 2.0, ref: 2.0}"],
        "ref0 = ref is refused",
    );
    assert!(e.contains("`ref` and `ref0` must differ"), "{e}");
    assert!(e.contains("phase.states.v.ref0"), "{e}");
}

/// A constraint's `ref0` (OpenMDAO's offset: scaled = (value − ref0)/(ref − ref0), and the
/// bounds alike) is applied by `ipm` as if it were written into the constraint: the reference
/// horizon bounded by `x² + y² ≤ 9e6` with `ref0: 9e6, ref: 1e7` takes the same iterations, to
/// the same bits, as with `x² + y² − 9e6 ≤ 0` and `ref: 1e6`, and reports the constraint in its
/// own units. A `ref0` beside a `scaler`, or equal to `ref`, is refused where it is written.
#[test]
fn a_constraint_offset_is_the_offset_written_into_the_constraint() {
    let text = std::fs::read_to_string(common::problem_path("bench/srhale_horizon_reference.yaml"))
        .expect("the reference horizon");
    let (expr, bound) = (
        "\"radius2 = (x^2 + y^2)/1.0e6 - 9.0\"",
        "radius2: { upper: 0.0 }",
    );
    assert!(text.contains(expr) && text.contains(bound));
    let set = ["phase.transcription.segments=8", "phase.duration=120"];
    let solve = |e: &str, b: &str| {
        let t = text.replace(expr, e).replace(bound, b);
        let mut p = common::from_text_with(&t, &set).expect("the variant loads");
        p.run(&solstice_engine::driver::RunOptions::default())
    };
    let by_ref0 = solve(
        "\"radius2 = x^2 + y^2\"",
        "radius2: { upper: 9.0e6, ref0: 9.0e6, ref: 1.0e7 }",
    );
    let written = solve(
        "\"radius2 = x^2 + y^2 - 9.0e6\"",
        "radius2: { upper: 0.0, ref: 1.0e6 }",
    );
    for r in [&by_ref0, &written] {
        assert_eq!(r.status, "converged", "{}", r.message);
    }
    assert_eq!(by_ref0.iterations, written.iterations);
    let (a, b) = (
        by_ref0.objective.as_ref().unwrap().value,
        written.objective.as_ref().unwrap().value,
    );
    assert_eq!(a.to_bits(), b.to_bits(), "{a} against {b}");
    // the report keeps the constraint in m²: on the circle, 9e6 (the written form's 0)
    let (r0, w) = (
        &by_ref0.constraints["radius2"].value,
        &written.constraints["radius2"].value,
    );
    let most = r0.iter().cloned().fold(f64::MIN, f64::max);
    assert!((most - 9.0e6).abs() < 1e-3, "largest x² + y² {most}");
    for (v, u) in r0.iter().zip(w) {
        assert!((v - 9.0e6 - u).abs() < 1e-6, "{v} against {u} + 9e6");
    }
    let e = common::load_error(
        "bench/srhale_horizon_reference.yaml",
        &["phase.path_constraints.radius2={upper: 0.0, scaler: 2.0, ref0: 1.0}"],
        "scaler beside ref0 is refused",
    );
    assert!(e.contains("not both"), "{e}");
    assert!(e.contains("at `phase.path_constraints.radius2`"), "{e}");
    let e = common::load_error(
        "bench/srhale_horizon_reference.yaml",
        &["phase.path_constraints.radius2={upper: 0.0, ref0: 1.0, ref: 1.0}"],
        "ref0 = ref is refused",
    );
    assert!(e.contains("`ref` and `ref0` must differ"), "{e}");
    assert!(e.contains("phase.path_constraints.radius2.ref0"), "{e}");
}

/// `defect_ref` scales a state's defects alone (Dymos's option): the optimum is the same, and a
/// scale that is not positive is refused where it is written.
#[test]
fn a_defect_reference_keeps_the_brachistochrones_optimum() {
    let (plain, _) = tf(&[]);
    let (scaled, _) = tf(&[
        "phase.states.x={rate: xdot, initial: 0.0, final: 10.0, guess: [0.0, 10.0], ref: 10.0, defect_ref: 0.1}",
    ]);
    assert!((scaled - plain).abs() < 1e-7, "{scaled} against {plain}");
    let e = common::load_error(
        "ocp/brachistochrone.yaml",
        &["phase.states.v={rate: vdot, initial: 0.0, guess: [0.0, 9.9], defect_ref: -1.0}"],
        "a negative defect_ref is refused",
    );
    assert!(e.contains("phase.states.v.defect_ref"), "{e}");
    assert!(e.contains("must be positive"), "{e}");
}

/// On the NLP that CasADi's script poses (θ in radians, nothing scaled), `ipm` takes IPOPT's own
/// iterations: 11 at 10 Radau elements of degree 3 and 15 at 100, as IPOPT 3.14 (MUMPS) through
/// CasADi 3.8.2 takes there (`../shared/peers/ocp/brach_casadi.py --N 10` and `--N 100`,
/// measured beside this on 2026-12-14), and the same t_f to 1e-9. The two NLPs were compared
/// entry by entry at the start (point, constraints, Jacobian: the same to 1e-14, up to their
/// order and the defects' sign). The file's own θ in degrees is Dymos's formulation, another
/// NLP, and takes 12 and 16.
#[test]
fn the_casadi_formulation_takes_ipopts_iterations() {
    let radians = "phase.controls.theta={lower: 1.7453292519943296e-4, upper: 3.1398473349229358, units: rad, guess: [0.08726646259971647, 1.7540558982543013]}";
    for (segments, ipopt, tf_casadi) in
        [(10, 11, 1.8016031143580746), (100, 15, TF_RADAU_100_CASADI)]
    {
        let t = format!("phase.transcription={{type: radau, segments: {segments}, order: 3}}");
        let r = common::run("ocp/brachistochrone.yaml", &[&t, radians]);
        assert_eq!(r.status, "converged", "{segments}: {}", r.message);
        assert_eq!(r.iterations, ipopt, "{segments} elements");
        let f = r.objective.unwrap().value;
        assert!((f - tf_casadi).abs() < 1e-9, "{segments}: {f}");
    }
}

/// A free duration's `ref` (Dymos's `duration_ref`) scales what the optimizer sees, not the
/// optimum; unscaled by default; a reference that is not positive is refused where it is
/// written.
#[test]
fn a_duration_reference_keeps_the_brachistochrones_optimum() {
    let fine = "phase.transcription={type: radau, segments: 100, order: 3}";
    let (plain, m) = tf(&[fine]);
    let (scaled, m_scaled) = tf(&[
        fine,
        "phase.duration={lower: 0.5, upper: 10.0, initial: 2.0, ref: 10.0}",
    ]);
    for f in [plain, scaled] {
        assert!((f - TF_RADAU_100_CASADI).abs() < 1e-9, "{f}");
    }
    // the optimizer sees another NLP (16 iterations unscaled, 21 with the reference)
    let iterations = |m: &serde_json::Value| m["optimizer_history"].as_array().map(Vec::len);
    assert_ne!(iterations(&m), iterations(&m_scaled));
    let e = common::load_error(
        "ocp/brachistochrone.yaml",
        &["phase.duration={lower: 0.5, upper: 10.0, initial: 2.0, ref: 0.0}"],
        "a zero duration ref is refused",
    );
    assert!(e.contains("phase.duration.ref"), "{e}");
    assert!(e.contains("must be positive"), "{e}");
}

/// `optimizer.refused`: the brachistochrone's positions and speed enter its Lagrangian linearly
/// and have no bounds, so their diagonals in the KKT matrix are zero, and faer's LBLᵀ, which
/// cannot delay a pivot to a later supernode, refuses the first matrix. By default (`perturb`)
/// pounce perturbs it, and judges the Hessian degenerate after three refusals; `reorder`
/// rebuilds the ordering once to pair those rows with multipliers, after which nothing is
/// refused, and `feral` does as much. The optimum is the same; at 1,000 Radau elements
/// (README) the iterations fall from 34 to FERAL's 25.
#[test]
fn a_refused_kkt_matrix_is_reordered_or_handed_to_feral() {
    let fine = "phase.transcription={type: radau, segments: 100, order: 3}";
    let (plain, perturbed) = tf(&[fine]);
    let refused = |m: &serde_json::Value| m["linear_solver"]["refused"].as_u64().unwrap();
    assert!(refused(&perturbed) > 1, "{}", perturbed["linear_solver"]);
    for choice in ["reorder", "feral"] {
        let (f, m) = tf(&[fine, &format!("optimizer.refused={choice}")]);
        assert!((f - plain).abs() < 1e-9, "{choice}: {f} against {plain}");
        assert!((f - TF_RADAU_100_CASADI).abs() < 1e-9, "{choice}: {f}");
        assert_eq!(refused(&m), 1, "{choice}: {}", m["linear_solver"]);
        assert_eq!(m["linear_solver"]["feral_factorizations"], 0, "{choice}");
    }
    let e = common::load_error(
        "ocp/brachistochrone.yaml",
        &["optimizer.refused=delay"],
        "an unknown choice is refused",
    );
    assert!(e.contains("`delay`") && e.contains("perturb"), "{e}");
}
