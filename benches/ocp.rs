//! Optimal-control and NLP benchmarks, the figures the README quotes: the brachistochrone under
//! Radau (10 and 100 elements) and trapezoidal collocation (1,000 nodes), the SRHALE reference
//! horizon, and the whole Hock–Schittkowski suite. Each iteration builds the problem from its YAML
//! and solves it with `monolithic` + `ipm` (exact Hessians).
//!
//! Run with `cargo bench --bench ocp`; compare with ../shared/peers/ocp/brach_casadi.py and
//! srhale_casadi.py run beside it.

use criterion::{criterion_group, criterion_main, Criterion};
use solstice_engine::driver::{Problem, RunOptions};
use std::hint::black_box;

fn path(rel: &str) -> String {
    format!("{}/problems/{rel}", env!("CARGO_MANIFEST_DIR"))
}

fn solve(rel: &str, set: &[String], registry: &solstice_engine::registry::Registry) -> f64 {
    let mut p = Problem::load(&path(rel), set, registry).expect("problem loads");
    let r = p.run(&RunOptions::default());
    assert_eq!(r.status, "converged", "{rel} {set:?}: {}", r.message);
    r.objective.map_or(f64::NAN, |o| o.value)
}

fn brachistochrone(c: &mut Criterion) {
    let registry = solstice_components::registry();
    let mut group = c.benchmark_group("brachistochrone");
    group.sample_size(10);
    for (name, t) in [
        ("radau3_x10", "{type: radau, segments: 10, order: 3}"),
        ("radau3_x100", "{type: radau, segments: 100, order: 3}"),
        (
            "trapezoidal_1000_nodes",
            "{type: trapezoidal, segments: 999}",
        ),
    ] {
        let set = vec![format!("phase.transcription={t}")];
        group.bench_function(name, |b| {
            b.iter(|| black_box(solve("ocp/brachistochrone.yaml", &set, &registry)))
        });
    }
    group.finish();
}

fn srhale_horizon(c: &mut Criterion) {
    let registry = solstice_components::registry();
    let mut group = c.benchmark_group("srhale_horizon_reference");
    group.sample_size(10);
    group.bench_function("radau3_x75_held_controls", |b| {
        b.iter(|| black_box(solve("bench/srhale_horizon_reference.yaml", &[], &registry)))
    });
    group.finish();
}

fn hs_suite(c: &mut Criterion) {
    let registry = solstice_components::registry();
    let dir = path("hs");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .expect("problems/hs")
        .filter_map(|e| e.ok())
        .map(|e| format!("hs/{}", e.file_name().to_string_lossy()))
        .filter(|f| f.ends_with(".yaml"))
        .collect();
    files.sort();
    let mut group = c.benchmark_group("hock_schittkowski");
    group.sample_size(10);
    for (name, set) in [
        ("suite_sqp_mdf", Vec::new()),
        (
            "suite_ipm_monolithic",
            vec![
                "driver={type: monolithic}".to_string(),
                "optimizer={type: ipm}".to_string(),
            ],
        ),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                for f in &files {
                    let mut p = Problem::load(&path(f), &set, &registry).expect("loads");
                    black_box(p.run(&RunOptions::default()));
                }
            })
        });
    }
    group.finish();
}

criterion_group!(benches, brachistochrone, srhale_horizon, hs_suite);
criterion_main!(benches);
