//! Adaptive Dormand–Prince 5(4) integration with dense output and event location.
//!
//! The method is DOPRI5 of Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I*,
//! §II.4–II.6, with the coefficients, error estimator, PI step-size controller and 4th-order
//! continuous extension of their `dopri5.f`:
//!
//! * 7 stages, FSAL (the last stage is the derivative at the new point, reused by the next step);
//! * error norm $\mathrm{err} = \big(\frac1N\sum_i (\hat e_i/(a + r\max(|y_{0,i}|,|y_{1,i}|)))^2\big)^{1/2}$;
//! * PI control $h_{new} = h\,\mathrm{err}^{-0.17}\,\mathrm{err}_{old}^{0.04}/0.9$ clamped to $[h/5, 10h]$
//!   (Gustafsson's stabilised controller with the `dopri5.f` defaults $\beta = 0.04$);
//! * dense output $y(t_0 + \theta h) = r_0 + \theta(r_1 + (1-\theta)(r_2 + \theta(r_3 + (1-\theta) r_4)))$,
//!   fourth order and free (no extra stage).
//!
//! Events are zeros of a user function $g(t, y)$ located on the dense interpolant: each step is
//! cut into [`EVENT_SUBDIVISIONS`] pieces to catch two zeros in one step, a sign change brackets
//! the root, and the Illinois variant of regula falsi refines it to a few ulps of $t$.
//!
//! Why in-house rather than a crate: the exact peak and crossing times that limit-cycle
//! measurement needs come from the dense output and the event location, and those must be code
//! we own and test.

use crate::error::DynamicsError;

/// A system of first-order ODEs $\dot y = f(t, y)$ with $N$ states.
pub trait OdeSystem<const N: usize> {
    /// The right-hand side $f(t, y)$.
    fn rhs(&self, t: f64, y: &[f64; N]) -> [f64; N];
}

impl<F, const N: usize> OdeSystem<N> for F
where
    F: Fn(f64, &[f64; N]) -> [f64; N],
{
    fn rhs(&self, t: f64, y: &[f64; N]) -> [f64; N] {
        self(t, y)
    }
}

/// Options of the [`Dopri5`] integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntegratorOptions {
    /// Relative tolerance $r$ of the local error test.
    pub rtol: f64,
    /// Absolute tolerance $a$ of the local error test, in state units.
    pub atol: f64,
    /// Largest step allowed, in time units (`f64::INFINITY` for none).
    pub h_max: f64,
    /// Initial step; `None` selects it automatically (`dopri5.f`'s `hinit`).
    pub h_init: Option<f64>,
    /// Cap on attempted steps (accepted + rejected).
    pub max_steps: usize,
}

impl Default for IntegratorOptions {
    fn default() -> Self {
        Self {
            rtol: 1e-10,
            atol: 1e-12,
            h_max: f64::INFINITY,
            h_init: None,
            max_steps: 10_000_000,
        }
    }
}

/// Counters of work done by a [`Dopri5`] integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct IntegratorStats {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Right-hand-side evaluations.
    pub evaluations: usize,
    /// Consecutive accepted steps, up to now, for which the stiffness test of `dopri5.f`
    /// (HNW I §IV.2, see [`STIFFNESS_HLAMBDA`]) held; 0 once it has failed
    /// [`NON_STIFF_RESET`] times in a row.
    pub stiff_steps: usize,
}

/// The stiffness test of `dopri5.f` (Hairer & Wanner, *Solving ODEs II*, §IV.2): with
/// $h\lambda \approx h\,\lVert k_7 - k_6\rVert / \lVert y_1 - y_6\rVert$ (both stages at $t + h$) an
/// estimate of $h$ times the dominant eigenvalue of the Jacobian, a value above 3.25 means the
/// step sits at the boundary of DOPRI5's stability region (which crosses the negative real
/// axis at ≈ 3.3): the step size is set by stability, not accuracy.
pub const STIFFNESS_HLAMBDA: f64 = 3.25;
/// After this many consecutive accepted steps failing the stiffness test, the stiff-step
/// count is reset (the value of `dopri5.f`).
pub const NON_STIFF_RESET: usize = 6;

/// The continuous extension of one accepted step on $[t_0, t_0 + h]$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DenseStep<const N: usize> {
    /// Start time of the step.
    pub t0: f64,
    /// Step size (> 0).
    pub h: f64,
    /// The `dopri5.f` `rcont` coefficients $r_0 \dots r_4$.
    coeffs: [[f64; N]; 5],
}

