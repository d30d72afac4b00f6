//! The Monte Carlo band against the delta method, its 1/√N convergence, and its independence
//! of the thread count.

use wingrock_dynamics::Kinematics;
use wingrock_dynamics::reference_cases::delta80_spec_4_1;
use wingrock_solver::{Dof, Method, PredictOptions};
use wingrock_sweep::SweepError;
use wingrock_sweep::uncertainty::{UncertaintySpec, Z95, delta_band, monte_carlo};

const ONE_DOF: PredictOptions = PredictOptions {
    dof: Dof::One,
    method: Method::Paper,
    kinematics: Kinematics::Paper,
};

fn spec(json: &str) -> UncertaintySpec {
    serde_json::from_str(json).expect("spec")
}

#[test]
fn small_sigma_quantiles_agree_with_the_delta_method_to_five_percent() {
    let case = delta80_spec_4_1();
    let s = spec(
        r#"{"samples": 20000, "seed": 7,
            "Cl_p0": {"sd": 0.01, "relative": true}, "Cl_pbeta": {"sd": 0.01, "relative": true},
            "Cl_pp": {"sd": 0.01, "relative": true}, "Cl_beta": {"sd": 0.01, "relative": true}}"#,
    );
    let band = monte_carlo(&case, &s, &ONE_DOF).unwrap();
    let d = band.delta.expect("Eq. 9 applies");
    assert_eq!(band.probability_wing_rock, 1.0);
    let [a05, a50, a95] = band.amplitude_quantiles.unwrap();
    let [p05, p50, p95] = band.period_quantiles.unwrap();
    let (ha, hp) = (Z95 * d.amplitude_sd, Z95 * d.period_sd);
    eprintln!(
        "MC A quantiles {a05:.6} {a50:.6} {a95:.6}; delta {:.6} ± {ha:.6}; P {p05:.6} {p50:.6} {p95:.6}; delta {:.6} ± {hp:.6}",
        d.amplitude, d.period
    );
    // Why 5 % holds: the standard error of a 95 % quantile of N = 20000 samples is
    // sqrt(0.05·0.95/N)/φ(1.645) σ = 0.015σ, 0.9 % of the half-width 1.645σ; the curvature of
    // A in 1 % perturbations adds O(1 %) of the half-width. The 5 % of the issue is > 4 such σ.
    for (q, nominal, half, what) in [
        (a95 - a50, 0.0, ha, "upper amplitude half-width"),
        (a50 - a05, 0.0, ha, "lower amplitude half-width"),
        (p95 - p50, 0.0, hp, "upper period half-width"),
        (p50 - p05, 0.0, hp, "lower period half-width"),
    ] {
        assert!(((q - nominal) / half - 1.0).abs() <= 0.05, "{what}: {q} against {half}");
    }
    // The median is the nominal cycle to a small fraction of the band.
    assert!((a50 - d.amplitude).abs() <= 0.05 * ha);
    assert!((p50 - d.period).abs() <= 0.05 * hp);
}

