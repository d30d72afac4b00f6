//! The paper's finite-difference recipe for the nonlinear derivatives at the *average dynamic
//! conditions* (Hsu & Lan 1985, Eqs. 23–26; docs/theory.md §3), in both readings.
//!
//! The limit cycle $\varphi = A\cos\Omega t$ is represented by the half-amplitude ellipse of
//! Eq. 23, $\varphi^2 + \dot\varphi^2/\Omega^2 = A^2/4$. Its two "average" points are
//! $(\beta_{ave}, 0)$ and $(0, \bar p_{ave})$ with (Eqs. 24–26)
//!
//! $$\beta_{ave} = \frac A2\sin\alpha_s,\qquad \bar p_{ave} = \frac{\Omega A b}{4V},\qquad
//!   \bar p_{max} = 2\bar p_{ave}.$$
//!
//! The damping derivatives are slopes of the **secant** total damping (docs/theory.md §1.1)
//!
//! $$C_{l_{pt}}(\beta, \bar p) = \frac{C_l(\beta, \bar p) - C_l(\beta, 0)}{\bar p},$$
//!
//! differenced between oracle states ([`average_derivatives`]):
//!
//! | | R1 "paper" ([`Reading::Paper`]) | R3 "consistent" ([`Reading::Consistent`]) |
//! |---|---|---|
//! | $C_{l_{p0}}$ | $D_2 = C_{l_{pt}}(0, \bar p_{ave})$ (docs/theory.md §3) | $D_0 = C_{l_{pt}}(0, 0)$ |
//! | $C_{l_{p\beta}}$ | $(D_1 - C_{l_{p0}})/\beta_{ave}$ | the same |
//! | $C_{l_{pp}}$ | $(D_3 - D_1)/\bar p_{max}$ | the same |
//!
//! with $D_1 = C_{l_{pt}}(\beta_{ave}, 0)$ and $D_3 = C_{l_{pt}}(\beta_{ave}, \bar p_{max})$.
//! For the Eq. 3 model $C_{l_{pt}} = c_0 + c_1|\beta| + c_2|\bar p|$, R3 returns $c_0, c_1, c_2$
//! exactly and R1 returns $C_{l_{p0}} = c_0 + c_2\bar p_{ave}$,
//! $C_{l_{p\beta}} = c_1 - c_2\bar p_{ave}/\beta_{ave}$, $C_{l_{pp}} = c_2$ (docs/theory.md §3).
//!
//! A secant at zero rate, $C_{l_{pt}}(\beta, 0)$, is the limit $\bar p \to 0^+$; it is taken with
//! the one-sided three-point formula of [`zero_rate_slope`], which is exact for the
//! $|\bar p|\bar p$ term of Eq. 3 (so R3 is exact for Eq. 3 to rounding).
//!
//! Everything at a fixed angle of attack α (rad), body axes, $\bar p = pb/2V$,
//! $\bar r = rb/2V$, per radian; a positive damping coefficient is destabilising (the paper's
//! sign convention).

use crate::error::ModelError;
use crate::oracle::{AeroState, AerodynamicModel, Coefficients};
use serde::{Deserialize, Serialize};

/// The paper's start value of the outer iteration, $\beta_{ave} = 10°$ (docs/theory.md §3, step 0), rad.
pub const PAPER_START_BETA: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// Default step $h$ of the zero-rate and zero-sideslip limits ([`zero_rate_slope`]).
///
/// The three-point formula has a truncation error $h^2 f'''/3$ and a rounding error of about
/// $4\varepsilon|C|/h$; $h = 10^{-4}$ (rad, or unit $\bar p$) keeps both below $10^{-8}$ for
/// coefficients of order one with $f''' = O(1)$, and is far below the $\bar p$ of any wing
/// rock cycle (0.005–0.05), so the limit is local.
pub const DEFAULT_LIMIT_STEP: f64 = 1e-4;

/// Which reading of the paper's recipe (docs/theory.md §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Reading {
    /// R1: $C_{l_{p0}} = C_{l_{pt}}(0, \bar p_{ave})$, the zero-sideslip damping at the average
    /// rate (docs/theory.md §3). Reproduces the paper's figures; its fixed point is about 2% below Eq. 9
    /// for the docs/theory.md §4.1 wing.
    #[default]
    Paper,
    /// R3: $C_{l_{p0}} = C_{l_{pt}}(0, 0)$, the damping at zero amplitude. Exact for the Eq. 3
    /// model, so the outer iteration reproduces Eq. 9.
    Consistent,
}

