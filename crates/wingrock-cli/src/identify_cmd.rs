//! `wingrock identify CASE [--alpha-deg A]... [--reduced-frequency K] [--out DIR] [--json]`: the
//! derivatives of Eqs. 2–3 identified from forced-roll cycles of the unsteady lattice at each α,
//! with the first-order limit cycle they predict, written as a derivative-table case that
//! `wingrock predict` and `wingrock sweep` run through the paper's theory unchanged. The table in
//! `--out DIR` is also the cache: a rerun of the same case, α and design reads it back.

use crate::unsteady_cmd::parse;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;
use wingrock_case::IdentifySource;
use wingrock_unsteady::{
    AverageConditionsCycle, CycleResponse, IdentifiedDerivatives, IterateEnd, IterateOptions, LagFit, LagSplit, Motion,
};

/// The forced-roll design at reference reduced frequency `k0`: three amplitudes at `k0` separate
/// the amplitude terms, one at `2 k0` the rate term (docs/unsteady.md, identification). The
/// default `k0` = 0.025 and `2 k0` bracket the representative rig's natural frequency
/// (k ≈ 0.03 at α = 25° for the 80° delta), and the faster point costs half a slow one.
fn design(k0: f64) -> Vec<(f64, f64)> {
    let d = |x: f64| x.to_radians();
    vec![(d(5.0), k0), (d(15.0), k0), (d(25.0), k0), (d(15.0), 2.0 * k0)]
}

/// The design's description for the output.
const DESIGN_TEXT: &str = "A = 5, 15, 25 deg at k0 and 15 deg at 2 k0";

/// The reason of an angle not started because the caller cancelled the sweep.
const CANCELLED: &str = "cancelled before it started";

/// The default reference reduced frequency of the design.
pub(crate) const DEFAULT_K0: f64 = 0.025;

/// Cycles run per design point; the first harmonic is taken from the last. The loop of the 80°
/// delta at α = 25° is periodic after one cycle: C_lp,eq of the second and third cycles agree
/// to four digits at A = 5° and at A = 25° (k = 0.025; docs/unsteady.md, identification), while
/// the first differs by 3 %.
const CYCLES: usize = 2;

/// The identification of one α: what the cache holds. It depends on the geometry, lattice,
/// wake settings, α and design only, never on the rig, which enters the theory afterwards.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Identified {
    key: String,
    alpha_deg: f64,
    derivatives: IdentifiedDerivatives,
    /// The attached twins of the design's cycles (leading-edge separation off), from which the
    /// lag candidates are fitted, or why there are none. An entry written before the lag
    /// candidates has neither: the twins alone are then run and the entry rewritten, since the
    /// separated cycles it holds are unchanged.
    #[serde(default)]
    attached: Option<Vec<CycleResponse>>,
    #[serde(default)]
    attached_note: Option<String>,
    /// The lattice's reference area and span in the case's units (for the written table).
    reference_area: f64,
    reference_span: f64,
}

/// One α of the result.
#[derive(Debug, Clone, Serialize)]
struct Row {
    alpha_deg: f64,
    #[serde(rename = "Cl_beta")]
    cl_beta: f64,
    #[serde(rename = "Cl_p0")]
    cl_p0: f64,
    #[serde(rename = "Cl_pbeta")]
    cl_pbeta: f64,
    #[serde(rename = "Cl_pp")]
    cl_pp: f64,
    damping_residual: f64,
    stiffness_residual: f64,
    /// The first-order cycle of the identified model on the case's rig (null without `[mass]`,
    /// speed and density, or without a restoring stiffness).
    theory_amplitude_deg: Option<f64>,
    theory_period_s: Option<f64>,
    theory_stable: Option<bool>,
    /// Why no theory cycle is given.
    theory_note: Option<String>,
    /// The second reduced-order candidate: Nayfeh, Elzebda & Mook's polynomial
    /// $C_l = a_1\phi + a_2\phi' + a_3\phi^3 + a_4\phi^2\phi' + a_5\phi\phi'^2$ ($\phi' = pc_r/V$)
    /// fitted to the same cycles, and its RMS misfit in C_l.
    polynomial_a: [f64; 5],
    polynomial_residual: f64,
    /// The polynomial's cycle on the rig by quadrature averaging (`wingrock_solver::predict_roll`);
    /// null with its reason in `polynomial_note` when it has none.
    polynomial_amplitude_deg: Option<f64>,
    polynomial_period_s: Option<f64>,
    polynomial_stable: Option<bool>,
    polynomial_note: Option<String>,
    /// The third candidate, a first-order lag (the Goman-Khrabrov form,
    /// `wingrock_unsteady::lag`), fitted to the same cycles and their attached twins: on the
    /// vortex increment over the attached lattice, and on the whole moment.
    lag_vortex: LagRow,
    lag_total: LagRow,
    /// `--at-iterate`: the paper's outer iteration with Eqs. 2-3 re-identified at each iterate's
    /// own amplitude and frequency (`wingrock_unsteady::average_conditions`).
    #[serde(skip_serializing_if = "Option::is_none")]
    average_conditions: Option<IterateRow>,
    #[serde(skip)]
    reference_area: f64,
    #[serde(skip)]
    reference_span: f64,
}

/// One lag candidate of a row: the fit (null with the reason in `note` when refused) and its
/// first-harmonic cycle on the rig.
#[derive(Debug, Clone, Serialize)]
struct LagRow {
    fit: Option<LagFit>,
    amplitude_deg: Option<f64>,
    period_s: Option<f64>,
    stable: Option<bool>,
    note: Option<String>,
}

/// The cache file: one entry per identified α, each with its own key, so that a rerun with more
/// angles, another rig or other sweep keys recomputes only what changed.
#[derive(Debug, Default, Serialize, Deserialize)]
struct Stored {
    entries: Vec<Identified>,
    /// The free-to-roll confirmations of `[sweep] free_roll = true`, keyed on their own.
    #[serde(default)]
    free_roll: Vec<StoredFreeRoll>,
    /// The average-conditions iterations of `--at-iterate`, keyed on the identification's key,
    /// the rig, the start and the iteration settings.
    #[serde(default)]
    average_conditions: Vec<StoredIterate>,
}

/// One cached average-conditions iteration.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct StoredIterate {
    key: String,
    result: AverageConditionsCycle,
}

