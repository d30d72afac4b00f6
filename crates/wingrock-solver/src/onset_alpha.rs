//! The onset angle of attack of wing rock from an aerodynamic model (docs/theory.md §5.2): where the
//! small-amplitude damping of the roll oscillation changes sign, found by bracketing on an α
//! grid and refining with Brent's method.
//!
//! The indicator σ(α) is the growth rate of the oscillatory mode of the trim, 1/s, from the
//! zero-amplitude derivatives ([`wingrock_model::linear_derivatives`], R3's
//! $C_{l_{p0}} = C_{l_{pt}}(0,0)$):
//!
//! * 1-DOF ([`OnsetCriterion::RollDamping`]): $\sigma = L_{p0}/2$, the real part of the
//!   eigenvalues of Eq. 5 linearized, so the onset is $C_{l_{p0}}(\alpha) = 0$;
//! * 3-DOF ([`OnsetCriterion::LateralEigenvalues`], the true onset): σ = the largest real
//!   part of a complex eigenvalue of the 4×4 matrix of [`crate::onset`];
//! * 3-DOF, also reported ([`OnsetCriterion::PaperNetDamping`]): the paper's onset
//!   $P_0 = \bar L_{p0} - (\bar L_r/\bar N_r)\bar N_{p0} = 0$, with $\sigma = P_0/2$.
//!
//! The bifurcation is labelled from the nonlinear damping at the onset (docs/theory.md §2.2, §5.2):
//! **supercritical** (a stable cycle grows from zero on the unstable side) if
//! $D < 0$, **subcritical** (an unstable threshold cycle on the stable side: bistable,
//! hysteresis in α) if $D > 0$. 1-DOF: $D_c = sC_{l_{p\beta}} + (\Omega b/V)C_{l_{pp}}$ (Eq. 9);
//! 3-DOF: the paper's frozen-mode $D = G_0P_\beta + 2\Omega_0P_p$ at the small-amplitude mode
//! $H_0 = -\bar N_{p0}/\bar N_r$, $G_0 = \bar Y_p + H_0\bar Y_r$, $\Omega_0^2 = -G_0\bar L_\beta$
//! (an approximation for the true onset, docs/theory.md §2.3). The nonlinear slopes are R3's at a probe
//! amplitude $\beta_{ave}$ = [`OnsetOptions::probe_beta`] (independent of it for the Eq. 3 model).
//!
//! The linearization is about the symmetric trim: a $C_{l_0}$, $C_{n_0}$, $C_{Y_0}$ of the model
//! is ignored here (an offset equilibrium needs the averaging of [`crate::predict()`]).
//! The pitch attitude follows α with the flight-path angle $\gamma = \theta - \alpha_s$ of the
//! given flight condition held fixed (level flight: θ = α). Radians inside.

use crate::error::SolverError;
use crate::method::Dof;
use crate::onset::lateral_eigenvalues;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use wingrock_dynamics::{
    BarredDerivatives, Case, Derivatives, DimensionalDerivatives, FlightCondition, MassProperties, ReferenceGeometry,
};
use wingrock_model::AerodynamicModel;
use wingrock_model::average_conditions::{
    DEFAULT_LIMIT_STEP, LinearDerivatives, PAPER_START_BETA, Reading, RecipeOptions, average_derivatives,
    linear_derivatives,
};

/// Which small-amplitude damping defines the onset.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OnsetCriterion {
    /// 1-DOF: $C_{l_{p0}} = 0$.
    RollDamping,
    /// 3-DOF: a complex pair of the 4×4 linearization crosses the imaginary axis.
    LateralEigenvalues,
    /// 3-DOF, the paper's: $P_0 = 0$.
    PaperNetDamping,
}

/// Super- or subcritical Hopf bifurcation (docs/theory.md §5.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Criticality {
    /// D < 0: a stable limit cycle grows linearly from zero amplitude past the onset.
    Supercritical,
    /// D > 0: an unstable (threshold) cycle exists on the stable side; bistable.
    Subcritical,
    /// D = 0 or undefined (no real small-amplitude mode): not decided to first order.
    Undetermined,
}

