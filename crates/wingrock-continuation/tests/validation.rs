//! Continuation against the closed forms, the quadrature averaging and HB1.
//!
//! Tolerances are those measured for the first-order theory (docs/theory.md §4.1 for 1-DOF,
//! §4.2 for HB1), never the program's own output.

use std::f64::consts::PI;
use wingrock_asymptotic::{averaging, closed_form};
use wingrock_continuation::*;
use wingrock_dynamics::reference_cases::{delta80_spec_4_1, flying_wing_76_300fps};
use wingrock_dynamics::{Case, Eq5Roll, Kinematics, PolynomialRoll};
use wingrock_solver::{Dof, Method, Outcome, PredictOptions, predict};

/// docs/theory.md §4.1, "Tolerances a test can assert": first-order amplitude and period
/// errors against the exact orbit by ε = L_p0/Ω.
fn first_order_tolerance(epsilon: f64) -> f64 {
    let e = epsilon.abs();
    if e <= 0.1 {
        5e-4
    } else if e <= 0.3 {
        3e-3
    } else {
        3e-2
    }
}

fn roll_family(case: Case, key: &str) -> CaseFamily {
    CaseFamily::new(case, Parameter::from_key(key).unwrap(), Dof::One, Kinematics::Paper).unwrap()
}

/// Every point of `branch` against Eq. 9 at its parameter, within the §4.1 tolerance of its ε.
fn assert_matches_eq9(fam: &CaseFamily, branch: &Branch, expect_stable: bool) {
    assert!(branch.points.len() > 20, "{} points", branch.points.len());
    let (mut wa, mut wt, mut we) = (0.0f64, 0.0f64, 0.0f64);
    for p in &branch.points {
        let m = Eq5Roll::from_case(&fam.case_at(p.parameter).unwrap(), Kinematics::Paper);
        let c = closed_form::limit_cycle(&m).unwrap();
        let tol = first_order_tolerance(c.epsilon);
        let (ea, et) = (p.amplitude / c.amplitude - 1.0, p.period / c.period - 1.0);
        assert!(
            ea.abs() <= tol,
            "{} = {}: A {} against Eq. 9 {} ({ea:e})",
            fam.parameter.key(),
            p.parameter,
            p.amplitude,
            c.amplitude
        );
        assert!(
            et.abs() <= tol,
            "{} = {}: T {} against {} ({et:e})",
            fam.parameter.key(),
            p.parameter,
            p.period,
            c.period
        );
        assert_eq!(p.stable, expect_stable, "stability at {}", p.parameter);
        // One multiplier (planar flow), real and positive; stable iff below 1.
        assert_eq!(p.multipliers.len(), 1);
        assert!(p.multipliers[0].1 == 0.0 && p.multipliers[0].0 > 0.0);
        (wa, wt, we) = (wa.max(ea.abs()), wt.max(et.abs()), we.max(c.epsilon.abs()));
    }
    eprintln!(
        "1-DOF {} branch ({:?}, {} points, eps <= {we:.3}): worst |A/A_Eq9 - 1| = {wa:.2e}, |T/T_Eq8 - 1| = {wt:.2e}",
        fam.parameter.key(),
        branch.start,
        branch.points.len()
    );
}

