//! What a new user met (issue 10): the polynomial fixture through `predict` and `simulate`, plots
//! that explain an empty frame and show a one-point branch, no-cycle rows that keep their
//! derivatives and say which one failed, no period for a decaying motion, and sweep tables that
//! fit a terminal.

use crate::support::{CONTRACT_CASE, fixture, num, run, run_json, temp_case};

const TABLE_SWEEP: &str = include_str!("../../../fixtures/delta80_table_sweep.toml");

fn edit(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "{from:?}");
    text.replacen(from, to, 1)
}

/// The fixture's coefficients (Nayfeh, Elzebda & Mook via Tarn & Hsu; fixtures/README.md).
const C1: f64 = 0.354;
const C2: f64 = 0.001;
const A1: f64 = -0.05686;
const A2: f64 = 0.03254;
const A3: f64 = 0.07334;
const A4: f64 = -0.35970;
const A5: f64 = 1.46810;

/// First-order averaging of φ'' = C1 C_l − C2 φ' by hand (docs/theory.md §2.1): with φ = a cos θ,
/// only φ' and φ²φ' do work over a cycle (⟨sin²θ⟩ = 1/2, ⟨cos²θ sin²θ⟩ = 1/8), so the cycle
/// is where (C1 a2 − C2) + C1 a4 a²/4 = 0; the in-phase parts of φ³ (3/4) and φφ'² (1/4)
/// give ω²(1 + C1 a5 a²/4) = −C1 (a1 + 3 a3 a²/4).
fn averaged_by_hand() -> (f64, f64) {
    let a2 = -4.0 * (C1 * A2 - C2) / (C1 * A4);
    let w2 = -C1 * (A1 + 0.75 * A3 * a2) / (1.0 + C1 * A5 * a2 / 4.0);
    (a2.sqrt(), w2.sqrt())
}

#[test]
fn the_polynomial_fixture_runs_through_predict_and_simulate() {
    let path = fixture("nayfeh1989_delta80_alpha25.toml");
    let p = &run_json(&["predict", path.to_str().unwrap(), "--json"])[0];
    assert_eq!(p["status"], "limit_cycle", "{p}");
    assert_eq!(p["stable"], true, "{p}");
    let (a, w) = averaged_by_hand();
    // The averaging crate's quadrature and root bracketing resolve a cycle to ~1e-12 rad (its
    // tests hold 1e-9 against closed forms); 1e-6 relative leaves room for that and nothing
    // else: a wrong coefficient or time scaling moves these by percent.
    assert!((num(p, "amplitude_rad") / a - 1.0).abs() < 1e-6, "{p} against {a}");
    assert!((num(p, "omega_rad_s") / w - 1.0).abs() < 1e-6, "{p} against {w}");
    let s = &run_json(&["simulate", path.to_str().unwrap(), "--json"])[0];
    assert_eq!(s["status"], "limit_cycle", "{s}");
    assert!(num(s, "period_s").is_finite(), "{s}");
    // The text output says that time is the model's own.
    let out = run(&["predict", path.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&out.stdout).contains("model's own unit"));
}

/// t = T τ: the amplitude does not depend on the time unit, the frequency scales as 1/T. The
/// coefficients are rescaled (one rounding each) and averaged again, so the comparison holds to
/// the averaging's own resolution, as above.
#[test]
fn a_polynomial_time_unit_scales_frequency_and_period() {
    let text = std::fs::read_to_string(fixture("nayfeh1989_delta80_alpha25.toml")).unwrap();
    let t = 0.02;
    let seconds = temp_case(
        "polynomial-seconds",
        &edit(&text, "C2 = 0.001", &format!("C2 = 0.001\ntime_unit_s = {t}")),
    );
    let p = &run_json(&["predict", seconds.to_str().unwrap(), "--json"])[0];
    let (a, w) = averaged_by_hand();
    assert!((num(p, "amplitude_rad") / a - 1.0).abs() < 1e-6, "{p}");
    assert!((num(p, "omega_rad_s") * t / w - 1.0).abs() < 1e-6, "{p}");
}

#[test]
fn a_decaying_motion_has_no_period() {
    let decaying = temp_case("decaying-period", &edit(CONTRACT_CASE, "Cl_p0 = 0.05", "Cl_p0 = -0.05"));
    let v = &run_json(&["simulate", decaying.to_str().unwrap(), "--json"])[0];
    assert_eq!(v["status"], "decays", "{v}");
    assert!(v["period_s"].is_null(), "{v}");
}

