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
use wingrock_unsteady::{IdentifiedDerivatives, Motion};

/// The forced-roll design at reference reduced frequency `k0`: three amplitudes at `k0` separate
/// the amplitude terms, one at `k0/2` the rate term (docs/unsteady.md, identification).
fn design(k0: f64) -> Vec<(f64, f64)> {
    let d = |x: f64| x.to_radians();
    vec![(d(5.0), k0), (d(15.0), k0), (d(25.0), k0), (d(15.0), 0.5 * k0)]
}

/// Cycles run per design point; the first harmonic is taken from the last (the loop is periodic
/// to 1e-3 after one, docs/validation/unsteady.md §5).
const CYCLES: usize = 3;

/// One α of the result.
#[derive(Debug, Clone, Serialize, Deserialize)]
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
    /// The lattice's reference area and span in the case's units (for the written table).
    reference_area: f64,
    reference_span: f64,
}

#[derive(Debug, Serialize, Deserialize)]
struct Stored {
    key: String,
    reduced_frequency: f64,
    rows: Vec<Row>,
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

/// Run the command; returns the text for stdout.
pub fn identify(
    case: &Path,
    alpha_flag: &[f64],
    k_flag: Option<f64>,
    out_dir: Option<&Path>,
    json: bool,
) -> Result<String, String> {
    let text = crate::case::read_case_text(case)?;
    let at = |e: String| format!("{}: {e}", case.display());
    let raw = IdentifySource::parse(&text).map_err(|e| at(e.to_string()))?;
    let alphas = raw.alphas_deg(alpha_flag).map_err(|e| at(e.to_string()))?;
    let k0 = k_flag.unwrap_or(0.025);
    if !(k0.is_finite() && k0 > 0.0 && k0 <= 2.0) {
        return Err(format!(
            "invalid --reduced-frequency = {k0}: expected k = Omega b / 2V in (0, 2]"
        ));
    }
    for &a in &alphas {
        if !(a.is_finite() && a > 0.0 && a < 89.0) {
            return Err(at(format!(
                "invalid alpha_deg = {a}: expected an angle in deg within (0, 89)"
            )));
        }
    }
    let key_text = format!("{alphas:?} k0={k0} cycles={CYCLES} v{}", env!("CARGO_PKG_VERSION"));
    let key = fnv(&[text.as_bytes(), key_text.as_bytes()]);
    let cached = out_dir
        .map(|d| d.join("identified.json"))
        .and_then(|p| std::fs::read_to_string(p).ok())
        .and_then(|s| serde_json::from_str::<Stored>(&s).ok())
        .filter(|s| s.key == key);
    let from_cache = cached.is_some();
    let rows = match cached {
        Some(s) => s.rows,
        None => {
            // each α is an independent set of runs: parallel over α, and over the design inside
            let results: Vec<Result<Row, String>> = alphas
                .par_iter()
                .map(|&a| crate::case::with_case_dir(case, || one_alpha(&text, a, k0)))
                .collect();
            results.into_iter().collect::<Result<Vec<_>, _>>().map_err(at)?
        }
    };
    if let Some(dir) = out_dir {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let stored = Stored {
            key: key.clone(),
            reduced_frequency: k0,
            rows: rows.clone(),
        };
        let js = serde_json::to_string_pretty(&stored).map_err(|e| format!("json: {e}"))?;
        let p = dir.join("identified.json");
        std::fs::write(&p, js + "\n").map_err(|e| format!("cannot write {}: {e}", p.display()))?;
        let p = dir.join("identified.toml");
        let t = table_case(&raw, &rows, &key, case)?;
        std::fs::write(&p, t).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    if from_cache {
        eprintln!(
            "note: read from the cache {} (key {key})",
            out_dir.map_or(String::new(), |d| d.join("identified.json").display().to_string())
        );
    }
    if json {
        return serde_json::to_string(&rows)
            .map(|s| s + "\n")
            .map_err(|e| format!("json: {e}"));
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: Eqs. 2-3 identified from forced-roll cycles (k0 = {k0}: A = 5, 15, 25 deg at k0 and 15 deg at k0/2)",
        raw.name.as_deref().unwrap_or("unsteady case")
    );
    let _ = writeln!(
        s,
        "{:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>10} {:>9} {:>7}",
        "alpha", "Cl_beta", "Cl_p0", "Cl_pbeta", "Cl_pp", "resid", "theory A", "P s", "stable"
    );
    for r in &rows {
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
    for r in rows.iter().filter(|r| r.theory_note.is_some()) {
        let _ = writeln!(
            s,
            "  alpha {:.2}: {}",
            r.alpha_deg,
            r.theory_note.as_deref().unwrap_or("")
        );
    }
    Ok(s)
}

fn one_alpha(text: &str, alpha_deg: f64, k0: f64) -> Result<Row, String> {
    // the free-roll reading gives the rig's inertia when the case has one; otherwise identify only
    let (setup, rig) = match parse(text, Some("free-roll"), Some(alpha_deg)) {
        Ok(s) => (s, true),
        Err(_) => (parse(text, Some("impulsive"), Some(alpha_deg))?, false),
    };
    let l = &setup.lattice;
    let id: IdentifiedDerivatives = l
        .identify(&design(k0), CYCLES)
        .map_err(|e| format!("identify at alpha {alpha_deg} deg: {e}"))?;
    let (s_ref, b_ref, _) = l.lattice().reference();
    let c_r = l.lattice().root_chord();
    let time_unit_s = setup.time_unit_s;
    let (mut amp, mut per, mut stable, mut note) = (None, None, None, None);
    match (&setup.motion, rig) {
        (Motion::FreeRoll(f), true) => match id.first_order_cycle(f.c1, alpha_deg.to_radians(), b_ref) {
            Some(c) => match c.amplitude {
                Some(a) => {
                    amp = Some(a.to_degrees());
                    per = time_unit_s.map(|u| 2.0 * std::f64::consts::PI / c.omega * u);
                    stable = Some(c.stable);
                }
                None => note = Some("no limit cycle: the equivalent damping has no positive zero".into()),
            },
            None => note = Some("no limit cycle: the identified Cl_beta does not restore (Omega^2 <= 0)".into()),
        },
        _ => note = Some("no theory cycle: the case has no [mass] Ixx, flight.speed and flight.density".into()),
    }
    Ok(Row {
        alpha_deg,
        cl_beta: id.cl_beta,
        cl_p0: id.cl_p0,
        cl_pbeta: id.cl_pbeta,
        cl_pp: id.cl_pp,
        damping_residual: id.damping_residual,
        stiffness_residual: id.stiffness_residual,
        theory_amplitude_deg: amp,
        theory_period_s: per,
        theory_stable: stable,
        theory_note: note,
        reference_area: s_ref * c_r * c_r,
        reference_span: b_ref * c_r,
    })
}

/// The identified table as a case for `wingrock predict` and `wingrock sweep` (the user-data
/// derivative-table path), with the rig of the source case.
fn table_case(raw: &IdentifySource, rows: &[Row], key: &str, case: &Path) -> Result<String, String> {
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
        "# Derivatives of Eqs. 2-3 identified from forced-roll cycles of the unsteady lattice by\n# `wingrock identify {}` (cache key {key}). Run it with `wingrock predict` or `wingrock sweep`.",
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
