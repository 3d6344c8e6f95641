//! Solving a section: bracket the root of the residual in φ, polish it with Brent's method in
//! `f64`, and lift it into the caller's scalar type by the implicit function theorem.

use super::airfoil::Airfoil;
use super::brent::{brent, BrentOptions};
use super::residual::{residual, ZERO_TOL};
use super::types::{OperatingPoint, Outputs, Rotor, Section, TipLoss};
use super::BemScalar;
use num_dual::Dual;
use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt;

/// Samples per quadrant in the bracket scan (both ends included).
const SCAN_POINTS: usize = 10;
/// Distance of the quadrant ends from φ = 0 and φ = ±π.
const QUADRANT_EPS: f64 = 1e-6;

/// Why a section could not be solved.
#[derive(Clone, Debug, PartialEq)]
pub enum SectionFailure {
    /// An input is not finite or not admissible (the reason says which).
    InvalidInput(String),
    /// The residual changes sign in none of the searched φ quadrants. CCBlade.jl warns
    /// ("Invalid data (likely) for this section. Zero loading assumed.") and returns zero outputs.
    NoBracket {
        /// The section's operating point (values).
        op: OperatingPoint<f64>,
        /// The section radius \[m\].
        r: f64,
        /// Twist plus pitch \[rad\], which sets the quadrant order in hover and parked states.
        theta: f64,
    },
    /// Brent's method returned a non-finite φ (the residual is NaN inside the bracket).
    NonFiniteRoot,
    /// `∂R/∂φ` is zero or not finite at the root, so the implicit-function derivative does
    /// not exist.
    SingularRoot {
        /// The root \[rad\].
        phi: f64,
        /// `∂R/∂φ` there.
        slope: f64,
    },
}

impl fmt::Display for SectionFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidInput(why) => write!(f, "invalid input: {why}"),
            Self::NoBracket { op, r, theta } => write!(
                f,
                "no sign change of the residual in any phi quadrant at r = {r}, theta + pitch = \
                 {theta} (Vx = {}, Vy = {}, rho = {}, pitch = {}, mu = {}, asound = {})",
                op.vx, op.vy, op.rho, op.pitch, op.mu, op.asound
            ),
            Self::NonFiniteRoot => write!(f, "the root search returned a non-finite phi"),
            Self::SingularRoot { phi, slope } => {
                write!(f, "dR/dphi = {slope} at the root phi = {phi}")
            }
        }
    }
}

/// A section failure with the index of the section.
#[derive(Clone, Debug, PartialEq)]
pub struct BemError {
    /// Index of the section in the slice passed in.
    pub section: usize,
    /// What went wrong.
    pub failure: SectionFailure,
}

impl fmt::Display for BemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "BEM section {}: {}", self.section, self.failure)
    }
}

impl std::error::Error for BemError {}

/// One of the four φ intervals searched for a bracket.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Quadrant {
    /// `[ε, π/2]`
    Q1,
    /// `[−π/2, −ε]`
    Q2,
    /// `[π/2, π − ε]`
    Q3,
    /// `[−π + ε, −π/2]`
    Q4,
}

impl Quadrant {
    fn bounds(self) -> (f64, f64) {
        match self {
            Self::Q1 => (QUADRANT_EPS, FRAC_PI_2),
            Self::Q2 => (-FRAC_PI_2, -QUADRANT_EPS),
            Self::Q3 => (FRAC_PI_2, PI - QUADRANT_EPS),
            Self::Q4 => (-PI + QUADRANT_EPS, -FRAC_PI_2),
        }
    }
}

