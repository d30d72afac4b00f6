//! The consistent first-harmonic balance HB1 of Eqs. 12–14 (docs/theory.md §2.5).
//!
//! With $\varphi = A\cos\omega t$, $\beta = A\,\mathrm{Re}(b\,e^{i\omega t})$ and
//! $\psi = A\,\mathrm{Re}(s\,e^{i\omega t})$ (complex mode ratios $b$, $s$: amplitude *and*
//! phase), the first harmonics of Eqs. 12–14 divided by A are
//!
//! $$i\omega b = \bar Y_\beta b + i\omega\bar Y_p + i\omega\bar Y_r s + \bar Y_\varphi\,\gamma(A)$$
//! $$-\omega^2 = \bar L_\beta b + i\omega\bar L_{p0} + \bar L_{p\beta}n_1 + \bar L_{pp}n_2 + i\omega\bar L_r s$$
//! $$-\omega^2 s = \bar N_\beta b + i\omega\bar N_{p0} + \bar N_{p\beta}n_1 + \bar N_{pp}n_2 + i\omega\bar N_r s$$
//!
//! with the closed-form describing functions of $|\beta|\dot\varphi$ and $|\dot\varphi|\dot\varphi$
//! ([`describing_functions`])
//!
//! $$n_1 = i\omega\,\frac{2A|b|}{\pi}\Big(1 - \frac{e^{2i\arg b}}{3}\Big),\qquad
//!   n_2 = i\omega\,\frac{4A}{3\pi}\,2\omega,$$
//!
//! and $\gamma = 1$ (the paper's $\bar Y_\varphi\varphi$) or $\gamma = 2J_1(A)/A$ (the exact
//! $\bar Y_\varphi\sin\varphi$, [`Kinematics::Exact`]). Six real equations in the six real
//! unknowns $(\omega, A, b, s)$; dividing by A removes the trivial solution. Unlike the paper's
//! Eqs. 19–22 nothing is dropped: $\bar Y_\beta$, $\bar Y_\varphi$, $\bar N_\beta$, the yaw
//! inertia and the phase lags all stay.
//!
//! # The amplitude equation and the stability label
//!
//! Replace $i\omega$ by $\lambda = \sigma + i\omega$ in the linear terms and keep the describing
//! functions as *equivalent gains* on $\varphi$ and $\dot\varphi$
//! ($n_1 \to \lambda\,\mathrm{Re}K_1 - \omega\,\mathrm{Im}K_1$ with $n_1 = i\omega K_1$, and
//! $n_2 \to \lambda K_2$): for each amplitude A this is the eigenproblem of the equivalent
//! linear system, whose oscillatory eigenvalue $\lambda(A) = \sigma(A) + i\omega(A)$ is the
//! amplitude-dependent growth rate and frequency ([`HarmonicBalance::damping_at`]). Then
//! $\dot a \approx \sigma(a)\,a$ (for the 1-DOF model this is exactly the averaged equation of
//! docs/theory.md §2.2, $\sigma = \frac12[L_{p0} + \frac{4a}{3\pi}D]$), so:
//!
//! * at $A = 0$, $\lambda$ is the eigenvalue of the 4×4 linearization ([`crate::onset`]): HB1
//!   reproduces the true onset;
//! * the HB1 limit cycles are the roots $\sigma(A) = 0$;
//! * a cycle is labelled **stable iff $F'(A) = A\,d\sigma/dA < 0$** (the describing-function
//!   amplitude criterion, Loeb's criterion), with $d\sigma/dA$ from implicit differentiation.
//!   The label concerns the amplitude direction only; the non-oscillatory modes (spiral, roll
//!   subsidence) are not part of it and are reported by the 4×4 eigenvalues.
//!
//! # Solution strategy ([`HarmonicBalance::limit_cycles`])
//!
//! Continuation of $\sigma(A)$ from each oscillatory mode of the 4×4 system at $A = 0$ up to
//! `amplitude_max`, bracketing every sign change and refining it (bisection on the branch, then
//! damped Newton on HB1); plus damped Newton on HB1 from any seeds given (the paper's solution).
//! Every reported cycle is a converged HB1 root with A > 0 and ω > 0.

