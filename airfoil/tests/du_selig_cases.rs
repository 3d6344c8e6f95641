//! The Du–Selig lift correction cases of `reference/bem/cases.json`
//! (id `corrections_duselig_lift`).
//!
//! Source of every case: CCBlade.jl, `test/runtests.jl`, testset
//! "correction methods", block "Du Selig lift", repository
//! `byuflowlab/CCBlade.jl` at commit 2a3838d10703d805d5b864de95165a57a09b6bbb
//! (MIT). The 2-D polars are digitised from Du & Selig's paper; the expected
//! 3-D lift values are from the AirfoilPrep Excel worksheet (4 decimals), and
//! the tolerance is the upstream one, `atol = 5e-5`. Model: `a = b = d = 1`,
//! slope and zero-lift angle from a least-squares line through the first
//! `nfit` (α, cl) points, `tsr = Ω·(D/2)/V∞`, `φ = α`. The drag input is
//! irrelevant to lift; 0.01 is used.

use solstice_airfoil::{fit_linear_range, BladeStation, DuSeligEggers, LinearFitRange};

/// Tolerance of the upstream test (absolute, on cl).
const TOLERANCE: f64 = 5e-5;

/// One case: rotor, station, fit length, 2-D polar, expected 3-D lift.
struct Case {
    name: &'static str,
    diameter: f64,
    rpm: f64,
    v_inf: f64,
    c_over_r: f64,
    r_over_r: f64,
    nfit: usize,
    alpha: &'static [f64],
    cl2d: &'static [f64],
    expected: &'static [f64],
}

/// Corrects the case's polar; returns the 3-D lift at each angle.
fn corrected_lift(case: &Case) -> Vec<f64> {
    let omega = case.rpm * std::f64::consts::PI / 30.0;
    let tsr = omega * case.diameter / 2.0 / case.v_inf;
    let lift = fit_linear_range(
        case.alpha,
        case.cl2d,
        LinearFitRange::FirstPoints(case.nfit),
    )
    .expect("fit");
    let model = DuSeligEggers::new(lift).expect("model");
    let station = BladeStation::new(case.r_over_r, case.c_over_r, tsr).expect("station");
    case.alpha
        .iter()
        .zip(case.cl2d)
        .map(|(&a, &cl)| model.correct(&station, a, cl, 0.01, a).expect("correct").0)
        .collect()
}

/// Asserts every point within [`TOLERANCE`]; prints the comparison table
/// (visible with `cargo test -- --nocapture`).
fn check(case: &Case) {
    let got = corrected_lift(case);
    assert_eq!(got.len(), case.expected.len());
    let mut worst: f64 = 0.0;
    for (i, (g, e)) in got.iter().zip(case.expected).enumerate() {
        let err = (g - e).abs();
        worst = worst.max(err);
        println!(
            "{} | {:2} | {:8.4} | {:7.4} | {:.6} | {:.2e} | {:.0e}",
            case.name,
            i,
            case.alpha[i].to_degrees(),
            e,
            g,
            err,
            TOLERANCE
        );
        assert!(
            err <= TOLERANCE,
            "{} point {i}: expected {e}, got {g}",
            case.name
        );
    }
    println!("{} | worst |err| = {:.2e}", case.name, worst);
}

/// Angles of attack (rad) of the first Du–Selig polar.
const ALPHA_CASE1: &[f64] = &[
    0.0,
    0.04390436641492362,
    0.0874133145010658,
    0.13089838827301747,
    0.17509372289213868,
    0.21811473968201095,
    0.261492379040105,
    0.3044447571766794,
    0.34853265738194306,
    0.39427385384490415,
    0.4380449220055971,
];

/// 2-D lift of the first Du–Selig polar.
const CL2D_CASE1: &[f64] = &[
    0.0,
    0.2519530298215895,
    0.499873042018675,
    0.6993694847728795,
    0.7394671184527943,
    0.7977304301609993,
    0.7793208104222391,
    0.6983663599821608,
    0.5205579311691111,
    0.49608168627557214,
    0.47565213798095574,
];

/// Angles of attack (rad) of the second Du–Selig polar.
const ALPHA_CASE2: &[f64] = &[
    0.0009250861759687635,
    0.044095774387842575,
    0.08562186495354987,
    0.1259145072846321,
    0.1727855402003809,
    0.21636737782379645,
    0.26036036485875363,
    0.30517565071679414,
    0.34834633892866795,
    0.39233932596362525,
    0.4363323129985824,
    0.47991415062199805,
    0.5230848388338718,
];

/// 2-D lift of the second Du–Selig polar.
const CL2D_CASE2: &[f64] = &[
    0.13100179507357756,
    0.39492390225335816,
    0.6916073880907927,
    0.8987789384891554,
    0.9814551925975084,
    1.0139336800037035,
    1.0660602506930839,
    1.0002777477741605,
    0.9432391562639841,
    0.8490775173463776,
    0.8204180618348846,
    0.8092284269703383,
    0.8002247699579783,
];

