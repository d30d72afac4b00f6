//! The first-order theory against the time domain (docs/theory.md §4.1): the closed form and the
//! averaging against simulated (`simulate_roll`) and exact (`periodic_orbit_roll`) limit
//! cycles of Eq. 5.
//!
//! Tolerances are the docs/theory.md §4.1 table "what a 1-DOF test can honestly assert": relative error
//! in amplitude and period 0.05% for |ε| ≤ 0.1, 0.3% for |ε| ≤ 0.3, 3% for |ε| ≤ 1, where
//! ε = L_p0/Ω. They come from the measured O(ε²) error of first-order averaging
//! (≈ 0.03ε² for pure |p| damping, the worst case).

use crate::common::{delta80, delta80_with, rel};
use std::f64::consts::FRAC_PI_2;
use wingrock_asymptotic::averaging::limit_cycles;
use wingrock_asymptotic::closed_form::{BtLimitCycle, limit_cycle};
use wingrock_dynamics::shooting::periodic_orbit_roll;
use wingrock_dynamics::simulate::{SimOptions, Verdict, simulate_roll};
use wingrock_dynamics::{Eq5Roll, Kinematics};

/// The docs/theory.md §4.1 tolerance for a given |ε|.
pub fn tolerance(epsilon: f64) -> f64 {
    let e = epsilon.abs();
    if e <= 0.1 {
        5e-4
    } else if e <= 0.3 {
        3e-3
    } else if e <= 1.0 {
        3e-2
    } else {
        panic!("no tolerance for |eps| = {e} > 1")
    }
}