/// FNV-1a, 64 bit: a stable hash of the case text and the design (std's hasher is not stable
/// across Rust releases).
fn fnv(parts: &[&[u8]]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for p in parts {
        for &b in *p {
            h ^= b as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        h ^= 0xff;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// The cache key of one α: the built geometry, lattice and wake options (their `Debug` text, in
/// which every number prints to round-trip precision), α, the design and the program version.
fn key_of(setup: &crate::unsteady_cmd::Setup, alpha_deg: f64, k0: f64) -> String {
    let l = &setup.lattice;
    let text = format!(
        "{:?}|{:?}|{:?}|alpha={alpha_deg:?}|k0={k0:?}|design={:?}|cycles={CYCLES}|fits=eq3+polynomial|v{}",
        l.lattice(),
        l.options(),
        l.alpha(),
        design(k0),
        env!("CARGO_PKG_VERSION")
    );
    fnv(&[text.as_bytes()])
}

/// Check the α list and `k0`.
fn check(alphas: &[f64], k0: f64) -> Result<(), String> {
    if !(k0.is_finite() && k0 > 0.0 && k0 <= 1.0) {
        return Err(format!(
            "invalid --reduced-frequency = {k0}: expected k = Omega b / 2V in (0, 1] (the design also runs 2 k)"
        ));
    }
    for &a in alphas {
        if !(a.is_finite() && a > 0.0 && a < 89.0) {
            return Err(format!(
                "invalid alpha_deg = {a}: expected an angle in deg within (0, 89)"
            ));
        }
    }
    Ok(())
}

/// The identification at every α: from the cache in `out_dir` where an entry's key matches,
/// otherwise computed (parallel over α, and over the design inside) and written back. Returns
/// the rows with the theory on the case's rig, and the angles that failed with their reasons.
fn identified_rows(
    case: &Path,
    text: &str,
    alphas: &[f64],
    k0: f64,
    out_dir: Option<&Path>,
    observer: &dyn wingrock_sweep::Progress,
) -> Result<(Vec<Row>, Vec<(f64, String)>), String> {
    let at = |e: String| format!("{}: {e}", case.display());
    check(alphas, k0).map_err(at)?;
    let cache_path = out_dir.map(|d| d.join("identified.json"));
    let mut stored = read_stored(cache_path.as_deref());
    let results: Vec<Result<(Row, Option<Identified>), String>> = alphas
        .par_iter()
        .map(|&a| {
            if observer.cancelled() {
                return Err(CANCELLED.to_string());
            }
            let r = crate::case::with_case_dir(case, || {
                let (setup, rig) = setup_at(text, a, observer)?;
                let key = key_of(&setup, a, k0);
                let hit = stored.entries.iter().find(|e| e.key == key).cloned();
                let (id, fresh) = match hit {
                    Some(e) if e.attached.is_some() || e.attached_note.is_some() => (e, false),
                    // an entry from before the lag candidate: only the attached cycles run
                    Some(e) => (with_lag(&setup, e)?, true),
                    None => (with_lag(&setup, identify_one(&setup, a, k0, key)?)?, true),
                };
                let row = theory_row(&setup, rig, &id);
                Ok((row, fresh.then_some(id)))
            });
            observer.advance(1);
            r
        })
        .collect();
    // one α that fails (a wake blow-up in one forced roll, say) is a failed point with its
    // reason, never the end of the others: they are computed, cached and reported
    let mut rows = Vec::with_capacity(alphas.len());
    let mut fresh = Vec::new();
    let mut failed = Vec::new();
    for (r, &a) in results.into_iter().zip(alphas) {
        match r {
            Ok((row, id)) => {
                rows.push(row);
                fresh.extend(id);
            }
            Err(e) => failed.push((a, e)),
        }
    }
    let cached = rows.len() - fresh.len();
    if let Some(p) = cache_path {
        if !fresh.is_empty() {
            stored.entries.retain(|e| fresh.iter().all(|f| f.key != e.key));
            stored.entries.extend(fresh);
            write_stored(&p, &stored)?;
        }
        if cached > 0 {
            eprintln!(
                "note: {cached} of {} angles read from the cache {}",
                alphas.len(),
                p.display()
            );
        }
    }
    if let (true, Some((a, e))) = (rows.is_empty(), failed.first()) {
        return Err(at(format!(
            "no angle of attack could be identified; the first, {a} deg: {e}"
        )));
    }
    Ok((rows, failed))
}

/// The failed angles as JSON objects `{alpha_deg, status: "error", reason}`.
fn failed_json(failed: &[(f64, String)]) -> Vec<serde_json::Value> {
    failed
        .iter()
        .map(|(a, e)| serde_json::json!({"alpha_deg": a, "status": "error", "reason": e}))
        .collect()
}

/// The failed angles as text lines.
fn failed_text(failed: &[(f64, String)]) -> String {
    failed
        .iter()
        .map(|(a, e)| format!("  alpha {a:.2}: error: {e}\n"))
        .collect()
}

/// `identify --at-iterate[=START_DEG] [--spread H]`: where the average-conditions iteration
/// starts, and the relative spread of its local design.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AtIterate {
    /// Start amplitude, deg; `None`: the fixed design's first-order cycle, capped at 60 deg.
    pub start_deg: Option<f64>,
    /// Relative spread h of the local design, A(1 ± h) and k(1 + h); `None`: the library's 0.2.
    pub spread: Option<f64>,
}

/// Run the command; returns the text for stdout.
pub fn identify(
    case: &Path,
    alpha_flag: &[f64],
    k_flag: Option<f64>,
    out_dir: Option<&Path>,
    json: bool,
    at_iterate: Option<AtIterate>,
    observer: &dyn wingrock_sweep::Progress,
) -> Result<String, String> {
    let text = crate::case::read_case_text(case)?;
    let at = |e: String| format!("{}: {e}", case.display());
    let raw = IdentifySource::parse(&text).map_err(|e| at(e.to_string()))?;
    let alphas = raw.alphas_deg(alpha_flag).map_err(|e| at(e.to_string()))?;
    let k0 = k_flag.unwrap_or(DEFAULT_K0);
    if let Some(it) = at_iterate {
        if let Some(h) = it.spread.filter(|h| !(h.is_finite() && *h > 0.0 && *h < 0.5)) {
            return Err(at(format!(
                "invalid --spread = {h}: expected a relative design spread in (0, 0.5)"
            )));
        }
        let spread = iterate_options(it.spread).spread;
        let cap = 90.0 / (1.0 + spread);
        if let Some(a) = it.start_deg.filter(|a| !(a.is_finite() && *a > 0.0 && *a <= cap)) {
            return Err(at(format!(
                "invalid --at-iterate = {a}: expected a start amplitude in deg within (0, {cap}] (the design rolls to {} times it)",
                1.0 + spread
            )));
        }
    }
    let (mut rows, failed) = identified_rows(case, &text, &alphas, k0, out_dir, observer)?;
    if let Some(it) = at_iterate {
        iterate_rows(case, &text, &mut rows, k0, it, out_dir, observer)?;
    }
    if let Some(dir) = out_dir {
        let p = dir.join("identified.toml");
        let t = table_case(&raw, &rows, case)?;
        std::fs::write(&p, t).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    if json {
        let mut v: Vec<serde_json::Value> = rows
            .iter()
            .map(serde_json::to_value)
            .collect::<Result<_, _>>()
            .map_err(|e| format!("json: {e}"))?;
        v.extend(failed_json(&failed));
        return serde_json::to_string(&v)
            .map(|s| s + "\n")
            .map_err(|e| format!("json: {e}"));
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: Eqs. 2-3 identified from forced-roll cycles (k0 = {k0}: {DESIGN_TEXT})",
        raw.name.as_deref().unwrap_or("unsteady case")
    );
    s.push_str(&rows_table(&rows));
    if let Some(it) = at_iterate {
        s.push_str(&iterate_table(&rows, it.spread));
    }
    s.push_str(&failed_text(&failed));
    Ok(s)
}

/// `--at-iterate` for one α: where the iteration started, what each iterate measured, and the
/// cycle it converged on (null, with the reason in `end` and `note`, when it did not).
#[derive(Debug, Clone, Serialize)]
struct IterateRow {
    /// `{reason, ...}` of `IterateEnd`, or `{reason: "error", message}` when a forced roll failed.
    end: serde_json::Value,
    start_amplitude_deg: Option<f64>,
    iterates: Vec<IterateBrief>,
    amplitude_deg: Option<f64>,
    period_s: Option<f64>,
    stable: Option<bool>,
    /// The derivatives identified at the last iterate, with the damping fit's residual.
    #[serde(rename = "Cl_beta")]
    cl_beta: Option<f64>,
    #[serde(rename = "Cl_p0")]
    cl_p0: Option<f64>,
    #[serde(rename = "Cl_pbeta")]
    cl_pbeta: Option<f64>,
    #[serde(rename = "Cl_pp")]
    cl_pp: Option<f64>,
    damping_residual: Option<f64>,
    note: Option<String>,
}

/// One iterate: its forced roll and the centre cycle's equivalent derivatives.
#[derive(Debug, Clone, Serialize)]
struct IterateBrief {
    amplitude_deg: f64,
    reduced_frequency: f64,
    /// In-phase (per rad of β) and quadrature (per unit p̄) parts of the centre cycle.
    #[serde(rename = "Cl_beta_eq")]
    cl_beta_eq: f64,
    #[serde(rename = "Cl_p_eq")]
    cl_p_eq: f64,
    next_amplitude_deg: Option<f64>,
}

/// The largest start of the average-conditions iteration, deg. Where the fixed design's
/// first-order amplitude is larger (beyond 90 deg above α = 15 deg on the 80° delta) the
/// iteration starts here: a forced roll much beyond it puts the leeward leading edge past 90 deg
/// of effective sweep and has blown the wake up in free roll (docs/unsteady.md, section 7).
const ITERATE_START_CAP_DEG: f64 = 60.0;

/// The iteration's settings: the library defaults (spread 0.2, 1 % tolerance, eight iterates),
/// with the identification's cycles per run and the caller's spread where given.
fn iterate_options(spread: Option<f64>) -> IterateOptions {
    let d = IterateOptions::default();
    IterateOptions {
        cycles: CYCLES,
        spread: spread.unwrap_or(d.spread),
        ..d
    }
}

/// Run (or read back) the average-conditions iteration at every row whose case has a rig,
/// starting from `start_deg` or the fixed design's first-order cycle; parallel over α.
fn iterate_rows(
    case: &Path,
    text: &str,
    rows: &mut [Row],
    k0: f64,
    at_iterate: AtIterate,
    out_dir: Option<&Path>,
    observer: &dyn wingrock_sweep::Progress,
) -> Result<(), String> {
    let cache_path = out_dir.map(|d| d.join("identified.json"));
    let stored = read_stored(cache_path.as_deref());
    let opts = iterate_options(at_iterate.spread);
    let start_deg = at_iterate.start_deg;
    // a row whose iteration did not run: why, as `end` = {reason: "not_run"} and the note
    let empty = |note: String| IterateRow {
        end: serde_json::json!({"reason": "not_run"}),
        start_amplitude_deg: None,
        iterates: Vec::new(),
        amplitude_deg: None,
        period_s: None,
        stable: None,
        cl_beta: None,
        cl_p0: None,
        cl_pbeta: None,
        cl_pp: None,
        damping_residual: None,
        note: Some(note),
    };
    let done: Vec<Result<(IterateRow, Option<StoredIterate>), String>> = rows
        .par_iter()
        .map(|row| {
            if observer.cancelled() {
                return Ok((empty(CANCELLED.into()), None));
            }
            let r = crate::case::with_case_dir(case, || {
                let (setup, rig) = setup_at(text, row.alpha_deg, observer)?;
                let c1 = match (&setup.motion, rig) {
                    (Motion::FreeRoll(f), true) => f.c1,
                    _ => return Ok((empty("no iteration: the case has no rig".into()), None)),
                };
                // the start: the fixed design's first-order cycle, capped at ITERATE_START_CAP_DEG
                let Some(a0) = start_deg
                    .or(row.theory_amplitude_deg.map(|a| a.min(ITERATE_START_CAP_DEG)))
                    .map(f64::to_radians)
                else {
                    return Ok((
                        empty("no iteration: the fixed design finds no cycle to start from".into()),
                        None,
                    ));
                };
                let alpha = row.alpha_deg.to_radians();
                let (_, b_ref, _) = setup.lattice.lattice().reference();
                let k_start = 0.5 * b_ref * (-c1 * row.cl_beta * alpha.sin()).sqrt();
                if !(k_start.is_finite() && k_start > 0.0) {
                    return Ok((
                        empty("no iteration: the fixed design's Cl_beta does not restore (no start frequency)".into()),
                        None,
                    ));
                }
                let key = fnv(&[format!(
                    "{}|c1={c1:?}|start=({a0:?},{k_start:?})|{opts:?}|v{}",
                    key_of(&setup, row.alpha_deg, k0),
                    env!("CARGO_PKG_VERSION")
                )
                .as_bytes()]);
                let (result, fresh) = match stored.average_conditions.iter().find(|e| e.key == key) {
                    Some(e) => (e.result.clone(), false),
                    None => (
                        match setup.lattice.iterate_average_conditions(c1, (a0, k_start), &opts) {
                            Ok(r) => r,
                            // a forced roll that fails (a wake blow-up at a large iterate) ends
                            // this α's iteration with the reason, never the others'
                            Err(e) => {
                                let mut row = empty(format!("the iteration stopped: {e}"));
                                row.end = serde_json::json!({"reason": "error", "message": e.to_string()});
                                row.start_amplitude_deg = Some(a0.to_degrees());
                                return Ok((row, None));
                            }
                        },
                        true,
                    ),
                };
                let brief = result
                    .iterates
                    .iter()
                    .map(|it| {
                        let c = it.derivatives.design.first();
                        IterateBrief {
                            amplitude_deg: it.amplitude.to_degrees(),
                            reduced_frequency: it.reduced_frequency,
                            cl_beta_eq: c.map_or(f64::NAN, |c| c.cl_beta_equivalent),
                            cl_p_eq: c.map_or(f64::NAN, |c| c.cl_p_equivalent),
                            next_amplitude_deg: it.next.and_then(|n| n.amplitude).map(f64::to_degrees),
                        }
                    })
                    .collect();
                let last = result.iterates.last().map(|it| &it.derivatives);
                let note = match result.end {
                    IterateEnd::Converged => None,
                    IterateEnd::NoRestoringStiffness => {
                        Some("no cycle: the stiffness at the last iterate does not restore".into())
                    }
                    IterateEnd::NoCycle => Some("no cycle: the damping re-identified at the last iterate has no positive zero".into()),
                    IterateEnd::AmplitudeBeyondLimit { amplitude } => Some(format!(
                        "no bounded cycle: the next amplitude, {:.0} deg, is beyond {:.0} deg (its design would roll past 90 deg)",
                        amplitude.to_degrees(),
                        90.0 / (1.0 + opts.spread)
                    )),
                    IterateEnd::MaxIterations { amplitude_change } => Some(format!(
                        "not converged in {} iterates (last amplitude change {:.1} %)",
                        opts.max_iterations,
                        100.0 * amplitude_change
                    )),
                };
                let out = IterateRow {
                    end: serde_json::to_value(result.end).unwrap_or_default(),
                    start_amplitude_deg: Some(a0.to_degrees()),
                    iterates: brief,
                    amplitude_deg: result.cycle.and_then(|c| c.amplitude).map(f64::to_degrees),
                    period_s: result
                        .cycle
                        .and_then(|c| setup.time_unit_s.map(|u| 2.0 * std::f64::consts::PI / c.omega * u)),
                    stable: result.cycle.map(|c| c.stable),
                    cl_beta: last.map(|d| d.cl_beta),
                    cl_p0: last.map(|d| d.cl_p0),
                    cl_pbeta: last.map(|d| d.cl_pbeta),
                    cl_pp: last.map(|d| d.cl_pp),
                    damping_residual: last.map(|d| d.damping_residual),
                    note,
                };
                Ok((out, fresh.then_some(StoredIterate { key, result })))
            });
            observer.advance(1);
            r
        })
        .collect();
    let mut fresh = Vec::new();
    let mut first_error = None;
    for (row, r) in rows.iter_mut().zip(done) {
        match r {
            Ok((it, st)) => {
                row.average_conditions = Some(it);
                fresh.extend(st);
            }
            Err(e) => {
                first_error.get_or_insert(e);
            }
        }
    }
    if let Some(p) = cache_path
        && !fresh.is_empty()
    {
        let mut stored = read_stored(Some(&p));
        stored
            .average_conditions
            .retain(|e| fresh.iter().all(|f| f.key != e.key));
        stored.average_conditions.extend(fresh);
        write_stored(&p, &stored)?;
    }
    match first_error {
        Some(e) => Err(format!("{}: {e}", case.display())),
        None => Ok(()),
    }
}

fn iterate_table(rows: &[Row], spread: Option<f64>) -> String {
    let mut s = String::new();
    let o = iterate_options(spread);
    let _ = writeln!(
        s,
        "average-conditions iteration (Eqs. 2-3 re-identified at each iterate (A, k) on A(1 +- {}), k(1 + {}); tolerance {} %):\n{:>7} {:>8} {:>4} {:>10} {:>9} {:>7} {:>9} {:>9} {:>9} {:>9}",
        o.spread,
        o.spread,
        100.0 * o.tolerance,
        "alpha",
        "start A",
        "its",
        "A deg",
        "P s",
        "stable",
        "Cl_p0",
        "Cl_pbeta",
        "Cl_pp",
        "resid"
    );
    let f = |v: Option<f64>, p: usize| v.map_or("-".to_string(), |x| format!("{x:.p$}"));
    for r in rows {
        let Some(it) = &r.average_conditions else { continue };
        let _ = writeln!(
            s,
            "{:>7.2} {:>8} {:>4} {:>10} {:>9} {:>7} {:>9} {:>9} {:>9} {:>9}",
            r.alpha_deg,
            f(it.start_amplitude_deg, 2),
            it.iterates.len(),
            f(it.amplitude_deg, 2),
            f(it.period_s, 3),
            it.stable.map_or("-", |b| if b { "yes" } else { "no" }),
            f(it.cl_p0, 4),
            f(it.cl_pbeta, 3),
            f(it.cl_pp, 2),
            it.damping_residual.map_or("-".to_string(), |x| format!("{x:.1e}")),
        );
    }
    for r in rows {
        if let Some(n) = r.average_conditions.as_ref().and_then(|i| i.note.as_ref()) {
            let _ = writeln!(s, "  alpha {:.2} (average conditions): {n}", r.alpha_deg);
        }
    }
    s
}

fn rows_table(rows: &[Row]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>10} {:>9} {:>7}",
        "alpha", "Cl_beta", "Cl_p0", "Cl_pbeta", "Cl_pp", "resid", "theory A", "P s", "stable"
    );
    for r in rows {
        let _ = writeln!(
            s,
            "{:>7.2} {:>9.4} {:>9.4} {:>9.3} {:>9.2} {:>9.1e} {:>10} {:>9} {:>7}",
            r.alpha_deg,
            r.cl_beta,
            r.cl_p0,
            r.cl_pbeta,
            r.cl_pp,
            r.damping_residual,
            r.theory_amplitude_deg.map_or("-".into(), |a| format!("{a:.2}")),
            r.theory_period_s.map_or("-".into(), |p| format!("{p:.3}")),
            r.theory_stable
                .map_or("-".into(), |b| if b { "yes" } else { "no" }.to_string()),
        );
    }
    let _ = writeln!(
        s,
        "polynomial candidate (Nayfeh-Elzebda-Mook form, phi' = p c_r/V):\n{:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>10} {:>9}",
        "alpha", "a1", "a2", "a3", "a4", "a5", "resid", "poly A", "P s"
    );
    for r in rows {
        let a = r.polynomial_a;
        let _ = writeln!(
            s,
            "{:>7.2} {:>9.4} {:>9.4} {:>9.4} {:>9.3} {:>9.3} {:>9.1e} {:>10} {:>9}",
            r.alpha_deg,
            a[0],
            a[1],
            a[2],
            a[3],
            a[4],
            r.polynomial_residual,
            r.polynomial_amplitude_deg.map_or("-".into(), |a| format!("{a:.2}")),
            r.polynomial_period_s.map_or("-".into(), |p| format!("{p:.3}")),
        );
    }
    for (title, pick) in [
        (
            "lag candidate on the vortex increment over the attached lattice (Goman-Khrabrov form, tau in c_r/V):",
            (|r: &Row| &r.lag_vortex) as fn(&Row) -> &LagRow,
        ),
        (
            "lag candidate on the whole moment (Goman-Khrabrov form, tau in c_r/V):",
            |r: &Row| &r.lag_total,
        ),
    ] {
        let _ = writeln!(
            s,
            "{title}\n{:>7} {:>9} {:>9} {:>7} {:>9} {:>9} {:>9} {:>10} {:>9}",
            "alpha", "Clb_att", "Clp_att", "tau", "K1", "K3", "resid", "lag A", "P s"
        );
        for r in rows {
            let l = pick(r);
            let Some(f) = &l.fit else { continue };
            let _ = writeln!(
                s,
                "{:>7.2} {:>9.4} {:>9.4} {:>7.3} {:>9.4} {:>9.3} {:>9.1e} {:>10} {:>9}",
                r.alpha_deg,
                f.cl_beta_attached,
                f.cl_p_attached,
                f.tau,
                f.k1,
                f.k3,
                f.damping_residual,
                l.amplitude_deg.map_or("-".into(), |a| format!("{a:.2}")),
                l.period_s.map_or("-".into(), |p| format!("{p:.3}")),
            );
        }
        for r in rows {
            if let Some(n) = &pick(r).note {
                let _ = writeln!(s, "  alpha {:.2} (lag): {n}", r.alpha_deg);
            }
        }
    }
    for r in rows.iter().filter(|r| r.polynomial_note.is_some()) {
        let _ = writeln!(
            s,
            "  alpha {:.2} (polynomial): {}",
            r.alpha_deg,
            r.polynomial_note.as_deref().unwrap_or("")
        );
    }
    for r in rows.iter().filter(|r| r.theory_note.is_some()) {
        let _ = writeln!(
            s,
            "  alpha {:.2}: {}",
            r.alpha_deg,
            r.theory_note.as_deref().unwrap_or("")
        );
    }
    s
}

/// The case at one α: the free-roll reading when the case has a rig (its inertia gives the
/// theory's C1), otherwise the impulsive one (identification only).
fn setup_at(
    text: &str,
    alpha_deg: f64,
    observer: &dyn wingrock_sweep::Progress,
) -> Result<(crate::unsteady_cmd::Setup, bool), String> {
    let (s, rig) = match parse(text, Some("free-roll"), Some(alpha_deg)) {
        Ok(s) => (s, true),
        Err(_) => (parse(text, Some("impulsive"), Some(alpha_deg))?, false),
    };
    Ok((with_cancel(s, observer), rig))
}

/// The setup's lattice with the observer's cancellation flag, so that a cancelled sweep or
/// identification stops inside the forced or free roll that is running, not after it.
fn with_cancel(
    mut setup: crate::unsteady_cmd::Setup,
    observer: &dyn wingrock_sweep::Progress,
) -> crate::unsteady_cmd::Setup {
    if let Some(flag) = observer.cancel_flag() {
        setup.lattice = setup.lattice.with_cancel(flag);
    }
    setup
}

fn identify_one(
    setup: &crate::unsteady_cmd::Setup,
    alpha_deg: f64,
    k0: f64,
    key: String,
) -> Result<Identified, String> {
    let l = &setup.lattice;
    let derivatives = l
        .identify(&design(k0), CYCLES)
        .map_err(|e| format!("identify at alpha {alpha_deg} deg: {e}"))?;
    let (s_ref, b_ref, _) = l.lattice().reference();
    let c_r = l.lattice().root_chord();
    Ok(Identified {
        key,
        alpha_deg,
        derivatives,
        attached: None,
        attached_note: None,
        reference_area: s_ref * c_r * c_r,
        reference_span: b_ref * c_r,
    })
}

/// Run the attached twins of an identification's separated cycles (the data of the lag
/// candidates); a refusal is kept as the entry's note, never an error of the α.
/// `id` with the attached twins of its design (the lag candidate's input), or the reason they
/// failed, which is kept with the entry; a cancelled run is no result and fails the α.
fn with_lag(setup: &crate::unsteady_cmd::Setup, mut id: Identified) -> Result<Identified, String> {
    match setup.lattice.attached_twins(&id.derivatives.design, CYCLES) {
        Ok(a) => {
            id.attached = Some(a);
            id.attached_note = None;
        }
        Err(e @ wingrock_unsteady::UnsteadyError::Cancelled { .. }) => return Err(format!("cancelled: {e}")),
        Err(e) => {
            id.attached = None;
            id.attached_note = Some(format!("no lag model: {e}"));
        }
    }
    Ok(id)
}

/// One lag candidate on the rig (`c1` and the time unit when the case has one).
fn lag_row(id: &Identified, split: LagSplit, b_ref: f64, rig: Option<(f64, Option<f64>)>) -> LagRow {
    let mut row = LagRow {
        fit: None,
        amplitude_deg: None,
        period_s: None,
        stable: None,
        note: id.attached_note.clone(),
    };
    let Some(att) = &id.attached else { return row };
    let alpha = id.alpha_deg.to_radians();
    let fit = match wingrock_unsteady::fit_lag(alpha, b_ref, &id.derivatives.design, att, split) {
        Ok(f) => f,
        Err(e) => {
            row.note = Some(format!("no lag model: {e}"));
            return row;
        }
    };
    row.fit = Some(fit);
    let Some((c1, unit)) = rig else {
        row.note = Some("no cycle: the case has no rig".into());
        return row;
    };
    match fit.cycle(c1, alpha, b_ref) {
        Some(c) => match c.amplitude {
            Some(a) => {
                row.amplitude_deg = Some(a.to_degrees());
                row.period_s = unit.map(|u| 2.0 * std::f64::consts::PI / c.omega * u);
                row.stable = Some(c.stable);
                if a > std::f64::consts::FRAC_PI_2 {
                    row.note = Some(format!(
                        "the lag model's amplitude {:.0} deg is beyond 90 deg: no bounded wing rock",
                        a.to_degrees()
                    ));
                }
            }
            None => row.note = Some("no limit cycle: the lag model's damping has no zero below 180 deg".into()),
        },
        None => row.note = Some("no limit cycle: the lag model's stiffness does not restore".into()),
    }
    row
}

fn theory_row(setup: &crate::unsteady_cmd::Setup, rig: bool, id: &Identified) -> Row {
    let d = &id.derivatives;
    let (_, b_ref, _) = setup.lattice.lattice().reference();
    let (mut amp, mut per, mut stable, mut note) = (None, None, None, None);
    match (&setup.motion, rig) {
        (Motion::FreeRoll(f), true) => match d.first_order_cycle(f.c1, id.alpha_deg.to_radians(), b_ref) {
            Some(c) => match c.amplitude {
                Some(a) => {
                    amp = Some(a.to_degrees());
                    per = setup.time_unit_s.map(|u| 2.0 * std::f64::consts::PI / c.omega * u);
                    stable = Some(c.stable);
                    if a > std::f64::consts::FRAC_PI_2 {
                        note = Some(format!(
                            "the first-order amplitude {:.0} deg is beyond 90 deg: no bounded wing rock (the wing rolls over), and far outside the design's 5-25 deg",
                            a.to_degrees()
                        ));
                    }
                }
                None => note = Some("no limit cycle: the equivalent damping has no positive zero".into()),
            },
            None => note = Some("no limit cycle: the identified Cl_beta does not restore (Omega^2 <= 0)".into()),
        },
        _ => note = Some("no theory cycle: the case has no [mass] Ixx, flight.speed and flight.density".into()),
    }
    let pf = &d.polynomial;
    let (mut p_amp, mut p_per, mut p_stable, mut p_note) = (None, None, None, None);
    match (&setup.motion, rig) {
        (Motion::FreeRoll(f), true) => {
            // φ'' = C1 C_l with time in c_r/V: the polynomial roll model of wingrock-dynamics
            let c1 = f.c1;
            let model = wingrock_dynamics::PolynomialRoll {
                phi: c1 * pf.a[0],
                phi_dot: c1 * pf.a[1],
                phi3: c1 * pf.a[2],
                absphi_phidot: 0.0,
                absphidot_phidot: 0.0,
                phi2_phidot: c1 * pf.a[3],
                phi_phidot2: c1 * pf.a[4],
            };
            match wingrock_solver::predict_roll(&model) {
                Ok(p) => match &p.outcome {
                    wingrock_solver::Outcome::LimitCycles(c) => {
                        let c = wingrock_solver::principal(c).unwrap_or(&c[0]);
                        p_amp = Some(c.amplitude.to_degrees());
                        p_per = setup.time_unit_s.map(|u| c.period * u);
                        p_stable = Some(c.stable);
                    }
                    wingrock_solver::Outcome::NoLimitCycle { reason } => {
                        p_note = Some(format!("no limit cycle: {reason}"))
                    }
                },
                Err(e) => p_note = Some(e.to_string()),
            }
        }
        _ => p_note = Some("no cycle: the case has no rig".into()),
    }
    let lag_rig = match (&setup.motion, rig) {
        (Motion::FreeRoll(f), true) => Some((f.c1, setup.time_unit_s)),
        _ => None,
    };
    Row {
        lag_vortex: lag_row(id, LagSplit::VortexIncrement, b_ref, lag_rig),
        lag_total: lag_row(id, LagSplit::TotalMoment, b_ref, lag_rig),
        polynomial_a: pf.a,
        polynomial_residual: pf.residual,
        polynomial_amplitude_deg: p_amp,
        polynomial_period_s: p_per,
        polynomial_stable: p_stable,
        polynomial_note: p_note,
        alpha_deg: id.alpha_deg,
        cl_beta: d.cl_beta,
        cl_p0: d.cl_p0,
        cl_pbeta: d.cl_pbeta,
        cl_pp: d.cl_pp,
        damping_residual: d.damping_residual,
        stiffness_residual: d.stiffness_residual,
        theory_amplitude_deg: amp,
        theory_period_s: per,
        theory_stable: stable,
        theory_note: note,
        average_conditions: None,
        reference_area: id.reference_area,
        reference_span: id.reference_span,
    }
}

/// The identified table as a case for `wingrock predict` and `wingrock sweep` (the user-data
/// derivative-table path), with the rig of the source case.
fn table_case(raw: &IdentifySource, rows: &[Row], case: &Path) -> Result<String, String> {
    let mut rows: Vec<&Row> = rows.iter().collect();
    rows.sort_by(|a, b| a.alpha_deg.total_cmp(&b.alpha_deg));
    // the reference values come with the identified rows: no lattice is built again for them
    let (area, span) = (rows[0].reference_area, rows[0].reference_span);
    let list = |f: &dyn Fn(&Row) -> f64| {
        format!(
            "[{}]",
            rows.iter()
                .map(|r| format!("{:e}", f(r)))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Derivatives of Eqs. 2-3 identified from forced-roll cycles of the unsteady lattice by\n# `wingrock identify {}` ({DESIGN_TEXT}, k0 per the run). Run it with `wingrock predict` or\n# `wingrock sweep`.",
        case.file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into_owned())
    );
    let _ = writeln!(
        s,
        "name = {:?}",
        format!("{} (identified)", raw.name.as_deref().unwrap_or("unsteady case"))
    );
    match &raw.units {
        Some(u) => {
            let _ = writeln!(s, "units = \"{u:?}\"");
        }
        None => {
            let _ = writeln!(
                s,
                "# the source case names no unit system: its numbers are copied as they are, read as SI\nunits = \"SI\""
            );
        }
    }
    let _ = writeln!(s, "[reference]\narea = {:e}\nspan = {:e}", area, span);
    if let Some(ixx) = raw.ixx {
        let _ = writeln!(s, "[mass]\nIxx = {ixx:e}");
    }
    let _ = writeln!(s, "[flight]");
    if let Some(v) = raw.speed {
        let _ = writeln!(s, "speed = {v:e}");
    }
    if let Some(r) = raw.density {
        let _ = writeln!(s, "density = {r:e}");
    }
    let _ = writeln!(s, "alpha_deg = {}", list(&|r| r.alpha_deg));
    let _ = writeln!(s, "[derivatives]\nalpha_deg = {}", list(&|r| r.alpha_deg));
    let _ = writeln!(s, "Cl_beta = {}", list(&|r| r.cl_beta));
    let _ = writeln!(s, "Cl_p0 = {}", list(&|r| r.cl_p0));
    let _ = writeln!(s, "Cl_pbeta = {}", list(&|r| r.cl_pbeta));
    let _ = writeln!(s, "Cl_pp = {}", list(&|r| r.cl_pp));
    let _ = writeln!(s, "[model]\ndof = 1");
    Ok(s)
}

/// The free-to-roll confirmation of one α (`[sweep] free_roll = true`): the lattice's own free
/// roll on the case's rig. `amplitude_deg` and `period_s` are given only for a settled limit
/// cycle; for a run that grew, decayed or did not settle, the last measured cycle is reported
/// under its own name, never as the answer.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct FreeRollRow {
    alpha_deg: f64,
    /// "limit_cycle", "decays", "diverges" (passed 90°), "unsettled" (budget spent) or "error".
    status: String,
    amplitude_deg: Option<f64>,
    period_s: Option<f64>,
    /// The last measured cycle when it is not a settled limit cycle.
    last_cycle_amplitude_deg: Option<f64>,
    last_cycle_period_s: Option<f64>,
    /// Relative amplitude change over the last measured cycle (> 0 growing).
    last_cycle_growth: Option<f64>,
    /// Free-roll time run, c_r / V.
    time: f64,
    /// Why the run stopped early (errors only).
    reason: Option<String>,
}

