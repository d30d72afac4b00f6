//! AVL geometry files through the binary (docs/avl.md): `derivatives --avl` gives the same
//! array as the same wing written as a TOML case, `[geometry] avl` is the same as `--avl`,
//! `--format avl-st` prints the same numbers in AVL's layout, unsupported keywords are one
//! line naming keyword and line, and an AVL file runs through `sweep`.

use crate::support::{fixture, run, run_json};

/// The TOML wing's trailing edge is given as literals (1.0, 1.0, 1.3), the AVL file's as
/// leading edge plus chord: node positions equal to a few units of 2^-53, amplified up to 1e8
/// where a bound-leg midpoint is within a vortex core of a trailing leg (core 1e-4 of the strip
/// width, sensitivity ~ 1/r^2; crates/wingrock-aero/tests/avl.rs), with a factor 10 margin.
const ROUND_OFF: f64 = 1e-7;

fn derivs(args: &[&str]) -> serde_json::Value {
    let mut a = vec!["derivatives"];
    a.extend_from_slice(args);
    a.extend(["--potential", "--json"]);
    run_json(&a)
}

fn assert_same_array(a: &serde_json::Value, b: &serde_json::Value, tol: f64) {
    let (a, b) = (a.as_array().unwrap(), b.as_array().unwrap());
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        for key in [
            "case",
            "alpha_deg",
            "beta_deg",
            "mach",
            "model",
            "vortex_lift",
            "lattice",
            "reference",
        ] {
            assert_eq!(x[key], y[key], "{key}");
        }
        for axes in ["body", "stability"] {
            for (k, v) in x[axes].as_object().unwrap() {
                let (p, q) = (v.as_f64().unwrap(), y[axes][k].as_f64().unwrap());
                assert!(
                    (p - q).abs() <= tol * (1.0 + p.abs().max(q.abs())),
                    "{axes}.{k}: {p} vs {q}"
                );
            }
        }
    }
}

#[test]
fn avl_file_gives_the_array_of_the_same_wing_as_toml() {
    let avl = fixture("avl/trapezoid.avl");
    let toml = fixture("avl/trapezoid.toml");
    let a = derivs(&["--avl", avl.to_str().unwrap(), "--alpha-deg", "2", "--alpha-deg", "8"]);
    let t = derivs(&[toml.to_str().unwrap()]);
    assert_same_array(&a, &t, ROUND_OFF);
    assert_eq!(a[0]["lattice"]["cspace"], 1.0);
    assert_eq!(a[0]["lattice"]["vortices"], 144);
    // the case file naming the AVL file runs the same code on the same numbers: equal exactly
    let c = derivs(&[fixture("avl/trapezoid_case.toml").to_str().unwrap()]);
    assert_eq!(a, c);
}

#[test]
fn avl_st_prints_the_json_numbers_in_avls_layout() {
    let avl = fixture("avl/simple_wing.avl");
    let args = [
        "derivatives",
        "--avl",
        avl.to_str().unwrap(),
        "--alpha-deg",
        "1",
        "--potential",
    ];
    let j = run_json(&[&args[..], &["--json"]].concat());
    let o = run(&[&args[..], &["--format", "avl-st"]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains(" Stability-axis derivatives..."), "{text}");
    // "name =   value" in AVL's layout, six decimals: the JSON number to half a unit of the 6th
    let value = |name: &str| -> f64 {
        let at = text
            .find(&format!(" {name} ="))
            .unwrap_or_else(|| panic!("{name} in\n{text}"));
        text[at + name.len() + 3..]
            .split_whitespace()
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    let s = &j[0]["stability"];
    for (name, key) in [
        ("CLa", "CL_alpha"),
        ("Clb", "Cl_beta"),
        ("Cma", "Cm_alpha"),
        ("Clp", "Cl_p"),
        ("Cnr", "Cn_r"),
        ("Cmq", "Cm_q"),
    ] {
        let want = s[key].as_f64().unwrap();
        assert!(
            (value(name) - want).abs() <= 0.5e-6 + 1e-15,
            "{name}: {} vs {want}",
            value(name)
        );
    }
    // AVL 3.35 on this wing (VortexLattice.jl's record, crates/wingrock-aero/tests/avl.rs):
    // CLa = 4.638088 printed, our lattice being AVL's
    assert!((value("CLa") - 4.638088).abs() <= 1e-6 + 4.7e-6, "{}", value("CLa"));
}

fn temp_avl(tag: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("wingrock-cli-avl-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(format!("{tag}.avl"));
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn unsupported_avl_keyword_is_one_line_naming_keyword_and_line() {
    let text = std::fs::read_to_string(fixture("avl/trapezoid.avl")).unwrap();
    let text = text.replace("NACA\n0012\n", "AFILE\nsd7037.dat\n");
    let line = text.lines().position(|l| l == "AFILE").unwrap() + 1;
    let p = temp_avl("afile", &text);
    let o = run(&[
        "derivatives",
        "--avl",
        p.to_str().unwrap(),
        "--alpha-deg",
        "5",
        "--potential",
        "--json",
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains(&format!("AVL line {line}: AFILE")), "{err}");
    // no --alpha-deg: an AVL file has no flight condition
    let o = run(&[
        "derivatives",
        "--avl",
        fixture("avl/trapezoid.avl").to_str().unwrap(),
        "--potential",
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--alpha-deg"));
}

#[test]
fn an_avl_file_runs_through_sweep() {
    let v = run_json(&["sweep", fixture("avl/delta_sweep.toml").to_str().unwrap(), "--json"]);
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 5, "alpha 20..40 step 5");
    for r in rows {
        assert_ne!(r["status"], "error", "{r}");
    }
}
