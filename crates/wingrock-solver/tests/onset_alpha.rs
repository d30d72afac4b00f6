//! The onset angle of attack from an aerodynamic model (docs/theory.md §5.2), on synthetic oracles with
//! a known root: $C_{l_{p0}}(\alpha) = k(\alpha - \alpha_0)$ (1-DOF), and the 4×4 eigenvalues
//! checked against an independent bisection (3-DOF).

use crate::common::*;
use crate::oracles::*;
use std::f64::consts::PI;
use wingrock_dynamics::{BarredDerivatives, Case, Derivatives};
use wingrock_model::PolynomialAero;
use wingrock_solver::{Criticality, Dof, OnsetCriterion, OnsetOptions, SolverError, lateral_matrix, onset_alpha};

const DEG: f64 = PI / 180.0;

/// The docs/theory.md §4.1 derivatives with C_lp0 linear in α through `rows` (α deg, C_lp0).
fn roll_damping_oracle(rows: &[(f64, f64)], cl_pbeta: f64, cl_pp: f64) -> (Case, PolynomialAero) {
    let case = delta80_1dof();
    let rows: Vec<(f64, Derivatives)> = rows
        .iter()
        .map(|&(a, clp0)| {
            (
                a * DEG,
                Derivatives {
                    cl_p0: clp0,
                    cl_pbeta,
                    cl_pp,
                    ..case.derivatives
                },
            )
        })
        .collect();
    let m = PolynomialAero::new(&table(&rows), case.reference.span, case.reference.area).unwrap();
    (case, m)
}

fn grid(from_deg: f64, to_deg: f64, step_deg: f64) -> Vec<f64> {
    let n = ((to_deg - from_deg) / step_deg).round() as usize;
    (0..=n).map(|i| (from_deg + i as f64 * step_deg) * DEG).collect()
}

/// Root tolerance: Brent stops at a 1e-10 rad bracket; C_lp0 itself carries the recipe's
/// rounding (≤ 16ε/h ≈ 4e-11 for h = 1e-4), which moves the root by that over |dC_lp0/dα|.
fn root_tolerance(dclp0_dalpha: f64) -> f64 {
    1e-10 + 16.0 * f64::EPSILON / 1e-4 / dclp0_dalpha.abs()
}

#[test]
fn one_dof_onset_is_the_root_of_the_roll_damping() {
    // C_lp0 = k(α − 20°), k = 0.5 per rad, exactly linear on the two-row table.
    let k = 0.5;
    let (case, m) = roll_damping_oracle(&[(5.0, k * (5.0 - 20.0) * DEG), (60.0, k * 40.0 * DEG)], -0.3, -1.0);
    let report = onset_alpha(
        &m,
        &case.flight,
        &case.mass,
        &grid(10.0, 45.0, 1.5),
        &OnsetOptions::default(),
    )
    .unwrap();
    assert_eq!(report.onsets.len(), 1);
    assert!(report.paper_onsets.is_empty());
    let o = report.onsets[0];
    assert_eq!(o.criterion, OnsetCriterion::RollDamping);
    assert!(
        (o.alpha - 20.0 * DEG).abs() <= root_tolerance(k),
        "{}",
        o.alpha.to_degrees()
    );
    assert!(o.unstable_above);
    // D_c = s C_lpβ + (Ωb/V) C_lpp < 0 at 20°: supercritical, and dA/dα = −(3π/4) k / D_c.
    assert_eq!(o.criticality, Criticality::Supercritical);
    let mut at = case;
    at.flight.alpha_s = o.alpha;
    let f = &at.flight;
    let s = f.alpha_s.sin();
    let (cl_beta, cl_pbeta, cl_pp) = (-0.1, -0.3, -1.0);
    let omega = (-f.dynamic_pressure() * at.reference.area * at.reference.span / at.mass.ixx * s * cl_beta).sqrt();
    let dc = s * cl_pbeta + omega * at.reference.span / f.speed * cl_pp;
    // Ω and D_c from the same secant/zero-rate recipe: rounding ≈ 1e-10 relative.
    assert!((o.omega / omega - 1.0).abs() < 1e-9);
    assert!(
        (o.nonlinear_damping / dc - 1.0).abs() < 1e-8,
        "{} vs {dc}",
        o.nonlinear_damping
    );
    let slope = -0.75 * PI * k / dc;
    // dC_lp0/dα from a ±1e-4 rad central difference of an exactly linear function: rounding
    // 4e-11/1e-4 relative to k = 0.5, i.e. ≈ 1e-6.
    assert!((o.amplitude_slope.unwrap() / slope - 1.0).abs() < 2e-6);
}

