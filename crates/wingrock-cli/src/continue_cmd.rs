//! `wingrock continue`: the bifurcation diagram of a derivative-set case in one parameter
//! (wingrock-continuation), as a table, JSON, CSV and an SVG.
//!
//! The case is read through [`load`], the one place that knows which case reader is used, so
//! that the glue can be re-pointed at another case crate by changing that function only.

use crate::plots::{Chart, Curve, Stroke, chart};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;
use wingrock_case::{PredictCase, num};
use wingrock_continuation::{
    BranchEnd, BranchStart, CaseFamily, ContinuationError, ContinuationOptions, CycleStart, Diagram, Family,
    FirstOrderBranch, FirstOrderCycle, FirstOrderMethod, LiteratureCoefficient, LiteraturePolynomialFamily,
    ModelAlphaFamily, Parameter, ParameterRange, SpecialKind, TabulatedAlphaFamily, diagram, diagram_piecewise,
};
use wingrock_dynamics::{Case, Kinematics};
use wingrock_solver::{Dof, Method, Outcome, PredictOptions, predict, predict_roll};

/// What the continuation needs from a case file.
struct LoadedCase {
    name: String,
    case: Case,
    dof: Dof,
    method: Method,
    kinematics: Kinematics,
    /// More than one α in the file: the first is the base case.
    alphas: usize,
    /// A `[derivatives]` table against α (rad) and its range: the case is continued in α with
    /// the derivatives interpolated at each α.
    table: Option<(wingrock_aero::DerivativeTable, (f64, f64))>,
}

/// Read the case through the CLI's case reader (the one call to re-point).
fn load(path: &Path) -> Result<LoadedCase, String> {
    // a table against α is a sweep case (the derivative-set reader refuses its
    // `derivatives.alpha_deg`): read it as one and take its α family
    let text = crate::case::read_case_text(path)?;
    if let Err(wingrock_case::CaseError::NotUsedHere { key, .. }) = PredictCase::parse(&text, "continue", "continue")
        && key == "derivatives.alpha_deg"
    {
        let sc = wingrock_case::SweepCase::parse(&text, "continue").map_err(|e| format!("{}: {e}", path.display()))?;
        let src = sc.table_family().map_err(|e| format!("{}: {e}", path.display()))?;
        return Ok(LoadedCase {
            name: sc.name.clone(),
            case: src.case,
            dof: src.dof,
            method: src.method,
            kinematics: src.kinematics,
            alphas: sc.alphas_deg.len(),
            table: Some((src.table, src.alpha_range)),
        });
    }
    let cf = crate::case::load_file(path, |t, n| PredictCase::parse(t, n, "continue"), |c| &c.notes)?;
    let alpha_deg = *cf
        .alphas_deg
        .first()
        .ok_or_else(|| format!("{}: flight.alpha_deg is empty", path.display()))?;
    let case = cf.case_at(alpha_deg).map_err(|e| e.to_string())?;
    Ok(LoadedCase {
        name: cf.name.clone(),
        case,
        dof: cf.model.dof,
        method: cf.model.method,
        kinematics: cf.model.kinematics,
        alphas: cf.alphas_deg.len(),
        table: None,
    })
}

/// The `--parameter` value: `alpha_deg` (degrees at this edge) or a library parameter key.
fn parse_parameter(name: &str) -> Result<(Parameter, bool), String> {
    match name {
        "alpha_deg" => Ok((Parameter::Alpha, true)),
        "alpha" => Err("invalid --parameter alpha: expected alpha_deg (degrees)".into()),
        other => Parameter::from_key(other).map(|p| (p, false)).map_err(|e| {
            format!(
                "invalid --parameter {other}: {}",
                e.to_string().replace("alpha,", "alpha_deg,")
            )
        }),
    }
}

