//! Tests of the 2-D polar spline: node values, exactness on linear data,
//! dual-number derivatives against finite differences, C¹ continuity, range
//! handling.

use num_dual::Dual64;
use solstice_airfoil::{PolarError, Spline2D};

/// Deterministic pseudo-random numbers in [0, 1) (64-bit LCG).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn grid() -> (Vec<f64>, Vec<f64>) {
    // Uneven α grid over ±π, 13 Reynolds numbers from 5e4 to 1e8.
    let mut alpha: Vec<f64> = (0..=40)
        .map(|k| std::f64::consts::PI * (k as f64 / 20.0 - 1.0))
        .filter(|a| a.abs() > 0.3)
        .collect();
    alpha.extend((-12..=12).map(|k| 0.02 * k as f64 + 0.001 * (k as f64).sin()));
    alpha.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let re: Vec<f64> = (0..13)
        .map(|k| 10f64.powf(50000f64.log10() + k as f64 * (1e8f64 / 5e4).log10() / 12.0))
        .collect();
    (alpha, re)
}

fn surface(a: f64, re: f64) -> f64 {
    let y = re.log10();
    (2.0 * a).sin() * (1.0 + 0.1 * y) + 0.3 * (a * y).cos() + 0.05 * y * y
}

fn spline() -> Spline2D {
    let (alpha, re) = grid();
    let rows: Vec<Vec<f64>> = re
        .iter()
        .map(|&r| alpha.iter().map(|&a| surface(a, r)).collect())
        .collect();
    Spline2D::new(&alpha, &re, &rows).unwrap()
}

#[test]
fn nodes_are_reproduced_exactly() {
    let (alpha, re) = grid();
    let s = spline();
    for &r in &re {
        for &a in &alpha {
            assert_eq!(s.eval(a, r).unwrap(), surface(a, r));
        }
    }
}

#[test]
fn linear_function_is_reproduced() {
    let (alpha, re) = grid();
    let lin = |a: f64, r: f64| 0.3 + 1.7 * a - 0.4 * r.log10();
    let rows: Vec<Vec<f64>> = re
        .iter()
        .map(|&r| alpha.iter().map(|&a| lin(a, r)).collect())
        .collect();
    let s = Spline2D::new(&alpha, &re, &rows).unwrap();
    let mut rng = Lcg(7);
    for _ in 0..500 {
        let a = -3.1 + 6.2 * rng.next();
        let r = 10f64.powf(4.7 + 3.3 * rng.next());
        assert!((s.eval(a, r).unwrap() - lin(a, r)).abs() < 1e-12);
    }
}

#[test]
fn dual_derivatives_match_central_differences() {
    let s = spline();
    let mut rng = Lcg(42);
    let h = 1e-6;
    for _ in 0..300 {
        let a = -3.1 + 6.2 * rng.next();
        let r = 10f64.powf(4.75 + 3.2 * rng.next());
        let da = s
            .eval(Dual64::from(a).derivative(), Dual64::from(r))
            .unwrap()
            .eps;
        let dr = s
            .eval(Dual64::from(a), Dual64::from(r).derivative())
            .unwrap()
            .eps;
        let fa = (s.eval(a + h, r).unwrap() - s.eval(a - h, r).unwrap()) / (2.0 * h);
        let hr = h * r;
        let fr = (s.eval(a, r + hr).unwrap() - s.eval(a, r - hr).unwrap()) / (2.0 * hr);
        assert!(
            (da - fa).abs() <= 1e-7 * da.abs().max(1.0),
            "{a} {r}: {da} vs {fa}"
        );
        // d/dRe is O(1/Re); compare relative to |d/d ln Re| scale.
        assert!(
            (dr - fr).abs() * r <= 1e-7 * (dr * r).abs().max(1.0),
            "{a} {r}: {dr} vs {fr}"
        );
    }
}

