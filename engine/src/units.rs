//! Runtime physical units: a unit string such as `kg*m/s^2` or `degF` is parsed into a
//! [`Dimension`] (exponents of eight base quantities) plus an affine map to SI
//! (`SI = scale * value + offset`), so that connections between component variables can be
//! checked and turned into a [`Conversion`] once, at setup, as OpenMDAO does.
//!
//! Grammar: products with `*` or `·`, left-associative quotients with `/` (`kg/m/s` is
//! kg·m⁻¹·s⁻¹), integer powers with `^` or `**` (`m^-2`, `s**2`), parentheses and numeric
//! factors (`1e3*m`); whitespace is ignored; `""`, `"1"`, `"-"` and `"unitless"` are
//! dimensionless. Names are looked up exactly first (`min`, `Pa`, `h`, `cd`, `mi`, `nmi`, `ft`),
//! then as an SI prefix (G, M, k, c, m, u/μ, n) on an SI-named unit (`mm`, `kN`, `ms`, `MPa`).
//! A unit with an offset (`degC`, `degF`) must stand alone. Angle is a base dimension, so `rad`
//! never silently becomes dimensionless and `Hz` (s⁻¹) is not `rad/s`.
//!
//! Why not a crate: `uom` and its kin check units at compile time only. Of the runtime crates,
//! `runtime_units` has no offset temperatures, `gnu-units` is GPL and wraps a C program, and
//! `iridium-units` is a single young 0.1.0 release whose names and rules differ from OpenMDAO's
//! (`T` is tesla, not tonne) and whose errors we would have to wrap anyway. The need is small,
//! so this module is a short table plus a recursive-descent parser.

use std::fmt;

/// Base dimensions: length, mass, time, current, temperature, amount, luminous intensity, angle.
///
/// Each entry is the integer exponent of that base quantity, in that order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Dimension(pub [i32; 8]);

/// Names of the base dimensions, in the index order of [`Dimension`], and the order in which
/// they are printed (the customary M, L, T, ... order).
#[rustfmt::skip]
const DIM_NAMES: [&str; 8] =
    ["length", "mass", "time", "current", "temperature", "amount", "luminous_intensity", "angle"];
const DISPLAY_ORDER: [usize; 8] = [1, 0, 2, 3, 4, 5, 6, 7];

impl Dimension {
    /// True when every exponent is zero.
    pub fn is_dimensionless(&self) -> bool {
        self.0.iter().all(|&e| e == 0)
    }
}

impl fmt::Display for Dimension {
    /// Writes e.g. `mass·length^2·time^-3`, or `dimensionless`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let parts: Vec<String> = DISPLAY_ORDER
            .iter()
            .filter(|&&k| self.0[k] != 0)
            .map(|&k| match self.0[k] {
                1 => DIM_NAMES[k].to_string(),
                e => format!("{}^{e}", DIM_NAMES[k]),
            })
            .collect();
        if parts.is_empty() {
            f.write_str("dimensionless")
        } else {
            f.write_str(&parts.join("·"))
        }
    }
}

/// A parsed unit: its dimension and the affine map to SI, `SI value = scale * value + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    /// Exponents of the base dimensions.
    pub dimension: Dimension,
    /// Multiplier to the coherent SI unit of the same dimension.
    pub scale: f64,
    /// Additive offset in SI units (non-zero only for `degC` and `degF`).
    pub offset: f64,
}

/// Errors from parsing unit strings or converting between them.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum UnitError {
    /// The unit string is malformed.
    #[error("cannot parse unit `{unit}` at character {position}: {message}")]
    Parse {
        /// The whole unit string.
        unit: String,
        /// Character offset (0-based) where the problem was found.
        position: usize,
        /// What was wrong.
        message: String,
    },
    /// A name in the unit string is not a known unit.
    #[error("unknown unit `{name}` in `{unit}`{}", did_you_mean(.suggestions))]
    Unknown {
        /// The whole unit string.
        unit: String,
        /// The name that was not recognised.
        name: String,
        /// Up to three known names close to `name`, best first.
        suggestions: Vec<String>,
    },
    /// The two units have different dimensions.
    #[error("cannot convert `{from}` ({from_dimension}) to `{to}` ({to_dimension})")]
    Incompatible {
        /// The source unit string.
        from: String,
        /// The target unit string.
        to: String,
        /// Dimension of the source, as from [`Unit::dimension_string`].
        from_dimension: String,
        /// Dimension of the target, as from [`Unit::dimension_string`].
        to_dimension: String,
    },
    /// A unit with an offset (`degC`, `degF`) appears in a product, quotient or power.
    #[error(
        "unit `{name}` in `{unit}` has an offset and must stand alone, \
         not in a product, quotient or power (use `K` or `degR` for temperature differences)"
    )]
    OffsetInCompound {
        /// The whole unit string.
        unit: String,
        /// The offending unit name.
        name: String,
    },
}

