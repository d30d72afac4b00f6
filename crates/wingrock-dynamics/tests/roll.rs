//! The 1-DOF models (Eq. 5, polynomials): simulation verdicts and measurements against facts
//! that need no asymptotic theory, and shooting/Floquet against simulation.

use crate::common::{delta80, delta80_unstable, rel};
use std::f64::consts::{PI, TAU};
use wingrock_dynamics::{
    Dopri5, DynamicsError, Eq5Roll, IntegratorOptions, Kinematics, PolynomialRoll, RollModel, SimOptions, Verdict,
    periodic_orbit_roll, simulate_roll,
};

fn model(case: &wingrock_dynamics::Case) -> Eq5Roll {
    Eq5Roll::from_case(case, Kinematics::Paper)
}

fn omega(m: &Eq5Roll) -> f64 {
    (-m.sin_alpha * m.l_beta).sqrt()
}

/// Tight options for reference simulations: the measurement error is then settle_tol plus an
/// integration bias ≈ 3000·rtol (local errors accumulated over the 1/(1 − e^{−L_p0 T/2}) ≈ 16
/// cycles the transient remembers, ~200 steps per cycle), i.e. ≲ 1e-8 relative.
fn reference_opts() -> SimOptions {
    SimOptions {
        rtol: 1e-12,
        atol: 1e-14,
        settle_tol: 1e-8,
        ..Default::default()
    }
}

/// The first-order (Beecham–Titchener) amplitude of Eq. 9, evaluated here independently.
fn eq9_amplitude(m: &Eq5Roll) -> f64 {
    -0.75 * PI * m.l_p0 / (m.sin_alpha * m.l_pbeta + 2.0 * omega(m) * m.l_pp)
}

/// Without damping Eq. 5 is φ̈ = sL_βφ: harmonic at Ω with the start amplitude. The crossing
/// times come from the interpolant (error ~rtol/Ω per crossing), the amplitude from peaks
/// (error ~rtol): 1e-8 relative is 100× that.
#[test]
fn undamped_eq5_is_harmonic() {
    let mut m = model(&delta80());
    (m.l_p0, m.l_pbeta, m.l_pp) = (0.0, 0.0, 0.0);
    let r = simulate_roll(&m, 0.2, 0.0, &SimOptions::default()).unwrap();
    assert_eq!(r.verdict, Verdict::LimitCycle);
    assert!(r.settled);
    assert!(rel(r.period.unwrap(), TAU / omega(&m)) < 1e-8, "period {:?}", r.period);
    assert!(rel(r.amplitude_peak, 0.2) < 1e-8, "peak {}", r.amplitude_peak);
    assert!(
        rel(r.amplitude_first_harmonic, 0.2) < 1e-8,
        "A1 {}",
        r.amplitude_first_harmonic
    );
    assert!(r.phi_mean.abs() < 1e-9);
}

/// With L_0 ≠ 0 the undamped motion is harmonic about φ_eq = −L_0/(sL_β): the cycle reference
/// level must follow the mean, not zero.
#[test]
fn offset_cycle_is_measured_about_its_mean() {
    let mut m = model(&delta80());
    (m.l_p0, m.l_pbeta, m.l_pp) = (0.0, 0.0, 0.0);
    m.l0 = 5.0;
    let phi_eq = -m.l0 / (m.sin_alpha * m.l_beta);
    let r = simulate_roll(&m, phi_eq + 0.1, 0.0, &SimOptions::default()).unwrap();
    assert!(r.settled);
    assert!((r.phi_mean - phi_eq).abs() < 1e-9, "mean {} vs {phi_eq}", r.phi_mean);
    assert!(rel(r.amplitude_peak, 0.1) < 1e-8);
    assert!(rel(r.period.unwrap(), TAU / omega(&m)) < 1e-8);
}

