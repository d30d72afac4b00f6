//! Exact periodic orbits by Poincaré-section shooting, with their Floquet multipliers
//! (docs/theory.md §5.1, §5.6: the "exact" limit cycle against which the first-order theory is judged).
//!
//! **Section.** $\Sigma = \{p = \dot\varphi = 0,\ \dot p < 0\}$: the positive roll peak. The
//! return map $P: \Sigma \to \Sigma$ follows the flow through the next negative peak to the next
//! positive one. A limit cycle is a fixed point $P(u) = u$, found by Newton's method on the
//! *deflated* residual $G(u)/u_a$, $G(u) = P(u) - u$, $u_a$ the amplitude coordinate (the peak
//! roll angle): the equilibrium $u = 0$ is a fixed point of every return map, and dividing by
//! the amplitude removes it. For Eq. 5 $G(a)/a$ is nearly linear in $a$ (as the averaged
//! $F(a)/a$ is), so Newton converges from guesses far from the cycle (from 0.02 A to 5 A in the
//! tests).
//!
//! **Jacobian.** The variational equations $\dot\Phi = J(z)\Phi$, $\Phi(0) = I$, are integrated
//! with the orbit, giving the monodromy $M = \Phi(T)$. Because the return time depends on the
//! start point, the Poincaré-map Jacobian is the monodromy projected along the flow onto the
//! section:
//! $$DP = \Big(I - \frac{f(z_T)\, e_p^{\mathsf T}}{f_p(z_T)}\Big) M$$
//! restricted to the section coordinates. Its eigenvalues are the **nontrivial Floquet
//! multipliers**: the trivial multiplier 1 (along the flow) is removed by the projection, and in
//! 3-DOF the neutral $\psi$-translation by working on the reduced state
//! $z = [\beta, \varphi, p, \dot\psi]$ (nothing depends on $\psi$). The orbit is stable iff all
//! $|\mu| < 1$.
//!
//! The absolute values in the models make $J$ jump where $\beta$ or $p$ changes sign; the vector
//! field itself is continuous there, so the variational equations need no jump (saltation)
//! correction.
//!
//! * 1-DOF ([`periodic_orbit_roll`]): the section coordinate is the peak roll angle $a$ and the
//!   multiplier is $\mu = P'(a)$; for Eq. 5 to first order $\mu \approx e^{F'(A)T} = e^{-L_{p0}T/2}$.
//! * 3-DOF ([`periodic_orbit_3dof`]): section coordinates $[\beta, \varphi, \dot\psi]$, three
//!   multipliers. Without gravity ($\bar Y_\varphi = 0$) $\varphi$ appears nowhere on the
//!   right-hand side of Eqs. 12–14, so a shift of $\varphi$ is a symmetry with multiplier 1; the
//!   section coordinates are then $[\beta, \dot\psi]$ (two multipliers) and the orbit is reported
//!   with zero mean roll angle.

use crate::eom::{LateralModel, RollModel};
use crate::error::{DynamicsError, finite};
use crate::integrate::{Crossing, DenseStep, Dopri5, Event, IntegratorOptions, OdeSystem, find_crossings};
use crate::simulate::{Channels, DIVERGENCE_ROLL, measure_cycle};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// A periodic orbit found by shooting.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PeriodicOrbit {
    /// $\max|\varphi - \bar\varphi|$ over the orbit, rad.
    pub amplitude_peak: f64,
    /// First-harmonic amplitude of $\varphi$, rad.
    pub amplitude_first_harmonic: f64,
    /// Period, s.
    pub period: f64,
    /// Nontrivial Floquet multipliers $(\mathrm{Re}\,\mu, \mathrm{Im}\,\mu)$, largest $|\mu|$ first
    /// (the trivial multiplier 1 along the flow, and in 3-DOF the neutral $\psi$ shift, removed).
    pub floquet_multipliers: Vec<(f64, f64)>,
    /// All nontrivial $|\mu| < 1$.
    pub stable: bool,
    /// Newton iterations (return-map evaluations with Jacobian) used.
    pub iterations: usize,
    /// $\|P(u) - u\|_\infty$ at the returned orbit (rad, rad/s).
    pub residual: f64,
    /// The orbit's state at the positive roll peak: $[\varphi, \dot\varphi]$ (1-DOF) or
    /// $[\beta, \varphi, p, \psi, \dot\psi]$ with $\psi = 0$ (3-DOF).
    pub initial_state: Vec<f64>,
}

