//! The paper's 3-DOF limit cycle, Eqs. 19–22 (docs/theory.md §2.3–2.4).
//!
//! The paper assumes in-phase modes $\beta = G\varphi$, $\psi = H\varphi$, $\varphi = A\cos\Omega t$
//! and keeps four of the six first-harmonic balances:
//!
//! $$A = -\frac{3\pi}{4}\,\frac{\bar L_{p0} + H\bar L_r}{G\bar L_{p\beta} + 2\Omega\bar L_{pp}}
//!   \quad(19)\qquad \Omega^2 = -G\bar L_\beta\quad(20)$$
//! $$G = \bar Y_p + H\bar Y_r\quad(21)\qquad
//!   H = -\frac{\bar N_{p0} + \frac{4A}{3\pi}(G\bar N_{p\beta} + 2\Omega\bar N_{pp})}{\bar N_r}\quad(22)$$
//!
//! Eliminating A, G and H leaves an exact cubic in Ω (docs/theory.md §2.4), solved here for *every* root
//! ([`cubic_solutions`]); the paper's own fixed-point iteration ([`fixed_point`]) finds one of
//! them and is kept as a cross-check, as are the dimensional "g/f/h" second forms of Eqs. 19–22.
//!
//! These equations drop $\bar Y_\beta$, $\bar Y_\varphi$, $\bar N_\beta$, the yaw inertia and all
//! phase lags (docs/theory.md §2.3); they reproduce the paper's figures but not the time domain. The
//! consistent balance is [`crate::harmonic_balance`].
//!
//! The 1-DOF model is the special case $G = \sin\alpha_s$, $H = 0$: Eq. 19 becomes Eq. 9 and
//! Eq. 20 becomes Eq. 7.

use crate::exceeds;
use crate::outcome::{LimitCycle, NoLimitCycleReason};
use crate::polynomial;
use std::f64::consts::PI;
use wingrock_dynamics::{BarredDerivatives, Case};

/// $4/(3\pi)$: the first-harmonic gain of $|\cos\theta|$ against $\sin^2\theta$ (docs/theory.md §2.2).
const FOUR_OVER_THREE_PI: f64 = 4.0 / (3.0 * PI);

/// Convergence test of the paper's fixed-point iteration (docs/theory.md §2.4, step 6): the
/// estimated distance to the fixed point of every reported quantity, G and H absolute (they are
/// O(1) ratios), A and Ω relative, is below this.
///
/// It bounds the *error*, not the step: the iteration converges linearly, with ratio κ, so after
/// a step δ the iterate is still κ/(1 − κ)·δ away; and A (Eq. 19) amplifies an error of H by
/// $\bar L_r/(\bar L_{p0} + H\bar L_r)$, which grows without bound near onset ($P_0 \to 0$,
/// small cycles). A step test $|\Delta G|, |\Delta H| < 10^{-12}$ alone once returned an A
/// 5e-10 (relative) from the root, at κ ≈ 0.40 and $\bar L_r/(\bar L_{p0} + H\bar L_r) \approx 10^3$
/// (proptest-regressions/properties.txt).
pub const FIXED_POINT_TOLERANCE: f64 = 1e-12;

/// Default iteration cap of [`fixed_point`]; the iteration converges in 9–10 iterations on the
/// tests' constructed sets (median 13 on their random neighbourhoods), so hitting this means it
/// is not converging (κ ≳ 0.86: 200 iterations do not bring an O(1) error below 1e-12).
pub const FIXED_POINT_MAX_ITERATIONS: usize = 200;

pub use crate::notes::PAPER_STABILITY_NOTE;