/// cases.json `corrections_duselig_lift` / `case1_cr0.37_rR0.3`: D = 5.35 m,
/// 158 rpm, V∞ = 8.8 m/s, c/r = 0.37, r/R = 0.3, nfit = 3.
/// Source: CCBlade.jl `test/runtests.jl` @ 2a3838d1, "correction methods";
/// expected values from the AirfoilPrep Excel worksheet.
#[test]
fn du_selig_case1_cr0_37_rr0_3() {
    check(&Case {
        name: "case1_cr0.37_rR0.3",
        diameter: 5.35,
        rpm: 158.0,
        v_inf: 8.8,
        c_over_r: 0.37,
        r_over_r: 0.3,
        nfit: 3,
        alpha: ALPHA_CASE1,
        cl2d: CL2D_CASE1,
        expected: &[
            0.0002, 0.2516, 0.5, 0.7285, 0.8937, 1.0624, 1.2008, 1.312, 1.3871, 1.5309, 1.6698,
        ],
    });
}

/// cases.json `corrections_duselig_lift` / `case1_cr0.16_rR0.55`: D = 5.35 m,
/// 158 rpm, V∞ = 8.8 m/s, c/r = 0.16, r/R = 0.55, nfit = 3.
/// Source: CCBlade.jl `test/runtests.jl` @ 2a3838d1, "correction methods";
/// expected values from the AirfoilPrep Excel worksheet.
#[test]
// The expected list contains 0.7071, a measured value, not 1/√2.
#[allow(clippy::approx_constant)]
fn du_selig_case1_cr0_16_rr0_55() {
    check(&Case {
        name: "case1_cr0.16_rR0.55",
        diameter: 5.35,
        rpm: 158.0,
        v_inf: 8.8,
        c_over_r: 0.16,
        r_over_r: 0.55,
        nfit: 3,
        alpha: ALPHA_CASE1,
        cl2d: CL2D_CASE1,
        expected: &[
            0.0, 0.2519, 0.4999, 0.7071, 0.7802, 0.8677, 0.8908, 0.8606, 0.7497, 0.7697, 0.7914,
        ],
    });
}

/// cases.json `corrections_duselig_lift` / `case2_cr0.301_rR0.3`: D = 10.0 m,
/// 72 rpm, V∞ = 10.0 m/s, c/r = 0.301, r/R = 0.3, nfit = 4.
/// Source: CCBlade.jl `test/runtests.jl` @ 2a3838d1, "correction methods";
/// expected values from the AirfoilPrep Excel worksheet.
#[test]
fn du_selig_case2_cr0_301_rr0_3() {
    check(&Case {
        name: "case2_cr0.301_rR0.3",
        diameter: 10.0,
        rpm: 72.0,
        v_inf: 10.0,
        c_over_r: 0.301,
        r_over_r: 0.3,
        nfit: 4,
        alpha: ALPHA_CASE2,
        cl2d: CL2D_CASE2,
        expected: &[
            0.1324, 0.3988, 0.6794, 0.9057, 1.0786, 1.214, 1.3617, 1.4444, 1.5276, 1.5919, 1.6935,
            1.804, 1.9147,
        ],
    });
}

/// cases.json `corrections_duselig_lift` / `case2_cr0.181_rR0.47`: D = 10.0 m,
/// 72 rpm, V∞ = 10.0 m/s, c/r = 0.181, r/R = 0.47, nfit = 4.
/// Source: CCBlade.jl `test/runtests.jl` @ 2a3838d1, "correction methods";
/// expected values from the AirfoilPrep Excel worksheet.
#[test]
fn du_selig_case2_cr0_181_rr0_47() {
    check(&Case {
        name: "case2_cr0.181_rR0.47",
        diameter: 10.0,
        rpm: 72.0,
        v_inf: 10.0,
        c_over_r: 0.181,
        r_over_r: 0.47,
        nfit: 4,
        alpha: ALPHA_CASE2,
        cl2d: CL2D_CASE2,
        expected: &[
            0.1316, 0.3966, 0.6862, 0.9018, 1.0243, 1.1021, 1.1964, 1.196, 1.2008, 1.1764, 1.2052,
            1.2476, 1.2914,
        ],
    });
}

/// cases.json `corrections_duselig_lift` / `case2_cr0.113_rR0.8`: D = 10.0 m,
/// 72 rpm, V∞ = 10.0 m/s, c/r = 0.113, r/R = 0.8, nfit = 4.
/// Source: CCBlade.jl `test/runtests.jl` @ 2a3838d1, "correction methods";
/// expected values from the AirfoilPrep Excel worksheet.
#[test]
fn du_selig_case2_cr0_113_rr0_8() {
    check(&Case {
        name: "case2_cr0.113_rR0.8",
        diameter: 10.0,
        rpm: 72.0,
        v_inf: 10.0,
        c_over_r: 0.113,
        r_over_r: 0.8,
        nfit: 4,
        alpha: ALPHA_CASE2,
        cl2d: CL2D_CASE2,
        expected: &[
            0.1311, 0.3953, 0.6904, 0.8995, 0.9911, 1.0338, 1.0954, 1.0444, 1.0013, 0.9229, 0.9071,
            0.908, 0.9109,
        ],
    });
}
