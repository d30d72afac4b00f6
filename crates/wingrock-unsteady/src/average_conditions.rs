//! The paper's outer iteration with the lattice as its oracle: the derivatives of Eqs. 2–3
//! re-identified at every iterate's own average dynamic conditions.
//!
//! [`crate::identify`] fits Eqs. 2–3 once, on a fixed design of cycles that brackets the rig's
//! frequency. Hsu & Lan evaluate the derivatives instead at the average dynamic conditions of the
//! current estimate of the cycle (Eqs. 23–26, docs/theory.md §3) and iterate. Here an iterate is an
//! amplitude and reduced frequency $(A_i, k_i)$; its average conditions are the forced roll
//! $\phi = A_i\cos\Omega_i t$ itself. Each iterate:
//!
//! 1. runs forced rolls at the local design $(A_i, k_i)$, $((1+h)A_i, k_i)$, $((1-h)A_i, k_i)$,
//!    $(A_i, (1+h)k_i)$, in which $A$ and $Ak$ vary independently, and fits $C_{l_{p0}}$,
//!    $C_{l_{p\beta}}$, $C_{l_{pp}}$ of Eq. 3 to their quadrature parts by least squares (the
//!    residual is reported; with four cycles for three terms it measures how far the lattice's
//!    damping is from Eq. 3's plane over the spread $h$);
//! 2. takes the stiffness from the in-phase part of the centre cycle, the one at the iterate's own
//!    conditions, and the next frequency from Eq. 7,
//!    $\Omega_{i+1}'^2 = -C_1 C_{l_\beta}(A_i, k_i)\sin\alpha$;
//! 3. takes the next amplitude from Eq. 9 in describing-function form at $k_{i+1}$,
//!
//! $$A_{i+1} = \frac{-C_{l_{p0}}}{\frac{4}{3\pi}C_{l_{p\beta}}\sin\alpha + \frac{8}{3\pi}C_{l_{pp}}k_{i+1}}.$$
//!
//! At a fixed point the fitted plane vanishes at the iterate, so the lattice's own equivalent
//! damping $C_{l_p,eq}(A^*, k^*)$ is zero up to the fit's curvature bias over the spread (of order
//! $h^2$), and $k^*$ is the frequency of Eq. 7 on the stiffness measured at $(A^*, k^*)$: the
//! first-order (describing-function) cycle of the lattice, with no frequency band assumed.
//! The iteration stops converged when $A$ and $k$ change by less than `tolerance` (relative) in
//! one iterate, and otherwise with the condition that failed; it never returns an unconverged
//! cycle.

use crate::error::UnsteadyError;
use crate::identify::{FirstOrderCycle, IdentifiedDerivatives};
use crate::run::UnsteadyLattice;
use serde::{Deserialize, Serialize};

/// Settings of the average-conditions iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IterateOptions {
    /// Relative spread $h$ of the local design about the iterate.
    pub spread: f64,
    /// Relative change of $A$ and $k$ in one iterate below which the iteration has converged.
    pub tolerance: f64,
    /// Iterates allowed.
    pub max_iterations: usize,
    /// Forced-roll cycles per design point (the last one is analysed).
    pub cycles: usize,
}

impl Default for IterateOptions {
    /// `spread` 0.2 (wide enough that the fit's finite differences stand well above the
    /// cycle-to-cycle reproducibility of the forced-roll damping, about 1e-4 per unit p̄, yet
    /// keeping the $h^2$ curvature bias near 1 % of the amplitude); `tolerance` 0.01 (an order
    /// below the 10 % amplitude and 5 % period agreement the free-roll check asks for); eight
    /// iterates; two cycles per run, the loop being periodic after one (docs/unsteady.md).
    fn default() -> Self {
        Self {
            spread: 0.2,
            tolerance: 0.01,
            max_iterations: 8,
            cycles: 2,
        }
    }
}

/// One iterate: the conditions it ran at, what it identified there, and the cycle it implies.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Iterate {
    /// Amplitude of the iterate's forced roll, rad.
    pub amplitude: f64,
    /// Reduced frequency of the iterate's forced roll, $k = \Omega b/2V$.
    pub reduced_frequency: f64,
    /// The derivatives identified on the local design; `cl_beta` is the centre cycle's in-phase
    /// coefficient (the stiffness at the iterate itself).
    pub derivatives: IdentifiedDerivatives,
    /// Eq. 7 and Eq. 9 on those derivatives: the next iterate (None: the stiffness does not
    /// restore).
    pub next: Option<FirstOrderCycle>,
}

