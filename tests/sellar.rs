//! Sellar end to end: the MDA values and the MDF optimum under both coupling solvers, checked
//! against OpenMDAO's own test values (openmdao/test_suite, `SellarDerivatives`; the figures
//! are also printed by ../shared/peers/openmdao/sellar_openmdao.py).

mod common;

/// OpenMDAO: y1, y2 at z = (5, 2), x = 1.
const Y1_START: f64 = 25.58830237;
const Y2_START: f64 = 12.05848815;
/// OpenMDAO's MDF optimum.
const F_OPT: f64 = 3.183393951640614;
const Z_OPT: [f64; 2] = [1.97763888, 0.0];

#[test]
fn mda_matches_openmdao_at_the_start_point() {
    for solver in ["gauss_seidel", "jacobi", "newton"] {
        let set = format!("coupling.solver.type={solver}");
        let r = common::run("sellar/mda.yaml", &[&set]);
        assert_eq!(r.status, "converged", "{solver}");
        assert!(
            (r.outputs["y1"][0] - Y1_START).abs() < 1e-8,
            "{solver}: {:?}",
            r.outputs["y1"]
        );
        assert!((r.outputs["y2"][0] - Y2_START).abs() < 1e-8, "{solver}");
    }
}

#[test]
fn aitken_converges_in_fewer_sweeps() {
    let plain = common::run("sellar/mda.yaml", &[]);
    let aitken = common::run("sellar/mda.yaml", &["coupling.solver.aitken=true"]);
    assert_eq!(aitken.status, "converged");
    assert!((aitken.outputs["y1"][0] - Y1_START).abs() < 1e-8);
    assert!(
        aitken.iterations <= plain.iterations,
        "{} vs {}",
        aitken.iterations,
        plain.iterations
    );
}

fn check_optimum(rel: &str) {
    let r = common::run(rel, &[]);
    assert_eq!(r.status, "converged", "{rel}: {}", r.message);
    let f = r.objective.as_ref().unwrap().value;
    assert!((f - F_OPT).abs() < 1e-6, "{rel}: f = {f}");
    let z = &r.design_variables["z"];
    assert!(
        (z[0] - Z_OPT[0]).abs() < 1e-4 && (z[1] - Z_OPT[1]).abs() < 1e-4,
        "{rel}: z = {z:?}"
    );
    assert!(r.design_variables["x"][0].abs() < 1e-4);
    // con1 active at the optimum
    assert!(r.constraints["con1"].value[0].abs() < 1e-6);
    assert!(r.constraints.values().all(|c| c.satisfied));
    assert!(r.counts.model_evaluations > 0 && r.counts.linearizations > 0);
}

#[test]
fn mdf_optimum_with_gauss_seidel() {
    check_optimum("sellar/mdf.yaml");
}

#[test]
fn mdf_optimum_with_newton() {
    check_optimum("sellar/mdf_newton.yaml");
}

#[test]
fn mdf_optimum_written_with_expr_only() {
    check_optimum("sellar/expr.yaml");
}

#[test]
fn mdf_optimum_in_both_totals_modes() {
    for mode in ["forward", "adjoint"] {
        let set = format!("driver.totals={mode}");
        let r = common::run("sellar/mdf.yaml", &[&set]);
        assert_eq!(r.metrics["totals_mode"], mode);
        assert!((r.objective.unwrap().value - F_OPT).abs() < 1e-6, "{mode}");
    }
}
