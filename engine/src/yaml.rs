//! Reading problem files: the one module that meets serde_yaml.
//!
//! serde_yaml is deprecated upstream; keeping it here means it can be swapped without a hunt.
//! The text is parsed by serde_yaml into a value tree, `--set` overrides are applied to that tree,
//! and the tree is deserialized into [`ProblemSpec`] with the failing path recorded. A
//! [`SourceMap`] built from yaml-rust2's marked events maps every dotted path to its line and
//! column, so errors found later (an unknown component type, a missing variable) still point at
//! the place in the file that said it.

use crate::error::{suggest, Location, SetupError};
use crate::spec::ProblemSpec;
use serde_yaml::Value;
use std::collections::HashMap;
use std::sync::{Arc, OnceLock};
use yaml_rust2::parser::{Event, MarkedEventReceiver, Parser};
use yaml_rust2::scanner::Marker;

/// Dotted paths (`components[0].type`) to 1-based (line, column) of a file.
///
/// The map is built from the text on first use: only errors need it, so a problem that loads
/// cleanly never pays for it.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    file: String,
    text: Arc<str>,
    positions: OnceLock<Positions>,
    overridden: Vec<String>,
}

#[derive(Clone, Debug, Default)]
struct Positions {
    values: HashMap<String, (usize, usize)>,
    keys: HashMap<String, (usize, usize)>,
}

impl SourceMap {
    /// The map of `text`, named `file` in locations.
    pub fn new(file: &str, text: &str) -> Self {
        Self {
            file: file.to_string(),
            text: Arc::from(text),
            positions: OnceLock::new(),
            overridden: Vec::new(),
        }
    }

    fn positions(&self) -> &Positions {
        self.positions.get_or_init(|| {
            let mut builder = MapBuilder {
                map: Positions::default(),
                stack: Vec::new(),
            };
            let _ = Parser::new_from_str(&self.text).load(&mut builder, false);
            builder.map
        })
    }

    /// The file name this map belongs to.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// Where `path` was written: the value if known, else its key, else the closest parent.
    pub fn locate(&self, path: &str) -> Location {
        let mut location = Location {
            file: self.file.clone(),
            line: None,
            column: None,
            path: path.to_string(),
        };
        if self.overridden.iter().any(|p| path.starts_with(p.as_str())) {
            location.file = format!("{} (--set)", self.file);
        }
        let mut p = path.to_string();
        loop {
            let pos = self.positions();
            if let Some(&(l, c)) = pos.values.get(&p).or_else(|| pos.keys.get(&p)) {
                location.line = Some(l);
                location.column = Some(c);
                return location;
            }
            match p.rfind(['.', '[']) {
                Some(i) => p.truncate(i),
                None => return location,
            }
        }
    }

    /// Where the key of `path` was written (for "this key is unknown" errors).
    pub fn locate_key(&self, path: &str) -> Location {
        match self.positions().keys.get(path) {
            Some(&(l, c)) => Location {
                file: self.file.clone(),
                line: Some(l),
                column: Some(c),
                path: path.to_string(),
            },
            None => self.locate(path),
        }
    }
}

enum Frame {
    Map { path: String, key: Option<String> },
    Seq { path: String, index: usize },
}

struct MapBuilder {
    map: Positions,
    stack: Vec<Frame>,
}

fn join(parent: &str, key: &str) -> String {
    if parent.is_empty() {
        key.to_string()
    } else {
        format!("{parent}.{key}")
    }
}

impl MapBuilder {
    /// The path a new node at this point takes, and whether it is a mapping key.
    fn next_path(&mut self) -> (String, bool) {
        match self.stack.last_mut() {
            None => (String::new(), false),
            Some(Frame::Map { path, key }) => match key.take() {
                None => (path.clone(), true),
                Some(k) => (join(path, &k), false),
            },
            Some(Frame::Seq { path, index }) => {
                let p = format!("{path}[{index}]");
                *index += 1;
                (p, false)
            }
        }
    }
}