/// Options of the recipe.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecipeOptions {
    /// R1 or R3.
    pub reading: Reading,
    /// Step $h$ of the zero-rate limits ([`zero_rate_slope`]), rad and unit $\bar p$, $\bar r$.
    pub limit_step: f64,
    /// Also compute $C_{l_r}$, $C_{n_r}$, $C_{Y_r}$ (two more oracle calls; the 3-DOF model
    /// needs them, the 1-DOF model does not).
    pub yaw_rate: bool,
}

impl Default for RecipeOptions {
    fn default() -> Self {
        Self {
            reading: Reading::Paper,
            limit_step: DEFAULT_LIMIT_STEP,
            yaw_rate: true,
        }
    }
}

/// The yaw-rate derivatives, linear in $\bar r$ as in Eq. 2, per unit $\bar r$ (body axes).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct YawRateDerivatives {
    /// $C_{l_r}$.
    pub cl_r: f64,
    /// $C_{n_r}$.
    pub cn_r: f64,
    /// $C_{Y_r}$.
    pub cy_r: f64,
}

/// The derivative set of Eqs. 2–3 (and their $C_n$, $C_Y$ analogues) at one average dynamic
/// condition, per radian and per unit rate.
///
/// How each is taken (α fixed; $h$ = [`RecipeOptions::limit_step`]; $S_0(\cdot)$ =
/// [`zero_rate_slope`]):
/// * $C_{x_0} = C_x(0,0,0)$ for $x \in \{l, n, Y\}$;
/// * $C_{x_\beta} = [C_x(\beta_{ave},0) - C_{x_0}]/\beta_{ave}$, the secant (docs/theory.md §3);
/// * $C_{l_{p0}}, C_{l_{p\beta}}, C_{l_{pp}}$ and the $C_n$ set by the table of the module docs;
/// * $C_{Y_p}$ (linear in the paper's model) as $C_{l_{p0}}$ is: the secant
///   $[C_Y(0,\bar p_{ave}) - C_{Y_0}]/\bar p_{ave}$ under R1, the zero-rate slope under R3;
/// * $C_{l_r}, C_{n_r}, C_{Y_r}$: the zero-rate slopes in $\bar r$ at $\beta = \bar p = 0$
///   (Eq. 2 is linear in $\bar r$; the average yaw rate is not known before the 3-DOF solution).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AverageDerivatives {
    /// The reading used.
    pub reading: Reading,
    /// Angle of attack α, rad.
    pub alpha: f64,
    /// Average sideslip $\beta_{ave}$, rad.
    pub beta_ave: f64,
    /// Average roll rate $\bar p_{ave}$ (Eq. 25).
    pub pbar_ave: f64,
    /// Peak roll rate of the harmonic cycle, $\bar p_{max} = 2\bar p_{ave}$.
    pub pbar_max: f64,
    /// $C_{l_0}$.
    pub cl0: f64,
    /// $C_{l_\beta}$, per rad (secant).
    pub cl_beta: f64,
    /// $C_{l_{p0}}$, per unit $\bar p$.
    pub cl_p0: f64,
    /// $C_{l_{p\beta}} = \partial C_{l_{pt}}/\partial|\beta|$, per rad per unit $\bar p$.
    pub cl_pbeta: f64,
    /// $C_{l_{pp}} = \partial C_{l_{pt}}/\partial|\bar p|$.
    pub cl_pp: f64,
    /// $C_{n_0}$.
    pub cn0: f64,
    /// $C_{n_\beta}$, per rad (secant).
    pub cn_beta: f64,
    /// $C_{n_{p0}}$.
    pub cn_p0: f64,
    /// $C_{n_{p\beta}}$.
    pub cn_pbeta: f64,
    /// $C_{n_{pp}}$.
    pub cn_pp: f64,
    /// $C_{Y_0}$.
    pub cy0: f64,
    /// $C_{Y_\beta}$, per rad (secant).
    pub cy_beta: f64,
    /// $C_{Y_p}$.
    pub cy_p: f64,
    /// $C_{l_r}$, $C_{n_r}$, $C_{Y_r}$ if [`RecipeOptions::yaw_rate`].
    pub yaw_rate: Option<YawRateDerivatives>,
    /// The coefficients at the trim state $(\alpha, 0, 0, 0)$ (for the longitudinal scale).
    pub trim: CoefficientsAtTrim,
    /// Number of oracle evaluations used (R1: 6, R3: 7; +2 with the yaw rate).
    pub oracle_calls: usize,
}

