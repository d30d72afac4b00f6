//! The outer aero–dynamics iteration (docs/theory.md §3) on synthetic Eq. 2–3 oracles:
//! R3 reproduces Eq. 9 (and the 3-DOF solutions) exactly, R1 converges to its own closed-form
//! fixed point, the iteration counts of the paper, the relaxation, and the typed outcomes.

use crate::common::*;
use crate::oracles::*;
use std::f64::consts::PI;
use wingrock_dynamics::{Case, Kinematics};
use wingrock_model::{ModelError, Reading};
use wingrock_solver::{
    BetaUpdate, Dof, Method, NoLimitCycleReason, OuterIterationOptions, OuterOutcome, PredictOptions, SolverError,
    outer_iteration, predict,
};

/// Eq. 7 for a case: Ω = [−(q̄Sb/I_xx) sin α_s C_lβ]^{1/2}, rad/s.
fn omega_eq7(c: &Case) -> f64 {
    let f = &c.flight;
    (-f.dynamic_pressure() * c.reference.area * c.reference.span / c.mass.ixx * f.alpha_s.sin() * c.derivatives.cl_beta)
        .sqrt()
}

/// The fixed point of the iteration for the Eq. 3 oracle (docs/theory.md §3):
/// $A = -(3\pi/4)c_0/[s c_1 + \kappa(\Omega b/V)c_2]$ with κ = 1 (R3, Eq. 9) or 1/2 + 3π/16 (R1).
fn fixed_point(c: &Case, reading: Reading) -> f64 {
    let d = &c.derivatives;
    let kappa = match reading {
        Reading::Consistent => 1.0,
        Reading::Paper => 0.5 + 3.0 * PI / 16.0,
    };
    let wbv = omega_eq7(c) * c.reference.span / c.flight.speed;
    -0.75 * PI * d.cl_p0 / (c.flight.alpha_s.sin() * d.cl_pbeta + kappa * wbv * d.cl_pp)
}

/// The docs/theory.md §4.1 wing with its exact geometry (c_r = 1 ft, b = 2 tan 10°, S = c_r b/2), the
/// values behind the printed 0.615980 and 0.604371 rad (the rounded b = 0.3527 ft,
/// S = 0.1763 ft² of its table shift the sixth decimal).
fn spec_41() -> Case {
    let mut c = delta80_1dof();
    let t = 10f64.to_radians().tan();
    c.reference.span = 2.0 * t;
    c.reference.area = t;
    c
}

fn one_dof(reading: Reading) -> OuterIterationOptions {
    OuterIterationOptions {
        reading,
        ..Default::default()
    }
}

fn converged(r: &wingrock_solver::OuterIteration) -> (f64, usize) {
    match &r.outcome {
        OuterOutcome::Converged { cycle, iterations, .. } => (cycle.amplitude, *iterations),
        other => panic!("expected convergence, got {other:?}"),
    }
}

/// Rounding bound on the relative amplitude error of the recipe for the docs/theory.md §4.1 set: the
/// zero-rate limits have an error ≤ 16ε/h (h = 1e-4, |C_l| < 1; see wingrock-aero's
/// average_conditions), entering A through C_lp0 (relative 1/|C_lp0|) and C_lpβ (divided by
/// β_ave ≈ 0.15, weighted by s/|D_c|).
fn recipe_rounding(c: &Case) -> f64 {
    let d = &c.derivatives;
    let e = 16.0 * f64::EPSILON / 1e-4;
    let s = c.flight.alpha_s.sin();
    let dc = (s * d.cl_pbeta + omega_eq7(c) * c.reference.span / c.flight.speed * d.cl_pp).abs();
    e * (1.0 / d.cl_p0.abs() + s / (0.15 * dc))
}

#[test]
fn consistent_reading_reproduces_eq9_in_two_iterations() {
    let case = spec_41();
    let r = outer_iteration(
        &constant_oracle(&case),
        &case.flight,
        &case.mass,
        &one_dof(Reading::Consistent),
    )
    .unwrap();
    let (a, iterations) = converged(&r);
    let eq9 = predict(
        &case,
        &PredictOptions {
            dof: Dof::One,
            method: Method::Paper,
            kinematics: Kinematics::Paper,
        },
    )
    .unwrap()
    .outcome
    .cycles()[0]
        .amplitude;
    // R3's derivatives do not depend on β_ave for the Eq. 3 oracle: the first update is
    // already the fixed point and the second confirms it (docs/theory.md §3: "in 2 iterations").
    assert!(iterations <= 3, "{iterations}");
    assert_eq!(iterations, 2);
    assert!((a / eq9 - 1.0).abs() <= recipe_rounding(&case), "{a} vs {eq9}");
    assert!((a / fixed_point(&case, Reading::Consistent) - 1.0).abs() <= recipe_rounding(&case));
    // The printed 0.615980 of docs/theory.md §3 rad (6 decimals).
    assert!((a - 0.615980).abs() <= 5e-7, "{a}");
}