impl MarkedEventReceiver for MapBuilder {
    fn on_event(&mut self, ev: Event, mark: Marker) {
        let at = (mark.line(), mark.col() + 1);
        match ev {
            Event::Scalar(text, ..) => {
                let (path, is_key) = self.next_path();
                if is_key {
                    let full = join(&path, &text);
                    self.map.keys.insert(full, at);
                    if let Some(Frame::Map { key, .. }) = self.stack.last_mut() {
                        *key = Some(text);
                    }
                } else {
                    self.map.values.insert(path, at);
                }
            }
            Event::MappingStart(..) | Event::SequenceStart(..) => {
                let (path, is_key) = self.next_path();
                if !is_key {
                    self.map.values.entry(path.clone()).or_insert(at);
                }
                self.stack.push(if matches!(ev, Event::MappingStart(..)) {
                    Frame::Map { path, key: None }
                } else {
                    Frame::Seq { path, index: 0 }
                });
            }
            Event::MappingEnd | Event::SequenceEnd => {
                self.stack.pop();
            }
            Event::Alias(_) => {
                self.next_path();
            }
            _ => {}
        }
    }
}

/// The source map of a YAML text (empty if the text does not scan).
pub fn source_map(file: &str, text: &str) -> SourceMap {
    SourceMap::new(file, text)
}

/// A problem read from a file, with its source map.
#[derive(Clone, Debug)]
pub struct LoadedProblem {
    /// The typed problem.
    pub spec: ProblemSpec,
    /// Where each path was written.
    pub source: SourceMap,
}

/// Reads, overrides and deserializes a problem file.
pub fn load_problem(file: &str, overrides: &[String]) -> Result<LoadedProblem, SetupError> {
    let text = std::fs::read_to_string(file).map_err(|source| SetupError::Io {
        file: file.to_string(),
        source,
    })?;
    parse_problem(file, &text, overrides)
}

/// Parses problem text (named `file` in messages), applying `KEY=VALUE` overrides.
pub fn parse_problem(
    file: &str,
    text: &str,
    overrides: &[String],
) -> Result<LoadedProblem, SetupError> {
    let mut source = source_map(file, text);
    let syntax = |e: serde_yaml::Error| {
        let (line, column) = e
            .location()
            .map(|l| (Some(l.line()), Some(l.column())))
            .unwrap_or((None, None));
        SetupError::Syntax {
            location: Location {
                file: file.to_string(),
                line,
                column,
                path: String::new(),
            },
            message: format!("YAML syntax error: {}", strip_location(&e.to_string())),
        }
    };
    if overrides.is_empty() {
        // straight from the text: no intermediate value tree
        let spec = serde_path_to_error::deserialize(serde_yaml::Deserializer::from_str(text))
            .map_err(|e| {
                // a type error may hide a scanner error further on: report the syntax first
                match serde_yaml::from_str::<Value>(text) {
                    Err(scan) => syntax(scan),
                    Ok(_) => spec_error(e, &source, syntax),
                }
            })?;
        return Ok(LoadedProblem { spec, source });
    }
    let mut value: Value = serde_yaml::from_str(text).map_err(syntax)?;
    for o in overrides {
        let path = apply_override(&mut value, o).map_err(|message| SetupError::Invalid {
            location: Location {
                file: format!("{file} (--set {o})"),
                ..Default::default()
            },
            component: None,
            message,
        })?;
        source.overridden.push(path);
    }
    let spec = deserialize_spec(value, &source)?;
    Ok(LoadedProblem { spec, source })
}

/// Replaces YAML's `.inf` / `-.inf`, which JSON cannot hold, by the largest finite numbers.
fn finite_numbers(v: &mut Value) {
    match v {
        Value::Number(n) if n.as_f64().is_some_and(|x| x.is_infinite()) => {
            let x = n.as_f64().unwrap_or(0.0);
            *v = Value::from(f64::MAX.copysign(x));
        }
        Value::Sequence(items) => items.iter_mut().for_each(finite_numbers),
        Value::Mapping(map) => map.values_mut().for_each(finite_numbers),
        Value::Tagged(t) => finite_numbers(&mut t.value),
        _ => {}
    }
}

