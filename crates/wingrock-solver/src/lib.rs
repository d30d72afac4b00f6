//! # wingrock-solver
//!
//! The coupled amplitude–frequency problems of wing rock (Hsu & Lan 1985) and the one entry
//! point the CLI calls, [`predict()`]:
//!
//! * [`paper3dof`]: the paper's 3-DOF solution, Eqs. 19–22, as an exact cubic in Ω with every
//!   root (docs/theory.md §2.4), the paper's fixed-point iteration and the dimensional g/f/h forms;
//! * [`harmonic_balance`]: the consistent first-harmonic balance HB1 (docs/theory.md §2.5), with phase
//!   lags, damped Newton, continuation from the linear modes and an amplitude-equation
//!   stability label;
//! * [`onset`]: the linear stability of the trim (4×4 for 3-DOF, 2×2 for 1-DOF): the true onset;
//! * [`onset_alpha`](mod@onset_alpha): the onset angle of attack from an aerodynamic model
//!   (bracketing and Brent on the small-amplitude damping, super/subcritical label);
//! * [`outer_iteration`](mod@outer_iteration): the paper's aero–dynamics iteration at the average
//!   dynamic conditions (Eqs. 23–26, docs/theory.md §3), from any [`wingrock_model::AerodynamicModel`];
//! * [`outcome`]: limit cycles, or the reason there is none (A ≤ 0, Ω² ≤ 0, no admissible
//!   root, not converged, H undefined);
//! * [`quasi_steady`]: any aerodynamic model as the roll equation itself ([`QuasiSteadyRoll`]);
//! * [`predict`](mod@predict): 1-DOF through `wingrock-asymptotic`, 3-DOF through the two above.
//!
//! Units: radians inside, body axes, $\bar p = pb/2V$, derivatives per radian; frequencies in
//! rad/s. Sign convention of the paper: a positive damping coefficient destabilises.
//!
//! No function here returns a number that did not converge: a failed iteration is an
//! [`Outcome::NoLimitCycle`] with [`NoLimitCycleReason::NotConverged`].
#![cfg_attr(docsrs, feature(doc_cfg))]

pub mod error;
pub mod harmonic_balance;
pub mod method;
mod notes;
pub mod onset;
pub mod onset_alpha;
pub mod outcome;
pub mod outer_iteration;
pub mod paper3dof;
mod polynomial;
pub mod predict;
pub mod quasi_steady;

pub use error::SolverError;
pub use harmonic_balance::{HarmonicBalance, HarmonicBalanceOptions, ModePoint};
pub use method::{Dof, Method, method_label};
pub use onset::{lateral_matrix, linear_stability_3dof, linear_stability_lateral, linear_stability_roll};
pub use onset_alpha::{Criticality, OnsetAlpha, OnsetCriterion, OnsetOptions, OnsetReport, OnsetSample, onset_alpha};
pub use outcome::{LimitCycle, LinearStability, NoLimitCycleReason, Outcome, Prediction, admissible, principal};
pub use outer_iteration::{
    BetaUpdate, OuterIteration, OuterIterationOptions, OuterOutcome, OuterStep, outer_iteration,
};
pub use paper3dof::{CubicInOmega, PaperSolution, cubic_solutions, fixed_point};
pub use predict::{AMPLITUDE_MAX, PredictOptions, predict, predict_roll, roll_amplitude_limit};
pub use quasi_steady::{QuasiSteadyLateral, QuasiSteadyRoll};

/// `x > bound`, false when either is NaN: "not `exceeds`" then means "fails the condition",
/// which is how every admissibility test here must treat a NaN.
pub(crate) fn exceeds(x: f64, bound: f64) -> bool {
    x > bound
}
