//! General first-order averaging of a 1-DOF roll model $\ddot\varphi = F(\varphi,\dot\varphi)$
//! (docs/theory.md §2.1), by piecewise Gauss–Legendre quadrature.
//!
//! The motion is written $\varphi = m + a\cos\theta$, $\dot\varphi = -a\omega\sin\theta$ with a
//! slowly varying amplitude $a$. For every $a$ the cycle centre $m(a)$ and the equivalent
//! linearisation frequency $\omega(a)$ solve the two balances
//!
//! $$\frac1{2\pi}\int_0^{2\pi}F\,d\theta = 0, \qquad
//!   \omega^2 = -\frac1{\pi a}\int_0^{2\pi}F\cos\theta\,d\theta,$$
//!
//! with $F = F(m + a\cos\theta, -a\omega\sin\theta)$ (the second is the implicit fixed point of
//! docs/theory.md §2.1; the first is the mean balance, which makes $m$ the centre of the cycle). The
//! amplitude then obeys
//!
//! $$\dot a = -\frac1{2\pi\omega}\int_0^{2\pi}F\sin\theta\,d\theta.$$
//!
//! For a model whose restoring moment is linear in $\varphi$, such as Eq. 5 with the paper's
//! kinematics, the mean balance gives exactly the static equilibrium $F(\varphi_{eq}, 0) = 0$,
//! $\varphi_{eq} = -L_0/(sL_\beta)$ (the damping terms are odd in $\theta$ and average out), so
//! $m = \varphi_{eq}$; with a nonlinear restoring moment (exact kinematics, a cubic with an
//! offset) $m$ drifts from $\varphi_{eq}$ with the amplitude, as the simulated mean does.
//! Without an offset the two balances reduce to docs/theory.md §2.1's $\Omega + \Omega_1(a)$ form.
//!
//! The integrands are kinked where $\dot\varphi = 0$ ($\theta = 0, \pi$) and where
//! $\varphi = 0$ ($\theta = \pm\arccos(-m/a)$, or $\pm\pi/2$ without offset); every integral is
//! split there and at the quarter points, with 16 Gauss nodes per piece
//! ([`crate::quadrature`]).
//!
//! **Accuracy.** When the restoring moment is linear in $\varphi$ (Eq. 5 with the paper's
//! kinematics, with or without offset) the error against the exact cycle is $O(\epsilon^2)$,
//! $\epsilon = L_{p0}/\Omega$ (docs/theory.md §4.1). A nonlinear restoring moment (exact kinematics,
//! $\varphi^3$) distorts the true orbit by a third harmonic of relative size
//! $\delta \approx \gamma A^2/32$ for $\beta \approx s\varphi(1 - \gamma\varphi^2)$, which the
//! one-harmonic ansatz ignores: the amplitude error is then first order in $\delta$ (measured
//! 0.2–0.3% for the exact kinematics at $A = 0.62$ rad, $\alpha_s = 30°$), the period error
//! $O(\epsilon^2 + \delta^2)$ (7e-5).
//!
//! Limit cycles are the roots $A > 0$ of $\dot a(a)/a$, bracketed on a logarithmic grid from
//! [`MIN_AMPLITUDE`] to $a_{max}$ with [`GRID_POINTS_PER_DECADE`] points per decade and refined
//! by Brent's method to a few ulp. The stability is the sign of $F'(A) = d\dot a/da$ from a
//! central difference (stable iff $F'(A) < 0$).

use crate::closed_form::CycleStability;
use crate::error::AsymptoticError;
use crate::quadrature::{cycle_breaks, integrate_pieces};
use serde::Serialize;
use std::f64::consts::{PI, TAU};
use wingrock_dynamics::eom::RollModel;

/// The smallest amplitude searched for limit cycles, rad (docs/theory.md §2.1: from 1e-6). A cycle
/// smaller than this is reported as none.
pub const MIN_AMPLITUDE: f64 = 1e-6;

/// The largest admissible `a_max`, rad: a roll oscillation of more than ±180° about the
/// equilibrium is not an oscillation.
pub const MAX_AMPLITUDE: f64 = PI;

/// Grid density of the root bracketing. A pair of roots inside one grid cell (amplitudes
/// within a factor $10^{1/32} \approx 1.075$ of each other, i.e. a stable and an unstable cycle
/// about to merge at a fold) shows no sign change and is missed.
pub const GRID_POINTS_PER_DECADE: f64 = 32.0;

