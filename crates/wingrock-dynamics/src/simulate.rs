//! Time-domain simulation to a settled state, and measurement of the limit cycle (docs/theory.md §5.5).
//!
//! The equations of motion are integrated with [`crate::integrate::Dopri5`] and measured cycle by
//! cycle on the dense output.
//!
//! **Cycles.** Peaks and troughs of the roll angle are the events $\dot\varphi = 0$ (falling:
//! a maximum, rising: a minimum), located on each step's interpolant. A **cycle** runs from one
//! counted maximum to the next, so no reference level has to be known in advance: the count
//! is unaffected by a mean roll angle that moves ($L_0 \ne 0$, gravity through
//! $\bar Y_\varphi\varphi$ in Eq. 12, a decaying non-oscillatory mode) or by an amplitude that
//! changes quickly at the start. A maximum is counted unless its rise from the preceding
//! minimum is below [`RIPPLE_FRACTION`] $= 0.1$ of the preceding fall (max → min): such an
//! extremum pair is a ripple inside one half-swing (a second harmonic up to ≈ 45 % of the
//! first makes one, with rise/fall ≤ 0.1), not a new cycle. The comparison uses the latest
//! extrema whether counted or not, so it adapts at once to a drifting mean; an oscillation
//! that loses more than 90 % per half-swing (damping ratio above ≈ 0.6) is left to the rest
//! test below.
//!
//! A cycle's amplitude for the settling test is its half range
//! $(\varphi_{max} - \varphi_{min})/2$ (both opening and closing maxima included), its period
//! the time between its maxima. The final cycle is Fourier-analysed: mean, first harmonic and
//! the $\beta/\varphi$ and $\psi/\varphi$ ratios from $\int X\cos\omega t$, $\int X\sin\omega t$
//! by 8-point Gauss–Legendre quadrature on each step's interpolant ($\psi$ minus its linear
//! drift). On a periodic orbit any window of one period gives the same mean, harmonic
//! magnitudes and ratios, so starting it at a peak costs nothing.
//!
//! **Settling.** Near an attracting cycle the transient decays geometrically, by a factor
//! $r = e^{F'(A) T}$ per cycle ($F'(A) = -L_{p0}/2$ for Eq. 5). With $d_k$ the change of a
//! cycle quantity between cycles $k-1$ and $k$, the change still to come is
//! $\sum_{j>k} d_j \approx |d_k|\, r/(1 - r)$ (Aitken / geometric extrapolation). The run
//! stops when that estimate, with $r$ the largest of the recent ratios $|d_k/d_{k-1}|$ of the
//! amplitude and period sequences, is below `settle_tol` relative for **both** amplitude and
//! period on two consecutive cycles. Differences below the integration noise
//! ($100\,(r_{tol}|x| + a_{tol})$) count as zero.
//!
//! **Verdicts** (and the [`StopReason`] of every run).
//! * [`Verdict::Diverges`] ([`StopReason::DivergenceBound`]): $|\varphi| > $ [`DIVERGENCE_ROLL`]
//!   $= 2\pi$ (a full revolution) or, in 3-DOF, $|\beta| > $ [`DIVERGENCE_SIDESLIP`] $= \pi/2$.
//!   The roll bound is generous because Eq. 5 with Paper kinematics is a polynomial model whose
//!   cycles may exceed π/2 (the "pure |p|" sweep of docs/theory.md §4.1 has A = 2.86 rad); the linear models
//!   otherwise grow without bound.
//! * [`Verdict::Decays`], settled, when either
//!   - the cycle amplitude has fallen monotonically (three cycles) below [`DECAY_FRACTION`]
//!     $= 10^{-6}$ of the largest amplitude or half-swing seen
//!     ([`StopReason::AmplitudeDecayed`]), or
//!   - every rate $\dot y_i$ (of $\varphi, \dot\varphi$; in 3-DOF of $\beta, \varphi, p,
//!     \dot\psi$, not of $\psi$, which may keep turning) is below [`REST_FRACTION`]
//!     $= 10^{-7}$ of its largest value ([`StopReason::AtRest`]). Near a stable equilibrium
//!     the rates decay as $e^{\sigma t}$, so this is seven decades of sustained decay, with or
//!     without oscillation (over-damped motion, a decaying drift, a start at an equilibrium);
//!     no cycle count is needed. In an oscillation $\dot\varphi$ and $\ddot\varphi$ are in
//!     quadrature and cannot both be small, so the test cannot fire at a turning point. The
//!     fraction is raised above the integrator's noise floor for small motions (see
//!     `REST_NOISE_FACTOR` in the source), so the test is reached in finite time: the old
//!     fraction $10^{-9}$ lay below that floor at the default tolerances.
//! * [`Verdict::LimitCycle`] ([`StopReason::Settled`]): amplitude and period settled, **and**
//!   the evidence holds: the last cycle's half range is at least [`amplitude_floor`]
//!   ($100\,a_{tol}/\text{settle\_tol}$, 1e-4 rad at the defaults: below it the settling test
//!   cannot tell a settled cycle from integration noise) and its period is finite and positive.
//!   A settled run without that evidence is [`Verdict::Unresolved`].
//!
//! **Budgets** (docs/budgets.md). Simulated time and cycles do not bound work: a stiff case takes
//! arbitrarily many steps per second. Every run therefore also stops on
//! [`SimOptions::max_steps`] ([`StopReason::StepBudget`], default [`DEFAULT_MAX_STEPS`]), on an
//! optional wall-clock [`SimOptions::max_wall`] ([`StopReason::WallBudget`]), and after
//! [`STIFF_STEPS_MAX`] consecutive steps at DOPRI5's stability limit (the `dopri5.f` stiffness
//! test, [`StopReason::Stiff`]).
//!
//! A run that stops before a verdict (`max_cycles`, `max_time`, a budget, stiffness) has
//! `settled = false`. Its verdict needs evidence too: with cycles, [`Verdict::Decays`] if the
//! last amplitudes extrapolate geometrically to below a tenth of the last one, or if the last
//! cycle is below [`amplitude_floor`] and at most [`NOISE_DECAY_FRACTION`] of the largest
//! amplitude seen (it decayed into the noise floor, where neither decay test can fire), else
//! [`Verdict::Unresolved`] (an unsettled amplitude is no evidence of a cycle); without any
//! cycle (a creep), [`Verdict::Decays`] if every rate has fallen to [`NOISE_DECAY_FRACTION`]
//! of its largest value (a decade: an oscillation cannot do that, its rate and acceleration are
//! in quadrature). Otherwise the direction of a creep counts as evidence only after
//! [`CREEP_PERIODS`] would-be periods $2\pi T_0$, $T_0 = \sqrt{|\varphi_0/\ddot\varphi_0|}$ (the
//! period of a linear oscillator released from rest at $\varphi_0$), in which an oscillation
//! would have completed its cycles: then [`Verdict::Decays`] if every rate has fallen from its
//! largest value, [`Verdict::Diverges`] if one is still at it. A run stopped earlier (inside its
//! first swing) is [`Verdict::Unresolved`].

