//! One problem file, every coupling strategy: `--set driver.type=...` on Sellar's MDF file
//! reaches OpenMDAO's optimum under each, and bad decompositions are clear errors.

mod common;

/// OpenMDAO's MDF optimum (its test suite's `SellarDerivatives`).
const F_OPT: f64 = 3.183393951640614;

#[test]
fn sellar_reaches_the_same_optimum_under_every_driver() {
    for (driver, tol) in [
        ("mdf", 1e-6),
        ("monolithic", 1e-6),
        ("gauss_seidel", 1e-4),
        ("atc", 1e-4),
    ] {
        let set = format!("driver.type={driver}");
        let r = common::run("sellar/mdf.yaml", &[&set]);
        assert_eq!(r.status, "converged", "{driver}: {}", r.message);
        let f = r.objective.as_ref().unwrap().value;
        assert!((f - F_OPT).abs() < tol, "{driver}: f = {f}");
        assert!(r.design_variables["x"][0].abs() < 1e-4, "{driver}");
        // every run says how often the disciplines ran
        assert!(r.counts.component_evaluations > 0, "{driver}");
    }
}

#[test]
fn gauss_seidel_records_every_sweep() {
    let r = common::run(
        "sellar/mdf.yaml",
        &["driver={type: gauss_seidel, coupling: [y1, y2], metrics: [y1]}"],
    );
    assert_eq!(r.status, "converged", "{}", r.message);
    let sweeps = r.metrics["iterations"].as_array().unwrap();
    assert_eq!(sweeps.len(), r.iterations);
    let first = &sweeps[0]["subproblems"];
    assert_eq!(first[0]["name"], "local");
    assert_eq!(first[1]["name"], "shared");
    assert_eq!(first[0]["status"], "converged");
    // the last sweep changed nothing, the first a lot
    assert!(sweeps.last().unwrap()["change"].as_f64().unwrap() < 1e-6);
    assert!(sweeps[0]["change"].as_f64().unwrap() > 0.1);
    let y1 = sweeps.last().unwrap()["metrics"]["y1"][0].as_f64().unwrap();
    assert!((y1 - 3.16).abs() < 1e-6, "y1 = {y1}");
}

#[test]
fn relaxed_sweeps_reach_the_same_point_in_more_sweeps() {
    let plain = common::run("sellar/mdf.yaml", &["driver.type=gauss_seidel"]);
    let damped = common::run(
        "sellar/mdf.yaml",
        &["driver={type: gauss_seidel, relaxation: 0.5, tolerance: 1.0e-8, max_iterations: 100}"],
    );
    assert_eq!(damped.status, "converged", "{}", damped.message);
    assert!((damped.objective.unwrap().value - F_OPT).abs() < 1e-4);
    assert!(damped.iterations > plain.iterations);
}

#[test]
fn the_sweep_order_matters_and_the_stall_is_reported_honestly() {
    // z first binds con1 at x = 1: no step in x alone stays feasible, a fixed point that is
    // not the optimum; the driver reports where it stopped, not a false optimum
    let r = common::run(
        "sellar/mdf.yaml",
        &[
            "driver.type=gauss_seidel",
            "subproblems=[{name: shared, design_variables: [z]}, {name: local, design_variables: [x]}]",
        ],
    );
    assert_eq!(r.status, "converged", "{}", r.message);
    let f = r.objective.unwrap().value;
    assert!(f > F_OPT + 0.5, "f = {f}");
    assert_eq!(r.design_variables["x"][0], 1.0);
}

#[test]
fn a_subproblem_may_be_solved_by_the_monolithic_driver() {
    let r = common::run(
        "sellar/mdf.yaml",
        &[
            "driver.type=gauss_seidel",
            "optimizer.type=ipm",
            "subproblems=[{name: local, design_variables: [x]}, {name: shared, design_variables: [z], driver: {type: monolithic}}]",
        ],
    );
    assert_eq!(r.status, "converged", "{}", r.message);
    assert!((r.objective.unwrap().value - F_OPT).abs() < 1e-4);
}

fn load_err(set: &[&str]) -> String {
    common::load("sellar/mdf.yaml", set)
        .unwrap_err()
        .to_string()
}

#[test]
fn bad_decompositions_name_the_yaml_location() {
    let e = load_err(&["subproblems[1].design_variables=[zz]"]);
    assert!(e.contains("`zz`") && e.contains("did you mean `z`"), "{e}");
    assert!(e.contains("subproblems[1].design_variables[0]"), "{e}");

    let e = load_err(&["subproblems[1].design_variables=[z, x]"]);
    assert!(
        e.contains("`x` belongs to sub-problem `local` already"),
        "{e}"
    );

    let e = load_err(&["subproblems[0].objective=objj"]);
    assert!(
        e.contains("objj") && e.contains("subproblems[0].objective"),
        "{e}"
    );

    let e = load_err(&["subproblems[0].driver={type: gauss_seidel}"]);
    assert!(e.contains("use `mdf` or `monolithic`"), "{e}");
}

