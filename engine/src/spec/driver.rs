//! Driver (coupling strategy) and optimizer selection.

use crate::optimize::{IpmSettings, SqpSettings};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The coupling strategy, chosen by `type`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum DriverSpec {
    /// Run the model once, coupling solvers included.
    #[default]
    Analysis,
    /// One optimization over the design variables, with coupling solvers in every evaluation.
    Mdf {
        /// Total-derivative mode.
        #[serde(default)]
        totals: TotalsMode,
    },
    /// One NLP that owns the design variables and the coupling variables of every coupled block
    /// and implicit component, with their residuals as equality constraints (all-at-once, SAND);
    /// exact sparse derivatives, Hessians included.
    Monolithic {
        /// Where the output variables start.
        #[serde(default)]
        initialize: MonolithicStart,
        /// How the outputs of explicit components outside coupled blocks enter the NLP.
        #[serde(default)]
        explicit_outputs: ExplicitOutputs,
    },
    /// A long phase solved as a chain of shorter horizons, each warm-started from the last.
    RecedingHorizon(RecedingHorizonSpec),
    /// The file's `subproblems` optimized in turn, each over its own design variables with the
    /// others held, repeated to a fixed point (block Gauss–Seidel, the seed paper's scheme).
    GaussSeidel(GaussSeidelDriverSpec),
    /// Analytical target cascading over the file's `atc` hierarchy: each element solves its own
    /// NLP with augmented-Lagrangian penalties on its inconsistencies (alternating directions),
    /// and an outer loop updates the multipliers and grows the weights (Tosserams et al. 2006).
    Atc(AtcDriverSpec),
    /// The phase flown forward in time by the file's `simulation` mode logic: at every instant
    /// the active mode's equations fix the free controls, and the states are integrated.
    Simulate(SimulateDriverSpec),
}

/// Settings of the `simulate` driver.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SimulateDriverSpec {
    /// The integration scheme between nodes.
    #[serde(default)]
    pub integrator: Integrator,
    /// Integration steps between consecutive nodes of the phase's grid.
    #[serde(default = "default_substeps")]
    pub substeps: usize,
    /// Newton tolerance on a mode's equations, relative to each equation's Jacobian row.
    #[serde(default = "default_mode_tolerance")]
    pub tolerance: f64,
    /// Newton iterations per solve at most.
    #[serde(default = "default_mode_iterations")]
    pub max_iterations: usize,
}

impl Default for SimulateDriverSpec {
    fn default() -> Self {
        Self {
            integrator: Integrator::default(),
            substeps: default_substeps(),
            tolerance: default_mode_tolerance(),
            max_iterations: default_mode_iterations(),
        }
    }
}

/// A fixed-step integrator.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// Classical fourth-order Runge–Kutta, the mode's equations solved at every stage.
    #[default]
    Rk4,
    /// Forward Euler.
    Euler,
}

fn default_substeps() -> usize {
    1
}

fn default_mode_tolerance() -> f64 {
    1e-10
}

fn default_mode_iterations() -> usize {
    30
}

/// Settings of the `atc` driver.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AtcDriverSpec {
    /// Outer (multiplier-update) iterations at most.
    #[serde(default = "default_atc_iterations")]
    pub max_iterations: usize,
    /// Converged when every inconsistency is below this (absolute)...
    #[serde(default = "default_consistency")]
    pub consistency_tolerance: f64,
    /// ...and the top objective changed by less than this (relative to `max(1, |f|)`).
    #[serde(default = "default_objective_change")]
    pub objective_tolerance: f64,
    /// Initial quadratic penalty weight of every link.
    #[serde(default = "default_weight")]
    pub initial_weight: f64,
    /// Weight growth factor β. The default, 1, keeps the weights fixed: the alternating
    /// (one solve per element per outer iteration) form converges with fixed weights, and
    /// growing them stiffens the coupling between its solves until they stall short of the
    /// optimum (Sellar from w = 3 with β = 1.1 stops at f = 4.60; Kim 2003 with the exact-inner-loop
    /// values β = 2.2, γ = 0.4 at f = 18.1).
    #[serde(default = "default_beta")]
    pub beta: f64,
    /// The weights grow when the inconsistency falls by less than this factor γ.
    #[serde(default = "default_gamma")]
    pub gamma: f64,
    /// Passes of element solves per multiplier update, at most. One is the alternating
    /// (ADMM) form; more repeat the passes with the multipliers held until targets and
    /// responses change by less than `inner_tolerance`, which lets the weights grow safely.
    #[serde(default = "default_inner_iterations")]
    pub inner_iterations: usize,
    /// Settling tolerance of the inner passes (absolute).
    #[serde(default = "default_inner_tolerance")]
    pub inner_tolerance: f64,
}

