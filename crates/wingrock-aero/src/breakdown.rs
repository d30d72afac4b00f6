//! Empirical vortex-breakdown position of sharp-edged flat delta wings.
//!
//! The model is a table, and every number in it is empirical:
//!
//! 1. $\alpha_{TE}(\Lambda)$, the angle of attack at which breakdown crosses the trailing edge,
//!    against the leading-edge sweep. The values are those of the compilation of D. J. Wentz and
//!    D. L. Kohlman ("Vortex breakdown on slender sharp-edged wings", J. Aircraft 8(3), 1971;
//!    NASA CR-98737, 1968), as reproduced in the reviews of L. E. Erickson (J. Aircraft 19(6), 1982) and
//!    R. C. Nelson and A. Pelletier (Prog. Aerospace Sci. 39, 2003, §2): roughly 15° at
//!    Λ = 60°, 20° at 65°, 27° at 70°, 33° at 75° and 40° at 80°. They were **read from the
//!    secondary sources, not digitised from the original figures**; take them as ±3°. For the
//!    80° delta in wing rock, Hsu & Lan ("Theory of wing rock", J. Aircraft 22(10), 1985) state that breakdown
//!    does not reach the wing until α ≈ 33°; the static 40° of the table is the upper end.
//! 2. The progression of the breakdown point toward the apex beyond $\alpha_{TE}$, as a function
//!    of $\alpha - \alpha_{TE}$ only: the shape of the 70° curves of the same compilation
//!    (x/c_r = 1, 0.7, 0.5, 0.3, 0.15 at 0, 5, 10, 20, 30° past $\alpha_{TE}$), assumed to hold for
//!    every sweep. This shape assumption is ours.
//!
//! **Per side** (an effective sweep and a local incidence for each leading edge): in sideslip β > 0 (wind from
//! the right) the right (windward) leading edge has the effective sweep $\Lambda - \beta$ and the
//! left one $\Lambda + \beta$; a roll rate $\bar p$ adds $\pm\arctan(2\bar p\,\xi)$ to the local
//! incidence, with $\xi = y/(b/2)$ the spanwise station where it is evaluated (default ½, the mid
//! semispan: a choice, not a fitted value). Right wing down ($\bar p > 0$) raises the right
//! wing's incidence, so its vortex bursts first.
//!
//! Quasi-steady: the breakdown lag and hysteresis of rolling wings (Nelson & Pelletier 2003) are
//! not modelled. Angles in radians at the interface, degrees only in the table.

use crate::error::AeroError;
use serde::{Deserialize, Serialize};

/// The breakdown correlation: $\alpha_{TE}(\Lambda)$ and the progression $x_{bd}/c_r(\alpha-\alpha_{TE})$.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BreakdownCorrelation {
    /// Leading-edge sweeps, deg, increasing.
    pub sweep_deg: Vec<f64>,
    /// $\alpha_{TE}$ at each sweep, deg.
    pub alpha_te_deg: Vec<f64>,
    /// $\alpha - \alpha_{TE}$, deg, increasing from 0.
    pub progression_dalpha_deg: Vec<f64>,
    /// $x_{bd}/c_r$ at each $\alpha - \alpha_{TE}$, decreasing from 1.
    pub progression_x: Vec<f64>,
}

impl Default for BreakdownCorrelation {
    /// The Wentz & Kohlman values of the module docs.
    fn default() -> Self {
        Self {
            sweep_deg: vec![60.0, 65.0, 70.0, 75.0, 80.0],
            alpha_te_deg: vec![15.0, 20.0, 27.0, 33.0, 40.0],
            progression_dalpha_deg: vec![0.0, 5.0, 10.0, 20.0, 30.0],
            progression_x: vec![1.0, 0.7, 0.5, 0.3, 0.15],
        }
    }
}

/// Piecewise-linear interpolation, linear extrapolation beyond the ends of `x`.
fn interpolate(x: &[f64], y: &[f64], t: f64) -> f64 {
    let n = x.len();
    if n == 1 {
        return y[0];
    }
    let k = match x.iter().position(|&v| v > t) {
        Some(0) => 0,
        Some(k) => k - 1,
        None => n - 2,
    };
    let f = (t - x[k]) / (x[k + 1] - x[k]);
    y[k] + f * (y[k + 1] - y[k])
}

