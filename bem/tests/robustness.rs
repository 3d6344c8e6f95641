//! Special states and bad input: hub and tip stations, hover, parked, unsolvable sections,
//! invalid data, and a sweep of random inputs that must never panic.

use num_dual::Dual64;
use solstice_bem::bem::{
    residual, solve, solve_rotor, solve_rotor_zero_on_failure, Airfoil, BemScalar, LinearPolar,
    OperatingPoint, Outputs, Rotor, Section, SectionFailure, SimpleInflow, TipLoss,
};

fn polar() -> LinearPolar {
    LinearPolar::new(6.2, 0.0, 0.008, -0.003, 0.01)
}

fn op(vx: f64, vy: f64) -> OperatingPoint<f64> {
    OperatingPoint {
        vx,
        vy,
        rho: 1.225,
        pitch: 0.0,
        mu: 1.8e-5,
        asound: 340.0,
    }
}

/// A polar with no data: every coefficient is NaN, so the residual never changes sign.
struct NoData;

impl Airfoil for NoData {
    fn coefficients<S: BemScalar>(&self, _alpha: S, _re: S, _mach: S) -> (S, S) {
        (S::from(f64::NAN), S::from(f64::NAN))
    }
}

/// CCBlade returns zero outputs at `r = Rhub` and `r = Rtip` (within 1e-6) and without inflow.
#[test]
fn hub_tip_and_still_air_give_zero_outputs() {
    let rotor = Rotor::propeller(0.1, 1.0, 2);
    for r in [0.1, 1.0, 1.0 - 5e-7] {
        let s = Section::new(r, 0.1, 0.3, polar());
        assert_eq!(solve(&rotor, &s, &op(10.0, 50.0)).unwrap(), Outputs::zero());
    }
    let s = Section::new(0.5, 0.1, 0.3, polar());
    assert_eq!(solve(&rotor, &s, &op(0.0, 0.0)).unwrap(), Outputs::zero());
}

/// Hover (`Vx = 0`) and parked (`Vy = 0`) sections solve their own residuals.
#[test]
fn hover_and_parked_states_solve() {
    let rotor = Rotor::propeller(0.1, 1.0, 2);
    let s = Section::new(0.6, 0.1, 0.2, polar());
    let hover = op(0.0, 60.0);
    let o = solve(&rotor, &s, &hover).unwrap();
    assert!(o.phi > 0.0 && o.np > 0.0 && o.u > 0.0, "{o:?}");
    assert!(residual(o.phi, &rotor, &s, &hover).0.abs() < 1e-9);
    // Hover derivatives exist too.
    let d = solve(
        &rotor.map(Dual64::from),
        &s.map(Dual64::from),
        &hover.map(Dual64::from),
    );
    assert!(d.is_ok());

    let parked = op(10.0, 0.0);
    let o = solve(&rotor, &s, &parked).unwrap();
    assert!(o.phi.is_finite() && o.w > 0.0, "{o:?}");
    assert!(residual(o.phi, &rotor, &s, &parked).0.abs() < 1e-9);
}

/// A section without a bracket is an error naming the section and its operating point; the
/// CCBlade-compatible variant gives that section zero loads and reports the error.
#[test]
fn no_bracket_is_an_error_with_section_and_operating_point() {
    let rotor = Rotor::propeller(0.1, 1.0, 2);
    let sections = [
        Section::new(0.5, 0.1, 0.3, Poly::Good(polar())),
        Section::new(0.7, 0.1, 0.25, Poly::Bad(NoData)),
    ];
    let ops = [op(10.0, 50.0), op(10.0, 70.0)];
    let err = solve_rotor(&rotor, &sections, &ops).unwrap_err();
    assert_eq!(err.section, 1);
    match &err.failure {
        SectionFailure::NoBracket { op, r, theta } => {
            assert_eq!((op.vx, op.vy, *r, *theta), (10.0, 70.0, 0.7, 0.25));
        }
        other => panic!("expected NoBracket, got {other:?}"),
    }
    assert!(err.to_string().contains("section 1"));

    let (out, errors) = solve_rotor_zero_on_failure(&rotor, &sections, &ops);
    assert_eq!(out.len(), 2);
    assert!(out[0].np > 0.0);
    assert_eq!(out[1], Outputs::zero());
    assert_eq!(errors, vec![err]);
}