impl FreeRollRow {
    /// The row of a free roll at `alpha_deg` that produced nothing (yet): status "error".
    fn error(alpha_deg: f64, reason: Option<String>) -> Self {
        Self {
            alpha_deg,
            status: "error".into(),
            amplitude_deg: None,
            period_s: None,
            last_cycle_amplitude_deg: None,
            last_cycle_period_s: None,
            last_cycle_growth: None,
            time: 0.0,
            reason,
        }
    }
}

/// One cached free roll: its key (the built lattice and wake options, the motion with the rig's
/// inertia, release angle and budget, and the program version) and its row. A run that stopped
/// on a wake blow-up is cached too (it is deterministic); a case that did not parse is not.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct StoredFreeRoll {
    key: String,
    row: FreeRollRow,
}

fn free_roll_key(setup: &crate::unsteady_cmd::Setup) -> String {
    let l = &setup.lattice;
    let text = format!(
        "{:?}|{:?}|{:?}|{:?}|free-roll|verdict=trend1|v{}",
        l.lattice(),
        l.options(),
        l.alpha(),
        setup.motion,
        env!("CARGO_PKG_VERSION")
    );
    fnv(&[text.as_bytes()])
}

/// The free roll at one α, from `cache` when its key is there; the fresh entry otherwise.
fn free_roll_one(
    case: &Path,
    text: &str,
    alpha_deg: f64,
    cache: &[StoredFreeRoll],
    observer: &dyn wingrock_sweep::Progress,
) -> (FreeRollRow, Option<StoredFreeRoll>) {
    let mut row = FreeRollRow::error(alpha_deg, None);
    let setup = match crate::case::with_case_dir(case, || parse(text, Some("free-roll"), Some(alpha_deg))) {
        Ok(s) => with_cancel(s, observer),
        Err(e) => {
            row.reason = Some(e);
            return (row, None);
        }
    };
    let key = free_roll_key(&setup);
    if let Some(hit) = cache.iter().find(|c| c.key == key) {
        return (hit.row.clone(), None);
    }
    match setup.lattice.run(&setup.motion, 0.0, None) {
        Ok(out) => {
            row.status = crate::unsteady_cmd::status_name(out.status).into();
            row.time = out.history.time.last().copied().unwrap_or(0.0);
            if let Some(c) = out.cycle {
                let per = setup.time_unit_s.map(|u| c.period * u);
                if out.status == wingrock_unsteady::RunStatus::LimitCycle {
                    row.amplitude_deg = Some(c.amplitude.to_degrees());
                    row.period_s = per;
                } else {
                    row.last_cycle_amplitude_deg = Some(c.amplitude.to_degrees());
                    row.last_cycle_period_s = per;
                    row.last_cycle_growth = Some(c.amplitude_change);
                }
            }
        }
        // a cancelled run is no verdict: reported, never cached
        Err(e @ wingrock_unsteady::UnsteadyError::Cancelled { .. }) => {
            row.reason = Some(format!("cancelled: {e}"));
            return (row, None);
        }
        Err(e) => row.reason = Some(format!("free roll at alpha {alpha_deg} deg: {e}")),
    }
    (row.clone(), Some(StoredFreeRoll { key, row }))
}

