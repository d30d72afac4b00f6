//! The closed-form first-order theory of the 1-DOF model, Eqs. 7–9 (docs/theory.md §1.2, §2.2, §5.7).
//!
//! For Eq. 5 with $L_0 = 0$ and the paper's kinematics $\beta = s\varphi$, $s = \sin\alpha_s$,
//!
//! $$\ddot\varphi = sL_\beta\varphi + (L_{p0} + sL_{p\beta}|\varphi| + L_{pp}|\dot\varphi|)\dot\varphi,$$
//!
//! first-order averaging of $\varphi = a\cos\theta$, $\dot\varphi = -a\Omega\sin\theta$ gives
//! the amplitude equation (docs/theory.md §2.2)
//!
//! $$\dot a = F(a) = \frac a2\Big[L_{p0} + \frac{4a}{3\pi}D\Big], \qquad
//!   D = sL_{p\beta} + 2\Omega L_{pp},$$
//!
//! and no first-order frequency shift. Its root $A$ is Eq. 9 and its slope there,
//! $F'(A) = -L_{p0}/2$, decides the stability of the limit cycle. The four sign cases of
//! $(L_{p0}, D)$ are [`BtRegime`].

pub use crate::error::AsymptoticError;
use crate::error::finite;
// Re-exported so that `wingrock_asymptotic::closed_form::BtRegime` keeps working.
pub use crate::regime::BtRegime;
use serde::Serialize;
use std::f64::consts::{PI, TAU};
use wingrock_dynamics::Case;
use wingrock_dynamics::eom::{Eq5Roll, Kinematics};

/// $3\pi/4$, the describing-function factor of Eq. 9.
const THREE_PI_OVER_FOUR: f64 = 0.75 * PI;

/// Stability of a limit cycle from the slope of the amplitude equation:
/// stable iff $F'(A) < 0$ (docs/theory.md §2.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CycleStability {
    /// $F'(A) < 0$: neighbouring amplitudes converge to $A$ (wing rock).
    Stable,
    /// $F'(A) \ge 0$: a threshold; amplitudes below decay, above grow.
    Unstable,
}

impl CycleStability {
    /// The label of a limit cycle whose amplitude equation has slope `growth_rate` = $F'(A)$
    /// (s⁻¹) at the root: stable iff $F'(A) < 0$. (A fold, $F'(A) = 0$, counts as unstable:
    /// it is not attracting from both sides.)
    pub fn from_growth_rate(growth_rate: f64) -> Self {
        if growth_rate < 0.0 {
            Self::Stable
        } else {
            Self::Unstable
        }
    }
}

/// The first-order limit cycle of Eq. 5 (Eqs. 7–9, docs/theory.md §2.2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BtLimitCycle {
    /// Roll amplitude $A$ (first harmonic), rad (Eq. 9).
    pub amplitude: f64,
    /// Circular frequency $\Omega = \sqrt{-sL_\beta}$, rad/s (Eq. 7).
    pub omega: f64,
    /// Period $P = 2\pi/\Omega$, s (Eq. 8).
    pub period: f64,
    /// [`CycleStability::Stable`] iff $F'(A) < 0$.
    pub stability: CycleStability,
    /// $F'(A) = -L_{p0}/2$, s⁻¹: the amplitude transient near $A$ goes as $e^{F'(A)t}$.
    pub growth_rate: f64,
    /// The small parameter $\epsilon = L_{p0}/\Omega$ (signed; $|\epsilon|$ sets the accuracy,
    /// docs/theory.md §4.1: relative error $\approx 0.03\epsilon^2$).
    pub epsilon: f64,
}

