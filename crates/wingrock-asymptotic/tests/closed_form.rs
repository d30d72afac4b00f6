//! Eqs. 7–9 and the docs/theory.md §2.2 table: the printed numbers of docs/theory.md §4.1, the two forms of Eq. 9,
//! the exact threshold amplitude, the four sign cases, the errors and the docs/theory.md §5.7 sensitivities.

use crate::common::{delta80, delta80_with, rel};
use std::f64::consts::PI;
use wingrock_asymptotic::closed_form::{
    BtRegime, CycleStability, amplitude, amplitude_from_case, amplitude_rate, amplitude_sensitivities, limit_cycle,
    limit_cycle_from_case, nonlinear_damping, omega, regime,
};
use wingrock_asymptotic::error::AsymptoticError;
use wingrock_dynamics::{Case, Eq5Roll, Kinematics};

fn model(case: &Case) -> Eq5Roll {
    Eq5Roll::from_case(case, Kinematics::Paper)
}

/// docs/theory.md §4.1 prints Ω = 5.8493 rad/s, P = 1.0742 s, A = 0.61598 rad = 35.29°, ε = 0.021 and
/// the dimensional derivatives; each must round to the printed digits.
#[test]
fn spec_4_1_printed_values() {
    let case = delta80();
    let m = model(&case);
    let cycle = limit_cycle(&m).unwrap();
    assert_eq!(format!("{:.4}", cycle.omega), "5.8493");
    assert_eq!(format!("{:.4}", cycle.period), "1.0742");
    assert_eq!(format!("{:.5}", cycle.amplitude), "0.61598");
    assert_eq!(format!("{:.2}", cycle.amplitude.to_degrees()), "35.29");
    assert_eq!(format!("{:.3}", cycle.epsilon), "0.021");
    assert_eq!(format!("{:.2}", m.l_beta), "-68.43");
    assert_eq!(format!("{:.4}", m.l_p0), "0.1207");
    assert_eq!(format!("{:.3}", m.l_pbeta), "-0.724");
    assert_eq!(format!("{:.5}", m.l_pp), "-0.00851");
    assert_eq!(cycle.stability, CycleStability::Stable);
    // F'(A) = -L_p0/2 is an identity of the closed form: exact up to the one rounding of the product.
    assert_eq!(cycle.growth_rate, -0.5 * m.l_p0);
    assert_eq!(regime(&m).unwrap(), BtRegime::SupercriticalWingRock);
}

/// docs/theory.md §1.2: the dimensional and nondimensional forms of Eq. 9 differ only by the positive
/// factor q̄Sb²/(2I_xxV), which cancels; they agree to rounding. Each side is a handful of
/// products and one square root (≤ ~10 roundings), so 1e-14 relative (≈ 45 ulp) is a bound.
#[test]
fn eq9_two_forms_agree() {
    for (cl_p0, cl_pbeta, cl_pp) in [
        (0.05, -0.3, -1.0),
        (0.05, -0.3, 0.0),
        (0.05, 0.0, -1.0),
        (-0.02, 0.3, 0.0),
        (-0.01, 0.1, 0.5),
    ] {
        let case = delta80_with(0.0, -0.1, cl_p0, cl_pbeta, cl_pp);
        let a_dim = amplitude(&model(&case)).unwrap();
        let a_nondim = amplitude_from_case(&case).unwrap();
        assert!(rel(a_dim, a_nondim) < 1e-14, "{a_dim} vs {a_nondim}");
        let cycle = limit_cycle_from_case(&case).unwrap();
        assert!(rel(cycle.amplitude, a_nondim) < 1e-14);
    }
}

/// docs/theory.md §4.1 unstable-cycle check: C_lp0 = −0.02, C_lpβ = +0.3, C_lpp = 0 give
/// A = (3π/4)(0.02)/(0.5·0.3) = π/10 exactly; only the rounding of a few operations (and of
/// sin 30° = 0.49999999999999994) separates the computed value from π/10, hence 1e-12.
#[test]
fn unstable_threshold_is_pi_over_ten() {
    let case = delta80_with(0.0, -0.1, -0.02, 0.3, 0.0);
    let m = model(&case);
    let cycle = limit_cycle(&m).unwrap();
    assert!((cycle.amplitude - PI / 10.0).abs() < 1e-12, "A = {}", cycle.amplitude);
    assert!((amplitude_from_case(&case).unwrap() - PI / 10.0).abs() < 1e-12);
    assert_eq!(cycle.stability, CycleStability::Unstable);
    assert!(cycle.growth_rate > 0.0);
    assert!(cycle.epsilon < 0.0);
    assert_eq!(regime(&m).unwrap(), BtRegime::SubcriticalThreshold);
}

