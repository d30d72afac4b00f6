//! `wingrock sweep` through the built binary: the per-α JSON (the `predict` keys plus
//! `iterations`), agreement with `predict` for user derivatives, the files of `--out`, and the
//! same output whatever the thread count.

use crate::support::{CONTRACT_CASE, fixture, num, run, run_json, temp_case};
use std::process::Command;

#[test]
fn json_has_the_predict_keys_and_agrees_with_predict() {
    // The contract case is also a valid sweep case (constant [derivatives], one α). Its default
    // reading for user derivatives is R3, exact for the Eq. 3 model: the outer iteration
    // converges to predict's closed-form cycle (docs/theory.md §3).
    let path = fixture("delta80_derivatives.toml");
    let p = run_json(&["predict", path.to_str().unwrap(), "--json"]);
    let s = run_json(&["sweep", path.to_str().unwrap(), "--json"]);
    let (p, s) = (&p[0], &s[0]);
    for key in p.as_object().unwrap().keys() {
        assert!(s.get(key).is_some(), "sweep --json lacks predict's key {key}");
    }
    assert_eq!(s["iterations"], 2);
    assert_eq!(s["status"], "limit_cycle");
    let (a, b) = (num(p, "amplitude_rad"), num(s, "amplitude_rad"));
    // Eq. 9 both ways; the sweep's derivatives come from three-point zero-rate limits, exact
    // for Eq. 3 up to rounding (≈ 16 ε/h = 4e-11 relative, wingrock-model average_conditions).
    assert!((a / b - 1.0).abs() < 1e-9, "{a} vs {b}");
    assert!((num(p, "period_s") / num(s, "period_s") - 1.0).abs() < 1e-9);
}

#[test]
fn table_sweep_onset_and_summary() {
    let path = fixture("delta80_table_sweep.toml");
    let v = run_json(&["sweep", path.to_str().unwrap(), "--json"]);
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 26, "alpha 15..40 step 1");
    let at30 = rows.iter().find(|r| num(r, "alpha_deg") == 30.0).unwrap();
    // At 30 deg the table holds the docs/theory.md §4.1 set: A = 35.293 deg (0.61598 rad).
    assert!((num(at30, "amplitude_rad") - 0.61598).abs() < 5e-5);
    for r in rows.iter().filter(|r| num(r, "alpha_deg") <= 20.0) {
        assert_eq!(r["status"], "no_limit_cycle");
        assert!(r["reason"].as_str().unwrap().contains("A <= 0"));
    }
    let out = run(&["sweep", path.to_str().unwrap()]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    // The table's C_lp0 crosses zero at 20 deg (linear interpolation): the onset, supercritical.
    assert!(text.contains("20.00 (supercritical)"), "{text}");
    // The largest amplitude is at the last table row, 40 deg, where the consistent reading
    // returns the table's derivatives exactly (docs/theory.md §3), so it is Eq. 9 of the
    // fixture's inputs: Ω² = −(q̄Sb/I_xx) sin α C_lβ (Eq. 7), A = −(3π/4) C_lp0/D_c with
    // D_c = sin α C_lpβ + (Ωb/V) C_lpp. By hand: q̄Sb/I_xx = 684.30 s⁻², Ω = 6.9559 rad/s,
    // D_c = −0.192836 − 0.049060 = −0.241896, A = 0.68184 rad = 39.066 deg.
    let (rho, v, area, span, ixx) = (0.002377, 50.0, 0.17633, 0.35265, 2.7e-4);
    let (s, cl_beta, cl_p0, cl_pbeta, cl_pp) = (40f64.to_radians().sin(), -0.11, 0.07, -0.30, -1.0);
    let omega = (-(0.5 * rho * v * v) * area * span / ixx * s * cl_beta).sqrt();
    let d_c = s * cl_pbeta + omega * span / v * cl_pp;
    let a_deg = (-0.75 * std::f64::consts::PI * cl_p0 / d_c).to_degrees();
    // The hand arithmetic carries 5 significant digits: 39.066 ± 0.002.
    assert!((a_deg - 39.066).abs() < 2e-3, "hand value {a_deg}");
    // The table prints 3 decimals; the sweep's A equals Eq. 9 to ~1e-10 (the recipe's
    // rounding), far inside the rounding of the last printed digit unless it sits on a tie.
    let printed = format!("{a_deg:.3}");
    assert!(text.contains(&printed), "max amplitude at 40 deg {printed}: {text}");
}

