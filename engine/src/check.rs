//! `check-partials`: every component's AD partials against central finite differences, at the
//! model's current point (as OpenMDAO's `check_partials` does after a run).
//!
//! The comparison is dense: an entry that finite differences find nonzero but the declared
//! sparsity omits is reported too, since a wrong declaration is the commonest partials bug. The
//! difference's own rounding error (a few ulps of the values differenced, over the step) is taken
//! off before the comparison, so large-magnitude outputs do not fail on noise.
//!
//! A component vectorized over thousands of nodes would need a component evaluation per element
//! and a dense matrix of every output against every input. Instead, each variable of more than
//! [`COLUMNS_PER_VARIABLE`] elements is checked at that many evenly spaced elements (the first
//! and last among them). Each checked column is still compared against every output row, so an
//! undeclared coupling between nodes is still found in the columns checked.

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
    /// Columns (input or state elements) differenced, of all there are.
    pub columns_checked: (usize, usize),
    /// Dual passes one linearization takes.
    pub dual_passes: usize,
    /// Within tolerance and no undeclared entries.
    pub passed: bool,
    /// The component is piecewise constant (no partials by declaration), so it was not
    /// differenced.
    pub piecewise_constant: bool,
}

/// The largest magnitude among the elements of the variable holding flat element `k`.
fn var_scale(vars: &[crate::component::Variable], values: &[f64], k: usize) -> f64 {
    vars.iter()
        .find(|v| k >= v.offset && k < v.offset + v.size())
        .map_or(0.0, |v| {
            values[v.offset..v.offset + v.size()]
                .iter()
                .fold(0.0, |m: f64, x| m.max(x.abs()))
        })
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

/// Elements checked per variable at most (evenly spaced, ends included).
pub const COLUMNS_PER_VARIABLE: usize = 16;

/// The columns to difference: all of a small variable, a spread of a large one.
fn sampled_columns(vars: &[crate::component::Variable], base: usize) -> Vec<usize> {
    let mut out = Vec::new();
    for v in vars {
        let n = v.size();
        if n <= COLUMNS_PER_VARIABLE {
            out.extend((0..n).map(|k| base + v.offset + k));
        } else {
            let last = COLUMNS_PER_VARIABLE - 1;
            let picks: Vec<usize> = (0..COLUMNS_PER_VARIABLE)
                .map(|k| k * (n - 1) / last)
                .collect();
            out.extend(picks.into_iter().map(|k| base + v.offset + k));
        }
    }
    out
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
        let mut partials = vec![0.0; d.pattern().nnz()];
        let mut check = PartialsCheck {
            component: slot.name.clone(),
            kind: slot.kind.clone(),
            max_abs_error: 0.0,
            max_rel_error: 0.0,
            worst: None,
            undeclared: Vec::new(),
            columns_checked: (0, 0),
            dual_passes: d.dual_passes(),
            passed: true,
            piecewise_constant: false,
        };
        let io = d.io().clone();
        if io.is_piecewise_constant() {
            check.piecewise_constant = true;
            check.columns_checked = (0, ncols);
            out.push(check);
            continue;
        }
        let mut columns = sampled_columns(io.inputs(), 0);
        if implicit {
            columns.extend(sampled_columns(io.outputs(), n_in));
        }
        check.columns_checked = (columns.len(), ncols);
        // AD values and declared rows of the checked columns only
        let mut slot_of = vec![usize::MAX; ncols];
        for (k, &j) in columns.iter().enumerate() {
            slot_of[j] = k;
        }
        let mut ad = vec![std::collections::HashMap::<usize, f64>::new(); columns.len()];
        if let Err(e) = d.linearize(&x0, &y0, &mut partials) {
            check.passed = false;
            check.worst = Some(("linearize failed".into(), e.message, f64::NAN, f64::NAN));
            out.push(check);
            continue;
        }
        let p = d.pattern().clone();
        for nz in 0..p.nnz() {
            let k = slot_of[p.cols[nz]];
            if k != usize::MAX {
                *ad[k].entry(p.rows[nz]).or_insert(0.0) += partials[nz];
            }
        }
        let eval = |d: &mut Box<dyn crate::component::Discipline>, x: &[f64], y: &[f64]| {
            let mut r = vec![0.0; m];
            if implicit {
                d.residuals(x, y, &mut r).map(|_| r)
            } else {
                d.solve(x, &mut r).map(|_| r)
            }
        };
        for (k, &j) in columns.iter().enumerate() {
            let base = if j < n_in { x0[j] } else { y0[j - n_in] };
            // two steps: relative to the value (a viscosity of 1e-5 Pa·s is not stepped by 1e-6;
            // `h` at zero), and, when it is smaller, relative to the variable's largest element,
            // so that a near-zero element of a time series (the solar power at dawn) is not
            // stepped below the rounding of the sums it enters. An entry passes at either step:
            // a wrong derivative disagrees at both.
            let scale = if j < n_in {
                var_scale(io.inputs(), &x0, j)
            } else {
                var_scale(io.outputs(), &y0, j - n_in)
            };
            let near = if base == 0.0 { h } else { h * base.abs() };
            let wide = if scale > base.abs() { h * scale } else { near };
            let wrt = if j < n_in {
                var_at(io.inputs(), j)
            } else {
                var_at(io.outputs(), j - n_in)
            };
            let mut differences = Vec::with_capacity(2);
            let mut failed = None;
            for step in if wide > near {
                vec![near, wide]
            } else {
                vec![near]
            } {
                let (mut xp, mut xm, mut yp, mut ym) =
                    (x0.clone(), x0.clone(), y0.clone(), y0.clone());
                if j < n_in {
                    xp[j] += step;
                    xm[j] -= step;
                } else {
                    yp[j - n_in] += step;
                    ym[j - n_in] -= step;
                }
                match (eval(d, &xp, &yp), eval(d, &xm, &ym)) {
                    (Ok(fp), Ok(fm)) => differences.push((step, fp, fm)),
                    (Err(e), _) | (_, Err(e)) => failed = Some(e),
                }
            }
            if differences.is_empty() {
                let message = failed.map_or_else(String::new, |e| e.message);
                check.passed = false;
                check.worst = Some((
                    format!("evaluation failed: {message}"),
                    wrt,
                    f64::NAN,
                    f64::NAN,
                ));
                continue;
            }
            for i in 0..m {
                let entry = ad[k].get(&i).copied();
                let a = entry.unwrap_or(0.0);
                // the closer of the steps' differences, net of the difference's own rounding
                // error (a few ulps of the values differenced, over the step)
                let (mut abs, mut fd) = (f64::INFINITY, f64::NAN);
                for (step, fp, fm) in &differences {
                    let q = (fp[i] - fm[i]) / (2.0 * step);
                    if !q.is_finite() {
                        fd = q;
                        abs = f64::NAN;
                        break;
                    }
                    let noise = 4.0 * f64::EPSILON * fp[i].abs().max(fm[i].abs()) / (2.0 * step);
                    let e = ((a - q).abs() - noise).max(0.0);
                    if e < abs {
                        (abs, fd) = (e, q);
                    }
                }
                if !(a.is_finite() && fd.is_finite()) {
                    // a NaN would compare as no error at all
                    check.passed = false;
                    check.max_rel_error = f64::INFINITY;
                    check.worst = Some((var_at(io.outputs(), i), wrt.clone(), a, fd));
                    continue;
                }
                let rel = abs / fd.abs().max(1.0);
                if entry.is_none() && fd.abs() > tol.max(1e-8) {
                    check
                        .undeclared
                        .push((var_at(io.outputs(), i), wrt.clone(), fd));
                }
                check.max_abs_error = check.max_abs_error.max(abs);
                if rel >= check.max_rel_error && check.max_rel_error.is_finite() {
                    check.max_rel_error = rel;
                    check.worst = Some((var_at(io.outputs(), i), wrt.clone(), a, fd));
                }
            }
        }
        check.passed &= check.max_rel_error <= tol && check.undeclared.is_empty();
        out.push(check);
    }
    out
}