/// Relative half-step of the central difference for $F'(A)$. $\dot a(a)$ is piecewise
/// polynomial (Eq. 5: exactly quadratic) or smooth, so the truncation error is $\le
/// 10^{-8}$ relative, while rounding contributes $\approx 10^{-16}/10^{-4} = 10^{-12}$.
const SLOPE_STEP: f64 = 1e-4;

/// Newton iterations allowed for the centre/frequency balance at one amplitude (it converges in
/// 1–2 for a linear restoring moment, 3–6 for cubic stiffness).
const MAX_BALANCE_ITERATIONS: usize = 60;

/// Residual tolerance of the balances, relative to their scales (see [`solve_balance`]). It
/// sits three orders above the rounding floor of a 100-node quadrature sum.
const BALANCE_TOLERANCE: f64 = 1e-12;

/// Iteration cap of Brent's method; it needs about 10–40 to reach 4 ulp from a 7% bracket.
const MAX_BRENT_ITERATIONS: usize = 200;

/// One limit cycle found by averaging.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AveragedCycle {
    /// Roll amplitude $A$ (first harmonic about the cycle centre), rad.
    pub amplitude: f64,
    /// First-order (equivalent-linearisation) frequency $\omega(A)$, rad/s.
    pub omega: f64,
    /// Period $2\pi/\omega(A)$, s.
    pub period: f64,
    /// The static roll equilibrium, $F(\varphi_{eq}, 0) = 0$, rad.
    pub phi_eq: f64,
    /// The cycle centre $m(A)$ from the mean balance, rad (equal to `phi_eq` when the restoring
    /// moment is linear, e.g. Eq. 5 with the paper's kinematics).
    pub phi_mean: f64,
    /// [`CycleStability::Stable`] iff $F'(A) < 0$.
    pub stability: CycleStability,
    /// $F'(A) = d\dot a/da$ at $A$, s⁻¹ (Eq. 5: $-L_{p0}/2$).
    pub growth_rate: f64,
}

/// The averaged rates at one amplitude.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AveragedRates {
    /// The amplitude $a$, rad.
    pub amplitude: f64,
    /// $\dot a$, rad/s.
    pub amplitude_rate: f64,
    /// $\omega(a)$, rad/s.
    pub omega: f64,
    /// The cycle centre $m(a)$, rad.
    pub phi_mean: f64,
}

/// $F(\varphi, \dot\varphi)$, refusing non-finite values.
fn accel<M: RollModel>(model: &M, phi: f64, phi_dot: f64) -> Result<f64, AsymptoticError> {
    let value = model.phi_ddot(phi, phi_dot);
    if value.is_finite() {
        Ok(value)
    } else {
        Err(AsymptoticError::NonFiniteModel { phi, phi_dot, value })
    }
}

/// The static roll equilibrium nearest to $\varphi = 0$: the root of $F(\varphi_{eq}, 0) = 0$,
/// rad. For Eq. 5, $\varphi_{eq} = -L_0/(sL_\beta)$ (docs/theory.md §2.2).
///
/// $F(0,0) = 0$ returns exactly 0. Otherwise both directions are searched on a doubling bracket
/// from 1e-3 rad out to ±π and the first sign change is refined by Brent's method (to a few ulp).
/// Errors: [`AsymptoticError::NoEquilibrium`], [`AsymptoticError::NonFiniteModel`].
pub fn offset_equilibrium<M: RollModel>(model: &M) -> Result<f64, AsymptoticError> {
    let f0 = accel(model, 0.0, 0.0)?;
    if f0 == 0.0 {
        return Ok(0.0);
    }
    let mut f = |phi: f64| accel(model, phi, 0.0);
    let (mut prev, mut f_plus, mut f_minus) = (0.0, f0, f0);
    let mut h: f64 = 1e-3;
    loop {
        let (fp, fm) = (f(h)?, f(-h)?);
        let plus = sign_change(f_plus, fp).then_some((prev, h, f_plus, fp));
        let minus = sign_change(f_minus, fm).then_some((-h, -prev, fm, f_minus));
        let mut best: Option<f64> = None;
        for (lo, hi, flo, fhi) in [plus, minus].into_iter().flatten() {
            let root = brent(&mut f, lo, hi, flo, fhi, "equilibrium")?;
            if best.is_none_or(|b| root.abs() < b.abs()) {
                best = Some(root);
            }
        }
        if let Some(root) = best {
            return Ok(root);
        }
        if h >= MAX_AMPLITUDE {
            return Err(AsymptoticError::NoEquilibrium {
                search_limit: MAX_AMPLITUDE,
                f0,
            });
        }
        (prev, f_plus, f_minus) = (h, fp, fm);
        h = (2.0 * h).min(MAX_AMPLITUDE);
    }
}

