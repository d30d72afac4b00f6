//! `wingrock sweep CASE [--out DIR] [--json | --csv]`: wing rock across α (and the `[sweep]`
//! configurations and speeds), with the outer aero–dynamics iteration at every point.
//!
//! stdout: a per-α table and the summary (onset α; the largest amplitude and its α), or with
//! `--json` the per-α objects of `predict` plus `iterations`, `configuration`, `flight` and
//! `derivatives`, or with `--csv` the same rows as CSV. With `--out DIR`: `results.csv`,
//! `results.json` and the SVG plots are written into DIR. A progress bar is drawn on stderr
//! only when stderr is a terminal.

use crate::case::CaseSource;
use crate::failure::Failure;
use crate::output::{PredictRecord, Report, fmt_opt, footnote, footnotes, table};
use crate::plots::{Chart, Curve, Stroke, chart};
use serde::Serialize;
use std::io::IsTerminal;
use std::path::Path;
use wingrock_aero::Reading;
use wingrock_case::{Experiment, SweepCase};
use wingrock_solver::{Criticality, Dof, OuterOutcome, method_label};
use wingrock_sweep::{AlphaPoint, CycleDetail, Progress, Series, Silent, SweepResult, run};

/// The average-condition derivatives of one point (per rad, body axes): at the converged
/// iteration, or, for a point without a cycle, at the outer iteration where it failed (so that
/// the row shows which derivative failed; null where that iteration did not get so far).
#[derive(Debug, Clone, Serialize)]
#[allow(non_snake_case)]
pub struct DerivativeRecord {
    /// Whether these are the converged iteration's (false: the failing iteration's).
    pub converged: bool,
    /// β_ave of that iteration, deg.
    pub beta_ave_deg: f64,
    /// p̄_ave of that iteration (null if it stopped at Ω² ≤ 0, before p̄_ave).
    pub pbar_ave: Option<f64>,
    /// C_lβ (secant at β_ave).
    pub Cl_beta: f64,
    /// C_lp0.
    pub Cl_p0: Option<f64>,
    /// C_lpβ.
    pub Cl_pbeta: Option<f64>,
    /// C_lpp.
    pub Cl_pp: Option<f64>,
}

impl DerivativeRecord {
    fn at_step(step: &wingrock_solver::OuterStep, converged: bool) -> Self {
        let d = step.derivatives.as_ref();
        Self {
            converged,
            beta_ave_deg: step.beta_ave.to_degrees(),
            pbar_ave: d.map(|_| step.pbar_ave),
            Cl_beta: step.cl_beta,
            Cl_p0: d.map(|d| d.cl_p0),
            Cl_pbeta: d.map(|d| d.cl_pbeta),
            Cl_pp: d.map(|d| d.cl_pp),
        }
    }
}

/// The zero-amplitude derivatives of one point (null where the point failed).
#[derive(Debug, Clone, Serialize)]
#[allow(non_snake_case)]
pub struct LinearRecord {
    /// C_lβ at β = 0.
    pub Cl_beta: Option<f64>,
    /// C_lp at p̄ = 0 (R3's C_lp0: its sign change is the 1-DOF onset).
    pub Cl_p: Option<f64>,
}

/// One sweep point as printed: the `predict` record plus the sweep's own fields.
#[derive(Debug, Clone, Serialize)]
pub struct SweepRecord {
    /// The `predict` keys.
    #[serde(flatten)]
    pub predict: PredictRecord,
    /// Outer iterations performed.
    pub iterations: usize,
    /// Configuration name.
    pub configuration: String,
    /// Flight condition name.
    pub flight: String,
    /// Speed, case units.
    pub speed: f64,
    /// The converged average-condition derivatives (absent without a converged cycle).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub derivatives: Option<DerivativeRecord>,
    /// The zero-amplitude derivatives.
    pub linear: LinearRecord,
}

