//! Line plots written to PNG files.
//!
//! Drawing goes through `plotters` with only its bitmap backend, so there is
//! no SVG, GIF or system-font code in the build. Text is rasterised by
//! `ab_glyph` from a font compiled into the binary, which means plots carry
//! readable titles, tick labels and legends even on a headless machine that
//! has no fonts and no fontconfig installed.
//!
//! # Bundled font
//!
//! `assets/DejaVuSans.ttf` (DejaVu Sans) is embedded with `include_bytes!`.
//! DejaVu is derived from Bitstream Vera, whose licence lets anyone copy and
//! redistribute the font, also inside other software, provided the copyright
//! and licence notice travels with it; the notice is kept next to the font in
//! `assets/DejaVuSans-LICENSE.txt`. Embedding it (about 740 kB) keeps output
//! identical on every machine instead of depending on whatever fonts the host
//! happens to have.

use std::panic::{self, AssertUnwindSafe};
use std::path::Path;
use std::sync::OnceLock;

use plotters::prelude::*;

/// Width of every rendered image, in pixels.
pub(crate) const WIDTH: u32 = 1000;
/// Height of every rendered image, in pixels.
pub(crate) const HEIGHT: u32 = 640;
/// Share of the data span added on each side of an axis.
const MARGIN: f64 = 0.04;
/// Largest axis bound we hand to plotters. Going by its source, the tick
/// search multiplies the span's power of ten by 10, which overflows to
/// infinity (and its loop then cannot finish) for spans near `f64::MAX`.
const MAX_ABS: f64 = 1e300;
/// Font family name under which the bundled font is registered. Every text
/// style below uses this name, and plotters' own defaults use it too.
pub(crate) const FAMILY: &str = "sans-serif";

static FONT_BYTES: &[u8] = include_bytes!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/assets/DejaVuSans.ttf"
));

/// Distinct line colours, used in turn (they repeat after ten series).
pub(crate) const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// One curve of a plot.
///
/// Point `i` is `(x[i], y[i])`, so both slices must have the same length.
/// A point where either coordinate is NaN or infinite is not drawn and
/// splits the curve: the line stops before it and starts again after it.
#[derive(Debug, Clone, Copy, Default)]
pub struct Series<'a> {
    /// Name shown in the legend (the legend appears only with two or more series).
    pub label: &'a str,
    /// Horizontal coordinates.
    pub x: &'a [f64],
    /// Vertical coordinates.
    pub y: &'a [f64],
    /// How the points are drawn.
    pub style: Style<'a>,
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, Default)]
pub enum Style<'a> {
    /// A line through the points in order.
    #[default]
    Line,
    /// A marker at each point. With weights (one per point), a marker's area and shade grow
    /// with its weight, and a point whose weight is zero, negative or not finite is not drawn.
    Scatter {
        /// One weight per point, if any.
        weights: Option<&'a [f64]>,
    },
}

/// Values whose distribution along the horizontal axis shades the plot's background, darker
/// where more of them fall (a heat map of use behind a design curve).
#[derive(Debug, Clone, Copy)]
pub struct Heat<'a> {
    /// Legend entry for the shading.
    pub label: &'a str,
    /// The values, in the horizontal axis' units; those outside the axis are not counted.
    pub values: &'a [f64],
}

/// What a figure shows.
#[derive(Debug, Clone, Default)]
pub struct Figure<'a> {
    /// Caption drawn above the plot; also used to name the figure in errors.
    pub title: &'a str,
    /// Description of the horizontal axis.
    pub x_label: &'a str,
    /// Description of the vertical axis.
    pub y_label: &'a str,
    /// Curves drawn on shared axes, each in its own colour.
    pub series: Vec<Series<'a>>,
    /// When true, one unit takes the same number of pixels on both axes
    /// (for x–y pictures such as a ground track); the axis with the smaller
    /// data extent is widened around its centre to make that so.
    pub equal_aspect: bool,
    /// Background shading by the distribution of some values along the horizontal axis.
    pub heat: Option<Heat<'a>>,
}

