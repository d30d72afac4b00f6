//! The one error type of `wingrock-continuation`.
//!
//! An error means a branch could not be *started* (bad input, no cycle to start from). A branch
//! that stops part way is not an error: it ends with a [`crate::BranchEnd`].

use thiserror::Error;
use wingrock_dynamics::DynamicsError;
use wingrock_solver::SolverError;

/// Everything that can go wrong in `wingrock-continuation`.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ContinuationError {
    /// An input value is outside its domain.
    #[error("invalid {field} = {value}: expected {expected}")]
    InvalidInput {
        /// The name of the field, as a user would write it (e.g. `range.lo`).
        field: &'static str,
        /// The value that was given.
        value: f64,
        /// What was expected.
        expected: &'static str,
    },
    /// A parameter name that is not a case key.
    #[error("unknown continuation parameter \"{name}\": expected one of {expected}")]
    UnknownParameter {
        /// The name that was given.
        name: String,
        /// The accepted names.
        expected: &'static str,
    },
    /// The parameter does not act on this model (e.g. a yaw derivative in a 1-DOF case).
    #[error("parameter {name} has no effect on the {dof}-DOF model")]
    ParameterWithoutEffect {
        /// The parameter's key.
        name: &'static str,
        /// 1 or 3.
        dof: u8,
    },
    /// The first corrector step from the start did not converge.
    #[error("no branch start at {parameter_name} = {parameter}: {detail}")]
    NoStart {
        /// The parameter's key.
        parameter_name: &'static str,
        /// The parameter value, internal units (rad for α).
        parameter: f64,
        /// Why, in words.
        detail: String,
    },
    /// The equations of motion or the shooting failed.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// The linear stability or a first-order solver failed.
    #[error(transparent)]
    Solver(#[from] SolverError),
}
