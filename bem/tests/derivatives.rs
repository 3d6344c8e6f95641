//! Forward-mode derivatives (num-dual `Dual64`) through the implicit-function lift, against
//! central finite differences of the `f64` solve.

mod common;

use common::{case, num, nums, table};
use num_dual::Dual64;
use solstice_bem::bem::{
    solve, solve_rotor, thrust_torque, AirfoilTable, AngleUnit, BemScalar, Quadrature, Rotor,
    Section, SimpleInflow, WindTurbineInflow,
};

/// The design inputs that are differentiated.
#[derive(Clone)]
struct Inputs<S> {
    chord: Vec<S>,
    theta: Vec<S>,
    omega: S,
    v_inf: S,
}

impl Inputs<f64> {
    fn lift(&self) -> Inputs<Dual64> {
        let d = |x: f64| Dual64::from(x);
        Inputs {
            chord: self.chord.iter().copied().map(d).collect(),
            theta: self.theta.iter().copied().map(d).collect(),
            omega: d(self.omega),
            v_inf: d(self.v_inf),
        }
    }
}

/// One scalar input, addressed for seeding and perturbing.
#[derive(Clone, Copy, Debug)]
enum Var {
    Chord(usize),
    Theta(usize),
    Omega,
    VInf,
}

fn slot<S>(inputs: &mut Inputs<S>, var: Var) -> &mut S {
    match var {
        Var::Chord(i) => &mut inputs.chord[i],
        Var::Theta(i) => &mut inputs.theta[i],
        Var::Omega => &mut inputs.omega,
        Var::VInf => &mut inputs.v_inf,
    }
}

/// The APC 10×5 propeller of `apc_thin_electric_10x5_tutorial`.
struct Apc {
    rotor: Rotor<f64>,
    r: Vec<f64>,
    rho: f64,
    af: AirfoilTable,
}

impl Apc {
    fn new() -> (Self, Inputs<f64>) {
        let c = case("apc_thin_electric_10x5_tutorial");
        let rotor = Rotor::propeller(num(&c["rotor"]["Rhub"]), num(&c["rotor"]["Rtip"]), 2);
        let omega = num(&c["operating"]["Omega_rad_s"]);
        // J = 0.4, near the efficiency peak.
        let v_inf = 0.4 * omega / (2.0 * std::f64::consts::PI) * 2.0 * rotor.r_tip;
        let inputs = Inputs {
            chord: nums(&c["sections"]["chord"]),
            theta: nums(&c["sections"]["theta_rad"]),
            omega,
            v_inf,
        };
        let af = table(
            "airfoils/naca4412_rotcorr_Re5e4_radians.dat",
            AngleUnit::Radians,
        );
        let apc = Self {
            rotor,
            r: nums(&c["sections"]["r"]),
            rho: num(&c["operating"]["rho"]),
            af,
        };
        (apc, inputs)
    }

    /// Thrust, torque and the inflow angle of `station`.
    fn eval<S: BemScalar>(&self, x: &Inputs<S>, station: usize) -> [S; 3] {
        let rotor = self.rotor.map(S::from);
        let sections: Vec<_> = (0..self.r.len())
            .map(|i| Section::new(S::from(self.r[i]), x.chord[i], x.theta[i], &self.af))
            .collect();
        let inflow = SimpleInflow::new(x.v_inf, x.omega, S::from(self.rho));
        let ops: Vec<_> = sections
            .iter()
            .map(|s| inflow.at(s.r, rotor.precone))
            .collect();
        let out = solve_rotor(&rotor, &sections, &ops).unwrap();
        let (t, q) = thrust_torque(&rotor, &sections, &out, Quadrature::TrapezoidHubTip).unwrap();
        [t, q, out[station].phi]
    }
}

/// `(AD, FD)` of each output of `f` with respect to `var`; central differences with a relative
/// step of 1e-5 (Brent's 2e-12 root tolerance sets the noise floor of the differences).
fn ad_and_fd<const N: usize>(
    x: &Inputs<f64>,
    var: Var,
    f64_fn: impl Fn(&Inputs<f64>) -> [f64; N],
    dual_fn: impl Fn(&Inputs<Dual64>) -> [Dual64; N],
) -> [(f64, f64); N] {
    let mut xd = x.lift();
    slot(&mut xd, var).eps = 1.0;
    let ad = dual_fn(&xd);

    let h = 1e-5 * slot(&mut x.clone(), var).abs().max(1e-3);
    let (mut plus, mut minus) = (x.clone(), x.clone());
    *slot(&mut plus, var) += h;
    *slot(&mut minus, var) -= h;
    let (fp, fm) = (f64_fn(&plus), f64_fn(&minus));
    let values = f64_fn(x);
    std::array::from_fn(|k| {
        // Same root; other values to rounding (num-dual divides via a reciprocal).
        let diff = (ad[k].re - values[k]).abs();
        assert!(
            diff <= 1e-13 * values[k].abs(),
            "dual value {} vs f64 {}",
            ad[k].re,
            values[k]
        );
        (ad[k].eps, (fp[k] - fm[k]) / (2.0 * h))
    })
}

