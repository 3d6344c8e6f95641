//! `aero.srhale_wing`: the SRHALE wing's lift and drag (../shared/PAPER_MODELS.md, "Aerodynamics",
//! from the SG6043 polars of Gates et al. 2019).
//!
//! With α in degrees and `Re = ρVc/μ`:
//! `CL = CL₀ + CL_α·α`; the parasitic drag is the rational surface fit
//! `CDp = (c₁ + c₂α + c₃Re + c₄αRe)/(1 + c₅α + c₆Re + c₇αRe)`; the Oswald factor is
//! `e₀ = 1/(k·π·AR·CDp + 1/e_inv)`; `CD = CDp + CL²/(π·AR·e₀)`; and `L = qS·CL`, `D = qS·CD`
//! with `q = ½ρV²`. The fit holds for α in −5…8.5° and Re in 1.1e5…7.4e5; its denominator
//! vanishes near α = 9°, where the component reports an error instead of a pole.
//!
//! Vectorized over time nodes with diagonal partials.

use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::prelude::*;

/// Options of `aero.srhale_wing`; the defaults are the paper's.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct SrhaleWingOptions {
    /// Wing reference area, m².
    pub area: f64,
    /// Aspect ratio.
    pub aspect_ratio: f64,
    /// Mean chord for the Reynolds number, m.
    pub chord: f64,
    /// Lift coefficient at zero angle of attack.
    pub cl0: f64,
    /// Lift slope, per degree.
    pub cl_alpha: f64,
    /// Coefficients c₁…c₇ of the parasitic-drag fit (α in degrees).
    pub cdp_fit: [f64; 7],
    /// Inviscid span efficiency `e_inv`.
    pub inviscid_efficiency: f64,
    /// Factor `k` on the viscous term of the Oswald factor.
    pub oswald_viscous_factor: f64,
}

#[allow(clippy::excessive_precision)]
impl Default for SrhaleWingOptions {
    fn default() -> Self {
        Self {
            area: 60.0,
            aspect_ratio: 30.0,
            chord: 1.41,
            cl0: 0.727,
            cl_alpha: 0.095,
            // the fit's digits as PAPER_MODELS.md prints them
            cdp_fit: [
                9.6878064972771682e-2,
                -1.1914394969415213e-2,
                1.4658946775121501e-7,
                -7.4933620263012425e-9,
                -1.6444247419782368e-1,
                3.9791780146017000e-5,
                -4.1825694373660372e-6,
            ],
            inviscid_efficiency: 0.98,
            oswald_viscous_factor: 0.4,
        }
    }
}

/// The component.
#[derive(Clone, Debug)]
pub struct SrhaleWing {
    options: SrhaleWingOptions,
    handles: Option<Handles>,
}

#[derive(Clone, Copy, Debug)]
struct Handles {
    alpha: Input,
    v: Input,
    density: Input,
    viscosity: Input,
    cl: Output,
    cdp: Output,
    cd: Output,
    reynolds: Output,
    lift: Output,
    drag: Output,
}

impl SrhaleWing {
    /// The wing with these options.
    pub fn new(options: SrhaleWingOptions) -> Result<Self, String> {
        crate::options::require_positive(&[
            ("area", options.area),
            ("aspect_ratio", options.aspect_ratio),
            ("chord", options.chord),
            ("inviscid_efficiency", options.inviscid_efficiency),
        ])?;
        Ok(Self {
            options,
            handles: None,
        })
    }

    /// The parasitic drag coefficient at α (degrees) and Re, or an error near the fit's pole.
    pub fn cdp<S: Scalar>(&self, alpha_deg: S, re: S) -> Result<S, ComputeError> {
        let c = &self.options.cdp_fit;
        let num = alpha_deg * c[1] + re * c[2] + alpha_deg * re * c[3] + c[0];
        let den = alpha_deg * c[4] + re * c[5] + alpha_deg * re * c[6] + 1.0;
        if den.value() <= 0.05 * (1.0 + (re.value() * c[5]).abs()) {
            return Err(ComputeError::new(format!(
                "α = {:.3}° and Re = {:.4e} are at the drag fit's pole (valid for α in −5…8.5°)",
                alpha_deg.value(),
                re.value()
            )));
        }
        Ok(num / den)
    }
}