/// Relative tolerances of the shooting integrations. DOPRI5's local error control at 1e-13
/// leaves a return-map noise of ~1e-12 relative, so that the Newton correction (noise divided by
/// $|1 - \mu|$, ≥ 0.03 for $\varepsilon \ge 0.01$) stays below the 1e-10 convergence test.
const SHOOT_RTOL: f64 = 1e-13;
const SHOOT_ATOL: f64 = 1e-15;
/// Newton converges when its correction is below this, relative to the section state's size.
const NEWTON_TOL: f64 = 1e-10;
const MAX_NEWTON: usize = 40;
/// A Newton step may change the state by at most this fraction of its size (keeps the iterate
/// a positive peak when the return map is strongly nonlinear far from the orbit).
const MAX_STEP_FRACTION: f64 = 0.5;
/// Step cap of one return-map integration (hundreds of periods at `SHOOT_RTOL`).
const MAX_RETURN_STEPS: usize = 400_000;

/// An autonomous flow with its Jacobian.
trait Flow<const N: usize>: Sync {
    fn f(&self, z: &[f64; N]) -> [f64; N];
    fn jac(&self, z: &[f64; N]) -> [[f64; N]; N];
}

struct RollFlow<'a, M>(&'a M);

impl<M: RollModel> Flow<2> for RollFlow<'_, M> {
    fn f(&self, z: &[f64; 2]) -> [f64; 2] {
        [z[1], self.0.phi_ddot(z[0], z[1])]
    }
    fn jac(&self, z: &[f64; 2]) -> [[f64; 2]; 2] {
        let (d_phi, d_rate) = self.0.phi_ddot_gradient(z[0], z[1]);
        [[0.0, 1.0], [d_phi, d_rate]]
    }
}

struct LateralFlow<'a, M: ?Sized>(&'a M);

impl<M: LateralModel + ?Sized> Flow<4> for LateralFlow<'_, M> {
    fn f(&self, z: &[f64; 4]) -> [f64; 4] {
        self.0.rhs_reduced(z)
    }
    fn jac(&self, z: &[f64; 4]) -> [[f64; 4]; 4] {
        self.0.jacobian_reduced(z)
    }
}

/// The flow and its variational equations: state $[z, \Phi]$ with $\Phi$ row-major, $M = N + N^2$.
struct Variational<'a, F, const N: usize, const M: usize>(&'a F);

impl<F: Flow<N>, const N: usize, const M: usize> OdeSystem<M> for Variational<'_, F, N, M> {
    fn rhs(&self, _t: f64, y: &[f64; M]) -> [f64; M] {
        const { assert!(M == N + N * N, "augmented dimension must be N + N²") };
        let z: [f64; N] = std::array::from_fn(|i| y[i]);
        let fz = self.0.f(&z);
        let j = self.0.jac(&z);
        let mut out = [0.0; M];
        out[..N].copy_from_slice(&fz);
        for r in 0..N {
            for c in 0..N {
                out[N + r * N + c] = (0..N).map(|k| j[r][k] * y[N + k * N + c]).sum();
            }
        }
        out
    }
}

/// The result of one return-map evaluation.
#[derive(Clone, Copy)]
struct Return<const N: usize> {
    z: [f64; N],
    monodromy: [[f64; N]; N],
    period: f64,
    phi_min: f64,
}

