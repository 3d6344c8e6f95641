//! Scenarios: sub-problems that are whole problem files, for nesting drivers.
//!
//! A scenario is GEMSEO's scenario adapter, or OpenMDAO's `SubmodelComp`, reduced to what a
//! fixed-point scheme needs: a problem file run by whatever driver it names (a receding horizon,
//! a simulation, an `mdf` optimization, another `gauss_seidel`), with values written into it
//! and values read back from its report. The values live in a table of named *quantities*
//! (numbers or lists) that the including file starts with its `quantities:` section.
//!
//! - `set` writes into the scenario's file before it is loaded, by the same dotted paths as
//!   `--set`. A value is a literal, a quantity's name (lists pass whole), or an expression over
//!   quantities in the `expr` language (`fixed_mass + battery_mass`). A quantity that is null
//!   (declared `null`: not known until some scenario gives it) leaves the file's value.
//! - `results` reads quantities from the scenario's report: `metrics.flown_until_s`,
//!   `design_variables.x`, `objective.value`, or a time-series column `timeseries.E_batt`,
//!   optionally reduced by `max`, `min`, `first`, `last`, `sum`, `mean` or `len`, after
//!   `finite` if wanted (`last(finite(timeseries.E_total))`: where a run that stopped got to).
//! - `derived` computes quantities from the others after the results, in order.
//!
//! The nested file is read and checked (its YAML, its keys, the `set` paths) when the including
//! file loads, so a typo is a load error with its location; its model is built when it runs.

use super::report::{Report, TimeSeries};
use super::{Problem, RunOptions};
use crate::error::{suggest, SetupError};
use crate::expr::Expression;
use crate::registry::Registry;
use crate::spec::SubproblemSpec;
use crate::yaml::{load_problem, SourceMap};
use indexmap::IndexMap;
use serde_json::Value;

/// Named values exchanged between scenarios.
pub type Quantities = IndexMap<String, Value>;

/// How deep scenario files may include scenario files (a file that includes itself stops here).
pub const MAX_DEPTH: usize = 8;

thread_local! {
    static DEPTH: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// What `set` writes at one path.
#[derive(Clone, Debug)]
enum SetValue {
    /// Written as given.
    Literal(Value),
    /// A quantity, whole.
    Quantity(String),
    /// An expression over quantities.
    Formula(Expression),
}

/// How a result reduces a list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Reduction {
    Max,
    Min,
    First,
    Last,
    Sum,
    Mean,
    /// The number of entries.
    Len,
    /// The finite entries (a list: the flown part of a trajectory that stopped early).
    Finite,
}

const REDUCTIONS: [(&str, Reduction); 8] = [
    ("max", Reduction::Max),
    ("min", Reduction::Min),
    ("first", Reduction::First),
    ("last", Reduction::Last),
    ("sum", Reduction::Sum),
    ("mean", Reduction::Mean),
    ("len", Reduction::Len),
    ("finite", Reduction::Finite),
];

/// A path into a report, optionally reduced.
#[derive(Clone, Debug)]
struct ResultPath {
    text: String,
    /// Applied innermost first (`max(finite(...))` finds the finite entries, then their max).
    reductions: Vec<Reduction>,
    segments: Vec<String>,
}

/// A resolved scenario.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// The sub-problem's name.
    pub name: String,
    /// The problem file, as the including file's directory resolves it.
    pub file: String,
    set: Vec<(String, SetValue)>,
    results: Vec<(String, ResultPath)>,
    derived: Vec<(String, Expression)>,
}

pub(super) fn parse_formula(name: &str, text: &str) -> Result<Expression, String> {
    Expression::parse(&format!("{name} = {text}")).map_err(|e| e.to_string())
}

