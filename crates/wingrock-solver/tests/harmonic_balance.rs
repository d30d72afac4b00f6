//! HB1 (docs/theory.md §2.5) against the time domain of Eqs. 12–14: the settled simulation
//! (`simulate_3dof`) and the exact periodic orbit with its Floquet multipliers (shooting), on
//! the constructed 76° delta sets of [`crate::common`].
//!
//! Tolerances: docs/theory.md §4.2 measured HB1 within 1% in amplitude and 0.1% in period of the
//! simulations on every set it tried; the brief for these tests asks for 1% and 0.2%. The mode
//! ratios β/φ, ψ/φ are first harmonics of the same truncated expansion as A, so the same 1%
//! holds for their magnitudes and 0.01 rad for their phases. The paper's Eqs. 19–22 are only
//! printed for information (docs/theory.md §4.2: never assert them against a simulation).

use crate::common::*;
use wingrock_dynamics::simulate::{SimOptions, Verdict, simulate_3dof};
use wingrock_dynamics::{Case, Kinematics, ThreeDof, periodic_orbit_3dof};
use wingrock_solver::{Dof, LimitCycle, Method, Outcome, PredictOptions, predict};

const AMPLITUDE_TOL: f64 = 0.01;
const PERIOD_TOL: f64 = 0.002;
const RATIO_TOL: f64 = 0.01;
const PHASE_TOL: f64 = 0.01;

fn opts(method: Method, kinematics: Kinematics) -> PredictOptions {
    PredictOptions {
        dof: Dof::Three,
        method,
        kinematics,
    }
}

fn hb1(case: &Case, kinematics: Kinematics) -> LimitCycle {
    let p = predict(case, &opts(Method::HarmonicBalance, kinematics)).unwrap();
    let Outcome::LimitCycles(c) = p.outcome else {
        panic!("HB1 found no cycle: {:?}", p.outcome)
    };
    assert_eq!(c.len(), 1, "{c:?}");
    assert!(!p.onset.unwrap().origin_stable, "these sets have an unstable origin");
    c.into_iter().next().unwrap()
}