/// docs/theory.md §2.2 table: the signs of (L_p0, D) decide the case; only the two mixed-sign cases have
/// a limit cycle, and the error of the other two names the case and carries A, L_p0 and D.
#[test]
fn four_case_table() {
    // (C_lp0, C_lpβ, C_lpp) with D ∝ s C_lpβ + (Ωb/V) C_lpp; C_lpp = 0 keeps the sign of D that of C_lpβ.
    let cases = [
        (0.05, -0.3, BtRegime::SupercriticalWingRock),
        (-0.05, 0.3, BtRegime::SubcriticalThreshold),
        (0.05, 0.3, BtRegime::Divergence),
        (-0.05, -0.3, BtRegime::Decay),
        (0.05, 0.0, BtRegime::Divergence),
        (-0.05, 0.0, BtRegime::Decay),
        (0.0, 0.3, BtRegime::Divergence),
        (0.0, -0.3, BtRegime::Decay),
        (0.0, 0.0, BtRegime::Neutral),
    ];
    for (cl_p0, cl_pbeta, expected) in cases {
        let case = delta80_with(0.0, -0.1, cl_p0, cl_pbeta, 0.0);
        let m = model(&case);
        assert_eq!(regime(&m).unwrap(), expected, "C_lp0 = {cl_p0}, C_lpb = {cl_pbeta}");
        let d = nonlinear_damping(&m).unwrap();
        match limit_cycle(&m) {
            Ok(cycle) => {
                assert!(expected.has_limit_cycle());
                let stable = expected == BtRegime::SupercriticalWingRock;
                assert_eq!(cycle.stability == CycleStability::Stable, stable);
                assert!(cycle.amplitude > 0.0);
            }
            Err(AsymptoticError::AmplitudeNotPositive {
                amplitude,
                l_p0,
                d: d_err,
                regime,
            }) => {
                assert!(!expected.has_limit_cycle());
                assert_eq!(regime, expected);
                assert_eq!((l_p0, d_err), (m.l_p0, d));
                assert!(amplitude.is_nan() || !(amplitude > 0.0 && amplitude.is_finite()));
            }
            Err(e) => panic!("unexpected error {e}"),
        }
        // The nondimensional form reports the same case.
        match amplitude_from_case(&case) {
            Ok(_) => assert!(expected.has_limit_cycle()),
            Err(AsymptoticError::AmplitudeNotPositive { regime, .. }) => assert_eq!(regime, expected),
            Err(e) => panic!("unexpected error {e}"),
        }
    }
}

/// Eq. 7: C_lβ ≥ 0 (no restoring moment) gives Ω² = −sL_β ≥ 0 reported with its value.
#[test]
fn omega_squared_not_positive() {
    for cl_beta in [0.1, 0.0] {
        let case = delta80_with(0.0, cl_beta, 0.05, -0.3, -1.0);
        let m = model(&case);
        let expected = -m.sin_alpha * m.l_beta;
        for err in [
            omega(&m).unwrap_err(),
            limit_cycle(&m).unwrap_err(),
            amplitude_from_case(&case).unwrap_err(),
        ] {
            match err {
                AsymptoticError::OmegaSquaredNotPositive { omega_squared } => {
                    assert!(omega_squared <= 0.0);
                    assert!((omega_squared - expected).abs() <= 1e-12 * expected.abs().max(1.0));
                }
                e => panic!("unexpected error {e}"),
            }
        }
    }
}

/// The closed form refuses what it does not model: L_0 ≠ 0, the exact kinematics, bad s and
/// non-finite coefficients, and invalid case fields (through the dynamics error).
#[test]
fn closed_form_domain() {
    let case = delta80_with(0.01, -0.1, 0.05, -0.3, -1.0);
    let m = model(&case);
    assert!(matches!(limit_cycle(&m), Err(AsymptoticError::OffsetNotSupported { l0 }) if l0 == m.l0));
    assert!(matches!(
        amplitude_from_case(&case),
        Err(AsymptoticError::OffsetNotSupported { .. })
    ));
    assert!(matches!(
        amplitude_sensitivities(&case),
        Err(AsymptoticError::OffsetNotSupported { .. })
    ));

    let exact = Eq5Roll::from_case(&delta80(), Kinematics::Exact);
    assert_eq!(limit_cycle(&exact), Err(AsymptoticError::KinematicsNotSupported));

    let mut bad = model(&delta80());
    bad.sin_alpha = 0.0;
    assert!(matches!(
        limit_cycle(&bad),
        Err(AsymptoticError::InvalidInput {
            field: "roll.sin_alpha",
            ..
        })
    ));
    let mut bad = model(&delta80());
    bad.l_pp = f64::NAN;
    assert!(matches!(
        limit_cycle(&bad),
        Err(AsymptoticError::InvalidInput { field: "roll.l_pp", .. })
    ));

    let mut bad_case = delta80();
    bad_case.mass.ixx = -1.0;
    assert!(matches!(
        limit_cycle_from_case(&bad_case),
        Err(AsymptoticError::Dynamics(_))
    ));
    let mut bad_case = delta80();
    bad_case.flight.alpha_s = 0.0;
    assert!(matches!(
        amplitude_from_case(&bad_case),
        Err(AsymptoticError::Dynamics(_))
    ));
}

