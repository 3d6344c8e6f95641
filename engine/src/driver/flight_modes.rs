//! Flight modes read off a finished trajectory: a reusable analysis of a time series.
//!
//! Each node takes the first mode (in the file's order) whose conditions all hold there. A run
//! of nodes in one mode is a stretch, from its first node's time to the next stretch's first
//! node (the last stretch ends at the last node). A stretch shorter than `min_duration` joins
//! the stretch before it (the first one joins the next), and neighbours of one mode merge, so
//! a phugoid's flicker between climbing and descending does not count as modes.
//!
//! Its `events` are the instants a condition becomes true (`battery_empty: "E_batt <= 0"`):
//! between two rows where its `g` goes from below zero to zero or above, at the linear
//! interpolation of `g`'s zero, as the simulation locates its events.

use super::report::TimeSeries;
use crate::expr::Expression;
use crate::spec::FlightModesSpec;
use serde::Serialize;

/// One stretch of the trajectory in one mode.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeStretch {
    /// The mode.
    pub name: String,
    /// Start time, s.
    pub start: f64,
    /// End time, s.
    pub end: f64,
    /// `end − start`, h.
    pub hours: f64,
}

/// A condition `lhs >= rhs` or `lhs <= rhs` as `g ≥ 0`, over named columns.
struct Test {
    expression: Expression,
    columns: Vec<usize>,
}

fn compile(text: &str, columns: &[String]) -> Result<Test, String> {
    let expression = super::simulate::condition::comparison(text)?;
    let columns = expression
        .inputs()
        .iter()
        .map(|name| {
            columns.iter().position(|c| c == name).ok_or_else(|| {
                let close = crate::error::suggest(name, columns.iter().map(String::as_str));
                let hint = if close.is_empty() {
                    String::new()
                } else {
                    format!(" (did you mean {}?)", close.join(", "))
                };
                format!("`{text}`: `{name}` is not a time-series column{hint}")
            })
        })
        .collect::<Result<_, _>>()?;
    Ok(Test {
        expression,
        columns,
    })
}

/// Where a condition of the analysis is written: a mode's `when` entry, or an event.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Place {
    /// Mode `0`, condition `1`.
    Mode(usize, usize),
    /// The event of this name.
    Event(String),
}

/// Checks that every condition parses and reads columns of the time series.
pub fn validate(spec: &FlightModesSpec, columns: &[String]) -> Result<(), (Place, String)> {
    for (m, mode) in spec.modes.iter().enumerate() {
        for (c, text) in mode.when.iter().enumerate() {
            compile(text, columns).map_err(|e| (Place::Mode(m, c), e))?;
        }
    }
    for (name, text) in &spec.events {
        compile(text, columns).map_err(|e| (Place::Event(name.clone()), e))?;
    }
    Ok(())
}

impl Test {
    /// `g` at one row.
    fn value(&self, row: &[f64]) -> f64 {
        let args: Vec<[f64; 1]> = self.columns.iter().map(|&c| [row[c]]).collect();
        let slices: Vec<&[f64]> = args.iter().map(|a| a.as_slice()).collect();
        let mut g = [0.0];
        self.expression.evaluate(&slices, &mut g);
        g[0]
    }
}

fn time_column(series: &TimeSeries) -> Result<usize, String> {
    series
        .columns
        .iter()
        .position(|c| c == "time")
        .ok_or_else(|| "the time series has no `time` column".to_string())
}

/// The instants each of `spec`'s events becomes true along `series`, by name. Rows whose `g`
/// is not finite (a horizon never flown) are skipped.
pub fn events(
    spec: &FlightModesSpec,
    series: &TimeSeries,
) -> Result<indexmap::IndexMap<String, Vec<f64>>, String> {
    let time = time_column(series)?;
    let mut out = indexmap::IndexMap::new();
    for (name, text) in &spec.events {
        let test = compile(text, &series.columns)?;
        let mut times = Vec::new();
        let mut previous: Option<(f64, f64)> = None;
        for row in &series.rows {
            let (t, g) = (row[time], test.value(row));
            if !g.is_finite() || !t.is_finite() {
                continue;
            }
            if let Some((t0, g0)) = previous {
                times.extend(super::simulate::condition::crossing(t0, g0, t, g));
            }
            previous = Some((t, g));
        }
        out.insert(name.clone(), times);
    }
    Ok(out)
}

