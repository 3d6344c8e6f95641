//! A single-Reynolds-number airfoil table, interpolated in the angle of attack by Akima splines
//! (CCBlade.jl's `AlphaAF`).
//!
//! File format (CCBlade's): line 1 free text, line 2 the Reynolds number, line 3 the Mach number,
//! then one row per angle, whitespace-separated `alpha cl cd [more columns ignored]`. Blank lines
//! are skipped. Angles are radians or degrees as the caller says ([`AngleUnit`]).

use super::airfoil::Airfoil;
use super::BemScalar;
use solstice_airfoil::akima::Akima;
use solstice_airfoil::PolarError;
use std::fmt;
use std::path::Path;

/// The unit of the angle column of a table file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AngleUnit {
    /// Angles in radians (CCBlade's default, `radians=true`).
    Radians,
    /// Angles in degrees (`radians=false`; the NREL 5-MW tables).
    Degrees,
}

/// Why a table could not be read.
#[derive(Debug)]
pub enum AirfoilTableError {
    /// The file could not be read.
    Io {
        /// The file.
        path: String,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A line could not be parsed (1-based line number).
    Parse {
        /// 1-based line number.
        line: usize,
        /// What was wrong.
        message: String,
    },
    /// The data do not make a spline (too few rows, non-increasing angles, ...).
    Spline(PolarError),
}

impl fmt::Display for AirfoilTableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, source } => write!(f, "cannot read {path}: {source}"),
            Self::Parse { line, message } => write!(f, "line {line}: {message}"),
            Self::Spline(e) => write!(f, "airfoil table: {e}"),
        }
    }
}

impl std::error::Error for AirfoilTableError {}

impl From<PolarError> for AirfoilTableError {
    fn from(e: PolarError) -> Self {
        Self::Spline(e)
    }
}

/// `cl(α)` and `cd(α)` at one Reynolds and Mach number, as independent Akima splines in α;
/// Reynolds and Mach number passed to [`Airfoil::coefficients`] are ignored.
///
/// Outside the tabulated range the end cubics are extrapolated (as CCBlade does), so a table
/// should span ±180°.
#[derive(Clone, Debug, PartialEq)]
pub struct AirfoilTable {
    /// The free-text first line of the file.
    pub info: String,
    /// The Reynolds number the table was made at (informational).
    pub re: f64,
    /// The Mach number the table was made at (informational).
    pub mach: f64,
    cl: Akima,
    cd: Akima,
}

impl AirfoilTable {
    /// A table from angles \[rad\] and coefficients.
    pub fn new(alpha: &[f64], cl: &[f64], cd: &[f64]) -> Result<Self, AirfoilTableError> {
        Ok(Self {
            info: String::new(),
            re: 0.0,
            mach: 0.0,
            cl: Akima::new(alpha, cl)?,
            cd: Akima::new(alpha, cd)?,
        })
    }

    /// Reads a CCBlade-format file.
    pub fn from_file(path: impl AsRef<Path>, unit: AngleUnit) -> Result<Self, AirfoilTableError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| AirfoilTableError::Io {
            path: path.display().to_string(),
            source,
        })?;
        Self::parse(&text, unit)
    }

    /// Parses the text of a CCBlade-format file.
    pub fn parse(text: &str, unit: AngleUnit) -> Result<Self, AirfoilTableError> {
        let mut lines = text.lines().enumerate();
        let info = lines.next().map(|(_, l)| l.trim().to_string());
        let info = info.ok_or_else(|| parse_error(0, "empty file"))?;
        let re = header_number(lines.next(), 2, "Reynolds number")?;
        let mach = header_number(lines.next(), 3, "Mach number")?;
        let (mut alpha, mut cl, mut cd) = (Vec::new(), Vec::new(), Vec::new());
        for (i, line) in lines {
            let fields: Vec<&str> = line.split_whitespace().collect();
            if fields.is_empty() {
                continue;
            }
            if fields.len() < 3 {
                return Err(parse_error(i, "expected `alpha cl cd`"));
            }
            let value = |k: usize| {
                fields[k]
                    .parse::<f64>()
                    .map_err(|e| parse_error(i, &format!("`{}`: {e}", fields[k])))
            };
            let a = value(0)?;
            alpha.push(match unit {
                AngleUnit::Radians => a,
                AngleUnit::Degrees => a.to_radians(),
            });
            cl.push(value(1)?);
            cd.push(value(2)?);
        }
        let mut table = Self::new(&alpha, &cl, &cd)?;
        table.info = info;
        table.re = re;
        table.mach = mach;
        Ok(table)
    }

    /// The tabulated angles of attack \[rad\].
    pub fn alpha(&self) -> &[f64] {
        self.cl.knots()
    }
}

impl Airfoil for AirfoilTable {
    fn coefficients<S: BemScalar>(&self, alpha: S, _re: S, _mach: S) -> (S, S) {
        (
            self.cl.eval_extrapolating(alpha),
            self.cd.eval_extrapolating(alpha),
        )
    }
}

fn parse_error(index: usize, message: &str) -> AirfoilTableError {
    AirfoilTableError::Parse {
        line: index + 1,
        message: message.to_string(),
    }
}

fn header_number(
    line: Option<(usize, &str)>,
    number: usize,
    what: &str,
) -> Result<f64, AirfoilTableError> {
    let (i, text) = line.ok_or_else(|| parse_error(number - 1, &format!("missing {what}")))?;
    let first = text.split_whitespace().next().unwrap_or("");
    first
        .parse::<f64>()
        .map_err(|e| parse_error(i, &format!("{what} `{first}`: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_degrees_and_interpolates() {
        let text = "test\n1e6\n0.1\n-10 -1.0 0.02 0\n0 0.0 0.01 0\n\n10 1.0 0.02\n20 1.2 0.1\n";
        let t = AirfoilTable::parse(text, AngleUnit::Degrees).unwrap();
        assert_eq!(t.info, "test");
        assert_eq!((t.re, t.mach), (1e6, 0.1));
        assert_eq!(t.alpha().len(), 4);
        let (cl, cd) = t.coefficients(10f64.to_radians(), 0.0, 0.0);
        assert!((cl - 1.0).abs() < 1e-14 && (cd - 0.02).abs() < 1e-14);
    }

    #[test]
    fn reports_bad_files() {
        assert!(AirfoilTable::parse("", AngleUnit::Radians).is_err());
        assert!(AirfoilTable::parse("x\nRe\n0\n", AngleUnit::Radians).is_err());
        let short = AirfoilTable::parse("x\n1\n0\n0 1\n", AngleUnit::Radians);
        assert!(matches!(
            short,
            Err(AirfoilTableError::Parse { line: 4, .. })
        ));
        let one_row = AirfoilTable::parse("x\n1\n0\n0 1 0.1\n", AngleUnit::Radians);
        assert!(matches!(one_row, Err(AirfoilTableError::Spline(_))));
        let missing = AirfoilTable::from_file("/nonexistent/table.dat", AngleUnit::Radians);
        assert!(matches!(missing, Err(AirfoilTableError::Io { .. })));
    }
}
