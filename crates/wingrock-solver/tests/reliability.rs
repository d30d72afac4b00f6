//! Issue 13 regressions: bounded eigenvalue work, one admissibility rule, no-cycle reasons
//! that name the zero derivative, and a property test over random valid-looking cases.

use proptest::prelude::*;
use std::f64::consts::FRAC_PI_2;
use std::time::{Duration, Instant};
use wingrock_dynamics::reference_cases::{delta80_spec_4_1, flying_wing_76_300fps};
use wingrock_dynamics::{
    BarredDerivatives, Case, Eq5Roll, Kinematics, SimOptions, StopReason, ThreeDof, Verdict, simulate_3dof,
    simulate_roll,
};
use wingrock_solver::onset::{EIGEN_MAX_ITERATIONS, lateral_eigenvalues};
use wingrock_solver::{
    Dof, LimitCycle, Method, NoLimitCycleReason, Outcome, PredictOptions, SolverError, admissible, predict,
};

fn opts(dof: Dof, method: Method) -> PredictOptions {
    PredictOptions {
        dof,
        method,
        kinematics: Kinematics::Paper,
    }
}

/// The 4×4 eigenvalues either converge to finite numbers or fail with a typed error, within a
/// bounded time, for matrices whose entries span ~600 decades (issue 13: `Cn_beta = 1e308`
/// never returned). The time bound: 1000 QR sweeps of a 4×4 cost ~10⁵ flops, microseconds even
/// unoptimised; 1 s is four orders of magnitude of margin for a loaded CI machine.
#[test]
fn lateral_eigenvalues_are_bounded_for_extreme_entries() {
    let base = BarredDerivatives::from_case(&flying_wing_76_300fps());
    let extremes: [(&str, fn(&mut BarredDerivatives)); 5] = [
        ("N_beta = 1e300", |b| b.n.beta = 1e300),
        ("N_beta = 1e300, L_p0 = 1e-300", |b| {
            b.n.beta = 1e300;
            b.l.p0 = 1e-300;
        }),
        ("L_beta = -1e307, Y_r = 1e-307", |b| {
            b.l.beta = -1e307;
            b.y_r = 1e-307;
        }),
        ("N_r = -f64::MAX", |b| b.n.r = -f64::MAX),
        ("every entry 1e200", |b| {
            b.y_beta = 1e200;
            b.l.beta = -1e200;
            b.n.beta = 1e200;
            b.n.r = -1e200;
        }),
    ];
    for (label, edit) in extremes {
        let mut b = base;
        edit(&mut b);
        let t = Instant::now();
        let r = lateral_eigenvalues(&b);
        assert!(t.elapsed() < Duration::from_secs(1), "{label}: {:?}", t.elapsed());
        match r {
            Ok(eig) => assert!(
                eig.iter().all(|&(re, im)| re.is_finite() && im.is_finite()),
                "{label}: {eig:?}"
            ),
            Err(SolverError::EigenvaluesNotConverged { max_iterations, .. }) => {
                assert_eq!(max_iterations, EIGEN_MAX_ITERATIONS, "{label}");
            }
            Err(e) => panic!("{label}: unexpected {e}"),
        }
    }
}

#[test]
fn a_non_finite_linearization_is_a_typed_error_naming_the_entry() {
    let mut b = BarredDerivatives::from_case(&flying_wing_76_300fps());
    b.n.beta = f64::INFINITY;
    match lateral_eigenvalues(&b) {
        Err(SolverError::NonFiniteLinearization { entry, value }) => {
            assert!(entry.contains("Cn_beta"), "{entry}");
            assert!(value.is_infinite());
        }
        other => panic!("{other:?}"),
    }
    b.n.beta = 0.1;
    b.y_p = f64::NAN;
    assert!(matches!(
        lateral_eigenvalues(&b),
        Err(SolverError::NonFiniteLinearization { entry, .. }) if entry.contains("CY_p")
    ));
    // Through `predict`: an error, returned (not an open-ended loop).
    let mut case = flying_wing_76_300fps();
    case.derivatives.cn_beta = 1e308;
    let e = predict(&case, &opts(Dof::Three, Method::Paper)).unwrap_err();
    assert!(matches!(e, SolverError::NonFiniteLinearization { .. }), "{e}");
}

