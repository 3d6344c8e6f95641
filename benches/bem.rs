//! Propeller BEM benchmarks, the figures the README quotes: the APC thin-electric 10×5 of
//! CCBlade.jl's tutorial (18 stations, NACA 4412), one operating point and the 20-point J sweep,
//! each with values only (one evaluation) and with full derivatives (the evaluation and one
//! linearization: every output against every input, through the converged inflow angles).
//!
//! Run with `cargo bench --bench bem`; the peer is Python CCBlade (WISDEM 4.2.9) on the same case,
//! run beside it in the same session.

use criterion::{criterion_group, criterion_main, Criterion};
use solstice_components::propulsion::apc::apc_10x5;
use std::hint::black_box;

fn sweep() -> Vec<f64> {
    (0..20).map(|k| 0.1 + 0.5 * k as f64 / 19.0).collect()
}

fn bem(c: &mut Criterion) {
    for (name, js) in [
        ("bem_apc_1_point", vec![0.1]),
        ("bem_apc_20_points", sweep()),
    ] {
        let (component, x) = apc_10x5(&js).expect("the APC case builds");
        let mut d = component.into_discipline(js.len()).expect("set up");
        let mut y = vec![0.0; d.io().output_len()];
        let mut jac = vec![0.0; d.pattern().nnz()];
        // every iteration at a new point (the speeds moved by a few ulps), so no converged
        // inflow angle is reused from the iteration before
        let mut count = 0u64;
        let mut fresh = |x: &[f64]| -> Vec<f64> {
            count += 1;
            let mut x = x.to_vec();
            for v in &mut x[..js.len()] {
                *v *= 1.0 + 1e-12 * (count % 1000) as f64;
            }
            x
        };
        c.bench_function(&format!("{name}_values"), |b| {
            b.iter(|| {
                let x = fresh(&x);
                d.solve(black_box(&x), &mut y).expect("solves")
            })
        });
        c.bench_function(&format!("{name}_with_derivatives"), |b| {
            b.iter(|| {
                let x = fresh(&x);
                d.solve(black_box(&x), &mut y).expect("solves");
                d.linearize(&x, &y, &mut jac).expect("linearizes")
            })
        });
    }
}

criterion_group!(benches, bem);
criterion_main!(benches);
