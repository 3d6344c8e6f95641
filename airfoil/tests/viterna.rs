//! Tests of the Viterna–Corrigan extrapolation.

use std::f64::consts::{FRAC_PI_2, PI};

use solstice_airfoil::viterna::{extrapolate, extrapolation_grid};
use solstice_airfoil::{CdMax, PolarTable, StallPoint, StallSelection, Viterna, ViternaOptions};

/// A cambered polar from −14° to 20° in 0.5° steps with a positive stall
/// near 13.9° and a negative one near −11°.
fn cambered() -> PolarTable {
    let alpha: Vec<f64> = (0..=68)
        .map(|k| (-14.0 + 0.5 * k as f64).to_radians())
        .collect();
    let cl = alpha
        .iter()
        .map(|&a: &f64| {
            5.8 * (a + 0.03) - 40.0 * (a - 0.17).max(0.0).powi(2)
                + 40.0 * (-0.12 - a).max(0.0).powi(2)
        })
        .collect();
    let cd = alpha.iter().map(|&a| 0.009 + 0.6 * a * a).collect();
    PolarTable::new(alpha, cl, cd).unwrap()
}

/// A symmetric polar (cl odd, cd even) from −20° to 20° in 1° steps.
fn symmetric() -> PolarTable {
    let alpha: Vec<f64> = (-20..=20).map(|d| (d as f64).to_radians()).collect();
    let cl = alpha
        .iter()
        .map(|&a: &f64| 6.0 * a - 40.0 * a.signum() * (a.abs() - 0.17).max(0.0).powi(2))
        .collect();
    let cd = alpha.iter().map(|&a| 0.01 + 0.5 * a * a).collect();
    PolarTable::new(alpha, cl, cd).unwrap()
}