/// Whether `next` has left the sign of the nonzero `prev` (reaching zero counts).
fn sign_change(prev: f64, next: f64) -> bool {
    next == 0.0 || (next > 0.0) != (prev > 0.0)
}

/// The linearised stiffness $-\partial F/\partial\varphi$ at $(\varphi_{eq}, 0)$, s⁻², by a
/// central difference (only used as the sign test and the starting $\omega^2$).
fn linear_stiffness<M: RollModel>(model: &M, phi_eq: f64) -> Result<f64, AsymptoticError> {
    let h = 1e-6 * phi_eq.abs().max(1.0);
    Ok(-(accel(model, phi_eq + h, 0.0)? - accel(model, phi_eq - h, 0.0)?) / (2.0 * h))
}

/// The unknowns of the balance at one amplitude: centre $m$ (rad) and $w = \omega^2$ (s⁻²).
#[derive(Debug, Clone, Copy)]
struct Balance {
    m: f64,
    w: f64,
}

/// The projections of one cycle: $F(m,0)$ and
/// $[\int(F - F(m,0))d\theta, \int F\cos\theta\,d\theta, \int F\sin\theta\,d\theta]$.
///
/// The constant $F(m, 0)$ is subtracted before integrating: its exact cosine and sine integrals
/// are zero, and near a large offset it would otherwise dominate the rounding of small
/// amplitudes.
fn projections<M: RollModel>(model: &M, a: f64, st: Balance) -> Result<(f64, [f64; 3]), AsymptoticError> {
    let Balance { m, w } = st;
    let rate = a * w.sqrt();
    let f_centre = accel(model, m, 0.0)?;
    let p = integrate_pieces(&cycle_breaks(m, a), |theta| {
        let (s, c) = theta.sin_cos();
        let f = accel(model, m + a * c, -rate * s)? - f_centre;
        Ok([f, f * c, f * s])
    })?;
    Ok((f_centre, p))
}

/// The balance residuals $[r_1, r_2]$ (mean acceleration, s⁻² rad; $\omega^2$ defect, s⁻²) and
/// $\int F\sin\theta\,d\theta$.
fn residuals<M: RollModel>(model: &M, a: f64, st: Balance) -> Result<([f64; 2], f64), AsymptoticError> {
    let (f_centre, [p0, pc, ps]) = projections(model, a, st)?;
    Ok(([f_centre + p0 / TAU, st.w + pc / (PI * a)], ps))
}

