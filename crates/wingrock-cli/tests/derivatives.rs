//! `wingrock derivatives` on the planform fixtures and the documented delta case.

use crate::support::{fixture, num, run, run_json, temp_case};

/// The 80° delta case of the `derivatives` case-file contract (docs/aero-model.md shows the same
/// keys): the contract.
const ISSUE_CASE: &str = r#"name = "80-deg flat delta"
units = "US"
[geometry]
planform = "delta"
sweep_deg = 80.0        # leading-edge sweep
root_chord = 1.0
moment_ref_x = 0.6      # from the apex, along the root chord, in length units
[lattice]
n_span = 40             # per semispan
n_chord = 24
spacing = "cosine"      # or "uniform"
[flight]
alpha_deg = [0.0, 10.0, 20.0]
"#;

const KEYS: [&str; 13] = [
    "CL", "CL_alpha", "CY_beta", "Cl_beta", "Cn_beta", "CY_p", "Cl_p", "Cn_p", "CY_r", "Cl_r", "Cn_r", "Cm_alpha",
    "Cm_q",
];

fn derivatives_json(args: &[&str]) -> Vec<serde_json::Value> {
    let mut all = vec!["derivatives"];
    all.extend_from_slice(args);
    all.push("--json");
    run_json(&all).as_array().expect("a JSON array").clone()
}

/// The contract case runs as written: one object per alpha of the file, every key present, the
/// reference values of the 80° delta ($S = c_r^2/\tan 80°$, $b = 2c_r/\tan 80°$, $\bar c = 2c_r/3$)
/// and `"vortex_lift": true` (the vortex lift is the default).
#[test]
fn issue_delta_case_works_as_written() {
    let path = temp_case("issue3_delta", ISSUE_CASE);
    let arr = derivatives_json(&[path.to_str().unwrap()]);
    assert_eq!(arr.len(), 3);
    let t = 80f64.to_radians().tan();
    for (r, alpha) in arr.iter().zip([0.0, 10.0, 20.0]) {
        assert_eq!(num(r, "alpha_deg"), alpha);
        // without --potential the vortex lift is included
        assert_eq!(r["vortex_lift"], true);
        for axes in ["body", "stability"] {
            for k in KEYS {
                assert!(
                    r[axes][k].as_f64().is_some_and(f64::is_finite),
                    "{axes}.{k} missing in {r}"
                );
            }
        }
        let reference = &r["reference"];
        assert!((num(reference, "area") - 1.0 / t).abs() < 1e-12);
        assert!((num(reference, "span") - 2.0 / t).abs() < 1e-12);
        assert!((num(reference, "chord") - 2.0 / 3.0).abs() < 1e-12);
        assert_eq!(num(reference, "moment_ref_x"), 0.6);
        assert_eq!(r["lattice"]["vortices"], 1920);
    }
    // flat wing: no lift at zero incidence; roll damping; lift slope of a slender delta
    // (slender-wing theory pi A/2 = 1.108 is an upper bound at A = 0.705)
    assert_eq!(num(&arr[0]["body"], "CL"), 0.0);
    let cla = num(&arr[0]["body"], "CL_alpha");
    assert!(cla > 0.9 && cla < 1.108, "{cla}");
    assert!(num(&arr[1]["stability"], "Cl_beta") < 0.0 && num(&arr[1]["stability"], "Cl_p") < 0.0);
}

