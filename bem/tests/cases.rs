//! One test per reference case of `cases.json` (copied from the shared BEM reference, upstream
//! CCBlade.jl at commit 2a3838d). The Du–Selig/Eggers correction case
//! (`corrections_duselig_lift`) is not covered here: airfoil corrections are another module's.

mod common;

use common::{case, num, nums, table, Comparison};
use serde_json::Value;
use solstice_bem::bem::{
    propeller_coefficients, solve_rotor, thrust_torque, AngleUnit, HighThrust, LinearPolar,
    Outputs, Quadrature, Rotor, Section, SimpleInflow, TipLoss, WindTurbineInflow,
};

/// The propeller of the two aerodynamics4students cases: `Rhub = 1e-6`, `Rtip = 100` (F = 1).
fn a4s_rotor(c: &Value) -> Rotor<f64> {
    Rotor {
        r_hub: num(&c["rotor"]["Rhub"]),
        r_tip: num(&c["rotor"]["Rtip"]),
        blades: num(&c["rotor"]["B"]) as usize,
        precone: 0.0,
        turbine: false,
        tip_loss: TipLoss::PrandtlTipHub,
        high_thrust: HighThrust::BuhlScaledByF,
    }
}

fn a4s_sections(c: &Value, polar: LinearPolar) -> Vec<Section<f64, LinearPolar>> {
    let chord = num(&c["sections"]["chord"]);
    nums(&c["sections"]["r"])
        .into_iter()
        .zip(nums(&c["sections"]["theta_rad"]))
        .map(|(r, theta)| Section::new(r, chord, theta, polar))
        .collect()
}

/// Case `a4s_propeller_thrust_torque_sweep`: CCBlade.jl `test/runtests.jl`, testset "normal
/// operation" (aerodynamics4students verification), 60 flight speeds. Thrust and torque by the
/// case's rectangle sum `B Σ Np Δr`; tolerance |ΔT| ≤ 0.01 N, |ΔQ| ≤ 0.002 N·m (the case's
/// `tolerance`, absolute as in upstream's `isapprox(·, atol=·)`).
#[test]
fn a4s_propeller_thrust_torque_sweep() {
    let c = case("a4s_propeller_thrust_torque_sweep");
    let rotor = a4s_rotor(&c);
    let sections = a4s_sections(&c, LinearPolar::new(6.2, 0.0, 0.008, -0.003, 0.01));
    let omega = num(&c["operating"]["Omega_rad_s"]);
    let rho = num(&c["operating"]["rho"]);
    let (t_tol, q_tol) = (num(&c["tolerance"]["T_N"]), num(&c["tolerance"]["Q_Nm"]));
    let mut cmp = Comparison::new("a4s_propeller_thrust_torque_sweep");
    let expected = nums(&c["expected"]["T_N"])
        .into_iter()
        .zip(nums(&c["expected"]["Q_Nm"]));
    for (v, (t_exp, q_exp)) in nums(&c["operating"]["Vinf"]).into_iter().zip(expected) {
        let inflow = SimpleInflow::new(v, omega, rho);
        let ops: Vec<_> = sections.iter().map(|s| inflow.at(s.r, 0.0)).collect();
        let out = solve_rotor(&rotor, &sections, &ops).unwrap();
        let (t, q) = thrust_torque(&rotor, &sections, &out, Quadrature::UniformRectangle).unwrap();
        cmp.check("T [N]", t_exp, t, t_tol);
        cmp.check("Q [N m]", q_exp, q, q_tol);
    }
    cmp.finish();
}