/// Follow $[z_0, I]$ from the positive peak $z_0$ through the next negative peak to the next
/// positive one. `steps` collects the dense output if given.
fn return_map<F: Flow<N>, const N: usize, const M: usize>(
    flow: &F,
    z0: &[f64; N],
    phi: usize,
    p: usize,
    mut steps: Option<&mut Vec<DenseStep<M>>>,
) -> Result<Return<N>, DynamicsError> {
    let sys = Variational::<F, N, M>(flow);
    let mut y0 = [0.0; M];
    y0[..N].copy_from_slice(z0);
    for i in 0..N {
        y0[N + i * N + i] = 1.0;
    }
    let opts = IntegratorOptions {
        rtol: SHOOT_RTOL,
        atol: SHOOT_ATOL,
        h_max: f64::INFINITY,
        h_init: None,
        max_steps: MAX_RETURN_STEPS,
    };
    let mut solver = Dopri5::new(&sys, 0.0, y0, opts)?;
    let mut events = Vec::<Event>::new();
    let mut phi_min = None::<f64>;
    loop {
        let step = match solver.step() {
            Ok(s) => *s,
            Err(DynamicsError::TooManySteps { time, .. }) => return Err(DynamicsError::NoReturn { time }),
            Err(e) => return Err(e),
        };
        if let Some(v) = steps.as_deref_mut() {
            v.push(step);
        }
        events.clear();
        find_crossings(&step, p, 0.0, &mut events);
        for e in &events {
            match e.crossing {
                Crossing::Rising => {
                    let v = step.component(e.t, phi);
                    phi_min = Some(phi_min.map_or(v, |m: f64| m.min(v)));
                }
                Crossing::Falling => {
                    if let Some(phi_min) = phi_min {
                        let y = step.eval(e.t);
                        let z = std::array::from_fn(|i| y[i]);
                        let monodromy = std::array::from_fn(|r| std::array::from_fn(|c| y[N + r * N + c]));
                        return Ok(Return {
                            z,
                            monodromy,
                            period: e.t,
                            phi_min,
                        });
                    }
                }
            }
        }
        if solver.y()[phi].abs() > DIVERGENCE_ROLL {
            return Err(DynamicsError::NoReturn { time: solver.t() });
        }
    }
}

/// The Poincaré-map Jacobian on the section coordinates `sec` (module docs).
fn section_jacobian<F: Flow<N>, const N: usize>(flow: &F, r: &Return<N>, p: usize, sec: &[usize]) -> DMatrix<f64> {
    let f = flow.f(&r.z);
    let m = &r.monodromy;
    DMatrix::from_fn(sec.len(), sec.len(), |a, b| {
        let (i, j) = (sec[a], sec[b]);
        m[i][j] - f[i] * m[p][j] / f[p]
    })
}

struct Converged<const N: usize> {
    z: [f64; N],
    ret: Return<N>,
    dp: DMatrix<f64>,
    iterations: usize,
    residual: f64,
}

/// Newton on $P(u) - u$ from the section point `z` (with `z[p]` = 0).
fn newton<F: Flow<N>, const N: usize, const M: usize>(
    flow: &F,
    mut z: [f64; N],
    phi: usize,
    p: usize,
    sec: &[usize],
    amp: usize,
) -> Result<Converged<N>, DynamicsError> {
    // Column of the amplitude coordinate among the section coordinates.
    let amp_col = sec.iter().position(|&i| i == amp).unwrap_or(0);
    let mut residual = f64::INFINITY;
    for it in 1..=MAX_NEWTON {
        let ret = return_map::<F, N, M>(flow, &z, phi, p, None)?;
        let dp = section_jacobian(flow, &ret, p, sec);
        let g = DVector::from_fn(sec.len(), |a, _| ret.z[sec[a]] - z[sec[a]]);
        residual = g.amax();
        let scale = sec.iter().map(|&i| z[i].abs()).fold(0.0, f64::max);
        let tol = NEWTON_TOL * scale;
        // Deflated Newton: solve G(u)/u_amp = 0 rather than G(u) = 0. The equilibrium u = 0 is
        // a fixed point of every return map; dividing by the amplitude removes it, and for Eq. 5
        // G/a is nearly linear in a (the averaged F(a)/a is), so Newton converges from far away.
        // J of G/u_amp times u_amp is DG − G e_ampᵀ/u_amp.
        let mut a = &dp - DMatrix::identity(sec.len(), sec.len());
        for r in 0..sec.len() {
            a[(r, amp_col)] -= g[r] / z[amp];
        }
        let delta = a.lu().solve(&(-&g));
        let Some(mut delta) = delta.filter(|d| d.iter().all(|v| v.is_finite())) else {
            // Singular (neutral) return map: accept only an exact fixed point.
            if residual <= tol {
                return Ok(Converged {
                    z,
                    ret,
                    dp,
                    iterations: it,
                    residual,
                });
            }
            return Err(DynamicsError::ShootingNotConverged {
                iterations: it,
                residual,
            });
        };
        let size = delta.amax();
        if size <= tol {
            return Ok(Converged {
                z,
                ret,
                dp,
                iterations: it,
                residual,
            });
        }
        // Keep the iterate a positive peak of comparable size: limit the step to a fraction of
        // the state and of the amplitude coordinate.
        let limit = (MAX_STEP_FRACTION * scale / size).min(MAX_STEP_FRACTION * z[amp].abs() / delta[amp_col].abs());
        if limit < 1.0 {
            delta *= limit;
        }
        for (a, &i) in sec.iter().enumerate() {
            z[i] += delta[a];
        }
    }
    Err(DynamicsError::ShootingNotConverged {
        iterations: MAX_NEWTON,
        residual,
    })
}

