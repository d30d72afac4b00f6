//! The free-roll limit cycle from the amplitude envelope: where the cycle is weakly attracting.
//!
//! Near onset the free roll of the lattice grows or decays by a fraction of a percent per cycle,
//! so a run released from a small disturbance needs hundreds of cycles to settle (docs/unsteady.md:
//! about 16,500 $c_r/V$ at α = 12.5° on the 80° delta). Averaging theory says what to do instead:
//! for small ε the amplitude obeys a slow-flow equation $dA/dn = g(A)$ per cycle $n$, the same for
//! every release, and the limit cycle is the zero of $g$ where it falls through zero. So each of a
//! few releases $\phi_0$ near the cycle runs a few cycles; the peaks' logarithms against the
//! half-cycle index give the relative growth per cycle $\sigma = e^{2r} - 1$ ($r$ the slope per
//! half cycle, least squares), at the mean measured amplitude. Two releases whose growth has
//! opposite signs **bracket** the cycle (a trajectory of a one-dimensional slow flow cannot cross
//! the cycle); the cycle's amplitude and period are interpolated linearly in the amplitude between
//! the bracketing pair.
//!
//! Peaks are the local extrema of $\phi$ larger in magnitude than half the release, each refined
//! by the parabola through its sample and the two neighbours (the sampling error of a raw sample
//! is $O((\pi\Delta t/P)^2)$ relative, which would scatter $\sigma$ by $10^{-5}$ per cycle, the
//! size of the rates being measured). The first `skip` peaks are left out: the release from the
//! hold is a transient of the sheets.

use crate::error::UnsteadyError;
use crate::motion::{FreeRoll, Motion, RollInertia};
use crate::run::UnsteadyLattice;
use serde::{Deserialize, Serialize};

/// One release's measured envelope.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EnvelopePoint {
    /// Release angle $\phi_0$, rad.
    pub release: f64,
    /// Mean magnitude of the peaks used, rad.
    pub amplitude: f64,
    /// Relative amplitude growth per cycle (negative: decaying).
    pub growth_per_cycle: f64,
    /// Mean period, $c_r/V$ (twice the mean spacing of successive peaks).
    pub period: f64,
    /// Peaks used in the fit.
    pub peaks: usize,
}

/// The cycle bracketed by two releases.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EnvelopeCycle {
    /// Amplitude interpolated to zero growth, rad.
    pub amplitude: f64,
    /// Period interpolated at that amplitude, $c_r/V$.
    pub period: f64,
    /// Mean amplitudes of the growing and the decaying release that bracket it, rad.
    pub bracket: (f64, f64),
}

/// The envelope of one sampled free roll `(time, φ)` released at `release` (rad), after
/// leaving out the first `skip` peaks. Fewer than four peaks left is an error naming the count.
pub fn envelope_point(time: &[f64], phi: &[f64], release: f64, skip: usize) -> Result<EnvelopePoint, UnsteadyError> {
    let n = time.len().min(phi.len());
    let mut peaks: Vec<(f64, f64)> = Vec::new();
    for i in 1..n.saturating_sub(1) {
        let (a, b, c) = (phi[i - 1], phi[i], phi[i + 1]);
        let is_max = b > a && b >= c;
        let is_min = b < a && b <= c;
        if !(is_max || is_min) || b.abs() <= 0.5 * release.abs() {
            continue;
        }
        // the parabola through the three samples (uniform steps): vertex offset and value
        let curv = a - 2.0 * b + c;
        let (s, v) = if curv != 0.0 {
            let s = 0.5 * (a - c) / curv;
            (s, b - 0.25 * (a - c) * s)
        } else {
            (0.0, b)
        };
        let dt = time[i + 1] - time[i];
        peaks.push((time[i] + s * dt, v));
    }
    let used: Vec<(f64, f64)> = peaks.into_iter().skip(skip).collect();
    let m = used.len();
    if m < 4 {
        return Err(UnsteadyError::InvalidInput {
            field: "free-roll envelope peaks",
            value: m as f64,
            expected: "at least four peaks after the skipped ones (a longer run)",
        });
    }
    let xm = (m - 1) as f64 / 2.0;
    let ys: Vec<f64> = used.iter().map(|(_, v)| v.abs().ln()).collect();
    let ym = ys.iter().sum::<f64>() / m as f64;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (k, y) in ys.iter().enumerate() {
        let dx = k as f64 - xm;
        sxy += dx * (y - ym);
        sxx += dx * dx;
    }
    let r = sxy / sxx;
    Ok(EnvelopePoint {
        release,
        amplitude: used.iter().map(|(_, v)| v.abs()).sum::<f64>() / m as f64,
        growth_per_cycle: (2.0 * r).exp() - 1.0,
        period: 2.0 * (used[m - 1].0 - used[0].0) / (m - 1) as f64,
        peaks: m,
    })
}

