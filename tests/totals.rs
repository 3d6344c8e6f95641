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