use crate::exceeds;
use crate::onset::lateral_eigenvalues;
use crate::outcome::{LimitCycle, NoLimitCycleReason, Outcome};
use nalgebra::{Complex, Matrix6, Vector6};
use std::f64::consts::PI;
use wingrock_dynamics::{BarredDerivatives, Kinematics};

/// Complex numbers (mode ratios and eigenvalues).
pub type C64 = Complex<f64>;

pub use crate::notes::{HB1_FOLD_NOTE, HB1_STABILITY_NOTE};

/// Options of the HB1 solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicBalanceOptions {
    /// Largest roll amplitude searched, rad.
    pub amplitude_max: f64,
    /// Number of continuation steps on (0, `amplitude_max`] (halved adaptively on failure).
    pub continuation_steps: usize,
    /// Newton converges when the max-norm of the scaled residual is below this (the residual is
    /// scaled by the roll frequency scale $\sqrt{|\bar L_\beta|}$, so it is dimensionless).
    pub tolerance: f64,
    /// Newton iteration cap.
    pub max_iterations: usize,
}

impl Default for HarmonicBalanceOptions {
    fn default() -> Self {
        // π/2: the small-angle model (|β| = G|φ|, Eq. 12's φ) means nothing beyond 90° of bank.
        // 200 steps of 0.45°: two roots of σ(A) closer than a step (a near-fold of cycles)
        // could be missed; isolated roots cannot.
        Self {
            amplitude_max: 0.5 * PI,
            continuation_steps: 200,
            tolerance: 1e-12,
            max_iterations: 50,
        }
    }
}

/// A point of the HB1 system or of its amplitude equation: the equivalent-linear eigenvalue
/// $\lambda = \sigma + i\omega$ and mode at roll amplitude A.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModePoint {
    /// Roll amplitude A, rad.
    pub amplitude: f64,
    /// Growth rate σ, 1/s (0 on an HB1 limit cycle).
    pub sigma: f64,
    /// Frequency ω, rad/s.
    pub omega: f64,
    /// Sideslip mode ratio $b = \hat\beta/\hat\varphi$.
    pub b: C64,
    /// Yaw mode ratio $s = \hat\psi/\hat\varphi$.
    pub s: C64,
}

/// An HB1 limit cycle before labelling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hb1Solution {
    /// The cycle (σ = 0).
    pub point: ModePoint,
    /// Newton iterations of the final solve.
    pub iterations: usize,
    /// Final scaled residual, max-norm.
    pub residual: f64,
}

/// Why a continuation branch of σ(A) ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BranchEnd {
    /// Reached `amplitude_max`.
    Completed,
    /// Newton failed even with the smallest step, at this amplitude (rad).
    Failed {
        /// Last amplitude reached, rad.
        amplitude: f64,
    },
    /// ω fell to (nearly) zero: the mode stopped oscillating at this amplitude (rad).
    NotOscillatory {
        /// Last amplitude reached, rad.
        amplitude: f64,
    },
}

/// The amplitude equation σ(A) along one mode, from A = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct DampingBranch {
    /// Points at increasing amplitude; the first is the 4×4 eigenvalue at A = 0.
    pub points: Vec<ModePoint>,
    /// How the branch ended.
    pub end: BranchEnd,
}

/// The closed-form describing functions (docs/theory.md §2.5) of $|\beta|\dot\varphi$ and
/// $|\dot\varphi|\dot\varphi$ per unit roll amplitude, for $\varphi = A\cos\omega t$,
/// $\beta = A\,\mathrm{Re}(b e^{i\omega t})$:
///
/// $$n_1 = i\omega\,\frac{2A|b|}{\pi}\Big(1 - \frac{e^{2i\arg b}}{3}\Big),\qquad
///   n_2 = i\omega\,\frac{8A\omega}{3\pi}$$
///
/// (the first harmonic of the term is $A\,\mathrm{Re}(n\,e^{i\omega t})$). For real b,
/// $n_1 = i\omega\frac{4A}{3\pi}|b|$, the paper's describing function.
pub fn describing_functions(amplitude: f64, omega: f64, b: C64) -> (C64, C64) {
    let (k1, k2) = gains(amplitude, omega, b);
    let iw = C64::new(0.0, omega);
    (iw * k1, iw * k2)
}

