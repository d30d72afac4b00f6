//! What a prediction returns: limit cycles, or the reason there is none, plus the linear
//! stability of the origin.
//!
//! Units: amplitudes and phases in rad, frequencies in rad/s, periods in s, growth rates in 1/s.
//! Mode ratios are those of the first harmonics: $\beta = A\,\mathrm{Re}(b\,e^{i\omega t})$,
//! $\varphi = A\cos\omega t$, $\psi = A\,\mathrm{Re}(s\,e^{i\omega t})$ (docs/theory.md §2.5); a positive
//! phase means the variable *leads* φ.

use crate::exceeds;
use crate::method::{Dof, Method};
use serde::{Deserialize, Serialize};
use std::fmt;

/// One limit cycle (a periodic roll oscillation about the symmetric trim).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LimitCycle {
    /// Roll amplitude A, rad: the first-harmonic amplitude of φ.
    pub amplitude: f64,
    /// Circular frequency Ω (or ω for HB1), rad/s.
    pub omega: f64,
    /// Period 2π/Ω, s.
    pub period: f64,
    /// Mean roll angle (the equilibrium the cycle is centred on), rad: 0 except for the 1-DOF
    /// model with $C_{l_0} \ne 0$.
    pub phi_mean: f64,
    /// Sideslip-to-roll amplitude ratio G = |β̂/φ̂| (the paper's G; sin α_s for 1-DOF).
    pub g: f64,
    /// Yaw-to-roll ratio: the paper's signed in-phase H (Eq. 22), or |ψ̂/φ̂| for HB1; 0 for 1-DOF.
    pub h: f64,
    /// arg(β̂/φ̂), rad (0 for the paper's in-phase modes and for 1-DOF).
    pub beta_phase: f64,
    /// arg(ψ̂/φ̂), rad (0 for the paper's in-phase modes and for 1-DOF).
    pub psi_phase: f64,
    /// Stability label of the cycle (see `stability_note` for how it was decided).
    pub stable: bool,
    /// Slope $F'(A)$ of the averaged amplitude equation $\dot a = F(a)$ at the cycle, 1/s:
    /// < 0 stable, > 0 unstable. 1-DOF: $-L_{p0}/2$; paper 3-DOF: $-P_0/2$; HB1: $A\,d\sigma/dA$
    /// (NaN only if HB1 could not decide: a fold of cycles, see `stability_note`).
    pub growth_rate: f64,
    /// How `stable` was decided, in one phrase.
    #[serde(deserialize_with = "known_note")]
    pub stability_note: Note,
    /// Iterations of the method that produced the cycle (0 for closed forms).
    pub iterations: usize,
    /// Final residual of the method's equations (relative, dimensionless; 0 for closed forms).
    pub residual: f64,
}

/// `&'static str` under another name: serde borrows a field spelled `&str` from its input,
/// which a `'static` one cannot be; this one is matched by [`known_note`] instead.
type Note = &'static str;

/// A stability note read back (a sweep shard, docs/cluster.md) must be one the solver writes:
/// the field is a `&'static str`, so it is matched, never leaked.
fn known_note<'de, D: serde::Deserializer<'de>>(d: D) -> Result<&'static str, D::Error> {
    use serde::de::Error;
    let s = String::deserialize(d)?;
    crate::notes::ALL
        .into_iter()
        .find(|n| *n == s)
        .ok_or_else(|| D::Error::custom(format!("unknown stability_note \"{s}\"")))
}

