//! `[uncertainty]` in predict and sweep cases: the JSON keys, determinism across thread
//! counts, and bad tables.

use crate::support::{CONTRACT_CASE, fixture, num, temp_case};
use std::process::Command;

const TABLE: &str = "\n[uncertainty]\nsamples = 4000\nseed = 5\nCl_pp = { sd = 0.2, relative = true }\nCl_pbeta = { sd = 0.1, relative = true }\n";

fn run_threads(args: &[&str], threads: &str) -> serde_json::Value {
    let o = Command::new(env!("CARGO_BIN_EXE_wingrock"))
        .args(args)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("JSON")
}

#[test]
fn predict_json_gains_the_uncertainty_object_identical_at_one_and_two_threads() {
    let path = temp_case("uncertainty-predict", &format!("{CONTRACT_CASE}{TABLE}"));
    let args = ["predict", path.to_str().unwrap(), "--json"];
    let one = run_threads(&args, "1");
    let two = run_threads(&args, "2");
    assert_eq!(one, two);
    let u = &one[0]["uncertainty"];
    for key in [
        "samples",
        "probability_wing_rock",
        "amplitude_deg_q05",
        "amplitude_deg_q50",
        "amplitude_deg_q95",
        "period_s_q05",
        "period_s_q50",
        "period_s_q95",
    ] {
        assert!(u[key].is_number(), "{key} in {u}");
    }
    assert_eq!(num(u, "samples"), 4000.0);
    // C_lp0 > 0 in every sample (it is not uncertain) and D < 0 in all but a negligible
    // fraction: wing rock everywhere.
    assert_eq!(num(u, "probability_wing_rock"), 1.0);
    // The nominal 35.29 deg lies inside the band, and Eq. 9's A ∝ 1/D skews the band upward
    // (a larger share of the width above the median than below).
    let (q05, q50, q95) = (
        num(u, "amplitude_deg_q05"),
        num(u, "amplitude_deg_q50"),
        num(u, "amplitude_deg_q95"),
    );
    assert!(q05 < 35.29 && 35.29 < q95);
    assert!(q95 - q50 > q50 - q05);
    // Only C_lβ sets the period (Eq. 7): a point band.
    assert_eq!(num(u, "period_s_q05"), num(u, "period_s_q95"));
    assert!(u["delta_method"].is_object());
}

#[test]
fn sweep_json_points_with_a_cycle_carry_a_band() {
    let text = std::fs::read_to_string(fixture("delta80_table_sweep.toml")).unwrap();
    let path = temp_case("uncertainty-sweep", &format!("{text}{TABLE}"));
    let v = run_threads(&["sweep", path.to_str().unwrap(), "--json"], "2");
    let pts = v.as_array().expect("array");
    let with: Vec<_> = pts.iter().filter(|p| p["status"] == "limit_cycle").collect();
    assert!(!with.is_empty());
    assert!(with.iter().all(|p| p["uncertainty"]["samples"] == 4000));
    // The plots draw the band around the nominal curve.
    let dir = std::env::temp_dir().join(format!("wingrock-cli-band-{}", std::process::id()));
    let o = Command::new(env!("CARGO_BIN_EXE_wingrock"))
        .args(["sweep", path.to_str().unwrap(), "--out", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(dir.join("amplitude.svg")).unwrap();
    assert!(svg.contains("95 % quantile (Monte Carlo)") && svg.contains("5 % quantile (Monte Carlo)"));
}

#[test]
fn bad_uncertainty_tables_are_one_line_errors_naming_the_key() {
    for (table, want) in [
        ("[uncertainty]\nCl_q = { sd = 0.1 }\n", "uncertainty.Cl_q"),
        ("[uncertainty]\nCl_pp = { sd = -0.1 }\n", "uncertainty.Cl_pp.sd"),
        (
            "[uncertainty]\nsamples = 1\nCl_pp = { sd = 0.1 }\n",
            "uncertainty.samples",
        ),
    ] {
        let path = temp_case("uncertainty-bad", &format!("{CONTRACT_CASE}\n{table}"));
        let o = Command::new(env!("CARGO_BIN_EXE_wingrock"))
            .args(["predict", path.to_str().unwrap(), "--json"])
            .output()
            .unwrap();
        assert!(!o.status.success(), "{table}");
        let err = String::from_utf8(o.stderr).unwrap();
        assert!(err.contains(want), "{table}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1);
    }
}