/// $K_1 = \frac{2A}{\pi}(|b| - b^2/(3|b|))$ and $K_2 = \frac{8A\omega}{3\pi}$, with $n = i\omega K$.
fn gains(amplitude: f64, omega: f64, b: C64) -> (C64, f64) {
    let mag = b.norm();
    // |b| − b²/(3|b|) = |b|(1 − e^{2i arg b}/3); written without arg so it is smooth in b ≠ 0.
    let k1 = if mag > 0.0 {
        (C64::new(mag, 0.0) - b * b / (3.0 * mag)) * (2.0 * amplitude / PI)
    } else {
        C64::new(0.0, 0.0)
    };
    (k1, 8.0 * amplitude * omega / (3.0 * PI))
}

/// First-harmonic gain of the gravity term per unit roll amplitude: 1 for the paper's
/// $\bar Y_\varphi\varphi$, $2J_1(A)/A$ for the exact $\bar Y_\varphi\sin\varphi$.
pub fn gravity_gain(kinematics: Kinematics, amplitude: f64) -> f64 {
    match kinematics {
        Kinematics::Paper => 1.0,
        Kinematics::Exact => {
            // 2J₁(x)/x = Σ_k (−1)^k (x/2)^{2k} / (k!(k+1)!); at x ≤ π the terms fall below
            // 1e-17 by k = 12, so 20 terms are exact to rounding.
            let q = 0.25 * amplitude * amplitude;
            let mut term = 1.0;
            let mut sum = 1.0;
            for k in 1..20 {
                term *= -q / (k as f64 * (k + 1) as f64);
                sum += term;
            }
            sum
        }
    }
}

/// The HB1 problem for one set of barred derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicBalance {
    /// Coefficients of Eqs. 12–14.
    pub barred: BarredDerivatives,
    /// Gravity kinematics (Eq. 12's $\varphi$ or $\sin\varphi$).
    pub kinematics: Kinematics,
    /// Frequency scale $\sqrt{|\bar L_\beta|}$ (rad/s) used to make residuals and unknowns O(1).
    omega_ref: f64,
}

/// Result of a damped Newton solve: unknowns, iterations, final residual.
struct Converged {
    x: Vector6<f64>,
    iterations: usize,
    residual: f64,
}

impl HarmonicBalance {
    /// Set up HB1 for `barred` with the given gravity kinematics.
    pub fn new(barred: &BarredDerivatives, kinematics: Kinematics) -> Self {
        let scale = barred.l.beta.abs().max(barred.n.beta.abs()).sqrt();
        let omega_ref = if scale.is_finite() && scale > 0.0 { scale } else { 1.0 };
        Self {
            barred: *barred,
            kinematics,
            omega_ref,
        }
    }

    /// The three complex balances at eigenvalue $\lambda = \sigma + i\omega$ (σ = 0: HB1 itself),
    /// roll amplitude A and mode ratios b, s; each is "left side − right side", units 1/s, 1/s²,
    /// 1/s².
    pub fn residual(&self, lambda: C64, amplitude: f64, b: C64, s: C64) -> [C64; 3] {
        let d = &self.barred;
        let omega = lambda.im;
        let (k1, k2) = gains(amplitude, omega, b);
        // Equivalent gains: n₁ = iωK₁ = (Re K₁)φ̇ − ω(Im K₁)φ per unit A, so φ̇ → λ, φ → 1.
        let n1 = lambda * k1.re - omega * k1.im;
        let n2 = lambda * k2;
        let grav = d.y_phi * gravity_gain(self.kinematics, amplitude);
        let e1 = lambda * b - d.y_beta * b - lambda * d.y_p - lambda * d.y_r * s - grav;
        let e2 = lambda * lambda - d.l.beta * b - lambda * d.l.p0 - d.l.pbeta * n1 - d.l.pp * n2 - lambda * d.l.r * s;
        let e3 =
            lambda * lambda * s - d.n.beta * b - lambda * d.n.p0 - d.n.pbeta * n1 - d.n.pp * n2 - lambda * d.n.r * s;
        [e1, e2, e3]
    }

