//! `solar.position`: the sun's zenith and azimuth along a trajectory, for one site and day.
//!
//! NREL's Solar Position Algorithm (Reda and Andreas, Solar Energy 76, 2004) comes from the
//! `solar-positioning` crate (its SPA tests against NREL's reference data; ±0.0003°). As the
//! paper does, the component tabulates it once at setup, every `step` seconds of the day, and
//! interpolates the table along the trajectory with a cubic Hermite spline (Catmull–Rom slopes,
//! continuous first derivatives). The interpolation is written here because it must run on the
//! engine's dual numbers, which no spline crate takes. At a one-minute step its error is far
//! below SPA's own (tested against direct SPA over the design day). The azimuth is unwrapped
//! before interpolating, so it passes north at night without a jump of 360°.
//!
//! The table is kept once per process for each distinct set of options ([`SunTable::for_site`]):
//! a receding horizon builds its model afresh for every horizon, 576 a day, and each table is
//! 2,162 SPA evaluations, which came to 3.4 % of the whole path's time when each one was
//! tabulated again.
//!
//! Time is the input, in seconds after the start of the table (local standard midnight of
//! `date` by default); zenith and azimuth (from North, clockwise) are outputs in radians.

use schemars::JsonSchema;
use serde::Deserialize;
use solar_positioning::time::JulianDate;
use solar_positioning::{Location, RefractionCorrection, SolarPositions};
use solstice_engine::memo::Memo;
use solstice_engine::prelude::*;
use std::sync::Arc;

/// Options of `solar.position`; the defaults are the paper's site and design day.
#[derive(Clone, Debug, PartialEq, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PositionOptions {
    /// Latitude, degrees north.
    pub latitude: f64,
    /// Longitude, degrees east.
    pub longitude: f64,
    /// Observer height above sea level, m.
    pub height: f64,
    /// The day, `[year, month, day]` (local standard time).
    pub date: [i32; 3],
    /// Local standard time's offset from UTC, hours.
    pub timezone: f64,
    /// ΔT = TT − UT, s.
    pub delta_t: f64,
    /// Table step, s.
    pub step: f64,
    /// Length of the table from local midnight, s (a day and a half lets a 24 h flight start at
    /// dawn).
    pub span: f64,
    /// Atmospheric refraction `[pressure mbar, temperature °C]`; none by default (the aircraft
    /// flies above most of the atmosphere).
    pub refraction: Option<[f64; 2]>,
}

impl Default for PositionOptions {
    fn default() -> Self {
        Self {
            latitude: 35.0,
            longitude: -106.6,
            height: 18_288.0,
            date: [2017, 12, 21],
            timezone: -7.0,
            delta_t: 69.0,
            step: 60.0,
            span: 36.0 * 3600.0,
            refraction: None,
        }
    }
}

/// Sun position at one instant: (zenith, azimuth) in degrees, from SPA directly.
pub fn spa(options: &PositionOptions, seconds_after_midnight: f64) -> Result<(f64, f64), String> {
    let [y, m, d] = options.date;
    let month = u32::try_from(m).map_err(|_| format!("month {m} is out of range"))?;
    let day = u32::try_from(d).map_err(|_| format!("day {d} is out of range"))?;
    let midnight = JulianDate::from_utc(y, month, day, 0, 0, 0.0, options.delta_t)
        .map_err(|e| format!("date {y}-{m}-{d}: {e}"))?;
    // local standard time to UT
    let jd = midnight.julian_date() + (seconds_after_midnight / 3600.0 - options.timezone) / 24.0;
    let time = JulianDate::new(jd, options.delta_t).map_err(|e| e.to_string())?;
    let location = Location {
        latitude: options.latitude,
        longitude: options.longitude,
    };
    let refraction = match options.refraction {
        Some([p, t]) => Some(RefractionCorrection::new(p, t).map_err(|e| e.to_string())?),
        None => None,
    };
    let position = SolarPositions::new()
        .at_from_julian(time, location, options.height, refraction)
        .map_err(|e| e.to_string())?;
    Ok((position.zenith_angle(), position.azimuth()))
}

/// The sun's zenith and unwrapped azimuth at every node of a day's table, radians.
#[derive(Debug, PartialEq)]
pub struct SunTable {
    /// Zenith at each node, from one step before local midnight.
    pub zenith: Vec<f64>,
    /// Azimuth at each node, unwrapped (no jump of 2π between neighbours).
    pub azimuth: Vec<f64>,
}

/// How many tables the process keeps (a run uses one site and day; a few leave room for tests
/// and sweeps over sites).
const KEPT_TABLES: usize = 8;