/// A root of Eqs. 19–22.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperSolution {
    /// Roll amplitude A, rad.
    pub amplitude: f64,
    /// Frequency Ω, rad/s.
    pub omega: f64,
    /// Sideslip ratio G = β/φ (in phase).
    pub g: f64,
    /// Yaw ratio H = ψ/φ (in phase, signed).
    pub h: f64,
    /// Net roll damping $P_0 = \bar L_{p0} - \rho\bar N_{p0}$, $\rho = \bar L_r/\bar N_r$, 1/s.
    pub net_damping_p0: f64,
    /// Iterations taken (0 for the cubic).
    pub iterations: usize,
    /// Largest relative residual of Eqs. 19–22 at this point ([`residual_eqs_19_22`]).
    pub residual: f64,
}

impl PaperSolution {
    /// Stable iff $P_0 > 0$: with G and Ω frozen, $\dot a = \frac a2\,[P_0 + \frac{4a}{3\pi}(G P_\beta
    /// + 2\Omega P_p)]$, so $F'(A) = -P_0/2$ (docs/theory.md §2.4, step 5).
    pub fn stable(&self) -> bool {
        self.net_damping_p0 > 0.0
    }

    /// $F'(A) = -P_0/2$, 1/s.
    pub fn growth_rate(&self) -> f64 {
        -0.5 * self.net_damping_p0
    }

    /// As an outcome [`LimitCycle`] (in-phase modes: both phases are 0).
    pub fn to_limit_cycle(&self) -> LimitCycle {
        LimitCycle {
            amplitude: self.amplitude,
            omega: self.omega,
            period: 2.0 * PI / self.omega,
            phi_mean: 0.0,
            g: self.g,
            h: self.h,
            beta_phase: 0.0,
            psi_phase: 0.0,
            stable: self.stable(),
            growth_rate: self.growth_rate(),
            stability_note: PAPER_STABILITY_NOTE,
            iterations: self.iterations,
            residual: self.residual,
        }
    }
}

/// Eq. 20: $\Omega^2 = -G\bar L_\beta$, rad²/s².
pub fn omega_squared_eq20(b: &BarredDerivatives, g: f64) -> f64 {
    -g * b.l.beta
}

/// Eq. 19, first form: $A = -\frac{3\pi}{4}(\bar L_{p0} + H\bar L_r)/(G\bar L_{p\beta} + 2\Omega\bar L_{pp})$, rad.
///
/// With $G = \sin\alpha_s$, $H = 0$ and $I_{xz} = 0$ this is Eq. 9.
pub fn amplitude_eq19(b: &BarredDerivatives, g: f64, h: f64, omega: f64) -> f64 {
    -(b.l.p0 + h * b.l.r) / (FOUR_OVER_THREE_PI * (g * b.l.pbeta + 2.0 * omega * b.l.pp))
}

/// Eq. 21: $G = \bar Y_p + H\bar Y_r$.
pub fn sideslip_ratio_eq21(b: &BarredDerivatives, h: f64) -> f64 {
    b.y_p + h * b.y_r
}

/// Eq. 22, first form: $H = -[\bar N_{p0} + \frac{4A}{3\pi}(G\bar N_{p\beta} + 2\Omega\bar N_{pp})]/\bar N_r$.
///
/// Infinite or NaN when $\bar N_r = 0$ (the caller reports [`NoLimitCycleReason::HUndefined`]).
pub fn yaw_ratio_eq22(b: &BarredDerivatives, g: f64, amplitude: f64, omega: f64) -> f64 {
    -(b.n.p0 + FOUR_OVER_THREE_PI * amplitude * (g * b.n.pbeta + 2.0 * omega * b.n.pp)) / b.n.r
}