#[test]
fn one_dof_branch_in_cl_p0_matches_eq9_from_the_hopf_point() {
    let fam = roll_family(delta80_spec_4_1(), "Cl_p0");
    let range = ParameterRange::new(-0.02, 0.12).unwrap();
    let d = diagram(&fam, &range, &[], &ContinuationOptions::default()).unwrap();
    // The linear onset of Eq. 5 is L_p0 = 0, i.e. C_lp0 = 0 exactly; the bisection stops at
    // 1e-12 of the range; the trim's damping comes from a central difference in the rate with
    // h = 1e-7 rad/s (wingrock_solver::linear_stability_roll), which reads L_pp|p|p as
    // L_pp h: an offset of |L_pp| h/(L_p0/C_lp0) = 0.0085e-7/2.414 = 3.5e-10 in C_lp0.
    let hopf: Vec<_> = d
        .special_points
        .iter()
        .filter(|s| s.kind == SpecialKind::Hopf)
        .collect();
    assert_eq!(hopf.len(), 1);
    assert!(hopf[0].parameter.abs() < 5e-10, "{}", hopf[0].parameter);
    assert_eq!(d.branches.len(), 1);
    let b = &d.branches[0];
    assert_eq!(b.start, BranchStart::Hopf);
    assert_matches_eq9(&fam, b, true);
    // A = 0.616 (C_lp0/0.05) reaches π/2 at C_lp0 = 0.1275 > 0.12: the range ends the branch.
    assert_eq!(b.end, BranchEnd::ParameterBound { parameter: 0.12 });
    assert!(
        d.special_points.iter().all(|s| s.kind == SpecialKind::Hopf),
        "{:?}",
        d.special_points
    );
    // Eq. 9 is drawn alongside: one stable root for C_lp0 > 0, none below.
    let fo = &d.first_order[0];
    assert_eq!(fo.method, FirstOrderMethod::Averaging);
    assert!(fo.points.iter().all(|c| c.parameter > 0.0 && c.stable));
}

#[test]
fn one_dof_branch_ends_over_pi_over_2_when_the_range_allows() {
    let fam = roll_family(delta80_spec_4_1(), "Cl_p0");
    let range = ParameterRange::new(-0.02, 0.2).unwrap();
    let b = continue_from_hopf(&fam, 0.0, &range, &ContinuationOptions::default()).unwrap();
    match b.end {
        // Eq. 9 reaches π/2 at C_lp0 = 0.05 (π/2)/0.61598 = 0.1275; the exact orbit within 0.05 %.
        BranchEnd::AmplitudeOverLimit { parameter, amplitude } => {
            assert!(amplitude > PI / 2.0);
            assert!((parameter / 0.1275 - 1.0).abs() < 0.02, "{parameter}");
        }
        e => panic!("{e:?}"),
    }
    assert!(b.points.iter().all(|p| p.amplitude <= PI / 2.0));
}

#[test]
fn subcritical_threshold_branch_is_unstable_and_matches_eq9() {
    // docs/theory.md §4.1's unstable cycle: C_lp0 = -0.02, C_lpβ = +0.3, C_lpp = 0, A = π/10.
    let mut case = delta80_spec_4_1();
    case.derivatives.cl_p0 = -0.02;
    case.derivatives.cl_pbeta = 0.3;
    case.derivatives.cl_pp = 0.0;
    let fam = roll_family(case, "Cl_p0");
    let range = ParameterRange::new(-0.08, 0.01).unwrap();
    let [fwd, back] = continue_from_cycle(&fam, -0.02, 0.3, &range, &ContinuationOptions::default()).unwrap();
    // From the threshold cycle toward C_lp0 → 0 the amplitude falls to the Hopf point.
    assert!(
        matches!(fwd.end, BranchEnd::ReturnedToTrim { parameter } if parameter.abs() < 2e-4),
        "{:?}",
        fwd.end
    );
    assert_matches_eq9(&fam, &fwd, false);
    assert_matches_eq9(&fam, &back, false);
    // The start is the π/10 cycle, shot to 2e-8 rad (docs/validation/core.md).
    assert!((fwd.points[0].amplitude - PI / 10.0).abs() < 1e-4 * PI / 10.0);
}

