//! The steady aerodynamic model itself as the roll equation of a free-to-roll rig: no
//! derivatives, no averaging.
//!
//! The wing rolls about its body $x$ axis at a fixed angle of attack $\alpha_s$ (a sting), and at
//! every instant the rolling moment is the model's at the instantaneous sideslip and roll rate:
//!
//! $$\ddot\varphi = \frac{\bar q S b}{I_{xx}}\,C_l\!\left(\alpha_s,\ \beta(\varphi),\
//!   \bar p = \frac{\dot\varphi b}{2V},\ \bar r = 0\right),$$
//!
//! ([`QuasiSteadyRoll`]), with $\beta = \varphi\sin\alpha_s$ (Eq. 4, [`Kinematics::Paper`]) or
//! $\sin\beta = \sin\alpha_s\sin\varphi$ ([`Kinematics::Exact`]). For a model of the form of Eqs.
//! 2–3 this is Eq. 5 term by term; for the vortex lattice with vortex lift it is the exact
//! quasi-steady roll dynamics whose first-order approximation the outer iteration of
//! [`crate::outer_iteration`] computes.
//!
//! [`QuasiSteadyLateral`] does the same for the paper's three degrees of freedom: Eqs. 12–14
//! with the model's $C_Y$, $C_l$, $C_n$ at the instantaneous $(\beta, \bar p, \bar r)$ in place of
//! the derivative expansion,
//!
//! $$\dot\beta = \frac{\bar q S}{mV}C_Y + p\sin\alpha_s - \dot\psi\cos^2\alpha_s + \frac gV\cos\theta\,\varphi,
//!   \quad \dot p = \bar I\Big(L + \frac{I_{xz}}{I_{xx}}N\Big),
//!   \quad \ddot\psi = \frac{\bar I}{\cos\alpha_s}\Big(\frac{I_{xz}}{I_{zz}}L + N\Big),$$
//!
//! $L = \bar q S b C_l/I_{xx}$, $N = \bar q S b C_n/I_{zz}$, $\bar p = pb/2V$,
//! $\bar r = \dot\psi\cos\alpha_s\,b/2V$ (the body yaw rate of the paper's kinematics) and
//! $\bar I = (1 - I_{xz}^2/I_{xx}I_{zz})^{-1}$; with [`Kinematics::Exact`] the gravity term is
//! $\sin\varphi$. For a model of the form of Eqs. 2–3 this is Eq. 15's [`wingrock_dynamics::ThreeDof`]
//! term by term.

use crate::error::SolverError;
use wingrock_dynamics::{FlightCondition, Kinematics, LateralModel, MassProperties, RollModel};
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
        let v = flight.speed;
        require("flight.speed", v, v.is_finite() && v > 0.0, "a positive speed")?;
        let rho = flight.density;
        require(
            "flight.density",
            rho,
            rho.is_finite() && rho > 0.0,
            "a positive density",
        )?;
        let a = flight.alpha_s;
        require(
            "flight.alpha",
            a,
            a.is_finite() && a.abs() < std::f64::consts::FRAC_PI_2,
            "an angle of attack within (-90, 90) deg, in rad",
        )?;
        require(
            "mass.Ixx",
            mass.ixx,
            mass.ixx.is_finite() && mass.ixx > 0.0,
            "a positive roll inertia",
        )?;
        let (s, b) = (model.reference_area(), model.reference_span());
        require(
            "reference.area",
            s,
            s.is_finite() && s > 0.0,
            "a positive reference area",
        )?;
        require(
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

/// The module's 3-DOF equations over any [`AerodynamicModel`] (a [`LateralModel`]): the
/// [`QuasiSteadyRoll`] of the same inputs (model, α, $\bar q S b/I_{xx}$, $b/2V$, kinematics)
/// plus the side-force, yaw and inertia-coupling scales.
#[derive(Clone, Copy)]
pub struct QuasiSteadyLateral<'a, M: ?Sized> {
    roll: QuasiSteadyRoll<'a, M>,
    cos_alpha: f64,
    /// $\bar q S/(mV)$, 1/s.
    side_scale: f64,
    /// $\bar q S b/I_{zz}$, s⁻².
    yaw_scale: f64,
    /// $I_{xz}/I_{xx}$, $I_{xz}/I_{zz}$ and $\bar I$.
    xz_over_xx: f64,
    xz_over_zz: f64,
    ibar: f64,
    /// $(g/V)\cos\theta$, 1/s.
    gravity: f64,
}