fn record(case: &SweepCase, r: &SweepResult, p: &AlphaPoint) -> SweepRecord {
    let alpha_deg = deg(p.alpha);
    let o = &case.spec.options.outer;
    let three = o.dof == Dof::Three;
    let dof = if three { 3 } else { 1 };
    let origin_stable = p.origin.as_ref().map(|s| s.origin_stable);
    let linear = LinearRecord {
        Cl_beta: p.linear.as_ref().map(|l| l.cl_beta + 0.0),
        Cl_p: p.linear.as_ref().map(|l| l.cl_p + 0.0),
    };
    let Some(iteration) = &p.iteration else {
        return SweepRecord {
            predict: PredictRecord::failed(
                alpha_deg,
                dof,
                method_label(o.dof, o.method, o.kinematics, 0.0).to_string(),
                p.error.clone().unwrap_or_default(),
            ),
            iterations: 0,
            configuration: r.configurations[p.configuration].name.clone(),
            flight: r.flights[p.flight].name.clone(),
            speed: r.flights[p.flight].speed,
            derivatives: None,
            linear,
        };
    };
    let (predict, derivatives) = match &iteration.outcome {
        OuterOutcome::Converged {
            cycle,
            case: c,
            beta_ave,
            pbar_ave,
            ..
        } => {
            let cycles = std::slice::from_ref(cycle);
            let d = &c.derivatives;
            let mut rec = PredictRecord::with_cycles(
                alpha_deg,
                dof,
                method_label(o.dof, o.method, o.kinematics, d.cl0).to_string(),
                cycles,
                origin_stable,
            );
            // The band of the identified derivatives at this point (docs/uncertainty.md); the
            // spec was checked when the case was read, so a failure here is a relative σ of a
            // derivative the iteration identified as non-finite, and the point keeps no band.
            if let Some(spec) = &case.uncertainty {
                let opts = wingrock_solver::PredictOptions {
                    dof: o.dof,
                    method: o.method,
                    kinematics: o.kinematics,
                };
                rec.uncertainty = wingrock_sweep::uncertainty::monte_carlo(c, spec, &opts)
                    .ok()
                    .map(|b| crate::output::UncertaintyRecord::from_band(&b));
            }
            (
                rec,
                Some(DerivativeRecord {
                    converged: true,
                    beta_ave_deg: beta_ave.to_degrees(),
                    pbar_ave: Some(*pbar_ave),
                    Cl_beta: d.cl_beta,
                    Cl_p0: Some(d.cl_p0),
                    Cl_pbeta: Some(d.cl_pbeta),
                    Cl_pp: Some(d.cl_pp),
                }),
            )
        }
        other => {
            let last = iteration.history.last();
            let reason = match other {
                OuterOutcome::NoLimitCycle { reason, iteration: k } => iteration
                    .no_cycle_explanation(p.linear.as_ref().map(|l| l.cl_beta))
                    .unwrap_or_else(|| format!("{reason} (outer iteration {k})")),
                OuterOutcome::NotConverged { iterations, residual } => format!(
                    "outer iteration not converged after {iterations} iterations (last |delta beta_ave| = {residual:.3e} rad)"
                ),
                OuterOutcome::Converged { .. } => String::new(),
            };
            (
                PredictRecord::without_cycle(
                    alpha_deg,
                    dof,
                    method_label(o.dof, o.method, o.kinematics, 0.0).to_string(),
                    reason,
                    origin_stable,
                ),
                last.map(|step| DerivativeRecord::at_step(step, false)),
            )
        }
    };
    SweepRecord {
        predict,
        iterations: iteration.iterations(),
        configuration: r.configurations[p.configuration].name.clone(),
        flight: r.flights[p.flight].name.clone(),
        speed: r.flights[p.flight].speed,
        derivatives,
        linear,
    }
}

/// One series as summarised.
#[derive(Debug, Clone, Serialize)]
struct SeriesRecord {
    configuration: String,
    flight: String,
    /// The onset of wing rock with increasing α (the first crossing above which trim is unstable).
    onset_alpha_deg: Option<f64>,
    criticality: Option<Criticality>,
    /// Every crossing of the small-amplitude damping, deg.
    crossings_deg: Vec<f64>,
    onset_note: Option<String>,
    max_amplitude_deg: Option<f64>,
    max_amplitude_alpha_deg: Option<f64>,
    max_amplitude_period_s: Option<f64>,
    wing_rock_alpha_deg: Option<(f64, f64)>,
    limit_cycle: usize,
    no_limit_cycle: usize,
    not_converged: usize,
}

/// α in degrees without the ulp noise of the radian round trip.
fn deg(alpha: f64) -> f64 {
    (alpha.to_degrees() * 1e9).round() / 1e9
}

fn series_record(r: &SweepResult, s: &Series) -> SeriesRecord {
    let onset = s.onset_alpha();
    SeriesRecord {
        configuration: r.configurations[s.configuration].name.clone(),
        flight: r.flights[s.flight].name.clone(),
        onset_alpha_deg: onset.map(|o| o.alpha.to_degrees()),
        criticality: onset.map(|o| o.criticality),
        crossings_deg: s
            .onset
            .as_ref()
            .map(|o| o.onsets.iter().map(|x| x.alpha.to_degrees()).collect())
            .unwrap_or_default(),
        onset_note: s.onset_note.clone(),
        max_amplitude_deg: s.max_amplitude.map(|m| m.amplitude.to_degrees()),
        max_amplitude_alpha_deg: s.max_amplitude.map(|m| deg(m.alpha)),
        max_amplitude_period_s: s.max_amplitude.map(|m| m.period),
        wing_rock_alpha_deg: s.wing_rock_range.map(|(a, b)| (deg(a), deg(b))),
        limit_cycle: s.counts.limit_cycle,
        no_limit_cycle: s.counts.no_limit_cycle,
        not_converged: s.counts.not_converged,
    }
}

