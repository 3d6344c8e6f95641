//! Time marching under the mode logic: the active mode's equations solved by Newton at every
//! stage, fixed-step integration between the grid's nodes, and transitions located inside the
//! step where their condition becomes true (regula falsi on the step fraction).
//!
//! A semi-explicit DAE is integrated here (the free controls are algebraic variables); a crate
//! such as diffsol integrates ODEs with its own adaptive steps, but the seed paper's scheme is a
//! fixed 15 s step with mode changes inside it, which is a short loop over the engine's own
//! model and totals.

use super::plan::{Mode, SimulationPlan, Target};
use crate::spec::{Integrator, SimulateDriverSpec, TotalsMode};
use nalgebra::{DMatrix, DVector};

/// Why a march ended early.
#[derive(Clone, Debug, PartialEq)]
pub enum Interrupt {
    /// A `stop` transition fired.
    Stop {
        /// Time, s.
        time: f64,
        /// The transition's reason.
        reason: String,
    },
    /// The mode's equations could not be solved, or the model failed.
    Failure {
        /// Time, s.
        time: f64,
        /// What happened.
        message: String,
    },
}

/// The marching state: the plan's model, the active mode and the counters.
pub struct Marcher<'a> {
    plan: &'a mut SimulationPlan,
    settings: &'a SimulateDriverSpec,
    /// The active mode.
    pub mode: usize,
    /// Newton iterations so far.
    pub newton_iterations: usize,
    /// Model runs so far.
    pub model_runs: usize,
    /// Jacobians of mode equations computed so far.
    pub jacobians: usize,
    /// (mode, start time) of every stretch flown in one mode.
    pub history: Vec<(usize, f64)>,
    /// (event, time) of every event.
    pub events: Vec<(usize, f64)>,
    /// The `(t, s)` the model is settled at, with the controls and targets as they are: a
    /// stage that asks for that point again (the next step's first stage, the settle before
    /// and after a step) reuses the solution instead of solving the mode once more.
    settled: Option<(f64, Vec<f64>)>,
}

impl<'a> Marcher<'a> {
    /// A marcher at the plan's initial mode.
    pub fn new(plan: &'a mut SimulationPlan, settings: &'a SimulateDriverSpec) -> Self {
        let mode = plan.initial_mode;
        Self {
            plan,
            settings,
            mode,
            newton_iterations: 0,
            model_runs: 0,
            jacobians: 0,
            history: Vec::new(),
            events: Vec::new(),
            settled: None,
        }
    }

    /// Holds control `control` (by index) at `value` in the active mode from now on, if the
    /// mode holds it.
    pub fn hold(&mut self, control: usize, value: f64) {
        if let Some(h) = self.plan.modes[self.mode]
            .held
            .iter_mut()
            .find(|(k, _)| *k == control)
        {
            if h.1.to_bits() != value.to_bits() {
                h.1 = value;
                self.settled = None;
            }
        }
    }

    /// Sets the target value of the active mode's equation `equation` (by index) from now on.
    pub fn set_target(&mut self, equation: usize, value: f64) {
        if let Some(e) = self.plan.modes[self.mode].equations.get_mut(equation) {
            if e.1.to_bits() != value.to_bits() {
                e.1 = value;
                self.settled = None;
            }
        }
    }

    /// The plan (for reading values).
    pub fn plan(&self) -> &SimulationPlan {
        self.plan
    }

    fn set_point(&mut self, t: f64, s: &[f64]) {
        let core = &mut self.plan.model.core;
        if let Some(r) = &self.plan.time {
            let g = core.global_range(r).start;
            core.values[g] = t;
        }
        for (state, &v) in self.plan.states.iter().zip(s) {
            let g = core.global_range(&state.var).start;
            core.values[g] = v;
        }
    }