#[test]
fn paper_reading_converges_to_its_closed_form_fixed_point() {
    let case = spec_41();
    // A tight tolerance, so that the remaining iteration error ((2/s)|m|/(1+|m|)·tol with
    // m ≈ −0.14, i.e. ≈ 5e-12 rad) is below the recipe's rounding.
    let opts = OuterIterationOptions {
        abs_tolerance: 1e-11,
        rel_tolerance: 0.0,
        ..one_dof(Reading::Paper)
    };
    let r = outer_iteration(&constant_oracle(&case), &case.flight, &case.mass, &opts).unwrap();
    let (a, _) = converged(&r);
    let want = fixed_point(&case, Reading::Paper);
    assert!(
        (a / want - 1.0).abs() <= recipe_rounding(&case) + 1e-10,
        "{a} vs {want}"
    );
    // The printed 0.604371 of docs/theory.md §3 rad (6 decimals): R1 is 1.9% below Eq. 9 here.
    assert!((a - 0.604371).abs() <= 5e-7, "{a}");
}

#[test]
fn iteration_counts_match_the_paper_at_its_tolerance() {
    let case = delta80_1dof();
    let oracle = constant_oracle(&case);
    // "Normally three iterations": a 0.01° tolerance on β_ave gives 4 evaluations (docs/theory.md §3).
    let coarse = OuterIterationOptions {
        abs_tolerance: 0.01f64.to_radians(),
        rel_tolerance: 0.0,
        ..one_dof(Reading::Paper)
    };
    let r = outer_iteration(&oracle, &case.flight, &case.mass, &coarse).unwrap();
    assert_eq!(converged(&r).1, 4);
    // The default 1e-6 rad + 1e-6 relative: the R1 map contracts by |m| ≈ 0.142 per
    // iteration from |Δβ| ≈ 0.027 rad at the first, so the k-th correction (from 0) is below
    // 1.15e-6 rad for k ≥ log(0.027/1.15e-6)/log(1/0.142) ≈ 5.1: the 7th evaluation.
    let r = outer_iteration(&oracle, &case.flight, &case.mass, &one_dof(Reading::Paper)).unwrap();
    assert_eq!(converged(&r).1, 7);
    // The contraction alternates quickly (m > −1/3): no relaxation is applied.
    assert!(r.history.iter().all(|s| s.relaxation == 1.0));
    // Each step's derivatives are R1's closed form at its own (β_ave, p̄_ave).
    let d = &case.derivatives;
    for s in &r.history {
        let x = s.derivatives.expect("derivatives at every step");
        assert!((x.cl_p0 - (d.cl_p0 + d.cl_pp * s.pbar_ave)).abs() < 1e-10);
        assert!((x.cl_pbeta - (d.cl_pbeta - d.cl_pp * s.pbar_ave / s.beta_ave)).abs() < 1e-9);
        let a_k = 2.0 * s.phi_ave;
        assert!((s.pbar_ave - s.omega_ave * a_k * case.reference.span / (4.0 * case.flight.speed)).abs() < 1e-15);
    }
}