/// The YAML text as a JSON value (for validating problem files against the JSON Schema);
/// infinite bounds become ±`f64::MAX`.
pub fn to_json(file: &str, text: &str) -> Result<serde_json::Value, SetupError> {
    let mut value: Value = serde_yaml::from_str(text).map_err(|e| SetupError::Syntax {
        location: Location {
            file: file.to_string(),
            line: e.location().map(|l| l.line()),
            column: e.location().map(|l| l.column()),
            path: String::new(),
        },
        message: format!("YAML syntax error: {}", strip_location(&e.to_string())),
    })?;
    finite_numbers(&mut value);
    serde_json::to_value(value).map_err(|e| SetupError::Syntax {
        location: Location {
            file: file.to_string(),
            ..Default::default()
        },
        message: format!("the YAML has no JSON equivalent: {e}"),
    })
}

fn strip_location(message: &str) -> String {
    match message.find(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
    }
}

fn deserialize_spec(value: Value, source: &SourceMap) -> Result<ProblemSpec, SetupError> {
    serde_path_to_error::deserialize::<_, ProblemSpec>(value).map_err(|e| {
        spec_error(e, source, |e| {
            serde_message_to_error("", &e.to_string(), source)
        })
    })
}

/// A deserialization error: an unknown name gets its suggestions at its path; a scanner error
/// (no path) is a syntax error.
fn spec_error(
    e: serde_path_to_error::Error<serde_yaml::Error>,
    source: &SourceMap,
    syntax: impl FnOnce(serde_yaml::Error) -> SetupError,
) -> SetupError {
    let path = e.path().to_string();
    let path = if path == "." { String::new() } else { path };
    let mut message = strip_location(&e.inner().to_string());
    if let Some(rest) = message.strip_prefix(&format!("{path}: ")) {
        message = rest.to_string();
    }
    let unknown = message.starts_with("unknown field") || message.starts_with("unknown variant");
    if path.is_empty() && !unknown && e.inner().location().is_some() {
        return syntax(e.into_inner());
    }
    serde_message_to_error(&path, &message, source)
}

/// Turns serde's "unknown field/variant `x`, expected one of `a`, `b`" into an error with a
/// "did you mean", and any other message into a located syntax error.
pub fn serde_message_to_error(path: &str, message: &str, source: &SourceMap) -> SetupError {
    for (prefix, what) in [("unknown field `", "key"), ("unknown variant `", "type")] {
        if let Some(rest) = message.strip_prefix(prefix) {
            let name = rest.split('`').next().unwrap_or("").to_string();
            let expected: Vec<&str> = rest
                .split("expected ")
                .nth(1)
                .map(|s| s.split('`').skip(1).step_by(2).collect())
                .unwrap_or_default();
            let mut suggestions = suggest(&name, expected.iter().copied());
            if suggestions.is_empty() && !expected.is_empty() && expected.len() <= 12 {
                suggestions = expected.iter().map(|s| s.to_string()).collect();
            }
            let key_path = if path == name || path.ends_with(&format!(".{name}")) {
                path.to_string()
            } else {
                join(path, &name)
            };
            let location = if what == "key" {
                source.locate_key(&key_path)
            } else {
                source.locate(path)
            };
            return SetupError::Unknown {
                location,
                what: what.to_string(),
                name,
                suggestions,
            };
        }
    }
    SetupError::Syntax {
        location: source.locate(path),
        message: message.to_string(),
    }
}