/// A subcritical Hopf with a fold: $\ddot\varphi = -\varphi + a_2\dot\varphi + a_4|\varphi|\dot\varphi +
/// a_6\varphi^2\dot\varphi$ with $a_4 = 0.05 > 0$ (destabilising) and $a_6 = -0.1$ (stabilising).
/// Averaged, $F(a) = (a/2)[a_2 + (4a/3\pi)a_4 + a_6a^2/4]$: an unstable cycle born at $a_2 = 0$,
/// turning where $a_2 = -(4a/3\pi)a_4 - a_6a^2/4$ is least, $a = 8a_4/(3\pi|a_6|) = 0.4244$.
#[test]
fn fold_of_a_subcritical_polynomial_model_matches_the_quadrature_averaging_fold() {
    let model = PolynomialRoll {
        phi: -1.0,
        absphi_phidot: 0.05,
        phi2_phidot: -0.1,
        ..Default::default()
    };
    let fam = PolynomialFamily {
        model,
        coefficient: PolynomialCoefficient::PhiDot,
    };
    let range = ParameterRange::new(-0.01, 0.01).unwrap();
    let d = diagram(&fam, &range, &[], &ContinuationOptions::default()).unwrap();
    let folds: Vec<_> = d
        .special_points
        .iter()
        .filter(|s| s.kind == SpecialKind::Fold)
        .collect();
    assert_eq!(folds.len(), 1, "{:?}", d.special_points);
    // The quadrature averaging's fold, independently: a_2(a) = -2F(a; a_2 = 0)/a is the
    // parameter of the averaged cycle of amplitude a; its minimum is the fold. Golden section.
    let a2_of = |a: f64| {
        let m = fam.model_at(0.0);
        -2.0 * averaging::averaged_rates(&m, a).unwrap().amplitude_rate / a
    };
    let (mut lo, mut hi) = (0.05, 1.2);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..100 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if a2_of(x1) < a2_of(x2) { hi = x2 } else { lo = x1 }
    }
    let (a_fold, a2_fold) = (0.5 * (lo + hi), a2_of(0.5 * (lo + hi)));
    eprintln!(
        "fold: averaging a = {a_fold}, a2 = {a2_fold}; continuation {:?}",
        d.special_points
    );
    // The closed form above agrees with the quadrature to rounding (docs/theory.md §2.1).
    assert!((a_fold - 8.0 * 0.05 / (3.0 * PI * 0.1)).abs() < 1e-6);
    // ε = (size of the balanced damping terms)/Ω = (4a/3π)a_4 = 0.009 ≤ 0.1, so the §4.1
    // first-order tolerance is 0.05 % in amplitude. The fold parameter is a difference of
    // two such terms; its first-order error is bounded by the same fraction of their size.
    let term = 4.0 * a_fold / (3.0 * PI) * 0.05;
    let f = folds[0];
    assert!(
        (f.amplitude / a_fold - 1.0).abs() <= 5e-4,
        "fold A {} against {}",
        f.amplitude,
        a_fold
    );
    assert!(
        (f.parameter - a2_fold).abs() <= 5e-4 * term,
        "fold a2 {} against {}",
        f.parameter,
        a2_fold
    );
    // Unstable below the fold, stable above it: the one multiplier crosses +1 there.
    let b = &d.branches[0];
    for p in &b.points {
        assert_eq!(
            p.stable,
            p.amplitude > f.amplitude,
            "A = {} mu = {:?}",
            p.amplitude,
            p.multipliers
        );
    }
    assert_eq!(d.first_order[0].method, FirstOrderMethod::Averaging);
}

