//! The subcommands: read a case, call the library crates, format the result.

use crate::case::CaseSource;
use crate::failure::Failure;
use crate::output::{
    CycleRecord, PredictRecord, RatioRecord, Report, SimulateRecord, fmt_opt, footnote, footnotes, num, table,
};
use std::time::Duration;
use wingrock_case::{RollCase, check_alpha};
use wingrock_dynamics::{
    Eq5Roll, LimitCycleMeasurement, STIFF_STEPS_MAX, SimOptions, StopReason, ThreeDof, Verdict, simulate_3dof,
    simulate_roll,
};
use wingrock_solver::{Dof, LimitCycle, Outcome, Prediction, method_label, predict as solve, predict_roll, principal};

/// A `predict`/`simulate` case of either kind, with the one call each kind needs.
struct Roll(RollCase);

impl Roll {
    fn read(source: &CaseSource, command: &str) -> Result<Self, Failure> {
        crate::case::load(source, |t, n| RollCase::parse(t, n, command), RollCase::notes).map(Self)
    }

    fn name(&self) -> &str {
        match &self.0 {
            RollCase::Derivatives(c) => &c.name,
            RollCase::Polynomial(c) => &c.name,
        }
    }

    fn alphas_deg(&self) -> Vec<f64> {
        match &self.0 {
            RollCase::Derivatives(c) => c.alphas_deg.clone(),
            RollCase::Polynomial(c) => vec![c.alpha_deg],
        }
    }

    fn dof(&self) -> Dof {
        match &self.0 {
            RollCase::Derivatives(c) => c.model.dof,
            RollCase::Polynomial(_) => Dof::One,
        }
    }

    fn dof_number(&self) -> u8 {
        match self.dof() {
            Dof::One => 1,
            Dof::Three => 3,
        }
    }

    fn method(&self) -> &'static str {
        match &self.0 {
            RollCase::Derivatives(c) => method_label(c.model.dof, c.model.method, c.model.kinematics, c.cl0()),
            RollCase::Polynomial(_) => "averaging",
        }
    }

    /// The time unit of frequencies and periods, when it is not the second.
    fn time_note(&self) -> Option<&'static str> {
        match &self.0 {
            RollCase::Polynomial(c) if c.time_unit_s.is_none() => {
                Some("time in the model's own unit (no polynomial.time_unit_s): Omega per unit, P in units")
            }
            _ => None,
        }
    }

    fn polynomial_at(&self, alpha_deg: f64) -> Result<&wingrock_dynamics::PolynomialRoll, String> {
        match &self.0 {
            RollCase::Polynomial(c) if (c.alpha_deg - alpha_deg).abs() <= 1e-9 => Ok(&c.model),
            RollCase::Polynomial(c) => Err(format!(
                "invalid --alpha-deg = {}: expected {} deg, the angle of attack of the polynomial model",
                num(alpha_deg),
                num(c.alpha_deg)
            )),
            RollCase::Derivatives(_) => Err("internal: not a polynomial case".into()),
        }
    }

    fn predict(&self, alpha_deg: f64) -> Result<Prediction, String> {
        match &self.0 {
            RollCase::Derivatives(c) => c
                .case_at(alpha_deg)
                .map_err(|e| e.to_string())
                .and_then(|case| solve(&case, &c.predict_options()).map_err(|e| e.to_string())),
            RollCase::Polynomial(_) => predict_roll(self.polynomial_at(alpha_deg)?).map_err(|e| e.to_string()),
        }
    }

    fn simulate(&self, alpha_deg: f64, phi0: f64, opts: &SimOptions) -> Result<LimitCycleMeasurement, String> {
        match &self.0 {
            RollCase::Derivatives(c) => c.case_at(alpha_deg).map_err(|e| e.to_string()).and_then(|case| {
                match c.model.dof {
                    Dof::One => case
                        .validate_1dof()
                        .and_then(|()| simulate_roll(&Eq5Roll::from_case(&case, c.model.kinematics), phi0, 0.0, opts)),
                    Dof::Three => case.validate_3dof().and_then(|()| {
                        simulate_3dof(
                            &ThreeDof::from_case(&case, c.model.kinematics),
                            [0.0, phi0, 0.0, 0.0, 0.0],
                            opts,
                        )
                    }),
                }
                .map_err(|e| e.to_string())
            }),
            RollCase::Polynomial(_) => {
                simulate_roll(self.polynomial_at(alpha_deg)?, phi0, 0.0, opts).map_err(|e| e.to_string())
            }
        }
    }
}