/// Builds an [`UnitError::Parse`].
fn parse_error(text: &str, position: usize, message: &str) -> UnitError {
    UnitError::Parse {
        unit: text.to_string(),
        position,
        message: message.to_string(),
    }
}

/// Formats the "did you mean" tail of an [`UnitError::Unknown`] message.
fn did_you_mean(suggestions: &[String]) -> String {
    match suggestions {
        [] => String::new(),
        [one] => format!(" (did you mean `{one}`?)"),
        [init @ .., last] => {
            let init: Vec<String> = init.iter().map(|s| format!("`{s}`")).collect();
            format!(" (did you mean {} or `{last}`?)", init.join(", "))
        }
    }
}

const PI: f64 = std::f64::consts::PI;
const LBF: f64 = 4.448_221_615_260_5;
const INCH: f64 = 0.0254;

type Dim = [i32; 8];
const NONE: Dim = [0; 8];
const LENGTH: Dim = [1, 0, 0, 0, 0, 0, 0, 0];
const VOLUME: Dim = [3, 0, 0, 0, 0, 0, 0, 0];
const MASS: Dim = [0, 1, 0, 0, 0, 0, 0, 0];
const TIME: Dim = [0, 0, 1, 0, 0, 0, 0, 0];
const FREQUENCY: Dim = [0, 0, -1, 0, 0, 0, 0, 0];
const CURRENT: Dim = [0, 0, 0, 1, 0, 0, 0, 0];
const CHARGE: Dim = [0, 0, 1, 1, 0, 0, 0, 0];
const VOLTAGE: Dim = [2, 1, -3, -1, 0, 0, 0, 0];
const RESISTANCE: Dim = [2, 1, -3, -2, 0, 0, 0, 0];
const TEMPERATURE: Dim = [0, 0, 0, 0, 1, 0, 0, 0];
const AMOUNT: Dim = [0, 0, 0, 0, 0, 1, 0, 0];
const LUMINOUS: Dim = [0, 0, 0, 0, 0, 0, 1, 0];
const ANGLE: Dim = [0, 0, 0, 0, 0, 0, 0, 1];
const ANGULAR_SPEED: Dim = [0, 0, -1, 0, 0, 0, 0, 1];
const FORCE: Dim = [1, 1, -2, 0, 0, 0, 0, 0];
const PRESSURE: Dim = [-1, 1, -2, 0, 0, 0, 0, 0];
const ENERGY: Dim = [2, 1, -2, 0, 0, 0, 0, 0];
const POWER: Dim = [2, 1, -3, 0, 0, 0, 0, 0];