fn options() -> ViternaOptions {
    ViternaOptions::new(CdMax::AspectRatio(1.0 / 0.128))
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn model_passes_through_both_stall_points() {
    let v = Viterna::from_table(&cambered(), &options()).unwrap();
    for s in [v.positive_stall(), v.negative_stall()] {
        let (cl, cd) = v.coefficients(s.alpha).unwrap();
        assert!(
            close(cl, s.cl, 1e-12) && close(cd, s.cd, 1e-12),
            "{s:?}: {cl} {cd}"
        );
    }
    // Stall points as documented: max cl, and min cl below it.
    let t = cambered();
    let i_max = (0..t.len())
        .max_by(|&i, &j| t.cl()[i].total_cmp(&t.cl()[j]))
        .unwrap();
    assert_eq!(v.positive_stall().alpha, t.alpha()[i_max]);
    let i_min = (0..i_max)
        .min_by(|&i, &j| t.cl()[i].total_cmp(&t.cl()[j]))
        .unwrap();
    assert_eq!(v.negative_stall().alpha, t.alpha()[i_min]);
}

#[test]
fn extrapolated_table_is_continuous_at_the_junction() {
    let t = cambered();
    let ext = extrapolate(&t, &options()).unwrap();
    let v = Viterna::from_table(&t, &options()).unwrap();
    for s in [v.positive_stall(), v.negative_stall()] {
        let k = ext.alpha().iter().position(|&a| a == s.alpha).unwrap();
        assert_eq!((ext.cl()[k], ext.cd()[k]), (s.cl, s.cd));
        // Approaching the stall point from the model side: the gap shrinks like δ.
        let dir = s.alpha.signum();
        for delta in [1e-3, 1e-5, 1e-7] {
            let (cl, cd) = v.coefficients(s.alpha + dir * delta).unwrap();
            assert!((cl - s.cl).abs() < 10.0 * delta && (cd - s.cd).abs() < 10.0 * delta);
        }
    }
}

#[test]
fn model_follows_the_documented_formulas() {
    let t = cambered();
    let v = Viterna::from_table(&t, &options()).unwrap();
    let cdmax = v.cd_max();
    let coeffs = |s: StallPoint| {
        let (sn, cs) = s.alpha.sin_cos();
        let a2 = (s.cl - cdmax * sn * cs) * sn / (cs * cs);
        let b2 = (s.cd - cdmax * sn * sn) / cs;
        (cdmax / 2.0, a2, cdmax, b2)
    };
    let (p, n) = (v.positive_stall(), v.negative_stall());
    let (a1, a2p, b1, b2p) = coeffs(p);
    let (_, a2n, _, b2n) = coeffs(n);
    let check = |alpha: f64, cl: f64, cd: f64| {
        let (l, d) = v.coefficients(alpha).unwrap();
        assert!(close(l, cl, 1e-12), "cl at {alpha}: {l} vs {cl}");
        assert!(close(d, cd.max(1e-4), 1e-12), "cd at {alpha}: {d} vs {cd}");
    };
    // α_s+ ≤ α ≤ 90°
    let a: f64 = 0.9;
    check(
        a,
        a1 * (2.0 * a).sin() + a2p * a.cos().powi(2) / a.sin(),
        b1 * a.sin().powi(2) + b2p * a.cos(),
    );
    // 90° < α < 180° − α_s+: ×(−0.7), A1 and B2 flipped
    let a: f64 = 2.2;
    check(
        a,
        -0.7 * (-a1 * (2.0 * a).sin() + a2p * a.cos().powi(2) / a.sin()),
        b1 * a.sin().powi(2) - b2p * a.cos(),
    );
    // α ≥ 180° − α_s+: straight line to zero
    let a = PI - 0.5 * p.alpha;
    check(
        a,
        0.7 * p.cl * (a - PI) / p.alpha,
        b1 * a.sin().powi(2) - b2p * a.cos(),
    );
    // −90° ≤ α ≤ α_s−
    let a: f64 = -0.8;
    check(
        a,
        a1 * (2.0 * a).sin() + a2n * a.cos().powi(2) / a.sin(),
        b1 * a.sin().powi(2) + b2n * a.cos(),
    );
    // −180° − α_s− < α < −90°: ×0.7, A2 and B2 flipped
    let a: f64 = -2.0;
    check(
        a,
        0.7 * (a1 * (2.0 * a).sin() - a2n * a.cos().powi(2) / a.sin()),
        b1 * a.sin().powi(2) - b2n * a.cos(),
    );
    // α ≤ −180° − α_s−
    let a = -PI - 0.5 * n.alpha;
    check(
        a,
        0.7 * n.cl * (a + PI) / n.alpha,
        b1 * a.sin().powi(2) - b2n * a.cos(),
    );
}

#[test]
fn folds_at_90_degrees_and_near_180_are_continuous() {
    let v = Viterna::from_table(&cambered(), &options()).unwrap();
    let (p, n) = (v.positive_stall(), v.negative_stall());
    let eps = 1e-9;
    for knot in [FRAC_PI_2, -FRAC_PI_2, PI - p.alpha, -PI - n.alpha] {
        let (l0, d0) = v.coefficients(knot - eps).unwrap();
        let (l1, d1) = v.coefficients(knot + eps).unwrap();
        assert!(close(l0, l1, 1e-7) && close(d0, d1, 1e-7), "fold at {knot}");
    }
}

#[test]
fn cd_is_cdmax_at_plus_minus_90_degrees() {
    let ext = extrapolate(&cambered(), &options()).unwrap();
    let cdmax = 1.11 + 0.018 / 0.128;
    for target in [FRAC_PI_2, -FRAC_PI_2] {
        let k = ext
            .alpha()
            .iter()
            .position(|&a| a == target)
            .expect("±90° is a node");
        assert!(close(ext.cd()[k], cdmax, 1e-12), "{}", ext.cd()[k]);
        assert!(close(ext.cl()[k], 0.0, 1e-12));
    }
}

#[test]
fn cdmax_is_raised_to_the_table_maximum() {
    let t = cambered();
    let table_max = t.cd().iter().copied().fold(0.0, f64::max);
    let v = Viterna::from_table(&t, &ViternaOptions::new(CdMax::Value(0.01))).unwrap();
    assert_eq!(v.cd_max(), table_max);
    let v = Viterna::from_table(&t, &ViternaOptions::new(CdMax::Value(1.8))).unwrap();
    assert_eq!(v.cd_max(), 1.8);
}

#[test]
fn lift_is_zero_at_plus_minus_180_degrees() {
    for t in [cambered(), symmetric()] {
        let ext = extrapolate(&t, &options()).unwrap();
        let n = ext.len();
        assert_eq!((ext.alpha()[0], ext.alpha()[n - 1]), (-PI, PI));
        assert!(close(ext.cl()[0], 0.0, 1e-15) && close(ext.cl()[n - 1], 0.0, 1e-15));
    }
}

#[test]
fn symmetric_polar_gives_odd_lift_and_even_drag() {
    let ext = extrapolate(&symmetric(), &options()).unwrap();
    let n = ext.len();
    for k in 0..n {
        let m = n - 1 - k;
        assert!(close(ext.alpha()[k], -ext.alpha()[m], 1e-12));
        assert!(
            close(ext.cl()[k], -ext.cl()[m], 1e-9),
            "cl at {}",
            ext.alpha()[k]
        );
        assert!(
            close(ext.cd()[k], ext.cd()[m], 1e-9),
            "cd at {}",
            ext.alpha()[k]
        );
    }
    // In particular cd(−180°) = cd(180°).
    assert!(close(ext.cd()[0], ext.cd()[n - 1], 1e-12));
}

#[test]
fn grid_keeps_table_angles_and_has_no_duplicates() {
    let t = cambered();
    let g = extrapolation_grid(t.alpha(), 15).unwrap();
    assert_eq!(g.len(), t.len() + 6 * 15);
    assert!(g.windows(2).all(|w| w[1] > w[0]));
    assert_eq!(&g[45..45 + t.len()], t.alpha());
    let hi = t.alpha()[t.len() - 1];
    assert!(g.contains(&(PI - hi)));
}

#[test]
fn stall_selection_max_lift_replaces_post_stall_data_table_ends_keeps_it() {
    let t = cambered();
    let max_lift = extrapolate(&t, &options()).unwrap();
    let ends = extrapolate(
        &t,
        &ViternaOptions {
            stall: StallSelection::TableEnds,
            ..options()
        },
    )
    .unwrap();
    let off = 45;
    let v = Viterna::from_table(&t, &options()).unwrap();
    for i in 0..t.len() {
        let a = t.alpha()[i];
        assert_eq!(ends.cl()[off + i], t.cl()[i]);
        if a > v.positive_stall().alpha || a < v.negative_stall().alpha {
            assert_eq!(max_lift.cl()[off + i], v.coefficients(a).unwrap().0);
        } else {
            assert_eq!(max_lift.cl()[off + i], t.cl()[i]);
        }
    }
}

/// Cross-check against CCBlade.jl output. The file (CCBlade.jl
/// `data/naca4412.dat`, see `tests/data/README.md`) was Viterna-extrapolated
/// with c/R₇₅ = 0.128 and then rotation-corrected; the correction is zero for
/// |α| ≥ atan(1/0.12) − 5°, so there the file holds the bare Viterna model.
/// The 2-D stall points it was built from, (14.75°, 1.2590, 0.08867) and
/// (−7.25°, −0.4987, 0.06336), were recovered from the file itself (the
/// linear lift near ±180° gives cl_s/α_s, cd(±180°) = B2 gives cd_s); the
/// remaining 60 high-angle points are an independent check of the folds,
/// sign flips, linear lift and `CDmax = 1.11 + 0.018/0.128`.
#[test]
fn reproduces_ccblade_high_angle_values() {
    let text = include_str!("data/naca4412_rotcorr_Re5e4_radians.dat");
    let rows: Vec<[f64; 3]> = text
        .lines()
        .skip(3)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    let cd_max = CdMax::AspectRatio(1.0 / 0.128).value().unwrap();
    assert!(close(cd_max, 1.250625, 1e-15));
    let v = Viterna::new(
        StallPoint {
            alpha: 14.75f64.to_radians(),
            cl: 1.2590,
            cd: 0.08867,
        },
        StallPoint {
            alpha: (-7.25f64).to_radians(),
            cl: -0.4987,
            cd: 0.06336,
        },
        cd_max,
        1e-4,
    )
    .unwrap();
    let no_rotation = (1.0f64 / 0.12).atan() - 5f64.to_radians();
    let mut checked = 0;
    for [a, cl, cd] in rows {
        if a.abs() >= no_rotation {
            let (l, d) = v.coefficients(a).unwrap();
            assert!(
                close(l, cl, 1e-10),
                "cl at {}°: {l} vs {cl}",
                a.to_degrees()
            );
            assert!(
                close(d, cd, 1e-10),
                "cd at {}°: {d} vs {cd}",
                a.to_degrees()
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 62);
}

#[test]
fn bad_inputs_are_errors() {
    let t = cambered();
    assert!(extrapolate(
        &t,
        &ViternaOptions {
            nalpha: 0,
            ..options()
        }
    )
    .is_err());
    assert!(extrapolate(&t, &ViternaOptions::new(CdMax::AspectRatio(-1.0))).is_err());
    assert!(extrapolate(&t, &ViternaOptions::new(CdMax::Value(f64::NAN))).is_err());
    // No negative angles → no negative stall.
    let pos = PolarTable::new(
        vec![0.0, 0.1, 0.2, 0.3],
        vec![0.0, 0.6, 1.1, 1.0],
        vec![0.01; 4],
    )
    .unwrap();
    assert!(extrapolate(&pos, &options()).is_err());
    // Largest lift at the first point.
    let falling =
        PolarTable::new(vec![-0.1, 0.1, 0.2], vec![1.0, 0.5, 0.2], vec![0.01; 3]).unwrap();
    assert!(Viterna::from_table(&falling, &options()).is_err());
    // Between the stall points the model is not defined.
    let v = Viterna::from_table(&t, &options()).unwrap();
    assert!(v.coefficients(0.0).is_err());
    assert!(v.coefficients(3.2).is_err());
    let s = |alpha| StallPoint {
        alpha,
        cl: 1.0,
        cd: 0.05,
    };
    assert!(Viterna::new(s(1.6), s(-0.2), 1.3, 1e-4).is_err());
    assert!(Viterna::new(s(0.2), s(0.1), 1.3, 1e-4).is_err());
    assert!(Viterna::new(s(0.2), s(-0.2), -1.0, 1e-4).is_err());
}