/// Compare HB1 with the simulation (from a 0.05 rad roll disturbance at rest) and with the
/// periodic orbit from shooting; print the errors of HB1 and of the paper.
fn check_against_time_domain(name: &str, case: &Case, kinematics: Kinematics) {
    let c = hb1(case, kinematics);
    assert!(c.stable, "{name}: HB1 labels the cycle unstable");
    assert!(c.growth_rate < 0.0);
    let model = ThreeDof::from_case(case, kinematics);

    let m = simulate_3dof(&model, [0.0, 0.05, 0.0, 0.0, 0.0], &SimOptions::default()).unwrap();
    assert_eq!(m.verdict, Verdict::LimitCycle, "{name}");
    assert!(m.settled, "{name}: simulation did not settle");
    let period = m.period.unwrap();
    let da = rel(m.amplitude_first_harmonic, c.amplitude);
    let dt = rel(period, c.period);
    assert!(
        da.abs() < AMPLITUDE_TOL,
        "{name}: HB1 amplitude error {:.4}%",
        100.0 * da
    );
    assert!(dt.abs() < PERIOD_TOL, "{name}: HB1 period error {:.4}%", 100.0 * dt);
    let beta = m.beta_over_phi.unwrap();
    let psi = m.psi_over_phi.unwrap();
    assert!(
        rel(beta.magnitude, c.g).abs() < RATIO_TOL,
        "{name}: |b| {} vs {}",
        c.g,
        beta.magnitude
    );
    assert!(
        (beta.phase_rad - c.beta_phase).abs() < PHASE_TOL,
        "{name}: arg b {} vs {}",
        c.beta_phase,
        beta.phase_rad
    );
    assert!(
        rel(psi.magnitude, c.h).abs() < RATIO_TOL,
        "{name}: |s| {} vs {}",
        c.h,
        psi.magnitude
    );
    let dpsi =
        (psi.phase_rad - c.psi_phase + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
    assert!(
        dpsi.abs() < PHASE_TOL,
        "{name}: arg s {} vs {}",
        c.psi_phase,
        psi.phase_rad
    );

    let orbit = periodic_orbit_3dof(&model, c.amplitude, None).unwrap();
    let da_orbit = rel(orbit.amplitude_first_harmonic, c.amplitude);
    let dt_orbit = rel(orbit.period, c.period);
    assert!(
        da_orbit.abs() < AMPLITUDE_TOL,
        "{name}: HB1 vs orbit amplitude {:.4}%",
        100.0 * da_orbit
    );
    assert!(
        dt_orbit.abs() < PERIOD_TOL,
        "{name}: HB1 vs orbit period {:.4}%",
        100.0 * dt_orbit
    );
    assert_eq!(
        orbit.stable, c.stable,
        "{name}: Floquet {:?}",
        orbit.floquet_multipliers
    );

    let paper = predict(case, &opts(Method::Paper, kinematics)).unwrap();
    let paper_note = match &paper.outcome {
        Outcome::LimitCycles(p) => format!(
            "paper A = {:.4} rad ({:+.1}%), T = {:.4} s ({:+.2}%)",
            p[0].amplitude,
            100.0 * rel(m.amplitude_first_harmonic, p[0].amplitude),
            p[0].period,
            100.0 * rel(period, p[0].period)
        ),
        Outcome::NoLimitCycle { reason } => format!("paper: no limit cycle ({reason})"),
    };
    eprintln!(
        "{name} ({kinematics:?}): sim A1 = {:.6} rad, T = {:.6} s; HB1 A = {:.6} ({:+.4}%), T = {:.6} ({:+.4}%); \
         orbit ({:+.4}%, {:+.4}%); {paper_note}",
        m.amplitude_first_harmonic,
        period,
        c.amplitude,
        100.0 * da,
        c.period,
        100.0 * dt,
        100.0 * da_orbit,
        100.0 * dt_orbit,
    );
}

#[test]
fn hb1_matches_time_domain_30fps() {
    check_against_time_domain("A 30 ft/s alpha 30", &delta76_30fps(), Kinematics::Paper);
}

#[test]
fn hb1_matches_time_domain_300fps() {
    check_against_time_domain("B 300 ft/s alpha 25", &delta76_300fps(), Kinematics::Paper);
}

#[test]
fn hb1_matches_time_domain_30fps_alpha35() {
    check_against_time_domain("C 30 ft/s alpha 35", &delta76_30fps_alpha35(), Kinematics::Paper);
}

#[test]
fn hb1_matches_time_domain_with_exact_gravity_kinematics() {
    // g sin φ in Eq. 12 and the describing function 2J₁(A)/A in HB1.
    check_against_time_domain("A 30 ft/s alpha 30", &delta76_30fps(), Kinematics::Exact);
}

#[test]
fn stable_origin_decays_and_hb1_finds_no_root() {
    let case = delta76_300fps_stable();
    let p = predict(&case, &opts(Method::HarmonicBalance, Kinematics::Paper)).unwrap();
    assert!(p.onset.as_ref().unwrap().origin_stable);
    let Outcome::NoLimitCycle { reason } = &p.outcome else {
        panic!("HB1 found {:?}", p.outcome)
    };
    let text = reason.to_string();
    assert!(text.starts_with("no admissible root: "), "{text}");
    assert!(text.contains("decays"), "{text}");

    // The least stable mode decays at σ ≈ −0.022 1/s: a 0.05 rad disturbance falls below the
    // simulator's decay threshold (1e-6 of its largest amplitude) in about 630 s; 3000 s bounds
    // the run.
    let model = ThreeDof::from_case(&case, Kinematics::Paper);
    let sim = SimOptions {
        max_time: 3000.0,
        ..SimOptions::default()
    };
    let m = simulate_3dof(&model, [0.0, 0.05, 0.0, 0.0, 0.0], &sim).unwrap();
    assert_eq!(m.verdict, Verdict::Decays, "{m:?}");

    // For information: the paper predicts a stable cycle here (docs/theory.md §4.2 found the same).
    let paper = predict(&case, &opts(Method::Paper, Kinematics::Paper)).unwrap();
    eprintln!(
        "D (stable origin): simulation decays; HB1: {text}; paper: {:?}",
        paper.outcome.cycles().first()
    );
}
