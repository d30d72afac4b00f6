//! The paper's outer aero–dynamics iteration, Eqs. 23–26 (docs/theory.md §3): from an aerodynamic model
//! (not a derivative set) to a self-consistent limit cycle.
//!
//! The nonlinear derivatives depend on the amplitude at which they are taken, and the amplitude
//! on the derivatives. Starting from $\beta_{ave} = 10°$, each iteration $k$
//!
//! 1. takes $\varphi_{ave} = \beta_{ave}/G_k$ and $A_k = 2\varphi_{ave}$ (Eq. 24, 26);
//! 2. takes Ω: Eq. 7, $\Omega^2 = -(\bar qSb/I_{xx})\,s\,C_{l_\beta}$ with the secant
//!    $C_{l_\beta}$ at $\beta_{ave}$ (1-DOF); for 3-DOF Eq. 20, $\Omega^2 = -G\bar L_\beta$ with
//!    $G = \sin\alpha_s$ at the first iteration, then the Ω of the previous cycle;
//! 3. sets $\bar p_{ave} = \Omega A_k b/(4V)$ (Eq. 25) and evaluates the derivatives at the
//!    average conditions ([`wingrock_model::average_conditions`], R1 or R3);
//! 4. solves for the limit cycle with [`predict()`](crate::predict()) (1-DOF: Eq. 9 or
//!    averaging; 3-DOF: the paper's Eqs. 19–22 or HB1);
//! 5. sets $\beta_{new} = (A/2)\,G$ with $G = \sin\alpha_s$ (the paper) or the cycle's own
//!    sideslip ratio (docs/theory.md §1.4, [`BetaUpdate::ModeRatio`]);
//! 6. stops when $|\beta_{new} - \beta_{ave}| \le \epsilon_a + \epsilon_r|\beta_{ave}|$
//!    (1e-6 rad and 1e-6 by default), else $\beta_{ave} \leftarrow \beta_{ave} +
//!    \omega(\beta_{new} - \beta_{ave})$ with $\omega = 1$, or $\omega_r = 0.5$ once the
//!    iteration oscillates slowly ([`OSCILLATION_RATIO`]).
//!
//! At a fixed point every Ω above equals the cycle's own Ω, so the converged cycle satisfies
//! Eqs. 23–26 exactly. No number that did not converge is returned as a result:
//! [`OuterOutcome::NotConverged`] carries only the iteration count and the last residual
//! (the iterates are in the history, labelled as such).
//!
//! Radians inside, body axes, $\bar p = pb/2V$; the reference span and area are the
//! aerodynamic model's own.

use crate::error::SolverError;
use crate::outcome::{LimitCycle, NoLimitCycleReason, Outcome};
use crate::predict::{Dof, Method, PredictOptions, predict};
use serde::{Deserialize, Serialize};
use wingrock_dynamics::{
    BarredDerivatives, Case, Derivatives, DimensionalDerivatives, FlightCondition, Kinematics, MassProperties,
    ReferenceGeometry,
};
use wingrock_model::average_conditions::{
    AverageDerivatives, DEFAULT_LIMIT_STEP, PAPER_START_BETA, Reading, RecipeOptions, SideslipSample,
    average_derivatives_from,
};
use wingrock_model::{AerodynamicModel, ModelError};

/// Ratio $\Delta_k/\Delta_{k-1}$ of successive corrections below which the iteration is
/// declared oscillating and under-relaxed from then on.
///
/// Near a fixed point the update is $\Delta_k \approx m\,\Delta_{k-1}$ with $m$ the slope of
/// the map. Relaxing by $\omega$ changes the slope to $1 - \omega(1 - m)$; for $\omega = 1/2$
/// that is $(1 + m)/2$, smaller in magnitude than $|m|$ exactly when $m < -1/3$. A faster
/// alternating contraction (e.g. $m \approx -0.14$ for R1 on the docs/theory.md §4.1 wing) is left alone.
pub const OSCILLATION_RATIO: f64 = -1.0 / 3.0;