/// The CLI reproduces the library's numbers (same geometry, lattice and options built by hand):
/// the command is a thin layer over `AeroModel`.
#[test]
fn fixture_matches_the_library() {
    use wingrock_aero::{
        AeroModel, Geometry, LatticeSpec, MomentReference, ReferenceOverrides, SolverOptions, Spacing, Wing,
    };
    let arr = derivatives_json(&[fixture("delta80_geometry.toml").to_str().unwrap(), "--alpha-deg", "20"]);
    assert_eq!(arr.len(), 1);
    let g = Geometry::new(
        Wing::delta(80f64.to_radians(), 1.0).unwrap(),
        None,
        MomentReference::new(0.6, 0.0, 0.0).unwrap(),
        ReferenceOverrides::default(),
    )
    .unwrap();
    let spec = LatticeSpec::new(40, 24, Spacing::Uniform).with_spacing(Spacing::Uniform, Spacing::Cosine);
    let m = AeroModel::new(g, &spec, &SolverOptions::default()).unwrap();
    let d = m.derivatives(20f64.to_radians(), 0.0).unwrap();
    let r = &arr[0];
    let pairs = [
        (num(&r["body"], "Cl_beta"), d.body.cl_beta),
        (num(&r["body"], "Cl_p"), d.body.cl_p),
        (num(&r["stability"], "Cl_p"), d.stability.cl_p),
        (num(&r["stability"], "Cn_r"), d.stability.cn_r),
        (num(&r["stability"], "CL_alpha"), d.stability.lift_alpha),
    ];
    for (cli, lib) in pairs {
        // JSON prints shortest round-trip decimals: exact
        assert_eq!(cli, lib);
    }
}