/// Eigenvalues of the section Jacobian, largest modulus first.
fn multipliers(dp: &DMatrix<f64>) -> Result<Vec<(f64, f64)>, DynamicsError> {
    let schur = nalgebra::linalg::Schur::try_new(dp.clone(), f64::EPSILON, 10_000).ok_or(
        DynamicsError::ShootingNotConverged {
            iterations: 0,
            residual: f64::NAN,
        },
    )?;
    let mut mu: Vec<(f64, f64)> = schur.complex_eigenvalues().iter().map(|c| (c.re, c.im)).collect();
    mu.sort_by(|a, b| b.0.hypot(b.1).total_cmp(&a.0.hypot(a.1)));
    Ok(mu)
}

/// Assemble the orbit: re-run the converged return map with dense output for the measurement.
fn finish<F: Flow<N>, const N: usize, const M: usize>(
    flow: &F,
    c: Converged<N>,
    phi: usize,
    p: usize,
    initial_state: Vec<f64>,
    center_phi: bool,
) -> Result<PeriodicOrbit, DynamicsError> {
    let mut steps = Vec::new();
    let ret = return_map::<F, N, M>(flow, &c.z, phi, p, Some(&mut steps))?;
    measure_orbit(c, &ret, &steps, phi, p, initial_state, center_phi)
}

/// Measure the orbit through `c.z` from the dense output `steps` of its return `ret`.
fn measure_orbit<const N: usize, const M: usize>(
    c: Converged<N>,
    ret: &Return<N>,
    steps: &[DenseStep<M>],
    phi: usize,
    p: usize,
    mut initial_state: Vec<f64>,
    center_phi: bool,
) -> Result<PeriodicOrbit, DynamicsError> {
    let ch = Channels {
        phi,
        p,
        beta: None,
        psi: None,
        rest: &[],
    };
    let m = measure_cycle(steps, 0.0, ret.period, c.z[phi], ret.phi_min, &ch);
    if center_phi {
        // φ is a neutral (translation) coordinate: report the orbit with zero mean roll.
        initial_state[phi] -= m.mean;
    }
    let floquet = multipliers(&c.dp)?;
    let stable = floquet.iter().all(|&(re, im)| re.hypot(im) < 1.0);
    Ok(PeriodicOrbit {
        amplitude_peak: m.peak,
        amplitude_first_harmonic: m.a1,
        period: c.ret.period,
        floquet_multipliers: floquet,
        stable,
        iterations: c.iterations,
        residual: c.residual,
        initial_state,
    })
}

/// The periodic orbit of a 1-DOF roll model through the positive peak nearest
/// `amplitude_guess`: Newton on $P(a) - a$ from $(\varphi, \dot\varphi) = (a_0, 0)$.
///
/// `amplitude_guess` is the roll angle at the positive peak (rad); for symmetric models
/// ($L_0 = 0$) that is the amplitude. It must be a peak: $F(a_0, 0) < 0$. The single Floquet
/// multiplier is $\mu = P'(a)$.
pub fn periodic_orbit_roll<M: RollModel>(model: &M, amplitude_guess: f64) -> Result<PeriodicOrbit, DynamicsError> {
    finite("amplitude_guess", amplitude_guess)?;
    let restoring = model.phi_ddot(amplitude_guess, 0.0);
    if restoring.is_nan() || restoring >= 0.0 {
        return Err(DynamicsError::InvalidInput {
            field: "amplitude_guess",
            value: amplitude_guess,
            expected: "a roll angle at a positive peak (restoring moment F(a, 0) < 0)",
        });
    }
    let flow = RollFlow(model);
    let c = newton::<_, 2, 6>(&flow, [amplitude_guess, 0.0], 0, 1, &[0], 0)?;
    let init = vec![c.z[0], 0.0];
    finish::<_, 2, 6>(&flow, c, 0, 1, init, false)
}