#[derive(Serialize)]
struct ResultsFile<'a> {
    case: &'a str,
    aero: &'static str,
    dof: u8,
    method: &'static str,
    reading: &'static str,
    configurations: &'a [wingrock_sweep::ConfigurationInfo],
    flights: &'a [wingrock_sweep::FlightPoint],
    series: Vec<SeriesRecord>,
    points: &'a [SweepRecord],
    #[serde(skip_serializing_if = "Option::is_none")]
    experiment: Option<ExperimentRecord<'a>>,
    /// Requested cycle-detail α (`sweep.loops_alpha_deg`) that got no plots, with the reason.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    missing_details: Vec<MissingDetail>,
}

#[derive(Serialize)]
struct MissingDetail {
    configuration: String,
    alpha_deg: f64,
    reason: String,
}

/// The requested detail α of each configuration that has no detail, and why.
fn missing_details(case: &SweepCase, r: &SweepResult) -> Vec<MissingDetail> {
    let wingrock_sweep::DetailSelection::Alphas(list) = &case.spec.options.details else {
        return Vec::new();
    };
    r.missing_details(list)
        .into_iter()
        .map(|m| MissingDetail {
            configuration: r.configurations[m.configuration].name.clone(),
            alpha_deg: m.alpha.to_degrees(),
            reason: m.reason.to_string(),
        })
        .collect()
}

#[derive(Serialize)]
struct ExperimentRecord<'a> {
    source: &'a str,
    alpha_deg: &'a [f64],
    amplitude_deg: Option<&'a [f64]>,
    period_s: Option<&'a [f64]>,
}

/// A progress bar on stderr.
struct Bar(indicatif::ProgressBar);

impl Progress for Bar {
    fn set_total(&self, total: u64) {
        self.0.set_length(total);
    }
    fn advance(&self, n: u64) {
        self.0.inc(n);
    }
    fn finish(&self) {
        self.0.finish_and_clear();
    }
}

fn csv_text(records: &[SweepRecord]) -> Result<String, String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let header = [
        "configuration",
        "flight",
        "speed",
        "alpha_deg",
        "status",
        "amplitude_deg",
        "omega_rad_s",
        "period_s",
        "stable",
        "G",
        "H",
        "iterations",
        "origin_stable",
        "beta_ave_deg",
        "pbar_ave",
        "Cl_beta",
        "Cl_p0",
        "Cl_pbeta",
        "Cl_pp",
        "Cl_beta_linear",
        "Cl_p_linear",
        "reason",
    ];
    w.write_record(header).map_err(|e| e.to_string())?;
    let num = |v: Option<f64>| v.filter(|x| x.is_finite()).map_or_else(String::new, |x| format!("{x}"));
    let flag = |v: Option<bool>| v.map_or_else(String::new, |b| b.to_string());
    for r in records {
        let p = &r.predict;
        let d = r.derivatives.as_ref();
        w.write_record([
            r.configuration.clone(),
            r.flight.clone(),
            num(Some(r.speed)),
            num(Some(p.alpha_deg)),
            p.status.to_string(),
            num(p.amplitude_deg),
            num(p.omega_rad_s),
            num(p.period_s),
            flag(p.stable),
            num(p.G),
            num(p.H),
            r.iterations.to_string(),
            flag(p.origin_stable),
            num(d.map(|d| d.beta_ave_deg)),
            num(d.and_then(|d| d.pbar_ave)),
            num(d.map(|d| d.Cl_beta)),
            num(d.and_then(|d| d.Cl_p0)),
            num(d.and_then(|d| d.Cl_pbeta)),
            num(d.and_then(|d| d.Cl_pp)),
            num(r.linear.Cl_beta),
            num(r.linear.Cl_p),
            p.reason.clone().unwrap_or_default(),
        ])
        .map_err(|e| e.to_string())?;
    }
    let bytes = w.into_inner().map_err(|e| e.to_string())?;
    String::from_utf8(bytes).map_err(|e| e.to_string())
}

fn dof_number(case: &SweepCase) -> u8 {
    match case.spec.options.outer.dof {
        Dof::One => 1,
        Dof::Three => 3,
    }
}

