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
fn every_problem_loads_and_runs() {
    let all = common::all_problems();
    assert!(all.len() >= 4, "{all:?}");
    for rel in all {
        let mut p = common::load(&rel, &[]).unwrap_or_else(|e| panic!("{rel}: {e}"));
        let r = p.run(&Default::default());
        assert_eq!(r.status, "converged", "{rel}: {}", r.message);
    }
}
