//! wingrock-aero: potential-flow vortex-lattice aerodynamics of slender planforms.
//!
//! A pipeline of named stages, each returning a value and none writing back into an earlier one
//! (the AeroSandbox/PteraSoftware layout, see `docs/aero-model.md`):
//!
//! 1. [`geometry`]: planforms (delta, cropped delta, arrow, diamond, double delta, trapezoid,
//!    general polygon), the centreline fin, moment reference and reference values $S$, $b$, $\bar c$;
//! 2. [`lattice`]: $N_{span}\times N_{chord}$ horseshoe vortices per semispan as a flat struct of
//!    arrays (bound legs at the panel quarter chord, control points at three quarters);
//! 3. [`kernels`]: Biot–Savart for a segment, a semi-infinite line and a horseshoe;
//! 4. [`influence_matrix`]: assembled once and LU-factored once per geometry with faer, split into
//!    symmetric and antisymmetric half problems for a symmetric lattice;
//! 5. [`solve`]: a flight state $(\alpha,\beta,\bar p,\bar q,\bar r)$ is only a right-hand side;
//! 6. [`loads`]: Kutta–Joukowski with the full local velocity, coefficients in body and
//!    stability axes, spanwise loading;
//! 7. [`derivatives`]: $C_{L_\alpha}$, $C_{Y_\beta}$, $C_{l_\beta}$, $C_{n_\beta}$, $C_{Y_p}$, $C_{l_p}$,
//!    $C_{n_p}$, $C_{Y_r}$, $C_{l_r}$, $C_{n_r}$, $C_{m_\alpha}$, $C_{m_q}$ by exact superposition.
//!
//! [`AeroModel`] runs stages 2–6 once; its [`AeroModel::derivatives`] is then cheap for every α.
//!
//! Conventions: radians inside; body axes $x$ forward, $y$ right, $z$ down; $C_l$ positive right
//! wing down; $\bar p = pb/2V$, $\bar q = q\bar c/2V$, $\bar r = rb/2V$; derivatives per radian.
//! This crate knows nothing of time integration or the equations of motion.
//!
//! ```
//! use wingrock_aero::{AeroModel, Geometry, LatticeSpec, MomentReference, ReferenceOverrides,
//!                     SolverOptions, Spacing, Wing};
//! let wing = Wing::delta(80f64.to_radians(), 1.0)?;
//! let geometry = Geometry::new(wing, None, MomentReference::new(0.6, 0.0, 0.0)?,
//!                              ReferenceOverrides::default())?;
//! let model = AeroModel::new(geometry, &LatticeSpec::new(8, 4, Spacing::Cosine),
//!                            &SolverOptions::default())?;
//! let d = model.derivatives(0.0, 0.0)?;
//! assert!(d.body.lift_alpha > 0.9 && d.body.cl_p < 0.0);
//! # Ok::<(), wingrock_aero::AeroError>(())
//! ```

// Index loops mirror the subscripts of the equations (T_ab, A_ij, k_a); iterator chains would hide them.
#![allow(clippy::needless_range_loop)]

pub mod avl;
pub mod derivatives;
pub mod error;
pub mod geometry;
pub mod influence_matrix;
pub mod kernels;
pub mod lattice;
pub mod loads;
pub mod model;
pub mod solve;

pub use avl::{AvlFile, AvlModel};
pub use derivatives::{AxisDerivatives, StabilityDerivatives};
pub use error::AeroError;
pub use geometry::{Fin, Geometry, MomentReference, Outline, ReferenceOverrides, ReferenceValues, Wing};
pub use influence_matrix::{AssembledMatrices, InfluenceMatrix, SolverOptions, Wake};
pub use lattice::{Lattice, LatticeSpec, Spacing, Surface};
pub use loads::{BodyCoefficients, LoadTable, Loads, StabilityCoefficients, StripLoad};
pub use model::AeroModel;
pub use solve::{FlightState, UnitSolutions};

// The model interface, the average-conditions recipe and the user-data models live in
// `wingrock-model`, so that the solvers need no linear algebra; they are re-exported here under
// their former paths.
pub use wingrock_model::{
    AeroState, AerodynamicModel, AverageDerivatives, CoefficientGrid, Coefficients, DerivativeTable, GriddedAero,
    LinearDerivatives, ModelError, PolynomialAero, Reading, RecipeOptions, SideslipSample, YawRateColumns,
    YawRateDerivatives, average_conditions, average_derivatives, average_derivatives_from, linear_derivatives, oracle,
    tabulated,
};

// Vortex lift and nonlinear lateral aerodynamics: suction → vortex lift → breakdown →
// the nonlinear oracle.
pub mod breakdown;
pub mod effects;
pub mod nonlinear;
pub mod suction;
pub mod vortex_lift;
pub use breakdown::{BreakdownCorrelation, SideConditions};
pub use effects::{EffectRung, effect_ladder};
pub use nonlinear::{NonlinearAero, NonlinearLoads, NonlinearOptions, VortexLatticeOracle};
pub use suction::{LeadingEdgeStation, Side, SideEdgeElement, SuctionDistribution, SuctionModel};
pub use vortex_lift::{VortexLiftGeometry, VortexLiftIncrement, polhamus_lift};
