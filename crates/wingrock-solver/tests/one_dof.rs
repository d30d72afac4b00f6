//! The 1-DOF model: the paper's 3-DOF formulas reduce to Eq. 9 at G = sin α_s, H = 0, and
//! `predict` reproduces the docs/theory.md §4.1 numbers through `wingrock-asymptotic`.

use crate::common::*;
use std::f64::consts::PI;
use wingrock_asymptotic::{CycleStability, averaging, closed_form};
use wingrock_dynamics::simulate::{SimOptions, Verdict, simulate_roll};
use wingrock_dynamics::{BarredDerivatives, Case, Eq5Roll, Kinematics, MassProperties};
use wingrock_solver::paper3dof::*;
use wingrock_solver::{AMPLITUDE_MAX, Dof, Method, Outcome, PredictOptions, cubic_solutions, fixed_point, predict};

/// Eq. 19 at G = sin α_s, H = 0 with I_xz = 0 is Eq. 9 term by term (Ī = 1, L̄_X = L_X): the
/// only differences are rounding, a few ulps.
const SAME_FORMULA_TOL: f64 = 1e-13;

/// The docs/theory.md §4.1 model as a 3-DOF case with no yaw or side-force coupling: I_xz = 0,
/// C_n = 0 except C_nr (Eq. 22 needs N̄_r ≠ 0), C_Y = 0.
fn delta80_as_3dof() -> Case {
    let mut c = delta80_1dof();
    c.mass = MassProperties {
        mass: 0.05,
        ixx: 2.7e-4,
        izz: 1.0e-3,
        ixz: 0.0,
    };
    c.derivatives.cn_r = -0.3;
    c
}

#[test]
fn paper_3dof_formulas_reduce_to_eq9_at_g_sin_alpha_h_zero() {
    let case = delta80_as_3dof();
    let b = BarredDerivatives::from_case(&case);
    let s = case.flight.alpha_s.sin();
    let roll = Eq5Roll::from_case(&case, Kinematics::Paper);
    let omega_eq7 = closed_form::omega(&roll).unwrap();
    let a_eq9 = closed_form::amplitude(&roll).unwrap();

    let omega = omega_squared_eq20(&b, s).sqrt();
    assert!(
        rel(omega, omega_eq7).abs() < SAME_FORMULA_TOL,
        "Eq. 20 {omega} vs Eq. 7 {omega_eq7}"
    );
    let a = amplitude_eq19(&b, s, 0.0, omega);
    assert!(rel(a, a_eq9).abs() < SAME_FORMULA_TOL, "Eq. 19 {a} vs Eq. 9 {a_eq9}");
    // Eq. 19's g/f/h form: with I_xz = 0 and C_n = 0, g = 1, f = 0.
    assert!(rel(amplitude_eq19_gfh(&case, s, omega), a_eq9).abs() < SAME_FORMULA_TOL);

    // With C_Yp = 0 and no yaw moments, Eq. 21 gives G = sin α_s and Eq. 22 gives H = 0, so the
    // fixed point and the cubic must land on Eq. 9 (the cubic's spurious root d(Ω) = 0 is
    // rejected: here it factors as (cΩ² − K₀) d(Ω)).
    let fp = fixed_point(&b, s, FIXED_POINT_MAX_ITERATIONS).unwrap();
    assert_eq!(fp.h, 0.0);
    assert!(rel(fp.g, s).abs() < SAME_FORMULA_TOL);
    assert!(rel(fp.amplitude, a_eq9).abs() < SAME_FORMULA_TOL);
    let roots = cubic_solutions(&b).unwrap();
    assert_eq!(roots.len(), 1);
    assert!(rel(roots[0].amplitude, a_eq9).abs() < SAME_FORMULA_TOL);
    assert!(rel(roots[0].omega, omega_eq7).abs() < SAME_FORMULA_TOL);
    // Stability: P_0 = L_p0 > 0 here, as in Eq. 9's F'(A) = -L_p0/2.
    assert!(roots[0].stable());
    assert!(rel(roots[0].growth_rate(), -0.5 * roll.l_p0).abs() < SAME_FORMULA_TOL);
}