/// The longitudinal coefficients at the trim state $(\alpha, 0, 0, 0)$, body axes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CoefficientsAtTrim {
    /// $C_L$.
    pub lift: f64,
    /// $C_D$.
    pub drag: f64,
    /// $C_m$.
    pub pitching_moment: f64,
}

/// The limit $\bar p \to 0^+$ of a secant slope, by the one-sided three-point formula
///
/// $$S_0 = \frac{4f(h) - f(2h) - 3f(0)}{2h} = f'(0^+) - \frac{h^2}{3}f'''(0^+) + O(h^3),$$
///
/// i.e. Richardson extrapolation of the secants $[f(h) - f(0)]/h$ and $[f(2h) - f(0)]/(2h)$.
/// It is exact for $f = a + b x + c|x|x$ on $x \ge 0$, the form of Eq. 2–3 in $\bar p$, which a
/// central difference is not (the $|x|x$ term is odd and leaves an error $c\,h$).
pub fn zero_rate_slope(f0: f64, f_h: f64, f_2h: f64, h: f64) -> f64 {
    (4.0 * (f_h - f0) - (f_2h - f0)) / (2.0 * h)
}

/// The two sideslip states every reading starts from: the trim $(\alpha, 0, 0, 0)$ and the
/// average sideslip $(\alpha, \beta_{ave}, 0, 0)$.
///
/// The outer iteration needs $C_{l_\beta}$ (for Ω, Eq. 7) *before* it knows $\bar p_{ave}$
/// (Eq. 25), so the recipe is split in two: this, then [`average_derivatives_from`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SideslipSample {
    /// Angle of attack α, rad.
    pub alpha: f64,
    /// Average sideslip $\beta_{ave}$, rad.
    pub beta_ave: f64,
    /// Coefficients at $(\alpha, 0, 0, 0)$.
    pub at_trim: Coefficients,
    /// Coefficients at $(\alpha, \beta_{ave}, 0, 0)$.
    pub at_beta: Coefficients,
}

impl SideslipSample {
    /// Evaluate the two states (2 oracle calls). `beta_ave` must be finite and > 0, `alpha`
    /// finite.
    pub fn evaluate<M: AerodynamicModel + ?Sized>(model: &M, alpha: f64, beta_ave: f64) -> Result<Self, ModelError> {
        check_finite("alpha", alpha)?;
        check_positive("beta_ave", beta_ave)?;
        let at_trim = evaluate(model, state(alpha, 0.0, 0.0, 0.0))?;
        let at_beta = evaluate(model, state(alpha, beta_ave, 0.0, 0.0))?;
        Ok(Self {
            alpha,
            beta_ave,
            at_trim,
            at_beta,
        })
    }

    /// Secant $C_{l_\beta} = [C_l(\beta_{ave}, 0) - C_{l_0}]/\beta_{ave}$, per rad (docs/theory.md §3).
    pub fn cl_beta(&self) -> f64 {
        (self.at_beta.rolling_moment - self.at_trim.rolling_moment) / self.beta_ave
    }

    /// Secant $C_{n_\beta}$, per rad.
    pub fn cn_beta(&self) -> f64 {
        (self.at_beta.yawing_moment - self.at_trim.yawing_moment) / self.beta_ave
    }

    /// Secant $C_{Y_\beta}$, per rad.
    pub fn cy_beta(&self) -> f64 {
        (self.at_beta.side_force - self.at_trim.side_force) / self.beta_ave
    }
}

/// The derivatives at the average dynamic condition $(\alpha, \beta_{ave}, \bar p_{ave})$
/// (docs/theory.md §3, steps 2–5 and 9), in the reading of `options`.
///
/// `beta_ave` (rad) and `pbar_ave` must be finite and > 0; $\bar p_{max} = 2\bar p_{ave}$.
/// Fails if the model fails or returns a non-finite coefficient.
pub fn average_derivatives<M: AerodynamicModel + ?Sized>(
    model: &M,
    alpha: f64,
    beta_ave: f64,
    pbar_ave: f64,
    options: &RecipeOptions,
) -> Result<AverageDerivatives, ModelError> {
    let sample = SideslipSample::evaluate(model, alpha, beta_ave)?;
    average_derivatives_from(model, &sample, pbar_ave, options)
}

