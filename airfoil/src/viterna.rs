//! Viterna–Corrigan extrapolation of a polar to ±180°.
//!
//! Beyond a stall point `(α_s, cl_s, cd_s)` the post-stall flat-plate model
//!
//! `cl = A1·sin 2α + A2·cos²α / sin α`,  `cd = B1·sin²α + B2·cos α`
//!
//! is used, with `B1 = CDmax`, `A1 = B1/2`,
//! `A2 = (cl_s − CDmax·sin α_s·cos α_s)·sin α_s / cos²α_s` and
//! `B2 = (cd_s − CDmax·sin²α_s) / cos α_s`. These coefficients make the model
//! pass exactly through the stall point, so values are continuous where the
//! table hands over to the model. Each side has its own stall point: the
//! positive one for `α ≥ α_s+` and the negative one for `α ≤ α_s−`.
//!
//! Beyond ±90° the model is mirrored (an airfoil flying backwards):
//! for `α > 90°` the lift is multiplied by −0.7 with the signs of `A1` and
//! `B2` flipped, for `α < −90°` it is multiplied by 0.7 with the signs of
//! `A2` and `B2` flipped. Equivalently `cl(α) = −0.7·cl_V(π − α)`,
//! `cd(α) = cd_V(π − α)` on the positive side and
//! `cl(α) = −0.7·cl_V(−π − α)`, `cd(α) = cd_V(−π − α)` on the negative side.
//! Near ±180° the lift is replaced by a straight line to zero:
//! `cl = 0.7·cl_s+·(α − π)/α_s+` for `α ≥ π − α_s+` and
//! `cl = 0.7·cl_s−·(α + π)/α_s−` for `α ≤ −π − α_s−`, which meets the
//! mirrored curve continuously. At ±90° `cl = 0` and `cd = CDmax` on both
//! sides of the fold. Finally `cd` is floored at `cd_min` (1e-4 by default).
//!
//! `CDmax` is `1.11 + 0.018·AR` for a blade of aspect ratio `AR` (AirfoilPrep;
//! CCBlade.jl takes `AR = 1/(c/R at 75 % radius)`), or a given value; either
//! way it is raised to the largest `cd` of the table, as AirfoilPrep does.
//!
//! Written from the project's `reference/bem/METHOD.md` §6 ("Viterna").
//! Where this module differs from CCBlade.jl's `viterna` (the stall point is
//! where the model starts, so table points past it are replaced; the new
//! angles are laid out in three segments per side) see [`extrapolate`].

use std::f64::consts::{FRAC_PI_2, PI};

use crate::error::{require_finite, require_positive, PolarError, Result};
use crate::table::PolarTable;

/// Factor applied to the mirrored lift beyond ±90° (0.7).
const BACKWARD_LIFT_FACTOR: f64 = 0.7;

/// Where the maximum drag coefficient comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CdMax {
    /// From the blade aspect ratio: `CDmax = 1.11 + 0.018·AR`.
    AspectRatio(f64),
    /// A given value.
    Value(f64),
}

impl CdMax {
    /// The model's `CDmax` before it is raised to the table's largest `cd`.
    pub fn value(&self) -> Result<f64> {
        match *self {
            Self::AspectRatio(ar) => Ok(1.11 + 0.018 * require_positive(ar, "aspect ratio")?),
            Self::Value(v) => require_positive(v, "CDmax"),
        }
    }
}

/// How the two stall points (where the model takes over) are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StallSelection {
    /// Positive stall at the largest `cl` of the table, negative stall at the
    /// smallest `cl` among the angles below it (CCBlade.jl's choice). Table
    /// points beyond the stall points are replaced by the model.
    MaxLift,
    /// The first and last table points (AirfoilPrep.py's choice): all table
    /// data is kept and the model starts where the data ends.
    TableEnds,
}

/// Settings of the extrapolation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViternaOptions {
    /// Source of `CDmax`.
    pub cd_max: CdMax,
    /// Choice of the stall points.
    pub stall: StallSelection,
    /// New angles per segment; each side has three segments
    /// (see [`extrapolation_grid`]). AirfoilPrep's default is 15.
    pub nalpha: usize,
    /// Floor applied to every drag coefficient (1e-4 in CCBlade.jl).
    pub cd_min: f64,
}

impl ViternaOptions {
    /// Options with [`StallSelection::MaxLift`], `nalpha = 15`, `cd_min = 1e-4`.
    pub fn new(cd_max: CdMax) -> Self {
        Self {
            cd_max,
            stall: StallSelection::MaxLift,
            nalpha: 15,
            cd_min: 1e-4,
        }
    }
}

/// A point of the polar where the model is matched to the data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StallPoint {
    /// Angle of attack, radians.
    pub alpha: f64,
    /// Lift coefficient there.
    pub cl: f64,
    /// Drag coefficient there.
    pub cd: f64,
}

/// Viterna coefficients for one side.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Side {
    stall: StallPoint,
    a1: f64,
    a2: f64,
    b1: f64,
    b2: f64,
}