#[test]
fn linear_positive_roll_damping_decays() {
    // L_p0 < 0 is stabilising in the paper's sign convention.
    let mut m = model(&delta80());
    (m.l_p0, m.l_pbeta, m.l_pp) = (-0.5, 0.0, 0.0);
    let r = simulate_roll(&m, 0.3, 0.0, &SimOptions::default()).unwrap();
    assert_eq!(r.verdict, Verdict::Decays);
    assert!(r.settled);
    assert!(r.amplitude_peak < 1e-6 * 0.3);
    // Over-damped (|L_p0| > 2Ω): no oscillation at all, the motion comes to rest.
    m.l_p0 = -30.0;
    let r = simulate_roll(&m, 0.3, 0.0, &SimOptions::default()).unwrap();
    assert_eq!(r.verdict, Verdict::Decays);
    assert_eq!(r.period, None);
    // A start at the equilibrium is at rest from the start.
    let r = simulate_roll(&m, 0.0, 0.0, &SimOptions::default()).unwrap();
    assert_eq!((r.verdict, r.cycles), (Verdict::Decays, 0));
}

#[test]
fn linear_negative_roll_damping_diverges() {
    let mut m = model(&delta80());
    (m.l_p0, m.l_pbeta, m.l_pp) = (0.5, 0.0, 0.0);
    let r = simulate_roll(&m, 0.01, 0.0, &SimOptions::default()).unwrap();
    assert_eq!(r.verdict, Verdict::Diverges);
    assert!(r.cycles > 0);
    // No restoring moment: a monotone departure.
    m.l_beta = 10.0;
    let r = simulate_roll(&m, 0.01, 0.0, &SimOptions::default()).unwrap();
    assert_eq!((r.verdict, r.cycles), (Verdict::Diverges, 0));
}

/// docs/theory.md §4.1: C_lp0 = −0.02, C_lpβ = +0.3, C_lpp = 0 has an unstable cycle at A = π/10
/// (first order; exact for the averaged equation). Here ε = |L_p0|/Ω = 0.008 < 0.01, so the
/// ε = 0.01 row of docs/theory.md §4.1 for "pure |β|" bounds the exact cycle's departure from theory:
/// amplitude 0.0000 % (< 5e-7, half the last printed digit), period 0.0002 % (< 2.5e-6).
#[test]
fn unstable_cycle_threshold() {
    let m = model(&delta80_unstable());
    let a = PI / 10.0;
    assert!(rel(eq9_amplitude(&m), a) < 1e-14);
    let eps = -m.l_p0 / omega(&m);
    assert!(eps < 0.01);
    let orbit = periodic_orbit_roll(&m, 0.3).unwrap();
    assert!(rel(orbit.amplitude_peak, a) < 5e-7, "peak {}", orbit.amplitude_peak);
    assert!(
        rel(orbit.amplitude_first_harmonic, a) < 5e-7,
        "A1 {}",
        orbit.amplitude_first_harmonic
    );
    assert!(rel(orbit.period, TAU / omega(&m)) < 2.5e-6, "period {}", orbit.period);
    assert!(!orbit.stable);
    let (re, im) = orbit.floquet_multipliers[0];
    assert_eq!((orbit.floquet_multipliers.len(), im), (1, 0.0));
    assert!(re > 1.0);
    // ln μ = F'(A) T + O(ε²) relative, F'(A) = −L_p0/2 (docs/theory.md §2.2).
    assert!(rel(re.ln(), -m.l_p0 * orbit.period / 2.0) < eps * eps, "mu {re}");

    let below = simulate_roll(&m, 0.9 * orbit.amplitude_peak, 0.0, &SimOptions::default()).unwrap();
    assert_eq!(below.verdict, Verdict::Decays);
    let above = simulate_roll(&m, 1.1 * orbit.amplitude_peak, 0.0, &SimOptions::default()).unwrap();
    assert_eq!(above.verdict, Verdict::Diverges);
}

