//! The steady aerodynamic model itself as the roll equation of a free-to-roll rig: no
//! derivatives, no averaging.
//!
//! The wing rolls about its body $x$ axis at a fixed angle of attack $\alpha_s$ (a sting), and at
//! every instant the rolling moment is the model's at the instantaneous sideslip and roll rate:
//!
//! $$\ddot\varphi = \frac{\bar q S b}{I_{xx}}\,C_l\!\left(\alpha_s,\ \beta(\varphi),\
//!   \bar p = \frac{\dot\varphi b}{2V},\ \bar r = 0\right),$$
//!
//! with $\beta = \varphi\sin\alpha_s$ (Eq. 4, [`Kinematics::Paper`]) or
//! $\sin\beta = \sin\alpha_s\sin\varphi$ ([`Kinematics::Exact`]). For a model of the form of Eqs.
//! 2–3 this is Eq. 5 term by term; for the vortex lattice with vortex lift it is the exact
//! quasi-steady roll dynamics whose first-order approximation the outer iteration of
//! [`crate::outer_iteration`] computes.

use crate::error::SolverError;
use wingrock_dynamics::{FlightCondition, Kinematics, MassProperties, RollModel};
use wingrock_model::{AeroState, AerodynamicModel};

/// [`RollModel`] of the module equation over any [`AerodynamicModel`].
#[derive(Clone, Copy)]
pub struct QuasiSteadyRoll<'a, M: ?Sized> {
    model: &'a M,
    alpha: f64,
    sin_alpha: f64,
    /// $\bar q S b / I_{xx}$, s⁻².
    moment_scale: f64,
    /// $b/2V$, s.
    rate_scale: f64,
    kinematics: Kinematics,
}

impl<M: AerodynamicModel + ?Sized> std::fmt::Debug for QuasiSteadyRoll<'_, M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("QuasiSteadyRoll")
            .field("alpha", &self.alpha)
            .field("moment_scale", &self.moment_scale)
            .field("rate_scale", &self.rate_scale)
            .field("kinematics", &self.kinematics)
            .finish_non_exhaustive()
    }
}

impl<'a, M: AerodynamicModel + ?Sized> QuasiSteadyRoll<'a, M> {
    /// The roll equation of `model` at `flight.alpha_s` with `mass.ixx`; the speed, density and
    /// inertia must be positive and finite, α within (−90°, 90°).
    pub fn new(
        model: &'a M,
        flight: &FlightCondition,
        mass: &MassProperties,
        kinematics: Kinematics,
    ) -> Result<Self, SolverError> {
        let check = |field: &'static str, value: f64, ok: bool, expected: &'static str| {
            if ok {
                Ok(())
            } else {
                Err(SolverError::InvalidInput { field, value, expected })
            }
        };
        let v = flight.speed;
        check("flight.speed", v, v.is_finite() && v > 0.0, "a positive speed")?;
        let rho = flight.density;
        check(
            "flight.density",
            rho,
            rho.is_finite() && rho > 0.0,
            "a positive density",
        )?;
        let a = flight.alpha_s;
        check(
            "flight.alpha",
            a,
            a.is_finite() && a.abs() < std::f64::consts::FRAC_PI_2,
            "an angle of attack within (-90, 90) deg, in rad",
        )?;
        check(
            "mass.Ixx",
            mass.ixx,
            mass.ixx.is_finite() && mass.ixx > 0.0,
            "a positive roll inertia",
        )?;
        let (s, b) = (model.reference_area(), model.reference_span());
        check(
            "reference.area",
            s,
            s.is_finite() && s > 0.0,
            "a positive reference area",
        )?;
        check(
            "reference.span",
            b,
            b.is_finite() && b > 0.0,
            "a positive reference span",
        )?;
        Ok(Self {
            model,
            alpha: a,
            sin_alpha: a.sin(),
            moment_scale: 0.5 * rho * v * v * s * b / mass.ixx,
            rate_scale: b / (2.0 * v),
            kinematics,
        })
    }

    /// The aerodynamic state at roll angle `phi` (rad) and roll rate `phi_dot` (rad/s).
    pub fn state(&self, phi: f64, phi_dot: f64) -> AeroState {
        let beta = match self.kinematics {
            Kinematics::Paper => self.sin_alpha * phi,
            Kinematics::Exact => (self.sin_alpha * phi.sin()).asin(),
        };
        AeroState {
            alpha: self.alpha,
            beta,
            pbar: phi_dot * self.rate_scale,
            rbar: 0.0,
        }
    }
}

impl<M: AerodynamicModel + ?Sized> RollModel for QuasiSteadyRoll<'_, M> {
    /// The module equation; NaN where the model has no answer (outside its tables), which the
    /// integrators of `wingrock-dynamics` report as a non-finite state.
    fn phi_ddot(&self, phi: f64, phi_dot: f64) -> f64 {
        self.model
            .coefficients(&self.state(phi, phi_dot))
            .map_or(f64::NAN, |c| self.moment_scale * c.rolling_moment)
    }
}
