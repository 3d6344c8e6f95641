//! The QP subproblem of [`qp`](super::qp) solved by the dual active-set method of Goldfarb and
//! Idnani ("A numerically stable dual method for solving strictly convex quadratic programs",
//! Math. Programming 27, 1983), dense.
//!
//! Why a second QP solver: the subproblems of small SQP runs have a handful of variables and
//! rows. Clarabel, an interior-point solver built for large sparse conic problems, takes 10–16
//! iterations and about 36 µs on Sellar's 3-variable, 8-row QP here; this dense dual method solves
//! it exactly in a few active-set changes and about a microsecond, which is what SLSQP's own
//! least-squares QP exploits too. It needs the Hessian positive definite (damped BFGS keeps it
//! so) and reports infeasible or degenerate subproblems as errors, so the caller falls back to
//! Clarabel and its elastic form.
//!
//! The method starts from the unconstrained minimum `d = −B⁻¹g`, which is dual feasible, and adds
//! the most violated constraint at each step, moving primal and dual variables together and
//! dropping an active inequality whose multiplier would turn negative. The projections
//! `H = B⁻¹ − B⁻¹N(NᵀB⁻¹N)⁻¹NᵀB⁻¹` and `N* = (NᵀB⁻¹N)⁻¹NᵀB⁻¹` are formed afresh at each step
//! from a Cholesky factor of `B`, which for the sizes this serves costs less than updating them.

use super::qp::{Step, Subproblem};
use nalgebra::{DMatrix, DVector};

/// One constraint in the form `normalᵀ d ≥ rhs` (an equality when `equality`).
struct Constraint {
    normal: DVector<f64>,
    rhs: f64,
    equality: bool,
    /// The subproblem row it came from, and the sign relating its multiplier to the row's.
    row: Option<(usize, f64)>,
}

fn constraints(p: &Subproblem<'_>, n: usize) -> Vec<Constraint> {
    let mut out = Vec::new();
    for r in 0..p.values.len() {
        let a = DVector::from_column_slice(&p.rows[r * n..(r + 1) * n]);
        if p.equality[r] {
            // a·d = −c
            out.push(Constraint {
                normal: a,
                rhs: -p.values[r],
                equality: true,
                row: Some((r, -1.0)),
            });
        } else {
            // c + a·d ≤ 0  ⇔  −a·d ≥ c
            out.push(Constraint {
                normal: -a,
                rhs: p.values[r],
                equality: false,
                row: Some((r, 1.0)),
            });
        }
    }
    for j in 0..n {
        let (l, u) = (p.lower[j], p.upper[j]);
        let e = DVector::from_fn(n, |i, _| if i == j { 1.0 } else { 0.0 });
        if l == u {
            out.push(Constraint {
                normal: e,
                rhs: u,
                equality: true,
                row: None,
            });
            continue;
        }
        if l.is_finite() {
            out.push(Constraint {
                normal: e.clone(),
                rhs: l,
                equality: false,
                row: None,
            });
        }
        if u.is_finite() {
            out.push(Constraint {
                normal: -e,
                rhs: -u,
                equality: false,
                row: None,
            });
        }
    }
    out
}