fn parse_result(text: &str) -> Result<ResultPath, String> {
    let t = text.trim();
    let mut reductions = Vec::new();
    let mut inner = t;
    while let Some((f, rest)) = inner.split_once('(') {
        let body = rest
            .strip_suffix(')')
            .ok_or_else(|| format!("`{t}` opens a bracket it does not close"))?;
        let r = REDUCTIONS
            .iter()
            .find(|(n, _)| *n == f.trim())
            .map(|&(_, r)| r)
            .ok_or_else(|| {
                format!(
                    "`{}` is not a reduction{}; use one of {}",
                    f.trim(),
                    crate::error::did_you_mean(&suggest(
                        f.trim(),
                        REDUCTIONS.iter().map(|(n, _)| *n)
                    )),
                    REDUCTIONS.map(|(n, _)| n).join(", ")
                )
            })?;
        reductions.push(r);
        inner = body.trim();
    }
    let segments: Vec<String> = inner.split('.').map(str::to_string).collect();
    if segments.iter().any(String::is_empty) {
        return Err(format!("`{inner}` is not a dotted path into a report"));
    }
    const ROOTS: [&str; 8] = [
        "metrics",
        "design_variables",
        "objective",
        "constraints",
        "outputs",
        "timeseries",
        "status",
        "iterations",
    ];
    if !ROOTS.contains(&segments[0].as_str()) {
        return Err(format!(
            "a report has no `{}`{}; results read from {}",
            segments[0],
            crate::error::did_you_mean(&suggest(&segments[0], ROOTS)),
            ROOTS.join(", ")
        ));
    }
    Ok(ResultPath {
        text: t.to_string(),
        reductions,
        segments,
    })
}

/// The numbers of a quantity (a number is a list of one).
pub(super) fn numbers(v: &Value) -> Option<Vec<f64>> {
    match v {
        // JSON has no NaN: a missing number (a horizon never flown) reads as NaN
        Value::Null => Some(vec![f64::NAN]),
        Value::Number(n) => n.as_f64().map(|x| vec![x]),
        Value::Array(items) => items
            .iter()
            .map(|i| match i {
                Value::Null => Some(f64::NAN),
                i => i.as_f64(),
            })
            .collect(),
        _ => None,
    }
}

/// A list of one becomes a number, so that it writes into a scalar option.
fn to_value(x: Vec<f64>) -> Value {
    // whole numbers go as integers, so that they write into counts (`nodes`, `segments`)
    let num = |v: f64| {
        if v.fract() == 0.0 && v.abs() < 9.0e15 {
            Value::Number((v as i64).into())
        } else {
            serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
        }
    };
    if x.len() == 1 {
        num(x[0])
    } else {
        Value::Array(x.into_iter().map(num).collect())
    }
}

/// Evaluates `e` over the quantities.
pub(super) fn evaluate(e: &Expression, q: &Quantities) -> Result<Value, String> {
    let mut args = Vec::new();
    for name in e.inputs() {
        let v = q
            .get(name)
            .ok_or_else(|| format!("`{}` reads `{name}`, which has no value yet", e.text()))?;
        args.push(numbers(v).ok_or_else(|| {
            format!(
                "`{}` reads `{name}`, which is not a number or a list of numbers",
                e.text()
            )
        })?);
    }
    let lens: Vec<usize> = args.iter().map(Vec::len).collect();
    let n = e.result_len(&lens).map_err(|m| m.to_string())?;
    let slices: Vec<&[f64]> = args.iter().map(Vec::as_slice).collect();
    let mut out = vec![0.0; n];
    e.evaluate(&slices, &mut out);
    Ok(to_value(out))
}

