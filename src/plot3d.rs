//! Trajectories in three dimensions, written to PNG files (the paper's Fig. 6: each flight
//! mode's path over the ground and in altitude).
//!
//! plotters' 3-D coordinates draw the curves in an oblique projection. Its vertical axis is
//! its second one, so a path given as (east, north, up) is drawn as (east, up, north). plotters
//! draws no axis titles in 3-D; the figure's caption line under the title names the three
//! axes instead.

use std::panic::{self, AssertUnwindSafe};
use std::path::Path;

use plotters::prelude::*;

use crate::plot::{ensure_font, tick_label, FAMILY, HEIGHT, PALETTE, WIDTH};

/// One curve in three dimensions: point `i` is `(x[i], y[i], z[i])`. A point with a
/// coordinate that is not finite is not drawn and splits the curve.
#[derive(Debug, Clone, Copy)]
pub struct Curve3<'a> {
    /// Name shown in the legend (drawn with two or more curves).
    pub label: &'a str,
    /// East (or any horizontal) coordinates.
    pub x: &'a [f64],
    /// North (the depth axis) coordinates.
    pub y: &'a [f64],
    /// Vertical coordinates.
    pub z: &'a [f64],
}

/// What a 3-D figure shows.
#[derive(Debug, Clone, Default)]
pub struct Figure3<'a> {
    /// Caption above the plot.
    pub title: &'a str,
    /// Names of the x, y and z axes, shown under the title.
    pub axes: [&'a str; 3],
    /// The curves, each in its own colour.
    pub curves: Vec<Curve3<'a>>,
    /// When true, x and y (the ground) share one scale, as on a map.
    pub equal_ground: bool,
}

/// The finite range of some values, padded by 4 % (1 on each side if they are all equal).
fn range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && v.abs() < 1e300)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        return None;
    }
    let pad = if hi > lo { 0.04 * (hi - lo) } else { 1.0 };
    Some((lo - pad, hi + pad))
}

/// Renders `figure` to a PNG file at `path`.
///
/// # Errors
///
/// A message naming the figure and the path when it has no curves, a curve's coordinate
/// lengths differ, no point is finite, or the file cannot be written. It does not panic.
pub fn render_png(path: &Path, figure: &Figure3) -> Result<(), String> {
    let context = || format!("plot '{}' ({})", figure.title, path.display());
    if figure.curves.is_empty() {
        return Err(format!("{}: no curves to draw", context()));
    }
    for c in &figure.curves {
        if c.x.len() != c.y.len() || c.x.len() != c.z.len() {
            return Err(format!(
                "{}: curve '{}' has {} x, {} y and {} z values",
                context(),
                c.label,
                c.x.len(),
                c.y.len(),
                c.z.len()
            ));
        }
    }
    let finite =
        |c: &Curve3, i: usize| c.x[i].is_finite() && c.y[i].is_finite() && c.z[i].is_finite();
    let points = |f: fn(&Curve3, usize) -> f64| {
        figure
            .curves
            .iter()
            .flat_map(move |c| {
                (0..c.x.len())
                    .filter(move |&i| finite(c, i))
                    .map(move |i| f(c, i))
            })
            .collect::<Vec<f64>>()
    };
    let (Some(mut xr), Some(mut yr), Some(zr)) = (
        range(points(|c, i| c.x[i]).into_iter()),
        range(points(|c, i| c.y[i]).into_iter()),
        range(points(|c, i| c.z[i]).into_iter()),
    ) else {
        return Err(format!("{}: no curve has a finite point", context()));
    };
    if figure.equal_ground {
        let half = 0.5 * (xr.1 - xr.0).max(yr.1 - yr.0);
        let centre = |(lo, hi): (f64, f64)| 0.5 * (lo + hi);
        xr = (centre(xr) - half, centre(xr) + half);
        yr = (centre(yr) - half, centre(yr) + half);
    }
    ensure_font()?;
    match panic::catch_unwind(AssertUnwindSafe(|| draw(path, figure, xr, yr, zr))) {
        Ok(Ok(())) => Ok(()),
        Ok(Err(msg)) => Err(format!("{}: {msg}", context())),
        Err(_) => Err(format!("{}: the plotting library panicked", context())),
    }
}

