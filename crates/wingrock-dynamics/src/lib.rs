//! # wingrock-dynamics
//!
//! The equations of motion of wing rock (Hsu & Lan 1985), their time integration, and the exact
//! limit cycles against which the first-order theory is judged.
//!
//! ## Inputs
//! * [`types`]: flight condition, mass properties, reference geometry, the derivative set
//!   ([`Case`]);
//! * [`dimensional`]: the nomenclature's dimensional derivatives and the barred ones (Eq. 15).
//!
//! ## Equations of motion — [`eom`]
//! * [`RollModel`]: any 1-DOF model $\ddot\varphi = F(\varphi, \dot\varphi)$;
//! * [`Eq5Roll`]: the paper's Eq. 5, with [`Kinematics::Paper`] ($\beta = \varphi\sin\alpha_s$)
//!   or [`Kinematics::Exact`] ($\sin\beta = \sin\alpha_s\sin\varphi$);
//! * [`PolynomialRoll`]: the polynomial models of the literature;
//! * [`ThreeDof`]: Eqs. 12–14 on $[\beta, \varphi, p, \psi, \dot\psi]$.
//!
//! ## Integration — [`integrate`](mod@integrate)
//! An in-house adaptive Dormand–Prince 5(4) ([`Dopri5`], generic over `const N`) with the free
//! 4th-order dense output ([`DenseStep`]) and event location on it ([`find_events`],
//! [`find_crossings`], refined by [`illinois`]).
//!
//! ## Simulation to a settled cycle — [`simulate`]
//! [`simulate_roll`] / [`simulate_3dof`] count cycles from roll peak to roll peak and run until
//! the amplitude and period of the roll cycle have settled (geometric extrapolation of the
//! per-cycle changes below [`SimOptions::settle_tol`]), the motion has decayed or diverged, or
//! a cap is reached, and return a [`LimitCycleMeasurement`]: [`Verdict`], [`StopReason`], peak
//! and first-harmonic amplitude, period, mean, and in 3-DOF the $\beta/\varphi$ and
//! $\psi/\varphi$ first-harmonic [`ModeRatio`]s.
//!
//! ## Exact periodic orbits — [`shooting`]
//! [`periodic_orbit_roll`] / [`periodic_orbit_3dof`]: Newton on the Poincaré return map at the
//! positive roll peak, with the variational equations for its Jacobian; the result
//! ([`PeriodicOrbit`]) carries the nontrivial Floquet multipliers and the stability label.
//!
//! ```
//! use wingrock_dynamics::{Eq5Roll, Kinematics, SimOptions, Verdict, periodic_orbit_roll, simulate_roll};
//! // Eq. 5 coefficients of the docs/theory.md §4.1 80° delta (s⁻², s⁻¹, 1).
//! let m = Eq5Roll { l0: 0.0, sin_alpha: 0.5, l_beta: -68.43, l_p0: 0.1207, l_pbeta: -0.724,
//!                   l_pp: -0.00851, kinematics: Kinematics::Paper };
//! let sim = simulate_roll(&m, 0.1, 0.0, &SimOptions::default())?;
//! assert_eq!(sim.verdict, Verdict::LimitCycle);
//! let orbit = periodic_orbit_roll(&m, sim.amplitude_peak)?;
//! assert!(orbit.stable && (orbit.amplitude_peak / sim.amplitude_peak - 1.0).abs() < 2e-6);
//! # Ok::<(), wingrock_dynamics::DynamicsError>(())
//! ```
//!
//! Units: radians inside, body axes, $\bar p = pb/2V$, derivatives per radian. This crate knows
//! nothing of how the derivatives were obtained (aerodynamics enters only through plain numbers
//! or the [`RollModel`] trait).
#![cfg_attr(docsrs, feature(doc_cfg))]

pub mod dimensional;
pub mod eom;
pub mod error;
pub mod integrate;
pub mod reference_cases;
pub mod shooting;
pub mod simulate;
pub mod types;

pub use dimensional::{BarredDerivatives, DimensionalDerivatives, MomentDerivatives};
pub use eom::{Eq5Roll, Kinematics, LateralModel, PolynomialRoll, RollModel, ThreeDof};
pub use error::DynamicsError;
pub use integrate::{
    Crossing, DenseStep, Dopri5, Event, IntegratorOptions, IntegratorStats, OdeSystem, find_crossings, find_events,
    illinois, integrate,
};
pub use shooting::{
    PeriodicOrbit, SectionMap, periodic_orbit_3dof, periodic_orbit_3dof_at, periodic_orbit_roll,
    periodic_orbit_roll_at, section_coordinates_3dof, section_map_3dof, section_map_roll,
};
pub use simulate::{
    DECAY_FRACTION, DEFAULT_MAX_STEPS, DIVERGENCE_ROLL, DIVERGENCE_SIDESLIP, LimitCycleMeasurement, ModeRatio,
    REST_FRACTION, RIPPLE_FRACTION, STIFF_STEPS_MAX, SimOptions, StopReason, Verdict, WALL_CHECK_STEPS,
    amplitude_floor, simulate_3dof, simulate_roll,
};
pub use types::{Case, Derivatives, FlightCondition, MassProperties, ReferenceGeometry};
