//! Derivatives of the paper's rolling-moment model identified from forced-roll cycles of the
//! lattice: the describing-function link between the unsteady lattice and Hsu & Lan's theory.
//!
//! At the average dynamic conditions of an outer iterate $(A, \Omega)$ the wing rolls as
//! $\phi = A\cos\Omega t$, so $\beta = \phi\sin\alpha$ and $\bar p = -A\bar\Omega\sin\Omega t$ with
//! $\bar\Omega = \Omega b/2V$. For the model of Eqs. 2–3 (docs/theory.md §1),
//! $C_l = C_{l_\beta}\beta + (C_{l_{p0}} + C_{l_{p\beta}}|\beta| + C_{l_{pp}}|\bar p|)\,\bar p$, the
//! first harmonic of one cycle is
//!
//! $$C_l \approx a_1\cos\Omega t + b_1\sin\Omega t,\qquad
//! \frac{a_1}{A\sin\alpha} = C_{l_\beta},\qquad
//! \frac{b_1}{-A\bar\Omega} = C_{l_{p0}} + \frac{4}{3\pi}C_{l_{p\beta}}A\sin\alpha + \frac{8}{3\pi}C_{l_{pp}}A\bar\Omega,$$
//!
//! using $\frac1\pi\int_0^{2\pi}|\cos\theta|\sin^2\theta\,d\theta = \frac{4}{3\pi}$ and
//! $\frac1\pi\int_0^{2\pi}|\sin\theta|\sin^2\theta\,d\theta = \frac{8}{3\pi}$. The in-phase part gives
//! the stiffness (Eq. 7's $\Omega^2 = -L_\beta\sin\alpha$), the quadrature part the equivalent damping,
//! which is linear in $A$ and in $A\bar\Omega$: a design of at least three cycles with independent
//! $A$ and $A\bar\Omega$ identifies $C_{l_{p0}}$, $C_{l_{p\beta}}$, $C_{l_{pp}}$ by least squares, and
//! the residual says how well Eq. 3's form holds for the lattice.

use crate::error::UnsteadyError;
use crate::motion::{ForcedRoll, Motion};
use crate::run::UnsteadyLattice;
use serde::{Deserialize, Serialize};

/// The first harmonic of the rolling moment over the last cycle of a forced roll.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CycleResponse {
    /// Roll amplitude $A$, rad.
    pub amplitude: f64,
    /// Reduced frequency $k = \bar\Omega = \Omega b/2V$.
    pub reduced_frequency: f64,
    /// In-phase coefficient per rad of sideslip amplitude, $a_1/(A\sin\alpha)$: the equivalent $C_{l_\beta}$.
    pub cl_beta_equivalent: f64,
    /// Quadrature coefficient per unit $\bar p$ amplitude, $b_1/(-A\bar\Omega)$: the equivalent damping.
    pub cl_p_equivalent: f64,
}

/// The derivatives of Eqs. 2–3 fitted to a design of cycles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IdentifiedDerivatives {
    /// $C_{l_\beta}$ per rad: the mean of the cycles' in-phase coefficients.
    pub cl_beta: f64,
    /// $C_{l_{p0}}$ per unit $\bar p$.
    pub cl_p0: f64,
    /// $C_{l_{p\beta}}$ per rad per unit $\bar p$.
    pub cl_pbeta: f64,
    /// $C_{l_{pp}}$ per unit $\bar p^2$.
    pub cl_pp: f64,
    /// RMS misfit of the damping fit, per unit $\bar p$.
    pub damping_residual: f64,
    /// RMS spread of the in-phase coefficient about `cl_beta` (the part Eq. 2's linear stiffness
    /// cannot carry).
    pub stiffness_residual: f64,
    /// The cycles the fit used.
    pub design: Vec<CycleResponse>,
    /// The rolling-moment polynomial of Nayfeh, Elzebda & Mook fitted to the same cycles'
    /// samples (a reduced-order candidate beside Eqs. 2–3; [`fit_polynomial`]).
    pub polynomial: PolynomialFit,
}

/// The literature's rolling-moment polynomial (docs/theory.md §2.1)
/// $C_l = a_1\phi + a_2\phi' + a_3\phi^3 + a_4\phi^2\phi' + a_5\phi\phi'^2$, with
/// $\phi' = d\phi/d(tV/c_r) = pc_r/V$, fitted by least squares to sampled forced-roll cycles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PolynomialFit {
    /// $a_1 \ldots a_5$ (per rad, per unit $\phi'$, and their products).
    pub a: [f64; 5],
    /// RMS misfit over the samples, in $C_l$.
    pub residual: f64,
    /// RMS of the fitted samples' $C_l$ (the scale of the residual).
    pub cl_rms: f64,
}

