//! A first-order lag on the vortex-induced rolling moment (the Goman–Khrabrov form), identified
//! from the same forced-roll cycles as Eqs. 2–3: the third reduced-order candidate.
//!
//! The rolling moment splits into an attached part, quasi-steady, and a vortex part $x$ that
//! relaxes towards its static value with one time constant $\tau$ (M. G. Goman and
//! A. N. Khrabrov, "State-space representation of aerodynamic characteristics of an aircraft at
//! high angles of attack", J. Aircraft 31(5), 1994, where the internal state is the vortex
//! breakdown position; here it is the vortex rolling moment itself). With time
//! $t' = tV/c_r$, $\beta = \phi\sin\alpha$ and $\bar p = \phi' b'/2$, $b' = b/c_r$:
//!
//! $$C_l = C_{l_\beta,a}\beta + C_{l_p,a}\bar p + x,\qquad
//! \tau x' = x_s(\beta) - x,\qquad x_s = K_1\beta + K_3\beta^3 .$$
//!
//! **Identification.** For $\phi = A\cos\Omega' t'$ the lag's steady response to the first
//! harmonic $N(A)A\sin\alpha\cos\theta$ of $x_s$, $N(A) = K_1 + \tfrac34 K_3 (A\sin\alpha)^2$, is
//! $N A\sin\alpha(\cos\theta + w\sin\theta)/(1+w^2)$ with $w = \Omega'\tau$. In the coefficients of
//! [`CycleResponse`] (in phase per rad of sideslip, quadrature per unit $\bar p$, with
//! $k = \Omega' b'/2$) the vortex parts of a cycle, separated minus attached, are
//!
//! $$\Delta K = \frac{N}{1+w^2},\qquad
//! \Delta D = -\frac{N\sin\alpha\, w}{k(1+w^2)} = -\frac{2\sin\alpha}{b'}\,\tau\,\Delta K .$$
//!
//! The second relation holds at every amplitude and frequency, so $\tau$ is the least-squares
//! slope of $\Delta D$ on $\Delta K$ through the origin over the design; then
//! $N_i = \Delta K_i(1+w_i^2)$ gives $K_1, K_3$ by least squares in $(A_i\sin\alpha)^2$. The attached
//! parts $C_{l_\beta,a}$, $C_{l_p,a}$ come from the same cycles run with leading-edge separation
//! off. A lag that is not positive (the vortex moment ahead of the motion) is refused: the
//! cycles do not have this form. [`LagSplit::TotalMoment`] lets the whole moment lag instead
//! ($C_{l_\beta,a} = 0$, $\Delta K$ the separated in-phase coefficient), keeping only the attached
//! damping; on the separated lattice it is the one of the two that fits (docs/unsteady.md).
//!
//! **The cycle** on a rig $\phi'' = C_1 C_l$, by the same first harmonic: with
//! $g = C_1\sin\alpha$ the frequency solves $\Omega'^2 = -g\,(C_{l_\beta,a} + N/(1+\Omega'^2\tau^2))$,
//! a quadratic in $s = \Omega'^2$,
//!
//! $$\tau^2 s^2 + (1 + g C_{l_\beta,a}\tau^2)\, s + g\,(C_{l_\beta,a} + N) = 0,$$
//!
//! and the amplitude is a zero of the equivalent damping
//! $D(A) = C_{l_p,a} - \frac{2\sin\alpha\,\tau}{b'}\frac{N(A)}{1 + s(A)\tau^2}$.

use crate::error::UnsteadyError;
use crate::identify::CycleResponse;
use serde::{Deserialize, Serialize};

/// Which part of the rolling moment lags.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LagSplit {
    /// The vortex increment over the attached lattice (the module docs' form: the attached
    /// part, in phase and in quadrature, is the attached cycles').
    VortexIncrement,
    /// The whole static rolling moment: $C_{l_\beta,a} = 0$, so $\Delta K$ is the separated
    /// in-phase coefficient itself, and only the attached damping $C_{l_p,a}$ is taken from the
    /// attached cycles. This is the form in which the total separated-flow moment relaxes towards
    /// its static value, the common use of the state-space model when no attached baseline is
    /// split off.
    TotalMoment,
}