#[test]
fn three_dof_branch_in_alpha_matches_hb1_within_one_percent() {
    let case = flying_wing_76_300fps();
    let fam = CaseFamily::new(case, Parameter::Alpha, Dof::Three, Kinematics::Paper).unwrap();
    // The range takes in the linear onset (the 4×4 trim eigenvalues cross at α ≈ 51°), so the
    // branch from the Hopf point and the one through the 25° cycle must be the same one.
    let range = ParameterRange::new(15f64.to_radians(), 55f64.to_radians()).unwrap();
    let start = CycleStart {
        parameter: 25f64.to_radians(),
        amplitude_guess: 0.75,
    };
    let d = diagram(&fam, &range, &[start], &ContinuationOptions::default()).unwrap();
    assert!(d.failed_starts.is_empty(), "{:?}", d.failed_starts);
    assert_eq!(d.branches.len(), 1, "the 25 deg cycle lies on the Hopf branch");
    assert_eq!(d.branches[0].start, BranchStart::Hopf);
    assert!(
        matches!(d.branches[0].end, BranchEnd::AmplitudeOverLimit { .. }),
        "{:?}",
        d.branches[0].end
    );
    let mut compared = 0;
    let mut worst = 0.0f64;
    let mut worst_t = 0.0f64;
    for b in &d.branches {
        for p in &b.points {
            let opts = PredictOptions {
                dof: Dof::Three,
                method: Method::HarmonicBalance,
                kinematics: Kinematics::Paper,
            };
            let Ok(pred) = predict(&fam.case_at(p.parameter).unwrap(), &opts) else {
                continue;
            };
            let Outcome::LimitCycles(cs) = pred.outcome else {
                continue;
            };
            let c = cs
                .iter()
                .min_by(|x, y| {
                    (x.amplitude - p.amplitude)
                        .abs()
                        .total_cmp(&(y.amplitude - p.amplitude).abs())
                })
                .unwrap();
            // docs/theory.md §4.2: HB1 within 1 % in amplitude and 0.1 % in period of the
            // simulated cycle; the solver tests assert 1 % and 0.2 %.
            let (ea, et) = (p.amplitude / c.amplitude - 1.0, p.period / c.period - 1.0);
            assert!(
                ea.abs() <= 1e-2,
                "alpha {} deg: A {} HB1 {}",
                p.parameter.to_degrees(),
                p.amplitude,
                c.amplitude
            );
            assert!(
                et.abs() <= 2e-3,
                "alpha {} deg: T {} HB1 {}",
                p.parameter.to_degrees(),
                p.period,
                c.period
            );
            assert_eq!(p.stable, c.stable, "alpha {} deg", p.parameter.to_degrees());
            compared += 1;
            worst = worst.max(ea.abs());
            worst_t = worst_t.max(et.abs());
        }
    }
    eprintln!(
        "3-DOF alpha branch: {compared} points against HB1, worst amplitude error {worst:.2e}, period {worst_t:.2e}"
    );
    assert!(compared > 40, "{compared}");
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    assert!(matches!(
        ParameterRange::new(1.0, 0.5),
        Err(ContinuationError::InvalidInput { field: "range.hi", .. })
    ));
    assert!(matches!(
        ParameterRange::new(f64::NAN, 0.5),
        Err(ContinuationError::InvalidInput { field: "range.lo", .. })
    ));
    assert!(matches!(
        Parameter::from_key("Cl_q"),
        Err(ContinuationError::UnknownParameter { .. })
    ));
    assert!(matches!(
        CaseFamily::new(
            delta80_spec_4_1(),
            Parameter::from_key("Cn_r").unwrap(),
            Dof::One,
            Kinematics::Paper
        ),
        Err(ContinuationError::ParameterWithoutEffect { .. })
    ));
    let fam = roll_family(delta80_spec_4_1(), "Cl_p0");
    let range = ParameterRange::new(-0.02, 0.12).unwrap();
    let opts = ContinuationOptions {
        ds_min: f64::NAN,
        ..Default::default()
    };
    assert!(matches!(
        continue_from_hopf(&fam, 0.0, &range, &opts),
        Err(ContinuationError::InvalidInput {
            field: "options.ds_min",
            ..
        })
    ));
    assert!(continue_from_cycle(&fam, 0.5, 0.3, &range, &ContinuationOptions::default()).is_err());
    // No cycle near the guess: C_lp0 < 0 with stabilising nonlinear damping decays.
    assert!(continue_from_cycle(&fam, -0.01, 0.3, &range, &ContinuationOptions::default()).is_err());
}

/// Every typed end is reachable, and the points before it are converged orbits.
#[test]
fn branch_ends_are_typed() {
    let fam = roll_family(delta80_spec_4_1(), "Cl_p0");
    let range = ParameterRange::new(-0.02, 0.12).unwrap();
    let few = ContinuationOptions {
        max_points: 5,
        ..Default::default()
    };
    let b = continue_from_hopf(&fam, 0.0, &range, &few).unwrap();
    assert_eq!(b.end, BranchEnd::MaxPoints { points: 5 });
    assert_eq!(b.points.len(), 5);
    // A Newton tolerance no iteration can meet: the corrector fails at every step size down to
    // ds_min, and the branch keeps only its (shot) start.
    let strict = ContinuationOptions {
        tolerance: 1e-300,
        max_newton: 2,
        ..Default::default()
    };
    for b in continue_from_cycle(&fam, 0.05, 0.6, &range, &strict).unwrap() {
        assert!(matches!(b.end, BranchEnd::NoConvergence { .. }), "{:?}", b.end);
        assert_eq!(b.points.len(), 1);
        assert!(b.points[0].stable);
    }
    // Ω = (−s L_β)^½ (Eq. 7): toward C_lβ → 0 the period grows without bound; with a 2 %
    // allowance the branch stops after a few steps.
    let fam = roll_family(delta80_spec_4_1(), "Cl_beta");
    let range = ParameterRange::new(-0.2, -0.001).unwrap();
    let short = ContinuationOptions {
        period_blowup: 1.02,
        ..Default::default()
    };
    let [fwd, _] = continue_from_cycle(&fam, -0.1, 0.6, &range, &short).unwrap();
    match fwd.end {
        BranchEnd::PeriodBlowUp { period, .. } => assert!(period > 1.02 * fwd.points[0].period),
        e => panic!("{e:?}"),
    }
    assert!(fwd.points.iter().all(|p| p.period <= 1.02 * fwd.points[0].period));
}