fn default_inner_iterations() -> usize {
    1
}

fn default_inner_tolerance() -> f64 {
    1e-6
}

impl Default for AtcDriverSpec {
    fn default() -> Self {
        Self {
            max_iterations: default_atc_iterations(),
            consistency_tolerance: default_consistency(),
            objective_tolerance: default_objective_change(),
            initial_weight: default_weight(),
            beta: default_beta(),
            gamma: default_gamma(),
            inner_iterations: default_inner_iterations(),
            inner_tolerance: default_inner_tolerance(),
        }
    }
}

fn default_atc_iterations() -> usize {
    200
}

fn default_consistency() -> f64 {
    1e-5
}

fn default_objective_change() -> f64 {
    1e-6
}

fn default_weight() -> f64 {
    1.0
}

fn default_beta() -> f64 {
    1.0
}

fn default_gamma() -> f64 {
    0.4
}

/// Settings of the `gauss_seidel` driver.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GaussSeidelDriverSpec {
    /// Sweeps over the sub-problems at most.
    #[serde(default = "default_sweeps")]
    pub max_iterations: usize,
    /// Converged when a sweep changes every design variable and coupling quantity by less than
    /// this, relative to `max(1, |value|)`.
    #[serde(default = "default_sweep_tolerance")]
    pub tolerance: f64,
    /// Each sub-problem's step is taken times this (1: plain Gauss–Seidel; below 1: damped).
    #[serde(default = "default_relaxation")]
    pub relaxation: f64,
    /// Model quantities whose change also decides convergence (e.g. coupling variables).
    #[serde(default)]
    pub coupling: Vec<String>,
    /// Model quantities recorded after every sweep.
    #[serde(default)]
    pub metrics: Vec<String>,
    /// For scenarios: the one whose time series the run reports (and writes to
    /// `timeseries.csv`); the last scenario with a time series when absent.
    #[serde(default)]
    pub timeseries_from: Option<String>,
    /// For scenarios: formulas evaluated once after the last sweep, over every quantity's final
    /// value and, as `first_NAME`, its value after the first sweep (a gain against the first
    /// iteration's baseline, say). Their values join `metrics`; a dotted name
    /// (`propulsion.Kv`) puts its value in an object (`metrics.propulsion.Kv`).
    #[serde(default)]
    pub summary: indexmap::IndexMap<String, String>,
    /// For scenarios: go on with the next scenario after one that failed or was infeasible (a
    /// path that stopped at a horizon, say), which then reads what the failed one left. By default the sweeps stop
    /// there, as `failed`: the scenarios after it would work from a broken result.
    #[serde(default)]
    pub continue_after_failure: bool,
}

impl Default for GaussSeidelDriverSpec {
    fn default() -> Self {
        Self {
            max_iterations: default_sweeps(),
            tolerance: default_sweep_tolerance(),
            relaxation: default_relaxation(),
            coupling: Vec::new(),
            metrics: Vec::new(),
            timeseries_from: None,
            summary: Default::default(),
            continue_after_failure: false,
        }
    }
}

fn default_sweeps() -> usize {
    50
}

fn default_sweep_tolerance() -> f64 {
    1e-6
}

fn default_relaxation() -> f64 {
    1.0
}

/// Settings of the receding-horizon driver; steps are the phase's segments.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RecedingHorizonSpec {
    /// Steps in each horizon.
    pub horizon: usize,
    /// Steps of each horizon kept in the trajectory (at least `shift`).
    pub keep: usize,
    /// Steps the window advances between horizons.
    pub shift: usize,
    /// Attempts per horizon before the run stops: the previous horizon shifted (with its
    /// multipliers under `primal_dual`), its primal values alone with a fresh barrier, a
    /// simulation from the horizon's start with every control held where the last horizon's
    /// kept part ended (the `simulate` driver's integrator), the file's own guesses, then the
    /// shifted values at a 100× looser tolerance.
    #[serde(default = "default_attempts")]
    pub attempts: usize,
    /// What each horizon takes from the last one.
    #[serde(default)]
    pub warm_start: HorizonWarmStart,
    /// How the steps a shifted horizon adds past the last one's end are guessed.
    #[serde(default)]
    pub tail: HorizonTail,
    /// The accuracy check: the stitched trajectory's held controls replayed by RK4 from the
    /// phase's start, its differences from the collocation in `metrics.replay`.
    #[serde(default)]
    pub replay: Option<ReplaySpec>,
}