/// The lag model of the [module docs](self) fitted at one α.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LagFit {
    /// Which part lags.
    pub split: LagSplit,
    /// $C_{l_\beta,a}$ per rad: the attached cycles' mean in-phase coefficient.
    pub cl_beta_attached: f64,
    /// $C_{l_p,a}$ per unit $\bar p$: the attached cycles' mean quadrature coefficient.
    pub cl_p_attached: f64,
    /// $\tau$, in $c_r/V$.
    pub tau: f64,
    /// $K_1$ per rad: the static vortex rolling moment's slope in sideslip.
    pub k1: f64,
    /// $K_3$ per rad³.
    pub k3: f64,
    /// RMS misfit of the model's in-phase coefficient over the separated cycles, per rad.
    pub stiffness_residual: f64,
    /// RMS misfit of the model's quadrature coefficient, per unit $\bar p$ (the measure to
    /// compare with [`crate::IdentifiedDerivatives::damping_residual`]).
    pub damping_residual: f64,
    /// RMS spread of the attached cycles' quadrature coefficient about its mean (how far the
    /// attached part is from quasi-steady).
    pub attached_spread: f64,
}

/// The first-harmonic cycle of the lag model on a rig.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LagCycle {
    /// Amplitude, rad (None: the damping has no zero below $\pi$).
    pub amplitude: Option<f64>,
    /// $\Omega'$ at that amplitude, per $c_r/V$ (at the smallest amplitude when there is none).
    pub omega: f64,
    /// Whether the cycle is stable (the damping falls through zero as $A$ grows).
    pub stable: bool,
}