fn draw(
    path: &Path,
    figure: &Figure3,
    xr: (f64, f64),
    yr: (f64, f64),
    zr: (f64, f64),
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| e.to_string();
    let root = BitMapBackend::new(path, (WIDTH, HEIGHT)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let area = root
        .margin(8, 0, 0, 0)
        .titled(figure.title, (FAMILY, 26))
        .map_err(|e| err(&e))?;
    let [xa, ya, za] = figure.axes;
    let axes = format!("horizontal: {xa}   depth: {ya}   vertical: {za}");
    area.draw(&Text::new(axes, (20, 4), (FAMILY, 16)))
        .map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&area)
        .margin(24)
        // plotters' second axis is the vertical one: (x, z, y)
        .build_cartesian_3d(xr.0..xr.1, zr.0..zr.1, yr.0..yr.1)
        .map_err(|e| err(&e))?;
    chart.with_projection(|mut p| {
        p.yaw = 0.6;
        p.pitch = 0.35;
        p.scale = 0.85;
        p.into_matrix()
    });
    let fx = |v: &f64| tick_label(*v, xr.1 - xr.0);
    let fy = |v: &f64| tick_label(*v, zr.1 - zr.0);
    let fz = |v: &f64| tick_label(*v, yr.1 - yr.0);
    chart
        .configure_axes()
        .label_style((FAMILY, 14))
        .x_formatter(&fx)
        .y_formatter(&fy)
        .z_formatter(&fz)
        .light_grid_style(BLACK.mix(0.06))
        .bold_grid_style(BLACK.mix(0.15))
        .max_light_lines(3)
        .draw()
        .map_err(|e| err(&e))?;
    for (k, c) in figure.curves.iter().enumerate() {
        let color = PALETTE[k % PALETTE.len()];
        let style = color.stroke_width(2);
        let mut run = Vec::new();
        let mut runs = Vec::new();
        for i in 0..c.x.len() {
            if c.x[i].is_finite() && c.y[i].is_finite() && c.z[i].is_finite() {
                run.push((c.x[i], c.z[i], c.y[i]));
            } else if !run.is_empty() {
                runs.push(std::mem::take(&mut run));
            }
        }
        if !run.is_empty() {
            runs.push(run);
        }
        for r in runs {
            chart
                .draw_series(LineSeries::new(r, style))
                .map_err(|e| err(&e))?;
        }
        chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64, f64)>>())
            .map_err(|e| err(&e))?
            .label(c.label)
            .legend(move |(lx, ly)| PathElement::new(vec![(lx, ly), (lx + 24, ly)], style));
    }
    if figure.curves.len() > 1 {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FAMILY, 16))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .draw()
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp(name: &str) -> std::path::PathBuf {
        std::env::temp_dir().join(format!("solstice-plot3d-{}-{name}", std::process::id()))
    }

    #[test]
    fn a_helix_in_two_pieces_renders() {
        let t: Vec<f64> = (0..200).map(|i| i as f64 * 0.1).collect();
        let x: Vec<f64> = t.iter().map(|t| 3000.0 * t.cos()).collect();
        let y: Vec<f64> = t.iter().map(|t| 3000.0 * t.sin()).collect();
        let mut z: Vec<f64> = t.iter().map(|t| 18_288.0 + 50.0 * t).collect();
        z[100] = f64::NAN;
        let path = temp("helix.png");
        let figure = Figure3 {
            title: "helix",
            axes: ["east, m", "north, m", "altitude, m"],
            curves: vec![
                Curve3 {
                    label: "climb",
                    x: &x[..120],
                    y: &y[..120],
                    z: &z[..120],
                },
                Curve3 {
                    label: "descent",
                    x: &x[120..],
                    y: &y[120..],
                    z: &z[120..],
                },
            ],
            equal_ground: true,
        };
        render_png(&path, &figure).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        // more than a blank image: the curves and axes compress to something
        assert!(bytes.len() > 10_000, "{} bytes", bytes.len());
        let _ = std::fs::remove_file(&path);
    }

    #[test]
    fn bad_figures_are_errors_not_panics() {
        let path = temp("bad.png");
        let empty = Figure3 {
            title: "empty",
            ..Default::default()
        };
        assert!(render_png(&path, &empty).unwrap_err().contains("no curves"));
        let nan = [f64::NAN; 3];
        let short = [1.0, 2.0];
        let mismatched = Figure3 {
            title: "m",
            curves: vec![Curve3 {
                label: "a",
                x: &nan,
                y: &short,
                z: &nan,
            }],
            ..Default::default()
        };
        assert!(render_png(&path, &mismatched).unwrap_err().contains("2 y"));
        let all_nan = Figure3 {
            title: "n",
            curves: vec![Curve3 {
                label: "a",
                x: &nan,
                y: &nan,
                z: &nan,
            }],
            ..Default::default()
        };
        assert!(render_png(&path, &all_nan).unwrap_err().contains("finite"));
        assert!(!path.exists());
    }
}