/// The docs/theory.md §4.1 wing-rock cycle: shooting against long simulations from both sides.
#[test]
fn stable_cycle_shooting_matches_simulation() {
    let m = model(&delta80());
    let orbit = periodic_orbit_roll(&m, 0.5).unwrap();
    assert!(orbit.residual < 1e-10);
    // Deflated Newton converges from far-off guesses to the same orbit (to its 1e-10 tolerance).
    for guess in [0.01, 3.0] {
        let other = periodic_orbit_roll(&m, guess).unwrap();
        assert!(rel(other.amplitude_peak, orbit.amplitude_peak) < 1e-9, "guess {guess}");
    }
    for phi0 in [0.05, 1.2] {
        let sim = simulate_roll(&m, phi0, 0.0, &reference_opts()).unwrap();
        assert_eq!(sim.verdict, Verdict::LimitCycle);
        assert!(sim.settled);
        // Brief's requirement 1e-6; the reference options make the simulation good to ~1e-8.
        assert!(rel(sim.amplitude_peak, orbit.amplitude_peak) < 1e-6);
        assert!(rel(sim.amplitude_first_harmonic, orbit.amplitude_first_harmonic) < 1e-6);
        assert!(rel(sim.period.unwrap(), orbit.period) < 1e-6);
    }
    // Default options: what is left to settle (≤ settle_tol = 1e-6) plus the integration bias
    // at rtol 1e-10 (≈ 3000·rtol = 3e-7) bound the error.
    let sim = simulate_roll(&m, 0.3, 0.0, &SimOptions::default()).unwrap();
    assert!(sim.settled);
    assert!(rel(sim.amplitude_peak, orbit.amplitude_peak) < 1.3e-6);
    // First-order theory: ε = 0.021 lies between the ε = 0.01 and 0.03 rows of docs/theory.md §4.1, so the
    // "mixed" amplitude error is below 0.0006 % and the period error below 0.0003 %.
    assert!(rel(orbit.amplitude_peak, eq9_amplitude(&m)) < 6e-6);
    assert!(rel(orbit.period, TAU / omega(&m)) < 3e-6);
}

/// The Floquet multiplier of the stable cycle: below 1, ≈ exp(−L_p0 T/2) to first order
/// (relative error of ln μ is O(ε²)), and exactly exp(∮ ∂F/∂φ̇ dt) by Liouville's formula
/// (det of the 2×2 monodromy = product of the multipliers, the trivial one being 1).
#[test]
fn stable_cycle_floquet_multiplier() {
    let m = model(&delta80());
    let orbit = periodic_orbit_roll(&m, 0.5).unwrap();
    assert!(orbit.stable);
    let mu = orbit.floquet_multipliers[0].0;
    assert!(mu < 1.0);
    let eps = m.l_p0 / omega(&m);
    assert!(rel(mu.ln(), -m.l_p0 * orbit.period / 2.0) < eps * eps, "mu {mu}");

    // ∮ tr J dt along the orbit, integrated as a third state.
    let sys = |_t: f64, y: &[f64; 3]| {
        let (_, d_rate) = m.phi_ddot_gradient(y[0], y[1]);
        [y[1], m.phi_ddot(y[0], y[1]), d_rate]
    };
    let opts = IntegratorOptions {
        rtol: 1e-13,
        atol: 1e-15,
        ..Default::default()
    };
    let mut s = Dopri5::new(&sys, 0.0, [orbit.initial_state[0], orbit.initial_state[1], 0.0], opts).unwrap();
    let y = s.integrate_to(orbit.period).unwrap();
    // Both sides carry integration errors of ~1e-12 relative; the orbit's start is known to 1e-10.
    assert!(rel(mu, y[2].exp()) < 1e-9, "mu {mu} vs Liouville {}", y[2].exp());
    // And the orbit closes.
    assert!((y[0] - orbit.initial_state[0]).abs() < 1e-9 && y[1].abs() < 1e-9);
}

#[test]
fn unsettled_run_is_flagged() {
    let m = model(&delta80());
    let opts = SimOptions {
        max_cycles: 10,
        ..Default::default()
    };
    let r = simulate_roll(&m, 0.05, 0.0, &opts).unwrap();
    // Issue 13: an amplitude that has not settled is no evidence of a limit cycle.
    assert_eq!((r.verdict, r.settled, r.cycles), (Verdict::Unresolved, false, 10));
    let opts = SimOptions {
        max_time: 5.0,
        ..Default::default()
    };
    let r = simulate_roll(&m, 0.05, 0.0, &opts).unwrap();
    assert!(!r.settled && r.time >= 5.0 && r.time < 5.0 + 1.0);
}