#[test]
fn out_dir_gets_csv_json_and_plots() {
    let dir = std::env::temp_dir().join(format!("wingrock-sweep-out-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let path = fixture("delta80_table_sweep.toml");
    let out = run(&["sweep", path.to_str().unwrap(), "--out", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    assert_eq!(csv.lines().count(), 27, "header + 26 rows");
    assert!(csv.starts_with("configuration,flight,speed,alpha_deg,status,amplitude_deg"));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    assert_eq!(json["points"].as_array().unwrap().len(), 26);
    assert!((num(&json["series"][0], "onset_alpha_deg") - 20.0).abs() < 1e-6);
    // Default details: the α of the largest amplitude (40 deg).
    for f in [
        "amplitude.svg",
        "period.svg",
        "derivatives.svg",
        "loop_alpha40.svg",
        "history_alpha40.svg",
        "phase_alpha40.svg",
    ] {
        let svg = std::fs::read_to_string(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(svg.starts_with("<svg"), "{f}");
        assert!(svg.contains("<text"), "{f} has titles and labels");
        assert!(!svg.contains("NaN"), "{f}");
    }
    let amplitude = std::fs::read_to_string(dir.join("amplitude.svg")).unwrap();
    assert!(amplitude.contains("roll amplitude A, deg") && amplitude.contains("angle of attack alpha, deg"));
    for f in ["results.csv", "results.json"] {
        assert!(!std::fs::read_to_string(dir.join(f)).unwrap().contains("NaN"), "{f}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn csv_to_stdout() {
    let path = fixture("delta80_table_sweep.toml");
    let out = run(&["sweep", path.to_str().unwrap(), "--csv"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(text.lines().count(), 27);
}

/// A small-lattice geometry case with two configurations and two speeds.
const GEOMETRY_CASE: &str = r#"
name = "small lattice"
units = "US"
[geometry]
planform = "delta"
sweep_deg = 80.0
root_chord = 1.0
moment_ref_x = 0.6
[lattice]
n_span = 6
n_chord = 4
[mass]
Ixx = 2.7e-4
[flight]
speed = 50.0
density = 0.002377
alpha_deg = [15.0, 25.0, 35.0]
[model]
aero = "potential"
[sweep]
speeds = [40.0, 60.0]
[[sweep.configuration]]
name = "76-deg delta"
geometry = { sweep_deg = 76.0, moment_ref_x = 0.6667 }
"#;

#[test]
fn geometry_sweep_with_configurations_and_speeds() {
    let path = temp_case("sweep-geometry", GEOMETRY_CASE);
    let v = run_json(&["sweep", path.to_str().unwrap(), "--json"]);
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 2 * 2 * 3);
    // Configuration-major, then flight, then α.
    assert_eq!(rows[0]["configuration"], "small lattice");
    assert_eq!(rows[0]["flight"], "V = 40 ft/s");
    assert_eq!(rows[3]["flight"], "V = 60 ft/s");
    assert_eq!(rows[6]["configuration"], "76-deg delta");
    for r in rows {
        // Potential flow: roll damped at zero amplitude, no wing rock.
        assert!(num(&r["linear"], "Cl_p") < 0.0);
        assert_eq!(r["origin_stable"], true);
    }
    // The text names the series by short labels listed once, so that every line but the
    // footnotes (the reasons, "[n] ...") fits a terminal of 80 columns, the long names included.
    let long = GEOMETRY_CASE.replace(
        "name = \"76-deg delta\"",
        "name = \"76-deg delta with a very long configuration name for the table\"",
    );
    let path = temp_case("sweep-geometry-text", &long);
    let out = run(&["sweep", path.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("c2 = 76-deg delta with a very long"), "{text}");
    for line in text.lines().filter(|l| !l.starts_with('[')) {
        assert!(line.chars().count() <= 80, "{} columns: {line}", line.chars().count());
    }
}

#[test]
fn vortex_lift_is_the_default_for_geometry() {
    let text = GEOMETRY_CASE.replace("[model]\naero = \"potential\"\n", "");
    let path = temp_case("sweep-vortex-lift", &text);
    let out = run(&["sweep", path.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("vortex lattice with vortex lift"), "{text}");
    assert!(!text.contains("NaN"));
}

#[test]
fn validate_passes_and_the_doc_is_generated_from_it() {
    let out = run(&["validate"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("| check | fixture |") && !text.contains("FAIL"), "{text}");
    // docs/validation.md must be what `wingrock validate --write` makes of the fixtures and
    // docs/validation/*.md (regenerate it after changing either).
    let doc = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/validation.md");
    let out = run(&["validate", "--check", doc.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // and says so in one verdict line
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.trim_end().ends_with("is up to date"), "{text}");
}

#[test]
fn same_output_whatever_the_thread_count() {
    let path = temp_case("sweep-threads", GEOMETRY_CASE);
    let go = |threads: &str| {
        let out = Command::new(env!("CARGO_BIN_EXE_wingrock"))
            .args(["sweep", path.to_str().unwrap(), "--json"])
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .unwrap();
        assert!(out.status.success());
        out.stdout
    };
    assert_eq!(go("1"), go("2"));
}

#[test]
fn contract_case_edits_still_sweep() {
    // A range in predict's own case format works for predict too.
    let text = CONTRACT_CASE.replace(
        "alpha_deg = 30.0        # a number or a list of numbers",
        "alpha_deg = { from = 20.0, to = 30.0, step = 5.0 }",
    );
    let path = temp_case("predict-range", &text);
    let v = run_json(&["predict", path.to_str().unwrap(), "--json"]);
    let alphas: Vec<f64> = v.as_array().unwrap().iter().map(|r| num(r, "alpha_deg")).collect();
    assert_eq!(alphas, [20.0, 25.0, 30.0]);
}

/// A requested loop α without a cycle is said on stderr and recorded in results.json, instead of
/// a plot silently missing: the 80° geometry sweep has no cycle at its requested 27° and 32°.
#[test]
fn missing_loops_are_reported() {
    let dir = std::env::temp_dir().join(format!("wingrock_missing_loops_{}", std::process::id()));
    let out = run(&[
        "sweep",
        fixture("delta80_sweep.toml").to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("loops_alpha_deg 27") && err.contains("loops_alpha_deg 32"),
        "{err}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    assert_eq!(v["missing_details"].as_array().map(|a| a.len()), Some(2));
    let _ = std::fs::remove_dir_all(dir);
}
