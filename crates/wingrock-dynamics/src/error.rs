//! The one error type of `wingrock-dynamics`.

use thiserror::Error;

/// Everything that can go wrong in `wingrock-dynamics`.
///
/// Each variant names the offending field and value and what was expected, or carries the
/// numerical context (time, step size, iteration count, residual) of a failed computation.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum DynamicsError {
    /// An input value is outside its physical domain.
    #[error("invalid {field} = {value}: expected {expected}")]
    InvalidInput {
        /// The name of the field, as a user would write it (e.g. `mass.Ixx`).
        field: &'static str,
        /// The value that was given.
        value: f64,
        /// What was expected (e.g. "a finite number > 0").
        expected: &'static str,
    },
    /// The adaptive integrator could not keep the error below tolerance.
    #[error("integrator step size underflow at t = {time:?} s (h = {step:e} s)")]
    StepSizeUnderflow {
        /// Simulation time at the failure, s.
        time: f64,
        /// The step size that was too small, s.
        step: f64,
    },
    /// The integrator took its maximum number of steps.
    #[error("integrator exceeded {max_steps} steps at t = {time:?} s")]
    TooManySteps {
        /// Simulation time at the failure, s.
        time: f64,
        /// The step cap.
        max_steps: usize,
    },
    /// The state became NaN or infinite.
    #[error("state became non-finite at t = {time:?} s")]
    NonFiniteState {
        /// Simulation time at the failure, s.
        time: f64,
    },
    /// Poincaré-section shooting did not converge.
    #[error("periodic-orbit shooting not converged after {iterations} iterations (residual {residual:e})")]
    ShootingNotConverged {
        /// Newton iterations taken.
        iterations: usize,
        /// Last residual norm of the return map, rad or rad/s.
        residual: f64,
    },
    /// The trajectory did not return to the Poincaré section.
    #[error("trajectory did not return to the Poincaré section within t = {time} s")]
    NoReturn {
        /// Time searched, s.
        time: f64,
    },
}

/// Check that `value` is finite and strictly positive.
pub fn positive(field: &'static str, value: f64) -> Result<f64, DynamicsError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(DynamicsError::InvalidInput {
            field,
            value,
            expected: "a finite number > 0",
        })
    }
}

/// Check that `value` is finite.
pub fn finite(field: &'static str, value: f64) -> Result<f64, DynamicsError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(DynamicsError::InvalidInput {
            field,
            value,
            expected: "a finite number",
        })
    }
}