impl ResultPath {
    /// Reads the path from a report (as JSON) and its time series.
    fn read(&self, report: &Value, timeseries: Option<&TimeSeries>) -> Result<Value, String> {
        let missing = |at: &str, node: &Value| {
            let keys: Vec<&str> = node
                .as_object()
                .map(|o| o.keys().map(String::as_str).collect())
                .unwrap_or_default();
            format!(
                "`{}`: the report has no `{at}`{}",
                self.text,
                crate::error::did_you_mean(&suggest(at, keys))
            )
        };
        let value = if self.segments[0] == "timeseries" && self.segments.len() == 2 {
            let column = &self.segments[1];
            let ts =
                timeseries.ok_or_else(|| format!("`{}`: the run has no time series", self.text))?;
            let k = ts.columns.iter().position(|c| c == column).ok_or_else(|| {
                format!(
                    "`{}`: the run's time series has no column `{column}`{}",
                    self.text,
                    crate::error::did_you_mean(&suggest(
                        column,
                        ts.columns.iter().map(String::as_str)
                    ))
                )
            })?;
            to_value(ts.rows.iter().map(|r| r[k]).collect())
        } else {
            let mut node = report;
            let mut rest = self.segments.as_slice();
            while let Some((seg, tail)) = rest.split_first() {
                rest = tail;
                node = match node {
                    // a component's own variable is a key with a dot in it (`bins.bins_kept`)
                    Value::Object(o) if !o.contains_key(seg) && !tail.is_empty() => {
                        let joined = std::iter::once(seg.as_str())
                            .chain(tail.iter().map(String::as_str))
                            .collect::<Vec<_>>()
                            .join(".");
                        rest = &[];
                        o.get(&joined).ok_or_else(|| missing(seg, node))?
                    }
                    Value::Object(o) => o.get(seg).ok_or_else(|| missing(seg, node))?,
                    Value::Array(items) => seg
                        .parse::<usize>()
                        .ok()
                        .and_then(|k| items.get(k))
                        .ok_or_else(|| missing(seg, node))?,
                    _ => return Err(missing(seg, node)),
                };
            }
            node.clone()
        };
        if self.reductions.is_empty() {
            return Ok(match numbers(&value) {
                Some(x) => to_value(x),
                None => value,
            });
        }
        let mut x = numbers(&value)
            .ok_or_else(|| format!("`{}` reduces something that is not numbers", self.text))?;
        for &reduction in self.reductions.iter().rev() {
            // an empty list (an event that never happened) has no first, last, extreme or
            // mean: NaN, null in the report, as a number never computed
            if x.is_empty() && !matches!(reduction, Reduction::Len | Reduction::Finite) {
                x = vec![if reduction == Reduction::Sum {
                    0.0
                } else {
                    f64::NAN
                }];
                continue;
            }
            x = match reduction {
                Reduction::Finite => x.into_iter().filter(|v| v.is_finite()).collect(),
                Reduction::Len => vec![x.len() as f64],
                Reduction::Max => vec![x.iter().copied().fold(f64::NEG_INFINITY, f64::max)],
                Reduction::Min => vec![x.iter().copied().fold(f64::INFINITY, f64::min)],
                Reduction::First => vec![x[0]],
                Reduction::Last => vec![x[x.len() - 1]],
                Reduction::Sum => vec![x.iter().sum()],
                Reduction::Mean => vec![x.iter().sum::<f64>() / x.len() as f64],
            };
        }
        Ok(to_value(x))
    }
}

impl Scenario {
    /// Resolves sub-problem `index` of the including file, whose directory anchors the file
    /// name. `known` holds the quantities that have values when this scenario first runs; its
    /// results and derived quantities are added to it.
    pub fn resolve(
        sub: &SubproblemSpec,
        index: usize,
        map: &SourceMap,
        known: &mut Quantities,
    ) -> Result<Self, SetupError> {
        let here = format!("subproblems[{index}]");
        let invalid = |at: &str, message: String| SetupError::Invalid {
            location: map.locate(at),
            component: None,
            message: format!("scenario `{}`: {message}", sub.name),
        };
        let written = sub.problem.clone().unwrap_or_default();
        let file = std::path::Path::new(map.file())
            .parent()
            .map_or_else(|| written.clone().into(), |d| d.join(&written))
            .to_string_lossy()
            .into_owned();
        if !sub.design_variables.is_empty() || sub.objective.is_some() || sub.driver.is_some() {
            return Err(invalid(
                &here,
                "a scenario runs its file as that file says; it takes no design_variables, \
                 objective or driver of its own"
                    .into(),
            ));
        }
        let unknown = |at: &str, name: &str, known: &Quantities| SetupError::Unknown {
            location: map.locate(at),
            what: format!("quantity (scenario `{}`)", sub.name),
            name: name.to_string(),
            suggestions: suggest(name, known.keys().map(String::as_str)),
        };
        let mut set = Vec::new();
        for (path, v) in &sub.set {
            let at = format!("{here}.set.{path}");
            let value = match v {
                Value::String(s) if known.contains_key(s.trim()) => {
                    SetValue::Quantity(s.trim().to_string())
                }
                Value::String(s) => {
                    let e = parse_formula("set", s).map_err(|m| invalid(&at, m))?;
                    if let Some(name) = e.inputs().iter().find(|n| !known.contains_key(*n)) {
                        return Err(unknown(&at, name, known));
                    }
                    SetValue::Formula(e)
                }
                other => SetValue::Literal(other.clone()),
            };
            set.push((path.clone(), value));
        }
        let mut results = Vec::new();
        for (name, path) in &sub.results {
            let at = format!("{here}.results.{name}");
            let r = parse_result(path).map_err(|m| invalid(&at, m))?;
            known.insert(name.clone(), Value::Null);
            results.push((name.clone(), r));
        }
        let mut derived = Vec::new();
        for (name, text) in &sub.derived {
            let at = format!("{here}.derived.{name}");
            let e = parse_formula(name, text).map_err(|m| invalid(&at, m))?;
            if let Some(n) = e.inputs().iter().find(|n| !known.contains_key(*n)) {
                return Err(unknown(&at, n, known));
            }
            known.insert(name.clone(), Value::Null);
            derived.push((name.clone(), e));
        }
        let scenario = Self {
            name: sub.name.clone(),
            file,
            set,
            results,
            derived,
        };
        scenario.check(map, &here, known)?;
        Ok(scenario)
    }

