//! The pictures behind one limit cycle (paper Figs. 3–4, docs/theory.md §5.8–5.9): the $C_l$–φ loop
//! from the theory and from the simulated cycle, the time history, and the phase portrait with
//! the average ellipse of Eq. 23.
//!
//! The rolling moment along a motion is Eq. 2–3 with the derivatives of the converged average
//! condition, $C_{l_0}$ omitted as in the paper's figures:
//!
//! $$C_l = C_{l_\beta}\beta + (C_{l_{p0}} + C_{l_{p\beta}}|\beta| + C_{l_{pp}}|\bar p|)\,\bar p
//!   + C_{l_r}\bar r,\qquad \bar p = \frac{pb}{2V},\ \bar r = \frac{rb}{2V},\ r = \dot\psi\cos\alpha_s$$
//!
//! (the last term and the free β only in 3-DOF; 1-DOF has $\beta = \varphi\sin\alpha_s$, Eq. 4).
//! The theory loop follows the first-harmonic cycle $\varphi = A\cos\theta$ (3-DOF:
//! $\beta = GA\cos(\theta + \epsilon)$, $\psi = HA\cos(\theta + \delta)$); the simulated loop
//! is the last full cycle of the time-domain solution of the same equations of motion.
//!
//! The average ellipse (Eq. 23) is $\varphi^2 + \dot\varphi^2/\Omega^2 = A^2/4$; its two
//! average points are $(A/2, 0)$ and $(0, \Omega A/2)$ (Eqs. 24–25).

use serde::Serialize;
use std::f64::consts::TAU;
use wingrock_asymptotic::{RollLoop, roll_moment_loop, sampled_roll_loop};
use wingrock_dynamics::{
    Case, Derivatives, Dopri5, DynamicsError, Eq5Roll, IntegratorOptions, Kinematics, LimitCycleMeasurement, OdeSystem,
    RollModel, SimOptions, ThreeDof, simulate_3dof, simulate_roll,
};
use wingrock_solver::{Dof, LimitCycle};

use crate::error::SweepError;
use crate::spec::DetailOptions;

/// Sampled states of a simulation, in time order.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct TimeHistory {
    /// Time, s.
    pub time: Vec<f64>,
    /// Bank angle φ, rad.
    pub phi: Vec<f64>,
    /// Roll rate φ̇, rad/s.
    pub phi_dot: Vec<f64>,
    /// Sideslip β, rad (1-DOF: $\varphi\sin\alpha_s$ of Eq. 4).
    pub beta: Vec<f64>,
    /// $C_l$ of Eq. 2–3 at each sample ($C_{l_0}$ omitted).
    pub cl: Vec<f64>,
}

/// The average ellipse of Eq. 23: semi-axes $A/2$ (rad) and $\Omega A/2$ (rad/s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AverageEllipse {
    /// $\varphi_{ave} = A/2$, rad (Eq. 24).
    pub phi: f64,
    /// $\dot\varphi_{ave} = \Omega A/2$, rad/s (Eq. 25 times 2V/b).
    pub phi_dot: f64,
}

impl AverageEllipse {
    /// `n` points around the ellipse (closed: the last repeats the first), (φ, φ̇).
    pub fn points(&self, n: usize) -> Vec<(f64, f64)> {
        let n = n.max(3);
        (0..n)
            .map(|k| {
                let t = TAU * k as f64 / (n - 1) as f64;
                (self.phi * t.cos(), self.phi_dot * t.sin())
            })
            .collect()
    }
}

/// The detail of one converged limit cycle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CycleDetail {
    /// Index of the configuration.
    pub configuration: usize,
    /// Index of the flight condition.
    pub flight: usize,
    /// Angle of attack, rad.
    pub alpha: f64,
    /// Model.
    pub dof: Dof,
    /// The theory's cycle.
    pub cycle: LimitCycle,
    /// The derivatives it was computed from (the converged average condition).
    pub derivatives: Derivatives,
    /// The loop along the first-harmonic cycle.
    pub theory_loop: RollLoop,
    /// The loop of the last simulated cycle; `None` if the simulation has no full cycle
    /// (it decayed or diverged).
    pub simulated_loop: Option<RollLoop>,
    /// What the simulation settled to.
    pub simulation: LimitCycleMeasurement,
    /// The whole simulated run, uniformly sampled.
    pub history: TimeHistory,
    /// The last cycles, finely sampled (phase portrait).
    pub last_cycles: TimeHistory,
    /// Eq. 23.
    pub ellipse: AverageEllipse,
}

