//! The QP subproblem, solved by Clarabel:
//!
//! ```text
//! minimize    ½ dᵀBd + gᵀd                       (+ ρ Σ slacks, elastic form)
//! subject to  c_r + a_rᵀd  = 0   (equality rows)   (= v⁺_r − v⁻_r)
//!             c_r + a_rᵀd <= 0   (inequality rows) (<= v_r)
//!             lower <= d <= upper                    (v >= 0)
//! ```
//!
//! The elastic (ℓ1) form is always feasible: when the linearized constraints are inconsistent it
//! returns the step that violates them least, in the manner of SNOPT's elastic mode.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};

/// The data of one subproblem (all dense, row-major).
pub(super) struct Subproblem<'a> {
    /// The `n × n` Hessian approximation, symmetric positive definite.
    pub hessian: &'a [f64],
    /// The objective gradient, length n.
    pub gradient: &'a [f64],
    /// Row gradients, `rows × n`.
    pub rows: &'a [f64],
    /// Row values, length `rows`.
    pub values: &'a [f64],
    /// Whether each row is an equality.
    pub equality: &'a [bool],
    /// Lower bounds on d (may be −∞).
    pub lower: &'a [f64],
    /// Upper bounds on d (may be +∞).
    pub upper: &'a [f64],
}

/// A solved subproblem.
#[derive(Clone, Debug)]
pub(super) struct Step {
    /// The step d.
    pub d: Vec<f64>,
    /// Row multipliers (≥ 0 on inequality rows), with ∇f + Σ λ_r a_r + bound terms = −Bd.
    pub lambda: Vec<f64>,
    /// Whether the elastic form was solved.
    pub elastic: bool,
}

/// Triplets and right-hand sides of one group of constraint rows.
#[derive(Default)]
struct Block {
    i: Vec<usize>,
    j: Vec<usize>,
    v: Vec<f64>,
    b: Vec<f64>,
}

impl Block {
    /// Appends a row `Σ entries · x  (+ s) = rhs`, returning its index in the block.
    fn push(&mut self, entries: impl IntoIterator<Item = (usize, f64)>, rhs: f64) -> usize {
        let row = self.b.len();
        for (j, v) in entries {
            if v != 0.0 {
                self.i.push(row);
                self.j.push(j);
                self.v.push(v);
            }
        }
        self.b.push(rhs);
        row
    }
}

