//! `wingrock aero`: the coefficients of one state as one JSON object.

use crate::support::{fixture, num, run, run_json, temp_case};

const KEYS: [&str; 10] = [
    "CL",
    "CD",
    "CY",
    "Cl",
    "Cm",
    "Cn",
    "alpha_deg",
    "beta_deg",
    "pbar",
    "rbar",
];

/// A coarse 80° delta (the CLI tests run in the dev profile), in a file of the test's own
/// (`tag`): tests run in parallel, and rewriting one shared file while another test's binary
/// reads it gave a spurious "missing key `units`".
fn case(tag: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(fixture("delta80_geometry.toml"))
        .unwrap()
        .replace("n_span = 40", "n_span = 12")
        .replace("n_chord = 24", "n_chord = 8");
    temp_case(&format!("aero_delta80_{tag}"), &text)
}

/// Every key is present and finite, the state is echoed, symmetric flight has no lateral
/// coefficients, vortex lift raises C_L above the potential value, and the rolling moment is odd
/// in β and in p̄ (mirror symmetry, to the round-off of the sums, 1e-12).
#[test]
fn one_state_as_json() {
    let p = case("one_state_as_json");
    let p = p.to_str().unwrap();
    let v = run_json(&["aero", p, "--alpha-deg", "20", "--json"]);
    for k in KEYS {
        assert!(v[k].as_f64().is_some_and(f64::is_finite), "{k} missing in {v}");
    }
    assert_eq!(num(&v, "alpha_deg"), 20.0);
    for k in ["CY", "Cl", "Cn"] {
        assert!(num(&v, k).abs() < 1e-12, "{k} = {}", num(&v, k));
    }
    let pot = run_json(&["aero", p, "--alpha-deg", "20", "--potential", "--json"]);
    assert!(num(&v, "CL") > 1.5 * num(&pot, "CL"));
    let a = run_json(&[
        "aero",
        p,
        "--alpha-deg",
        "25",
        "--beta-deg",
        "5",
        "--pbar",
        "0.02",
        "--json",
    ]);
    let b = run_json(&[
        "aero",
        p,
        "--alpha-deg",
        "25",
        "--beta-deg",
        "-5",
        "--pbar",
        "-0.02",
        "--json",
    ]);
    assert_eq!(num(&a, "beta_deg"), 5.0);
    assert_eq!(num(&a, "pbar"), 0.02);
    assert!((num(&a, "Cl") + num(&b, "Cl")).abs() < 1e-12 * num(&a, "Cl").abs().max(1e-3));
    // a right-wing-down roll is damped (C_l < 0) below breakdown
    let roll = run_json(&["aero", p, "--alpha-deg", "25", "--pbar", "0.02", "--json"]);
    assert!(num(&roll, "Cl") < 0.0);
}

/// The library gives the same numbers (JSON prints shortest round-trip decimals: exact).
#[test]
fn matches_the_library() {
    use wingrock_aero::{
        FlightState, Geometry, LatticeSpec, MomentReference, NonlinearOptions, ReferenceOverrides, SolverOptions,
        Spacing, VortexLatticeOracle, Wing,
    };
    let p = case("matches_the_library");
    let v = run_json(&[
        "aero",
        p.to_str().unwrap(),
        "--alpha-deg",
        "30",
        "--beta-deg",
        "4",
        "--rbar",
        "0.01",
        "--json",
    ]);
    let g = Geometry::new(
        Wing::delta(80f64.to_radians(), 1.0).unwrap(),
        None,
        MomentReference::new(0.6, 0.0, 0.0).unwrap(),
        ReferenceOverrides::default(),
    )
    .unwrap();
    let spec = LatticeSpec::new(12, 8, Spacing::Uniform).with_spacing(Spacing::Uniform, Spacing::Cosine);
    let o =
        VortexLatticeOracle::from_geometry(g, &spec, &SolverOptions::default(), NonlinearOptions::default()).unwrap();
    let l = o
        .evaluate(&FlightState::new(30f64.to_radians(), 4f64.to_radians(), 0.0, 0.0, 0.01).unwrap())
        .loads;
    assert_eq!(num(&v, "CL"), l.stability.lift);
    assert_eq!(num(&v, "Cl"), l.body.cl);
    assert_eq!(num(&v, "Cn"), l.body.cn);
}

/// Bad input: one line naming the flag.
#[test]
fn bad_rates_are_named() {
    let p = case("bad_rates_are_named");
    let out = run(&[
        "aero",
        p.to_str().unwrap(),
        "--alpha-deg",
        "20",
        "--pbar",
        "3",
        "--json",
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--pbar") && err.trim().lines().count() == 1, "{err}");
}