/// `--alpha-deg` (repeatable) replaces the file's list, `--beta-deg` sets the base sideslip,
/// `--potential` gives the same potential-flow derivatives (`body`, `stability`) without the
/// nonlinear part; the 76° fixture runs too.
#[test]
fn flags_and_the_76_degree_fixture() {
    let p = fixture("delta76_geometry.toml");
    let p = p.to_str().unwrap();
    let all = derivatives_json(&[p]);
    assert_eq!(
        all.iter().map(|r| num(r, "alpha_deg")).collect::<Vec<_>>(),
        [0.0, 10.0, 20.0, 30.0]
    );
    let two = derivatives_json(&[p, "--alpha-deg", "5", "--alpha-deg", "15"]);
    assert_eq!(two.iter().map(|r| num(r, "alpha_deg")).collect::<Vec<_>>(), [5.0, 15.0]);
    let pot = derivatives_json(&[p, "--alpha-deg", "15", "--potential"]);
    assert_eq!(pot[0]["stability"], two[1]["stability"]);
    assert_eq!(pot[0]["vortex_lift"], false);
    let beta = derivatives_json(&[p, "--alpha-deg", "15", "--beta-deg", "5"]);
    assert_eq!(num(&beta[0], "beta_deg"), 5.0);
    assert!(
        num(&beta[0]["body"], "CL") < num(&two[1]["body"], "CL"),
        "sideslip lowers the lift"
    );
    // moment reference at 2/3 c_r, the slender-wing aerodynamic centre: |C_m_alpha| is small
    assert!(num(&all[0]["body"], "Cm_alpha").abs() < 0.1 * num(&all[0]["body"], "CL_alpha"));
    // table output: --potential says the vortex lift is not modelled; the default adds the
    // nonlinear table of effects
    let out = run(&["derivatives", p, "--alpha-deg", "10", "--potential"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("vortex lift not modelled") && text.contains("stability"),
        "{text}"
    );
    let out = run(&["derivatives", p, "--alpha-deg", "10"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("Nonlinear derivatives") && text.contains("+ vortex breakdown"),
        "{text}"
    );
}

/// Bad input: one readable line on stderr, naming the key, and a failure exit.
#[test]
fn bad_cases_name_the_problem() {
    let cases = [
        (
            "unknown_key",
            ISSUE_CASE.replace("root_chord = 1.0", "root_chord = 1.0\nchord_root = 2.0"),
            "chord_root",
        ),
        (
            "missing_ref",
            ISSUE_CASE.replace(
                "moment_ref_x = 0.6      # from the apex, along the root chord, in length units\n",
                "",
            ),
            "moment_ref_x",
        ),
        ("bad_planform", ISSUE_CASE.replace("\"delta\"", "\"ogee\""), "planform"),
        (
            "unused_key",
            ISSUE_CASE.replace("root_chord = 1.0", "root_chord = 1.0\ntaper = 0.5"),
            "taper",
        ),
        ("zero_strips", ISSUE_CASE.replace("n_span = 40", "n_span = 0"), "n_span"),
        (
            "negative_chord",
            ISSUE_CASE.replace("root_chord = 1.0", "root_chord = -1.0"),
            "root_chord",
        ),
        (
            "bad_spacing",
            ISSUE_CASE.replace("\"cosine\"", "\"chebyshev\""),
            "spacing",
        ),
        (
            "bad_alpha",
            ISSUE_CASE.replace("[0.0, 10.0, 20.0]", "[0.0, 95.0]"),
            "alpha_deg",
        ),
    ];
    for (tag, text, key) in cases {
        let path = temp_case(&format!("derivatives_{tag}"), &text);
        let out = run(&["derivatives", path.to_str().unwrap(), "--json"]);
        assert!(!out.status.success(), "{tag} should fail");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim().lines().count(), 1, "{tag}: {err}");
        assert!(err.contains(key), "{tag}: {err}");
    }
}

/// Without `--potential` the JSON carries the nonlinear model: the vortex lift raises
/// C_L above the potential value (Polhamus), the average condition of `[vortex_lift]` is echoed,
/// the effect ladder starts with the potential solution (whose C_L is the potential one) and
/// ends with the case's options (the reported derivatives), and below breakdown the roll is
/// damped (C_lp0 < 0) with a stable dihedral effect (C_lβ < 0).
#[test]
fn vortex_lift_is_the_default() {
    let text = ISSUE_CASE
        .replace("n_span = 40", "n_span = 12")
        .replace("n_chord = 24", "n_chord = 8")
        + "[vortex_lift]\nbeta_ave_deg = 5.0\npbar_ave = 0.02\nreading = \"consistent\"\n";
    let path = temp_case("vortex_lift_default", &text);
    let arr = derivatives_json(&[path.to_str().unwrap(), "--alpha-deg", "20"]);
    let r = &arr[0];
    assert_eq!(r["vortex_lift"], true);
    let nl = &r["nonlinear"];
    assert!(num(nl, "CL") > 1.5 * num(&r["stability"], "CL"), "{nl}");
    assert_eq!(num(&nl["average_condition"], "beta_ave_deg"), 5.0);
    assert_eq!(nl["average_condition"]["reading"], "consistent");
    let effects = nl["effects"].as_array().unwrap();
    assert_eq!(effects[0]["effect"], "potential flow");
    assert!((num(&effects[0], "CL") - num(&r["stability"], "CL")).abs() < 1e-12);
    let last = effects.last().unwrap();
    assert_eq!(last["effect"], "case options");
    for k in ["Cl_beta", "Cl_p0", "Cl_pbeta", "Cl_pp"] {
        assert_eq!(num(last, k), num(&nl["derivatives"], k), "{k}");
    }
    assert!(num(&nl["derivatives"], "Cl_p0") < 0.0 && num(&nl["derivatives"], "Cl_beta") < 0.0);
    // a bad [vortex_lift] key is named
    let bad = temp_case("vortex_lift_bad", &text.replace("pbar_ave = 0.02", "pbar_ave = -1.0"));
    let out = run(&["derivatives", bad.to_str().unwrap(), "--json"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("pbar_ave"));
}

/// A planform sweep case works in `derivatives` as written: no `[lattice]` (the sweep's default
/// lattice), an α range, and its `[sweep]` table named on stderr as unused rather than refused.
#[test]
fn a_sweep_case_gives_its_derivatives() {
    let o = crate::support::run(&["derivatives", fixture("delta80_sweep.toml").to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // alpha_deg = { from = 15.0, to = 45.0, step = 1.0 }: 31 angles
    assert_eq!(v.as_array().unwrap().len(), 31);
    assert!(String::from_utf8_lossy(&o.stderr).contains("[sweep] is not used"));
}
