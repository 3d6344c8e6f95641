//! Transcriptions: a phase's normalized time grid `τ ∈ [0, 1]`, its defect matrices and its
//! quadrature weights.
//!
//! Every transcription here is written in one form: with all states `X` and rates `F` at all
//! nodes as NLP variables, the defects are `A X − T · B F = 0`, with `T` the phase duration, and
//! an integral is `T · wᵀ L`. The matrices are sparse and constant; only `T` and `F` vary, so
//! the defects' Jacobian is exact and their Hessian is the bilinear `T × F` part alone.
//!
//! - Trapezoidal: `X_{k+1} − X_k − (T Δτ / 2)(F_k + F_{k+1})`.
//! - Hermite–Simpson, separated: midpoint states are variables, with the Hermite interpolation
//!   defect `X_m − (X_k + X_{k+1})/2 − (T Δτ / 8)(F_k − F_{k+1})` and the Simpson defect
//!   `X_{k+1} − X_k − (T Δτ / 6)(F_k + 4 F_m + F_{k+1})`.
//! - Legendre–Gauss–Radau (Radau IIA) of degree `d` on finite elements: in each element the
//!   state is the Lagrange polynomial through the element's start and its `d` Radau points (the
//!   last at the element's end, shared with the next element), and its derivative matches
//!   `T F` at each Radau point.

use serde::{Deserialize, Serialize};

/// A sparse matrix in coordinate form.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Coo {
    /// Rows.
    pub nrows: usize,
    /// Columns.
    pub ncols: usize,
    /// Row of each entry.
    pub rows: Vec<usize>,
    /// Column of each entry.
    pub cols: Vec<usize>,
    /// Value of each entry.
    pub values: Vec<f64>,
}

impl Coo {
    fn new(nrows: usize, ncols: usize) -> Self {
        Self {
            nrows,
            ncols,
            ..Default::default()
        }
    }

    fn push(&mut self, r: usize, c: usize, v: f64) {
        if v != 0.0 {
            self.rows.push(r);
            self.cols.push(c);
            self.values.push(v);
        }
    }

    /// `y = M x` for a generic scalar.
    pub fn apply<S: crate::scalar::Scalar>(&self, x: &[S], y: &mut [S]) {
        y.fill(S::constant(0.0));
        for ((&r, &c), &v) in self.rows.iter().zip(&self.cols).zip(&self.values) {
            y[r] += x[c] * v;
        }
    }
}

/// A transcription's grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// Normalized node times in [0, 1].
    pub tau: Vec<f64>,
    /// Defect matrix on states.
    pub a: Coo,
    /// Defect matrix on rates (multiplied by the duration).
    pub b: Coo,
    /// Quadrature weights (multiplied by the duration).
    pub weights: Vec<f64>,
}

/// Trapezoidal collocation on `segments` equal segments.
pub fn trapezoidal(segments: usize) -> Grid {
    let n = segments + 1;
    let h = 1.0 / segments as f64;
    let mut a = Coo::new(segments, n);
    let mut b = Coo::new(segments, n);
    let mut weights = vec![0.0; n];
    for k in 0..segments {
        a.push(k, k, -1.0);
        a.push(k, k + 1, 1.0);
        b.push(k, k, h / 2.0);
        b.push(k, k + 1, h / 2.0);
        weights[k] += h / 2.0;
        weights[k + 1] += h / 2.0;
    }
    Grid {
        tau: (0..n).map(|i| i as f64 * h).collect(),
        a,
        b,
        weights,
    }
}

/// Separated Hermite–Simpson collocation on `segments` equal segments (2·segments + 1 nodes).
pub fn hermite_simpson(segments: usize) -> Grid {
    let n = 2 * segments + 1;
    let h = 1.0 / segments as f64;
    let mut a = Coo::new(2 * segments, n);
    let mut b = Coo::new(2 * segments, n);
    let mut weights = vec![0.0; n];
    for k in 0..segments {
        let (s, m, e) = (2 * k, 2 * k + 1, 2 * k + 2);
        let (r1, r2) = (2 * k, 2 * k + 1);
        a.push(r1, s, -0.5);
        a.push(r1, m, 1.0);
        a.push(r1, e, -0.5);
        b.push(r1, s, h / 8.0);
        b.push(r1, e, -h / 8.0);
        a.push(r2, s, -1.0);
        a.push(r2, e, 1.0);
        b.push(r2, s, h / 6.0);
        b.push(r2, m, 4.0 * h / 6.0);
        b.push(r2, e, h / 6.0);
        weights[s] += h / 6.0;
        weights[m] += 4.0 * h / 6.0;
        weights[e] += h / 6.0;
    }
    Grid {
        tau: (0..n).map(|i| i as f64 * h / 2.0).collect(),
        a,
        b,
        weights,
    }
}