    /// Reads the file with every `set` that has a value (the others write a placeholder), so a
    /// missing file, a typo in it or a bad `set` path is a load error.
    fn check(&self, map: &SourceMap, here: &str, known: &Quantities) -> Result<(), SetupError> {
        let depth = DEPTH.with(|d| d.get());
        if depth >= MAX_DEPTH {
            return Err(SetupError::Invalid {
                location: map.locate(here),
                component: None,
                message: format!(
                    "scenario `{}` nests {MAX_DEPTH} files deep; does `{}` include itself?",
                    self.name, self.file
                ),
            });
        }
        let overrides = self.overrides_available(known);
        DEPTH.with(|d| d.set(depth + 1));
        let loaded = load_problem(&self.file, &overrides);
        let nested = loaded.and_then(|l| {
            // a nested gauss_seidel file checks its own scenarios in turn
            let mut inner = l.spec.quantities.clone();
            for (i, s) in l.spec.subproblems.iter().enumerate() {
                if s.problem.is_some() {
                    Scenario::resolve(s, i, &l.source, &mut inner)?;
                }
            }
            Ok(())
        });
        DEPTH.with(|d| d.set(depth));
        nested.map_err(|e| SetupError::Invalid {
            location: map.locate(&format!("{here}.problem")),
            component: None,
            message: format!("scenario `{}`: {e}", self.name),
        })
    }

    /// The `--set` overrides whose quantities have values: a quantity that is still null (one
    /// that a later scenario's run will give, or one the including file starts as `null`, "not
    /// known yet") leaves the file's own value.
    pub fn overrides_available(&self, q: &Quantities) -> Vec<String> {
        self.set
            .iter()
            .filter_map(|(path, v)| {
                let value = match v {
                    SetValue::Literal(x) => x.clone(),
                    SetValue::Quantity(n) => q.get(n).cloned()?,
                    SetValue::Formula(e) => evaluate(e, q).ok()?,
                };
                (!value.is_null()).then(|| format!("{path}={value}"))
            })
            .collect()
    }