/// The largest relative residual of Eqs. 19–22 at `(A, Ω, G, H)`: each balance's residual over
/// the sum of the magnitudes of its terms (so 1e-16 is exact to rounding).
pub fn residual_eqs_19_22(b: &BarredDerivatives, s: &PaperSolution) -> f64 {
    let (a, w, g, h) = (s.amplitude, s.omega, s.g, s.h);
    let k = FOUR_OVER_THREE_PI * a;
    let rel = |terms: &[f64]| {
        let sum: f64 = terms.iter().sum();
        let size: f64 = terms.iter().map(|t| t.abs()).sum();
        if size > 0.0 { sum.abs() / size } else { 0.0 }
    };
    let r19 = rel(&[b.l.p0, h * b.l.r, k * g * b.l.pbeta, k * 2.0 * w * b.l.pp]);
    let r20 = rel(&[w * w, g * b.l.beta]);
    let r21 = rel(&[g, -b.y_p, -h * b.y_r]);
    let r22 = rel(&[b.n.p0, h * b.n.r, k * g * b.n.pbeta, k * 2.0 * w * b.n.pp]);
    r19.max(r20).max(r21).max(r22)
}

/// The exact cubic in Ω to which Eqs. 19–22 reduce (docs/theory.md §2.4), and the quantities behind it.
///
/// With $\rho = \bar L_r/\bar N_r$, $P_X = \bar L_X - \rho\bar N_X$, $c = -1/\bar L_\beta$,
/// $q = \bar Y_r/\bar N_r$, $K_0 = \bar Y_p - q\bar N_{p0}$ and $d(\Omega) = c\Omega P_\beta + 2P_p$:
/// $G = c\Omega^2$, $A = -\frac{3\pi}{4}P_0/(\Omega\,d(\Omega))$ and
/// $$p_3\Omega^3 + p_2\Omega^2 + p_1\Omega + p_0 = 0,\quad p_3 = c^2P_\beta,\ p_2 = 2cP_p,\
///   p_1 = -c(K_0P_\beta + qP_0\bar N_{p\beta}),\ p_0 = -2(K_0P_p + qP_0\bar N_{pp}).$$
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CubicInOmega {
    /// $\rho = \bar L_r/\bar N_r$.
    pub rho: f64,
    /// $P_0 = \bar L_{p0} - \rho\bar N_{p0}$, 1/s.
    pub net_damping_p0: f64,
    /// $P_\beta = \bar L_{p\beta} - \rho\bar N_{p\beta}$, 1/(s rad).
    pub net_damping_pbeta: f64,
    /// $P_p = \bar L_{pp} - \rho\bar N_{pp}$, 1/rad.
    pub net_damping_pp: f64,
    /// $c = -1/\bar L_\beta$, s² rad (so that $G = c\Omega^2$).
    pub c: f64,
    /// $q = \bar Y_r/\bar N_r$, s.
    pub q: f64,
    /// $K_0 = \bar Y_p - q\bar N_{p0}$.
    pub k0: f64,
    /// $[p_0, p_1, p_2, p_3]$ (ascending powers of Ω in rad/s).
    pub coefficients: [f64; 4],
}

impl CubicInOmega {
    /// Build the cubic. Fails with the paper's reason when $\bar N_r = 0$ (H undefined) or
    /// $\bar L_\beta \ge 0$ (no G > 0 gives Ω² > 0; reported at $G = |\bar Y_p|$, the H = 0 value
    /// of Eq. 21).
    pub fn new(b: &BarredDerivatives) -> Result<Self, NoLimitCycleReason> {
        if b.n.r == 0.0 {
            return Err(NoLimitCycleReason::HUndefined);
        }
        if b.l.beta >= 0.0 {
            return Err(NoLimitCycleReason::OmegaSquaredNotPositive {
                omega_squared: omega_squared_eq20(b, b.y_p.abs()),
            });
        }
        let rho = b.l.r / b.n.r;
        let p0 = b.l.p0 - rho * b.n.p0;
        let pb = b.l.pbeta - rho * b.n.pbeta;
        let pp = b.l.pp - rho * b.n.pp;
        let c = -1.0 / b.l.beta;
        let q = b.y_r / b.n.r;
        let k0 = b.y_p - q * b.n.p0;
        let coefficients = [
            -2.0 * (k0 * pp + q * p0 * b.n.pp),
            -c * (k0 * pb + q * p0 * b.n.pbeta),
            2.0 * c * pp,
            c * c * pb,
        ];
        Ok(Self {
            rho,
            net_damping_p0: p0,
            net_damping_pbeta: pb,
            net_damping_pp: pp,
            c,
            q,
            k0,
            coefficients,
        })
    }