/// Renders `figure` to a PNG file at `path` (1000×640 px).
///
/// The file is created or replaced. The path must end in `.png`, since the
/// encoder picks the image format from the extension.
///
/// # Errors
///
/// Returns a message, naming the figure and the path, when the figure has no
/// series, a series is empty or its `x` and `y` lengths differ, no series has
/// a single finite point, the data is too large to lay out, or the file
/// cannot be written. This function does not panic on any input.
pub fn render_png(path: &Path, figure: &Figure) -> Result<(), String> {
    let context = || format!("plot '{}' ({})", figure.title, path.display());
    let is_png = path
        .extension()
        .and_then(|ext| ext.to_str())
        .is_some_and(|ext| ext.eq_ignore_ascii_case("png"));
    if !is_png {
        return Err(format!("{}: file name must end in .png", context()));
    }
    ensure_font()?;
    let layout = Layout::of(figure).map_err(|msg| format!("{}: {msg}", context()))?;

    // Input is validated above, so plotters should not panic; this is a last
    // line of defence because it has asserts and unwraps inside.
    match panic::catch_unwind(AssertUnwindSafe(|| draw(path, figure, &layout))) {
        Ok(Ok(())) => Ok(()),
        Ok(Err(msg)) => Err(format!("{}: {msg}", context())),
        Err(_) => Err(format!("{}: the plotting library panicked", context())),
    }
}

/// Registers the bundled font with plotters exactly once per process.
pub(crate) fn ensure_font() -> Result<(), String> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            // `InvalidFont` implements neither Debug nor Display.
            plotters::style::register_font(FAMILY, FontStyle::Normal, FONT_BYTES)
                .map_err(|_| "the bundled DejaVu Sans font could not be parsed".to_string())
        })
        .clone()
}

/// A closed interval `lo..hi` of one axis.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Span {
    lo: f64,
    hi: f64,
}

impl Span {
    fn len(self) -> f64 {
        self.hi - self.lo
    }

    fn centre(self) -> f64 {
        // Halve first so that the sum cannot overflow.
        self.lo / 2.0 + self.hi / 2.0
    }

    /// Grows the interval by `MARGIN` of its length on each side; a
    /// single-value interval gets a fixed relative (or unit) width instead.
    fn padded(self) -> Span {
        if self.hi > self.lo {
            let m = self.len() * MARGIN;
            Span {
                lo: self.lo - m,
                hi: self.hi + m,
            }
        } else {
            let m = if self.lo == 0.0 {
                1.0
            } else {
                self.lo.abs() * 0.05
            };
            Span {
                lo: self.lo - m,
                hi: self.hi + m,
            }
        }
    }

    /// Interval of length `len` around the same centre.
    fn with_len(self, len: f64) -> Span {
        let c = self.centre();
        Span {
            lo: c - len / 2.0,
            hi: c + len / 2.0,
        }
    }

    fn is_usable(self) -> bool {
        self.lo.is_finite()
            && self.hi.is_finite()
            && self.hi > self.lo
            && self.lo.abs() <= MAX_ABS
            && self.hi.abs() <= MAX_ABS
            && self.len() <= MAX_ABS
    }
}

/// Checked data of a figure: its finite runs and the axis ranges.
struct Layout {
    /// For each series, the maximal runs of consecutive finite points.
    runs: Vec<Vec<Vec<(f64, f64)>>>,
    /// For each scatter series, the weight of each drawn point (empty for a line).
    weights: Vec<Vec<f64>>,
    x: Span,
    y: Span,
}

impl Layout {
    fn of(figure: &Figure) -> Result<Layout, String> {
        if figure.series.is_empty() {
            return Err("the figure has no series".to_string());
        }
        let mut runs = Vec::with_capacity(figure.series.len());
        let mut weights = Vec::with_capacity(figure.series.len());
        let mut x: Option<Span> = None;
        let mut y: Option<Span> = None;
        for s in &figure.series {
            if s.x.len() != s.y.len() {
                return Err(format!(
                    "series '{}' has {} x values but {} y values",
                    s.label,
                    s.x.len(),
                    s.y.len()
                ));
            }
            if s.x.is_empty() {
                return Err(format!("series '{}' has no points", s.label));
            }
            let series_runs = match s.style {
                Style::Line => {
                    weights.push(Vec::new());
                    finite_runs(s.x, s.y)
                }
                Style::Scatter { weights: w } => {
                    if let Some(w) = w.filter(|w| w.len() != s.x.len()) {
                        return Err(format!(
                            "series '{}' has {} points but {} weights",
                            s.label,
                            s.x.len(),
                            w.len()
                        ));
                    }
                    let (points, w) = scatter_points(s.x, s.y, w);
                    weights.push(w);
                    if points.is_empty() {
                        Vec::new()
                    } else {
                        vec![points]
                    }
                }
            };
            for &(px, py) in series_runs.iter().flatten() {
                x = Some(extend(x, px));
                y = Some(extend(y, py));
            }
            runs.push(series_runs);
        }
        let (Some(x), Some(y)) = (x, y) else {
            return Err("no series has a finite (x, y) point, nothing to draw".to_string());
        };
        let (x, y) = (x.padded(), y.padded());
        if !x.is_usable() || !y.is_usable() {
            return Err(format!(
                "data range x {}..{}, y {}..{} is too large to plot (limit ±{MAX_ABS:e})",
                x.lo, x.hi, y.lo, y.hi
            ));
        }
        Ok(Layout {
            runs,
            weights,
            x,
            y,
        })
    }
}

