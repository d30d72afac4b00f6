//! What a sweep returns: plain serde types, in a deterministic order.

use crate::detail::CycleDetail;
use crate::spec::FlightPoint;
use serde::{Deserialize, Serialize};
use wingrock_model::LinearDerivatives;
use wingrock_solver::{LimitCycle, LinearStability, OnsetAlpha, OnsetReport, OuterIteration, OuterOutcome};

/// One configuration as swept.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConfigurationInfo {
    /// Its name.
    pub name: String,
    /// Where its aerodynamics came from.
    pub aero: &'static str,
    /// Reference span b of its model.
    pub reference_span: f64,
    /// Reference area S of its model.
    pub reference_area: f64,
}

/// The result at one (configuration, flight, α).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AlphaPoint {
    /// Index into [`SweepResult::configurations`].
    pub configuration: usize,
    /// Index into [`SweepResult::flights`].
    pub flight: usize,
    /// Angle of attack, rad.
    pub alpha: f64,
    /// The outer iteration (docs/theory.md §3): outcome and history; `None` when the point failed
    /// ([`Self::error`]).
    pub iteration: Option<OuterIteration>,
    /// The zero-amplitude derivatives at α (the onset indicator's); `None` when the point
    /// failed.
    pub linear: Option<LinearDerivatives>,
    /// Linear stability of the trim from [`Self::linear`]; `None` if no trim was found.
    pub origin: Option<LinearStability>,
    /// Why the point could not be computed (an aerodynamic model asked outside its tables, an
    /// overflowing linearization, no trim): the other points are computed regardless.
    pub error: Option<String>,
}

impl AlphaPoint {
    /// The self-consistent limit cycle, if the outer iteration converged.
    pub fn cycle(&self) -> Option<&LimitCycle> {
        self.iteration.as_ref()?.cycle()
    }

    /// The converged cycle if it is stable (wing rock).
    pub fn wing_rock(&self) -> Option<&LimitCycle> {
        self.cycle().filter(|c| c.stable)
    }

    /// "limit_cycle", "no_limit_cycle", "not_converged" or "error".
    pub fn status(&self) -> &'static str {
        match self.iteration.as_ref().map(|i| &i.outcome) {
            Some(OuterOutcome::Converged { .. }) => "limit_cycle",
            Some(OuterOutcome::NoLimitCycle { .. }) => "no_limit_cycle",
            Some(OuterOutcome::NotConverged { .. }) => "not_converged",
            None => "error",
        }
    }
}

/// The largest stable amplitude of a series.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MaxAmplitude {
    /// Where, rad.
    pub alpha: f64,
    /// The amplitude, rad.
    pub amplitude: f64,
    /// Its period, s.
    pub period: f64,
}

/// One (configuration, flight) series over α.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Series {
    /// Index into [`SweepResult::configurations`].
    pub configuration: usize,
    /// Index into [`SweepResult::flights`].
    pub flight: usize,
    /// Every crossing of the small-amplitude damping on the sorted α grid
    /// ([`wingrock_solver::onset_alpha()`]); `None` with a note if it could not be searched.
    pub onset: Option<OnsetReport>,
    /// Why [`Self::onset`] is missing, or what limited it.
    pub onset_note: Option<String>,
    /// The largest stable amplitude.
    pub max_amplitude: Option<MaxAmplitude>,
    /// Smallest and largest swept α with a stable converged cycle, rad.
    pub wing_rock_range: Option<(f64, f64)>,
    /// Points with a converged cycle, without, and not converged.
    pub counts: Counts,
}

impl Series {
    /// The onset of wing rock with increasing α: the first crossing above which the trim is
    /// unstable.
    pub fn onset_alpha(&self) -> Option<&OnsetAlpha> {
        self.onset.as_ref()?.onsets.iter().find(|o| o.unstable_above)
    }
}

/// Counts of outcomes in a series.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Counts {
    /// Converged limit cycles.
    pub limit_cycle: usize,
    /// No limit cycle (A ≤ 0, Ω² ≤ 0, no admissible root).
    pub no_limit_cycle: usize,
    /// Outer iteration not converged.
    pub not_converged: usize,
    /// Points that failed with an error ([`AlphaPoint::error`]).
    pub failed: usize,
}

/// Wall-clock time of the phases, s (not serialized: results must not depend on the machine).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Timing {
    /// Building the aerodynamic models.
    pub build: f64,
    /// The outer iterations and linear derivatives at every point.
    pub points: f64,
    /// The onset searches.
    pub onset: f64,
    /// The cycle details (simulations).
    pub details: f64,
}

/// Everything a sweep found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepResult {
    /// The configurations, in input order.
    pub configurations: Vec<ConfigurationInfo>,
    /// The flight conditions, in input order.
    pub flights: Vec<FlightPoint>,
    /// Every point: configuration-major, then flight, then α in input order.
    pub points: Vec<AlphaPoint>,
    /// One per (configuration, flight), in the same order.
    pub series: Vec<Series>,
    /// The cycle details asked for, in the order of their points.
    pub details: Vec<CycleDetail>,
    /// Phase timings.
    #[serde(skip)]
    pub timing: Timing,
}

/// A requested cycle detail (`DetailSelection::Alphas`) that the sweep could not give.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MissingDetail {
    /// Index into [`SweepResult::configurations`].
    pub configuration: usize,
    /// The requested α, rad.
    pub alpha: f64,
    /// Why there is none.
    pub reason: MissingDetailReason,
}

/// Why a requested cycle detail is missing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MissingDetailReason {
    /// The α was swept, but no point of the configuration there has a converged limit cycle.
    NoLimitCycle,
    /// No swept α matches within [`ALPHA_MATCH`](crate::spec::ALPHA_MATCH).
    NotSwept,
}

impl std::fmt::Display for MissingDetailReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::NoLimitCycle => "no converged limit cycle at this alpha, so no loop, history or phase plot",
            Self::NotSwept => "this alpha is not among the swept ones",
        })
    }
}

impl SweepResult {
    /// The requested detail α (`requested`, rad; `DetailSelection::Alphas`) of each
    /// configuration that got no detail, with the reason, configuration-major.
    pub fn missing_details(&self, requested: &[f64]) -> Vec<MissingDetail> {
        use crate::spec::ALPHA_MATCH;
        let mut out = Vec::new();
        for k in 0..self.configurations.len() {
            for &a in requested {
                let near = |x: f64| (x - a).abs() <= ALPHA_MATCH;
                if self.details.iter().any(|d| d.configuration == k && near(d.alpha)) {
                    continue;
                }
                let swept = self.points.iter().any(|p| p.configuration == k && near(p.alpha));
                out.push(MissingDetail {
                    configuration: k,
                    alpha: a,
                    reason: if swept {
                        MissingDetailReason::NoLimitCycle
                    } else {
                        MissingDetailReason::NotSwept
                    },
                });
            }
        }
        out
    }

    /// The points of one series, in α input order.
    pub fn series_points(&self, configuration: usize, flight: usize) -> impl Iterator<Item = &AlphaPoint> {
        self.points
            .iter()
            .filter(move |p| p.configuration == configuration && p.flight == flight)
    }
}