#[test]
fn slow_oscillation_is_under_relaxed() {
    // Pure |p̄| damping (C_lpβ = 0): under R1 the map A_k → A_{k+1} is affine with slope
    // m = −(3π/16)(Ωb/V)c2/(s c1 + (Ωb/2V)c2) = −3π/8 ≈ −1.18, so the plain iteration
    // oscillates outward; relaxed by 1/2 its slope is (1 + m)/2 ≈ −0.09. C_lp0 = 0.005 puts the
    // fixed point at 0.26 rad; the start β_ave = 0.08 rad keeps the first iterate positive.
    let mut case = delta80_1dof();
    case.derivatives.cl_p0 = 0.005;
    case.derivatives.cl_pbeta = 0.0;
    let oracle = constant_oracle(&case);
    let relaxed = OuterIterationOptions {
        beta_start: 0.08,
        ..one_dof(Reading::Paper)
    };
    let r = outer_iteration(&oracle, &case.flight, &case.mass, &relaxed).unwrap();
    let (a, _) = converged(&r);
    assert!(r.history.iter().any(|s| s.relaxation == 0.5));
    // The reported cycle is the unrelaxed image f(A_k): its error is |m|/(1 − m)·(2/s)|Δβ|
    // with |Δβ| ≤ 1e-6 + 1e-6 β_ave at convergence.
    let m = -3.0 * PI / 8.0;
    let bound = m.abs() / (1.0 - m) * 4.0 * (1e-6 + 1e-6 * 0.1);
    let want = fixed_point(&case, Reading::Paper);
    assert!((a - want).abs() <= bound, "{a} vs {want}");
    let plain = OuterIterationOptions {
        relaxation: 1.0,
        ..relaxed
    };
    let r = outer_iteration(&oracle, &case.flight, &case.mass, &plain).unwrap();
    assert!(r.cycle().is_none(), "{:?}", r.outcome);
}

#[test]
fn three_dof_consistent_reading_reproduces_the_direct_solutions() {
    let case = delta76_300fps();
    let oracle = constant_oracle(&case);
    for method in [Method::Paper, Method::HarmonicBalance] {
        let direct = predict(
            &case,
            &PredictOptions {
                dof: Dof::Three,
                method,
                kinematics: Kinematics::Paper,
            },
        )
        .unwrap();
        let direct = direct.outcome.cycles();
        assert!(!direct.is_empty());
        for update in [BetaUpdate::SinAlpha, BetaUpdate::ModeRatio] {
            let opts = OuterIterationOptions {
                dof: Dof::Three,
                method,
                reading: Reading::Consistent,
                beta_update: update,
                ..Default::default()
            };
            let r = outer_iteration(&oracle, &case.flight, &case.mass, &opts).unwrap();
            let (a, n) = converged(&r);
            assert!(n <= 3, "{method:?} {update:?}: {n}");
            let nearest = direct
                .iter()
                .map(|c| c.amplitude)
                .min_by(|x, y| (x - a).abs().total_cmp(&(y - a).abs()))
                .unwrap();
            // The oracle's derivatives are exact to the recipe's rounding (≈ 1e-11 relative
            // per derivative); HB1's own Newton tolerance is far below 1e-8.
            assert!(
                (a / nearest - 1.0).abs() < 1e-8,
                "{method:?} {update:?}: {a} vs {nearest}"
            );
        }
    }
}

#[test]
fn three_dof_paper_reading_is_self_consistent_at_convergence() {
    // Set C: the paper's R1 reading converges there (on set B its C_lp0 at the average rate
    // is already stabilizing at the first iteration: A ≤ 0).
    let case = delta76_30fps_alpha35();
    let opts = OuterIterationOptions {
        dof: Dof::Three,
        method: Method::Paper,
        reading: Reading::Paper,
        beta_update: BetaUpdate::ModeRatio,
        ..Default::default()
    };
    let r = outer_iteration(&constant_oracle(&case), &case.flight, &case.mass, &opts).unwrap();
    let OuterOutcome::Converged {
        cycle,
        beta_ave,
        pbar_ave,
        residual,
        ..
    } = &r.outcome
    else {
        panic!("{:?}", r.outcome)
    };
    // Eq. 26 with G (docs/theory.md §1.4) and Eq. 25 with the cycle's own Ω, to the convergence tolerance
    // (1e-6 rad + 1e-6 β_ave in β; p̄ scales with it by Ωb/(2VG)).
    let tol = 1e-6 + 1e-6 * beta_ave;
    assert!(*residual <= tol);
    assert!((0.5 * cycle.amplitude * cycle.g - beta_ave).abs() <= tol);
    let pbar = cycle.omega * cycle.amplitude * case.reference.span / (4.0 * case.flight.speed);
    let scale = cycle.omega * case.reference.span / (2.0 * case.flight.speed * cycle.g);
    assert!((pbar - pbar_ave).abs() <= 2.0 * tol * scale, "{pbar} vs {pbar_ave}");
}

