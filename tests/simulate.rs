//! The `simulate` driver on problems with known answers: event location, the mode equations,
//! a stop, RK4's order, and the errors of a bad mode logic.

mod common;

use solstice_engine::driver::RunOptions;

/// A tank filled at the rate its mode's equation sets (u = 1) until it holds 2.5, then drained
/// at a held u = −1 until empty: the switch falls inside a step and the run stops at t = 5.
const TANK: &str = "name: tank
phase:
  transcription: { type: trapezoidal, segments: 10 }
  duration: 10.0
  components:
    - name: tank
      type: expr
      options:
        exprs: [\"xdot = u\", \"fill_error = u - 1\"]
        variables: { u: { default: [0.0] } }
  states:
    x: { rate: xdot, initial: 0.0 }
  controls:
    u: { guess: [0.3] }
  objective: { final: x }
simulation:
  initial_mode: fill
  events:
    half: \"x >= 1.25\"
  modes:
    fill:
      solve: { fill_error: 0.0 }
      transitions: [{ when: \"x >= 2.5\", to: drain }]
    drain:
      hold: { u: -1.0 }
      transitions: [{ when: \"x <= 0\", stop: \"the tank is empty\" }]
driver: { type: simulate }
";

#[test]
fn a_transition_inside_a_step_is_located_and_a_stop_ends_the_run() {
    let mut p = common::from_text(TANK).unwrap();
    let r = p.run(&RunOptions::default());
    assert_eq!(r.status, "infeasible", "{}", r.message);
    assert!(r.message.contains("the tank is empty"), "{}", r.message);
    let m = &r.metrics;
    let modes = m["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2);
    assert_eq!(modes[0]["name"], "fill");
    assert_eq!(modes[1]["name"], "drain");
    // x = t up to 2.5, then 5 − t: exact for any integrator, so located to round-off
    let switch = modes[1]["start_s"].as_f64().unwrap();
    assert!((switch - 2.5).abs() < 1e-9, "switch at {switch}");
    let end = m["end_time_s"].as_f64().unwrap();
    assert!((end - 5.0).abs() < 1e-9, "stopped at {end}");
    let half = m["events"]["half"][0].as_f64().unwrap();
    assert!((half - 1.25).abs() < 1e-9, "event at {half}");
    // the time series runs to the last node before the stop, with the solved control
    let ts = r.timeseries.as_ref().unwrap();
    let u = ts.columns.iter().position(|c| c == "u").unwrap();
    assert_eq!(ts.rows.len(), 5);
    assert!((ts.rows[1][u] - 1.0).abs() < 1e-10);
    assert_eq!(ts.rows[4][u], -1.0);
}

/// ẋ = −x from 1 over 1 s: RK4's error at the end falls 16-fold when the step halves, and is
/// below 1e-6 at 10 steps (the classical bound h⁴/120 ≈ 8e-7 for this problem).
#[test]
fn rk4_is_fourth_order_on_exponential_decay() {
    let text = |substeps: usize| {
        format!(
            "name: decay
phase:
  transcription: {{ type: trapezoidal, segments: 10 }}
  duration: 1.0
  components:
    - name: ode
      type: expr
      options: {{ exprs: [\"xdot = -x\"], variables: {{ x: {{ default: [1.0] }} }} }}
  states:
    x: {{ rate: xdot, initial: 1.0 }}
  objective: {{ final: x }}
simulation:
  initial_mode: free
  modes: {{ free: {{}} }}
driver: {{ type: simulate, substeps: {substeps} }}
"
        )
    };
    let error = |substeps| {
        let mut p = common::from_text(&text(substeps)).unwrap();
        let r = p.run(&RunOptions::default());
        assert_eq!(r.status, "converged", "{}", r.message);
        (r.metrics["final"]["x"].as_f64().unwrap() - (-1.0f64).exp()).abs()
    };
    let (e1, e2) = (error(1), error(2));
    assert!(e1 < 1e-6, "error {e1}");
    let ratio = e1 / e2;
    assert!((ratio - 16.0).abs() < 1.0, "ratio {ratio}");
}

/// RK4 evaluates its rates four times a step, and a mode without equations runs the model once
/// per evaluation. The point a step ends on is where the next one starts, and where the march
/// settles before and after each step; it is solved once, so 10 steps run the model
/// 1 + 10 × 4 times (the start, then three inner stages and the end of each step).
#[test]
fn rk4_runs_the_model_four_times_a_step() {
    let text = "name: decay
phase:
  transcription: { type: trapezoidal, segments: 10 }
  duration: 1.0
  components:
    - name: ode
      type: expr
      options: { exprs: [\"xdot = -x\"], variables: { x: { default: [1.0] } } }
  states:
    x: { rate: xdot, initial: 1.0 }
  objective: { final: x }
simulation:
  initial_mode: free
  modes: { free: {} }
driver: { type: simulate }
";
    let mut p = common::from_text(text).unwrap();
    let r = p.run(&RunOptions::default());
    assert_eq!(r.status, "converged", "{}", r.message);
    assert_eq!(r.counts.model_evaluations, 1 + 10 * 4);
}

#[test]
fn a_mode_with_more_free_controls_than_equations_is_located() {
    let text = TANK.replace("      solve: { fill_error: 0.0 }\n", "");
    let e = common::from_text(&text).unwrap_err().to_string();
    assert!(e.contains("test.yaml:"), "{e}");
    assert!(
        e.contains("mode `fill` leaves 1 control(s) free (u)"),
        "{e}"
    );
}

#[test]
fn an_unknown_next_mode_suggests_the_closest() {
    let text = TANK.replace("to: drain", "to: drian");
    let e = common::from_text(&text).unwrap_err().to_string();
    assert!(e.contains("unknown mode `drian`"), "{e}");
    assert!(e.contains("did you mean `drain`"), "{e}");
}

#[test]
fn a_condition_without_a_comparison_is_an_error() {
    let text = TANK.replace("\"x >= 2.5\"", "\"x - 2.5\"");
    let e = common::from_text(&text).unwrap_err().to_string();
    assert!(
        e.contains("simulation.modes.fill.transitions[0].when"),
        "{e}"
    );
    assert!(e.contains("exactly one `>=` or `<=`"), "{e}");
}

#[test]
fn an_equation_on_an_unknown_variable_suggests() {
    let text = TANK.replace("solve: { fill_error: 0.0 }", "solve: { fill_eror: 0.0 }");
    let e = common::from_text(&text).unwrap_err().to_string();
    assert!(
        e.contains("unknown variable in mode `fill`'s equations `fill_eror`"),
        "{e}"
    );
    assert!(e.contains("did you mean `fill_error`"), "{e}");
}

#[test]
fn a_plot_of_an_unknown_column_suggests() {
    let text = format!("{TANK}plots:\n  - {{ file: tank.png, x: time, y: [xx] }}\n");
    let e = common::from_text(&text).unwrap_err().to_string();
    assert!(e.contains("plots[0].y[0]"), "{e}");
    assert!(e.contains("did you mean `x`"), "{e}");
}

/// A 3-D path needs its vertical column and one path; `z` is only for one; splitting by mode
/// needs modes (a simulation has them, an optimization without `flight_modes` does not).
#[test]
fn a_bad_3d_or_by_mode_plot_is_located() {
    let error = |plot: &str, text: &str| {
        let text = format!("{text}plots:\n  - {{ file: tank.png, {plot} }}\n");
        common::from_text(&text).unwrap_err().to_string()
    };
    let e = error("kind: path3d, x: time, y: [x]", TANK);
    assert!(
        e.contains("plots[0].kind") && e.contains("needs `z`"),
        "{e}"
    );
    let e = error("kind: path3d, x: time, y: [x, u], z: x", TANK);
    assert!(e.contains("plots[0].y") && e.contains("one column"), "{e}");
    let e = error("x: time, y: [x], z: x", TANK);
    assert!(e.contains("plots[0].z") && e.contains("path3d"), "{e}");
    let e = error("kind: path3d, x: time, y: [x], z: xx", TANK);
    assert!(
        e.contains("plots[0].z") && e.contains("did you mean `x`"),
        "{e}"
    );
    // the simulation's modes split the curves; without a simulation there is nothing to split by
    let text = format!("{TANK}plots:\n  - {{ file: tank.png, x: time, y: [x], by_mode: true }}\n");
    assert!(common::from_text(&text).is_ok());
    let optimization = format!(
        "{}driver: {{ type: monolithic }}\n",
        TANK.split("simulation:").next().unwrap()
    );
    let e = error("x: time, y: [x], by_mode: true", &optimization);
    assert!(
        e.contains("plots[0].by_mode") && e.contains("flight modes"),
        "{e}"
    );
}

#[test]
fn the_simulate_driver_without_a_simulation_section_fails_with_its_shape() {
    let text =
        TANK[..TANK.find("simulation:").unwrap()].to_string() + "driver: { type: simulate }\n";
    let mut p = common::from_text(&text).unwrap();
    let r = p.run(&RunOptions::default());
    assert_eq!(r.status, "failed");
    assert!(
        r.message.contains("needs a `simulation` section"),
        "{}",
        r.message
    );
}