/// The default range (docs/continuation.md): α from 1° to 60°; a positive quantity (V, ρ, m,
/// I_xx, I_zz) from a quarter to four times its value; any other from λ0 − 2w to λ0 + 2w with
/// w = |λ0|, or 0.1 when λ0 = 0.
fn default_range(p: Parameter, value: f64) -> (f64, f64) {
    match p {
        Parameter::Alpha => (1f64.to_radians(), 60f64.to_radians()),
        Parameter::Speed | Parameter::Density | Parameter::Mass | Parameter::Ixx | Parameter::Izz => {
            (0.25 * value, 4.0 * value)
        }
        _ => {
            let w = if value == 0.0 { 0.1 } else { value.abs() };
            (value - 2.0 * w, value + 2.0 * w)
        }
    }
}

#[derive(Serialize)]
struct PointRecord {
    parameter: f64,
    amplitude_deg: f64,
    period_s: f64,
    stable: bool,
}

#[derive(Serialize)]
struct BranchRecord {
    start: &'static str,
    points: Vec<PointRecord>,
    end: &'static str,
    end_detail: String,
}

#[derive(Serialize)]
struct SpecialRecord {
    kind: &'static str,
    parameter: f64,
    amplitude_deg: f64,
}

#[derive(Serialize)]
struct FirstOrderRecord {
    method: &'static str,
    points: Vec<PointRecord>,
}

#[derive(Serialize)]
struct DiagramRecord {
    case: String,
    parameter_name: String,
    branches: Vec<BranchRecord>,
    special_points: Vec<SpecialRecord>,
    first_order: Vec<FirstOrderRecord>,
    failed_starts: Vec<String>,
}

fn end_code(e: &BranchEnd) -> &'static str {
    match e {
        BranchEnd::AmplitudeOverLimit { .. } => "amplitude_over_pi_over_2",
        BranchEnd::PeriodBlowUp { .. } => "period_blow_up",
        BranchEnd::NoConvergence { .. } => "no_convergence",
        BranchEnd::ParameterBound { .. } => "parameter_bound",
        BranchEnd::ReturnedToTrim { .. } => "returned_to_trim",
        BranchEnd::MaxPoints { .. } => "max_points",
    }
}

struct Units {
    name: String,
    deg: bool,
}

impl Units {
    fn out(&self, x: f64) -> f64 {
        if self.deg { x.to_degrees() } else { x }
    }
}

fn end_detail(e: &BranchEnd, u: &Units) -> String {
    let n = &u.name;
    match e {
        BranchEnd::AmplitudeOverLimit { parameter, amplitude } => format!(
            "amplitude {} deg over 90 deg at {n} = {}",
            num(amplitude.to_degrees()),
            num(u.out(*parameter))
        ),
        BranchEnd::PeriodBlowUp { parameter, period } => {
            format!("period {} s blew up at {n} = {}", num(*period), num(u.out(*parameter)))
        }
        BranchEnd::NoConvergence { parameter, detail } => {
            format!("no convergence after {n} = {}: {detail}", num(u.out(*parameter)))
        }
        BranchEnd::ParameterBound { parameter } => format!("reached {n} = {}", num(u.out(*parameter))),
        BranchEnd::ReturnedToTrim { parameter } => {
            format!("returned to the trim (Hopf) at {n} = {}", num(u.out(*parameter)))
        }
        BranchEnd::MaxPoints { points } => format!("{points} points"),
    }
}