/// [`average_derivatives`] from an already evaluated [`SideslipSample`] (its two calls are
/// counted in [`AverageDerivatives::oracle_calls`]).
pub fn average_derivatives_from<M: AerodynamicModel + ?Sized>(
    model: &M,
    sample: &SideslipSample,
    pbar_ave: f64,
    options: &RecipeOptions,
) -> Result<AverageDerivatives, ModelError> {
    check_positive("pbar_ave", pbar_ave)?;
    check_positive("limit_step", options.limit_step)?;
    let (alpha, beta) = (sample.alpha, sample.beta_ave);
    let h = options.limit_step;
    let pbar_max = 2.0 * pbar_ave;
    let c00 = sample.at_trim;
    let cb0 = sample.at_beta;
    let mut calls = 2;
    let mut eval = |b: f64, p: f64, r: f64| {
        calls += 1;
        evaluate(model, state(alpha, b, p, r))
    };

    // D1 = C_pt(β_ave, 0): the zero-rate limit at the average sideslip.
    let cb_h = eval(beta, h, 0.0)?;
    let cb_2h = eval(beta, 2.0 * h, 0.0)?;
    // D3 = C_pt(β_ave, p̄_max).
    let cb_max = eval(beta, pbar_max, 0.0)?;
    let d1 = Lateral::zero_rate(&cb0, &cb_h, &cb_2h, h);
    let d3 = Lateral::secant(&cb0, &cb_max, pbar_max);

    // C_p0: R1 takes D2 = C_pt(0, p̄_ave), R3 takes D0 = C_pt(0, 0).
    let d_zero_beta = match options.reading {
        Reading::Paper => {
            let c0_ave = eval(0.0, pbar_ave, 0.0)?;
            Lateral::secant(&c00, &c0_ave, pbar_ave)
        }
        Reading::Consistent => {
            let c0_h = eval(0.0, h, 0.0)?;
            let c0_2h = eval(0.0, 2.0 * h, 0.0)?;
            Lateral::zero_rate(&c00, &c0_h, &c0_2h, h)
        }
    };

    let yaw_rate = if options.yaw_rate {
        let cr_h = eval(0.0, 0.0, h)?;
        let cr_2h = eval(0.0, 0.0, 2.0 * h)?;
        let r = Lateral::zero_rate(&c00, &cr_h, &cr_2h, h);
        Some(YawRateDerivatives {
            cl_r: r.l,
            cn_r: r.n,
            cy_r: r.y,
        })
    } else {
        None
    };

    Ok(AverageDerivatives {
        reading: options.reading,
        alpha,
        beta_ave: beta,
        pbar_ave,
        pbar_max,
        cl0: c00.rolling_moment,
        cl_beta: sample.cl_beta(),
        cl_p0: d_zero_beta.l,
        cl_pbeta: (d1.l - d_zero_beta.l) / beta,
        cl_pp: (d3.l - d1.l) / pbar_max,
        cn0: c00.yawing_moment,
        cn_beta: sample.cn_beta(),
        cn_p0: d_zero_beta.n,
        cn_pbeta: (d1.n - d_zero_beta.n) / beta,
        cn_pp: (d3.n - d1.n) / pbar_max,
        cy0: c00.side_force,
        cy_beta: sample.cy_beta(),
        cy_p: d_zero_beta.y,
        yaw_rate,
        trim: CoefficientsAtTrim {
            lift: c00.lift,
            drag: c00.drag,
            pitching_moment: c00.pitching_moment,
        },
        oracle_calls: calls,
    })
}