    /// Scaled real residual (6 components) for eigenvalue σ + iω.
    fn scaled(&self, sigma: f64, omega: f64, amplitude: f64, b: C64, s: C64) -> Vector6<f64> {
        let w = self.omega_ref;
        let [e1, e2, e3] = self.residual(C64::new(sigma, omega), amplitude, b, s);
        let (e1, e2, e3) = (e1 / w, e2 / (w * w), e3 / (w * w));
        Vector6::new(e1.re, e1.im, e2.re, e2.im, e3.re, e3.im)
    }

    /// HB1 unknowns x = [ω/ω_ref, A, Re b, Im b, Re s, Im s].
    fn hb1_residual(&self, x: &Vector6<f64>) -> Option<Vector6<f64>> {
        let omega = x[0] * self.omega_ref;
        // A roll amplitude beyond 10 rad means nothing for these models (and the series of
        // `gravity_gain` is only exact to rounding up to there): a trial step out there fails.
        if !exceeds(omega, 0.0) || !exceeds(10.0, x[1].abs()) {
            return None;
        }
        Some(self.scaled(0.0, omega, x[1], C64::new(x[2], x[3]), C64::new(x[4], x[5])))
    }

    /// Amplitude-equation unknowns z = [σ/ω_ref, ω/ω_ref, Re b, Im b, Re s, Im s] at fixed A.
    fn mode_residual(&self, amplitude: f64, z: &Vector6<f64>) -> Option<Vector6<f64>> {
        let omega = z[1] * self.omega_ref;
        if !exceeds(omega, 0.0) {
            return None;
        }
        Some(self.scaled(
            z[0] * self.omega_ref,
            omega,
            amplitude,
            C64::new(z[2], z[3]),
            C64::new(z[4], z[5]),
        ))
    }

    fn hb1_vector(&self, p: &ModePoint) -> Vector6<f64> {
        Vector6::new(p.omega / self.omega_ref, p.amplitude, p.b.re, p.b.im, p.s.re, p.s.im)
    }

    fn mode_vector(&self, p: &ModePoint) -> Vector6<f64> {
        Vector6::new(
            p.sigma / self.omega_ref,
            p.omega / self.omega_ref,
            p.b.re,
            p.b.im,
            p.s.re,
            p.s.im,
        )
    }

    fn mode_point(&self, amplitude: f64, z: &Vector6<f64>) -> ModePoint {
        ModePoint {
            amplitude,
            sigma: z[0] * self.omega_ref,
            omega: z[1] * self.omega_ref,
            b: C64::new(z[2], z[3]),
            s: C64::new(z[4], z[5]),
        }
    }

    /// Solve HB1 (σ = 0) by damped Newton from `guess` (its `sigma` is ignored).
    ///
    /// `Err` is the reason: not converged (with iterations and residual), or converged to a
    /// root with A ≤ 0 (not a limit cycle: the describing functions are odd in A, so such a
    /// root is the formula's mirror image, like Eq. 9 with A < 0).
    pub fn solve(&self, guess: &ModePoint, opts: &HarmonicBalanceOptions) -> Result<Hb1Solution, NoLimitCycleReason> {
        let c = newton(|x| self.hb1_residual(x), self.hb1_vector(guess), opts)?;
        let point = ModePoint {
            amplitude: c.x[1],
            sigma: 0.0,
            omega: c.x[0] * self.omega_ref,
            b: C64::new(c.x[2], c.x[3]),
            s: C64::new(c.x[4], c.x[5]),
        };
        if !exceeds(point.amplitude, 0.0) {
            return Err(NoLimitCycleReason::AmplitudeNotPositive {
                amplitude: point.amplitude,
            });
        }
        Ok(Hb1Solution {
            point,
            iterations: c.iterations,
            residual: c.residual,
        })
    }