/// The one admissibility rule for a limit cycle, used by every command (`predict`, `sweep`
/// through the outer iteration): amplitude in $(0, \pi/2]$ rad and a finite positive period
/// (and frequency). Beyond 90° of bank the small-angle models of Eqs. 5 and 12–14 mean
/// nothing; a zero, negative or non-finite number is no cycle.
///
/// `Err` says in words which condition failed, with the value in rad and deg.
pub fn admissible(c: &LimitCycle) -> Result<(), String> {
    let a = c.amplitude;
    if !(a.is_finite() && a > 0.0) {
        return Err(format!("A = {a:.6e} rad is not a finite amplitude > 0"));
    }
    if exceeds(a, crate::AMPLITUDE_MAX) {
        return Err(format!(
            "A = {a:.4} rad ({:.1} deg) exceeds {:.4} rad (90 deg), beyond which the small-angle models mean nothing",
            a.to_degrees(),
            crate::AMPLITUDE_MAX
        ));
    }
    if !(c.period.is_finite() && c.period > 0.0 && c.omega.is_finite() && c.omega > 0.0) {
        return Err(format!(
            "period P = {:.6e} s (Omega = {:.6e} rad/s) is not finite and > 0",
            c.period, c.omega
        ));
    }
    Ok(())
}

/// Why there is no limit cycle: the condition that failed and its value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
#[non_exhaustive]
pub enum NoLimitCycleReason {
    /// The amplitude formula gives A ≤ 0 (e.g. Eq. 9 or 19 with damping and nonlinear damping
    /// of the same sign: divergence or decay, docs/theory.md §2.2 table).
    AmplitudeNotPositive {
        /// The (non-positive) amplitude the formula gave, rad.
        amplitude: f64,
    },
    /// Ω² ≤ 0: no restoring rolling moment (Eq. 7 or Eq. 20, $\Omega^2 = -G\bar L_\beta$).
    OmegaSquaredNotPositive {
        /// The value of Ω², rad²/s².
        omega_squared: f64,
    },
    /// Roots were searched for, but none is admissible (A > 0, G > 0, Ω real and > 0).
    NoAdmissibleRoot {
        /// Number of candidate roots that were examined and rejected.
        roots_found: usize,
        /// What was rejected and why.
        detail: String,
    },
    /// An iteration did not converge; no number is reported.
    NotConverged {
        /// Iterations taken.
        iterations: usize,
        /// Last residual (the method's own measure).
        residual: f64,
    },
    /// Eq. 22 divides by the yaw damping $\bar N_r$, which is zero: H is undefined.
    HUndefined,
}

impl fmt::Display for NoLimitCycleReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::AmplitudeNotPositive { amplitude } if !amplitude.is_finite() => write!(
                f,
                "no finite amplitude (A = {amplitude}): the nonlinear damping that would limit the motion vanishes"
            ),
            Self::AmplitudeNotPositive { amplitude } => write!(
                f,
                "A <= 0 (A = {amplitude:.6} rad = {:.3} deg): the linear and nonlinear damping have the same sign",
                amplitude.to_degrees()
            ),
            Self::OmegaSquaredNotPositive { omega_squared } if !omega_squared.is_finite() => write!(
                f,
                "Omega^2 is not a finite number: the roll stiffness sin(alpha) L_beta overflowed (a derivative times q-bar S b / Ixx beyond the f64 range)"
            ),
            Self::OmegaSquaredNotPositive { omega_squared } => {
                write!(
                    f,
                    "Omega^2 <= 0 (Omega^2 = {omega_squared:.6e} rad^2/s^2): no restoring rolling moment"
                )
            }
            Self::NoAdmissibleRoot { roots_found, detail } => {
                write!(
                    f,
                    "no admissible root: {detail} ({roots_found} candidate root(s) rejected)"
                )
            }
            Self::NotConverged { iterations, residual } if !residual.is_finite() => {
                write!(
                    f,
                    "not converged after {iterations} iterations (the residual overflowed: the case's scales are beyond the iteration's range)"
                )
            }
            Self::NotConverged { iterations, residual } => {
                write!(
                    f,
                    "not converged after {iterations} iterations (residual {residual:.3e})"
                )
            }
            Self::HUndefined => write!(f, "H undefined: N̄_r = 0 (Eq. 22 divides by the yaw damping)"),
        }
    }
}

/// The answer: limit cycles, or none and why.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// One or more limit cycles; never empty, sorted by increasing amplitude.
    LimitCycles(Vec<LimitCycle>),
    /// No limit cycle.
    NoLimitCycle {
        /// The failed condition.
        reason: NoLimitCycleReason,
    },
}