/// One onset angle of attack.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OnsetAlpha {
    /// The onset α, rad.
    pub alpha: f64,
    /// Which damping changed sign.
    pub criterion: OnsetCriterion,
    /// True if the trim is unstable (σ > 0) just above this α, false if just below.
    pub unstable_above: bool,
    /// Frequency of the mode at the onset, rad/s (1-DOF: Eq. 7; 3-DOF true: Im λ; paper: $\Omega_0$).
    pub omega: f64,
    /// $d\sigma/d\alpha$ at the onset, 1/(s rad): a central difference over ±1e-4 rad (the
    /// secant over the grid interval if the indicator is undefined there).
    pub growth_rate_slope: f64,
    /// The nonlinear damping D at the onset (1-DOF: $D_c$, dimensionless; 3-DOF: 1/s per rad),
    /// NaN-free: 0 when undetermined.
    pub nonlinear_damping: f64,
    /// Super- or subcritical.
    pub criticality: Criticality,
    /// 1-DOF only: $dA/d\alpha = -(3\pi/4)(dC_{l_{p0}}/d\alpha)/D_c$ at the onset, rad/rad
    /// (the amplitude is linear in $\alpha - \alpha_{onset}$, docs/theory.md §5.2).
    pub amplitude_slope: Option<f64>,
    /// Brent iterations used.
    pub iterations: usize,
}

/// One sample of the bracketing grid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OnsetSample {
    /// α, rad.
    pub alpha: f64,
    /// σ(α), 1/s; `None` if there is no oscillatory mode there (Ω² ≤ 0 or no complex pair).
    pub growth_rate: Option<f64>,
    /// 3-DOF: the paper's $P_0/2$, 1/s; `None` for 1-DOF or $\bar N_r = 0$.
    pub paper_growth_rate: Option<f64>,
}

/// The onsets found on a grid, in increasing α.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OnsetReport {
    /// Crossings of σ (1-DOF: $C_{l_{p0}}$; 3-DOF: the 4×4 eigenvalues).
    pub onsets: Vec<OnsetAlpha>,
    /// 3-DOF: crossings of the paper's $P_0$ (empty for 1-DOF).
    pub paper_onsets: Vec<OnsetAlpha>,
    /// The grid samples.
    pub samples: Vec<OnsetSample>,
}

/// Options of [`onset_alpha`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OnsetOptions {
    /// Model.
    pub dof: Dof,
    /// Step of the zero-amplitude limits.
    pub limit_step: f64,
    /// Probe $\beta_{ave}$ for the nonlinear damping D, rad.
    pub probe_beta: f64,
    /// Width of the final bracket in α, rad.
    pub alpha_tolerance: f64,
}

impl Default for OnsetOptions {
    /// 1-DOF, h = [`DEFAULT_LIMIT_STEP`], probe at the paper's 10°, α to 1e-10 rad.
    fn default() -> Self {
        Self {
            dof: Dof::One,
            limit_step: DEFAULT_LIMIT_STEP,
            probe_beta: PAPER_START_BETA,
            alpha_tolerance: 1e-10,
        }
    }
}

/// Brent iteration cap; from a 1° bracket to 1e-10 rad bisection alone needs 28.
const BRENT_MAX_ITERATIONS: usize = 100;

/// Find every onset α on `alpha_grid` (rad, strictly increasing, each in (0, 90°)).
///
/// The grid must be fine enough that σ changes sign at most once per interval: two crossings
/// inside one interval are not seen. `mass` must be valid for `options.dof`.
pub fn onset_alpha<M: AerodynamicModel + ?Sized>(
    model: &M,
    flight: &FlightCondition,
    mass: &MassProperties,
    alpha_grid: &[f64],
    options: &OnsetOptions,
) -> Result<OnsetReport, SolverError> {
    flight.validate()?;
    match options.dof {
        Dof::One => mass.validate_1dof()?,
        Dof::Three => mass.validate_3dof()?,
    }
    check_grid(alpha_grid)?;
    for (field, v) in [
        ("onset.limit_step", options.limit_step),
        ("onset.probe_beta", options.probe_beta),
        ("onset.alpha_tolerance", options.alpha_tolerance),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(SolverError::InvalidInput {
                field,
                value: v,
                expected: "a finite number > 0",
            });
        }
    }
    let reference = ReferenceGeometry {
        area: model.reference_area(),
        span: model.reference_span(),
    };
    reference.validate()?;
    let ctx = Context {
        flight: *flight,
        mass: *mass,
        reference,
        options: *options,
    };

    let mut samples = Vec::with_capacity(alpha_grid.len());
    for &alpha in alpha_grid {
        let lin = ctx.linear(model, alpha)?;
        samples.push(OnsetSample {
            alpha,
            growth_rate: ctx.growth_rate(&lin, OnsetCriterion::main(options.dof)).map(|(s, _)| s),
            paper_growth_rate: match options.dof {
                Dof::One => None,
                Dof::Three => ctx.growth_rate(&lin, OnsetCriterion::PaperNetDamping).map(|(s, _)| s),
            },
        });
    }
    let onsets = ctx.crossings(model, &samples, |s| s.growth_rate, OnsetCriterion::main(options.dof))?;
    let paper_onsets = match options.dof {
        Dof::One => Vec::new(),
        Dof::Three => ctx.crossings(
            model,
            &samples,
            |s| s.paper_growth_rate,
            OnsetCriterion::PaperNetDamping,
        )?,
    };
    Ok(OnsetReport {
        onsets,
        paper_onsets,
        samples,
    })
}