#[test]
fn hb1_reduces_to_eq9_when_the_3dof_model_is_the_1dof_one() {
    // No side force, no gravity, no yaw moments but yaw damping, I_xz = 0, C_Yp = 0: Eq. 12
    // gives β = sin α_s φ exactly (Eq. 4), the yaw stays at rest, and HB1's roll balance is
    // the averaged Eq. 5, so A and Ω are Eq. 9 and Eq. 7 to the Newton tolerance.
    let mut case = delta80_as_3dof();
    case.flight.gravity = 0.0;
    let roll = Eq5Roll::from_case(&case, Kinematics::Paper);
    let bt = closed_form::limit_cycle(&roll).unwrap();
    let opts = PredictOptions {
        dof: Dof::Three,
        method: Method::HarmonicBalance,
        kinematics: Kinematics::Paper,
    };
    let p = predict(&case, &opts).unwrap();
    let c = &p.outcome.cycles()[0];
    // Newton stops at a scaled residual of 1e-12. Ω inherits that; A is set by the quadrature
    // balance, whose slope in A is the small nonlinear damping (4/3π)D/Ω ~ ε/A with
    // ε = L_p0/Ω ≈ 0.02, so A is good to ~1e-12/ε ≈ 5e-11: assert 1e-9.
    assert!(
        rel(c.amplitude, bt.amplitude).abs() < 1e-9,
        "{} vs {}",
        c.amplitude,
        bt.amplitude
    );
    assert!(rel(c.omega, bt.omega).abs() < 1e-10);
    assert!(rel(c.g, case.flight.alpha_s.sin()).abs() < 1e-10);
    assert!(c.beta_phase.abs() < 1e-10 && c.h < 1e-10);
    // The amplitude equation's slope is Eq. 9's F'(A) = −L_p0/2 (docs/theory.md §2.2): the equivalent-
    // linear σ(A) is exactly the averaged rate (see the harmonic_balance module docs); its
    // slope comes from finite differences, good to ~1e-8.
    assert!(
        rel(c.growth_rate, bt.growth_rate).abs() < 1e-6,
        "{} vs {}",
        c.growth_rate,
        bt.growth_rate
    );
}

fn one_dof(kinematics: Kinematics) -> PredictOptions {
    PredictOptions {
        dof: Dof::One,
        method: Method::Paper,
        kinematics,
    }
}

#[test]
fn predict_reproduces_spec_4_1() {
    let p = predict(&delta80_1dof(), &one_dof(Kinematics::Paper)).unwrap();
    let Outcome::LimitCycles(c) = &p.outcome else {
        panic!("{:?}", p.outcome)
    };
    assert_eq!(c.len(), 1);
    // Eq. 7 from first principles, then the docs/theory.md §4.1 print: Ω = 5.8493 rad/s (its last digit
    // is truncated: Ω = 5.84935…), A = 0.61598 rad, P = 1.0742 s.
    let case = delta80_1dof();
    let f = &case.flight;
    let omega = (-f.dynamic_pressure() * case.reference.area * case.reference.span / case.mass.ixx
        * f.alpha_s.sin()
        * case.derivatives.cl_beta)
        .sqrt();
    assert!(rel(c[0].omega, omega).abs() < 1e-14);
    assert!((c[0].omega - 5.8493).abs() < 1e-4, "{}", c[0].omega);
    assert!((c[0].amplitude - 0.61598).abs() < 5e-6, "{}", c[0].amplitude);
    assert!((c[0].period - 1.0742).abs() < 5e-5);
    assert!(c[0].stable);
    assert_eq!((c[0].g, c[0].h), (delta80_1dof().flight.alpha_s.sin(), 0.0));
    // Onset: λ = L_p0/2 ± i(Ω² − L_p0²/4)^½ about the origin; L_p0 = 0.1207 s⁻¹ (docs/theory.md §4.1).
    let onset = p.onset.unwrap();
    assert!(!onset.origin_stable);
    let (re, im) = onset.eigenvalues[0];
    assert!((re - 0.1207 / 2.0).abs() < 5e-5, "{re}");
    assert!((im - 5.8493).abs() < 1e-3, "{im}");
}