/// The periodic orbit of the 3-DOF model (Eqs. 12–14) by shooting on the reduced state
/// (see the [module docs](self) for the section and the case $\bar Y_\varphi = 0$).
///
/// Without `state_guess` the start is $\varphi = $ `amplitude_guess`, $p = 0$,
/// $\beta = \bar Y_p\varphi$ (the in-phase sideslip of Eq. 12 with $H = 0$, i.e. the paper's
/// start $G_0$), $\dot\psi = 0$, carried over two cycles of the flow so that the fast modes die
/// out. A `state_guess` $[\beta, \varphi, p, \psi, \dot\psi]$ (any point near the orbit, e.g. the
/// end of a simulation) is carried to its next positive roll peak instead.
pub fn periodic_orbit_3dof<M: LateralModel + ?Sized>(
    model: &M,
    amplitude_guess: f64,
    state_guess: Option<[f64; 5]>,
) -> Result<PeriodicOrbit, DynamicsError> {
    finite("amplitude_guess", amplitude_guess)?;
    let (start, peaks) = match state_guess {
        Some(y) => {
            const NAMES: [&str; 5] = [
                "state_guess.beta",
                "state_guess.phi",
                "state_guess.p",
                "state_guess.psi",
                "state_guess.psi_dot",
            ];
            for (name, v) in NAMES.iter().zip(y) {
                finite(name, v)?;
            }
            ([y[0], y[1], y[2], y[4]], 1)
        }
        None => (
            [model.sideslip_per_roll() * amplitude_guess, amplitude_guess, 0.0, 0.0],
            2,
        ),
    };
    let z0 = advance_to_peak(model, start, peaks)?;
    let flow = LateralFlow(model);
    // Without gravity (Ȳ_φ = 0) φ appears nowhere on the right-hand side: shifting it is a
    // symmetry (another multiplier 1), so the section coordinates are [β, ψ̇] and φ rides along.
    let phi_neutral = model.gravity_term() == 0.0;
    let (sec, amp): (&[usize], usize) = if phi_neutral { (&[0, 3], 0) } else { (&[0, 1, 3], 1) };
    let c = newton::<_, 4, 20>(&flow, z0, 1, 2, sec, amp)?;
    let init = vec![c.z[0], c.z[1], 0.0, 0.0, c.z[3]];
    finish::<_, 4, 20>(&flow, c, 1, 2, init, phi_neutral)
}

/// Carry $z$ forward to its `peaks`-th positive roll peak (a falling zero of $p$ at $t > 0$).
fn advance_to_peak<M: LateralModel + ?Sized>(model: &M, z: [f64; 4], peaks: usize) -> Result<[f64; 4], DynamicsError> {
    let sys = |_t: f64, z: &[f64; 4]| model.rhs_reduced(z);
    let opts = IntegratorOptions {
        rtol: 1e-10,
        atol: 1e-12,
        max_steps: MAX_RETURN_STEPS,
        ..Default::default()
    };
    let mut solver = Dopri5::new(&sys, 0.0, z, opts)?;
    let mut events = Vec::new();
    let mut seen = 0;
    loop {
        let step = match solver.step() {
            Ok(s) => *s,
            Err(DynamicsError::TooManySteps { time, .. }) => return Err(DynamicsError::NoReturn { time }),
            Err(e) => return Err(e),
        };
        events.clear();
        find_crossings(&step, 2, 0.0, &mut events);
        for e in events.iter().filter(|e| e.crossing == Crossing::Falling) {
            seen += 1;
            if seen == peaks {
                let mut z = step.eval(e.t);
                z[2] = 0.0; // on the section exactly (the located zero is accurate to round-off)
                return Ok(z);
            }
        }
        if solver.y()[1].abs() > DIVERGENCE_ROLL {
            return Err(DynamicsError::NoReturn { time: solver.t() });
        }
    }
}

/// One evaluation of the Poincaré return map on the section coordinates, for callers that run
/// their own Newton iteration (the pseudo-arclength continuation of `wingrock-continuation`).
#[derive(Debug, Clone, PartialEq)]
pub struct SectionMap {
    /// $P(u)$ on the section coordinates (rad, rad/s).
    pub image: Vec<f64>,
    /// $DP(u)$, the projected monodromy of the [module docs](self), on the same coordinates.
    pub jacobian: DMatrix<f64>,
    /// Return time, s.
    pub period: f64,
}

/// The section coordinates of the 3-DOF return map as indices into the reduced state
/// $z = [\beta, \varphi, p, \dot\psi]$, and which of them is the amplitude coordinate used to
/// deflate the trivial fixed point: $[\beta, \varphi, \dot\psi]$ with $\varphi$, or, without
/// gravity ($\bar Y_\varphi = 0$, $\varphi$ a neutral translation), $[\beta, \dot\psi]$ with
/// $\beta$ (module docs).
pub fn section_coordinates_3dof<M: LateralModel + ?Sized>(model: &M) -> (&'static [usize], usize) {
    if model.gravity_term() == 0.0 {
        (&[0, 3], 0)
    } else {
        (&[0, 1, 3], 1)
    }
}

