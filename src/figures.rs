//! A run's plots: the columns each `plots:` entry names, read from the report's time series
//! (or its metrics, or every sweep's series), split by flight mode where asked, and handed to
//! the 2-D (`plot`) or 3-D (`plot3d`) renderer. A column that is missing is reported and left
//! out; a plot never stops a run.

use crate::{plot, plot3d};
use solstice_engine::driver::Report;

/// A time-series column by name.
fn ts_column(columns: &[String], rows: &[Vec<f64>], name: &str) -> Option<Vec<f64>> {
    let k = columns.iter().position(|c| c == name)?;
    Some(rows.iter().map(|r| r[k]).collect())
}

/// A list (or a number) in the report's metrics, by a dotted name; null entries are NaN.
fn metrics_list(metrics: &serde_json::Value, name: &str) -> Option<Vec<f64>> {
    let mut v = metrics;
    for part in name.split('.') {
        v = v.get(part)?;
    }
    match v {
        serde_json::Value::Number(n) => n.as_f64().map(|x| vec![x]),
        serde_json::Value::Array(items) => items
            .iter()
            .map(|e| match e {
                serde_json::Value::Null => Some(f64::NAN),
                e => e.as_f64(),
            })
            .collect(),
        _ => None,
    }
}

/// A plot's column by name, from its source: the given time series or the report's metrics.
fn plot_column(
    p: &solstice_engine::spec::PlotSpec,
    columns: &[String],
    rows: &[Vec<f64>],
    report: &Report,
    name: &str,
) -> Option<Vec<f64>> {
    match p.source {
        solstice_engine::spec::PlotSource::Timeseries => ts_column(columns, rows, name),
        solstice_engine::spec::PlotSource::Metrics => metrics_list(&report.metrics, name),
    }
}

/// The run's flight-mode stretches (name, start, end, s): the flight-mode analysis'
/// (`metrics.flight_modes`, its `stretches` or the list itself), or a simulation's modes
/// (`metrics.modes`).
fn mode_stretches(metrics: &serde_json::Value) -> Vec<(String, f64, f64)> {
    let (list, start, end) = match (metrics.get("flight_modes"), metrics.get("modes")) {
        (Some(fm), _) => (fm.get("stretches").unwrap_or(fm), "start", "end"),
        (None, Some(modes)) => (modes, "start_s", "end_s"),
        (None, None) => return Vec::new(),
    };
    list.as_array()
        .map(|items| {
            items
                .iter()
                .filter_map(|s| {
                    let name = s.get("name")?.as_str()?.to_string();
                    Some((name, s.get(start)?.as_f64()?, s.get(end)?.as_f64()?))
                })
                .collect()
        })
        .unwrap_or_default()
}

/// For each flight mode, in the order the run first enters it, which nodes (by their times
/// `t`) lie in one of its stretches; a node on a boundary belongs to both neighbours, so the
/// curves meet.
fn mode_masks(t: &[f64], stretches: &[(String, f64, f64)]) -> Vec<(String, Vec<bool>)> {
    let mut masks: Vec<(String, Vec<bool>)> = Vec::new();
    for (name, start, end) in stretches {
        let k = match masks.iter().position(|(n, _)| n == name) {
            Some(k) => k,
            None => {
                masks.push((name.clone(), vec![false; t.len()]));
                masks.len() - 1
            }
        };
        for (m, &ti) in masks[k].1.iter_mut().zip(t) {
            *m |= ti >= *start && ti <= *end;
        }
    }
    masks
}

/// `values` where `mask` holds, NaN elsewhere (a gap that splits the curve).
fn masked(values: &[f64], mask: &[bool]) -> Vec<f64> {
    values
        .iter()
        .zip(mask)
        .map(|(&v, &m)| if m { v } else { f64::NAN })
        .collect()
}

/// The curves of one plot: label, x and y, scaled.
type Curves = Vec<(String, Vec<f64>, Vec<f64>)>;

/// A time series to draw from: its label (the sweep's, or empty), columns and rows.
type Table<'a> = (String, &'a [String], &'a [Vec<f64>]);