    /// The equivalent-linear eigenvalue σ + iω and mode at roll amplitude A (≥ 0), by damped
    /// Newton from `guess`.
    pub fn damping_at(
        &self,
        amplitude: f64,
        guess: &ModePoint,
        opts: &HarmonicBalanceOptions,
    ) -> Result<ModePoint, NoLimitCycleReason> {
        let c = newton(|z| self.mode_residual(amplitude, z), self.mode_vector(guess), opts)?;
        Ok(self.mode_point(amplitude, &c.x))
    }

    /// The oscillatory modes of the 4×4 linearization that involve roll, as points at A = 0
    /// (eigenvalue with ω > 0 and the mode ratios normalized by φ), polished by Newton.
    pub fn linear_modes(&self, opts: &HarmonicBalanceOptions) -> Vec<ModePoint> {
        let d = &self.barred;
        let mut modes = Vec::new();
        // A linearization without eigenvalues (overflow, QR cap) has no modes to continue from;
        // `predict` reports that error from its own onset computation.
        for (re, im) in lateral_eigenvalues(d).unwrap_or_default() {
            if !exceeds(im, 1e-9 * self.omega_ref) {
                continue;
            }
            let l = C64::new(re, im);
            // The β and ψ̇ rows with φ = 1: two linear equations for b and s.
            let a11 = l - d.y_beta;
            let a12 = -l * d.y_r;
            let r1 = l * d.y_p + d.y_phi;
            let a21 = C64::new(-d.n.beta, 0.0);
            let a22 = l * l - l * d.n.r;
            let r2 = l * d.n.p0;
            let det = a11 * a22 - a12 * a21;
            if !exceeds(det.norm(), 0.0) {
                continue;
            }
            let b = (r1 * a22 - a12 * r2) / det;
            let s = (a11 * r2 - a21 * r1) / det;
            let guess = ModePoint {
                amplitude: 0.0,
                sigma: re,
                omega: im,
                b,
                s,
            };
            // A mode without roll (φ = 0) cannot be normalized by φ; Newton then fails.
            if let Ok(p) = self.damping_at(0.0, &guess, opts) {
                modes.push(p);
            }
        }
        modes
    }

    /// σ(A) along the mode that starts at `start` (A = 0), by natural-parameter continuation
    /// in A with a secant predictor and step halving, up to `opts.amplitude_max`.
    pub fn damping_branch(&self, start: &ModePoint, opts: &HarmonicBalanceOptions) -> DampingBranch {
        let steps = opts.continuation_steps.max(1);
        let nominal = opts.amplitude_max / steps as f64;
        let min_step = nominal / 1024.0;
        let mut points = vec![*start];
        let mut step = nominal;
        loop {
            let last = points[points.len() - 1];
            if last.amplitude >= opts.amplitude_max * (1.0 - 1e-12) {
                return DampingBranch {
                    points,
                    end: BranchEnd::Completed,
                };
            }
            let a_next = (last.amplitude + step).min(opts.amplitude_max);
            let guess = match points.len() {
                1 => last,
                n => {
                    let prev = points[n - 2];
                    let t = (a_next - last.amplitude) / (last.amplitude - prev.amplitude);
                    let z = self.mode_vector(&last) + (self.mode_vector(&last) - self.mode_vector(&prev)) * t;
                    self.mode_point(a_next, &z)
                }
            };
            match self.damping_at(a_next, &guess, opts) {
                Ok(p) if p.omega > 1e-6 * self.omega_ref => {
                    points.push(p);
                    step = (step * 2.0).min(nominal);
                }
                Ok(_) => {
                    return DampingBranch {
                        points,
                        end: BranchEnd::NotOscillatory {
                            amplitude: last.amplitude,
                        },
                    };
                }
                Err(_) if step > min_step => step *= 0.5,
                Err(_) => {
                    return DampingBranch {
                        points,
                        end: BranchEnd::Failed {
                            amplitude: last.amplitude,
                        },
                    };
                }
            }
        }
    }