/// Case `a4s_propeller_camber_V5`: CCBlade.jl `test/runtests.jl`, testset "normal operation",
/// "camber" block: cambered polar (α0 = −3°), V∞ = 5 m/s, a heavily loaded rotor (a = 2.28 at
/// station 4). Thrust and torque (rectangle sum) and every output of station 4 to 1e-8
/// (absolute, the case's `tolerance`).
#[test]
fn a4s_propeller_camber_v5() {
    let c = case("a4s_propeller_camber_V5");
    let rotor = a4s_rotor(&c);
    let polar = LinearPolar::new(6.2, (-3f64).to_radians(), 0.008, -0.003, 0.01);
    let sections = a4s_sections(&c, polar);
    let inflow = SimpleInflow::new(
        num(&c["operating"]["Vinf"]),
        num(&c["operating"]["Omega_rad_s"]),
        num(&c["operating"]["rho"]),
    );
    let ops: Vec<_> = sections.iter().map(|s| inflow.at(s.r, 0.0)).collect();
    let out = solve_rotor(&rotor, &sections, &ops).unwrap();
    let (t, q) = thrust_torque(&rotor, &sections, &out, Quadrature::UniformRectangle).unwrap();

    let exp = &c["expected"];
    let tol = num(&c["tolerance"]["T_N"]);
    let mut cmp = Comparison::new("a4s_propeller_camber_V5");
    cmp.check("T [N]", num(&exp["T_N"]), t, tol);
    cmp.check(
        "Q [N m]",
        num(&exp["Q_Nm"]),
        q,
        num(&c["tolerance"]["Q_Nm"]),
    );
    let o = out[3];
    assert_eq!(sections[3].r, num(&exp["station4_r"]));
    let s4 = &exp["station4_outputs"];
    let tol = num(&c["tolerance"]["station4_outputs"]);
    let fields = [
        ("Np", o.np),
        ("Tp", o.tp),
        ("a", o.a),
        ("ap", o.ap),
        ("u", o.u),
        ("v", o.v),
        ("phi", o.phi),
        ("alpha", o.alpha),
        ("W", o.w),
        ("cl", o.cl),
        ("cd", o.cd),
        ("cn", o.cn),
        ("ct", o.ct),
        ("F", o.f),
        ("G", o.g),
    ];
    for (name, got) in fields {
        cmp.check(&format!("station 4 {name}"), num(&s4[name]), got, tol);
    }
    cmp.finish();
}

/// Case `nrel5mw_distributed_loads_az0`: CCBlade.jl `test/runtests.jl`, testset "qualitative
/// check", NREL 5-MW: turbine convention, precone 2.5°, tilt 5°, shear exponent 0.2, hub height
/// 90 m, tsr 7.55, azimuth 0, eight Akima-interpolated tables in degrees. Np and Tp per unit
/// length to 1e-3 kN/m (absolute, the case's `tolerance`) with the default (CCBlade.jl ≥ 0.2.3)
/// high-thrust model.
///
/// Only the outermost station (r = 61.63 m, a = 0.40, F = 0.52) lies in the high-thrust region;
/// there the default model is 2.0e-4 kN/m off, while Buhl's original relation reproduces every
/// station to ~1e-11: the reference numbers predate CCBlade.jl's v0.2.3 change, which the 1e-3
/// tolerance absorbs. The second half of the test holds that model to 1e-9 kN/m.
#[test]
fn nrel5mw_distributed_loads_az0() {
    let c = case("nrel5mw_distributed_loads_az0");
    let np_tol = num(&c["tolerance"]["Np_kN_per_m"]);
    let tp_tol = num(&c["tolerance"]["Tp_kN_per_m"]);
    let np_exp = nums(&c["expected"]["Np_kN_per_m"]);
    let tp_exp = nums(&c["expected"]["Tp_kN_per_m"]);
    for (model, label, np_tol, tp_tol) in [
        (HighThrust::BuhlScaledByF, "", np_tol, tp_tol),
        (HighThrust::BuhlOriginal, " (original Buhl)", 1e-9, 1e-9),
    ] {
        let out = nrel5mw_outputs(&c, model);
        let mut cmp = Comparison::new("nrel5mw_distributed_loads_az0");
        for (i, o) in out.iter().enumerate() {
            cmp.check(&format!("Np [kN/m]{label}"), np_exp[i], o.np / 1e3, np_tol);
            cmp.check(&format!("Tp [kN/m]{label}"), tp_exp[i], o.tp / 1e3, tp_tol);
        }
        cmp.finish();
    }
}