impl SunTable {
    /// Tabulates SPA over the day for these options.
    pub fn tabulate(options: &PositionOptions) -> Result<Self, String> {
        // one node before midnight too, so that a trajectory starting at 0 can be differenced
        let n = (options.span / options.step).ceil() as usize + 2;
        let (mut zenith, mut azimuth) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for k in 0..n {
            let (z, a) = spa(options, (k as f64 - 1.0) * options.step)?;
            zenith.push(z.to_radians());
            let mut a = a.to_radians();
            if let Some(&prev) = azimuth.last() {
                let turn = std::f64::consts::TAU;
                while a - prev > std::f64::consts::PI {
                    a -= turn;
                }
                while prev - a > std::f64::consts::PI {
                    a += turn;
                }
            }
            azimuth.push(a);
        }
        Ok(Self { zenith, azimuth })
    }

    /// The table for these options, tabulated on first use and shared after (the most recent
    /// [`KEPT_TABLES`] sets of options are kept).
    pub fn for_site(options: &PositionOptions) -> Result<Arc<Self>, String> {
        static TABLES: Memo<PositionOptions, Arc<SunTable>> = Memo::new(KEPT_TABLES);
        TABLES.get_or_try_insert_with(options.clone(), |o| Self::tabulate(o).map(Arc::new))
    }
}

/// The component.
#[derive(Clone, Debug)]
pub struct Position {
    options: PositionOptions,
    /// The day's table, shared with every other component of the same site and day.
    table: Arc<SunTable>,
    handles: Option<(Input, Output, Output)>,
}

impl Position {
    /// Tabulates the day; bad sites and dates are errors here.
    pub fn new(options: PositionOptions) -> Result<Self, String> {
        if !(-90.0..=90.0).contains(&options.latitude) {
            return Err(format!("latitude {} is outside −90…90°", options.latitude));
        }
        if !(-180.0..=180.0).contains(&options.longitude) {
            return Err(format!(
                "longitude {} is outside −180…180°",
                options.longitude
            ));
        }
        if !(options.step > 0.0 && options.span > 2.0 * options.step) {
            return Err(format!(
                "need step > 0 and span > 2·step, found {} and {}",
                options.step, options.span
            ));
        }
        let table = SunTable::for_site(&options)?;
        Ok(Self {
            options,
            table,
            handles: None,
        })
    }

    /// The table's value at `t` (s) by cubic Hermite interpolation.
    fn interpolate<S: Scalar>(&self, table: &[f64], t: S) -> Result<S, ComputeError> {
        let h = self.options.step;
        let x = t.value() / h + 1.0;
        let last = table.len() - 1;
        if !(x >= 0.0 && x <= last as f64) {
            return Err(ComputeError::new(format!(
                "time {} s is outside the sun table ({} to {} s after local midnight of {:?})",
                t.value(),
                -h,
                (last as f64 - 1.0) * h,
                self.options.date
            )));
        }
        let k = (x.floor() as usize).min(last - 1);
        let slope = |j: usize| {
            let (a, b) = (j.saturating_sub(1), (j + 1).min(last));
            (table[b] - table[a]) / (b - a) as f64
        };
        let (p0, p1, m0, m1) = (table[k], table[k + 1], slope(k), slope(k + 1));
        let s = t / h + (1.0 - k as f64);
        let s2 = s * s;
        let s3 = s2 * s;
        Ok((s3 * 2.0 - s2 * 3.0 + 1.0) * p0
            + (s3 - s2 * 2.0 + s) * m0
            + (-(s3 * 2.0) + s2 * 3.0) * p1
            + (s3 - s2) * m1)
    }
}

