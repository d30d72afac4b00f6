//! Pseudo-arclength continuation of the shooting problem (docs/continuation.md).
//!
//! **Unknowns.** $x = (u, \mu)$: the section coordinates $u$ of the positive roll peak
//! ($\dot\varphi = 0$, `wingrock_dynamics::shooting`) and the scaled parameter
//! $\mu = (\lambda - \lambda_0)/\Lambda$, $\Lambda$ the width of the parameter range, so that
//! $u$ (rad, rad/s) and $\mu$ are both of order one in the arclength norm.
//!
//! **Equations.** The section is the phase condition: an orbit is a fixed point of the return
//! map $P_\lambda$. As in the shooting Newton the residual is deflated by the amplitude
//! coordinate $u_a$, which removes the trivial fixed point $u = 0$ (the trim):
//! $$R(u, \lambda) = \frac{P_\lambda(u) - u}{u_a} = 0.$$
//! Its zero set is a curve through $(u, \lambda)$ that reaches $u_a \to 0$ exactly at a Hopf
//! point, where the linearised return map has the multiplier 1. Each step predicts along the
//! unit tangent $\tau$ (the null vector of $[R_u\ R_\mu]$) and corrects with Newton's method
//! on the bordered system
//! $$R(x) = 0, \qquad \tau^{\mathsf T}(x - x_{pred}) = 0.$$
//! $R_u$ comes from the variational equations (the projected monodromy), $R_\mu$ from a forward
//! difference of the map in $\mu$ ([`FD_STEP`]).
//!
//! **Step control.** A step is accepted when Newton converges within
//! [`ContinuationOptions::max_newton`] iterations to $\|\Delta x\|_\infty \le$
//! [`ContinuationOptions::tolerance`], the measured orbit's return residual is below
//! [`RESIDUAL_TOL`] relative, and the tangent turns by less than
//! [`ContinuationOptions::max_turn_deg`]; the step then grows by 1.3 after at most 3
//! iterations. A rejected step is halved; below [`ContinuationOptions::ds_min`] the branch ends
//! with [`BranchEnd::NoConvergence`]. No unconverged point is ever recorded.

use crate::error::ContinuationError;
use crate::family::Family;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use std::f64::consts::FRAC_PI_2;

/// Forward-difference step of $R_\mu$ in the scaled parameter. The return map carries a noise
/// of about 1e-12 relative (the shooting tolerance), so the derivative is good to
/// ~1e-12/1e-6 = 1e-6 relative plus the truncation error ~1e-6: Newton then converges
/// linearly with a rate of about 1e-6, as fast as a quadratic one at this accuracy.
pub const FD_STEP: f64 = 1e-6;

/// The measured orbit's return residual $\|P(u) - u\|_\infty$ must be below this times
/// $\max(\|u\|_\infty, 10^{-3})$: a hundred times the shooting's own Newton test (1e-10), which
/// the corrector's $\|\Delta x\| \le 10^{-9}$ implies for $|1 - \mu| \gtrsim 0.01$.
pub const RESIDUAL_TOL: f64 = 1e-8;

/// Options of one continuation run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContinuationOptions {
    /// First arclength step (scaled units).
    pub ds_initial: f64,
    /// Smallest step before the branch ends with [`BranchEnd::NoConvergence`].
    pub ds_min: f64,
    /// Largest step.
    pub ds_max: f64,
    /// Newton tolerance on $\|\Delta x\|_\infty$ (rad and scaled parameter).
    pub tolerance: f64,
    /// Newton iterations per corrector.
    pub max_newton: usize,
    /// Largest tangent turn per step, degrees (rejects a jump to another branch).
    pub max_turn_deg: f64,
    /// Points per branch.
    pub max_points: usize,
    /// The branch ends when the first-harmonic amplitude exceeds this, rad.
    pub amplitude_max: f64,
    /// Below this first-harmonic amplitude, rad, the branch has returned to the trim (a Hopf
    /// point).
    pub amplitude_min: f64,
    /// Amplitude of the first orbit of a branch started at a Hopf point, rad.
    pub hopf_start_amplitude: f64,
    /// The branch ends when the period exceeds this multiple of its first period (the approach
    /// to a homoclinic orbit or a frequency going to zero).
    pub period_blowup: f64,
}