/// The linear (zero-amplitude) lateral derivatives at α: the slopes at $\beta = \bar p = \bar r
/// = 0$, each by [`zero_rate_slope`] with step $h$.
///
/// These decide the linear stability of the trim, hence the onset of wing rock (docs/theory.md §5.2):
/// $C_{l_p}$ here is R3's $C_{l_{p0}} = C_{l_{pt}}(0, 0)$.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LinearDerivatives {
    /// Angle of attack α, rad.
    pub alpha: f64,
    /// $C_{l_0}$.
    pub cl0: f64,
    /// $C_{l_\beta}$ at β = 0, per rad.
    pub cl_beta: f64,
    /// $C_{l_p}$ at $\bar p = 0$ (the paper's $C_{l_{p0}}$ at zero amplitude).
    pub cl_p: f64,
    /// $C_{n_0}$.
    pub cn0: f64,
    /// $C_{n_\beta}$ at β = 0, per rad.
    pub cn_beta: f64,
    /// $C_{n_p}$ at $\bar p = 0$.
    pub cn_p: f64,
    /// $C_{Y_0}$.
    pub cy0: f64,
    /// $C_{Y_\beta}$ at β = 0, per rad.
    pub cy_beta: f64,
    /// $C_{Y_p}$ at $\bar p = 0$.
    pub cy_p: f64,
    /// $C_{l_r}$, $C_{n_r}$, $C_{Y_r}$ at $\bar r = 0$, if asked for.
    pub yaw_rate: Option<YawRateDerivatives>,
    /// Oracle evaluations used (5, or 7 with the yaw rate).
    pub oracle_calls: usize,
}

/// [`LinearDerivatives`] at `alpha` (rad) with step `h` (> 0, e.g. [`DEFAULT_LIMIT_STEP`]).
pub fn linear_derivatives<M: AerodynamicModel + ?Sized>(
    model: &M,
    alpha: f64,
    h: f64,
    yaw_rate: bool,
) -> Result<LinearDerivatives, ModelError> {
    check_finite("alpha", alpha)?;
    check_positive("limit_step", h)?;
    let mut calls = 0;
    let mut eval = |b: f64, p: f64, r: f64| {
        calls += 1;
        evaluate(model, state(alpha, b, p, r))
    };
    let c00 = eval(0.0, 0.0, 0.0)?;
    let beta = Lateral::zero_rate(&c00, &eval(h, 0.0, 0.0)?, &eval(2.0 * h, 0.0, 0.0)?, h);
    let p = Lateral::zero_rate(&c00, &eval(0.0, h, 0.0)?, &eval(0.0, 2.0 * h, 0.0)?, h);
    let yaw_rate = if yaw_rate {
        let r = Lateral::zero_rate(&c00, &eval(0.0, 0.0, h)?, &eval(0.0, 0.0, 2.0 * h)?, h);
        Some(YawRateDerivatives {
            cl_r: r.l,
            cn_r: r.n,
            cy_r: r.y,
        })
    } else {
        None
    };
    Ok(LinearDerivatives {
        alpha,
        cl0: c00.rolling_moment,
        cl_beta: beta.l,
        cl_p: p.l,
        cn0: c00.yawing_moment,
        cn_beta: beta.n,
        cn_p: p.n,
        cy0: c00.side_force,
        cy_beta: beta.y,
        cy_p: p.y,
        yaw_rate,
        oracle_calls: calls,
    })
}

/// The three lateral coefficients $(C_l, C_n, C_Y)$ or a slope of each.
#[derive(Debug, Clone, Copy)]
struct Lateral {
    l: f64,
    n: f64,
    y: f64,
}

impl Lateral {
    fn of(c: &Coefficients) -> Self {
        Self {
            l: c.rolling_moment,
            n: c.yawing_moment,
            y: c.side_force,
        }
    }

    /// $[C(x) - C(0)]/x$.
    fn secant(at0: &Coefficients, at_x: &Coefficients, x: f64) -> Self {
        let (a, b) = (Self::of(at0), Self::of(at_x));
        Self {
            l: (b.l - a.l) / x,
            n: (b.n - a.n) / x,
            y: (b.y - a.y) / x,
        }
    }

    /// [`zero_rate_slope`] of each.
    fn zero_rate(at0: &Coefficients, at_h: &Coefficients, at_2h: &Coefficients, h: f64) -> Self {
        let (a, b, c) = (Self::of(at0), Self::of(at_h), Self::of(at_2h));
        Self {
            l: zero_rate_slope(a.l, b.l, c.l, h),
            n: zero_rate_slope(a.n, b.n, c.n, h),
            y: zero_rate_slope(a.y, b.y, c.y, h),
        }
    }
}

fn state(alpha: f64, beta: f64, pbar: f64, rbar: f64) -> AeroState {
    AeroState {
        alpha,
        beta,
        pbar,
        rbar,
    }
}