/// A sweep without a single cycle: the A(α) and P(α) frames say why they are empty, the
/// no-cycle rows keep the evaluated derivatives, and the reason names the failing ones.
#[test]
fn a_sweep_without_cycles_explains_itself() {
    let case = temp_case("no-cycles", &edit(CONTRACT_CASE, "Cl_p0 = 0.05", "Cl_p0 = -0.05"));
    let dir = std::env::temp_dir().join(format!("wingrock-no-cycles-{}", std::process::id()));
    let out = run(&["sweep", case.to_str().unwrap(), "--out", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for plot in ["amplitude.svg", "period.svg"] {
        let svg = std::fs::read_to_string(dir.join(plot)).unwrap();
        assert!(svg.contains("no stable limit cycle at any swept alpha"), "{plot}");
    }
    let mut csv = csv::Reader::from_path(dir.join("results.csv")).unwrap();
    let header = csv.headers().unwrap().clone();
    let row = csv.records().next().unwrap().unwrap();
    let col = |name: &str| &row[header.iter().position(|h| h == name).unwrap()];
    assert_eq!(col("status"), "no_limit_cycle");
    // R3 on constant derivatives returns them to round-off (docs/theory.md §3): the three-point
    // limits of an exactly linear-in-rate model, a few ulps of 0.05.
    let cl_p0: f64 = col("Cl_p0").parse().unwrap();
    assert!((cl_p0 + 0.05).abs() < 1e-12, "{cl_p0}");
    assert!(col("Cl_beta").parse::<f64>().is_ok() && col("beta_ave_deg").parse::<f64>().is_ok());
    let v = run_json(&["sweep", case.to_str().unwrap(), "--json"]);
    let reason = v[0]["reason"].as_str().unwrap();
    assert!(
        reason.contains("Cl_p0 = -0.05000") && reason.contains("outer iteration 1"),
        "{reason}"
    );
    assert_eq!(v[0]["derivatives"]["converged"], false, "{}", v[0]);
}

/// A stable branch of one point is a marker, not an invisible line: α = 18° is below the
/// table's onset (20°, no cycle) and 30° has one.
#[test]
fn a_one_point_branch_is_drawn() {
    let case = temp_case(
        "one-point",
        &edit(
            TABLE_SWEEP,
            "alpha_deg = { from = 15.0, to = 40.0, step = 1.0 }",
            "alpha_deg = [18.0, 30.0]",
        ),
    );
    let dir = std::env::temp_dir().join(format!("wingrock-one-point-{}", std::process::id()));
    let out = run(&["sweep", case.to_str().unwrap(), "--out", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let svg = std::fs::read_to_string(dir.join("amplitude.svg")).unwrap();
    assert!(svg.contains("<circle"), "the lone point is a marker");
    assert!(!svg.contains("no stable limit cycle"), "the frame is not empty");
}

/// Rows of the per-α table fit an 80-column terminal; the long reasons follow it, numbered.
#[test]
fn sweep_tables_fit_a_terminal() {
    let case = temp_case("narrow", &edit(CONTRACT_CASE, "Cl_p0 = 0.05", "Cl_p0 = -0.05"));
    let out = run(&["sweep", case.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    let table: Vec<&str> = text.lines().skip(1).take_while(|l| !l.starts_with('[')).collect();
    assert!(table.len() >= 3, "{text}");
    for line in &table {
        assert!(line.chars().count() <= 80, "{line}");
    }
    assert!(text.contains("[1] "), "{text}");
    // a one-series summary is one line per quantity, not a table row with the names
    // (the notes after it are free text, like the numbered notes)
    let summary: Vec<&str> = text
        .lines()
        .skip_while(|l| *l != "summary")
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .collect();
    assert!(summary.len() >= 6, "{text}");
    for line in summary {
        assert!(line.chars().count() <= 80, "{line}");
    }
}

/// One schema for every command: a section a command cannot use is named on stderr and the run
/// goes on; a case of the wrong kind says which command reads it.
#[test]
fn every_command_names_what_it_does_not_use() {
    let with_sweep = temp_case(
        "predict-with-sweep",
        &format!("{CONTRACT_CASE}\n[sweep]\nspeeds = [40.0, 50.0]\n"),
    );
    let out = run(&["predict", with_sweep.to_str().unwrap()]);
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("note: [sweep] is not used by `wingrock predict`"), "{err}");
    let planform = fixture("delta80_sweep.toml");
    let out = run(&["predict", planform.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("[derivatives]") && err.contains("wingrock sweep"),
        "{err}"
    );
    let polynomial = fixture("nayfeh1989_delta80_alpha25.toml");
    let out = run(&["sweep", polynomial.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("[polynomial]") && err.contains("wingrock predict"),
        "{err}"
    );
}