/// Reads a plot's curves from its source; a missing column is reported and left out.
fn plot_curves(
    p: &solstice_engine::spec::PlotSpec,
    columns: &[String],
    rows: &[Vec<f64>],
    report: &Report,
) -> Curves {
    use solstice_engine::spec::PlotSource;
    let scale_x =
        |v: Vec<f64>| -> Vec<f64> { v.iter().map(|v| p.x_scale * v + p.x_offset).collect() };
    let scale_y = |v: Vec<f64>| -> Vec<f64> { v.iter().map(|v| v * p.y_scale).collect() };
    let missing = |what: &str, name: &str| {
        eprintln!("plot {}: no {what} `{name}`; left out", p.file);
    };
    let mut curves = Vec::new();
    let tables: Vec<Table> = if p.each_iteration {
        report
            .sweep_timeseries
            .iter()
            .enumerate()
            .map(|(k, t)| (format!("sweep {}", k + 1), &t.columns[..], &t.rows[..]))
            .collect()
    } else {
        vec![(String::new(), columns, rows)]
    };
    for (sweep, cols, rows) in tables {
        let fetch = |name: &str| plot_column(p, cols, rows, report, name);
        let what = match p.source {
            PlotSource::Timeseries => "time-series column",
            PlotSource::Metrics => "list in the metrics",
        };
        let Some(x) = fetch(&p.x) else {
            missing(what, &p.x);
            continue;
        };
        let x = scale_x(x);
        for n in &p.y {
            let Some(y) = fetch(n) else {
                missing(what, n);
                continue;
            };
            let label = match (sweep.is_empty(), p.y.len()) {
                (true, _) => n.clone(),
                (false, 1) => sweep.clone(),
                (false, _) => format!("{n}, {sweep}"),
            };
            curves.push((label, x.clone(), scale_y(y)));
        }
    }
    if p.by_mode {
        return split_by_mode(p, curves, columns, rows, report);
    }
    curves
}

/// One curve per flight mode and column, labelled by the mode.
fn split_by_mode(
    p: &solstice_engine::spec::PlotSpec,
    curves: Curves,
    columns: &[String],
    rows: &[Vec<f64>],
    report: &Report,
) -> Curves {
    let Some(masks) = run_mode_masks(p, columns, rows, report) else {
        return curves;
    };
    let mut split = Vec::new();
    for (label, x, y) in &curves {
        for (mode, mask) in &masks {
            let name = if curves.len() == 1 {
                mode.clone()
            } else {
                format!("{label}, {mode}")
            };
            split.push((name, masked(x, mask), masked(y, mask)));
        }
    }
    split
}

/// The run's flight-mode masks over the time series' nodes, or `None` (said once, and the plot
/// drawn whole) when there are no modes or no `time` column.
fn run_mode_masks(
    p: &solstice_engine::spec::PlotSpec,
    columns: &[String],
    rows: &[Vec<f64>],
    report: &Report,
) -> Option<Vec<(String, Vec<bool>)>> {
    let stretches = mode_stretches(&report.metrics);
    let masks = ts_column(columns, rows, "time")
        .filter(|_| !stretches.is_empty())
        .map(|t| mode_masks(&t, &stretches));
    if masks.is_none() {
        eprintln!(
            "plot {}: no flight modes (or no `time` column) to split by; drawn whole",
            p.file
        );
    }
    masks
}

/// One 3-D curve: label, x, y and z.
type Path3 = (String, Vec<f64>, Vec<f64>, Vec<f64>);

/// Draws a `kind: path3d` plot: x east, y north, z up, one curve per flight mode with
/// `by_mode`.
fn write_path3d(
    p: &solstice_engine::spec::PlotSpec,
    columns: &[String],
    rows: &[Vec<f64>],
    report: &Report,
    path: &std::path::Path,
) {
    let column = |name: &str| {
        let v = ts_column(columns, rows, name);
        if v.is_none() {
            eprintln!("plot {}: no time-series column `{name}`; not drawn", p.file);
        }
        v
    };
    let (Some(x), Some(y), Some(z)) = (
        column(&p.x),
        column(&p.y[0]),
        p.z.as_deref().and_then(column),
    ) else {
        return;
    };
    let x: Vec<f64> = x.iter().map(|v| p.x_scale * v).collect();
    let y: Vec<f64> = y.iter().map(|v| p.x_scale * v).collect();
    let z: Vec<f64> = z.iter().map(|v| p.y_scale * v).collect();
    let masks = if p.by_mode {
        run_mode_masks(p, columns, rows, report)
    } else {
        None
    };
    let parts: Vec<Path3> = match masks {
        Some(masks) => masks
            .into_iter()
            .map(|(mode, m)| (mode, masked(&x, &m), masked(&y, &m), masked(&z, &m)))
            .collect(),
        None => vec![(p.y[0].clone(), x, y, z)],
    };
    let z_name = p.z.clone().unwrap_or_default();
    let figure = plot3d::Figure3 {
        title: if p.title.is_empty() {
            &p.file
        } else {
            &p.title
        },
        axes: [
            p.x_label.as_deref().unwrap_or(&p.x),
            p.y_label.as_deref().unwrap_or(&p.y[0]),
            p.z_label.as_deref().unwrap_or(&z_name),
        ],
        curves: parts
            .iter()
            .map(|(label, x, y, z)| plot3d::Curve3 { label, x, y, z })
            .collect(),
        equal_ground: p.equal_aspect,
    };
    match plot3d::render_png(path, &figure) {
        Ok(()) => println!("plot: {}", path.display()),
        Err(e) => eprintln!("plot {}: {e}", p.file),
    }
}