fn summary(case: &SweepCase, r: &SweepResult, records: &[SweepRecord]) -> String {
    let many = r.configurations.len() > 1 || r.flights.len() > 1;
    let o = &case.spec.options.outer;
    let reading = reading_name(o.reading);
    let method = format!("{}-DOF outer iteration, {} reading", dof_number(case), reading);
    let aero = format!("aerodynamics: {}", r.configurations[0].aero);
    // the title on one line when it fits a terminal, else the name, method and aerodynamics on
    // lines of their own
    let one = format!("{}  ({method}, {aero})", case.name);
    let mut out = if one.chars().count() <= 80 {
        one + "\n"
    } else {
        format!("{}\n{method}\n{aero}\n", case.name)
    };
    // Several series: the rows name them by short labels (c1, c2, ...; f1, f2, ...), listed once
    // here, so that a row stays within a terminal whatever the names.
    let conf_label = |i: usize| format!("c{}", i + 1);
    let flight_label = |i: usize| format!("f{}", i + 1);
    if many {
        for (i, c) in r.configurations.iter().enumerate() {
            out.push_str(&format!("  {} = {}\n", conf_label(i), c.name));
        }
        for (i, f) in r.flights.iter().enumerate() {
            out.push_str(&format!("  {} = {}\n", flight_label(i), f.name));
        }
    }
    let conf_of = |name: &str| {
        r.configurations
            .iter()
            .position(|c| c.name == name)
            .map_or_else(|| name.to_string(), conf_label)
    };
    let flight_of = |name: &str| {
        r.flights
            .iter()
            .position(|f| f.name == name)
            .map_or_else(|| name.to_string(), flight_label)
    };
    let mut header = vec!["alpha deg"];
    if many {
        header.splice(0..0, ["conf", "flight"]);
    }
    header.extend(["A deg", "P s", "stable", "iter", "note"]);
    let mut notes = Vec::new();
    let rows: Vec<Vec<String>> = records
        .iter()
        .map(|rec| {
            let p = &rec.predict;
            let mut row = Vec::new();
            if many {
                row.push(conf_of(&rec.configuration));
                row.push(flight_of(&rec.flight));
            }
            row.push(format!("{:.2}", p.alpha_deg));
            row.push(fmt_opt(p.amplitude_deg, 3));
            row.push(fmt_opt(p.period_s, 4));
            row.push(
                p.stable
                    .map_or("-".into(), |s| if s { "yes".into() } else { "no".into() }),
            );
            row.push(rec.iterations.to_string());
            let note = match (&p.reason, p.stable) {
                (Some(reason), _) if p.status == "error" => format!("error: {reason}"),
                (Some(reason), _) => reason.clone(),
                (None, Some(true)) => "stable cycle: wing rock".into(),
                (None, _) => "unstable cycle: threshold".into(),
            };
            row.push(footnote(&mut notes, note));
            row
        })
        .collect();
    out.push_str(&table(&header, &rows));
    out.push_str(&footnotes(&notes));
    out.push('\n');
    out.push_str("summary\n");
    let rows: Vec<Vec<String>> = r
        .series
        .iter()
        .map(|s| {
            let rec = series_record(r, s);
            let onset = match (rec.onset_alpha_deg, rec.criticality) {
                (Some(a), Some(c)) => format!(
                    "{a:.2} ({})",
                    match c {
                        Criticality::Supercritical => "supercritical",
                        Criticality::Subcritical => "subcritical",
                        Criticality::Undetermined => "undetermined",
                    }
                ),
                _ if !rec.crossings_deg.is_empty() => "none (damping turns stable)".into(),
                _ => "none".into(),
            };
            vec![
                conf_of(&rec.configuration),
                flight_of(&rec.flight),
                onset,
                fmt_opt(rec.max_amplitude_deg, 3),
                fmt_opt(rec.max_amplitude_alpha_deg, 2),
                fmt_opt(rec.max_amplitude_period_s, 4),
                rec.wing_rock_alpha_deg
                    .map_or("-".into(), |(a, b)| format!("{a:.2} to {b:.2}")),
                format!("{}/{}/{}", rec.limit_cycle, rec.no_limit_cycle, rec.not_converged),
            ]
        })
        .collect();
    let header = [
        "conf",
        "flight",
        "onset alpha deg",
        "max A deg",
        "at alpha deg",
        "P s",
        "wing rock alpha deg",
        "cycle/none/unconv.",
    ];
    match rows.as_slice() {
        // One series: its names are in the title line already, and a table row with them
        // would be wider than a terminal; one line per quantity instead.
        [row] => {
            for (h, v) in header.iter().zip(row).skip(2) {
                out.push_str(&format!("  {h:<20} {v}\n"));
            }
        }
        // Several: a table within 80 columns, with short headings explained below it.
        _ => {
            let short = |v: &str| {
                v.replace("supercritical", "super")
                    .replace("subcritical", "sub")
                    .replace(" to ", "-")
            };
            let rows: Vec<Vec<String>> = rows.iter().map(|r| r.iter().map(|v| short(v)).collect()).collect();
            out.push_str(&table(
                &[
                    "conf",
                    "flight",
                    "onset deg",
                    "max A deg",
                    "at deg",
                    "P s",
                    "rock deg",
                    "cyc/no/unc",
                ],
                &rows,
            ));
            out.push_str(
                "onset: Hopf alpha, super(critical) or sub(critical); max A at alpha (at deg)\nrock deg: alpha range of stable wing rock\ncyc/no/unc: points with a limit cycle, with none, not converged\n",
            );
        }
    }
    for s in &r.series {
        if s.counts.failed > 0 {
            out.push_str(&format!(
                "note ({}, {}): {} point(s) ended in an error (rows above)\n",
                r.configurations[s.configuration].name, r.flights[s.flight].name, s.counts.failed
            ));
        }
        if let Some(n) = &s.onset_note {
            out.push_str(&format!(
                "note ({}, {}): {n}\n",
                r.configurations[s.configuration].name, r.flights[s.flight].name
            ));
        }
    }
    out
}

