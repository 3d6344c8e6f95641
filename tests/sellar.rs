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

#[test]
fn an_unconverged_block_is_a_status_with_its_history() {
    let r = common::run("sellar/mda.yaml", &["coupling.solver.max_iterations=3"]);
    assert_eq!(r.status, "max_iterations");
    let block = &r.metrics["blocks"][0];
    assert_eq!(block["converged"], false);
    let history = block["residual_history"].as_array().unwrap();
    assert_eq!(history.len(), 3);
    // Gauss–Seidel on Sellar contracts: the residual falls every sweep
    let h: Vec<f64> = history.iter().map(|v| v.as_f64().unwrap()).collect();
    assert!(h[2] < h[1] && h[1] < h[0], "{h:?}");
}

#[test]
fn check_partials_passes_on_every_problem() {
    let bin = env!("CARGO_BIN_EXE_solstice");
    for rel in common::all_problems() {
        let out = std::process::Command::new(bin)
            .args(["check-partials", &common::problem_path(&rel)])
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{rel}:\n{stdout}");
        assert!(
            stdout.contains(" ok") && !stdout.contains("FAIL"),
            "{rel}:\n{stdout}"
        );
    }
}
