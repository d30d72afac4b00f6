//! Special points along a branch and the whole bifurcation diagram.
//!
//! A Floquet multiplier of the return map crossing the unit circle changes the orbit's
//! stability (docs/theory.md §5.1): through $+1$ a **fold** (saddle-node of cycles, where the
//! branch turns back in the parameter, $d\lambda/ds = 0$), through $-1$ a **period
//! doubling**, a complex pair a **Neimark–Sacker** (torus) point. A Hopf point is where the
//! branch meets the trim (docs/theory.md §5.2).

use crate::branch::{
    Branch, BranchEnd, ContinuationOptions, ParameterRange, continue_from_cycle, continue_from_hopf, hopf_points,
};
use crate::error::ContinuationError;
use crate::family::{Family, FirstOrderCycle, FirstOrderMethod};
use serde::Serialize;

/// The kind of a special point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpecialKind {
    /// The trim's oscillatory eigenvalue pair crosses the imaginary axis (amplitude 0).
    Hopf,
    /// A multiplier through +1, the branch turning in the parameter.
    Fold,
    /// A multiplier through −1.
    PeriodDoubling,
    /// A complex pair through the unit circle (Neimark–Sacker).
    Torus,
}

/// A special point, located between two converged orbits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpecialPoint {
    /// What it is.
    pub kind: SpecialKind,
    /// The parameter, internal units.
    pub parameter: f64,
    /// First-harmonic amplitude there, rad (0 at a Hopf point).
    pub amplitude: f64,
    /// Index of the branch in [`Diagram::branches`] (`None` for a Hopf point no branch left).
    pub branch: Option<usize>,
}

/// Counts of multipliers outside the unit circle: real above +1, real below −1, complex.
fn outside(m: &[(f64, f64)]) -> [usize; 3] {
    let mut c = [0; 3];
    for &(re, im) in m {
        if im == 0.0 {
            if re > 1.0 {
                c[0] += 1;
            } else if re < -1.0 {
                c[1] += 1;
            }
        } else if re.hypot(im) > 1.0 {
            c[2] += 1;
        }
    }
    c
}

/// Value through zero of the multiplier test of `kind` at one point.
fn test_value(m: &[(f64, f64)], which: usize) -> f64 {
    let real = m.iter().filter(|x| x.1 == 0.0);
    match which {
        0 => real.map(|x| x.0 - 1.0).fold(f64::NEG_INFINITY, f64::max),
        1 => real.map(|x| -1.0 - x.0).fold(f64::NEG_INFINITY, f64::max),
        _ => m
            .iter()
            .filter(|x| x.1 != 0.0)
            .map(|x| x.0.hypot(x.1) - 1.0)
            .fold(f64::NEG_INFINITY, f64::max),
    }
}

/// The special points of one branch (without Hopf points).
///
/// A fold is placed at the extremum of the parabola through three consecutive points
/// $(s, \lambda)$, $s$ the chord length in (amplitude, scaled parameter), which is third-order
/// accurate in the step; the other kinds by linear interpolation of the multiplier test
/// ($\mu + 1$, $|\mu| - 1$) between the two points that bracket it.
pub fn branch_special_points(branch: &Branch, index: usize) -> Vec<SpecialPoint> {
    let p = &branch.points;
    let mut out = Vec::new();
    if p.len() < 2 {
        return out;
    }
    let (lo, hi) = p.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), q| {
        (a.min(q.parameter), b.max(q.parameter))
    });
    let w = if hi > lo { hi - lo } else { 1.0 };
    let mut s = vec![0.0];
    for i in 1..p.len() {
        let d = ((p[i].amplitude - p[i - 1].amplitude).powi(2) + ((p[i].parameter - p[i - 1].parameter) / w).powi(2))
            .sqrt();
        s.push(s[i - 1] + d);
    }
    let slope = &branch.parameter_slope;
    let mut fold_at = Vec::new();
    for i in 1..p.len().min(slope.len()) {
        if (slope[i - 1] < 0.0) != (slope[i] < 0.0) {
            let j = if i + 1 < p.len() { i - 1 } else { i.saturating_sub(2) };
            let (l, a) = parabola_extremum(&s[j..j + 3], &p[j..j + 3]);
            out.push(SpecialPoint {
                kind: SpecialKind::Fold,
                parameter: l,
                amplitude: a,
                branch: Some(index),
            });
            fold_at.push(i);
        }
    }
    for i in 1..p.len() {
        let (c0, c1) = (outside(&p[i - 1].multipliers), outside(&p[i].multipliers));
        for (which, kind) in [
            (0, SpecialKind::Fold),
            (1, SpecialKind::PeriodDoubling),
            (2, SpecialKind::Torus),
        ] {
            if c0[which] == c1[which] {
                continue;
            }
            if which == 0 && fold_at.iter().any(|&f| f.abs_diff(i) <= 1) {
                continue; // the same fold, already placed by the parabola
            }
            let (t0, t1) = (
                test_value(&p[i - 1].multipliers, which),
                test_value(&p[i].multipliers, which),
            );
            let f = if t0.is_finite() && t1.is_finite() && t1 != t0 {
                (-t0 / (t1 - t0)).clamp(0.0, 1.0)
            } else {
                0.5
            };
            out.push(SpecialPoint {
                kind,
                parameter: p[i - 1].parameter + f * (p[i].parameter - p[i - 1].parameter),
                amplitude: p[i - 1].amplitude + f * (p[i].amplitude - p[i - 1].amplitude),
                branch: Some(index),
            });
        }
    }
    out
}

