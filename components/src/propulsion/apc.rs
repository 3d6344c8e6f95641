//! The APC thin-electric 10×5 propeller of CCBlade.jl's tutorial (../shared/reference/bem/
//! cases.json, `apc_thin_electric_10x5_tutorial`), as a fixture for the tests and the benchmark:
//! 18 stations, two blades, NACA 4412 polars already corrected and extended to ±180°, 5400 RPM
//! at sea level.

use super::{Bem, BemOptions};

/// The stations: r/R, c/R, twist in degrees.
pub const STATIONS: [[f64; 3]; 18] = [
    [0.15, 0.13, 32.76],
    [0.2, 0.149, 37.19],
    [0.25, 0.173, 33.54],
    [0.3, 0.189, 29.25],
    [0.35, 0.197, 25.64],
    [0.4, 0.201, 22.54],
    [0.45, 0.2, 20.27],
    [0.5, 0.194, 18.46],
    [0.55, 0.186, 17.05],
    [0.6, 0.174, 15.97],
    [0.65, 0.16, 14.87],
    [0.7, 0.145, 14.09],
    [0.75, 0.128, 13.39],
    [0.8, 0.112, 12.84],
    [0.85, 0.096, 12.25],
    [0.9, 0.081, 11.37],
    [0.95, 0.061, 10.19],
    [1.0, 0.041, 8.99],
];

/// Tip radius, m (10 in diameter).
pub const TIP: f64 = 0.127;

/// Rotation rate, rad/s (5400 RPM).
pub const OMEGA: f64 = 5400.0 * std::f64::consts::PI / 30.0;

/// The NACA 4412 table of the case, CCBlade format with α in radians.
const NACA4412: &str = include_str!("../../data/reference/naca4412_rotcorr_Re5e4_radians.dat");

/// The propeller and its inputs (in `propulsion.bem`'s order) at the advance ratios `js`, one
/// node each.
pub fn apc_10x5(js: &[f64]) -> Result<(Bem, Vec<f64>), String> {
    let mut csv = String::from("re,alpha_deg,cl,cd\n");
    for line in NACA4412.lines().skip(3) {
        let f: Vec<f64> = line
            .split_whitespace()
            .filter_map(|v| v.parse().ok())
            .collect();
        if f.len() >= 3 {
            csv.push_str(&format!("5e4,{},{},{}\n", f[0].to_degrees(), f[1], f[2]));
        }
    }
    let r: Vec<f64> = STATIONS.iter().map(|s| s[0] * TIP).collect();
    let chord: Vec<f64> = STATIONS.iter().map(|s| s[1] * TIP).collect();
    let twist: Vec<f64> = STATIONS.iter().map(|s| s[2].to_radians()).collect();
    let options = BemOptions {
        blades: 2,
        hub_radius: 0.0127,
        rotational_correction: false,
        extrapolate: false,
        reference_r: r.clone(),
        reference_chord: chord.clone(),
        reference_tip: TIP,
        ..Default::default()
    };
    let bem = Bem::with_polar_table(options, &csv)?;
    let n = js.len();
    let mut x: Vec<f64> = js
        .iter()
        .map(|j| j * OMEGA / std::f64::consts::PI * TIP)
        .collect();
    for v in [OMEGA, 1.225, 1.81e-5, 340.0, 0.0] {
        x.extend(std::iter::repeat_n(v, n));
    }
    x.extend(&r);
    x.extend(&chord);
    x.extend(&twist);
    x.push(TIP);
    Ok((bem, x))
}