#[test]
fn exact_kinematics_uses_arcsin_sideslip() {
    let mut m = model(&delta80());
    m.kinematics = Kinematics::Exact;
    let (phi, rate) = (0.9f64, -1.3f64);
    let beta = (m.sin_alpha * phi.sin()).asin();
    let want = m.l_beta * beta + (m.l_p0 + m.l_pbeta * beta.abs() + m.l_pp * rate.abs()) * rate;
    assert!(rel(m.phi_ddot(phi, rate), want) < 1e-14);
    let paper = Eq5Roll {
        kinematics: Kinematics::Paper,
        ..m
    };
    let beta = m.sin_alpha * phi;
    let want = m.l_beta * beta + (m.l_p0 + m.l_pbeta * beta.abs() + m.l_pp * rate.abs()) * rate;
    assert!(rel(paper.phi_ddot(phi, rate), want) < 1e-14);
}

/// Analytic gradients (used by the variational equations) against central differences
/// (truncation ~h²F'''/6 with h = 1e-5: ≲ 1e-9 relative) away from the |·| kinks.
#[test]
fn analytic_gradients_match_finite_differences() {
    let fd = |f: &dyn Fn(f64, f64) -> f64, x: f64, v: f64| {
        let h = 1e-5;
        (
            (f(x + h, v) - f(x - h, v)) / (2.0 * h),
            (f(x, v + h) - f(x, v - h)) / (2.0 * h),
        )
    };
    let poly = PolynomialRoll {
        phi: -30.0,
        phi_dot: 0.1,
        phi3: 4.0,
        absphi_phidot: -0.5,
        absphidot_phidot: -0.02,
        phi2_phidot: 0.3,
        phi_phidot2: 0.01,
    };
    let mut eq5 = model(&delta80());
    eq5.l0 = 1.0;
    let exact = Eq5Roll {
        kinematics: Kinematics::Exact,
        ..eq5
    };
    for (x, v) in [(0.3, 1.1), (-0.7, 0.4), (1.2, -2.0), (-0.2, -0.6)] {
        for (name, m) in [("poly", &poly as &dyn RollModel), ("eq5", &eq5), ("exact", &exact)] {
            let (a, b) = m.phi_ddot_gradient(x, v);
            let (fa, fb) = fd(&|x, v| m.phi_ddot(x, v), x, v);
            assert!(
                (a - fa).abs() <= 1e-7 * fa.abs().max(1.0),
                "{name} dF/dphi at ({x},{v}): {a} vs {fa}"
            );
            assert!(
                (b - fb).abs() <= 1e-7 * fb.abs().max(1.0),
                "{name} dF/dphidot at ({x},{v}): {b} vs {fb}"
            );
        }
    }
    // The trait's default (central differences) for a model without an analytic gradient.
    struct Plain(PolynomialRoll);
    impl RollModel for Plain {
        fn phi_ddot(&self, phi: f64, phi_dot: f64) -> f64 {
            self.0.phi_ddot(phi, phi_dot)
        }
    }
    let plain = Plain(poly);
    let (a, b) = plain.phi_ddot_gradient(0.3, 1.1);
    let (ea, eb) = poly.phi_ddot_gradient(0.3, 1.1);
    // ε^{1/3} steps: truncation and round-off both ~1e-10 relative.
    assert!(rel(a, ea) < 1e-8 && rel(b, eb) < 1e-8, "{a} {b} vs {ea} {eb}");
}

#[test]
fn bad_inputs_are_rejected() {
    let m = model(&delta80());
    assert!(matches!(
        simulate_roll(&m, f64::NAN, 0.0, &SimOptions::default()),
        Err(DynamicsError::InvalidInput { field: "phi0", .. })
    ));
    let opts = SimOptions {
        settle_tol: 0.0,
        ..Default::default()
    };
    assert!(matches!(
        simulate_roll(&m, 0.1, 0.0, &opts),
        Err(DynamicsError::InvalidInput {
            field: "sim.settle_tol",
            ..
        })
    ));
    // φ = −0.5, φ̇ = 0 is a negative peak, not on the section.
    assert!(matches!(
        periodic_orbit_roll(&m, -0.5),
        Err(DynamicsError::InvalidInput {
            field: "amplitude_guess",
            ..
        })
    ));
    // Pure divergence has no orbit: Newton must fail, not return a number.
    let mut div = m;
    (div.l_pbeta, div.l_pp) = (0.5, 0.0);
    assert!(periodic_orbit_roll(&div, 0.5).is_err());
}