/// Left and right one-sided difference slopes at a knot differ by
/// `h·f''`-sized amounts only: the gap is below `C·h` and halves with `h`
/// (a slope jump would leave an O(1) gap).
#[test]
fn first_derivatives_are_continuous_across_knots() {
    let (alpha, re) = grid();
    let s = spline();
    let gap = |f: &dyn Fn(f64) -> f64, x: f64, h: f64| {
        let left = (f(x) - f(x - h)) / h;
        let right = (f(x + h) - f(x)) / h;
        (left - right).abs()
    };
    let h = 1e-4;
    // α knots, between two Re rows.
    let r = (re[4] * re[5]).sqrt();
    let along_alpha = |a: f64| s.eval(a, r).unwrap();
    let (mut total_h, mut total_h2) = (0.0, 0.0);
    for &a in &alpha[1..alpha.len() - 1] {
        let g = gap(&along_alpha, a, h);
        assert!(g < 1e3 * h, "alpha knot {a}: gap {g}");
        total_h += g;
        total_h2 += gap(&along_alpha, a, h / 2.0);
        let dl = s
            .eval(Dual64::from(a - 1e-12).derivative(), Dual64::from(r))
            .unwrap()
            .eps;
        let dr = s
            .eval(Dual64::from(a + 1e-12).derivative(), Dual64::from(r))
            .unwrap()
            .eps;
        assert!((dl - dr).abs() < 1e-8, "dual slope jump at alpha knot {a}");
    }
    let ratio = total_h2 / total_h;
    assert!((0.45..0.55).contains(&ratio), "alpha gap ratio {ratio}");
    // Re knots, in y = log10(Re), at an α between nodes.
    let a = 0.123;
    let along_y = |y: f64| s.eval(a, 10f64.powf(y)).unwrap();
    let (mut total_h, mut total_h2) = (0.0, 0.0);
    for &rk in &re[1..re.len() - 1] {
        let y = rk.log10();
        let g = gap(&along_y, y, h);
        assert!(g < 1e3 * h, "Re knot {rk}: gap {g}");
        total_h += g;
        total_h2 += gap(&along_y, y, h / 2.0);
        let d = |yy: f64| {
            s.eval(Dual64::from(a), Dual64::from(10f64.powf(yy)).derivative())
                .unwrap()
                .eps
                * 10f64.powf(yy)
        };
        assert!(
            (d(y - 1e-12) - d(y + 1e-12)).abs() < 1e-8,
            "dual slope jump at Re knot {rk}"
        );
    }
    let ratio = total_h2 / total_h;
    assert!((0.45..0.55).contains(&ratio), "Re gap ratio {ratio}");
}

#[test]
fn reynolds_is_clamped_and_alpha_range_enforced() {
    let (_, re) = grid();
    let s = spline();
    assert_eq!(s.eval(0.2, 1e3).unwrap(), s.eval(0.2, re[0]).unwrap());
    assert_eq!(s.eval(0.2, 1e12).unwrap(), s.eval(0.2, re[12]).unwrap());
    let d = s
        .eval(Dual64::from(0.2), Dual64::from(1e3).derivative())
        .unwrap();
    assert_eq!(d.eps, 0.0);
    assert!(matches!(
        s.eval(3.2, 1e6),
        Err(PolarError::AlphaOutOfRange { .. })
    ));
    assert!(s.eval(0.1, 0.0).is_err());
    assert!(s.eval(f64::NAN, 1e6).is_err());
    assert!(s.eval(std::f64::consts::PI + 1e-12, 1e6).is_ok());
}

#[test]
fn bad_grids_are_errors() {
    let a = [0.0, 1.0, 2.0];
    assert!(Spline2D::new(&a, &[1e5, 1e5], &[[0.0; 3], [0.0; 3]]).is_err());
    assert!(Spline2D::new(&a, &[1e5], &[[0.0; 2]]).is_err());
    assert!(Spline2D::new(&a, &[-1.0], &[[0.0; 3]]).is_err());
    assert!(Spline2D::new(&a, &[1e5, 1e6], &[[0.0; 3]]).is_err());
    assert!(Spline2D::new(&a, &[1e5], &[[0.0, f64::INFINITY, 0.0]]).is_err());
}

#[test]
fn single_row_is_the_akima_spline() {
    let a = [-3.0, -1.0, 0.0, 0.4, 1.0, 3.0];
    let v = [0.0, -0.5, 0.1, 0.9, 1.1, 0.0];
    let s = Spline2D::new(&a, &[1e5], &[v]).unwrap();
    let k = solstice_airfoil::akima::Akima::new(&a, &v).unwrap();
    for x in [-2.5f64, -0.3, 0.2, 0.7, 2.9] {
        assert!((s.eval(x, 3e6).unwrap() - k.eval(x).unwrap()).abs() < 1e-15);
    }
}