fn record(d: &Diagram, name: &str, u: &Units) -> DiagramRecord {
    let branches = d
        .branches
        .iter()
        .map(|b| BranchRecord {
            start: match b.start {
                BranchStart::Hopf => "hopf",
                BranchStart::CycleForward => "cycle_forward",
                BranchStart::CycleBackward => "cycle_backward",
            },
            points: b
                .points
                .iter()
                .map(|p| PointRecord {
                    parameter: u.out(p.parameter),
                    amplitude_deg: p.amplitude.to_degrees(),
                    period_s: p.period,
                    stable: p.stable,
                })
                .collect(),
            end: end_code(&b.end),
            end_detail: end_detail(&b.end, u),
        })
        .collect();
    let special_points = d
        .special_points
        .iter()
        .map(|s| SpecialRecord {
            kind: match s.kind {
                SpecialKind::Hopf => "hopf",
                SpecialKind::Fold => "fold",
                SpecialKind::PeriodDoubling => "period_doubling",
                SpecialKind::Torus => "torus",
            },
            parameter: u.out(s.parameter),
            amplitude_deg: s.amplitude.to_degrees(),
        })
        .collect();
    let first_order = d
        .first_order
        .iter()
        .map(|f| FirstOrderRecord {
            method: method_name(f.method),
            points: f
                .points
                .iter()
                .map(|c| PointRecord {
                    parameter: u.out(c.parameter),
                    amplitude_deg: c.amplitude.to_degrees(),
                    period_s: c.period,
                    stable: c.stable,
                })
                .collect(),
        })
        .collect();
    DiagramRecord {
        case: name.to_string(),
        parameter_name: u.name.clone(),
        branches,
        special_points,
        first_order,
        failed_starts: d.failed_starts.clone(),
    }
}

fn method_name(m: FirstOrderMethod) -> &'static str {
    match m {
        FirstOrderMethod::Averaging => "first_order_averaging",
        FirstOrderMethod::Paper => "paper_eqs_19_22",
        FirstOrderMethod::HarmonicBalance => "hb1",
        FirstOrderMethod::OuterIteration => "outer_iteration",
    }
}

fn csv_text(d: &Diagram, u: &Units) -> Result<String, String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let header = [
        "branch",
        "start",
        u.name.as_str(),
        "amplitude_deg",
        "amplitude_peak_deg",
        "period_s",
        "stable",
        "max_abs_multiplier",
        "multipliers",
    ];
    w.write_record(header).map_err(|e| e.to_string())?;
    for (i, b) in d.branches.iter().enumerate() {
        for p in &b.points {
            let max = p.multipliers.iter().map(|m| m.0.hypot(m.1)).fold(0.0, f64::max);
            let mus: Vec<String> = p
                .multipliers
                .iter()
                .map(|m| {
                    if m.1 == 0.0 {
                        num(m.0)
                    } else {
                        format!("{}{:+}i", num(m.0), m.1)
                    }
                })
                .collect();
            w.write_record([
                i.to_string(),
                format!("{:?}", b.start),
                num(u.out(p.parameter)),
                num(p.amplitude.to_degrees()),
                num(p.amplitude_peak.to_degrees()),
                num(p.period),
                p.stable.to_string(),
                num(max),
                mus.join(" "),
            ])
            .map_err(|e| e.to_string())?;
        }
    }
    let bytes = w.into_inner().map_err(|e| e.to_string())?;
    String::from_utf8(bytes).map_err(|e| e.to_string())
}

