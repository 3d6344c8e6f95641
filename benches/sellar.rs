//! Sellar benchmarks, the figures the README quotes: one MDA solve (Gauss–Seidel and Newton),
//! one total-derivative evaluation, and the whole MDF optimization (setup included).
//!
//! Run with `cargo bench --bench sellar`; compare with
//! ../shared/peers/openmdao/sellar_openmdao.py run beside it on the same machine.

use criterion::{criterion_group, criterion_main, Criterion};
use solstice_engine::driver::{Problem, RunOptions};
use solstice_engine::spec::TotalsMode;
use solstice_engine::totals::Totals;
use std::hint::black_box;

fn path(rel: &str) -> String {
    format!("{}/problems/{rel}", env!("CARGO_MANIFEST_DIR"))
}

fn load(rel: &str, set: &[&str]) -> Problem {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    Problem::load(&path(rel), &set, &solstice_components::registry()).expect("problem loads")
}

fn reset(p: &mut Problem) {
    let core = &mut p.model.core;
    let z = core.resolve("z").unwrap();
    let x = core.resolve("x").unwrap();
    let y1 = core.resolve("y1").unwrap();
    let y2 = core.resolve("y2").unwrap();
    p.model.set_source(z.source, &[5.0, 2.0]);
    p.model.set_source(x.source, &[1.0]);
    let core = &mut p.model.core;
    for r in [y1, y2] {
        let g = core.global_range(&r);
        core.values[g].fill(1.0);
    }
}

fn mda(c: &mut Criterion) {
    for (name, set) in [
        ("mda_gauss_seidel", "coupling.solver.type=gauss_seidel"),
        ("mda_newton", "coupling.solver.type=newton"),
    ] {
        let mut p = load("sellar/mda.yaml", &[set]);
        c.bench_function(name, |b| {
            b.iter(|| {
                reset(&mut p);
                black_box(p.model.run().unwrap());
            })
        });
    }
}

fn totals(c: &mut Criterion) {
    for (name, mode) in [
        ("totals_forward", TotalsMode::Forward),
        ("totals_adjoint", TotalsMode::Adjoint),
    ] {
        let mut p = load("sellar/mdf.yaml", &[]);
        p.model.run().unwrap();
        let t = &p.targets;
        let design: Vec<_> = t.design.iter().map(|d| d.var.clone()).collect();
        let mut functions = vec![t.objective.as_ref().unwrap().var.clone()];
        functions.extend(t.constraints.iter().map(|c| c.var.clone()));
        let mut totals = Totals::new(&p.model.core, &design, &functions).unwrap();
        c.bench_function(name, |b| {
            b.iter(|| black_box(totals.compute(&mut p.model.core, mode).unwrap()))
        });
    }
}

fn mdf(c: &mut Criterion) {
    for (name, rel) in [
        ("mdf_gauss_seidel", "sellar/mdf.yaml"),
        ("mdf_newton", "sellar/mdf_newton.yaml"),
    ] {
        let text = std::fs::read_to_string(path(rel)).unwrap();
        let registry = solstice_components::registry();
        c.bench_function(name, |b| {
            b.iter(|| {
                let mut p = Problem::from_text(rel, &text, &[], &registry).unwrap();
                let r = p.run(&RunOptions::default());
                assert_eq!(r.status, "converged");
                black_box(r)
            })
        });
    }
}

fn mdf_run_only(c: &mut Criterion) {
    let rel = "sellar/mdf.yaml";
    let text = std::fs::read_to_string(path(rel)).unwrap();
    let registry = solstice_components::registry();
    c.bench_function("mdf_gauss_seidel_run_only", |b| {
        b.iter_batched(
            || Problem::from_text(rel, &text, &[], &registry).unwrap(),
            |mut p| black_box(p.run(&RunOptions::default())),
            criterion::BatchSize::SmallInput,
        )
    });
}

criterion_group!(benches, mda, totals, mdf, mdf_run_only);
criterion_main!(benches);