pub(crate) fn cycle_record(c: &LimitCycle, three_dof: bool) -> CycleRecord {
    CycleRecord {
        amplitude_deg: c.amplitude.to_degrees(),
        amplitude_rad: c.amplitude,
        omega_rad_s: c.omega,
        period_s: c.period,
        phi_mean_deg: c.phi_mean.to_degrees(),
        stable: c.stable,
        stability: stability_label(c.stable).to_string(),
        stability_basis: c.stability_note.to_string(),
        G: three_dof.then_some(c.g),
        H: three_dof.then_some(c.h),
        beta_phase_deg: three_dof.then_some(c.beta_phase.to_degrees()),
        psi_phase_deg: three_dof.then_some(c.psi_phase.to_degrees()),
        iterations: c.iterations,
        residual: c.residual,
    }
}

pub(crate) fn stability_label(stable: bool) -> &'static str {
    if stable {
        "stable limit cycle (wing rock)"
    } else {
        "unstable cycle: a threshold (smaller motions decay, larger grow)"
    }
}

impl PredictRecord {
    /// The record of one α with limit cycles (sorted by amplitude); the top-level fields are the
    /// [`principal`] cycle's.
    pub fn with_cycles(
        alpha_deg: f64,
        dof: u8,
        method: String,
        cycles: &[LimitCycle],
        origin_stable: Option<bool>,
    ) -> Self {
        let three = dof == 3;
        let main = principal(cycles);
        PredictRecord {
            alpha_deg,
            dof,
            method,
            status: "limit_cycle",
            amplitude_deg: main.map(|c| c.amplitude.to_degrees()),
            amplitude_rad: main.map(|c| c.amplitude),
            omega_rad_s: main.map(|c| c.omega),
            period_s: main.map(|c| c.period),
            stable: main.map(|c| c.stable),
            G: if three { main.map(|c| c.g) } else { None },
            H: if three { main.map(|c| c.h) } else { None },
            reason: None,
            roots: cycles.iter().map(|c| cycle_record(c, three)).collect(),
            origin_stable,
            uncertainty: None,
        }
    }

    /// The record of one α that could not be computed (status "error"), with the reason.
    pub fn failed(alpha_deg: f64, dof: u8, method: String, reason: String) -> Self {
        PredictRecord {
            status: "error",
            ..Self::without_cycle(alpha_deg, dof, method, reason, None)
        }
    }

    /// The record of one α without a limit cycle, with the reason.
    pub fn without_cycle(alpha_deg: f64, dof: u8, method: String, reason: String, origin_stable: Option<bool>) -> Self {
        PredictRecord {
            alpha_deg,
            dof,
            method,
            status: "no_limit_cycle",
            amplitude_deg: None,
            amplitude_rad: None,
            omega_rad_s: None,
            period_s: None,
            stable: None,
            G: None,
            H: None,
            reason: Some(reason),
            roots: Vec::new(),
            origin_stable,
            uncertainty: None,
        }
    }
}