/// The first-order amplitude-dependent sensitivities of Eq. 9 (docs/theory.md §5.7), rad per unit of each
/// nondimensional derivative ($C_{l_{p0}}$, $C_{l_{pp}}$ per unit $\bar p$; $C_{l_{p\beta}}$,
/// $C_{l_\beta}$ per rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sensitivities {
    /// The amplitude $A$ they refer to, rad.
    pub amplitude: f64,
    /// $\partial A/\partial C_{l_{p0}} = A/C_{l_{p0}}$.
    pub d_cl_p0: f64,
    /// $\partial A/\partial C_{l_{p\beta}} = -As/D_c$.
    pub d_cl_pbeta: f64,
    /// $\partial A/\partial C_{l_{pp}} = -A(\Omega b/V)/D_c$.
    pub d_cl_pp: f64,
    /// $\partial A/\partial C_{l_\beta} = -A(\Omega b/V)C_{l_{pp}}/(2C_{l_\beta}D_c)$, through
    /// $\partial\Omega/\partial C_{l_\beta} = \Omega/(2C_{l_\beta})$.
    pub d_cl_beta: f64,
}

/// Finite coefficients and $0 < s \le 1$ (Eq. 5 uses $|\beta| = s|\varphi|$, which needs
/// $\alpha_s > 0$).
fn check_model(model: &Eq5Roll) -> Result<(), AsymptoticError> {
    finite("roll.l0", model.l0)?;
    finite("roll.l_beta", model.l_beta)?;
    finite("roll.l_p0", model.l_p0)?;
    finite("roll.l_pbeta", model.l_pbeta)?;
    finite("roll.l_pp", model.l_pp)?;
    let s = model.sin_alpha;
    if !(s.is_finite() && s > 0.0 && s <= 1.0) {
        return Err(AsymptoticError::InvalidInput {
            field: "roll.sin_alpha",
            value: s,
            expected: "sin(alpha_s) in (0, 1] (alpha_s > 0)",
        });
    }
    Ok(())
}

/// The closed form needs the symmetric ($L_0 = 0$), small-angle model.
fn check_closed_form(model: &Eq5Roll) -> Result<(), AsymptoticError> {
    check_model(model)?;
    if model.kinematics != Kinematics::Paper {
        return Err(AsymptoticError::KinematicsNotSupported);
    }
    if model.l0 != 0.0 {
        return Err(AsymptoticError::OffsetNotSupported { l0: model.l0 });
    }
    Ok(())
}

/// Validate what the 1-DOF theory reads from a case: flight condition, $I_{xx}$, reference
/// geometry and finite derivatives. The sign of $C_{l_\beta}$ is left to the theory, which
/// reports it as [`AsymptoticError::OmegaSquaredNotPositive`].
pub(crate) fn check_case(case: &Case) -> Result<(), AsymptoticError> {
    case.flight.validate()?;
    case.mass.validate_1dof()?;
    case.reference.validate()?;
    case.derivatives.validate_finite()?;
    Ok(())
}

/// Eq. 7: the natural roll frequency $\Omega = \sqrt{-sL_\beta}$, rad/s.
///
/// $$\Omega = (-sL_\beta)^{1/2} = \Big[-\frac{\bar qSb}{I_{xx}}\,s\,C_{l_\beta}\Big]^{1/2}$$
///
/// Errors: [`AsymptoticError::OmegaSquaredNotPositive`] if $-sL_\beta \le 0$.
pub fn omega(model: &Eq5Roll) -> Result<f64, AsymptoticError> {
    check_model(model)?;
    let omega_squared = -model.sin_alpha * model.l_beta;
    if omega_squared > 0.0 {
        Ok(omega_squared.sqrt())
    } else {
        Err(AsymptoticError::OmegaSquaredNotPositive { omega_squared })
    }
}

/// The nonlinear damping per unit amplitude of Eq. 9, $D = sL_{p\beta} + 2\Omega L_{pp}$, s⁻¹.
pub fn nonlinear_damping(model: &Eq5Roll) -> Result<f64, AsymptoticError> {
    let om = omega(model)?;
    Ok(model.sin_alpha * model.l_pbeta + 2.0 * om * model.l_pp)
}

/// The first-order amplitude rate of Eq. 5 with $L_0 = 0$ (docs/theory.md §2.2), rad/s:
///
/// $$\dot a = F(a) = \frac a2\Big[L_{p0} + \frac{4a}{3\pi}(sL_{p\beta} + 2\Omega L_{pp})\Big]$$
///
/// `a` is the roll amplitude, rad (finite, $\ge 0$).
pub fn amplitude_rate(model: &Eq5Roll, a: f64) -> Result<f64, AsymptoticError> {
    check_closed_form(model)?;
    if !(a.is_finite() && a >= 0.0) {
        return Err(AsymptoticError::InvalidInput {
            field: "a",
            value: a,
            expected: "a finite amplitude >= 0 rad",
        });
    }
    let d = nonlinear_damping(model)?;
    Ok(0.5 * a * (model.l_p0 + 4.0 * a / (3.0 * PI) * d))
}