    /// $d(\Omega) = c\Omega P_\beta + 2P_p$, the factor the cubic was multiplied by, 1/rad.
    pub fn d(&self, omega: f64) -> f64 {
        self.c * omega * self.net_damping_pbeta + 2.0 * self.net_damping_pp
    }

    /// Value of the cubic at Ω.
    pub fn value(&self, omega: f64) -> f64 {
        polynomial::eval(&self.coefficients, omega).0
    }

    /// Every real root of the cubic, rad/s, ascending (including Ω ≤ 0 and spurious roots).
    pub fn real_roots(&self) -> Vec<f64> {
        // Solve in x = Ω/ω_s, ω_s = |L̄_β|^½ ≈ Ω/√G, so that the coefficients are of one size
        // and the relative trimming threshold means the same thing for every unit system.
        let ws = (1.0 / self.c).sqrt();
        let scaled: Vec<f64> = self
            .coefficients
            .iter()
            .enumerate()
            .map(|(k, &p)| p * ws.powi(k as i32))
            .collect();
        polynomial::real_roots(&scaled).into_iter().map(|x| x * ws).collect()
    }
}

/// Every admissible root of Eqs. 19–22 (docs/theory.md §2.4, steps 1–4), sorted by amplitude.
///
/// For each real root Ω > 0 of [`CubicInOmega`]: a root where $d(\Omega)$ vanishes (relative to
/// its two terms, below 1e-9) is spurious, introduced by multiplying through by $d$ (it happens,
/// e.g., when $\bar Y_r = 0$); otherwise $G = c\Omega^2$, $A = -\frac{3\pi}{4}P_0/(\Omega d)$ and
/// H from Eq. 22, accepted if A > 0 and G > 0.
///
/// `Err` is the reason there is no admissible root: H undefined, Ω² ≤ 0, A ≤ 0 (when exactly one
/// candidate root was rejected for it), or no admissible root (with the list of rejections).
pub fn cubic_solutions(b: &BarredDerivatives) -> Result<Vec<PaperSolution>, NoLimitCycleReason> {
    let cubic = CubicInOmega::new(b)?;
    if cubic.net_damping_pbeta == 0.0 && cubic.net_damping_pp == 0.0 {
        return Err(NoLimitCycleReason::NoAdmissibleRoot {
            roots_found: 0,
            detail: "the nonlinear damping vanishes (P_beta = P_p = 0): Eq. 19 has no finite amplitude".into(),
        });
    }
    let roots = cubic.real_roots();
    let mut accepted = Vec::new();
    let mut rejected = Vec::new();
    let mut amplitude_rejections = Vec::new();
    let mut candidates = 0;
    for &omega in &roots {
        if !exceeds(omega, 0.0) {
            rejected.push(format!("Omega = {omega:.6e} rad/s <= 0"));
            continue;
        }
        let d = cubic.d(omega);
        let d_size = (cubic.c * omega * cubic.net_damping_pbeta).abs() + 2.0 * cubic.net_damping_pp.abs();
        // A genuine root with |d| this small would have A ~ 1e9 times a normal amplitude.
        if d.abs() <= 1e-9 * d_size {
            rejected.push(format!("Omega = {omega:.6} rad/s is spurious (d(Omega) = 0)"));
            continue;
        }
        candidates += 1;
        let g = cubic.c * omega * omega;
        let amplitude = -0.75 * PI * cubic.net_damping_p0 / (omega * d);
        let h = yaw_ratio_eq22(b, g, amplitude, omega);
        if !(amplitude > 0.0 && amplitude.is_finite()) {
            rejected.push(format!("Omega = {omega:.6} rad/s gives A = {amplitude:.6e} rad <= 0"));
            amplitude_rejections.push(amplitude);
            continue;
        }
        if !exceeds(g, 0.0) || !h.is_finite() {
            rejected.push(format!("Omega = {omega:.6} rad/s gives G = {g:.6e}, H = {h:.6e}"));
            continue;
        }
        let mut s = PaperSolution {
            amplitude,
            omega,
            g,
            h,
            net_damping_p0: cubic.net_damping_p0,
            iterations: 0,
            residual: 0.0,
        };
        s.residual = residual_eqs_19_22(b, &s);
        accepted.push(s);
    }
    if !accepted.is_empty() {
        accepted.sort_by(|x, y| x.amplitude.total_cmp(&y.amplitude));
        return Ok(accepted);
    }
    // Ω ≤ 0 and spurious roots are not candidates at all: if the only physical candidate
    // failed on its amplitude, that is the paper's "A <= 0".
    if candidates == 1 && amplitude_rejections.len() == 1 {
        return Err(NoLimitCycleReason::AmplitudeNotPositive {
            amplitude: amplitude_rejections[0],
        });
    }
    let detail = if roots.is_empty() {
        "the cubic in Omega (docs/theory.md §2.4) has no real root".to_string()
    } else {
        rejected.join("; ")
    };
    Err(NoLimitCycleReason::NoAdmissibleRoot {
        roots_found: roots.len(),
        detail,
    })
}

