//! The paper's Eqs. 19–22 against their own algebra (docs/theory.md §2.4, §4.2): the exact cubic, the
//! fixed-point iteration and the dimensional g/f/h forms must agree. They are *not* compared with
//! a simulation (docs/theory.md §4.2: they drop terms of leading order).

use crate::common::*;
use std::f64::consts::PI;
use wingrock_dynamics::{BarredDerivatives, Case, MomentDerivatives};
use wingrock_solver::paper3dof::*;
use wingrock_solver::{NoLimitCycleReason, cubic_solutions, fixed_point};

/// docs/theory.md §4.2: the cubic, the fixed point and the g/f/h forms agree to 1e-10.
const ALGEBRA_TOL: f64 = 1e-10;

/// Every form of Eqs. 19–22 at one cubic root.
fn check_forms(case: &Case, s: &PaperSolution) {
    let b = BarredDerivatives::from_case(case);
    assert!(s.residual < ALGEBRA_TOL, "residual of Eqs. 19-22: {}", s.residual);
    // First forms.
    assert!(rel(amplitude_eq19(&b, s.g, s.h, s.omega), s.amplitude).abs() < ALGEBRA_TOL);
    assert!(rel(omega_squared_eq20(&b, s.g), s.omega * s.omega).abs() < ALGEBRA_TOL);
    assert!(rel(sideslip_ratio_eq21(&b, s.h), s.g).abs() < ALGEBRA_TOL);
    assert!(rel(yaw_ratio_eq22(&b, s.g, s.amplitude, s.omega), s.h).abs() < ALGEBRA_TOL);
    // Second (dimensional, g/f/h) forms; Eq. 19's is H-free.
    assert!(rel(amplitude_eq19_gfh(case, s.g, s.omega), s.amplitude).abs() < ALGEBRA_TOL);
    assert!(rel(omega_squared_eq20_dimensional(case, s.g), s.omega * s.omega).abs() < ALGEBRA_TOL);
    assert!(rel(sideslip_ratio_eq21_dimensional(case, s.h), s.g).abs() < ALGEBRA_TOL);
    assert!(rel(yaw_ratio_eq22_dimensional(case, s.g, s.amplitude, s.omega), s.h).abs() < ALGEBRA_TOL);
    // ρ = L̄_r/N̄_r = h cos α_s (docs/theory.md §1.3).
    let k = InertiaFactors::from_case(case);
    let cubic = CubicInOmega::new(&b).unwrap();
    assert!(rel(k.h * case.flight.alpha_s.cos(), cubic.rho).abs() < ALGEBRA_TOL);
}

#[test]
fn cubic_fixed_point_and_gfh_forms_agree_on_the_constructed_sets() {
    // Sets B and C have one admissible root each; the fixed point must find that root.
    for case in [delta76_300fps(), delta76_30fps_alpha35(), delta76_300fps_stable()] {
        let b = BarredDerivatives::from_case(&case);
        let roots = cubic_solutions(&b).expect("an admissible root");
        assert_eq!(roots.len(), 1);
        let r = roots[0];
        check_forms(&case, &r);
        let fp = fixed_point(&b, case.flight.alpha_s.sin(), FIXED_POINT_MAX_ITERATIONS).expect("converges");
        // docs/theory.md §2.4: 9–10 iterations on these sets; allow a generous cap but require it
        // to be an actual iteration.
        assert!(fp.iterations >= 2 && fp.iterations < 60, "{} iterations", fp.iterations);
        for (x, y) in [
            (fp.amplitude, r.amplitude),
            (fp.omega, r.omega),
            (fp.g, r.g),
            (fp.h, r.h),
        ] {
            assert!(rel(x, y).abs() < ALGEBRA_TOL, "fixed point {x} vs cubic {y}");
        }
        check_forms(&case, &fp);
        assert_eq!(fp.stable(), r.stable());
    }
}

#[test]
fn set_a_has_no_paper_wing_rock_and_the_fixed_point_agrees() {
    // The origin of set A is unstable (see the harmonic-balance tests), but P_0 < 0: the
    // paper's only candidate root has A < 0. The fixed point converges to the same root.
    let case = delta76_30fps();
    let b = BarredDerivatives::from_case(&case);
    let Err(NoLimitCycleReason::AmplitudeNotPositive { amplitude }) = cubic_solutions(&b) else {
        panic!("expected A <= 0")
    };
    assert!(amplitude < 0.0);
    let Err(NoLimitCycleReason::AmplitudeNotPositive { amplitude: a_fp }) =
        fixed_point(&b, case.flight.alpha_s.sin(), FIXED_POINT_MAX_ITERATIONS)
    else {
        panic!("expected A <= 0 from the fixed point too")
    };
    assert!(rel(a_fp, amplitude).abs() < ALGEBRA_TOL, "{a_fp} vs {amplitude}");
    let text = NoLimitCycleReason::AmplitudeNotPositive { amplitude }.to_string();
    assert!(text.starts_with("A <= 0 (A = -"), "{text}");
}

