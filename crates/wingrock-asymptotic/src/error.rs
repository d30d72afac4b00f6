//! The one error type of `wingrock-asymptotic`.

use crate::regime::BtRegime;
use thiserror::Error;
use wingrock_dynamics::DynamicsError;

/// Everything that can go wrong in `wingrock-asymptotic`.
///
/// The "no limit cycle" variants name the failed existence condition of the first-order theory
/// together with its value ([`OmegaSquaredNotPositive`](Self::OmegaSquaredNotPositive),
/// [`AmplitudeNotPositive`](Self::AmplitudeNotPositive)); the numerical ones carry the context
/// (amplitude, iteration count, residual) of the computation that failed.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum AsymptoticError {
    /// An input of the dynamics crate (a [`Case`](wingrock_dynamics::Case) field) is invalid.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),

    /// An input of this crate is outside its domain.
    #[error("invalid {field} = {value}: expected {expected}")]
    InvalidInput {
        /// The name of the argument or field (e.g. `a_max`, `roll.sin_alpha`).
        field: &'static str,
        /// The value that was given.
        value: f64,
        /// What was expected.
        expected: &'static str,
    },

    /// Eq. 7: $\Omega^2 = -sL_\beta \le 0$ (or, for a general model, the linearised stiffness
    /// $-\partial F/\partial\varphi$ at the equilibrium is not positive): no oscillation.
    #[error(
        "Omega^2 = {omega_squared} rad^2/s^2 <= 0: no restoring roll moment, so no oscillation \
         (Eq. 7 needs s L_beta < 0, i.e. Cl_beta < 0 with alpha_s > 0)"
    )]
    OmegaSquaredNotPositive {
        /// The value of $\Omega^2$, rad²/s².
        omega_squared: f64,
    },

    /// Eq. 9: $A = -(3\pi/4)L_{p0}/D$ is not a finite positive amplitude because $L_{p0}$ and
    /// $D = sL_{p\beta} + 2\Omega L_{pp}$ have the same sign (or one vanishes): docs/theory.md §2.2.
    #[error(
        "A = {amplitude} rad is not a finite amplitude > 0 (Eq. 9 with L_p0 = {l_p0} 1/s, \
         D = s L_pbeta + 2 Omega L_pp = {d} 1/s): {regime}"
    )]
    AmplitudeNotPositive {
        /// $-(3\pi/4)L_{p0}/D$ as computed (may be $\pm\infty$ if $D = 0$, NaN if both vanish),
        /// rad.
        amplitude: f64,
        /// $L_{p0}$, s⁻¹ (the linear damping; $> 0$ destabilises the origin).
        l_p0: f64,
        /// $D = sL_{p\beta} + 2\Omega L_{pp}$, s⁻¹ (the nonlinear damping per unit amplitude).
        d: f64,
        /// The case of the docs/theory.md §2.2 table: divergence, decay or neutral.
        regime: BtRegime,
    },

    /// The closed form (Eqs. 7–9) assumes the symmetric model $L_0 = 0$ (docs/theory.md §2.2).
    #[error(
        "L_0 = {l0} rad/s^2 != 0: the closed form (Eqs. 7-9) holds only for L_0 = 0 (Cl_0 = 0); \
         use averaging::limit_cycles for an offset equilibrium"
    )]
    OffsetNotSupported {
        /// $L_0$, rad/s².
        l0: f64,
    },

    /// The closed form (Eqs. 7–9) assumes the paper's kinematics $\beta = \varphi\sin\alpha_s$.
    #[error(
        "the closed form (Eqs. 7-9) assumes the paper's kinematics beta = phi sin(alpha_s); \
         use averaging::limit_cycles for the exact kinematics"
    )]
    KinematicsNotSupported,

    /// No roll equilibrium $F(\varphi_{eq}, 0) = 0$ was found.
    #[error(
        "no roll equilibrium F(phi, 0) = 0 within |phi| <= {search_limit} rad \
         (F(0, 0) = {f0} rad/s^2)"
    )]
    NoEquilibrium {
        /// Half-width of the bracket search, rad.
        search_limit: f64,
        /// $F(0, 0)$, rad/s².
        f0: f64,
    },

    /// The equivalent-linearisation stiffness $\omega^2(a)$ became $\le 0$: no oscillation of
    /// this amplitude exists about the equilibrium (e.g. a softening cubic beyond its separatrix).
    #[error(
        "equivalent stiffness omega^2(a) = {omega_squared} rad^2/s^2 <= 0 at amplitude \
         a = {amplitude} rad about phi = {phi_mean} rad: no oscillation that large; reduce a_max"
    )]
    EquivalentStiffnessNotPositive {
        /// The amplitude, rad.
        amplitude: f64,
        /// The last value of $\omega^2(a)$, rad²/s².
        omega_squared: f64,
        /// The cycle centre at which it was evaluated, rad.
        phi_mean: f64,
    },

    /// The roll model returned NaN or an infinity.
    #[error("roll model returned a non-finite phi_ddot = {value} at phi = {phi} rad, phi_dot = {phi_dot} rad/s")]
    NonFiniteModel {
        /// Roll angle, rad.
        phi: f64,
        /// Roll rate, rad/s.
        phi_dot: f64,
        /// What the model returned.
        value: f64,
    },

    /// An iteration did not converge.
    #[error(
        "{stage} not converged after {iterations} iterations at a = {amplitude} rad \
         (residual {residual:e})"
    )]
    NotConverged {
        /// Which iteration: "frequency/centre balance", "amplitude root", "equilibrium".
        stage: &'static str,
        /// The amplitude (or, for the equilibrium, the last iterate), rad.
        amplitude: f64,
        /// Iterations taken.
        iterations: usize,
        /// The last residual (units of the stage's equation).
        residual: f64,
    },

    /// A sampled roll history does not contain one full oscillation.
    #[error(
        "sampled roll history has no full cycle: {crossings} upward mid-level crossings in \
         {samples} samples (2 needed)"
    )]
    NoFullCycle {
        /// Number of samples given.
        samples: usize,
        /// Upward crossings of the mid-level found.
        crossings: usize,
    },
}

/// Check that `value` is finite.
pub(crate) fn finite(field: &'static str, value: f64) -> Result<f64, AsymptoticError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(AsymptoticError::InvalidInput {
            field,
            value,
            expected: "a finite number",
        })
    }
}

/// Check that `value` is finite and strictly positive.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64, AsymptoticError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(AsymptoticError::InvalidInput {
            field,
            value,
            expected: "a finite number > 0",
        })
    }
}