/// The paper's fixed-point iteration (docs/theory.md §2.4, step 6): from $G_0$ (the paper: $\sin\alpha_s$)
/// and $H_0 = 0$, repeat Ω (Eq. 20) → A (Eq. 19, first form) → H (Eq. 22) → G (Eq. 21) until
/// the estimated error of G, H, A and Ω is below [`FIXED_POINT_TOLERANCE`].
///
/// The error estimate: with δ_k the step of iteration k (max-norm of ΔG, ΔH, ΔA/A, ΔΩ/Ω) and
/// κ = δ_k/δ_{k−1}, the distance to the fixed point is κ/(1 − κ)·δ_k (the geometric tail
/// δ_k(κ + κ² + …)). After the first iteration $G = \bar Y_p + H\bar Y_r$ exactly, so from the
/// second step on the iteration is a map of H alone and κ is its secant slope: the estimate is
/// exact to first order near the root. A step that does not shrink (κ ≥ 1) is not a contraction
/// and never counts as converged; a zero step is a fixed point in floating point.
///
/// It finds at most one root and has no convergence guarantee; `Err(NotConverged)` after
/// `max_iterations` (with the last error estimate, or the last step while the steps did not
/// shrink) or as soon as an iterate is not finite, and the paper's reasons (Ω² ≤ 0 at an
/// iterate, A ≤ 0 or G ≤ 0 at the converged point, H undefined).
pub fn fixed_point(b: &BarredDerivatives, g0: f64, max_iterations: usize) -> Result<PaperSolution, NoLimitCycleReason> {
    if b.n.r == 0.0 {
        return Err(NoLimitCycleReason::HUndefined);
    }
    // Ω (Eq. 20) and A (Eq. 19) of an iterate (G, H).
    let omega_amplitude = |g: f64, h: f64| {
        let omega_squared = omega_squared_eq20(b, g);
        if !exceeds(omega_squared, 0.0) {
            return Err(NoLimitCycleReason::OmegaSquaredNotPositive { omega_squared });
        }
        let omega = omega_squared.sqrt();
        Ok((omega, amplitude_eq19(b, g, h, omega)))
    };
    // |x − y|/|x|, 0 when equal (also at x = y = 0).
    let relative = |x: f64, y: f64| if x == y { 0.0 } else { (x - y).abs() / x.abs() };
    let (mut g, mut h) = (g0, 0.0);
    let (mut omega, mut amplitude) = omega_amplitude(g, h)?;
    let mut last_step = f64::NAN;
    let mut estimate = f64::INFINITY;
    for k in 1..=max_iterations {
        let h_next = yaw_ratio_eq22(b, g, amplitude, omega);
        let g_next = sideslip_ratio_eq21(b, h_next);
        if !(g_next.is_finite() && h_next.is_finite()) {
            return Err(NoLimitCycleReason::NotConverged {
                iterations: k,
                residual: f64::INFINITY,
            });
        }
        let (omega_next, amplitude_next) = omega_amplitude(g_next, h_next)?;
        let step = (g_next - g)
            .abs()
            .max((h_next - h).abs())
            .max(relative(amplitude_next, amplitude))
            .max(relative(omega_next, omega));
        if !step.is_finite() {
            return Err(NoLimitCycleReason::NotConverged {
                iterations: k,
                residual: f64::INFINITY,
            });
        }
        (g, h, omega, amplitude) = (g_next, h_next, omega_next, amplitude_next);
        // κ = step/last_step: NaN on the first two iterations, which cannot converge unless the
        // step is exactly 0 (a fixed point in floating point).
        let kappa = step / last_step;
        estimate = if step == 0.0 {
            0.0
        } else if kappa < 1.0 {
            kappa / (1.0 - kappa) * step
        } else {
            step
        };
        // The first step also moves G from G₀ onto Eq. 21's line G = Ȳ_p + HȲ_r: its ratio to
        // the second is not the map's slope (it once gave κ = 7e-7 where the slope is 3e-4 and
        // stopped at an A 2e-11 from the root), so ratios start with the second step.
        last_step = if k == 1 { f64::NAN } else { step };
        let contracting = step == 0.0 || kappa < 1.0;
        if contracting && estimate < FIXED_POINT_TOLERANCE {
            if !exceeds(amplitude, 0.0) {
                return Err(NoLimitCycleReason::AmplitudeNotPositive { amplitude });
            }
            if !exceeds(g, 0.0) {
                return Err(NoLimitCycleReason::NoAdmissibleRoot {
                    roots_found: 1,
                    detail: format!("the fixed point has G = {g:.6e} <= 0"),
                });
            }
            let rho = b.l.r / b.n.r;
            let mut s = PaperSolution {
                amplitude,
                omega,
                g,
                h,
                net_damping_p0: b.l.p0 - rho * b.n.p0,
                iterations: k,
                residual: 0.0,
            };
            s.residual = residual_eqs_19_22(b, &s);
            return Ok(s);
        }
    }
    Err(NoLimitCycleReason::NotConverged {
        iterations: max_iterations,
        residual: estimate,
    })
}