pub fn write_plots(
    plots: &[solstice_engine::spec::PlotSpec],
    columns: &[String],
    rows: &[Vec<f64>],
    report: &Report,
    dir: &std::path::Path,
) {
    use solstice_engine::spec::PlotKind;
    for p in plots {
        let path = dir.join(&p.file);
        if p.kind == PlotKind::Path3d {
            write_path3d(p, columns, rows, report, &path);
            continue;
        }
        let curves = plot_curves(p, columns, rows, report);
        if curves.is_empty() {
            eprintln!("plot {}: none of its columns were found; not drawn", p.file);
            continue;
        }
        let weights = p.weights.as_ref().and_then(|w| {
            let v = plot_column(p, columns, rows, report, w);
            if v.is_none() {
                eprintln!("plot {}: no weights `{w}`; markers drawn alike", p.file);
            }
            v
        });
        let heat = p.heat.as_ref().and_then(|h| {
            let v = ts_column(columns, rows, h);
            if v.is_none() {
                eprintln!(
                    "plot {}: no time-series column `{h}` for the shading",
                    p.file
                );
            }
            v.map(|v| {
                v.iter()
                    .map(|v| p.x_scale * v + p.x_offset)
                    .collect::<Vec<_>>()
            })
        });
        let heat_label = format!("time at this {} (shade)", p.heat.as_deref().unwrap_or(""));
        let style = match p.kind {
            PlotKind::Line | PlotKind::Path3d => plot::Style::Line,
            PlotKind::Scatter => plot::Style::Scatter {
                weights: weights.as_deref(),
            },
        };
        let joined = p.y.join(", ");
        let figure = plot::Figure {
            title: if p.title.is_empty() {
                &p.file
            } else {
                &p.title
            },
            x_label: p.x_label.as_deref().unwrap_or(&p.x),
            y_label: p.y_label.as_deref().unwrap_or(&joined),
            series: curves
                .iter()
                .map(|(label, x, y)| plot::Series { label, x, y, style })
                .collect(),
            equal_aspect: p.equal_aspect,
            heat: heat.as_deref().map(|values| plot::Heat {
                label: &heat_label,
                values,
            }),
        };
        match plot::render_png(&path, &figure) {
            Ok(()) => println!("plot: {}", path.display()),
            Err(e) => eprintln!("plot {}: {e}", p.file),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn nodes_split_by_mode_share_their_boundaries() {
        let m = json!({ "flight_modes": { "stretches": [
            { "name": "charge", "start": 0.0, "end": 2.0 },
            { "name": "night", "start": 2.0, "end": 3.0 },
            { "name": "charge", "start": 3.0, "end": 4.0 },
        ] } });
        let stretches = mode_stretches(&m);
        assert_eq!(stretches.len(), 3);
        let t = [0.0, 1.0, 2.0, 3.0, 4.0];
        let masks = mode_masks(&t, &stretches);
        assert_eq!(masks[0].0, "charge");
        assert_eq!(masks[0].1, vec![true, true, true, true, true]);
        assert_eq!(
            masks[1],
            ("night".into(), vec![false, false, true, true, false])
        );
        let v = masked(&[1.0, 2.0, 3.0, 4.0, 5.0], &masks[1].1);
        assert!(v[0].is_nan() && v[4].is_nan() && v[2] == 3.0);
        // a simulation's modes are read too
        let sim = json!({ "modes": [{ "name": "climb", "start_s": 5.0, "end_s": 6.0 }] });
        assert_eq!(mode_stretches(&sim), vec![("climb".to_string(), 5.0, 6.0)]);
        assert!(mode_stretches(&json!({})).is_empty());
    }

    #[test]
    fn metrics_lists_are_read_by_dotted_name() {
        let m = json!({ "a": [1.0, null, 3.0], "b": { "c": 2.5 }, "s": "text" });
        let a = metrics_list(&m, "a").unwrap();
        assert_eq!(a[0], 1.0);
        assert!(a[1].is_nan());
        assert_eq!(metrics_list(&m, "b.c"), Some(vec![2.5]));
        assert_eq!(metrics_list(&m, "b.d"), None);
        assert_eq!(metrics_list(&m, "s"), None);
    }
}