impl Default for ContinuationOptions {
    fn default() -> Self {
        Self {
            ds_initial: 0.01,
            ds_min: 1e-6,
            ds_max: 0.02,
            tolerance: 1e-9,
            max_newton: 8,
            max_turn_deg: 20.0,
            max_points: 400,
            amplitude_max: FRAC_PI_2,
            amplitude_min: 2e-3,
            hopf_start_amplitude: 5e-3,
            period_blowup: 10.0,
        }
    }
}

/// The parameter interval the continuation stays in, internal units (rad for α).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ParameterRange {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

impl ParameterRange {
    /// A validated range `lo < hi`, both finite.
    pub fn new(lo: f64, hi: f64) -> Result<Self, ContinuationError> {
        if !lo.is_finite() {
            return Err(ContinuationError::InvalidInput {
                field: "range.lo",
                value: lo,
                expected: "a finite number",
            });
        }
        if !(hi.is_finite() && hi > lo) {
            return Err(ContinuationError::InvalidInput {
                field: "range.hi",
                value: hi,
                expected: "a finite number > range.lo",
            });
        }
        Ok(Self { lo, hi })
    }
    fn width(&self) -> f64 {
        self.hi - self.lo
    }
    fn contains(&self, x: f64) -> bool {
        x >= self.lo && x <= self.hi
    }
}

/// One converged periodic orbit on a branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchPoint {
    /// The parameter, internal units.
    pub parameter: f64,
    /// First-harmonic roll amplitude, rad (the amplitude the first-order theory predicts).
    pub amplitude: f64,
    /// Peak roll amplitude $\max|\varphi - \bar\varphi|$, rad.
    pub amplitude_peak: f64,
    /// Period, s.
    pub period: f64,
    /// Nontrivial Floquet multipliers (re, im), largest modulus first.
    pub multipliers: Vec<(f64, f64)>,
    /// All $|\mu| < 1$.
    pub stable: bool,
    /// The section coordinates of the orbit (rad, rad/s).
    pub section: Vec<f64>,
    /// Corrector iterations.
    pub iterations: usize,
}

/// Why a branch stopped.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum BranchEnd {
    /// The next orbit's first-harmonic amplitude exceeds [`ContinuationOptions::amplitude_max`]
    /// (π/2: the small-angle models mean nothing beyond 90° of bank).
    AmplitudeOverLimit {
        /// The parameter there.
        parameter: f64,
        /// Its amplitude, rad.
        amplitude: f64,
    },
    /// The period grew beyond [`ContinuationOptions::period_blowup`] times the first one.
    PeriodBlowUp {
        /// The parameter there.
        parameter: f64,
        /// Its period, s.
        period: f64,
    },
    /// The corrector failed at the smallest step.
    NoConvergence {
        /// The parameter of the last converged point.
        parameter: f64,
        /// The last failure, in words.
        detail: String,
    },
    /// The branch left the parameter range.
    ParameterBound {
        /// The bound crossed.
        parameter: f64,
    },
    /// The amplitude fell below [`ContinuationOptions::amplitude_min`]: the branch has
    /// returned to the trim at a Hopf point.
    ReturnedToTrim {
        /// The parameter there.
        parameter: f64,
    },
    /// [`ContinuationOptions::max_points`] reached.
    MaxPoints {
        /// The cap.
        points: usize,
    },
}

/// How a branch was started.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BranchStart {
    /// At a Hopf point, toward larger amplitude.
    Hopf,
    /// From a given cycle, toward larger parameter.
    CycleForward,
    /// From a given cycle, toward smaller parameter.
    CycleBackward,
}

/// One continued branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    /// How it started.
    pub start: BranchStart,
    /// Converged orbits in arclength order.
    pub points: Vec<BranchPoint>,
    /// Why it stopped.
    pub end: BranchEnd,
    /// $d\mu/ds$ at each point (sign changes are folds in the parameter).
    #[serde(skip)]
    pub(crate) parameter_slope: Vec<f64>,
}

struct Eval {
    r: DVector<f64>,
    j: DMatrix<f64>,
}

struct Problem<'a, F: Family + ?Sized> {
    family: &'a F,
    lambda0: f64,
    scale: f64,
    k: usize,
    amp: usize,
    opts: ContinuationOptions,
}