fn svg(d: &Diagram, u: &Units, case_name: &str) -> Result<String, String> {
    let mut curves = Vec::new();
    for (i, b) in d.branches.iter().enumerate() {
        // Split each branch where the stability changes, overlapping by one point so the line
        // is continuous; solid where stable, dashed where unstable.
        let mut seg: Vec<(f64, f64)> = Vec::new();
        let mut stable = b.points.first().is_some_and(|p| p.stable);
        let mut labelled = [false, false];
        let mut flush = |seg: &mut Vec<(f64, f64)>, stable: bool, curves: &mut Vec<Curve>| {
            if seg.len() > 1 {
                let k = usize::from(!stable);
                let label = if labelled[k] || i > 0 {
                    String::new()
                } else {
                    labelled[k] = true;
                    if stable {
                        "exact cycle, stable"
                    } else {
                        "exact cycle, unstable"
                    }
                    .to_string()
                };
                let stroke = if stable { Stroke::Solid } else { Stroke::Dashed };
                curves.push(Curve::new(label, seg.clone(), stroke, 0));
            }
            seg.clear();
        };
        for p in &b.points {
            let xy = (u.out(p.parameter), p.amplitude.to_degrees());
            if p.stable != stable {
                seg.push(xy);
                flush(&mut seg, stable, &mut curves);
                stable = p.stable;
            }
            seg.push(xy);
        }
        flush(&mut seg, stable, &mut curves);
    }
    for (k, f) in d.first_order.iter().enumerate() {
        let label = match f.method {
            FirstOrderMethod::Averaging => "first-order averaging (Eq. 9)",
            FirstOrderMethod::Paper => "paper Eqs. 19-22",
            FirstOrderMethod::HarmonicBalance => "HB1",
            FirstOrderMethod::OuterIteration => "paper's outer iteration",
        };
        let pts: Vec<(f64, f64)> = f
            .points
            .iter()
            .map(|c| (u.out(c.parameter), c.amplitude.to_degrees()))
            .collect();
        // Small markers would need a new stroke kind; a thin dashed trace of sorted roots is
        // misleading across several roots, so the roots are drawn as filled markers.
        curves.push(Curve::new(label, pts, Stroke::Filled, 3 + k));
    }
    for (kind, label, color) in [
        (SpecialKind::Hopf, "Hopf", 1),
        (SpecialKind::Fold, "fold", 2),
        (SpecialKind::PeriodDoubling, "period doubling", 5),
        (SpecialKind::Torus, "torus", 6),
    ] {
        let pts: Vec<(f64, f64)> = d
            .special_points
            .iter()
            .filter(|s| s.kind == kind)
            .map(|s| (u.out(s.parameter), s.amplitude.to_degrees()))
            .collect();
        if !pts.is_empty() {
            curves.push(Curve::new(label, pts, Stroke::Filled, color));
        }
    }
    let x_label = if u.deg {
        "angle of attack alpha, deg".to_string()
    } else {
        format!("{} (case units)", u.name)
    };
    chart(
        &Chart {
            title: "Roll amplitude against the parameter (solid stable, dashed unstable)",
            x_label: &x_label,
            y_label: "first-harmonic roll amplitude A, deg",
            y_zero: true,
            x_zero: false,
            subtitle: case_name,
            headroom: 0.25,
            empty_note: "no limit cycle found along the range",
        },
        &curves,
    )
}

fn table(d: &Diagram, u: &Units, case_name: &str) -> String {
    let mut t = String::new();
    let _ = writeln!(t, "{case_name}: continuation in {}", u.name);
    for (i, b) in d.branches.iter().enumerate() {
        let _ = writeln!(
            t,
            "\nbranch {i} ({:?}, {} points): ends: {}",
            b.start,
            b.points.len(),
            end_detail(&b.end, u)
        );
        let _ = writeln!(
            t,
            "{:>14} {:>12} {:>10} {:>9} {:>8}",
            u.name, "A (deg)", "P (s)", "max|mu|", "stable"
        );
        // Every fifth point, and the last: the full branch is in the CSV and the JSON.
        let n = b.points.len();
        for (k, p) in b.points.iter().enumerate() {
            if k % 5 != 0 && k + 1 != n {
                continue;
            }
            let max = p.multipliers.iter().map(|m| m.0.hypot(m.1)).fold(0.0, f64::max);
            let _ = writeln!(
                t,
                "{:>14.6} {:>12.4} {:>10.5} {:>9.5} {:>8}",
                u.out(p.parameter),
                p.amplitude.to_degrees(),
                p.period,
                max,
                if p.stable { "yes" } else { "no" }
            );
        }
    }
    let _ = writeln!(t, "\nspecial points:");
    if d.special_points.is_empty() {
        let _ = writeln!(t, "  none");
    }
    for s in &d.special_points {
        let _ = writeln!(
            t,
            "  {:?} at {} = {}, A = {} deg",
            s.kind,
            u.name,
            num(u.out(s.parameter)),
            num(s.amplitude.to_degrees())
        );
    }
    for f in &d.failed_starts {
        let _ = writeln!(t, "start failed: {f}");
    }
    t
}