impl OnsetCriterion {
    fn main(dof: Dof) -> Self {
        match dof {
            Dof::One => Self::RollDamping,
            Dof::Three => Self::LateralEigenvalues,
        }
    }
}

struct Context {
    flight: FlightCondition,
    mass: MassProperties,
    reference: ReferenceGeometry,
    options: OnsetOptions,
}

impl Context {
    fn case(&self, alpha: f64, derivatives: Derivatives) -> Case {
        let mut flight = self.flight;
        flight.theta = alpha + (self.flight.theta - self.flight.alpha_s);
        flight.alpha_s = alpha;
        Case {
            flight,
            mass: self.mass,
            reference: self.reference,
            derivatives,
        }
    }

    fn linear<M: AerodynamicModel + ?Sized>(&self, model: &M, alpha: f64) -> Result<Case, SolverError> {
        let lin = linear_derivatives(model, alpha, self.options.limit_step, self.options.dof == Dof::Three)?;
        Ok(self.case(alpha, linear_case_derivatives(&lin)))
    }

    /// σ (1/s) and the mode frequency (rad/s) of `criterion` for a linear case.
    fn growth_rate(&self, case: &Case, criterion: OnsetCriterion) -> Option<(f64, f64)> {
        match criterion {
            OnsetCriterion::RollDamping => {
                let dim = DimensionalDerivatives::from_case(case);
                let omega2 = -case.flight.alpha_s.sin() * dim.l.beta;
                (omega2 > 0.0).then(|| (0.5 * dim.l.p0, omega2.sqrt()))
            }
            OnsetCriterion::LateralEigenvalues => {
                let b = BarredDerivatives::from_case(case);
                lateral_eigenvalues(&b)
                    .ok()?
                    .into_iter()
                    .filter(|&(re, im)| im > 0.0 && re.is_finite())
                    .max_by(|x, y| x.0.total_cmp(&y.0))
            }
            OnsetCriterion::PaperNetDamping => {
                let b = BarredDerivatives::from_case(case);
                let mode = small_amplitude_mode(&b)?;
                Some((0.5 * mode.p0, mode.omega))
            }
        }
    }

    fn sigma<M: AerodynamicModel + ?Sized>(
        &self,
        model: &M,
        alpha: f64,
        criterion: OnsetCriterion,
    ) -> Result<Option<(f64, f64)>, SolverError> {
        let case = self.linear(model, alpha)?;
        Ok(self.growth_rate(&case, criterion))
    }