/// The accuracy check of a receding-horizon trajectory.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ReplaySpec {
    /// RK4 steps per control step.
    #[serde(default = "default_replay_substeps")]
    pub substeps: usize,
    /// Controls solved for instead of held, by the output that follows the optimum: `{P_total:
    /// P_battery}` frees the battery's power so that the power surplus is the optimum's step
    /// mean, and the battery takes what the replayed flight really needs.
    #[serde(default)]
    pub solve: indexmap::IndexMap<String, String>,
    /// Start the replay again from the collocation's states every this many steps. Open loop
    /// over a whole day, a neutrally stable mode (an aircraft's heading and position) drifts
    /// and takes the rest with it (the panels then face the sun differently); restarted, each
    /// window measures the transcription alone, and `accumulated_difference` sums the
    /// windows' end differences.
    #[serde(default)]
    pub restart_every: Option<usize>,
    /// A tracking autopilot flying the plan, by held control. At every sub-step a tracked
    /// control is its planned step value plus `Σ gain·(planned state − flown state)`, within
    /// its bounds, with the planned states read off the collocation's polynomial. Empty, the
    /// replay is open loop. `metrics.replay.tracking` reports each control's corrections.
    #[serde(default)]
    pub track: indexmap::IndexMap<String, TrackSpec>,
}

/// One control's tracking law in the replay.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TrackSpec {
    /// Each state's gain, in the control's units per the state's: `{gamma: 0.3}` on `alpha`
    /// pitches up when the flown flight-path angle falls below the plan's.
    pub gains: indexmap::IndexMap<String, f64>,
    /// A limit of the corrected control tighter than its bound (an angle of attack that keeps
    /// CL on its path bound, say); the control's own bound otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower: Option<f64>,
    /// See `lower`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub upper: Option<f64>,
    /// Envelope protection: outputs of the phase the correction must keep within bounds
    /// (`{torque: {lower: 0}}`: the propeller is not slowed into windmilling). Where the
    /// corrected control would take one outside, the correction is cut back until it holds.
    #[serde(default, skip_serializing_if = "indexmap::IndexMap::is_empty")]
    pub protect: indexmap::IndexMap<String, EnvelopeSpec>,
}

/// The bounds an output keeps under a tracking law's correction.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EnvelopeSpec {
    /// Lower bound.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower: Option<f64>,
    /// Upper bound.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub upper: Option<f64>,
}

fn default_replay_substeps() -> usize {
    20
}

/// The guess for the steps a shifted horizon adds past the previous horizon's end.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum HorizonTail {
    /// Flown by the `simulate` driver's integrator from the previous horizon's last state,
    /// every control held at its last value: the guess satisfies the dynamics.
    #[default]
    Simulate,
    /// The previous horizon's last node repeated (its states frozen, so the added steps start
    /// with defects of a whole step's change).
    Repeat,
}

/// What a receding horizon's NLP starts from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum HorizonWarmStart {
    /// The previous horizon's states and controls, shifted.
    Primal,
    /// Those and its multipliers, shifted, with the interior point started close to them.
    #[default]
    PrimalDual,
}

fn default_attempts() -> usize {
    5
}

/// The starting values of a monolithic NLP's output variables.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MonolithicStart {
    /// One analysis (coupling solvers included) at the initial design; defaults if it fails.
    #[default]
    Analysis,
    /// The components' declared defaults.
    Defaults,
}

/// How a monolithic NLP treats the outputs of explicit components outside coupled blocks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ExplicitOutputs {
    /// Each is its formula of the NLP variables, composed through the chain rule (first and
    /// second order): the NLP is as small as the problem, as CasADi's expression graphs make it.
    #[default]
    Substitute,
    /// Each read output is an NLP variable with `y − f(x) = 0` as an equality (plain SAND).
    Variables,
}

impl DriverSpec {
    /// The driver's name as the YAML spells it.
    pub fn name(&self) -> &'static str {
        match self {
            DriverSpec::Analysis => "analysis",
            DriverSpec::Mdf { .. } => "mdf",
            DriverSpec::Monolithic { .. } => "monolithic",
            DriverSpec::RecedingHorizon(_) => "receding_horizon",
            DriverSpec::GaussSeidel(_) => "gauss_seidel",
            DriverSpec::Atc(_) => "atc",
            DriverSpec::Simulate(_) => "simulate",
        }
    }
}