impl BreakdownCorrelation {
    /// Check the table: equal lengths, at least one row, finite, strictly increasing abscissae.
    pub fn validate(&self) -> Result<(), AeroError> {
        let bad = |detail: String| AeroError::MalformedTable {
            table: "breakdown correlation",
            detail,
        };
        for (name, x, y) in [
            ("sweep_deg/alpha_te_deg", &self.sweep_deg, &self.alpha_te_deg),
            ("progression", &self.progression_dalpha_deg, &self.progression_x),
        ] {
            if x.is_empty() || x.len() != y.len() {
                return Err(bad(format!("{name}: {} abscissae for {} values", x.len(), y.len())));
            }
            if let Some(i) = x.iter().chain(y.iter()).position(|v| !v.is_finite()) {
                return Err(bad(format!("{name}: entry {i} is not finite")));
            }
            if let Some(i) = x.windows(2).position(|w| w[1] <= w[0]) {
                return Err(bad(format!("{name}: abscissa {} does not increase", i + 1)));
            }
        }
        Ok(())
    }

    /// $\alpha_{TE}(\Lambda)$, rad, for a sweep in rad (linear in Λ, extrapolated beyond the table).
    pub fn alpha_at_trailing_edge(&self, sweep: f64) -> f64 {
        interpolate(&self.sweep_deg, &self.alpha_te_deg, sweep.to_degrees()).to_radians()
    }

    /// Breakdown station $x_{bd}/c_r$ at angle of attack `alpha` and sweep `sweep` (rad):
    /// values ≥ 1 mean no breakdown over the wing (the value keeps growing below $\alpha_{TE}$ so
    /// that it stays continuous), and it never falls below 0 (the apex).
    pub fn position(&self, alpha: f64, sweep: f64) -> f64 {
        let d = (alpha - self.alpha_at_trailing_edge(sweep)).to_degrees();
        let x = interpolate(&self.progression_dalpha_deg, &self.progression_x, d);
        x.max(0.0)
    }
}

/// Effective conditions of one side's vortex (rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SideConditions {
    /// Effective leading-edge sweep, $\Lambda \mp \beta$.
    pub sweep: f64,
    /// Effective incidence, $\alpha \pm \arctan(2\bar p\xi)$.
    pub alpha: f64,
    /// Breakdown station $x_{bd}/c_r$ (≥ 1: none over the wing).
    pub position: f64,
}

/// The right and left vortex conditions at a state (rad; `span_fraction` = ξ of the module docs).
pub fn side_conditions(
    correlation: &BreakdownCorrelation,
    alpha: f64,
    beta: f64,
    pbar: f64,
    sweep: f64,
    span_fraction: f64,
) -> [SideConditions; 2] {
    let da = (2.0 * pbar * span_fraction).atan();
    [(sweep - beta, alpha + da), (sweep + beta, alpha - da)].map(|(s, a)| SideConditions {
        sweep: s,
        alpha: a,
        position: correlation.position(a, s),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_reproduces_its_rows_and_moves_forward_with_alpha() {
        let c = BreakdownCorrelation::default();
        c.validate().unwrap();
        let r = |d: f64| d.to_radians();
        assert!((c.alpha_at_trailing_edge(r(80.0)) - r(40.0)).abs() < 1e-12);
        assert!((c.position(r(40.0), r(80.0)) - 1.0).abs() < 1e-12);
        assert!((c.position(r(50.0), r(80.0)) - 0.5).abs() < 1e-12);
        assert!(c.position(r(30.0), r(80.0)) > 1.0);
        // the windward side (smaller effective sweep) bursts first; so does the down-going wing
        let [right, left] = side_conditions(&c, r(42.0), r(5.0), 0.0, r(80.0), 0.5);
        assert!(right.position < left.position);
        let [right, left] = side_conditions(&c, r(42.0), 0.0, 0.05, r(80.0), 0.5);
        assert!(right.position < left.position);
    }

    #[test]
    fn a_malformed_table_is_named() {
        let c = BreakdownCorrelation {
            sweep_deg: vec![60.0, 60.0],
            ..Default::default()
        };
        assert!(matches!(c.validate(), Err(AeroError::MalformedTable { .. })));
    }
}
