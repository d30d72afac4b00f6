//! The fixture comparisons of `wingrock validate` (the first section of docs/validation.md), as
//! data.
//!
//! Every row is computed from a file in `fixtures/` (compiled in): the closed forms, averaging
//! and the harmonic balance against the reference values of docs/theory.md §4 and the time
//! domain; the outer iteration (docs/theory.md §3); a literature polynomial; and the geometry
//! sweeps against the experiments' findings. A row's cells are text because each row carries its
//! own quantity and unit (rad, deg, s, iterations); its tolerance and [`Verdict`] are decided
//! here, so that the CLI only renders and writes them.

use std::f64::consts::PI;
use wingrock_case::{PredictCase, SweepCase};
use wingrock_dynamics::{
    Eq5Roll, Kinematics, SimOptions, ThreeDof, Verdict as SimVerdict, simulate_3dof, simulate_roll,
};
use wingrock_solver::{Outcome, PredictOptions, predict, predict_roll};
use wingrock_sweep::{Silent, run};

/// A comparison that could not be computed at all (a fixture that no longer parses, a solver
/// error): the harness, not the model, is broken. The message names the fixture.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct ValidationError(pub String);

impl From<String> for ValidationError {
    fn from(message: String) -> Self {
        Self(message)
    }
}

const DELTA80: &str = include_str!("../../../fixtures/delta80_derivatives.toml");
const DELTA80_SI: &str = include_str!("../../../fixtures/delta80_derivatives_si.toml");
const THRESHOLD: &str = include_str!("../../../fixtures/delta80_threshold_cycle.toml");
const OFFSET: &str = include_str!("../../../fixtures/delta80_offset.toml");
const FLYING_WING: &str = include_str!("../../../fixtures/flying_wing_3dof.toml");
const FLYING_WING_PAPER: &str = include_str!("../../../fixtures/flying_wing_3dof_paper.toml");
const TABLE_SWEEP: &str = include_str!("../../../fixtures/delta80_table_sweep.toml");
const DELTA80_SWEEP: &str = include_str!("../../../fixtures/delta80_sweep.toml");
const DELTA76_SWEEP: &str = include_str!("../../../fixtures/delta76_sweep.toml");
const DELTA80_UNSTEADY: &str = include_str!("../../../fixtures/delta80_unsteady.toml");
const DELTA76_UNSTEADY: &str = include_str!("../../../fixtures/delta76_unsteady.toml");
const FLYING_WINGS_SWEEP: &str = include_str!("../../../fixtures/flying_wings_3dof_sweep.toml");
const NAYFEH: &str = include_str!("../../../fixtures/nayfeh1989_delta80_alpha25.toml");

/// How a row is judged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Asserted, and within its tolerance.
    Pass,
    /// Asserted, and outside its tolerance.
    Fail,
    /// A known, documented difference (not asserted).
    Differs,
}

/// One comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// What is compared.
    pub check: String,
    /// The fixture file.
    pub fixture: &'static str,
    /// The reference value, with its source.
    pub reference: String,
    /// The computed value.
    pub computed: String,
    /// The error (relative unless a unit says otherwise), or "-".
    pub error: String,
    /// The tolerance, or why none is asserted.
    pub tolerance: String,
    /// The judgement.
    pub verdict: Verdict,
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

fn judged(
    check: &str,
    fixture: &'static str,
    reference: String,
    computed: String,
    error: f64,
    tol: f64,
    unit: &str,
) -> Row {
    Row {
        check: check.to_string(),
        fixture,
        reference,
        computed,
        error: format!("{error:.2e}{unit}"),
        tolerance: format!("{tol:.0e}{unit}"),
        verdict: if error <= tol { Verdict::Pass } else { Verdict::Fail },
    }
}

fn case(text: &str, name: &str) -> Result<PredictCase, String> {
    PredictCase::parse(text, name, "validate").map_err(|e| format!("fixture {name}: {e}"))
}

fn sweep_case(text: &str, name: &str) -> Result<SweepCase, String> {
    SweepCase::parse(text, name).map_err(|e| format!("fixture {name}: {e}"))
}

fn only_cycle(o: &Outcome) -> Result<&wingrock_solver::LimitCycle, String> {
    o.cycles().first().ok_or_else(|| "no limit cycle".to_string())
}

