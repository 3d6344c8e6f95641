//! Damped BFGS approximation of the Lagrangian's Hessian (Powell's modification), kept dense.
//!
//! Powell's damping replaces `y` by `θy + (1 − θ)Bs` whenever `sᵀy < δ·sᵀBs`, which keeps the
//! update positive definite even where the Lagrangian's curvature along `s` is negative. The
//! approximation starts as the identity (of the scaled problem), and goes back to it whenever an
//! update leaves it indefinite or ill-conditioned.

/// Largest accepted ratio between the largest and smallest pivot of the Cholesky factor (squared).
const MAX_CONDITION: f64 = 1e12;

/// The dense `n × n` approximation.
#[derive(Clone, Debug)]
pub(super) struct Bfgs {
    n: usize,
    matrix: Vec<f64>,
    damping: f64,
    fresh: bool,
}

impl Bfgs {
    /// The identity of size n, with damping threshold δ.
    pub fn new(n: usize, damping: f64) -> Self {
        let mut b = Self {
            n,
            matrix: Vec::new(),
            damping,
            fresh: true,
        };
        b.reset();
        b
    }

    /// Back to the identity.
    pub fn reset(&mut self) {
        let n = self.n;
        self.matrix = vec![0.0; n * n];
        for i in 0..n {
            self.matrix[i * n + i] = 1.0;
        }
        self.fresh = true;
    }

    /// Whether the matrix is the identity (no update since the last reset).
    pub fn is_fresh(&self) -> bool {
        self.fresh
    }

    /// The row-major matrix.
    pub fn matrix(&self) -> &[f64] {
        &self.matrix
    }

    /// `B·v`.
    pub fn times(&self, v: &[f64]) -> Vec<f64> {
        let n = self.n;
        (0..n)
            .map(|i| (0..n).map(|j| self.matrix[i * n + j] * v[j]).sum())
            .collect()
    }

    /// `vᵀBv`.
    pub fn quadratic(&self, v: &[f64]) -> f64 {
        self.times(v).iter().zip(v).map(|(a, b)| a * b).sum()
    }

    /// Updates with step `s` and gradient change `y`; resets to the identity if the result is
    /// not finite or ill-conditioned. Returns false when the pair was skipped.
    pub fn update(&mut self, s: &[f64], y: &[f64]) -> bool {
        let n = self.n;
        if s.len() != n || y.len() != n {
            return false;
        }
        let bs = self.times(s);
        let sbs: f64 = bs.iter().zip(s).map(|(a, b)| a * b).sum();
        let mut sy: f64 = y.iter().zip(s).map(|(a, b)| a * b).sum();
        if !(sbs.is_finite() && sy.is_finite()) || sbs <= f64::MIN_POSITIVE {
            return false;
        }
        let mut y = y.to_vec();
        if sy < self.damping * sbs {
            let theta = (1.0 - self.damping) * sbs / (sbs - sy);
            for (yi, bsi) in y.iter_mut().zip(&bs) {
                *yi = theta * *yi + (1.0 - theta) * bsi;
            }
            sy = y.iter().zip(s).map(|(a, b)| a * b).sum();
        }
        if sy <= f64::MIN_POSITIVE {
            return false;
        }
        for i in 0..n {
            for j in 0..n {
                self.matrix[i * n + j] += y[i] * y[j] / sy - bs[i] * bs[j] / sbs;
            }
        }
        self.fresh = false;
        if !self.well_conditioned() {
            self.reset();
        }
        true
    }

    /// Whether the matrix is finite, positive definite and not too ill-conditioned, judged by a
    /// Cholesky factorization.
    pub fn well_conditioned(&self) -> bool {
        let n = self.n;
        if self.matrix.iter().any(|v| !v.is_finite()) {
            return false;
        }
        let mut l = vec![0.0; n * n];
        let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
        for j in 0..n {
            let mut diag = self.matrix[j * n + j];
            for k in 0..j {
                diag -= l[j * n + k] * l[j * n + k];
            }
            if diag.is_nan() || diag <= 0.0 {
                return false;
            }
            lo = lo.min(diag);
            hi = hi.max(diag);
            let root = diag.sqrt();
            l[j * n + j] = root;
            for i in j + 1..n {
                let mut v = self.matrix[i * n + j];
                for k in 0..j {
                    v -= l[i * n + k] * l[j * n + k];
                }
                l[i * n + j] = v / root;
            }
        }
        n == 0 || hi <= MAX_CONDITION * lo
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn update_satisfies_the_secant_condition() {
        let mut b = Bfgs::new(2, 0.2);
        let s = [1.0, 0.5];
        let y = [2.0, 1.5];
        assert!(b.update(&s, &y));
        let bs = b.times(&s);
        assert!((bs[0] - y[0]).abs() < 1e-12 && (bs[1] - y[1]).abs() < 1e-12);
        assert!(!b.is_fresh());
    }

    #[test]
    fn negative_curvature_is_damped_into_positive_definiteness() {
        let mut b = Bfgs::new(2, 0.2);
        assert!(b.update(&[1.0, 0.0], &[-3.0, 0.1]));
        assert!(b.well_conditioned());
        assert!(b.quadratic(&[1.0, 0.0]) > 0.0);
    }

    #[test]
    fn non_finite_pairs_are_skipped() {
        let mut b = Bfgs::new(2, 0.2);
        assert!(!b.update(&[f64::NAN, 0.0], &[1.0, 0.0]));
        assert!(!b.update(&[0.0, 0.0], &[1.0, 0.0]));
        assert!(b.is_fresh());
    }
}
