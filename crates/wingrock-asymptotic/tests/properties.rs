//! Property tests over random derivative sets: the closed form's existence conditions and
//! error reasons (docs/theory.md §2.2), its agreement with averaging, the mirror symmetries, and a
//! bounded time-domain confirmation (shooting).

use crate::averaging::Mirror;
use crate::common::{delta80_with, rel};
use crate::time_domain::tolerance;
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};
use wingrock_asymptotic::averaging::limit_cycles;
use wingrock_asymptotic::closed_form::{BtRegime, CycleStability, limit_cycle_from_case};
use wingrock_asymptotic::error::AsymptoticError;
use wingrock_dynamics::shooting::periodic_orbit_roll;
use wingrock_dynamics::{Case, Eq5Roll, Kinematics};

/// A case of the docs/theory.md §4.1 model at angle of attack `alpha_deg` with the given roll derivatives.
fn case(alpha_deg: f64, cl0: f64, cl_beta: f64, cl_p0: f64, cl_pbeta: f64, cl_pp: f64) -> Case {
    let mut c = delta80_with(cl0, cl_beta, cl_p0, cl_pbeta, cl_pp);
    c.flight.alpha_s = alpha_deg.to_radians();
    c
}

/// Independent evaluation of the existence conditions: Ω² and D_c = sC_lpβ + (Ωb/V)C_lpp.
fn conditions(c: &Case) -> (f64, f64) {
    let d = &c.derivatives;
    let s = c.flight.alpha_s.sin();
    let k = c.flight.dynamic_pressure() * c.reference.area * c.reference.span / c.mass.ixx;
    let omega_squared = -k * s * d.cl_beta;
    let dc = if omega_squared > 0.0 {
        s * d.cl_pbeta + omega_squared.sqrt() * c.reference.span / c.flight.speed * d.cl_pp
    } else {
        f64::NAN
    };
    (omega_squared, dc)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Over random sets (both signs of every derivative), Ok exactly when C_lβ < 0 and C_lp0, D
    /// have opposite signs; every Ok has finite A > 0, Ω > 0, P = 2π/Ω and the stability of
    /// the sign of C_lp0; every Err names the failed condition with the right case.
    #[test]
    fn closed_form_existence_conditions(
        alpha in 5.0..60.0_f64,
        cl_beta in -0.5..0.5_f64,
        cl_p0 in -0.1..0.1_f64,
        cl_pbeta in -1.0..1.0_f64,
        cl_pp in -3.0..3.0_f64,
    ) {
        let c = case(alpha, 0.0, cl_beta, cl_p0, cl_pbeta, cl_pp);
        let (omega_squared, dc) = conditions(&c);
        match limit_cycle_from_case(&c) {
            Ok(cycle) => {
                prop_assert!(cl_beta < 0.0 && cl_p0 * dc < 0.0);
                prop_assert!(cycle.amplitude.is_finite() && cycle.amplitude > 0.0);
                prop_assert!(cycle.omega.is_finite() && cycle.omega > 0.0);
                prop_assert!(rel(cycle.omega * cycle.omega, omega_squared) < 1e-14);
                prop_assert!(rel(cycle.period * cycle.omega, 2.0 * PI) < 1e-15);
                prop_assert_eq!(cycle.stability == CycleStability::Stable, cl_p0 > 0.0);
            }
            Err(AsymptoticError::OmegaSquaredNotPositive { omega_squared: w }) => {
                prop_assert!(cl_beta >= 0.0);
                prop_assert!(w <= 0.0);
            }
            Err(AsymptoticError::AmplitudeNotPositive { regime, l_p0, d, .. }) => {
                prop_assert!(cl_beta < 0.0);
                prop_assert!(cl_p0 * dc >= 0.0);
                prop_assert_eq!(regime, BtRegime::from_damping(cl_p0, dc));
                prop_assert!(matches!(regime, BtRegime::Divergence | BtRegime::Decay | BtRegime::Neutral));
                // The dimensional L_p0 and D carry the same signs as C_lp0 and D_c.
                prop_assert_eq!(l_p0.signum(), cl_p0.signum());
                prop_assert_eq!(d.signum(), dc.signum());
            }
            Err(e) => prop_assert!(false, "unexpected error {}", e),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    /// In the admissible region (C_lβ < 0, C_lp0 > 0, D < 0: wing rock), averaging finds exactly
    /// the closed-form cycle (1e-9 rad, see `averaging::closed_form_equals_quadrature`) when it
    /// lies within a_max = π/2.
    #[test]
    fn averaging_matches_closed_form(
        alpha in 10.0..50.0_f64,
        cl_beta in -0.5..-0.02_f64,
        cl_p0 in 0.005..0.1_f64,
        cl_pbeta in -1.0..0.2_f64,
        cl_pp in -3.0..0.5_f64,
    ) {
        let c = case(alpha, 0.0, cl_beta, cl_p0, cl_pbeta, cl_pp);
        let (_, dc) = conditions(&c);
        prop_assume!(dc < 0.0);
        let bt = limit_cycle_from_case(&c).unwrap();
        prop_assume!(bt.amplitude < 0.95 * FRAC_PI_2);
        let m = Eq5Roll::from_case(&c, Kinematics::Paper);
        let cycles = limit_cycles(&m, FRAC_PI_2).unwrap();
        prop_assert_eq!(cycles.len(), 1);
        prop_assert!((cycles[0].amplitude - bt.amplitude).abs() < 1e-9);
        prop_assert_eq!(cycles[0].stability, CycleStability::Stable);
    }

    /// Mirror symmetry. For the symmetric model (C_l0 = 0), −F(−φ, −φ̇) = F, and its mirror
    /// wrapper gives the same amplitude with a centre at rounding level; C_l0 → −C_l0 gives
    /// φ_eq → −φ_eq and the same amplitude (both to rounding: 1e-12 of the motion's largest
    /// angle).
    #[test]
    fn mirror_symmetry(
        cl0 in -0.004..0.004_f64,
        cl_p0 in 0.01..0.08_f64,
        cl_pbeta in -0.6..-0.1_f64,
        cl_pp in -2.0..0.0_f64,
    ) {
        let m = Eq5Roll::from_case(&case(30.0, cl0, -0.1, cl_p0, cl_pbeta, cl_pp), Kinematics::Paper);
        let flipped = Eq5Roll { l0: -m.l0, ..m };
        let a = limit_cycles(&m, FRAC_PI_2).unwrap();
        prop_assume!(a.len() == 1);
        for other in [limit_cycles(&flipped, FRAC_PI_2).unwrap(), limit_cycles(&Mirror(m), FRAC_PI_2).unwrap()] {
            prop_assert_eq!(other.len(), 1);
            // rounding is relative to the largest angle of the motion: the averaging samples
            // φ = φ_eq + A cos θ, so a small cycle about a large offset carries the offset's
            // rounding (a committed regression: A = 3.4e-3 rad about φ_eq = 5.6e-2 differs by
            // 5.4e-15 rad, 1.6e-12 of A but 1e-13 of φ_eq)
            let scale = a[0].amplitude.max(a[0].phi_eq.abs());
            prop_assert!((other[0].amplitude - a[0].amplitude).abs() <= 1e-12 * scale);
            prop_assert!((other[0].phi_eq + a[0].phi_eq).abs() <= 1e-12 * a[0].phi_eq.abs().max(1e-3));
        }
        let symmetric = Eq5Roll { l0: 0.0, ..m };
        let s = limit_cycles(&symmetric, FRAC_PI_2).unwrap();
                let sm = limit_cycles(&Mirror(symmetric), FRAC_PI_2).unwrap();
        // removing the offset may remove the cycle (a committed regression has none at l0 = 0):
        // the mirror must then have none either, and otherwise the same one
        prop_assert_eq!(s.len(), sm.len());
        if let (Some(s0), Some(sm0)) = (s.first(), sm.first()) {
            prop_assert!(rel(s0.amplitude, sm0.amplitude) < 1e-12);
            prop_assert!(sm0.phi_mean.abs() < 1e-14);
        }
    }
}

proptest! {
    // Bounded: each case is one shooting solve (a few periods of integration).
    #![proptest_config(ProptestConfig { cases: 8, ..ProptestConfig::default() })]

    /// Random admissible sets confirmed in the time domain: the exact (shooting) limit cycle has
    /// the closed-form amplitude and period within the docs/theory.md §4.1 tolerance of its ε.
    #[test]
    fn time_domain_confirms_amplitude(
        alpha in 15.0..45.0_f64,
        cl_beta in -0.3..-0.05_f64,
        cl_p0 in 0.005..0.08_f64,
        cl_pbeta in -0.8..0.0_f64,
        cl_pp in -2.0..0.0_f64,
    ) {
        let c = case(alpha, 0.0, cl_beta, cl_p0, cl_pbeta, cl_pp);
        let bt = limit_cycle_from_case(&c).unwrap();
        prop_assume!(bt.amplitude < 1.2 && bt.epsilon.abs() <= 1.0);
        let m = Eq5Roll::from_case(&c, Kinematics::Paper);
        let orbit = periodic_orbit_roll(&m, bt.amplitude).unwrap();
        let tol = tolerance(bt.epsilon);
        prop_assert!(orbit.stable);
        prop_assert!(rel(orbit.amplitude_first_harmonic, bt.amplitude) < tol,
            "eps {}: A1 {} vs {}", bt.epsilon, orbit.amplitude_first_harmonic, bt.amplitude);
        prop_assert!(rel(orbit.period, bt.period) < tol);
    }
}