impl ExplicitComponent for SrhaleWing {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let alpha = io.add_input(
            "alpha",
            VarSpec::vector(n, 0.05)
                .units("rad")
                .describe("angle of attack"),
        );
        let v = io.add_input(
            "V",
            VarSpec::vector(n, 30.0).units("m/s").describe("airspeed"),
        );
        let density = io.add_input(
            "density",
            VarSpec::vector(n, 0.12)
                .units("kg/m**3")
                .describe("air density"),
        );
        let viscosity = io.add_input(
            "viscosity",
            VarSpec::vector(n, 1.42e-5)
                .units("Pa*s")
                .describe("dynamic viscosity"),
        );
        let mut out = |name: &str, units: Option<&str>, what: &str, from: &[Input]| {
            let mut spec = VarSpec::vector(n, 0.0).describe(what);
            if let Some(u) = units {
                spec = spec.units(u);
            }
            let o = io.add_output(name, spec);
            for &i in from {
                io.declare_partials(o, i, Sparsity::Diagonal);
            }
            o
        };
        let cl = out("CL", None, "lift coefficient", &[alpha]);
        let cdp = out(
            "CDp",
            None,
            "parasitic drag coefficient",
            &[alpha, v, density, viscosity],
        );
        let cd = out(
            "CD",
            None,
            "drag coefficient",
            &[alpha, v, density, viscosity],
        );
        let reynolds = out(
            "Re",
            None,
            "chord Reynolds number",
            &[v, density, viscosity],
        );
        let lift = out("lift", Some("N"), "lift", &[alpha, v, density]);
        let drag = out("drag", Some("N"), "drag", &[alpha, v, density, viscosity]);
        self.handles = Some(Handles {
            alpha,
            v,
            density,
            viscosity,
            cl,
            cdp,
            cd,
            reynolds,
            lift,
            drag,
        });
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let h = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        let opt = &self.options;
        let pi_ar = std::f64::consts::PI * opt.aspect_ratio;
        for k in 0..i[h.alpha].len() {
            let (alpha, v, rho, mu) =
                (i[h.alpha][k], i[h.v][k], i[h.density][k], i[h.viscosity][k]);
            let alpha_deg = alpha * (180.0 / std::f64::consts::PI);
            let re = rho * v * opt.chord / mu;
            let cl = alpha_deg * opt.cl_alpha + opt.cl0;
            let cdp = self.cdp(alpha_deg, re)?;
            let e0 =
                (cdp * (opt.oswald_viscous_factor * pi_ar) + 1.0 / opt.inviscid_efficiency).recip();
            let cd = cdp + cl * cl / (e0 * pi_ar);
            let qs = rho * v * v * (0.5 * opt.area);
            o[h.cl][k] = cl;
            o[h.cdp][k] = cdp;
            o[h.cd][k] = cd;
            o[h.reynolds][k] = re;
            o[h.lift][k] = qs * cl;
            o[h.drag][k] = qs * cd;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::fd_check;

    fn wing() -> SrhaleWing {
        SrhaleWing::new(Default::default()).unwrap()
    }

    #[test]
    fn parasitic_drag_matches_the_issue_check_value() {
        // issue #5's component check, from PAPER_MODELS.md's fit: CDp(4°, 3e5) = 0.011597
        let cdp: f64 = wing().cdp(4.0, 3e5).unwrap();
        assert!((cdp - 0.011597).abs() < 5e-7, "{cdp}");
    }

    #[test]
    fn lift_and_drag_follow_the_coefficients() {
        // at 18,288 m (US76: ρ = 0.1162758, μ = 1.421613e-5), V = 33 m/s, α = 3°
        let mut d = AutoDiff::explicit(wing()).unwrap();
        let alpha = 3f64.to_radians();
        let x = [alpha, 33.0, 0.1162758, 1.421613e-5];
        let mut y = [0.0; 6];
        d.solve(&x, &mut y).unwrap();
        let [cl, cdp, cd, re, lift, drag] = y;
        assert!((cl - (0.727 + 0.285)).abs() < 1e-12);
        assert!((re - 0.1162758 * 33.0 * 1.41 / 1.421613e-5).abs() < 1e-6 * re);
        let pi_ar = std::f64::consts::PI * 30.0;
        let e0 = 1.0 / (0.4 * pi_ar * cdp + 1.0 / 0.98);
        assert!((cd - (cdp + cl * cl / (pi_ar * e0))).abs() < 1e-15);
        let qs = 0.5 * 0.1162758 * 33.0 * 33.0 * 60.0;
        assert!((lift - qs * cl).abs() < 1e-9 * lift && (drag - qs * cd).abs() < 1e-9 * drag);
        // a wing of this size needs CL ≈ 1 to carry 425 kg here: the numbers are in range
        assert!(lift > 3500.0 && lift < 4500.0, "{lift}");
    }

    #[test]
    fn partials_match_central_differences() {
        let n = 3;
        let mut d = AutoDiff::explicit_on(wing(), n).unwrap();
        let x = [
            0.02, 0.06, -0.05, // α
            30.0, 35.0, 40.0, // V
            0.116, 0.09, 0.13, // ρ
            1.42e-5, 1.43e-5, 1.44e-5, // μ
        ];
        fd_check(&mut d, &x, 1e-6);
    }

    #[test]
    fn the_fit_pole_is_an_error_not_a_nan() {
        let mut d = AutoDiff::explicit(wing()).unwrap();
        let mut y = [0.0; 6];
        let e = d
            .solve(&[9.5f64.to_radians(), 33.0, 0.116, 1.42e-5], &mut y)
            .unwrap_err();
        assert!(e.message.contains("pole"), "{}", e.message);
    }
}