    fn crossings<M: AerodynamicModel + ?Sized>(
        &self,
        model: &M,
        samples: &[OnsetSample],
        pick: impl Fn(&OnsetSample) -> Option<f64>,
        criterion: OnsetCriterion,
    ) -> Result<Vec<OnsetAlpha>, SolverError> {
        let mut out = Vec::new();
        let last = samples.len().saturating_sub(2);
        for (i, w) in samples.windows(2).enumerate() {
            let (Some(s0), Some(s1)) = (pick(&w[0]), pick(&w[1])) else {
                continue;
            };
            // A zero at an inner grid point is counted once, in the interval it starts.
            if s0 * s1 > 0.0 || (s1 == 0.0 && s0 != 0.0 && i < last) || (s0 == 0.0 && s1 == 0.0) {
                continue;
            }
            let mut failure: Option<SolverError> = None;
            let mut f = |a: f64| match self.sigma(model, a, criterion) {
                Ok(Some((s, _))) => s,
                Ok(None) => f64::NAN,
                Err(e) => {
                    failure.get_or_insert(e);
                    f64::NAN
                }
            };
            let root = brent(&mut f, w[0].alpha, w[1].alpha, s0, s1, self.options.alpha_tolerance);
            if let Some(e) = failure {
                return Err(e);
            }
            let (alpha, iterations) = match root {
                Ok(r) => r,
                // The mode stops being oscillatory between the samples: no Hopf crossing.
                Err(BrentFailure::Undefined) => continue,
                Err(BrentFailure::NotConverged { width }) => {
                    return Err(SolverError::OnsetNotConverged {
                        alpha_low: w[0].alpha,
                        alpha_high: w[1].alpha,
                        iterations: BRENT_MAX_ITERATIONS,
                        width,
                    });
                }
            };
            out.push(self.describe(
                model,
                alpha,
                criterion,
                (s1 - s0) / (w[1].alpha - w[0].alpha),
                iterations,
            )?);
        }
        Ok(out)
    }

    /// Criticality and the rest at a refined onset.
    fn describe<M: AerodynamicModel + ?Sized>(
        &self,
        model: &M,
        alpha: f64,
        criterion: OnsetCriterion,
        bracket_slope: f64,
        iterations: usize,
    ) -> Result<OnsetAlpha, SolverError> {
        let omega = self.sigma(model, alpha, criterion)?.map_or(0.0, |(_, w)| w);
        // dσ/dα by a central difference over the final bracket scale (σ is smooth in α for
        // smooth data; the bracket slope is the fallback at a tabulated breakpoint or an edge).
        let h = 1e-4;
        let slope = match (
            self.sigma(model, alpha + h, criterion)?,
            self.sigma(model, alpha - h, criterion)?,
        ) {
            (Some((sp, _)), Some((sm, _))) => (sp - sm) / (2.0 * h),
            _ => bracket_slope,
        };
        let unstable_above = slope > 0.0;
        let s = alpha.sin();
        // The probe average condition: β_ave, φ_ave = β_ave/s, p̄_ave = Ω φ_ave b/(2V).
        let beta = self.options.probe_beta;
        let pbar = omega * (beta / s) * self.reference.span / (2.0 * self.flight.speed);
        let probe = if omega > 0.0 && pbar > 0.0 {
            let recipe = RecipeOptions {
                reading: Reading::Consistent,
                limit_step: self.options.limit_step,
                yaw_rate: self.options.dof == Dof::Three,
            };
            Some(average_derivatives(model, alpha, beta, pbar, &recipe)?)
        } else {
            None
        };
        let (d, amplitude_slope) = match (criterion, probe) {
            (_, None) => (0.0, None),
            (OnsetCriterion::RollDamping, Some(p)) => {
                let v = self.flight.speed;
                let dc = s * p.cl_pbeta + omega * self.reference.span / v * p.cl_pp;
                // σ = L_p0/2 = K C_lp0/2 with K = q̄Sb²/(2 I_xx V), so dC_lp0/dα = 2 (dσ/dα)/K.
                let k = self.flight.dynamic_pressure() * self.reference.area * self.reference.span.powi(2)
                    / (2.0 * self.mass.ixx * v);
                let dclp0 = 2.0 * slope / k;
                let amp = (dc != 0.0).then(|| -0.75 * PI * dclp0 / dc);
                (dc, amp)
            }
            (_, Some(p)) => {
                let mut lin = self.linear(model, alpha)?;
                lin.derivatives.cl_pbeta = p.cl_pbeta;
                lin.derivatives.cl_pp = p.cl_pp;
                lin.derivatives.cn_pbeta = p.cn_pbeta;
                lin.derivatives.cn_pp = p.cn_pp;
                let b = BarredDerivatives::from_case(&lin);
                let d = small_amplitude_mode(&b).map_or(0.0, |m| m.g * m.pbeta + 2.0 * m.omega * m.pp);
                (d, None)
            }
        };
        let criticality = if d < 0.0 {
            Criticality::Supercritical
        } else if d > 0.0 {
            Criticality::Subcritical
        } else {
            Criticality::Undetermined
        };
        Ok(OnsetAlpha {
            alpha,
            criterion,
            unstable_above,
            omega,
            growth_rate_slope: slope,
            nonlinear_damping: d,
            criticality,
            amplitude_slope,
            iterations,
        })
    }
}

