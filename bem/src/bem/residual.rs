//! The BEM residual in the inflow angle φ of one section, and the outputs it implies.

use super::airfoil::Airfoil;
use super::types::{HighThrust, OperatingPoint, Outputs, Rotor, Section, TipLoss};
use super::BemScalar;
use std::f64::consts::PI;

/// `|Vx|`, `|Vy|`, `|k − 1|` and `|k' + 1|` at or below this count as zero (CCBlade's
/// `isapprox(·, atol=1e-6)`).
pub(crate) const ZERO_TOL: f64 = 1e-6;

/// The residual `R(φ)` of one section and the outputs at that φ.
///
/// With `σ' = B c/(2π r)`, `cn = cl cosφ − cd sinφ`, `ct = cl sinφ + cd cosφ`, the loss factor
/// `F`, `k = cn σ'/(4F sin²φ)` and `k' = ct σ'/(4F sinφ cosφ)`:
/// * general case (`|Vx|, |Vy| > 1e-6`): `k` changes sign when φ < 0; the axial induction is
///   `a = k/(1 − k)` in the momentum region `k ≥ −2/3` and Buhl's empirical relation with `F = 1`,
///   `a = (2k + 1/9 + sqrt(−2k − 1/3))/(−2k − 7/9)`, below it (the loss factor already sits in
///   `k`, so thrust still vanishes as `F → 0`), or Buhl's original relation with `F` inside, as
///   [`Rotor::high_thrust`] selects; `k'` changes sign when `Vx < 0`;
///   `a' = k'/(1 + k')`; and `R = sinφ/(1 + a) − (Vx/Vy) cosφ/(1 − a')`.
///   If `|k − 1| ≤ 1e-6` or `|k' + 1| ≤ 1e-6` (states equivalent to `Vx = 0` or `Vy = 0`) the
///   residual is 1 and the outputs are zero, as in CCBlade.
/// * hover (`|Vx| ≤ 1e-6`): `R = sign(φ) − k`, `u = sign(φ) k' (cn/ct) Vy`, `v = 0`.
/// * parked (`|Vy| ≤ 1e-6`): `R = sign(Vx) + k'`, `u = 0`, `v = k (ct/cn) |Vx|`.
///
/// Reynolds and Mach number use the uninduced speed `W0 = sqrt(Vx² + Vy²)`. The loads
/// `Np = cn ½ρW²c`, `Tp = ct ½ρW²c` use the induced velocities as solved; the reported `u, v`
/// are then scaled by the effective loss factor `G` that gives the same thrust when applied to
/// the velocities: `4aG(1 + aG) = 4a(1 + a)F` (general case), `G = sqrt(F)` (hover), `G = F`
/// (parked). At `a = 0` exactly, where that formula is 0/0, its limit `G = F` is used.
pub fn residual<T: BemScalar, A: Airfoil>(
    phi: T,
    rotor: &Rotor<T>,
    section: &Section<T, A>,
    op: &OperatingPoint<T>,
) -> (T, Outputs<T>) {
    let (r, chord) = (section.r, section.chord);
    let (vx, vy) = (op.vx, op.vy);
    let blades = rotor.blades as f64;

    let sigma_p = chord * blades / (r * (2.0 * PI));
    let sphi = phi.sin();
    let cphi = phi.cos();
    let alpha = section.theta + op.pitch - phi;

    // Reynolds and Mach number from the uninduced inflow.
    let w0 = (vx * vx + vy * vy).sqrt();
    let re = op.rho * w0 * chord / op.mu;
    let mach = w0 / op.asound;
    let (cl, cd) = if rotor.turbine {
        let (cl, cd) = section.airfoil.coefficients(-alpha, re, mach);
        (-cl, cd)
    } else {
        section.airfoil.coefficients(alpha, re, mach)
    };

    let cn = cl * cphi - cd * sphi;
    let ct = cl * sphi + cd * cphi;
    let f = loss_factor(rotor, r, phi);
    let mut k = cn * sigma_p / (f * 4.0 * sphi * sphi);
    let mut kp = ct * sigma_p / (f * 4.0 * sphi * cphi);

    let zero = T::zero();
    let (res, a, ap, u, v, g);
    if vx.re().abs() <= ZERO_TOL {
        let sign = phi.signum();
        res = sign - k;
        (a, ap) = (zero, zero);
        u = sign * kp * cn / ct * vy;
        v = zero;
        g = f.sqrt();
    } else if vy.re().abs() <= ZERO_TOL {
        res = vx.signum() + kp;
        (a, ap) = (zero, zero);
        u = zero;
        v = k * ct / cn * vx.abs();
        g = f;
    } else {
        if phi.re() < 0.0 {
            k = -k;
        }
        if (k.re() - 1.0).abs() <= ZERO_TOL {
            return (T::one(), Outputs::zero());
        }
        a = axial_induction(k, f, rotor.high_thrust);
        u = a * vx;
        if vx.re() < 0.0 {
            kp = -kp;
        }
        if (kp.re() + 1.0).abs() <= ZERO_TOL {
            return (T::one(), Outputs::zero());
        }
        ap = kp / (kp + 1.0);
        v = ap * vy;
        res = sphi / (a + 1.0) - vx / vy * cphi / (-ap + 1.0);
        g = if a.re() == 0.0 {
            f
        } else {
            ((a * (a + 1.0) * f * 4.0 + 1.0).sqrt() - 1.0) / (a * 2.0)
        };
    }

    let w = ((vx + u) * (vx + u) + (vy - v) * (vy - v)).sqrt();
    let dynamic_pressure_chord = op.rho * 0.5 * w * w * chord;
    let outputs = Outputs {
        np: cn * dynamic_pressure_chord,
        tp: ct * dynamic_pressure_chord,
        a,
        ap,
        u: u * g,
        v: v * g,
        phi,
        alpha,
        w,
        cl,
        cd,
        cn,
        ct,
        f,
        g,
    };
    if rotor.turbine {
        (res, outputs.to_turbine_signs())
    } else {
        (res, outputs)
    }
}

