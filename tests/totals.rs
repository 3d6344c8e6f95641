//! Total derivatives through the coupled Sellar block against central finite differences of the
//! whole model (each difference re-converges the coupling), in forward and adjoint mode.

mod common;

use solstice_engine::driver::MdfProblem;
use solstice_engine::nlp::Nlp;
use solstice_engine::spec::TotalsMode;

fn check(rel: &str, mode: TotalsMode, x: &[f64]) {
    let mut p = common::load(
        rel,
        &["coupling.solver.atol=1e-14", "coupling.solver.rtol=1e-14"],
    )
    .unwrap();
    let targets = p.targets.clone();
    let mut nlp = MdfProblem::new(&mut p.model, &targets, mode).unwrap();
    assert_eq!(nlp.resolved_mode(), mode);
    let n = nlp.num_variables();
    let jac = nlp.total_jacobian(x).unwrap();
    let nf = jac.len() / n;
    for j in 0..n {
        let h = 1e-6 * x[j].abs().max(1.0);
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[j] += h;
        xm[j] -= h;
        let fp = nlp.functions(&xp).unwrap();
        let fm = nlp.functions(&xm).unwrap();
        for i in 0..nf {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            let ad = jac[i * n + j];
            let rel_err = (ad - fd).abs() / fd.abs().max(1.0);
            assert!(
                rel_err < 1e-6,
                "{rel} {mode:?}: d f{i} / d x{j}: exact {ad}, FD {fd}"
            );
        }
    }
}

#[test]
fn totals_match_finite_differences_forward_and_adjoint() {
    for x in [[5.0, 2.0, 1.0], [1.97763888, 0.3, 0.5], [-2.0, 7.0, 3.0]] {
        for mode in [TotalsMode::Forward, TotalsMode::Adjoint] {
            check("sellar/mdf.yaml", mode, &x);
            check("sellar/mdf_newton.yaml", mode, &x);
        }
    }
}

#[test]
fn forward_and_adjoint_agree_to_round_off() {
    let x = [3.0, 1.0, 2.0];
    let mut out = Vec::new();
    for mode in [TotalsMode::Forward, TotalsMode::Adjoint] {
        let mut p = common::load("sellar/mdf.yaml", &[]).unwrap();
        let targets = p.targets.clone();
        let mut nlp = MdfProblem::new(&mut p.model, &targets, mode).unwrap();
        out.push(nlp.total_jacobian(&x).unwrap());
    }
    for (a, b) in out[0].iter().zip(&out[1]) {
        assert!((a - b).abs() < 1e-12 * a.abs().max(1.0), "{a} vs {b}");
    }
}

/// x feeds y (read by the objective) and g (read by nothing unless asked); the constant c feeds
/// d, which y reads too. Only y and f are relevant to f's totals.
const BRANCHES: &str = r#"
name: relevance
components:
  - { name: dc, type: expr, options: { exprs: ["d = sin(c)"] }, promotes: ["*"] }
  - { name: yc, type: expr, options: { exprs: ["y = x^2 + d"] }, promotes: ["*"] }
  - { name: gc, type: expr, options: { exprs: ["g = exp(x)"] }, promotes: ["*"] }
  - { name: fc, type: expr, options: { exprs: ["f = 2*y"] }, promotes: ["*"] }
inputs: { x: 1.0, c: 0.5 }
design_variables: { x: { lower: -10.0, upper: 10.0 } }
objective: f
driver: { type: mdf }
"#;

#[test]
fn only_relevant_components_are_linearized_again_and_the_totals_stay_exact() {
    use solstice_engine::totals::Totals;
    let mut p = common::from_text(BRANCHES).unwrap();
    let core = &p.model.core;
    let (x, f, g) = (
        core.resolve("x").unwrap(),
        core.resolve("f").unwrap(),
        core.resolve("g").unwrap(),
    );
    let xg = core.global_range(&x).start;
    let mut only_f = Totals::new(core, std::slice::from_ref(&x), std::slice::from_ref(&f)).unwrap();
    assert_eq!(only_f.relevant_components(), 2, "yc and fc");
    let mut both = Totals::new(core, std::slice::from_ref(&x), &[f, g]).unwrap();
    assert_eq!(both.relevant_components(), 3, "yc, fc and gc");
    // the skipped components keep the partials of the first point; the totals must not notice
    for xv in [1.0, 0.3, -2.2, 4.0] {
        p.model.core.values[xg] = xv;
        p.model.run().unwrap();
        for mode in [TotalsMode::Forward, TotalsMode::Adjoint] {
            // df/dx = 4x, dg/dx = eˣ
            let j = only_f.compute(&mut p.model.core, mode).unwrap();
            assert!(
                (j[0] - 4.0 * xv).abs() < 1e-12,
                "{mode:?} at {xv}: {}",
                j[0]
            );
            let j = both.compute(&mut p.model.core, mode).unwrap();
            assert!(
                (j[0] - 4.0 * xv).abs() < 1e-12,
                "{mode:?} at {xv}: {}",
                j[0]
            );
            assert!(
                (j[1] - xv.exp()).abs() < 1e-12 * xv.exp(),
                "{mode:?} at {xv}: {}",
                j[1]
            );
        }
    }
}