/// docs/theory.md §2.2: ȧ = (a/2)[L_p0 + (4a/3π)D] vanishes at A, is positive below and negative above
/// for the stable cycle, and its slope at A is −L_p0/2.
#[test]
fn amplitude_rate_root_and_slope() {
    let m = model(&delta80());
    let cycle = limit_cycle(&m).unwrap();
    let a = cycle.amplitude;
    // |ȧ(A)| is the rounding of a difference of two terms of size |L_p0| A/2.
    assert!(amplitude_rate(&m, a).unwrap().abs() < 1e-15 * m.l_p0.abs() * a);
    assert!(amplitude_rate(&m, 0.5 * a).unwrap() > 0.0);
    assert!(amplitude_rate(&m, 1.5 * a).unwrap() < 0.0);
    // ȧ is quadratic in a, so the central difference is exact up to rounding
    // (≈ 1e-16 |L_p0| A / h with h = 1e-4 A: 1e-12 relative).
    let h = 1e-4 * a;
    let slope = (amplitude_rate(&m, a + h).unwrap() - amplitude_rate(&m, a - h).unwrap()) / (2.0 * h);
    assert!(rel(slope, cycle.growth_rate) < 1e-10);
    assert!(matches!(
        amplitude_rate(&m, -1.0),
        Err(AsymptoticError::InvalidInput { field: "a", .. })
    ));
}

/// Central difference of the closed-form amplitude with respect to one derivative.
fn fd(case: &Case, set: fn(&mut Case, f64), x0: f64, h: f64) -> f64 {
    let eval = |x: f64| {
        let mut c = *case;
        set(&mut c, x);
        amplitude_from_case(&c).unwrap()
    };
    (eval(x0 + h) - eval(x0 - h)) / (2.0 * h)
}

/// docs/theory.md §5.7 sensitivities against central finite differences. The central difference has the
/// error E(h) = c h² + O(h⁴); Richardson's FD(2h) − FD(h) = 3c h² estimates it, so the analytic
/// value must lie within |FD(2h) − FD(h)| (three times the estimated truncation error) plus the
/// rounding bound 4 ε_mach |A| / h of the difference quotient.
#[test]
fn sensitivities_match_finite_differences() {
    type Setter = fn(&mut Case, f64);
    for case in [
        delta80(),
        delta80_with(0.0, -0.1, -0.02, 0.3, 0.0),
        delta80_with(0.0, -0.2, 0.03, -0.1, -2.0),
    ] {
        let sens = amplitude_sensitivities(&case).unwrap();
        let d = case.derivatives;
        let checks: [(&str, f64, f64, Setter); 4] = [
            ("Cl_p0", sens.d_cl_p0, d.cl_p0, |c, x| c.derivatives.cl_p0 = x),
            ("Cl_pbeta", sens.d_cl_pbeta, d.cl_pbeta, |c, x| {
                c.derivatives.cl_pbeta = x
            }),
            ("Cl_pp", sens.d_cl_pp, d.cl_pp, |c, x| c.derivatives.cl_pp = x),
            ("Cl_beta", sens.d_cl_beta, d.cl_beta, |c, x| c.derivatives.cl_beta = x),
        ];
        assert_eq!(sens.amplitude, amplitude_from_case(&case).unwrap());
        for (name, analytic, x0, set) in checks {
            // A step of 1e-4 of the derivative's scale (0.1–1 here) keeps h² terms ~1e-8 relative.
            let h = 1e-4 * x0.abs().max(0.01);
            let (f1, f2) = (fd(&case, set, x0, h), fd(&case, set, x0, 2.0 * h));
            let tol = (f2 - f1).abs() + 4.0 * f64::EPSILON * sens.amplitude / h;
            assert!(
                (analytic - f1).abs() <= tol,
                "{name}: analytic {analytic}, FD {f1}, tol {tol}"
            );
        }
        // The docs/theory.md §5.7 identity ∂A/∂C_lp0 = A/C_lp0 (A is linear in C_lp0).
        assert!(rel(sens.d_cl_p0 * d.cl_p0, sens.amplitude) < 1e-15);
    }
}
