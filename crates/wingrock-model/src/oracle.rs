//! The aerodynamic oracle: the one interface through which the dynamics and the solver see
//! aerodynamics. Anything that gives body-axis coefficients at a state (α, β, p̄, r̄)
//! implements [`AerodynamicModel`]: the vortex-lattice model with vortex lift, user tables or
//! polynomials of measured data.
//!
//! Conventions: body axes (x forward, y right, z down); α, β in rad; $\bar p = pb/2V$,
//! $\bar r = rb/2V$ with body-axis rates; $C_l$ positive right wing down; coefficients referred
//! to the model's own reference values ($S$, $b$, $\bar c$).

use crate::error::ModelError;

/// A quasi-steady aerodynamic state, body axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroState {
    /// Angle of attack α, rad.
    pub alpha: f64,
    /// Sideslip β, rad (positive: wind from the right).
    pub beta: f64,
    /// Body-axis roll rate $\bar p = pb/2V$.
    pub pbar: f64,
    /// Body-axis yaw rate $\bar r = rb/2V$.
    pub rbar: f64,
}

/// Body-axis force and moment coefficients at one state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Coefficients {
    /// Lift coefficient $C_L$ (normal to the freestream, in the plane of symmetry).
    pub lift: f64,
    /// Drag coefficient $C_D$.
    pub drag: f64,
    /// Side-force coefficient $C_Y$ (body y, positive right).
    pub side_force: f64,
    /// Rolling-moment coefficient $C_l$ (body x, positive right wing down).
    pub rolling_moment: f64,
    /// Pitching-moment coefficient $C_m$ (body y, positive nose up).
    pub pitching_moment: f64,
    /// Yawing-moment coefficient $C_n$ (body z, positive nose right).
    pub yawing_moment: f64,
}

/// A source of aerodynamic coefficients at any quasi-steady state.
///
/// Implementations must be deterministic and thread-safe (sweeps call them from rayon workers).
/// The coefficients are *total* (not per-unit-rate) values, so damping derivatives built from
/// them are secant slopes (docs/theory.md §1.1).
pub trait AerodynamicModel: Sync {
    /// Body-axis coefficients at `state`.
    fn coefficients(&self, state: &AeroState) -> Result<Coefficients, ModelError>;

    /// Reference span b used to nondimensionalise the rates and moments, length units.
    fn reference_span(&self) -> f64;

    /// Reference area S, length units squared.
    fn reference_area(&self) -> f64;
}