impl<const N: usize> DenseStep<N> {
    /// End time of the step.
    pub fn t1(&self) -> f64 {
        self.t0 + self.h
    }

    /// State at the start of the step.
    pub fn y0(&self) -> [f64; N] {
        self.coeffs[0]
    }

    /// Interpolated state at time `t` (meant for $t \in [t_0, t_0 + h]$; fourth order there).
    pub fn eval(&self, t: f64) -> [f64; N] {
        let th = (t - self.t0) / self.h;
        std::array::from_fn(|i| self.eval_at(th, i))
    }

    /// Interpolated component `i` at time `t`.
    pub fn component(&self, t: f64, i: usize) -> f64 {
        self.eval_at((t - self.t0) / self.h, i)
    }

    #[inline]
    fn eval_at(&self, th: f64, i: usize) -> f64 {
        let th1 = 1.0 - th;
        let r = &self.coeffs;
        r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])))
    }
}

/// The number of sub-intervals in which each step is scanned for sign changes of an event
/// function; it catches pairs of zeros closer than a step (steps are a small fraction of an
/// oscillation period at the tolerances used here, so two zeros of $\dot\varphi$ or of
/// $\varphi - \bar\varphi$ never fall in one sub-interval).
pub const EVENT_SUBDIVISIONS: usize = 4;

/// Direction of a zero crossing of an event function $g$.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Crossing {
    /// $g$ goes from $< 0$ to $\ge 0$.
    Rising,
    /// $g$ goes from $> 0$ to $\le 0$.
    Falling,
}

/// A located zero of an event function.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Event {
    /// Time of the zero.
    pub t: f64,
    /// Its direction.
    pub crossing: Crossing,
}

/// Find every zero crossing of `g(t, y(t))` on the interpolant of `step`, in time order,
/// appending them to `out`.
///
/// A zero exactly at the start of the step is not reported (it belongs to the previous step),
/// so that integration started on a zero does not report it.
pub fn find_events<const N: usize, G>(step: &DenseStep<N>, g: G, out: &mut Vec<Event>)
where
    G: Fn(f64, &[f64; N]) -> f64,
{
    let n = EVENT_SUBDIVISIONS;
    let mut ta = step.t0;
    let mut ga = g(ta, &step.y0());
    for k in 1..=n {
        let tb = if k == n {
            step.t1()
        } else {
            step.t0 + step.h * (k as f64) / (n as f64)
        };
        let gb = g(tb, &step.eval(tb));
        let crossing = if ga < 0.0 && gb >= 0.0 {
            Some(Crossing::Rising)
        } else if ga > 0.0 && gb <= 0.0 {
            Some(Crossing::Falling)
        } else {
            None
        };
        if let Some(crossing) = crossing {
            let t = illinois(|t| g(t, &step.eval(t)), ta, tb, ga, gb);
            out.push(Event { t, crossing });
        }
        ta = tb;
        ga = gb;
    }
}

/// Find every crossing of component `i` of the interpolant of `step` through `level`, in time
/// order, appending them to `out`: [`find_events`] for $g = y_i - \text{level}$, evaluating only
/// that component (the hot path of limit-cycle measurement). Only steps in which the
/// component's slope changes sign (an extremum inside) are scanned in
/// [`EVENT_SUBDIVISIONS`] pieces; elsewhere the interpolant is monotone at both ends and
/// one bracket is used.
pub fn find_crossings<const N: usize>(step: &DenseStep<N>, i: usize, level: f64, out: &mut Vec<Event>) {
    // Work in the step fraction θ ∈ [0, 1] to avoid a division per evaluation.
    let r = &step.coeffs;
    let g = |th: f64| step.eval_at(th, i) - level;
    // Slopes dy/dθ at θ = 0 and 1 (h f at the step ends). Where they agree in sign the
    // interpolant is taken as monotone and one bracket suffices: only a step containing an
    // extremum of the component is scanned piecewise.
    let (d0, d1) = (r[1][i] + r[2][i], r[1][i] - r[2][i] - r[3][i]);
    let n = if d0 * d1 > 0.0 { 1 } else { EVENT_SUBDIVISIONS };
    let mut ta = 0.0;
    let mut ga = r[0][i] - level;
    for k in 1..=n {
        let tb = (k as f64) / (n as f64);
        let gb = if k == n { r[0][i] + r[1][i] - level } else { g(tb) };
        let crossing = if ga < 0.0 && gb >= 0.0 {
            Some(Crossing::Rising)
        } else if ga > 0.0 && gb <= 0.0 {
            Some(Crossing::Falling)
        } else {
            None
        };
        if let Some(crossing) = crossing {
            let th = illinois(g, ta, tb, ga, gb);
            out.push(Event {
                t: step.t0 + th * step.h,
                crossing,
            });
        }
        ta = tb;
        ga = gb;
    }
}