/// The unit table: name, dimension, scale to SI, offset to SI. Constants are the exact
/// definitions of NIST SP 811 (2008) Appendix B and the SI Brochure (9th ed., 2019).
/// Temperatures: K = C + 273.15, K = (F + 459.67) * 5/9, degR = 5/9 K.
#[rustfmt::skip]
const UNITS: &[(&str, Dim, f64, f64)] = &[
    ("unitless", NONE, 1.0, 0.0),
    ("m", LENGTH, 1.0, 0.0), ("km", LENGTH, 1e3, 0.0), ("cm", LENGTH, 1e-2, 0.0),
    ("mm", LENGTH, 1e-3, 0.0), ("ft", LENGTH, 0.3048, 0.0), ("inch", LENGTH, INCH, 0.0),
    ("in", LENGTH, INCH, 0.0), ("mi", LENGTH, 1609.344, 0.0), ("nmi", LENGTH, 1852.0, 0.0),
    ("L", VOLUME, 1e-3, 0.0),
    ("kg", MASS, 1.0, 0.0), ("g", MASS, 1e-3, 0.0), ("lbm", MASS, 0.453_592_37, 0.0),
    ("t", MASS, 1e3, 0.0),
    ("s", TIME, 1.0, 0.0), ("min", TIME, 60.0, 0.0), ("h", TIME, 3600.0, 0.0),
    ("d", TIME, 86400.0, 0.0), ("Hz", FREQUENCY, 1.0, 0.0),
    ("A", CURRENT, 1.0, 0.0), ("mA", CURRENT, 1e-3, 0.0), ("C", CHARGE, 1.0, 0.0),
    ("Ah", CHARGE, 3600.0, 0.0), ("mAh", CHARGE, 3.6, 0.0), ("V", VOLTAGE, 1.0, 0.0),
    ("ohm", RESISTANCE, 1.0, 0.0), ("Ohm", RESISTANCE, 1.0, 0.0),
    ("K", TEMPERATURE, 1.0, 0.0), ("degC", TEMPERATURE, 1.0, 273.15),
    ("degF", TEMPERATURE, 5.0 / 9.0, 459.67 * 5.0 / 9.0), ("degR", TEMPERATURE, 5.0 / 9.0, 0.0),
    ("mol", AMOUNT, 1.0, 0.0), ("cd", LUMINOUS, 1.0, 0.0),
    ("rad", ANGLE, 1.0, 0.0), ("deg", ANGLE, PI / 180.0, 0.0), ("rev", ANGLE, 2.0 * PI, 0.0),
    ("rpm", ANGULAR_SPEED, 2.0 * PI / 60.0, 0.0),
    ("N", FORCE, 1.0, 0.0), ("kN", FORCE, 1e3, 0.0), ("lbf", FORCE, LBF, 0.0),
    ("Pa", PRESSURE, 1.0, 0.0), ("kPa", PRESSURE, 1e3, 0.0), ("MPa", PRESSURE, 1e6, 0.0),
    ("GPa", PRESSURE, 1e9, 0.0), ("bar", PRESSURE, 1e5, 0.0), ("atm", PRESSURE, 101_325.0, 0.0),
    ("psi", PRESSURE, LBF / (INCH * INCH), 0.0),
    ("J", ENERGY, 1.0, 0.0), ("kJ", ENERGY, 1e3, 0.0), ("MJ", ENERGY, 1e6, 0.0),
    ("Wh", ENERGY, 3600.0, 0.0), ("kWh", ENERGY, 3.6e6, 0.0),
    ("W", POWER, 1.0, 0.0), ("kW", POWER, 1e3, 0.0), ("MW", POWER, 1e6, 0.0),
];

/// SI prefixes accepted in front of the names in [`PREFIXABLE`].
#[rustfmt::skip]
const PREFIXES: &[(&str, f64)] = &[
    ("G", 1e9), ("M", 1e6), ("k", 1e3), ("c", 1e-2), ("m", 1e-3), ("n", 1e-9),
    ("u", 1e-6), ("μ", 1e-6), ("µ", 1e-6), // ASCII u, Greek mu U+03BC, micro sign U+00B5
];

/// SI-named units that take a prefix when the whole name is not itself a table entry.
const PREFIXABLE: &[&str] = &[
    "m", "g", "s", "A", "N", "Pa", "J", "W", "V", "Hz", "ohm", "Ohm", "mol", "L",
];

/// Finds a unit name: exact table entry first, then prefix + prefixable unit.
fn lookup(name: &str) -> Option<(Dim, f64, f64)> {
    let exact = |n: &str| UNITS.iter().find(|u| u.0 == n).map(|u| (u.1, u.2, u.3));
    if let Some(found) = exact(name) {
        return Some(found);
    }
    PREFIXES.iter().find_map(|&(prefix, factor)| {
        let base = name.strip_prefix(prefix)?;
        if !PREFIXABLE.contains(&base) {
            return None;
        }
        exact(base).map(|(dim, scale, _)| (dim, factor * scale, 0.0))
    })
}

