//! Section inflow from rotor-level conditions: the uniform axial inflow of a propeller, and a
//! wind turbine's hub-height wind with yaw, tilt, azimuth, precone and power-law shear.

use super::types::OperatingPoint;
use super::BemScalar;

/// Dynamic viscosity of sea-level standard air \[Pa·s\] (the default of the constructors here).
pub const STANDARD_MU: f64 = 1.789_4e-5;
/// Speed of sound in sea-level standard air \[m/s\].
pub const STANDARD_ASOUND: f64 = 340.294;

/// Uniform axial inflow: `Vx = V∞ cos(precone)`, `Vy = Ω r cos(precone)` (CCBlade's
/// `simple_op`). For a propeller `V∞` is the flight speed and `Ω` the rotation rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimpleInflow<S> {
    /// Freestream speed `V∞` \[m/s\].
    pub v_inf: S,
    /// Rotation rate `Ω` \[rad/s\].
    pub omega: S,
    /// Air density `ρ` \[kg/m³\].
    pub rho: S,
    /// Blade pitch \[rad\].
    pub pitch: S,
    /// Dynamic viscosity `μ` \[Pa·s\].
    pub mu: S,
    /// Speed of sound \[m/s\].
    pub asound: S,
}

impl<S: BemScalar> SimpleInflow<S> {
    /// Inflow with zero pitch and sea-level standard `μ` and speed of sound.
    ///
    /// (CCBlade.jl defaults `μ` and the speed of sound to 1, which makes `Re = ρ W c` and
    /// `M = W`; that only matters for polars that depend on them.)
    pub fn new(v_inf: S, omega: S, rho: S) -> Self {
        Self {
            v_inf,
            omega,
            rho,
            pitch: S::zero(),
            mu: S::from(STANDARD_MU),
            asound: S::from(STANDARD_ASOUND),
        }
    }

    /// The operating point of the section at radius `r` on a rotor with this `precone`.
    pub fn at(&self, r: S, precone: S) -> OperatingPoint<S> {
        let cp = precone.cos();
        OperatingPoint {
            vx: self.v_inf * cp,
            vy: self.omega * r * cp,
            rho: self.rho,
            pitch: self.pitch,
            mu: self.mu,
            asound: self.asound,
        }
    }
}

/// A wind turbine's inflow (CCBlade's `windturbine_op`): hub-height wind `Vhub` with power-law
/// shear, seen by a blade at azimuth `ψ` on a rotor with yaw `γ`, tilt `Θ` and precone `Φ`.
///
/// With the section height above the hub `z_h = r cosΦ cosψ cosΘ + r sinΦ sinΘ` and
/// `V = Vhub (1 + z_h/H_hub)^shear_exp`:
/// `Vx = V[(cosγ sinΘ cosψ + sinγ sinψ) sinΦ + cosγ cosΘ cosΦ]`,
/// `Vy = V(cosγ sinΘ sinψ − sinγ cosψ) + Ω r cosΦ`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindTurbineInflow<S> {
    /// Hub-height wind speed `Vhub` \[m/s\].
    pub v_hub: S,
    /// Rotation rate `Ω` \[rad/s\].
    pub omega: S,
    /// Blade pitch \[rad\].
    pub pitch: S,
    /// Yaw angle `γ` \[rad\].
    pub yaw: S,
    /// Shaft tilt `Θ` \[rad\].
    pub tilt: S,
    /// Blade azimuth `ψ` \[rad\] (0 = blade pointing up).
    pub azimuth: S,
    /// Hub height `H_hub` \[m\].
    pub hub_height: S,
    /// Power-law shear exponent.
    pub shear_exp: S,
    /// Air density `ρ` \[kg/m³\].
    pub rho: S,
    /// Dynamic viscosity `μ` \[Pa·s\].
    pub mu: S,
    /// Speed of sound \[m/s\].
    pub asound: S,
}

impl<S: BemScalar> WindTurbineInflow<S> {
    /// The operating point of the section at radius `r` (along the blade) on a rotor with this
    /// `precone`.
    pub fn at(&self, r: S, precone: S) -> OperatingPoint<S> {
        let (sy, cy) = self.yaw.sin_cos();
        let (st, ct) = self.tilt.sin_cos();
        let (sa, ca) = self.azimuth.sin_cos();
        let (sc, cc) = precone.sin_cos();

        // Height above the hub of the section, in wind-aligned coordinates.
        let height = r * cc * ca * ct + r * sc * st;
        // Power-law shear, written as exp(e ln(.)) so the exponent may carry a derivative.
        let v = self.v_hub * (self.shear_exp * (height / self.hub_height + 1.0).ln()).exp();

        let vx = v * ((cy * st * ca + sy * sa) * sc + cy * ct * cc);
        let vy = v * (cy * st * sa - sy * ca) + self.omega * r * cc;
        OperatingPoint {
            vx,
            vy,
            rho: self.rho,
            pitch: self.pitch,
            mu: self.mu,
            asound: self.asound,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wind_turbine_inflow_reduces_to_simple_inflow() {
        let wind = WindTurbineInflow {
            v_hub: 10.0,
            omega: 1.2,
            pitch: 0.0,
            yaw: 0.0,
            tilt: 0.0,
            azimuth: 0.3,
            hub_height: 90.0,
            shear_exp: 0.0,
            rho: 1.225,
            mu: STANDARD_MU,
            asound: STANDARD_ASOUND,
        };
        let simple = SimpleInflow::new(10.0, 1.2, 1.225);
        let (a, b) = (wind.at(20.0, 0.05), simple.at(20.0, 0.05));
        assert!((a.vx - b.vx).abs() < 1e-12 && (a.vy - b.vy).abs() < 1e-12);
    }
}