fn nrel5mw_outputs(c: &Value, high_thrust: HighThrust) -> Vec<Outputs<f64>> {
    let mut rotor = Rotor::wind_turbine(
        num(&c["rotor"]["Rhub"]),
        num(&c["rotor"]["Rtip"]),
        num(&c["rotor"]["B"]) as usize,
        num(&c["rotor"]["precone_rad"]),
    );
    rotor.high_thrust = high_thrust;
    let sec = &c["sections"];
    let files: Vec<&str> = sec["airfoil"]["station_files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    let tables: Vec<_> = files.iter().map(|f| table(f, AngleUnit::Degrees)).collect();
    let sections: Vec<_> = nums(&sec["r"])
        .into_iter()
        .zip(nums(&sec["chord"]))
        .zip(nums(&sec["theta_rad"]))
        .zip(&tables)
        .map(|(((r, chord), theta), af)| Section::new(r, chord, theta, af))
        .collect();

    let op = &c["operating"];
    let v_hub = num(&op["Vhub"]);
    let omega = v_hub * num(&op["tsr"]) / (rotor.r_tip * rotor.precone.cos());
    let inflow = WindTurbineInflow {
        v_hub,
        omega,
        pitch: num(&op["pitch"]),
        yaw: num(&op["yaw"]),
        tilt: num(&op["tilt_rad"]),
        azimuth: num(&op["azimuth_rad"]),
        hub_height: num(&op["hubHt"]),
        shear_exp: num(&op["shearExp"]),
        rho: num(&op["rho"]),
        mu: 1.0,
        asound: 1.0,
    };
    let ops: Vec<_> = sections
        .iter()
        .map(|s| inflow.at(s.r, rotor.precone))
        .collect();
    solve_rotor(&rotor, &sections, &ops).unwrap()
}

/// Case `apc_thin_electric_10x5_tutorial`: CCBlade.jl `docs/src/tutorial.md`, Quick Start (APC
/// thin electric 10×5, 5400 RPM, 20 advance ratios), with the rotation-corrected NACA 4412 table
/// in radians. Thrust and torque by the trapezoid with zero loads at hub and tip; CT, CP = 2π CQ
/// and η to 1e-6 (absolute, the case's suggested `tolerance`). Thrust and torque themselves have no
/// stated tolerance; they are held to 1e-6 relative.
#[test]
fn apc_thin_electric_10x5_tutorial() {
    let c = case("apc_thin_electric_10x5_tutorial");
    let rotor = Rotor::propeller(
        num(&c["rotor"]["Rhub"]),
        num(&c["rotor"]["Rtip"]),
        num(&c["rotor"]["B"]) as usize,
    );
    let af = table(
        "airfoils/naca4412_rotcorr_Re5e4_radians.dat",
        AngleUnit::Radians,
    );
    let sec = &c["sections"];
    let sections: Vec<_> = nums(&sec["r"])
        .into_iter()
        .zip(nums(&sec["chord"]))
        .zip(nums(&sec["theta_rad"]))
        .map(|((r, chord), theta)| Section::new(r, chord, theta, &af))
        .collect();
    let omega = num(&c["operating"]["Omega_rad_s"]);
    let rho = num(&c["operating"]["rho"]);
    let n = omega / (2.0 * std::f64::consts::PI);
    let d = 2.0 * rotor.r_tip;

    let exp = &c["expected"];
    let (eta_exp, ct_exp, cp_exp) = (nums(&exp["eta"]), nums(&exp["CT"]), nums(&exp["CP"]));
    let (t_exp, q_exp) = (nums(&exp["T_N"]), nums(&exp["Q_Nm"]));
    let tol = &c["tolerance"];
    let mut cmp = Comparison::new("apc_thin_electric_10x5_tutorial");
    for (i, j) in nums(&c["operating"]["J"]).into_iter().enumerate() {
        let v = j * d * n;
        let inflow = SimpleInflow::new(v, omega, rho);
        let ops: Vec<_> = sections.iter().map(|s| inflow.at(s.r, 0.0)).collect();
        let out = solve_rotor(&rotor, &sections, &ops).unwrap();
        let (t, q) = thrust_torque(&rotor, &sections, &out, Quadrature::TrapezoidHubTip).unwrap();
        let coeffs = propeller_coefficients(t, q, v, omega, rho, &rotor);
        assert!((coeffs.j - j).abs() < 1e-12);
        cmp.check("eta", eta_exp[i], coeffs.eta, num(&tol["eta"]));
        cmp.check("CT", ct_exp[i], coeffs.ct, num(&tol["CT"]));
        cmp.check("CP", cp_exp[i], coeffs.cp, num(&tol["CP"]));
        cmp.check("T [N]", t_exp[i], t, 1e-6 * t_exp[i].abs());
        cmp.check("Q [N m]", q_exp[i], q, 1e-6 * q_exp[i].abs());
    }
    cmp.finish();
}
