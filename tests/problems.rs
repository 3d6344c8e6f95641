//! Every problem under problems/ loads, validates against the schema's shape, and runs; and the
//! shipped schema is the one the spec types generate.

mod common;

#[test]
fn schema_file_is_current() {
    let path = format!("{}/schemas/problem.schema.json", env!("CARGO_MANIFEST_DIR"));
    let shipped: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("schema file exists")).unwrap();
    let generated = solstice_engine::spec::problem_schema();
    assert!(
        shipped == generated,
        "schemas/problem.schema.json is stale: regenerate it with `cargo run -- schema > schemas/problem.schema.json`"
    );
}

#[test]
fn every_problem_validates_against_the_schema() {
    let path = format!("{}/schemas/problem.schema.json", env!("CARGO_MANIFEST_DIR"));
    let schema: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let validator = jsonschema::validator_for(&schema).expect("the schema compiles");
    for rel in common::all_problems() {
        let file = common::problem_path(&rel);
        let text = std::fs::read_to_string(&file).unwrap();
        let value = solstice_engine::yaml::to_json(&file, &text).unwrap();
        let errors: Vec<String> = validator
            .iter_errors(&value)
            .map(|e| format!("{} at {}", e, e.instance_path()))
            .collect();
        assert!(errors.is_empty(), "{rel}: {errors:#?}");
    }
    // and the schema rejects what the loader rejects
    let bad = serde_json::json!({ "name": "x", "components": [], "driverr": {} });
    assert!(!validator.is_valid(&bad));
}

#[test]
fn every_problem_loads_and_runs() {
    let all = common::all_problems();
    assert!(all.len() >= 4, "{all:?}");
    // the Hock–Schittkowski suite has its own test, with its own pass rate (tests/hs_suite.rs)
    for rel in all.into_iter().filter(|r| !r.starts_with("hs/")) {
        // a long run goes in its shortened form (`metadata.quick_check`)
        let quick = common::load(&rel, &[])
            .unwrap_or_else(|e| panic!("{rel}: {e}"))
            .spec
            .metadata
            .quick_check;
        let quick: Vec<&str> = quick.iter().map(String::as_str).collect();
        let mut p = common::load(&rel, &quick).unwrap_or_else(|e| panic!("{rel}: {e}"));
        let r = p.run(&Default::default());
        // a quick check that cuts a fixed-point scheme's sweeps may stop at its limit, having
        // run everything once; it must never fail
        let limited = quick
            .iter()
            .any(|q| q.starts_with("driver.max_iterations="));
        let accepted = r.status == "converged" || (limited && r.status == "max_iterations");
        assert!(accepted, "{rel}: {} ({})", r.status, r.message);
    }
}

/// `try_resolve` (the quiet probe) finds exactly what `resolve` finds, indexed or not, and
/// nothing where `resolve` reports an error.
#[test]
fn the_quiet_probe_agrees_with_resolve() {
    let p = common::load("ocp/brachistochrone.yaml", &[]).expect("loads");
    let core = &p.model.core;
    for name in [
        "x", "xdot", "theta", "x[0]", "x[30]", "x[31]", "nope", "x[one]", "time",
    ] {
        let quiet = core.try_resolve(name).map(|r| (r.source, r.start, r.size));
        let loud = core.resolve(name).ok().map(|r| (r.source, r.start, r.size));
        assert_eq!(quiet, loud, "{name}");
    }
    assert!(core.try_resolve("x").is_some() && core.try_resolve("nope").is_none());
    assert!(core.resolve("xdott").unwrap_err().contains("did you mean"));
}