#[test]
fn threshold_cycle_is_unstable_and_exact() {
    // docs/theory.md §4.1: C_lp0 = −0.02, C_lpβ = +0.3, C_lpp = 0 give an unstable cycle at A = π/10.
    let mut case = delta80_1dof();
    case.derivatives.cl_p0 = -0.02;
    case.derivatives.cl_pbeta = 0.3;
    case.derivatives.cl_pp = 0.0;
    let p = predict(&case, &one_dof(Kinematics::Paper)).unwrap();
    let c = &p.outcome.cycles()[0];
    // A = (3π/4)(0.02)/(0.5 · 0.3) = π/10 exactly; rounding only.
    assert!(rel(c.amplitude, PI / 10.0).abs() < 1e-14);
    assert!(!c.stable);
    assert!(c.growth_rate > 0.0);
    assert!(p.onset.unwrap().origin_stable);
}

#[test]
fn decay_case_reports_a_not_positive() {
    let mut case = delta80_1dof();
    case.derivatives.cl_p0 = -0.05;
    let p = predict(&case, &one_dof(Kinematics::Paper)).unwrap();
    let Outcome::NoLimitCycle { reason } = &p.outcome else {
        panic!()
    };
    assert!(reason.to_string().starts_with("A <= 0 (A = -"), "{reason}");
}

/// docs/theory.md §4.1: first-order averaging against the exact limit cycle of Eq. 5 is within 0.05% in
/// amplitude and period for ε = L_p0/Ω ≤ 0.1 (here ε ≈ 0.02). (That bound is for Eq. 5's
/// linear stiffness; the exact kinematics add a softening stiffness, whose second-order error
/// the bound does not cover, so that case is checked against the averaging code itself.)
const AVERAGING_VS_SIMULATION: f64 = 5e-4;

#[test]
fn offset_uses_averaging_and_matches_the_simulation() {
    let mut case = delta80_1dof();
    case.derivatives.cl0 = 0.002;
    let p = predict(&case, &one_dof(Kinematics::Paper)).unwrap();
    let cycles = p.outcome.cycles();
    assert_eq!(cycles.len(), 1);
    let c = &cycles[0];
    assert!(c.stable);
    // Linear stiffness: the centre is φ_eq = −L_0/(s L_β) to the averaging balance tolerance.
    let phi_eq = -case.derivatives.cl0 / (case.flight.alpha_s.sin() * case.derivatives.cl_beta);
    assert!((c.phi_mean - phi_eq).abs() < 1e-9, "{} vs {phi_eq}", c.phi_mean);
    let roll = Eq5Roll::from_case(&case, Kinematics::Paper);
    let m = simulate_roll(&roll, c.phi_mean + 0.05, 0.0, &SimOptions::default()).unwrap();
    assert_eq!(m.verdict, Verdict::LimitCycle);
    assert!(m.settled);
    let da = rel(m.amplitude_first_harmonic, c.amplitude);
    let dt = rel(m.period.unwrap(), c.period);
    assert!(da.abs() < AVERAGING_VS_SIMULATION, "amplitude {da:e}");
    assert!(dt.abs() < AVERAGING_VS_SIMULATION, "period {dt:e}");
    assert!((m.phi_mean - c.phi_mean).abs() < AVERAGING_VS_SIMULATION * c.amplitude);
    // The onset is about φ_eq, where |β| = s|φ_eq| adds s L_pβ |φ_eq| to the damping.
    let onset = p.onset.unwrap();
    let damping = roll.l_p0 + roll.sin_alpha * roll.l_pbeta * phi_eq.abs();
    assert!((onset.eigenvalues[0].0 - 0.5 * damping).abs() < 1e-6 * damping.abs());
}

#[test]
fn exact_kinematics_are_the_averaging_codes_cycles() {
    let case = delta80_1dof();
    let p = predict(&case, &one_dof(Kinematics::Exact)).unwrap();
    let roll = Eq5Roll::from_case(&case, Kinematics::Exact);
    let expected = averaging::limit_cycles(&roll, AMPLITUDE_MAX).unwrap();
    let got = p.outcome.cycles();
    assert_eq!(got.len(), expected.len());
    for (c, e) in got.iter().zip(&expected) {
        assert_eq!(
            (c.amplitude, c.omega, c.growth_rate),
            (e.amplitude, e.omega, e.growth_rate)
        );
        assert_eq!(c.stable, e.stability == CycleStability::Stable);
    }
}