fn opts(cf: &PredictCase) -> PredictOptions {
    cf.predict_options()
}

/// The core: closed forms, averaging and HB1 against the reference values of docs/theory.md §4 and the time domain.
fn core_rows(rows: &mut Vec<Row>) -> Result<(), ValidationError> {
    let sim = SimOptions::default();
    // docs/theory.md §4.1: Ω = 5.8493 rad/s, A = 0.61598 rad, P = 1.0742 s (printed to 5 digits; the
    // fixture's b = 0.35265 ft, S = 0.17633 ft² are the rounded 0.3527, 0.1763 of docs/theory.md §4.1 refined).
    let cf = case(DELTA80, "delta80_derivatives.toml")?;
    let c = cf.case_at(30.0).map_err(|e| e.to_string())?;
    let p = predict(&c, &opts(&cf)).map_err(|e| e.to_string())?;
    let cy = only_cycle(&p.outcome)?;
    rows.push(judged(
        "Eq. 7 frequency Ω, rad/s",
        "delta80_derivatives.toml",
        "5.8493 (docs/theory.md §4.1)".into(),
        format!("{:.5}", cy.omega),
        rel(cy.omega, 5.8493),
        1e-4,
        "",
    ));
    rows.push(judged(
        "Eq. 9 amplitude A, rad",
        "delta80_derivatives.toml",
        "0.61598 (docs/theory.md §4.1)".into(),
        format!("{:.6}", cy.amplitude),
        rel(cy.amplitude, 0.61598),
        1e-4,
        "",
    ));
    rows.push(judged(
        "period P = 2π/Ω, s",
        "delta80_derivatives.toml",
        "1.0742 (docs/theory.md §4.1)".into(),
        format!("{:.5}", cy.period),
        rel(cy.period, 1.0742),
        1e-4,
        "",
    ));
    let m = simulate_roll(&Eq5Roll::from_case(&c, Kinematics::Paper), 5f64.to_radians(), 0.0, &sim)
        .map_err(|e| e.to_string())?;
    // ε = L_p0/Ω ≈ 0.02: first-order theory within 0.05 % (docs/theory.md §4.1 table, ε ≤ 0.1).
    rows.push(judged(
        "Eq. 9 A against the simulated first harmonic",
        "delta80_derivatives.toml",
        format!("{:.6} rad (theory)", cy.amplitude),
        format!("{:.6} rad", m.amplitude_first_harmonic),
        rel(m.amplitude_first_harmonic, cy.amplitude),
        5e-4,
        "",
    ));
    let period = m.period.unwrap_or(f64::INFINITY);
    rows.push(judged(
        "period against the simulation",
        "delta80_derivatives.toml",
        format!("{:.5} s (theory)", cy.period),
        format!("{:.5} s", period),
        rel(period, cy.period),
        5e-4,
        "",
    ));

    let si = case(DELTA80_SI, "delta80_derivatives_si.toml")?;
    let p_si = predict(&si.case_at(30.0).map_err(|e| e.to_string())?, &opts(&si)).map_err(|e| e.to_string())?;
    let a_si = only_cycle(&p_si.outcome)?.amplitude;
    // Exact unit definitions: only rounding of the converted inputs (printed to 8+ digits).
    rows.push(judged(
        "SI fixture gives the US amplitude",
        "delta80_derivatives_si.toml",
        format!("{:.6} rad (US)", cy.amplitude),
        format!("{a_si:.6} rad"),
        rel(a_si, cy.amplitude),
        1e-6,
        "",
    ));

    let th = case(THRESHOLD, "delta80_threshold_cycle.toml")?;
    let p_th = predict(&th.case_at(30.0).map_err(|e| e.to_string())?, &opts(&th)).map_err(|e| e.to_string())?;
    let t = only_cycle(&p_th.outcome)?;
    let mut row = judged(
        "unstable threshold cycle A = π/10, rad",
        "delta80_threshold_cycle.toml",
        "0.314159 (docs/theory.md §4.1)".into(),
        format!("{:.6} ({})", t.amplitude, if t.stable { "stable" } else { "unstable" }),
        rel(t.amplitude, PI / 10.0),
        1e-12,
        "",
    );
    if t.stable {
        row.verdict = Verdict::Fail;
    }
    rows.push(row);

    let off = case(OFFSET, "delta80_offset.toml")?;
    let oc = off.case_at(30.0).map_err(|e| e.to_string())?;
    let p_off = predict(&oc, &opts(&off)).map_err(|e| e.to_string())?;
    let o = only_cycle(&p_off.outcome)?;
    let m = simulate_roll(
        &Eq5Roll::from_case(&oc, Kinematics::Paper),
        5f64.to_radians(),
        0.0,
        &sim,
    )
    .map_err(|e| e.to_string())?;
    rows.push(judged(
        "offset cycle (C_l0 ≠ 0): averaging against simulation",
        "delta80_offset.toml",
        format!("{:.6} rad (averaging)", o.amplitude),
        format!("{:.6} rad", m.amplitude_first_harmonic),
        rel(m.amplitude_first_harmonic, o.amplitude),
        5e-4,
        "",
    ));

    let fw = case(FLYING_WING, "flying_wing_3dof.toml")?;
    let fc = fw.case_at(25.0).map_err(|e| e.to_string())?;
    let p_fw = predict(&fc, &opts(&fw)).map_err(|e| e.to_string())?;
    let h = only_cycle(&p_fw.outcome)?;
    let m = simulate_3dof(
        &ThreeDof::from_case(&fc, Kinematics::Paper),
        [0.0, 5f64.to_radians(), 0.0, 0.0, 0.0],
        &sim,
    )
    .map_err(|e| e.to_string())?;
    // docs/theory.md §4.2: HB1 within 1 % in amplitude and 0.1 % in period of the 3-DOF simulation.
    rows.push(judged(
        "3-DOF HB1 amplitude against simulation",
        "flying_wing_3dof.toml",
        format!("{:.3} deg (HB1)", h.amplitude.to_degrees()),
        format!("{:.3} deg", m.amplitude_first_harmonic.to_degrees()),
        rel(m.amplitude_first_harmonic, h.amplitude),
        1e-2,
        "",
    ));
    let period = m.period.unwrap_or(f64::INFINITY);
    rows.push(judged(
        "3-DOF HB1 period against simulation",
        "flying_wing_3dof.toml",
        format!("{:.4} s (HB1)", h.period),
        format!("{period:.4} s"),
        rel(period, h.period),
        1e-3,
        "",
    ));
    let fp = case(FLYING_WING_PAPER, "flying_wing_3dof_paper.toml")?;
    let p_fp = predict(&fp.case_at(25.0).map_err(|e| e.to_string())?, &opts(&fp)).map_err(|e| e.to_string())?;
    let pa = only_cycle(&p_fp.outcome)?;
    rows.push(Row {
        check: "3-DOF paper Eqs. 19-22 against the same simulation".into(),
        fixture: "flying_wing_3dof_paper.toml",
        reference: format!("{:.3} deg (simulation)", m.amplitude_first_harmonic.to_degrees()),
        computed: format!("{:.3} deg", pa.amplitude.to_degrees()),
        error: format!("{:.2e}", rel(pa.amplitude, m.amplitude_first_harmonic)),
        tolerance: "not asserted (docs/theory.md §2.3)".into(),
        verdict: Verdict::Differs,
    });
    Ok(())
}

