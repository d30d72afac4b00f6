//! Measuring a free-to-roll cycle from the sampled history: extrema, amplitude, period, verdict.
//!
//! An extremum counts once the roll angle has retraced from it by more than a quarter of the
//! previous swing (peak to peak), and at least by the decay floor: a zig-zag filter. Ripple of the
//! separated loads (small, fast oscillations of the roll rate about a slow swing, seen at the
//! coarser time steps) then makes no cycles of its own, while a real swing, even one decaying by
//! half per cycle, retraces far more than a quarter of the one before. Its angle is the largest
//! sample in magnitude (with hundreds of steps per period the sampling error of a peak is below
//! $10^{-4}$ relative). Cycle $k$ has amplitude $A_k = (\phi_{max,k}-\phi_{min,k})/2$ from its
//! latest maximum and minimum, and period $P_k$ between successive maxima. The motion has settled
//! when amplitude and period change by less than `settle_tolerance` per cycle for `settle_cycles`
//! cycles in a row **and** the amplitudes show no trend that would carry them further: when the
//! last three changes $d_k = A_k - A_{k-1}$ all have one sign, their ratio $r = d_n/d_{n-1}$ must be
//! below 1 (contracting) and the geometric (Aitken) remainder $|d_n r/(1-r)|$ below
//! `settle_tolerance` $A_n$. A slow, steady growth (0.3 % per cycle is below the default 0.5 %
//! tolerance, and is what the 80° delta does near onset) is therefore not a cycle. A settled
//! amplitude below `decay_floor`, or any amplitude below it after at least two cycles, is a decay;
//! $|\phi| > 90°$ is a divergence.

use serde::Serialize;

/// The measured cycle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CycleMeasurement {
    /// Amplitude of the last cycle, rad.
    pub amplitude: f64,
    /// Mean roll angle of the last cycle, rad.
    pub mean: f64,
    /// Period of the last cycle, $c_r/V$.
    pub period: f64,
    /// Cycles measured.
    pub cycles: usize,
    /// Relative change of the amplitude over the last cycle (signed: > 0 growing).
    pub amplitude_change: f64,
    /// Relative change of the period over the last cycle.
    pub period_change: f64,
}

/// What the tracker concluded after the latest sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Verdict {
    Running,
    Settled,
    Decayed,
    Diverged,
}

#[derive(Debug, Clone)]
pub(crate) struct CycleTracker {
    tolerance: f64,
    needed: usize,
    floor: f64,
    /// The running extremum not yet confirmed, and whether the angle is rising toward it.
    candidate: Option<(f64, f64, bool)>,
    /// Time and angle where the run started: the first swing is measured from it.
    start: Option<(f64, f64)>,
    maxima: Vec<(f64, f64)>,
    minima: Vec<(f64, f64)>,
    amplitudes: Vec<f64>,
    periods: Vec<f64>,
    settled_run: usize,
}

impl CycleTracker {
    pub(crate) fn new(tolerance: f64, needed: usize, floor: f64) -> Self {
        Self {
            tolerance,
            needed: needed.max(1),
            floor,
            candidate: None,
            start: None,
            maxima: Vec::new(),
            minima: Vec::new(),
            amplitudes: Vec::new(),
            periods: Vec::new(),
            settled_run: 0,
        }
    }

