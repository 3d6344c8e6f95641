//! Helpers shared by the end-to-end tests.
#![allow(dead_code, clippy::result_large_err)]

use solstice_engine::driver::{Problem, Report, RunOptions};
use solstice_engine::error::SetupError;

/// Path of a file under problems/.
pub fn problem_path(rel: &str) -> String {
    format!("{}/problems/{rel}", env!("CARGO_MANIFEST_DIR"))
}

/// Loads a problem file with overrides.
pub fn load(rel: &str, set: &[&str]) -> Result<Problem, SetupError> {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    Problem::load(&problem_path(rel), &set, &solstice_components::registry())
}

/// The message of a load that must fail (`why` says why it must).
pub fn load_error(rel: &str, set: &[&str], why: &str) -> String {
    match load(rel, set) {
        Ok(_) => panic!("{rel} {set:?} loaded, but {why}"),
        Err(e) => e.to_string(),
    }
}

/// Loads YAML text.
pub fn from_text(text: &str) -> Result<Problem, SetupError> {
    from_text_with(text, &[])
}

/// Loads YAML text with overrides.
pub fn from_text_with(text: &str, set: &[&str]) -> Result<Problem, SetupError> {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    Problem::from_text("test.yaml", text, &set, &solstice_components::registry())
}

/// Loads and runs quietly.
pub fn run(rel: &str, set: &[&str]) -> Report {
    let mut p = load(rel, set).expect("problem loads");
    p.run(&RunOptions::default())
}

/// Every .yaml file under problems/, relative.
pub fn all_problems() -> Vec<String> {
    let root = format!("{}/problems", env!("CARGO_MANIFEST_DIR"));
    let mut out = Vec::new();
    let mut stack = vec![std::path::PathBuf::from(&root)];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).expect("problems/ readable") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "yaml") {
                out.push(p.strip_prefix(&root).unwrap().to_string_lossy().to_string());
            }
        }
    }
    out.sort();
    out
}