fn parabola_extremum(s: &[f64], p: &[crate::branch::BranchPoint]) -> (f64, f64) {
    let lag = |y: [f64; 3], x: f64| -> f64 {
        (0..3)
            .map(|i| {
                let mut w = y[i];
                for j in 0..3 {
                    if j != i {
                        w *= (x - s[j]) / (s[i] - s[j]);
                    }
                }
                w
            })
            .sum()
    };
    let l = [p[0].parameter, p[1].parameter, p[2].parameter];
    // λ(s) = c0 + c1 s + c2 s²: its extremum from the divided differences.
    let d01 = (l[1] - l[0]) / (s[1] - s[0]);
    let d12 = (l[2] - l[1]) / (s[2] - s[1]);
    let c2 = (d12 - d01) / (s[2] - s[0]);
    let c1 = d01 - c2 * (s[0] + s[1]);
    let sx = if c2 != 0.0 {
        (-c1 / (2.0 * c2)).clamp(s[0], s[2])
    } else {
        s[1]
    };
    (lag(l, sx), lag([p[0].amplitude, p[1].amplitude, p[2].amplitude], sx))
}

/// The first-order cycles of one method across the range (every root at every sample).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FirstOrderBranch {
    /// The method.
    pub method: FirstOrderMethod,
    /// Every root at every sampled parameter value.
    pub points: Vec<FirstOrderCycle>,
}

/// Every first-order root of `family` at `samples` evenly spaced parameter values, by method.
pub fn first_order_branches<F: Family + ?Sized>(
    family: &F,
    range: &ParameterRange,
    samples: usize,
) -> Vec<FirstOrderBranch> {
    let n = samples.max(2);
    let mut out: Vec<FirstOrderBranch> = Vec::new();
    for i in 0..n {
        let l = range.lo + (range.hi - range.lo) * i as f64 / (n - 1) as f64;
        for (method, c) in family.first_order(l) {
            match out.iter_mut().find(|b| b.method == method) {
                Some(b) => b.points.push(c),
                None => out.push(FirstOrderBranch {
                    method,
                    points: vec![c],
                }),
            }
        }
    }
    out
}

/// A start of continuation from a known cycle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CycleStart {
    /// The parameter, internal units.
    pub parameter: f64,
    /// A roll amplitude guess, rad (first-order or simulated).
    pub amplitude_guess: f64,
}

/// The bifurcation diagram: the one outcome of a continuation run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Diagram {
    /// The parameter's case key.
    pub parameter_name: &'static str,
    /// The continued branches: one from each Hopf point in the range, then two (forward and
    /// backward) from each start cycle not already on a branch.
    pub branches: Vec<Branch>,
    /// Hopf, fold, period-doubling and torus points.
    pub special_points: Vec<SpecialPoint>,
    /// The first-order branches alongside.
    pub first_order: Vec<FirstOrderBranch>,
    /// Starts that failed, with the reason (a start is not the end of the diagram).
    pub failed_starts: Vec<String>,
}

/// Samples of the Hopf search and of the first-order branches.
pub const DIAGRAM_SAMPLES: usize = 121;

fn on_branch(b: &Branch, lambda: f64, amplitude: f64) -> bool {
    b.points.windows(2).any(|w| {
        let (a, c) = (&w[0], &w[1]);
        let (lo, hi) = (a.parameter.min(c.parameter), a.parameter.max(c.parameter));
        if !(lambda >= lo && lambda <= hi) {
            return false;
        }
        let f = if hi > lo {
            (lambda - a.parameter) / (c.parameter - a.parameter)
        } else {
            0.0
        };
        let ai = a.amplitude + f * (c.amplitude - a.amplitude);
        // Chord interpolation between points a step apart on a smooth branch is good to well
        // under 1 %; distinct branches at the same parameter differ by more.
        (ai - amplitude).abs() <= 1e-2 * amplitude.max(1e-3)
    })
}