/// With only C_lp0 uncertain, Eq. 9 is linear in it: E[A] is the nominal A exactly and
/// σ_A = A σ_rel, so the error of the sample mean has standard deviation σ_A/√N.
#[test]
fn the_sample_mean_converges_as_one_over_root_n() {
    let case = delta80_spec_4_1();
    let d = delta_band(&case, &spec(r#"{"Cl_p0": {"sd": 0.05, "relative": true}}"#))
        .unwrap()
        .unwrap();
    let (a, sa) = (d.amplitude, d.amplitude_sd);
    assert!((sa / (0.05 * a) - 1.0).abs() < 1e-12);
    const SEEDS: u64 = 128;
    let mut points = Vec::new();
    for n in [100usize, 400, 1600, 6400] {
        let mut ss = 0.0;
        // Distinct seeds for every N, so that the four estimates are independent.
        for i in 0..SEEDS {
            let seed = n as u64 * 1000 + i;
            let s = spec(&format!(
                r#"{{"samples": {n}, "seed": {seed}, "Cl_p0": {{"sd": 0.05, "relative": true}}}}"#
            ));
            let m = monte_carlo(&case, &s, &ONE_DOF).unwrap().amplitude_mean.unwrap();
            ss += (m - a).powi(2);
        }
        let rms = (ss / SEEDS as f64).sqrt();
        eprintln!(
            "N = {n:5}: rms error of the mean {rms:.3e} rad, rms·√N/σ_A = {:.3}",
            rms * (n as f64).sqrt() / sa
        );
        // 128 seeds estimate the rms to 1/√256 = 6.25 %: [0.8, 1.2] is beyond 3σ.
        let ratio = rms * (n as f64).sqrt() / sa;
        assert!((0.8..=1.2).contains(&ratio), "N = {n}: {ratio}");
        points.push(((n as f64).ln(), rms.ln()));
    }
    // Least-squares slope of ln rms against ln N: −1/2 within 0.1 (each point ±6.25 %, a
    // 64-fold span in N: the slope's standard error is 0.0625/√(5 ln²4) = 0.02).
    let m = points.len() as f64;
    let (sx, sy) = points.iter().fold((0.0, 0.0), |(x, y), p| (x + p.0, y + p.1));
    let (mx, my) = (sx / m, sy / m);
    let slope = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
        / points.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
    eprintln!("slope {slope:.3}");
    assert!((slope + 0.5).abs() <= 0.1, "slope {slope}");
}

#[test]
fn output_is_identical_at_one_and_two_threads() {
    let case = delta80_spec_4_1();
    let s = spec(
        r#"{"samples": 3000, "seed": 11, "Cl_p0": {"sd": 0.5, "relative": true},
            "Cl_pp": {"sd": 0.3, "relative": true, "distribution": "uniform"},
            "correlation": [{"between": ["Cl_p0", "Cl_pp"], "rho": 0.4}]}"#,
    );
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| monte_carlo(&case, &s, &ONE_DOF).unwrap())
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one, two);
    // A 50 % σ on C_lp0 makes C_lp0 < 0 (no wing rock) in about Φ(-2) = 2.3 % of the samples.
    assert!(
        one.probability_wing_rock < 1.0 && one.probability_wing_rock > 0.9,
        "{}",
        one.probability_wing_rock
    );
    let other = monte_carlo(&case, &UncertaintySpec { seed: 12, ..s.clone() }, &ONE_DOF).unwrap();
    assert_ne!(one.amplitude_quantiles, other.amplitude_quantiles);
}

#[test]
fn bad_specs_name_the_key() {
    let case = delta80_spec_4_1();
    for (json, field) in [
        (r#"{"Cl_q": {"sd": 0.1}}"#, "uncertainty.Cl_q"),
        (r#"{"Cl_pp": {"sd": -0.1}}"#, "uncertainty.Cl_pp.sd"),
        (r#"{"samples": 1, "Cl_pp": {"sd": 0.1}}"#, "uncertainty.samples"),
        (r#"{"samples": 10}"#, "uncertainty"),
        (
            r#"{"Cl_pp": {"sd": 0.1}, "Cl_p0": {"sd": 0.1}, "correlation": [{"between": ["Cl_pp", "Cl_p0"], "rho": 1.5}]}"#,
            "uncertainty.correlation Cl_pp-Cl_p0.rho",
        ),
        (
            r#"{"Cl_pp": {"sd": 0.1}, "correlation": [{"between": ["Cl_pp", "Cn_r"], "rho": 0.5}]}"#,
            "uncertainty.correlation Cl_pp-Cn_r",
        ),
    ] {
        match monte_carlo(&case, &spec(json), &ONE_DOF) {
            Err(SweepError::Uncertainty { field: f, .. }) => assert_eq!(f, field, "{json}"),
            other => panic!("{json}: {other:?}"),
        }
    }
    // A non-positive-definite matrix from three pairwise correlations.
    let s = spec(
        r#"{"Cl_pp": {"sd": 0.1}, "Cl_p0": {"sd": 0.1}, "Cl_pbeta": {"sd": 0.1}, "correlation": [
            {"between": ["Cl_pp", "Cl_p0"], "rho": 0.9}, {"between": ["Cl_p0", "Cl_pbeta"], "rho": 0.9},
            {"between": ["Cl_pp", "Cl_pbeta"], "rho": -0.9}]}"#,
    );
    assert!(
        matches!(monte_carlo(&case, &s, &ONE_DOF), Err(SweepError::Uncertainty { field, .. }) if field == "uncertainty.correlation")
    );
    assert!(serde_json::from_str::<UncertaintySpec>(r#"{"Cl_pp": {"sd": 0.1, "relativ": true}}"#).is_err());
}