/// A planform's model continues in α through its own quasi-steady roll equation
/// (`ModelAlphaFamily`). Fed with a model that *is* Eq. 2–3 (the user-data `PolynomialAero`
/// with the §4.1 derivatives, C_lp0 linear in α through 0 at 20° and +0.05 at 30°), the
/// equation is Eq. 5 term by term, so the Hopf point must be at 20° and every orbit must be
/// the one that shooting finds on `Eq5Roll` with the same derivatives: the two differ only by
/// the two solvers' Newton tolerances (1e-10 rad on the shooting, 1e-9 on the corrector), so
/// 1e-7 relative is a bound a wrong dynamic pressure, span or rate scale would exceed by orders.
#[test]
fn a_model_continued_in_alpha_is_eq5_when_the_model_is_eqs_2_3() {
    use wingrock_dynamics::periodic_orbit_roll;
    use wingrock_model::{DerivativeTable, PolynomialAero};
    let base = delta80_spec_4_1();
    let (a10, a40) = (10f64.to_radians(), 40f64.to_radians());
    let table = DerivativeTable {
        alpha: vec![a10, a40],
        cl_beta: Some(vec![-0.10, -0.10]),
        cl_p0: Some(vec![-0.05, 0.10]),
        cl_pbeta: Some(vec![-0.30, -0.30]),
        cl_pp: Some(vec![-1.0, -1.0]),
        ..Default::default()
    };
    let aero = PolynomialAero::new(&table, base.reference.span, base.reference.area).unwrap();
    let fam = ModelAlphaFamily::new(&aero, base.flight, base.mass, Dof::One, Kinematics::Paper).unwrap();
    let range = ParameterRange::new(12f64.to_radians(), 38f64.to_radians()).unwrap();
    let d = diagram(&fam, &range, &[], &ContinuationOptions::default()).unwrap();
    let hopf: Vec<_> = d
        .special_points
        .iter()
        .filter(|s| s.kind == SpecialKind::Hopf)
        .collect();
    assert_eq!(hopf.len(), 1, "{:?}", d.special_points);
    // The model's gradient is a central difference (`RollModel`'s default, ~1e-10 relative), so
    // the growth rate is known to ~1e-10 × Ω = 5e-10 1/s (Ω = 4.84 rad/s); it changes by
    // 0.35 1/s per rad of α here, which places the zero to ~1.4e-9 rad. 1e-8 rad (6e-7°) allows
    // the "about" of that estimate.
    assert!(
        (hopf[0].parameter - 20f64.to_radians()).abs() < 1e-8,
        "{}",
        hopf[0].parameter
    );
    let b = &d.branches[0];
    assert!(b.points.len() > 20, "{} points", b.points.len());
    let mut worst = 0.0f64;
    for p in &b.points {
        let t = (p.parameter - a10) / (a40 - a10);
        let case = Case {
            flight: wingrock_dynamics::FlightCondition {
                alpha_s: p.parameter,
                ..base.flight
            },
            derivatives: wingrock_dynamics::Derivatives {
                cl_p0: -0.05 + t * 0.15,
                ..base.derivatives
            },
            ..base
        };
        let o = periodic_orbit_roll(&Eq5Roll::from_case(&case, Kinematics::Paper), p.amplitude).unwrap();
        worst = worst.max(orbit_gap(
            p.parameter,
            (p.amplitude, p.period),
            (o.amplitude_first_harmonic, o.period),
        ));
        assert!(p.stable, "the supercritical branch of Eq. 5 is stable");
    }
    eprintln!(
        "model family against Eq5Roll: worst relative gap {worst:e} over {} points",
        b.points.len()
    );
    // a planform's first-order theory is the outer iteration, which the caller draws
    assert!(d.first_order.is_empty());
}