use crate::eom::{RollModel, ThreeDof};
use crate::error::{DynamicsError, finite, positive};
use crate::integrate::{Crossing, DenseStep, Dopri5, Event, IntegratorOptions, OdeSystem, find_crossings};
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, TAU};
use std::time::{Duration, Instant};

/// Options of [`simulate_roll`] and [`simulate_3dof`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimOptions {
    /// Relative tolerance of the integrator's local error test.
    pub rtol: f64,
    /// Absolute tolerance of the integrator (rad, rad/s).
    pub atol: f64,
    /// Relative change of amplitude and period still to come below which the run stops.
    pub settle_tol: f64,
    /// Stop (unsettled, [`StopReason::MaxCycles`]) after this many complete cycles.
    pub max_cycles: usize,
    /// Stop (unsettled, [`StopReason::MaxTime`]) after this much simulated time, s.
    pub max_time: f64,
    /// Work budget: stop ([`StopReason::StepBudget`]) after this many integrator steps
    /// (accepted + rejected). Simulated time and cycles do not bound work on their own: a
    /// stiff case takes arbitrarily many steps per second of simulated time.
    pub max_steps: usize,
    /// Wall-clock budget of one run: stop ([`StopReason::WallBudget`]) when it is exceeded
    /// (checked every [`WALL_CHECK_STEPS`] steps). `None` (the default) keeps runs
    /// deterministic; the step budget bounds them anyway.
    pub max_wall: Option<Duration>,
}

/// Default [`SimOptions::max_steps`]: 20 000 cycles (the default `max_cycles`) at ~150 steps per
/// cycle (the default tolerances) is 3·10⁶ steps; 10⁷ leaves a factor 3 for tighter tolerances
/// (steps scale as rtol^{-1/5}: ×2.5 at rtol 1e-12). At ≈ 0.1–0.5 µs per step (1-DOF to 3-DOF,
/// release build) that is a few seconds at most.
pub const DEFAULT_MAX_STEPS: usize = 10_000_000;

/// The wall clock is read every this many steps (reading it costs about as much as a step).
pub const WALL_CHECK_STEPS: usize = 1024;

/// Consecutive accepted steps at DOPRI5's stability limit (the `dopri5.f` stiffness test,
/// [`crate::integrate::STIFFNESS_HLAMBDA`]) after which a run stops as
/// [`StopReason::Stiff`]. A cycle takes ~150 steps at the default tolerances and ~10³ at rtol
/// 1e-14; 10⁵ steps in a row whose size is set by a fast decaying mode, not by the accuracy of
/// the motion being measured, mean the explicit method would need orders of magnitude more
/// work than the measurement (issue 13: `Cl_p0 = -1e5` asks for ~10¹¹ steps). A motion that
/// settles or comes to rest earlier is unaffected.
pub const STIFF_STEPS_MAX: usize = 100_000;

impl Default for SimOptions {
    /// `rtol` 1e-10 keeps the per-cycle measurement noise (~1e-9 relative) far below
    /// `settle_tol` 1e-6. On a weakly attracting cycle the local errors of the last
    /// $1/(1 - e^{-L_{p0}T/2})$ cycles add up to a bias of ≈ 3000·rtol relative at
    /// $\varepsilon = L_{p0}/\Omega$ ≈ 0.02, so the measured amplitude and period lie within
    /// ≈ 1.3e-6 of the exact cycle (measured ≤ 1.1e-6 for ε from 0.01 to 1). 20 000 cycles cover
    /// ε down to about 1e-3: the transient needs $\approx \ln(10^6)/(\pi\varepsilon)$ cycles
    /// (440 at ε = 0.01). For reference values tighten both, e.g. rtol 1e-12 and settle_tol 1e-8.
    fn default() -> Self {
        Self {
            rtol: 1e-10,
            atol: 1e-12,
            settle_tol: 1e-6,
            max_cycles: 20_000,
            max_time: 1e6,
            max_steps: DEFAULT_MAX_STEPS,
            max_wall: None,
        }
    }
}

