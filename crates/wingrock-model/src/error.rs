//! The crate's one error type.

use std::error::Error as StdError;
use std::fmt;
use std::sync::Arc;
use thiserror::Error;

/// Everything that can go wrong when an aerodynamic model is asked for coefficients, or when a
/// user table or the average-conditions recipe is given bad input.
///
/// Input errors name the field, the offending value and what was expected. A failure inside a
/// model's own computation (a vortex-lattice solve, say) is [`ModelError::Backend`]: the model
/// crate's error, kept as the source so that a caller can downcast it.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ModelError {
    /// A scalar input is NaN, infinite, or outside its physical domain.
    #[error("invalid {field} = {value}: expected {expected}")]
    InvalidInput {
        /// Name of the input (as a flight dynamicist would write it, e.g. `beta_ave`).
        field: &'static str,
        /// The value received.
        value: f64,
        /// The admissible domain, in words.
        expected: &'static str,
    },

    /// An aerodynamic model returned a NaN or infinite coefficient.
    #[error(
        "non-finite {coefficient} = {value} at alpha = {alpha} rad, beta = {beta} rad, pbar = {pbar}, rbar = {rbar}: expected a finite coefficient"
    )]
    NonFiniteCoefficient {
        /// Which coefficient (`rolling_moment`, `side_force`, ...).
        coefficient: &'static str,
        /// The value returned.
        value: f64,
        /// Angle of attack of the state, rad.
        alpha: f64,
        /// Sideslip of the state, rad.
        beta: f64,
        /// $\bar p$ of the state.
        pbar: f64,
        /// $\bar r$ of the state.
        rbar: f64,
    },

    /// A table was asked for a value outside the range it tabulates (no extrapolation).
    #[error("{field} = {value} is outside the tabulated range: expected a value in [{min}, {max}]")]
    OutOfTableRange {
        /// The independent variable (`alpha`, `beta`, `pbar`, `rbar`), in the table's units (rad for angles).
        field: &'static str,
        /// The value asked for.
        value: f64,
        /// Smallest tabulated value.
        min: f64,
        /// Largest tabulated value.
        max: f64,
    },

    /// A user table is malformed (wrong lengths, unsorted or repeated breakpoints, NaN entries).
    #[error("malformed table {table}: {detail}")]
    MalformedTable {
        /// The table or column, as the user wrote it (e.g. `grid.rolling_moment`).
        table: &'static str,
        /// What is wrong, with the offending index and value.
        detail: String,
    },

    /// The model's own computation failed.
    #[error("{model}: {source}")]
    Backend {
        /// Which model failed (e.g. `vortex lattice`).
        model: &'static str,
        /// The model crate's own error.
        source: BackendError,
    },
}

impl ModelError {
    /// Wrap the error of a model implementation (see [`ModelError::Backend`]).
    pub fn backend<E: StdError + Send + Sync + 'static>(model: &'static str, error: E) -> Self {
        Self::Backend {
            model,
            source: BackendError(Arc::new(error)),
        }
    }
}

/// The error of a model implementation, shared so that [`ModelError`] stays `Clone`.
///
/// Two backend errors compare equal when their messages do: the wrapped types are unknown here,
/// and the message is what a caller can see of them.
#[derive(Clone)]
pub struct BackendError(Arc<dyn StdError + Send + Sync + 'static>);

impl BackendError {
    /// The wrapped error as its concrete type, if it is a `T`.
    pub fn downcast_ref<T: StdError + 'static>(&self) -> Option<&T> {
        self.0.downcast_ref::<T>()
    }
}

impl fmt::Debug for BackendError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(&*self.0, f)
    }
}

impl fmt::Display for BackendError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&*self.0, f)
    }
}

impl StdError for BackendError {
    fn source(&self) -> Option<&(dyn StdError + 'static)> {
        self.0.source()
    }
}

impl PartialEq for BackendError {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0) || self.0.to_string() == other.0.to_string()
    }
}