/// A continuation start at every cycle a prediction found at the case's own value `base`.
fn cycle_starts<E>(prediction: Result<wingrock_solver::Prediction, E>, base: f64) -> Vec<CycleStart> {
    match prediction.map(|p| p.outcome) {
        Ok(Outcome::LimitCycles(cs)) => cs
            .iter()
            .map(|c| CycleStart {
                parameter: base,
                amplitude_guess: c.amplitude,
            })
            .collect(),
        _ => Vec::new(),
    }
}

/// Run `wingrock continue`.
pub fn continue_cmd(
    path: &Path,
    parameter: &str,
    from: Option<f64>,
    to: Option<f64>,
    out: Option<&Path>,
    json: bool,
) -> Result<String, String> {
    let text = crate::case::read_case_text(path)?;
    if let Ok(wingrock_case::RollCase::Polynomial(_)) = wingrock_case::RollCase::parse(&text, "continue", "continue") {
        return continue_polynomial(path, parameter, from, to, out, json);
    }
    // a case with an [unsteady] table is the unsteady lattice's, even when it also reads as a
    // planform sweep
    let unsteady_case = wingrock_case::CaseDocument::parse(&text).is_ok_and(|d| d.sections().contains(&"[unsteady]"));
    if !unsteady_case
        && let Ok(sc) = wingrock_case::SweepCase::parse(&text, "continue")
        && sc.aero == wingrock_case::AeroKind::Geometry
    {
        return continue_geometry(path, &sc, parameter, from, to, out, json);
    }
    if unsteady_case || matches!(wingrock_case::UnsteadySweep::detect(&text), Ok(Some(_))) {
        return Err(format!(
            "{}: an unsteady-lattice case continues through its identified derivatives: `wingrock identify {} --out DIR` writes DIR/identified.toml, a table against alpha that `wingrock continue` takes",
            path.display(),
            path.display()
        ));
    }
    let lc = load(path)?;
    let (p, deg) = parse_parameter(parameter)?;
    let units = Units {
        name: parameter.to_string(),
        deg,
    };
    // (a table case's angles only place its base case: the family is the table's α)
    if lc.alphas > 1 && lc.table.is_none() {
        eprintln!(
            "note: {} lists {} angles of attack; the first is the base case",
            path.display(),
            lc.alphas
        );
    }
    let base = p.get(&lc.case);
    let (mut dlo, mut dhi) = default_range(p, base);
    let to_internal = |x: f64| if deg { x.to_radians() } else { x };
    if let Some((_, (tlo, thi))) = &lc.table {
        if p != Parameter::Alpha {
            return Err(format!(
                "{}: invalid --parameter {parameter}: expected alpha_deg for a [derivatives] table against alpha (its derivatives are functions of alpha; a derivative set continues in any parameter)",
                path.display()
            ));
        }
        // the table's range bounds the default, and a bound outside it is an error: the
        // continuation never extrapolates the table
        (dlo, dhi) = (dlo.max(*tlo), dhi.min(*thi));
        for (flag, v) in [("--from", from), ("--to", to)] {
            if let Some(v) = v.map(to_internal)
                && !(*tlo - 1e-12..=*thi + 1e-12).contains(&v)
            {
                return Err(format!(
                    "invalid {flag} = {}: expected an angle within the derivative table, {} to {} deg",
                    num(v.to_degrees()),
                    num(tlo.to_degrees()),
                    num(thi.to_degrees())
                ));
            }
        }
    }
    let lo = from.map_or(dlo, to_internal);
    let hi = to.map_or(dhi, to_internal);
    let range = ParameterRange::new(lo, hi).map_err(|e| format!("--from/--to: {e}"))?;
    // Start cycles: every first-order cycle of the case at its own parameter value.
    let mut starts = Vec::new();
    if range.lo <= base && base <= range.hi {
        let opts = PredictOptions {
            dof: lc.dof,
            method: lc.method,
            kinematics: lc.kinematics,
        };
        starts = cycle_starts(predict(&lc.case, &opts), base);
    }
    let opts = ContinuationOptions::default();
    let d = match &lc.table {
        None => {
            let family = CaseFamily::new(lc.case, p, lc.dof, lc.kinematics).map_err(|e| e.to_string())?;
            diagram(&family, &range, &starts, &opts)
        }
        Some((table, (tlo, thi))) => {
            // the corrector's finite differences probe ~1e-7 rad past a bound at the table's end:
            // within 1e-5 rad (0.0006 deg) the end row answers, beyond it nothing does
            let at = |alpha: f64| {
                let alpha = if alpha > *thi && alpha - thi <= 1e-5 {
                    *thi
                } else if alpha < *tlo && tlo - alpha <= 1e-5 {
                    *tlo
                } else {
                    alpha
                };
                wingrock_case::derivatives_at(table, alpha).ok_or(ContinuationError::InvalidInput {
                    field: "alpha",
                    value: alpha,
                    expected: "an angle within the derivative table",
                })
            };
            let family = TabulatedAlphaFamily::new(lc.case, lc.dof, lc.kinematics, at).map_err(|e| e.to_string())?;
            // the linear interpolation kinks the branch at each tabulated angle
            diagram_piecewise(&family, &range, &starts, &opts, &table.alpha)
        }
    }
    .map_err(|e| e.to_string())?;
    report(path, &d, &units, &range, &lc.name, out, json)
}

