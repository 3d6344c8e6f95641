//! `check-partials`: every component's AD partials against central finite differences, at the
//! model's current point (as OpenMDAO's `check_partials` does after a run).
//!
//! The comparison is dense: an entry that finite differences find nonzero but the declared
//! sparsity omits is reported too, since a wrong declaration is the commonest partials bug. The
//! difference's own rounding error (a few ulps of the values differenced, over the step) is taken
//! off before the comparison, so large-magnitude outputs do not fail on noise.

use crate::component::Kind;
use crate::model::ModelCore;
use serde::Serialize;

/// One component's comparison.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct PartialsCheck {
    /// Component name.
    pub component: String,
    /// Its type.
    pub kind: String,
    /// Largest absolute difference between AD and FD.
    pub max_abs_error: f64,
    /// Largest difference relative to max(|FD|, 1).
    pub max_rel_error: f64,
    /// Entry with the largest relative difference: (output, wrt, ad, fd).
    pub worst: Option<(String, String, f64, f64)>,
    /// Entries FD finds nonzero (above tolerance) outside the declared pattern.
    pub undeclared: Vec<(String, String, f64)>,
    /// Dual passes one linearization takes.
    pub dual_passes: usize,
    /// Within tolerance and no undeclared entries.
    pub passed: bool,
}

fn var_at(vars: &[crate::component::Variable], k: usize) -> String {
    for v in vars {
        if k >= v.offset && k < v.offset + v.size() {
            return if v.size() == 1 {
                v.name.clone()
            } else {
                format!("{}[{}]", v.name, k - v.offset)
            };
        }
    }
    format!("#{k}")
}

/// Checks every component at the core's current values with FD step `h` (relative to
/// max(|x|, 1)) against tolerance `tol` (on the relative error).
pub fn check_partials(core: &mut ModelCore, h: f64, tol: f64) -> Vec<PartialsCheck> {
    let mut out = Vec::new();
    for c in 0..core.slots.len() {
        core.gather(c);
        let range = core.output_range(c);
        let y0 = core.values[range].to_vec();
        let slot = &mut core.slots[c];
        let d = &mut slot.discipline;
        let x0 = slot.inputs.clone();
        let implicit = d.kind() == Kind::Implicit;
        let n_in = x0.len();
        let m = y0.len();
        let ncols = n_in + if implicit { m } else { 0 };
        let mut ad = vec![0.0; m * ncols];
        let mut partials = vec![0.0; d.pattern().nnz()];
        let mut check = PartialsCheck {
            component: slot.name.clone(),
            kind: slot.kind.clone(),
            max_abs_error: 0.0,
            max_rel_error: 0.0,
            worst: None,
            undeclared: Vec::new(),
            dual_passes: d.dual_passes(),
            passed: true,
        };
        let mut declared = vec![false; m * ncols];
        if let Err(e) = d.linearize(&x0, &y0, &mut partials) {
            check.passed = false;
            check.worst = Some(("linearize failed".into(), e.message, f64::NAN, f64::NAN));
            out.push(check);
            continue;
        }
        let p = d.pattern().clone();
        for nz in 0..p.nnz() {
            ad[p.rows[nz] * ncols + p.cols[nz]] += partials[nz];
            declared[p.rows[nz] * ncols + p.cols[nz]] = true;
        }
        let eval = |d: &mut Box<dyn crate::component::Discipline>, x: &[f64], y: &[f64]| {
            let mut r = vec![0.0; m];
            if implicit {
                d.residuals(x, y, &mut r).map(|_| r)
            } else {
                d.solve(x, &mut r).map(|_| r)
            }
        };
        let io = d.io().clone();
        for j in 0..ncols {
            let (mut xp, mut xm, mut yp, mut ym) = (x0.clone(), x0.clone(), y0.clone(), y0.clone());
            let base = if j < n_in { x0[j] } else { y0[j - n_in] };
            // relative to the value (a viscosity of 1e-5 Pa·s is not stepped by 1e-6), `h` at zero
            let step = if base == 0.0 { h } else { h * base.abs() };
            if j < n_in {
                xp[j] += step;
                xm[j] -= step;
            } else {
                yp[j - n_in] += step;
                ym[j - n_in] -= step;
            }
            let (Ok(fp), Ok(fm)) = (eval(d, &xp, &yp), eval(d, &xm, &ym)) else {
                check.passed = false;
                continue;
            };
            for i in 0..m {
                let fd = (fp[i] - fm[i]) / (2.0 * step);
                let a = ad[i * ncols + j];
                // the rounding error of the difference itself: a few ulps of the values differenced
                let noise = 4.0 * f64::EPSILON * fp[i].abs().max(fm[i].abs()) / (2.0 * step);
                let abs = ((a - fd).abs() - noise).max(0.0);
                let rel = abs / fd.abs().max(1.0);
                let wrt = if j < n_in {
                    var_at(io.inputs(), j)
                } else {
                    var_at(io.outputs(), j - n_in)
                };
                let of = var_at(io.outputs(), i);
                if !declared[i * ncols + j] && fd.abs() > tol.max(1e-8) {
                    check.undeclared.push((of.clone(), wrt.clone(), fd));
                }
                check.max_abs_error = check.max_abs_error.max(abs);
                if rel >= check.max_rel_error {
                    check.max_rel_error = rel;
                    check.worst = Some((of, wrt, a, fd));
                }
            }
        }
        check.passed &= check.max_rel_error <= tol && check.undeclared.is_empty();
        out.push(check);
    }
    out
}