/// The attracting cycle bracketed by the envelopes: the first pair, in ascending amplitude,
/// whose growth goes from positive to negative; None when no pair brackets one.
pub fn envelope_cycle(points: &[EnvelopePoint]) -> Option<EnvelopeCycle> {
    let mut p: Vec<&EnvelopePoint> = points.iter().collect();
    p.sort_by(|a, b| a.amplitude.total_cmp(&b.amplitude));
    p.windows(2).find_map(|w| {
        let (lo, hi) = (w[0], w[1]);
        (lo.growth_per_cycle > 0.0 && hi.growth_per_cycle < 0.0).then(|| {
            let f = lo.growth_per_cycle / (lo.growth_per_cycle - hi.growth_per_cycle);
            EnvelopeCycle {
                amplitude: lo.amplitude + f * (hi.amplitude - lo.amplitude),
                period: lo.period + f * (hi.period - lo.period),
                bracket: (lo.amplitude, hi.amplitude),
            }
        })
    })
}

impl UnsteadyLattice {
    /// Free rolls released from each angle of `releases` (rad) on the rig `inertia`, each for
    /// `duration` $c_r/V$ after the default hold (parallel over releases), and their envelopes
    /// after `skip` peaks. A run that settles early still gives its envelope; a divergence or a
    /// wake blow-up is the error of the run.
    pub fn free_roll_envelope(
        &self,
        releases: &[f64],
        inertia: RollInertia,
        duration: f64,
        skip: usize,
    ) -> Result<Vec<EnvelopePoint>, UnsteadyError> {
        use rayon::prelude::*;
        releases
            .par_iter()
            .map(|&phi0| {
                let mut fr = FreeRoll::new(phi0, inertia);
                fr.max_time = duration;
                // the envelope needs the whole budget: no early settled verdict
                fr.settle_tolerance = f64::MIN_POSITIVE;
                let out = self.run(&Motion::FreeRoll(fr), 0.0, None)?;
                let h = &out.history;
                let start = h.time.iter().position(|&t| t >= fr.hold).unwrap_or(0);
                envelope_point(&h.time[start..], &h.phi[start..], phi0, skip)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sampled oscillation of known growth σ per cycle and period P.
    fn history(a0: f64, sigma: f64, period: f64, cycles: f64, dt: f64) -> (Vec<f64>, Vec<f64>) {
        let rate = (1.0 + sigma).ln() / period;
        let n = (cycles * period / dt) as usize;
        let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
        let phi = t
            .iter()
            .map(|&t| a0 * (rate * t).exp() * (2.0 * std::f64::consts::PI * t / period + 0.3).cos())
            .collect();
        (t, phi)
    }

    #[test]
    fn recovers_growth_and_period_of_a_sampled_envelope() {
        // 0.1 %/cycle, the size near onset, at the run's own sampling (Δt = 0.0625, P ≈ 65)
        for sigma in [1e-3, -2e-3, 0.0] {
            let (t, phi) = history(0.2, sigma, 65.3, 8.0, 0.0625);
            let e = envelope_point(&t, &phi, 0.2, 1).unwrap();
            // the parabolic peak's error is O((2πΔt/P)^4) ≈ 1e-9 relative per peak at most
            // (measured: 1e-12 in the growth); raw samples would scatter it by 1e-7 (measured
            // with the refinement removed), which this bound tells apart
            assert!((e.growth_per_cycle - sigma).abs() < 1e-9, "{sigma}: {e:?}");
            assert!((e.period - 65.3).abs() < 1e-3 * 65.3, "{e:?}");
            assert_eq!(e.peaks, 15);
        }
    }

    #[test]
    fn two_releases_of_opposite_growth_bracket_the_cycle() {
        let pts = [
            EnvelopePoint {
                release: 0.1,
                amplitude: 0.10,
                growth_per_cycle: 2e-3,
                period: 60.0,
                peaks: 10,
            },
            EnvelopePoint {
                release: 0.3,
                amplitude: 0.30,
                growth_per_cycle: -4e-3,
                period: 66.0,
                peaks: 10,
            },
            EnvelopePoint {
                release: 0.2,
                amplitude: 0.20,
                growth_per_cycle: 1e-3,
                period: 63.0,
                peaks: 10,
            },
        ];
        let c = envelope_cycle(&pts).unwrap();
        // between 0.2 (+1e-3) and 0.3 (−4e-3): a fifth of the way
        assert!((c.amplitude - 0.22).abs() < 1e-12, "{c:?}");
        assert!((c.period - 63.6).abs() < 1e-9, "{c:?}");
        assert_eq!(c.bracket, (0.2, 0.3));
        // growth of one sign everywhere brackets nothing
        assert!(envelope_cycle(&pts[..1]).is_none());
        let grows: Vec<_> = pts
            .iter()
            .map(|p| EnvelopePoint {
                growth_per_cycle: 1e-3,
                ..*p
            })
            .collect();
        assert!(envelope_cycle(&grows).is_none());
    }

    #[test]
    fn too_short_a_run_is_an_error_naming_the_peaks() {
        let (t, phi) = history(0.2, 0.0, 65.0, 1.0, 0.0625);
        let e = envelope_point(&t, &phi, 0.2, 1).unwrap_err();
        assert!(e.to_string().contains("peaks"), "{e}");
    }
}