/// Why the iteration stopped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum IterateEnd {
    /// $A$ and $k$ changed by less than the tolerance in the last iterate.
    Converged,
    /// The stiffness identified at the last iterate does not restore ($C_{l_\beta}\sin\alpha \ge 0$).
    NoRestoringStiffness,
    /// Eq. 9 on the last iterate's derivatives has no positive root: no cycle near it.
    NoCycle,
    /// The next amplitude passed $\frac{\pi/2}{1+h}$: its design would roll the wing past 90°,
    /// where the rig's model and the lattice's sting no longer describe the motion.
    AmplitudeBeyondLimit {
        /// The amplitude Eq. 9 gave, rad.
        amplitude: f64,
    },
    /// The iterates allowed ran out.
    MaxIterations {
        /// Relative change of $A$ in the last iterate.
        amplitude_change: f64,
    },
}

/// The outcome of [`iterate_average_conditions`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AverageConditionsCycle {
    /// Every iterate run, in order.
    pub iterates: Vec<Iterate>,
    /// Why the iteration stopped.
    pub end: IterateEnd,
    /// The converged cycle (amplitude rad, Eq. 7's frequency and its stability); only with
    /// [`IterateEnd::Converged`].
    pub cycle: Option<FirstOrderCycle>,
}

/// The local design of an iterate $(A, k)$ with spread $h$ (module docs); the centre comes first.
pub fn local_design(amplitude: f64, reduced_frequency: f64, spread: f64) -> [(f64, f64); 4] {
    [
        (amplitude, reduced_frequency),
        ((1.0 + spread) * amplitude, reduced_frequency),
        ((1.0 - spread) * amplitude, reduced_frequency),
        (amplitude, (1.0 + spread) * reduced_frequency),
    ]
}

/// The outer iteration of the module docs from `start` $(A_0, k_0)$ (rad, reduced frequency) at
/// angle of attack `alpha` (rad), for $\phi'' = C_1 C_l$ (`c1`, time in $c_r/V$) on a wing of span
/// `b_over_cr` root chords. `identify` returns the derivatives fitted to a design (its first
/// point is the centre); for the lattice it is [`UnsteadyLattice::identify`], and any other
/// oracle of the same form can stand in (the tests use closed-form describing functions).
pub fn iterate_average_conditions<F>(
    alpha: f64,
    c1: f64,
    b_over_cr: f64,
    start: (f64, f64),
    options: &IterateOptions,
    identify: F,
) -> Result<AverageConditionsCycle, UnsteadyError>
where
    F: Fn(&[(f64, f64)]) -> Result<IdentifiedDerivatives, UnsteadyError>,
{
    let bad = |field: &'static str, value: f64, expected: &'static str| UnsteadyError::InvalidInput {
        field,
        value,
        expected,
    };
    if !(options.spread > 0.0 && options.spread < 0.5) {
        return Err(bad("spread", options.spread, "a relative design spread in (0, 0.5)"));
    }
    if !(options.tolerance > 0.0 && options.tolerance < 1.0) {
        return Err(bad("tolerance", options.tolerance, "a relative tolerance in (0, 1)"));
    }
    if options.max_iterations == 0 {
        return Err(bad("max_iterations", 0.0, "at least one iterate"));
    }
    // the design's widest roll, (1 + h) A, must stay within π/2
    let a_max = std::f64::consts::FRAC_PI_2 / (1.0 + options.spread);
    if !(start.0 > 0.0 && start.0 <= a_max) {
        return Err(bad(
            "start amplitude",
            start.0,
            "a roll amplitude in (0, π/2 / (1 + spread)] rad (the design rolls to (1 + spread) A)",
        ));
    }
    if !(start.1 > 0.0 && start.1.is_finite()) {
        return Err(bad("start reduced_frequency", start.1, "a positive reduced frequency"));
    }
    if !(c1 > 0.0 && c1.is_finite()) {
        return Err(bad("C1", c1, "a positive inertia parameter ρSbc²/2Ixx"));
    }
    let (mut a, mut k) = start;
    let mut iterates = Vec::new();
    let mut change = f64::INFINITY;
    for _ in 0..options.max_iterations {
        let design = local_design(a, k, options.spread);
        let mut d = identify(&design)?;
        // the stiffness at the iterate's own conditions: the centre cycle's in-phase part
        if let Some(centre) = d.design.first() {
            d.cl_beta = centre.cl_beta_equivalent;
        }
        let next = d.first_order_cycle(c1, alpha, b_over_cr);
        iterates.push(Iterate {
            amplitude: a,
            reduced_frequency: k,
            derivatives: d,
            next,
        });
        let Some(n) = next else {
            return Ok(stopped(iterates, IterateEnd::NoRestoringStiffness));
        };
        let Some(a_next) = n.amplitude else {
            return Ok(stopped(iterates, IterateEnd::NoCycle));
        };
        if a_next > a_max {
            return Ok(stopped(
                iterates,
                IterateEnd::AmplitudeBeyondLimit { amplitude: a_next },
            ));
        }
        change = ((a_next - a) / a).abs();
        let k_change = ((n.reduced_frequency - k) / k).abs();
        if change < options.tolerance && k_change < options.tolerance {
            return Ok(AverageConditionsCycle {
                iterates,
                end: IterateEnd::Converged,
                cycle: Some(n),
            });
        }
        (a, k) = (a_next, n.reduced_frequency);
    }
    Ok(stopped(
        iterates,
        IterateEnd::MaxIterations {
            amplitude_change: change,
        },
    ))
}