/// Shooting reproduces every printed entry of the docs/theory.md §4.1 ε-table (errors of the exact
/// cycle relative to first-order theory, in %), to half a unit of the last printed digit. The
/// damping derivatives are scaled by a common λ so that only ε = L_p0/Ω varies; "pure |β|" has
/// C_lpp = 0, "pure |p|" C_lpβ = 0.
#[test]
fn spec_epsilon_table_is_reproduced_by_shooting() {
    // (ε, digits, [mixed A_peak, A1, T], [pure |β| ...], [pure |p| ...])
    type Row = (f64, i32, [f64; 3], [f64; 3], [f64; 3]);
    let table: [Row; 3] = [
        (
            0.01,
            4,
            [-0.0001, -0.0001, 0.0000],
            [0.0000, 0.0000, 0.0002],
            [0.0003, 0.0002, 0.0002],
        ),
        (
            0.1,
            4,
            [-0.0068, -0.0054, 0.0028],
            [0.0026, 0.0003, 0.0230],
            [0.0287, 0.0233, 0.0230],
        ),
        (
            1.0,
            3,
            [-0.658, -0.518, 0.262],
            [0.250, 0.035, 2.290],
            [2.875, 2.326, 2.290],
        ),
    ];
    let base = model(&delta80());
    let om = omega(&base);
    for (eps, digits, mixed, pure_beta, pure_p) in table {
        let half_unit = 0.5 * 10f64.powi(-digits);
        for (name, kb, kp, want) in [
            ("mixed", 1.0, 1.0, mixed),
            ("|beta|", 1.0, 0.0, pure_beta),
            ("|p|", 0.0, 1.0, pure_p),
        ] {
            let lam = eps * om / base.l_p0;
            let m = Eq5Roll {
                l_p0: base.l_p0 * lam,
                l_pbeta: base.l_pbeta * lam * kb,
                l_pp: base.l_pp * lam * kp,
                ..base
            };
            let a_bt = eq9_amplitude(&m);
            let orbit = periodic_orbit_roll(&m, a_bt).unwrap();
            let got = [
                100.0 * (orbit.amplitude_peak / a_bt - 1.0),
                100.0 * (orbit.amplitude_first_harmonic / a_bt - 1.0),
                100.0 * (orbit.period * om / TAU - 1.0),
            ];
            for k in 0..3 {
                assert!(
                    (got[k] - want[k]).abs() <= half_unit,
                    "eps {eps} {name} column {k}: {} % vs {} %",
                    got[k],
                    want[k]
                );
            }
        }
    }
}

/// The defaults settle without tuning over the brief's range ε = 0.01 … 1, within what is
/// left to settle (settle_tol) plus the integration bias (≲ 3000·rtol) of the exact cycle.
#[test]
fn defaults_settle_from_small_to_large_epsilon() {
    let base = model(&delta80());
    let om = omega(&base);
    for eps in [0.01, 1.0] {
        let lam = eps * om / base.l_p0;
        let m = Eq5Roll {
            l_p0: base.l_p0 * lam,
            l_pbeta: base.l_pbeta * lam,
            l_pp: base.l_pp * lam,
            ..base
        };
        let orbit = periodic_orbit_roll(&m, 0.6).unwrap();
        for phi0 in [0.03, 1.2] {
            let sim = simulate_roll(&m, phi0, 0.0, &SimOptions::default()).unwrap();
            assert!(sim.settled && sim.verdict == Verdict::LimitCycle, "eps {eps}");
            assert!(
                rel(sim.amplitude_peak, orbit.amplitude_peak) < 1.3e-6,
                "eps {eps} phi0 {phi0}"
            );
            assert!(rel(sim.period.unwrap(), orbit.period) < 1.3e-6, "eps {eps} phi0 {phi0}");
        }
    }
}
