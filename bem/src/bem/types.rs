//! The rotor, blade section, operating point and per-section outputs.

use super::BemScalar;

/// Which Prandtl loss factor multiplies the momentum balance.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TipLoss {
    /// No loss: `F = 1`.
    None,
    /// Prandtl tip loss only: `F = F_tip`.
    PrandtlTip,
    /// Prandtl tip and hub loss: `F = F_tip · F_hub` (CCBlade's default).
    #[default]
    PrandtlTipHub,
}

/// The axial induction in the empirical high-thrust region (`k < −2/3`, i.e. turbine-state
/// axial induction above 0.4), where momentum theory no longer holds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum HighThrust {
    /// Buhl's empirical `CT(a)` evaluated with `F = 1` and scaled by `F` (which already sits in
    /// `k`), so thrust vanishes as `F → 0` at the tip: CCBlade.jl since v0.2.3 (the default).
    #[default]
    BuhlScaledByF,
    /// Buhl's relation with `F` inside, `CT = 8/9 + (4F − 40/9) a + (50/9 − 4F) a²` (turbine
    /// sign): Ning 2014, WISDEM's CCBlade and CCBlade.jl before v0.2.3.
    BuhlOriginal,
}

/// The rotor as a whole.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotor<S> {
    /// Hub radius `Rhub`, measured along the blade \[m\].
    pub r_hub: S,
    /// Tip radius `Rtip`, measured along the blade \[m\]; the rotor radius used for the
    /// coefficients is `Rtip·cos(precone)`.
    pub r_tip: S,
    /// Number of blades `B`.
    pub blades: usize,
    /// Precone angle \[rad\]; it enters the inflow ([`SimpleInflow`](super::SimpleInflow),
    /// [`WindTurbineInflow`](super::WindTurbineInflow)) and the integration of thrust and torque.
    pub precone: S,
    /// `true` for a wind turbine: the polar is evaluated at `−α` with `cl` negated and the signed
    /// outputs are negated (see [`Outputs`]); `false` for a propeller.
    pub turbine: bool,
    /// Tip/hub loss model.
    pub tip_loss: TipLoss,
    /// Induction model of the high-thrust region.
    pub high_thrust: HighThrust,
}

impl<S: BemScalar> Rotor<S> {
    /// A propeller (no precone, Prandtl tip and hub loss, CCBlade.jl's high-thrust model).
    pub fn propeller(r_hub: S, r_tip: S, blades: usize) -> Self {
        Self {
            r_hub,
            r_tip,
            blades,
            precone: S::zero(),
            turbine: false,
            tip_loss: TipLoss::PrandtlTipHub,
            high_thrust: HighThrust::BuhlScaledByF,
        }
    }

    /// A wind turbine with the given precone (Prandtl tip and hub loss, CCBlade.jl's high-thrust
    /// model).
    pub fn wind_turbine(r_hub: S, r_tip: S, blades: usize, precone: S) -> Self {
        Self {
            r_hub,
            r_tip,
            blades,
            precone,
            turbine: true,
            tip_loss: TipLoss::PrandtlTipHub,
            high_thrust: HighThrust::BuhlScaledByF,
        }
    }

    /// The same rotor with every scalar mapped by `f` (e.g. to its `f64` value).
    pub fn map<T>(&self, f: impl Fn(S) -> T) -> Rotor<T> {
        Rotor {
            r_hub: f(self.r_hub),
            r_tip: f(self.r_tip),
            blades: self.blades,
            precone: f(self.precone),
            turbine: self.turbine,
            tip_loss: self.tip_loss,
            high_thrust: self.high_thrust,
        }
    }
}

/// One blade section (a blade element).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section<S, A> {
    /// Radial position `r`, measured along the blade \[m\].
    pub r: S,
    /// Chord `c` \[m\].
    pub chord: S,
    /// Twist `θ` \[rad\], from the rotor plane; positive twist increases the angle of attack.
    pub theta: S,
    /// The section's airfoil polar.
    pub airfoil: A,
}

impl<S: BemScalar, A> Section<S, A> {
    /// A section.
    pub fn new(r: S, chord: S, theta: S, airfoil: A) -> Self {
        Self {
            r,
            chord,
            theta,
            airfoil,
        }
    }