/// Lateral trim coefficients at most this fraction of the largest coefficient magnitude at the
/// trim and average-sideslip states are rounding noise of a symmetric model and are set to 0
/// (the 3-DOF solvers require an exactly symmetric trim; the raw values stay in the history).
/// A symmetric vortex-lattice solution has lateral loads of order 1e-16 relative to $C_L$.
pub const TRIM_ROUNDING: f64 = 1e-12;

/// How the new average sideslip follows from the amplitude (Eq. 26, docs/theory.md §1.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BetaUpdate {
    /// $\beta_{ave} = (A/2)\sin\alpha_s$, as printed (the paper's figures).
    #[default]
    SinAlpha,
    /// $\beta_{ave} = (A/2)\,G$ with the cycle's sideslip ratio G (= sin α_s in 1-DOF).
    ModeRatio,
}

/// Options of [`outer_iteration`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OuterIterationOptions {
    /// Model (Eq. 5 or Eqs. 12–14).
    pub dof: Dof,
    /// 3-DOF method (ignored for 1-DOF).
    pub method: Method,
    /// Kinematics passed to [`predict()`](crate::predict()).
    pub kinematics: Kinematics,
    /// R1 "paper" or R3 "consistent" derivatives.
    pub reading: Reading,
    /// Eq. 26 as printed or with G (docs/theory.md §1.4).
    pub beta_update: BetaUpdate,
    /// Starting $\beta_{ave}$, rad (> 0).
    pub beta_start: f64,
    /// Absolute tolerance on $|\Delta\beta_{ave}|$, rad.
    pub abs_tolerance: f64,
    /// Relative tolerance on $|\Delta\beta_{ave}|/|\beta_{ave}|$.
    pub rel_tolerance: f64,
    /// Iteration cap (≥ 1).
    pub max_iterations: usize,
    /// Under-relaxation factor $\omega_r$ in (0, 1] applied once oscillating.
    pub relaxation: f64,
    /// Step of the recipe's zero-rate limits ([`RecipeOptions::limit_step`]).
    pub limit_step: f64,
}

impl Default for OuterIterationOptions {
    /// docs/theory.md §3: 1-DOF, R1, sin α_s, β_ave = 10°, 1e-6 rad + 1e-6 relative, 50 iterations,
    /// $\omega_r = 0.5$.
    fn default() -> Self {
        Self {
            dof: Dof::One,
            method: Method::Paper,
            kinematics: Kinematics::Paper,
            reading: Reading::Paper,
            beta_update: BetaUpdate::SinAlpha,
            beta_start: PAPER_START_BETA,
            abs_tolerance: 1e-6,
            rel_tolerance: 1e-6,
            max_iterations: 50,
            relaxation: 0.5,
            limit_step: DEFAULT_LIMIT_STEP,
        }
    }
}

/// One iteration of the outer loop. Amplitudes here are *iterates*, not results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OuterStep {
    /// Iteration number, from 1.
    pub iteration: usize,
    /// $\beta_{ave}$ at which the derivatives were taken, rad.
    pub beta_ave: f64,
    /// The sideslip ratio $G_k$ relating it to $\varphi_{ave} = \beta_{ave}/G_k$.
    pub sideslip_ratio: f64,
    /// $\varphi_{ave}$, rad ($A_k = 2\varphi_{ave}$).
    pub phi_ave: f64,
    /// Ω used for $\bar p_{ave}$, rad/s (NaN-free: the step stops before if Ω² ≤ 0).
    pub omega_ave: f64,
    /// $\bar p_{ave} = \Omega A_k b/(4V)$; 0 if the step stopped at Ω² ≤ 0.
    pub pbar_ave: f64,
    /// The secant $C_{l_\beta}$ at $\beta_{ave}$, per rad: evaluated at every step, so that a
    /// step that stops at Ω² ≤ 0 still says which derivative, at which sideslip, failed.
    pub cl_beta: f64,
    /// The derivatives at the average conditions; `None` if the step stopped at Ω² ≤ 0.
    pub derivatives: Option<AverageDerivatives>,
    /// The new cycle's amplitude $A_{k+1}$, rad, if there was one.
    pub amplitude: Option<f64>,
    /// The new cycle's frequency, rad/s.
    pub omega: Option<f64>,
    /// Number of limit cycles found (the one nearest $A_k$ is followed).
    pub cycles_found: usize,
    /// $\beta_{new} = (A_{k+1}/2)G$, rad.
    pub beta_next: Option<f64>,
    /// $|\beta_{new} - \beta_{ave}|$, rad.
    pub residual: Option<f64>,
    /// The relaxation factor applied to reach the next $\beta_{ave}$ (1 = none).
    pub relaxation: f64,
}