/// What the motion does in the long run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// The motion settles on (or is still approaching) a limit cycle.
    LimitCycle,
    /// The motion decays to an equilibrium.
    Decays,
    /// The motion grows beyond [`DIVERGENCE_ROLL`] (or [`DIVERGENCE_SIDESLIP`]).
    Diverges,
    /// No verdict has evidence: the run ended before amplitude and period settled (and the
    /// amplitudes do not extrapolate to zero), on a work budget or stiffness, or the settled
    /// amplitude is below [`LimitCycleMeasurement::amplitude_floor`]. The [`StopReason`] and
    /// the measured numbers say which.
    Unresolved,
}

/// Why a simulation ended (module docs, "Verdicts").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// Amplitude and period settled to `settle_tol`: a limit cycle.
    Settled,
    /// The cycle amplitude fell monotonically below [`DECAY_FRACTION`] of its largest value.
    AmplitudeDecayed,
    /// Every rate fell below [`DECAY_FRACTION`] of its largest value: the motion is at rest.
    AtRest,
    /// $|\varphi|$ exceeded [`DIVERGENCE_ROLL`] or $|\beta|$ exceeded [`DIVERGENCE_SIDESLIP`].
    DivergenceBound,
    /// `max_cycles` complete cycles before any of the above (unsettled).
    MaxCycles,
    /// `max_time` reached before any of the above (unsettled).
    MaxTime,
    /// [`SimOptions::max_steps`] integrator steps before any of the above (unsettled).
    StepBudget,
    /// [`SimOptions::max_wall`] exceeded before any of the above (unsettled).
    WallBudget,
    /// [`STIFF_STEPS_MAX`] consecutive steps at the explicit method's stability limit: the
    /// case is stiff (a fast decaying mode next to the slow motion), unsettled.
    Stiff,
}

/// A first-harmonic ratio $\hat X/\hat\varphi$ of a limit cycle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeRatio {
    /// $|\hat X|/|\hat\varphi|$ (rad/rad).
    pub magnitude: f64,
    /// $\arg(\hat X/\hat\varphi)$ in $(-\pi, \pi]$, rad; positive when $X$ leads $\varphi$.
    pub phase_rad: f64,
}

/// The measured last cycle of a simulation.
///
/// For [`Verdict::Decays`] and [`Verdict::Diverges`] the amplitude fields describe the last
/// complete cycle (0 when none completed) and are not limit-cycle amplitudes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LimitCycleMeasurement {
    /// The long-run behaviour.
    pub verdict: Verdict,
    /// `false` when the run ended (at `max_cycles`, `max_time`, a work budget or on
    /// stiffness) before reaching a verdict:
    /// amplitude and period settled to `settle_tol`, the motion decayed below
    /// [`DECAY_FRACTION`], or it crossed a divergence bound.
    pub settled: bool,
    /// Why the run ended.
    pub stop: StopReason,
    /// $\max|\varphi - \bar\varphi|$ over the last cycle, rad.
    pub amplitude_peak: f64,
    /// First-harmonic amplitude of $\varphi$ over the last cycle, rad.
    pub amplitude_first_harmonic: f64,
    /// Period from successive counted maxima of $\varphi$, s; `None` if no full cycle.
    pub period: Option<f64>,
    /// Mean roll angle $\bar\varphi$ over the last cycle (the final $\varphi$ if none), rad.
    pub phi_mean: f64,
    /// Complete cycles simulated.
    pub cycles: usize,
    /// Simulated time, s.
    pub time: f64,
    /// $\hat\beta/\hat\varphi$ of the last cycle (3-DOF only).
    pub beta_over_phi: Option<ModeRatio>,
    /// $\hat\psi/\hat\varphi$ of the last cycle, $\psi$ minus its linear drift (3-DOF only).
    pub psi_over_phi: Option<ModeRatio>,
    /// Integrator steps taken (accepted + rejected).
    pub steps: usize,
    /// The smallest half-range amplitude, rad, that a settled run reports as a
    /// [`Verdict::LimitCycle`]: [`amplitude_floor`] of the options.
    pub amplitude_floor: f64,
}

/// The amplitude floor of a limit-cycle verdict, rad: $100\,a_{tol}/\text{settle\_tol}$.
///
/// Cycle-to-cycle changes below the integration noise $100\,(r_{tol}|A| + a_{tol})$ count as
/// zero in the settling test (module docs, "Settling"), so an amplitude below
/// $100\,a_{tol}/\text{settle\_tol}$ can look settled to `settle_tol` on noise alone: its
/// settling is not evidence. At the defaults this is 1e-4 rad (0.0057°), far below any
/// wing-rock amplitude and far above the noise.
pub fn amplitude_floor(opts: &SimOptions) -> f64 {
    100.0 * opts.atol / opts.settle_tol
}

