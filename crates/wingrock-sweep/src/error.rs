//! The one error type of `wingrock-sweep`.
//!
//! A [`SweepError`] means a sweep could not be run (bad input, or an aerodynamic model that
//! failed or was asked outside its tables). A point without a limit cycle is an *answer*, kept
//! in the results with its reason, never an error.

use thiserror::Error;
use wingrock_aero::AeroError;
use wingrock_asymptotic::AsymptoticError;
use wingrock_dynamics::DynamicsError;
use wingrock_solver::SolverError;

/// Everything that can go wrong in `wingrock-sweep`.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SweepError {
    /// An input value is outside its domain.
    #[error("invalid {field} = {value}: expected {expected}")]
    InvalidInput {
        /// The field, as a user would write it (e.g. `sweep.alpha`).
        field: &'static str,
        /// The value given (a count for list fields).
        value: f64,
        /// What was expected.
        expected: &'static str,
    },
    /// Building the aerodynamic model of a configuration failed.
    #[error("configuration \"{configuration}\": aerodynamic model: {source}")]
    Build {
        /// The configuration's name.
        configuration: String,
        /// Why.
        source: AeroError,
    },
    /// The outer iteration or the onset search failed at one point.
    #[error("configuration \"{configuration}\", flight \"{flight}\", alpha = {alpha_deg} deg: {source}")]
    Point {
        /// The configuration's name.
        configuration: String,
        /// The flight condition's name.
        flight: String,
        /// Angle of attack, deg (for the message only).
        alpha_deg: f64,
        /// Why.
        source: SolverError,
    },
    /// The cycle detail (loop, time history) at one point failed.
    #[error("configuration \"{configuration}\", alpha = {alpha_deg} deg: cycle detail: {message}")]
    Detail {
        /// The configuration's name.
        configuration: String,
        /// Angle of attack, deg (for the message only).
        alpha_deg: f64,
        /// The underlying error, as text (dynamics or asymptotic).
        message: String,
    },
    /// The configurations' models would need more memory than the budget allows.
    #[error(
        "the {configurations} configuration(s) need about {estimate_mib} MiB for their influence matrices, above the budget of {budget_mib} MiB: expected fewer configurations or vortices, or a larger sweep.max_memory_mib"
    )]
    MemoryBudget {
        /// Number of configurations.
        configurations: usize,
        /// The estimate, MiB.
        estimate_mib: u64,
        /// The budget, MiB.
        budget_mib: u64,
    },
    /// An `[uncertainty]` entry is outside its domain.
    #[error("invalid {field} = {value}: expected {expected}")]
    Uncertainty {
        /// The key, as a user would write it (e.g. `uncertainty.Cl_pp.sd`).
        field: String,
        /// The value given (NaN for a key that is not a number).
        value: f64,
        /// What was expected.
        expected: &'static str,
    },
    /// Shard results that do not join into one sweep (docs/cluster.md).
    #[error("merge: {reason}")]
    Merge {
        /// Which shard or task is wrong, and why.
        reason: String,
    },

    /// A simulation of a cycle detail failed.
    #[error("dynamics: {0}")]
    Dynamics(#[from] DynamicsError),
    /// A loop of a cycle detail could not be drawn.
    #[error("asymptotic: {0}")]
    Asymptotic(#[from] AsymptoticError),
}

impl SweepError {
    pub(crate) fn detail(configuration: &str, alpha: f64, e: impl std::fmt::Display) -> Self {
        Self::Detail {
            configuration: configuration.to_string(),
            alpha_deg: crate::error::degrees(alpha),
            message: e.to_string(),
        }
    }
}

/// α in degrees for messages, without the ulp noise of the radian round trip (30 deg, not
/// 29.999999999999996 deg).
pub(crate) fn degrees(alpha: f64) -> f64 {
    (alpha.to_degrees() * 1e9).round() / 1e9
}
