//! The airfoil polar used by a BEM solver: raw rows → optional rotational
//! correction → extrapolation to ±180° → C¹ spline in (α, Re).

use std::f64::consts::PI;

use crate::error::{PolarError, Result};
use crate::linear_lift::{fit_linear_range, LinearFitRange};
use crate::rotational::{BladeStation, DuSeligConstants, DuSeligEggers};
use crate::scalar::Scalar;
use crate::spline2d::{Spline2D, ALPHA_TOLERANCE};
use crate::table::PolarTable;
use crate::viterna::{extrapolate, ViternaOptions};

/// Largest difference (radians) between the angles of two Reynolds-number
/// rows that still counts as "the same grid point".
const COMMON_GRID_TOLERANCE: f64 = 1e-9;

/// One line of an XFOIL-like polar file set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolarRow {
    /// Reynolds number (> 0).
    pub re: f64,
    /// Angle of attack, **radians**.
    pub alpha: f64,
    /// Lift coefficient.
    pub cl: f64,
    /// Drag coefficient.
    pub cd: f64,
}

/// Settings of the Du–Selig/Eggers correction applied to every
/// Reynolds-number row before extrapolation (with φ = α, as AirfoilPrep
/// does). The lift line is fitted to each row separately.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotationSettings {
    /// Blade station the corrected polar is for.
    pub station: BladeStation<f64>,
    /// Model constants `a`, `b`, `d`.
    pub constants: DuSeligConstants,
    /// Points used to fit the lift slope and zero-lift angle of each row.
    pub lift_fit: LinearFitRange,
}

impl RotationSettings {
    /// Paper constants (`a = b = d = 1`) and the default fit window
    /// (−2° … first point past 5°).
    pub fn new(station: BladeStation<f64>) -> Self {
        Self {
            station,
            constants: DuSeligConstants::default(),
            lift_fit: LinearFitRange::default(),
        }
    }
}

/// How the rows reach ±180°.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Extrapolation {
    /// Viterna–Corrigan extrapolation of every row.
    Viterna(ViternaOptions),
    /// The rows already span [−π, π] (for example a pre-processed file).
    AlreadyExtended,
}

/// What to do between the raw rows and the spline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolarOptions {
    /// Rotational correction, if any.
    pub rotation: Option<RotationSettings>,
    /// Extrapolation to ±180°.
    pub extrapolation: Extrapolation,
}

/// Lift and drag of an airfoil as smooth functions of angle of attack and
/// Reynolds number, covering α ∈ [−π, π].
///
/// ```
/// use num_dual::Dual64;
/// use solstice_airfoil::{CdMax, Extrapolation, Polar, PolarOptions, PolarRow, ViternaOptions};
///
/// // Two Reynolds numbers, angles −10° … 16° in 2° steps.
/// let mut rows = Vec::new();
/// for re in [1e5, 1e6] {
///     for k in 0..=13 {
///         let alpha = (-10.0 + 2.0 * k as f64).to_radians();
///         let cl = 6.0 * (alpha + 0.03) - 30.0 * (alpha - 0.2).max(0.0).powi(2);
///         rows.push(PolarRow { re, alpha, cl, cd: 0.01 + 0.5 * alpha * alpha });
///     }
/// }
/// let options = PolarOptions {
///     rotation: None,
///     extrapolation: Extrapolation::Viterna(ViternaOptions::new(CdMax::AspectRatio(8.0))),
/// };
/// let polar = Polar::from_rows(&rows, &options)?;
/// let (cl, cd) = polar.coefficients(0.1, 3e5)?;
/// // dcl/dα with a dual number:
/// let (dcl, _) = polar.coefficients(Dual64::from(0.1).derivative(), Dual64::from(3e5))?;
/// assert!(cl > 0.5 && cd > 0.0 && dcl.eps > 5.0);
/// # Ok::<(), solstice_airfoil::PolarError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Polar {
    tables: Vec<PolarTable>,
    re: Vec<f64>,
    cl: Spline2D,
    cd: Spline2D,
}

impl Polar {
    /// Builds the polar from rows `(Re, α, cl, cd)` that lie on a common
    /// grid: every Reynolds number must have the same set of angles. Row
    /// order does not matter.
    pub fn from_rows(rows: &[PolarRow], options: &PolarOptions) -> Result<Self> {
        let (re, tables) = group_rows(rows)?;
        Self::from_tables(&re, tables, options)
    }

