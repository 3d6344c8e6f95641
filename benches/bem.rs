//! Propeller BEM benchmarks, the figures the README quotes: the APC thin-electric 10×5 of
//! CCBlade.jl's tutorial (18 stations, NACA 4412), one operating point and the 20-point J sweep,
//! each with values only (one evaluation) and with full derivatives (one linearization: every
//! output against every input, through the converged inflow angles).
//!
//! Run with `cargo bench --bench bem`; the peer is Python CCBlade (WISDEM 4.2.9) on the same case,
//! run beside it in the same session.

use criterion::{criterion_group, criterion_main, Criterion};
use solstice_components::propulsion::apc::apc_10x5;
use solstice_engine::prelude::*;
use std::hint::black_box;

fn sweep() -> Vec<f64> {
    (0..20).map(|k| 0.1 + 0.5 * k as f64 / 19.0).collect()
}

fn bem(c: &mut Criterion) {
    for (name, js) in [("bem_apc_1_point", vec![0.1]), ("bem_apc_20_points", sweep())] {
        let (component, x) = apc_10x5(&js).expect("the APC case builds");
        let mut d = AutoDiff::explicit_on(component, js.len()).expect("set up");
        let mut y = vec![0.0; d.io().output_len()];
        c.bench_function(&format!("{name}_values"), |b| {
            b.iter(|| d.solve(black_box(&x), &mut y).expect("solves"))
        });
        d.solve(&x, &mut y).expect("solves");
        let mut jac = vec![0.0; d.pattern().nnz()];
        c.bench_function(&format!("{name}_derivatives"), |b| {
            b.iter(|| {
                d.linearize(black_box(&x), &y, &mut jac)
                    .expect("linearizes")
            })
        });
    }
}

criterion_group!(benches, bem);
criterion_main!(benches);
