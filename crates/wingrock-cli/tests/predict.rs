//! `wingrock predict` on the fixture cases.

use crate::support::{fixture, num, run, run_json};

/// Eqs. 7-9 evaluated by hand from the fixture's inputs (an independent formula in the test), to
/// round-off; and the docs/theory.md §4.1 printed values (Ω = 5.8493 rad/s, A = 0.61598 rad, P = 1.0742 s).
/// The table of docs/theory.md §4.1 used S and b rounded to 4 digits (0.1763 ft², 0.3527 ft). Rounding to 4
/// digits moves S by at most 2.8e-4 and b by 1.4e-4 relative, so Ω ∝ √(Sb) by at most 2.1e-4: the
/// tolerance on the printed values is half a unit in the last digit plus 2.1e-4 relative.
#[test]
fn contract_case_matches_spec_section_4_1() {
    let path = fixture("delta80_derivatives.toml");
    let v = run_json(&["predict", path.to_str().unwrap(), "--json"]);
    let arr = v.as_array().expect("an array");
    assert_eq!(arr.len(), 1);
    let r = &arr[0];
    assert_eq!(r["status"], "limit_cycle");
    assert_eq!(r["dof"], 1);
    assert_eq!(num(r, "alpha_deg"), 30.0);
    let (q, s, b, ixx, v) = (0.5 * 0.002377 * 50.0 * 50.0, 0.17633, 0.35265, 2.7e-4, 50.0);
    let omega = (-(30f64.to_radians().sin()) * q * s * b * (-0.10) / ixx).sqrt();
    let amp = -0.75 * std::f64::consts::PI * 0.05 / (0.5 * -0.30 - omega * b / v);
    assert!((num(r, "omega_rad_s") / omega - 1.0).abs() < 1e-12);
    assert!((num(r, "amplitude_rad") / amp - 1.0).abs() < 1e-12);
    assert!((num(r, "period_s") * omega / (2.0 * std::f64::consts::PI) - 1.0).abs() < 1e-12);
    let printed = |x: f64, spec: f64, half_unit: f64| (x - spec).abs() <= half_unit + 2.1e-4 * spec;
    assert!(printed(num(r, "omega_rad_s"), 5.8493, 0.5e-4));
    assert!(printed(num(r, "amplitude_rad"), 0.61598, 0.5e-5));
    assert!((num(r, "amplitude_deg") - num(r, "amplitude_rad").to_degrees()).abs() < 1e-12);
    assert!(printed(num(r, "period_s"), 1.0742, 0.5e-4));
    assert_eq!(r["stable"], true);
    assert!(r.get("G").is_none(), "1-DOF output has no G");
    assert_eq!(r["roots"].as_array().unwrap().len(), 1);
}

/// The SI file is the US file with exact unit factors printed to 16 digits, and every quantity
/// in Eqs. 7-9 is a ratio of like dimensions, so the answers agree to round-off (1e-9 relative is
/// far above double round-off through a handful of operations, far below any physical change).
#[test]
fn si_case_gives_the_same_answers_as_us() {
    let us = run_json(&[
        "predict",
        fixture("delta80_derivatives.toml").to_str().unwrap(),
        "--json",
    ]);
    let si = run_json(&[
        "predict",
        fixture("delta80_derivatives_si.toml").to_str().unwrap(),
        "--json",
    ]);
    for key in ["amplitude_rad", "omega_rad_s", "period_s"] {
        let (a, b) = (num(&us[0], key), num(&si[0], key));
        assert!(((a - b) / a).abs() < 1e-9, "{key}: US {a} vs SI {b}");
    }
}

/// docs/theory.md §4.1: C_lp0 = -0.02, C_lpbeta = +0.3, C_lpp = 0 gives an unstable cycle at exactly
/// A = pi/10 rad (Eq. 9: -(3 pi/4)(-0.02)/(0.5 * 0.3)); only round-off separates them.
#[test]
fn threshold_case_is_an_unstable_cycle_at_pi_over_10() {
    let v = run_json(&[
        "predict",
        fixture("delta80_threshold_cycle.toml").to_str().unwrap(),
        "--json",
    ]);
    let r = &v[0];
    assert_eq!(r["status"], "limit_cycle");
    assert_eq!(r["stable"], false);
    assert!((num(r, "amplitude_rad") - std::f64::consts::PI / 10.0).abs() < 1e-12);
    assert_eq!(r["origin_stable"], true);
}

/// With C_l0 != 0 the closed form does not apply; the CLI averages by quadrature and reports one
/// result per alpha of the list.
#[test]
fn offset_case_uses_averaging_for_every_alpha() {
    let v = run_json(&["predict", fixture("delta80_offset.toml").to_str().unwrap(), "--json"]);
    let arr = v.as_array().unwrap();
    assert_eq!(arr.len(), 3);
    for (r, alpha) in arr.iter().zip([25.0, 30.0, 35.0]) {
        assert_eq!(num(r, "alpha_deg"), alpha);
        assert_eq!(r["method"], "averaging");
        assert_eq!(r["status"], "limit_cycle");
        assert!(num(r, "amplitude_rad") > 0.0);
    }
}

#[test]
fn table_output_names_the_columns() {
    let out = run(&["predict", fixture("delta80_derivatives.toml").to_str().unwrap()]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("A deg") && text.contains("Omega rad/s") && text.contains("35.29"),
        "{text}"
    );
}

/// The 3-DOF fixture through both methods: every root listed has A > 0, Omega > 0, G and H.
#[test]
fn three_dof_fixture_reports_g_and_h() {
    let path = fixture("flying_wing_3dof.toml");
    let v = run_json(&["predict", path.to_str().unwrap(), "--json"]);
    for r in v.as_array().unwrap() {
        assert_eq!(r["dof"], 3);
        if r["status"] == "limit_cycle" {
            assert!(num(r, "amplitude_rad") > 0.0 && num(r, "omega_rad_s") > 0.0);
            assert!(r["G"].is_number() && r["H"].is_number());
        } else {
            assert!(r["reason"].is_string());
        }
    }
}

/// With exact kinematics the 1-DOF cycle is found by quadrature averaging, not by Eq. 9's closed
/// form, and the JSON says so.
#[test]
fn exact_kinematics_reports_averaging() {
    let text = std::fs::read_to_string(crate::support::fixture("delta80_derivatives.toml"))
        .unwrap()
        .replace("dof = 1", "dof = 1\nkinematics = \"exact\"");
    let path = crate::support::temp_case("exact_kinematics", &text);
    let v = crate::support::run_json(&["predict", path.to_str().unwrap(), "--json"]);
    assert_eq!(v[0]["method"], "averaging");
}