/// `wingrock predict`. A point that fails is a row with status "error" and its reason; the
/// other points are computed regardless (issue 13).
pub fn predict(source: &CaseSource, json: bool) -> Result<Report, Failure> {
    let cf = Roll::read(source, "predict")?;
    let alphas = cf.alphas_deg();
    let mut records = Vec::with_capacity(alphas.len());
    let mut report = Report {
        points: alphas.len(),
        ..Report::default()
    };
    for &alpha_deg in &alphas {
        let method = cf.method().to_string();
        let p = match cf.predict(alpha_deg) {
            Ok(p) => p,
            Err(e) => {
                report.failed += 1;
                report
                    .first_error
                    .get_or_insert_with(|| format!("{}: alpha = {alpha_deg} deg: {e}", source.label));
                records.push(PredictRecord::failed(alpha_deg, cf.dof_number(), method, e));
                continue;
            }
        };
        let origin_stable = p.onset.as_ref().map(|o| o.origin_stable);
        let mut rec = match &p.outcome {
            Outcome::LimitCycles(cycles) => {
                PredictRecord::with_cycles(alpha_deg, cf.dof_number(), method, cycles, origin_stable)
            }
            Outcome::NoLimitCycle { reason } => {
                PredictRecord::without_cycle(alpha_deg, cf.dof_number(), method, reason.to_string(), origin_stable)
            }
        };
        // The band is a JSON field only: the table stays the nominal prediction.
        if json
            && let RollCase::Derivatives(dc) = &cf.0
            && let Some(spec) = &dc.uncertainty
        {
            let band = dc
                .case_at(alpha_deg)
                .map_err(|e| e.to_string())
                .and_then(|case| {
                    wingrock_sweep::uncertainty::monte_carlo(&case, spec, &dc.predict_options())
                        .map_err(|e| e.to_string())
                })
                .map_err(|e| format!("{}: alpha = {alpha_deg} deg: [uncertainty]: {e}", source.label))?;
            rec.uncertainty = Some(crate::output::UncertaintyRecord::from_band(&band));
        }
        records.push(rec);
    }
    if json {
        report.text = serde_json::to_string_pretty(&records)
            .map(|s| s + "\n")
            .map_err(|e| e.to_string())?;
        return Ok(report);
    }
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    for r in &records {
        if r.roots.is_empty() {
            rows.push(vec![
                format!("{:.2}", r.alpha_deg),
                "-".into(),
                "-".into(),
                "-".into(),
                "-".into(),
                if r.status == "error" {
                    "error (reason below)".into()
                } else {
                    "no limit cycle (reason below)".into()
                },
            ]);
        }
        for c in &r.roots {
            let mut note = c.stability.clone();
            if let (Some(g), Some(h)) = (c.G, c.H) {
                note = format!("{note}; G = {g:.4}, H = {h:.4}");
            }
            rows.push(vec![
                format!("{:.2}", r.alpha_deg),
                format!("{:.3}", c.amplitude_deg),
                format!("{:.4}", c.omega_rad_s),
                format!("{:.4}", c.period_s),
                if c.stable { "yes".into() } else { "no".into() },
                footnote(&mut notes, note),
            ]);
        }
    }
    let method = records.first().map_or("", |r| r.method.as_str());
    let mut out = format!("{}  ({}-DOF, {method})\n", cf.name(), cf.dof_number());
    if let Some(n) = cf.time_note() {
        out.push_str(&format!("note: {n}\n"));
    }
    out.push_str(&table(
        &["alpha deg", "A deg", "Omega rad/s", "P s", "stable", "note"],
        &rows,
    ));
    out.push_str(&footnotes(&notes));
    for r in &records {
        if let (Some(reason), "error") = (&r.reason, r.status) {
            out.push_str(&format!("alpha = {} deg, error: {reason}\n", r.alpha_deg));
        } else if let Some(reason) = &r.reason {
            out.push_str(&format!("alpha = {} deg, no limit cycle: {reason}\n", r.alpha_deg));
        } else if r.origin_stable == Some(false) && r.roots.iter().all(|c| !c.stable) {
            out.push_str(&format!(
                "alpha = {} deg: the trim is unstable and no stable cycle was found: the motion diverges\n",
                r.alpha_deg
            ));
        }
    }
    report.text = out;
    Ok(report)
}

fn ratio(r: Option<wingrock_dynamics::ModeRatio>) -> Option<RatioRecord> {
    r.map(|m| RatioRecord {
        magnitude: m.magnitude,
        phase_deg: m.phase_rad.to_degrees(),
    })
}

fn verdict_label(v: Verdict) -> &'static str {
    match v {
        Verdict::LimitCycle => "limit_cycle",
        Verdict::Decays => "decays",
        Verdict::Diverges => "diverges",
        Verdict::Unresolved => "unresolved",
    }
}

