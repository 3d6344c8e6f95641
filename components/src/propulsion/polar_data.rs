//! The airfoil polars the propeller reads: a CSV table on a common (Re, α) grid, shipped under
//! `components/data/` (Eppler 212 from the project's XFOIL pipeline, `tools/polars/`), made
//! into one smooth polar per blade station by `solstice-airfoil` (Du–Selig and Eggers
//! rotational corrections at the station's reference geometry, Viterna extrapolation to ±180°,
//! a C¹ spline in α and log Re).

use solstice_airfoil::{
    BladeStation, CdMax, Extrapolation, Polar, PolarOptions, PolarRow, RotationSettings,
    ViternaOptions,
};

/// Eppler 212 polars from XFOIL (see the file's header for how it was made).
pub const E212: &str = include_str!("../../data/e212_polars.csv");

/// Rows `(Re, α [rad], cl, cd)` of a polar CSV with columns named `re`, `alpha_deg`, `cl` and
/// `cd` (others ignored); lines starting with `#` are comments.
pub fn parse_rows(text: &str) -> Result<Vec<PolarRow>, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (_, header) = lines.next().ok_or("the polar table is empty")?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let column = |name: &str| {
        names
            .iter()
            .position(|n| n.eq_ignore_ascii_case(name))
            .ok_or_else(|| format!("the polar table has no `{name}` column (found {names:?})"))
    };
    let (re, alpha, cl, cd) = (
        column("re")?,
        column("alpha_deg")?,
        column("cl")?,
        column("cd")?,
    );
    let mut rows = Vec::new();
    for (k, line) in lines {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let value = |j: usize| -> Result<f64, String> {
            cells
                .get(j)
                .and_then(|c| c.parse::<f64>().ok())
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("line {}: column {} is not a number", k + 1, names[j]))
        };
        rows.push(PolarRow {
            re: value(re)?,
            alpha: value(alpha)?.to_radians(),
            cl: value(cl)?,
            cd: value(cd)?,
        });
    }
    Ok(rows)
}

/// One station's polar: corrected for rotation at `(r/R, c/r, tip-speed ratio)` when given,
/// then extrapolated with `CDmax` from the blade's aspect ratio when one is given (a table that
/// already spans ±180° needs none).
pub fn station_polar(
    rows: &[PolarRow],
    station: Option<BladeStation<f64>>,
    aspect_ratio: Option<f64>,
) -> Result<Polar, String> {
    let options = PolarOptions {
        rotation: station.map(RotationSettings::new),
        extrapolation: match aspect_ratio {
            Some(ar) => Extrapolation::Viterna(ViternaOptions::new(CdMax::AspectRatio(ar))),
            None => Extrapolation::AlreadyExtended,
        },
    };
    Polar::from_rows(rows, &options).map_err(|e| e.to_string())
}