/// Roll angle beyond which the motion is declared divergent (a full revolution), rad.
pub const DIVERGENCE_ROLL: f64 = TAU;
/// Sideslip beyond which a 3-DOF motion is declared divergent, rad.
pub const DIVERGENCE_SIDESLIP: f64 = FRAC_PI_2;
/// Fraction of the largest amplitude below which a decaying motion is declared decayed.
pub const DECAY_FRACTION: f64 = 1e-6;
/// Every rate below this fraction of its largest value means the motion is at rest
/// ([`StopReason::AtRest`]). It is a decade below [`DECAY_FRACTION`], so that a decaying
/// oscillation whose cycles are counted is judged by its amplitude first.
pub const REST_FRACTION: f64 = 1e-7;
/// Near a stable equilibrium DOPRI5 does not follow the decay below a few tens of `atol`: the
/// step size grows to the stability limit and the state hovers there (measured on the 3-DOF
/// set D at the defaults: φ ≈ 2e-11 rad, rates ≈ 4e-9 of their largest values, i.e.
/// ≈ 350 `atol`/$X$ with $X$ the roll excursion). The rest fraction is raised to
/// `REST_NOISE_FACTOR`·`atol`/$X$ (≈ 30 times that floor) when this exceeds
/// [`REST_FRACTION`], so that the test is reached in finite time for small motions too.
const REST_NOISE_FACTOR: f64 = 1e4;
/// The rest fraction never exceeds this: at least four decades of decay mean rest.
const REST_FRACTION_MAX: f64 = 1e-4;
/// An unsettled run whose last cycle amplitude is below [`amplitude_floor`] and at most this
/// fraction of the largest amplitude seen is judged [`Verdict::Decays`]: a decade of decay into
/// the noise floor.
pub const NOISE_DECAY_FRACTION: f64 = 0.1;
/// A maximum whose rise from the preceding minimum is below this fraction of the preceding
/// fall is a ripple inside a half-swing, not the start of a new cycle (module docs, "Cycles").
pub const RIPPLE_FRACTION: f64 = 0.1;

/// Simulate a 1-DOF roll model from $(\varphi_0, \dot\varphi_0)$ (rad, rad/s) until its
/// amplitude and period settle, and measure the last cycle (see the [module docs](self)).
pub fn simulate_roll<M: RollModel>(
    model: &M,
    phi0: f64,
    phi_dot0: f64,
    opts: &SimOptions,
) -> Result<LimitCycleMeasurement, DynamicsError> {
    finite("phi0", phi0)?;
    finite("phi_dot0", phi_dot0)?;
    let sys = RollSystem(model);
    let ch = Channels {
        phi: 0,
        p: 1,
        beta: None,
        psi: None,
        rest: &[0, 1],
    };
    run(&sys, [phi0, phi_dot0], &ch, opts)
}

/// Simulate the 3-DOF model (Eqs. 12–14) from $y_0 = [\beta, \varphi, p, \psi, \dot\psi]$
/// until roll amplitude and period settle, and measure the last cycle, including the
/// $\beta/\varphi$ and $\psi/\varphi$ first-harmonic ratios.
pub fn simulate_3dof(
    model: &ThreeDof,
    y0: [f64; 5],
    opts: &SimOptions,
) -> Result<LimitCycleMeasurement, DynamicsError> {
    const NAMES: [&str; 5] = ["y0.beta", "y0.phi", "y0.p", "y0.psi", "y0.psi_dot"];
    for (name, v) in NAMES.iter().zip(y0) {
        finite(name, v)?;
    }
    let sys = |_t: f64, y: &[f64; 5]| model.rhs(y);
    // ψ itself may drift at constant ψ̇, so its rate (index 3) is left out of the rest test.
    let ch = Channels {
        phi: 1,
        p: 2,
        beta: Some(0),
        psi: Some(3),
        rest: &[0, 1, 2, 4],
    };
    run(&sys, y0, &ch, opts)
}

/// $[\varphi, \dot\varphi]' = [\dot\varphi, F(\varphi, \dot\varphi)]$.
pub(crate) struct RollSystem<'a, M>(pub(crate) &'a M);

impl<M: RollModel> OdeSystem<2> for RollSystem<'_, M> {
    fn rhs(&self, _t: f64, y: &[f64; 2]) -> [f64; 2] {
        [y[1], self.0.phi_ddot(y[0], y[1])]
    }
}

/// Where the observed quantities sit in the state vector.
pub(crate) struct Channels {
    pub(crate) phi: usize,
    pub(crate) p: usize,
    pub(crate) beta: Option<usize>,
    pub(crate) psi: Option<usize>,
    /// Components of $\dot y$ that must all vanish at rest.
    pub(crate) rest: &'static [usize],
}

fn validate(opts: &SimOptions) -> Result<(), DynamicsError> {
    positive("sim.rtol", opts.rtol)?;
    positive("sim.atol", opts.atol)?;
    positive("sim.settle_tol", opts.settle_tol)?;
    positive("sim.max_time", opts.max_time)?;
    if opts.max_cycles == 0 {
        return Err(DynamicsError::InvalidInput {
            field: "sim.max_cycles",
            value: 0.0,
            expected: "at least 1 cycle",
        });
    }
    if opts.max_steps == 0 {
        return Err(DynamicsError::InvalidInput {
            field: "sim.max_steps",
            value: 0.0,
            expected: "at least 1 integrator step",
        });
    }
    Ok(())
}

