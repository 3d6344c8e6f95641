//! `solar.obliquity`: the cosine μ between the sun and the wing's upper-surface normal
//! (../shared/PAPER_MODELS.md, "Solar flux and capture").
//!
//! In East–North–Up, with `A = 90° − azimuth` and `Z` the zenith, the sun is
//! `s = (cos A sin Z, sin A sin Z, cos Z)`. For heading ψ (from North, clockwise), pitch
//! `θ = α + γ` and bank φ (right wing down positive) the normal is
//! `n = (cos ψ sin φ − sin ψ sin θ cos φ, −(cos ψ sin θ cos φ + sin ψ sin φ), cos θ cos φ)`.
//! The sun below the wing gives no power, so `μ = max(0, s·n)`, here clipped smoothly as
//! `½(x + √(x² + ε²))` so that its derivatives exist everywhere (ε an option; the clip's
//! error is at most ε/2, at x = 0, and falls as ε²/4x above).

use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `solar.obliquity`.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct ObliquityOptions {
    /// Width ε of the smooth clip of μ at zero.
    pub clip_width: f64,
}

impl Default for ObliquityOptions {
    fn default() -> Self {
        Self { clip_width: 1e-3 }
    }
}

/// The component.
#[derive(Clone, Debug)]
pub struct Obliquity {
    options: ObliquityOptions,
    handles: Option<([Input; 6], Output, Output)>,
}

impl Obliquity {
    /// The component with these options.
    pub fn new(options: ObliquityOptions) -> Result<Self, String> {
        crate::options::require_positive(&[("clip_width", options.clip_width)])?;
        Ok(Self {
            options,
            handles: None,
        })
    }
}

/// `s·n` for the sun at (zenith, azimuth) and the wing at (ψ, θ, φ).
pub fn cosine<S: Scalar>(zenith: S, azimuth: S, psi: S, theta: S, phi: S) -> S {
    let a = -azimuth + std::f64::consts::FRAC_PI_2;
    let s = [a.cos() * zenith.sin(), a.sin() * zenith.sin(), zenith.cos()];
    let n = [
        psi.cos() * phi.sin() - psi.sin() * theta.sin() * phi.cos(),
        -(psi.cos() * theta.sin() * phi.cos() + psi.sin() * phi.sin()),
        theta.cos() * phi.cos(),
    ];
    s[0] * n[0] + s[1] * n[1] + s[2] * n[2]
}

impl ExplicitComponent for Obliquity {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let angle = |io: &mut Io, name: &str, what: &str| {
            io.add_input(name, VarSpec::vector(n, 0.0).units("rad").describe(what))
        };
        let inputs = [
            angle(io, "zenith", "solar zenith angle"),
            angle(io, "azimuth", "solar azimuth, from North clockwise"),
            angle(io, "psi", "heading, from North clockwise"),
            angle(io, "alpha", "angle of attack"),
            angle(io, "gamma", "flight-path angle"),
            angle(io, "phi", "bank angle, right wing down positive"),
        ];
        let raw = io.add_output("mu_raw", VarSpec::vector(n, 1.0).describe("s·n, unclipped"));
        let mu = io.add_output(
            "mu",
            VarSpec::vector(n, 1.0).describe("obliquity, smoothly clipped at zero"),
        );
        for &i in &inputs {
            io.declare_partials(raw, i, Sparsity::Diagonal);
            io.declare_partials(mu, i, Sparsity::Diagonal);
        }
        self.handles = Some((inputs, raw, mu));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let ([z, a, psi, alpha, gamma, phi], raw, mu) = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let eps = self.options.clip_width;
        for k in 0..i[z].len() {
            let x = cosine(
                i[z][k],
                i[a][k],
                i[psi][k],
                i[alpha][k] + i[gamma][k],
                i[phi][k],
            );
            o[raw][k] = x;
            o[mu][k] = (x + (x * x + eps * eps).sqrt()) * 0.5;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::fd_check;
    use std::f64::consts::PI;

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    /// Geometric checks that follow from the definitions alone (the sanity checks of
    /// ../shared/peers/ocp/srhale_horizon.md §1 in this frame), to machine precision.
    #[test]
    fn geometry_checks() {
        let z = deg(60.0);
        // level flight: the normal is up, μ = cos Z, whatever the heading
        for psi in [0.0, 1.0, 4.0] {
            assert!((cosine(z, deg(180.0), psi, 0.0, 0.0) - z.cos()).abs() < 1e-15);
        }
        // flying at the sun (heading = azimuth) nose up by θ tilts the panel away: cos(Z + θ)
        let th = deg(8.0);
        assert!((cosine(z, deg(180.0), deg(180.0), th, 0.0) - (z + th).cos()).abs() < 1e-14);
        // flying away from it, nose up tilts the panel towards it: cos(Z − θ)
        assert!((cosine(z, deg(180.0), 0.0, th, 0.0) - (z - th).cos()).abs() < 1e-14);
        // sun due South, heading East: South is on the right; banking right (φ > 0) tilts the
        // panel towards it, cos(Z − φ); banking left, away, cos(Z + φ)
        let ph = deg(5.0);
        assert!((cosine(z, PI, deg(90.0), 0.0, ph) - (z - ph).cos()).abs() < 1e-14);
        assert!((cosine(z, PI, deg(90.0), 0.0, -ph) - (z + ph).cos()).abs() < 1e-14);
    }

    #[test]
    fn the_clip_is_smooth_and_close() {
        let mut d = AutoDiff::explicit_on(Obliquity::new(Default::default()).unwrap(), 3).unwrap();
        // zenith 60°, 90° (sun on the horizon: s·n = 0) and 120° (below the wing)
        let x = [
            deg(60.0),
            deg(90.0),
            deg(120.0), // zenith
            PI,
            PI,
            PI, // azimuth
            0.0,
            0.0,
            0.0, // ψ
            0.0,
            0.0,
            0.0, // α
            0.0,
            0.0,
            0.0, // γ
            0.0,
            0.0,
            0.0, // φ
        ];
        let mut y = [0.0; 6];
        d.solve(&x, &mut y).unwrap();
        let mu = &y[3..];
        assert!((mu[0] - 0.5).abs() < 1e-6);
        assert!((mu[1] - 0.5e-3).abs() < 1e-12, "{}", mu[1]);
        assert!(mu[2] > 0.0 && mu[2] < 2e-6, "{}", mu[2]);
        // the partials hold across the clip, as check-partials requires
        fd_check(&mut d, &x, 1e-6);
        let x2: Vec<f64> = (0..18).map(|k| 0.3 + 0.17 * k as f64).collect();
        fd_check(&mut d, &x2, 1e-6);
    }
}