/// The bifurcation diagram of `family` on `range`: branches from every Hopf point, then from
/// each `start` not already covered, with their special points and the first-order branches.
pub fn diagram<F: Family + ?Sized>(
    family: &F,
    range: &ParameterRange,
    starts: &[CycleStart],
    opts: &ContinuationOptions,
) -> Result<Diagram, ContinuationError> {
    diagram_piecewise(family, range, starts, opts, &[])
}

/// Attach the branches that returned to the trim to their Hopf points, add every branch's
/// special points and the first-order branches.
fn finish<F: Family + ?Sized>(
    family: &F,
    range: &ParameterRange,
    branches: Vec<Branch>,
    mut special: Vec<SpecialPoint>,
    failed: Vec<String>,
) -> Diagram {
    // A branch that returned to the trim ends at a Hopf point: attach it.
    for (i, b) in branches.iter().enumerate() {
        if let BranchEnd::ReturnedToTrim { parameter } = b.end
            && let Some(sp) = special.iter_mut().find(|sp| {
                sp.kind == SpecialKind::Hopf && (sp.parameter - parameter).abs() <= 0.05 * (range.hi - range.lo)
            })
            && sp.branch.is_none()
        {
            sp.branch = Some(i);
        }
    }
    for (i, b) in branches.iter().enumerate() {
        special.extend(branch_special_points(b, i));
    }
    Diagram {
        parameter_name: family.parameter_name(),
        branches,
        special_points: special,
        first_order: first_order_branches(family, range, DIAGRAM_SAMPLES),
        failed_starts: failed,
    }
}