/// The diagram as the command's output: the table or JSON, and with `out` the CSV, JSON and SVG
/// files; no branch at all is an error.
fn report(
    path: &Path,
    d: &Diagram,
    units: &Units,
    range: &ParameterRange,
    name: &str,
    out: Option<&Path>,
    json: bool,
) -> Result<String, String> {
    if d.branches.is_empty() {
        let why = d.failed_starts.first().map_or(String::new(), |f| format!(" ({f})"));
        return Err(format!(
            "{}: no branch in {} from {} to {}: no Hopf point in the range and no cycle at the case's value{why}",
            path.display(),
            units.name,
            num(units.out(range.lo)),
            num(units.out(range.hi)),
        ));
    }
    let rec = record(d, name, units);
    let json_text = serde_json::to_string_pretty(&rec).map_err(|e| e.to_string())? + "\n";
    if let Some(dir) = out {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create output directory {}: {e}", dir.display()))?;
        let write = |name: &str, text: &str| {
            let f = dir.join(name);
            std::fs::write(&f, text).map_err(|e| format!("cannot write {}: {e}", f.display()))
        };
        write("branches.csv", &csv_text(d, units)?)?;
        write("branches.json", &json_text)?;
        write("bifurcation.svg", &svg(d, units, name)?)?;
    }
    Ok(if json { json_text } else { table(d, units, name) })
}