    pub(crate) fn push(&mut self, t: f64, phi: f64, _p: f64) -> Verdict {
        if !phi.is_finite() || phi.abs() > std::f64::consts::FRAC_PI_2 {
            return Verdict::Diverged;
        }
        let (t_start, start) = *self.start.get_or_insert((t, phi));
        let swing = match (self.maxima.last(), self.minima.last()) {
            (Some(&(_, hi)), Some(&(_, lo))) => hi - lo,
            _ => start.abs(),
        };
        let retrace = (0.25 * swing).max(self.floor);
        let mut verdict = Verdict::Running;
        match self.candidate {
            None => {
                // the first sample: the direction is not known until the angle has moved by a retrace
                if (phi - start).abs() > retrace {
                    let rising = phi > start;
                    if rising {
                        self.minima.push((t_start, start));
                    } else {
                        self.maxima.push((t_start, start));
                    }
                    self.candidate = Some((t, phi, rising));
                }
            }
            Some((tc, pc, rising)) => {
                if rising {
                    if phi >= pc {
                        self.candidate = Some((t, phi, true));
                    } else if pc - phi > retrace {
                        self.maxima.push((tc, pc));
                        verdict = self.close_cycle();
                        self.candidate = Some((t, phi, false));
                    }
                } else if phi <= pc {
                    self.candidate = Some((t, phi, false));
                } else if phi - pc > retrace {
                    self.minima.push((tc, pc));
                    self.candidate = Some((t, phi, true));
                }
            }
        }
        verdict
    }

    fn close_cycle(&mut self) -> Verdict {
        let (Some(&(t_max, hi)), Some(&(_, lo))) = (self.maxima.last(), self.minima.last()) else {
            return Verdict::Running;
        };
        let a = 0.5 * (hi - lo);
        if self.maxima.len() >= 2 {
            let t_prev = self.maxima[self.maxima.len() - 2].0;
            self.periods.push(t_max - t_prev);
        }
        self.amplitudes.push(a);
        if self.amplitudes.len() >= 2 && a < self.floor {
            return Verdict::Decayed;
        }
        let (na, np) = (self.amplitudes.len(), self.periods.len());
        if na >= 2 && np >= 2 {
            let da =
                (self.amplitudes[na - 1] - self.amplitudes[na - 2]).abs() / self.amplitudes[na - 1].abs().max(1e-300);
            let dp = (self.periods[np - 1] - self.periods[np - 2]).abs() / self.periods[np - 1].abs().max(1e-300);
            if da < self.tolerance && dp < self.tolerance {
                self.settled_run += 1;
            } else {
                self.settled_run = 0;
            }
            if self.settled_run >= self.needed && !self.still_trending() {
                return Verdict::Settled;
            }
        }
        Verdict::Running
    }

    /// Whether the last amplitudes move one way without contracting towards a limit within the
    /// tolerance (module docs): no evidence of a settled cycle yet.
    fn still_trending(&self) -> bool {
        let a = &self.amplitudes;
        let n = a.len();
        if n < 4 {
            return false;
        }
        let d: [f64; 3] = [a[n - 3] - a[n - 4], a[n - 2] - a[n - 3], a[n - 1] - a[n - 2]];
        let one_sign = d.iter().all(|&x| x > 0.0) || d.iter().all(|&x| x < 0.0);
        if !one_sign {
            return false;
        }
        let r = d[2] / d[1];
        r >= 1.0 || (d[2] * r / (1.0 - r)).abs() > self.tolerance * a[n - 1].abs()
    }