    /// Solves the active mode's equations at the current time and states, from the controls'
    /// current values.
    pub fn solve(&mut self) -> Result<(), String> {
        let plan = &mut *self.plan;
        let mode: &mut Mode = &mut plan.modes[self.mode];
        for &(k, v) in &mode.held {
            let g = plan.model.core.global_range(&plan.controls[k].var).start;
            plan.model.core.values[g] = v;
        }
        let free: Vec<usize> = mode
            .free
            .iter()
            .map(|&k| plan.model.core.global_range(&plan.controls[k].var).start)
            .collect();
        let rows: Vec<(usize, f64)> = mode
            .equations
            .iter()
            .map(|(r, v)| (plan.model.core.global_range(r).start, *v))
            .collect();
        self.model_runs += 1;
        plan.model.run().map_err(|e| e.to_string())?;
        let Some(totals) = mode.totals.as_mut() else {
            return Ok(());
        };
        let n = free.len();
        let residual = |core: &crate::model::ModelCore| -> DVector<f64> {
            DVector::from_iterator(n, rows.iter().map(|&(g, v)| core.values[g] - v))
        };
        let mut f = residual(&plan.model.core);
        let mut scale: Option<Vec<f64>> = None;
        let tolerance = self.settings.tolerance;
        let converged =
            |f: &DVector<f64>, rs: &[f64]| f.iter().zip(rs).all(|(v, s)| v.abs() <= tolerance * s);
        for _ in 0..self.settings.max_iterations {
            // after a step, the residuals are tested before another Jacobian is paid for
            if scale.as_deref().is_some_and(|rs| converged(&f, rs)) {
                return Ok(());
            }
            self.jacobians += 1;
            let jac = totals
                .compute(&mut plan.model.core, TotalsMode::Auto)
                .map_err(|e| e.to_string())?;
            let x: Vec<f64> = free.iter().map(|&g| plan.model.core.values[g]).collect();
            // each equation's size for a relative change of the controls (units-free)
            let rs = scale.get_or_insert_with(|| {
                (0..n)
                    .map(|i| {
                        (0..n)
                            .map(|j| jac[i * n + j].abs() * x[j].abs().max(1.0))
                            .sum::<f64>()
                            .max(f64::MIN_POSITIVE)
                    })
                    .collect()
            });
            let merit = |f: &DVector<f64>| -> f64 {
                f.iter().zip(rs.iter()).map(|(v, s)| (v / s).powi(2)).sum()
            };
            if converged(&f, rs) {
                return Ok(());
            }
            self.newton_iterations += 1;
            let j = DMatrix::from_row_slice(n, n, &jac);
            let step = j
                .lu()
                .solve(&(-&f))
                .filter(|d| d.iter().all(|v| v.is_finite()))
                .ok_or_else(|| {
                    format!(
                        "mode `{}`: the Jacobian of its equations with respect to its free controls is singular",
                        mode.name
                    )
                })?;
            let m0 = merit(&f);
            let mut alpha = 1.0;
            let mut accepted = false;
            for _ in 0..30 {
                for (k, &g) in free.iter().enumerate() {
                    plan.model.core.values[g] = x[k] + alpha * step[k];
                }
                self.model_runs += 1;
                if plan.model.run().is_ok() {
                    let trial = residual(&plan.model.core);
                    if trial.iter().all(|v| v.is_finite())
                        && merit(&trial) <= (1.0 - 1e-4 * alpha) * m0
                    {
                        f = trial;
                        accepted = true;
                        break;
                    }
                }
                alpha *= 0.5;
            }
            if !accepted {
                for (k, &g) in free.iter().enumerate() {
                    plan.model.core.values[g] = x[k];
                }
                self.model_runs += 1;
                plan.model.run().map_err(|e| e.to_string())?;
                return Err(self.unsolved("no step reduces its residuals"));
            }
        }
        Err(self.unsolved(&format!(
            "Newton did not converge in {} iterations",
            self.settings.max_iterations
        )))
    }

    fn unsolved(&self, why: &str) -> String {
        let mode = &self.plan.modes[self.mode];
        let core = &self.plan.model.core;
        let residuals: Vec<String> = mode
            .equations
            .iter()
            .map(|(r, v)| {
                format!(
                    "{} = {:.6e} (wants {v})",
                    r.name,
                    core.values[core.global_range(r).start]
                )
            })
            .collect();
        let controls: Vec<String> = mode
            .free
            .iter()
            .map(|&k| {
                let c = &self.plan.controls[k];
                format!(
                    "{} = {:.6e}",
                    c.name,
                    core.values[core.global_range(&c.var).start]
                )
            })
            .collect();
        format!(
            "mode `{}`: its equations have no solution near the last one ({why}); {}; with {}",
            mode.name,
            residuals.join(", "),
            controls.join(", ")
        )
    }

    /// The states' rates at the model's current values.
    fn rates(&self) -> Vec<f64> {
        let core = &self.plan.model.core;
        self.plan
            .states
            .iter()
            .map(|s| core.values[core.global_range(&s.rate).start])
            .collect()
    }

    /// Sets `(t, s)`, solves the mode and returns the rates (those of the settled point
    /// without another solve, if the model is settled there).
    fn derivative(&mut self, t: f64, s: &[f64]) -> Result<Vec<f64>, String> {
        let here = |p: &(f64, Vec<f64>)| p.0.to_bits() == t.to_bits() && p.1 == s;
        if self.settled.as_ref().is_some_and(here) {
            return Ok(self.rates());
        }
        self.set_point(t, s);
        if let Err(e) = self.solve() {
            self.settled = None;
            return Err(e);
        }
        // the kept point's buffer is reused: this runs at every stage
        match &mut self.settled {
            Some((at, states)) => {
                *at = t;
                states.clear();
                states.extend_from_slice(s);
            }
            None => self.settled = Some((t, s.to_vec())),
        }
        Ok(self.rates())
    }

    /// Settles the model at `(t, s)` (the mode solved there).
    pub fn settle(&mut self, t: f64, s: &[f64]) -> Result<(), String> {
        self.derivative(t, s).map(|_| ())
    }