fn reading_name(r: Reading) -> &'static str {
    match r {
        Reading::Paper => "paper (R1)",
        Reading::Consistent => "consistent (R3)",
    }
}

/// `wingrock sweep` of a case that the paper's outer iteration runs (the crate root's `sweep`
/// sends `[model] aero = "unsteady"` cases to the identification instead). `observer` receives
/// the progress; `None`: a bar on stderr when it is a terminal ([`progress`]).
pub fn sweep(
    source: &CaseSource,
    out: Option<&Path>,
    json: bool,
    csv_out: bool,
    observer: Option<&dyn Progress>,
) -> Result<Report, Failure> {
    let case = crate::case::load(source, SweepCase::parse, |c| &c.notes)?;
    if let Some(dir) = out {
        check_out_dir(dir)?;
    }
    let bar;
    let observer = match observer {
        Some(o) => o,
        None => {
            bar = progress()?;
            bar.as_ref()
        }
    };
    let result = run(&case.spec, observer).map_err(|e| format!("{}: {e}", source.label))?;
    Ok(finish(&source.label, &case, &result, out, json, csv_out)?)
}

/// The progress observer of a command: a bar when stderr is a terminal, nothing otherwise.
pub(crate) fn progress() -> Result<Box<dyn wingrock_sweep::Progress>, String> {
    if std::io::stderr().is_terminal() {
        let bar = indicatif::ProgressBar::new(0);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{spinner} sweep [{bar:40}] {pos}/{len} ({eta})")
                .map_err(|e| e.to_string())?,
        );
        Ok(Box::new(Bar(bar)))
    } else {
        Ok(Box::new(Silent))
    }
}

