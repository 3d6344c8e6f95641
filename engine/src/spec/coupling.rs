//! Coupling-solver settings for coupled blocks.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The solver of coupled blocks: a default, plus overrides for particular blocks.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CouplingSpec {
    /// The solver every coupled block gets unless overridden.
    #[serde(default)]
    pub solver: BlockSolverSpec,
    /// Overrides: the block containing `contains` gets `solver`.
    #[serde(default)]
    pub blocks: Vec<BlockOverride>,
}

/// A per-block override.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BlockOverride {
    /// A component in the block.
    pub contains: String,
    /// Its solver.
    pub solver: BlockSolverSpec,
}

/// One coupled block's solver, chosen by `type`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum BlockSolverSpec {
    /// Nonlinear block Gauss–Seidel, optionally with Aitken relaxation.
    GaussSeidel(GaussSeidelSpec),
    /// Nonlinear block Jacobi.
    Jacobi(JacobiSpec),
    /// Newton on the block's residuals with the exact block Jacobian.
    Newton(NewtonSpec),
}

impl Default for BlockSolverSpec {
    fn default() -> Self {
        BlockSolverSpec::GaussSeidel(GaussSeidelSpec::default())
    }
}

/// Gauss–Seidel settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct GaussSeidelSpec {
    /// Sweep limit.
    pub max_iterations: usize,
    /// Absolute tolerance on the residual norm (2-norm of the change over a sweep).
    pub atol: f64,
    /// Tolerance relative to the first sweep's residual norm.
    pub rtol: f64,
    /// Aitken dynamic relaxation.
    pub aitken: bool,
    /// Initial relaxation factor (1 = none).
    pub relaxation: f64,
    /// Lower limit of the Aitken factor.
    pub aitken_min: f64,
    /// Upper limit of the Aitken factor.
    pub aitken_max: f64,
}

impl Default for GaussSeidelSpec {
    fn default() -> Self {
        Self {
            max_iterations: 200,
            atol: 1e-10,
            rtol: 1e-10,
            aitken: false,
            relaxation: 1.0,
            aitken_min: 0.25,
            aitken_max: 2.0,
        }
    }
}

/// Jacobi settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct JacobiSpec {
    /// Sweep limit.
    pub max_iterations: usize,
    /// Absolute tolerance on the residual norm.
    pub atol: f64,
    /// Tolerance relative to the first sweep's residual norm.
    pub rtol: f64,
}

impl Default for JacobiSpec {
    fn default() -> Self {
        Self {
            max_iterations: 200,
            atol: 1e-10,
            rtol: 1e-10,
        }
    }
}

/// Newton settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct NewtonSpec {
    /// Iteration limit.
    pub max_iterations: usize,
    /// Absolute tolerance on the residual 2-norm.
    pub atol: f64,
    /// Tolerance relative to the initial residual norm.
    pub rtol: f64,
    /// Backtracking line search on the residual norm.
    pub line_search: bool,
    /// Backtracking limit.
    pub max_backtracks: usize,
}

impl Default for NewtonSpec {
    fn default() -> Self {
        Self {
            max_iterations: 50,
            atol: 1e-10,
            rtol: 1e-10,
            line_search: true,
            max_backtracks: 20,
        }
    }
}