/// One complete cycle: $[t_a, t_b]$ between counted maxima, and its extremes.
#[derive(Debug, Clone, Copy)]
struct CycleRecord {
    t_a: f64,
    t_b: f64,
    phi_max: f64,
    phi_min: f64,
}

/// Integrator steps after which an open cycle is abandoned as a creep: a cycle takes ~150
/// steps at the default tolerances and ~10³ at rtol 1e-14 (steps scale as rtol^{-1/5}).
const MAX_CYCLE_STEPS: usize = 100_000;

/// Why [`run`] ended.
struct Outcome {
    verdict: Verdict,
    stop: StopReason,
}

/// Peak/trough bookkeeping on the events $\dot\varphi = 0$ (module docs, "Cycles").
#[derive(Debug, Clone, Copy)]
struct Extrema {
    /// The latest maximum and minimum, counted or not.
    last_max: Option<f64>,
    last_min: Option<f64>,
    /// Time of the latest counted maximum: the start of the open cycle.
    boundary: Option<f64>,
    /// Extremes of the open cycle (its opening maximum included).
    win_max: f64,
    win_min: f64,
    /// Largest half-swing or cycle amplitude seen, rad.
    amp_scale: f64,
}

impl Extrema {
    fn new() -> Self {
        Self {
            last_max: None,
            last_min: None,
            boundary: None,
            win_max: f64::NEG_INFINITY,
            win_min: f64::INFINITY,
            amp_scale: 0.0,
        }
    }

    /// Abandon the open cycle.
    fn reopen(&mut self) {
        self.boundary = None;
        self.win_max = f64::NEG_INFINITY;
        self.win_min = f64::INFINITY;
    }

    /// A minimum at $\varphi_e$.
    fn minimum(&mut self, phi_e: f64) {
        if let Some(hi) = self.last_max {
            self.amp_scale = self.amp_scale.max(0.5 * (hi - phi_e));
        }
        self.last_min = Some(phi_e);
        self.win_min = self.win_min.min(phi_e);
    }

    /// A maximum at $(t_e, \varphi_e)$: `Some(cycle)` when it closes a cycle, and whether it
    /// is counted (opens a new cycle).
    fn maximum(&mut self, t_e: f64, phi_e: f64) -> (Option<CycleRecord>, bool) {
        let counted = match (self.boundary, self.last_max, self.last_min) {
            (Some(_), Some(hi), Some(lo)) => phi_e - lo >= RIPPLE_FRACTION * (hi - lo),
            _ => true,
        };
        if let Some(lo) = self.last_min {
            self.amp_scale = self.amp_scale.max(0.5 * (phi_e - lo));
        }
        self.last_max = Some(phi_e);
        if !counted {
            self.win_max = self.win_max.max(phi_e);
            return (None, false);
        }
        let closed = match self.boundary {
            Some(t_a) if self.win_min.is_finite() => Some(CycleRecord {
                t_a,
                t_b: t_e,
                phi_max: self.win_max.max(phi_e),
                phi_min: self.win_min,
            }),
            _ => None,
        };
        self.boundary = Some(t_e);
        self.win_max = phi_e;
        self.win_min = f64::INFINITY;
        (closed, true)
    }
}