fn check_section(u: &[f64], n: usize) -> Result<(), DynamicsError> {
    if u.len() != n {
        return Err(DynamicsError::InvalidInput {
            field: "section point length",
            value: u.len() as f64,
            expected: "as many values as section coordinates",
        });
    }
    for &v in u {
        finite("section point", v)?;
    }
    Ok(())
}

/// The 1-DOF return map $P(a)$ from the positive peak $(\varphi, \dot\varphi) = (a, 0)$, with
/// $P'(a)$ (a 1×1 Jacobian).
pub fn section_map_roll<M: RollModel>(model: &M, a: f64) -> Result<SectionMap, DynamicsError> {
    check_section(&[a], 1)?;
    let flow = RollFlow(model);
    let ret = return_map::<_, 2, 6>(&flow, &[a, 0.0], 0, 1, None)?;
    let dp = section_jacobian(&flow, &ret, 1, &[0]);
    Ok(SectionMap {
        image: vec![ret.z[0]],
        jacobian: dp,
        period: ret.period,
    })
}

/// The 3-DOF return map from the positive roll peak with section coordinates `u` in the order
/// of [`section_coordinates_3dof`] ($p = 0$; without gravity $\varphi = 0$ at the start).
pub fn section_map_3dof<M: LateralModel + ?Sized>(model: &M, u: &[f64]) -> Result<SectionMap, DynamicsError> {
    let (sec, _) = section_coordinates_3dof(model);
    check_section(u, sec.len())?;
    let z = section_state(sec, u);
    let flow = LateralFlow(model);
    let ret = return_map::<_, 4, 20>(&flow, &z, 1, 2, None)?;
    let dp = section_jacobian(&flow, &ret, 2, sec);
    Ok(SectionMap {
        image: sec.iter().map(|&i| ret.z[i]).collect(),
        jacobian: dp,
        period: ret.period,
    })
}

fn section_state(sec: &[usize], u: &[f64]) -> [f64; 4] {
    let mut z = [0.0; 4];
    for (&i, &v) in sec.iter().zip(u) {
        z[i] = v;
    }
    z
}

/// The orbit through the section point `a` of a 1-DOF model, measured without a Newton
/// iteration (`iterations` = 0, `residual` = $|P(a) - a|$): for a point another solver has
/// already converged.
pub fn periodic_orbit_roll_at<M: RollModel>(model: &M, a: f64) -> Result<PeriodicOrbit, DynamicsError> {
    check_section(&[a], 1)?;
    let flow = RollFlow(model);
    let mut steps = Vec::new();
    let ret = return_map::<_, 2, 6>(&flow, &[a, 0.0], 0, 1, Some(&mut steps))?;
    let dp = section_jacobian(&flow, &ret, 1, &[0]);
    let residual = (ret.z[0] - a).abs();
    let c = Converged {
        z: [a, 0.0],
        ret,
        dp,
        iterations: 0,
        residual,
    };
    measure_orbit(c, &ret, &steps, 0, 1, vec![a, 0.0], false)
}

/// The 3-DOF orbit through the section point `u` ([`section_map_3dof`]), measured without a
/// Newton iteration, as [`periodic_orbit_roll_at`].
pub fn periodic_orbit_3dof_at<M: LateralModel + ?Sized>(model: &M, u: &[f64]) -> Result<PeriodicOrbit, DynamicsError> {
    let (sec, _) = section_coordinates_3dof(model);
    check_section(u, sec.len())?;
    let z = section_state(sec, u);
    let flow = LateralFlow(model);
    let mut steps = Vec::new();
    let ret = return_map::<_, 4, 20>(&flow, &z, 1, 2, Some(&mut steps))?;
    let dp = section_jacobian(&flow, &ret, 2, sec);
    let residual = sec.iter().map(|&i| (ret.z[i] - z[i]).abs()).fold(0.0, f64::max);
    let c = Converged {
        z,
        ret,
        dp,
        iterations: 0,
        residual,
    };
    measure_orbit(c, &ret, &steps, 1, 2, vec![z[0], z[1], 0.0, 0.0, z[3]], sec.len() == 2)
}
