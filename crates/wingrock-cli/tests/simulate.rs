//! `wingrock simulate`: the time domain confirms `predict`.

use crate::support::{fixture, num, run_json};

/// ε = L_p0/Ω ≈ 0.02 for this case, so the docs/theory.md §4.1 tolerance for ε ≤ 0.1 applies: 0.05 % in
/// amplitude and period between first-order theory and the settled simulation.
#[test]
fn simulation_confirms_the_contract_case() {
    let path = fixture("delta80_derivatives.toml");
    let p = run_json(&["predict", path.to_str().unwrap(), "--json"]);
    let s = run_json(&["simulate", path.to_str().unwrap(), "--json"]);
    let (p, s) = (&p[0], &s[0]);
    assert_eq!(s["status"], "limit_cycle");
    assert_eq!(s["settled"], true);
    let a1 = num(s, "amplitude1_deg");
    let a = num(p, "amplitude_deg");
    assert!(((a1 - a) / a).abs() < 5e-4, "first harmonic {a1} vs theory {a}");
    let (ts, tp) = (num(s, "period_s"), num(p, "period_s"));
    assert!(((ts - tp) / tp).abs() < 5e-4, "period {ts} vs theory {tp}");
    assert!(s.get("beta_over_phi").is_none());
}

/// Below the threshold cycle (π/10 rad = 18 deg) a disturbance decays; above it, it grows.
#[test]
fn threshold_case_decays_inside_and_grows_outside() {
    let path = fixture("delta80_threshold_cycle.toml");
    let inside = run_json(&["simulate", path.to_str().unwrap(), "--phi0-deg", "14", "--json"]);
    assert_eq!(inside[0]["status"], "decays");
    let outside = run_json(&["simulate", path.to_str().unwrap(), "--phi0-deg", "22", "--json"]);
    assert_eq!(outside[0]["status"], "diverges");
}

/// A cap on cycles that is too short to settle must say so instead of presenting a number as
/// settled.
#[test]
fn a_short_run_says_it_did_not_settle() {
    let path = fixture("delta80_derivatives.toml");
    let s = run_json(&["simulate", path.to_str().unwrap(), "--cycles", "3", "--json"]);
    assert_eq!(s[0]["settled"], false);
    assert!(
        s[0]["note"]
            .as_str()
            .unwrap()
            .contains("before amplitude and period settled")
    );
}

#[test]
fn three_dof_simulation_reports_mode_ratios() {
    let path = fixture("flying_wing_3dof.toml");
    let s = run_json(&["simulate", path.to_str().unwrap(), "--json"]);
    let r = &s[0];
    assert_eq!(r["dof"], 3);
    assert!(r["beta_over_phi"]["magnitude"].is_number());
    assert!(r["psi_over_phi"]["phase_deg"].is_number());
}

/// The flying wing with strong side-force damping and a stable trim (the solver tests' set D):
/// HB1 finds no cycle, and the simulation must say "decays", settled, in bounded time.
#[test]
fn stable_trim_decays_and_predict_agrees() {
    let text = std::fs::read_to_string(fixture("flying_wing_3dof.toml"))
        .unwrap()
        .replace("CY_beta = -0.8", "CY_beta = -2.5")
        .replace("Cl_p0 = 0.02", "Cl_p0 = 0.05");
    let path = crate::support::temp_case("set-d", &text);
    let s = run_json(&["simulate", path.to_str().unwrap(), "--json"]);
    assert_eq!(s[0]["status"], "decays");
    assert_eq!(s[0]["settled"], true);
    let p = run_json(&["predict", path.to_str().unwrap(), "--json"]);
    assert_eq!(p[0]["status"], "no_limit_cycle");
    assert_eq!(p[0]["origin_stable"], true);
    assert!(p[0]["reason"].as_str().unwrap().len() > 10);
}

/// The paper's Eqs. 19-22 on the same wing: a root with A > 0, G > 0 (their admissibility).
#[test]
fn paper_method_fixture_gives_an_admissible_root() {
    let p = run_json(&[
        "predict",
        fixture("flying_wing_3dof_paper.toml").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(p[0]["method"], "paper");
    assert_eq!(p[0]["status"], "limit_cycle");
    assert!(num(&p[0], "amplitude_rad") > 0.0 && num(&p[0], "G") > 0.0);
}
