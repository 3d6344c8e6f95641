//! The all-at-once (monolithic) NLP: the same Sellar optimum as MDF, exact Hessians of its
//! Lagrangian against finite differences of its AD Jacobian, and sqp/ipm both.

mod common;

use solstice_engine::driver::MonolithicProblem;
use solstice_engine::nlp::Nlp;
use solstice_engine::spec::ExplicitOutputs;

/// OpenMDAO's MDF optimum (its test suite's `SellarDerivatives`).
const F_OPT: f64 = 3.183393951640614;

#[test]
fn sellar_monolithic_reaches_the_mdf_optimum_with_sqp_and_ipm() {
    for opt in ["sqp", "ipm"] {
        let set = format!("optimizer.type={opt}");
        let r = common::run("sellar/mdf.yaml", &["driver.type=monolithic", &set]);
        assert_eq!(r.status, "converged", "{opt}: {}", r.message);
        let f = r.objective.as_ref().unwrap().value;
        assert!((f - F_OPT).abs() < 1e-6, "{opt}: f = {f}");
        let z = &r.design_variables["z"];
        assert!(
            (z[0] - 1.97763888).abs() < 1e-4 && z[1].abs() < 1e-4,
            "{opt}: {z:?}"
        );
        assert!(r.metrics["max_consistency_residual"].as_f64().unwrap() < 1e-6);
        assert_eq!(r.metrics["exact_hessian"], true);
        // posing the NLP and solving it, each timed, within the driver's wall time
        let time = |k: &str| r.metrics[k].as_f64().unwrap_or(f64::NAN);
        let (setup, solve) = (time("setup_time_s"), time("optimizer_time_s"));
        assert!(setup > 0.0 && solve > 0.0, "{opt}: {setup} s, {solve} s");
        assert!(setup + solve <= r.wall_time_s, "{opt}: {setup} + {solve} s");
        assert!(
            solve >= r.metrics["hessian_time_s"].as_f64().unwrap(),
            "{opt}: the Hessians are timed inside the solve"
        );
    }
}

#[test]
fn mdf_with_ipm_reaches_the_same_optimum() {
    let r = common::run("sellar/mdf.yaml", &["optimizer.type=ipm"]);
    assert_eq!(r.status, "converged", "{}", r.message);
    assert!((r.objective.unwrap().value - F_OPT).abs() < 1e-6);
}

/// Two substituted outputs that both depend on x and y meet in one component: its mixed second
/// derivatives land on the same variable pairs through two paths.
const DIAMOND: &str = r#"
name: diamond
components:
  - name: left
    type: expr
    options: { exprs: ["a = x^2*y + sin(y)", "b = exp(0.3*x)*y"] }
    promotes: ["*"]
  - name: right
    type: expr
    options: { exprs: ["c = a*b + a^2/(1 + b^2)", "d = a - b^3"] }
    promotes: ["*"]
inputs: { x: 0.7, y: 1.3 }
design_variables: { x: { lower: -3.0, upper: 3.0 }, y: { lower: -3.0, upper: 3.0 } }
objective: c
constraints: { d: { upper: 1.0 } }
driver: { type: monolithic }
optimizer: { type: ipm }
"#;