/// The three damping mixes of the docs/theory.md §4.1 sweep, all with the reference case's A = 0.61598 rad:
/// mixed (the reference set), pure |β| (C_lpp = 0, C_lpβ carrying all of D) and pure |p|
/// (C_lpβ = 0, C_lpp carrying all of D).
fn damping_mixes() -> [(&'static str, Eq5Roll); 3] {
    let mixed = Eq5Roll::from_case(&delta80(), Kinematics::Paper);
    let om = (-mixed.sin_alpha * mixed.l_beta).sqrt();
    let d = mixed.sin_alpha * mixed.l_pbeta + 2.0 * om * mixed.l_pp;
    let pure_beta = Eq5Roll {
        l_pbeta: d / mixed.sin_alpha,
        l_pp: 0.0,
        ..mixed
    };
    let pure_p = Eq5Roll {
        l_pbeta: 0.0,
        l_pp: d / (2.0 * om),
        ..mixed
    };
    [("mixed", mixed), ("pure |beta|", pure_beta), ("pure |p|", pure_p)]
}

/// docs/theory.md §4.1 method: scale every damping derivative by λ, which leaves Eq. 9's A unchanged and
/// sets ε = λ ε₀.
fn scaled(model: &Eq5Roll, epsilon: f64) -> Eq5Roll {
    let om = (-model.sin_alpha * model.l_beta).sqrt();
    let lambda = epsilon / (model.l_p0 / om);
    Eq5Roll {
        l_p0: lambda * model.l_p0,
        l_pbeta: lambda * model.l_pbeta,
        l_pp: lambda * model.l_pp,
        ..*model
    }
}

/// The core acceptance test: the 1-DOF closed form (Eqs. 7–9) against the exact limit cycle
/// (Poincaré-section shooting) over ε = 0.01…1 for the three damping mixes; amplitude (first
/// harmonic and peak) and period within the docs/theory.md §4.1 tolerance of each ε. Prints the error
/// table (simulation minus theory, % of theory), as in docs/theory.md §4.1.
#[test]
fn bt_against_exact_limit_cycle_sweep() {
    println!("eps    | mix          | A_peak err % | A1 err %  | T err %");
    for (name, base) in damping_mixes() {
        for epsilon in [0.01, 0.03, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0] {
            let m = scaled(&base, epsilon);
            let bt: BtLimitCycle = limit_cycle(&m).unwrap();
            assert!(rel(bt.epsilon, epsilon) < 1e-12);
            let orbit = periodic_orbit_roll(&m, bt.amplitude).unwrap();
            assert!(orbit.stable);
            let e_peak = (orbit.amplitude_peak - bt.amplitude) / bt.amplitude;
            let e_a1 = (orbit.amplitude_first_harmonic - bt.amplitude) / bt.amplitude;
            let e_t = (orbit.period - bt.period) / bt.period;
            println!(
                "{epsilon:<6} | {name:<12} | {:+.4}      | {:+.4}   | {:+.4}",
                100.0 * e_peak,
                100.0 * e_a1,
                100.0 * e_t
            );
            let tol = tolerance(epsilon);
            assert!(e_peak.abs() < tol, "{name}, eps {epsilon}: peak error {e_peak}");
            assert!(e_a1.abs() < tol, "{name}, eps {epsilon}: A1 error {e_a1}");
            assert!(e_t.abs() < tol, "{name}, eps {epsilon}: period error {e_t}");
        }
    }
}

/// The docs/theory.md §4.1 case itself by long simulation (ε = 0.021): transients from 0.05A and from
/// 2A both settle on the Eq. 9 cycle within 0.05% in amplitude and period, and agree with each
/// other to the simulation's settling tolerance (1e-6 relative, 1e-5 allowed: two runs).
#[test]
fn spec_case_by_simulation() {
    let m = Eq5Roll::from_case(&delta80(), Kinematics::Paper);
    let bt = limit_cycle(&m).unwrap();
    let opts = SimOptions::default();
    let mut runs = Vec::new();
    for start in [0.05, 2.0] {
        let sim = simulate_roll(&m, start * bt.amplitude, 0.0, &opts).unwrap();
        assert_eq!(sim.verdict, Verdict::LimitCycle);
        assert!(sim.settled);
        let period = sim.period.unwrap();
        let tol = tolerance(bt.epsilon);
        println!(
            "theory 4.1 case by simulation from {start}A: A1 err {:.2e}, peak err {:.2e}, T err {:.2e} ({} cycles)",
            rel(sim.amplitude_first_harmonic, bt.amplitude),
            rel(sim.amplitude_peak, bt.amplitude),
            rel(period, bt.period),
            sim.cycles
        );
        assert!(rel(sim.amplitude_first_harmonic, bt.amplitude) < tol);
        assert!(rel(sim.amplitude_peak, bt.amplitude) < tol);
        assert!(rel(period, bt.period) < tol);
        runs.push(sim);
    }
    assert!(rel(runs[0].amplitude_first_harmonic, runs[1].amplitude_first_harmonic) < 1e-5);
}

/// docs/theory.md §4.1 unstable-cycle check (C_lp0 = −0.02, C_lpβ = +0.3, C_lpp = 0, A = π/10): a start
/// at 0.9A decays and one at 1.1A grows (diverges), and the exact orbit is the unstable cycle
/// at A within the ε tolerance.
#[test]
fn unstable_threshold_in_time_domain() {
    let m = Eq5Roll::from_case(&delta80_with(0.0, -0.1, -0.02, 0.3, 0.0), Kinematics::Paper);
    let bt = limit_cycle(&m).unwrap();
    let opts = SimOptions::default();
    assert_eq!(
        simulate_roll(&m, 0.9 * bt.amplitude, 0.0, &opts).unwrap().verdict,
        Verdict::Decays
    );
    assert_eq!(
        simulate_roll(&m, 1.1 * bt.amplitude, 0.0, &opts).unwrap().verdict,
        Verdict::Diverges
    );
    let orbit = periodic_orbit_roll(&m, bt.amplitude).unwrap();
    assert!(!orbit.stable);
    let tol = tolerance(bt.epsilon);
    println!(
        "threshold: eps {:.4}, exact A1 {:.6} vs pi/10, err {:.2e}, T err {:.2e}",
        bt.epsilon,
        orbit.amplitude_first_harmonic,
        rel(orbit.amplitude_first_harmonic, bt.amplitude),
        rel(orbit.period, bt.period)
    );
    assert!(rel(orbit.amplitude_first_harmonic, bt.amplitude) < tol);
    assert!(rel(orbit.period, bt.period) < tol);
}

/// Offset equilibrium (C_l0 ≠ 0): the averaged cycle about φ_eq against a long simulation,
/// within the ε tolerance (|ε| = 0.021 → 0.05%) in amplitude (first harmonic) and period; the
/// simulated mean is φ_mean to the same relative accuracy of the amplitude.
#[test]
fn offset_cycle_against_simulation() {
    for cl0 in [0.003, -0.003] {
        let m = Eq5Roll::from_case(&delta80_with(cl0, -0.1, 0.05, -0.3, -1.0), Kinematics::Paper);
        let cycles = limit_cycles(&m, FRAC_PI_2).unwrap();
        assert_eq!(cycles.len(), 1);
        let c = cycles[0];
        let eps = m.l_p0 / c.omega;
        let sim = simulate_roll(&m, c.phi_eq + 0.5 * c.amplitude, 0.0, &SimOptions::default()).unwrap();
        assert_eq!(sim.verdict, Verdict::LimitCycle);
        assert!(sim.settled);
        let period = sim.period.unwrap();
        println!(
            "offset C_l0 = {cl0}: phi_eq {:.5}, A {:.5}: A1 err {:.2e}, T err {:.2e}, mean err {:.2e} rad",
            c.phi_eq,
            c.amplitude,
            rel(sim.amplitude_first_harmonic, c.amplitude),
            rel(period, c.period),
            sim.phi_mean - c.phi_mean
        );
        let tol = tolerance(eps);
        assert!(rel(sim.amplitude_first_harmonic, c.amplitude) < tol);
        assert!(rel(period, c.period) < tol);
        assert!((sim.phi_mean - c.phi_mean).abs() < tol * c.amplitude);
    }
}

/// Exact kinematics (sin β = s sin φ) with and without an offset, against simulation. Here the
/// restoring moment is itself nonlinear: β ≈ sφ(1 − γφ²), γ = (1 − s²)/6, so the true orbit
/// carries a third harmonic of relative size δ = γA²/32 (≈ 1.5e-3 at A = 0.62) that first-order
/// averaging along φ = m + a cos θ ignores. Hence:
/// * the period is within the ε tolerance (its error is O(ε²) + O(δ²));
/// * the simulated mean is the mean-balance centre φ_mean within the ε tolerance of A (the
///   static φ_eq is off by ~5e-3 rad: the softening moves the centre out);
/// * the amplitude error is first order in δ (measured 0.2–0.3%) — not within the ε table, but
///   an order smaller than the error of the symmetric small-angle Eq. 9.
#[test]
fn exact_kinematics_against_simulation() {
    for cl0 in [0.0, 0.003] {
        let case = delta80_with(cl0, -0.1, 0.05, -0.3, -1.0);
        let m = Eq5Roll::from_case(&case, Kinematics::Exact);
        let cycles = limit_cycles(&m, FRAC_PI_2).unwrap();
        assert_eq!(cycles.len(), 1);
        let c = cycles[0];
        let sim = simulate_roll(&m, c.phi_eq + 0.5 * c.amplitude, 0.0, &SimOptions::default()).unwrap();
        assert_eq!(sim.verdict, Verdict::LimitCycle);
        assert!(sim.settled);
        let bt = limit_cycle(&Eq5Roll::from_case(&delta80(), Kinematics::Paper)).unwrap();
        let (err_avg, err_bt) = (
            rel(sim.amplitude_first_harmonic, c.amplitude),
            rel(sim.amplitude_first_harmonic, bt.amplitude),
        );
        println!(
            "exact kinematics, C_l0 = {cl0}: A1 err {err_avg:.2e} (Eq. 9: {err_bt:.2e}), T err {:.2e}, mean err {:.1e} rad (phi_eq off by {:.1e})",
            rel(sim.period.unwrap(), c.period),
            sim.phi_mean - c.phi_mean,
            sim.phi_mean - c.phi_eq
        );
        let tol = tolerance(m.l_p0 / c.omega);
        assert!(rel(sim.period.unwrap(), c.period) < tol);
        assert!((sim.phi_mean - c.phi_mean).abs() < tol * c.amplitude);
        assert!(err_avg < err_bt);
    }
}