/// Solves one section: zero outputs at the hub and tip (`|r − Rhub|` or `|r − Rtip| ≤ 1e-6`)
/// and without inflow (`|Vx|, |Vy| ≤ 1e-6`); otherwise the first bracket of the residual in the
/// quadrant order of CCBlade below (ten equally spaced samples per quadrant, both ends included;
/// the first strict sign change between neighbours wins; q1 and q3 are scanned upwards, q2 and
/// q4 downwards, so q1 and q2 start next to φ = 0; when parked, q1 is scanned down from 90°),
/// Brent's method in `f64`, and the lift into `S` described in the
/// [module documentation](super). The bracket search and branch choices use the values only,
/// so every scalar type takes the same root.
///
/// Quadrants: q1 = `[ε, π/2]`, q2 = `[−π/2, −ε]`, q3 = `[π/2, π − ε]`, q4 = `[−π + ε, −π/2]`
/// with ε = 1e-6.
///
/// | state | order |
/// |---|---|
/// | `Vx > 0, Vy > 0` | q1, q2, q3, q4 |
/// | `Vx < 0, Vy > 0` | q2, q1, q4, q3 |
/// | `Vx > 0, Vy < 0` | q3, q4, q1, q2 |
/// | `Vx < 0, Vy < 0` | q4, q3, q2, q1 |
/// | hover, `Vy > 0`, `θ > 0` / `θ < 0` | q1, q2 / q2, q1 |
/// | hover, `Vy < 0`, `θ > 0` / otherwise (also `θ = 0`) | q3, q4 / q4, q3 |
/// | parked, `\|θ\| < π/2`, `Vx > 0` / `Vx < 0` | q1, q3 / q2, q4 |
/// | parked, `\|θ\| > π/2`, `Vx > 0` / otherwise | q3, q1 / q4, q2 |
///
/// `θ` is twist plus pitch.
pub fn solve<S: BemScalar, A: Airfoil>(
    rotor: &Rotor<S>,
    section: &Section<S, A>,
    op: &OperatingPoint<S>,
) -> Result<Outputs<S>, SectionFailure> {
    let root = inflow_root(
        &rotor.map(|x| x.re()),
        &section.map(|x| x.re()),
        &op.map(|x| x.re()),
    )?;
    solve_at_root(rotor, section, op, root)
}

/// The converged inflow angle φ* of a section, in `f64` (bracketed as [`solve`] documents, then
/// Brent); `None` where the section carries no load (at the hub or tip, or with no inflow).
pub fn inflow_root<A: Airfoil>(
    rotor_re: &Rotor<f64>,
    section_re: &Section<f64, &A>,
    op_re: &OperatingPoint<f64>,
) -> Result<Option<f64>, SectionFailure> {
    validate(rotor_re, section_re, op_re)?;
    let r = section_re.r;
    if (r - rotor_re.r_hub).abs() <= ZERO_TOL || (r - rotor_re.r_tip).abs() <= ZERO_TOL {
        return Ok(None);
    }
    let vx_zero = op_re.vx.abs() <= ZERO_TOL;
    let vy_zero = op_re.vy.abs() <= ZERO_TOL;
    if vx_zero && vy_zero {
        return Ok(None);
    }

    let theta = section_re.theta + op_re.pitch;
    let f = |phi: f64| residual(phi, rotor_re, section_re, op_re).0;
    let (order, from_90) = quadrant_order(op_re.vx, op_re.vy, theta);
    let bracket = order.iter().find_map(|&q| {
        // Scan away from φ = 0 (or, when parked, from 90° down in the first quadrant).
        let backward = if from_90 {
            q == Quadrant::Q1
        } else {
            matches!(q, Quadrant::Q2 | Quadrant::Q4)
        };
        first_bracket(f, q.bounds(), backward)
    });
    let Some((lower, upper)) = bracket else {
        return Err(SectionFailure::NoBracket {
            op: *op_re,
            r,
            theta,
        });
    };
    brent(f, lower, upper, &BrentOptions::default())
        .filter(|phi| phi.is_finite())
        .map(Some)
        .ok_or(SectionFailure::NonFiniteRoot)
}

/// The section's outputs at a root [`inflow_root`] found (its `f64` value at the same point),
/// with the derivatives carried through it by the implicit function theorem: the expensive
/// bracketing and Brent iterations run once, and each derivative pass only lifts the root.
pub fn solve_at_root<S: BemScalar, A: Airfoil>(
    rotor: &Rotor<S>,
    section: &Section<S, A>,
    op: &OperatingPoint<S>,
    root: Option<f64>,
) -> Result<Outputs<S>, SectionFailure> {
    let Some(phi_star) = root else {
        return Ok(Outputs::zero());
    };
    let phi = lift_root(phi_star, rotor, section, op)?;
    Ok(residual(phi, rotor, section, op).1)
}