/// Axial induction from `k` (and the loss factor `f`): momentum theory for `k ≥ −2/3`
/// (`a ≥ −0.4` in propeller sign), Buhl's empirical high-thrust relation below; the two join
/// continuously (with equal slope for [`HighThrust::BuhlScaledByF`]).
fn axial_induction<T: BemScalar>(k: T, f: T, model: HighThrust) -> T {
    if k.re() >= -2.0 / 3.0 {
        return k / (-k + 1.0);
    }
    match model {
        HighThrust::BuhlScaledByF => {
            let g1 = k * 2.0 + 1.0 / 9.0;
            let g2 = -k * 2.0 - 1.0 / 3.0;
            let g3 = -k * 2.0 - 7.0 / 9.0;
            (g1 + g2.sqrt()) / g3
        }
        HighThrust::BuhlOriginal => {
            // Written for the turbine-sign k_t = −k, a_t = −a.
            let kt = -k;
            let g1 = f * kt * 2.0 - (-f + 10.0 / 9.0);
            let g2 = f * kt * 2.0 - f * (-f + 4.0 / 3.0);
            let g3 = f * kt * 2.0 - (-f * 2.0 + 25.0 / 9.0);
            let at = if g3.re().abs() <= ZERO_TOL {
                // The quadratic degenerates to a linear equation.
                -(g2.sqrt() * 2.0).recip() + 1.0
            } else {
                (g1 - g2.sqrt()) / g3
            };
            -at
        }
    }
}

/// Prandtl's loss factor `F = (2/π) acos(exp(−f))` at the tip,
/// `f_tip = (B/2)(Rtip/r − 1)/|sinφ|`, times the same at the hub with `f_hub = (B/2)(r/Rhub − 1)/|sinφ|`,
/// as [`Rotor::tip_loss`] selects.
fn loss_factor<T: BemScalar>(rotor: &Rotor<T>, r: T, phi: T) -> T {
    let half_b = rotor.blades as f64 / 2.0;
    let prandtl = |x: T| (-x).exp().acos() * (2.0 / PI);
    let asphi = phi.sin().abs();
    let tip = || prandtl((rotor.r_tip / r - 1.0) * half_b / asphi);
    let hub = || prandtl((r / rotor.r_hub - 1.0) * half_b / asphi);
    match rotor.tip_loss {
        TipLoss::None => T::one(),
        TipLoss::PrandtlTip => tip(),
        TipLoss::PrandtlTipHub => tip() * hub(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empirical_region_joins_momentum_region() {
        let k0 = -2.0f64 / 3.0;
        for (model, f) in [
            (HighThrust::BuhlScaledByF, 0.7),
            (HighThrust::BuhlOriginal, 1.0),
            (HighThrust::BuhlOriginal, 0.6),
        ] {
            let a = |k: f64| axial_induction(k, f, model);
            assert!((a(k0 - 1e-9) - a(k0 + 1e-9)).abs() < 1e-8, "{model:?} {f}");
        }
        let a = |k: f64| axial_induction(k, 0.7, HighThrust::BuhlScaledByF);
        let slope = |k: f64| (a(k + 1e-7) - a(k - 1e-7)) / 2e-7;
        assert!((slope(k0 - 1e-5) - slope(k0 + 1e-5)).abs() < 1e-4);
    }

    #[test]
    fn high_thrust_models_differ_only_below_full_loss_factor() {
        // METHOD.md's check against WISDEM: turbine-sign k = 3.34, F = 0.857 (k is quoted to
        // three digits, hence the loose tolerance; the gap between the models is 0.0071).
        let scaled = -axial_induction(-3.34f64, 0.857, HighThrust::BuhlScaledByF);
        let original = -axial_induction(-3.34f64, 0.857, HighThrust::BuhlOriginal);
        assert!((scaled - 0.68625).abs() < 3e-4, "{scaled}");
        assert!((original - 0.67914).abs() < 3e-4, "{original}");
        assert!(((scaled - original) - (0.68625 - 0.67914)).abs() < 2e-5);
        let same = |m| axial_induction(-1.5f64, 1.0, m);
        assert!((same(HighThrust::BuhlScaledByF) - same(HighThrust::BuhlOriginal)).abs() < 1e-14);
    }
}
