//! A phase flown forward in time by a mode logic (a state machine), for the `simulate` driver,
//! and the plots a run draws from its time series.
//!
//! Each mode fixes some of the phase's controls (`hold`) and names as many equations
//! (`solve`: a variable and the value it must take) as there are controls left; at every instant
//! the engine solves those equations for the free controls, as OpenMDAO's balance components or a
//! trim routine do, and the states move by their rates. A mode's `transitions` say when the next
//! mode takes over: at the instant a condition becomes true, located within the step.

use indexmap::IndexMap;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The mode logic of a simulation.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    /// The mode the phase starts in.
    pub initial_mode: String,
    /// The modes, by name.
    pub modes: IndexMap<String, ModeSpec>,
    /// Instants to record, by name: each a condition (`"zenith <= pi/2"`) whose becoming true is
    /// an event (sunrise, say). Every crossing is reported.
    #[serde(default)]
    pub events: IndexMap<String, String>,
}

/// One mode: what it fixes, what it solves, and when it ends.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModeSpec {
    /// Controls held at given values, by name.
    #[serde(default)]
    pub hold: IndexMap<String, f64>,
    /// Equations that determine the other controls: each variable (usually an output) and the
    /// value it must take. There must be exactly one per control not held.
    #[serde(default)]
    pub solve: IndexMap<String, f64>,
    /// Where the mode goes next; the first condition to become true wins.
    #[serde(default)]
    pub transitions: Vec<TransitionSpec>,
}

/// A change of mode, or the end of the run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TransitionSpec {
    /// A comparison of two formulas over the model's variables and `time`, with `>=` or `<=`
    /// (e.g. `"soc >= 1"`); the transition fires when it becomes true.
    pub when: String,
    /// The next mode.
    #[serde(default)]
    pub to: Option<String>,
    /// Instead of a next mode, end the run with this reason (e.g. `"battery depleted"`).
    #[serde(default)]
    pub stop: Option<String>,
}

/// One PNG figure drawn from the run's time series (`DIR/<file>`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PlotSpec {
    /// File name, e.g. `altitude.png`.
    pub file: String,
    /// Title.
    #[serde(default)]
    pub title: String,
    /// The time-series column on the horizontal axis (`time`, a state, a control, or an output
    /// listed in `outputs`).
    pub x: String,
    /// The columns drawn against it, one curve each.
    pub y: Vec<String>,
    /// Horizontal axis label (default: the column's name).
    #[serde(default)]
    pub x_label: Option<String>,
    /// Vertical axis label (default: the columns' names).
    #[serde(default)]
    pub y_label: Option<String>,
    /// Same scale on both axes (a ground track).
    #[serde(default)]
    pub equal_aspect: bool,
    /// The horizontal column is drawn as `x_scale·x + x_offset` (seconds to hours:
    /// `x_scale: 2.7778e-4`).
    #[serde(default = "unit_scale")]
    pub x_scale: f64,
    /// Added to the horizontal column after scaling.
    #[serde(default)]
    pub x_offset: f64,
    /// The vertical columns are drawn times this (J to kWh: `y_scale: 2.7778e-7`).
    #[serde(default = "unit_scale")]
    pub y_scale: f64,
    /// Curves (`line`, the default) or one marker per point (`scatter`).
    #[serde(default)]
    pub kind: PlotKind,
    /// Where `x`, `y` and `weights` are read: the time series (the default), or lists in the
    /// report's `metrics` (a scenario file's quantities, such as a design's tables).
    #[serde(default)]
    pub source: PlotSource,
    /// A scatter plot's weights, from the same source: each marker's area and shade grow with
    /// its weight, and a point of weight zero is not drawn (a bin map's dropped bins).
    #[serde(default)]
    pub weights: Option<String>,
    /// A time-series column whose distribution along the horizontal axis shades the plot's
    /// background (scaled by `x_scale` and `x_offset`): where the trajectory spends its time,
    /// behind a curve of the design (efficiency against J under the J the path flies).
    #[serde(default)]
    pub heat: Option<String>,
    /// A fixed point over scenarios: draw each `y` column from every sweep's time series, one
    /// curve per sweep (the paper's Fig. 7), instead of from the last sweep's only.
    #[serde(default)]
    pub each_iteration: bool,
    /// The vertical column of a `kind: path3d` plot (`x` east, `y` north, `z` up: a 3-D path).
    /// Its ground axes are drawn times `x_scale`, and `z` times `y_scale`.
    #[serde(default)]
    pub z: Option<String>,
    /// The vertical axis' label of a 3-D path (default: the column's name).
    #[serde(default)]
    pub z_label: Option<String>,
    /// One curve per flight mode (the run's `flight_modes` stretches), labelled by the mode:
    /// the paper's Fig. 6, each mode's ground track or 3-D path.
    #[serde(default)]
    pub by_mode: bool,
}

/// How a plot draws its points.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PlotKind {
    /// Curves through the points, in order.
    #[default]
    Line,
    /// One marker per point.
    Scatter,
    /// A curve in three dimensions through (`x`, `y`, `z`), the ground on `x` and `y` at one
    /// scale.
    Path3d,
}

/// Where a plot reads its columns.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PlotSource {
    /// The run's time series (`timeseries.csv`).
    #[default]
    Timeseries,
    /// Lists in the report's `metrics`, by name (a dotted name reaches into objects).
    Metrics,
}

fn unit_scale() -> f64 {
    1.0
}

/// The flight modes read off a finished trajectory (a reusable analysis of the time series):
/// each node takes the first mode whose conditions all hold, runs of one mode become stretches,
/// and a stretch shorter than `min_duration` joins the one before it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FlightModesSpec {
    /// The modes in priority order.
    pub modes: Vec<FlightModeSpec>,
    /// Shortest stretch kept, s (a phugoid's flicker between climb and descent is not a mode).
    #[serde(default)]
    pub min_duration: f64,
    /// Named events over the time series' columns (`battery_empty: "E_batt <= 0"`): each is
    /// reported at every instant it becomes true, between two rows by linear interpolation,
    /// as a simulation reports its events.
    #[serde(default)]
    pub events: IndexMap<String, String>,
}

/// One flight mode: its name and when a node is in it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FlightModeSpec {
    /// The mode's name.
    pub name: String,
    /// Conditions over the time series' columns (`"hdot >= 0.1"`), all of which hold in the
    /// mode; none makes it the default.
    #[serde(default)]
    pub when: Vec<String>,
}
