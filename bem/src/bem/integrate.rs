//! Rotor thrust and torque from the section loads, and their nondimensional coefficients.

use super::solve::{BemError, SectionFailure};
use super::types::{Outputs, Rotor, Section};
use super::BemScalar;
use std::f64::consts::PI;

/// How the section loads are integrated along the blade.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Quadrature {
    /// Trapezoidal rule over the stations with zero loads added at `Rhub` and `Rtip`
    /// (CCBlade's `thrusttorque`); a station at `Rtip` itself is harmless.
    #[default]
    TrapezoidHubTip,
    /// Rectangle sum `B Σ Np_i Δr` with `Δr = r_1 − r_0`, no hub or tip points (the
    /// uniform-station sum of CCBlade's aerodynamics4students tests).
    UniformRectangle,
}

/// Thrust `T = B ∫ Np cos(precone) dr` \[N\] and torque `Q = B ∫ Tp r cos(precone) dr` \[N·m\].
///
/// `outputs[i]` belongs to `sections[i]`; different lengths (or fewer than two stations for
/// [`Quadrature::UniformRectangle`]) are an error.
pub fn thrust_torque<S: BemScalar, A>(
    rotor: &Rotor<S>,
    sections: &[Section<S, A>],
    outputs: &[Outputs<S>],
    quadrature: Quadrature,
) -> Result<(S, S), BemError> {
    let invalid = |section: usize, why: String| BemError {
        section,
        failure: SectionFailure::InvalidInput(why),
    };
    if sections.len() != outputs.len() {
        let why = format!("{} sections but {} outputs", sections.len(), outputs.len());
        return Err(invalid(sections.len().min(outputs.len()), why));
    }
    let r: Vec<S> = sections.iter().map(|s| s.r).collect();
    let np: Vec<S> = outputs.iter().map(|o| o.np).collect();
    let tp: Vec<S> = outputs.iter().map(|o| o.tp).collect();
    integrate_loads(rotor, &r, &np, &tp, quadrature)
}

/// As [`thrust_torque`], from the station radii `r` and the loads per unit length `np`, `tp` as
/// arrays (one entry per station, hub to tip).
pub fn integrate_loads<S: BemScalar>(
    rotor: &Rotor<S>,
    r: &[S],
    np: &[S],
    tp: &[S],
    quadrature: Quadrature,
) -> Result<(S, S), BemError> {
    let invalid = |section: usize, why: String| BemError {
        section,
        failure: SectionFailure::InvalidInput(why),
    };
    if r.len() != np.len() || r.len() != tp.len() {
        let why = format!(
            "{} stations but {} and {} loads",
            r.len(),
            np.len(),
            tp.len()
        );
        return Err(invalid(r.len().min(np.len()).min(tp.len()), why));
    }
    let blades = rotor.blades as f64;
    let cos_precone = rotor.precone.cos();
    let (thrust, torque) = match quadrature {
        Quadrature::TrapezoidHubTip => {
            let zero = S::zero();
            let stations = std::iter::once((rotor.r_hub, zero, zero))
                .chain((0..r.len()).map(|k| (r[k], np[k], tp[k])))
                .chain(std::iter::once((rotor.r_tip, zero, zero)))
                .map(|(r, np, tp)| (r, np * cos_precone, tp * r * cos_precone))
                .collect::<Vec<_>>();
            let (mut t, mut q) = (zero, zero);
            for pair in stations.windows(2) {
                let ((r0, t0, q0), (r1, t1, q1)) = (pair[0], pair[1]);
                t += (r1 - r0) * 0.5 * (t0 + t1);
                q += (r1 - r0) * 0.5 * (q0 + q1);
            }
            (t, q)
        }
        Quadrature::UniformRectangle => {
            if r.len() < 2 {
                return Err(invalid(0, "a rectangle sum needs two stations".into()));
            }
            let dr = r[1] - r[0];
            let mut t = S::zero();
            let mut q = S::zero();
            for k in 0..r.len() {
                t += np[k] * dr;
                q += r[k] * tp[k] * dr;
            }
            (t * cos_precone, q * cos_precone)
        }
    };
    Ok((thrust * blades, torque * blades))
}

/// Propeller coefficients, with `n = Ω/2π` \[rev/s\] and `D = 2 Rtip cos(precone)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PropellerCoefficients<S> {
    /// Shaft power `P = QΩ` \[W\].
    pub power: S,
    /// Thrust coefficient `CT = T/(ρ n² D⁴)`.
    pub ct: S,
    /// Torque coefficient `CQ = Q/(ρ n² D⁵)`.
    pub cq: S,
    /// Power coefficient `CP = P/(ρ n³ D⁵) = 2π CQ`.
    pub cp: S,
    /// Advance ratio `J = V/(nD)`.
    pub j: S,
    /// Propulsive efficiency `η = TV/P`; 0 when `T < 0` (drag, not thrust).
    pub eta: S,
}

