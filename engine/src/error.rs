//! Errors: broken input or broken state. Non-convergence is never an error, it is a status.
//!
//! Layered in the manner of Clarabel and diffsol: [`EvalError`] for a model evaluation that broke
//! (NaN, a failed inner solve), [`SetupError`] for a problem that cannot be built, each carrying the
//! component path, the variable, what was expected and what was found, and where the YAML said it.

use std::fmt;

/// A place in a problem file: `file:line:column`, plus the dotted path of the YAML key.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Location {
    /// File name as given on the command line.
    pub file: String,
    /// 1-based line, if known.
    pub line: Option<usize>,
    /// 1-based column, if known.
    pub column: Option<usize>,
    /// Dotted path of the key, e.g. `components[1].type`.
    pub path: String,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.column) {
            (Some(l), Some(c)) => write!(f, "{}:{}:{}", self.file, l, c)?,
            (Some(l), None) => write!(f, "{}:{}", self.file, l)?,
            _ => write!(f, "{}", self.file)?,
        }
        if !self.path.is_empty() {
            write!(f, " (at `{}`)", self.path)?;
        }
        Ok(())
    }
}

/// A model evaluation that could not produce finite numbers.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("component `{component}`: {message}{}", format_inputs(.inputs))]
pub struct EvalError {
    /// Path of the component that failed (empty for the model as a whole).
    pub component: String,
    /// What went wrong.
    pub message: String,
    /// The component's inputs at the failure, by name.
    pub inputs: Vec<(String, Vec<f64>)>,
}

impl EvalError {
    /// An error with no recorded inputs.
    pub fn new(component: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            component: component.into(),
            message: message.into(),
            inputs: Vec::new(),
        }
    }
}

/// A vector in a message: in full when short, else its ends and its size (a vectorized input
/// has thousands of values), or one value when all are equal.
pub fn brief_values(v: &[f64]) -> String {
    match v.len() {
        0 => "[]".into(),
        1 => format!("{}", v[0]),
        2..=6 => format!("{v:?}"),
        n if v.iter().all(|x| x.to_bits() == v[0].to_bits()) => {
            format!("{} (all {n} values)", v[0])
        }
        n => format!(
            "[{}, {}, {}, …, {}] ({n} values)",
            v[0],
            v[1],
            v[2],
            v[n - 1]
        ),
    }
}

fn format_inputs(inputs: &[(String, Vec<f64>)]) -> String {
    if inputs.is_empty() {
        return String::new();
    }
    let parts: Vec<String> = inputs
        .iter()
        .map(|(n, v)| format!("{n} = {}", brief_values(v)))
        .collect();
    format!(" (inputs: {})", parts.join(", "))
}

/// A problem that cannot be built or run as written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SetupError {
    /// The file could not be read.
    #[error("cannot read `{file}`: {source}")]
    Io {
        /// The file.
        file: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The YAML does not parse, or a value has the wrong type.
    #[error("{location}: {message}")]
    Syntax {
        /// Where.
        location: Location,
        /// What the parser said.
        message: String,
    },
    /// A name that refers to nothing, with the closest names that exist.
    #[error("{location}: unknown {what} `{name}`{}", did_you_mean(.suggestions))]
    Unknown {
        /// Where it was written.
        location: Location,
        /// What kind of thing (component type, option, variable, driver…).
        what: String,
        /// The name as written.
        name: String,
        /// Close matches.
        suggestions: Vec<String>,
    },
    /// A value that is well-formed but not acceptable.
    #[error("{location}: {}{message}", component_prefix(.component))]
    Invalid {
        /// Where it was written.
        location: Location,
        /// The component concerned, if any.
        component: Option<String>,
        /// What was expected against what was found.
        message: String,
    },
}

fn component_prefix(c: &Option<String>) -> String {
    match c {
        Some(c) => format!("component `{c}`: "),
        None => String::new(),
    }
}

/// Formats a "did you mean" tail for a list of suggestions.
pub fn did_you_mean(suggestions: &[String]) -> String {
    match suggestions.len() {
        0 => String::new(),
        1 => format!(" (did you mean `{}`?)", suggestions[0]),
        _ => format!(
            " (did you mean one of {}?)",
            suggestions
                .iter()
                .map(|s| format!("`{s}`"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The names among `candidates` closest to `name` (Jaro–Winkler ≥ 0.8 or a shared prefix), best first.
pub fn suggest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let mut scored: Vec<(f64, &str)> = candidates
        .into_iter()
        .map(|c| (strsim::jaro_winkler(name, c), c))
        .filter(|(s, c)| *s >= 0.8 || (!name.is_empty() && c.contains(name)))
        .collect();
    scored.sort_by(|a, b| b.0.total_cmp(&a.0));
    // a name offered by several places (an input read twice) is suggested once
    let mut seen = std::collections::HashSet::new();
    scored.retain(|(_, c)| seen.insert(*c));
    scored
        .into_iter()
        .take(3)
        .map(|(_, c)| c.to_string())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions_rank_close_names() {
        let s = suggest(
            "sellar.dicipline1",
            ["sellar.discipline1", "sellar.discipline2", "expr"],
        );
        assert_eq!(s[0], "sellar.discipline1");
        assert!(!s.contains(&"expr".to_string()));
        // a candidate listed twice is suggested once
        assert_eq!(
            suggest("f.xx", ["f.x", "f.x", "g.y"]),
            vec!["f.x".to_string()]
        );
    }

    #[test]
    fn location_prints_file_line_column() {
        let l = Location {
            file: "a.yaml".into(),
            line: Some(3),
            column: Some(7),
            path: "components[0].type".into(),
        };
        assert_eq!(l.to_string(), "a.yaml:3:7 (at `components[0].type`)");
    }
}
