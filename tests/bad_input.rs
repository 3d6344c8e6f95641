//! Bad input: each case a clear message naming the place, and never a panic.

mod common;

use solstice_engine::driver::RunOptions;

fn err(text: &str) -> String {
    match common::from_text(text) {
        Ok(_) => panic!("expected an error for:\n{text}"),
        Err(e) => e.to_string(),
    }
}

const SELLAR_HEAD: &str = "name: t
components:
  - name: d1
    type: sellar.discipline1
    promotes: [\"*\"]
  - name: d2
    type: sellar.discipline2
    promotes: [\"*\"]
";

#[test]
fn yaml_syntax_error_has_file_line_column() {
    let e = err("name: t\ncomponents:\n  - name: d1\n    type: [sellar\n");
    assert!(e.starts_with("test.yaml:"), "{e}");
    let parts: Vec<&str> = e.split(':').collect();
    assert!(
        parts[1].trim().parse::<usize>().is_ok() && parts[2].trim().parse::<usize>().is_ok(),
        "{e}"
    );
}

#[test]
fn unknown_component_type_suggests() {
    let e = err("name: t\ncomponents:\n  - name: d1\n    type: sellar.dicipline1\n");
    assert!(e.contains("test.yaml:4:11"), "{e}");
    assert!(
        e.contains("unknown component type `sellar.dicipline1`"),
        "{e}"
    );
    assert!(
        e.contains("did you mean") && e.contains("`sellar.discipline1`"),
        "{e}"
    );
}

#[test]
fn unknown_option_suggests() {
    let e = err("name: t\ncomponents:\n  - name: d1\n    type: sellar.discipline1\n    options: { coupled: 0.3 }\n");
    assert!(
        e.contains("unknown option of `sellar.discipline1` `coupled`"),
        "{e}"
    );
    assert!(e.contains("did you mean `coupling`"), "{e}");
    assert!(e.contains("test.yaml:5"), "{e}");
}

#[test]
fn unknown_driver_suggests() {
    let e = err(&format!("{SELLAR_HEAD}driver: {{ type: mdff }}\n"));
    assert!(e.contains("did you mean `mdf`"), "{e}");
}

#[test]
fn connection_to_missing_variable() {
    let e = err(&format!(
        "{SELLAR_HEAD}connections:\n  - {{ from: y1, to: d2.y3 }}\n"
    ));
    assert!(e.contains("unknown input `d2.y3`"), "{e}");
    assert!(e.contains("did you mean"), "{e}");
    assert!(e.contains("test.yaml:10"), "{e}");
    let e = err(&format!(
        "{SELLAR_HEAD}connections:\n  - {{ from: y7, to: d2.y1 }}\n"
    ));
    assert!(e.contains("unknown output `y7`"), "{e}");
}

#[test]
fn shape_mismatch_names_both_ends() {
    let e = err("name: t
components:
  - name: a
    type: expr
    options: { exprs: [\"y = 2*x\"] }
  - name: b
    type: expr
    options: { exprs: [\"w = sum(v)\"], variables: { v: { shape: [3] } } }
connections:
  - { from: a.y, to: b.v }
");
    assert!(e.contains("shape mismatch"), "{e}");
    assert!(e.contains("a.y") && e.contains("b.v"), "{e}");
    assert!(e.contains("test.yaml:10"), "{e}");
}

#[test]
fn incompatible_units_name_both_ends() {
    let e = err("name: t
components:
  - name: a
    type: expr
    options: { exprs: [\"m = 2*x\"], variables: { m: { units: kg } } }
  - name: b
    type: expr
    options: { exprs: [\"w = 3*L\"], variables: { L: { units: m } } }
connections:
  - { from: a.m, to: b.L }
");
    assert!(e.contains("cannot connect `a.m` to `b.L`"), "{e}");
    assert!(
        e.contains("kg") && e.contains("(mass)") && e.contains("(length)"),
        "{e}"
    );
}

#[test]
fn units_convert_at_connection() {
    let mut p = common::from_text(
        "name: t
components:
  - name: a
    type: expr
    options: { exprs: [\"L = 2*x\"], variables: { L: { units: ft } } }
  - name: b
    type: expr
    options: { exprs: [\"w = 1*L\"], variables: { L: { units: m }, w: { units: m } } }
connections:
  - { from: a.L, to: b.L }
inputs: { a.x: 0.5 }
",
    )
    .unwrap();
    let r = p.run(&RunOptions::default());
    assert_eq!(r.status, "converged");
    // 1 ft = 0.3048 m exactly (NIST SP 811)
    let w = p.model.core.resolve("b.w").unwrap();
    let v = p.model.core.values[p.model.core.global_range(&w)][0];
    assert!((v - 0.3048).abs() < 1e-15, "{v}");
}

#[test]
fn duplicate_component_name() {
    let e = err("name: t\ncomponents:\n  - { name: d1, type: sellar.discipline1 }\n  - { name: d1, type: sellar.discipline2 }\n");
    assert!(e.contains("component `d1`"), "{e}");
    assert!(e.contains("used twice"), "{e}");
    assert!(e.contains("test.yaml:4"), "{e}");
}

#[test]
fn design_variable_bounds_reversed() {
    let e = err(&format!(
        "{SELLAR_HEAD}design_variables:\n  x: {{ lower: 5.0, upper: 1.0 }}\n"
    ));
    assert!(e.contains("lower bound 5 is above upper bound 1"), "{e}");
    assert!(e.contains("test.yaml:10"), "{e}");
}

#[test]
fn unconnected_input_warns_and_strict_fails() {
    let p = common::from_text(SELLAR_HEAD).unwrap();
    let w = p.model.warnings.join("\n");
    assert!(w.contains("`z`") && w.contains("`x`"), "{w}");
    // the CLI turns the warning into an error with --strict
    let dir = std::env::temp_dir().join("solstice_strict_test");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("p.yaml");
    std::fs::write(&file, SELLAR_HEAD).unwrap();
    let bin = env!("CARGO_BIN_EXE_solstice");
    let out = std::process::Command::new(bin)
        .args(["check", file.to_str().unwrap(), "--strict"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("not connected"), "{stderr}");
    let ok = std::process::Command::new(bin)
        .args(["check", file.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(ok.status.success());
}

#[test]
fn cli_errors_exit_non_zero_without_panicking() {
    let bin = env!("CARGO_BIN_EXE_solstice");
    let dir = std::env::temp_dir().join("solstice_cli_bad");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.yaml");
    std::fs::write(
        &file,
        "name: t\ncomponents:\n  - name: d1\n    type: nope\n",
    )
    .unwrap();
    for cmd in ["run", "check", "check-partials", "graph"] {
        let out = std::process::Command::new(bin)
            .args([cmd, file.to_str().unwrap()])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1), "{cmd}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains("bad.yaml:4:11"), "{cmd}: {stderr}");
        assert!(!stderr.contains("panicked"), "{cmd}: {stderr}");
    }
    let out = std::process::Command::new(bin)
        .args(["run", "/nonexistent/p.yaml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
}

const NAN_PROBLEM: &str = "name: nan_region
components:
  - name: f_cmp
    type: expr
    options: { exprs: [\"f = (x - 5)^2 + 0*sqrt(3 - x)\"] }
    promotes: [\"*\"]
inputs: { x: 1.0 }
design_variables:
  x: { lower: 0.0, upper: 10.0 }
objective: f
driver: { type: mdf }
";

#[test]
fn nan_is_reported_with_component_and_inputs() {
    let mut p = common::from_text(NAN_PROBLEM).unwrap();
    let x = p.model.core.resolve("x").unwrap();
    p.model.set_source(x.source, &[4.0]);
    let e = p.model.run().unwrap_err();
    assert_eq!(e.component, "f_cmp");
    assert_eq!(e.inputs, vec![("x".to_string(), vec![4.0])]);
    assert!(e.to_string().contains("NaN"), "{e}");
}

#[test]
fn nan_during_optimization_backs_off_and_keeps_the_best_point() {
    let mut p = common::from_text(NAN_PROBLEM).unwrap();
    let r = p.run(&RunOptions::default());
    assert!(
        r.status == "converged" || r.status == "failed",
        "{}",
        r.status
    );
    let x = r.design_variables["x"][0];
    let f = r.objective.unwrap().value;
    assert!(x <= 3.0 && f.is_finite(), "x = {x}, f = {f}");
    // better than the start point f(1) = 16
    assert!(f < 16.0, "{f}");
}

/// A flight-mode event that reads no column of the time series names its place and the
/// column it meant.
#[test]
fn an_event_on_an_unknown_column_names_its_place() {
    let e = err("name: t
phase:
  transcription: { type: trapezoidal, segments: 2 }
  duration: 2.0
  components:
    - { name: dynamics, type: expr, options: { exprs: [\"xdot = u\"] } }
  states:
    x: { rate: xdot, initial: 0.0 }
  controls:
    u: { lower: 1.0, upper: 1.0 }
  objective: { final: x }
flight_modes:
  modes: [{ name: flight }]
  events: { past_half: \"xx >= 0.5\" }
");
    assert!(e.contains("test.yaml:14"), "{e}");
    assert!(
        e.contains("`xx` is not a time-series column (did you mean x"),
        "{e}"
    );
}

/// The replay's tracking autopilot names its place when a gain reads a variable the phase does
/// not have, when it tracks a control that is not held or that the replay already solves for,
/// and when its limits are reversed.
#[test]
fn a_tracking_law_on_unknown_names_says_where() {
    let file = |replay: &str| {
        format!(
            "name: t
phase:
  transcription: {{ type: trapezoidal, segments: 2 }}
  duration: 2.0
  components:
    - {{ name: dynamics, type: expr, options: {{ exprs: [\"xdot = u - v\", \"y = 2*x\"] }} }}
  states:
    x: {{ rate: xdot, initial: 0.0 }}
  controls:
    u: {{ hold: true, lower: -1.0, upper: 1.0 }}
    v: {{ lower: 0.0, upper: 0.0 }}
  objective: {{ final: x }}
driver:
  type: receding_horizon
  horizon: 2
  keep: 2
  shift: 2
  replay: {replay}
"
        )
    };
    let e = err(&file("{ track: { u: { gains: { xx: 1.0 } } } }"));
    assert!(e.contains("test.yaml:18"), "{e}");
    assert!(
        e.contains("`xx` is not a state or variable of the phase (did you mean `x`"),
        "{e}"
    );
    // an output is a variable a gain may read
    assert!(common::from_text(&file("{ track: { u: { gains: { y: 1.0 } } } }")).is_ok());
    let e = err(&file("{ track: { uu: { gains: { x: 1.0 } } } }"));
    assert!(
        e.contains("`uu` is not a control of the phase (did you mean `u`"),
        "{e}"
    );
    let e = err(&file("{ track: { v: { gains: { x: 1.0 } } } }"));
    assert!(e.contains("`v` is not held"), "{e}");
    let e = err(&file(
        "{ solve: { y: u }, track: { u: { gains: { x: 1.0 } } } }",
    ));
    assert!(e.contains("cannot also be tracked"), "{e}");
    let e = err(&file(
        "{ track: { u: { gains: { x: 1.0 }, lower: 0.5, upper: 0.2 } } }",
    ));
    assert!(e.contains("lower 0.5 > upper 0.2"), "{e}");
    let e = err(&file(
        "{ track: { u: { gains: { x: 1.0 }, protect: { ww: { lower: 0.0 } } } } }",
    ));
    assert!(e.contains("`ww` is not a state or variable"), "{e}");
    let e = err(&file(
        "{ track: { u: { gains: { x: 1.0 }, protect: { y: { lower: 1.0, upper: 0.0 } } } } }",
    ));
    assert!(e.contains("the envelope is inconsistent"), "{e}");
    let e = err(&file("{ solve: { yy: u } }"));
    assert!(e.contains("`yy` is not a state or variable"), "{e}");
}

/// An optimizer's settings are checked at load, where they are written: a misspelled IPOPT
/// option (against pounce's registry), a value of the wrong kind or out of IPOPT's range, and
/// a bad field of the optimizer's own.
#[test]
fn bad_optimizer_settings_are_located_at_load() {
    let with = |optimizer: &str| {
        err(&format!(
            "{SELLAR_HEAD}objective: obj\noptimizer: {optimizer}\n"
        ))
    };
    let e = with("{ type: ipm, options: { bound_pushh: 0.1 } }");
    assert!(e.contains("test.yaml:10"), "{e}");
    assert!(e.contains("unknown IPOPT option `bound_pushh`"), "{e}");
    assert!(e.contains("`bound_push`"), "{e}");
    let e = with("{ type: ipm, options: { mu_init: fast } }");
    assert!(e.contains("`mu_init` takes a number"), "{e}");
    let e = with("{ type: ipm, options: { max_iter: -3 } }");
    assert!(e.contains("`max_iter` must be ≥ 0, found -3"), "{e}");
    let e = with("{ type: ipm, options: { mu_strategy: adaptve } }");
    assert!(e.contains("did you mean `adaptive`"), "{e}");
    let e = with("{ type: ipm, tolerance: 0.0 }");
    assert!(
        e.contains("optimizer.tolerance") && e.contains("positive"),
        "{e}"
    );
    let e = with("{ type: sqp, tolerance: -1.0 }");
    assert!(
        e.contains("optimizer `sqp`") && e.contains("optimizer.tolerance"),
        "{e}"
    );
}

/// A number is given to IPOPT as the kind of option it is: `mu_init: 1` is a real number and
/// `max_iter: 4.0` a whole one, where they used to fail the solve.
#[test]
fn an_option_takes_its_registered_kind_of_number() {
    let r = common::run(
        "ocp/brachistochrone.yaml",
        &[
            "optimizer.options.mu_init=1",
            "optimizer.options.max_iter=4.0",
        ],
    );
    assert_eq!(r.status, "max_iterations", "{}", r.message);
    assert!(r.message.contains("after 4 iterations"), "{}", r.message);
}

/// A sub-problem's own optimizer is checked at load too, where it is written.
#[test]
fn a_subproblems_optimizer_is_checked_where_it_is_written() {
    let e = common::load_error(
        "sellar/mdf.yaml",
        &["subproblems[1]={name: shared, design_variables: [z], optimizer: {type: ipm, options: {tol: -1.0}}}"],
        "a negative tol is refused",
    );
    assert!(e.contains("subproblems[1].optimizer.options.tol"), "{e}");
    assert!(e.contains("`tol` must be > 0"), "{e}");
}
