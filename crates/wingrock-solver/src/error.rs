//! The one error type of `wingrock-solver`.
//!
//! An [`SolverError`] means the *question* could not be answered (bad input, a failure inside
//! the equations of motion or the averaging code). "There is no limit cycle" is an *answer* and
//! is reported as [`crate::Outcome::NoLimitCycle`], never as an error.

use thiserror::Error;
use wingrock_asymptotic::AsymptoticError;
use wingrock_dynamics::DynamicsError;
use wingrock_model::ModelError;

/// Everything that can go wrong in `wingrock-solver`.
///
/// Each variant names the offending field, the value and what was expected, or wraps the error
/// of the crate it came from.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SolverError {
    /// An input value is outside the domain of the requested method.
    #[error("invalid {field} = {value}: expected {expected}")]
    InvalidInput {
        /// The name of the field, as a user would write it (e.g. `derivatives.Cl_0`).
        field: &'static str,
        /// The value that was given.
        value: f64,
        /// What was expected.
        expected: &'static str,
    },
    /// The 1-DOF roll equation has no equilibrium near the paper's small-angle one, so there is
    /// nothing to linearize about.
    #[error(
        "no roll equilibrium found near phi = {phi_guess} rad (residual {residual:e} rad/s^2 after {iterations} Newton iterations)"
    )]
    NoEquilibrium {
        /// Where the search started, rad.
        phi_guess: f64,
        /// Newton iterations taken.
        iterations: usize,
        /// |φ̈(φ, 0)| at the last iterate, rad/s².
        residual: f64,
    },
    /// Validation or a computation in `wingrock-dynamics` failed.
    #[error("dynamics: {0}")]
    Dynamics(#[from] DynamicsError),
    /// A computation in `wingrock-asymptotic` failed.
    #[error("asymptotic: {0}")]
    Asymptotic(#[from] AsymptoticError),
    /// The aerodynamic model failed (or was asked for a state outside its tables).
    #[error("aerodynamics: {0}")]
    Aero(#[from] ModelError),
    /// An entry of the 4×4 lateral linearization is infinite or NaN: the case's derivatives,
    /// dynamic pressure and inertias overflow `f64` when combined.
    #[error(
        "the lateral linearization entry {entry} = {value} is not finite: expected the case's derivatives times q-bar S b / I (or q-bar S / (m V)) to stay within f64 range"
    )]
    NonFiniteLinearization {
        /// The entry and the case keys it comes from.
        entry: &'static str,
        /// Its value.
        value: f64,
    },
    /// The QR iteration for the 4×4 eigenvalues did not converge within its cap.
    #[error(
        "the 4x4 lateral eigenvalues did not converge within {max_iterations} QR iterations (largest matrix entry {largest_entry:.3e} 1/s^2): expected derivatives whose products with q-bar S b / I span fewer decades"
    )]
    EigenvaluesNotConverged {
        /// The iteration cap ([`crate::onset::EIGEN_MAX_ITERATIONS`]).
        max_iterations: usize,
        /// The largest |entry| of the matrix.
        largest_entry: f64,
    },
    /// The refinement of an onset angle of attack did not converge.
    #[error(
        "onset alpha between {alpha_low} and {alpha_high} rad not refined after {iterations} Brent iterations (bracket width {width:e} rad)"
    )]
    OnsetNotConverged {
        /// Lower end of the grid interval, rad.
        alpha_low: f64,
        /// Upper end of the grid interval, rad.
        alpha_high: f64,
        /// Iterations taken.
        iterations: usize,
        /// Final bracket width, rad.
        width: f64,
    },
}