/// Why a run has no settled verdict, in words; `None` when it settled with evidence.
fn simulate_note(m: &LimitCycleMeasurement) -> Option<String> {
    let at = format!("{} cycles, {:.1} s, {} steps", m.cycles, m.time, m.steps);
    Some(match m.stop {
        StopReason::MaxTime => {
            format!("run reached its time limit ({at}) before amplitude and period settled")
        }
        StopReason::MaxCycles => {
            format!("run ended after {at} before amplitude and period settled; raise --cycles")
        }
        StopReason::StepBudget => format!(
            "run used its work budget of integrator steps ({at}) before amplitude and period settled; raise --max-steps (or --max-total-steps)"
        ),
        StopReason::WallBudget => {
            format!("run used its wall-clock budget ({at}) before amplitude and period settled; raise --max-seconds")
        }
        StopReason::Stiff => format!(
            "stiff case: {STIFF_STEPS_MAX} consecutive integrator steps were limited by stability (h |lambda| > 3.25), not accuracy ({at}): a fast decaying mode is orders of magnitude faster than the motion, and the explicit integrator cannot resolve the motion in bounded work"
        ),
        _ if m.verdict == Verdict::Unresolved => {
            if m.period.is_some_and(|p| !(p.is_finite() && p > 0.0)) || m.period.is_none() {
                format!("no resolved period ({at})")
            } else {
                format!(
                    "the settled half-range amplitude is below the floor of {} rad (100 atol / settle_tol), where settling is no evidence of a cycle ({at})",
                    num(m.amplitude_floor)
                )
            }
        }
        _ => return None,
    })
}

/// Default `--max-total-steps`: the integrator steps of one whole `simulate` run, over all its
/// angles of attack. 10⁹ steps is about 5 minutes at ≈ 0.27 µs per step (release build); a
/// 10 000-point run of the reference case (≈ 6·10⁴ steps each, 84 s measured) fits in it,
/// while 10 000 points of cases that each use the per-point budget (10⁷) would take hours.
pub const DEFAULT_MAX_TOTAL_STEPS: u64 = 1_000_000_000;

/// Work limits of one `simulate` point, from the command line.
#[derive(Debug, Clone, Copy, Default)]
pub struct SimulateLimits {
    /// `--cycles`.
    pub cycles: Option<usize>,
    /// `--max-steps`.
    pub max_steps: Option<usize>,
    /// `--max-seconds`.
    pub max_seconds: Option<f64>,
    /// `--max-total-steps`.
    pub max_total_steps: Option<u64>,
}