fn extend(span: Option<Span>, v: f64) -> Span {
    match span {
        None => Span { lo: v, hi: v },
        Some(s) => Span {
            lo: s.lo.min(v),
            hi: s.hi.max(v),
        },
    }
}

/// A scatter series' drawn points and their weights (1 each without weights): the finite
/// points of positive, finite weight.
fn scatter_points(x: &[f64], y: &[f64], weights: Option<&[f64]>) -> (Vec<(f64, f64)>, Vec<f64>) {
    let mut points = Vec::new();
    let mut kept = Vec::new();
    for (k, (&px, &py)) in x.iter().zip(y).enumerate() {
        let w = weights.map_or(1.0, |w| w[k]);
        if px.is_finite() && py.is_finite() && w.is_finite() && w > 0.0 {
            points.push((px, py));
            kept.push(w);
        }
    }
    (points, kept)
}

/// Splits the points `(x[i], y[i])` into maximal runs of finite points.
fn finite_runs(x: &[f64], y: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut current = Vec::new();
    for (&px, &py) in x.iter().zip(y) {
        if px.is_finite() && py.is_finite() {
            current.push((px, py));
        } else if !current.is_empty() {
            runs.push(std::mem::take(&mut current));
        }
    }
    if !current.is_empty() {
        runs.push(current);
    }
    runs
}

/// Widens `x` or `y` so that a unit has the same pixel length on both axes
/// of a `width`×`height` plotting area.
fn equalize(x: Span, y: Span, (width, height): (u32, u32)) -> (Span, Span) {
    let (w, h) = (f64::from(width.max(1)), f64::from(height.max(1)));
    let (per_px_x, per_px_y) = (x.len() / w, y.len() / h);
    if per_px_x > per_px_y {
        (x, y.with_len(per_px_x * h))
    } else {
        (x.with_len(per_px_y * w), y)
    }
}