/// Barred derivatives built so that the cubic is $(\Omega-1)(\Omega-2)(\Omega-3)$: $c = 1$,
/// $P_\beta = 1$, $P_p = -3$, $K_0 = 1$, $qP_0\bar N_{p\beta} = -12$, $qP_0\bar N_{pp} = 6$
/// with $P_0 = q = 1$ ($\bar L_r = 0$, $\bar N_r = \bar Y_r = 1$). Then $d(\Omega) = \Omega - 6 < 0$
/// at all three roots and $A = 3\pi/(4\Omega(6 - \Omega)) > 0$: three stable cycles.
fn three_root_set() -> BarredDerivatives {
    BarredDerivatives {
        l: MomentDerivatives {
            x0: 0.0,
            beta: -1.0,
            p0: 1.0,
            pbeta: 1.0,
            pp: -3.0,
            r: 0.0,
        },
        n: MomentDerivatives {
            x0: 0.0,
            beta: 0.0,
            p0: 0.0,
            pbeta: -12.0,
            pp: 6.0,
            r: 1.0,
        },
        y0: 0.0,
        y_beta: 0.0,
        y_p: 1.0,
        y_r: 1.0,
        y_phi: 0.0,
    }
}

#[test]
fn three_admissible_roots_are_all_reported_sorted_by_amplitude() {
    let b = three_root_set();
    let roots = cubic_solutions(&b).expect("three roots");
    assert_eq!(roots.len(), 3);
    // Sorted by A: Ω = 3 (A = π/12), Ω = 2 (3π/32), Ω = 1 (3π/20).
    let expected = [(3.0, PI / 12.0), (2.0, 3.0 * PI / 32.0), (1.0, 3.0 * PI / 20.0)];
    for (r, (w, a)) in roots.iter().zip(expected) {
        // Simple, well-separated roots of a unit-scaled cubic: a few ulps.
        assert!((r.omega - w).abs() < 1e-13, "{} vs {w}", r.omega);
        assert!(rel(r.amplitude, a).abs() < 1e-13, "{} vs {a}", r.amplitude);
        assert!(rel(r.g, w * w).abs() < 1e-13);
        assert!(r.residual < ALGEBRA_TOL);
        assert!(r.stable(), "P_0 = 1 > 0");
    }
    // The fixed point can find at most one of them; if it converges it must be one of the three.
    if let Ok(fp) = fixed_point(&b, 1.0, FIXED_POINT_MAX_ITERATIONS) {
        assert!(roots.iter().any(|r| rel(fp.amplitude, r.amplitude).abs() < ALGEBRA_TOL));
    }
}

#[test]
fn spurious_root_of_d_is_rejected() {
    // With Ȳ_r = 0 (q = 0) the cubic factors as (cΩ² − K₀) d(Ω): the root of d is spurious.
    let mut b = three_root_set();
    b.y_r = 0.0;
    let cubic = CubicInOmega::new(&b).unwrap();
    let spurious = -2.0 * cubic.net_damping_pp / (cubic.c * cubic.net_damping_pbeta);
    assert!(cubic.value(spurious).abs() < 1e-12);
    let roots = cubic_solutions(&b).expect("the genuine root");
    assert_eq!(roots.len(), 1);
    // Genuine root: G = cΩ² = K₀ = Ȳ_p = 1, so Ω = 1.
    assert!((roots[0].omega - 1.0).abs() < 1e-13);
    assert!(roots.iter().all(|r| (r.omega - spurious).abs() > 1e-6));
}

#[test]
fn failure_reasons() {
    let mut b = three_root_set();
    b.n.r = 0.0;
    assert_eq!(cubic_solutions(&b), Err(NoLimitCycleReason::HUndefined));
    assert_eq!(fixed_point(&b, 1.0, 10), Err(NoLimitCycleReason::HUndefined));
    assert_eq!(NoLimitCycleReason::HUndefined.to_string().lines().count(), 1);
    assert!(
        NoLimitCycleReason::HUndefined
            .to_string()
            .starts_with("H undefined: N̄_r = 0")
    );

    let mut b = three_root_set();
    b.l.beta = 0.5;
    let Err(NoLimitCycleReason::OmegaSquaredNotPositive { omega_squared }) = cubic_solutions(&b) else {
        panic!("expected Omega^2 <= 0")
    };
    assert!(omega_squared <= 0.0);
    let Err(reason) = fixed_point(&b, 1.0, 10) else {
        panic!()
    };
    assert!(reason.to_string().starts_with("Omega^2 <= 0 ("), "{reason}");

    // A cap of one iteration cannot converge: the fixed point says so instead of returning a number.
    let b = BarredDerivatives::from_case(&delta76_300fps());
    let Err(NoLimitCycleReason::NotConverged { iterations, residual }) = fixed_point(&b, 0.4, 1) else {
        panic!("expected not converged")
    };
    assert_eq!(iterations, 1);
    assert!(residual > FIXED_POINT_TOLERANCE);
    let text = NoLimitCycleReason::NotConverged { iterations, residual }.to_string();
    assert!(
        text.starts_with("not converged after 1 iterations (residual "),
        "{text}"
    );

    // No nonlinear damping: no finite amplitude.
    let mut b = three_root_set();
    b.l.pbeta = 0.0;
    b.l.pp = 0.0;
    b.n.pbeta = 0.0;
    b.n.pp = 0.0;
    let Err(NoLimitCycleReason::NoAdmissibleRoot { detail, .. }) = cubic_solutions(&b) else {
        panic!()
    };
    assert!(detail.contains("P_beta = P_p = 0"));
}
