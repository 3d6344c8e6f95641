//! The Hock–Schittkowski suite (problems/hs/, 67 problems with their published optima in
//! `metadata.known_optimum`): `sqp` under `mdf` and `ipm` under `monolithic` (exact Hessians),
//! each against the published optimum to 1e-6 relative, and `ipm` again with its unperturbed
//! KKT trials skipped after a wrong inertia (`skip_unperturbed_trials: 5`). Prints the table.

mod common;

struct Row {
    name: String,
    sqp: (f64, String, usize),
    ipm: (f64, String, usize),
    ipm_skip: (f64, String, usize),
    optimum: f64,
}

fn close(f: f64, optimum: f64) -> bool {
    (f - optimum).abs() <= 1e-6 * optimum.abs().max(1.0)
}

#[test]
fn hock_schittkowski_suite() {
    let problems: Vec<String> = common::all_problems()
        .into_iter()
        .filter(|p| p.starts_with("hs/"))
        .collect();
    assert!(problems.len() >= 30, "{} problems", problems.len());
    let mut rows = Vec::new();
    for rel in &problems {
        let optimum = common::load(rel, &[])
            .unwrap()
            .spec
            .metadata
            .known_optimum
            .unwrap_or_else(|| panic!("{rel} has no known_optimum"));
        let solve = |set: &[&str]| {
            let r = common::run(rel, set);
            (
                r.objective.map_or(f64::NAN, |o| o.value),
                r.status,
                r.iterations,
            )
        };
        rows.push(Row {
            name: rel
                .trim_start_matches("hs/")
                .trim_end_matches(".yaml")
                .to_string(),
            sqp: solve(&[]),
            ipm: solve(&["driver={type: monolithic}", "optimizer={type: ipm}"]),
            ipm_skip: solve(&[
                "driver={type: monolithic}",
                "optimizer={type: ipm, skip_unperturbed_trials: 5}",
            ]),
            optimum,
        });
    }
    println!(
        "{:<8} {:>16} {:>16} {:>5} {:>16} {:>5} {:>5}",
        "problem", "f*", "sqp f", "iter", "ipm f", "iter", "skip"
    );
    let (mut sqp_ok, mut ipm_ok, mut skip_ok) = (0, 0, 0);
    let (mut ipm_iterations, mut skip_iterations) = (0, 0);
    for r in &rows {
        let s = close(r.sqp.0, r.optimum);
        let i = close(r.ipm.0, r.optimum);
        let k = close(r.ipm_skip.0, r.optimum);
        sqp_ok += s as usize;
        ipm_ok += i as usize;
        skip_ok += k as usize;
        ipm_iterations += r.ipm.2;
        skip_iterations += r.ipm_skip.2;
        println!(
            "{:<8} {:>16.9e} {:>16.9e}{} {:>5} {:>16.9e}{} {:>5} {:>4}{}",
            r.name,
            r.optimum,
            r.sqp.0,
            if s { " " } else { "*" },
            r.sqp.2,
            r.ipm.0,
            if i { " " } else { "*" },
            r.ipm.2,
            r.ipm_skip.2,
            if k { " " } else { "*" },
        );
    }
    let n = rows.len();
    println!(
        "sqp: {sqp_ok}/{n} within 1e-6 of the published optimum; ipm: {ipm_ok}/{n} \
         ({ipm_iterations} iterations); ipm skipping: {skip_ok}/{n} ({skip_iterations})"
    );
    assert!(sqp_ok * 10 >= n * 8, "sqp solved {sqp_ok} of {n}");
    assert!(ipm_ok * 10 >= n * 9, "ipm solved {ipm_ok} of {n}");
    assert!(
        skip_ok * 10 >= n * 9,
        "ipm skipping solved {skip_ok} of {n}"
    );
}

/// HS027 and HS046 are where a stale BFGS model made `sqp` crawl along a curved equality at a
/// thousandth of each QP step until the 200-iteration limit (HS027 ended at 4.30e-2 against the
/// published 4e-2). The curvature model is now started over after a run of heavily cut steps,
/// and both reach the optimum well inside the limit.
#[test]
fn sqp_does_not_crawl_along_curved_constraints() {
    for (rel, limit) in [("hs/hs027.yaml", 60), ("hs/hs046.yaml", 100)] {
        let optimum = common::load(rel, &[])
            .unwrap()
            .spec
            .metadata
            .known_optimum
            .unwrap();
        let r = common::run(rel, &[]);
        let f = r.objective.map_or(f64::NAN, |o| o.value);
        assert!(close(f, optimum), "{rel}: {f} against {optimum}");
        assert!(r.iterations <= limit, "{rel}: {} iterations", r.iterations);
    }
}
