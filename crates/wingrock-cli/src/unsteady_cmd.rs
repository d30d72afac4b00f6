//! `wingrock unsteady CASE --motion impulsive|forced-roll|free-roll [--out DIR] [--json]`: the
//! unsteady vortex lattice with leading-edge separation (crate wingrock-unsteady).
//!
//! The case reuses `[geometry]`, `[lattice]`, `[flight]` and `[mass]`, and adds `[unsteady]`
//! (keys and defaults in docs/unsteady.md). Degrees and dimensional units exist only here.

use crate::case::CaseSource;
use crate::failure::Failure;
use crate::plots::{Chart, Curve, Stroke, chart};
use serde::Serialize;
use std::io::IsTerminal;
use std::path::Path;
use wingrock_case::{UnsteadyCase, UnsteadyRun};
use wingrock_unsteady::{
    Motion, Progress, RunOutcome, RunStatus, SheetKind, UnsteadyLattice, UnsteadyOptions, WakePenetration,
};

pub(crate) struct Setup {
    pub(crate) name: String,
    alpha_deg: f64,
    pub(crate) lattice: UnsteadyLattice,
    pub(crate) motion: Motion,
    duration: f64,
    /// c_r / V in seconds (None without a speed).
    pub(crate) time_unit_s: Option<f64>,
}

/// The JSON name of a run's status.
pub(crate) fn status_name(s: RunStatus) -> &'static str {
    match s {
        RunStatus::Completed => "completed",
        RunStatus::LimitCycle => "limit_cycle",
        RunStatus::Decays => "decays",
        RunStatus::Diverges => "diverges",
        RunStatus::Unsettled => "unsettled",
    }
}

/// Parse case text and build its lattice and motion (`wingrock identify` at each α); the notes
/// are dropped.
pub(crate) fn parse(text: &str, motion: Option<&str>, alpha_deg: Option<f64>) -> Result<Setup, String> {
    let parsed = UnsteadyCase::parse(text, motion, alpha_deg).map_err(|e| e.to_string())?;
    let run = parsed.build().map_err(|e| e.to_string())?;
    Ok(Setup {
        name: parsed.name,
        alpha_deg: parsed.alpha_deg,
        lattice: run.lattice,
        motion: run.motion,
        duration: run.duration,
        time_unit_s: parsed.time_unit_s,
    })
}

/// The `--json` contract of `wingrock unsteady`.
#[derive(Debug, Serialize)]
#[allow(non_snake_case)]
struct Record<'a> {
    name: &'a str,
    motion: &'a str,
    status: RunStatus,
    alpha_deg: f64,
    /// t V / c_r.
    time: Vec<f64>,
    phi_deg: Vec<f64>,
    /// p c_r / V.
    p: Vec<f64>,
    CL: Vec<f64>,
    CN: Vec<f64>,
    Cl: Vec<f64>,
    Cm: Vec<f64>,
    Cn: Vec<f64>,
    amplitude_deg: Option<f64>,
    /// In c_r / V.
    period: Option<f64>,
    period_s: Option<f64>,
    cycles: Option<usize>,
    options: &'a UnsteadyOptions,
    lattice: [usize; 2],
    wake_rings: usize,
    steps: usize,
    /// Wake-node steps whose path crossed the wing (`RunStats::wake_crossings`).
    wake_crossings: usize,
}

fn record<'a>(s: &'a Setup, out: &'a RunOutcome) -> Record<'a> {
    let h = &out.history;
    let cyc = out.cycle.filter(|_| out.status == RunStatus::LimitCycle);
    Record {
        name: &s.name,
        motion: out.motion,
        status: out.status,
        alpha_deg: s.alpha_deg,
        time: h.time.clone(),
        phi_deg: h.phi.iter().map(|x| x.to_degrees()).collect(),
        p: h.p.clone(),
        CL: h.coefficients.iter().map(|c| c.CL).collect(),
        CN: h.coefficients.iter().map(|c| c.CN).collect(),
        Cl: h.coefficients.iter().map(|c| c.Cl).collect(),
        Cm: h.coefficients.iter().map(|c| c.Cm).collect(),
        Cn: h.coefficients.iter().map(|c| c.Cn).collect(),
        amplitude_deg: cyc.map(|c| c.amplitude.to_degrees()),
        period: cyc.map(|c| c.period),
        period_s: cyc.and_then(|c| s.time_unit_s.map(|u| c.period * u)),
        cycles: out.cycle.map(|c| c.cycles),
        options: s.lattice.options(),
        lattice: {
            let (r, c) = s.lattice.lattice().shape();
            [r, c]
        },
        wake_rings: out.stats.wake_rings,
        steps: out.stats.steps,
        wake_crossings: out.stats.wake_crossings,
    }
}