/// Solve the centre/frequency balance at amplitude `a` by Newton's method with a
/// forward-difference Jacobian, from `start`. Returns the balance and $\dot a$.
///
/// Converged when $|r_1| \le \tau\,w(a + |m|)$ and $|r_2| \le \tau\,w(1 + |m|/a)$,
/// $\tau$ = [`BALANCE_TOLERANCE`]: the scales are those of the terms being balanced, and the
/// $|m|/a$ factor is the rounding floor of the $\omega^2$ projection, whose integrand carries
/// the rounding of the $O(w|m|)$ restoring moment at the centre divided by $a$.
fn solve_balance<M: RollModel>(model: &M, a: f64, start: Balance) -> Result<(Balance, f64), AsymptoticError> {
    let mut st = start;
    let mut last_r = [f64::NAN; 2];
    for _ in 0..MAX_BALANCE_ITERATIONS {
        let (r, ps) = residuals(model, a, st)?;
        last_r = r;
        let tol1 = BALANCE_TOLERANCE * st.w * (a + st.m.abs());
        let tol2 = BALANCE_TOLERANCE * st.w * (1.0 + st.m.abs() / a);
        if r[0].abs() <= tol1 && r[1].abs() <= tol2 {
            return Ok((st, -ps / (TAU * st.w.sqrt())));
        }
        let hm = 1e-7 * (a + st.m.abs());
        let hw = 1e-7 * st.w;
        let (rm, _) = residuals(model, a, Balance { m: st.m + hm, ..st })?;
        let (rw, _) = residuals(model, a, Balance { w: st.w + hw, ..st })?;
        let j = [
            [(rm[0] - r[0]) / hm, (rw[0] - r[0]) / hw],
            [(rm[1] - r[1]) / hm, (rw[1] - r[1]) / hw],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if !(det.is_finite() && det != 0.0) {
            break;
        }
        let dm = (-r[0] * j[1][1] + r[1] * j[0][1]) / det;
        let dw = (-r[1] * j[0][0] + r[0] * j[1][0]) / det;
        st.m += dm;
        // ω² must stay positive for φ̇ = -aω sin θ; a step through zero is cut back, and a
        // balance that keeps pushing there is reported below as a non-positive stiffness.
        st.w = if st.w + dw > 0.0 { st.w + dw } else { 0.25 * st.w };
    }
    let omega_squared = st.w - last_r[1];
    if omega_squared.is_nan() || omega_squared <= 0.0 {
        return Err(AsymptoticError::EquivalentStiffnessNotPositive {
            amplitude: a,
            omega_squared,
            phi_mean: st.m,
        });
    }
    Err(AsymptoticError::NotConverged {
        stage: "frequency/centre balance",
        amplitude: a,
        iterations: MAX_BALANCE_ITERATIONS,
        residual: last_r[0].abs().max(last_r[1].abs()),
    })
}

/// Validate an amplitude argument: finite, in $(0, \pi]$ rad.
fn check_amplitude(field: &'static str, a: f64, lower: f64) -> Result<(), AsymptoticError> {
    if a.is_finite() && a > lower && a <= MAX_AMPLITUDE {
        Ok(())
    } else {
        Err(AsymptoticError::InvalidInput {
            field,
            value: a,
            expected: if lower > 0.0 {
                "an amplitude in (1e-6, pi] rad"
            } else {
                "an amplitude in (0, pi] rad"
            },
        })
    }
}

/// The static equilibrium and the starting balance $(\varphi_{eq}, -\partial F/\partial\varphi)$.
fn start_balance<M: RollModel>(model: &M) -> Result<(f64, Balance), AsymptoticError> {
    let phi_eq = offset_equilibrium(model)?;
    let k0 = linear_stiffness(model, phi_eq)?;
    if k0.is_nan() || k0 <= 0.0 {
        return Err(AsymptoticError::OmegaSquaredNotPositive { omega_squared: k0 });
    }
    Ok((phi_eq, Balance { m: phi_eq, w: k0 }))
}

/// The first-order averaged rates of `model` at amplitude `a` (rad, in $(0, \pi]$): $\dot a$,
/// $\omega(a)$ and the cycle centre $m(a)$ (docs/theory.md §2.1; see the [module docs](self)).
///
/// Errors: no equilibrium, non-positive stiffness, a non-finite model value, or a balance that
/// did not converge.
pub fn averaged_rates<M: RollModel>(model: &M, a: f64) -> Result<AveragedRates, AsymptoticError> {
    check_amplitude("a", a, 0.0)?;
    let (_, start) = start_balance(model)?;
    let (st, a_dot) = solve_balance(model, a, start)?;
    Ok(AveragedRates {
        amplitude: a,
        amplitude_rate: a_dot,
        omega: st.w.sqrt(),
        phi_mean: st.m,
    })
}

/// Every limit cycle of `model` with amplitude in $(0, a_{max}]$ by first-order averaging
/// (docs/theory.md §2.1), sorted by amplitude; empty if there is none.
///
/// Covers any [`RollModel`]: Eq. 5 with $L_0 \ne 0$ (offset equilibrium) or the exact
/// kinematics, and the polynomial models (an amplitude-dependent frequency from $\varphi^3$ or
/// $\varphi\dot\varphi^2$). For Eq. 5 with $L_0 = 0$ the result equals the closed form of
/// [`crate::closed_form::limit_cycle`] to rounding.
///
/// `a_max` is in rad, in $(10^{-6}, \pi]$ (e.g. $\pi/2$). Errors: [`AsymptoticError::InvalidInput`]
/// for `a_max`; [`AsymptoticError::NoEquilibrium`]; [`AsymptoticError::OmegaSquaredNotPositive`]
/// (no restoring stiffness at the equilibrium); [`AsymptoticError::EquivalentStiffnessNotPositive`]
/// (the oscillation ceases to exist below `a_max`: reduce it); [`AsymptoticError::NotConverged`];
/// [`AsymptoticError::NonFiniteModel`].
pub fn limit_cycles<M: RollModel>(model: &M, a_max: f64) -> Result<Vec<AveragedCycle>, AsymptoticError> {
    check_amplitude("a_max", a_max, MIN_AMPLITUDE)?;
    let (phi_eq, mut st) = start_balance(model)?;

    let intervals = ((a_max / MIN_AMPLITUDE).log10() * GRID_POINTS_PER_DECADE)
        .ceil()
        .max(8.0) as usize;
    let ratio = (a_max / MIN_AMPLITUDE).powf(1.0 / intervals as f64);
    let mut grid = Vec::with_capacity(intervals + 1);
    for i in 0..=intervals {
        let a = if i == intervals {
            a_max
        } else {
            MIN_AMPLITUDE * ratio.powi(i as i32)
        };
        let (next, a_dot) = solve_balance(model, a, st)?;
        st = next;
        grid.push((a, a_dot / a, st));
    }

    let mut roots = Vec::new();
    for (i, &(a, r, s)) in grid.iter().enumerate() {
        if r == 0.0 {
            roots.push((a, s));
        }
        if let Some(&(b, rb, _)) = grid.get(i + 1)
            && r * rb < 0.0
        {
            let mut warm = s;
            let mut ratio_fn = |x: f64| {
                let (next, a_dot) = solve_balance(model, x, warm)?;
                warm = next;
                Ok(a_dot / x)
            };
            let root = brent(&mut ratio_fn, a, b, r, rb, "amplitude root")?;
            roots.push((root, warm));
        }
    }

    let mut cycles = Vec::with_capacity(roots.len());
    for (amplitude, warm) in roots {
        let (at_root, _) = solve_balance(model, amplitude, warm)?;
        let h = SLOPE_STEP * amplitude;
        let (_, up) = solve_balance(model, amplitude + h, at_root)?;
        let (_, down) = solve_balance(model, amplitude - h, at_root)?;
        let growth_rate = (up - down) / (2.0 * h);
        let omega = at_root.w.sqrt();
        cycles.push(AveragedCycle {
            amplitude,
            omega,
            period: TAU / omega,
            phi_eq,
            phi_mean: at_root.m,
            stability: CycleStability::from_growth_rate(growth_rate),
            growth_rate,
        });
    }
    Ok(cycles)
}

/// Brent's method (van Wijngaarden–Dekker–Brent) on a bracket `[lo, hi]` with
/// `f(lo)·f(hi) < 0`, to $4\epsilon_{mach}|x|$. The bracket is kept at every step, so a noisy
/// $f$ still converges to one of its sign changes.
fn brent(
    f: &mut impl FnMut(f64) -> Result<f64, AsymptoticError>,
    lo: f64,
    hi: f64,
    f_lo: f64,
    f_hi: f64,
    stage: &'static str,
) -> Result<f64, AsymptoticError> {
    let (mut a, mut b, mut fa, mut fb) = (lo, hi, f_lo, f_hi);
    let (mut c, mut fc) = (b, fb);
    let (mut d, mut e) = (b - a, b - a);
    for _ in 0..MAX_BRENT_ITERATIONS {
        if (fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0) {
            (c, fc) = (a, fa);
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            (a, b, c) = (b, c, b);
            (fa, fb, fc) = (fb, fc, fb);
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * f64::MIN_POSITIVE;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            // Inverse quadratic interpolation (secant when only two points are distinct).
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * xm * s, 1.0 - s)
            } else {
                let (qa, r) = (fa / fc, fb / fc);
                (
                    s * (2.0 * xm * qa * (qa - r) - (b - a) * (r - 1.0)),
                    (qa - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            if 2.0 * p < (3.0 * xm * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        (a, fa) = (b, fb);
        b += if d.abs() > tol { d } else { tol.copysign(xm) };
        fb = f(b)?;
    }
    Err(AsymptoticError::NotConverged {
        stage,
        amplitude: b,
        iterations: MAX_BRENT_ITERATIONS,
        residual: fb.abs(),
    })
}