impl<F: Family + ?Sized> Problem<'_, F> {
    fn lambda(&self, mu: f64) -> f64 {
        self.lambda0 + self.scale * mu
    }

    fn eval(&self, x: &DVector<f64>) -> Result<Eval, ContinuationError> {
        let k = self.k;
        let u: Vec<f64> = x.rows(0, k).iter().copied().collect();
        let mu = x[k];
        let ua = u[self.amp];
        if !within(1e-12, ua.abs()) || ua.abs() == 1e-12 {
            return Err(ContinuationError::InvalidInput {
                field: "amplitude coordinate",
                value: ua,
                expected: "a section point away from the trim (|u_a| > 1e-12)",
            });
        }
        let m = self.family.section_map(self.lambda(mu), &u)?;
        let m2 = self.family.section_map(self.lambda(mu + FD_STEP), &u)?;
        let g = DVector::from_fn(k, |i, _| m.image[i] - u[i]);
        let mut j = DMatrix::zeros(k, k + 1);
        for r in 0..k {
            for c in 0..k {
                let id = if r == c { 1.0 } else { 0.0 };
                j[(r, c)] = (m.jacobian[(r, c)] - id) / ua;
            }
            j[(r, self.amp)] -= g[r] / (ua * ua);
            j[(r, k)] = (m2.image[r] - m.image[r]) / (FD_STEP * ua);
        }
        Ok(Eval { r: g / ua, j })
    }

    /// Unit tangent at `x`, oriented along `prev`.
    fn tangent(&self, e: &Eval, prev: &DVector<f64>) -> Option<DVector<f64>> {
        let k = self.k;
        let mut a = DMatrix::zeros(k + 1, k + 1);
        a.rows_mut(0, k).copy_from(&e.j);
        a.row_mut(k).copy_from(&prev.transpose());
        let mut rhs = DVector::zeros(k + 1);
        rhs[k] = 1.0;
        let t = a.lu().solve(&rhs)?;
        let n = t.norm();
        (n.is_finite() && n > 0.0).then(|| t / n)
    }

    /// Newton on the bordered system from `pred` with the border `t`.
    fn correct(&self, pred: &DVector<f64>, t: &DVector<f64>) -> Result<(DVector<f64>, Eval, usize), String> {
        let k = self.k;
        let mut x = pred.clone();
        for it in 1..=self.opts.max_newton {
            let e = self.eval(&x).map_err(|e| e.to_string())?;
            let mut a = DMatrix::zeros(k + 1, k + 1);
            a.rows_mut(0, k).copy_from(&e.j);
            a.row_mut(k).copy_from(&t.transpose());
            let mut rhs = DVector::zeros(k + 1);
            rhs.rows_mut(0, k).copy_from(&(-&e.r));
            rhs[k] = -t.dot(&(&x - pred));
            let dx = a
                .lu()
                .solve(&rhs)
                .filter(|d| d.iter().all(|v| v.is_finite()))
                .ok_or_else(|| format!("singular bordered Jacobian at iteration {it}"))?;
            x += &dx;
            if dx.amax() <= self.opts.tolerance {
                let e = self.eval(&x).map_err(|e| e.to_string())?;
                return Ok((x, e, it));
            }
        }
        Err(format!(
            "corrector not converged in {} iterations",
            self.opts.max_newton
        ))
    }

    fn point(&self, x: &DVector<f64>, iterations: usize) -> Result<BranchPoint, String> {
        let u: Vec<f64> = x.rows(0, self.k).iter().copied().collect();
        let lambda = self.lambda(x[self.k]);
        let o = self.family.orbit(lambda, &u).map_err(|e| e.to_string())?;
        let size = u.iter().fold(1e-3f64, |m, v| m.max(v.abs()));
        if !within(o.residual, RESIDUAL_TOL * size) {
            return Err(format!(
                "return residual {:.3e} above {:.1e}",
                o.residual,
                RESIDUAL_TOL * size
            ));
        }
        Ok(BranchPoint {
            parameter: lambda,
            amplitude: o.amplitude_first_harmonic,
            amplitude_peak: o.amplitude_peak,
            period: o.period,
            multipliers: o.floquet_multipliers,
            stable: o.stable,
            section: u,
            iterations,
        })
    }

    /// Follow the branch from the converged `x0` along `t0`.
    fn run(
        &self,
        start: BranchStart,
        x0: DVector<f64>,
        e0: &Eval,
        p0: BranchPoint,
        t0: &DVector<f64>,
        range: &ParameterRange,
    ) -> Branch {
        let o = &self.opts;
        let mut t = self.tangent(e0, t0).unwrap_or_else(|| t0.clone());
        let mut slopes = vec![t[self.k]];
        let period0 = p0.period;
        let mut points = vec![p0];
        let mut x = x0;
        let mut ds = o.ds_initial;
        let cos_turn = o.max_turn_deg.to_radians().cos();
        let mut last_err = String::from("no step tried");
        let end = loop {
            if points.len() >= o.max_points {
                break BranchEnd::MaxPoints { points: o.max_points };
            }
            if ds < o.ds_min {
                break BranchEnd::NoConvergence {
                    parameter: points.last().map_or(f64::NAN, |p| p.parameter),
                    detail: last_err,
                };
            }
            let pred = &x + &t * ds;
            let step = self.correct(&pred, &t).and_then(|(xn, en, it)| {
                let tn = self.tangent(&en, &t).ok_or_else(|| "singular tangent".to_string())?;
                if tn.dot(&t) < cos_turn {
                    return Err(format!("tangent turned by more than {} deg", o.max_turn_deg));
                }
                Ok((xn, tn, it))
            });
            let (xn, tn, it) = match step {
                Ok(s) => s,
                Err(e) => {
                    last_err = e;
                    ds *= 0.5;
                    continue;
                }
            };
            let lambda = self.lambda(xn[self.k]);
            if !range.contains(lambda) {
                break BranchEnd::ParameterBound {
                    parameter: if lambda > range.hi { range.hi } else { range.lo },
                };
            }
            let p = match self.point(&xn, it) {
                Ok(p) => p,
                Err(e) => {
                    last_err = e;
                    ds *= 0.5;
                    continue;
                }
            };
            if !within(p.amplitude, o.amplitude_max) {
                break BranchEnd::AmplitudeOverLimit {
                    parameter: p.parameter,
                    amplitude: p.amplitude,
                };
            }
            if !within(p.period, o.period_blowup * period0) {
                break BranchEnd::PeriodBlowUp {
                    parameter: p.parameter,
                    period: p.period,
                };
            }
            if p.amplitude < o.amplitude_min {
                break BranchEnd::ReturnedToTrim { parameter: p.parameter };
            }
            points.push(p);
            slopes.push(tn[self.k]);
            x = xn;
            t = tn;
            if it <= 3 {
                ds = (ds * 1.3).min(o.ds_max);
            }
        };
        Branch {
            start,
            points,
            end,
            parameter_slope: slopes,
        }
    }
}