/// [`diagram`] for a family that is smooth only between `breaks` (the nodes of a table
/// interpolated linearly in the parameter, where the branch has a kink that the predictor's
/// tangent test rightly refuses): each piece between neighbouring breaks is continued on its
/// own, and a branch that reaches an interior break is restarted there, by shooting from its
/// last orbit, in the next piece, and joined to its continuation. Hopf points, starts and the
/// first-order branches are those of the whole range. Without breaks it is [`diagram`].
pub fn diagram_piecewise<F: Family + ?Sized>(
    family: &F,
    range: &ParameterRange,
    starts: &[CycleStart],
    opts: &ContinuationOptions,
    breaks: &[f64],
) -> Result<Diagram, ContinuationError> {
    let mut bounds = vec![range.lo];
    bounds.extend(breaks.iter().copied().filter(|&b| b > range.lo && b < range.hi));
    bounds.push(range.hi);
    bounds.sort_by(f64::total_cmp);
    bounds.dedup();
    let pieces = bounds.len() - 1;
    let piece = |k: usize| ParameterRange::new(bounds[k], bounds[k + 1]);
    let piece_of = |lambda: f64| (0..pieces).find(|&k| lambda <= bounds[k + 1]).unwrap_or(pieces - 1);
    // Carry a branch across the interior breaks it reaches, piece by piece.
    let carry = |mut b: Branch, mut k: usize| -> Branch {
        loop {
            let BranchEnd::ParameterBound { parameter } = b.end else {
                return b;
            };
            let (next, forward) = if k + 1 < pieces && parameter >= bounds[k + 1] {
                (k + 1, true)
            } else if k > 0 && parameter <= bounds[k] {
                (k - 1, false)
            } else {
                return b;
            };
            let at = if forward { bounds[k + 1] } else { bounds[k] };
            let guess = b.points.last().map_or(0.0, |p| p.amplitude);
            let restarted = piece(next).and_then(|r| continue_from_cycle(family, at, guess, &r, opts));
            match restarted {
                Ok([fwd, bwd]) => {
                    let c = if forward { fwd } else { bwd };
                    // the restart's first point is the orbit at the break itself (the piece before
                    // stops within a step of it)
                    b.points.extend(c.points);
                    b.parameter_slope.extend(c.parameter_slope);
                    b.end = c.end;
                    k = next;
                }
                Err(e) => {
                    b.end = BranchEnd::NoConvergence {
                        parameter: at,
                        detail: format!("restart across the table node at {at}: {e}"),
                    };
                    return b;
                }
            }
        }
    };
    let mut branches = Vec::new();
    let mut special = Vec::new();
    let mut failed = Vec::new();
    for h in hopf_points(family, range, DIAGRAM_SAMPLES)? {
        special.push(SpecialPoint {
            kind: SpecialKind::Hopf,
            parameter: h,
            amplitude: 0.0,
            branch: None,
        });
        let k = piece_of(h);
        match piece(k).and_then(|r| continue_from_hopf(family, h, &r, opts)) {
            Ok(b) => {
                if let Some(sp) = special.last_mut() {
                    sp.branch = Some(branches.len());
                }
                branches.push(carry(b, k));
            }
            Err(e) => failed.push(e.to_string()),
        }
    }
    for s in starts {
        let shot = match family.shoot(s.parameter, s.amplitude_guess) {
            Ok(o) => o,
            Err(e) => {
                failed.push(format!("start at {} = {}: {e}", family.parameter_name(), s.parameter));
                continue;
            }
        };
        if branches
            .iter()
            .any(|b| on_branch(b, s.parameter, shot.amplitude_first_harmonic))
        {
            continue;
        }
        let k = piece_of(s.parameter);
        match piece(k).and_then(|r| continue_from_cycle(family, s.parameter, s.amplitude_guess, &r, opts)) {
            Ok(pair) => branches.extend(pair.into_iter().map(|b| carry(b, k))),
            Err(e) => failed.push(e.to_string()),
        }
    }
    Ok(finish(family, range, branches, special, failed))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::branch::{BranchPoint, BranchStart};

    /// A branch of nine points at λ = 0, 0.125, …, 1 whose multipliers are the given functions of
    /// λ (and whose amplitude rises with λ, so the branch never turns).
    fn branch(multipliers: impl Fn(f64) -> Vec<(f64, f64)>) -> Branch {
        let points: Vec<BranchPoint> = (0..9)
            .map(|i| {
                let l = i as f64 / 8.0;
                let m = multipliers(l);
                BranchPoint {
                    parameter: l,
                    amplitude: 0.1 + 0.2 * l,
                    amplitude_peak: 0.1 + 0.2 * l,
                    period: 1.0,
                    stable: m.iter().all(|x| x.0.hypot(x.1) < 1.0),
                    multipliers: m,
                    section: vec![0.1 + 0.2 * l],
                    iterations: 1,
                }
            })
            .collect();
        Branch {
            start: BranchStart::CycleForward,
            parameter_slope: vec![1.0; points.len()],
            points,
            end: BranchEnd::AmplitudeOverLimit {
                parameter: 1.0,
                amplitude: 0.3,
            },
        }
    }

    // The multiplier tests are linear in λ below, so linear interpolation between the bracketing
    // points is exact: the only error is round-off (1e-12 is ~1e4 ulp of the unit parameter).
    const EXACT: f64 = 1e-12;

    #[test]
    fn a_real_multiplier_through_minus_one_is_a_period_doubling_where_it_crosses() {
        // μ = −0.45 − λ, through −1 at λ = 0.55, between the points at 0.5 and 0.625
        let b = branch(|l| vec![(-0.45 - l, 0.0), (0.2, 0.0)]);
        let sp = branch_special_points(&b, 3);
        assert_eq!(sp.len(), 1, "{sp:?}");
        assert_eq!(sp[0].kind, SpecialKind::PeriodDoubling);
        assert!((sp[0].parameter - 0.55).abs() < EXACT, "{}", sp[0].parameter);
        assert!((sp[0].amplitude - (0.1 + 0.2 * 0.55)).abs() < EXACT);
        assert_eq!(sp[0].branch, Some(3));
    }

    #[test]
    fn a_complex_pair_through_the_unit_circle_is_a_torus_where_its_modulus_crosses_one() {
        // |μ| = 0.7 + 0.5 λ at argument 1 rad, through 1 at λ = 0.6; a real multiplier stays inside
        let b = branch(|l| {
            let r = 0.7 + 0.5 * l;
            vec![
                (r * 1f64.cos(), r * 1f64.sin()),
                (r * 1f64.cos(), -r * 1f64.sin()),
                (0.3, 0.0),
            ]
        });
        let sp = branch_special_points(&b, 0);
        assert_eq!(sp.len(), 1, "{sp:?}");
        assert_eq!(sp[0].kind, SpecialKind::Torus);
        assert!((sp[0].parameter - 0.6).abs() < EXACT, "{}", sp[0].parameter);
    }

    #[test]
    fn a_real_multiplier_through_plus_one_without_a_turn_is_reported_as_a_fold() {
        let b = branch(|l| vec![(0.35 + l, 0.0)]);
        let sp = branch_special_points(&b, 0);
        assert_eq!(sp.len(), 1, "{sp:?}");
        assert_eq!(sp[0].kind, SpecialKind::Fold);
        assert!((sp[0].parameter - 0.65).abs() < EXACT, "{}", sp[0].parameter);
    }

    #[test]
    fn multipliers_that_stay_inside_give_no_special_point() {
        let b = branch(|l| vec![(-0.9 + 0.1 * l, 0.0), (0.5 * l, 0.4), (0.5 * l, -0.4)]);
        assert!(branch_special_points(&b, 0).is_empty());
    }
}
