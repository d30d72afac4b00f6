//! `wingrock continue`: the JSON contract, the files of `--out`, and bad input.

use crate::support::{fixture, num, run, run_json, temp_case};

/// Run `wingrock continue CASE ARGS…`, assert that it fails with one line on stderr, and return
/// that line.
fn one_line_error(case: &std::path::Path, args: &[&str]) -> String {
    let mut a = vec!["continue", case.to_str().unwrap()];
    a.extend(args.iter().copied());
    let o = run(&a);
    assert!(!o.status.success(), "{a:?}");
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(err.trim_end().lines().count(), 1, "{a:?}: {err}");
    err
}

#[test]
fn json_contract_of_a_one_dof_branch_in_cl_p0() {
    let f = fixture("delta80_derivatives.toml");
    let v = run_json(&[
        "continue",
        f.to_str().unwrap(),
        "--parameter",
        "Cl_p0",
        "--from",
        "-0.02",
        "--to",
        "0.1",
        "--json",
    ]);
    let branches = v["branches"].as_array().expect("branches");
    // The Hopf branch; the case's own cycle (C_lp0 = 0.05) lies on it and starts no other.
    assert_eq!(branches.len(), 1, "{v}");
    let b = &branches[0];
    assert_eq!(b["end"], "parameter_bound");
    let pts = b["points"].as_array().unwrap();
    assert!(pts.len() > 20);
    for p in pts {
        let mut keys: Vec<&str> = p.as_object().unwrap().keys().map(String::as_str).collect();
        keys.sort_unstable();
        assert_eq!(keys, ["amplitude_deg", "parameter", "period_s", "stable"]);
        assert_eq!(p["stable"], true);
        // Eq. 9 is linear in C_lp0: A = 35.29 deg (C_lp0/0.05) (docs/theory.md §4.1); the exact
        // orbit within the first-order error of ε ≤ 0.05, 0.05 % (docs/theory.md §4.1).
        let a9 = 35.293 * num(p, "parameter") / 0.05;
        assert!((num(p, "amplitude_deg") - a9).abs() <= 5e-4 * a9 + 1e-3, "{p}");
        // P = 2π/Ω = 1.0742 s at every C_lp0.
        assert!((num(p, "period_s") / 1.0742 - 1.0).abs() < 5e-4, "{p}");
    }
    let sp = v["special_points"].as_array().unwrap();
    assert_eq!(sp.len(), 1);
    assert_eq!(sp[0]["kind"], "hopf");
    assert!(num(&sp[0], "parameter").abs() < 1e-9);
    assert_eq!(num(&sp[0], "amplitude_deg"), 0.0);
}