/// Root of `f` in the bracket $[a, b]$ with $f(a) f(b) \le 0$, by the Illinois method.
///
/// Stops when the bracket is narrower than $4\epsilon\max(|a|,|b|)$ plus $10^{-15}(b - a)_0$
/// (i.e. to about 1e-15 relative in $t$), on an exact zero, or after 200 iterations
/// (Illinois converges superlinearly, order ≈ 1.44, so the cap is never reached on a bracket).
pub fn illinois<F: Fn(f64) -> f64>(f: F, mut a: f64, mut b: f64, mut fa: f64, mut fb: f64) -> f64 {
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let width0 = (b - a).abs();
    let mut side = 0i8;
    for _ in 0..200 {
        let tol = 4.0 * f64::EPSILON * a.abs().max(b.abs()) + 1e-15 * width0;
        if (b - a).abs() <= tol {
            break;
        }
        let mut c = (a * fb - b * fa) / (fb - fa);
        if !(c.is_finite() && c > a.min(b) && c < a.max(b)) {
            c = 0.5 * (a + b);
        }
        let fc = f(c);
        if fc == 0.0 {
            return c;
        }
        if (fc > 0.0) == (fb > 0.0) {
            b = c;
            fb = fc;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            fa = fc;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    // The end with the smaller residual is the better estimate.
    if fa.abs() < fb.abs() { a } else { b }
}

// Dormand–Prince 5(4) coefficients (HNW I, Table 5.2; dopri5.f).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

// Step-size control constants of dopri5.f.
const SAFE: f64 = 0.9;
const FAC_MIN: f64 = 0.2; // h may shrink at most to h/5 ...
const FAC_MAX: f64 = 10.0; // ... and grow at most to 10 h per step.
const BETA: f64 = 0.04;
const EXPO1: f64 = 0.2 - BETA * 0.75;

/// Consecutive rejected steps with a non-finite trial state before the state is declared
/// non-finite (each rejection cuts $h$ by 5, so 20 cuts mean $h$ shrank by ~1e14).
const MAX_NONFINITE_REJECTIONS: usize = 20;

/// The Dormand–Prince 5(4) integrator, advanced one accepted step at a time.
#[derive(Debug, Clone)]
pub struct Dopri5<'a, S: OdeSystem<N>, const N: usize> {
    system: &'a S,
    opts: IntegratorOptions,
    t: f64,
    y: [f64; N],
    f: [f64; N],
    h: f64,
    /// $\mathrm{err}_{old}^{\beta}$ of the PI controller.
    err_old_beta: f64,
    last_rejected: bool,
    last: DenseStep<N>,
    stats: IntegratorStats,
    /// Consecutive accepted steps failing the stiffness test.
    non_stiff: usize,
}

impl<'a, S: OdeSystem<N>, const N: usize> Dopri5<'a, S, N> {
    /// Start at $(t_0, y_0)$. Fails on non-positive tolerances or a non-finite $y_0$ or $f(t_0, y_0)$.
    pub fn new(system: &'a S, t0: f64, y0: [f64; N], opts: IntegratorOptions) -> Result<Self, DynamicsError> {
        crate::error::positive("integrator.rtol", opts.rtol)?;
        crate::error::positive("integrator.atol", opts.atol)?;
        if opts.h_max.is_nan() || opts.h_max <= 0.0 {
            return Err(DynamicsError::InvalidInput {
                field: "integrator.h_max",
                value: opts.h_max,
                expected: "a number > 0 (or infinity)",
            });
        }
        crate::error::finite("integrator.t0", t0)?;
        if let Some(h) = opts.h_init {
            crate::error::positive("integrator.h_init", h)?;
        }
        if y0.iter().any(|v| !v.is_finite()) {
            return Err(DynamicsError::NonFiniteState { time: t0 });
        }
        let f = system.rhs(t0, &y0);
        if f.iter().any(|v| !v.is_finite()) {
            return Err(DynamicsError::NonFiniteState { time: t0 });
        }
        let mut s = Self {
            system,
            opts,
            t: t0,
            y: y0,
            f,
            h: 0.0,
            err_old_beta: 1e-4f64.powf(BETA),
            last_rejected: false,
            last: DenseStep {
                t0,
                h: 0.0,
                coeffs: [y0, [0.0; N], [0.0; N], [0.0; N], [0.0; N]],
            },
            stats: IntegratorStats {
                evaluations: 1,
                ..Default::default()
            },
            non_stiff: 0,
        };
        s.h = match opts.h_init {
            Some(h) => h.min(opts.h_max),
            None => s.initial_step(),
        };
        Ok(s)
    }

    /// Current time (end of the last accepted step).
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Current state.
    pub fn y(&self) -> &[f64; N] {
        &self.y
    }

    /// $f(t, y)$ at the current point (the FSAL stage).
    pub fn f(&self) -> &[f64; N] {
        &self.f
    }

    /// The step size the next step will try.
    pub fn next_step_size(&self) -> f64 {
        self.h
    }

    /// Work counters.
    pub fn stats(&self) -> IntegratorStats {
        self.stats
    }

    /// The dense output of the last accepted step (a zero-length step before the first).
    pub fn last_step(&self) -> &DenseStep<N> {
        &self.last
    }

    fn sk(&self, y0: &[f64; N], y1: &[f64; N], i: usize) -> f64 {
        self.opts.atol + self.opts.rtol * y0[i].abs().max(y1[i].abs())
    }

    /// `hinit` of dopri5.f: an explicit-Euler-based guess, then a correction from an estimate
    /// of the second derivative, so that the first local error is about 0.01 of tolerance.
    fn initial_step(&mut self) -> f64 {
        let (y0, f0) = (self.y, self.f);
        let mut dnf = 0.0;
        let mut dny = 0.0;
        for i in 0..N {
            let sk = self.sk(&y0, &y0, i);
            dnf += (f0[i] / sk).powi(2);
            dny += (y0[i] / sk).powi(2);
        }
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            (dny / dnf).sqrt() * 0.01
        };
        h = h.min(self.opts.h_max);
        let y1: [f64; N] = std::array::from_fn(|i| y0[i] + h * f0[i]);
        let f1 = self.system.rhs(self.t + h, &y1);
        self.stats.evaluations += 1;
        let mut der2 = 0.0;
        for i in 0..N {
            let sk = self.sk(&y0, &y0, i);
            der2 += ((f1[i] - f0[i]) / sk).powi(2);
        }
        let der2 = der2.sqrt() / h;
        let der12 = der2.abs().max(dnf.sqrt());
        let h1 = if !der12.is_finite() || der12 <= 1e-15 {
            (h * 1e-3).max(1e-6)
        } else {
            (0.01 / der12).powf(0.2)
        };
        (100.0 * h).min(h1).min(self.opts.h_max)
    }

    /// Take one accepted step (retrying with smaller steps as the error test demands) and
    /// return its dense output.
    pub fn step(&mut self) -> Result<&DenseStep<N>, DynamicsError> {
        self.step_impl(f64::INFINITY)
    }

    /// Like [`Dopri5::step`], but never step past `t_end` (the step is shortened to land on it).
    pub fn step_until(&mut self, t_end: f64) -> Result<&DenseStep<N>, DynamicsError> {
        self.step_impl(t_end)
    }

    fn step_impl(&mut self, t_end: f64) -> Result<&DenseStep<N>, DynamicsError> {
        let mut nonfinite = 0usize;
        loop {
            if self.stats.accepted + self.stats.rejected >= self.opts.max_steps {
                return Err(DynamicsError::TooManySteps {
                    time: self.t,
                    max_steps: self.opts.max_steps,
                });
            }
            let mut h = self.h.min(self.opts.h_max);
            let mut lands = false;
            // Land exactly on t_end rather than leave a remainder of a few ulps.
            if self.t + h >= t_end - 100.0 * f64::EPSILON * t_end.abs() {
                h = t_end - self.t;
                lands = true;
            }
            if !h.is_finite() || h <= 10.0 * f64::EPSILON * self.t.abs() {
                return Err(DynamicsError::StepSizeUnderflow { time: self.t, step: h });
            }
            let (t, y, k1) = (self.t, self.y, self.f);
            let sys = self.system;
            let k2 = sys.rhs(t + C2 * h, &std::array::from_fn(|i| y[i] + h * A21 * k1[i]));
            let k3 = sys.rhs(
                t + C3 * h,
                &std::array::from_fn(|i| y[i] + h * (A31 * k1[i] + A32 * k2[i])),
            );
            let k4 = sys.rhs(
                t + C4 * h,
                &std::array::from_fn(|i| y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i])),
            );
            let k5 = sys.rhs(
                t + C5 * h,
                &std::array::from_fn(|i| y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i])),
            );
            let y6: [f64; N] = std::array::from_fn(|i| {
                y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i])
            });
            let k6 = sys.rhs(t + h, &y6);
            let y_new: [f64; N] = std::array::from_fn(|i| {
                y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i])
            });
            let k7 = sys.rhs(t + h, &y_new);
            self.stats.evaluations += 6;

            let mut err = 0.0;
            for i in 0..N {
                let e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
                err += (e / self.sk(&y, &y_new, i)).powi(2);
            }
            let err = (err / N as f64).sqrt();

            if !err.is_finite() || y_new.iter().chain(k7.iter()).any(|v| !v.is_finite()) {
                // A trial state overflowed: shrink hard and retry; persistent failure means the
                // solution itself is blowing up.
                self.stats.rejected += 1;
                nonfinite += 1;
                if nonfinite >= MAX_NONFINITE_REJECTIONS {
                    return Err(DynamicsError::NonFiniteState { time: self.t });
                }
                self.h = h * FAC_MIN;
                self.last_rejected = true;
                continue;
            }

            // PI controller (dopri5.f): fac = err^expo1 / err_old^beta, bounded.
            // One logarithm serves both powers of the controller (cheaper than two `powf`).
            let ln_err = err.max(1e-300).ln();
            let fac11 = (EXPO1 * ln_err).exp();
            if err <= 1.0 {
                let fac = (fac11 / self.err_old_beta / SAFE).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
                let mut h_new = h / fac;
                if self.last_rejected {
                    h_new = h_new.min(h);
                }
                self.err_old_beta = (BETA * ln_err.max(1e-4f64.ln())).exp();
                self.last_rejected = false;
                self.stats.accepted += 1;
                let (mut num, mut den) = (0.0, 0.0);
                for i in 0..N {
                    num += (k7[i] - k6[i]).powi(2);
                    den += (y_new[i] - y6[i]).powi(2);
                }
                if den > 0.0 && h * (num / den).sqrt() > STIFFNESS_HLAMBDA {
                    self.non_stiff = 0;
                    self.stats.stiff_steps += 1;
                } else {
                    self.non_stiff += 1;
                    if self.non_stiff >= NON_STIFF_RESET {
                        self.stats.stiff_steps = 0;
                    }
                }

                let ydiff: [f64; N] = std::array::from_fn(|i| y_new[i] - y[i]);
                let bspl: [f64; N] = std::array::from_fn(|i| h * k1[i] - ydiff[i]);
                let r3: [f64; N] = std::array::from_fn(|i| ydiff[i] - h * k7[i] - bspl[i]);
                let r4: [f64; N] = std::array::from_fn(|i| {
                    h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i])
                });
                self.last = DenseStep {
                    t0: t,
                    h,
                    coeffs: [y, ydiff, bspl, r3, r4],
                };
                self.t = if lands { t_end } else { t + h };
                self.y = y_new;
                self.f = k7;
                // A shortened landing step says nothing about the natural step size.
                self.h = if lands { self.h.max(h_new) } else { h_new };
                return Ok(&self.last);
            }
            let fac = (fac11 / SAFE).min(1.0 / FAC_MIN);
            self.h = h / fac;
            self.last_rejected = true;
            self.stats.rejected += 1;
        }
    }

    /// Integrate to exactly `t_end` (≥ current time) and return the state there.
    pub fn integrate_to(&mut self, t_end: f64) -> Result<[f64; N], DynamicsError> {
        while self.t < t_end {
            self.step_until(t_end)?;
        }
        Ok(self.y)
    }
}

/// Integrate $\dot y = f(t, y)$ from $(t_0, y_0)$ to $t_{end}$ and return $y(t_{end})$.
pub fn integrate<S: OdeSystem<N>, const N: usize>(
    system: &S,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    opts: IntegratorOptions,
) -> Result<[f64; N], DynamicsError> {
    let mut solver = Dopri5::new(system, t0, y0, opts)?;
    solver.integrate_to(t_end)
}