/// Edit distance in half-steps: insert/delete/substitute cost 2, a case-only change costs 1.
fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).map(|j| 2 * j).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut cur = vec![2 * (i + 1); b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = if ca == cb {
                0
            } else if ca.to_lowercase().eq(cb.to_lowercase()) {
                1
            } else {
                2
            };
            cur[j + 1] = (prev[j] + sub).min(prev[j + 1] + 2).min(cur[j] + 2);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// Up to three known names within about one edit per three characters of `name`, best first.
fn suggest(name: &str) -> Vec<String> {
    let len = name.chars().count();
    if len > 64 {
        return Vec::new();
    }
    let mut names: Vec<String> = UNITS.iter().map(|u| u.0.to_string()).collect();
    for &(prefix, _) in PREFIXES.iter().filter(|p| p.0 != "μ" && p.0 != "µ") {
        names.extend(PREFIXABLE.iter().map(|base| format!("{prefix}{base}")));
    }
    names.sort();
    names.dedup();
    // Names shorter than three characters only match up to case.
    let limit = if len < 3 { len } else { 2 * (len / 3) };
    let mut scored: Vec<(usize, usize, String)> = names
        .into_iter()
        .map(|n| (distance(name, &n), n.chars().count().abs_diff(len), n))
        .filter(|(d, _, _)| *d <= limit)
        .collect();
    scored.sort();
    scored.into_iter().take(3).map(|(_, _, n)| n).collect()
}

/// A token: a number, a name, or an operator `*` `/` `^` `-` `+` `(` `)` (`**` becomes `^`).
#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Num(f64),
    Name(String),
    Op(char),
}

/// Splits `text` into tokens tagged with their character offsets.
fn tokenize(text: &str) -> Result<Vec<(usize, Tok)>, UnitError> {
    let err = |position: usize, message: &str| parse_error(text, position, message);
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let start = i;
        let c = chars[i];
        i += 1;
        let tok = match c {
            c if c.is_whitespace() => continue,
            '*' if chars.get(i) == Some(&'*') => {
                i += 1;
                Tok::Op('^')
            }
            '*' | '·' | '⋅' => Tok::Op('*'),
            '/' | '^' | '-' | '+' | '(' | ')' => Tok::Op(c),
            c if c.is_ascii_digit() || c == '.' => {
                while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                    i += 1;
                }
                // An exponent only if `e` is followed by a digit, optionally signed.
                if matches!(chars.get(i), Some('e' | 'E')) {
                    let sign = usize::from(matches!(chars.get(i + 1), Some('+' | '-')));
                    if chars.get(i + 1 + sign).is_some_and(char::is_ascii_digit) {
                        i += 1 + sign;
                        while i < chars.len() && chars[i].is_ascii_digit() {
                            i += 1;
                        }
                    }
                }
                let literal: String = chars[start..i].iter().collect();
                match literal.parse::<f64>() {
                    Ok(v) if v.is_finite() => Tok::Num(v),
                    Ok(_) => return Err(err(start, "number out of range")),
                    Err(_) => return Err(err(start, &format!("invalid number `{literal}`"))),
                }
            }
            c if c.is_alphabetic() || c == '_' => {
                while i < chars.len() && (chars[i].is_alphabetic() || chars[i] == '_') {
                    i += 1;
                }
                Tok::Name(chars[start..i].iter().collect())
            }
            other => return Err(err(start, &format!("unexpected character `{other}`"))),
        };
        out.push((start, tok));
    }
    Ok(out)
}

/// Maximum parenthesis nesting, so that hostile input cannot overflow the stack.
const MAX_DEPTH: usize = 32;
/// Maximum magnitude of an exponent.
const MAX_EXPONENT: f64 = 1000.0;

/// Recursive-descent parser over the token list. Values are (dimension, scale); an offset unit
/// is remembered in `offset` and is an error once anything has been `combined` with it.
struct Parser<'a> {
    text: &'a str,
    toks: Vec<(usize, Tok)>,
    pos: usize,
    depth: usize,
    offset: Option<(String, f64)>,
    combined: bool,
}