    /// One integration step of length `h` from `(t, s)`; the model is left settled at the end.
    fn step(&mut self, t: f64, s: &[f64], h: f64) -> Result<Vec<f64>, String> {
        let axpy = |a: &[f64], k: &[f64], c: f64| -> Vec<f64> {
            a.iter().zip(k).map(|(a, k)| a + c * k).collect()
        };
        let k1 = self.derivative(t, s)?;
        let next = match self.settings.integrator {
            Integrator::Euler => axpy(s, &k1, h),
            Integrator::Rk4 => {
                let k2 = self.derivative(t + h / 2.0, &axpy(s, &k1, h / 2.0))?;
                let k3 = self.derivative(t + h / 2.0, &axpy(s, &k2, h / 2.0))?;
                let k4 = self.derivative(t + h, &axpy(s, &k3, h))?;
                s.iter()
                    .enumerate()
                    .map(|(i, v)| v + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
                    .collect()
            }
        };
        self.settle(t + h, &next)?;
        Ok(next)
    }

    fn transition_values(&self) -> Vec<f64> {
        let core = &self.plan.model.core;
        self.plan.modes[self.mode]
            .transitions
            .iter()
            .map(|t| t.condition.value(core))
            .collect()
    }

    fn event_values(&self) -> Vec<f64> {
        let core = &self.plan.model.core;
        self.plan
            .events
            .iter()
            .map(|(_, c)| c.value(core))
            .collect()
    }

    /// Enters `mode` at `(t, s)`. Its transitions fire when their conditions *become* true
    /// from then on (zero crossings, as an ODE solver's events); one already true at entry
    /// waits until it has been false.
    pub fn enter(&mut self, mode: usize, t: f64, s: &[f64]) -> Result<(), Interrupt> {
        self.mode = mode;
        self.settled = None;
        self.record_mode(mode, t);
        self.settle(t, s)
            .map_err(|message| Interrupt::Failure { time: t, message })
    }

    /// Notes that `mode` is flown from `t`: a change at the instant of the last one replaces it,
    /// and a stretch that continues the one before it merges with it.
    fn record_mode(&mut self, mode: usize, t: f64) {
        let same_instant = |a: f64| (a - t).abs() <= 1e-9 * t.abs().max(1.0);
        match self.history.last().copied() {
            Some((_, at)) if same_instant(at) => {
                self.history.pop();
                if self.history.last().map(|h| h.0) != Some(mode) {
                    self.history.push((mode, at));
                }
            }
            Some((m, _)) if m == mode => {}
            _ => self.history.push((mode, t)),
        }
    }

    /// Integrates from `(t, s)` over `h`, changing modes where a transition fires; returns the
    /// states at `t + h`. The model is left settled there.
    pub fn advance(&mut self, t: f64, s: &[f64], h: f64) -> Result<Vec<f64>, Interrupt> {
        let mut t = t;
        let mut s = s.to_vec();
        let end = t + h;
        let mut guard = 0;
        while end - t > 1e-9 * h.abs().max(1.0) {
            guard += 1;
            let fail = |message: String| Interrupt::Failure { time: t, message };
            if guard > 4 * self.plan.modes.len() + 8 {
                return Err(fail("too many mode changes within one step".into()));
            }
            self.settle(t, &s).map_err(fail)?;
            let g0 = self.transition_values();
            let e0 = self.event_values();
            let piece = end - t;
            let s1 = self.step(t, &s, piece).map_err(fail)?;
            let g1 = self.transition_values();
            // the earliest transition that becomes true, by linear interpolation
            let crossing = g0
                .iter()
                .zip(&g1)
                .enumerate()
                .filter(|(_, (a, b))| **a < 0.0 && **b >= 0.0)
                .map(|(k, (a, b))| (k, a / (a - b)))
                .min_by(|x, y| x.1.total_cmp(&y.1));
            let Some((k, _)) = crossing else {
                self.record_events(t, piece, &e0);
                t = end;
                s = s1;
                continue;
            };
            // the step fraction where it becomes true, on the side where it is (the first
            // trial is the linear interpolation above)
            let mut at = s1;
            let hi = crate::driver::crossing::held_end(
                |theta| {
                    let trial = self.step(t, &s, theta * piece).map_err(fail)?;
                    let gt = self.transition_values()[k];
                    if gt >= 0.0 {
                        at = trial;
                    }
                    Ok(gt)
                },
                g0[k],
                g1[k],
                0.0,
            )?;
            // settle at the located instant (the last trial may have been before it)
            self.settle(t + hi * piece, &at).map_err(fail)?;
            self.record_events(t, hi * piece, &e0);
            t += hi * piece;
            s = at;
            match self.plan.modes[self.mode].transitions[k].target.clone() {
                Target::Stop(reason) => return Err(Interrupt::Stop { time: t, reason }),
                Target::Mode(m) => self.enter(m, t, &s)?,
            }
        }
        self.settle(end, &s)
            .map_err(|message| Interrupt::Failure { time: end, message })?;
        Ok(s)
    }

    /// Records the events that became true over a piece that started with values `e0` (the
    /// model is settled at the piece's end).
    fn record_events(&mut self, t: f64, piece: f64, e0: &[f64]) {
        let e1 = self.event_values();
        for (k, (&a, &b)) in e0.iter().zip(&e1).enumerate() {
            if let Some(at) = super::condition::crossing(t, a, t + piece, b) {
                self.events.push((k, at));
            }
        }
    }
}