/// The inertia factors of the dimensional (second) forms of Eqs. 19 and 22.
///
/// $$h = \frac{I_{zz}C_{l_r} + I_{xz}C_{n_r}}{I_{xz}C_{l_r} + I_{xx}C_{n_r}},\quad
///   g = 1 - h\frac{I_{xz}}{I_{zz}},\quad f = \frac{I_{xx}}{I_{zz}}\Big(\frac{I_{xz}}{I_{xx}} - h\Big)$$
///
/// (not to be confused with the mode ratios G and H). $\rho = \bar L_r/\bar N_r = h\cos\alpha_s$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InertiaFactors {
    /// h (dimensionless).
    pub h: f64,
    /// g (dimensionless).
    pub g: f64,
    /// f (dimensionless).
    pub f: f64,
}

impl InertiaFactors {
    /// From the mass properties and C_lr, C_nr of a case.
    pub fn from_case(case: &Case) -> Self {
        let (ixx, izz, ixz) = (case.mass.ixx, case.mass.izz, case.mass.ixz);
        let d = &case.derivatives;
        let h = (izz * d.cl_r + ixz * d.cn_r) / (ixz * d.cl_r + ixx * d.cn_r);
        Self {
            h,
            g: 1.0 - h * ixz / izz,
            f: ixx / izz * (ixz / ixx - h),
        }
    }
}