/// The paper's small-amplitude mode (A → 0 in Eqs. 19–22) and net dampings.
struct SmallMode {
    g: f64,
    omega: f64,
    p0: f64,
    pbeta: f64,
    pp: f64,
}

/// $H_0 = -\bar N_{p0}/\bar N_r$, $G_0 = \bar Y_p + H_0\bar Y_r$, $\Omega_0^2 = -G_0\bar L_\beta$ and
/// $P_X = \bar L_X - (\bar L_r/\bar N_r)\bar N_X$; `None` if $\bar N_r = 0$, $G_0 \le 0$ or
/// $\Omega_0^2 \le 0$.
fn small_amplitude_mode(b: &BarredDerivatives) -> Option<SmallMode> {
    if b.n.r == 0.0 {
        return None;
    }
    let rho = b.l.r / b.n.r;
    let h0 = -b.n.p0 / b.n.r;
    let g = b.y_p + h0 * b.y_r;
    let omega2 = -g * b.l.beta;
    (g > 0.0 && omega2 > 0.0).then(|| SmallMode {
        g,
        omega: omega2.sqrt(),
        p0: b.l.p0 - rho * b.n.p0,
        pbeta: b.l.pbeta - rho * b.n.pbeta,
        pp: b.l.pp - rho * b.n.pp,
    })
}

/// A case derivative set with the linear derivatives only (the nonlinear slopes zero).
fn linear_case_derivatives(l: &LinearDerivatives) -> Derivatives {
    let (cl_r, cn_r, cy_r) = l.yaw_rate.map_or((0.0, 0.0, 0.0), |r| (r.cl_r, r.cn_r, r.cy_r));
    Derivatives {
        cl0: 0.0,
        cl_beta: l.cl_beta,
        cl_p0: l.cl_p,
        cn_beta: l.cn_beta,
        cn_p0: l.cn_p,
        cy_beta: l.cy_beta,
        cy_p: l.cy_p,
        cl_r,
        cn_r,
        cy_r,
        ..Default::default()
    }
}

fn check_grid(grid: &[f64]) -> Result<(), SolverError> {
    if grid.len() < 2 {
        return Err(SolverError::InvalidInput {
            field: "onset.alpha_grid",
            value: grid.len() as f64,
            expected: "at least 2 angles of attack",
        });
    }
    for (i, &a) in grid.iter().enumerate() {
        if !(a.is_finite() && a > 0.0 && a < 0.5 * PI) {
            return Err(SolverError::InvalidInput {
                field: "onset.alpha_grid",
                value: a.to_degrees(),
                expected: "angles of attack in (0, 90) deg",
            });
        }
        if i > 0 && a <= grid[i - 1] {
            return Err(SolverError::InvalidInput {
                field: "onset.alpha_grid",
                value: a.to_degrees(),
                expected: "strictly increasing angles of attack (deg)",
            });
        }
    }
    Ok(())
}

/// Brent's method (van Wijngaarden–Dekker–Brent) for $f(x) = 0$ on $[a, b]$ with
/// $f(a)f(b) \le 0$ given as `fa`, `fb`; stops when the bracket is narrower than `tol`.
fn brent(
    f: &mut impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    tol: f64,
) -> Result<(f64, usize), BrentFailure> {
    if fa == 0.0 {
        return Ok((a, 0));
    }
    if fb == 0.0 {
        return Ok((b, 0));
    }
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for k in 1..=BRENT_MAX_ITERATIONS {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol1 || fb == 0.0 {
            return Ok((b, k));
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            if 2.0 * p < (3.0 * m * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(m) };
        fb = f(b);
        if !fb.is_finite() {
            return Err(BrentFailure::Undefined);
        }
    }
    Err(BrentFailure::NotConverged { width: (c - b).abs() })
}

/// Why [`brent`] gave no root.
enum BrentFailure {
    /// The indicator is NaN inside the bracket (the mode stops being oscillatory there).
    Undefined,
    /// The cap was reached with this bracket width, rad.
    NotConverged { width: f64 },
}