    /// Refine a sign change of σ between two branch points by bisection in A (each σ(A) from
    /// Newton on the amplitude equation), then solve HB1 from the result.
    fn refine_crossing(
        &self,
        lo: &ModePoint,
        hi: &ModePoint,
        opts: &HarmonicBalanceOptions,
    ) -> Result<Hb1Solution, NoLimitCycleReason> {
        let (mut lo, mut hi) = (*lo, *hi);
        // σ is piecewise smooth in A; 30 halvings of a 0.45° bracket leave ~1e-11 rad, well
        // inside Newton's quadratic basin for HB1.
        for _ in 0..30 {
            let t = lo.sigma / (lo.sigma - hi.sigma);
            let a_mid = 0.5 * (lo.amplitude + hi.amplitude);
            let z = self.mode_vector(&lo) + (self.mode_vector(&hi) - self.mode_vector(&lo)) * t.clamp(0.0, 1.0);
            let mid = self.damping_at(a_mid, &self.mode_point(a_mid, &z), opts)?;
            if mid.sigma == 0.0 {
                lo = mid;
                hi = mid;
                break;
            }
            if mid.sigma.signum() == lo.sigma.signum() {
                lo = mid;
            } else {
                hi = mid;
            }
            if (hi.amplitude - lo.amplitude) <= 1e-10 * hi.amplitude {
                break;
            }
        }
        let t = if lo.sigma == hi.sigma {
            0.0
        } else {
            lo.sigma / (lo.sigma - hi.sigma)
        };
        let z = self.mode_vector(&lo) + (self.mode_vector(&hi) - self.mode_vector(&lo)) * t;
        let a = lo.amplitude + (hi.amplitude - lo.amplitude) * t;
        let mut guess = self.mode_point(a, &z);
        guess.sigma = 0.0;
        self.solve(&guess, opts)
    }

    /// $F'(A) = A\,d\sigma/dA$ at an HB1 cycle, 1/s, by implicit differentiation of the
    /// amplitude equation: $dz/dA = -J_z^{-1}\,\partial R/\partial A$.
    ///
    /// `None` if the Jacobian is singular (a fold of cycles, or two modes colliding).
    pub fn growth_rate(&self, cycle: &ModePoint) -> Option<f64> {
        let a = cycle.amplitude;
        let z = self.mode_vector(&ModePoint { sigma: 0.0, ..*cycle });
        let jz = jacobian(|z| self.mode_residual(a, z), &z)?;
        let h = 1e-6 * a.max(1e-3);
        let rp = self.mode_residual(a + h, &z)?;
        let rm = self.mode_residual(a - h, &z)?;
        let ra = (rp - rm) / (2.0 * h);
        let dz = jz.lu().solve(&(-ra))?;
        let rate = a * dz[0] * self.omega_ref;
        rate.is_finite().then_some(rate)
    }

    /// Label an HB1 solution and convert it to a [`LimitCycle`].
    pub fn to_limit_cycle(&self, sol: &Hb1Solution) -> LimitCycle {
        let p = &sol.point;
        let growth = self.growth_rate(p);
        LimitCycle {
            amplitude: p.amplitude,
            omega: p.omega,
            period: 2.0 * PI / p.omega,
            phi_mean: 0.0,
            g: p.b.norm(),
            h: p.s.norm(),
            beta_phase: p.b.arg(),
            psi_phase: p.s.arg(),
            stable: growth.is_some_and(|g| g < 0.0),
            growth_rate: growth.unwrap_or(f64::NAN),
            stability_note: if growth.is_some() {
                HB1_STABILITY_NOTE
            } else {
                HB1_FOLD_NOTE
            },
            iterations: sol.iterations,
            residual: sol.residual,
        }
    }