/// The docs/theory.md §2.2 case of `model` from the signs of $L_{p0}$ and $D$.
///
/// Errors: [`AsymptoticError::OmegaSquaredNotPositive`] (no oscillation at all).
pub fn regime(model: &Eq5Roll) -> Result<BtRegime, AsymptoticError> {
    let d = nonlinear_damping(model)?;
    Ok(BtRegime::from_damping(model.l_p0, d))
}

/// Eq. 9 (dimensional form): the limit-cycle amplitude, rad,
///
/// $$A = -\frac{3\pi}{4}\,\frac{L_{p0}}{sL_{p\beta} + 2\Omega L_{pp}}.$$
///
/// Requires $L_0 = 0$ and [`Kinematics::Paper`]. Errors:
/// [`AsymptoticError::OmegaSquaredNotPositive`], [`AsymptoticError::AmplitudeNotPositive`]
/// (with the docs/theory.md §2.2 case), [`AsymptoticError::OffsetNotSupported`],
/// [`AsymptoticError::KinematicsNotSupported`].
pub fn amplitude(model: &Eq5Roll) -> Result<f64, AsymptoticError> {
    check_closed_form(model)?;
    let d = nonlinear_damping(model)?;
    positive_amplitude(-THREE_PI_OVER_FOUR * model.l_p0 / d, model.l_p0, d)
}

/// $A$ if it is finite and positive, else the docs/theory.md §2.2 reason.
fn positive_amplitude(a: f64, l_p0: f64, d: f64) -> Result<f64, AsymptoticError> {
    if a.is_finite() && a > 0.0 {
        Ok(a)
    } else {
        Err(AsymptoticError::AmplitudeNotPositive {
            amplitude: a,
            l_p0,
            d,
            regime: BtRegime::from_damping(l_p0, d),
        })
    }
}

/// The nondimensional pieces of Eq. 9 for a case: $(\Omega, s, \Omega b/V, D_c)$ with
/// $D_c = sC_{l_{p\beta}} + (\Omega b/V)C_{l_{pp}}$.
fn nondimensional(case: &Case) -> Result<(f64, f64, f64, f64), AsymptoticError> {
    check_case(case)?;
    let f = &case.flight;
    let d = &case.derivatives;
    let s = f.alpha_s.sin();
    let omega_squared =
        -f.dynamic_pressure() * case.reference.area * case.reference.span / case.mass.ixx * s * d.cl_beta;
    if omega_squared.is_nan() || omega_squared <= 0.0 {
        return Err(AsymptoticError::OmegaSquaredNotPositive { omega_squared });
    }
    let om = omega_squared.sqrt();
    let reduced = om * case.reference.span / f.speed;
    Ok((om, s, reduced, s * d.cl_pbeta + reduced * d.cl_pp))
}

/// Eq. 9 (nondimensional form, docs/theory.md §1.2: correct as printed): the limit-cycle amplitude of
/// the 1-DOF model of `case`, rad,
///
/// $$A = -\frac{3\pi}{4}\,\frac{C_{l_{p0}}}{sC_{l_{p\beta}} + (\Omega b/V)C_{l_{pp}}},$$
///
/// with $\Omega$ from Eq. 7. Equal to [`amplitude`] of [`Eq5Roll::from_case`] up to rounding
/// (the two forms differ by the positive factor $\bar qSb^2/(2I_{xx}V)$, which cancels).
/// Requires $C_{l_0} = 0$. Errors as [`amplitude`], plus invalid case fields.
pub fn amplitude_from_case(case: &Case) -> Result<f64, AsymptoticError> {
    let (_, _, _, dc) = nondimensional(case)?;
    let d = &case.derivatives;
    if d.cl0 != 0.0 {
        return Err(AsymptoticError::OffsetNotSupported {
            l0: Eq5Roll::from_case(case, Kinematics::Paper).l0,
        });
    }
    let a = -THREE_PI_OVER_FOUR * d.cl_p0 / dc;
    if a.is_finite() && a > 0.0 {
        Ok(a)
    } else {
        // Report the dimensional L_p0 and D: the same signs, in the units of the error type.
        let k = roll_damping_factor(case);
        positive_amplitude(a, k * d.cl_p0, k * dc)
    }
}