fn cycle(amplitude: f64, period: f64) -> LimitCycle {
    let c = predict(&delta80_spec_4_1(), &opts(Dof::One, Method::Paper)).unwrap();
    LimitCycle {
        amplitude,
        period,
        omega: std::f64::consts::TAU / period,
        ..c.outcome.cycles()[0].clone()
    }
}

#[test]
fn the_admissibility_rule() {
    assert!(admissible(&cycle(0.6, 1.07)).is_ok());
    // The closed interval's end: 90 deg itself is admitted, the next double is not.
    assert!(admissible(&cycle(FRAC_PI_2, 1.07)).is_ok());
    assert!(admissible(&cycle(FRAC_PI_2.next_up(), 1.07)).is_err());
    for (a, p) in [
        (0.0, 1.0),
        (-0.1, 1.0),
        (f64::NAN, 1.0),
        (0.5, f64::INFINITY),
        (0.5, 0.0),
        (0.5, f64::NAN),
    ] {
        assert!(admissible(&cycle(a, p)).is_err(), "A = {a}, P = {p}");
    }
}

/// Issue 13: `Cl_p0 = 0.5` gave a "stable wing rock" of 352.9 deg from `predict`; α = 1e-9 deg
/// gave 27 million degrees. Both are beyond the rule's 90 deg.
#[test]
fn predict_applies_the_admissibility_rule() {
    let mut big = delta80_spec_4_1();
    big.derivatives.cl_p0 = 0.5;
    let mut tiny_alpha = delta80_spec_4_1();
    tiny_alpha.flight.alpha_s = 1e-9f64.to_radians();
    tiny_alpha.flight.theta = tiny_alpha.flight.alpha_s;
    for case in [big, tiny_alpha] {
        let p = predict(&case, &opts(Dof::One, Method::Paper)).unwrap();
        match p.outcome {
            Outcome::NoLimitCycle {
                reason: NoLimitCycleReason::NoAdmissibleRoot { detail, .. },
            } => assert!(detail.contains("90 deg"), "{detail}"),
            other => panic!("{other:?}"),
        }
    }
}

/// Issue 13: with `Cl_pbeta = Cl_pp = 0` the reason read "A = -inf ... same sign". It must
/// name the derivatives that vanish, and print no NaN or inf.
#[test]
fn no_cycle_reasons_name_the_zero_derivative() {
    let mut none = delta80_spec_4_1();
    none.derivatives.cl_pbeta = 0.0;
    none.derivatives.cl_pp = 0.0;
    let mut no_linear = delta80_spec_4_1();
    no_linear.derivatives.cl_p0 = 0.0;
    for (case, names) in [(none, "Cl_pbeta = derivatives.Cl_pp = 0"), (no_linear, "Cl_p0 = 0")] {
        let p = predict(&case, &opts(Dof::One, Method::Paper)).unwrap();
        let Outcome::NoLimitCycle { reason } = p.outcome else {
            panic!("{:?}", p.outcome)
        };
        let text = reason.to_string();
        assert!(text.contains(names), "{text}");
        assert!(!text.contains("inf") && !text.contains("NaN"), "{text}");
    }
}

/// log-uniform magnitude over `decades` either side of `centre`, with a random sign when asked.
fn log_uniform(centre: f64, decades: f64, signed: bool) -> impl Strategy<Value = f64> {
    (-decades..decades, any::<bool>()).prop_map(move |(e, neg)| {
        let v = centre * 10f64.powf(e);
        if signed && neg { -v } else { v }
    })
}

/// Per-case step budget of the property test's simulations: 2·10⁵ steps, about 0.1 s per run
/// unoptimised; enough for the reference cases to settle (their runs take 3·10⁴–6·10⁴ steps).
const PROP_MAX_STEPS: usize = 200_000;