fn run<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    y0: [f64; N],
    ch: &Channels,
    opts: &SimOptions,
) -> Result<LimitCycleMeasurement, DynamicsError> {
    validate(opts)?;
    let iopts = IntegratorOptions {
        rtol: opts.rtol,
        atol: opts.atol,
        h_max: f64::INFINITY,
        h_init: None,
        max_steps: opts.max_steps,
    };
    let started = Instant::now();
    let mut solver = Dopri5::new(sys, 0.0, y0, iopts)?;
    let f0 = *solver.f();
    let creep = creep_time(y0[ch.phi], f0[ch.p]);
    let mut max_rate = [0.0f64; N];
    for &i in ch.rest {
        max_rate[i] = f0[i].abs();
    }

    let mut raw = Vec::<Event>::new();
    let mut ext = Extrema::new();
    let mut cur: Vec<DenseStep<N>> = Vec::new();
    let mut prev: Vec<DenseStep<N>> = Vec::new();
    let mut last_cycle = None::<CycleRecord>;
    let mut amps: Vec<f64> = Vec::new();
    let mut periods: Vec<f64> = Vec::new();
    let mut settled_streak = 0usize;
    // Largest |φ(t) − φ(0)| so far, rad: the scale of the motion for the noise floor of the
    // rest test.
    let mut excursion = 0.0f64;

    let outcome = loop {
        let stats = solver.stats();
        let steps_taken = stats.accepted + stats.rejected;
        let budget_stop = if steps_taken >= opts.max_steps {
            Some(StopReason::StepBudget)
        } else if stats.stiff_steps >= STIFF_STEPS_MAX {
            Some(StopReason::Stiff)
        } else if steps_taken % WALL_CHECK_STEPS == 0 && opts.max_wall.is_some_and(|w| started.elapsed() > w) {
            Some(StopReason::WallBudget)
        } else {
            None
        };
        if let Some(stop) = budget_stop {
            break Outcome {
                verdict: unsettled_verdict(&amps, &max_rate, solver.f(), solver.t() / creep, ch),
                stop,
            };
        }
        let step = match solver.step() {
            Ok(s) => *s,
            // Rejected steps inside one call count against the budget too.
            Err(DynamicsError::TooManySteps { .. }) => {
                break Outcome {
                    verdict: unsettled_verdict(&amps, &max_rate, solver.f(), solver.t() / creep, ch),
                    stop: StopReason::StepBudget,
                };
            }
            Err(e) => return Err(e),
        };
        let y = *solver.y();
        let t = solver.t();
        let diverged = y[ch.phi].abs() > DIVERGENCE_ROLL || ch.beta.is_some_and(|b| y[b].abs() > DIVERGENCE_SIDESLIP);
        if diverged {
            break Outcome {
                verdict: Verdict::Diverges,
                stop: StopReason::DivergenceBound,
            };
        }
        if ext.boundary.is_some() {
            cur.push(step);
            if cur.len() > MAX_CYCLE_STEPS {
                // Far longer than any cycle: a creep, not an oscillation. Forget the open
                // cycle (bounding the memory) and let the next counted maximum open a new one.
                ext.reopen();
                cur.clear();
            }
        }

        raw.clear();
        find_crossings(&step, ch.p, 0.0, &mut raw);
        let mut done = None;
        for e in &raw {
            let phi_e = step.component(e.t, ch.phi);
            if e.crossing == Crossing::Rising {
                ext.minimum(phi_e);
                continue;
            }
            let (closed, counted) = ext.maximum(e.t, phi_e);
            if !counted {
                continue;
            }
            let Some(rec) = closed else {
                // The first counted maximum opens the first cycle.
                cur.clear();
                cur.push(step);
                continue;
            };
            let amp = 0.5 * (rec.phi_max - rec.phi_min);
            amps.push(amp);
            periods.push(rec.t_b - rec.t_a);
            ext.amp_scale = ext.amp_scale.max(amp);
            std::mem::swap(&mut prev, &mut cur);
            cur.clear();
            cur.push(step);
            last_cycle = Some(rec);
            let n = amps.len();

            if remaining_change(&amps, &periods, opts)
                .is_some_and(|(ra, rt)| ra <= opts.settle_tol && rt <= opts.settle_tol)
            {
                settled_streak += 1;
            } else {
                settled_streak = 0;
            }
            if settled_streak >= 2 {
                done = Some(Outcome {
                    verdict: Verdict::LimitCycle,
                    stop: StopReason::Settled,
                });
                break;
            }
            let decaying = n >= 3 && amps[n - 1] < amps[n - 2] && amps[n - 2] < amps[n - 3];
            if decaying && amp < DECAY_FRACTION * ext.amp_scale {
                done = Some(Outcome {
                    verdict: Verdict::Decays,
                    stop: StopReason::AmplitudeDecayed,
                });
                break;
            }
            if n >= opts.max_cycles {
                done = Some(Outcome {
                    verdict: unsettled_cycle_verdict(&amps),
                    stop: StopReason::MaxCycles,
                });
                break;
            }
        }
        if let Some(o) = done {
            break o;
        }

        let f = solver.f();
        excursion = excursion.max((y[ch.phi] - y0[ch.phi]).abs());
        let rest_fraction = (REST_NOISE_FACTOR * opts.atol / excursion).clamp(REST_FRACTION, REST_FRACTION_MAX);
        let mut at_rest = true;
        for &i in ch.rest {
            max_rate[i] = max_rate[i].max(f[i].abs());
            at_rest &= f[i].abs() <= rest_fraction * max_rate[i];
        }
        if at_rest {
            break Outcome {
                verdict: Verdict::Decays,
                stop: StopReason::AtRest,
            };
        }
        if t >= opts.max_time {
            break Outcome {
                verdict: unsettled_verdict(&amps, &max_rate, solver.f(), solver.t() / creep, ch),
                stop: StopReason::MaxTime,
            };
        }
    };

    let settled = !matches!(
        outcome.stop,
        StopReason::MaxCycles
            | StopReason::MaxTime
            | StopReason::StepBudget
            | StopReason::WallBudget
            | StopReason::Stiff
    );
    let floor = amplitude_floor(opts);
    let mut outcome = outcome;
    // A limit-cycle verdict needs evidence: a settled amplitude above the floor and a resolved
    // (finite, positive) period. Otherwise the motion is unresolved.
    if outcome.verdict == Verdict::LimitCycle {
        let resolved = last_cycle.is_some_and(|c| {
            let period = c.t_b - c.t_a;
            0.5 * (c.phi_max - c.phi_min) >= floor && period.is_finite() && period > 0.0
        });
        if !resolved {
            outcome.verdict = Verdict::Unresolved;
        }
    }
    // An unsettled motion whose last cycle is below the floor, and a decade below the largest
    // amplitude seen, has decayed into the integrator's noise (where neither the decay test
    // nor the rest test can fire): that is evidence of decay, not of a cycle.
    if outcome.verdict == Verdict::Unresolved
        && !settled
        && amps
            .last()
            .is_some_and(|&a| a < floor && a <= NOISE_DECAY_FRACTION * ext.amp_scale)
    {
        outcome.verdict = Verdict::Decays;
    }
    let steps = {
        let st = solver.stats();
        st.accepted + st.rejected
    };
    let (cycles, time, y) = (amps.len(), solver.t(), *solver.y());
    let base = LimitCycleMeasurement {
        verdict: outcome.verdict,
        settled,
        stop: outcome.stop,
        amplitude_peak: 0.0,
        amplitude_first_harmonic: 0.0,
        period: None,
        phi_mean: y[ch.phi],
        cycles,
        time,
        beta_over_phi: None,
        psi_over_phi: None,
        steps,
        amplitude_floor: floor,
    };
    Ok(match last_cycle {
        Some(c) => {
            let m = measure_cycle(&prev, c.t_a, c.t_b, c.phi_max, c.phi_min, ch);
            LimitCycleMeasurement {
                amplitude_peak: m.peak,
                amplitude_first_harmonic: m.a1,
                period: Some(c.t_b - c.t_a),
                phi_mean: m.mean,
                beta_over_phi: m.beta,
                psi_over_phi: m.psi,
                ..base
            }
        }
        None => base,
    })
}