impl Side {
    fn new(stall: StallPoint, cd_max: f64) -> Self {
        let (s, c) = stall.alpha.sin_cos();
        Self {
            stall,
            a1: 0.5 * cd_max,
            a2: (stall.cl - cd_max * s * c) * s / (c * c),
            b1: cd_max,
            b2: (stall.cd - cd_max * s * s) / c,
        }
    }

    /// Lift and drag of the unmirrored model with sign flips `fa1`, `fa2`,
    /// `fb2` on `A1`, `A2`, `B2`.
    fn model(&self, alpha: f64, fa1: f64, fa2: f64, fb2: f64) -> (f64, f64) {
        let (s, c) = alpha.sin_cos();
        let cl = fa1 * self.a1 * 2.0 * s * c + fa2 * self.a2 * c * c / s;
        let cd = self.b1 * s * s + fb2 * self.b2 * c;
        (cl, cd)
    }
}

/// The fitted post-stall model for both sides of a polar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viterna {
    positive: Side,
    negative: Side,
    cd_max: f64,
    cd_min: f64,
}

impl Viterna {
    /// Fits the model to given stall points.
    ///
    /// Requires `−90° < negative.alpha < 0 < positive.alpha < 90°`, finite
    /// stall values, `cd_max > 0` and `cd_min ≥ 0`.
    pub fn new(
        positive: StallPoint,
        negative: StallPoint,
        cd_max: f64,
        cd_min: f64,
    ) -> Result<Self> {
        for (p, name) in [(positive, "positive"), (negative, "negative")] {
            require_finite(p.alpha, &format!("{name} stall angle"))?;
            require_finite(p.cl, &format!("{name} stall cl"))?;
            require_finite(p.cd, &format!("{name} stall cd"))?;
        }
        if !(positive.alpha > 0.0 && positive.alpha < FRAC_PI_2) {
            return Err(PolarError::invalid(format!(
                "Viterna: positive stall angle must lie in (0, π/2), got {} rad",
                positive.alpha
            )));
        }
        if !(negative.alpha < 0.0 && negative.alpha > -FRAC_PI_2) {
            return Err(PolarError::invalid(format!(
                "Viterna: negative stall angle must lie in (−π/2, 0), got {} rad; \
                 the table must reach below its negative stall",
                negative.alpha
            )));
        }
        require_positive(cd_max, "CDmax")?;
        if !(cd_min.is_finite() && cd_min >= 0.0) {
            return Err(PolarError::invalid(format!(
                "cd_min must be finite and non-negative, got {cd_min}"
            )));
        }
        Ok(Self {
            positive: Side::new(positive, cd_max),
            negative: Side::new(negative, cd_max),
            cd_max,
            cd_min,
        })
    }

    /// Chooses the stall points and `CDmax` from a table as `options` say.
    pub fn from_table(table: &PolarTable, options: &ViternaOptions) -> Result<Self> {
        let (alpha, cl, cd) = (table.alpha(), table.cl(), table.cd());
        let table_cd_max = cd.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let cd_max = options.cd_max.value()?.max(table_cd_max);
        let (i_pos, i_neg) = match options.stall {
            StallSelection::TableEnds => (alpha.len() - 1, 0),
            StallSelection::MaxLift => {
                let i_pos = argmax(cl);
                if i_pos == 0 {
                    return Err(PolarError::invalid(
                        "Viterna: the largest cl is at the first table angle, \
                         so there is no negative stall below it",
                    ));
                }
                let i_neg = argmax(&cl[..i_pos].iter().map(|v| -v).collect::<Vec<_>>());
                (i_pos, i_neg)
            }
        };
        let point = |i: usize| StallPoint {
            alpha: alpha[i],
            cl: cl[i],
            cd: cd[i],
        };
        Self::new(point(i_pos), point(i_neg), cd_max, options.cd_min)
    }

    /// `CDmax` used by the model.
    pub fn cd_max(&self) -> f64 {
        self.cd_max
    }

    /// The positive stall point.
    pub fn positive_stall(&self) -> StallPoint {
        self.positive.stall
    }

    /// The negative stall point.
    pub fn negative_stall(&self) -> StallPoint {
        self.negative.stall
    }

    /// Model `(cl, cd)` at `alpha` (radians) in `[−π, α_s−] ∪ [α_s+, π]`.
    ///
    /// Errors between the stall points (that range belongs to the table) and
    /// beyond ±π.
    pub fn coefficients(&self, alpha: f64) -> Result<(f64, f64)> {
        require_finite(alpha, "alpha")?;
        let (pos, neg) = (&self.positive, &self.negative);
        let (cl, cd) = if alpha >= pos.stall.alpha && alpha <= PI {
            if alpha <= FRAC_PI_2 {
                pos.model(alpha, 1.0, 1.0, 1.0)
            } else {
                let (cl, cd) = pos.model(alpha, -1.0, 1.0, -1.0);
                let cl = if alpha >= PI - pos.stall.alpha {
                    BACKWARD_LIFT_FACTOR * pos.stall.cl * (alpha - PI) / pos.stall.alpha
                } else {
                    -BACKWARD_LIFT_FACTOR * cl
                };
                (cl, cd)
            }
        } else if alpha <= neg.stall.alpha && alpha >= -PI {
            if alpha >= -FRAC_PI_2 {
                neg.model(alpha, 1.0, 1.0, 1.0)
            } else {
                let (cl, cd) = neg.model(alpha, 1.0, -1.0, -1.0);
                let cl = if alpha <= -PI - neg.stall.alpha {
                    BACKWARD_LIFT_FACTOR * neg.stall.cl * (alpha + PI) / neg.stall.alpha
                } else {
                    BACKWARD_LIFT_FACTOR * cl
                };
                (cl, cd)
            }
        } else {
            return Err(PolarError::invalid(format!(
                "Viterna model evaluated at {alpha} rad, outside [−π, {}] ∪ [{}, π]",
                neg.stall.alpha, pos.stall.alpha
            )));
        };
        Ok((cl, cd.max(self.cd_min)))
    }
}