/// Fail before the work, not after it: create `dir` and check that it takes a file.
pub(crate) fn check_out_dir(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create output directory {}: {e}", dir.display()))?;
    let probe = dir.join(".wingrock-write-test");
    std::fs::write(&probe, b"").map_err(|e| format!("cannot write into output directory {}: {e}", dir.display()))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// Everything after the computation, shared by `sweep` and `merge` so that both write the same
/// files: the records, the output files into `out`, and the report on stdout.
pub(crate) fn finish(
    label: &str,
    case: &SweepCase,
    result: &SweepResult,
    out: Option<&Path>,
    json: bool,
    csv_out: bool,
) -> Result<Report, String> {
    let records: Vec<SweepRecord> = result.points.iter().map(|p| record(case, result, p)).collect();
    let mut report = Report {
        points: records.len(),
        failed: records.iter().filter(|r| r.predict.status == "error").count(),
        first_error: records.iter().find(|r| r.predict.status == "error").map(|r| {
            format!(
                "{}: configuration \"{}\", flight \"{}\", alpha = {} deg: {}",
                label,
                r.configuration,
                r.flight,
                r.predict.alpha_deg,
                r.predict.reason.as_deref().unwrap_or("")
            )
        }),
        text: String::new(),
    };
    if report.failed == report.points {
        // Nothing computed: no outputs, only the first error.
        return Ok(report);
    }

    if let Some(dir) = out {
        write_outputs(dir, case, result, &records)?;
    }
    if json {
        report.text = serde_json::to_string_pretty(&records)
            .map(|s| s + "\n")
            .map_err(|e| e.to_string())?;
        return Ok(report);
    }
    if csv_out {
        report.text = csv_text(&records)?;
        return Ok(report);
    }
    let mut text = summary(case, result, &records);
    if let Some(dir) = out {
        text.push_str(&format!(
            "wrote results.csv, results.json and plots into {}\n",
            dir.display()
        ));
    }
    report.text = text;
    Ok(report)
}

fn write(dir: &Path, name: &str, text: &str) -> Result<(), String> {
    let p = dir.join(name);
    std::fs::write(&p, text).map_err(|e| format!("cannot write {}: {e}", p.display()))
}

fn slug(s: &str) -> String {
    let mut out = String::new();
    for ch in s.chars() {
        if ch.is_ascii_alphanumeric() {
            out.push(ch.to_ascii_lowercase());
        } else if ch == '.' {
            out.push('p');
        } else if !out.ends_with('-') {
            out.push('-');
        }
    }
    out.trim_matches('-').to_string()
}

fn write_outputs(dir: &Path, case: &SweepCase, r: &SweepResult, records: &[SweepRecord]) -> Result<(), String> {
    write(dir, "results.csv", &csv_text(records)?)?;
    let o = &case.spec.options.outer;
    let file = ResultsFile {
        case: &case.name,
        aero: case.aero.name(),
        dof: dof_number(case),
        method: method_label(o.dof, o.method, o.kinematics, 0.0),
        reading: match o.reading {
            Reading::Paper => "paper",
            Reading::Consistent => "consistent",
        },
        configurations: &r.configurations,
        flights: &r.flights,
        series: r.series.iter().map(|s| series_record(r, s)).collect(),
        points: records,
        experiment: case.experiment.as_ref().map(|e| ExperimentRecord {
            source: &e.source,
            alpha_deg: &e.alpha_deg,
            amplitude_deg: e.amplitude_deg.as_deref(),
            period_s: e.period_s.as_deref(),
        }),
        missing_details: missing_details(case, r),
    };
    for m in &file.missing_details {
        eprintln!(
            "note: {}: loops_alpha_deg {}: {}",
            m.configuration, m.alpha_deg, m.reason
        );
    }
    let json = serde_json::to_string_pretty(&file).map_err(|e| e.to_string())? + "\n";
    write(dir, "results.json", &json)?;
    let mut used = std::collections::HashSet::new();
    for (name, svg) in plots(case, r, records)? {
        write(dir, &unique_name(&mut used, &name), &svg)?;
    }
    Ok(())
}

/// `name`, or `stem-2.svg`, `stem-3.svg`, ... when an earlier file took it: two
/// configuration names may slug alike ("Wing A", "wing-a"), and a plot must not overwrite
/// another (issue 13). Names are given in a deterministic order, so the suffixes are too.
fn unique_name(used: &mut std::collections::HashSet<String>, name: &str) -> String {
    let (stem, ext) = name.rsplit_once('.').unwrap_or((name, ""));
    let mut candidate = name.to_string();
    let mut k = 2;
    while !used.insert(candidate.clone()) {
        candidate = if ext.is_empty() {
            format!("{stem}-{k}")
        } else {
            format!("{stem}-{k}.{ext}")
        };
        k += 1;
    }
    candidate
}

fn series_label(r: &SweepResult, s: &Series) -> String {
    match (r.configurations.len() > 1, r.flights.len() > 1) {
        (false, false) => "theory".to_string(),
        (true, false) => r.configurations[s.configuration].name.clone(),
        (false, true) => r.flights[s.flight].name.clone(),
        (true, true) => format!(
            "{}, {}",
            r.configurations[s.configuration].name, r.flights[s.flight].name
        ),
    }
}

/// The note of an A(α) or P(α) frame without a point.
const NO_CYCLE: &str = "no stable limit cycle at any swept alpha (the reasons are in results.csv)";

/// The SVG files: (file name, document).
fn plots(case: &SweepCase, r: &SweepResult, records: &[SweepRecord]) -> Result<Vec<(String, String)>, String> {
    let mut files = Vec::new();
    let per_series = |f: &dyn Fn(&SweepRecord) -> Option<f64>| -> Vec<Curve> {
        r.series
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let pts: Vec<Option<(f64, f64)>> = records
                    .iter()
                    .zip(&r.points)
                    .filter(|(_, p)| p.configuration == s.configuration && p.flight == s.flight)
                    .map(|(rec, _)| f(rec).map(|y| (rec.predict.alpha_deg, y)))
                    .collect();
                Curve {
                    label: series_label(r, s),
                    points: sorted_with_gaps(pts),
                    stroke: Stroke::Solid,
                    color: k,
                }
            })
            .collect()
    };
    let stable_only = |rec: &SweepRecord, v: Option<f64>| if rec.predict.stable == Some(true) { v } else { None };
    let experiment = case.experiment.as_ref();
    let measured = |e: &Experiment, v: &Option<Vec<f64>>| -> Option<Curve> {
        v.as_ref().map(|v| {
            Curve::new(
                format!("measured: {}", short(&e.source)),
                e.alpha_deg.iter().copied().zip(v.iter().copied()),
                Stroke::Filled,
                7,
            )
        })
    };

    // The plotted configurations and flights, not only the base case's name.
    let subtitle = match (r.configurations.as_slice(), r.flights.as_slice()) {
        ([c], [f]) => format!("{} ({}, {})", c.name, f.name, c.aero),
        (cs, fs) => format!(
            "{}: {} configuration(s), {} flight condition(s), one curve each (legend)",
            case.name,
            cs.len(),
            fs.len()
        ),
    };
    // The Monte Carlo band of an [uncertainty] table: the 5 % and 95 % quantiles, dashed in the
    // colour of their series.
    let band = |which: &dyn Fn(&crate::output::UncertaintyRecord) -> [Option<f64>; 2]| -> Vec<Curve> {
        let mut out = Vec::new();
        if case.uncertainty.is_none() {
            return out;
        }
        for (k, name) in [(0usize, "5 %"), (1, "95 %")] {
            for mut c in per_series(&|rec| rec.predict.uncertainty.as_ref().and_then(|u| which(u)[k])) {
                c.stroke = Stroke::Dashed;
                c.label = format!("{}: {name} quantile (Monte Carlo)", c.label);
                out.push(c);
            }
        }
        out
    };
    let mut curves = per_series(&|rec| stable_only(rec, rec.predict.amplitude_deg));
    curves.extend(band(&|u| [u.amplitude_deg_q05, u.amplitude_deg_q95]));
    if let Some(c) = experiment.and_then(|e| measured(e, &e.amplitude_deg)) {
        curves.push(c);
    }
    files.push((
        "amplitude.svg".to_string(),
        chart(
            &Chart {
                title: "Wing-rock amplitude against angle of attack (stable limit cycles)",
                x_label: "angle of attack alpha, deg",
                y_label: "roll amplitude A, deg",
                y_zero: true,
                x_zero: false,
                subtitle: &subtitle,
                headroom: 0.15,
                empty_note: NO_CYCLE,
            },
            &curves,
        )?,
    ));
    let mut curves = per_series(&|rec| stable_only(rec, rec.predict.period_s));
    curves.extend(band(&|u| [u.period_s_q05, u.period_s_q95]));
    if let Some(c) = experiment.and_then(|e| measured(e, &e.period_s)) {
        curves.push(c);
    }
    files.push((
        "period.svg".to_string(),
        chart(
            &Chart {
                title: "Wing-rock period against angle of attack (stable limit cycles)",
                x_label: "angle of attack alpha, deg",
                y_label: "period P, s",
                y_zero: true,
                x_zero: false,
                subtitle: &subtitle,
                headroom: 0.15,
                empty_note: NO_CYCLE,
            },
            &curves,
        )?,
    ));

    for (ci, conf) in r.configurations.iter().enumerate() {
        let rows: Vec<&SweepRecord> = records
            .iter()
            .zip(&r.points)
            .filter(|(_, p)| p.configuration == ci && p.flight == 0)
            .map(|(rec, _)| rec)
            .collect();
        let curve = |label: &str, f: &dyn Fn(&SweepRecord) -> Option<f64>, stroke, color| Curve {
            label: label.to_string(),
            points: sorted_with_gaps(
                rows.iter()
                    .map(|rec| f(rec).map(|y| (rec.predict.alpha_deg, y)))
                    .collect(),
            ),
            stroke,
            color,
        };
        let curves = vec![
            curve(
                "Cl_beta at beta_ave",
                &|r| converged(r).map(|d| d.Cl_beta),
                Stroke::Solid,
                0,
            ),
            curve("Cl_p0", &|r| converged(r).and_then(|d| d.Cl_p0), Stroke::Solid, 1),
            curve("Cl_pbeta", &|r| converged(r).and_then(|d| d.Cl_pbeta), Stroke::Solid, 2),
            curve("Cl_pp", &|r| converged(r).and_then(|d| d.Cl_pp), Stroke::Solid, 3),
            curve("Cl_beta at beta = 0", &|r| r.linear.Cl_beta, Stroke::Dashed, 0),
            curve(
                "Cl_p at zero rate (onset indicator)",
                &|r| r.linear.Cl_p,
                Stroke::Dashed,
                1,
            ),
        ];
        let name = if r.configurations.len() == 1 {
            "derivatives.svg".to_string()
        } else {
            format!("derivatives_{}.svg", slug(&conf.name))
        };
        files.push((
            name,
            chart(
                &Chart {
                    title: "Rolling-moment derivatives against angle of attack",
                    x_label: "angle of attack alpha, deg",
                    y_label: "derivative, per rad (solid: at the converged average condition)",
                    y_zero: true,
                    x_zero: false,
                    subtitle: &format!("{} ({}, {})", conf.name, r.flights[0].name, conf.aero),
                    headroom: 0.45,
                    empty_note: "",
                },
                &curves,
            )?,
        ));
    }
    for d in &r.details {
        files.extend(detail_plots(case, r, d)?);
    }
    Ok(files)
}