/// The 3-DOF form of the test above: the flying wing's derivative set (constant in α) as a
/// `PolynomialAero`, continued in α with `ModelAlphaFamily` (`QuasiSteadyLateral`, whose
/// Jacobian is a central difference), against `CaseFamily` on Eqs. 12–14 (analytic Jacobian).
/// The Hopf points agree to the growth rate's finite-difference error (as above, ~1e-10
/// relative, over a growth slope of order 1 1/s per rad: 1e-8 rad allowed); every orbit of the
/// model branch, shot again on `ThreeDof`, agrees to the Newton tolerances (1e-7 relative).
#[test]
fn a_model_continued_in_alpha_is_eqs_12_14_when_the_model_is_eqs_2_3() {
    use wingrock_model::{DerivativeTable, PolynomialAero};
    let base = flying_wing_76_300fps();
    let d = base.derivatives;
    let two = |x: f64| Some(vec![x, x]);
    let table = DerivativeTable {
        alpha: vec![10f64.to_radians(), 60f64.to_radians()],
        cl0: two(d.cl0),
        cl_beta: two(d.cl_beta),
        cl_p0: two(d.cl_p0),
        cl_pbeta: two(d.cl_pbeta),
        cl_pp: two(d.cl_pp),
        cl_r: two(d.cl_r),
        cn0: two(d.cn0),
        cn_beta: two(d.cn_beta),
        cn_p0: two(d.cn_p0),
        cn_pbeta: two(d.cn_pbeta),
        cn_pp: two(d.cn_pp),
        cn_r: two(d.cn_r),
        cy0: two(d.cy0),
        cy_beta: two(d.cy_beta),
        cy_p: two(d.cy_p),
        cy_r: two(d.cy_r),
        ..Default::default()
    };
    let aero = PolynomialAero::new(&table, base.reference.span, base.reference.area).unwrap();
    let model = ModelAlphaFamily::new(&aero, base.flight, base.mass, Dof::Three, Kinematics::Paper).unwrap();
    let exact = CaseFamily::new(base, Parameter::Alpha, Dof::Three, Kinematics::Paper).unwrap();
    let range = ParameterRange::new(40f64.to_radians(), 55f64.to_radians()).unwrap();
    let hm = hopf_points(&model, &range, 121).unwrap();
    let he = hopf_points(&exact, &range, 121).unwrap();
    assert_eq!(hm.len(), 1, "{hm:?}");
    assert_eq!(he.len(), 1, "{he:?}");
    assert!((hm[0] - he[0]).abs() < 1e-8, "{} against {}", hm[0], he[0]);
    let dm = diagram(&model, &range, &[], &ContinuationOptions::default()).unwrap();
    let b = &dm.branches[0];
    assert!(b.points.len() > 10, "{} points", b.points.len());
    let mut worst = 0.0f64;
    for p in &b.points {
        let o = exact.shoot(p.parameter, p.amplitude).unwrap();
        worst = worst.max(orbit_gap(
            p.parameter,
            (p.amplitude, p.period),
            (o.amplitude_first_harmonic, o.period),
        ));
    }
    eprintln!(
        "3-DOF model family against ThreeDof: worst relative gap {worst:e} over {} points",
        b.points.len()
    );
}

/// The larger relative gap between a branch point's (amplitude, period) and the exact orbit's at
/// angle of attack `alpha` (rad), asserted below the model-family tests' 1e-7 bound.
fn orbit_gap(alpha: f64, (amplitude, period): (f64, f64), (exact_amplitude, exact_period): (f64, f64)) -> f64 {
    let (ea, et) = (amplitude / exact_amplitude - 1.0, period / exact_period - 1.0);
    assert!(
        ea.abs() < 1e-7 && et.abs() < 1e-7,
        "alpha {}: {ea:e} {et:e}",
        alpha.to_degrees()
    );
    ea.abs().max(et.abs())
}