#[test]
fn no_limit_cycle_is_reported_at_the_iteration_it_happens() {
    // Stable basic damping with stabilizing nonlinear damping: A ≤ 0 (decay).
    let mut case = delta80_1dof();
    case.derivatives.cl_p0 = -0.05;
    for reading in [Reading::Paper, Reading::Consistent] {
        let r = outer_iteration(&constant_oracle(&case), &case.flight, &case.mass, &one_dof(reading)).unwrap();
        match &r.outcome {
            OuterOutcome::NoLimitCycle {
                reason: NoLimitCycleReason::AmplitudeNotPositive { amplitude },
                iteration: 1,
            } => assert!(*amplitude <= 0.0),
            other => panic!("{other:?}"),
        }
        assert_eq!(r.history.len(), 1);
    }
    // No restoring moment: Ω² ≤ 0 before any damping is differenced.
    let mut case = delta80_1dof();
    case.derivatives.cl_beta = 0.1;
    let r = outer_iteration(
        &constant_oracle(&case),
        &case.flight,
        &case.mass,
        &one_dof(Reading::Paper),
    )
    .unwrap();
    assert!(matches!(
        r.outcome,
        OuterOutcome::NoLimitCycle {
            reason: NoLimitCycleReason::OmegaSquaredNotPositive { .. },
            iteration: 1
        }
    ));
    assert!(r.history[0].derivatives.is_none());
    // The step keeps the secant Cl_beta it failed on (constant data: the secant is the value,
    // up to the rounding of a difference quotient over beta_ave = 10 deg), and the explanation
    // names it with the iteration and the sideslip.
    assert!((r.history[0].cl_beta - 0.1).abs() < 1e-12, "{}", r.history[0].cl_beta);
    let words = r.no_cycle_explanation(None).unwrap();
    assert!(
        words.contains("Cl_beta at beta_ave is +0.10000") && words.contains("outer iteration 1"),
        "{words}"
    );
    assert!(words.contains("beta_ave = 10.000 deg"), "{words}");
}

#[test]
fn an_amplitude_beyond_ninety_degrees_is_no_limit_cycle() {
    // Tiny nonlinear damping: Eq. 9 gives A far above pi/2, where the small-angle model means
    // nothing; the iteration must stop there instead of asking the oracle at beta_ave > 90 deg.
    let mut case = delta80_1dof();
    case.derivatives.cl_pbeta = -0.001;
    case.derivatives.cl_pp = -0.001;
    let r = outer_iteration(
        &constant_oracle(&case),
        &case.flight,
        &case.mass,
        &one_dof(Reading::Paper),
    )
    .unwrap();
    match &r.outcome {
        OuterOutcome::NoLimitCycle {
            reason: NoLimitCycleReason::NoAdmissibleRoot { detail, .. },
            iteration: 1,
        } => assert!(detail.contains("exceeds"), "{detail}"),
        other => panic!("{other:?}"),
    }
    // Issue 13: `predict` applies the one admissibility rule, so the inadmissible amplitude
    // never reaches the history as a number.
    assert!(r.history[0].amplitude.is_none(), "{:?}", r.history[0]);
}

#[test]
fn hitting_the_cap_returns_no_number() {
    let case = delta80_1dof();
    let opts = OuterIterationOptions {
        max_iterations: 2,
        ..one_dof(Reading::Paper)
    };
    let r = outer_iteration(&constant_oracle(&case), &case.flight, &case.mass, &opts).unwrap();
    match r.outcome {
        OuterOutcome::NotConverged { iterations, residual } => {
            assert_eq!(iterations, 2);
            assert!(residual > 1e-6 && residual.is_finite());
        }
        ref other => panic!("{other:?}"),
    }
    assert!(r.cycle().is_none());
    let json = serde_json::to_value(&r).unwrap();
    assert_eq!(json["outcome"]["kind"], "not_converged");
    assert_eq!(json["history"].as_array().unwrap().len(), 2);
}

#[test]
fn converged_result_serializes() {
    let case = delta80_1dof();
    let r = outer_iteration(
        &constant_oracle(&case),
        &case.flight,
        &case.mass,
        &one_dof(Reading::Consistent),
    )
    .unwrap();
    let json = serde_json::to_value(&r).unwrap();
    assert_eq!(json["outcome"]["kind"], "converged");
    assert!(json["outcome"]["cycle"]["amplitude"].as_f64().unwrap() > 0.6);
    assert_eq!(json["history"][0]["derivatives"]["reading"], "consistent");
}