proptest! {
    // 256 cases × (3 predictions + 2 simulations): ~4 s in the dev profile (1000 took 16 s).
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Random valid-looking cases, log-uniform over many decades: every prediction and
    /// simulation ends within a bound with a typed outcome (an answer or an error), without a
    /// panic, and every number it reports is finite. Time bound per case: the simulations are
    /// capped at `PROP_MAX_STEPS` and stiffness, predictions by their iteration caps; 20 s is
    /// far above the ~0.3 s a capped case takes and far below "never returns".
    #[test]
    fn random_cases_end_within_a_bound(
        speed in log_uniform(50.0, 8.0, false),
        density in log_uniform(2e-3, 6.0, false),
        area in log_uniform(1.0, 6.0, false),
        span in log_uniform(1.0, 6.0, false),
        ixx in log_uniform(1.0, 8.0, false),
        izz_ratio in log_uniform(3.0, 3.0, false),
        ixz_fraction in -0.999f64..0.999,
        mass in log_uniform(10.0, 8.0, false),
        alpha_deg in 1e-6f64..89.999,
        cl_beta in log_uniform(0.1, 12.0, false),
        cl_p0 in log_uniform(0.05, 12.0, true),
        cl_pbeta in log_uniform(0.3, 12.0, true),
        cl_pp in log_uniform(1.0, 12.0, true),
        cn in prop::array::uniform8(log_uniform(0.1, 10.0, true)),
        phi0_deg in log_uniform(1.0, 8.0, false),
    ) {
        let alpha = alpha_deg.to_radians();
        let mut case: Case = flying_wing_76_300fps();
        case.flight.speed = speed;
        case.flight.density = density;
        case.flight.alpha_s = alpha;
        case.flight.theta = alpha;
        case.reference.area = area;
        case.reference.span = span;
        case.mass.ixx = ixx;
        case.mass.izz = ixx * izz_ratio;
        case.mass.ixz = ixz_fraction * (case.mass.ixx * case.mass.izz).sqrt();
        case.mass.mass = mass;
        let d = &mut case.derivatives;
        d.cl_beta = -cl_beta;
        d.cl_p0 = cl_p0;
        d.cl_pbeta = cl_pbeta;
        d.cl_pp = cl_pp;
        [d.cl_r, d.cn_beta, d.cn_p0, d.cn_pbeta, d.cn_pp, d.cn_r, d.cy_beta, d.cy_p] = cn;

        let t = Instant::now();
        for (dof, method) in [
            (Dof::One, Method::Paper),
            (Dof::Three, Method::Paper),
            (Dof::Three, Method::HarmonicBalance),
        ] {
            // An Err is a typed outcome; an Ok must carry only finite, admissible numbers.
            if let Ok(p) = predict(&case, &opts(dof, method)) {
                for c in p.outcome.cycles() {
                    prop_assert!(admissible(c).is_ok(), "{c:?}");
                    for x in [c.g, c.h, c.beta_phase, c.psi_phase, c.residual] {
                        prop_assert!(x.is_finite(), "{c:?}");
                    }
                }
                if let Outcome::NoLimitCycle { reason } = &p.outcome {
                    let text = reason.to_string();
                    prop_assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
                }
                if let Some(o) = &p.onset {
                    prop_assert!(o.eigenvalues.iter().all(|e| e.0.is_finite() && e.1.is_finite()));
                }
            }
        }
        let sim = SimOptions { max_steps: PROP_MAX_STEPS, ..SimOptions::default() };
        let phi0 = phi0_deg.min(80.0).to_radians();
        let runs = [
            case.validate_1dof().and_then(|()| {
                simulate_roll(&Eq5Roll::from_case(&case, Kinematics::Paper), phi0, 0.0, &sim)
            }),
            case.validate_3dof().and_then(|()| {
                simulate_3dof(&ThreeDof::from_case(&case, Kinematics::Paper), [0.0, phi0, 0.0, 0.0, 0.0], &sim)
            }),
        ];
        for m in runs.into_iter().flatten() {
            prop_assert!(m.steps <= PROP_MAX_STEPS, "{m:?}");
            for x in [m.amplitude_peak, m.amplitude_first_harmonic, m.phi_mean, m.time] {
                prop_assert!(x.is_finite(), "{m:?}");
            }
            prop_assert!(m.period.is_none_or(f64::is_finite), "{m:?}");
            if m.verdict == Verdict::LimitCycle {
                prop_assert_eq!(m.stop, StopReason::Settled);
                // The peak deviation from the mean is at least the half range the floor applies to.
                prop_assert!(m.amplitude_peak >= m.amplitude_floor, "{m:?}");
            }
        }
        prop_assert!(t.elapsed() < Duration::from_secs(20), "{:?}", t.elapsed());
    }
}