/// What the loops need of a case: the Eq. 2–3 rolling moment in the state.
#[derive(Debug, Clone, Copy)]
struct RollingMoment {
    d: Derivatives,
    half_span_over_speed: f64,
    cos_alpha: f64,
}

impl RollingMoment {
    fn new(case: &Case) -> Self {
        Self {
            d: case.derivatives,
            half_span_over_speed: case.reference.span / (2.0 * case.flight.speed),
            cos_alpha: case.flight.alpha_s.cos(),
        }
    }

    /// $C_l(\beta, \dot\varphi, \dot\psi)$, $C_{l_0}$ omitted.
    fn cl(&self, beta: f64, phi_dot: f64, psi_dot: f64) -> f64 {
        let d = &self.d;
        let pbar = phi_dot * self.half_span_over_speed;
        let rbar = psi_dot * self.cos_alpha * self.half_span_over_speed;
        d.cl_beta * beta + (d.cl_p0 + d.cl_pbeta * beta.abs() + d.cl_pp * pbar.abs()) * pbar + d.cl_r * rbar
    }
}

/// Compute the detail of `cycle`, a limit cycle of `case` (rad, rad/s).
pub fn cycle_detail(
    case: &Case,
    cycle: &LimitCycle,
    dof: Dof,
    kinematics: Kinematics,
    options: &DetailOptions,
) -> Result<CycleDetailParts, SweepError> {
    let rm = RollingMoment::new(case);
    let s = case.flight.alpha_s.sin();
    let sim_options = SimOptions::default();
    let (theory_loop, simulation, history, last_cycles) = match dof {
        Dof::One => {
            let model = Eq5Roll::from_case(case, kinematics);
            let theory = roll_moment_loop(case, cycle.amplitude, cycle.omega, options.loop_points)?;
            let m = simulate_roll(&model, options.phi0, 0.0, &sim_options)?;
            let system = |_t: f64, y: &[f64; 2]| [y[1], model.phi_ddot(y[0], y[1])];
            let beta_of = |y: &[f64; 2]| match kinematics {
                Kinematics::Paper => s * y[0],
                Kinematics::Exact => (s * y[0].sin()).asin(),
            };
            let sample = |y: &[f64; 2]| {
                let beta = beta_of(y);
                (y[0], y[1], beta, rm.cl(beta, y[1], 0.0))
            };
            let (h, last) = sample_run(&system, [options.phi0, 0.0], &m, cycle.period, options, sample)?;
            (theory, m, h, last)
        }
        Dof::Three => {
            let model = ThreeDof::from_case(case, kinematics);
            let theory = three_dof_loop(&rm, cycle, options.loop_points);
            let y0 = [0.0, options.phi0, 0.0, 0.0, 0.0];
            let m = simulate_3dof(&model, y0, &sim_options)?;
            let system = |_t: f64, y: &[f64; 5]| model.rhs(y);
            let sample = |y: &[f64; 5]| (y[1], y[2], y[0], rm.cl(y[0], y[2], y[4]));
            let (h, last) = sample_run(&system, y0, &m, cycle.period, options, sample)?;
            (theory, m, h, last)
        }
    };
    let simulated_loop = sampled_roll_loop(&last_cycles.phi, &last_cycles.cl).ok();
    Ok(CycleDetailParts {
        theory_loop,
        simulated_loop,
        simulation,
        history,
        last_cycles,
        ellipse: AverageEllipse {
            phi: 0.5 * cycle.amplitude,
            phi_dot: 0.5 * cycle.omega * cycle.amplitude,
        },
    })
}