/// Propeller coefficients from thrust, torque, flight speed `v`, rotation rate and density.
pub fn propeller_coefficients<S: BemScalar>(
    thrust: S,
    torque: S,
    v: S,
    omega: S,
    rho: S,
    rotor: &Rotor<S>,
) -> PropellerCoefficients<S> {
    let n = omega / (2.0 * PI);
    let d = rotor.r_tip * rotor.precone.cos() * 2.0;
    let power = torque * omega;
    let cq = torque / (rho * n * n * d.powi(5));
    let eta = if thrust.re() < 0.0 {
        S::zero()
    } else {
        thrust * v / power
    };
    PropellerCoefficients {
        power,
        ct: thrust / (rho * n * n * d.powi(4)),
        cq,
        cp: cq * (2.0 * PI),
        j: v / (n * d),
        eta,
    }
}

/// Wind-turbine coefficients, with `q = ½ρV²`, `Rp = Rtip cos(precone)` and `A = πRp²`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TurbineCoefficients<S> {
    /// Shaft power `P = QΩ` \[W\].
    pub power: S,
    /// Power coefficient `CP = P/(qAV)`.
    pub cp: S,
    /// Thrust coefficient `CT = T/(qA)`.
    pub ct: S,
    /// Torque coefficient `CQ = Q/(q Rp A)`.
    pub cq: S,
}

/// Wind-turbine coefficients from thrust, torque, hub wind speed `v`, rotation rate and density.
pub fn turbine_coefficients<S: BemScalar>(
    thrust: S,
    torque: S,
    v: S,
    omega: S,
    rho: S,
    rotor: &Rotor<S>,
) -> TurbineCoefficients<S> {
    let rp = rotor.r_tip * rotor.precone.cos();
    let q = rho * v * v * 0.5;
    let area = rp * rp * PI;
    let power = torque * omega;
    TurbineCoefficients {
        power,
        cp: power / (q * area * v),
        ct: thrust / (q * area),
        cq: torque / (q * rp * area),
    }
}

/// Helicopter (hover) coefficients, with `Rp = Rtip cos(precone)` and `A = πRp²`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HelicopterCoefficients<S> {
    /// Shaft power `P = QΩ` \[W\].
    pub power: S,
    /// Thrust coefficient `CT = T/(ρA(ΩRp)²)`.
    pub ct: S,
    /// Power (and torque) coefficient `CP = CQ = P/(ρA(ΩRp)³)`.
    pub cp: S,
    /// Figure of merit `FM = CT^{3/2}/(√2 CP)`; 0 when `CT < 0`.
    pub fm: S,
}

/// Helicopter coefficients from thrust, torque, rotation rate and density.
pub fn helicopter_coefficients<S: BemScalar>(
    thrust: S,
    torque: S,
    omega: S,
    rho: S,
    rotor: &Rotor<S>,
) -> HelicopterCoefficients<S> {
    let rp = rotor.r_tip * rotor.precone.cos();
    let area = rp * rp * PI;
    let tip_speed = omega * rp;
    let power = torque * omega;
    let ct = thrust / (rho * area * tip_speed * tip_speed);
    let cp = power / (rho * area * tip_speed.powi(3));
    let fm = if ct.re() < 0.0 {
        S::zero()
    } else {
        ct.powf(1.5) / (cp * 2f64.sqrt())
    };
    HelicopterCoefficients { power, ct, cp, fm }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_adds_zero_loads_at_hub_and_tip() {
        let rotor = Rotor::propeller(0.0, 2.0, 2);
        let mut o = Outputs::<f64>::zero();
        o.np = 3.0;
        o.tp = 1.0;
        let s = [Section::new(1.0, 0.1, 0.0, ())];
        let (t, q) = thrust_torque(&rotor, &s, &[o], Quadrature::TrapezoidHubTip).unwrap();
        // Triangle of height 3 over [0, 2], times two blades; torque load r·Tp peaks at 1.
        assert!((t - 6.0).abs() < 1e-14 && (q - 2.0).abs() < 1e-14);
        assert!(thrust_torque(&rotor, &s, &[], Quadrature::TrapezoidHubTip).is_err());
        assert!(thrust_torque(&rotor, &s, &[o], Quadrature::UniformRectangle).is_err());
    }

    #[test]
    fn coefficient_identities() {
        let rotor = Rotor::propeller(0.01f64, 0.1, 2);
        let c = propeller_coefficients(2.0f64, 0.05, 10.0, 500.0, 1.2, &rotor);
        assert!((c.eta - c.ct * c.j / c.cp).abs() < 1e-12);
        assert_eq!(
            propeller_coefficients(-1.0, 0.05, 10.0, 500.0, 1.2, &rotor).eta,
            0.0
        );
        let h = helicopter_coefficients(-1.0, 0.05, 500.0, 1.2, &rotor);
        assert_eq!(h.fm, 0.0);
        let w = turbine_coefficients(1.0, 1.0, 10.0, 1.0, 1.2, &rotor);
        assert!((w.cp * 10.0 - w.cq * 0.1).abs() < 1e-12);
    }
}