#[test]
fn gauss_seidel_without_subproblems_says_what_is_missing() {
    let r = common::run(
        "sellar/mdf.yaml",
        &["driver.type=gauss_seidel", "subproblems=[]"],
    );
    assert_eq!(r.status, "failed");
    assert!(r.message.contains("needs `subproblems`"), "{}", r.message);
}

/// The all-in-one optimum of ../shared/peers/openmdao/kim_atc_reference.py (SLSQP from z = 1).
const KIM_OPT: f64 = 17.588711908512;

#[test]
fn kim2003_under_atc_mdf_and_monolithic() {
    let r = common::run("atc/kim2003.yaml", &[]);
    assert_eq!(r.status, "converged", "{}", r.message);
    let f = r.objective.unwrap().value;
    assert!((f - KIM_OPT).abs() < 5e-3 * KIM_OPT, "atc: f = {f}");
    assert!(r.metrics["consistency"].as_f64().unwrap() < 1e-3);
    let history = r.metrics["iterations"].as_array().unwrap();
    assert_eq!(history.len(), r.iterations);
    // three elements, each solved once per outer iteration
    assert_eq!(r.metrics["element_solves"], 3 * r.iterations);
    // the elements' own analyses are counted as discipline evaluations
    assert!(r.counts.component_evaluations as u64 > r.metrics["element_solves"].as_u64().unwrap());
    assert!(history[0]["consistency"].as_f64().unwrap() > 0.1);

    for set in [
        &["driver.type=mdf"][..],
        &["driver.type=monolithic"],
        &["driver={type: monolithic, explicit_outputs: variables}"],
        &["driver.type=monolithic", "optimizer.type=ipm"],
    ] {
        let r = common::run("atc/kim2003.yaml", set);
        assert_eq!(r.status, "converged", "{set:?}: {}", r.message);
        let f = r.objective.unwrap().value;
        assert!((f - KIM_OPT).abs() < 1e-6 * KIM_OPT, "{set:?}: f = {f}");
    }
    // all 14 variables and the 4 equalities when the solved outputs are variables
    let r = common::run(
        "atc/kim2003.yaml",
        &["driver={type: monolithic, explicit_outputs: variables}"],
    );
    assert_eq!(r.metrics["variables"], 14);
    assert_eq!(r.metrics["consistency_constraints"], 4);
}

fn kim_err(set: &[&str]) -> String {
    common::load("atc/kim2003.yaml", set)
        .unwrap_err()
        .to_string()
}

#[test]
fn bad_hierarchies_name_the_yaml_location() {
    let e = kim_err(&["atc.elements[0].parent=subsystem2"]);
    assert!(e.contains("exactly one top element"), "{e}");

    let e = kim_err(&[
        "atc.elements[1].parent=subsystem2",
        "atc.elements[2].parent=subsystem1",
    ]);
    assert!(
        e.contains("cycle") && e.contains("atc.elements[1].parent"),
        "{e}"
    );

    let e = kim_err(&["atc.elements[1].parent=sytem"]);
    assert!(e.contains("did you mean") && e.contains("`system`"), "{e}");

    // a link the child's components neither compute nor read
    let e = kim_err(&["atc.elements[1].links=[z3, z12]"]);
    assert!(
        e.contains("link `z12`") && e.contains("atc.elements[1].links[1]"),
        "{e}"
    );

    let e = kim_err(&["atc.elements[2].components=[subsystem3]"]);
    assert!(
        e.contains("did you mean") && e.contains("`subsystem2`"),
        "{e}"
    );
}

#[test]
fn atc_without_a_hierarchy_says_what_is_missing() {
    let r = common::run("hs/hs071.yaml", &["driver.type=atc"]);
    assert_eq!(r.status, "failed");
    assert!(r.message.contains("needs `atc.elements`"), "{}", r.message);
}

/// With an inner loop (the element solves repeated until targets and responses settle) the
/// weights may grow, as in Tosserams et al.'s exact form: fewer outer iterations, a tighter
/// answer, more element solves.
#[test]
fn atc_with_an_inner_loop_grows_its_weights_safely() {
    let set = "driver={type: atc, inner_iterations: 30, inner_tolerance: 1.0e-7, beta: 2.2}";
    for (rel, extra, optimum) in [
        ("atc/kim2003.yaml", None, KIM_OPT),
        ("sellar/mdf.yaml", Some("driver.type=atc"), F_OPT),
    ] {
        let mut args = vec![set];
        if let Some(e) = extra {
            args.insert(0, e);
        }
        let r = common::run(rel, &args);
        assert_eq!(r.status, "converged", "{rel}: {}", r.message);
        let f = r.objective.unwrap().value;
        assert!((f - optimum).abs() < 1e-5 * optimum, "{rel}: f = {f}");
        assert!(r.metrics["consistency"].as_f64().unwrap() < 1e-5);
        let history = r.metrics["iterations"].as_array().unwrap();
        let w: Vec<f64> = history
            .iter()
            .map(|h| h["max_weight"].as_f64().unwrap())
            .collect();
        assert!(w.last().unwrap() > &w[0], "the weights grew: {w:?}");
        assert!(
            r.iterations < 30,
            "{rel}: {} outer iterations",
            r.iterations
        );
    }
}