    /// Builds the polar from one table per Reynolds number (`re` strictly
    /// increasing); all tables must share their angles.
    pub fn from_tables(
        re: &[f64],
        tables: Vec<PolarTable>,
        options: &PolarOptions,
    ) -> Result<Self> {
        if tables.len() != re.len() || tables.is_empty() {
            return Err(PolarError::invalid(format!(
                "need one table per Reynolds number, got {} tables for {} Reynolds numbers",
                tables.len(),
                re.len()
            )));
        }
        check_common_angles(&tables)?;
        // Snap every row onto the angles of the first one.
        let first = tables[0].alpha().to_vec();
        let tables = tables
            .iter()
            .map(|t| PolarTable::new(first.clone(), t.cl().to_vec(), t.cd().to_vec()))
            .collect::<Result<Vec<_>>>()?;
        let mut processed = Vec::with_capacity(tables.len());
        for (table, &r) in tables.iter().zip(re) {
            let context = |e: PolarError| match e {
                PolarError::InvalidInput(m) => PolarError::invalid(format!("Re = {r}: {m}")),
                other => other,
            };
            processed.push(process(table, options).map_err(context)?);
        }
        let alpha = processed[0].alpha().to_vec();
        // The processing is deterministic in the angles, so rows agree exactly.
        if processed.iter().any(|t| t.alpha() != alpha.as_slice()) {
            return Err(PolarError::invalid(
                "processed rows ended up on different angle grids",
            ));
        }
        if alpha[0] > -PI + ALPHA_TOLERANCE || alpha[alpha.len() - 1] < PI - ALPHA_TOLERANCE {
            return Err(PolarError::invalid(format!(
                "the polar must span [−π, π] after extrapolation, but spans [{}, {}] rad",
                alpha[0],
                alpha[alpha.len() - 1]
            )));
        }
        let cl_rows: Vec<&[f64]> = processed.iter().map(|t| t.cl()).collect();
        let cd_rows: Vec<&[f64]> = processed.iter().map(|t| t.cd()).collect();
        let cl = Spline2D::new(&alpha, re, &cl_rows)?;
        let cd = Spline2D::new(&alpha, re, &cd_rows)?;
        Ok(Self {
            tables: processed,
            re: re.to_vec(),
            cl,
            cd,
        })
    }

    /// `(cl, cd)` at angle of attack `alpha` (radians, within [−π, π]) and
    /// Reynolds number `re` (clamped to the tabulated range). Exact
    /// derivatives come with dual-number arguments.
    pub fn coefficients<S: Scalar>(&self, alpha: S, re: S) -> Result<(S, S)> {
        Ok((self.cl.eval(alpha, re)?, self.cd.eval(alpha, re)?))
    }

    /// The corrected, extrapolated table of each Reynolds number.
    pub fn tables(&self) -> &[PolarTable] {
        &self.tables
    }

    /// The tabulated Reynolds numbers, increasing.
    pub fn reynolds(&self) -> &[f64] {
        &self.re
    }
}

/// Rotational correction and extrapolation of one row.
fn process(table: &PolarTable, options: &PolarOptions) -> Result<PolarTable> {
    let corrected = match &options.rotation {
        Some(rot) => {
            let lift = fit_linear_range(table.alpha(), table.cl(), rot.lift_fit)?;
            DuSeligEggers::with_constants(rot.constants, lift)?
                .correct_table(&rot.station, table)?
        }
        None => table.clone(),
    };
    match &options.extrapolation {
        Extrapolation::Viterna(v) => extrapolate(&corrected, v),
        Extrapolation::AlreadyExtended => Ok(corrected),
    }
}

/// Splits rows by Reynolds number (increasing) into tables sorted by angle.
fn group_rows(rows: &[PolarRow]) -> Result<(Vec<f64>, Vec<PolarTable>)> {
    if let Some((i, r)) = rows.iter().enumerate().find(|(_, r)| {
        !(r.re.is_finite()
            && r.re > 0.0
            && r.alpha.is_finite()
            && r.cl.is_finite()
            && r.cd.is_finite())
    }) {
        return Err(PolarError::invalid(format!(
            "row {i} is not finite or has Re ≤ 0: Re = {}, alpha = {}, cl = {}, cd = {}",
            r.re, r.alpha, r.cl, r.cd
        )));
    }
    let mut sorted = rows.to_vec();
    sorted.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.alpha.total_cmp(&b.alpha)));
    let mut re = Vec::new();
    let mut tables = Vec::new();
    for group in sorted.chunk_by(|a, b| a.re == b.re) {
        let alpha = group.iter().map(|r| r.alpha).collect();
        let cl = group.iter().map(|r| r.cl).collect();
        let cd = group.iter().map(|r| r.cd).collect();
        let r = group[0].re;
        let table = PolarTable::new(alpha, cl, cd).map_err(|e| match e {
            PolarError::InvalidInput(m) => PolarError::invalid(format!("Re = {r}: {m}")),
            other => other,
        })?;
        re.push(r);
        tables.push(table);
    }
    if tables.is_empty() {
        return Err(PolarError::invalid("no polar rows given"));
    }
    Ok((re, tables))
}

/// Checks that all tables have the same angles (to round-off).
fn check_common_angles(tables: &[PolarTable]) -> Result<()> {
    let first = tables[0].alpha();
    for (j, t) in tables.iter().enumerate().skip(1) {
        let same = t.len() == first.len()
            && t.alpha()
                .iter()
                .zip(first)
                .all(|(a, b)| (a - b).abs() <= COMMON_GRID_TOLERANCE);
        if !same {
            return Err(PolarError::invalid(format!(
                "Reynolds-number row {j} does not share the angle grid of row 0 \
                 ({} vs {} angles); fill missing points first",
                t.len(),
                first.len()
            )));
        }
    }
    Ok(())
}