/// Solves the (plain, not elastic) subproblem; `Err` when it is infeasible, degenerate, or the
/// Hessian is not positive definite.
pub(super) fn solve(p: &Subproblem<'_>) -> Result<Step, String> {
    let n = p.gradient.len();
    let b = DMatrix::from_fn(n, n, |i, j| {
        0.5 * (p.hessian[i * n + j] + p.hessian[j * n + i])
    });
    let scale = 1.0 + p.gradient.iter().fold(0.0f64, |m, v| m.max(v.abs())) + b.amax();
    let chol = b
        .cholesky()
        .ok_or("dense QP: the Hessian is not positive definite")?;
    let b_inv = chol.inverse();
    let g = DVector::from_column_slice(p.gradient);
    let cons = constraints(p, n);
    let mut x = -(&b_inv * &g);
    let mut active: Vec<usize> = Vec::new();
    let mut u: Vec<f64> = Vec::new();
    let mut is_active = vec![false; cons.len()];
    // flip[k] = −1 when equality k entered with its normal reversed
    let mut flip = vec![1.0; cons.len()];
    let max_steps = 10 * (n + cons.len()) + 50;
    let mut steps = 0;
    loop {
        // the violated constraint to add: equalities first, then the most violated inequality
        let xnorm = x.amax();
        let tol = |c: &Constraint| 1e-11 * (1.0 + c.rhs.abs() + c.normal.amax() * xnorm);
        let slack = |c: &Constraint, x: &DVector<f64>| c.normal.dot(x) - c.rhs;
        let mut pick: Option<(usize, f64)> = None;
        for (k, c) in cons.iter().enumerate() {
            if is_active[k] {
                continue;
            }
            let s = slack(c, &x);
            let violation = if c.equality { s.abs() } else { -s };
            if violation > tol(c) {
                let key =
                    violation / c.normal.norm().max(1e-300) + if c.equality { 1e300 } else { 0.0 };
                if pick.is_none_or(|(_, best)| key > best) {
                    pick = Some((k, key));
                }
            }
        }
        let Some((p_idx, _)) = pick else { break };
        if cons[p_idx].equality && slack(&cons[p_idx], &x) > 0.0 {
            flip[p_idx] = -1.0;
        }
        let np = &cons[p_idx].normal * flip[p_idx];
        let bp = cons[p_idx].rhs * flip[p_idx];
        let mut u_plus = u.clone();
        u_plus.push(0.0);
        loop {
            steps += 1;
            if steps > max_steps {
                return Err("dense QP: too many active-set changes (cycling)".into());
            }
            let q = active.len();
            let (z, r) = if q == 0 {
                (&b_inv * &np, DVector::zeros(0))
            } else {
                let nmat =
                    DMatrix::from_fn(n, q, |i, j| cons[active[j]].normal[i] * flip[active[j]]);
                let w = &b_inv * &nmat;
                let m = nmat.transpose() * &w;
                let mchol = m
                    .cholesky()
                    .ok_or("dense QP: the active constraints are linearly dependent")?;
                let r = mchol.solve(&(w.transpose() * &np));
                (&b_inv * &np - &w * &r, r)
            };
            // dual step length: keep inequality multipliers nonnegative
            let mut t1 = f64::INFINITY;
            let mut drop = None;
            for j in 0..q {
                if !cons[active[j]].equality && r[j] > 1e-14 * scale {
                    let t = u_plus[j] / r[j];
                    if t < t1 {
                        t1 = t;
                        drop = Some(j);
                    }
                }
            }
            let zn = z.dot(&np);
            let s = np.dot(&x) - bp;
            let t2 = if z.amax() <= 1e-13 * np.amax() || zn <= 0.0 {
                f64::INFINITY
            } else {
                -s / zn
            };
            if t1.is_infinite() && t2.is_infinite() {
                return Err("dense QP: the linearized constraints are infeasible".into());
            }
            let t = t1.min(t2);
            if t2.is_finite() {
                x += &z * t;
            }
            for j in 0..q {
                u_plus[j] -= t * r[j];
            }
            u_plus[q] += t;
            if t2 <= t1 {
                active.push(p_idx);
                is_active[p_idx] = true;
                u = u_plus;
                break;
            }
            let j = drop.expect("t1 finite means a constraint to drop");
            is_active[active[j]] = false;
            active.remove(j);
            u_plus.remove(j);
        }
    }
    let mut lambda = vec![0.0; p.values.len()];
    for (j, &k) in active.iter().enumerate() {
        if let Some((row, sign)) = cons[k].row {
            lambda[row] = sign * flip[k] * u[j];
        }
    }
    let mut d: Vec<f64> = x.iter().copied().collect();
    if d.iter().any(|v| !v.is_finite()) {
        return Err("dense QP: non-finite step".into());
    }
    for (dj, (&l, &u)) in d.iter_mut().zip(p.lower.iter().zip(p.upper)) {
        *dj = dj.max(l).min(u);
    }
    Ok(Step {
        d,
        lambda,
        elastic: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::test_random::Lcg;

    /// Hessian, gradient, rows, values, equality flags.
    type Data = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<bool>);

    fn random_qp(rng: &mut Lcg, n: usize, m: usize, n_eq: usize) -> Data {
        // B = LLᵀ + I
        let l: Vec<f64> = (0..n * n).map(|_| rng.next()).collect();
        let mut b = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                b[i * n + j] = (0..n).map(|k| l[i * n + k] * l[j * n + k]).sum::<f64>()
                    + if i == j { 1.0 } else { 0.0 };
            }
        }
        let g: Vec<f64> = (0..n).map(|_| 3.0 * rng.next()).collect();
        let rows: Vec<f64> = (0..m * n).map(|_| rng.next()).collect();
        // values chosen so d = 0 is strictly feasible for the inequalities
        let values: Vec<f64> = (0..m)
            .map(|r| {
                if r < n_eq {
                    0.3 * rng.next()
                } else {
                    -0.2 - rng.next().abs()
                }
            })
            .collect();
        let eq = (0..m).map(|r| r < n_eq).collect();
        (b, g, rows, values, eq)
    }

    #[test]
    fn agrees_with_clarabel_on_random_qps() {
        let mut rng = Lcg(7);
        let mut compared = 0;
        for case in 0..60 {
            let n = 2 + case % 5;
            let m = case % 6;
            let n_eq = (case % 3).min(m).min(n - 1);
            let (b, g, rows, values, eq) = random_qp(&mut rng, n, m, n_eq);
            let lower = vec![-0.8; n];
            let upper: Vec<f64> = (0..n)
                .map(|j| if j % 2 == 0 { 0.7 } else { f64::INFINITY })
                .collect();
            let p = Subproblem {
                hessian: &b,
                gradient: &g,
                rows: &rows,
                values: &values,
                equality: &eq,
                lower: &lower,
                upper: &upper,
            };
            let reference = match super::super::qp::solve(&p, None) {
                Ok(s) => s,
                Err(_) => continue,
            };
            let dense = solve(&p).unwrap_or_else(|e| panic!("case {case}: {e}"));
            for (a, c) in dense.d.iter().zip(&reference.d) {
                assert!(
                    (a - c).abs() < 1e-7,
                    "case {case}: d {:?} vs {:?}",
                    dense.d,
                    reference.d
                );
            }
            for (a, c) in dense.lambda.iter().zip(&reference.lambda) {
                assert!(
                    (a - c).abs() < 1e-6 * c.abs().max(1.0),
                    "case {case}: λ {:?} vs {:?}",
                    dense.lambda,
                    reference.lambda
                );
            }
            compared += 1;
        }
        assert!(compared >= 50, "only {compared} cases compared");
    }

    #[test]
    fn inconsistent_constraints_are_an_error() {
        // d ≥ 2 and d ≤ 1 as rows: 2 − d ≤ 0, d − 1 ≤ 0
        let p = Subproblem {
            hessian: &[1.0],
            gradient: &[0.0],
            rows: &[-1.0, 1.0],
            values: &[2.0, -1.0],
            equality: &[false, false],
            lower: &[f64::NEG_INFINITY],
            upper: &[f64::INFINITY],
        };
        assert!(solve(&p).unwrap_err().contains("infeasible"));
    }

    #[test]
    fn a_hessian_that_is_not_positive_definite_is_an_error() {
        let p = Subproblem {
            hessian: &[1.0, 0.0, 0.0, -1.0],
            gradient: &[0.0, 0.0],
            rows: &[],
            values: &[],
            equality: &[],
            lower: &[f64::NEG_INFINITY; 2],
            upper: &[f64::INFINITY; 2],
        };
        assert!(solve(&p).is_err());
    }

    #[test]
    fn equality_and_bound_hand_case() {
        // min ½(d0² + d1²) − d0 − d1  s.t. d0 + d1 = 1 (row c = −1), d0 ≤ 0.2
        // solution d = (0.2, 0.8): stationarity d − 1 + λ·1 + μ e0 = 0 → λ = 0.2, μ = 0.6
        let p = Subproblem {
            hessian: &[1.0, 0.0, 0.0, 1.0],
            gradient: &[-1.0, -1.0],
            rows: &[1.0, 1.0],
            values: &[-1.0],
            equality: &[true],
            lower: &[f64::NEG_INFINITY; 2],
            upper: &[0.2, f64::INFINITY],
        };
        let s = solve(&p).unwrap();
        assert!(
            (s.d[0] - 0.2).abs() < 1e-14 && (s.d[1] - 0.8).abs() < 1e-14,
            "{:?}",
            s.d
        );
        assert!((s.lambda[0] - 0.2).abs() < 1e-14, "{:?}", s.lambda);
    }
}