/// `wingrock continue` of a `[geometry]` sweep case in α ([`ModelAlphaFamily`]): the planform's
/// vortex-lattice model (as the sweep builds it, for its first configuration and flight) in its
/// own quasi-steady equations of motion (1-DOF roll, or the 3-DOF Eqs. 12–14 with the model's
/// coefficients), no derivative set in between. Default range: the case's
/// α list. Starts: the Hopf points, and every cycle the sweep's outer iteration converges to
/// in the range (the paper's theory, docs/theory.md §3), shot on the exact equation.
fn continue_geometry(
    path: &Path,
    sc: &wingrock_case::SweepCase,
    parameter: &str,
    from: Option<f64>,
    to: Option<f64>,
    out: Option<&Path>,
    json: bool,
) -> Result<String, String> {
    let at = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let (p, deg) = parse_parameter(parameter)?;
    if p != Parameter::Alpha {
        return Err(format!(
            "{}: invalid --parameter {parameter}: expected alpha_deg for a [geometry] case (its derivatives come from the lattice at each alpha)",
            path.display()
        ));
    }
    let spec = &sc.spec;
    let (Some(conf), Some(fl)) = (spec.configurations.first(), spec.flights.first()) else {
        return Err(format!("{}: no configuration or flight to continue", path.display()));
    };
    if spec.configurations.len() > 1 || spec.flights.len() > 1 {
        eprintln!(
            "note: {} has {} configurations and {} flights; the first of each is continued",
            path.display(),
            spec.configurations.len(),
            spec.flights.len()
        );
    }
    let (lo_deg, hi_deg) = sc
        .alphas_deg
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    // one angle in the file: the α default of every case (1° to 60°)
    let (dlo, dhi) = if hi_deg > lo_deg { (lo_deg, hi_deg) } else { (1.0, 60.0) };
    let lo = from.unwrap_or(dlo).to_radians();
    let hi = to.unwrap_or(dhi).to_radians();
    let range = ParameterRange::new(lo, hi).map_err(|e| format!("--from/--to: {e}"))?;
    let model = conf.aero.build().map_err(|e| at(&e))?;
    let base_alpha = sc.alphas_deg.first().copied().unwrap_or(lo_deg).to_radians();
    let family = ModelAlphaFamily::new(
        &*model,
        fl.at(base_alpha),
        conf.mass,
        spec.options.outer.dof,
        spec.options.outer.kinematics,
    )
    .map_err(|e| at(&e))?;
    // the theory's own sweep: cheap (a planform's takes well under a second)
    let result = wingrock_sweep::run(spec, &wingrock_sweep::Silent).map_err(|e| at(&e))?;
    // the sweep's converged cycles in the range: branch starts, and the theory drawn beside
    let cycles: Vec<(f64, &wingrock_solver::LimitCycle)> = result
        .points
        .iter()
        .filter(|q| q.configuration == 0 && q.flight == 0 && range.lo <= q.alpha && q.alpha <= range.hi)
        .filter_map(|q| q.cycle().map(|c| (q.alpha, c)))
        .collect();
    let starts: Vec<CycleStart> = cycles
        .iter()
        .map(|&(alpha, c)| CycleStart {
            parameter: alpha,
            amplitude_guess: c.amplitude,
        })
        .collect();
    let mut d = diagram(&family, &range, &starts, &ContinuationOptions::default()).map_err(|e| at(&e))?;
    let theory: Vec<FirstOrderCycle> = cycles
        .iter()
        .map(|&(alpha, c)| FirstOrderCycle {
            parameter: alpha,
            amplitude: c.amplitude,
            period: c.period,
            stable: c.stable,
        })
        .collect();
    if !theory.is_empty() {
        d.first_order.push(FirstOrderBranch {
            method: FirstOrderMethod::OuterIteration,
            points: theory,
        });
    }
    let units = Units {
        name: parameter.to_string(),
        deg,
    };
    if d.branches.is_empty() {
        // say what the lattice gives instead: the trim's growth rate over the Hopf search's
        // samples (docs/continuation.md), and where it has no oscillatory pair at all
        let n = 121;
        let growth: Vec<(f64, Option<f64>)> = (0..n)
            .map(|i| range.lo + (range.hi - range.lo) * i as f64 / (n - 1) as f64)
            .map(|a| (a, family.linear_growth(a).ok().flatten()))
            .collect();
        let worst = growth
            .iter()
            .filter_map(|&(a, g)| g.map(|g| (a, g)))
            .max_by(|x, y| x.1.total_cmp(&y.1));
        let divergent = growth.iter().filter(|x| x.1.is_none()).count();
        let least = worst.map_or(String::new(), |(a, g)| {
            format!(
                "; the trim's largest oscillatory growth rate is {} 1/s (negative: damped), at alpha = {} deg",
                num(g),
                num((a.to_degrees() * 1e9).round() / 1e9)
            )
        });
        let split = if divergent > 0 {
            format!("; at {divergent} of {n} sampled angles the trim has no oscillatory pair (no restoring C_l_beta)")
        } else {
            String::new()
        };
        let failed = match d.failed_starts.first() {
            Some(f) => format!("; {} branch start(s) failed, the first: {f}", d.failed_starts.len()),
            None => String::new(),
        };
        let hopf: Vec<String> = d
            .special_points
            .iter()
            .filter(|p| p.kind == SpecialKind::Hopf)
            .map(|p| num((p.parameter.to_degrees() * 1e6).round() / 1e6))
            .collect();
        if !hopf.is_empty() {
            return Err(format!(
                "{}: no branch in alpha_deg from {} to {}: Hopf point(s) of the lattice's quasi-steady motion at alpha = {} deg, but no branch started{failed}",
                path.display(),
                num(from.unwrap_or(dlo)),
                num(to.unwrap_or(dhi)),
                hopf.join(", ")
            ));
        }
        return Err(format!(
            "{}: no branch in alpha_deg from {} to {}: no Hopf crossing of the lattice's quasi-steady motion and no branch from the sweep's cycles{least}{split}{failed}",
            path.display(),
            num(from.unwrap_or(dlo)),
            num(to.unwrap_or(dhi)),
        ));
    }
    report(path, &d, &units, &range, &sc.name, out, json)
}