/// Solves the subproblem; `penalty: Some(ρ)` solves the elastic form with ℓ1 penalty ρ.
pub(super) fn solve(p: &Subproblem<'_>, penalty: Option<f64>) -> Result<Step, String> {
    let n = p.gradient.len();
    let nr = p.values.len();
    if p.hessian.len() != n * n
        || p.rows.len() != nr * n
        || p.equality.len() != nr
        || p.lower.len() != n
        || p.upper.len() != n
    {
        return Err("QP subproblem: inconsistent dimensions".into());
    }
    let finite = |s: &[f64]| s.iter().all(|v| v.is_finite());
    if !finite(p.hessian) || !finite(p.gradient) || !finite(p.rows) || !finite(p.values) {
        return Err("QP subproblem: non-finite data".into());
    }
    if p.lower.iter().chain(p.upper).any(|v| v.is_nan()) {
        return Err("QP subproblem: NaN bounds".into());
    }
    if let Some(rho) = penalty {
        if !(rho.is_finite() && rho > 0.0) {
            return Err(format!("QP subproblem: unusable elastic penalty {rho}"));
        }
    }

    // Slack columns of the elastic form: one per inequality row, two per equality row.
    let mut slack_cols: Vec<(usize, Option<usize>)> = Vec::with_capacity(nr);
    let mut nv = n;
    if penalty.is_some() {
        for &eq in p.equality {
            if eq {
                slack_cols.push((nv, Some(nv + 1)));
                nv += 2;
            } else {
                slack_cols.push((nv, None));
                nv += 1;
            }
        }
    }

    let mut zero = Block::default();
    let mut nonneg = Block::default();
    // Where each row's multiplier lives: (in the zero block?, index within the block).
    let mut location = Vec::with_capacity(nr);
    for r in 0..nr {
        let a = &p.rows[r * n..(r + 1) * n];
        let mut entries: Vec<(usize, f64)> = a.iter().copied().enumerate().collect();
        if let Some(&(plus, minus)) = slack_cols.get(r) {
            entries.push((plus, -1.0));
            if let Some(minus) = minus {
                entries.push((minus, 1.0));
            }
        }
        let rhs = -p.values[r];
        if p.equality[r] {
            location.push((true, zero.push(entries, rhs)));
        } else {
            location.push((false, nonneg.push(entries, rhs)));
        }
    }
    for col in n..nv {
        nonneg.push([(col, -1.0)], 0.0);
    }
    for j in 0..n {
        let (l, u) = (p.lower[j], p.upper[j]);
        if l == u {
            zero.push([(j, 1.0)], u);
            continue;
        }
        if u.is_finite() {
            nonneg.push([(j, 1.0)], u);
        }
        if l.is_finite() {
            nonneg.push([(j, -1.0)], -l);
        }
    }

    let n_zero = zero.b.len();
    let mut rows_i = zero.i;
    rows_i.extend(nonneg.i.iter().map(|i| i + n_zero));
    let mut cols_j = zero.j;
    cols_j.extend(nonneg.j);
    let mut vals = zero.v;
    vals.extend(nonneg.v);
    let mut b = zero.b;
    b.extend(nonneg.b);
    let n_cons = b.len();

    let mut cones = Vec::new();
    if n_zero > 0 {
        cones.push(SupportedConeT::ZeroConeT(n_zero));
    }
    if n_cons > n_zero {
        cones.push(SupportedConeT::NonnegativeConeT(n_cons - n_zero));
    }

    // Upper triangle of the (symmetrized) Hessian, then zeros for the slack columns.
    let (mut pi, mut pj, mut pv) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..n {
        for i in 0..=j {
            let v = 0.5 * (p.hessian[i * n + j] + p.hessian[j * n + i]);
            if v != 0.0 || i == j {
                pi.push(i);
                pj.push(j);
                pv.push(v);
            }
        }
    }
    let hess = CscMatrix::new_from_triplets(nv, nv, pi, pj, pv);
    let a = CscMatrix::new_from_triplets(n_cons, nv, rows_i, cols_j, vals);
    let mut q = p.gradient.to_vec();
    q.resize(nv, penalty.unwrap_or(0.0));

    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(300)
        .tol_gap_abs(1e-11)
        .tol_gap_rel(1e-11)
        .tol_feas(1e-11)
        .tol_ktratio(1e-9)
        .build()
        .map_err(|e| format!("QP subproblem: bad solver settings: {e}"))?;

    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let mut solver = DefaultSolver::new(&hess, &q, &a, &b, &cones, settings)
            .map_err(|e| format!("QP subproblem: {e}"))?;
        solver.solve();
        let s = &solver.solution;
        Ok::<_, String>((s.status, s.x.clone(), s.z.clone()))
    }));
    let (status, x, z) = match outcome {
        Ok(result) => result?,
        Err(_) => return Err("QP subproblem: the QP solver panicked".into()),
    };
    if !matches!(status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
        return Err(format!(
            "QP subproblem: the QP solver ended with status {status:?}"
        ));
    }
    if x.len() != nv || z.len() != n_cons || !finite(&x) || !finite(&z) {
        return Err("QP subproblem: the QP solver returned a non-finite solution".into());
    }
    let lambda = location
        .iter()
        .map(|&(in_zero, k)| if in_zero { z[k] } else { z[n_zero + k] })
        .collect();
    let mut d = x;
    d.truncate(n);
    for (dj, (&l, &u)) in d.iter_mut().zip(p.lower.iter().zip(p.upper)) {
        *dj = dj.max(l).min(u);
    }
    Ok(Step {
        d,
        lambda,
        elastic: penalty.is_some(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const LO: &[f64] = &[f64::NEG_INFINITY; 2];
    const HI: &[f64] = &[f64::INFINITY; 2];

    fn data<'a>(
        rows: &'a [f64],
        values: &'a [f64],
        equality: &'a [bool],
        lower: &'a [f64],
        upper: &'a [f64],
    ) -> Subproblem<'a> {
        Subproblem {
            hessian: &[1.0, 0.0, 0.0, 1.0],
            gradient: &[-1.0, -1.0],
            rows,
            values,
            equality,
            lower,
            upper,
        }
    }

    #[test]
    fn unconstrained_step_is_the_newton_step() {
        let p = data(&[], &[], &[], LO, HI);
        let s = solve(&p, None).unwrap();
        assert!((s.d[0] - 1.0).abs() < 1e-8 && (s.d[1] - 1.0).abs() < 1e-8);
    }

    #[test]
    fn equality_and_bound_multipliers_have_the_stated_sign() {
        // d0 + d1 = 0 (row value 0, gradient (1, 1)); d0 <= 0.25.
        let p = data(&[1.0, 1.0], &[0.0], &[true], LO, &[0.25, f64::INFINITY]);
        let s = solve(&p, None).unwrap();
        // Minimizer of ½|d|² − d0 − d1 on d0 + d1 = 0 is d = 0, λ = 1.
        assert!(s.d.iter().all(|d| d.abs() < 1e-8), "{:?}", s.d);
        assert!((s.lambda[0] - 1.0).abs() < 1e-7, "{:?}", s.lambda);
    }

    #[test]
    fn inconsistent_rows_need_the_elastic_form() {
        // d0 >= 2 and d0 <= 1, written as 2 − d0 <= 0 and d0 − 1 <= 0.
        let rows = [-1.0, 0.0, 1.0, 0.0];
        let p = data(&rows, &[2.0, -1.0], &[false, false], LO, HI);
        assert!(solve(&p, None).is_err());
        let s = solve(&p, Some(1e4)).unwrap();
        assert!(s.elastic);
        assert!(s.d[0] >= 1.0 - 1e-6 && s.d[0] <= 2.0 + 1e-6, "{:?}", s.d);
    }

    #[test]
    fn bad_data_is_an_error_not_a_panic() {
        let p = data(&[f64::NAN, 0.0], &[0.0], &[false], LO, HI);
        assert!(solve(&p, None).is_err());
        let p = data(&[1.0], &[0.0], &[false], LO, HI);
        assert!(solve(&p, None).is_err());
    }
}