    /// Every HB1 limit cycle on (0, `amplitude_max`]: the roots of σ(A) on the continuation
    /// branches of each oscillatory mode, plus the roots Newton reaches from `seeds` (e.g. the
    /// paper's solutions, with b = G, s = H, ω = Ω). Sorted by amplitude; duplicates removed.
    pub fn limit_cycles(&self, seeds: &[ModePoint], opts: &HarmonicBalanceOptions) -> Outcome {
        let mut found: Vec<Hb1Solution> = Vec::new();
        let mut notes: Vec<String> = Vec::new();
        let mut rejected = 0;
        let modes = self.linear_modes(opts);
        if modes.is_empty() {
            notes.push("the 4x4 linearization has no oscillatory mode involving roll".into());
        }
        for mode in &modes {
            let branch = self.damping_branch(mode, opts);
            let mut crossings = 0;
            for w in branch.points.windows(2) {
                let (lo, hi) = (&w[0], &w[1]);
                if lo.sigma != 0.0 && (hi.sigma == 0.0 || lo.sigma.signum() != hi.sigma.signum()) {
                    crossings += 1;
                    match self.refine_crossing(lo, hi, opts) {
                        Ok(sol) => found.push(sol),
                        Err(reason) => {
                            rejected += 1;
                            notes.push(format!(
                                "sign change of sigma near A = {:.6} rad: {reason}",
                                hi.amplitude
                            ));
                        }
                    }
                }
            }
            if crossings == 0 {
                notes.push(describe_branch(mode, &branch));
            }
        }
        for seed in seeds {
            // A seed outside the searched amplitudes could only give a cycle the filter below
            // drops; Newton from 1e14 rad only overflows.
            if !(seed.amplitude.is_finite() && seed.amplitude > 0.0 && seed.amplitude <= opts.amplitude_max) {
                rejected += 1;
                notes.push(format!(
                    "the seed A = {:.4e} rad lies outside (0, {:.4}] rad",
                    seed.amplitude, opts.amplitude_max
                ));
                continue;
            }
            match self.solve(seed, opts) {
                Ok(sol) => found.push(sol),
                Err(reason) => {
                    rejected += 1;
                    notes.push(format!("Newton from the seed A = {:.6} rad: {reason}", seed.amplitude));
                }
            }
        }
        let mut cycles: Vec<LimitCycle> = Vec::new();
        for sol in &found {
            let p = &sol.point;
            if p.amplitude > opts.amplitude_max {
                continue;
            }
            let duplicate = cycles.iter().any(|c| {
                (c.amplitude - p.amplitude).abs() <= 1e-7 * p.amplitude && (c.omega - p.omega).abs() <= 1e-7 * p.omega
            });
            if !duplicate {
                cycles.push(self.to_limit_cycle(sol));
            }
        }
        let detail = if notes.is_empty() {
            "no sign change of sigma(A)".to_string()
        } else {
            notes.join("; ")
        };
        Outcome::from_cycles(
            cycles,
            NoLimitCycleReason::NoAdmissibleRoot {
                roots_found: rejected,
                detail,
            },
        )
    }
}

/// One line saying why a branch has no root.
fn describe_branch(mode: &ModePoint, branch: &DampingBranch) -> String {
    let last = branch.points.last().copied().unwrap_or(*mode);
    let sign = if mode.sigma < 0.0 {
        "sigma(A) < 0: every roll oscillation decays"
    } else {
        "sigma(A) > 0: the oscillation grows with no limit cycle"
    };
    let end = match branch.end {
        BranchEnd::Completed => String::new(),
        BranchEnd::Failed { amplitude } => format!(" (continuation failed beyond A = {amplitude:.4} rad)"),
        BranchEnd::NotOscillatory { amplitude } => format!(" (mode stops oscillating at A = {amplitude:.4} rad)"),
    };
    format!(
        "mode lambda(0) = {:.4} ± {:.4}i 1/s: {sign} on (0, {:.4}] rad{end}",
        mode.sigma, mode.omega, last.amplitude
    )
}

/// Central-difference Jacobian of a residual (unknowns are O(1) by construction).
fn jacobian(f: impl Fn(&Vector6<f64>) -> Option<Vector6<f64>>, x: &Vector6<f64>) -> Option<Matrix6<f64>> {
    let mut j = Matrix6::zeros();
    for k in 0..6 {
        // h ≈ ε^{1/3}: truncation O(h²) and rounding O(ε/h) balance at ~1e-10 relative.
        let h = 5e-6 * (1.0 + x[k].abs());
        let mut xp = *x;
        let mut xm = *x;
        xp[k] += h;
        xm[k] -= h;
        let col = (f(&xp)? - f(&xm)?) / (2.0 * h);
        j.set_column(k, &col);
    }
    Some(j)
}

