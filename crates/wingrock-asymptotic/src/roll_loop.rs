//! The rolling-moment hysteresis loop $C_l(\varphi)$ over one cycle (paper Figs. 3–4,
//! docs/theory.md §5.8) and its net work.
//!
//! Along the first-order cycle $\varphi = A\cos\theta$, $\dot\varphi = -A\Omega\sin\theta$
//! (with $\beta = \varphi\sin\alpha_s$, $\bar p = \dot\varphi b/2V$) the rolling moment of
//! Eqs. 2–3, without $C_{l_0}$ as in the paper's figures, is
//!
//! $$C_l(\theta) = C_{l_\beta}\beta + (C_{l_{p0}} + C_{l_{p\beta}}|\beta| + C_{l_{pp}}|\bar p|)\,\bar p.$$
//!
//! Plotted against $\varphi$ it is a figure-eight: the inner lobes (small $|\varphi|$, where
//! $C_{l_{p0}} > 0$ dominates) feed energy, the outer ones dissipate it. The net work per cycle,
//!
//! $$W = \oint C_l\,d\varphi = -A\int_0^{2\pi}C_l(\theta)\sin\theta\,d\theta
//!     = \frac{2\pi\Omega I_{xx}}{\bar qSb}\,A\,\dot a(A),$$
//!
//! is positive when the aerodynamics feed the motion and vanishes exactly at the limit-cycle
//! amplitude of Eq. 9 (docs/theory.md §2.1 energy form). $C_{l_0}$ would add $\oint C_{l_0}\,d\varphi = 0$.

use crate::closed_form::check_case;
use crate::error::{AsymptoticError, positive};
use crate::quadrature::{cycle_breaks, integrate_pieces};
use serde::Serialize;
use std::f64::consts::TAU;
use wingrock_dynamics::Case;

/// The paper's 1-DOF rolling moment (Eqs. 2–4) as a function of the roll state, with
/// $C_{l_0}$ omitted (Figs. 3–4): $C_l = C_{l_\beta}\beta + (C_{l_{p0}} + C_{l_{p\beta}}|\beta|
/// + C_{l_{pp}}|\bar p|)\bar p$, $\beta = \varphi\sin\alpha_s$, $\bar p = \dot\varphi\,b/2V$.
///
/// Use it to turn a simulated $(\varphi, \dot\varphi)$ history into the $C_l$ samples of
/// [`sampled_roll_loop`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollMomentCoefficient {
    /// $C_{l_\beta}$, per rad.
    pub cl_beta: f64,
    /// $C_{l_{p0}}$, per unit $\bar p$.
    pub cl_p0: f64,
    /// $C_{l_{p\beta}}$, per rad per unit $\bar p$.
    pub cl_pbeta: f64,
    /// $C_{l_{pp}}$, per unit $\bar p^2$.
    pub cl_pp: f64,
    /// $s = \sin\alpha_s$.
    pub sin_alpha: f64,
    /// $b/2V$, s (turns $\dot\varphi$ in rad/s into $\bar p$).
    pub half_span_over_speed: f64,
}

impl RollMomentCoefficient {
    /// The coefficients of `case`, after validating the case.
    pub fn from_case(case: &Case) -> Result<Self, AsymptoticError> {
        check_case(case)?;
        let d = &case.derivatives;
        Ok(Self {
            cl_beta: d.cl_beta,
            cl_p0: d.cl_p0,
            cl_pbeta: d.cl_pbeta,
            cl_pp: d.cl_pp,
            sin_alpha: case.flight.alpha_s.sin(),
            half_span_over_speed: case.reference.span / (2.0 * case.flight.speed),
        })
    }

    /// $C_l(\varphi, \dot\varphi)$ ($\varphi$ in rad, $\dot\varphi$ in rad/s), $C_{l_0}$ omitted.
    pub fn cl(&self, phi: f64, phi_dot: f64) -> f64 {
        let beta = phi * self.sin_alpha;
        let pbar = phi_dot * self.half_span_over_speed;
        self.cl_beta * beta + (self.cl_p0 + self.cl_pbeta * beta.abs() + self.cl_pp * pbar.abs()) * pbar
    }
}

/// One $C_l$–$\varphi$ loop: the samples to draw and the net work.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollLoop {
    /// Roll angle samples, rad, in time order; the first and last points close the loop.
    pub phi: Vec<f64>,
    /// Rolling-moment coefficient at each sample ($C_{l_0}$ omitted).
    pub cl: Vec<f64>,
    /// $\oint C_l\,d\varphi$ over the cycle in the direction of time, rad (per unit $C_l$);
    /// $> 0$: the aerodynamics feed the oscillation.
    pub net_work: f64,
}

fn check_cycle(amplitude: f64, omega: f64) -> Result<(), AsymptoticError> {
    positive("amplitude", amplitude)?;
    positive("omega", omega)?;
    Ok(())
}

/// The net work $\oint C_l\,d\varphi = -A\int_0^{2\pi}C_l(\theta)\sin\theta\,d\theta$ of the
/// cycle $\varphi = A\cos\theta$, $\dot\varphi = -A\Omega\sin\theta$ (docs/theory.md §5.8), by 16-node
/// Gauss–Legendre quadrature on the quarters (where the $|\cdot|$ kinks are), which is exact to
/// rounding for this integrand. `amplitude` in rad, `omega` in rad/s.
pub fn net_roll_work(case: &Case, amplitude: f64, omega: f64) -> Result<f64, AsymptoticError> {
    check_cycle(amplitude, omega)?;
    let cl = RollMomentCoefficient::from_case(case)?;
    net_work(&cl, amplitude, omega)
}

