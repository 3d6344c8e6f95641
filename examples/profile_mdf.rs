//! Times the pieces of the Sellar MDF run (setup, run) for profiling:
//! `cargo run --release --example profile_mdf [setup|run]`.
use solstice_engine::driver::{Problem, RunOptions};
use std::time::Instant;

fn main() {
    let which = std::env::args().nth(1).unwrap_or_default();
    let rel = "problems/sellar/mdf.yaml";
    let text = std::fs::read_to_string(rel).expect("run from the repository root");
    let registry = solstice_components::registry();
    let n = 3000;
    if which != "run" {
        let t = Instant::now();
        for _ in 0..n {
            let _ = Problem::from_text(rel, &text, &[], &registry).unwrap();
        }
        println!(
            "setup: {:.1} us",
            t.elapsed().as_secs_f64() / n as f64 * 1e6
        );
    }
    if which != "setup" {
        let mut probs: Vec<Problem> = (0..n)
            .map(|_| Problem::from_text(rel, &text, &[], &registry).unwrap())
            .collect();
        let t = Instant::now();
        for p in &mut probs {
            let r = p.run(&RunOptions::default());
            assert_eq!(r.status, "converged");
        }
        println!("run: {:.1} us", t.elapsed().as_secs_f64() / n as f64 * 1e6);
    }
}
