//! Tests of the assembled `Polar`: rows → correction → extrapolation → spline.

use std::f64::consts::PI;

use num_dual::Dual64;
use solstice_airfoil::viterna::extrapolate;
use solstice_airfoil::{
    fit_linear_range, BladeStation, CdMax, DuSeligEggers, Extrapolation, LinearFitRange, Polar,
    PolarError, PolarOptions, PolarRow, PolarTable, RotationSettings, ViternaOptions,
};

/// 13 Reynolds numbers from 5e4 to 1e8, evenly spaced in log10.
fn reynolds() -> Vec<f64> {
    (0..13)
        .map(|k| 10f64.powf(5e4f64.log10() + k as f64 * (1e8f64 / 5e4).log10() / 12.0))
        .collect()
}

/// Synthetic XFOIL-like rows: lift slope and stall rise with Re, drag falls.
fn rows() -> Vec<PolarRow> {
    let mut out = Vec::new();
    for re in reynolds() {
        let y = re.log10() - 4.7;
        for k in 0..=68 {
            let a = (-14.0 + 0.5 * k as f64).to_radians();
            let stall = 0.15 + 0.01 * y;
            let cl = (5.5 + 0.1 * y) * (a + 0.03) - 40.0 * (a - stall).max(0.0).powi(2)
                + 40.0 * (-0.12 - a).max(0.0).powi(2);
            let cd = 0.02 / (1.0 + y) + 0.6 * a * a;
            out.push(PolarRow {
                re,
                alpha: a,
                cl,
                cd,
            });
        }
    }
    out
}

fn viterna() -> Extrapolation {
    Extrapolation::Viterna(ViternaOptions::new(CdMax::AspectRatio(1.0 / 0.128)))
}

fn rotation() -> RotationSettings {
    RotationSettings::new(BladeStation::new(0.75, 0.128 / 0.75, 6.0).unwrap())
}

fn polar(rotation: Option<RotationSettings>) -> Polar {
    Polar::from_rows(
        &rows(),
        &PolarOptions {
            rotation,
            extrapolation: viterna(),
        },
    )
    .unwrap()
}

#[test]
fn nodes_return_the_processed_tables() {
    let p = polar(Some(rotation()));
    assert_eq!(p.reynolds().len(), 13);
    for (table, &re) in p.tables().iter().zip(p.reynolds()) {
        assert_eq!(table.alpha()[0], -PI);
        assert_eq!(table.alpha()[table.len() - 1], PI);
        for i in (0..table.len()).step_by(7) {
            let (cl, cd) = p.coefficients(table.alpha()[i], re).unwrap();
            assert!((cl - table.cl()[i]).abs() < 1e-12 && (cd - table.cd()[i]).abs() < 1e-12);
        }
    }
}

#[test]
fn processing_is_correction_then_viterna_per_row() {
    let p = polar(Some(rotation()));
    let raw = rows();
    let re0 = p.reynolds()[3];
    let mine: Vec<&PolarRow> = raw.iter().filter(|r| r.re == re0).collect();
    let table = PolarTable::new(
        mine.iter().map(|r| r.alpha).collect(),
        mine.iter().map(|r| r.cl).collect(),
        mine.iter().map(|r| r.cd).collect(),
    )
    .unwrap();
    let lift = fit_linear_range(table.alpha(), table.cl(), LinearFitRange::default()).unwrap();
    let corrected = DuSeligEggers::new(lift)
        .unwrap()
        .correct_table(&rotation().station, &table)
        .unwrap();
    let expected = extrapolate(
        &corrected,
        &ViternaOptions::new(CdMax::AspectRatio(1.0 / 0.128)),
    )
    .unwrap();
    assert_eq!(&p.tables()[3], &expected);
}

#[test]
fn row_order_does_not_matter() {
    let mut shuffled = rows();
    shuffled.reverse();
    shuffled.swap(5, 700);
    let p = Polar::from_rows(
        &shuffled,
        &PolarOptions {
            rotation: None,
            extrapolation: viterna(),
        },
    )
    .unwrap();
    assert_eq!(p, polar(None));
}