#[test]
fn two_crossings_and_the_subcritical_label() {
    // C_lp0 rises through 0 at 20° and falls through 0 at 40°; destabilizing C_lpβ > 0 and
    // no rate term: D_c = s C_lpβ > 0, subcritical at both.
    let (case, m) = roll_damping_oracle(&[(10.0, -0.05), (30.0, 0.05), (50.0, -0.05)], 0.3, 0.0);
    let report = onset_alpha(
        &m,
        &case.flight,
        &case.mass,
        &grid(12.0, 48.0, 2.5),
        &OnsetOptions::default(),
    )
    .unwrap();
    assert_eq!(report.onsets.len(), 2);
    let k = 0.1 / (20.0 * DEG);
    for (o, (want, up)) in report.onsets.iter().zip([(20.0, true), (40.0, false)]) {
        assert!(
            (o.alpha - want * DEG).abs() <= root_tolerance(k),
            "{}",
            o.alpha.to_degrees()
        );
        assert_eq!(o.unstable_above, up);
        assert_eq!(o.criticality, Criticality::Subcritical);
    }
    assert_eq!(report.samples.len(), 15);
}

/// Set A with C_lp0 = k(α − 25°) and the nonlinear slopes removed (the linear problem), θ = α
/// as in set A. With k = −0.2 the gravity-driven instability of set A is damped out above
/// ≈ 39° (the 4×4 pair's real part falls from +1.0 at 20° to −0.24 at 45°).
fn set_a_at(alpha: f64, k: f64) -> Case {
    let mut c = delta76_30fps();
    c.flight.alpha_s = alpha;
    c.flight.theta = alpha;
    c.derivatives.cl_p0 = k * (alpha - 25.0 * DEG);
    c.derivatives.cl_pbeta = 0.0;
    c.derivatives.cl_pp = 0.0;
    c.derivatives.cn_pbeta = 0.0;
    c.derivatives.cn_pp = 0.0;
    c
}

fn sigma(c: &Case) -> f64 {
    lateral_matrix(&BarredDerivatives::from_case(c))
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.im > 0.0)
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn three_dof_onset_is_the_eigenvalue_crossing() {
    let k = -0.2;
    let base = delta76_30fps();
    let rows: Vec<(f64, Derivatives)> = [5.0, 60.0]
        .iter()
        .map(|&a| {
            let mut d = set_a_at(a * DEG, k).derivatives;
            // The oracle carries set A's nonlinear slopes for the criticality label.
            d.cl_pbeta = base.derivatives.cl_pbeta;
            d.cl_pp = base.derivatives.cl_pp;
            d.cn_pbeta = base.derivatives.cn_pbeta;
            d.cn_pp = base.derivatives.cn_pp;
            (a * DEG, d)
        })
        .collect();
    let m = PolynomialAero::new(&table(&rows), base.reference.span, base.reference.area).unwrap();
    let opts = OnsetOptions {
        dof: Dof::Three,
        ..Default::default()
    };
    let report = onset_alpha(&m, &base.flight, &base.mass, &grid(10.0, 50.0, 2.0), &opts).unwrap();
    // Independent bisection on the 4×4 matrix of the exact case.
    let (mut lo, mut hi) = (30.0 * DEG, 50.0 * DEG);
    assert!(sigma(&set_a_at(lo, k)) > 0.0 && sigma(&set_a_at(hi, k)) < 0.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if sigma(&set_a_at(mid, k)) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    assert_eq!(report.onsets.len(), 1, "{:?}", report.samples);
    let o = report.onsets[0];
    assert_eq!(o.criterion, OnsetCriterion::LateralEigenvalues);
    assert!(!o.unstable_above);
    // The oracle's linear derivatives differ from the exact ones by the recipe's rounding
    // (≈ 1e-11 absolute); through dσ/dα = O(1) that moves the root by ≈ 1e-10 rad.
    assert!(
        (o.alpha - lo).abs() < 1e-9,
        "{} vs {}",
        o.alpha.to_degrees(),
        lo.to_degrees()
    );
    assert_ne!(o.criticality, Criticality::Undetermined);
    // The paper's onset (P_0 = 0) is a different angle (docs/theory.md §2.3): set A's yaw coupling moves it.
    assert_eq!(report.paper_onsets.len(), 1);
    let p = report.paper_onsets[0];
    assert_eq!(p.criterion, OnsetCriterion::PaperNetDamping);
    let b = BarredDerivatives::from_case(&set_a_at(p.alpha, k));
    let p0 = b.l.p0 - b.l.r / b.n.r * b.n.p0;
    assert!(p0.abs() < 1e-9 * b.l.p0.abs().max(b.l.r.abs()).max(1.0), "{p0}");
    assert!((p.alpha - o.alpha).abs() > 0.1 * DEG);
}

#[test]
fn bad_grids_are_rejected() {
    let (case, m) = roll_damping_oracle(&[(5.0, -0.1), (60.0, 0.1)], -0.3, -1.0);
    for g in [
        vec![20.0 * DEG],
        vec![20.0 * DEG, 10.0 * DEG],
        vec![0.0, 10.0 * DEG],
        vec![10.0 * DEG, 95.0 * DEG],
    ] {
        let e = onset_alpha(&m, &case.flight, &case.mass, &g, &OnsetOptions::default()).unwrap_err();
        assert!(
            matches!(
                e,
                SolverError::InvalidInput {
                    field: "onset.alpha_grid",
                    ..
                }
            ),
            "{e}"
        );
    }
}