/// `x <= bound`, false when either is NaN, so that "not within" also catches a NaN.
fn within(x: f64, bound: f64) -> bool {
    x <= bound
}

fn check_options(o: &ContinuationOptions) -> Result<(), ContinuationError> {
    let pos = |field: &'static str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(ContinuationError::InvalidInput {
                field,
                value: v,
                expected: "a finite number > 0",
            })
        }
    };
    pos("options.ds_initial", o.ds_initial)?;
    pos("options.ds_min", o.ds_min)?;
    pos("options.ds_max", o.ds_max)?;
    pos("options.tolerance", o.tolerance)?;
    pos("options.max_turn_deg", o.max_turn_deg)?;
    pos("options.amplitude_max", o.amplitude_max)?;
    pos("options.amplitude_min", o.amplitude_min)?;
    pos("options.hopf_start_amplitude", o.hopf_start_amplitude)?;
    pos("options.period_blowup", o.period_blowup)?;
    if o.max_newton == 0 || o.max_points < 2 {
        return Err(ContinuationError::InvalidInput {
            field: "options.max_points",
            value: o.max_points as f64,
            expected: "max_points >= 2 and max_newton >= 1",
        });
    }
    Ok(())
}

fn problem<'a, F: Family + ?Sized>(
    family: &'a F,
    range: &ParameterRange,
    opts: &ContinuationOptions,
) -> Result<Problem<'a, F>, ContinuationError> {
    check_options(opts)?;
    let (k, amp) = family.section();
    Ok(Problem {
        family,
        lambda0: range.lo,
        scale: range.width(),
        k,
        amp,
        opts: *opts,
    })
}