/// The stretches of `series` (which has a `time` column) under `spec`; nodes in no mode are
/// `unclassified`.
pub fn classify(spec: &FlightModesSpec, series: &TimeSeries) -> Result<Vec<ModeStretch>, String> {
    let time = time_column(series)?;
    let tests: Vec<Vec<Test>> = spec
        .modes
        .iter()
        .map(|m| m.when.iter().map(|t| compile(t, &series.columns)).collect())
        .collect::<Result<_, _>>()?;
    let holds = |test: &Test, row: &[f64]| test.value(row) >= 0.0;
    let label = |row: &[f64]| {
        tests
            .iter()
            .position(|ts| ts.iter().all(|t| holds(t, row)))
            .map_or("unclassified", |k| spec.modes[k].name.as_str())
    };
    // runs of one label, as (name, first node)
    let mut runs: Vec<(String, usize)> = Vec::new();
    for (k, row) in series.rows.iter().enumerate() {
        let name = label(row);
        if runs.last().is_none_or(|(n, _)| n != name) {
            runs.push((name.to_string(), k));
        }
    }
    let t = |k: usize| series.rows[k][time];
    let last = series.rows.len().saturating_sub(1);
    let mut stretches: Vec<ModeStretch> = runs
        .iter()
        .enumerate()
        .map(|(i, (name, first))| {
            let end = runs.get(i + 1).map_or(last, |r| r.1);
            ModeStretch {
                name: name.clone(),
                start: t(*first),
                end: t(end),
                hours: 0.0,
            }
        })
        .collect();
    // short stretches join their neighbour, shortest first, until none is left
    while stretches.len() > 1 {
        let shortest = (0..stretches.len())
            .min_by(|&a, &b| {
                let d = |s: &ModeStretch| s.end - s.start;
                d(&stretches[a]).total_cmp(&d(&stretches[b]))
            })
            .unwrap_or(0);
        let s = &stretches[shortest];
        if s.end - s.start >= spec.min_duration {
            break;
        }
        let removed = stretches.remove(shortest);
        if shortest == 0 {
            stretches[0].start = removed.start;
        } else {
            stretches[shortest - 1].end = removed.end;
        }
        // merge neighbours of one mode
        let mut merged: Vec<ModeStretch> = Vec::with_capacity(stretches.len());
        for s in stretches.drain(..) {
            match merged.last_mut() {
                Some(p) if p.name == s.name => p.end = s.end,
                _ => merged.push(s),
            }
        }
        stretches = merged;
    }
    for s in &mut stretches {
        s.hours = (s.end - s.start) / 3600.0;
    }
    Ok(stretches)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::FlightModeSpec;

    fn series(h: &[f64]) -> TimeSeries {
        TimeSeries {
            columns: vec!["time".into(), "h".into()],
            rows: h
                .iter()
                .enumerate()
                .map(|(k, &v)| vec![600.0 * k as f64, v])
                .collect(),
        }
    }

    fn spec(min_duration: f64) -> FlightModesSpec {
        let mode = |name: &str, when: &[&str]| FlightModeSpec {
            name: name.into(),
            when: when.iter().map(|s| s.to_string()).collect(),
        };
        FlightModesSpec {
            modes: vec![mode("high", &["h >= 20000"]), mode("low", &[])],
            min_duration,
            events: indexmap::IndexMap::new(),
        }
    }

    #[test]
    fn stretches_follow_the_first_mode_that_holds_and_short_ones_join_a_neighbour() {
        // nodes every 10 minutes: low 20 min, high 20 min, one 10-minute dip, high 30 min, low
        // 20 min (the last node closes the last stretch)
        let s = series(&[
            18e3, 18e3, 21e3, 21e3, 19e3, 21e3, 21e3, 21e3, 18e3, 18e3, 18e3,
        ]);
        let all = classify(&spec(0.0), &s).unwrap();
        let names: Vec<&str> = all.iter().map(|m| m.name.as_str()).collect();
        assert_eq!(names, ["low", "high", "low", "high", "low"]);
        assert_eq!((all[1].start, all[1].end), (1200.0, 2400.0));
        assert_eq!((all[2].start, all[2].end), (2400.0, 3000.0));
        // the 10-minute dip is shorter than 15 minutes: it joins the climb before it
        let kept = classify(&spec(900.0), &s).unwrap();
        let names: Vec<&str> = kept.iter().map(|m| m.name.as_str()).collect();
        assert_eq!(names, ["low", "high", "low"]);
        assert_eq!((kept[1].start, kept[1].end), (1200.0, 4800.0));
        let total: f64 = kept.iter().map(|m| m.hours).sum();
        assert!((total - 6000.0 / 3600.0).abs() < 1e-12);
    }

    #[test]
    fn an_unknown_column_is_a_clear_error() {
        let mut bad = spec(0.0);
        bad.modes[0].when = vec!["hh >= 20000".into()];
        let e = validate(&bad, &["time".into(), "h".into()]).unwrap_err();
        assert_eq!(e.0, Place::Mode(0, 0));
        assert!(
            e.1.contains("`hh` is not a time-series column (did you mean h?)"),
            "{}",
            e.1
        );
        let e = classify(&bad, &series(&[1.0, 2.0])).unwrap_err();
        assert!(e.contains("hh"), "{e}");
        let mut bad = spec(0.0);
        bad.events.insert("low_level".into(), "hh <= 100".into());
        let e = validate(&bad, &["time".into(), "h".into()]).unwrap_err();
        assert_eq!(e.0, Place::Event("low_level".into()));
    }

    /// An event is each instant its condition becomes true, at the linear zero of `g` between
    /// two rows (rows every 600 s): h falls through 19,000 m between 20,000 and 18,000, halfway,
    /// and again after a climb back; being true at the start is not an event, and a row that is
    /// not finite is skipped.
    #[test]
    fn events_are_the_instants_a_condition_becomes_true() {
        let mut with = spec(0.0);
        with.events.insert("below".into(), "h <= 19000".into());
        with.events.insert("above".into(), "h >= 25000".into());
        let s = series(&[18e3, 20e3, 18e3, f64::NAN, 21e3, 17e3]);
        let e = events(&with, &s).unwrap();
        // below: true at the start (no event), false at 600, true at 900; the NaN row is
        // skipped, so the fall from 21,000 m at 2,400 s to 17,000 m at 3,000 s crosses at 2,700
        assert_eq!(e["below"], vec![900.0, 2700.0]);
        assert!(e["above"].is_empty());
    }
}