/// Fit the lag model at angle of attack `alpha` (rad) of a wing of span `b_over_cr` root chords
/// to the `separated` cycles and the `attached` ones at the same $(A, k)$, in the same order,
/// with the lagging part `split`.
pub fn fit_lag(
    alpha: f64,
    b_over_cr: f64,
    separated: &[CycleResponse],
    attached: &[CycleResponse],
    split: LagSplit,
) -> Result<LagFit, UnsteadyError> {
    let refuse = |field: &'static str, value: f64, expected: &'static str| {
        Err(UnsteadyError::InvalidInput { field, value, expected })
    };
    if separated.len() != attached.len() || separated.len() < 2 {
        return refuse(
            "lag design",
            separated.len() as f64,
            "two or more separated cycles, each with an attached cycle at the same amplitude and frequency",
        );
    }
    let sa = alpha.sin();
    let n = separated.len() as f64;
    let dk: Vec<f64> = separated
        .iter()
        .zip(attached)
        .map(|(s, a)| match split {
            LagSplit::VortexIncrement => s.cl_beta_equivalent - a.cl_beta_equivalent,
            LagSplit::TotalMoment => s.cl_beta_equivalent,
        })
        .collect();
    let dd: Vec<f64> = separated
        .iter()
        .zip(attached)
        .map(|(s, a)| s.cl_p_equivalent - a.cl_p_equivalent)
        .collect();
    let skk: f64 = dk.iter().map(|k| k * k).sum();
    let skd: f64 = dk.iter().zip(&dd).map(|(k, d)| k * d).sum();
    let tau = -b_over_cr / (2.0 * sa) * skd / skk;
    if !(tau.is_finite() && tau > 0.0) {
        return refuse(
            "lag time constant",
            tau,
            "a positive lag of the vortex rolling moment behind the motion (the cycles do not fit the Goman-Khrabrov form)",
        );
    }
    // N_i = ΔK_i (1 + w_i²) against u_i = ¾ (A_i sin α)²: N = K1 + K3 u
    let pts: Vec<(f64, f64)> = separated
        .iter()
        .zip(&dk)
        .map(|(s, k)| {
            let w = 2.0 * s.reduced_frequency / b_over_cr * tau;
            (0.75 * (s.amplitude * sa).powi(2), k * (1.0 + w * w))
        })
        .collect();
    let (mu, mn) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let suu: f64 = pts.iter().map(|p| (p.0 - mu).powi(2)).sum();
    if suu <= 1e-12 * mu * mu * n {
        return refuse(
            "lag design",
            suu,
            "cycles at two or more amplitudes (the static nonlinearity K3 needs them)",
        );
    }
    let k3 = pts.iter().map(|p| (p.0 - mu) * (p.1 - mn)).sum::<f64>() / suu;
    let k1 = mn - k3 * mu;
    let cl_beta_attached = match split {
        LagSplit::VortexIncrement => attached.iter().map(|a| a.cl_beta_equivalent).sum::<f64>() / n,
        LagSplit::TotalMoment => 0.0,
    };
    let cl_p_attached = attached.iter().map(|a| a.cl_p_equivalent).sum::<f64>() / n;
    let attached_spread = (attached
        .iter()
        .map(|a| (a.cl_p_equivalent - cl_p_attached).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    let fit = LagFit {
        split,
        cl_beta_attached,
        cl_p_attached,
        tau,
        k1,
        k3,
        stiffness_residual: 0.0,
        damping_residual: 0.0,
        attached_spread,
    };
    let (mut sk, mut sd) = (0.0, 0.0);
    for s in separated {
        let (k, d) = fit.response(alpha, b_over_cr, s.amplitude, s.reduced_frequency);
        sk += (k - s.cl_beta_equivalent).powi(2);
        sd += (d - s.cl_p_equivalent).powi(2);
    }
    Ok(LagFit {
        stiffness_residual: (sk / n).sqrt(),
        damping_residual: (sd / n).sqrt(),
        ..fit
    })
}

impl LagFit {
    /// $N(A) = K_1 + \tfrac34 K_3 (A\sin\alpha)^2$, per rad.
    pub fn describing_stiffness(&self, alpha: f64, amplitude: f64) -> f64 {
        self.k1 + 0.75 * self.k3 * (amplitude * alpha.sin()).powi(2)
    }

    /// The model's first-harmonic coefficients at amplitude `amplitude` (rad) and reduced
    /// frequency `k`: in phase per rad of sideslip and quadrature per unit $\bar p$, as in
    /// [`CycleResponse`] (module docs).
    pub fn response(&self, alpha: f64, b_over_cr: f64, amplitude: f64, k: f64) -> (f64, f64) {
        let w = 2.0 * k / b_over_cr * self.tau;
        let nv = self.describing_stiffness(alpha, amplitude) / (1.0 + w * w);
        (
            self.cl_beta_attached + nv,
            self.cl_p_attached - 2.0 * alpha.sin() * self.tau / b_over_cr * nv,
        )
    }

    /// $\Omega'^2$ at amplitude `amplitude` on a rig of inertia parameter `c1`: the positive root
    /// of the module docs' quadratic (the one that tends to $-g(C_{l_\beta,a} + N)$ as
    /// $\tau \to 0$), or None when the stiffness does not restore.
    pub fn omega_squared(&self, c1: f64, alpha: f64, amplitude: f64) -> Option<f64> {
        let g = c1 * alpha.sin();
        let a = self.tau * self.tau;
        let b = 1.0 + g * self.cl_beta_attached * a;
        let c = g * (self.cl_beta_attached + self.describing_stiffness(alpha, amplitude));
        let disc = b * b - 4.0 * a * c;
        if !(disc >= 0.0 && b > 0.0) {
            return None;
        }
        // −2c / (b + √disc): the + root of the quadratic, without cancellation as τ → 0
        let s = -2.0 * c / (b + disc.sqrt());
        (s.is_finite() && s > 0.0).then_some(s)
    }

    /// The equivalent damping $D(A)$ per unit $\bar p$ on the rig (positive: the roll grows),
    /// or None where the stiffness does not restore.
    pub fn damping(&self, c1: f64, alpha: f64, b_over_cr: f64, amplitude: f64) -> Option<f64> {
        let s = self.omega_squared(c1, alpha, amplitude)?;
        let nv = self.describing_stiffness(alpha, amplitude) / (1.0 + s * self.tau * self.tau);
        Some(self.cl_p_attached - 2.0 * alpha.sin() * self.tau / b_over_cr * nv)
    }

    /// The first zero of $D(A)$ for $0 < A < \pi$ on the rig $\phi'' = C_1 C_l$ (time in
    /// $c_r/V$), found on a 0.1° grid and refined by bisection to round-off; None when the
    /// stiffness does not restore at small amplitude.
    pub fn cycle(&self, c1: f64, alpha: f64, b_over_cr: f64) -> Option<LagCycle> {
        const STEPS: usize = 1800;
        let da = std::f64::consts::PI / STEPS as f64;
        let d = |a: f64| self.damping(c1, alpha, b_over_cr, a);
        let a_lo = 1e-6;
        let omega0 = self.omega_squared(c1, alpha, a_lo)?.sqrt();
        let mut prev = (a_lo, d(a_lo)?);
        for i in 1..=STEPS {
            let a = i as f64 * da;
            let Some(v) = d(a) else {
                // the stiffness stops restoring before the damping vanishes: no cycle
                break;
            };
            if (v > 0.0) != (prev.1 > 0.0) {
                let (mut lo, mut hi) = (prev.0, a);
                let grows_below = prev.1 > 0.0;
                for _ in 0..100 {
                    let mid = 0.5 * (lo + hi);
                    match d(mid) {
                        Some(m) if (m > 0.0) == grows_below => lo = mid,
                        Some(_) => hi = mid,
                        None => break,
                    }
                }
                let amp = 0.5 * (lo + hi);
                return Some(LagCycle {
                    amplitude: Some(amp),
                    omega: self.omega_squared(c1, alpha, amp)?.sqrt(),
                    stable: grows_below,
                });
            }
            prev = (a, v);
        }
        Some(LagCycle {
            amplitude: None,
            omega: omega0,
            stable: false,
        })
    }
}

impl crate::run::UnsteadyLattice {
    /// The attached twins of `separated` cycles of this lattice (for example
    /// [`crate::IdentifiedDerivatives::design`]): the same cycles run with leading-edge
    /// separation off (in parallel, rayon), `cycles` cycles each as in [`Self::identify`]. With
    /// [`fit_lag`] they give the lag model.
    pub fn attached_twins(
        &self,
        separated: &[CycleResponse],
        cycles: usize,
    ) -> Result<Vec<CycleResponse>, UnsteadyError> {
        use rayon::prelude::*;
        if !self.options().leading_edge_separation {
            return Err(UnsteadyError::InvalidInput {
                field: "leading_edge_separation",
                value: 0.0,
                expected: "leading-edge separation on (without it there is no vortex moment to lag)",
            });
        }
        let attached_lattice = self.with_options(crate::UnsteadyOptions {
            leading_edge_separation: false,
            ..*self.options()
        })?;
        separated
            .par_iter()
            .map(|r| attached_lattice.cycle_response(r.amplitude, r.reduced_frequency, cycles))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn truth() -> LagFit {
        LagFit {
            split: LagSplit::VortexIncrement,
            cl_beta_attached: -0.05,
            cl_p_attached: -0.08,
            tau: 0.6,
            k1: -0.19,
            k3: 0.4,
            stiffness_residual: 0.0,
            damping_residual: 0.0,
            attached_spread: 0.0,
        }
    }

    /// Cycles generated from a known model by the forward formulas (the attached part exactly
    /// quasi-steady) are fitted back to round-off: the identification inverts the model.
    #[test]
    fn synthetic_cycles_are_fitted_back() {
        let (alpha, b) = (20f64.to_radians(), 0.3527);
        let t = truth();
        let design = [(5.0, 0.025), (15.0, 0.025), (25.0, 0.025), (15.0, 0.05)];
        let cyc = |a: f64, k: f64, sep: bool| {
            let (kk, dd) = if sep {
                t.response(alpha, b, a, k)
            } else {
                (t.cl_beta_attached, t.cl_p_attached)
            };
            CycleResponse {
                amplitude: a,
                reduced_frequency: k,
                cl_beta_equivalent: kk,
                cl_p_equivalent: dd,
            }
        };
        let sep: Vec<_> = design.iter().map(|&(a, k)| cyc(f64::to_radians(a), k, true)).collect();
        let att: Vec<_> = design.iter().map(|&(a, k)| cyc(f64::to_radians(a), k, false)).collect();
        let f = fit_lag(alpha, b, &sep, &att, LagSplit::VortexIncrement).unwrap();
        // the fit is a chain of closed-form least squares on exact data: only round-off, a few
        // ulps amplified by the condition of the (A sin α)² regression (~1e2)
        for (got, want) in [(f.tau, t.tau), (f.k1, t.k1), (f.k3, t.k3)] {
            assert!((got - want).abs() <= 1e-12 * want.abs().max(1.0), "{got} {want}");
        }
        assert!(f.damping_residual < 1e-14 && f.stiffness_residual < 1e-14);
    }

    /// A vortex moment ahead of the motion (negative lag) is refused with the field named.
    #[test]
    fn a_lead_is_refused() {
        let alpha = 20f64.to_radians();
        let mk = |a: f64, k: f64, kk: f64, dd: f64| CycleResponse {
            amplitude: a,
            reduced_frequency: k,
            cl_beta_equivalent: kk,
            cl_p_equivalent: dd,
        };
        // restoring vortex stiffness with stabilising vortex damping: the sign of a lead
        let sep = [mk(0.1, 0.025, -0.25, -0.2), mk(0.3, 0.025, -0.24, -0.19)];
        let att = [mk(0.1, 0.025, -0.05, -0.08), mk(0.3, 0.025, -0.05, -0.08)];
        let e = fit_lag(alpha, 0.35, &sep, &att, LagSplit::VortexIncrement)
            .unwrap_err()
            .to_string();
        assert!(e.contains("lag time constant"), "{e}");
    }

    /// The pattern of the separated lattice (docs/unsteady.md): the separated in-phase
    /// coefficient is less restoring than the attached one (ΔK > 0) while the damping is
    /// anti-damped (ΔD > 0). A lag of the vortex increment cannot give both (it is refused); a
    /// lag of the whole moment can, with τ = b'(D_sep − D_att)/(−2 sin α K_sep) by hand when
    /// every cycle has the same coefficients.
    #[test]
    fn the_lattice_pattern_fits_only_the_total_moment_lag() {
        let (alpha, b) = (20f64.to_radians(), 0.3527);
        let mk = |a: f64, kk: f64, dd: f64| CycleResponse {
            amplitude: a,
            reduced_frequency: 0.025,
            cl_beta_equivalent: kk,
            cl_p_equivalent: dd,
        };
        let sep = [mk(0.1, -0.24, 0.139), mk(0.3, -0.24, 0.139)];
        let att = [mk(0.1, -0.34, -0.0765), mk(0.3, -0.34, -0.0765)];
        let e = fit_lag(alpha, b, &sep, &att, LagSplit::VortexIncrement)
            .unwrap_err()
            .to_string();
        assert!(e.contains("lag time constant"), "{e}");
        let f = fit_lag(alpha, b, &sep, &att, LagSplit::TotalMoment).unwrap();
        let tau = b * (0.139 + 0.0765) / (2.0 * alpha.sin() * 0.24);
        assert!((f.tau / tau - 1.0).abs() < 1e-12, "{} {tau}", f.tau);
        assert_eq!((f.cl_beta_attached, f.cl_p_attached), (0.0, -0.0765));
    }

    /// Cycles generated from a whole-moment lag are fitted back by the same split.
    #[test]
    fn synthetic_total_moment_cycles_are_fitted_back() {
        let (alpha, b) = (30f64.to_radians(), 0.3527);
        let t = LagFit {
            split: LagSplit::TotalMoment,
            cl_beta_attached: 0.0,
            ..truth()
        };
        let design = [(5.0, 0.025), (15.0, 0.025), (25.0, 0.025), (15.0, 0.05)];
        let mut sep = Vec::new();
        let mut att = Vec::new();
        for (a, k) in design {
            let a = f64::to_radians(a);
            let (kk, dd) = t.response(alpha, b, a, k);
            sep.push(CycleResponse {
                amplitude: a,
                reduced_frequency: k,
                cl_beta_equivalent: kk,
                cl_p_equivalent: dd,
            });
            // the attached twin's stiffness is ignored by this split
            att.push(CycleResponse {
                amplitude: a,
                reduced_frequency: k,
                cl_beta_equivalent: -0.3,
                cl_p_equivalent: t.cl_p_attached,
            });
        }
        let f = fit_lag(alpha, b, &sep, &att, LagSplit::TotalMoment).unwrap();
        for (got, want) in [(f.tau, t.tau), (f.k1, t.k1), (f.k3, t.k3)] {
            assert!((got - want).abs() <= 1e-12 * want.abs().max(1.0), "{got} {want}");
        }
    }

    /// The first-harmonic cycle against a direct time integration of the three-state model
    /// (classical RK4 at 1/400 of the period, maxima located by interpolating the rate's zero).
    /// The case is weakly damped, ε = C1 |D(0)| b'/2 / Ω' ≈ 2e-3, and weakly nonlinear in
    /// stiffness: the cubic changes it by λ ≈ 2 % at the cycle, and the third harmonic adds
    /// about λ/24 ≈ 0.1 % of A to the peak (Duffing's a3 = cA³/32ω0², with λ = ¾cA²/ω0²).
    /// First-order averaging errs by O(ε), so the peak amplitude must agree within 0.5 % (about
    /// twice the sum of the two) and the period within 0.2 % (the first-harmonic frequency error
    /// is O(λ²) and O(ε²)). The vortex stiffness at the cycle, N = −0.047, is half its
    /// small-amplitude value K1, so the amplitude is sensitive to the damping balance: a 5 %
    /// error in the lag's damping term moves it by about 2 %.
    #[test]
    fn first_harmonic_cycle_matches_time_integration() {
        let (alpha, b, c1) = (30f64.to_radians(), 0.35, 0.27);
        let m = LagFit {
            cl_beta_attached: -3.0,
            cl_p_attached: -0.008,
            tau: 0.06,
            k1: -0.1,
            k3: 0.8,
            ..truth()
        };
        let c = m.cycle(c1, alpha, b).unwrap();
        let a_hb = c.amplitude.unwrap();
        assert!(c.stable);
        let sa = alpha.sin();
        let f = |y: [f64; 3]| {
            let beta = y[0] * sa;
            let cl = m.cl_beta_attached * beta + m.cl_p_attached * y[1] * b / 2.0 + y[2];
            [y[1], c1 * cl, (m.k1 * beta + m.k3 * beta.powi(3) - y[2]) / m.tau]
        };
        let period = std::f64::consts::TAU / c.omega;
        let h = period / 400.0;
        let mut y = [0.1, 0.0, m.k1 * 0.1 * sa];
        let (mut t, mut last_peak, mut peaks) = (0.0, None::<f64>, Vec::<(f64, f64)>::new());
        while t < 3000.0 * period {
            let k1 = f(y);
            let add = |a: [f64; 3], k: [f64; 3], s: f64| [a[0] + s * k[0], a[1] + s * k[1], a[2] + s * k[2]];
            let k2 = f(add(y, k1, h / 2.0));
            let k3 = f(add(y, k2, h / 2.0));
            let k4 = f(add(y, k3, h));
            let prev = y;
            for i in 0..3 {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            t += h;
            // a maximum of φ: the rate changes sign from + to −, at the interpolated zero
            if prev[1] > 0.0 && y[1] <= 0.0 {
                let tz = t - h + h * prev[1] / (prev[1] - y[1]);
                if let Some(tp) = last_peak {
                    peaks.push((tz - tp, y[0].max(prev[0])));
                }
                last_peak = Some(tz);
            }
        }
        let (p_sim, a_sim) = *peaks.last().unwrap();
        let settled = peaks[peaks.len() - 10].1;
        assert!((a_sim - settled).abs() < 1e-4 * a_sim, "not settled: {settled} {a_sim}");
        assert!((a_sim / a_hb - 1.0).abs() < 0.005, "A: sim {a_sim} HB {a_hb}");
        assert!((p_sim / period - 1.0).abs() < 0.002, "P: sim {p_sim} HB {period}");
    }
}