/// How total derivatives are solved.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum TotalsMode {
    /// Forward or adjoint, whichever needs fewer solves.
    #[default]
    Auto,
    /// One solve per design-variable element.
    Forward,
    /// One solve per objective or constraint element.
    Adjoint,
}

/// The optimizer, chosen by `type`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum OptimizerSpec {
    /// SLSQP-class sequential quadratic programming (small dense problems).
    Sqp(SqpSettings),
    /// Sparse primal-dual interior point (pounce, an IPOPT port), for large sparse problems.
    Ipm(IpmSettings),
}

impl Default for OptimizerSpec {
    fn default() -> Self {
        OptimizerSpec::Sqp(SqpSettings::default())
    }
}

impl OptimizerSpec {
    /// The optimizer's name as the YAML spells it.
    pub fn name(&self) -> &'static str {
        match self {
            OptimizerSpec::Sqp(_) => "sqp",
            OptimizerSpec::Ipm(_) => "ipm",
        }
    }

    /// Checks the settings; the error has the failing key under `optimizer` (`tolerance`,
    /// `options.mu_init`).
    pub fn check(&self) -> Result<(), (String, String)> {
        match self {
            OptimizerSpec::Sqp(s) => s.check(),
            OptimizerSpec::Ipm(s) => s.check(),
        }
    }

    /// The same optimizer with its tolerances loosened by `factor` (a retry's fallback).
    pub fn loosened(&self, factor: f64) -> Self {
        let mut o = self.clone();
        match &mut o {
            OptimizerSpec::Sqp(s) => {
                s.tolerance *= factor;
                s.constraint_tolerance *= factor;
            }
            OptimizerSpec::Ipm(s) => {
                s.tolerance *= factor;
                s.constraint_tolerance *= factor;
            }
        }
        o
    }

    /// The same settings, set to start from given multipliers as well as a given point (IPOPT's
    /// warm-start options, unless the YAML sets them: the point, the slacks and the bound
    /// multipliers are pushed 1e-2 inside their bounds, and the barrier starts at 1e-2, the
    /// size of those pushes). `sqp` has no such start and is returned unchanged.
    ///
    /// The pushes were 1e-9 before: a shifted start then sits on its active bounds with a
    /// barrier far above its complementarity, and on the SRHALE day 182 warm starts failed
    /// (most in the restoration phase at iteration 0) before the ladder's fresh barrier solved
    /// them. At 1e-2 none failed, and the day took 20,882 iterations against 27,899, to an end
    /// 0.13 % apart (measured 2026-12-13; 1e-3 and 1e-5 were worse than 1e-9 on a 2 h chain,
    /// 1e-1 as good as 1e-2).
    pub fn warm_started(&self) -> Self {
        let mut o = self.clone();
        if let OptimizerSpec::Ipm(s) = &mut o {
            s.warm_start = true;
            for (key, value) in [
                ("warm_start_bound_push", 1e-2),
                ("warm_start_bound_frac", 1e-2),
                ("warm_start_slack_bound_push", 1e-2),
                ("warm_start_slack_bound_frac", 1e-2),
                ("warm_start_mult_bound_push", 1e-2),
                ("mu_init", 1e-2),
            ] {
                s.options
                    .entry(key.to_string())
                    .or_insert_with(|| serde_json::json!(value));
            }
        }
        o
    }

    /// The constraint tolerance the optimizer works to.
    pub fn constraint_tolerance(&self) -> f64 {
        match self {
            OptimizerSpec::Sqp(s) => s.constraint_tolerance,
            OptimizerSpec::Ipm(s) => s.constraint_tolerance,
        }
    }

    /// Whether the caller should print the iteration table.
    pub fn print(&self) -> bool {
        match self {
            OptimizerSpec::Sqp(s) => s.print,
            OptimizerSpec::Ipm(s) => s.print,
        }
    }

    /// A fresh optimizer of this kind.
    pub fn build(&self) -> Box<dyn crate::optimize::Optimizer> {
        match self {
            OptimizerSpec::Sqp(s) => Box::new(crate::optimize::Sqp::new(s.clone())),
            OptimizerSpec::Ipm(s) => Box::new(crate::optimize::Ipm::new(s.clone())),
        }
    }
}