/// Index of the largest value (first one on ties).
fn argmax(v: &[f64]) -> usize {
    let mut best = 0;
    for (i, &x) in v.iter().enumerate() {
        if x > v[best] {
            best = i;
        }
    }
    best
}

/// The angles of an extrapolated table: the table's own angles plus
/// `3·nalpha` new ones on each side, without duplicates.
///
/// With table ends `α_lo < 0 < α_hi` (both within ±90°) the positive side
/// gets `nalpha` equal steps on each of `(α_hi, 90°]`, `(90°, 180° − α_hi]`
/// and `(180° − α_hi, 180°]`, and the negative side the mirror image on
/// `[−180°, −180° − α_lo)`, `[−180° − α_lo, −90°)` and `[−90°, α_lo)`. The
/// segment ends ±90°, ±180° and `±180° ∓ α` are grid points, so `cd = CDmax`
/// at ±90° is a node value, and with [`StallSelection::TableEnds`] so is the
/// start of the linear lift near ±180°. The grid depends only on the table
/// angles, so tables sharing angles get the same extrapolated angles.
pub fn extrapolation_grid(table_alpha: &[f64], nalpha: usize) -> Result<Vec<f64>> {
    if nalpha == 0 {
        return Err(PolarError::invalid("Viterna: nalpha must be at least 1"));
    }
    let (lo, hi) = match (table_alpha.first(), table_alpha.last()) {
        (Some(&lo), Some(&hi)) => (lo, hi),
        _ => return Err(PolarError::invalid("Viterna: empty table")),
    };
    if !(lo > -FRAC_PI_2 && lo < 0.0 && hi > 0.0 && hi < FRAC_PI_2) {
        return Err(PolarError::invalid(format!(
            "Viterna: the table must start in (−90°, 0) and end in (0, 90°), \
             got [{lo}, {hi}] rad"
        )));
    }
    let n = nalpha as f64;
    let mut grid = Vec::with_capacity(table_alpha.len() + 6 * nalpha);
    // Negative side, each segment [start, end): start included.
    for (start, end) in [(-PI, -PI - lo), (-PI - lo, -FRAC_PI_2), (-FRAC_PI_2, lo)] {
        grid.extend((0..nalpha).map(|k| start + (end - start) * k as f64 / n));
    }
    grid.extend_from_slice(table_alpha);
    // Positive side, each segment (start, end]: end set exactly.
    for (start, end) in [(hi, FRAC_PI_2), (FRAC_PI_2, PI - hi), (PI - hi, PI)] {
        grid.extend((1..nalpha).map(|k| start + (end - start) * k as f64 / n));
        grid.push(end);
    }
    Ok(grid)
}

/// Extends a polar to ±180° with the Viterna–Corrigan model.
///
/// The angles are [`extrapolation_grid`]`(table.alpha(), options.nalpha)`.
/// Table points from the negative to the positive stall point (inclusive)
/// keep their values; every other angle, including table points beyond the
/// stall points under [`StallSelection::MaxLift`], takes the model value.
/// The model passes through the stall points, so the result is continuous
/// there. (CCBlade.jl instead keeps the whole table and starts the model at
/// the table ends with stall-point coefficients, which leaves a jump when
/// the table extends past stall.) Every `cd` is finally floored at
/// `options.cd_min`.
pub fn extrapolate(table: &PolarTable, options: &ViternaOptions) -> Result<PolarTable> {
    let model = Viterna::from_table(table, options)?;
    let grid = extrapolation_grid(table.alpha(), options.nalpha)?;
    let (lo, hi) = (model.negative_stall().alpha, model.positive_stall().alpha);
    let offset = 3 * options.nalpha;
    let mut cl = Vec::with_capacity(grid.len());
    let mut cd = Vec::with_capacity(grid.len());
    for (k, &alpha) in grid.iter().enumerate() {
        let is_table = k >= offset && k < offset + table.len();
        let (l, d) = if is_table && alpha >= lo && alpha <= hi {
            (table.cl()[k - offset], table.cd()[k - offset])
        } else {
            model.coefficients(alpha)?
        };
        cl.push(l);
        cd.push(d.max(options.cd_min));
    }
    PolarTable::new(grid, cl, cd)
}