fn net_work(cl: &RollMomentCoefficient, a: f64, omega: f64) -> Result<f64, AsymptoticError> {
    let [w] = integrate_pieces(&cycle_breaks(0.0, a), |theta| {
        let (s, c) = theta.sin_cos();
        Ok([-a * s * cl.cl(a * c, -a * omega * s)])
    })?;
    Ok(w)
}

/// The $C_l$–$\varphi$ loop of Figs. 3–4 (docs/theory.md §5.8) along $\varphi = A\cos\theta$,
/// $\dot\varphi = -A\Omega\sin\theta$, sampled at $\theta_k = 2\pi k/(n-1)$, $k = 0..n-1$
/// (`n_points` ≥ 3; the last point repeats the first), with the net work of
/// [`net_roll_work`]. `amplitude` in rad, `omega` in rad/s.
///
/// At the Eq. 9 amplitude and frequency of the case the net work is zero.
pub fn roll_moment_loop(case: &Case, amplitude: f64, omega: f64, n_points: usize) -> Result<RollLoop, AsymptoticError> {
    check_cycle(amplitude, omega)?;
    if n_points < 3 {
        return Err(AsymptoticError::InvalidInput {
            field: "n_points",
            value: n_points as f64,
            expected: "at least 3 samples",
        });
    }
    let coefficient = RollMomentCoefficient::from_case(case)?;
    let mut phi = Vec::with_capacity(n_points);
    let mut cl = Vec::with_capacity(n_points);
    for k in 0..n_points {
        let theta = TAU * k as f64 / (n_points - 1) as f64;
        let (s, c) = theta.sin_cos();
        let (p, pd) = (amplitude * c, -amplitude * omega * s);
        phi.push(p);
        cl.push(coefficient.cl(p, pd));
    }
    Ok(RollLoop {
        phi,
        cl,
        net_work: net_work(&coefficient, amplitude, omega)?,
    })
}

/// Upward crossings of `level`: indices `i` with `phi[i] < level <= phi[i+1]`.
fn upward_crossings(phi: &[f64], level: f64) -> Vec<usize> {
    phi.windows(2)
        .enumerate()
        .filter(|(_, w)| w[0] < level && w[1] >= level)
        .map(|(i, _)| i)
        .collect()
}

/// The mid-level $(\max + \min)/2$ of some samples, rad.
fn mid_level(phi: &[f64]) -> f64 {
    let (lo, hi) = phi
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &p| (l.min(p), h.max(p)));
    0.5 * (lo + hi)
}

/// The $C_l$–$\varphi$ loop of the **last full cycle** of a sampled history (e.g. a simulated
/// limit cycle; docs/theory.md §5.8: "also offer the loop from the simulated limit cycle").
///
/// `phi` (rad) and `cl` are samples in time order, of equal length ≥ 3. The cycle runs between
/// the last two upward crossings of the mid-level $(\max\varphi + \min\varphi)/2$ of that cycle
/// (first estimated on the second half of the history, then on the cycle itself), with the end
/// points linearly interpolated onto the level, so the loop closes in $\varphi$. The net work
/// $\oint C_l\,d\varphi$ is the trapezoidal sum over the samples (second order in the sample
/// spacing). Errors: [`AsymptoticError::InvalidInput`], [`AsymptoticError::NoFullCycle`].
pub fn sampled_roll_loop(phi: &[f64], cl: &[f64]) -> Result<RollLoop, AsymptoticError> {
    if phi.len() != cl.len() {
        return Err(AsymptoticError::InvalidInput {
            field: "cl.len()",
            value: cl.len() as f64,
            expected: "as many C_l samples as phi samples",
        });
    }
    for (&p, &c) in phi.iter().zip(cl) {
        crate::error::finite("phi sample", p)?;
        crate::error::finite("cl sample", c)?;
    }
    let n = phi.len();
    let no_cycle = |crossings| AsymptoticError::NoFullCycle { samples: n, crossings };
    if n < 3 {
        return Err(no_cycle(0));
    }
    let last_two = |level: f64| {
        let crossings = upward_crossings(phi, level);
        match crossings.as_slice() {
            [.., i1, i2] => Ok((*i1, *i2)),
            _ => Err(no_cycle(crossings.len())),
        }
    };
    let (first, last) = last_two(mid_level(&phi[n / 2..]))?;
    // Re-centre on the cycle itself: a transient in the second half biases the first level.
    let level = mid_level(&phi[first..=last + 1]);
    let (i1, i2) = last_two(level)?;

    let at_level = |i: usize| {
        let t = (level - phi[i]) / (phi[i + 1] - phi[i]);
        cl[i] + t * (cl[i + 1] - cl[i])
    };
    let mut loop_phi = Vec::with_capacity(i2 - i1 + 2);
    let mut loop_cl = Vec::with_capacity(i2 - i1 + 2);
    loop_phi.push(level);
    loop_cl.push(at_level(i1));
    loop_phi.extend_from_slice(&phi[i1 + 1..=i2]);
    loop_cl.extend_from_slice(&cl[i1 + 1..=i2]);
    loop_phi.push(level);
    loop_cl.push(at_level(i2));

    let net_work = loop_phi
        .windows(2)
        .zip(loop_cl.windows(2))
        .map(|(p, c)| 0.5 * (c[0] + c[1]) * (p[1] - p[0]))
        .sum();
    Ok(RollLoop {
        phi: loop_phi,
        cl: loop_cl,
        net_work,
    })
}
