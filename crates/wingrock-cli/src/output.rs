//! Output records (serde DTOs) and the plain-text tables of the CLI.
//!
//! Degrees appear here and in the case parser only. JSON never carries NaN: a quantity that
//! does not exist (no limit cycle, no complete cycle) is `null` or absent.

use crate::failure::Failure;
use serde::Serialize;

/// What a per-point command (`predict`, `simulate`, `sweep`) produced: the text to print and
/// how many of its points could not be computed. Other commands have no points.
#[derive(Debug, Clone, Default)]
pub struct Report {
    /// The whole stdout.
    pub text: String,
    /// Points (angles of attack, or sweep points) attempted.
    pub points: usize,
    /// Points that ended in an error (a result row with its reason).
    pub failed: usize,
    /// The first failed point's message, for the one-line error when none was computed.
    pub first_error: Option<String>,
}

impl Report {
    /// A report without points.
    pub fn text(text: String) -> Self {
        Self {
            text,
            ..Default::default()
        }
    }

    /// The run has no result when not one of its points was computed: its first error.
    pub fn none_computed(&self) -> Option<Failure> {
        (self.points > 0 && self.failed == self.points).then(|| {
            self.first_error
                .clone()
                .unwrap_or_else(|| "no point could be computed".into())
                .into()
        })
    }

    /// With `--strict`, a run with any failed point fails: how many, and the first error.
    pub fn strict_failure(&self) -> Option<Failure> {
        (self.failed > 0).then(|| {
            format!(
                "{} of {} points ended in an error (--strict): first {}",
                self.failed,
                self.points,
                self.first_error.as_deref().unwrap_or("")
            )
            .into()
        })
    }
}

pub use wingrock_case::num;

/// One limit cycle as printed.
#[derive(Debug, Clone, Serialize)]
#[allow(non_snake_case)]
pub struct CycleRecord {
    /// Roll amplitude, deg.
    pub amplitude_deg: f64,
    /// Roll amplitude, rad.
    pub amplitude_rad: f64,
    /// Circular frequency Ω, rad/s.
    pub omega_rad_s: f64,
    /// Period 2π/Ω, s.
    pub period_s: f64,
    /// Centre of the cycle (offset trim bank angle), deg; 0 for a symmetric cycle.
    pub phi_mean_deg: f64,
    /// Orbital stability of the cycle.
    pub stable: bool,
    /// A short label (e.g. "stable limit cycle (wing rock)").
    pub stability: String,
    /// How the stability was decided (which criterion, which equation).
    pub stability_basis: String,
    /// |β/φ| (3-DOF).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub G: Option<f64>,
    /// ψ/φ (3-DOF).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub H: Option<f64>,
    /// Phase of β relative to φ, deg (3-DOF).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub beta_phase_deg: Option<f64>,
    /// Phase of ψ relative to φ, deg (3-DOF).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub psi_phase_deg: Option<f64>,
    /// Solver iterations.
    pub iterations: usize,
    /// Final residual of the solver.
    pub residual: f64,
}

/// One `predict` result at one angle of attack.
#[derive(Debug, Clone, Serialize)]
#[allow(non_snake_case)]
pub struct PredictRecord {
    /// Angle of attack, deg.
    pub alpha_deg: f64,
    /// 1 or 3.
    pub dof: u8,
    /// Solution method.
    pub method: String,
    /// "limit_cycle", "no_limit_cycle" or "error" (the point could not be computed; `reason`
    /// says why).
    pub status: &'static str,
    /// The principal cycle's amplitude, deg (the smallest stable cycle, else the smallest).
    pub amplitude_deg: Option<f64>,
    /// Same, rad.
    pub amplitude_rad: Option<f64>,
    /// Same cycle's Ω, rad/s.
    pub omega_rad_s: Option<f64>,
    /// Same cycle's period, s.
    pub period_s: Option<f64>,
    /// Same cycle's stability.
    pub stable: Option<bool>,
    /// Same cycle's G (3-DOF).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub G: Option<f64>,
    /// Same cycle's H (3-DOF).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub H: Option<f64>,
    /// Why there is no limit cycle.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Every limit cycle found, sorted by amplitude.
    pub roots: Vec<CycleRecord>,
    /// Whether the trim point (the origin) is stable to small disturbances.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub origin_stable: Option<bool>,
    /// The Monte Carlo band of the case's `[uncertainty]` table (docs/uncertainty.md).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub uncertainty: Option<UncertaintyRecord>,
}

/// The `uncertainty` object of a per-α record: quantiles among the samples with wing rock.
#[derive(Debug, Clone, Serialize)]
pub struct UncertaintyRecord {
    /// Monte Carlo samples drawn.
    pub samples: usize,
    /// Fraction of the samples with a stable limit cycle.
    pub probability_wing_rock: f64,
    /// 5 % amplitude quantile, deg (null without wing rock in any sample).
    pub amplitude_deg_q05: Option<f64>,
    /// Median amplitude, deg.
    pub amplitude_deg_q50: Option<f64>,
    /// 95 % amplitude quantile, deg.
    pub amplitude_deg_q95: Option<f64>,
    /// 5 % period quantile, s.
    pub period_s_q05: Option<f64>,
    /// Median period, s.
    pub period_s_q50: Option<f64>,
    /// 95 % period quantile, s.
    pub period_s_q95: Option<f64>,
    /// The delta-method band (1-DOF Eq. 9 only): 5 % and 95 % amplitude, deg, and period, s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub delta_method: Option<DeltaRecord>,
}