/// The quadrants to search, in order, and whether the scan starts from 90° (parked state);
/// the table is in [`solve`]'s documentation.
fn quadrant_order(vx: f64, vy: f64, theta: f64) -> (Vec<Quadrant>, bool) {
    use Quadrant::*;
    if vx.abs() <= ZERO_TOL {
        let order = if vy > 0.0 && theta > 0.0 {
            vec![Q1, Q2]
        } else if vy > 0.0 && theta < 0.0 {
            vec![Q2, Q1]
        } else if vy < 0.0 && theta > 0.0 {
            vec![Q3, Q4]
        } else {
            vec![Q4, Q3]
        };
        (order, false)
    } else if vy.abs() <= ZERO_TOL {
        let order = if vx > 0.0 && theta.abs() < FRAC_PI_2 {
            vec![Q1, Q3]
        } else if vx < 0.0 && theta.abs() < FRAC_PI_2 {
            vec![Q2, Q4]
        } else if vx > 0.0 && theta.abs() > FRAC_PI_2 {
            vec![Q3, Q1]
        } else {
            vec![Q4, Q2]
        };
        (order, true)
    } else {
        let order = match (vx > 0.0, vy > 0.0) {
            (true, true) => vec![Q1, Q2, Q3, Q4],
            (false, true) => vec![Q2, Q1, Q4, Q3],
            (true, false) => vec![Q3, Q4, Q1, Q2],
            (false, false) => vec![Q4, Q3, Q2, Q1],
        };
        (order, false)
    }
}

/// The first pair of neighbouring samples (of [`SCAN_POINTS`] equally spaced ones) with a strict
/// sign change, as `(lower, upper)`; the scan runs from the upper end when `backward`.
fn first_bracket(
    f: impl Fn(f64) -> f64,
    (lo, hi): (f64, f64),
    backward: bool,
) -> Option<(f64, f64)> {
    let last = (SCAN_POINTS - 1) as f64;
    let sample = |i: usize| {
        let i = if backward { SCAN_POINTS - 1 - i } else { i } as f64;
        (lo * (last - i) + hi * i) / last
    };
    let mut x_prev = sample(0);
    let mut f_prev = f(x_prev);
    for i in 1..SCAN_POINTS {
        let x = sample(i);
        let fx = f(x);
        if f_prev * fx < 0.0 {
            return Some(if backward { (x, x_prev) } else { (x_prev, x) });
        }
        (x_prev, f_prev) = (x, fx);
    }
    None
}

/// Lifts the `f64` root φ* into `S` by Newton steps on `R(φ, x) − R(φ*, x*)` evaluated in the
/// nested dual type `Dual<S>` (whose inner part carries `∂/∂x`, outer part `∂/∂φ`). The value
/// stays φ*; after one step the derivative part is `−(∂R/∂x)/(∂R/∂φ)`; second-order types take a
/// second step. For `f64` this is the identity.
fn lift_root<S: BemScalar, A: Airfoil>(
    phi_star: f64,
    rotor: &Rotor<S>,
    section: &Section<S, A>,
    op: &OperatingPoint<S>,
) -> Result<S, SectionFailure> {
    let mut phi = S::from(phi_star);
    if S::NDERIV == 0 {
        return Ok(phi);
    }
    let rotor_d = rotor.map(Dual::from_re);
    let section_d = section.map(Dual::from_re);
    let op_d = op.map(Dual::from_re);
    let steps = if S::NDERIV >= 2 { 2 } else { 1 };
    let mut value_at_root = None;
    for _ in 0..steps {
        let r = residual(Dual::new(phi, S::one()), &rotor_d, &section_d, &op_d).0;
        let c = *value_at_root.get_or_insert(r.re.re());
        let slope = r.eps;
        if slope.re() == 0.0 || !slope.re().is_finite() {
            return Err(SectionFailure::SingularRoot {
                phi: phi_star,
                slope: slope.re(),
            });
        }
        phi -= (r.re - c) / slope;
    }
    Ok(phi)
}

