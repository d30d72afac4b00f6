//! Measuring a free-to-roll cycle from the sampled history: extrema, amplitude, period, verdict.
//!
//! An extremum is where the roll rate changes sign between two steps; its angle is the larger
//! sample in magnitude (with hundreds of steps per period the sampling error of a peak is below
//! $10^{-4}$ relative). Cycle $k$ has amplitude $A_k = (\phi_{max,k}-\phi_{min,k})/2$ from its
//! latest maximum and minimum, and period $P_k$ between successive maxima. The motion has settled
//! when amplitude and period change by less than `settle_tolerance` per cycle for `settle_cycles`
//! cycles in a row; a settled amplitude below `decay_floor`, or any amplitude below it after at
//! least two cycles, is a decay; $|\phi| > 90°$ is a divergence.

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
    prev: Option<(f64, f64, f64)>,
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
            prev: None,
            maxima: Vec::new(),
            minima: Vec::new(),
            amplitudes: Vec::new(),
            periods: Vec::new(),
            settled_run: 0,
        }
    }

    pub(crate) fn push(&mut self, t: f64, phi: f64, p: f64) -> Verdict {
        if !phi.is_finite() || phi.abs() > std::f64::consts::FRAC_PI_2 {
            return Verdict::Diverged;
        }
        let mut verdict = Verdict::Running;
        if let Some((t0, phi0, p0)) = self.prev {
            if p0 > 0.0 && p <= 0.0 {
                let (tm, pm) = if phi >= phi0 { (t, phi) } else { (t0, phi0) };
                self.maxima.push((tm, pm));
                verdict = self.close_cycle();
            } else if p0 < 0.0 && p >= 0.0 {
                let (tm, pm) = if phi <= phi0 { (t, phi) } else { (t0, phi0) };
                self.minima.push((tm, pm));
            }
        }
        self.prev = Some((t, phi, p));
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
            if self.settled_run >= self.needed {
                return Verdict::Settled;
            }
        }
        Verdict::Running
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