/// `wingrock simulate`. A point that fails is a row with status "error" and its reason.
pub fn simulate(
    source: &CaseSource,
    alpha_deg: Option<f64>,
    phi0_deg: f64,
    limits: SimulateLimits,
    json: bool,
) -> Result<Report, Failure> {
    let cf = Roll::read(source, "simulate")?;
    if !(phi0_deg.is_finite() && phi0_deg.abs() < 90.0 && phi0_deg != 0.0) {
        return Err(Failure::flag(
            "--phi0-deg",
            format!(
                "invalid --phi0-deg = {}: expected a nonzero bank angle in (-90, 90) deg",
                num(phi0_deg)
            ),
        ));
    }
    let mut opts = SimOptions::default();
    if let Some(n) = limits.cycles {
        if n == 0 {
            return Err(Failure::flag(
                "--cycles",
                "invalid --cycles = 0: expected a positive number of cycles",
            ));
        }
        opts.max_cycles = n;
    }
    if let Some(n) = limits.max_steps {
        if n == 0 {
            return Err(Failure::flag(
                "--max-steps",
                "invalid --max-steps = 0: expected a positive number of integrator steps",
            ));
        }
        opts.max_steps = n;
    }
    if let Some(s) = limits.max_seconds {
        if !(s.is_finite() && s > 0.0 && s <= 1e9) {
            return Err(Failure::flag(
                "--max-seconds",
                format!(
                    "invalid --max-seconds = {}: expected a wall-clock budget in (0, 1e9] s",
                    num(s)
                ),
            ));
        }
        opts.max_wall = Some(Duration::from_secs_f64(s));
    }
    let total_budget = match limits.max_total_steps {
        Some(0) => {
            return Err(Failure::flag(
                "--max-total-steps",
                "invalid --max-total-steps = 0: expected a positive number of integrator steps",
            ));
        }
        Some(n) => n,
        None => DEFAULT_MAX_TOTAL_STEPS,
    };
    let mut total_used = 0u64;
    let alphas = match alpha_deg {
        Some(a) => vec![check_alpha("--alpha-deg", a).map_err(|e| Failure::flag("--alpha-deg", e.to_string()))?],
        None => cf.alphas_deg(),
    };
    let phi0 = phi0_deg.to_radians();
    let mut records = Vec::new();
    let mut report = Report {
        points: alphas.len(),
        ..Report::default()
    };
    for alpha_deg in alphas {
        // The run-wide budget streams the work: each point gets what is left of it, and once it
        // is spent the remaining points are error rows rather than an open-ended run.
        let left = total_budget.saturating_sub(total_used);
        let opts = SimOptions {
            max_steps: opts.max_steps.min(usize::try_from(left).unwrap_or(usize::MAX)),
            ..opts
        };
        let simulated = if left == 0 {
            Err(format!(
                "not simulated: the run's budget of {total_budget} integrator steps (--max-total-steps) is spent"
            ))
        } else {
            cf.simulate(alpha_deg, phi0, &opts)
        };
        let m: LimitCycleMeasurement = match simulated {
            Ok(m) => {
                total_used += m.steps as u64;
                m
            }
            Err(e) => {
                report.failed += 1;
                report
                    .first_error
                    .get_or_insert_with(|| format!("{}: alpha = {alpha_deg} deg: {e}", source.label));
                records.push(SimulateRecord {
                    alpha_deg,
                    dof: cf.dof_number(),
                    status: "error",
                    settled: false,
                    stop: None,
                    amplitude_deg: None,
                    amplitude1_deg: None,
                    period_s: None,
                    phi_mean_deg: None,
                    cycles: None,
                    time_s: None,
                    steps: None,
                    reason: Some(e),
                    beta_over_phi: None,
                    psi_over_phi: None,
                    note: None,
                });
                continue;
            }
        };
        records.push(SimulateRecord {
            alpha_deg,
            dof: cf.dof_number(),
            status: verdict_label(m.verdict),
            settled: m.settled,
            stop: Some(m.stop),
            // no complete cycle, no measured amplitude (a run stopped inside its first swing)
            amplitude_deg: Some(m.amplitude_peak.to_degrees()).filter(|_| m.cycles > 0),
            amplitude1_deg: Some(m.amplitude_first_harmonic.to_degrees()).filter(|_| m.cycles > 0),
            // a motion that decays to rest has no cycle whose period could be reported
            period_s: m.period.filter(|_| m.verdict != Verdict::Decays),
            phi_mean_deg: Some(m.phi_mean.to_degrees()),
            cycles: Some(m.cycles),
            time_s: Some(m.time),
            steps: Some(m.steps),
            reason: None,
            beta_over_phi: ratio(m.beta_over_phi),
            psi_over_phi: ratio(m.psi_over_phi),
            note: simulate_note(&m),
        });
    }
    if json {
        report.text = serde_json::to_string_pretty(&records)
            .map(|s| s + "\n")
            .map_err(|e| e.to_string())?;
        return Ok(report);
    }
    let mut notes = Vec::new();
    let rows: Vec<Vec<String>> = records
        .iter()
        .map(|r| {
            vec![
                format!("{:.2}", r.alpha_deg),
                r.status.to_string(),
                fmt_opt(r.amplitude_deg, 3),
                fmt_opt(r.amplitude1_deg, 3),
                fmt_opt(r.period_s, 4),
                r.cycles.map_or("-".into(), |c| c.to_string()),
                match (&r.beta_over_phi, &r.psi_over_phi) {
                    (Some(b), Some(p)) => footnote(
                        &mut notes,
                        format!(
                            "beta/phi = {:.3} at {:.1} deg, psi/phi = {:.3} at {:.1} deg",
                            b.magnitude, b.phase_deg, p.magnitude, p.phase_deg
                        ),
                    ),
                    _ => String::new(),
                },
            ]
        })
        .collect();
    let mut out = format!(
        "{}  ({}-DOF simulation, phi0 = {} deg)\n",
        cf.name(),
        cf.dof_number(),
        num(phi0_deg)
    );
    if let Some(n) = cf.time_note() {
        out.push_str(&format!("note: {n}\n"));
    }
    out.push_str(&table(
        &["alpha deg", "status", "A_peak deg", "A1 deg", "P s", "cycles", "modes"],
        &rows,
    ));
    out.push_str(&footnotes(&notes));
    for r in &records {
        if let Some(n) = &r.note {
            out.push_str(&format!("note (alpha = {} deg): {n}\n", r.alpha_deg));
        }
        if let Some(e) = &r.reason {
            out.push_str(&format!("alpha = {} deg, error: {e}\n", r.alpha_deg));
        }
    }
    report.text = out;
    Ok(report)
}
