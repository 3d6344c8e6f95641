//! Multipliers and the first-order optimality measure of the scaled problem.
//!
//! Sign convention (as reported): `∇f + Jᵀλ = 0` on the active constraints, so a multiplier is
//! non-negative on an active upper bound `g <= g_u` and non-positive on an active lower bound.

use super::problem::{Derivatives, Scaled};

impl Scaled {
    /// Per-constraint scaled multipliers from per-row ones (λ̃_i = Σ sign_r λ_r).
    pub fn constraint_multipliers(&self, row_lambda: &[f64]) -> Vec<f64> {
        let mut lambda = vec![0.0; self.m];
        for (row, &l) in self.rows.iter().zip(row_lambda) {
            lambda[row.con] += row.sign() * l;
        }
        lambda
    }

    /// Unscaled multipliers (∇f + Jᵀλ = 0) from scaled ones.
    pub fn unscale_multipliers(&self, lambda: &[f64]) -> Vec<f64> {
        lambda
            .iter()
            .zip(&self.g_scaler)
            .map(|(l, s)| l * s / self.f_scaler)
            .collect()
    }

    /// ∇f̃ + J̃ᵀλ̃ at scaled variables (no bound multipliers).
    pub fn lagrangian_gradient(&self, d: &Derivatives, lambda: &[f64]) -> Vec<f64> {
        let n = self.n;
        let mut r = d.grad.clone();
        for (i, &l) in lambda.iter().enumerate() {
            if l != 0.0 {
                for (j, rj) in r.iter_mut().enumerate() {
                    *rj += d.jac[i * n + j] * l;
                }
            }
        }
        r
    }

    /// KKT stationarity ‖∇f̃ + J̃ᵀλ̃ − ν‖∞, with the best bound multipliers ν of the right sign
    /// for the variables that sit on a bound.
    pub fn stationarity(&self, xs: &[f64], d: &Derivatives, lambda: &[f64]) -> f64 {
        let r = self.lagrangian_gradient(d, lambda);
        let mut worst: f64 = 0.0;
        for (j, &rj) in r.iter().enumerate() {
            let at_lower = xs[j] <= self.lower[j];
            let at_upper = xs[j] >= self.upper[j];
            let rj = match (at_lower, at_upper) {
                (true, true) => 0.0,
                (true, false) => rj.min(0.0),
                (false, true) => rj.max(0.0),
                (false, false) => rj,
            };
            worst = worst.max(rj.abs());
        }
        worst
    }
}

#[cfg(test)]
mod tests {
    use super::super::problem::{Counter, Scaled};
    use super::super::test_problems::{Hs035, Hs071};
    use crate::nlp::Nlp;

    #[test]
    fn rows_fold_into_constraint_multipliers_with_their_sign() {
        // HS071: g0 >= 25 is a lower row, g1 = 40 an equality row.
        let p = Scaled::new(&Hs071 { scaled: true }).unwrap();
        assert_eq!(p.constraint_multipliers(&[2.0, 3.0]), vec![-2.0, 3.0]);
        // λ = g_scaler·λ̃ / f_scaler with f_scaler = 0.01.
        assert_eq!(p.unscale_multipliers(&[-2.0, 3.0]), vec![-200.0, 300.0]);
    }

    #[test]
    fn bound_multipliers_absorb_the_right_sign_only() {
        let mut nlp = Hs035;
        let p = Scaled::new(&nlp).unwrap();
        let mut c = Counter::default();
        // At x = (0, 0, 0) every variable is on its lower bound and ∇f = (−8, −6, −4) points
        // inwards: nothing is absorbed, the measure is 8.
        let v = p.evaluate(&mut nlp, &[0.0; 3], &mut c).unwrap();
        let d = p.derivatives(&mut nlp, &v.x, &mut c).unwrap();
        assert_eq!(p.stationarity(&v.xs, &d, &[0.0]), 8.0);
        // With λ = 10 on x0 + x1 + 2x2 <= 3, ∇f + Jᵀλ = (2, 4, 16) >= 0 is all bound multiplier.
        assert_eq!(p.stationarity(&v.xs, &d, &[10.0]), 0.0);
        // Off the bounds nothing is absorbed.
        let v = p.evaluate(&mut nlp, &[1.0; 3], &mut c).unwrap();
        let d = p.derivatives(&mut nlp, &v.x, &mut c).unwrap();
        let r = p.lagrangian_gradient(&d, &[0.0]);
        assert_eq!(
            p.stationarity(&v.xs, &d, &[0.0]),
            r.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
        );
        assert_eq!(nlp.num_constraints(), 1);
    }
}