/// The verdict of a run stopped before settling (cycles, time, a budget or stiffness).
///
/// Without a complete cycle the motion is a creep, and a verdict needs evidence (module docs):
/// every rate a decade below its largest value ([`Verdict::Decays`]), or a run longer than
/// [`CREEP_PERIODS`] would-be periods $2\pi T_0$ (`creep_time`, s), whose rates have all fallen
/// ([`Verdict::Decays`]) or not ([`Verdict::Diverges`]); otherwise [`Verdict::Unresolved`].
/// With cycles, [`unsettled_cycle_verdict`].
fn unsettled_verdict<const N: usize>(
    amps: &[f64],
    max_rate: &[f64; N],
    f: &[f64; N],
    elapsed_over_creep_time: f64,
    ch: &Channels,
) -> Verdict {
    if !amps.is_empty() {
        return unsettled_cycle_verdict(amps);
    }
    let rate_fraction = ch
        .rest
        .iter()
        .filter(|&&i| max_rate[i] > 0.0)
        .map(|&i| f[i].abs() / max_rate[i])
        .fold(0.0f64, f64::max);
    if rate_fraction <= NOISE_DECAY_FRACTION {
        Verdict::Decays
    } else if elapsed_over_creep_time < 1.0 {
        Verdict::Unresolved
    } else if rate_fraction < 1.0 {
        Verdict::Decays
    } else {
        Verdict::Diverges
    }
}

/// Would-be periods a cycle-free run must last before its direction counts as a verdict (the
/// module docs): two, so that an oscillation softened to twice the period of its initial
/// linearisation still completes a cycle first.
pub const CREEP_PERIODS: f64 = 2.0;

/// $2\pi T_0$ times [`CREEP_PERIODS`], s, with $T_0 = \sqrt{|\varphi_0/\ddot\varphi_0|}$ from the
/// initial state; infinite (no creep verdict by time) when the start has no roll or no roll
/// acceleration.
fn creep_time(phi0: f64, phi_ddot0: f64) -> f64 {
    let t0 = (phi0 / phi_ddot0).abs().sqrt();
    if t0.is_finite() && t0 > 0.0 {
        CREEP_PERIODS * std::f64::consts::TAU * t0
    } else {
        f64::INFINITY
    }
}

/// The verdict of an unsettled run with cycles measured: [`Verdict::Decays`] when the last
/// three amplitudes fall and their geometric (Aitken) extrapolation
/// $a_\infty = a_n + d_n r/(1 - r)$, $r = d_n/d_{n-1}$, lies below a tenth of $a_n$ (a decay
/// towards zero rather than an approach to a cycle of comparable size), otherwise
/// [`Verdict::Unresolved`]: an unsettled amplitude is no evidence of a limit cycle.
fn unsettled_cycle_verdict(amps: &[f64]) -> Verdict {
    let n = amps.len();
    if n < 3 {
        return Verdict::Unresolved;
    }
    let (d1, d2) = (amps[n - 2] - amps[n - 3], amps[n - 1] - amps[n - 2]);
    if d1 >= 0.0 || d2 >= 0.0 {
        return Verdict::Unresolved;
    }
    let r = d2 / d1;
    let heading_to_zero = r >= 1.0 || amps[n - 1] + d2 * r / (1.0 - r) < 0.1 * amps[n - 1];
    if heading_to_zero {
        Verdict::Decays
    } else {
        Verdict::Unresolved
    }
}

/// Longest block, in cycles, over which [`remaining_change`] measures the contraction.
const MAX_BLOCK: usize = 8;

/// Estimated relative change still to come in amplitude and period (module docs), or `None`
/// while the sequences are not (yet) contracting.
///
/// For a geometric sequence with ratio $r$ the change over the last $m$ cycles,
/// $\Delta_m = x_n - x_{n-m}$, and the change still to come are related by
/// $x_\infty - x_n = \Delta_m\,\rho/(1 - \rho)$ with $\rho = r^m$ (Aitken's extrapolation on the
/// subsequence of every $m$-th cycle). A block of $m$ cycles changes $m$ times more than one
/// cycle while the measurement noise of its two ends stays the same, so when the contraction
/// is slow ($r \to 1$, small ε) and the single-cycle changes are only ~10 times the noise, the
/// block estimate keeps the noise from making $r$, and with it $r/(1-r)$, look small.
/// $r$ is the largest of the single-cycle ratios of the last three changes and the per-cycle
/// block ratio $(\Delta_m/\Delta_m')^{1/m}$, over amplitude and period.
fn remaining_change(amps: &[f64], periods: &[f64], opts: &SimOptions) -> Option<(f64, f64)> {
    let n = amps.len();
    if n < 4 {
        return None;
    }
    let m = ((n - 1) / 2).min(MAX_BLOCK);
    let noise_a = 100.0 * (opts.rtol * amps[n - 1].abs() + opts.atol);
    let noise_t = 100.0 * opts.rtol * periods[n - 1].abs();
    let r = [contraction(amps, m, noise_a), contraction(periods, m, noise_t)]
        .into_iter()
        .flatten()
        .fold(0.0f64, f64::max);
    if r.is_nan() || r >= 1.0 {
        return None;
    }
    let rho = r.powi(i32::try_from(m).unwrap_or(i32::MAX));
    let g = rho / (1.0 - rho);
    let rem = |x: &[f64]| {
        if x[n - 1] > 0.0 {
            (x[n - 1] - x[n - 1 - m]).abs() * g / x[n - 1]
        } else {
            f64::INFINITY
        }
    };
    Some((rem(amps), rem(periods)))
}