/// Legendre polynomial `P_n(x)` by the three-term recurrence.
fn legendre(n: usize, x: f64) -> f64 {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return 1.0;
    }
    for k in 1..n {
        let p2 = ((2 * k + 1) as f64 * x * p1 - k as f64 * p0) / (k + 1) as f64;
        p0 = p1;
        p1 = p2;
    }
    p1
}

/// The `d` Radau IIA points on (0, 1]: the roots of `P_{d−1}(x) − P_d(x)` on [−1, 1] mapped to
/// [0, 1], the last being 1. Found by bracketing on a fine grid and bisection.
pub fn radau_points(d: usize) -> Vec<f64> {
    let q = |x: f64| legendre(d - 1, x) - legendre(d, x);
    let mut roots = Vec::with_capacity(d);
    let steps = 4000 * d;
    let mut xa = -1.0;
    let mut fa = q(xa);
    for i in 1..steps {
        let xb = -1.0 + 2.0 * i as f64 / steps as f64;
        let fb = q(xb);
        if fa == 0.0 {
            roots.push(xa);
        } else if fa * fb < 0.0 {
            let (mut lo, mut hi, mut flo) = (xa, xb, fa);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                let fm = q(mid);
                if (fm < 0.0) == (flo < 0.0) {
                    lo = mid;
                    flo = fm;
                } else {
                    hi = mid;
                }
            }
            roots.push(0.5 * (lo + hi));
        }
        xa = xb;
        fa = fb;
    }
    roots.push(1.0);
    roots.iter().map(|x| 0.5 * (x + 1.0)).collect()
}

/// Derivative of the `r`-th Lagrange basis polynomial over `pts` at `x`.
fn lagrange_derivative(pts: &[f64], r: usize, x: f64) -> f64 {
    let mut sum = 0.0;
    for m in 0..pts.len() {
        if m == r {
            continue;
        }
        let mut prod = 1.0 / (pts[r] - pts[m]);
        for l in 0..pts.len() {
            if l != r && l != m {
                prod *= (x - pts[l]) / (pts[r] - pts[l]);
            }
        }
        sum += prod;
    }
    sum
}

/// `∫₀¹ ℓ_r(τ) dτ`, exactly: the basis polynomial's coefficients, integrated term by term.
fn lagrange_integral(pts: &[f64], r: usize) -> f64 {
    let mut coeffs = vec![1.0]; // ascending powers
    for (m, &pm) in pts.iter().enumerate() {
        if m == r {
            continue;
        }
        let scale = 1.0 / (pts[r] - pm);
        let mut next = vec![0.0; coeffs.len() + 1];
        for (k, &c) in coeffs.iter().enumerate() {
            next[k + 1] += c * scale;
            next[k] -= c * pm * scale;
        }
        coeffs = next;
    }
    coeffs
        .iter()
        .enumerate()
        .map(|(k, c)| c / (k + 1) as f64)
        .sum()
}

/// The interpolation rows at `points` equally spaced points inside each element of a grid
/// with node times `tau`, whose elements are `block` node intervals long: row `e·points + p`
/// gives the element polynomial's value at its `(p + 1)/(points + 1)` (a Lagrange basis over
/// the element's `block + 1` nodes).
pub fn interior_points(tau: &[f64], block: usize, points: usize) -> Coo {
    let block = block.max(1);
    let elements = (tau.len().saturating_sub(1)) / block;
    let mut m = Coo::new(elements * points, tau.len());
    for e in 0..elements {
        let nodes = &tau[e * block..=e * block + block];
        let (start, end) = (nodes[0], nodes[block]);
        for p in 0..points {
            let x = start + (end - start) * (p + 1) as f64 / (points + 1) as f64;
            for (r, &tr) in nodes.iter().enumerate() {
                let mut basis = 1.0;
                for (q, &tq) in nodes.iter().enumerate() {
                    if q != r {
                        basis *= (x - tq) / (tr - tq);
                    }
                }
                m.push(e * points + p, e * block + r, basis);
            }
        }
    }
    m
}