impl<M: AerodynamicModel + ?Sized> std::fmt::Debug for QuasiSteadyLateral<'_, M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("QuasiSteadyLateral")
            .field("roll", &self.roll)
            .field("gravity", &self.gravity)
            .finish_non_exhaustive()
    }
}

impl<'a, M: AerodynamicModel + ?Sized> QuasiSteadyLateral<'a, M> {
    /// The 3-DOF equations of `model` at `flight` (α, θ, V, ρ, g) with the mass and inertias of
    /// `mass`; checked as [`QuasiSteadyRoll::new`] plus a positive mass and I_zz and a positive
    /// definite inertia (I_xz² < I_xx I_zz).
    pub fn new(
        model: &'a M,
        flight: &FlightCondition,
        mass: &MassProperties,
        kinematics: Kinematics,
    ) -> Result<Self, SolverError> {
        let roll = QuasiSteadyRoll::new(model, flight, mass, kinematics)?;
        require(
            "mass.mass",
            mass.mass,
            mass.mass.is_finite() && mass.mass > 0.0,
            "a positive mass (3-DOF)",
        )?;
        require(
            "mass.Izz",
            mass.izz,
            mass.izz.is_finite() && mass.izz > 0.0,
            "a positive yaw inertia (3-DOF)",
        )?;
        let det = 1.0 - mass.ixz * mass.ixz / (mass.ixx * mass.izz);
        require(
            "mass.Ixz",
            mass.ixz,
            mass.ixz.is_finite() && det > 0.0,
            "|Ixz| < sqrt(Ixx Izz)",
        )?;
        require(
            "flight.gravity",
            flight.gravity,
            flight.gravity.is_finite() && flight.theta.is_finite(),
            "a finite gravity and pitch attitude",
        )?;
        let q = flight.dynamic_pressure();
        let (s, b) = (model.reference_area(), model.reference_span());
        Ok(Self {
            roll,
            cos_alpha: flight.alpha_s.cos(),
            side_scale: q * s / (mass.mass * flight.speed),
            yaw_scale: q * s * b / mass.izz,
            xz_over_xx: mass.ixz / mass.ixx,
            xz_over_zz: mass.ixz / mass.izz,
            ibar: 1.0 / det,
            gravity: flight.gravity / flight.speed * flight.theta.cos(),
        })
    }

    fn coefficients(&self, beta: f64, pbar: f64, rbar: f64) -> Option<wingrock_model::Coefficients> {
        let r = &self.roll;
        r.model
            .coefficients(&AeroState {
                alpha: r.alpha,
                beta,
                pbar,
                rbar,
            })
            .ok()
    }
}

impl<M: AerodynamicModel + ?Sized> LateralModel for QuasiSteadyLateral<'_, M> {
    /// The module's equations; NaN where the model has no answer.
    fn rhs_reduced(&self, z: &[f64; 4]) -> [f64; 4] {
        let [beta, phi, p, psi_dot] = *z;
        let r = &self.roll;
        let Some(c) = self.coefficients(beta, p * r.rate_scale, psi_dot * self.cos_alpha * r.rate_scale) else {
            return [f64::NAN; 4];
        };
        let grav = match r.kinematics {
            Kinematics::Paper => phi,
            Kinematics::Exact => phi.sin(),
        };
        let (l, n) = (r.moment_scale * c.rolling_moment, self.yaw_scale * c.yawing_moment);
        [
            self.side_scale * c.side_force + r.sin_alpha * p - self.cos_alpha * self.cos_alpha * psi_dot
                + self.gravity * grav,
            p,
            self.ibar * (l + self.xz_over_xx * n),
            self.ibar / self.cos_alpha * (self.xz_over_zz * l + n),
        ]
    }
    fn sideslip_per_roll(&self) -> f64 {
        // Ȳ_p = Y_p + sin α from the model's side-force slope in p̄ at the trim
        let h = 1e-4;
        let side = |pbar: f64| self.coefficients(0.0, pbar, 0.0).map_or(0.0, |c| c.side_force);
        self.side_scale * self.roll.rate_scale * (side(h) - side(-h)) / (2.0 * h) + self.roll.sin_alpha
    }
    fn gravity_term(&self) -> f64 {
        self.gravity
    }
}

/// `Ok` when `ok`, else the typed error naming `field`, its `value` and what was `expected`.
fn require(field: &'static str, value: f64, ok: bool, expected: &'static str) -> Result<(), SolverError> {
    if ok {
        Ok(())
    } else {
        Err(SolverError::InvalidInput { field, value, expected })
    }
}