fn stopped(iterates: Vec<Iterate>, end: IterateEnd) -> AverageConditionsCycle {
    AverageConditionsCycle {
        iterates,
        end,
        cycle: None,
    }
}

impl UnsteadyLattice {
    /// [`iterate_average_conditions`] with this lattice as the oracle: each iterate's four forced
    /// rolls run in parallel (rayon).
    pub fn iterate_average_conditions(
        &self,
        c1: f64,
        start: (f64, f64),
        options: &IterateOptions,
    ) -> Result<AverageConditionsCycle, UnsteadyError> {
        let (_, b, _) = self.lattice().reference();
        iterate_average_conditions(self.alpha(), c1, b, start, options, |design| {
            self.identify(design, options.cycles)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::identify::{CycleResponse, PolynomialFit, fit};
    use std::f64::consts::PI;

    const ALPHA: f64 = 0.3;
    const C1: f64 = 0.27;
    const B: f64 = 0.35;

    /// A describing-function oracle: the stiffness `cb(A)` and the damping of Eq. 3's form with
    /// coefficients `p` (so the local fit is exact and the fixed point is the analytic root).
    fn oracle(
        cb: impl Fn(f64) -> f64,
        p: [f64; 3],
    ) -> impl Fn(&[(f64, f64)]) -> Result<IdentifiedDerivatives, UnsteadyError> {
        move |design: &[(f64, f64)]| {
            let rows: Vec<CycleResponse> = design
                .iter()
                .map(|&(a, k)| CycleResponse {
                    amplitude: a,
                    reduced_frequency: k,
                    cl_beta_equivalent: cb(a),
                    cl_p_equivalent: p[0] + 4.0 / (3.0 * PI) * p[1] * a * ALPHA.sin() + 8.0 / (3.0 * PI) * p[2] * a * k,
                })
                .collect();
            let poly = PolynomialFit {
                a: [0.0; 5],
                residual: 0.0,
                cl_rms: 0.0,
            };
            fit(ALPHA, &rows, poly)
        }
    }

    fn k_of(cb: f64) -> f64 {
        0.5 * B * (-C1 * cb * ALPHA.sin()).sqrt()
    }

    #[test]
    fn converges_on_the_root_of_the_describing_function() {
        // the stiffness softens with amplitude, so k moves with A and one iterate is not enough
        let cb = |a: f64| -0.25 * (1.0 + 0.8 * a * a);
        let p = [0.02, -0.3, 0.1];
        // the fixed point solves p0 + c1 p1 A sin α + c2 p2 A k(A) = 0: bisection, independently
        let g = |a: f64| p[0] + 4.0 / (3.0 * PI) * p[1] * a * ALPHA.sin() + 8.0 / (3.0 * PI) * p[2] * a * k_of(cb(a));
        let (mut lo, mut hi) = (1e-3, 1.5);
        assert!(g(lo) > 0.0 && g(hi) < 0.0);
        for _ in 0..200 {
            let m = 0.5 * (lo + hi);
            if g(m) > 0.0 { lo = m } else { hi = m }
        }
        let opts = IterateOptions {
            tolerance: 1e-12,
            max_iterations: 60,
            ..Default::default()
        };
        let out = iterate_average_conditions(ALPHA, C1, B, (0.1, 0.02), &opts, oracle(cb, p)).unwrap();
        assert_eq!(out.end, IterateEnd::Converged);
        let c = out.cycle.unwrap();
        // a tolerance of 1e-12 per iterate on a contraction: 1e-9 leaves room for the rate
        assert!(
            (c.amplitude.unwrap() - lo).abs() < 1e-9 * lo,
            "{} vs {lo}",
            c.amplitude.unwrap()
        );
        assert!((c.reduced_frequency - k_of(cb(lo))).abs() < 1e-9);
        assert!(
            c.stable,
            "the damping falls through zero with amplitude: a stable cycle"
        );
        assert!(out.iterates.len() > 2, "the softening stiffness needs iterates");
        // every iterate ran the stated local design, centre first
        let first = &out.iterates[0].derivatives.design;
        assert_eq!(first.len(), 4);
        assert_eq!((first[0].amplitude, first[0].reduced_frequency), (0.1, 0.02));
    }

    #[test]
    fn a_damped_wing_ends_without_a_cycle() {
        let out = iterate_average_conditions(
            ALPHA,
            C1,
            B,
            (0.1, 0.02),
            &IterateOptions::default(),
            oracle(|_| -0.25, [-0.02, -0.3, 0.1]),
        )
        .unwrap();
        assert_eq!(out.end, IterateEnd::NoCycle);
        assert!(out.cycle.is_none());
        assert_eq!(out.iterates.len(), 1);
    }

    #[test]
    fn unrestoring_stiffness_and_large_amplitude_are_named() {
        let out = iterate_average_conditions(
            ALPHA,
            C1,
            B,
            (0.1, 0.02),
            &IterateOptions::default(),
            oracle(|_| 0.05, [0.02, -0.3, 0.1]),
        )
        .unwrap();
        assert_eq!(out.end, IterateEnd::NoRestoringStiffness);
        // a damping that vanishes only at A = 0.02 / (4/3π · 0.003 sin 0.3) ≈ 18 rad
        let out = iterate_average_conditions(
            ALPHA,
            C1,
            B,
            (0.1, 0.02),
            &IterateOptions::default(),
            oracle(|_| -0.25, [0.02, -0.003, 0.0]),
        )
        .unwrap();
        assert!(matches!(out.end, IterateEnd::AmplitudeBeyondLimit { amplitude } if amplitude > 10.0));
        assert!(out.cycle.is_none());
    }

    #[test]
    fn the_budget_ends_with_the_last_change_and_no_cycle() {
        let cb = |a: f64| -0.25 * (1.0 + 0.8 * a * a);
        let opts = IterateOptions {
            tolerance: 1e-12,
            max_iterations: 2,
            ..Default::default()
        };
        let out = iterate_average_conditions(ALPHA, C1, B, (0.1, 0.02), &opts, oracle(cb, [0.02, -0.3, 0.1])).unwrap();
        assert!(matches!(out.end, IterateEnd::MaxIterations { amplitude_change } if amplitude_change > 1e-12));
        assert!(out.cycle.is_none(), "no unconverged number");
        assert_eq!(out.iterates.len(), 2);
    }

    #[test]
    fn bad_settings_name_their_field() {
        let o = oracle(|_| -0.25, [0.02, -0.3, 0.1]);
        let bad = IterateOptions {
            spread: 0.0,
            ..Default::default()
        };
        let e = iterate_average_conditions(ALPHA, C1, B, (0.1, 0.02), &bad, &o).unwrap_err();
        assert!(e.to_string().contains("spread"), "{e}");
        let e = iterate_average_conditions(ALPHA, C1, B, (-0.1, 0.02), &IterateOptions::default(), &o).unwrap_err();
        assert!(e.to_string().contains("start amplitude"), "{e}");
    }
}