impl ExplicitComponent for Position {
    fn setup(&mut self, io: &mut Io) {
        let n = io.nodes();
        let t = io.add_input(
            "time_of_day",
            VarSpec::vector(n, 43_200.0)
                .units("s")
                .describe("seconds after local standard midnight"),
        );
        let z = io.add_output(
            "zenith",
            VarSpec::vector(n, 1.0)
                .units("rad")
                .describe("solar zenith"),
        );
        let a = io.add_output(
            "azimuth",
            VarSpec::vector(n, 3.0)
                .units("rad")
                .describe("solar azimuth from North, clockwise (unwrapped)"),
        );
        io.declare_partials(z, t, Sparsity::Diagonal);
        io.declare_partials(a, t, Sparsity::Diagonal);
        self.handles = Some((t, z, a));
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let (t, z, a) = self
            .handles
            .ok_or_else(|| ComputeError::new("setup not run"))?;
        for (k, &tk) in i[t].iter().enumerate() {
            o[z][k] = self.interpolate(&self.table.zenith, tk)?;
            o[a][k] = self.interpolate(&self.table.azimuth, tk)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{fd_check, Table};

    /// The SPA paper's example (Reda and Andreas 2004, Table A5.1): 2003-10-17 12:30:30 local,
    /// UTC−7, 39.742476 N, 105.1786 W, 1830.14 m, 820 mbar, 11 °C, ΔT = 67 s: zenith
    /// 50.11162°, azimuth 194.34024° (to the printed five decimals).
    #[test]
    fn the_spa_paper_case() {
        let options = PositionOptions {
            latitude: 39.742476,
            longitude: -105.1786,
            height: 1830.14,
            date: [2003, 10, 17],
            timezone: -7.0,
            delta_t: 67.0,
            refraction: Some([820.0, 11.0]),
            ..Default::default()
        };
        let (z, a) = spa(&options, 12.0 * 3600.0 + 30.0 * 60.0 + 30.0).unwrap();
        assert!((z - 50.11162).abs() < 1e-5, "zenith {z}");
        assert!((a - 194.34024).abs() < 1e-5, "azimuth {a}");
    }

    /// The interpolated table against SPA itself, every 7 s of the design day: the issue asks
    /// for 0.005°.
    #[test]
    fn the_table_follows_spa_over_the_design_day() {
        let options = PositionOptions::default();
        let sun = Position::new(options.clone()).unwrap();
        let mut worst: f64 = 0.0;
        let mut t = 0.0;
        while t < 86_400.0 {
            let (z, a) = spa(&options, t).unwrap();
            let zi = sun.interpolate(&sun.table.zenith, t).unwrap().to_degrees();
            let ai = sun
                .interpolate(&sun.table.azimuth, t)
                .unwrap()
                .to_degrees()
                .rem_euclid(360.0);
            let da = (ai - a + 180.0).rem_euclid(360.0) - 180.0;
            worst = worst.max((zi - z).abs()).max(da.abs());
            t += 7.0;
        }
        assert!(worst < 0.005, "largest difference {worst}°");
    }

    /// The shared table is the one a fresh tabulation gives, components of one site and day
    /// share it, and another day or height gets its own.
    #[test]
    fn components_of_one_site_and_day_share_one_table() {
        let options = PositionOptions::default();
        let (a, b) = (
            Position::new(options.clone()).unwrap(),
            Position::new(options.clone()).unwrap(),
        );
        assert!(Arc::ptr_eq(&a.table, &b.table));
        assert_eq!(*a.table, SunTable::tabulate(&options).unwrap());
        for other in [
            PositionOptions {
                date: [2017, 6, 21],
                ..options.clone()
            },
            PositionOptions {
                height: 20_000.0,
                ..options.clone()
            },
        ] {
            let c = Position::new(other.clone()).unwrap();
            assert!(!Arc::ptr_eq(&a.table, &c.table));
            assert_eq!(*c.table, SunTable::tabulate(&other).unwrap());
            assert_ne!(c.table.zenith, a.table.zenith);
        }
    }

    /// Threads that ask for the same new table at once all get one table: the cache checks
    /// again after tabulating, so a tabulation that lost the race is dropped (CI once caught
    /// two parallel tests holding two copies).
    #[test]
    fn threads_that_race_for_one_table_share_it() {
        let options = PositionOptions {
            height: 17_345.0,
            ..PositionOptions::default()
        };
        let start = std::sync::Barrier::new(4);
        let tables: Vec<Arc<SunTable>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..4)
                .map(|_| {
                    s.spawn(|| {
                        start.wait();
                        SunTable::for_site(&options).unwrap()
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        let kept = SunTable::for_site(&options).unwrap();
        for t in &tables {
            assert!(Arc::ptr_eq(t, &kept));
        }
    }

    /// SMARTS's own sun position at 20 km over Albuquerque on 2016-12-21 (the reference folder's
    /// table, its own algorithm, a year before the design day): zenith within 0.05° while the
    /// sun is up.
    #[test]
    fn agrees_with_the_smarts_reference_day() {
        let table = Table::parse(include_str!(
            "../../data/reference/smarts_albuquerque_20km_2016_12_21.csv"
        ));
        let options = PositionOptions {
            latitude: 35.0853,
            longitude: -106.6056,
            height: 20_000.0,
            date: [2016, 12, 21],
            ..Default::default()
        };
        let hours = table.column("hour");
        let zeniths = table.column("Solar Zenith (deg)");
        let dni = table.column("Direct Tracking");
        let mut checked = 0;
        for ((h, z), q) in hours.iter().zip(&zeniths).zip(&dni) {
            if *q > 0.0 && *z < 85.0 {
                let (zs, _) = spa(&options, h * 3600.0).unwrap();
                assert!((zs - z).abs() < 0.05, "at {h} h: SPA {zs}, SMARTS {z}");
                checked += 1;
            }
        }
        assert!(checked > 400, "{checked}");
    }

    #[test]
    fn partials_and_bad_input() {
        let mut d = AutoDiff::explicit_on(Position::new(Default::default()).unwrap(), 3).unwrap();
        fd_check(&mut d, &[30_000.0, 43_210.0, 61_111.0], 1e-5);
        let mut y = [0.0; 6];
        let e = d.solve(&[-65.0, 0.0, 0.0], &mut y).unwrap_err();
        assert!(e.message.contains("outside the sun table"), "{}", e.message);
        let e = Position::new(PositionOptions {
            latitude: 95.0,
            ..Default::default()
        })
        .unwrap_err();
        assert!(e.contains("latitude 95"), "{e}");
    }
}