#[test]
fn lagrangian_hessian_matches_finite_differences_of_the_jacobian() {
    let cases: [(&str, &[&str]); 9] = [
        ("sellar/mdf.yaml", &[]),
        ("sellar/expr.yaml", &[]),
        ("hs/hs001.yaml", &[]),
        ("hs/hs071.yaml", &[]),
        ("hs/hs044.yaml", &[]),
        ("hs/hs077.yaml", &[]),
        // free final time: defects bilinear in the duration and the rates
        (
            "ocp/brachistochrone.yaml",
            &["phase.transcription.segments=3"],
        ),
        (
            "ocp/brachistochrone_wall.yaml",
            &["phase.transcription.segments=3"],
        ),
        // a chain of substituted outputs (density, lift, drag, rates), held controls
        (
            "bench/srhale_horizon_reference.yaml",
            &["phase.transcription.segments=2", "phase.duration=30"],
        ),
    ];
    for ((rel, set), form) in cases.iter().chain([&(DIAMOND, &[][..])]).flat_map(|c| {
        [
            (c, ExplicitOutputs::Substitute),
            (c, ExplicitOutputs::Variables),
        ]
    }) {
        let label = if *rel == DIAMOND { "diamond" } else { rel };
        let mut p = if *rel == DIAMOND {
            common::from_text(DIAMOND).unwrap()
        } else {
            common::load(rel, set).unwrap()
        };
        let _ = p.model.run();
        let targets = p.targets.clone();
        let mut nlp = MonolithicProblem::new(&mut p.model, &targets, form).unwrap();
        let n = nlp.num_variables();
        let m = nlp.num_constraints();
        // an arbitrary point off the solution, and arbitrary multipliers
        let x: Vec<f64> = nlp
            .initial_point()
            .iter()
            .enumerate()
            .map(|(i, v)| v + 0.1 * (i as f64 + 1.0))
            .collect();
        let lambda: Vec<f64> = (0..m).map(|k| 0.3 + 0.7 * k as f64).collect();
        let (jr, jc) = nlp.jacobian_structure();
        // the Jacobian (and the gradient as row m) against central differences of the values
        let mut jv = vec![0.0; jr.len()];
        nlp.jacobian_values(&x, &mut jv).unwrap();
        let mut grad = vec![0.0; n];
        nlp.gradient(&x, &mut grad).unwrap();
        let mut jd = vec![0.0; (m + 1) * n];
        for k in 0..jv.len() {
            jd[jr[k] * n + jc[k]] += jv[k];
        }
        jd[m * n..].copy_from_slice(&grad);
        for j in 0..n {
            let h = 1e-6 * x[j].abs().max(1.0);
            let (mut xp, mut xm) = (x.clone(), x.clone());
            xp[j] += h;
            xm[j] -= h;
            let (mut gp, mut gm) = (vec![0.0; m], vec![0.0; m]);
            nlp.constraints(&xp, &mut gp).unwrap();
            nlp.constraints(&xm, &mut gm).unwrap();
            gp.push(nlp.objective(&xp).unwrap());
            gm.push(nlp.objective(&xm).unwrap());
            for i in 0..=m {
                let fd = (gp[i] - gm[i]) / (2.0 * h);
                let scale = gp[i].abs().max(gm[i].abs()).max(1.0);
                let ad = jd[i * n + j];
                assert!(
                    (ad - fd).abs() <= 1e-6 * fd.abs().max(1.0) + 1e-9 * scale / h,
                    "{label} ({form:?}): J[{i}][{j}] AD {ad} FD {fd}"
                );
            }
        }
        let sigma = 0.7;
        let grad_l = |nlp: &mut MonolithicProblem, x: &[f64]| {
            let mut v = vec![0.0; jr.len()];
            nlp.jacobian_values(x, &mut v).unwrap();
            let mut g = vec![0.0; n];
            nlp.gradient(x, &mut g).unwrap();
            for gk in g.iter_mut() {
                *gk *= sigma;
            }
            for k in 0..v.len() {
                g[jc[k]] += lambda[jr[k]] * v[k];
            }
            g
        };
        let (hr, hc) = nlp.hessian_structure().unwrap();
        let mut hv = vec![0.0; hr.len()];
        nlp.hessian_values(&x, sigma, &lambda, &mut hv).unwrap();
        let mut dense = vec![0.0; n * n];
        for k in 0..hv.len() {
            assert!(hr[k] >= hc[k], "lower triangle only");
            dense[hr[k] * n + hc[k]] += hv[k];
            if hr[k] != hc[k] {
                dense[hc[k] * n + hr[k]] += hv[k];
            }
        }
        for j in 0..n {
            let h = 1e-6 * x[j].abs().max(1.0);
            let (mut xp, mut xm) = (x.clone(), x.clone());
            xp[j] += h;
            xm[j] -= h;
            let (gp, gm) = (grad_l(&mut nlp, &xp), grad_l(&mut nlp, &xm));
            // the difference quotient's own rounding: a few ulps of the gradient over h
            let noise =
                100.0 * f64::EPSILON * gp.iter().chain(&gm).fold(0.0f64, |m, v| m.max(v.abs())) / h;
            for i in 0..n {
                let fd = (gp[i] - gm[i]) / (2.0 * h);
                let ad = dense[i * n + j];
                assert!(
                    (ad - fd).abs() <= 1e-6 * fd.abs().max(1.0) + noise,
                    "{label} ({form:?}): H[{i}][{j}] AD {ad} FD {fd}"
                );
            }
        }
    }
}

/// The components' partials and Hessians shared between two threads give the one-thread solve
/// to the bit: the same iterations, objective and design. The SRHALE reference horizon's
/// components cost far more than the split's threshold (about 0.8 ms a Hessian in a release
/// build), so the two-thread run does split.
#[test]
fn two_model_threads_give_the_one_thread_solve_to_the_bit() {
    let file = "bench/srhale_horizon_reference.yaml";
    let one = common::run(file, &["optimizer.model_threads=1"]);
    let two = common::run(file, &["optimizer.model_threads=2"]);
    assert_eq!(one.status, "converged", "{}", one.message);
    assert_eq!(one.metrics["model_split_calls"], 0);
    let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
    if cores >= 2 {
        assert!(two.metrics["model_split_calls"].as_u64().unwrap() > 0);
    }
    assert_eq!(one.iterations, two.iterations);
    let (f1, f2) = (one.objective.unwrap().value, two.objective.unwrap().value);
    assert_eq!(f1.to_bits(), f2.to_bits(), "{f1} vs {f2}");
    assert_eq!(one.design_variables, two.design_variables);
}