impl Parser<'_> {
    fn err(&self, message: &str) -> UnitError {
        let end = self.text.chars().count();
        let position = self.toks.get(self.pos).map_or(end, |t| t.0);
        parse_error(self.text, position, message)
    }

    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos).map(|t| &t.1)
    }

    /// `a + k * b`, exponent by exponent, failing on overflow.
    fn add_scaled(&self, a: Dim, b: Dim, k: i32) -> Result<Dim, UnitError> {
        let mut out = a;
        for (o, b) in out.iter_mut().zip(b) {
            let sum = b.checked_mul(k).and_then(|b| o.checked_add(b));
            *o = sum.ok_or_else(|| self.err("exponent overflow"))?;
        }
        Ok(out)
    }

    /// expr := power (('*' | '/') power)*
    fn expr(&mut self) -> Result<(Dim, f64), UnitError> {
        let (mut dim, mut scale) = self.power()?;
        loop {
            let sign = match self.peek() {
                Some(Tok::Op('*')) => 1,
                Some(Tok::Op('/')) => -1,
                _ => return Ok((dim, scale)),
            };
            self.pos += 1;
            let (rhs_dim, rhs_scale) = self.power()?;
            self.combined = true;
            dim = self.add_scaled(dim, rhs_dim, sign)?;
            scale = if sign > 0 {
                scale * rhs_scale
            } else {
                scale / rhs_scale
            };
        }
    }

    /// power := atom (('^' | '**') ('-' | '+')? integer)?
    fn power(&mut self) -> Result<(Dim, f64), UnitError> {
        let (dim, scale) = self.atom()?;
        if self.peek() != Some(&Tok::Op('^')) {
            return Ok((dim, scale));
        }
        self.pos += 1;
        let negative = self.peek() == Some(&Tok::Op('-'));
        if matches!(self.peek(), Some(Tok::Op('-' | '+'))) {
            self.pos += 1;
        }
        let exp = match self.peek() {
            // Exact cast: a whole number no larger than MAX_EXPONENT.
            Some(&Tok::Num(v)) if v.fract() == 0.0 && v <= MAX_EXPONENT => v as i32,
            Some(Tok::Num(_)) => return Err(self.err("exponent must be an integer up to 1000")),
            _ => return Err(self.err("expected an integer exponent")),
        };
        self.pos += 1;
        let exp = if negative { -exp } else { exp };
        self.combined |= exp != 1;
        Ok((self.add_scaled([0; 8], dim, exp)?, scale.powi(exp)))
    }

    /// atom := number | name | '(' expr ')'
    fn atom(&mut self) -> Result<(Dim, f64), UnitError> {
        match self.peek().cloned() {
            Some(Tok::Num(v)) => {
                self.pos += 1;
                Ok(([0; 8], v))
            }
            Some(Tok::Name(name)) => {
                let Some((dim, scale, offset)) = lookup(&name) else {
                    return Err(UnitError::Unknown {
                        unit: self.text.to_string(),
                        suggestions: suggest(&name),
                        name,
                    });
                };
                self.pos += 1;
                if offset != 0.0 {
                    self.combined |= self.offset.is_some();
                    self.offset = Some((name, offset));
                }
                Ok((dim, scale))
            }
            Some(Tok::Op('(')) if self.depth >= MAX_DEPTH => {
                Err(self.err("parentheses nested too deeply"))
            }
            Some(Tok::Op('(')) => {
                self.pos += 1;
                self.depth += 1;
                let inner = self.expr()?;
                self.depth -= 1;
                if self.peek() != Some(&Tok::Op(')')) {
                    return Err(self.err("expected `)`"));
                }
                self.pos += 1;
                Ok(inner)
            }
            Some(_) => Err(self.err("expected a unit name, a number or `(`")),
            None => Err(self.err("unexpected end of unit")),
        }
    }
}

impl Unit {
    /// Parses a unit string; `""`, `"1"`, `"unitless"` and `"-"` are dimensionless.
    ///
    /// Fails with [`UnitError::Parse`] on malformed text or a non-positive/non-finite scale,
    /// [`UnitError::Unknown`] on an unknown name, [`UnitError::OffsetInCompound`] on `J/degC`.
    pub fn parse(text: &str) -> Result<Unit, UnitError> {
        let trimmed = text.trim();
        if trimmed.is_empty() || trimmed == "-" {
            return Ok(Unit::dimensionless());
        }
        let mut parser = Parser {
            text,
            toks: tokenize(text)?,
            pos: 0,
            depth: 0,
            offset: None,
            combined: false,
        };
        let (dim, scale) = parser.expr()?;
        match parser.peek() {
            None => {}
            Some(Tok::Op(')')) => return Err(parser.err("unmatched `)`")),
            Some(_) => return Err(parser.err("expected `*`, `/`, `^` or the end of the unit")),
        }
        let offset = match parser.offset {
            Some((name, _)) if parser.combined => {
                let unit = text.to_string();
                return Err(UnitError::OffsetInCompound { unit, name });
            }
            Some((_, offset)) => offset,
            None => 0.0,
        };
        if !(scale.is_finite() && scale > 0.0) {
            return Err(parse_error(
                text,
                0,
                "scale factor must be finite and positive",
            ));
        }
        Ok(Unit {
            dimension: Dimension(dim),
            scale,
            offset,
        })
    }

