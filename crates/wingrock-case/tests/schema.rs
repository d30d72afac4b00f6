//! The schema's contract: one document for every command, typed errors that name key, value
//! and expectation, degrees at the edge only, and no section ignored silently.

use wingrock_case::{
    AeroKind, CaseDocument, CaseError, PlanformCase, PredictCase, RollCase, SweepCase, TomlError, UnsteadyCase,
    parse_alpha_list,
};
use wingrock_solver::Dof;

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures");

fn fixture(name: &str) -> String {
    std::fs::read_to_string(format!("{FIXTURES}/{name}")).unwrap()
}

fn edit(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "{from:?}");
    text.replacen(from, to, 1)
}

#[test]
fn an_invalid_value_names_key_value_and_expectation() {
    let text = edit(&fixture("delta80_derivatives.toml"), "speed = 50.0", "speed = -50.0");
    match PredictCase::parse(&text, "t", "predict") {
        Err(CaseError::Invalid { key, value, expected }) => {
            assert_eq!(key, "flight.speed");
            assert_eq!(value, "-50");
            assert!(expected.contains("> 0"), "{expected}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_missing_key_and_a_missing_table_are_named() {
    let text = edit(&fixture("delta80_derivatives.toml"), "Cl_p0 = 0.05", "");
    let e = PredictCase::parse(&text, "t", "predict").unwrap_err();
    assert!(
        matches!(&e, CaseError::MissingKey { key, .. } if key == "derivatives.Cl_p0"),
        "{e:?}"
    );
    let text = fixture("delta80_derivatives.toml").replace("[mass]", "[nothing]");
    // `[nothing]` is not a section: an unknown key of the document, located by line
    let e = PredictCase::parse(&text, "t", "predict").unwrap_err();
    let CaseError::Toml(TomlError { location, message, .. }) = &e else {
        panic!("{e:?}")
    };
    assert!(location.is_some() && message.contains("nothing"), "{e}");
}

#[test]
fn the_toml_error_is_one_line_with_line_column_and_dotted_key() {
    let text = "units = \"US\"\n[flight]\nspeed = \"fast\"\n";
    let e = CaseDocument::parse(text).unwrap_err().to_string();
    assert!(e.starts_with("line 3, column 9: flight.speed: "), "{e}");
    assert!(!e.contains('\n'), "{e}");
    // a span after multi-byte characters must not split one
    let e = CaseDocument::parse("name = \"ééé\" x\n").unwrap_err().to_string();
    assert!(e.starts_with("line 1"), "{e}");
}

#[test]
fn degrees_at_the_edge_radians_inside() {
    let cf = PredictCase::parse(&fixture("delta80_derivatives.toml"), "t", "predict").unwrap();
    let case = cf.case_at(30.0).unwrap();
    // to_radians is one rounding of the exact product: within an ulp of pi/6
    assert!((case.flight.alpha_s - std::f64::consts::FRAC_PI_6).abs() <= f64::EPSILON);
    assert_eq!(case.flight.theta, case.flight.alpha_s, "theta defaults to alpha");
    let s = SweepCase::parse(&fixture("delta80_table_sweep.toml"), "t").unwrap();
    for (deg, rad) in s.alphas_deg.iter().zip(&s.spec.alphas) {
        assert_eq!(deg.to_radians(), *rad);
    }
}

#[test]
fn an_alpha_range_expands_without_accumulated_rounding() {
    let v: toml::Value = toml::from_str("a = { from = 20.0, to = 21.0, step = 0.1 }").unwrap();
    let list = parse_alpha_list("flight.alpha_deg", &v["a"]).unwrap();
    assert_eq!(list.len(), 11);
    // from + k step: the k-th point carries one rounding of the product and one of the sum, not
    // k of them, so it is within 2 ulp(21) of the decimal value
    for (k, a) in list.iter().enumerate() {
        assert!(
            (a - (20.0 + 0.1 * k as f64)).abs() <= 2.0 * 21f64 * f64::EPSILON,
            "{k}: {a}"
        );
    }
    assert_eq!(*list.last().unwrap(), 21.0, "the end point is kept, never overshot");
    let v: toml::Value = toml::from_str("a = { from = 30.0, to = 20.0, step = 1.0 }").unwrap();
    assert!(
        parse_alpha_list("flight.alpha_deg", &v["a"])
            .unwrap_err()
            .to_string()
            .contains("reversed")
    );
}

/// The 1-DOF mass defaults once differed between `predict` (NaN) and `sweep` (1 and Ixx):
/// both now read `[mass]` through one function.
#[test]
fn predict_and_sweep_read_the_same_mass() {
    let text = fixture("delta80_derivatives.toml");
    let p = PredictCase::parse(&text, "t", "predict").unwrap();
    let s = SweepCase::parse(&text, "t").unwrap();
    let pm = p.case_at(30.0).unwrap().mass;
    let sm = s.spec.configurations[0].mass;
    assert_eq!(pm.ixx, sm.ixx);
    assert_eq!(pm.ixz, sm.ixz);
    assert!(pm.mass.is_nan() && sm.mass.is_nan(), "unused in 1-DOF, and not made up");
    assert!(pm.izz.is_nan() && sm.izz.is_nan());
}

#[test]
fn a_planform_sweep_file_is_read_by_every_planform_command() {
    let text = fixture("delta80_sweep.toml");
    let s = SweepCase::parse(&text, "t").unwrap();
    assert_eq!(s.aero, AeroKind::Geometry);
    let p = PlanformCase::parse(&text, "t", &[], "derivatives").unwrap();
    assert_eq!(p.alphas_deg, s.alphas_deg);
    assert!(p.notes.iter().any(|n| n.contains("[sweep]")), "{:?}", p.notes);
    let u = UnsteadyCase::parse(&text, None, Some(20.0)).unwrap();
    assert!(u.notes.iter().any(|n| n.contains("[sweep]")), "{:?}", u.notes);
}

/// A section a command cannot use is a note, never dropped without a word.
#[test]
fn unused_sections_are_named() {
    let text = format!(
        "{}\n[unsteady]\nmotion = \"impulsive\"\n",
        fixture("delta80_derivatives.toml")
    );
    let p = PredictCase::parse(&text, "t", "predict").unwrap();
    assert_eq!(
        p.notes,
        vec!["note: [unsteady] is not used by `wingrock predict`".to_string()]
    );
    let s = SweepCase::parse(&text, "t").unwrap();
    assert!(s.notes.iter().any(|n| n.contains("[unsteady]")), "{:?}", s.notes);
    let none = PredictCase::parse(&fixture("delta80_derivatives.toml"), "t", "predict").unwrap();
    assert!(none.notes.is_empty(), "{:?}", none.notes);
}

#[test]
fn a_derivative_table_is_the_sweeps_and_an_error_for_predict() {
    let text = edit(
        &fixture("delta80_derivatives.toml"),
        "Cl_beta = -0.10",
        "alpha_deg = [20.0, 40.0]\nCl_beta = [-0.08, -0.12]",
    );
    let e = PredictCase::parse(&text, "t", "predict").unwrap_err();
    assert!(e.to_string().contains("derivatives.alpha_deg"), "{e}");
    let s = SweepCase::parse(&text, "t").unwrap();
    assert_eq!(s.spec.configurations.len(), 1);
}

#[test]
fn the_sweep_reads_vortex_lift_effects() {
    let text = format!("{}\n[vortex_lift]\nbreakdown = false\n", fixture("delta80_sweep.toml"));
    let s = SweepCase::parse(&text, "t").unwrap();
    let wingrock_sweep::AeroSource::VortexLattice { nonlinear, .. } = &s.spec.configurations[0].aero else {
        panic!("a planform sweep builds the vortex lattice")
    };
    assert!(!nonlinear.breakdown);
    let e = SweepCase::parse(
        &format!(
            "{}\n[vortex_lift]\nrotary = false\n",
            fixture("delta80_table_sweep.toml")
        ),
        "t",
    )
    .unwrap_err();
    assert!(matches!(e, CaseError::NotUsedHere { .. }), "{e:?}");
}

/// The polynomial of the literature (docs/theory.md §2.1) in the model's time, and in seconds.
#[test]
fn a_polynomial_case_converts_its_time_unit() {
    let text = fixture("nayfeh1989_delta80_alpha25.toml");
    let RollCase::Polynomial(p) = RollCase::parse(&text, "t", "predict").unwrap() else {
        panic!("a [polynomial] case")
    };
    assert_eq!(p.alpha_deg, 25.0);
    assert_eq!(p.time_unit_s, None);
    // phi'' = C1 a1 phi + (C1 a2 - C2) phi' + ..., the fixture's numbers
    assert_eq!(p.model.phi, 0.354 * -0.05686);
    assert_eq!(p.model.phi_dot, 0.354 * 0.03254 - 0.001);
    let RollCase::Polynomial(s) = RollCase::parse(
        &edit(&text, "C2 = 0.001", "C2 = 0.001\ntime_unit_s = 0.5"),
        "t",
        "predict",
    )
    .unwrap() else {
        panic!("a [polynomial] case")
    };
    // t = T tau: the stiffness scales as 1/T^2, the linear damping as 1/T, phi phi'^2 not at all
    // (one rounding each side of the comparison)
    let tol = 4.0 * f64::EPSILON;
    assert!((s.model.phi * 0.25 / p.model.phi - 1.0).abs() <= tol);
    assert!((s.model.phi_dot * 0.5 / p.model.phi_dot - 1.0).abs() <= tol);
    assert_eq!(s.model.phi_phidot2, p.model.phi_phidot2);
    let e = RollCase::parse(&edit(&text, "a1 = -0.05686", "a1 = 0.05686"), "t", "predict").unwrap_err();
    assert!(e.to_string().contains("polynomial.a1"), "{e}");
}

#[test]
fn three_dof_needs_its_keys_and_says_so() {
    let text = edit(&fixture("delta80_derivatives.toml"), "dof = 1", "dof = 3");
    let e = PredictCase::parse(&text, "t", "predict").unwrap_err().to_string();
    assert!(e.contains("mass.mass") && e.contains("model.dof = 3"), "{e}");
    let p = PredictCase::parse(&fixture("flying_wing_3dof.toml"), "t", "predict").unwrap();
    assert_eq!(p.model.dof, Dof::Three);
}

/// Moved from the CLI: the unsteady view names the key of every bad `[unsteady]` value, at
/// parse time or when the lattice is built.
#[test]
fn unsteady_bad_keys_are_named() {
    const CASE: &str = "name = \"t\"\n[geometry]\nplanform = \"delta\"\nsweep_deg = 80.0\nroot_chord = 1.0\n\
        moment_ref_x = 0.6\n[lattice]\nn_span = 2\nn_chord = 2\n[flight]\nspeed = 50.0\ndensity = 0.002377\n\
        alpha_deg = 20.0\n[mass]\nIxx = 2.7e-4\n";
    for (extra, key) in [
        ("[unsteady]\ntime_step = -1.0\n", "time_step"),
        ("[unsteady]\nmotion = \"spin\"\n", "motion"),
        ("[unsteady]\nkutta = \"maybe\"\n", "unsteady.kutta"),
        ("[unsteady]\napex = \"maybe\"\n", "unsteady.apex"),
        ("[unsteady]\nbogus = 1.0\n", "bogus"),
        (
            "[unsteady]\nreduced_frequency = -0.1\nmotion = \"forced-roll\"\n",
            "reduced_frequency",
        ),
    ] {
        let e = UnsteadyCase::parse(&format!("{CASE}{extra}"), None, None).and_then(|c| c.build().map(|_| ()));
        let e = e.err().unwrap().to_string();
        assert!(e.contains(key), "{e} should name {key}");
    }
    let text = CASE.replace("alpha_deg = 20.0", "alpha_deg = [10.0, 20.0]");
    let e = UnsteadyCase::parse(&text, None, None).unwrap_err().to_string();
    assert!(e.contains("flight.alpha_deg"), "{e}");
}

#[test]
fn configuration_patches_name_their_index() {
    let text = format!(
        "{}\n[[sweep.configuration]]\nname = \"x\"\ngeometry = {{ sweep_deg = 95.0 }}\n",
        fixture("delta80_sweep.toml")
    );
    let e = SweepCase::parse(&text, "t").unwrap_err();
    assert!(
        matches!(&e, CaseError::In { at, .. } if at == "sweep.configuration[0]"),
        "{e:?}"
    );
    assert!(e.to_string().contains("geometry.sweep_deg"), "{e}");
}