/// Run the command; returns the text for stdout. `bar`: draw a progress bar on stderr when it
/// is a terminal.
#[allow(clippy::too_many_arguments)]
pub fn unsteady(
    source: &CaseSource,
    motion: Option<&str>,
    alpha_deg: Option<f64>,
    out_dir: Option<&Path>,
    json: bool,
    vtk: Option<(&Path, Option<usize>)>,
    bar: bool,
    cancel: Option<std::sync::Arc<std::sync::atomic::AtomicBool>>,
) -> Result<String, Failure> {
    let parsed = crate::case::load(source, |t, _| UnsteadyCase::parse(t, motion, alpha_deg), |c| &c.notes)?;
    let UnsteadyRun {
        lattice,
        motion,
        duration,
        notes,
    } = parsed.build().map_err(|e| Failure::case(&source.label, &e))?;
    for n in &notes {
        source.note(n);
    }
    let lattice = match cancel {
        Some(flag) => lattice.with_cancel(flag),
        None => lattice,
    };
    let setup = Setup {
        name: parsed.name,
        alpha_deg: parsed.alpha_deg,
        lattice,
        motion,
        duration,
        time_unit_s: parsed.time_unit_s,
    };
    let bar = (bar && std::io::stderr().is_terminal()).then(|| {
        let b = indicatif::ProgressBar::new(1000);
        if let Ok(style) =
            indicatif::ProgressStyle::with_template("{spinner} unsteady [{bar:40}] t V/c_r {msg} ({eta})")
        {
            b.set_style(style);
        }
        b
    });
    let observer = |p: Progress| {
        if let Some(b) = &bar {
            b.set_position(((p.time / p.end_time) * 1000.0).min(1000.0) as u64);
            if p.step.is_multiple_of(16) {
                b.set_message(format!("{:.1}, phi {:.2} deg", p.time, p.phi.to_degrees()));
            }
        }
    };
    // the --vtk series: a snapshot every `every` steps, about 100 over the run by default
    let every = match vtk {
        None => 0,
        Some((_, Some(0))) => {
            return Err(Failure::flag(
                "--vtk-every",
                "invalid --vtk-every = 0: expected a positive number of steps",
            ));
        }
        Some((_, Some(n))) => n,
        Some((_, None)) => {
            let end = match &setup.motion {
                Motion::FreeRoll(f) => f.hold + f.max_time,
                _ => setup.duration,
            };
            let steps = (end / setup.lattice.options().time_step).ceil().max(1.0) as usize;
            steps.div_ceil(100).max(1)
        }
    };
    let result = setup
        .lattice
        .run_saving(&setup.motion, setup.duration, Some(&observer), every)
        .map_err(|e| format!("{}: unsteady: {e}", source.label));
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let out = result?;
    if let Some(dir) = out_dir {
        write_outputs(dir, &setup, &out)?;
    }
    if let Some((dir, _)) = vtk {
        let t = out.history.time.last().copied().unwrap_or(0.0);
        let mut series: Vec<(f64, &wingrock_unsteady::WakeSnapshot)> =
            out.snapshots.iter().map(|(t, w)| (*t, w)).collect();
        if series.last().is_none_or(|(ts, _)| *ts < t) {
            series.push((t, &out.wake));
        }
        crate::vtk::write_unsteady(dir, &setup.name, &series)?;
    }
    if json {
        let r = record(&setup, &out);
        return serde_json::to_string(&r)
            .map(|s| s + "\n")
            .map_err(|e| format!("json: {e}").into());
    }
    Ok(summary(&setup, &out))
}

fn summary(s: &Setup, out: &RunOutcome) -> String {
    let (nr, nc) = s.lattice.lattice().shape();
    let o = s.lattice.options();
    let mut t = format!(
        "{}: unsteady vortex lattice, motion {}, alpha {} deg\n",
        s.name, out.motion, s.alpha_deg
    );
    t += &format!(
        "lattice {} chordwise x {} spanwise rings ({} per semispan), time step {} c_r/V, wake {} c_r ({} rings at most), leading-edge separation {}, {} steps\n",
        nr,
        nc,
        nc / 2,
        o.time_step,
        o.wake_length,
        out.stats.wake_rings,
        if o.leading_edge_separation { "on" } else { "off" },
        out.stats.steps
    );
    let status = status_name(out.status);
    t += &format!("status: {status}\n");
    if out.stats.wake_crossings > 0 {
        let what = match o.wake_penetration {
            WakePenetration::Allowed => "passed through the wing",
            WakePenetration::Reflected => "would have passed through the wing and were reflected",
        };
        t += &format!("wake-node steps that {what}: {}\n", out.stats.wake_crossings);
    }
    if let Some(c) = out.cycle {
        let label = if out.status == RunStatus::LimitCycle {
            "limit cycle"
        } else {
            "last cycle"
        };
        t += &format!(
            "{label}: amplitude {:.3} deg about {:.3} deg, period {:.3} c_r/V{}, after {} cycles (amplitude change {:+.2e} per cycle)\n",
            c.amplitude.to_degrees(),
            c.mean.to_degrees(),
            c.period,
            s.time_unit_s
                .map_or(String::new(), |u| format!(" = {:.4} s", c.period * u)),
            c.cycles,
            c.amplitude_change
        );
    }
    if let Some(c) = out.history.coefficients.last() {
        t += &format!(
            "final: t = {:.3} c_r/V, phi = {:.3} deg, CL = {:.5}, CN = {:.5}, Cl = {:.6}, Cm = {:.5}, Cn = {:.6}\n",
            out.history.time.last().copied().unwrap_or(0.0),
            out.history.phi.last().copied().unwrap_or(0.0).to_degrees(),
            c.CL,
            c.CN,
            c.Cl,
            c.Cm,
            c.Cn
        );
    }
    t
}

