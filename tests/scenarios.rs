//! Scenarios: the `gauss_seidel` driver over whole problem files, and what it says about bad
//! scenario input.

mod common;

use solstice_engine::driver::{Problem, RunOptions};

/// A directory of its own for one test's files.
fn scratch(test: &str) -> std::path::PathBuf {
    let dir =
        std::env::temp_dir().join(format!("solstice-scenarios-{}-{test}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Writes `files` into a scratch directory and loads the first.
fn load_files(test: &str, files: &[(&str, &str)]) -> Result<Problem, String> {
    let dir = scratch(test);
    for (name, text) in files {
        std::fs::write(dir.join(name), text).expect("write");
    }
    let main = dir.join(files[0].0);
    Problem::load(
        &main.to_string_lossy(),
        &[],
        &solstice_components::registry(),
    )
    .map_err(|e| e.to_string())
}

#[test]
fn sellar_between_two_files_reaches_the_coupled_block_s_fixed_point() {
    let block = common::run("sellar/mda.yaml", &[]);
    let files = common::run("sellar/scenarios/gauss_seidel.yaml", &[]);
    assert_eq!(files.status, "converged", "{}", files.message);
    for y in ["y1", "y2"] {
        let a = block.outputs[y][0];
        let b = files.metrics[y].as_f64().unwrap();
        assert!((a - b).abs() < 1e-8 * a.abs(), "{y}: block {a}, files {b}");
    }
    let obj = block.outputs["obj"][0];
    let derived = files.metrics["obj"].as_f64().unwrap();
    assert!((obj - derived).abs() < 1e-8 * obj, "obj {obj} vs {derived}");
    // Gauss–Seidel between the files is the block's own iteration, one level up: it contracts
    // (Sellar's coupling derivative is small), a sweep at a time, and records every sweep
    let sweeps = files.metrics["iterations"].as_array().unwrap();
    assert_eq!(sweeps.len(), files.iterations);
    assert!(
        files.iterations > 3 && files.iterations < 30,
        "{}",
        files.iterations
    );
    let first = sweeps[1]["change"].as_f64().unwrap();
    let last = sweeps.last().unwrap()["change"].as_f64().unwrap();
    assert!(last < 1e-10 && first > 1e-6, "{first} → {last}");
    assert_eq!(sweeps[0]["subproblems"][1]["status"], "converged");
}

#[test]
fn a_set_can_shorten_a_scenario_through_the_including_file() {
    // `--set quantities.x=2` reaches the nested file through the scenario's `set`
    let mut p = common::load("sellar/scenarios/gauss_seidel.yaml", &["quantities.x=2.0"]).unwrap();
    let r = p.run(&RunOptions::default());
    let y1 = r.metrics["y1"].as_f64().unwrap();
    let mut direct = common::load("sellar/mda.yaml", &["inputs.x=2.0"]).unwrap();
    let d = direct.run(&RunOptions::default());
    assert!((d.outputs["y1"][0] - y1).abs() < 1e-8 * y1);
}

const D1: &str =
    "name: d1\ncomponents:\n  - { name: d1, type: sellar.discipline1, promotes: [\"*\"] }\n\
                  inputs: { z: [5.0, 2.0], x: 1.0, y2: 1.0 }\n";

#[test]
fn an_unknown_quantity_in_a_set_names_its_place_and_suggests() {
    let top = "name: top\nquantities: { coupled_y2: 1.0 }\ndriver: { type: gauss_seidel }\n\
               subproblems:\n  - name: one\n    problem: d1.yaml\n    set: { inputs.y2: \"2*coupled_y3\" }\n";
    let e = load_files("unknown_quantity", &[("top.yaml", top), ("d1.yaml", D1)]).unwrap_err();
    assert!(e.contains("top.yaml:7"), "{e}");
    assert!(
        e.contains("`coupled_y3`") && e.contains("did you mean `coupled_y2`"),
        "{e}"
    );
}

#[test]
fn a_result_from_nowhere_and_a_bad_reduction_are_load_errors() {
    let top = "name: top\ndriver: { type: gauss_seidel }\nsubproblems:\n  - name: one\n    \
               problem: d1.yaml\n    results: { y1: \"output.y1\" }\n";
    let e = load_files("bad_root", &[("top.yaml", top), ("d1.yaml", D1)]).unwrap_err();
    assert!(e.contains("did you mean `outputs`"), "{e}");
    let top = "name: top\ndriver: { type: gauss_seidel }\nsubproblems:\n  - name: one\n    \
               problem: d1.yaml\n    results: { y1: \"maximum(outputs.y1)\" }\n";
    let e = load_files("bad_reduction", &[("top.yaml", top), ("d1.yaml", D1)]).unwrap_err();
    assert!(e.contains("`maximum` is not a reduction"), "{e}");
}

#[test]
fn a_missing_file_a_typo_inside_it_and_a_file_that_includes_itself() {
    let top = "name: top\ndriver: { type: gauss_seidel }\nsubproblems:\n  - name: one\n    \
               problem: d0.yaml\n";
    let e = load_files("missing", &[("top.yaml", top), ("d1.yaml", D1)]).unwrap_err();
    assert!(e.contains("scenario `one`") && e.contains("d0.yaml"), "{e}");
    let typo = D1.replace("inputs:", "input:");
    let top = "name: top\ndriver: { type: gauss_seidel }\nsubproblems:\n  - name: one\n    \
               problem: d1.yaml\n";
    let e = load_files("typo", &[("top.yaml", top), ("d1.yaml", &typo)]).unwrap_err();
    assert!(e.contains("d1.yaml:4") && e.contains("inputs"), "{e}");
    let selfish = "name: top\ndriver: { type: gauss_seidel }\nsubproblems:\n  - name: again\n    \
                   problem: top.yaml\n";
    let e = load_files("selfish", &[("top.yaml", selfish)]).unwrap_err();
    assert!(e.contains("include itself"), "{e}");
}

#[test]
fn scenarios_and_design_variable_sub_problems_do_not_mix() {
    let top = "name: top\ndriver: { type: gauss_seidel }\nsubproblems:\n  - name: one\n    \
               problem: d1.yaml\n  - name: two\n    design_variables: [x]\n";
    let e = load_files("mixed", &[("top.yaml", top), ("d1.yaml", D1)]).unwrap_err();
    assert!(e.contains("every sub-problem is a scenario"), "{e}");
}

#[test]
fn a_scenario_that_cannot_be_read_back_fails_with_the_sweeps_so_far() {
    let top = "name: top\ndriver: { type: gauss_seidel }\nsubproblems:\n  - name: one\n    \
               problem: d1.yaml\n    results: { y1: \"metrics.nothing\" }\n";
    let mut p = load_files("unreadable", &[("top.yaml", top), ("d1.yaml", D1)]).unwrap();
    let r = p.run(&RunOptions::default());
    assert_eq!(r.status, "failed");
    assert!(r.message.contains("metrics.nothing"), "{}", r.message);
    assert_eq!(r.metrics["iterations"].as_array().unwrap().len(), 1);
}

/// The summary formulas see the final quantities and, as `first_NAME`, the first sweep's: the
/// first sweep starts from y2 = 1, so its y1 differs from the fixed point's by a known amount.
/// A name that is neither is a load error with its place and a suggestion.
#[test]
fn the_summary_reads_the_final_and_the_first_sweep() {
    let summary = r#"driver.summary={y1_change: "y1 - first_y1", doubled: "2*y1_change"}"#;
    let r = common::run("sellar/scenarios/gauss_seidel.yaml", &[summary]);
    assert_eq!(r.status, "converged", "{}", r.message);
    let sweeps = r.metrics["iterations"].as_array().unwrap();
    let first_y1 = sweeps[0]["quantities"]["y1"].as_f64().unwrap();
    let y1 = r.metrics["y1"].as_f64().unwrap();
    let change = r.metrics["y1_change"].as_f64().unwrap();
    assert!(
        (change - (y1 - first_y1)).abs() < 1e-12 && change.abs() > 1e-3,
        "{change}"
    );
    assert_eq!(r.metrics["doubled"].as_f64().unwrap(), 2.0 * change);
    assert!(r.metrics.get("summary_errors").is_none());

    let typo = r#"driver.summary={gain: "y1 - first_y3"}"#;
    let e = common::load("sellar/scenarios/gauss_seidel.yaml", &[typo])
        .map(|_| ())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`driver.summary.gain`") && e.contains("first_y3") && e.contains("`first_y1`"),
        "{e}"
    );
}

/// An infeasible problem: x² ≤ −1.
const INFEASIBLE: &str = "name: bad
components:
  - name: f
    type: expr
    options: { exprs: [\"y = x\", \"c = x^2\"] }
    promotes: [\"*\"]
design_variables: { x: { initial: 1.0, lower: -5.0, upper: 5.0 } }
objective: { name: y }
constraints: { c: { upper: -1.0 } }
driver: { type: mdf }
optimizer: { type: sqp }
";

/// A scenario that runs but fails stops the sweeps there, as `failed`, naming it: the scenarios
/// after it would work from its broken result. `continue_after_failure` goes on.
#[test]
fn a_failed_scenario_stops_the_sweeps_unless_told_to_go_on() {
    let top = |go_on: bool| {
        format!(
            "name: top\ndriver: {{ type: gauss_seidel, max_iterations: 3, \
             continue_after_failure: {go_on} }}\nsubproblems:\n  - name: bad\n    \
             problem: bad.yaml\n    results: {{ y: \"design_variables.x\" }}\n  - name: after\n    \
             problem: d1.yaml\n"
        )
    };
    let stop = top(false);
    let mut p = load_files(
        "failed_stop",
        &[
            ("top.yaml", &stop),
            ("bad.yaml", INFEASIBLE),
            ("d1.yaml", D1),
        ],
    )
    .unwrap();
    let r = p.run(&RunOptions::default());
    assert_eq!(r.status, "failed");
    assert!(r.message.contains("scenario `bad` failed"), "{}", r.message);
    let sweeps = r.metrics["iterations"].as_array().unwrap();
    assert_eq!(sweeps.len(), 1);
    assert_eq!(sweeps[0]["subproblems"].as_array().unwrap().len(), 1);
    assert_eq!(sweeps[0]["subproblems"][0]["status"], "infeasible");

    let go_on = top(true);
    let mut p = load_files(
        "failed_go_on",
        &[
            ("top.yaml", &go_on),
            ("bad.yaml", INFEASIBLE),
            ("d1.yaml", D1),
        ],
    )
    .unwrap();
    let r = p.run(&RunOptions::default());
    assert_ne!(r.status, "converged");
    let sweeps = r.metrics["iterations"].as_array().unwrap();
    assert_eq!(sweeps.len(), 3);
    assert_eq!(sweeps[2]["subproblems"].as_array().unwrap().len(), 2);
}