/// One oracle call, with every coefficient checked finite.
pub(crate) fn evaluate<M: AerodynamicModel + ?Sized>(model: &M, s: AeroState) -> Result<Coefficients, ModelError> {
    let c = model.coefficients(&s)?;
    for (coefficient, value) in [
        ("lift", c.lift),
        ("drag", c.drag),
        ("side_force", c.side_force),
        ("rolling_moment", c.rolling_moment),
        ("pitching_moment", c.pitching_moment),
        ("yawing_moment", c.yawing_moment),
    ] {
        if !value.is_finite() {
            return Err(ModelError::NonFiniteCoefficient {
                coefficient,
                value,
                alpha: s.alpha,
                beta: s.beta,
                pbar: s.pbar,
                rbar: s.rbar,
            });
        }
    }
    Ok(c)
}

fn check_finite(field: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ModelError::InvalidInput {
            field,
            value,
            expected: "a finite number",
        })
    }
}

fn check_positive(field: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ModelError::InvalidInput {
            field,
            value,
            expected: "a finite number > 0",
        })
    }
}

#[cfg(test)]
mod tests {
    //! The recipe against the synthetic Eq. 2–3 oracle (docs/theory.md §3): R3 exact, R1 the closed form.
    use super::*;

    /// $C_l = C_{l_0} + C_{l_\beta}\beta + (c_0 + c_1|\beta| + c_2|\bar p|)\bar p + C_{l_r}\bar r$
    /// and a $C_n$, $C_Y$ of the same form with other numbers.
    struct Synthetic;

    const CL: [f64; 6] = [0.003, -0.10, 0.05, -0.30, -1.0, 0.12]; // C_l0, C_lβ, c0, c1, c2, C_lr
    const CN: [f64; 6] = [-0.002, 0.08, -0.02, 0.05, 0.1, -0.4];
    const CY: [f64; 4] = [0.001, -0.6, 0.1, 0.3]; // C_Y0, C_Yβ, C_Yp, C_Yr

    fn moment(c: &[f64; 6], s: &AeroState) -> f64 {
        c[0] + c[1] * s.beta + (c[2] + c[3] * s.beta.abs() + c[4] * s.pbar.abs()) * s.pbar + c[5] * s.rbar
    }

    impl AerodynamicModel for Synthetic {
        fn coefficients(&self, s: &AeroState) -> Result<Coefficients, ModelError> {
            Ok(Coefficients {
                lift: 1.0,
                drag: 0.5,
                side_force: CY[0] + CY[1] * s.beta + CY[2] * s.pbar + CY[3] * s.rbar,
                rolling_moment: moment(&CL, s),
                pitching_moment: -0.1,
                yawing_moment: moment(&CN, s),
            })
        }
        fn reference_span(&self) -> f64 {
            0.3527
        }
        fn reference_area(&self) -> f64 {
            0.1763
        }
    }

    /// Rounding bound of a difference quotient of coefficients of size ≤ 1 taken over a step
    /// `h`: the zero-rate formula has weights 4, 1, 3 over 2h, so ≤ 8ε/(2h)·max|C|; a factor 4
    /// covers the rounding of the oracle's own sums.
    fn rounding(h: f64) -> f64 {
        16.0 * f64::EPSILON / h
    }

    #[test]
    fn consistent_reading_returns_the_eq3_coefficients() {
        let (beta, pbar) = (0.2, 0.02);
        let opts = RecipeOptions {
            reading: Reading::Consistent,
            ..Default::default()
        };
        let d = average_derivatives(&Synthetic, 0.5, beta, pbar, &opts).unwrap();
        let tol = rounding(opts.limit_step);
        // C_pβ divides by β_ave = 0.2 and C_pp by p̄_max = 0.04: scale the bound by those.
        for (got, want, scale) in [
            (d.cl_p0, CL[2], 1.0),
            (d.cl_pbeta, CL[3], 1.0 / beta),
            (d.cl_pp, CL[4], 1.0 / (2.0 * pbar)),
            (d.cn_p0, CN[2], 1.0),
            (d.cn_pbeta, CN[3], 1.0 / beta),
            (d.cn_pp, CN[4], 1.0 / (2.0 * pbar)),
            (d.cy_p, CY[2], 1.0),
        ] {
            assert!((got - want).abs() <= tol * scale, "{got} vs {want}");
        }
        // The secants in β and the zero-state values involve no small step: a few ulp.
        for (got, want) in [
            (d.cl0, CL[0]),
            (d.cl_beta, CL[1]),
            (d.cn0, CN[0]),
            (d.cn_beta, CN[1]),
            (d.cy0, CY[0]),
            (d.cy_beta, CY[1]),
        ] {
            assert!((got - want).abs() <= 64.0 * f64::EPSILON, "{got} vs {want}");
        }
        let r = d.yaw_rate.unwrap();
        for (got, want) in [(r.cl_r, CL[5]), (r.cn_r, CN[5]), (r.cy_r, CY[3])] {
            assert!((got - want).abs() <= tol, "{got} vs {want}");
        }
        assert_eq!(d.oracle_calls, 9);
    }