/// $K = \bar qSb^2/(2I_{xx}V)$, s⁻¹: $L_{p0} = KC_{l_{p0}}$ and $D = KD_c$ (docs/theory.md §1.2).
fn roll_damping_factor(case: &Case) -> f64 {
    let b = case.reference.span;
    case.flight.dynamic_pressure() * case.reference.area * b * b / (2.0 * case.mass.ixx * case.flight.speed)
}

/// Eqs. 7–9 and the docs/theory.md §2.2 table: the first-order limit cycle of Eq. 5.
///
/// $$\Omega = \sqrt{-sL_\beta},\quad P = \frac{2\pi}{\Omega},\quad
///   A = -\frac{3\pi}{4}\frac{L_{p0}}{sL_{p\beta} + 2\Omega L_{pp}},\quad
///   F'(A) = -\frac{L_{p0}}2,\quad \epsilon = \frac{L_{p0}}{\Omega}$$
///
/// Requires $L_0 = 0$ and [`Kinematics::Paper`] (otherwise use
/// [`crate::averaging::limit_cycles`]). Errors as [`amplitude`].
pub fn limit_cycle(model: &Eq5Roll) -> Result<BtLimitCycle, AsymptoticError> {
    let a = amplitude(model)?;
    let om = omega(model)?;
    let growth_rate = -0.5 * model.l_p0;
    Ok(BtLimitCycle {
        amplitude: a,
        omega: om,
        period: TAU / om,
        stability: CycleStability::from_growth_rate(growth_rate),
        growth_rate,
        epsilon: model.l_p0 / om,
    })
}

/// [`limit_cycle`] of the 1-DOF model of `case` ([`Eq5Roll::from_case`] with the paper's
/// kinematics), after validating the case.
pub fn limit_cycle_from_case(case: &Case) -> Result<BtLimitCycle, AsymptoticError> {
    check_case(case)?;
    limit_cycle(&Eq5Roll::from_case(case, Kinematics::Paper))
}

/// docs/theory.md §5.7: the sensitivities of the Eq. 9 amplitude to the derivatives,
///
/// $$\frac{\partial A}{\partial C_{l_{p0}}} = \frac A{C_{l_{p0}}},\quad
///   \frac{\partial A}{\partial C_{l_{p\beta}}} = -\frac{As}{D_c},\quad
///   \frac{\partial A}{\partial C_{l_{pp}}} = -\frac{A\,\Omega b/V}{D_c},\quad
///   \frac{\partial A}{\partial C_{l_\beta}} = -\frac{A\,(\Omega b/V)\,C_{l_{pp}}}{2C_{l_\beta}D_c},$$
///
/// with $D_c = sC_{l_{p\beta}} + (\Omega b/V)C_{l_{pp}}$; the last uses
/// $\partial\Omega/\partial C_{l_\beta} = \Omega/(2C_{l_\beta})$ (Eq. 7). Requires a limit cycle
/// ($A > 0$) and $C_{l_0} = 0$; errors as [`amplitude_from_case`].
pub fn amplitude_sensitivities(case: &Case) -> Result<Sensitivities, AsymptoticError> {
    let a = amplitude_from_case(case)?;
    let (_, s, reduced, dc) = nondimensional(case)?;
    let d = &case.derivatives;
    Ok(Sensitivities {
        amplitude: a,
        d_cl_p0: a / d.cl_p0,
        d_cl_pbeta: -a * s / dc,
        d_cl_pp: -a * reduced / dc,
        d_cl_beta: -a * reduced * d.cl_pp / (2.0 * d.cl_beta * dc),
    })
}