    /// The same section with every scalar mapped by `f`, borrowing the airfoil.
    pub fn map<T>(&self, f: impl Fn(S) -> T) -> Section<T, &A> {
        Section {
            r: f(self.r),
            chord: f(self.chord),
            theta: f(self.theta),
            airfoil: &self.airfoil,
        }
    }
}

/// The inflow seen by one section, before induction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OperatingPoint<S> {
    /// Axial inflow velocity `Vx` \[m/s\] (for a propeller `V∞ cos(precone)`).
    pub vx: S,
    /// Tangential inflow velocity `Vy` \[m/s\] (for a propeller `Ω r cos(precone)`).
    pub vy: S,
    /// Air density `ρ` \[kg/m³\].
    pub rho: S,
    /// Blade pitch \[rad\], added to the twist.
    pub pitch: S,
    /// Dynamic viscosity `μ` \[Pa·s\], for the Reynolds number `ρ W0 c / μ`.
    pub mu: S,
    /// Speed of sound \[m/s\], for the Mach number `W0 / a`.
    pub asound: S,
}

impl<S: BemScalar> OperatingPoint<S> {
    /// The same operating point with every scalar mapped by `f`.
    pub fn map<T>(&self, f: impl Fn(S) -> T) -> OperatingPoint<T> {
        OperatingPoint {
            vx: f(self.vx),
            vy: f(self.vy),
            rho: f(self.rho),
            pitch: f(self.pitch),
            mu: f(self.mu),
            asound: f(self.asound),
        }
    }
}

/// The solution at one section.
///
/// For a wind turbine ([`Rotor::turbine`]) `np, tp, a, ap, u, v, alpha, cl, cn, ct` are
/// reported with their signs flipped (so that a power-producing turbine has positive loads and
/// induction), while `phi, w, cd, f, g` are not.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs<S> {
    /// Normal (thrust-direction) force per unit length `Np` \[N/m\].
    pub np: S,
    /// Tangential (torque-direction) force per unit length `Tp` \[N/m\].
    pub tp: S,
    /// Axial induction factor `a`.
    pub a: S,
    /// Tangential induction factor `a'`.
    pub ap: S,
    /// Axial induced velocity `u`, scaled by the effective loss factor `G` \[m/s\].
    pub u: S,
    /// Tangential induced velocity `v`, scaled by `G` \[m/s\].
    pub v: S,
    /// Inflow angle `φ` \[rad\], from the rotor plane.
    pub phi: S,
    /// Angle of attack `α` \[rad\].
    pub alpha: S,
    /// Inflow speed `W` relative to the section \[m/s\].
    pub w: S,
    /// Lift coefficient `cl`.
    pub cl: S,
    /// Drag coefficient `cd`.
    pub cd: S,
    /// Normal force coefficient `cn = cl cosφ − cd sinφ`.
    pub cn: S,
    /// Tangential force coefficient `ct = cl sinφ + cd cosφ`.
    pub ct: S,
    /// Prandtl loss factor `F`.
    pub f: S,
    /// Effective loss factor `G` on the induced velocities (same thrust as `F` on the loads).
    pub g: S,
}

impl<S: BemScalar> Outputs<S> {
    /// All-zero outputs: what CCBlade returns at the hub and tip, and for unsolvable sections.
    pub fn zero() -> Self {
        let z = S::zero();
        Self {
            np: z,
            tp: z,
            a: z,
            ap: z,
            u: z,
            v: z,
            phi: z,
            alpha: z,
            w: z,
            cl: z,
            cd: z,
            cn: z,
            ct: z,
            f: z,
            g: z,
        }
    }

    /// The outputs with the turbine sign convention applied (see the type's documentation).
    pub(crate) fn to_turbine_signs(self) -> Self {
        Self {
            np: -self.np,
            tp: -self.tp,
            a: -self.a,
            ap: -self.ap,
            u: -self.u,
            v: -self.v,
            alpha: -self.alpha,
            cl: -self.cl,
            cn: -self.cn,
            ct: -self.ct,
            ..self
        }
    }
}
