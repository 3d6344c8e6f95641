//! Settings of the interior-point optimizer, as the YAML spells them.

use indexmap::IndexMap;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Where the Hessian of the Lagrangian comes from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum HessianMode {
    /// Exact when the problem provides it, limited-memory BFGS otherwise.
    #[default]
    Auto,
    /// Exact; an error if the problem has none.
    Exact,
    /// Limited-memory BFGS.
    LimitedMemory,
}

/// The sparse symmetric solver of the KKT systems.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum LinearSolver {
    /// pounce's FERAL: a multifrontal LDLᵀ that also delays pivots between fronts.
    Feral,
    /// faer's supernodal LBLᵀ, Bunch–Kaufman pivoting within each supernode, behind a
    /// KKT-aware ordering: exact inertia, and 1.5× FERAL's speed on the SRHALE horizon at the
    /// same iterations. A solve that fails on it is re-run on FERAL.
    #[default]
    Faer,
}

/// What the faer backend does with a KKT matrix its LBLᵀ refuses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RefusedMatrix {
    /// Report it to pounce as singular; pounce perturbs it (and, after three such iterations,
    /// every later matrix of the solve).
    #[default]
    Perturb,
    /// Once per pattern, rebuild the ordering to pair the primal rows whose diagonal is exactly
    /// zero with multipliers, and factor again; what is still refused is reported singular.
    Reorder,
    /// As `reorder`, and what is still refused is factored by FERAL, which delays pivots
    /// across supernodes: its verdict and factor stand for the matrix, as MUMPS's would under
    /// IPOPT.
    Feral,
}

/// Settings of [`Ipm`](super::Ipm). Every field has a default; unknown keys are rejected.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct IpmSettings {
    /// Iteration limit.
    pub max_iterations: usize,
    /// Convergence tolerance on the scaled NLP error (IPOPT's `tol`).
    pub tolerance: f64,
    /// Largest acceptable constraint violation, absolute, unscaled (IPOPT's `constr_viol_tol`).
    pub constraint_tolerance: f64,
    /// Hessian source.
    pub hessian: HessianMode,
    /// The KKT systems' linear solver.
    pub linear_solver: LinearSolver,
    /// Barrier update: `monotone` (Fiacco–McCormick) or `adaptive`.
    pub mu_strategy: String,
    /// Start from the problem's multipliers when it keeps them (IPOPT's `warm_start_init_point`).
    pub warm_start: bool,
    /// `linear_solver: faer` only: after a KKT system whose unperturbed factorization had the
    /// wrong inertia, the unperturbed trials of up to this many next systems are taken as wrong
    /// without factoring them (pounce then starts from its last Hessian perturbation, shrunk),
    /// and the next one is factored as a probe. 0 factors every trial, as IPOPT does.
    pub skip_unperturbed_trials: usize,
    /// `linear_solver: faer` only: what becomes of a KKT matrix that the LBLᵀ refuses (a pivot
    /// too small to take inside its supernode, which faer cannot delay to a later one).
    pub refused: RefusedMatrix,
    /// `linear_solver: faer` only: the threads each KKT factorization may use, at most the
    /// machine's cores. With 2, independent subtrees of the elimination tree are factored at
    /// the same time when that is estimated to pay, to the same bits as on one thread.
    pub factor_threads: usize,
    /// Under the `monolithic` driver: the threads the components' partials and weighted
    /// Hessians may share, at most 2. The components of one evaluation are dealt to both by
    /// their measured cost; the results are the same bits as on one thread.
    pub model_threads: usize,
    /// The solver's own console output level (0 = silent; 5 = IPOPT's usual table).
    pub print_level: i32,
    /// Whether the caller should print the engine's iteration table.
    pub print: bool,
    /// Further IPOPT options by name (numbers, integers or strings), passed through unchanged.
    pub options: IndexMap<String, serde_json::Value>,
}

impl Default for IpmSettings {
    fn default() -> Self {
        Self {
            max_iterations: 3000,
            tolerance: 1e-8,
            constraint_tolerance: 1e-8,
            hessian: HessianMode::Auto,
            linear_solver: LinearSolver::Faer,
            mu_strategy: "monotone".into(),
            warm_start: false,
            skip_unperturbed_trials: 0,
            refused: RefusedMatrix::Perturb,
            factor_threads: 2,
            model_threads: 2,
            print_level: 0,
            print: true,
            options: IndexMap::new(),
        }
    }
}

impl IpmSettings {
    /// Checks that every value is usable; the message names the field and what was found.
    pub fn validate(&self) -> Result<(), String> {
        self.check().map_err(|(_, message)| message)
    }

    /// As [`validate`](Self::validate), with the failing key under `optimizer` (`tolerance`,
    /// `options.mu_init`), so that a file's loader can point at it. `options` are checked
    /// against pounce's registry: their names, kinds of value, ranges and words.
    pub fn check(&self) -> Result<(), (String, String)> {
        use crate::optimize::settings_check::{at_least_one, failure, positive};
        positive(&[
            ("tolerance", self.tolerance),
            ("constraint_tolerance", self.constraint_tolerance),
        ])?;
        at_least_one(&[
            ("factor_threads", self.factor_threads),
            ("model_threads", self.model_threads),
            ("max_iterations", self.max_iterations),
        ])?;
        if !matches!(self.mu_strategy.as_str(), "monotone" | "adaptive") {
            return Err(failure(
                "mu_strategy",
                format!(
                    "mu_strategy must be `monotone` or `adaptive`, found `{}`",
                    self.mu_strategy
                ),
            ));
        }
        super::options::check(&self.options).map_err(|(tag, m)| (format!("options.{tag}"), m))
    }
}