/// Radau collocation of degree `order` on `segments` equal elements (`segments·order + 1` nodes).
pub fn radau(segments: usize, order: usize) -> Grid {
    let c = radau_points(order);
    let mut local = vec![0.0];
    local.extend_from_slice(&c);
    let n = segments * order + 1;
    let h = 1.0 / segments as f64;
    let mut a = Coo::new(segments * order, n);
    let mut b = Coo::new(segments * order, n);
    let mut weights = vec![0.0; n];
    let integrals: Vec<f64> = (0..=order).map(|r| lagrange_integral(&local, r)).collect();
    let mut tau = vec![0.0; n];
    for k in 0..segments {
        for (j, &cj) in local.iter().enumerate() {
            tau[k * order + j] = (k as f64 + cj) * h;
        }
        for j in 1..=order {
            let row = k * order + j - 1;
            for r in 0..=order {
                // d/dτ of the element polynomial = (1/h) Σ ℓ_r'(c_j) X_r; defect scaled by h
                a.push(row, k * order + r, lagrange_derivative(&local, r, local[j]));
            }
            b.push(row, k * order + j, h);
        }
        for r in 0..=order {
            weights[k * order + r] += h * integrals[r];
        }
    }
    Grid { tau, a, b, weights }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interior_points_interpolate_each_element_polynomial() {
        // Radau 3 on two elements reproduces a cubic at every interior point
        let g = radau(2, 3);
        let f = |t: f64| 2.0 - t + 3.0 * t * t - 4.0 * t.powi(3);
        let m = interior_points(&g.tau, 3, 3);
        assert_eq!((m.nrows, m.ncols), (6, 7));
        let x: Vec<f64> = g.tau.iter().map(|&t| f(t)).collect();
        let mut y = vec![0.0; 6];
        m.apply(&x, &mut y);
        for (row, v) in y.iter().enumerate() {
            let (e, p) = (row / 3, row % 3);
            let t = 0.5 * (e as f64 + (p + 1) as f64 / 4.0);
            assert!((v - f(t)).abs() < 1e-12, "{row}: {v} against {}", f(t));
        }
    }

    #[test]
    fn radau_points_match_the_published_values() {
        // Radau IIA, three stages (Hairer & Wanner, Solving ODEs II, table 5.5): (4 ∓ √6)/10, 1
        let c = radau_points(3);
        let s6 = 6f64.sqrt();
        for (a, b) in c.iter().zip([(4.0 - s6) / 10.0, (4.0 + s6) / 10.0, 1.0]) {
            assert!((a - b).abs() < 1e-14, "{c:?}");
        }
        assert!((radau_points(2)[0] - 1.0 / 3.0).abs() < 1e-14);
    }

    /// Each transcription integrates ẋ = 2τ (x = τ²) exactly enough, and its weights sum to 1.
    #[test]
    fn defects_vanish_on_a_polynomial_trajectory() {
        for grid in [trapezoidal(7), hermite_simpson(5), radau(4, 3), radau(3, 5)] {
            let x: Vec<f64> = grid.tau.iter().map(|t| t * t).collect();
            let f: Vec<f64> = grid.tau.iter().map(|t| 2.0 * t).collect();
            let mut ax = vec![0.0; grid.a.nrows];
            let mut bf = vec![0.0; grid.b.nrows];
            grid.a.apply(&x, &mut ax);
            grid.b.apply(&f, &mut bf);
            // every scheme here is exact for a quadratic state with a linear rate
            for (p, q) in ax.iter().zip(&bf) {
                assert!((p - q).abs() < 1e-12, "{p} vs {q}");
            }
            let total: f64 = grid.weights.iter().sum();
            assert!((total - 1.0).abs() < 1e-12);
            // ∫ τ² dτ = 1/3 exactly for all but the trapezoid rule
            let integral: f64 = grid.weights.iter().zip(&x).map(|(w, v)| w * v).sum();
            if grid.tau.len() != 8 {
                assert!((integral - 1.0 / 3.0).abs() < 1e-12, "{integral}");
            }
        }
    }
}