#[test]
fn out_writes_csv_json_and_the_svg() {
    let f = fixture("delta80_threshold_cycle.toml");
    let dir = std::env::temp_dir().join(format!("wingrock-cli-continue-{}", std::process::id()));
    let o = run(&[
        "continue",
        f.to_str().unwrap(),
        "--parameter",
        "Cl_p0",
        "--from",
        "-0.05",
        "--to",
        "0.01",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(dir.join("branches.csv")).unwrap();
    assert!(csv.starts_with("branch,start,Cl_p0,amplitude_deg,"));
    // The threshold cycle is unstable (docs/theory.md §4.1): every row says so.
    assert!(csv.lines().skip(1).all(|l| l.contains(",false,")), "{csv}");
    let svg = std::fs::read_to_string(dir.join("bifurcation.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("unstable") && svg.contains("Hopf"));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("branches.json")).unwrap()).unwrap();
    assert!(!v["branches"].as_array().unwrap().is_empty());
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("special points:") && text.contains("Hopf"), "{text}");
}

#[test]
fn three_dof_alpha_branch_starts_from_the_case_cycle() {
    let f = fixture("flying_wing_3dof.toml");
    let v = run_json(&[
        "continue",
        f.to_str().unwrap(),
        "--parameter",
        "alpha_deg",
        "--from",
        "20",
        "--to",
        "30",
        "--json",
    ]);
    let branches = v["branches"].as_array().unwrap();
    assert_eq!(branches.len(), 2, "forward and backward from the HB1 cycle at 25 deg");
    // The start point is the 25 deg cycle: 0.74800 rad = 42.857 deg, 2.42040 s
    // (docs/validation/core.md, set B, simulation), both branches.
    for b in branches {
        let p0 = &b["points"][0];
        assert!((num(p0, "parameter") - 25.0).abs() < 1e-9);
        assert!((num(p0, "amplitude_deg") / 42.857 - 1.0).abs() < 1e-4, "{p0}");
        assert!((num(p0, "period_s") / 2.42040 - 1.0).abs() < 1e-5, "{p0}");
        assert_eq!(b["end"], "parameter_bound");
    }
    assert!(
        v["first_order"]
            .as_array()
            .unwrap()
            .iter()
            .any(|f| f["method"] == "hb1")
    );
}

#[test]
fn bad_parameters_are_one_line_errors() {
    let f = fixture("delta80_derivatives.toml");
    for (args, want) in [
        (vec!["--parameter", "Cl_q"], "invalid --parameter Cl_q"),
        (vec!["--parameter", "alpha"], "expected alpha_deg"),
        (vec!["--parameter", "Cn_r"], "no effect on the 1-DOF model"),
        (vec!["--parameter", "Cl_p0", "--from", "0.1", "--to", "0.0"], "range.hi"),
        (
            vec!["--parameter", "Cl_p0", "--from", "-0.2", "--to", "-0.1"],
            "no branch",
        ),
    ] {
        let err = one_line_error(&f, &args);
        assert!(err.contains(want), "{args:?}: {err}");
    }
    let bad = temp_case("continue-bad", "units = \"US\"\n");
    let o = run(&["continue", bad.to_str().unwrap(), "--parameter", "Cl_p0"]);
    assert!(!o.status.success());
}

/// A `[derivatives]` table against α continues in α through its nodes (the linear
/// interpolation kinks the branch at each; every piece is continued on its own and joined), to
/// the table's end. At the node α = 30° the table row is the derivative fixture's set, whose
/// Eq. 9 amplitude is 0.61598 rad (docs/theory.md §4.1, by hand from the paper's formula): the
/// exact cycle there agrees within 5e-4 rad, the bound the validation table uses for the
/// exact cycle against Eq. 9 on this case (its measured gap is 3e-6).
#[test]
fn a_derivative_table_continues_in_alpha_through_its_nodes() {
    let f = fixture("delta80_table_sweep.toml");
    let v = run_json(&["continue", f.to_str().unwrap(), "--parameter", "alpha_deg", "--json"]);
    let b = &v["branches"][0];
    assert_eq!(b["start"], "hopf", "{v}");
    assert_eq!(b["end"], "parameter_bound", "{}", b["end_detail"]);
    let pts = b["points"].as_array().unwrap();
    // the branch stops within a step of the table's end
    let last = pts.last().unwrap()["parameter"].as_f64().unwrap();
    assert!(last > 39.9 && last <= 40.0 + 1e-6, "{last}");
    let at30 = pts
        .iter()
        .find(|p| (p["parameter"].as_f64().unwrap() - 30.0).abs() < 1e-9)
        .expect("a point on the node at 30 deg");
    let a = at30["amplitude_deg"].as_f64().unwrap().to_radians();
    assert!((a - 0.61598).abs() < 5e-4, "{a}");
    // the Hopf point where the table's C_lp0 crosses zero (0 at 20 deg by the table)
    let hopf = v["special_points"][0]["parameter"].as_f64().unwrap();
    assert!((hopf - 20.0).abs() < 1e-3, "{hopf}");
    // a table continues in alpha only, never outside the table
    for (args, want) in [
        (vec!["--parameter", "Cl_p0"], "expected alpha_deg"),
        (vec!["--parameter", "alpha_deg", "--to", "50"], "--to"),
    ] {
        let err = one_line_error(&f, &args);
        assert!(err.contains(want), "{args:?}: {err}");
    }
}

/// A `[geometry]` case continues in α through the lattice's own quasi-steady roll equation. The
/// steady lattice with vortex lift damps the 80° delta's roll at every α (docs/validation.md,
/// the steady model's negative result): no Hopf crossing and no cycle, which the error says
/// with the trim's least damped growth rate. An unsteady case is pointed to `identify`.
#[test]
fn a_planform_continues_through_its_lattice_and_says_why_there_is_no_branch() {
    let planform = fixture("delta80_sweep.toml");
    let err = one_line_error(&planform, &["--parameter", "alpha_deg"]);
    assert!(
        err.contains("no Hopf crossing of the lattice's quasi-steady motion"),
        "{err}"
    );
    assert!(err.contains("largest oscillatory growth rate is -"), "{err}");
    for (args, want) in [
        (vec!["--parameter", "Cl_p0"], "expected alpha_deg for a [geometry] case"),
        (
            vec!["--parameter", "alpha_deg", "--from", "30", "--to", "20"],
            "--from/--to",
        ),
    ] {
        let err = one_line_error(&planform, &args);
        assert!(err.contains(want), "{args:?}: {err}");
    }
    for f in ["delta80_unsteady.toml", "delta80_unsteady_sweep.toml"] {
        let err = one_line_error(&fixture(f), &["--parameter", "alpha_deg"]);
        assert!(err.contains("wingrock identify"), "{f}: {err}");
    }
}

/// The literature polynomial of `nayfeh1989_delta80_alpha25.toml` continued in its own a2:
/// φ'' = C1 (a1 φ + a2 φ' + a3 φ³ + a4 φ² φ' + a5 φ φ'²) − C2 φ'. Closed forms (first-order
/// averaging of the damping terms, φ = A cos θ): the linear damping C1 a2 − C2 vanishes at the
/// Hopf point a2 = C2/C1, and the energy balance (C1 a2 − C2)/2 + C1 a4 A²/8 = 0 gives
/// A² = −4 (C1 a2 − C2)/(C1 a4) (a3 and a5 only move the frequency at this order).
#[test]
fn a_polynomial_case_continues_in_its_own_coefficient() {
    let (c1, c2, a1, a3, a4, a5): (f64, f64, f64, f64, f64, f64) = (0.354, 0.001, -0.05686, 0.07334, -0.35970, 1.46810);
    let f = fixture("nayfeh1989_delta80_alpha25.toml");
    let v = run_json(&["continue", f.to_str().unwrap(), "--parameter", "a2", "--json"]);
    assert_eq!(v["parameter_name"], "a2");
    let sp = v["special_points"].as_array().unwrap();
    let hopf: Vec<_> = sp.iter().filter(|s| s["kind"] == "hopf").collect();
    assert_eq!(hopf.len(), 1, "{v}");
    // bisected to 1e-12 of the range (docs/continuation.md)
    assert!((num(hopf[0], "parameter") - c2 / c1).abs() < 1e-9, "{}", hopf[0]);
    let fo = |a2: f64| (-4.0 * (c1 * a2 - c2) / (c1 * a4)).sqrt().to_degrees();
    // the first-order markers are that closed form, to round-off of the quadrature (1e-9)
    let markers = v["first_order"][0]["points"].as_array().unwrap();
    assert!(markers.len() > 10);
    for m in markers {
        let (p, a) = (num(m, "parameter"), num(m, "amplitude_deg"));
        assert!((a / fo(p) - 1.0).abs() < 1e-9, "{m} vs {}", fo(p));
    }
    // The continued orbit near the Hopf point: the first branch point past 2 deg agrees with
    // the closed form to twice the neglected relative stiffness change at that amplitude,
    // κ = A² (3|a3|/4 + |a5| ω²/4)/|a1| with ω² = C1|a1| (the first harmonics of a3 φ³ and of
    // a5 φ φ'²): the orbit's shape is no longer the cosine the averaging assumes.
    let b = &v["branches"][0];
    assert_eq!(b["start"], "hopf");
    let p = b["points"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| num(p, "amplitude_deg") >= 2.0)
        .expect("a point past 2 deg");
    let a = num(p, "amplitude_deg").to_radians();
    let kappa = a * a * (0.75 * a3.abs() + 0.25 * a5.abs() * c1 * a1.abs()) / a1.abs();
    let ratio = num(p, "amplitude_deg") / fo(num(p, "parameter"));
    assert!(
        (ratio - 1.0).abs() <= 2.0 * kappa,
        "{p}: ratio {ratio}, bound {}",
        2.0 * kappa
    );
}

#[test]
fn a_polynomial_case_refuses_a_parameter_it_does_not_have() {
    let f = fixture("nayfeh1989_delta80_alpha25.toml");
    let err = one_line_error(&f, &["--parameter", "Cl_p0"]);
    assert!(
        err.contains("Cl_p0") && err.contains("a1, a2, a3, a4, a5, C1, C2"),
        "{err}"
    );
}