    /// Runs the scenario on the quantities and stores its results and derived quantities. The
    /// report is the scenario's own; an `Err` says why the scenario could not run or be read.
    pub fn run(
        &self,
        q: &mut Quantities,
        registry: &Registry,
        options: &RunOptions,
    ) -> Result<Report, String> {
        let overrides = self.overrides_available(q);
        let mut problem =
            Problem::load(&self.file, &overrides, registry).map_err(|e| e.to_string())?;
        let mut report = problem.run(options);
        if report.timeseries.is_none() {
            report.timeseries = problem.timeseries();
        }
        let json = serde_json::to_value(&report).map_err(|e| e.to_string())?;
        for (name, path) in &self.results {
            q.insert(name.clone(), path.read(&json, report.timeseries.as_ref())?);
        }
        for (name, e) in &self.derived {
            let v = evaluate(e, q)?;
            q.insert(name.clone(), v);
        }
        Ok(report)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Equal as numbers (whole numbers travel as integers).
    fn same(a: Value, b: Value) {
        assert_eq!(numbers(&a), numbers(&b), "{a} vs {b}");
    }

    #[test]
    fn results_read_paths_and_reduce_columns() {
        let report = serde_json::json!({
            "metrics": { "a": { "b": 2.5 }, "alpha": 1.0 },
            "design_variables": { "z": [1.0, 2.0], "x": [3.0] },
        });
        let ts = TimeSeries {
            columns: vec!["time".into(), "E".into()],
            rows: vec![vec![0.0, 1.0], vec![1.0, 4.0], vec![2.0, 3.0]],
        };
        let read = |t: &str| parse_result(t).unwrap().read(&report, Some(&ts)).unwrap();
        same(read("metrics.a.b"), serde_json::json!(2.5));
        same(read("design_variables.z"), serde_json::json!([1.0, 2.0]));
        same(read("design_variables.x"), serde_json::json!(3.0));
        let dotted = serde_json::json!({ "outputs": { "bins.kept": [2.0] } });
        let r = parse_result("outputs.bins.kept").unwrap();
        same(r.read(&dotted, None).unwrap(), serde_json::json!(2.0));
        same(read("max(timeseries.E)"), serde_json::json!(4.0));
        same(read("last(timeseries.E)"), serde_json::json!(3.0));
        same(read("mean(timeseries.time)"), serde_json::json!(1.0));
        same(read("len(timeseries.E)"), serde_json::json!(3.0));
        let with_gap = serde_json::json!({ "metrics": { "v": [1.0, null, 5.0] } });
        let read_gap = |t: &str| parse_result(t).unwrap().read(&with_gap, None).unwrap();
        same(read_gap("finite(metrics.v)"), serde_json::json!([1.0, 5.0]));
        same(read_gap("len(finite(metrics.v))"), serde_json::json!(2.0));
        same(read_gap("last(finite(metrics.v))"), serde_json::json!(5.0));
        // an event that never happened: its first instant is not known (null), its count 0
        let none = serde_json::json!({ "metrics": { "events": { "empty": [] } } });
        let read_none = |t: &str| parse_result(t).unwrap().read(&none, None).unwrap();
        assert_eq!(read_none("first(metrics.events.empty)"), Value::Null);
        assert_eq!(read_none("max(metrics.events.empty)"), Value::Null);
        same(
            read_none("len(metrics.events.empty)"),
            serde_json::json!(0.0),
        );
        same(
            read_none("sum(metrics.events.empty)"),
            serde_json::json!(0.0),
        );
        let e = parse_result("metrics.alpah")
            .unwrap()
            .read(&report, None)
            .unwrap_err();
        assert!(
            e.contains("no `alpah`") && e.contains("did you mean `alpha`"),
            "{e}"
        );
        let e = parse_result("timeseries.F")
            .unwrap()
            .read(&report, Some(&ts))
            .unwrap_err();
        assert!(e.contains("column `F`"), "{e}");
        let e = parse_result("timeseries.E")
            .unwrap()
            .read(&report, None)
            .unwrap_err();
        assert!(e.contains("no time series"), "{e}");
        assert!(parse_result("maxx(metrics.a)")
            .unwrap_err()
            .contains("`max`"));
        assert!(parse_result("metric.a").unwrap_err().contains("`metrics`"));
    }

    #[test]
    fn formulas_read_quantities_and_lists_broadcast() {
        let mut q = Quantities::new();
        q.insert("m".into(), serde_json::json!(100.0));
        q.insert("v".into(), serde_json::json!([1.0, 2.0]));
        let e = parse_formula("y", "2*m + v").unwrap();
        same(evaluate(&e, &q).unwrap(), serde_json::json!([201.0, 202.0]));
        let e = parse_formula("y", "m/4").unwrap();
        same(evaluate(&e, &q).unwrap(), serde_json::json!(25.0));
        let e = parse_formula("y", "w + 1").unwrap();
        assert!(evaluate(&e, &q).unwrap_err().contains("`w`"));
    }
}