impl Outcome {
    /// Build an outcome from cycles: sorts them by amplitude; an empty list becomes
    /// `NoLimitCycle { reason: otherwise }`.
    pub fn from_cycles(mut cycles: Vec<LimitCycle>, otherwise: NoLimitCycleReason) -> Self {
        if cycles.is_empty() {
            Self::NoLimitCycle { reason: otherwise }
        } else {
            cycles.sort_by(|a, b| a.amplitude.total_cmp(&b.amplitude));
            Self::LimitCycles(cycles)
        }
    }

    /// Apply [`admissible`] to every cycle: inadmissible ones are dropped, and when none is
    /// left the outcome is [`NoAdmissibleRoot`](NoLimitCycleReason::NoAdmissibleRoot) listing
    /// why each was rejected.
    pub fn admissible_only(self) -> Self {
        match self {
            Self::LimitCycles(cycles) => {
                let n = cycles.len();
                let mut rejected = Vec::new();
                let kept: Vec<LimitCycle> = cycles
                    .into_iter()
                    .filter(|c| match admissible(c) {
                        Ok(()) => true,
                        Err(why) => {
                            rejected.push(why);
                            false
                        }
                    })
                    .collect();
                Self::from_cycles(
                    kept,
                    NoLimitCycleReason::NoAdmissibleRoot {
                        roots_found: n,
                        detail: rejected.join("; "),
                    },
                )
            }
            other => other,
        }
    }

    /// The limit cycles (empty for `NoLimitCycle`).
    pub fn cycles(&self) -> &[LimitCycle] {
        match self {
            Self::LimitCycles(c) => c,
            Self::NoLimitCycle { .. } => &[],
        }
    }

    /// The cycle a user means by "the" wing-rock amplitude: the smallest stable one (the one a
    /// disturbance from trim grows into), else the smallest (an unstable threshold).
    pub fn principal(&self) -> Option<&LimitCycle> {
        principal(self.cycles())
    }
}

/// Linear stability of the trim (the origin, or the offset equilibrium when C_l0 ≠ 0).
///
/// 3-DOF: the eigenvalues of the 4×4 linearization of Eqs. 12–14 on (β, φ, p, ψ̇) (the yaw
/// angle ψ itself is neutral and left out). 1-DOF: the 2×2 on (φ, φ̇).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinearStability {
    /// Eigenvalues (re, im), 1/s, sorted by decreasing real part.
    pub eigenvalues: Vec<(f64, f64)>,
    /// True iff every eigenvalue has a negative real part.
    pub origin_stable: bool,
}

impl LinearStability {
    /// Build from eigenvalues: sorts them by decreasing real part (then decreasing imaginary).
    pub fn from_eigenvalues(mut eigenvalues: Vec<(f64, f64)>) -> Self {
        eigenvalues.sort_by(|a, b| b.0.total_cmp(&a.0).then(b.1.total_cmp(&a.1)));
        let origin_stable = eigenvalues.iter().all(|&(re, _)| re < 0.0);
        Self {
            eigenvalues,
            origin_stable,
        }
    }

    /// The largest real part (the growth rate of the least stable mode), 1/s.
    pub fn max_real_part(&self) -> f64 {
        self.eigenvalues.first().map_or(f64::NEG_INFINITY, |e| e.0)
    }
}

/// A full prediction: what was asked, the answer, and the linear stability of the trim.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Prediction {
    /// Degrees of freedom of the model.
    pub dof: Dof,
    /// Method used (ignored, and reported as given, for 1-DOF).
    pub method: Method,
    /// Limit cycles or the reason there is none.
    pub outcome: Outcome,
    /// Linear stability of the trim; `None` if no equilibrium could be found (1-DOF with an
    /// offset C_l0 too large for the exact kinematics).
    pub onset: Option<LinearStability>,
}

/// [`Outcome::principal`] of a list of cycles sorted by amplitude.
pub fn principal(cycles: &[LimitCycle]) -> Option<&LimitCycle> {
    cycles.iter().find(|c| c.stable).or_else(|| cycles.first())
}
