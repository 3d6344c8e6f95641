//! Design variables, objective and constraints resolved against the model, with bounds and
//! scaling in the variables' own units.

use crate::error::{Location, SetupError};
use crate::model::{unit_conversion, Model, VarRef};
use crate::spec::{ProblemSpec, Values};
use crate::yaml::SourceMap;

/// A design variable.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignTarget {
    /// As written.
    pub name: String,
    /// Where it lives.
    pub var: VarRef,
    /// Lower bounds (−∞ for none).
    pub lower: Vec<f64>,
    /// Upper bounds (+∞ for none).
    pub upper: Vec<f64>,
    /// Starting values, if given.
    pub initial: Option<Vec<f64>>,
    /// Scaling multiplier per element.
    pub scaler: Vec<f64>,
    /// Scaling offset per element.
    pub adder: Vec<f64>,
}

/// The objective.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectiveTarget {
    /// As written.
    pub name: String,
    /// Where it lives (one element).
    pub var: VarRef,
    /// Scaling multiplier.
    pub scaler: f64,
    /// Maximize instead of minimize.
    pub maximize: bool,
}

/// A constraint.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintTarget {
    /// As written.
    pub name: String,
    /// Where it lives.
    pub var: VarRef,
    /// Lower bounds (−∞ for none).
    pub lower: Vec<f64>,
    /// Upper bounds (+∞ for none).
    pub upper: Vec<f64>,
    /// Scaling multiplier per element.
    pub scaler: Vec<f64>,
    /// Scaling offset per element, added before the multiplier (`−ref0`).
    pub adder: Vec<f64>,
}

/// Everything a driver optimizes over.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Targets {
    /// Design variables, in YAML order.
    pub design: Vec<DesignTarget>,
    /// The objective.
    pub objective: Option<ObjectiveTarget>,
    /// Constraints, in YAML order.
    pub constraints: Vec<ConstraintTarget>,
}

fn bad(location: Location, message: String) -> SetupError {
    SetupError::Invalid {
        location,
        component: None,
        message,
    }
}

impl Targets {
    /// Resolves the spec's targets against the model.
    pub fn resolve(spec: &ProblemSpec, model: &Model, map: &SourceMap) -> Result<Self, SetupError> {
        Self::resolve_at(spec, model, map, "objective", "constraints")
    }

