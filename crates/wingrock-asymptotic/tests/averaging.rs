//! Quadrature averaging (docs/theory.md §2.1) against the closed form (Eq. 5, L_0 = 0), against analytic
//! averages (Eq. 5 with an offset, the polynomial models with amplitude-dependent frequency and
//! two cycles), the mirror symmetries, and its error reporting.

use crate::common::{delta80_with, rel};
use std::f64::consts::{FRAC_PI_2, PI};
use wingrock_asymptotic::averaging::{averaged_rates, limit_cycles, offset_equilibrium};
use wingrock_asymptotic::closed_form::{CycleStability, amplitude_rate, limit_cycle};
use wingrock_asymptotic::error::AsymptoticError;
use wingrock_dynamics::{Eq5Roll, Kinematics, PolynomialRoll, RollModel};

/// The mirror image −F(−φ, −φ̇) of a roll model.
pub struct Mirror<M>(pub M);

impl<M: RollModel> RollModel for Mirror<M> {
    fn phi_ddot(&self, phi: f64, phi_dot: f64) -> f64 {
        -self.0.phi_ddot(-phi, -phi_dot)
    }
}

/// Bisection root of `f` on [lo, hi] to 1e-15 relative (an independent solver for the
/// analytic references).
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let f_lo = f(lo);
    assert!(f_lo * f(hi) < 0.0, "no bracket");
    while hi - lo > 1e-15 * hi {
        let mid = 0.5 * (lo + hi);
        if (f(mid) > 0.0) == (f_lo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn eq5(cl0: f64, cl_p0: f64, cl_pbeta: f64, cl_pp: f64) -> Eq5Roll {
    Eq5Roll::from_case(&delta80_with(cl0, -0.1, cl_p0, cl_pbeta, cl_pp), Kinematics::Paper)
}

/// Closed form (Eqs. 7–9) against quadrature averaging, stable and unstable cycles.
///
/// docs/theory.md §2.1 reports agreement "to 1e-9 rad (machine precision)". The error budget here: the
/// quadrature is exact to rounding (16 nodes per quarter, integrand piecewise trigonometric
/// polynomial), Brent stops at 4 ulp, and the rounding noise δ of ȧ/a moves the root by
/// δ/|d(ȧ/a)/da| = δ/(|L_p0|/(2A)); with δ ≈ 1e-16 (|L_p0| + |sL_pβ|A + |2ΩL_pp|A) that is
/// ≈ 1e-15 A (1 + (|sL_pβ| + |2ΩL_pp|)/|D|). So the expected error is ~1e-15 rad; 1e-9 rad is
/// the verified bound of docs/theory.md §2.1 and leaves room for a cancellation ratio (|sL_pβ| + |2ΩL_pp|)/|D|
/// up to ~1e5 in other derivative sets. The measured errors are printed.
#[test]
fn closed_form_equals_quadrature() {
    let sets = [
        (0.05, -0.3, -1.0), // docs/theory.md §4.1, stable
        (-0.02, 0.3, 0.0),  // docs/theory.md §4.1 threshold, unstable
        (0.05, -0.3, 0.0),  // pure |β|
        (0.05, 0.0, -4.0),  // pure |p|
        (-0.01, 0.1, 0.5),  // unstable, mixed
        (0.02, -0.6, 2.0),  // stable with opposing nonlinear terms
    ];
    for (cl_p0, cl_pbeta, cl_pp) in sets {
        let m = eq5(0.0, cl_p0, cl_pbeta, cl_pp);
        let bt = limit_cycle(&m).unwrap();
        let cycles = limit_cycles(&m, FRAC_PI_2).unwrap();
        assert_eq!(cycles.len(), 1, "{cycles:?}");
        let c = cycles[0];
        println!(
            "closed form vs quadrature (C_lp0 {cl_p0}, C_lpb {cl_pbeta}, C_lpp {cl_pp}): dA = {:.1e} rad, dOmega/Omega = {:.1e}, dF'/F' = {:.1e}",
            c.amplitude - bt.amplitude,
            rel(c.omega, bt.omega),
            rel(c.growth_rate, bt.growth_rate)
        );
        assert!((c.amplitude - bt.amplitude).abs() < 1e-9);
        // ω² = −sL_β comes out of the ω² projection exactly up to quadrature rounding.
        assert!(rel(c.omega, bt.omega) < 1e-12);
        assert!(rel(c.period, bt.period) < 1e-12);
        // docs/theory.md §2.1: "the slope equals −L_p0/2 to 1e-6".
        assert!(rel(c.growth_rate, -0.5 * m.l_p0) < 1e-6);
        assert_eq!(c.stability, bt.stability);
        // Symmetric model: the equilibrium is exactly 0 and the mean balance stays at rounding.
        assert_eq!(c.phi_eq, 0.0);
        assert!(c.phi_mean.abs() < 1e-14);
    }
}

/// The averaged amplitude rate equals the closed form ȧ = (a/2)[L_p0 + (4a/3π)D] at any
/// amplitude (not only at the root); quadrature rounding ≈ 1e-16 of the terms, 1e-12 relative.
#[test]
fn averaged_rate_equals_closed_form_rate() {
    let m = eq5(0.0, 0.05, -0.3, -1.0);
    for a in [1e-5, 0.01, 0.3, 0.61, 1.2] {
        let rates = averaged_rates(&m, a).unwrap();
        let exact = amplitude_rate(&m, a).unwrap();
        let scale = 0.5 * a * m.l_p0.abs();
        assert!((rates.amplitude_rate - exact).abs() < 1e-12 * scale, "a = {a}");
        assert!(rel(rates.omega, (-m.sin_alpha * m.l_beta).sqrt()) < 1e-12);
    }
}

/// J(c) = ∫₀^{2π} |cos θ − c| sin²θ dθ for |c| < 1 in closed form: with θ* = arccos c and
/// I(θ) = sin³θ/3 − c(θ/2 − sin 2θ/4), J = 4 I(θ*) + cπ. (J(0) = 4/3, J(−1) = π.)
fn j_offset(c: f64) -> f64 {
    if c.abs() >= 1.0 {
        return c.abs() * PI;
    }
    let t = c.acos();
    let i = t.sin().powi(3) / 3.0 - c * (0.5 * t - 0.25 * (2.0 * t).sin());
    4.0 * i + c * PI
}

/// Eq. 5 with C_l0 ≠ 0 (docs/theory.md §2.2 last bullet): φ_eq = −L_0/(sL_β), and with x = φ − φ_eq,
/// |φ| = a|cos θ − c|, c = −φ_eq/a, so ȧ/a = L_p0/2 + sL_pβ a J(c)/(2π) + (4/3π)L_pp Ω a.
/// The quadrature root must equal the root of this analytic average; both are rounding-limited
/// (the J integrand is split at θ*, where the kink is), so 1e-12 relative.
#[test]
fn offset_equilibrium_cycle_matches_analytic_average() {
    for cl0 in [0.002, -0.002, 0.005] {
        let m = eq5(cl0, 0.05, -0.3, -1.0);
        let phi_eq_exact = -m.l0 / (m.sin_alpha * m.l_beta);
        let phi_eq = offset_equilibrium(&m).unwrap();
        assert!(rel(phi_eq, phi_eq_exact) < 1e-14, "{phi_eq} vs {phi_eq_exact}");

        let om = (-m.sin_alpha * m.l_beta).sqrt();
        let ratio = |a: f64| {
            0.5 * m.l_p0
                + m.sin_alpha * m.l_pbeta * a * j_offset(-phi_eq_exact / a) / (2.0 * PI)
                + 4.0 / (3.0 * PI) * m.l_pp * om * a
        };
        let a_ref = bisect(ratio, 0.01, FRAC_PI_2);
        let cycles = limit_cycles(&m, FRAC_PI_2).unwrap();
        assert_eq!(cycles.len(), 1);
        let c = cycles[0];
        assert!(rel(c.amplitude, a_ref) < 1e-12, "{} vs {a_ref}", c.amplitude);
        assert!(rel(c.phi_eq, phi_eq_exact) < 1e-14);
        // Linear restoring moment: the mean balance is the static equilibrium.
        assert!(rel(c.phi_mean, phi_eq_exact) < 1e-12);
        assert!(rel(c.omega, om) < 1e-12);
        assert_eq!(c.stability, CycleStability::Stable);
        // The offset changes the amplitude (|φ| is larger on one side), away from Eq. 9.
        let bt = limit_cycle(&eq5(0.0, 0.05, -0.3, -1.0)).unwrap();
        assert!(c.amplitude < bt.amplitude);
    }
}

/// Mirror symmetry: C_l0 → −C_l0 is the mirror image of Eq. 5, so φ_eq → −φ_eq and the
/// amplitude is unchanged; the explicit mirror wrapper gives the same. Differences are rounding
/// in different orders: 1e-12 relative.
#[test]
fn mirror_symmetry_of_offset() {
    let m = eq5(0.004, 0.05, -0.3, -1.0);
    let flipped = eq5(-0.004, 0.05, -0.3, -1.0);
    let a = limit_cycles(&m, FRAC_PI_2).unwrap()[0];
    let b = limit_cycles(&flipped, FRAC_PI_2).unwrap()[0];
    let c = limit_cycles(&Mirror(m), FRAC_PI_2).unwrap()[0];
    for other in [b, c] {
        assert!(rel(other.amplitude, a.amplitude) < 1e-12);
        assert!(rel(other.phi_eq, -a.phi_eq) < 1e-12);
        assert!(rel(other.omega, a.omega) < 1e-12);
    }
}

/// Van der Pol with hardening (φ̈ = −φ + μ(1 − φ²)φ̇ − kφ³): the averaged amplitude is exactly 2
/// and the equivalent-linearisation frequency ω² = 1 + (3/4)k A² = 1 + 3k.
#[test]
fn van_der_pol_duffing() {
    let model = PolynomialRoll {
        phi: -1.0,
        phi_dot: 0.1,
        phi2_phidot: -0.1,
        phi3: -0.2,
        ..Default::default()
    };
    let cycles = limit_cycles(&model, PI).unwrap();
    assert_eq!(cycles.len(), 1);
    let c = cycles[0];
    assert!((c.amplitude - 2.0).abs() < 1e-12, "A = {}", c.amplitude);
    assert!(rel(c.omega, (1.0_f64 + 3.0 * 0.2).sqrt()) < 1e-12);
    assert_eq!(c.stability, CycleStability::Stable);
    // ȧ = (μa/2)(1 − a²/4): F'(2) = −μ.
    assert!(rel(c.growth_rate, -0.1) < 1e-6);
}

/// The averages of the polynomial model, from ∫cos⁴ = 3π/4, ∫cos²sin² = π/4,
/// ∫|cos| sin² = 4/3 and ∫|sin|³ = 8/3 over one cycle (the damping terms have no cosine
/// projection, the stiffness terms no sine projection):
/// ω²(a) = (−a₁ − ¾a₃a²)/(1 + ¼a₇a²) and
/// ȧ/a = a₂/2 + (2/3π)a₄a + (4/3π)a₅aω(a) + a₆a²/8.
fn polynomial_ratio(p: &PolynomialRoll, a: f64) -> (f64, f64) {
    let w2 = (-p.phi - 0.75 * p.phi3 * a * a) / (1.0 + 0.25 * p.phi_phidot2 * a * a);
    let om = w2.sqrt();
    let r = 0.5 * p.phi_dot
        + 2.0 / (3.0 * PI) * p.absphi_phidot * a
        + 4.0 / (3.0 * PI) * p.absphidot_phidot * a * om
        + p.phi2_phidot * a * a / 8.0;
    (r, om)
}

/// Two limit cycles (inner unstable, outer stable) of a polynomial model with a hardening cubic
/// and φφ̇² stiffness, so ω depends on a and enters ȧ through the |φ̇|φ̇ term (the implicit
/// fixed point of docs/theory.md §2.1). Both roots against the analytic average, 1e-11 relative (the ω
/// balance is solved to 1e-12 relative and enters A with a factor ≤ 1).
#[test]
fn polynomial_two_cycles_with_amplitude_dependent_frequency() {
    let model = PolynomialRoll {
        phi: -4.0,
        phi_dot: -0.05,
        phi3: -1.0,
        absphi_phidot: 0.5,
        absphidot_phidot: -0.02,
        phi2_phidot: -0.4,
        phi_phidot2: 0.1,
    };
    let cycles = limit_cycles(&model, PI).unwrap();
    assert_eq!(cycles.len(), 2, "{cycles:?}");
    let ratio = |a: f64| polynomial_ratio(&model, a).0;
    let inner = bisect(ratio, 0.05, 0.8);
    let outer = bisect(ratio, 0.8, PI);
    for (c, a_ref) in cycles.iter().zip([inner, outer]) {
        assert!(rel(c.amplitude, a_ref) < 1e-11, "{} vs {a_ref}", c.amplitude);
        assert!(rel(c.omega, polynomial_ratio(&model, a_ref).1) < 1e-11);
        assert!(c.phi_mean.abs() < 1e-14);
    }
    assert_eq!(cycles[0].stability, CycleStability::Unstable);
    assert_eq!(cycles[1].stability, CycleStability::Stable);
    assert!(cycles[0].growth_rate > 0.0 && cycles[1].growth_rate < 0.0);
    assert!(cycles[0].omega != cycles[1].omega);
}

/// Exact kinematics: sin β = s sin φ softens the restoring moment, so ω(A) < Ω and the cycle is
/// still found (no closed form). With an offset, the cycle centre drifts from φ_eq with the
/// amplitude because the restoring moment is nonlinear (the mean balance).
#[test]
fn exact_kinematics_with_offset() {
    let case = delta80_with(0.003, -0.1, 0.05, -0.3, -1.0);
    let m = Eq5Roll::from_case(&case, Kinematics::Exact);
    let cycles = limit_cycles(&m, FRAC_PI_2).unwrap();
    assert_eq!(cycles.len(), 1);
    let c = cycles[0];
    let om = (-m.sin_alpha * m.l_beta).sqrt();
    assert!(c.omega < om);
    // F(φ_eq, 0) = 0 exactly to rounding.
    assert!(m.phi_ddot(c.phi_eq, 0.0).abs() < 1e-13 * m.l0.abs().max(1.0));
    // Softening: the restoring moment is weaker at large |φ|, so the centre moves further out.
    assert!(c.phi_mean.abs() > c.phi_eq.abs());
    assert!(c.phi_mean.signum() == c.phi_eq.signum());
}

/// Errors name the condition: bad a_max, no restoring stiffness, no equilibrium, a softening
/// cubic whose oscillation ceases to exist below a_max, a non-finite model.
#[test]
fn averaging_errors() {
    let m = eq5(0.0, 0.05, -0.3, -1.0);
    for a_max in [0.0, -1.0, 1e-7, f64::NAN, f64::INFINITY, 4.0] {
        assert!(
            matches!(
                limit_cycles(&m, a_max),
                Err(AsymptoticError::InvalidInput { field: "a_max", .. })
            ),
            "a_max = {a_max}"
        );
    }
    // C_lβ > 0: the origin is a saddle.
    let saddle = Eq5Roll::from_case(&delta80_with(0.0, 0.1, 0.05, -0.3, -1.0), Kinematics::Paper);
    assert!(
        matches!(limit_cycles(&saddle, 1.0), Err(AsymptoticError::OmegaSquaredNotPositive { omega_squared }) if omega_squared < 0.0)
    );
    // No stiffness and a constant moment: no equilibrium at all.
    let push = PolynomialRoll {
        phi_dot: 0.1,
        ..Default::default()
    };
    struct Offset(PolynomialRoll);
    impl RollModel for Offset {
        fn phi_ddot(&self, phi: f64, phi_dot: f64) -> f64 {
            1.0 + self.0.phi_ddot(phi, phi_dot)
        }
    }
    assert!(matches!(
        limit_cycles(&Offset(push), 1.0),
        Err(AsymptoticError::NoEquilibrium { .. })
    ));
    // Softening cubic φ̈ = −φ + φ³/2 + ...: ω²(a) = 1 − 3a²/8 vanishes at a = 1.633 < π.
    let soft = PolynomialRoll {
        phi: -1.0,
        phi3: 0.5,
        phi_dot: 0.01,
        phi2_phidot: -0.01,
        ..Default::default()
    };
    assert!(matches!(
        limit_cycles(&soft, PI),
        Err(AsymptoticError::EquivalentStiffnessNotPositive { .. })
    ));
    // Below the separatrix it works: A = 2 is beyond, so no cycle up to 1.5 rad.
    assert!(limit_cycles(&soft, 1.5).unwrap().is_empty());
    struct Broken;
    impl RollModel for Broken {
        fn phi_ddot(&self, phi: f64, _: f64) -> f64 {
            if phi.abs() > 0.5 { f64::NAN } else { -phi }
        }
    }
    assert!(matches!(
        limit_cycles(&Broken, 1.0),
        Err(AsymptoticError::NonFiniteModel { .. })
    ));
    // Decay everywhere: an empty list, not an error.
    assert!(
        limit_cycles(&eq5(0.0, -0.05, -0.3, -1.0), FRAC_PI_2)
            .unwrap()
            .is_empty()
    );
    // And the reference case's cycle is reported within (0, a_max] only.
    let bt = limit_cycle(&m).unwrap();
    assert!(limit_cycles(&m, 0.9 * bt.amplitude).unwrap().is_empty());
}