/// Checks that every input is finite and that the loss model can be evaluated at `r`.
fn validate<A>(
    rotor: &Rotor<f64>,
    section: &Section<f64, A>,
    op: &OperatingPoint<f64>,
) -> Result<(), SectionFailure> {
    let values = [
        ("Rhub", rotor.r_hub),
        ("Rtip", rotor.r_tip),
        ("precone", rotor.precone),
        ("r", section.r),
        ("chord", section.chord),
        ("theta", section.theta),
        ("Vx", op.vx),
        ("Vy", op.vy),
        ("rho", op.rho),
        ("pitch", op.pitch),
        ("mu", op.mu),
        ("asound", op.asound),
    ];
    if let Some((name, v)) = values.iter().find(|(_, v)| !v.is_finite()) {
        return Err(SectionFailure::InvalidInput(format!("{name} = {v}")));
    }
    let invalid = |why: String| Err(SectionFailure::InvalidInput(why));
    let (r, hub, tip) = (section.r, rotor.r_hub, rotor.r_tip);
    if rotor.blades == 0 {
        return invalid("a rotor needs at least one blade".into());
    }
    if r <= 0.0 {
        return invalid(format!("r = {r} must be positive"));
    }
    let uses_tip = rotor.tip_loss != TipLoss::None;
    let uses_hub = rotor.tip_loss == TipLoss::PrandtlTipHub;
    if uses_tip && r > tip + ZERO_TOL {
        return invalid(format!("r = {r} lies beyond Rtip = {tip}"));
    }
    if uses_hub && (hub <= 0.0 || r < hub - ZERO_TOL) {
        return invalid(format!("r = {r} lies inside Rhub = {hub} (or Rhub <= 0)"));
    }
    Ok(())
}

/// Solves every section (`ops[i]` belongs to `sections[i]`); the first failure is an error.
pub fn solve_rotor<S: BemScalar, A: Airfoil>(
    rotor: &Rotor<S>,
    sections: &[Section<S, A>],
    ops: &[OperatingPoint<S>],
) -> Result<Vec<Outputs<S>>, BemError> {
    check_lengths(sections.len(), ops.len())?;
    sections
        .iter()
        .zip(ops)
        .enumerate()
        .map(|(i, (s, op))| {
            solve(rotor, s, op).map_err(|failure| BemError {
                section: i,
                failure,
            })
        })
        .collect()
}

/// Solves every section as CCBlade.jl does: a section that fails gets zero outputs (zero
/// loads). The failures are returned alongside, one per zeroed section, as the warnings.
pub fn solve_rotor_zero_on_failure<S: BemScalar, A: Airfoil>(
    rotor: &Rotor<S>,
    sections: &[Section<S, A>],
    ops: &[OperatingPoint<S>],
) -> (Vec<Outputs<S>>, Vec<BemError>) {
    let mut errors = Vec::new();
    let outputs = sections
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let result = match ops.get(i) {
                Some(op) => solve(rotor, s, op),
                None => Err(SectionFailure::InvalidInput(format!(
                    "no operating point for section {i}"
                ))),
            };
            result.unwrap_or_else(|failure| {
                errors.push(BemError {
                    section: i,
                    failure,
                });
                Outputs::zero()
            })
        })
        .collect();
    (outputs, errors)
}

fn check_lengths(sections: usize, ops: usize) -> Result<(), BemError> {
    if sections == ops {
        return Ok(());
    }
    Err(BemError {
        section: sections.min(ops),
        failure: SectionFailure::InvalidInput(format!(
            "{sections} sections but {ops} operating points"
        )),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scan_directions() {
        // Root at 0.3: a forward scan of q1 brackets it.
        let b = first_bracket(|x| x - 0.3, Quadrant::Q1.bounds(), false).unwrap();
        assert!(b.0 < 0.3 && 0.3 < b.1);
        // Two roots in q2: the backward scan (from −ε) finds the one next to zero.
        let g = |x: f64| (x + 0.2) * (x + 1.2);
        let b = first_bracket(g, Quadrant::Q2.bounds(), true).unwrap();
        assert!(b.0 < -0.2 && -0.2 < b.1 && b.0 > -1.2);
        assert!(first_bracket(|_| 1.0, Quadrant::Q3.bounds(), false).is_none());
    }

    #[test]
    fn orders() {
        use Quadrant::*;
        assert_eq!(quadrant_order(1.0, 1.0, 0.1).0, vec![Q1, Q2, Q3, Q4]);
        assert_eq!(quadrant_order(0.0, 1.0, 0.0), (vec![Q4, Q3], false));
        assert_eq!(quadrant_order(1.0, 0.0, 0.1), (vec![Q1, Q3], true));
        assert_eq!(quadrant_order(-1.0, -1.0, 0.1).0, vec![Q4, Q3, Q2, Q1]);
    }
}