/// Continuation (docs/continuation.md): the exact branch against Eq. 9, the averaging fold and
/// HB1, each row the worst point of a whole branch.
fn continuation_rows(rows: &mut Vec<Row>) -> Result<(), ValidationError> {
    use wingrock_asymptotic::closed_form;
    use wingrock_continuation::{
        CaseFamily, ContinuationOptions, CycleStart, Parameter, ParameterRange, PolynomialCoefficient,
        PolynomialFamily, SpecialKind, diagram,
    };
    use wingrock_dynamics::PolynomialRoll;
    use wingrock_solver::Dof;
    let err = |e: wingrock_continuation::ContinuationError| ValidationError(e.to_string());
    let defaults = ContinuationOptions::default();

    // 1-DOF in C_lp0 from the Hopf point: ε = L_p0/Ω ≤ 0.05 on the branch, so the first-order
    // tolerance is 0.05 % (docs/theory.md §4.1, ε ≤ 0.1).
    for (text, name, lo, hi) in [
        (DELTA80, "delta80_derivatives.toml", -0.02, 0.12),
        (THRESHOLD, "delta80_threshold_cycle.toml", -0.08, 0.01),
    ] {
        let cf = case(text, name)?;
        let base = cf.case_at(cf.alphas_deg[0]).map_err(|e| e.to_string())?;
        let fam = CaseFamily::new(
            base,
            Parameter::from_key("Cl_p0").map_err(err)?,
            Dof::One,
            Kinematics::Paper,
        )
        .map_err(err)?;
        let range = ParameterRange::new(lo, hi).map_err(err)?;
        let d = diagram(&fam, &range, &[], &defaults).map_err(err)?;
        let (mut worst, mut n, mut eps) = (0.0f64, 0, 0.0f64);
        for p in d.branches.iter().flat_map(|b| &b.points) {
            let m = Eq5Roll::from_case(&fam.case_at(p.parameter).map_err(err)?, Kinematics::Paper);
            let c = closed_form::limit_cycle(&m).map_err(|e| e.to_string())?;
            worst = worst.max(rel(p.amplitude, c.amplitude));
            eps = eps.max(c.epsilon.abs());
            n += 1;
        }
        rows.push(judged(
            &format!(
                "continuation in C_lp0 from the Hopf point: {n} exact cycles against Eq. 9 (eps <= {eps:.3}), worst"
            ),
            name,
            "Eq. 9 at each C_lp0".into(),
            format!("{} branch(es)", d.branches.len()),
            worst,
            5e-4,
            "",
        ));
    }

    // The fold of the subcritical polynomial model of docs/validation/continuation.md against the
    // quadrature averaging's: a_2(a) = -2F(a; a_2 = 0)/a, least at the fold.
    let model = PolynomialRoll {
        phi: -1.0,
        absphi_phidot: 0.05,
        phi2_phidot: -0.1,
        ..Default::default()
    };
    let fam = PolynomialFamily {
        model,
        coefficient: PolynomialCoefficient::PhiDot,
    };
    let d = diagram(&fam, &ParameterRange::new(-0.01, 0.01).map_err(err)?, &[], &defaults).map_err(err)?;
    let fold = d
        .special_points
        .iter()
        .find(|s| s.kind == SpecialKind::Fold)
        .ok_or_else(|| ValidationError("continuation found no fold".into()))?;
    let a2_of = |a: f64| -> Result<f64, ValidationError> {
        let r = wingrock_asymptotic::averaging::averaged_rates(&fam.model_at(0.0), a).map_err(|e| e.to_string())?;
        Ok(-2.0 * r.amplitude_rate / a)
    };
    let (mut lo, mut hi) = (0.05, 1.2);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..100 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if a2_of(x1)? < a2_of(x2)? {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    let a_fold = 0.5 * (lo + hi);
    rows.push(judged(
        "continuation: fold amplitude of a subcritical polynomial model against quadrature averaging",
        "(constructed, docs/validation/continuation.md)",
        format!("{a_fold:.6} rad"),
        format!("{:.6} rad", fold.amplitude),
        rel(fold.amplitude, a_fold),
        5e-4,
        "",
    ));

    // 3-DOF in α through the 25° cycle: HB1 within 1 % of the exact cycle (docs/theory.md §4.2).
    let fw = case(FLYING_WING, "flying_wing_3dof.toml")?;
    let base = fw.case_at(25.0).map_err(|e| e.to_string())?;
    let fam = CaseFamily::new(base, Parameter::Alpha, Dof::Three, Kinematics::Paper).map_err(err)?;
    let range = ParameterRange::new(15f64.to_radians(), 55f64.to_radians()).map_err(err)?;
    let start = CycleStart {
        parameter: 25f64.to_radians(),
        amplitude_guess: 0.75,
    };
    let d = diagram(&fam, &range, &[start], &defaults).map_err(err)?;
    let (mut worst, mut n) = (0.0f64, 0);
    let hb = PredictOptions {
        dof: Dof::Three,
        method: wingrock_solver::Method::HarmonicBalance,
        kinematics: Kinematics::Paper,
    };
    for p in d.branches.iter().flat_map(|b| &b.points) {
        let Ok(pred) = predict(&fam.case_at(p.parameter).map_err(err)?, &hb) else {
            continue;
        };
        if let Some(c) = pred.outcome.cycles().iter().min_by(|x, y| {
            (x.amplitude - p.amplitude)
                .abs()
                .total_cmp(&(y.amplitude - p.amplitude).abs())
        }) {
            worst = worst.max(rel(p.amplitude, c.amplitude));
            n += 1;
        }
    }
    rows.push(judged(
        &format!("continuation in alpha (15-55 deg): {n} exact 3-DOF cycles against HB1, worst"),
        "flying_wing_3dof.toml",
        "HB1 at each alpha".into(),
        format!("{} branch(es)", d.branches.len()),
        worst,
        1e-2,
        "",
    ));
    Ok(())
}

/// Uncertainty (docs/uncertainty.md): the Monte Carlo band against the delta method at small σ.
fn uncertainty_rows(rows: &mut Vec<Row>) -> Result<(), ValidationError> {
    use wingrock_sweep::uncertainty::{DerivativeUncertainty, Distribution, UncertaintySpec, Z95, monte_carlo};
    let cf = case(DELTA80, "delta80_derivatives.toml")?;
    let c = cf.case_at(cf.alphas_deg[0]).map_err(|e| e.to_string())?;
    let one_percent = DerivativeUncertainty {
        sd: 0.01,
        relative: true,
        distribution: Distribution::Normal,
    };
    let spec = UncertaintySpec {
        samples: 20_000,
        seed: 7,
        correlation: Vec::new(),
        derivatives: ["Cl_p0", "Cl_pbeta", "Cl_pp", "Cl_beta"]
            .iter()
            .map(|k| (k.to_string(), one_percent))
            .collect(),
    };
    let band = monte_carlo(&c, &spec, &opts(&cf)).map_err(|e| e.to_string())?;
    let d = band
        .delta
        .ok_or_else(|| ValidationError("no delta-method band for the Eq. 9 case".into()))?;
    let q = band
        .amplitude_quantiles
        .ok_or_else(|| ValidationError("no wing rock in any sample".into()))?;
    let half = Z95 * d.amplitude_sd;
    // The 95 % quantile of 20 000 samples has a standard error of 0.9 % of the half-width; the
    // issue's 5 % (docs/uncertainty.md).
    for (name, h) in [("upper", q[2] - q[1]), ("lower", q[1] - q[0])] {
        rows.push(judged(
            &format!("Monte Carlo {name} amplitude half-width (1 % sd on 4 derivatives, 20000 samples) against the delta method"),
            "delta80_derivatives.toml",
            format!("{:.4} deg (delta method)", half.to_degrees()),
            format!("{:.4} deg", h.to_degrees()),
            rel(h, half),
            5e-2,
            "",
        ));
    }
    Ok(())
}

/// The outer iteration (docs/theory.md §3) and the sweep on user derivatives.
fn iteration_rows(rows: &mut Vec<Row>) -> Result<(), ValidationError> {
    for (reading, reference, label) in [
        ("consistent", 0.615980, "R3 fixed point = Eq. 9, rad"),
        ("paper", 0.604371, "R1 fixed point, rad"),
    ] {
        let text = DELTA80.replace(
            "[model]\ndof = 1",
            &format!("[model]\nreading = \"{reading}\"\ndof = 1"),
        );
        let sc = sweep_case(&text, "delta80")?;
        let r = run(&sc.spec, &Silent).map_err(|e| e.to_string())?;
        let a = r.points[0].cycle().map_or(f64::NAN, |c| c.amplitude);
        // The values of docs/theory.md §4.1 are for b = 2 tan 10°, S = tan 10° exactly; the fixture's 5-digit
        // b and S move the sixth decimal, and the iteration stops within ~5e-6 rad.
        rows.push(judged(
            &format!("outer iteration, {label}"),
            "delta80_derivatives.toml",
            format!("{reference} (docs/theory.md §3)"),
            format!(
                "{a:.6} in {} iterations",
                r.points[0].iteration.as_ref().map_or(0, |i| i.iterations())
            ),
            (a - reference).abs(),
            2e-5,
            " rad",
        ));
    }
    let sc = sweep_case(TABLE_SWEEP, "delta80_table_sweep")?;
    let r = run(&sc.spec, &Silent).map_err(|e| e.to_string())?;
    let s = &r.series[0];
    let onset = s.onset_alpha().map_or(f64::NAN, |o| o.alpha.to_degrees());
    // By construction the tabulated C_lp0 is zero at 20 deg (Brent to 1e-10 rad).
    rows.push(judged(
        "onset α of a table with C_lp0(20°) = 0, deg",
        "delta80_table_sweep.toml",
        "20 (constructed)".into(),
        format!("{onset:.6}"),
        (onset - 20.0).abs(),
        1e-6,
        " deg",
    ));
    let at30 = r
        .points
        .iter()
        .find(|p| (p.alpha.to_degrees() - 30.0).abs() < 1e-9)
        .and_then(|p| p.cycle())
        .map_or(f64::NAN, |c| c.amplitude);
    rows.push(judged(
        "table sweep at 30° = docs/theory.md §4.1 set, rad",
        "delta80_table_sweep.toml",
        "0.61598 (docs/theory.md §4.1)".into(),
        format!("{at30:.6}"),
        rel(at30, 0.61598),
        1e-4,
        "",
    ));
    Ok(())
}

/// The literature's derivative-level case: Nayfeh, Elzebda & Mook's α = 25° rolling-moment
/// polynomial of the 80° delta, averaging against the time domain.
fn literature_rows(rows: &mut Vec<Row>) -> Result<(), ValidationError> {
    let wingrock_case::RollCase::Polynomial(case) = wingrock_case::RollCase::parse(NAYFEH, "nayfeh1989", "validate")
        .map_err(|e| format!("fixture nayfeh1989: {e}"))?
    else {
        return Err(ValidationError(
            "fixture nayfeh1989: expected a [polynomial] case".into(),
        ));
    };
    let model = case.model;
    let p = predict_roll(&model).map_err(|e| e.to_string())?;
    let a = p.outcome.cycles().first().map_or(f64::NAN, |c| c.amplitude);
    let sim = simulate_roll(&model, 0.05, 0.0, &SimOptions::default()).map_err(|e| e.to_string())?;
    let eps = model.phi_dot / (-model.phi).sqrt();
    // Not asserted: the damping is weak (ε = μ1/ω ≈ 0.07, an O(ε²) ≈ 0.5 % effect), but the
    // cubic stiffness is not: at the cycle, (3/4)C1 a3 A² is a third of ω0², and the φφ'² term
    // as large, so the first-order (equivalent-linearisation) frequency, and through it A, errs
    // at first order in that stiffness change: outside the small-nonlinearity premise.
    rows.push(Row {
        check: format!("literature polynomial (α = 25°), averaging against simulation, ε = {eps:.3}"),
        fixture: "nayfeh1989_delta80_alpha25.toml",
        reference: format!("{:.3} deg (simulation)", sim.amplitude_first_harmonic.to_degrees()),
        computed: format!(
            "{:.3} deg (averaging; simulation: {})",
            a.to_degrees(),
            if sim.verdict == SimVerdict::LimitCycle {
                "limit cycle"
            } else {
                "no cycle"
            }
        ),
        error: format!("{:.2e}", rel(a, sim.amplitude_first_harmonic)),
        tolerance: "not asserted (strong cubic stiffness)".into(),
        verdict: if sim.verdict == SimVerdict::LimitCycle && a.is_finite() {
            Verdict::Differs
        } else {
            Verdict::Fail
        },
    });
    Ok(())
}

/// Geometry sweeps against the experiments' findings (reported, not asserted).
fn geometry_rows(rows: &mut Vec<Row>) -> Result<(), ValidationError> {
    for (text, fixture, finding) in [
        (
            DELTA80_SWEEP,
            "delta80_sweep.toml",
            "self-induced wing rock (Levin & Katz 1984; Nguyen, Yip & Chambers 1981)",
        ),
        (
            DELTA76_SWEEP,
            "delta76_sweep.toml",
            "no wing rock in the same free-to-roll tests (Levin & Katz 1984)",
        ),
        (
            FLYING_WINGS_SWEEP,
            "flying_wings_3dof_sweep.toml",
            "76° delta and 76° cropped delta rock over a band of α < 10° wide (paper Figs. 5-6)",
        ),
    ] {
        let sc = sweep_case(text, fixture)?;
        let r = run(&sc.spec, &Silent).map_err(|e| e.to_string())?;
        for s in &r.series {
            let conf = &r.configurations[s.configuration];
            let onset = s.onset_alpha().map(|o| o.alpha.to_degrees());
            let computed = match (onset, s.max_amplitude) {
                (_, Some(m)) => format!(
                    "wing rock from {:.1}°; largest A = {:.1}° at {:.1}°",
                    s.wing_rock_range.map_or(f64::NAN, |r| r.0.to_degrees()),
                    m.amplitude.to_degrees(),
                    m.alpha.to_degrees()
                ),
                (Some(a), None) => format!("onset at {a:.1}° but no converged cycle"),
                (None, None) => format!(
                    "no wing rock at any α ({}: {} of {} points without a cycle)",
                    conf.aero,
                    s.counts.no_limit_cycle + s.counts.not_converged,
                    s.counts.no_limit_cycle + s.counts.not_converged + s.counts.limit_cycle
                ),
            };
            rows.push(Row {
                check: format!("{}: wing rock across α", conf.name),
                fixture,
                reference: finding.to_string(),
                computed,
                error: "-".into(),
                tolerance: "not asserted (aerodynamic model)".into(),
                verdict: Verdict::Differs,
            });
        }
    }
    Ok(())
}

/// The unsteady lattice's roll damping at small amplitude against the free-to-roll outcome of
/// the two deltas (Levin & Katz, J. Aircraft 21(1), 1984: the 80° delta rocks, the 76° does not).
/// Self-induced rocking from rest needs negative damping at small amplitude, $C_{l_p,eq} > 0$ in
/// the paper's sign (docs/theory.md §1). The forced roll is the identification's: α = 25°,
/// A = 5°, k = 0.025, two cycles after a 5 c_r/V hold, first harmonic of the second (periodic
/// after one: docs/unsteady.md). The 80° sign is asserted (the lattice reproduces it); the 76°
/// row is reported until the lattice reproduces that outcome too (docs/validation/unsteady.md).
fn unsteady_rows(rows: &mut Vec<Row>) -> Result<(), ValidationError> {
    for (text, fixture, rocks) in [
        (DELTA80_UNSTEADY, "delta80_unsteady.toml", true),
        (DELTA76_UNSTEADY, "delta76_unsteady.toml", false),
    ] {
        let case = wingrock_case::UnsteadyCase::parse(text, Some("forced-roll"), Some(25.0))
            .map_err(|e| format!("fixture {fixture}: {e}"))?;
        let run = case.build().map_err(|e| format!("fixture {fixture}: {e}"))?;
        let r = run
            .lattice
            .cycle_response(5f64.to_radians(), 0.025, 2)
            .map_err(|e| format!("fixture {fixture}: forced roll: {e}"))?;
        let c = r.cl_p_equivalent;
        let undamped = c > 0.0;
        rows.push(Row {
            check: "unsteady lattice: small-amplitude roll damping at α = 25° (A = 5°, k = 0.025)".into(),
            fixture,
            reference: if rocks {
                "rocks (Levin & Katz 1984): C_lp,eq > 0".into()
            } else {
                "does not rock (Levin & Katz 1984): C_lp,eq < 0".into()
            },
            computed: format!("C_lp,eq = {c:+.4} per unit p̄"),
            error: "-".into(),
            tolerance: if rocks {
                "sign asserted".into()
            } else {
                "not asserted: the lattice does not reproduce it".into()
            },
            verdict: match (rocks, undamped) {
                (true, true) => Verdict::Pass,
                (true, false) => Verdict::Fail,
                (false, _) => Verdict::Differs,
            },
        });
    }
    Ok(())
}

/// Every comparison, in the order of docs/validation.md.
pub fn rows() -> Result<Vec<Row>, ValidationError> {
    let mut rows = Vec::new();
    core_rows(&mut rows)?;
    continuation_rows(&mut rows)?;
    uncertainty_rows(&mut rows)?;
    iteration_rows(&mut rows)?;
    literature_rows(&mut rows)?;
    geometry_rows(&mut rows)?;
    unsteady_rows(&mut rows)?;
    Ok(rows)
}