/// The first-order (delta-method) band of docs/theory.md §5.7.
#[derive(Debug, Clone, Serialize)]
pub struct DeltaRecord {
    /// A − 1.645 σ_A, deg.
    pub amplitude_deg_q05: f64,
    /// A + 1.645 σ_A, deg.
    pub amplitude_deg_q95: f64,
    /// P − 1.645 σ_P, s.
    pub period_s_q05: f64,
    /// P + 1.645 σ_P, s.
    pub period_s_q95: f64,
}

impl UncertaintyRecord {
    /// The record of a library band (radians become degrees here).
    pub fn from_band(b: &wingrock_sweep::uncertainty::UncertaintyBand) -> Self {
        let a = b.amplitude_quantiles.map(|q| q.map(f64::to_degrees));
        let p = b.period_quantiles;
        Self {
            samples: b.samples,
            probability_wing_rock: b.probability_wing_rock,
            amplitude_deg_q05: a.map(|q| q[0]),
            amplitude_deg_q50: a.map(|q| q[1]),
            amplitude_deg_q95: a.map(|q| q[2]),
            period_s_q05: p.map(|q| q[0]),
            period_s_q50: p.map(|q| q[1]),
            period_s_q95: p.map(|q| q[2]),
            delta_method: b.delta.map(|d| DeltaRecord {
                amplitude_deg_q05: d.amplitude_q05_q95[0].to_degrees(),
                amplitude_deg_q95: d.amplitude_q05_q95[1].to_degrees(),
                period_s_q05: d.period_q05_q95[0],
                period_s_q95: d.period_q05_q95[1],
            }),
        }
    }
}

/// A first-harmonic mode ratio as printed.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct RatioRecord {
    /// |X/φ|.
    pub magnitude: f64,
    /// arg(X/φ), deg.
    pub phase_deg: f64,
}

/// One `simulate` result.
#[derive(Debug, Clone, Serialize)]
pub struct SimulateRecord {
    /// Angle of attack, deg.
    pub alpha_deg: f64,
    /// 1 or 3.
    pub dof: u8,
    /// "limit_cycle", "decays", "diverges", "unresolved" (no verdict has evidence: `note`
    /// says why) or "error" (the point could not be simulated: `reason` says why).
    pub status: &'static str,
    /// Whether amplitude and period settled before the run ended.
    pub settled: bool,
    /// Why the run ended (settled, amplitude_decayed, at_rest, divergence_bound, max_cycles,
    /// max_time, step_budget, wall_budget, stiff); null for an error.
    pub stop: Option<wingrock_dynamics::StopReason>,
    /// Peak roll amplitude over the last cycle, deg (null for an error).
    pub amplitude_deg: Option<f64>,
    /// First-harmonic roll amplitude over the last cycle, deg (null for an error).
    pub amplitude1_deg: Option<f64>,
    /// Period from successive maxima, s (null if no complete cycle, or if the motion decays to
    /// rest: the spacing of the maxima of a vanishing motion is not the period of any cycle).
    pub period_s: Option<f64>,
    /// Mean bank angle, deg (null for an error).
    pub phi_mean_deg: Option<f64>,
    /// Complete cycles simulated (null for an error).
    pub cycles: Option<usize>,
    /// Simulated time, s (null for an error).
    pub time_s: Option<f64>,
    /// Integrator steps taken (null for an error).
    pub steps: Option<usize>,
    /// Why the point could not be simulated.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// β/φ (3-DOF).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub beta_over_phi: Option<RatioRecord>,
    /// ψ/φ (3-DOF).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub psi_over_phi: Option<RatioRecord>,
    /// Present when the run ended before amplitude and period settled, or the verdict is
    /// unresolved: the reason in words.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// Render rows as an aligned plain-text table: numbers right-aligned; a free-text last column
/// headed "note" left-aligned, so long reasons read naturally.
pub fn table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut widths: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (w, c) in widths.iter_mut().zip(r) {
            *w = (*w).max(c.chars().count());
        }
    }
    let note_last = header.last() == Some(&"note");
    let n = widths.len();
    let line = |cells: Vec<String>| -> String {
        let mut s = String::new();
        for (i, (c, w)) in cells.iter().zip(&widths).enumerate() {
            if i > 0 {
                s.push_str("  ");
            }
            if note_last && i + 1 == n {
                s.push_str(&format!("{c:<w$}"));
            } else {
                s.push_str(&format!("{c:>w$}"));
            }
        }
        s.trim_end().to_string() + "\n"
    };
    let mut out = line(header.iter().map(|h| h.to_string()).collect());
    out.push_str(&line(widths.iter().map(|w| "-".repeat(*w)).collect()));
    for r in rows {
        out.push_str(&line(r.clone()));
    }
    out
}

/// Longest note kept inside a table row; longer ones become numbered notes below the table, so
/// that a table row fits an 80-column terminal and the reason is still read whole.
pub const NOTE_WIDTH: usize = 40;

/// `text` if it fits [`NOTE_WIDTH`], else a reference `[k]` to it, pushed onto `notes`.
pub fn footnote(notes: &mut Vec<String>, text: String) -> String {
    if text.chars().count() <= NOTE_WIDTH {
        return text;
    }
    notes.push(text);
    format!("[{}] below", notes.len())
}

/// The numbered notes, one per line.
pub fn footnotes(notes: &[String]) -> String {
    notes
        .iter()
        .enumerate()
        .map(|(k, n)| format!("[{}] {n}\n", k + 1))
        .collect()
}

/// Format an optional number with `digits` decimals, or "-".
pub fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "-".to_string(), |x| format!("{x:.digits$}"))
}