/// Two airfoil kinds in one blade, through an enum.
enum Poly {
    Good(LinearPolar),
    Bad(NoData),
}

impl Airfoil for Poly {
    fn coefficients<S: BemScalar>(&self, alpha: S, re: S, mach: S) -> (S, S) {
        match self {
            Poly::Good(p) => p.coefficients(alpha, re, mach),
            Poly::Bad(p) => p.coefficients(alpha, re, mach),
        }
    }
}

#[test]
fn invalid_inputs_are_errors() {
    let rotor = Rotor::propeller(0.1, 1.0, 2);
    let s = Section::new(0.5, 0.1, 0.3, polar());
    let bad_chord = Section::new(0.5, f64::NAN, 0.3, polar());
    let outside = Section::new(1.5, 0.1, 0.3, polar());
    let inside_hub = Section::new(0.05, 0.1, 0.3, polar());
    for section in [&bad_chord, &outside, &inside_hub] {
        let e = solve(&rotor, section, &op(10.0, 50.0)).unwrap_err();
        assert!(matches!(e, SectionFailure::InvalidInput(_)), "{e}");
    }
    // Without tip loss a station past Rtip is admissible.
    let no_loss = Rotor {
        tip_loss: TipLoss::None,
        ..rotor
    };
    assert!(solve(&no_loss, &outside, &op(10.0, 50.0)).is_ok());
    let no_blades = Rotor { blades: 0, ..rotor };
    assert!(solve(&no_blades, &s, &op(10.0, 50.0)).is_err());
    assert!(solve(&rotor, &s, &op(f64::INFINITY, 50.0)).is_err());
    let e = solve_rotor(&rotor, &[s, s], &[op(10.0, 50.0)]).unwrap_err();
    assert_eq!(e.section, 1);
    let (out, errors) = solve_rotor_zero_on_failure(&rotor, &[s, s], &[op(10.0, 50.0)]);
    assert_eq!((out.len(), errors.len()), (2, 1));
}

/// Random rotors, sections and inflow in every quadrant (including reversed flow and rotation,
/// hover, parked and extreme twist): every call returns, in `f64` and in `Dual64`.
#[test]
fn random_inputs_never_panic() {
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut uniform = |lo: f64, hi: f64| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        lo + (hi - lo) * (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut ok, mut failed) = (0, 0);
    for case in 0..3000 {
        let rotor = Rotor {
            r_hub: uniform(0.0, 0.3),
            r_tip: uniform(0.3, 2.0),
            blades: (uniform(1.0, 6.0)) as usize,
            precone: uniform(-0.2, 0.2),
            turbine: case % 2 == 0,
            tip_loss: [TipLoss::None, TipLoss::PrandtlTip, TipLoss::PrandtlTipHub][case % 3],
            high_thrust: Default::default(),
        };
        let r = uniform(rotor.r_hub, rotor.r_tip);
        let polar = LinearPolar {
            cl_min: -1.5,
            cl_max: uniform(0.5, 2.0),
            ..LinearPolar::new(uniform(0.0, 7.0), uniform(-0.1, 0.1), 0.01, 0.0, 0.02)
        };
        let section = Section::new(r, uniform(0.0, 0.5), uniform(-3.5, 3.5), polar);
        let pick = |u: f64, v: f64| if u < 0.1 { 0.0 } else { v };
        let vx = pick(uniform(0.0, 1.0), uniform(-50.0, 50.0));
        let vy = pick(uniform(0.0, 1.0), uniform(-200.0, 200.0));
        let inflow = SimpleInflow::new(vx, vy / r.max(1e-3), 1.2);
        let op = inflow.at(r, rotor.precone);
        match solve(&rotor, &section, &op) {
            Ok(_) => ok += 1,
            Err(e) => {
                failed += 1;
                assert!(!e.to_string().is_empty());
            }
        }
        let dual = solve(
            &rotor.map(Dual64::from),
            &section.map(|x| Dual64::new(x, 1.0)),
            &op.map(Dual64::from),
        );
        let _ = dual;
    }
    eprintln!("random sweep: {ok} solved, {failed} errors");
    assert!(ok > 2000);
}