    /// As [`Targets::resolve`], with the objective and the constraints written at the given
    /// YAML paths (a sub-problem's own, for error locations).
    pub fn resolve_at(
        spec: &ProblemSpec,
        model: &Model,
        map: &SourceMap,
        objective_path: &str,
        constraints_path: &str,
    ) -> Result<Self, SetupError> {
        let core = &model.core;
        let lookup =
            |name: &str, path: &str| core.resolve(name).map_err(|m| bad(map.locate_key(path), m));
        let mut t = Targets::default();
        for (name, d) in &spec.design_variables {
            let here = format!("design_variables.{name}");
            let var = lookup(name, &here)?;
            if var.source >= core.independents {
                return Err(bad(
                    map.locate_key(&here),
                    format!(
                        "`{name}` is the output `{}`; a design variable must be an input that no output feeds",
                        core.sources[var.source].aliases[0]
                    ),
                ));
            }
            let n = var.size;
            let units = core.sources[var.source].units.as_deref();
            let conv = match &d.units {
                Some(u) => unit_conversion(Some(u), units)
                    .map_err(|e| bad(map.locate(&format!("{here}.units")), e))?,
                None => crate::units::Conversion::identity(),
            };
            let expand = |v: &Option<Values>, key: &str, fill: f64, convert: bool| match v {
                None => Ok(vec![fill; n]),
                Some(v) => v
                    .expand(n)
                    .map(|x| {
                        if convert {
                            x.iter().map(|&e| conv.apply(e)).collect()
                        } else {
                            x
                        }
                    })
                    .map_err(|m| {
                        bad(
                            map.locate(&format!("{here}.{key}")),
                            format!("`{name}`: {m}"),
                        )
                    }),
            };
            let lower = expand(&d.lower, "lower", f64::NEG_INFINITY, true)?;
            let upper = expand(&d.upper, "upper", f64::INFINITY, true)?;
            for k in 0..n {
                if lower[k] > upper[k] {
                    return Err(bad(
                        map.locate(&format!("{here}.lower")),
                        format!(
                            "design variable `{name}`: lower bound {} is above upper bound {} (element {k})",
                            lower[k], upper[k]
                        ),
                    ));
                }
            }
            let initial = match &d.initial {
                Some(_) => Some(expand(&d.initial, "initial", 0.0, true)?),
                None => None,
            };
            let (scaler, adder) = scaling(n, &d.scaler, &d.adder, &d.reference, &d.ref0)
                .map_err(|m| bad(map.locate(&here), format!("`{name}`: {m}")))?;
            t.design.push(DesignTarget {
                name: name.clone(),
                var,
                lower,
                upper,
                initial,
                scaler,
                adder,
            });
        }
        if let Some(o) = &spec.objective {
            let o = o.options();
            let var = lookup(&o.name, objective_path)?;
            if var.size != 1 {
                return Err(bad(
                    map.locate(objective_path),
                    format!("the objective `{}` has {} elements; it must be a scalar (use `name[i]` for one element)", o.name, var.size),
                ));
            }
            let scaler = match (o.scaler, o.reference) {
                (Some(s), _) => s,
                (None, Some(r)) if r != 0.0 => 1.0 / r,
                _ => 1.0,
            };
            t.objective = Some(ObjectiveTarget {
                name: o.name.clone(),
                var,
                scaler,
                maximize: o.maximize,
            });
        }
        for (name, c) in &spec.constraints {
            let here = format!("{constraints_path}.{name}");
            let var = lookup(name, &here)?;
            let n = var.size;
            let units = core.sources[var.source].units.as_deref();
            let conv = match &c.units {
                Some(u) => unit_conversion(Some(u), units)
                    .map_err(|e| bad(map.locate(&format!("{here}.units")), e))?,
                None => crate::units::Conversion::identity(),
            };
            let get = |v: &Option<Values>, key: &str, fill: f64| match v {
                None => Ok(vec![fill; n]),
                Some(v) => v
                    .expand(n)
                    .map(|x| x.iter().map(|&e| conv.apply(e)).collect())
                    .map_err(|m| {
                        bad(
                            map.locate(&format!("{here}.{key}")),
                            format!("`{name}`: {m}"),
                        )
                    }),
            };
            let (lower, upper) = if c.equals.is_some() {
                if c.lower.is_some() || c.upper.is_some() {
                    return Err(bad(
                        map.locate(&here),
                        format!("constraint `{name}`: give `equals`, or `lower`/`upper`, not both"),
                    ));
                }
                let e = get(&c.equals, "equals", 0.0)?;
                (e.clone(), e)
            } else {
                (
                    get(&c.lower, "lower", f64::NEG_INFINITY)?,
                    get(&c.upper, "upper", f64::INFINITY)?,
                )
            };
            if c.lower.is_none() && c.upper.is_none() && c.equals.is_none() {
                return Err(bad(
                    map.locate_key(&here),
                    format!("constraint `{name}` has no `lower`, `upper` or `equals`"),
                ));
            }
            if let Some(k) = (0..n).find(|&k| lower[k] > upper[k]) {
                return Err(bad(
                    map.locate(&format!("{here}.lower")),
                    format!(
                        "constraint `{name}`: lower bound {} is above upper bound {} (element {k})",
                        lower[k], upper[k]
                    ),
                ));
            }
            let (scaler, adder) = scaling(n, &c.scaler, &c.adder, &c.reference, &c.ref0)
                .map_err(|m| bad(map.locate(&here), format!("`{name}`: {m}")))?;
            t.constraints.push(ConstraintTarget {
                name: name.clone(),
                var,
                lower,
                upper,
                scaler,
                adder,
            });
        }
        Ok(t)
    }
}

/// `(scaler, adder)` from either form: explicit, or `ref`/`ref0` (scaler = 1/(ref − ref0),
/// adder = −ref0), as OpenMDAO defines them.
pub(crate) fn scaling(
    n: usize,
    scaler: &Option<Values>,
    adder: &Option<Values>,
    reference: &Option<Values>,
    ref0: &Option<Values>,
) -> Result<(Vec<f64>, Vec<f64>), String> {
    if (scaler.is_some() || adder.is_some()) && (reference.is_some() || ref0.is_some()) {
        return Err("give `scaler`/`adder` or `ref`/`ref0`, not both".into());
    }
    let get = |v: &Option<Values>, fill: f64| match v {
        None => Ok(vec![fill; n]),
        Some(v) => v.expand(n),
    };
    if reference.is_some() || ref0.is_some() {
        let r = get(reference, 1.0)?;
        let r0 = get(ref0, 0.0)?;
        let mut s = Vec::with_capacity(n);
        for k in 0..n {
            if r[k] == r0[k] {
                return Err("`ref` and `ref0` must differ".into());
            }
            s.push(1.0 / (r[k] - r0[k]));
        }
        return Ok((s, r0.iter().map(|v| -v).collect()));
    }
    let s = get(scaler, 1.0)?;
    if s.iter().any(|&v| v == 0.0 || !v.is_finite()) {
        return Err("`scaler` must be finite and nonzero".into());
    }
    Ok((s, get(adder, 0.0)?))
}