    /// The dimensionless unit with scale 1 and no offset.
    pub fn dimensionless() -> Unit {
        Unit {
            dimension: Dimension::default(),
            scale: 1.0,
            offset: 0.0,
        }
    }

    /// True when both units have the same dimension, so one converts to the other.
    pub fn is_compatible(&self, other: &Unit) -> bool {
        self.dimension == other.dimension
    }

    /// The dimension in words, e.g. `length·time^-1`, `mass·length^2·time^-3`, `dimensionless`.
    pub fn dimension_string(&self) -> String {
        self.dimension.to_string()
    }

    /// The conversion from `self` to `target`, or `None` when the dimensions differ.
    pub fn conversion_to(&self, target: &Unit) -> Option<Conversion> {
        self.is_compatible(target).then(|| Conversion {
            factor: self.scale / target.scale,
            shift: (self.offset - target.offset) / target.scale,
        })
    }
}

/// Affine conversion: value_in_target = factor * value_in_source + shift.
///
/// Derivatives convert by `factor` alone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conversion {
    /// Multiplier applied to the source value.
    pub factor: f64,
    /// Added after scaling, in target units (non-zero only between offset temperature units).
    pub shift: f64,
}

impl Conversion {
    /// The conversion that leaves values unchanged.
    pub fn identity() -> Self {
        Conversion {
            factor: 1.0,
            shift: 0.0,
        }
    }

    /// Converts one value from source to target units.
    pub fn apply(&self, v: f64) -> f64 {
        self.factor * v + self.shift
    }

    /// True when the factor is within a few ulps of 1 and the shift within 1e-12 of 0, so the
    /// conversion can be skipped.
    pub fn is_identity(&self) -> bool {
        (self.factor - 1.0).abs() <= 4.0 * f64::EPSILON && self.shift.abs() <= 1e-12
    }
}

/// Converts between two unit strings; Err(Incompatible) names both units and both dimensions.
pub fn conversion(from: &str, to: &str) -> Result<Conversion, UnitError> {
    let source = Unit::parse(from)?;
    let target = Unit::parse(to)?;
    source
        .conversion_to(&target)
        .ok_or_else(|| UnitError::Incompatible {
            from: from.to_string(),
            to: to.to_string(),
            from_dimension: source.dimension_string(),
            to_dimension: target.dimension_string(),
        })
}

#[cfg(test)]
mod tests {
    //! Reference values are the exact definitions of NIST SP 811 (2008), Appendix B.8/B.9
    //! (ft = 0.3048 m, inch = 0.0254 m, lbm = 0.45359237 kg, lbf = 4.4482216152605 N,
    //! psi = 6894.757293168 Pa, kW·h = 3.6e6 J, t_F = 1.8 t_C + 32) and of the SI Brochure,
    //! 9th ed. (2019), Table 8 (min, h, d, degree = π/180 rad) and §2.3.1 (T/K = t/°C + 273.15).
    use super::*;

    fn assert_close(actual: f64, expected: f64, what: &str) {
        let tol = 1e-12 * actual.abs().max(expected.abs());
        assert!(
            (actual - expected).abs() <= tol,
            "{what}: {actual} != {expected}"
        );
    }

    fn dims(text: &str) -> Dim {
        Unit::parse(text).unwrap().dimension.0
    }

    /// (from, to, factor) for scale-only units, whose shift must be exactly 0.
    #[rustfmt::skip]
    const FACTORS: &[(&str, &str, f64)] = &[
        ("ft", "m", 0.3048), ("inch", "m", 0.0254), ("in", "inch", 1.0), ("mi", "km", 1.609344),
        ("nmi", "m", 1852.0), ("lbf", "N", 4.448_221_615_260_5), ("lbm", "kg", 0.453_592_37),
        ("psi", "Pa", 6894.757293168), ("lbf/inch^2", "psi", 1.0), ("atm", "kPa", 101.325),
        ("bar", "Pa", 1e5), ("kW*h", "J", 3.6e6), ("W*h", "kW*h", 1e-3), ("kWh", "MJ", 3.6),
        ("Wh", "W*h", 1.0), ("mAh", "C", 3.6), ("Ah", "A*h", 1.0), ("N*m", "J", 1.0),
        ("V*A", "W", 1.0), ("Ohm", "V/A", 1.0), ("(kg*m)/(s^2)", "N", 1.0),
        ("rpm", "rad/s", 2.0 * PI / 60.0), ("rev/min", "rpm", 1.0), ("deg", "rad", PI / 180.0),
        ("rev", "deg", 360.0), ("Hz", "1/s", 1.0), ("km/h", "m/s", 1.0 / 3.6),
        ("degR", "K", 5.0 / 9.0), ("1e3*m", "km", 1.0), ("(ft)^2", "m^2", 0.3048 * 0.3048),
        ("L", "m^3", 1e-3), ("h", "s", 3600.0), ("d", "h", 24.0), ("t", "kg", 1e3),
        // prefixes: exact entries win (`min` is minutes, not milli-inch)
        ("mm", "m", 1e-3), ("kN", "N", 1e3), ("MPa", "Pa", 1e6), ("min", "s", 60.0),
        ("ms", "s", 1e-3), ("um", "m", 1e-6), ("μm", "nm", 1e3), ("µs", "ns", 1e3),
        ("GW", "MW", 1e3), ("kohm", "ohm", 1e3), ("mg", "kg", 1e-6), ("mmol", "mol", 1e-3),
        ("kHz", "Hz", 1e3), ("cm", "mm", 10.0), ("mL", "L", 1e-3), ("nA", "mA", 1e-6),
    ];

