//! Issue 13: every simulation ends within a work budget with a typed stop reason, a stiff case
//! is detected and said to be stiff, and a limit-cycle verdict needs evidence.

use crate::common::delta80;
use std::time::Duration;
use wingrock_dynamics::reference_cases::flying_wing_76_300fps;
use wingrock_dynamics::{
    Eq5Roll, Kinematics, PolynomialRoll, STIFF_STEPS_MAX, SimOptions, StopReason, ThreeDof, Verdict, amplitude_floor,
    simulate_3dof, simulate_roll,
};

fn roll(case: &wingrock_dynamics::Case) -> Eq5Roll {
    Eq5Roll::from_case(case, Kinematics::Paper)
}

#[test]
fn the_step_budget_is_a_typed_stop() {
    let opts = SimOptions {
        max_steps: 1000,
        ..Default::default()
    };
    // The reference 1-DOF cycle needs ~6e4 steps to settle and the 3-DOF one ~3e4: 1000 and 500
    // stop both in their transient.
    let r = simulate_roll(&roll(&delta80()), 0.05, 0.0, &opts).unwrap();
    assert_eq!((r.stop, r.settled), (StopReason::StepBudget, false), "{r:?}");
    assert!(r.steps <= 1000, "{}", r.steps);
    assert_ne!(r.verdict, Verdict::LimitCycle);
    let opts = SimOptions {
        max_steps: 500,
        ..Default::default()
    };
    let m = ThreeDof::from_case(&flying_wing_76_300fps(), Kinematics::Paper);
    let r = simulate_3dof(&m, [0.0, 0.05, 0.0, 0.0, 0.0], &opts).unwrap();
    assert_eq!((r.stop, r.settled), (StopReason::StepBudget, false), "{r:?}");
    assert!(r.steps <= 500, "{}", r.steps);
    let zero = SimOptions {
        max_steps: 0,
        ..Default::default()
    };
    assert!(simulate_roll(&roll(&delta80()), 0.05, 0.0, &zero).is_err());
}

/// A zero wall-clock budget is exceeded at the first check (step 0): deterministic.
#[test]
fn the_wall_budget_is_a_typed_stop() {
    let opts = SimOptions {
        max_wall: Some(Duration::ZERO),
        ..Default::default()
    };
    let r = simulate_roll(&roll(&delta80()), 0.05, 0.0, &opts).unwrap();
    assert_eq!(
        (r.stop, r.settled, r.steps),
        (StopReason::WallBudget, false, 0),
        "{r:?}"
    );
    assert_ne!(r.verdict, Verdict::LimitCycle);
}

/// Issue 13: `Cl_p0 = -1e5` ran for minutes. Its modes are ≈ L_p0 and ≈ −sin α L_β/L_p0, eleven
/// decades apart, so an explicit method runs at its stability limit: the dopri5 stiffness
/// test must stop it after `STIFF_STEPS_MAX` such steps. The second case is a linear
/// φ̈ = −φ − 10⁴φ̇ (modes −10⁻⁴ and −10⁴ s⁻¹, eight decades apart).
#[test]
fn stiff_cases_are_detected_and_stopped() {
    let mut case = delta80();
    case.derivatives.cl_p0 = -1e5;
    let r = simulate_roll(&roll(&case), 5f64.to_radians(), 0.0, &SimOptions::default()).unwrap();
    let linear = PolynomialRoll {
        phi: -1.0,
        phi_dot: -1e4,
        ..Default::default()
    };
    let r2 = simulate_roll(&linear, 0.1, 0.0, &SimOptions::default()).unwrap();
    for r in [r, r2] {
        assert_eq!((r.stop, r.settled), (StopReason::Stiff, false), "{r:?}");
        assert_ne!(r.verdict, Verdict::LimitCycle);
        // The stiff count starts after the first step at the stability limit and is reset only
        // by NON_STIFF_RESET accepted steps in a row, so the run ends within a few hundred steps
        // of the limit (rejections included): 10 % is ample.
        assert!(r.steps < STIFF_STEPS_MAX + STIFF_STEPS_MAX / 10, "{}", r.steps);
    }
}

/// Issue 13: a decaying motion started at 1e-6 deg was called `limit_cycle` (after 20 000
/// unsettled cycles), and the reference cycle started at 1e-300 deg was a "limit cycle" with
/// P = 684 465 s. Neither has evidence of a cycle.
#[test]
fn a_limit_cycle_verdict_needs_evidence() {
    let mut decaying = delta80();
    decaying.derivatives.cl_p0 = -0.05;
    for phi0_deg in [1e-6, 1e-3] {
        let r = simulate_roll(&roll(&decaying), f64::to_radians(phi0_deg), 0.0, &SimOptions::default()).unwrap();
        assert_eq!(r.verdict, Verdict::Decays, "phi0 = {phi0_deg} deg: {r:?}");
    }
    for phi0_deg in [1e-300, 1e-200] {
        let r = simulate_roll(
            &roll(&delta80()),
            f64::to_radians(phi0_deg),
            0.0,
            &SimOptions::default(),
        )
        .unwrap();
        assert_ne!(r.verdict, Verdict::LimitCycle, "phi0 = {phi0_deg} deg: {r:?}");
    }
}

#[test]
fn the_amplitude_floor() {
    let d = SimOptions::default();
    // 100 atol / settle_tol = 100 · 1e-12 / 1e-6 (module docs, "Settling").
    assert_eq!(amplitude_floor(&d), 1e-4);
    let r = simulate_roll(&roll(&delta80()), 0.05, 0.0, &d).unwrap();
    assert_eq!(r.amplitude_floor, amplitude_floor(&d));
    assert!(r.verdict == Verdict::LimitCycle && r.amplitude_peak > r.amplitude_floor);
}