/// How the outer iteration ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum OuterOutcome {
    /// A self-consistent limit cycle.
    Converged {
        /// The cycle of the last iteration.
        cycle: LimitCycle,
        /// The case it was computed from (the derivatives at the converged average conditions;
        /// boxed to keep the outcome small).
        case: Box<Case>,
        /// Converged $\beta_{ave}$, rad.
        beta_ave: f64,
        /// Converged $\bar p_{ave}$.
        pbar_ave: f64,
        /// Iterations taken.
        iterations: usize,
        /// Final $|\Delta\beta_{ave}|$, rad.
        residual: f64,
    },
    /// No limit cycle at some iteration (A ≤ 0, Ω² ≤ 0, no admissible root): no steady wing
    /// rock, the paper's failure modes beyond α ≈ 38°.
    NoLimitCycle {
        /// The failed condition.
        reason: NoLimitCycleReason,
        /// The iteration at which it happened (from 1).
        iteration: usize,
    },
    /// The cap was reached.
    NotConverged {
        /// Iterations taken.
        iterations: usize,
        /// Last $|\Delta\beta_{ave}|$, rad.
        residual: f64,
    },
}

/// The result of [`outer_iteration`]: the outcome and every step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OuterIteration {
    /// How it ended.
    pub outcome: OuterOutcome,
    /// One entry per iteration.
    pub history: Vec<OuterStep>,
}

impl OuterIteration {
    /// The converged cycle, if any.
    pub fn cycle(&self) -> Option<&LimitCycle> {
        match &self.outcome {
            OuterOutcome::Converged { cycle, .. } => Some(cycle),
            _ => None,
        }
    }

    /// Iterations performed.
    pub fn iterations(&self) -> usize {
        self.history.len()
    }

    /// Why there is no limit cycle, in words: the failed condition, then which derivative at
    /// which condition made it fail (the outer iteration, its β_ave and amplitude, the secant
    /// C_lβ there, and the damping derivatives when the cycle lies beyond 90°). `linear_cl_beta`
    /// is C_lβ at β = 0 (per rad), when known: a stiffness restoring there but not at β_ave is
    /// said to be lost in between. `None` unless the outcome is [`OuterOutcome::NoLimitCycle`].
    pub fn no_cycle_explanation(&self, linear_cl_beta: Option<f64>) -> Option<String> {
        match (&self.outcome, self.history.last()) {
            (OuterOutcome::NoLimitCycle { reason, iteration }, Some(step)) => {
                Some(no_cycle_words(reason, *iteration, step, linear_cl_beta))
            }
            _ => None,
        }
    }
}