    #[test]
    fn reference_factors() {
        for &(from, to, expected) in FACTORS {
            let c = conversion(from, to).unwrap();
            assert_close(c.factor, expected, &format!("{from} -> {to}"));
            assert_eq!(c.shift, 0.0, "{from} -> {to}");
        }
        assert_eq!(conversion("ft", "m").unwrap().factor, 0.3048);
        assert!(conversion("N*m", "J").unwrap().is_identity());
        assert_eq!(Unit::parse("Ah").unwrap(), Unit::parse("A*h").unwrap());
    }

    #[test]
    fn grammar() {
        assert_eq!(dims("m/s^2"), [1, 0, -2, 0, 0, 0, 0, 0]);
        assert_eq!(dims("m^-2"), [-2, 0, 0, 0, 0, 0, 0, 0]);
        assert_eq!(dims("m^+2"), dims("1/m**-2"));
        assert_eq!(dims("s**2"), [0, 0, 2, 0, 0, 0, 0, 0]);
        assert_eq!(dims("kg/m/s"), [-1, 1, -1, 0, 0, 0, 0, 0]);
        assert_eq!(dims("cd"), LUMINOUS);
        assert_eq!(dims("Pa"), PRESSURE);
        let newton = Unit::parse("N").unwrap();
        assert_eq!(Unit::parse("(kg*m)/(s^2)").unwrap(), newton);
        assert_eq!(Unit::parse(" kg · m / s ^ 2 ").unwrap(), newton);
        let left = Unit::parse("kg/m/s").unwrap();
        assert_eq!(left, Unit::parse("kg*m^-1*s^-1").unwrap());
        // Prefixes apply only to SI-named units.
        assert!(Unit::parse("kft").is_err() && Unit::parse("mdegC").is_err());
    }

    #[test]
    fn temperatures_use_offsets() {
        let c = conversion("degC", "K").unwrap();
        assert_eq!(c.factor, 1.0);
        assert_close(c.shift, 273.15, "degC -> K shift");
        assert_close(
            conversion("K", "degC").unwrap().apply(373.15),
            100.0,
            "K -> degC",
        );
        let f_to_c = conversion("degF", "degC").unwrap();
        assert_close(f_to_c.apply(212.0), 100.0, "212 degF");
        assert!(f_to_c.apply(32.0).abs() < 1e-12);
        let c_to_f = conversion("degC", "degF").unwrap();
        assert_close(c_to_f.apply(100.0), 212.0, "100 degC");
        let f_to_k = conversion("degF", "K").unwrap();
        assert_close(f_to_k.apply(-459.67 + 1.8), 1.0, "degF -> K");
        assert!(conversion("degC", "degC^1").unwrap().is_identity());
        assert!(conversion("(degF)", "degF").unwrap().is_identity());
    }

    #[test]
    fn offsets_are_rejected_in_compounds() {
        for text in [
            "J/degC", "degC*m", "degF^2", "degC^-1", "2*degC", "(degC)/s",
        ] {
            let err = Unit::parse(text).unwrap_err();
            assert!(matches!(err, UnitError::OffsetInCompound { .. }), "{text}");
        }
        let msg = Unit::parse("J/degC").unwrap_err().to_string();
        assert!(msg.contains("`degC`") && msg.contains("`J/degC`"), "{msg}");
        assert!(Unit::parse("J/K").is_ok() && Unit::parse("J/degR").is_ok());
    }