/// Picks the plot corner whose neighbourhood holds the least of the curves,
/// so that the legend hides as little data as possible (upper right wins ties).
fn legend_corner(runs: &[Vec<Vec<(f64, f64)>>], x: Span, y: Span) -> SeriesLabelPosition {
    // Roughly the share of the plotting area a legend box of a few entries covers.
    const BOX_W: f64 = 0.3;
    const BOX_H: f64 = 0.25;
    let corners = [
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let mut hits = [0usize; 4];
    let mut visit = |px: f64, py: f64| {
        let u = (px - x.lo) / x.len();
        let v = (py - y.lo) / y.len();
        for (hit, &(_, right, top)) in hits.iter_mut().zip(&corners) {
            let in_x = if right { u > 1.0 - BOX_W } else { u < BOX_W };
            let in_y = if top { v > 1.0 - BOX_H } else { v < BOX_H };
            if in_x && in_y {
                *hit += 1;
            }
        }
    };
    for run in runs.iter().flatten() {
        // Sample along each segment so that long, sparse segments count too.
        for pair in run.windows(2) {
            let ((x0, y0), (x1, y1)) = (pair[0], pair[1]);
            for t in [0.0, 0.25, 0.5, 0.75] {
                visit(x0 + t * (x1 - x0), y0 + t * (y1 - y0));
            }
        }
        if let Some(&(px, py)) = run.last() {
            visit(px, py);
        }
    }
    let best = (0..corners.len()).min_by_key(|&i| hits[i]).unwrap_or(0);
    corners[best].0.clone()
}

/// Formats a tick value on an axis whose visible length is `span`, with
/// just enough digits to tell neighbouring ticks apart.
pub(crate) fn tick_label(v: f64, span: f64) -> String {
    // Ticks come from float arithmetic, so "zero" may be 1e-17 or -0.0.
    if v.abs() <= span * 1e-9 {
        return "0".to_string();
    }
    let step = span / 20.0;
    let mag = v.abs();
    if !(1e-3..1e6).contains(&mag) {
        let digits = ((mag / step).log10().ceil()).clamp(0.0, 8.0) as usize;
        let text = format!("{v:.digits$e}");
        match text.split_once('e') {
            Some((mantissa, exp)) => format!("{}e{exp}", trim_zeros(mantissa)),
            None => text,
        }
    } else {
        let digits = (-step.log10().floor()).clamp(0.0, 10.0) as usize;
        trim_zeros(&format!("{v:.digits$}")).to_string()
    }
}

/// Drops trailing zeros after a decimal point, and the point if bare.
fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

fn draw(path: &Path, figure: &Figure, layout: &Layout) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| e.to_string();
    let root = BitMapBackend::new(path, (WIDTH, HEIGHT)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let area = if figure.title.is_empty() {
        root.clone()
    } else {
        root.margin(8, 0, 0, 0)
            .titled(figure.title, (FAMILY, 26))
            .map_err(|e| err(&e))?
    };

    let mut builder = ChartBuilder::on(&area);
    builder
        .margin(12)
        .margin_right(30)
        .x_label_area_size(56)
        .y_label_area_size(100);

    let (x, y) = if figure.equal_aspect {
        // Building without a caption draws nothing; it only tells us the
        // size of the plotting area, which does not depend on the ranges.
        let probe = builder
            .build_cartesian_2d(0f64..1f64, 0f64..1f64)
            .map_err(|e| err(&e))?;
        equalize(layout.x, layout.y, probe.plotting_area().dim_in_pixel())
    } else {
        (layout.x, layout.y)
    };
    if !x.is_usable() || !y.is_usable() {
        return Err("equal-aspect axis range is too large to plot".to_string());
    }

    let mut chart = builder
        .build_cartesian_2d(x.lo..x.hi, y.lo..y.hi)
        .map_err(|e| err(&e))?;

    let x_fmt = |v: &f64| tick_label(*v, x.len());
    let y_fmt = |v: &f64| tick_label(*v, y.len());
    chart
        .configure_mesh()
        .x_desc(figure.x_label)
        .y_desc(figure.y_label)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style((FAMILY, 16))
        .axis_desc_style((FAMILY, 18))
        .light_line_style(BLACK.mix(0.06))
        .bold_line_style(BLACK.mix(0.18))
        .draw()
        .map_err(|e| err(&e))?;

    if let Some(heat) = &figure.heat {
        draw_heat(&mut chart, heat, x, y)?;
    }

    for (index, (series, runs)) in figure.series.iter().zip(&layout.runs).enumerate() {
        let color = PALETTE[index % PALETTE.len()];
        if let Style::Scatter { .. } = series.style {
            let weights = &layout.weights[index];
            let largest = weights.iter().copied().fold(0.0, f64::max);
            for (&point, &w) in runs.iter().flatten().zip(weights) {
                let share = if largest > 0.0 { w / largest } else { 1.0 };
                // marker area in proportion to the weight, shade from light to full
                let radius = (3.0 + 11.0 * share.sqrt()).round() as i32;
                let fill = color.mix(0.3 + 0.7 * share).filled();
                chart
                    .draw_series(std::iter::once(Circle::new(point, radius, fill)))
                    .map_err(|e| err(&e))?;
            }
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
                .map_err(|e| err(&e))?
                .label(series.label)
                .legend(move |(lx, ly)| Circle::new((lx + 12, ly), 6, color.filled()));
            continue;
        }
        let style = color.stroke_width(2);
        for run in runs {
            if let [point] = run.as_slice() {
                // A lone finite point between gaps has no line; mark it.
                chart
                    .draw_series(std::iter::once(Circle::new(*point, 3, color.filled())))
                    .map_err(|e| err(&e))?;
            } else {
                chart
                    .draw_series(LineSeries::new(run.iter().copied(), style))
                    .map_err(|e| err(&e))?;
            }
        }
        // One legend entry per series, however many runs it was drawn in.
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(|e| err(&e))?
            .label(series.label)
            .legend(move |(lx, ly)| PathElement::new(vec![(lx, ly), (lx + 24, ly)], style));
    }

    if figure.series.len() + usize::from(figure.heat.is_some()) > 1 {
        chart
            .configure_series_labels()
            .position(legend_corner(&layout.runs, x, y))
            .label_font((FAMILY, 16))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .draw()
            .map_err(|e| err(&e))?;
    }

    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// Colour of a heat map's shading.
const HEAT: RGBColor = RGBColor(255, 140, 0);
/// Columns of a heat map across the horizontal axis.
const HEAT_BINS: usize = 40;

/// Shades the plotting area in columns, darker where more of `heat`'s values fall, and adds
/// its legend entry.
fn draw_heat<DB: DrawingBackend>(
    chart: &mut ChartContext<
        '_,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    heat: &Heat,
    x: Span,
    y: Span,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| e.to_string();
    let mut counts = [0usize; HEAT_BINS];
    for &v in heat.values {
        if v.is_finite() && v >= x.lo && v <= x.hi {
            let k = ((v - x.lo) / x.len() * HEAT_BINS as f64) as usize;
            counts[k.min(HEAT_BINS - 1)] += 1;
        }
    }
    let most = counts.iter().copied().max().unwrap_or(0);
    if most > 0 {
        for (k, &c) in counts.iter().enumerate().filter(|(_, &c)| c > 0) {
            let width = x.len() / HEAT_BINS as f64;
            let x0 = x.lo + width * k as f64;
            let shade = HEAT.mix(0.08 + 0.62 * c as f64 / most as f64).filled();
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x0, y.lo), (x0 + width, y.hi)],
                    shade,
                )))
                .map_err(|e| err(&e))?;
        }
    }
    chart
        .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
        .map_err(|e| err(&e))?
        .label(heat.label)
        .legend(|(lx, ly)| {
            Rectangle::new([(lx, ly - 6), (lx + 24, ly + 6)], HEAT.mix(0.5).filled())
        });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;
    use std::sync::atomic::{AtomicUsize, Ordering};

    /// A fresh path in the system temp dir; the file is removed on drop.
    struct TempPng(PathBuf);

    impl TempPng {
        fn new(name: &str) -> TempPng {
            static COUNTER: AtomicUsize = AtomicUsize::new(0);
            let n = COUNTER.fetch_add(1, Ordering::Relaxed);
            TempPng(std::env::temp_dir().join(format!(
                "solstice-plot-{}-{n}-{name}.png",
                std::process::id()
            )))
        }
    }

    impl Drop for TempPng {
        fn drop(&mut self) {
            let _ = std::fs::remove_file(&self.0);
        }
    }

    fn assert_png(path: &Path) {
        let bytes = std::fs::read(path).expect("plot file was written");
        assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "PNG signature");
        assert!(bytes.len() > 5_000, "only {} bytes", bytes.len());
    }

    fn grid(n: usize, step: f64) -> Vec<f64> {
        (0..n).map(|i| i as f64 * step).collect()
    }

    #[test]
    fn two_series_render_to_png() {
        let t = grid(241, 0.1);
        let a: Vec<f64> = t
            .iter()
            .map(|h| (h / 24.0 * std::f64::consts::TAU).sin())
            .collect();
        let b: Vec<f64> = t
            .iter()
            .map(|h| (h / 24.0 * std::f64::consts::TAU).cos())
            .collect();
        let figure = Figure {
            title: "two series",
            x_label: "local time, h",
            y_label: "value",
            series: vec![
                Series {
                    label: "sin",
                    x: &t,
                    y: &a,
                    style: Style::Line,
                },
                Series {
                    label: "cos",
                    x: &t,
                    y: &b,
                    style: Style::Line,
                },
            ],
            equal_aspect: false,
            heat: None,
        };
        let out = TempPng::new("two");
        render_png(&out.0, &figure).unwrap();
        assert_png(&out.0);
    }

    #[test]
    fn weighted_scatter_and_heat_render() {
        let v = [28.0, 30.0, 32.0, 34.0];
        let t = [70.0, 80.0, 90.0, 100.0];
        let w = [0.1, 0.5, 0.0, 0.4];
        let scatter = Figure {
            title: "bins",
            series: vec![Series {
                label: "bins",
                x: &v,
                y: &t,
                style: Style::Scatter { weights: Some(&w) },
            }],
            ..Default::default()
        };
        let layout = Layout::of(&scatter).unwrap();
        // the zero-weight bin is not drawn and does not set the range
        assert_eq!(layout.runs[0][0].len(), 3);
        assert_eq!(layout.weights[0], vec![0.1, 0.5, 0.4]);
        let out = TempPng::new("scatter");
        render_png(&out.0, &scatter).unwrap();
        assert_png(&out.0);

        let j = grid(29, 0.05);
        let eta: Vec<f64> = j.iter().map(|j| 0.85 - (j - 0.7).powi(2)).collect();
        let flown: Vec<f64> = (0..500).map(|k| 0.6 + 0.2 * (k as f64 / 500.0)).collect();
        let heat = Figure {
            title: "efficiency",
            series: vec![Series {
                label: "eta",
                x: &j,
                y: &eta,
                style: Style::Line,
            }],
            heat: Some(Heat {
                label: "use",
                values: &flown,
            }),
            ..Default::default()
        };
        let out = TempPng::new("heat");
        render_png(&out.0, &heat).unwrap();
        assert_png(&out.0);
    }

    #[test]
    fn scatter_weights_must_match_and_leave_something_to_draw() {
        static X: [f64; 2] = [1.0, 2.0];
        let x = &X;
        let figure = |w: &'static [f64]| Figure {
            title: "w",
            series: vec![Series {
                label: "s",
                x,
                y: x,
                style: Style::Scatter { weights: Some(w) },
            }],
            ..Default::default()
        };
        let out = TempPng::new("weights");
        let e = render_png(&out.0, &figure(&[1.0])).unwrap_err();
        assert!(e.contains("2 points but 1 weights"), "{e}");
        let e = render_png(&out.0, &figure(&[0.0, f64::NAN])).unwrap_err();
        assert!(e.contains("nothing to draw"), "{e}");
    }

    #[test]
    fn all_nan_series_is_an_error() {
        let x = [f64::NAN, 1.0, 2.0];
        let y = [f64::NAN, f64::NAN, f64::INFINITY];
        let figure = Figure {
            title: "nothing finite",
            series: vec![Series {
                label: "bad",
                x: &x,
                y: &y,
                style: Style::Line,
            }],
            ..Figure::default()
        };
        let out = TempPng::new("nan");
        let msg = render_png(&out.0, &figure).unwrap_err();
        assert!(msg.contains("nothing finite"), "{msg}");
        assert!(!out.0.exists());
    }

    #[test]
    fn mismatched_lengths_are_an_error() {
        let figure = Figure {
            title: "lengths",
            series: vec![Series {
                label: "short y",
                x: &[1.0, 2.0, 3.0],
                y: &[1.0, 2.0],
                style: Style::Line,
            }],
            ..Figure::default()
        };
        let out = TempPng::new("len");
        let msg = render_png(&out.0, &figure).unwrap_err();
        assert!(msg.contains("short y") && msg.contains("lengths"), "{msg}");
    }

    #[test]
    fn empty_inputs_are_errors() {
        let out = TempPng::new("empty");
        let no_series = Figure {
            title: "none",
            ..Figure::default()
        };
        let msg = render_png(&out.0, &no_series).unwrap_err();
        assert!(msg.contains("no series") && msg.contains("none"), "{msg}");
        let empty = Figure {
            title: "empty",
            series: vec![Series {
                label: "hollow",
                x: &[],
                y: &[],
                style: Style::Line,
            }],
            ..Figure::default()
        };
        assert!(render_png(&out.0, &empty).unwrap_err().contains("hollow"));
    }

    #[test]
    fn equal_aspect_renders_and_balances_scales() {
        // A flat ellipse: x spans 20 units, y only 2.
        let t = grid(361, std::f64::consts::TAU / 360.0);
        let x: Vec<f64> = t.iter().map(|a| 10.0 * a.cos()).collect();
        let y: Vec<f64> = t.iter().map(|a| a.sin()).collect();
        let figure = Figure {
            title: "ground track",
            x_label: "east, km",
            y_label: "north, km",
            series: vec![Series {
                label: "track",
                x: &x,
                y: &y,
                style: Style::Line,
            }],
            equal_aspect: true,
            heat: None,
        };
        let out = TempPng::new("aspect");
        render_png(&out.0, &figure).unwrap();
        assert_png(&out.0);

        let layout = Layout::of(&figure).unwrap();
        let (ex, ey) = equalize(layout.x, layout.y, (800, 500));
        assert_eq!(ex, layout.x);
        assert!((ex.len() / 800.0 - ey.len() / 500.0).abs() < 1e-12);
        assert!((ey.centre() - layout.y.centre()).abs() < 1e-12);
    }

    #[test]
    fn nan_gaps_split_lines_and_render() {
        let x = grid(100, 1.0);
        let y: Vec<f64> = x
            .iter()
            .map(|&v| {
                if (30.0..40.0).contains(&v) || v == 70.0 {
                    f64::NAN
                } else {
                    v.sqrt()
                }
            })
            .collect();
        let runs = finite_runs(&x, &y);
        assert_eq!(runs.iter().map(Vec::len).collect::<Vec<_>>(), [30, 30, 29]);

        let figure = Figure {
            title: "with gaps",
            x_label: "step",
            y_label: "sqrt",
            series: vec![
                Series {
                    label: "gappy",
                    x: &x,
                    y: &y,
                    style: Style::Line,
                },
                Series {
                    label: "lone points",
                    x: &[5.0, f64::NAN, 50.0],
                    y: &[1.0, 2.0, 3.0],
                    style: Style::Line,
                },
            ],
            equal_aspect: false,
            heat: None,
        };
        let out = TempPng::new("gaps");
        render_png(&out.0, &figure).unwrap();
        assert_png(&out.0);
    }

    #[test]
    fn flat_and_extreme_data_do_not_panic() {
        let out = TempPng::new("extreme");
        let cases: [(&[f64], &[f64]); 6] = [
            (&[0.0, 1.0, 2.0], &[0.0, 0.0, 0.0]),
            (&[3.0], &[7.5]),
            (&[1e-300, 2e-300], &[1e-310, 1e-310]),
            (&[1e9, 1e9 + 1e-6], &[-1e12, 1e12]),
            (&[-1e299, 1e299], &[1.0, 2.0]),
            (&[-1e308, 1e308], &[1.0, 2.0]),
        ];
        for (i, (x, y)) in cases.into_iter().enumerate() {
            let figure = Figure {
                title: "extreme",
                series: vec![Series {
                    label: "s",
                    x,
                    y,
                    style: Style::Line,
                }],
                equal_aspect: i % 2 == 0,
                heat: None,
                ..Figure::default()
            };
            let result = render_png(&out.0, &figure);
            if i < 5 {
                result.unwrap_or_else(|e| panic!("case {i}: {e}"));
            } else {
                assert!(result.unwrap_err().contains("too large"));
            }
        }
    }

    #[test]
    fn io_errors_name_the_path() {
        let dir = std::env::temp_dir().join("solstice-plot-no-such-dir-9f3b");
        let path = dir.join("out.png");
        let figure = Figure {
            title: "io",
            series: vec![Series {
                label: "s",
                x: &[0.0, 1.0],
                y: &[0.0, 1.0],
                style: Style::Line,
            }],
            ..Figure::default()
        };
        let msg = render_png(&path, &figure).unwrap_err();
        assert!(msg.contains(&path.display().to_string()), "{msg}");
        let msg = render_png(&dir.join("out.jpg"), &figure).unwrap_err();
        assert!(msg.contains(".png"), "{msg}");
    }

    #[test]
    fn legend_avoids_the_busiest_corner() {
        let unit = Span { lo: 0.0, hi: 1.0 };
        // A line hugging the top edge leaves the lower corners free.
        let top = vec![vec![vec![(0.0, 0.95), (1.0, 0.95)]]];
        assert_eq!(
            legend_corner(&top, unit, unit),
            SeriesLabelPosition::LowerRight
        );
        // A rising diagonal crosses lower left and upper right only.
        let rising = vec![vec![vec![(0.0, 0.0), (1.0, 1.0)]]];
        assert_eq!(
            legend_corner(&rising, unit, unit),
            SeriesLabelPosition::UpperLeft
        );
    }

    #[test]
    fn tick_labels_are_short() {
        assert_eq!(tick_label(5.0, 26.0), "5");
        assert_eq!(tick_label(0.5, 2.2), "0.5");
        assert_eq!(tick_label(-1.0, 2.2), "-1");
        assert_eq!(tick_label(1e-17, 2.2), "0");
        assert_eq!(tick_label(0.30000000000000004, 1.0), "0.3");
        assert_eq!(tick_label(1_500_000.0, 1e6), "1.5e6");
        assert_eq!(tick_label(2e-5, 1e-4), "2e-5");
    }
}