/// A no-cycle reason in words: the failed condition, then which derivative at which condition
/// made it fail (the outer iteration, its β_ave and amplitude, the secant C_lβ there and, for a
/// stiffness that is restoring at β = 0 but not at β_ave, the linear value beside it).
fn no_cycle_words(
    reason: &NoLimitCycleReason,
    iteration: usize,
    step: &OuterStep,
    linear_cl_beta: Option<f64>,
) -> String {
    use NoLimitCycleReason as R;
    let at = format!(
        "at outer iteration {iteration} (beta_ave = {:.3} deg, amplitude A = {:.3} deg)",
        step.beta_ave.to_degrees(),
        (2.0 * step.phi_ave).to_degrees()
    );
    match reason {
        R::OmegaSquaredNotPositive { .. } if step.cl_beta >= 0.0 => {
            let linear = match linear_cl_beta {
                Some(l) if l < 0.0 => format!(
                    "; the linear Cl_beta at beta = 0 ({l:.5} per rad) is restoring, so the stiffness is lost between beta = 0 and beta_ave"
                ),
                _ => String::new(),
            };
            format!(
                "no restoring rolling moment {at}: the secant Cl_beta at beta_ave is {:+.5} per rad (>= 0), so Omega^2 <= 0{linear}",
                step.cl_beta
            )
        }
        R::AmplitudeNotPositive { .. } => match step.derivatives.as_ref() {
            Some(d) => format!(
                "{reason} {at}: Cl_p0 = {:+.5}, Cl_pbeta = {:+.5}, Cl_pp = {:+.5} per rad (Eq. 9 needs Cl_p0 > 0 against nonlinear damping of the other sign)",
                d.cl_p0, d.cl_pbeta, d.cl_pp
            ),
            None => format!("{reason} {at}"),
        },
        R::NoAdmissibleRoot { detail, .. } if detail.contains("exceeds") && step.derivatives.is_some() => {
            let d = step
                .derivatives
                .as_ref()
                .map_or([0.0; 3], |d| [d.cl_p0, d.cl_pbeta, d.cl_pp]);
            // C_lp0 > 0 destabilises (the paper's sign): with it the far root is a weakly limited
            // cycle; without it the trim is damped and the far root is an unstable threshold.
            let meaning = if d[0] > 0.0 {
                "the trim is undamped (Cl_p0 > 0) and the nonlinear damping (Cl_pbeta, Cl_pp) is too weak to limit the motion within 90 deg"
            } else {
                "the trim is damped (Cl_p0 <= 0), so small motions decay; the cycle found, an unstable threshold, lies beyond 90 deg"
            };
            format!(
                "{reason} {at}, from Cl_beta = {:+.5}, Cl_p0 = {:+.5}, Cl_pbeta = {:+.5}, Cl_pp = {:+.5} per rad: {meaning}",
                step.cl_beta, d[0], d[1], d[2]
            )
        }
        _ => format!("{reason} {at}"),
    }
}