    #[test]
    fn angle_is_a_base_dimension() {
        assert!(conversion("rad", "").is_err());
        assert!(conversion("rad", "m").is_err());
        assert!(conversion("Hz", "rad/s").is_err());
        assert!(conversion("rpm", "Hz").is_err());
    }

    #[test]
    fn dimension_strings() {
        let d = |text: &str| Unit::parse(text).unwrap().dimension_string();
        assert_eq!(d("m/s"), "length·time^-1");
        assert_eq!(d("W"), "mass·length^2·time^-3");
        assert_eq!(d("rpm"), "time^-1·angle");
        assert_eq!(d("mol/cd"), "amount·luminous_intensity^-1");
        assert_eq!(Unit::dimensionless().dimension_string(), "dimensionless");
    }

    #[test]
    fn dimensionless_spellings() {
        for text in ["", "  ", "1", "unitless", "-", "m/m"] {
            let u = Unit::parse(text).unwrap();
            assert!(u.dimension.is_dimensionless() && u.scale == 1.0, "{text}");
        }
        assert!(conversion("", "unitless").unwrap().is_identity());
    }

    #[test]
    fn incompatible_names_both_units_and_dimensions() {
        let err = conversion("kg", "m").unwrap_err();
        assert_eq!(
            err.to_string(),
            "cannot convert `kg` (mass) to `m` (length)"
        );
        assert!(matches!(err, UnitError::Incompatible { .. }));
        assert!(!Unit::parse("N")
            .unwrap()
            .is_compatible(&Unit::parse("J").unwrap()));
    }

    #[test]
    fn unknown_units_suggest() {
        let msg = Unit::parse("kgg/m").unwrap_err().to_string();
        assert_eq!(msg, "unknown unit `kgg` in `kgg/m` (did you mean `kg`?)");
        let suggestions = |text: &str| match Unit::parse(text) {
            Err(UnitError::Unknown { suggestions, .. }) => suggestions,
            other => panic!("{text}: {other:?}"),
        };
        let temp = suggestions("degc");
        assert!(temp.len() <= 3 && temp[0] == "degC", "{temp:?}");
        assert_eq!(suggestions("KG")[0], "kg");
        assert!(suggestions("xyzzyq").is_empty() && suggestions("μ").is_empty());
        let msg = Unit::parse("xyzzyq").unwrap_err().to_string();
        assert_eq!(msg, "unknown unit `xyzzyq` in `xyzzyq`");
    }

    #[test]
    fn garbage_never_panics() {
        let nested = "(".repeat(40) + "m";
        let overflow = "m^1000*".repeat(3) + "m";
        let mut garbage = vec![
            "", "*", "/", "^", "m^", "m^x", "((m", "m)", "kg//m", "1e400*m", "m^2.5", "m^-", "()",
            "m^99999", ")(", "**", "m***2", "0*m", "1e-400*m", "kg m", "2m", ".", "1.2",
        ];
        garbage.extend(["1.2.3", "m^(2", "é", "m#", "μ", &nested, &overflow]);
        for text in garbage {
            let _ = Unit::parse(text);
            let _ = conversion(text, "m");
        }
        for bad in [
            "*", "m^", "m^x", "((m", "m)", "kg//m", "1e400*m", "0*m", "kg m",
        ] {
            let parsed = Unit::parse(bad);
            assert!(matches!(parsed, Err(UnitError::Parse { .. })), "{bad}");
        }
        let deep = "(".repeat(10_000) + "m" + &")".repeat(10_000);
        assert!(Unit::parse(&deep).is_err());
        assert_eq!(dims(&("m*".repeat(5000) + "m"))[0], 5001);
    }

    #[test]
    fn conversion_basics() {
        let id = Conversion::identity();
        assert!(id.is_identity() && id.apply(2.5) == 2.5);
        assert!(!conversion("ft", "m").unwrap().is_identity());
        assert!(!conversion("degC", "K").unwrap().is_identity());
        let kn = Unit::parse("kN").unwrap();
        let conv = kn.conversion_to(&Unit::parse("N").unwrap()).unwrap();
        assert_eq!(conv.factor, 1e3);
        assert!(kn.conversion_to(&Unit::parse("m").unwrap()).is_none());
    }
}