/// `wingrock sweep` of a case with `[model] aero = "unsteady"`: per α the identification (from
/// the cache in `out` where it holds the α), the paper's theory on the identified table through
/// the ordinary sweep (so its keys, files and plots are those of any sweep), and with
/// `[sweep] free_roll = true` a free-to-roll run of the same lattice, added to each `--json`
/// object as `free_roll` and written to `free_roll.csv` with a plot of both amplitudes.
pub(crate) fn unsteady_sweep(
    path: &Path,
    text: &str,
    us: &wingrock_case::UnsteadySweep,
    out: Option<&Path>,
    json: bool,
    csv_out: bool,
    observer: Option<&dyn wingrock_sweep::Progress>,
) -> Result<crate::output::Report, String> {
    let at = |e: String| format!("{}: {e}", path.display());
    if let Some(dir) = out {
        crate::sweep_cmd::check_out_dir(dir)?;
    }
    let raw = IdentifySource::parse(text).map_err(|e| at(e.to_string()))?;
    // progress: one unit per identified angle and one per free roll; a bar on a terminal
    let bar;
    let observer = match observer {
        Some(o) => o,
        None => {
            bar = crate::sweep_cmd::progress()?;
            bar.as_ref()
        }
    };
    let n = us.alphas_deg.len() as u64;
    observer.set_total(n * (1 + us.free_roll as u64 + us.average_conditions as u64));
    let identified = identified_rows(path, text, &us.alphas_deg, DEFAULT_K0, out, observer);
    let (mut rows, failed) = match identified {
        Ok(r) => r,
        Err(e) => {
            observer.finish();
            return Err(e);
        }
    };
    if us.average_conditions
        && let Err(e) = iterate_rows(path, text, &mut rows, DEFAULT_K0, AtIterate::default(), out, observer)
    {
        observer.finish();
        return Err(e);
    }
    // the theory: the identified table through the ordinary sweep (and a file for a rerun)
    let table = table_case(&raw, &rows, path)?;
    if let Some(dir) = out {
        let p = dir.join("identified.toml");
        std::fs::write(&p, &table).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    let case =
        wingrock_case::SweepCase::parse(&table, "identified").map_err(|e| at(format!("the identified table: {e}")))?;
    // the theory on the table costs milliseconds: no progress of its own
    let result = wingrock_sweep::run(&case.spec, &wingrock_sweep::Silent).map_err(|e| {
        observer.finish();
        at(e.to_string())
    })?;
    let mut report = crate::sweep_cmd::finish(&path.display().to_string(), &case, &result, out, json, csv_out)?;
    // the angles whose identification failed: error points of the sweep
    report.points += failed.len();
    report.failed += failed.len();
    if report.first_error.is_none() {
        report.first_error = failed
            .first()
            .map(|(a, e)| format!("{}: alpha = {a} deg: {e}", path.display()));
    }
    if json && !failed.is_empty() {
        let mut v: serde_json::Value = serde_json::from_str(&report.text).map_err(|e| format!("json: {e}"))?;
        if let Some(arr) = v.as_array_mut() {
            arr.extend(failed_json(&failed));
        }
        report.text = serde_json::to_string_pretty(&v).map_err(|e| format!("json: {e}"))? + "\n";
    }
    let free = if us.free_roll {
        let free = free_rolls(path, text, &us.alphas_deg, out, observer);
        observer.finish();
        free?
    } else {
        observer.finish();
        Vec::new()
    };
    let near = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(1.0);
    // --json prints the point array; results.json holds it under "points"
    let attach = |v: &mut serde_json::Value| -> Result<(), String> {
        let points = if v.is_array() { Some(v) } else { v.get_mut("points") };
        for obj in points.and_then(|p| p.as_array_mut()).into_iter().flatten() {
            let a = obj["alpha_deg"].as_f64().unwrap_or(f64::NAN);
            if let Some(f) = free.iter().find(|f| near(f.alpha_deg, a)) {
                obj["free_roll"] = serde_json::to_value(f).map_err(|e| format!("json: {e}"))?;
            }
            let it = rows
                .iter()
                .find(|r| near(r.alpha_deg, a))
                .and_then(|r| r.average_conditions.as_ref());
            if let Some(it) = it {
                obj["average_conditions"] = serde_json::to_value(it).map_err(|e| format!("json: {e}"))?;
            }
        }
        Ok(())
    };
    if !us.free_roll && !us.average_conditions {
        if !json && !csv_out {
            report.text.push_str(&rows_table(&rows));
            report.text.push_str(&failed_text(&failed));
        }
        return Ok(report);
    }
    if json {
        let mut v: serde_json::Value = serde_json::from_str(&report.text).map_err(|e| format!("json: {e}"))?;
        attach(&mut v)?;
        report.text = serde_json::to_string_pretty(&v).map_err(|e| format!("json: {e}"))? + "\n";
    }
    if let Some(dir) = out {
        let p = dir.join("results.json");
        if let Ok(s) = std::fs::read_to_string(&p) {
            let mut v: serde_json::Value = serde_json::from_str(&s).map_err(|e| format!("json: {e}"))?;
            attach(&mut v)?;
            let s = serde_json::to_string_pretty(&v).map_err(|e| format!("json: {e}"))? + "\n";
            std::fs::write(&p, s).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
        }
        if us.free_roll {
            write_free_roll(dir, raw.name.as_deref().unwrap_or("unsteady sweep"), &rows, &free)?;
        }
    }
    if !json && !csv_out {
        report.text.push_str(&rows_table(&rows));
        if us.average_conditions {
            report.text.push_str(&iterate_table(&rows, None));
        }
        report.text.push_str(&failed_text(&failed));
        if us.free_roll {
            report.text.push_str(&free_roll_table(&free));
        }
    }
    Ok(report)
}

/// The free rolls at `alphas` (parallel), from the cache in `out/identified.json` where their
/// keys are there; the fresh ones are added to it.
fn free_rolls(
    path: &Path,
    text: &str,
    alphas: &[f64],
    out: Option<&Path>,
    observer: &dyn wingrock_sweep::Progress,
) -> Result<Vec<FreeRollRow>, String> {
    let cache_path = out.map(|d| d.join("identified.json"));
    let mut stored = read_stored(cache_path.as_deref());
    let runs: Vec<(FreeRollRow, Option<StoredFreeRoll>)> = alphas
        .par_iter()
        .map(|&a| {
            if observer.cancelled() {
                return (FreeRollRow::error(a, Some(CANCELLED.into())), None);
            }
            let r = free_roll_one(path, text, a, &stored.free_roll, observer);
            observer.advance(1);
            r
        })
        .collect();
    let fresh: Vec<StoredFreeRoll> = runs.iter().filter_map(|(_, f)| f.clone()).collect();
    let free: Vec<FreeRollRow> = runs.into_iter().map(|(r, _)| r).collect();
    if let Some(p) = &cache_path {
        if fresh.is_empty() {
            eprintln!("note: {} free rolls read from the cache {}", free.len(), p.display());
        } else {
            stored.free_roll.retain(|e| fresh.iter().all(|f| f.key != e.key));
            stored.free_roll.extend(fresh);
            write_stored(p, &stored)?;
        }
    }
    Ok(free)
}

/// The cache at `p`; empty when there is none (or it does not parse: a cache from another
/// program version is recomputed, never an error).
fn read_stored(p: Option<&Path>) -> Stored {
    p.and_then(|p| std::fs::read_to_string(p).ok())
        .and_then(|s| serde_json::from_str(&s).ok())
        .unwrap_or_default()
}

/// Write the cache to `p`, creating its directory.
fn write_stored(p: &Path, stored: &Stored) -> Result<(), String> {
    if let Some(dir) = p.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let js = serde_json::to_string_pretty(stored).map_err(|e| format!("json: {e}"))?;
    std::fs::write(p, js + "\n").map_err(|e| format!("cannot write {}: {e}", p.display()))
}

/// The marker of one share of a sharded unsteady sweep: the case it ran (text and path), beside
/// the share's `identified.json`.
#[derive(Debug, Serialize, Deserialize)]
pub(crate) struct UnsteadyShardFile {
    format: String,
    case_path: String,
    case_text: String,
}

const UNSTEADY_SHARD_FORMAT: &str = "wingrock unsteady sweep shard 1";

/// `wingrock sweep CASE --shard K/N --out DIR` for `[model] aero = "unsteady"`: the
/// identification (and, with `free_roll`, the free rolls) of this share's angles (every N-th α
/// from the K-th, the partition of `wingrock_sweep::Shard`) into the cache
/// `DIR/shard-K-of-N/identified.json`, and `DIR/shard-K-of-N.unsteady.json`, the case. `wingrock merge` joins the caches and runs the
/// sweep from them. An angle whose identification failed is not cached: the merge retries it.
pub(crate) fn unsteady_shard(
    path: &Path,
    text: &str,
    us: &wingrock_case::UnsteadySweep,
    shard: wingrock_sweep::Shard,
    out: &Path,
) -> Result<crate::output::Report, String> {
    crate::sweep_cmd::check_out_dir(out)?;
    // each share caches in its own subdirectory, so that the shares of a job array can share
    // one --out directory without writing the same file
    let stem = format!("shard-{}-of-{}", shard.index(), shard.count());
    let cache_dir = out.join(&stem);
    std::fs::create_dir_all(&cache_dir).map_err(|e| format!("cannot create {}: {e}", cache_dir.display()))?;
    let owned: Vec<f64> = us
        .alphas_deg
        .iter()
        .enumerate()
        .filter(|(i, _)| shard.owns(*i))
        .map(|(_, &a)| a)
        .collect();
    let mut failed = Vec::new();
    if !owned.is_empty() {
        let (mut rows, f) = identified_rows(
            path,
            text,
            &owned,
            DEFAULT_K0,
            Some(&cache_dir),
            &wingrock_sweep::Silent,
        )?;
        failed = f;
        if us.average_conditions {
            iterate_rows(
                path,
                text,
                &mut rows,
                DEFAULT_K0,
                AtIterate::default(),
                Some(&cache_dir),
                &wingrock_sweep::Silent,
            )?;
        }
        if us.free_roll {
            free_rolls(path, text, &owned, Some(&cache_dir), &wingrock_sweep::Silent)?;
        }
    }
    let file = UnsteadyShardFile {
        format: UNSTEADY_SHARD_FORMAT.into(),
        case_path: std::path::absolute(path)
            .unwrap_or_else(|_| path.to_path_buf())
            .display()
            .to_string(),
        case_text: text.to_string(),
    };
    let p = out.join(format!("{stem}.unsteady.json"));
    let js = serde_json::to_string_pretty(&file).map_err(|e| format!("json: {e}"))?;
    std::fs::write(&p, js + "\n").map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    let mut report = crate::output::Report {
        text: format!(
            "shard {}/{}: {} of {} angles into {} ({} failed; `wingrock merge` joins the shares)\n",
            shard.index(),
            shard.count(),
            owned.len(),
            us.alphas_deg.len(),
            out.display(),
            failed.len()
        ),
        ..Default::default()
    };
    report.points = owned.len();
    report.failed = failed.len();
    Ok(report)
}

/// `wingrock merge DIR... --out DIR` of unsteady shares: every share's cache joined into
/// `OUT/identified.json`, then the unsteady sweep of the case, which reads every angle (and free
/// roll) from it: the outputs of the single run.
pub(crate) fn unsteady_merge(
    files: &[std::path::PathBuf],
    out: Option<&Path>,
    json: bool,
    csv_out: bool,
) -> Result<crate::output::Report, String> {
    let out =
        out.ok_or("expected --out DIR to merge the shares of an unsteady sweep (the joined cache is written there)")?;
    let mut shards = Vec::new();
    for f in files {
        let s = std::fs::read_to_string(f).map_err(|e| format!("cannot read {}: {e}", f.display()))?;
        let sf: UnsteadyShardFile =
            serde_json::from_str(&s).map_err(|e| format!("{}: not an unsteady shard file: {e}", f.display()))?;
        if sf.format != UNSTEADY_SHARD_FORMAT {
            return Err(format!(
                "{}: format \"{}\": expected \"{UNSTEADY_SHARD_FORMAT}\"",
                f.display(),
                sf.format
            ));
        }
        shards.push(sf);
    }
    if let Some(k) = shards.iter().position(|s| s.case_text != shards[0].case_text) {
        return Err(format!(
            "{} and {} come from different case files: expected the shards of one sweep",
            files[0].display(),
            files[k].display()
        ));
    }
    crate::sweep_cmd::check_out_dir(out)?;
    let mut joined = Stored::default();
    for f in files {
        let stem = f
            .file_name()
            .and_then(|n| n.to_str())
            .and_then(|n| n.strip_suffix(".unsteady.json"))
            .unwrap_or_default();
        let cache = f.with_file_name(stem).join("identified.json");
        let Ok(s) = std::fs::read_to_string(&cache) else {
            continue;
        };
        let st: Stored = serde_json::from_str(&s).map_err(|e| format!("{}: {e}", cache.display()))?;
        for e in st.entries {
            if joined.entries.iter().all(|j| j.key != e.key) {
                joined.entries.push(e);
            }
        }
        for e in st.free_roll {
            if joined.free_roll.iter().all(|j| j.key != e.key) {
                joined.free_roll.push(e);
            }
        }
        for e in st.average_conditions {
            if joined.average_conditions.iter().all(|j| j.key != e.key) {
                joined.average_conditions.push(e);
            }
        }
    }
    write_stored(&out.join("identified.json"), &joined)?;
    let path = std::path::PathBuf::from(&shards[0].case_path);
    let text = &shards[0].case_text;
    let us = wingrock_case::UnsteadySweep::detect(text)
        .map_err(|e| format!("{}: {e}", path.display()))?
        .ok_or_else(|| format!("{}: not an unsteady sweep case", path.display()))?;
    unsteady_sweep(&path, text, &us, Some(out), json, csv_out, None)
}

fn free_roll_table(free: &[FreeRollRow]) -> String {
    let mut s = String::from("free to roll (the lattice's own motion on the rig):\n");
    let _ = writeln!(
        s,
        "{:>7} {:>12} {:>8} {:>8} {:>16} {:>10}",
        "alpha", "status", "A deg", "P s", "last A deg, P s", "growth"
    );
    let f = |x: Option<f64>, p: usize| x.map_or("-".to_string(), |v| format!("{v:.p$}"));
    for r in free {
        let last = match (r.last_cycle_amplitude_deg, r.last_cycle_period_s) {
            (Some(a), Some(p)) => format!("{a:.1}, {p:.3}"),
            (Some(a), None) => format!("{a:.1}"),
            _ => "-".into(),
        };
        let _ = writeln!(
            s,
            "{:>7.2} {:>12} {:>8} {:>8} {:>16} {:>10}",
            r.alpha_deg,
            r.status,
            f(r.amplitude_deg, 2),
            f(r.period_s, 3),
            last,
            r.last_cycle_growth.map_or("-".into(), |g| format!("{g:+.3}"))
        );
    }
    for r in free.iter().filter(|r| r.reason.is_some()) {
        let _ = writeln!(s, "  alpha {:.2}: {}", r.alpha_deg, r.reason.as_deref().unwrap_or(""));
    }
    s
}

/// `free_roll.csv` and `amplitude_theory_vs_free_roll.svg` / `period_…svg`: the theory's
/// first-order cycle and the lattice's free roll on the same axes.
fn write_free_roll(dir: &Path, name: &str, rows: &[Row], free: &[FreeRollRow]) -> Result<(), String> {
    use crate::plots::{Chart, Curve, Stroke, chart};
    let mut csv = String::from(
        "alpha_deg,status,amplitude_deg,period_s,last_cycle_amplitude_deg,last_cycle_period_s,last_cycle_growth,time,theory_amplitude_deg,theory_period_s\n",
    );
    let o = |x: Option<f64>| x.map_or(String::new(), |v| format!("{v}"));
    for f in free {
        let t = rows.iter().find(|r| r.alpha_deg == f.alpha_deg);
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{}",
            f.alpha_deg,
            f.status,
            o(f.amplitude_deg),
            o(f.period_s),
            o(f.last_cycle_amplitude_deg),
            o(f.last_cycle_period_s),
            o(f.last_cycle_growth),
            f.time,
            o(t.and_then(|t| t.theory_amplitude_deg)),
            o(t.and_then(|t| t.theory_period_s))
        );
    }
    let p = dir.join("free_roll.csv");
    std::fs::write(&p, csv).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    for (file, title, y, theory, lattice, last) in [
        (
            "amplitude_theory_vs_free_roll.svg",
            "Wing-rock amplitude: theory on the identified derivatives and the lattice's free roll",
            "amplitude, deg",
            rows.iter()
                .map(|r| (r.alpha_deg, r.theory_amplitude_deg.unwrap_or(f64::NAN)))
                .collect::<Vec<_>>(),
            free.iter()
                .map(|f| (f.alpha_deg, f.amplitude_deg.unwrap_or(f64::NAN)))
                .collect::<Vec<_>>(),
            free.iter()
                .map(|f| (f.alpha_deg, f.last_cycle_amplitude_deg.unwrap_or(f64::NAN)))
                .collect::<Vec<_>>(),
        ),
        (
            "period_theory_vs_free_roll.svg",
            "Wing-rock period: theory on the identified derivatives and the lattice's free roll",
            "period, s",
            rows.iter()
                .map(|r| (r.alpha_deg, r.theory_period_s.unwrap_or(f64::NAN)))
                .collect(),
            free.iter()
                .map(|f| (f.alpha_deg, f.period_s.unwrap_or(f64::NAN)))
                .collect(),
            free.iter()
                .map(|f| (f.alpha_deg, f.last_cycle_period_s.unwrap_or(f64::NAN)))
                .collect(),
        ),
    ] {
        let curves = [
            Curve::new("theory (Eq. 9 on the identified Eqs. 2-3)", theory, Stroke::Solid, 0),
            Curve::new("free roll: settled limit cycle", lattice, Stroke::Filled, 1),
            Curve::new(
                "free roll: last cycle of a run that grew, decayed or did not settle",
                last,
                Stroke::Filled,
                7,
            ),
        ];
        let svg = chart(
            &Chart {
                title,
                x_label: "angle of attack, deg",
                y_label: y,
                y_zero: true,
                x_zero: false,
                subtitle: name,
                headroom: 0.25,
                empty_note: "no cycle from the theory or the free roll",
            },
            &curves,
        )?;
        let p = dir.join(file);
        std::fs::write(&p, svg).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    Ok(())
}