/// Run the outer iteration (docs/theory.md §3) for the model at `flight.alpha_s`.
///
/// `mass` must be valid for `options.dof` (1-DOF: I_xx only). Errors are for questions that
/// cannot be answered (invalid input, an aerodynamic model that fails or is asked outside its
/// tables); a missing or unconverged limit cycle is an [`OuterOutcome`].
pub fn outer_iteration<M: AerodynamicModel + ?Sized>(
    model: &M,
    flight: &FlightCondition,
    mass: &MassProperties,
    options: &OuterIterationOptions,
) -> Result<OuterIteration, SolverError> {
    validate(flight, mass, options)?;
    let reference = ReferenceGeometry {
        area: model.reference_area(),
        span: model.reference_span(),
    };
    reference.validate()?;
    let alpha = flight.alpha_s;
    let s = alpha.sin();
    let recipe = RecipeOptions {
        reading: options.reading,
        limit_step: options.limit_step,
        yaw_rate: options.dof == Dof::Three,
    };
    let predict_options = PredictOptions {
        dof: options.dof,
        method: options.method,
        kinematics: options.kinematics,
    };
    let case_with = |derivatives: Derivatives| Case {
        flight: *flight,
        mass: *mass,
        reference,
        derivatives,
    };

    let mut history: Vec<OuterStep> = Vec::new();
    let mut beta = options.beta_start;
    let mut g = s;
    let mut previous_omega: Option<f64> = None;
    let mut previous_delta: Option<f64> = None;
    let mut relaxation = 1.0;
    for k in 1..=options.max_iterations {
        let phi_ave = beta / g;
        let amplitude_k = 2.0 * phi_ave;
        let sample = SideslipSample::evaluate(model, alpha, beta)?;
        let mut step = OuterStep {
            iteration: k,
            beta_ave: beta,
            sideslip_ratio: g,
            phi_ave,
            omega_ave: 0.0,
            pbar_ave: 0.0,
            cl_beta: sample.cl_beta(),
            derivatives: None,
            amplitude: None,
            omega: None,
            cycles_found: 0,
            beta_next: None,
            residual: None,
            relaxation,
        };

        let omega_squared = match (options.dof, previous_omega) {
            (Dof::Three, Some(w)) => w * w,
            (Dof::One, _) => omega_squared_eq7(&case_with(static_derivatives(&sample))),
            (Dof::Three, None) => omega_squared_eq20(&case_with(static_derivatives(&sample)), s),
        };
        if !crate::exceeds(omega_squared, 0.0) {
            history.push(step);
            return Ok(OuterIteration {
                outcome: OuterOutcome::NoLimitCycle {
                    reason: NoLimitCycleReason::OmegaSquaredNotPositive { omega_squared },
                    iteration: k,
                },
                history,
            });
        }
        let omega_ave = omega_squared.sqrt();
        let pbar_ave = omega_ave * amplitude_k * reference.span / (4.0 * flight.speed);
        let derivatives = average_derivatives_from(model, &sample, pbar_ave, &recipe)?;
        step.omega_ave = omega_ave;
        step.pbar_ave = pbar_ave;
        step.derivatives = Some(derivatives);

        let case = case_with(to_case_derivatives(&derivatives));
        let prediction = predict(&case, &predict_options)?;
        let cycle = match &prediction.outcome {
            Outcome::LimitCycles(cycles) => {
                step.cycles_found = cycles.len();
                // Follow the branch nearest the current amplitude (continuation in β_ave).
                cycles
                    .iter()
                    .min_by(|a, b| {
                        (a.amplitude - amplitude_k)
                            .abs()
                            .total_cmp(&(b.amplitude - amplitude_k).abs())
                    })
                    .cloned()
            }
            Outcome::NoLimitCycle { .. } => None,
        };
        let Some(cycle) = cycle else {
            let reason = match prediction.outcome {
                Outcome::NoLimitCycle { reason } => reason,
                // A non-empty LimitCycles always yields a cycle above.
                Outcome::LimitCycles(_) => NoLimitCycleReason::NoAdmissibleRoot {
                    roots_found: 0,
                    detail: "empty list of limit cycles".to_string(),
                },
            };
            history.push(step);
            return Ok(OuterIteration {
                outcome: OuterOutcome::NoLimitCycle { reason, iteration: k },
                history,
            });
        };
        step.amplitude = Some(cycle.amplitude);
        step.omega = Some(cycle.omega);
        // `predict` already applies the one admissibility rule; kept here so that the next
        // average sideslip (A/2) G can never leave the aerodynamic model's domain.
        if let Err(why) = crate::outcome::admissible(&cycle) {
            history.push(step);
            return Ok(OuterIteration {
                outcome: OuterOutcome::NoLimitCycle {
                    reason: NoLimitCycleReason::NoAdmissibleRoot {
                        roots_found: 1,
                        detail: format!("the iterate's cycle is inadmissible: {why}"),
                    },
                    iteration: k,
                },
                history,
            });
        }

        let g_next = match options.beta_update {
            BetaUpdate::SinAlpha => s,
            BetaUpdate::ModeRatio => cycle.g,
        };
        let beta_next = 0.5 * cycle.amplitude * g_next;
        if !crate::exceeds(beta_next, 0.0) {
            // A > 0 and G > 0 are guaranteed by the solvers; this guards a NaN.
            history.push(step);
            return Ok(OuterIteration {
                outcome: OuterOutcome::NoLimitCycle {
                    reason: NoLimitCycleReason::AmplitudeNotPositive {
                        amplitude: cycle.amplitude,
                    },
                    iteration: k,
                },
                history,
            });
        }
        let delta = beta_next - beta;
        let residual = delta.abs();
        step.beta_next = Some(beta_next);
        step.residual = Some(residual);
        if residual <= options.abs_tolerance + options.rel_tolerance * beta.abs() {
            history.push(step);
            return Ok(OuterIteration {
                outcome: OuterOutcome::Converged {
                    cycle,
                    case: Box::new(case),
                    beta_ave: beta,
                    pbar_ave,
                    iterations: k,
                    residual,
                },
                history,
            });
        }
        if let Some(previous) = previous_delta
            && delta / previous < OSCILLATION_RATIO
        {
            relaxation = options.relaxation;
        }
        step.relaxation = relaxation;
        history.push(step);
        beta += relaxation * delta;
        g = g_next;
        previous_omega = Some(cycle.omega);
        previous_delta = Some(delta);
    }
    let residual = history.last().and_then(|s| s.residual).unwrap_or(f64::INFINITY);
    Ok(OuterIteration {
        outcome: OuterOutcome::NotConverged {
            iterations: options.max_iterations,
            residual,
        },
        history,
    })
}