#[test]
fn dual_derivatives_through_the_whole_polar() {
    let p = polar(Some(rotation()));
    let h = 1e-6;
    for &(a, re) in &[
        (0.05, 2e5),
        (0.3, 3e6),
        (-0.7, 8e4),
        (2.5, 5e7),
        (-3.0, 1e6),
    ] {
        let (cl_a, cd_a) = p
            .coefficients(Dual64::from(a).derivative(), Dual64::from(re))
            .unwrap();
        let (cl_r, cd_r) = p
            .coefficients(Dual64::from(a), Dual64::from(re).derivative())
            .unwrap();
        let (lp, dp) = p.coefficients(a + h, re).unwrap();
        let (lm, dm) = p.coefficients(a - h, re).unwrap();
        assert!((cl_a.eps - (lp - lm) / (2.0 * h)).abs() < 1e-7 * cl_a.eps.abs().max(1.0));
        assert!((cd_a.eps - (dp - dm) / (2.0 * h)).abs() < 1e-7 * cd_a.eps.abs().max(1.0));
        let hr = h * re;
        let (lp, dp) = p.coefficients(a, re + hr).unwrap();
        let (lm, dm) = p.coefficients(a, re - hr).unwrap();
        let scale = |d: f64| (d * re).abs().max(1.0);
        assert!(((cl_r.eps - (lp - lm) / (2.0 * hr)) * re).abs() < 1e-7 * scale(cl_r.eps));
        assert!(((cd_r.eps - (dp - dm) / (2.0 * hr)) * re).abs() < 1e-7 * scale(cd_r.eps));
    }
}

#[test]
fn range_handling() {
    let p = polar(None);
    assert!(matches!(
        p.coefficients(3.5, 1e6),
        Err(PolarError::AlphaOutOfRange { .. })
    ));
    assert!(p.coefficients(0.1, -1.0).is_err());
    assert_eq!(
        p.coefficients(0.1, 1e3).unwrap(),
        p.coefficients(0.1, 5e4).unwrap()
    );
}

/// A pre-extended single-Re table (CCBlade.jl's NACA 4412 file, see
/// `tests/data/README.md`) goes straight to the spline.
#[test]
fn already_extended_single_reynolds_table() {
    let text = include_str!("data/naca4412_rotcorr_Re5e4_radians.dat");
    let rows: Vec<PolarRow> = text
        .lines()
        .skip(3)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            PolarRow {
                re: 5e4,
                alpha: v[0],
                cl: v[1],
                cd: v[2],
            }
        })
        .collect();
    let options = PolarOptions {
        rotation: None,
        extrapolation: Extrapolation::AlreadyExtended,
    };
    let p = Polar::from_rows(&rows, &options).unwrap();
    for r in &rows {
        assert_eq!(p.coefficients(r.alpha, 1e6).unwrap(), (r.cl, r.cd));
    }
    // A table that does not reach ±π must be extrapolated first.
    let short: Vec<PolarRow> = rows
        .iter()
        .copied()
        .filter(|r| r.alpha.abs() < 1.0)
        .collect();
    assert!(Polar::from_rows(&short, &options).is_err());
}

#[test]
fn inconsistent_rows_are_errors() {
    let options = PolarOptions {
        rotation: None,
        extrapolation: viterna(),
    };
    let mut missing = rows();
    missing.remove(100);
    let e = Polar::from_rows(&missing, &options).unwrap_err();
    assert!(e.to_string().contains("angle grid"), "{e}");
    let mut nan = rows();
    nan[10].cl = f64::NAN;
    assert!(Polar::from_rows(&nan, &options).is_err());
    let mut dup = rows();
    dup.push(dup[3]);
    assert!(Polar::from_rows(&dup, &options).is_err());
    assert!(Polar::from_rows(&[], &options).is_err());
    let bad_station = RotationSettings::new(BladeStation {
        r_over_r: 0.5,
        c_over_r: 0.2,
        tsr: -1.0,
    });
    let e = Polar::from_rows(
        &rows(),
        &PolarOptions {
            rotation: Some(bad_station),
            extrapolation: viterna(),
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("Re = "), "{e}");
}