/// Damped Newton with backtracking on the residual max-norm. `f` returns `None` outside its
/// domain (ω ≤ 0), which the line search treats as a failed trial.
fn newton(
    f: impl Fn(&Vector6<f64>) -> Option<Vector6<f64>>,
    x0: Vector6<f64>,
    opts: &HarmonicBalanceOptions,
) -> Result<Converged, NoLimitCycleReason> {
    let mut x = x0;
    let not_converged = |iterations, residual| NoLimitCycleReason::NotConverged { iterations, residual };
    let mut fx = f(&x).ok_or(not_converged(0, f64::INFINITY))?;
    let mut norm = fx.amax();
    for k in 0..=opts.max_iterations {
        if !norm.is_finite() {
            return Err(not_converged(k, f64::INFINITY));
        }
        if norm <= opts.tolerance {
            return Ok(Converged {
                x,
                iterations: k,
                residual: norm,
            });
        }
        if k == opts.max_iterations {
            break;
        }
        let j = jacobian(&f, &x).ok_or(not_converged(k, norm))?;
        let dx = j.lu().solve(&(-fx)).ok_or(not_converged(k, norm))?;
        let mut t = 1.0;
        let mut accepted = false;
        for _ in 0..40 {
            let trial = x + dx * t;
            if let Some(ft) = f(&trial) {
                let nt = ft.amax();
                // Armijo-type sufficient decrease of the max-norm (or already converged).
                if nt <= (1.0 - 1e-4 * t) * norm || nt <= opts.tolerance {
                    x = trial;
                    fx = ft;
                    norm = nt;
                    accepted = true;
                    break;
                }
            }
            t *= 0.5;
        }
        if !accepted {
            return Err(not_converged(k + 1, norm));
        }
    }
    Err(not_converged(opts.max_iterations, norm))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// First harmonic of g(θ) per unit A, (1/π)∫g e^{−iθ} dθ, by the asymptotic crate's
    /// piecewise Gauss–Legendre (kinks of g at `breaks`).
    fn first_harmonic(g: impl Fn(f64) -> f64, breaks: &[f64]) -> C64 {
        let (a1, b1) = wingrock_asymptotic::quadrature::first_harmonic(g, breaks);
        C64::new(a1, -b1)
    }

    #[test]
    fn describing_functions_match_quadrature() {
        let (a, w) = (0.4, 3.0);
        for b in [C64::new(0.5, 0.0), C64::new(0.3, -0.2), C64::new(-0.1, 0.7)] {
            let (n1, n2) = describing_functions(a, w, b);
            let gamma = b.arg();
            // |β|φ̇ / A with β = A|b|cos(θ+γ), φ̇ = −Aω sin θ.
            let br: Vec<f64> = [0.5 * PI - gamma, 1.5 * PI - gamma]
                .iter()
                .map(|t| t.rem_euclid(2.0 * PI))
                .collect();
            let q1 = first_harmonic(|t| a * b.norm() * (t + gamma).cos().abs() * (-w * t.sin()), &br);
            let br2 = [PI];
            let q2 = first_harmonic(|t| (-a * w * t.sin()).abs() * (-w * t.sin()), &br2);
            // Piecewise Gauss–Legendre on smooth pieces: agreement to rounding.
            assert!((n1 - q1).norm() < 1e-13, "n1 {n1} vs {q1}");
            assert!((n2 - q2).norm() < 1e-13, "n2 {n2} vs {q2}");
        }
    }

    #[test]
    fn gravity_gain_is_the_bessel_describing_function() {
        // First harmonic of sin(A cos θ) per unit A, by quadrature.
        for a in [1e-3, 0.3, 1.0, 1.5] {
            let q = first_harmonic(|t| (a * t.cos()).sin() / a, &[]);
            assert!((gravity_gain(Kinematics::Exact, a) - q.re).abs() < 1e-14);
        }
        assert_eq!(gravity_gain(Kinematics::Paper, 1.0), 1.0);
    }
}