#[test]
fn bad_inputs_and_out_of_table_states_are_errors() {
    let case = delta80_1dof();
    let oracle = constant_oracle(&case);
    let mut flight = case.flight;
    flight.alpha_s = 70f64.to_radians(); // outside the oracle's 5°–60°
    let e = outer_iteration(&oracle, &flight, &case.mass, &one_dof(Reading::Paper)).unwrap_err();
    assert!(
        matches!(e, SolverError::Aero(ModelError::OutOfTableRange { field: "alpha", .. })),
        "{e}"
    );
    for opts in [
        OuterIterationOptions {
            beta_start: 0.0,
            ..Default::default()
        },
        OuterIterationOptions {
            relaxation: 1.5,
            ..Default::default()
        },
        OuterIterationOptions {
            max_iterations: 0,
            ..Default::default()
        },
    ] {
        let e = outer_iteration(&oracle, &case.flight, &case.mass, &opts).unwrap_err();
        assert!(matches!(e, SolverError::InvalidInput { .. }), "{e}");
    }
    // 3-DOF needs the full mass properties.
    let opts = OuterIterationOptions {
        dof: Dof::Three,
        ..Default::default()
    };
    assert!(outer_iteration(&oracle, &case.flight, &case.mass, &opts).is_err());
}

mod properties {
    //! Random Eq. 3 oracles with a chosen fixed point: R3 lands on Eq. 9, R1 on its own closed
    //! form, from starts within ±50% of the fixed point.

    use super::*;
    use proptest::prelude::*;

    /// The case with C_lp0 chosen so that the `reading`'s fixed point is `target` rad.
    fn case_for(target: f64, cl_beta: f64, c1: f64, c2: f64, alpha_deg: f64, reading: Reading) -> Case {
        let mut c = delta80_1dof();
        c.flight.alpha_s = alpha_deg.to_radians();
        c.derivatives.cl_beta = cl_beta;
        c.derivatives.cl_pbeta = c1;
        c.derivatives.cl_pp = c2;
        c.derivatives.cl_p0 = 1.0;
        // fixed_point is linear in C_lp0.
        c.derivatives.cl_p0 = target / fixed_point(&c, reading);
        c
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

        #[test]
        fn both_readings_reach_their_fixed_points(
            target in 0.05f64..1.2,
            cl_beta in -0.2f64..-0.05,
            c1 in -0.5f64..-0.15,
            c2 in -1.5f64..0.0,
            alpha_deg in 15.0f64..40.0,
            start in 0.5f64..1.5,
        ) {
            for reading in [Reading::Consistent, Reading::Paper] {
                let case = case_for(target, cl_beta, c1, c2, alpha_deg, reading);
                let s = case.flight.alpha_s.sin();
                let opts = OuterIterationOptions {
                    reading,
                    beta_start: 0.5 * s * target * start,
                    ..Default::default()
                };
                let r = outer_iteration(&constant_oracle(&case), &case.flight, &case.mass, &opts).unwrap();
                let (a, n) = converged(&r);
                // R1's map has slope m = −(3π/16)w c2/(s c1 + w c2/2), w = Ωb/V; |m| ≤ 0.53 on
                // these ranges. The reported A = f(A_k) is within |m|/(1 − m)·(2/s)|Δβ| of the
                // fixed point; the recipe's rounding adds ≈ 16ε/h over β_ave, C_lp0 (relative).
                let w = omega_eq7(&case) * case.reference.span / case.flight.speed;
                let d = &case.derivatives;
                let m = match reading {
                    Reading::Consistent => { prop_assert_eq!(n, 2); 0.0 }
                    Reading::Paper => -(3.0 * PI / 16.0) * w * c2 / (s * c1 + 0.5 * w * c2),
                };
                let beta = 0.5 * s * target;
                let iteration = m.abs() / (1.0 - m) * (2.0 / s) * (1e-6 + 1e-6 * beta);
                let dc = (s * c1 + w * c2).abs();
                let rounding = 16.0 * f64::EPSILON / 1e-4 * (1.0 / d.cl_p0.abs() + s / (beta * dc)) * target;
                prop_assert!((a - target).abs() <= iteration + rounding,
                    "{:?}: A = {} vs {}, bound {} + {}", reading, a, target, iteration, rounding);
            }
        }
    }
}