    pub(crate) fn measurement(&self) -> Option<CycleMeasurement> {
        let na = self.amplitudes.len();
        let np = self.periods.len();
        if na == 0 || np == 0 {
            return None;
        }
        let (&(_, hi), &(_, lo)) = (self.maxima.last()?, self.minima.last()?);
        let rel = |v: &[f64]| {
            let n = v.len();
            if n >= 2 {
                (v[n - 1] - v[n - 2]) / v[n - 1].abs().max(1e-300)
            } else {
                f64::NAN
            }
        };
        Some(CycleMeasurement {
            amplitude: self.amplitudes[na - 1],
            mean: 0.5 * (hi + lo),
            period: self.periods[np - 1],
            cycles: na,
            amplitude_change: rel(&self.amplitudes),
            period_change: rel(&self.periods),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Feed φ(t) sampled at `dt` until a verdict other than `Running`, or `t_end`.
    fn track(f: impl Fn(f64) -> f64, dt: f64, t_end: f64) -> (Verdict, CycleTracker) {
        let mut tr = CycleTracker::new(0.005, 3, 0.05f64.to_radians());
        let mut t = 0.0;
        while t <= t_end {
            let v = tr.push(t, f(t), 0.0);
            if v != Verdict::Running {
                return (v, tr);
            }
            t += dt;
        }
        (Verdict::Running, tr)
    }

    /// A steady swing of 20° and period 40 with a 0.3° ripple of period 2.5 on top (the kind seen
    /// in separated free-roll runs at Δt = 0.125): one cycle per swing, the swing's period, and the
    /// amplitude within the ripple's 0.3°.
    #[test]
    fn ripple_makes_no_cycles_of_its_own() {
        let w = 2.0 * std::f64::consts::PI / 40.0;
        let f = |t: f64| {
            (20f64.to_radians()) * (w * t).cos() + 0.3f64.to_radians() * (2.0 * std::f64::consts::PI * t / 2.5).sin()
        };
        let (v, tr) = track(f, 0.0625, 2000.0);
        let m = tr.measurement().unwrap();
        assert_eq!(v, Verdict::Settled, "{m:?}");
        assert!((m.period - 40.0).abs() < 0.5, "period {}", m.period);
        assert!(
            (m.amplitude.to_degrees() - 20.0).abs() < 0.31,
            "amplitude {}",
            m.amplitude.to_degrees()
        );
    }

    /// A swing growing by 0.3 % per cycle (below the 0.5 % tolerance per cycle, the growth the
    /// 80° delta's damping gives near onset) is not settled; one approaching 20° by a change that
    /// halves every cycle is, once the remainder is inside the tolerance.
    #[test]
    fn a_slow_steady_growth_is_not_a_cycle() {
        let w = 2.0 * std::f64::consts::PI / 40.0;
        let grow = |t: f64| 5f64.to_radians() * (0.003f64.ln_1p() * t / 40.0).exp() * (w * t).cos();
        let (v, tr) = track(grow, 0.0625, 40.0 * 40.0);
        assert_eq!(v, Verdict::Running, "{:?}", tr.measurement());
        let m = tr.measurement().unwrap();
        assert!((m.amplitude_change - 0.003).abs() < 5e-4, "{m:?}");
        // A_k = 20° (1 - 0.2 · 2^-k): contracting, r = 1/2
        let settle = |t: f64| 20f64.to_radians() * (1.0 - 0.2 * (-(2f64.ln()) * t / 40.0).exp()) * (w * t).cos();
        let (v, tr) = track(settle, 0.0625, 40.0 * 40.0);
        assert_eq!(v, Verdict::Settled, "{:?}", tr.measurement());
    }

    /// A release at 5° that only jitters by ±0.3° about it never completes a cycle.
    #[test]
    fn jitter_about_the_release_is_not_a_cycle() {
        let f = |t: f64| 5f64.to_radians() + 0.3f64.to_radians() * (2.0 * std::f64::consts::PI * t / 2.5).sin();
        let (v, tr) = track(f, 0.0625, 200.0);
        assert_eq!(v, Verdict::Running);
        assert!(tr.measurement().is_none());
    }

    /// A swing that halves every cycle is still measured cycle by cycle, and decays.
    #[test]
    fn a_fast_decay_is_measured_and_decays() {
        let w = 2.0 * std::f64::consts::PI / 40.0;
        let f = |t: f64| 5f64.to_radians() * (-(2f64.ln()) * t / 40.0).exp() * (w * t).cos();
        let (v, tr) = track(f, 0.0625, 4000.0);
        assert_eq!(v, Verdict::Decayed);
        let m = tr.measurement().unwrap();
        assert!((m.period - 40.0).abs() < 0.5, "period {}", m.period);
        // the amplitude halves per cycle: a relative change of -1 in the convention (a_k - a_{k-1}) / a_k
        assert!((m.amplitude_change + 1.0).abs() < 0.05, "{m:?}");
    }
}