/// The derivatives of a converged point (the solid curves are at the converged condition).
fn converged(r: &SweepRecord) -> Option<&DerivativeRecord> {
    r.derivatives.as_ref().filter(|d| d.converged)
}

/// Sort by x and keep the gaps (a `None` stays between its neighbours in input order; the sweep's
/// α are usually increasing already).
fn sorted_with_gaps(points: Vec<Option<(f64, f64)>>) -> Vec<Option<(f64, f64)>> {
    let increasing = points
        .iter()
        .flatten()
        .collect::<Vec<_>>()
        .windows(2)
        .all(|w| w[1].0 >= w[0].0);
    if increasing {
        return points;
    }
    let mut p: Vec<(f64, f64)> = points.into_iter().flatten().collect();
    p.sort_by(|a, b| a.0.total_cmp(&b.0));
    p.into_iter().map(Some).collect()
}

fn short(s: &str) -> String {
    let s = s.trim();
    if s.chars().count() <= 60 {
        s.to_string()
    } else {
        s.chars().take(57).collect::<String>() + "..."
    }
}

fn detail_plots(case: &SweepCase, r: &SweepResult, d: &CycleDetail) -> Result<Vec<(String, String)>, String> {
    let a = deg(d.alpha);
    let tag = if r.configurations.len() == 1 && r.flights.len() == 1 {
        format!("alpha{}", slug(&format!("{a}")))
    } else {
        format!(
            "{}_{}_alpha{}",
            slug(&r.configurations[d.configuration].name),
            slug(&r.flights[d.flight].name),
            slug(&format!("{a}"))
        )
    };
    let who = if r.configurations.len() == 1 && r.flights.len() == 1 {
        case.name.clone()
    } else {
        format!(
            "{}, {}",
            r.configurations[d.configuration].name, r.flights[d.flight].name
        )
    };
    let amp = d.cycle.amplitude.to_degrees();
    let mut files = Vec::new();

    let mut curves = vec![Curve::new(
        format!("theory: first-harmonic cycle, A = {amp:.2} deg"),
        d.theory_loop
            .phi
            .iter()
            .map(|p| p.to_degrees())
            .zip(d.theory_loop.cl.iter().copied()),
        Stroke::Solid,
        0,
    )];
    if let Some(l) = &d.simulated_loop {
        curves.push(Curve::new(
            format!(
                "simulated cycle, A = {:.2} deg",
                d.simulation.amplitude_first_harmonic.to_degrees()
            ),
            l.phi.iter().map(|p| p.to_degrees()).zip(l.cl.iter().copied()),
            Stroke::Dashed,
            1,
        ));
    }
    files.push((
        format!("loop_{tag}.svg"),
        chart(
            &Chart {
                title: &format!("Rolling moment over one cycle at alpha = {a} deg (Eqs. 2-3, Cl_0 omitted)"),
                x_label: "bank angle phi, deg",
                y_label: "rolling-moment coefficient Cl",
                y_zero: true,
                x_zero: true,
                subtitle: &who,
                headroom: 0.3,
                empty_note: "",
            },
            &curves,
        )?,
    ));

    let h = &d.history;
    let mut curves = vec![Curve::new(
        "bank angle phi, deg",
        h.time.iter().copied().zip(h.phi.iter().map(|p| p.to_degrees())),
        Stroke::Solid,
        0,
    )];
    let sideslip_label = match d.dof {
        Dof::One => "sideslip beta = phi sin(alpha), deg",
        Dof::Three => "sideslip beta, deg",
    };
    curves.push(Curve::new(
        sideslip_label,
        h.time.iter().copied().zip(h.beta.iter().map(|b| b.to_degrees())),
        Stroke::Solid,
        1,
    ));
    files.push((
        format!("history_{tag}.svg"),
        chart(
            &Chart {
                title: &format!(
                    "Time history at alpha = {a} deg from phi0 = {:.1} deg ({})",
                    case.spec.options.detail.phi0.to_degrees(),
                    match d.dof {
                        Dof::One => "1-DOF Eq. 5",
                        Dof::Three => "3-DOF Eqs. 12-14",
                    }
                ),
                x_label: "time t, s",
                y_label: "angle, deg",
                y_zero: true,
                x_zero: false,
                subtitle: &who,
                headroom: 0.15,
                empty_note: "",
            },
            &curves,
        )?,
    ));

    let l = &d.last_cycles;
    let e = &d.ellipse;
    let curves = vec![
        Curve::new(
            "the run from phi0",
            h.phi
                .iter()
                .map(|p| p.to_degrees())
                .zip(h.phi_dot.iter().map(|p| p.to_degrees())),
            Stroke::Solid,
            7,
        ),
        Curve::new(
            "last simulated cycles",
            l.phi
                .iter()
                .map(|p| p.to_degrees())
                .zip(l.phi_dot.iter().map(|p| p.to_degrees())),
            Stroke::Solid,
            0,
        ),
        Curve::new(
            "average ellipse, Eq. 23: phi^2 + phi_dot^2/Omega^2 = A^2/4",
            e.points(181).into_iter().map(|(p, q)| (p.to_degrees(), q.to_degrees())),
            Stroke::Dashed,
            1,
        ),
        Curve::new(
            "average points (A/2, 0) and (0, Omega A/2), Eqs. 24-25",
            [(e.phi.to_degrees(), 0.0), (0.0, e.phi_dot.to_degrees())],
            Stroke::Filled,
            1,
        ),
    ];
    files.push((
        format!("phase_{tag}.svg"),
        chart(
            &Chart {
                title: &format!("Phase portrait at alpha = {a} deg with the average ellipse of Eq. 23"),
                x_label: "bank angle phi, deg",
                y_label: "roll rate dphi/dt, deg/s",
                y_zero: true,
                x_zero: true,
                subtitle: &who,
                headroom: 0.3,
                empty_note: "",
            },
            &curves,
        )?,
    ));
    Ok(files)
}