/// The Hopf points in `range`: the zeros of the largest real part of an oscillatory
/// eigenvalue pair of the trim ([`Family::linear_growth`]), bracketed on `samples` points and
/// bisected to $10^{-12}$ of the range (docs/theory.md §5.2, the true linear onset).
pub fn hopf_points<F: Family + ?Sized>(
    family: &F,
    range: &ParameterRange,
    samples: usize,
) -> Result<Vec<f64>, ContinuationError> {
    let n = samples.max(2);
    let at = |i: usize| range.lo + range.width() * i as f64 / (n - 1) as f64;
    let growth = |l: f64| family.linear_growth(l).ok().flatten();
    let mut out = Vec::new();
    let mut prev = (at(0), growth(at(0)));
    for i in 1..n {
        let l = at(i);
        let g = growth(l);
        if let (Some(g0), Some(g1)) = (prev.1, g)
            && (g0 < 0.0) != (g1 < 0.0)
        {
            let (mut a, mut b, mut ga) = (prev.0, l, g0);
            while b - a > 1e-12 * range.width() {
                let m = 0.5 * (a + b);
                match growth(m) {
                    Some(gm) if (gm < 0.0) == (ga < 0.0) => {
                        a = m;
                        ga = gm;
                    }
                    Some(_) => b = m,
                    None => break,
                }
            }
            out.push(0.5 * (a + b));
        }
        prev = (l, g);
    }
    Ok(out)
}

/// The branch born at the Hopf point `lambda_hopf`: its first orbit has the amplitude
/// [`ContinuationOptions::hopf_start_amplitude`], found with the parameter free, and the branch
/// is followed toward larger amplitude (docs/continuation.md).
pub fn continue_from_hopf<F: Family + ?Sized>(
    family: &F,
    lambda_hopf: f64,
    range: &ParameterRange,
    opts: &ContinuationOptions,
) -> Result<Branch, ContinuationError> {
    let pr = problem(family, range, opts)?;
    let a0 = opts.hopf_start_amplitude;
    let u = family.small_orbit_guess(lambda_hopf, a0)?;
    let k = pr.k;
    let mut pred = DVector::zeros(k + 1);
    for (i, v) in u.iter().enumerate() {
        pred[i] = *v;
    }
    pred[k] = (lambda_hopf - pr.lambda0) / pr.scale;
    // Border: fix the amplitude coordinate, let the parameter and the other coordinates move.
    let mut border = DVector::zeros(k + 1);
    border[pr.amp] = 1.0;
    let no_start = |detail: String| ContinuationError::NoStart {
        parameter_name: family.parameter_name(),
        parameter: lambda_hopf,
        detail,
    };
    let (x0, e0, it) = pr.correct(&pred, &border).map_err(no_start)?;
    let p0 = pr.point(&x0, it).map_err(no_start)?;
    // Toward larger amplitude: the border direction is the amplitude coordinate (its sign is
    // that of the peak roll angle, positive with gravity and in 1-DOF).
    let dir = if u[pr.amp] < 0.0 { -&border } else { border };
    Ok(pr.run(BranchStart::Hopf, x0, &e0, p0, &dir, range))
}

/// The two branches through a given cycle at `lambda0` (toward larger and smaller parameter),
/// started by shooting from the roll amplitude guess `amplitude_guess` (rad), e.g. a
/// first-order or simulated amplitude.
pub fn continue_from_cycle<F: Family + ?Sized>(
    family: &F,
    lambda0: f64,
    amplitude_guess: f64,
    range: &ParameterRange,
    opts: &ContinuationOptions,
) -> Result<[Branch; 2], ContinuationError> {
    if !range.contains(lambda0) {
        return Err(ContinuationError::InvalidInput {
            field: "start parameter",
            value: lambda0,
            expected: "a value inside the parameter range",
        });
    }
    let pr = problem(family, range, opts)?;
    let orbit = family.shoot(lambda0, amplitude_guess)?;
    let u = family.section_point(&orbit);
    let k = pr.k;
    let mut x0 = DVector::zeros(k + 1);
    for (i, v) in u.iter().enumerate() {
        x0[i] = *v;
    }
    x0[k] = (lambda0 - pr.lambda0) / pr.scale;
    let no_start = |detail: String| ContinuationError::NoStart {
        parameter_name: family.parameter_name(),
        parameter: lambda0,
        detail,
    };
    let e0 = pr.eval(&x0)?;
    let p0 = pr.point(&x0, orbit.iterations).map_err(no_start)?;
    let mut fwd = DVector::zeros(k + 1);
    fwd[k] = 1.0;
    let t = pr
        .tangent(&e0, &fwd)
        .ok_or_else(|| no_start("singular tangent at the start".into()))?;
    // Orient the tangent so that μ grows (forward) or falls (backward); at a fold (dμ/ds = 0)
    // the two directions are the two halves of the fold.
    let t = if t[k] < 0.0 { -t } else { t };
    let f = pr.run(BranchStart::CycleForward, x0.clone(), &e0, p0.clone(), &t, range);
    let b = pr.run(BranchStart::CycleBackward, x0, &e0, p0, &(-t), range);
    Ok([f, b])
}