/// Eq. 19, second (H-eliminated, dimensional) form, rad:
/// $$A = -\frac{3\pi}{4}\,\frac{gC_{l_{p0}} + fC_{n_{p0}}}{G(gC_{l_{p\beta}} + fC_{n_{p\beta}}) +
///   \frac{\Omega b}{V}(gC_{l_{pp}} + fC_{n_{pp}})}$$
pub fn amplitude_eq19_gfh(case: &Case, g_ratio: f64, omega: f64) -> f64 {
    let k = InertiaFactors::from_case(case);
    let d = &case.derivatives;
    let wbv = omega * case.reference.span / case.flight.speed;
    -0.75 * PI * (k.g * d.cl_p0 + k.f * d.cn_p0)
        / (g_ratio * (k.g * d.cl_pbeta + k.f * d.cn_pbeta) + wbv * (k.g * d.cl_pp + k.f * d.cn_pp))
}

/// Eq. 20, dimensional form, rad²/s²:
/// $\Omega^2 = -G\,\bar q S b\,(I_{zz}C_{l_\beta} + I_{xz}C_{n_\beta})/(I_{xx}I_{zz} - I_{xz}^2)$.
pub fn omega_squared_eq20_dimensional(case: &Case, g_ratio: f64) -> f64 {
    let (ixx, izz, ixz) = (case.mass.ixx, case.mass.izz, case.mass.ixz);
    let qsb = case.flight.dynamic_pressure() * case.reference.area * case.reference.span;
    let d = &case.derivatives;
    -g_ratio * qsb * (izz * d.cl_beta + ixz * d.cn_beta) / (ixx * izz - ixz * ixz)
}

/// Eq. 21, dimensional form:
/// $G = \sin\alpha_s - H\cos^2\alpha_s + \frac{\bar q S b}{2mV^2}(C_{Y_p} + H C_{Y_r}\cos\alpha_s)$.
pub fn sideslip_ratio_eq21_dimensional(case: &Case, h_ratio: f64) -> f64 {
    let (sa, ca) = case.flight.alpha_s.sin_cos();
    let v = case.flight.speed;
    let k = case.flight.dynamic_pressure() * case.reference.area * case.reference.span / (2.0 * case.mass.mass * v * v);
    let d = &case.derivatives;
    sa - h_ratio * ca * ca + k * d.cy_p + h_ratio * k * d.cy_r * ca
}

/// Eq. 22, dimensional form (docs/theory.md §1.3: cos α_s in the denominator):
/// $$H = -\frac{I_{xz}C_{l_{p0}} + I_{xx}C_{n_{p0}} + \frac{4A}{3\pi}\big[G(I_{xz}C_{l_{p\beta}} +
///   I_{xx}C_{n_{p\beta}}) + \frac{b\Omega}{V}(I_{xz}C_{l_{pp}} + I_{xx}C_{n_{pp}})\big]}
///   {(I_{xz}C_{l_r} + I_{xx}C_{n_r})\cos\alpha_s}$$
pub fn yaw_ratio_eq22_dimensional(case: &Case, g_ratio: f64, amplitude: f64, omega: f64) -> f64 {
    let (ixx, ixz) = (case.mass.ixx, case.mass.ixz);
    let d = &case.derivatives;
    let wbv = omega * case.reference.span / case.flight.speed;
    let num = ixz * d.cl_p0
        + ixx * d.cn_p0
        + FOUR_OVER_THREE_PI
            * amplitude
            * (g_ratio * (ixz * d.cl_pbeta + ixx * d.cn_pbeta) + wbv * (ixz * d.cl_pp + ixx * d.cn_pp));
    -num / ((ixz * d.cl_r + ixx * d.cn_r) * case.flight.alpha_s.cos())
}
