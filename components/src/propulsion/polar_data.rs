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

#[cfg(test)]
mod tests {
    use super::*;
    use sha2::{Digest, Sha256};

    /// The data part of the shipped table (the lines that are not `#` comments) hashes to the
    /// checksum its header records, so the table is the one the pipeline wrote.
    #[test]
    fn the_shipped_table_matches_its_recorded_checksum() {
        let data: String = E212
            .lines()
            .filter(|l| !l.starts_with('#'))
            .map(|l| format!("{l}\n"))
            .collect();
        let digest = Sha256::digest(data.as_bytes());
        let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
        let recorded = E212
            .lines()
            .find_map(|l| l.strip_prefix("# sha256 of the data part"))
            .and_then(|l| l.rsplit(' ').next())
            .expect("the header records the data checksum");
        assert_eq!(hex, recorded);
    }

    /// 13 Reynolds numbers from 5e4 to 1e8 and 61 angles on one grid; every drag positive; the
    /// lift rising through the linear range at every Re; CLmax growing with Re.
    #[test]
    fn the_shipped_table_is_sane() {
        let rows = parse_rows(E212).unwrap();
        let mut res: Vec<f64> = rows.iter().map(|r| r.re).collect();
        res.dedup();
        assert_eq!(res.len(), 13);
        assert_eq!((res[0], res[12]), (5e4, 1e8));
        assert_eq!(rows.len(), 13 * 61);
        assert!(rows.iter().all(|r| r.cd > 0.0 && r.cl.is_finite()));
        let mut cl_max_before = 0.0;
        for re in &res {
            let row: Vec<_> = rows.iter().filter(|r| r.re == *re).collect();
            let linear: Vec<_> = row
                .iter()
                .filter(|r| (-4f64.to_radians()..=5.6f64.to_radians()).contains(&r.alpha))
                .collect();
            assert!(linear.windows(2).all(|w| w[1].cl > w[0].cl), "Re {re}");
            let cl_max = row.iter().map(|r| r.cl).fold(f64::MIN, f64::max);
            assert!(cl_max > cl_max_before - 0.02, "Re {re}: CLmax {cl_max}");
            cl_max_before = cl_max;
        }
    }

    /// Against an independent XFOIL run of the same airfoil (../shared/reference/bem/e212/, a
    /// copy kept in data/reference): at every angle both grids share (−8° … 20° in 4° steps)
    /// where both converged and the flow is attached (below 8°), cl to 1e-3 and cd to 1e-4.
    /// Past stall XFOIL's answer depends on the path it took, so those points are not compared.
    #[test]
    fn the_shipped_table_agrees_with_an_independent_xfoil_run() {
        let ours = parse_rows(E212).unwrap();
        let filled: Vec<f64> = E212
            .lines()
            .filter(|l| !l.starts_with('#'))
            .skip(1)
            .map(|l| l.rsplit(',').next().unwrap().trim().parse().unwrap())
            .collect();
        let reference = include_str!("../../data/reference/e212_xfoil_13Re_5e4_to_1e8.csv");
        let mut compared = 0;
        for line in reference.lines().skip(1) {
            let f: Vec<&str> = line.split(',').collect();
            if f.last() != Some(&"converged") {
                continue;
            }
            let (re, alpha, cl, cd): (f64, f64, f64, f64) = (
                f[0].parse().unwrap(),
                f[1].parse().unwrap(),
                f[2].parse().unwrap(),
                f[3].parse().unwrap(),
            );
            if alpha >= 8.0 {
                continue;
            }
            let hit = ours.iter().enumerate().find(|(k, r)| {
                filled[*k] == 0.0
                    && (r.re - re).abs() < 1e-6 * re
                    && (r.alpha.to_degrees() - alpha).abs() < 1e-9
            });
            if let Some((_, r)) = hit {
                compared += 1;
                assert!(
                    (r.cl - cl).abs() <= 1e-3,
                    "Re {re}, α {alpha}: cl {} against {cl}",
                    r.cl
                );
                assert!(
                    (r.cd - cd).abs() <= 1e-4,
                    "Re {re}, α {alpha}: cd {} against {cd}",
                    r.cd
                );
            }
        }
        assert!(compared >= 40, "only {compared} common converged points");
    }

    #[test]
    fn a_table_without_its_columns_or_with_bad_numbers_is_a_clear_error() {
        let e = parse_rows("re,alpha,cl,cd\n1e5,0,0.1,0.01\n").unwrap_err();
        assert!(e.contains("no `alpha_deg` column"), "{e}");
        let e = parse_rows("re,alpha_deg,cl,cd\n1e5,0,x,0.01\n").unwrap_err();
        assert!(e.contains("line 2") && e.contains("cl"), "{e}");
    }

    /// The pipeline regenerates the table where XFOIL is installed (an optional check: it runs
    /// only with `SOLSTICE_XFOIL=1`, takes about 4.5 min, and needs `xfoil`, `xvfb` and the
    /// aerosandbox wheel, see tools/polars/README.md).
    #[test]
    fn regenerates_the_table_where_xfoil_is_installed() {
        if std::env::var("SOLSTICE_XFOIL").as_deref() != Ok("1") {
            eprintln!("skipped: set SOLSTICE_XFOIL=1 to rerun the XFOIL pipeline");
            return;
        }
        let tools = concat!(env!("CARGO_MANIFEST_DIR"), "/../tools/polars");
        let out = std::env::temp_dir().join(format!("e212-regen-{}.csv", std::process::id()));
        let status = std::process::Command::new("python3")
            .current_dir(tools)
            .args(["polars.py", "--out"])
            .arg(&out)
            .status()
            .expect("python3 runs");
        assert!(status.success());
        let fresh = std::fs::read_to_string(&out).unwrap();
        let data = |t: &str| -> Vec<String> {
            t.lines()
                .filter(|l| !l.starts_with('#'))
                .map(String::from)
                .collect()
        };
        assert_eq!(data(&fresh), data(E212));
    }
}