/// The case derivatives of an average-condition set, with a rounding-level lateral trim
/// asymmetry removed ([`TRIM_ROUNDING`]).
pub fn to_case_derivatives(d: &AverageDerivatives) -> Derivatives {
    let scale = [
        d.trim.lift,
        d.trim.drag,
        d.trim.pitching_moment,
        d.cl_beta * d.beta_ave,
        d.cn_beta * d.beta_ave,
        d.cy_beta * d.beta_ave,
    ]
    .iter()
    .fold(0.0_f64, |m, v| m.max(v.abs()));
    let trim = |x: f64| if x.abs() <= TRIM_ROUNDING * scale { 0.0 } else { x };
    let (cl_r, cn_r, cy_r) = d.yaw_rate.map_or((0.0, 0.0, 0.0), |r| (r.cl_r, r.cn_r, r.cy_r));
    Derivatives {
        cl0: trim(d.cl0),
        cl_beta: d.cl_beta,
        cl_p0: d.cl_p0,
        cl_pbeta: d.cl_pbeta,
        cl_pp: d.cl_pp,
        cl_r,
        cn0: trim(d.cn0),
        cn_beta: d.cn_beta,
        cn_p0: d.cn_p0,
        cn_pbeta: d.cn_pbeta,
        cn_pp: d.cn_pp,
        cn_r,
        cy0: trim(d.cy0),
        cy_beta: d.cy_beta,
        cy_p: d.cy_p,
        cy_r,
    }
}

/// The static (sideslip) derivatives of a sample, everything else zero: enough for Ω.
fn static_derivatives(sample: &SideslipSample) -> Derivatives {
    Derivatives {
        cl_beta: sample.cl_beta(),
        cn_beta: sample.cn_beta(),
        cy_beta: sample.cy_beta(),
        ..Default::default()
    }
}

/// Eq. 7: $\Omega^2 = -\sin\alpha_s L_\beta = -(\bar qSb/I_{xx})\sin\alpha_s C_{l_\beta}$, rad²/s².
fn omega_squared_eq7(case: &Case) -> f64 {
    -case.flight.alpha_s.sin() * DimensionalDerivatives::from_case(case).l.beta
}

/// Eq. 20: $\Omega^2 = -G\bar L_\beta$, rad²/s².
fn omega_squared_eq20(case: &Case, g: f64) -> f64 {
    -g * BarredDerivatives::from_case(case).l.beta
}

fn validate(flight: &FlightCondition, mass: &MassProperties, o: &OuterIterationOptions) -> Result<(), SolverError> {
    flight.validate()?;
    match o.dof {
        Dof::One => mass.validate_1dof()?,
        Dof::Three => mass.validate_3dof()?,
    }
    let invalid = |field, value, expected| Err(SolverError::InvalidInput { field, value, expected });
    if !(o.beta_start.is_finite() && o.beta_start > 0.0) {
        return invalid("outer.beta_start", o.beta_start, "a finite sideslip > 0 rad");
    }
    for (field, value) in [
        ("outer.abs_tolerance", o.abs_tolerance),
        ("outer.rel_tolerance", o.rel_tolerance),
    ] {
        if !(value.is_finite() && value >= 0.0) {
            return invalid(field, value, "a finite tolerance >= 0");
        }
    }
    if o.abs_tolerance == 0.0 && o.rel_tolerance == 0.0 {
        return invalid("outer.abs_tolerance", 0.0, "abs_tolerance or rel_tolerance > 0");
    }
    if o.max_iterations == 0 {
        return invalid("outer.max_iterations", 0.0, "at least 1 iteration");
    }
    if !(o.relaxation > 0.0 && o.relaxation <= 1.0) {
        return invalid("outer.relaxation", o.relaxation, "a relaxation factor in (0, 1]");
    }
    if !(o.limit_step.is_finite() && o.limit_step > 0.0) {
        return Err(ModelError::InvalidInput {
            field: "outer.limit_step",
            value: o.limit_step,
            expected: "a finite step > 0",
        }
        .into());
    }
    Ok(())
}