/// Least-squares fit of the polynomial of [`PolynomialFit`] to samples `[φ, φ', C_l]` (rad, per
/// $c_r/V$). The columns are scaled to unit RMS before the normal equations are solved by
/// Gaussian elimination with partial pivoting; a design that cannot separate the five terms (for
/// example cycles at one amplitude and one frequency) is refused.
pub fn fit_polynomial(samples: &[[f64; 3]]) -> Result<PolynomialFit, UnsteadyError> {
    let row = |s: &[f64; 3]| {
        let (f, r) = (s[0], s[1]);
        [f, r, f * f * f, f * f * r, f * r * r]
    };
    let n = samples.len();
    let singular = |value: f64| UnsteadyError::InvalidInput {
        field: "polynomial identification design",
        value,
        expected: "forced-roll cycles at three amplitudes or more and two frequencies (the five terms are not separable)",
    };
    if n < 5 {
        return Err(singular(n as f64));
    }
    let mut scale = [0.0f64; 5];
    for s in samples {
        for (k, x) in row(s).iter().enumerate() {
            scale[k] += x * x;
        }
    }
    for sc in &mut scale {
        *sc = (*sc / n as f64).sqrt();
        if !(sc.is_finite() && *sc > 0.0) {
            return Err(singular(*sc));
        }
    }
    let mut m = [[0.0f64; 6]; 5];
    for s in samples {
        let x = row(s);
        for i in 0..5 {
            let xi = x[i] / scale[i];
            for j in 0..5 {
                m[i][j] += xi * x[j] / scale[j];
            }
            m[i][5] += xi * s[2];
        }
    }
    let norm = m
        .iter()
        .map(|r| r[..5].iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    for c in 0..5 {
        let p = (c..5)
            .max_by(|&a, &b| m[a][c].abs().total_cmp(&m[b][c].abs()))
            .unwrap_or(c);
        m.swap(c, p);
        // a pivot at round-off level of the scaled matrix (or NaN): the terms are not separable
        let pivot = m[c][c].abs();
        if pivot.is_nan() || pivot <= 1e-10 * norm {
            return Err(singular(m[c][c]));
        }
        for r in 0..5 {
            if r != c {
                let f = m[r][c] / m[c][c];
                for k in c..6 {
                    m[r][k] -= f * m[c][k];
                }
            }
        }
    }
    let mut a = [0.0f64; 5];
    for i in 0..5 {
        a[i] = m[i][5] / m[i][i] / scale[i];
    }
    let eval = |s: &[f64; 3]| row(s).iter().zip(&a).map(|(x, c)| x * c).sum::<f64>();
    let residual = (samples.iter().map(|s| (eval(s) - s[2]).powi(2)).sum::<f64>() / n as f64).sqrt();
    let cl_rms = (samples.iter().map(|s| s[2] * s[2]).sum::<f64>() / n as f64).sqrt();
    Ok(PolynomialFit { a, residual, cl_rms })
}

/// The first-harmonic coefficients $(a_1, b_1)$ of `cl` on $\phi = A\cos\Omega t$ over one period
/// `[t0, t0 + 2π/Ω)` of samples `(t, C_l)`, by the trapezoidal rule on the uniform samples
/// (spectrally accurate for a periodic integrand).
pub fn first_harmonic(samples: &[(f64, f64)], t0: f64, omega: f64) -> (f64, f64) {
    let period = 2.0 * std::f64::consts::PI / omega;
    let (mut a, mut b, mut n) = (0.0, 0.0, 0usize);
    for &(t, c) in samples {
        let tau = t - t0;
        if (0.0..period).contains(&tau) {
            let th = omega * tau;
            a += c * th.cos();
            b += c * th.sin();
            n += 1;
        }
    }
    if n == 0 {
        return (f64::NAN, f64::NAN);
    }
    (2.0 * a / n as f64, 2.0 * b / n as f64)
}

/// Least-squares fit of Eq. 3's damping terms and the mean stiffness to a design of cycles at
/// angle of attack `alpha` (rad). Needs three cycles or more whose $A$ and $A\bar\Omega$ vary
/// independently.
pub fn fit(
    alpha: f64,
    design: &[CycleResponse],
    polynomial: PolynomialFit,
) -> Result<IdentifiedDerivatives, UnsteadyError> {
    if design.len() < 3 {
        return Err(UnsteadyError::InvalidInput {
            field: "identification design",
            value: design.len() as f64,
            expected: "at least three forced-roll cycles",
        });
    }
    let c1 = 4.0 / (3.0 * std::f64::consts::PI);
    let c2 = 8.0 / (3.0 * std::f64::consts::PI);
    let sa = alpha.sin();
    // normal equations of y = x0 + x1 (c1 A sin α) + x2 (c2 A k)
    let rows: Vec<([f64; 3], f64)> = design
        .iter()
        .map(|r| {
            (
                [1.0, c1 * r.amplitude * sa, c2 * r.amplitude * r.reduced_frequency],
                r.cl_p_equivalent,
            )
        })
        .collect();
    let mut m = [[0.0; 3]; 3];
    let mut v = [0.0; 3];
    for (x, y) in &rows {
        for i in 0..3 {
            v[i] += x[i] * y;
            for j in 0..3 {
                m[i][j] += x[i] * x[j];
            }
        }
    }
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(&m);
    let scale = m[0][0] * m[1][1] * m[2][2];
    if !d.is_finite() || d.abs() <= 1e-12 * scale.abs() {
        return Err(UnsteadyError::InvalidInput {
            field: "identification design",
            value: d,
            expected: "cycles whose amplitude A and A k vary independently (the damping fit is singular)",
        });
    }
    let mut x = [0.0; 3];
    for k in 0..3 {
        let mut mk = m;
        for i in 0..3 {
            mk[i][k] = v[i];
        }
        x[k] = det(&mk) / d;
    }
    let n = rows.len() as f64;
    let damping_residual = (rows
        .iter()
        .map(|(r, y)| (x[0] + x[1] * r[1] + x[2] * r[2] - y).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    let cl_beta = design.iter().map(|r| r.cl_beta_equivalent).sum::<f64>() / n;
    let stiffness_residual = (design
        .iter()
        .map(|r| (r.cl_beta_equivalent - cl_beta).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    Ok(IdentifiedDerivatives {
        cl_beta,
        cl_p0: x[0],
        cl_pbeta: x[1],
        cl_pp: x[2],
        damping_residual,
        stiffness_residual,
        design: design.to_vec(),
        polynomial,
    })
}

/// The first-order (describing-function) limit cycle of $\phi'' = C_1 C_l$ with the identified
/// derivatives: Eq. 7's frequency and Eq. 9's amplitude in the form of the module docs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FirstOrderCycle {
    /// $\Omega' = \Omega c_r/V = \sqrt{-C_1 C_{l_\beta}\sin\alpha}$.
    pub omega: f64,
    /// Reduced frequency $k = \Omega' b/2c_r$.
    pub reduced_frequency: f64,
    /// Amplitude where the equivalent damping vanishes, rad (None: no positive root).
    pub amplitude: Option<f64>,
    /// Whether that cycle is stable (the equivalent damping grows with amplitude through it).
    pub stable: bool,
}

impl IdentifiedDerivatives {
    /// The cycle of $\phi'' = C_1 C_l$ (time in $c_r/V$) at angle of attack `alpha` for a wing of
    /// span `b_over_cr` root chords; `None` when the stiffness does not restore ($\Omega'^2 \le 0$).
    ///
    /// $$\Omega'^2 = -C_1 C_{l_\beta}\sin\alpha,\qquad
    /// A = \frac{-C_{l_{p0}}}{\frac{4}{3\pi}C_{l_{p\beta}}\sin\alpha + \frac{8}{3\pi}C_{l_{pp}}k}$$
    pub fn first_order_cycle(&self, c1: f64, alpha: f64, b_over_cr: f64) -> Option<FirstOrderCycle> {
        let w2 = -c1 * self.cl_beta * alpha.sin();
        if !w2.is_finite() || w2 <= 0.0 {
            return None;
        }
        let omega = w2.sqrt();
        let k = 0.5 * omega * b_over_cr;
        let slope = 4.0 / (3.0 * std::f64::consts::PI) * self.cl_pbeta * alpha.sin()
            + 8.0 / (3.0 * std::f64::consts::PI) * self.cl_pp * k;
        let a = -self.cl_p0 / slope;
        let amplitude = (a.is_finite() && a > 0.0).then_some(a);
        Some(FirstOrderCycle {
            omega,
            reduced_frequency: k,
            amplitude,
            // damping C_lp,eq = C_lp0 + slope A is negative above the cycle when slope < 0
            stable: amplitude.is_some() && slope < 0.0,
        })
    }
}

/// The identified derivatives at several α as the user-data table of `wingrock-model`
/// (`alpha` in rad, ascending), so that [`wingrock_model::PolynomialAero`] carries them into the
/// paper's outer iteration and the sweep unchanged. Only the rolling-moment columns of Eqs. 2–3
/// are filled: the free-to-roll rig has one degree of freedom.
pub fn derivative_table(points: &[(f64, IdentifiedDerivatives)]) -> wingrock_model::DerivativeTable {
    let mut p: Vec<&(f64, IdentifiedDerivatives)> = points.iter().collect();
    p.sort_by(|a, b| a.0.total_cmp(&b.0));
    let col = |f: fn(&IdentifiedDerivatives) -> f64| Some(p.iter().map(|(_, d)| f(d)).collect());
    wingrock_model::DerivativeTable {
        alpha: p.iter().map(|(a, _)| *a).collect(),
        cl_beta: col(|d| d.cl_beta),
        cl_p0: col(|d| d.cl_p0),
        cl_pbeta: col(|d| d.cl_pbeta),
        cl_pp: col(|d| d.cl_pp),
        ..Default::default()
    }
}

impl UnsteadyLattice {
    /// Run a forced roll $\phi = A\sin\Omega t$ after the default hold and return the first
    /// harmonic of the last cosine-phase period that ends within `cycles` cycles (the phase
    /// origin shifted so that $\phi = A\cos$, as in the module docs). The run stops at that
    /// period's end, three quarters of a period short of `cycles` cycles.
    pub fn cycle_response(
        &self,
        amplitude: f64,
        reduced_frequency: f64,
        cycles: usize,
    ) -> Result<CycleResponse, UnsteadyError> {
        self.cycle_samples(amplitude, reduced_frequency, cycles).map(|(r, _)| r)
    }

    /// [`Self::cycle_response`] with the samples `[φ, φ', C_l]` of the cycle it analysed.
    pub fn cycle_samples(
        &self,
        amplitude: f64,
        reduced_frequency: f64,
        cycles: usize,
    ) -> Result<(CycleResponse, Vec<[f64; 3]>), UnsteadyError> {
        let (_, b, _) = self.lattice().reference();
        let omega = 2.0 * reduced_frequency / b;
        let period = 2.0 * std::f64::consts::PI / omega;
        let hold = 5.0;
        let cycles = cycles.max(2);
        let motion = Motion::ForcedRoll(ForcedRoll {
            phi0: 0.0,
            amplitude,
            reduced_frequency,
            hold,
        });
        // φ = A sin Ωτ = A cos(Ωτ − π/2): the cosine phase starts a quarter period after a
        // zero crossing; the last window of that phase that ends inside `cycles` periods
        let t0 = hold + (cycles as f64 - 1.75) * period;
        // the run stops one step after that window: the forced motion is prescribed and the
        // lattice causal, so the window's samples are those of the full `cycles` periods,
        // whose last three quarters of a period nothing reads
        let dt = self.options().time_step;
        let out = self.run(&motion, t0 + period + dt, None)?;
        let h = &out.history;
        let samples: Vec<(f64, f64)> = h.time.iter().zip(&h.coefficients).map(|(&t, c)| (t, c.Cl)).collect();
        let (a1, b1) = first_harmonic(&samples, t0, omega);
        let sa = self.alpha().sin();
        let window: Vec<[f64; 3]> = (0..h.time.len())
            .filter(|&i| (0.0..period).contains(&(h.time[i] - t0)))
            .map(|i| [h.phi[i], h.p[i], h.coefficients[i].Cl])
            .collect();
        Ok((
            CycleResponse {
                amplitude,
                reduced_frequency,
                cl_beta_equivalent: a1 / (amplitude * sa),
                cl_p_equivalent: b1 / (-amplitude * reduced_frequency),
            },
            window,
        ))
    }

    /// Identify the Eq. 2–3 derivatives, and the polynomial of [`PolynomialFit`], from
    /// forced-roll cycles at each `(A, k)` of `design`. The cycles are independent runs and go
    /// in parallel (rayon).
    pub fn identify(&self, design: &[(f64, f64)], cycles: usize) -> Result<IdentifiedDerivatives, UnsteadyError> {
        use rayon::prelude::*;
        let runs = design
            .par_iter()
            .map(|&(a, k)| self.cycle_samples(a, k, cycles))
            .collect::<Result<Vec<_>, _>>()?;
        let responses: Vec<CycleResponse> = runs.iter().map(|(r, _)| *r).collect();
        let samples: Vec<[f64; 3]> = runs.iter().flat_map(|(_, s)| s.iter().copied()).collect();
        fit(self.alpha(), &responses, fit_polynomial(&samples)?)
    }
}