/// Applies `KEY=VALUE` to the tree; returns the dotted path it set. `KEY` is dotted, with list
/// items by index (`components.0` or `components[0]`) or by their `name` (`components.d1`).
/// `VALUE` is read as YAML, so `--set z=[1,2]` sets a list.
pub fn apply_override(root: &mut Value, text: &str) -> Result<String, String> {
    let (key, raw) = text
        .split_once('=')
        .ok_or_else(|| format!("`{text}` is not KEY=VALUE"))?;
    let new: Value =
        serde_yaml::from_str(raw).map_err(|e| format!("the value `{raw}` is not YAML: {e}"))?;
    let segments: Vec<String> = key
        .replace('[', ".")
        .replace(']', "")
        .split('.')
        .filter(|s| !s.is_empty())
        .map(str::to_string)
        .collect();
    if segments.is_empty() {
        return Err(format!("`{text}` has an empty key"));
    }
    let mut node = root;
    let mut path = String::new();
    for (i, seg) in segments.iter().enumerate() {
        let last = i + 1 == segments.len();
        match node {
            Value::Sequence(items) => {
                let idx = match seg.parse::<usize>() {
                    Ok(k) if k < items.len() => k,
                    Ok(k) => {
                        return Err(format!("`{path}` has {} items, no item {k}", items.len()))
                    }
                    Err(_) => items
                        .iter()
                        .position(|it| it.get("name").and_then(Value::as_str) == Some(seg))
                        .ok_or_else(|| {
                            let names: Vec<&str> = items
                                .iter()
                                .filter_map(|it| it.get("name").and_then(Value::as_str))
                                .collect();
                            format!(
                                "no item named `{seg}` in `{path}`{}",
                                crate::error::did_you_mean(&suggest(seg, names))
                            )
                        })?,
                };
                path = format!("{path}[{idx}]");
                if last {
                    items[idx] = new;
                    return Ok(path);
                }
                node = &mut items[idx];
            }
            Value::Mapping(_) | Value::Null => {
                if node.is_null() {
                    *node = Value::Mapping(Default::default());
                }
                let Value::Mapping(map) = node else {
                    return Err(format!("`{path}` could not be made a mapping"));
                };
                path = join(&path, seg);
                let k = Value::String(seg.clone());
                if last {
                    map.insert(k, new);
                    return Ok(path);
                }
                node = map
                    .entry(k)
                    .or_insert_with(|| Value::Mapping(Default::default()));
            }
            _ => return Err(format!("`{path}` is a plain value, it has no `{seg}`")),
        }
    }
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "name: p\ncomponents:\n  - name: d1\n    type: sellar.discipline1\n  - name: d2\n    type: expr\n    options:\n      exprs: [\"y = x\"]\ndriver:\n  type: analysis\n";

    #[test]
    fn source_map_locates_values_and_keys() {
        let m = source_map("f.yaml", TEXT);
        let l = m.locate("components[1].type");
        assert_eq!((l.line, l.column), (Some(6), Some(11)));
        let l = m.locate_key("driver.type");
        assert_eq!((l.line, l.column), (Some(10), Some(3)));
        // unknown deeper path falls back to the parent
        let l = m.locate("components[1].options.exprs[0].nothing");
        assert_eq!(l.line, Some(8));
    }

    #[test]
    fn syntax_errors_have_line_and_column() {
        let err = parse_problem("bad.yaml", "name: p\ncomponents: [\n  - a: b\n", &[]).unwrap_err();
        let s = err.to_string();
        assert!(s.starts_with("bad.yaml:"), "{s}");
        assert!(matches!(err, SetupError::Syntax { location, .. } if location.line.is_some()));
    }

    #[test]
    fn unknown_keys_get_suggestions() {
        let text = "name: p\ncomponents: []\ndriverr:\n  type: analysis\n";
        let err = parse_problem("f.yaml", text, &[]).unwrap_err().to_string();
        assert!(err.contains("f.yaml:3:1"), "{err}");
        assert!(err.contains("did you mean `driver`"), "{err}");
    }

    #[test]
    fn overrides_set_nested_values_by_index_or_name() {
        let mut v: Value = serde_yaml::from_str(TEXT).unwrap();
        apply_override(&mut v, "driver.type=mdf").unwrap();
        apply_override(&mut v, "components.d2.options.exprs=[\"y = 2*x\"]").unwrap();
        apply_override(&mut v, "components[0].type=expr").unwrap();
        assert_eq!(v["driver"]["type"], Value::from("mdf"));
        assert_eq!(
            v["components"][1]["options"]["exprs"][0],
            Value::from("y = 2*x")
        );
        assert_eq!(v["components"][0]["type"], Value::from("expr"));
        let e = apply_override(&mut v, "components.d3.type=expr").unwrap_err();
        assert!(e.contains("no item named `d3`"), "{e}");
    }
}