/// The parts of a [`CycleDetail`] that [`cycle_detail`] computes.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleDetailParts {
    /// See [`CycleDetail::theory_loop`].
    pub theory_loop: RollLoop,
    /// See [`CycleDetail::simulated_loop`].
    pub simulated_loop: Option<RollLoop>,
    /// See [`CycleDetail::simulation`].
    pub simulation: LimitCycleMeasurement,
    /// See [`CycleDetail::history`].
    pub history: TimeHistory,
    /// See [`CycleDetail::last_cycles`].
    pub last_cycles: TimeHistory,
    /// See [`CycleDetail::ellipse`].
    pub ellipse: AverageEllipse,
}

/// The 3-DOF theory loop along $\varphi = A\cos\theta$, $\beta = GA\cos(\theta + \epsilon)$,
/// $\psi = HA\cos(\theta + \delta)$ (docs/theory.md §2.5 mode shapes), with the trapezoidal net work.
fn three_dof_loop(rm: &RollingMoment, c: &LimitCycle, n: usize) -> RollLoop {
    let a = c.amplitude;
    let mut phi = Vec::with_capacity(n);
    let mut cl = Vec::with_capacity(n);
    for k in 0..n {
        let t = TAU * k as f64 / (n - 1) as f64;
        let beta = c.g * a * (t + c.beta_phase).cos();
        let phi_dot = -a * c.omega * t.sin();
        let psi_dot = -c.h * a * c.omega * (t + c.psi_phase).sin();
        phi.push(a * t.cos());
        cl.push(rm.cl(beta, phi_dot, psi_dot));
    }
    let net_work = phi
        .windows(2)
        .zip(cl.windows(2))
        .map(|(p, q)| 0.5 * (q[0] + q[1]) * (p[1] - p[0]))
        .sum();
    RollLoop { phi, cl, net_work }
}

/// Re-integrate the simulated run and sample it: uniformly over the whole run, and finely over
/// its last cycles. `sample` maps a state to (φ, φ̇, β, C_l).
fn sample_run<S: OdeSystem<N>, const N: usize>(
    system: &S,
    y0: [f64; N],
    m: &LimitCycleMeasurement,
    theory_period: f64,
    o: &DetailOptions,
    sample: impl Fn(&[f64; N]) -> (f64, f64, f64, f64),
) -> Result<(TimeHistory, TimeHistory), DynamicsError> {
    let total = m.time;
    let period = m.period.filter(|p| p.is_finite() && *p > 0.0).unwrap_or(theory_period);
    let n_hist = ((total / (period / 60.0)).ceil() as usize + 1).clamp(2, o.history_points);
    let hist_times: Vec<f64> = (0..n_hist).map(|k| total * k as f64 / (n_hist - 1) as f64).collect();
    let span = (o.last_cycles as f64 * period).min(total);
    let n_last = o.points_per_period * o.last_cycles + 1;
    let last_times: Vec<f64> = (0..n_last)
        .map(|k| total - span + span * k as f64 / (n_last - 1) as f64)
        .collect();
    // The simulation's own tolerances, so that the samples follow the measured run.
    let sim = SimOptions::default();
    let opts = IntegratorOptions {
        rtol: sim.rtol,
        atol: sim.atol,
        ..IntegratorOptions::default()
    };
    let mut solver = Dopri5::new(system, 0.0, y0, opts)?;
    let mut hist = TimeHistory::default();
    let mut last = TimeHistory::default();
    let (mut i, mut j) = (0, 0);
    let push = |h: &mut TimeHistory, t: f64, y: &[f64; N]| {
        let (phi, phi_dot, beta, cl) = sample(y);
        h.time.push(t);
        h.phi.push(phi);
        h.phi_dot.push(phi_dot);
        h.beta.push(beta);
        h.cl.push(cl);
    };
    while hist_times[0] == 0.0 && i == 0 {
        push(&mut hist, 0.0, &y0);
        i = 1;
    }
    if span == total {
        push(&mut last, 0.0, &y0);
        j = 1;
    }
    while i < n_hist || j < n_last {
        let step = *solver.step_until(total)?;
        let t1 = step.t1();
        while i < n_hist && hist_times[i] <= t1 {
            push(&mut hist, hist_times[i], &step.eval(hist_times[i]));
            i += 1;
        }
        while j < n_last && last_times[j] <= t1 {
            push(&mut last, last_times[j], &step.eval(last_times[j]));
            j += 1;
        }
        if t1 >= total {
            break;
        }
    }
    Ok((hist, last))
}