fn assert_close(what: &str, ad: f64, fd: f64, rel: f64) {
    let err = (ad - fd).abs() / ad.abs().max(1e-12);
    eprintln!("{what}: AD {ad:+.10e}  FD {fd:+.10e}  rel {err:.2e}");
    assert!(err < rel, "{what}: AD {ad} vs FD {fd} (relative {err:.2e})");
}

/// dT, dQ and dφ(station 9) with respect to a chord, a twist, Ω and V∞ on the APC 10×5 at
/// J = 0.4 (Akima table, Prandtl tip and hub loss), to 1e-6 relative.
#[test]
fn apc_thrust_torque_phi_derivatives_match_finite_differences() {
    let (apc, x) = Apc::new();
    let station = 9;
    let vars = [
        Var::Chord(6),
        Var::Chord(station),
        Var::Theta(11),
        Var::Theta(station),
        Var::Omega,
        Var::VInf,
    ];
    for var in vars {
        let d = ad_and_fd(&x, var, |x| apc.eval(x, station), |x| apc.eval(x, station));
        for (name, (ad, fd)) in ["T", "Q", "phi9"].iter().zip(d) {
            let other_station = match (var, *name) {
                (Var::Chord(i) | Var::Theta(i), "phi9") => i != station,
                _ => false,
            };
            if other_station {
                // Another station's geometry does not move this station's root.
                assert_eq!(ad, 0.0);
                continue;
            }
            assert_close(&format!("d{name}/d{var:?}"), ad, fd, 1e-6);
        }
    }
}

/// dNp, dTp and dφ of the outermost NREL 5-MW station (turbine sign, high-thrust region,
/// tip loss F = 0.52, sheared and tilted inflow) with respect to its twist, its chord, Ω and
/// the hub wind speed, to 1e-6 relative.
#[test]
fn nrel5mw_tip_station_derivatives_match_finite_differences() {
    let c = case("nrel5mw_distributed_loads_az0");
    let sec = &c["sections"];
    let i = 16;
    let (r, precone) = (nums(&sec["r"])[i], num(&c["rotor"]["precone_rad"]));
    let af = table(
        sec["airfoil"]["station_files"][i].as_str().unwrap(),
        AngleUnit::Degrees,
    );
    let x = Inputs {
        chord: vec![nums(&sec["chord"])[i]],
        theta: vec![nums(&sec["theta_rad"])[i]],
        omega: 10.0 * 7.55 / (63.0 * precone.cos()),
        v_inf: 10.0,
    };
    fn eval<S: BemScalar>(x: &Inputs<S>, r: f64, precone: f64, af: &AirfoilTable) -> [S; 3] {
        let rotor = Rotor::wind_turbine(S::from(1.5), S::from(63.0), 3, S::from(precone));
        let section = Section::new(S::from(r), x.chord[0], x.theta[0], af);
        let inflow = WindTurbineInflow {
            v_hub: x.v_inf,
            omega: x.omega,
            pitch: S::zero(),
            yaw: S::zero(),
            tilt: S::from(5f64.to_radians()),
            azimuth: S::zero(),
            hub_height: S::from(90.0),
            shear_exp: S::from(0.2),
            rho: S::from(1.225),
            mu: S::one(),
            asound: S::one(),
        };
        let o = solve(&rotor, &section, &inflow.at(section.r, rotor.precone)).unwrap();
        assert!(
            o.a.re() > 0.4,
            "station should be in the high-thrust region"
        );
        [o.np, o.tp, o.phi]
    }
    for var in [Var::Theta(0), Var::Chord(0), Var::Omega, Var::VInf] {
        let d = ad_and_fd(
            &x,
            var,
            |x| eval(x, r, precone, &af),
            |x| eval(x, r, precone, &af),
        );
        for (name, (ad, fd)) in ["Np", "Tp", "phi"].iter().zip(d) {
            assert_close(&format!("d{name}/d{var:?}"), ad, fd, 1e-6);
        }
    }
}

/// Second derivatives through the two-step lift: `d²φ/dθ²` of one section from num-dual's
/// `Dual2_64` against central differences of the `Dual64` first derivative (smooth analytic
/// polar, tip and hub loss active), to 1e-6 relative.
#[test]
fn second_derivative_of_phi_matches_finite_differences() {
    use num_dual::Dual2_64;
    use solstice_bem::bem::LinearPolar;
    fn phi<S: BemScalar>(theta: S) -> S {
        let rotor = Rotor::propeller(S::from(0.1), S::from(1.0), 3);
        let polar = LinearPolar::new(6.0, -0.03, 0.01, 0.0, 0.02);
        let section = Section::new(S::from(0.7), S::from(0.08), theta, polar);
        let op = SimpleInflow::new(S::from(12.0), S::from(90.0), S::from(1.2))
            .at(section.r, rotor.precone);
        solve(&rotor, &section, &op).unwrap().phi
    }
    let theta = 0.35;
    let second = phi(Dual2_64::from(theta).derivative()).v2;
    let first = |t: f64| phi(Dual64::from(t).derivative()).eps;
    let h = 1e-5;
    let fd = (first(theta + h) - first(theta - h)) / (2.0 * h);
    assert_close("d2phi/dtheta2", second, fd, 1e-6);
    assert!((phi(Dual2_64::from(theta).derivative()).v1 - first(theta)).abs() < 1e-14);
}
