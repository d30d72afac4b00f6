//! wingrock-model: the interface between an aerodynamic model and the wing-rock solvers.
//!
//! Anything that gives body-axis force and moment coefficients at a quasi-steady state
//! $(\alpha, \beta, \bar p, \bar r)$ implements [`AerodynamicModel`]. The solvers and the sweep
//! see aerodynamics only through this trait, so a model can come from a vortex lattice
//! (`wingrock-aero`), an unsteady code, or measured data, and the solvers never link the
//! linear algebra of any of them. This crate depends on nothing but `serde` and `thiserror`.
//!
//! * [`oracle`]: [`AeroState`], [`Coefficients`] and the [`AerodynamicModel`] trait;
//! * [`average_conditions`]: the paper's finite-difference recipe for the nonlinear
//!   derivatives at the *average dynamic conditions* (Hsu & Lan 1985, Eqs. 23–26;
//!   docs/theory.md §3), and the zero-amplitude (linear) derivatives;
//! * [`tabulated`]: models from user data: [`PolynomialAero`] (the paper's Eqs. 2–3 with
//!   derivatives tabulated against α) and [`GriddedAero`] (coefficients on an
//!   $(\alpha, \beta, \bar p)$ grid). They live here, beside the trait, because they need no
//!   lattice: a user with tunnel data depends on this crate alone.
//!
//! Conventions: radians; body axes ($x$ forward, $y$ right, $z$ down); $\bar p = pb/2V$,
//! $\bar r = rb/2V$ with body-axis rates; $C_l$ positive right wing down; derivatives per
//! radian; a positive damping derivative is destabilising (the paper's sign convention).
//!
//! ```
//! use wingrock_model::{AerodynamicModel, AeroState, DerivativeTable, PolynomialAero};
//! let table = DerivativeTable {
//!     alpha: vec![0.3, 0.6],
//!     cl_beta: Some(vec![-0.10, -0.12]),
//!     ..Default::default()
//! };
//! let model = PolynomialAero::new(&table, 0.35, 0.18)?;
//! let state = AeroState { alpha: 0.45, beta: 0.1, ..Default::default() };
//! // C_lβ interpolated half-way, −0.11, times β = 0.1.
//! assert!((model.coefficients(&state)?.rolling_moment + 0.011).abs() < 1e-15);
//! # Ok::<(), wingrock_model::ModelError>(())
//! ```

pub mod average_conditions;
pub mod error;
pub mod oracle;
pub mod tabulated;

pub use average_conditions::{
    AverageDerivatives, CoefficientsAtTrim, LinearDerivatives, Reading, RecipeOptions, SideslipSample,
    YawRateDerivatives, average_derivatives, average_derivatives_from, linear_derivatives,
};
pub use error::{BackendError, ModelError};
pub use oracle::{AeroState, AerodynamicModel, Coefficients};
pub use tabulated::{CoefficientGrid, DerivativeTable, GriddedAero, PolynomialAero, YawRateColumns};