    #[test]
    fn paper_reading_returns_the_spec_closed_form() {
        let (beta, pbar) = (0.15, 0.012);
        let opts = RecipeOptions {
            reading: Reading::Paper,
            yaw_rate: false,
            ..Default::default()
        };
        let d = average_derivatives(&Synthetic, 0.5, beta, pbar, &opts).unwrap();
        let tol = rounding(opts.limit_step);
        for (c, p0, pb, pp) in [(&CL, d.cl_p0, d.cl_pbeta, d.cl_pp), (&CN, d.cn_p0, d.cn_pbeta, d.cn_pp)] {
            // docs/theory.md §3: C_p0 = c0 + c2 p̄_ave, C_pβ = c1 − c2 p̄_ave/β_ave, C_pp = c2.
            assert!((p0 - (c[2] + c[4] * pbar)).abs() <= tol);
            assert!((pb - (c[3] - c[4] * pbar / beta)).abs() <= tol / beta);
            assert!((pp - c[4]).abs() <= tol / (2.0 * pbar));
        }
        // C_Yp is linear: the secant at p̄_ave is exact up to rounding over p̄_ave.
        assert!((d.cy_p - CY[2]).abs() <= 64.0 * f64::EPSILON / pbar);
        assert!(d.yaw_rate.is_none());
        assert_eq!(d.oracle_calls, 6);
        assert_eq!(d.pbar_max, 2.0 * pbar);
    }

    #[test]
    fn zero_rate_slope_is_exact_for_abs_x_times_x() {
        let f = |x: f64| 0.3 - 0.7 * x + 2.5 * x.abs() * x;
        let h = 1e-3;
        let s = zero_rate_slope(f(0.0), f(h), f(2.0 * h), h);
        assert!((s + 0.7).abs() <= 16.0 * f64::EPSILON / h);
    }

    #[test]
    fn bad_conditions_are_rejected_with_their_name() {
        let opts = RecipeOptions::default();
        for (beta, pbar, field) in [
            (0.0, 0.01, "beta_ave"),
            (f64::NAN, 0.01, "beta_ave"),
            (0.1, -1.0, "pbar_ave"),
        ] {
            match average_derivatives(&Synthetic, 0.5, beta, pbar, &opts) {
                Err(ModelError::InvalidInput { field: f, .. }) => assert_eq!(f, field),
                other => panic!("expected InvalidInput for {field}, got {other:?}"),
            }
        }
    }

    #[test]
    fn a_non_finite_coefficient_is_an_error() {
        struct Broken;
        impl AerodynamicModel for Broken {
            fn coefficients(&self, s: &AeroState) -> Result<Coefficients, ModelError> {
                Ok(Coefficients {
                    rolling_moment: if s.pbar > 0.0 { f64::NAN } else { 0.0 },
                    ..Default::default()
                })
            }
            fn reference_span(&self) -> f64 {
                1.0
            }
            fn reference_area(&self) -> f64 {
                1.0
            }
        }
        let e = average_derivatives(&Broken, 0.5, 0.1, 0.01, &RecipeOptions::default()).unwrap_err();
        assert!(matches!(
            e,
            ModelError::NonFiniteCoefficient {
                coefficient: "rolling_moment",
                ..
            }
        ));
    }

    #[test]
    fn linear_derivatives_of_the_synthetic_oracle() {
        let h = DEFAULT_LIMIT_STEP;
        let d = linear_derivatives(&Synthetic, 0.5, h, true).unwrap();
        let tol = rounding(h);
        for (got, want) in [
            (d.cl_beta, CL[1]),
            (d.cl_p, CL[2]),
            (d.cn_beta, CN[1]),
            (d.cn_p, CN[2]),
            (d.cy_beta, CY[1]),
            (d.cy_p, CY[2]),
        ] {
            assert!((got - want).abs() <= tol, "{got} vs {want}");
        }
        assert_eq!(d.oracle_calls, 7);
    }
}
