//! The stability table of the paper's Eq. 5 under first-order averaging: a leaf module, so that
//! the error type (which reports a regime without a cycle) and the closed form can both name it.

use serde::Serialize;

/// The four cases of the docs/theory.md §2.2 table, from the signs of $L_{p0}$ (small amplitudes) and
/// $D = sL_{p\beta} + 2\Omega L_{pp}$ (large amplitudes), plus the degenerate undamped case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BtRegime {
    /// $L_{p0} > 0$, $D < 0$: the origin is unstable and a **stable** limit cycle exists
    /// (wing rock; supercritical Hopf).
    SupercriticalWingRock,
    /// $L_{p0} < 0$, $D > 0$: the origin is stable and an **unstable** limit cycle is the
    /// threshold; disturbances below $A$ decay, above it diverge (subcritical Hopf).
    SubcriticalThreshold,
    /// $L_{p0} \ge 0$, $D \ge 0$ (not both zero): no limit cycle, every motion grows.
    Divergence,
    /// $L_{p0} \le 0$, $D \le 0$ (not both zero): no limit cycle, every motion decays.
    Decay,
    /// $L_{p0} = D = 0$: no damping to first order; the amplitude is not determined.
    Neutral,
}

impl BtRegime {
    /// The case of the docs/theory.md §2.2 table for the linear damping $L_{p0}$ and the nonlinear
    /// damping $D$ (any common positive scaling, e.g. $C_{l_{p0}}$ and $D_c$, gives the same).
    pub fn from_damping(l_p0: f64, d: f64) -> Self {
        if l_p0 > 0.0 && d < 0.0 {
            Self::SupercriticalWingRock
        } else if l_p0 < 0.0 && d > 0.0 {
            Self::SubcriticalThreshold
        } else if l_p0 == 0.0 && d == 0.0 {
            Self::Neutral
        } else if l_p0 >= 0.0 && d >= 0.0 {
            Self::Divergence
        } else {
            Self::Decay
        }
    }

    /// Whether this case has a limit cycle.
    pub fn has_limit_cycle(self) -> bool {
        matches!(self, Self::SupercriticalWingRock | Self::SubcriticalThreshold)
    }
}

impl std::fmt::Display for BtRegime {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::SupercriticalWingRock => "L_p0 > 0, D < 0: stable limit cycle (wing rock)",
            Self::SubcriticalThreshold => {
                "L_p0 < 0, D > 0: unstable limit cycle (threshold: smaller motions decay, larger diverge)"
            }
            Self::Divergence => "L_p0 and D both >= 0: no limit cycle, every motion diverges",
            Self::Decay => "L_p0 and D both <= 0: no limit cycle, every motion decays",
            Self::Neutral => "L_p0 = D = 0: no first-order damping, amplitude undetermined",
        })
    }
}