/// The largest per-cycle contraction ratio of the recent changes of `x` (see
/// [`remaining_change`]), or `None` when they are all at the noise level (converged: no
/// information about the rate). A change at or below `noise` counts as zero.
fn contraction(x: &[f64], m: usize, noise: f64) -> Option<f64> {
    let n = x.len();
    let change = |end: usize, len: usize| {
        let d = x[end] - x[end - len];
        if d.abs() <= noise { 0.0 } else { d.abs() }
    };
    // |new/old| per `len` cycles, or None when both are noise.
    let ratio = |new: f64, old: f64, len: usize| -> Option<f64> {
        if new == 0.0 && old == 0.0 {
            None
        } else if old == 0.0 {
            Some(f64::INFINITY)
        } else {
            Some((new / old).powf(1.0 / len as f64))
        }
    };
    [
        ratio(change(n - 1, 1), change(n - 2, 1), 1),
        ratio(change(n - 2, 1), change(n - 3, 1), 1),
        ratio(change(n - 1, m), change(n - 1 - m, m), m),
    ]
    .into_iter()
    .flatten()
    .reduce(f64::max)
}

/// Fourier analysis of one cycle.
pub(crate) struct CycleStats {
    pub(crate) mean: f64,
    pub(crate) a1: f64,
    pub(crate) peak: f64,
    pub(crate) beta: Option<ModeRatio>,
    pub(crate) psi: Option<ModeRatio>,
}

/// 8-point Gauss–Legendre nodes and weights on [−1, 1]: exact for polynomials of degree 15;
/// a step spans a small fraction of a cycle, so the interpolant times a harmonic is integrated
/// to round-off.
const GL8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// Mean, first harmonic, peak and mode ratios of the cycle $[t_a, t_b]$ covered by `steps`.
pub(crate) fn measure_cycle<const N: usize>(
    steps: &[DenseStep<N>],
    t_a: f64,
    t_b: f64,
    phi_max: f64,
    phi_min: f64,
    ch: &Channels,
) -> CycleStats {
    let period = t_b - t_a;
    let w = TAU / period;
    let value_at = |t: f64, i: usize| -> f64 {
        let s = steps.iter().find(|s| t <= s.t1()).or(steps.last());
        s.map_or(0.0, |s| s.component(t, i))
    };
    let psi_drift = ch.psi.map(|i| (value_at(t_b, i) - value_at(t_a, i)) / period);

    // [mean, cos, sin] integrals for φ, β, ψ.
    let mut acc = [[0.0f64; 3]; 3];
    for s in steps {
        let lo = s.t0.max(t_a);
        let hi = s.t1().min(t_b);
        if hi <= lo {
            continue;
        }
        let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
        for &(x, wt) in &GL8 {
            let t = mid + half * x;
            let y = s.eval(t);
            let (sn, cs) = (w * (t - t_a)).sin_cos();
            let mut add = |k: usize, v: f64| {
                acc[k][0] += wt * half * v;
                acc[k][1] += wt * half * v * cs;
                acc[k][2] += wt * half * v * sn;
            };
            add(0, y[ch.phi]);
            if let Some(b) = ch.beta {
                add(1, y[b]);
            }
            if let (Some(p), Some(d)) = (ch.psi, psi_drift) {
                add(2, y[p] - d * (t - t_a));
            }
        }
    }
    // X(t) ≈ X̄ + Re(X̂ e^{iωt}) with X̂ = c − i s.
    let harmonic = |k: usize| (2.0 * acc[k][1] / period, -2.0 * acc[k][2] / period);
    let (pr, pi) = harmonic(0);
    let a1 = pr.hypot(pi);
    let mean = acc[0][0] / period;
    let ratio = |k: usize| {
        let (xr, xi) = harmonic(k);
        // X̂/φ̂ = X̂ conj(φ̂)/|φ̂|²
        let d = pr * pr + pi * pi;
        let (re, im) = ((xr * pr + xi * pi) / d, (xi * pr - xr * pi) / d);
        ModeRatio {
            magnitude: re.hypot(im),
            phase_rad: im.atan2(re),
        }
    };
    CycleStats {
        mean,
        a1,
        peak: (phi_max - mean).max(mean - phi_min),
        beta: ch.beta.map(|_| ratio(1)),
        psi: ch.psi.map(|_| ratio(2)),
    }
}