/// `wingrock continue` of a `[polynomial]` case (the literature's
/// $\varphi'' = C_1 C_l - C_2\varphi'$ form) in one of its own coefficients, `a1`..`a5`, `C1`
/// or `C2` ([`LiteraturePolynomialFamily`]). Default range $\lambda_0 \pm 2|\lambda_0|$
/// ($\pm 0.1$ at 0); the starts are the Hopf points and every cycle `predict` finds at the
/// case's value.
fn continue_polynomial(
    path: &Path,
    parameter: &str,
    from: Option<f64>,
    to: Option<f64>,
    out: Option<&Path>,
    json: bool,
) -> Result<String, String> {
    let case = match crate::case::load_file(
        path,
        |t, n| wingrock_case::RollCase::parse(t, n, "continue"),
        |c| c.notes(),
    )
    .map_err(|f| f.to_string())?
    {
        wingrock_case::RollCase::Polynomial(c) => c,
        wingrock_case::RollCase::Derivatives(_) => return Err(format!("{}: not a [polynomial] case", path.display())),
    };
    let coefficient = LiteratureCoefficient::from_key(parameter).ok_or_else(|| {
        format!(
            "invalid --parameter {parameter}: expected one of the [polynomial] coefficients {}",
            LiteratureCoefficient::KEYS.join(", ")
        )
    })?;
    if case.time_unit_s.is_none() {
        eprintln!(
            "note: {} gives no polynomial.time_unit_s: periods are in the model's time unit, not seconds",
            path.display()
        );
    }
    let family = LiteraturePolynomialFamily {
        a: case.a,
        c1: case.c1_c2.0,
        c2: case.c1_c2.1,
        time_unit: case.time_unit_s.unwrap_or(1.0),
        coefficient,
    };
    let base = family.base_value();
    let w = if base == 0.0 { 0.05 } else { base.abs() };
    let range = ParameterRange::new(from.unwrap_or(base - 2.0 * w), to.unwrap_or(base + 2.0 * w))
        .map_err(|e| format!("--from/--to: {e}"))?;
    let starts = if range.lo <= base && base <= range.hi {
        cycle_starts(predict_roll(&case.model), base)
    } else {
        Vec::new()
    };
    let d = diagram(&family, &range, &starts, &ContinuationOptions::default()).map_err(|e| e.to_string())?;
    let units = Units {
        name: parameter.to_string(),
        deg: false,
    };
    report(path, &d, &units, &range, &case.name, out, json)
}
