//! Shared helpers of the integration tests: the reference cases and their airfoil tables.

#![allow(dead_code)]

use serde_json::Value;
use solstice_bem::bem::{AirfoilTable, AngleUnit};
use std::path::PathBuf;

/// `tests/data/`, holding `cases.json` and `airfoils/` copied from the shared BEM reference.
pub fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

/// The case of `cases.json` with this id.
pub fn case(id: &str) -> Value {
    let text = std::fs::read_to_string(data_dir().join("cases.json")).expect("cases.json");
    let all: Value = serde_json::from_str(&text).expect("cases.json parses");
    all["cases"]
        .as_array()
        .expect("cases array")
        .iter()
        .find(|c| c["id"] == id)
        .unwrap_or_else(|| panic!("case {id} missing"))
        .clone()
}

/// A number of a case.
pub fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// An array of numbers of a case.
pub fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(num)
        .collect()
}

/// An airfoil table named as in `cases.json` (`airfoils/NAME.dat`).
pub fn table(name: &str, unit: AngleUnit) -> AirfoilTable {
    AirfoilTable::from_file(data_dir().join(name), unit).expect("airfoil table")
}

/// Collects `|got − expected|` against an absolute tolerance and prints one table row per
/// quantity (run with `--nocapture` to see it).
pub struct Comparison {
    case: String,
    rows: Vec<(String, f64, f64, f64, f64)>,
}

impl Comparison {
    pub fn new(case: &str) -> Self {
        Self {
            case: case.to_string(),
            rows: Vec::new(),
        }
    }

    /// Records one comparison of `quantity`.
    pub fn check(&mut self, quantity: &str, expected: f64, got: f64, tol: f64) {
        self.rows.push((
            quantity.to_string(),
            expected,
            got,
            (got - expected).abs(),
            tol,
        ));
    }

    /// Prints the worst row per quantity and fails if any row exceeds its tolerance.
    pub fn finish(self) {
        let mut names: Vec<&String> = Vec::new();
        for r in &self.rows {
            if !names.contains(&&r.0) {
                names.push(&r.0);
            }
        }
        for name in names {
            let worst = self
                .rows
                .iter()
                .filter(|r| &r.0 == name)
                .max_by(|a, b| (a.3 / a.4).total_cmp(&(b.3 / b.4)))
                .unwrap();
            let count = self.rows.iter().filter(|r| &r.0 == name).count();
            eprintln!(
                "| {} | {} (worst of {count}) | {:.12e} | {:.12e} | {:.3e} | {:.0e} |",
                self.case, name, worst.1, worst.2, worst.3, worst.4
            );
        }
        let bad: Vec<_> = self
            .rows
            .iter()
            .filter(|r| r.3.is_nan() || r.3 > r.4)
            .collect();
        assert!(bad.is_empty(), "{}: out of tolerance: {bad:?}", self.case);
    }
}