fn write_outputs(dir: &Path, s: &Setup, out: &RunOutcome) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let write = |name: &str, body: &str| {
        let p = dir.join(name);
        std::fs::write(&p, body).map_err(|e| format!("cannot write {}: {e}", p.display()))
    };
    let h = &out.history;
    let mut csv = String::from("t_V_over_cr,phi_deg,p_cr_over_V,CL,CD,CY,CN,Cl,Cm,Cn\n");
    for i in 0..h.time.len() {
        let c = h.coefficients[i];
        csv += &format!(
            "{},{},{},{},{},{},{},{},{},{}\n",
            h.time[i],
            h.phi[i].to_degrees(),
            h.p[i],
            c.CL,
            c.CD,
            c.CY,
            c.CN,
            c.Cl,
            c.Cm,
            c.Cn
        );
    }
    write("history.csv", &csv)?;
    let r = record(s, out);
    write(
        "result.json",
        &(serde_json::to_string_pretty(&r).map_err(|e| format!("json: {e}"))? + "\n"),
    )?;
    write(
        "wake.json",
        &(serde_json::to_string(&out.wake).map_err(|e| format!("json: {e}"))? + "\n"),
    )?;
    let sub = format!("{}, alpha {} deg, {}", s.name, s.alpha_deg, out.motion);
    let history = chart(
        &Chart {
            title: "Roll angle and rolling moment",
            x_label: "t V / c_r",
            y_label: "phi (deg), 100 C_l",
            y_zero: true,
            x_zero: true,
            subtitle: &sub,
            headroom: 0.15,
            empty_note: "",
        },
        &[
            Curve::new(
                "phi, deg",
                h.time.iter().zip(&h.phi).map(|(&t, &p)| (t, p.to_degrees())),
                Stroke::Solid,
                0,
            ),
            Curve::new(
                "100 C_l",
                h.time
                    .iter()
                    .zip(&h.coefficients)
                    .skip(1)
                    .map(|(&t, c)| (t, 100.0 * c.Cl)),
                Stroke::Dashed,
                1,
            ),
        ],
    )?;
    write("history.svg", &history)?;
    let roll_loop = chart(
        &Chart {
            title: "C_l - phi loop",
            x_label: "phi (deg)",
            y_label: "C_l (body axes)",
            y_zero: true,
            x_zero: true,
            subtitle: &sub,
            headroom: 0.1,
            empty_note: "",
        },
        &[Curve::new(
            "C_l",
            h.phi
                .iter()
                .zip(&h.coefficients)
                .skip(1)
                .map(|(&p, c)| (p.to_degrees(), c.Cl)),
            Stroke::Solid,
            0,
        )],
    )?;
    write("loop.svg", &roll_loop)?;
    // wake snapshots: top view (x, y) and rear view (y, z), one marker per node
    for (name, title, xl, yl, ix, iy) in [
        (
            "wake_top.svg",
            "Wake, top view",
            "y / c_r",
            "x / c_r (aft)",
            1usize,
            0usize,
        ),
        ("wake_rear.svg", "Wake, rear view", "y / c_r", "z / c_r (up)", 1, 2),
    ] {
        let mut curves = Vec::new();
        let b = &out.wake.bound_nodes;
        curves.push(Curve::new("wing", b.iter().map(|p| (p[ix], p[iy])), Stroke::Filled, 7));
        for (k, sh) in out.wake.sheets.iter().enumerate() {
            let label = match sh.kind {
                SheetKind::TrailingEdge => "trailing-edge sheet",
                SheetKind::LeadingEdge => "leading-edge sheet",
            };
            curves.push(Curve::new(
                label,
                sh.rows.iter().flatten().map(|p| (p[ix], p[iy])),
                Stroke::Filled,
                k,
            ));
        }
        let svg = chart(
            &Chart {
                title,
                x_label: xl,
                y_label: yl,
                y_zero: false,
                x_zero: false,
                subtitle: &sub,
                headroom: 0.1,
                empty_note: "",
            },
            &curves,
        )?;
        write(name, &svg)?;
    }
    Ok(())
}
