//! `wingrock unsteady CASE --motion impulsive|forced-roll|free-roll [--out DIR] [--json]`: the
//! unsteady vortex lattice with leading-edge separation (crate wingrock-unsteady).
//!
//! The case reuses `[geometry]`, `[lattice]`, `[flight]` and `[mass]`, and adds `[unsteady]`
//! (keys and defaults in docs/unsteady.md). Degrees and dimensional units exist only here.

use crate::case::one_line_toml_error;
use crate::geometry_case::{RawGeometry, RawLattice, build_geometry, build_lattice, need};
use crate::plots::{Chart, Curve, Stroke, chart};
use serde::{Deserialize, Serialize};
use std::io::IsTerminal;
use std::path::Path;
use wingrock_aero::{LatticeSpec, Spacing};
use wingrock_unsteady::{
    Apex, FarWake, ForcedRoll, FreeRoll, Kutta, Motion, Progress, RollInertia, RunOutcome, RunStatus, SheetKind,
    UnsteadyLattice, UnsteadyOptions, separation_default,
};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawCase {
    pub(crate) name: Option<String>,
    pub(crate) units: Option<String>,
    reference: Option<RawReference>,
    geometry: Option<RawGeometry>,
    lattice: Option<RawLattice>,
    pub(crate) flight: Option<RawFlight>,
    pub(crate) mass: Option<RawMass>,
    unsteady: Option<RawUnsteady>,
    // sections of sweep and predict cases that this command cannot use: named on stderr
    model: Option<toml::Value>,
    sweep: Option<toml::Value>,
    experiment: Option<toml::Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawReference {
    area: Option<f64>,
    span: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawFlight {
    pub(crate) speed: Option<f64>,
    pub(crate) density: Option<f64>,
    pub(crate) alpha_deg: Option<toml::Value>,
    mach: Option<f64>,
    theta_deg: Option<f64>,
    gravity: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub(crate) struct RawMass {
    pub(crate) Ixx: Option<f64>,
    Izz: Option<f64>,
    Ixz: Option<f64>,
    mass: Option<f64>,
    bearing_friction: Option<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawUnsteady {
    motion: Option<String>,
    time_step: Option<f64>,
    duration: Option<f64>,
    wake_length: Option<f64>,
    core_fraction: Option<f64>,
    far_wake: Option<String>,
    kutta: Option<String>,
    apex: Option<String>,
    leading_edge_separation: Option<bool>,
    free_wake: Option<bool>,
    max_node_speed: Option<f64>,
    max_wake_rings: Option<i64>,
    beta_deg: Option<f64>,
    phi0_deg: Option<f64>,
    amplitude_deg: Option<f64>,
    reduced_frequency: Option<f64>,
    cycles: Option<f64>,
    hold: Option<f64>,
    p0: Option<f64>,
    max_time: Option<f64>,
    settle_tolerance: Option<f64>,
    settle_cycles: Option<i64>,
    decay_floor_deg: Option<f64>,
}

/// The default unsteady lattice per semispan when `[lattice]` is absent (docs/unsteady.md,
/// convergence).
const DEFAULT_LATTICE: (usize, usize) = (8, 8);

pub(crate) struct Setup {
    pub(crate) name: String,
    alpha_deg: f64,
    pub(crate) lattice: UnsteadyLattice,
    pub(crate) motion: Motion,
    duration: f64,
    /// c_r / V in seconds (None without a speed).
    pub(crate) time_unit_s: Option<f64>,
    notes: Vec<String>,
}

fn opt_finite(field: &str, v: Option<f64>) -> Result<Option<f64>, String> {
    v.map(|x| need(field, Some(x), "a finite number")).transpose()
}

pub(crate) fn parse(text: &str, motion_flag: Option<&str>, alpha_flag: Option<f64>) -> Result<Setup, String> {
    let raw: RawCase = toml::from_str(text).map_err(|e| one_line_toml_error(&e, text))?;
    let mut notes = Vec::new();
    for (present, section) in [
        (raw.model.is_some(), "[model]"),
        (raw.sweep.is_some(), "[sweep]"),
        (raw.experiment.is_some(), "[experiment]"),
    ] {
        if present {
            notes.push(format!("note: {section} is not used by `wingrock unsteady`"));
        }
    }
    if let Some(u) = &raw.units
        && u != "US"
        && u != "SI"
    {
        return Err(format!(
            "invalid units = \"{u}\": expected \"US\" or \"SI\" (any consistent set)"
        ));
    }
    let g = raw
        .geometry
        .ok_or("missing table [geometry]: `wingrock unsteady` needs a planform")?;
    let reference = raw.reference.unwrap_or(RawReference { area: None, span: None });
    let geometry = build_geometry(&g, reference.area, reference.span)?;
    let spec = match &raw.lattice {
        Some(l) => build_lattice(l)?.0,
        None => LatticeSpec::new(DEFAULT_LATTICE.0, DEFAULT_LATTICE.1, Spacing::Uniform),
    };
    let flight = raw.flight;
    if let Some(f) = &flight {
        for (k, v) in [("mach", f.mach), ("theta_deg", f.theta_deg), ("gravity", f.gravity)] {
            if v.is_some() {
                notes.push(format!(
                    "note: flight.{k} is not used by `wingrock unsteady` (incompressible, sting-mounted)"
                ));
            }
        }
    }
    let alpha_deg = match alpha_flag {
        Some(a) => a,
        None => match flight.as_ref().and_then(|f| f.alpha_deg.clone()) {
            Some(toml::Value::Float(a)) => a,
            Some(toml::Value::Integer(a)) => a as f64,
            Some(v) => {
                return Err(format!(
                    "invalid flight.alpha_deg = {v}: expected one angle in deg for `wingrock unsteady` (or give --alpha-deg)"
                ));
            }
            None => return Err("missing key flight.alpha_deg: expected an angle in deg, or give --alpha-deg".into()),
        },
    };
    if !(alpha_deg.is_finite() && alpha_deg > -89.0 && alpha_deg < 89.0) {
        return Err(format!(
            "invalid alpha_deg = {alpha_deg}: expected an angle in deg within (-89, 89)"
        ));
    }
    let u = raw.unsteady.unwrap_or_default();
    let motion_name = motion_flag
        .map(str::to_string)
        .or(u.motion.clone())
        .unwrap_or_else(|| "impulsive".into());
    let mut options = UnsteadyOptions {
        leading_edge_separation: u
            .leading_edge_separation
            .unwrap_or_else(|| separation_default(&geometry)),
        ..UnsteadyOptions::default()
    };
    if let Some(x) = opt_finite("unsteady.time_step", u.time_step)? {
        options.time_step = x;
    }
    if let Some(x) = opt_finite("unsteady.wake_length", u.wake_length)? {
        options.wake_length = x;
    }
    if let Some(x) = opt_finite("unsteady.core_fraction", u.core_fraction)? {
        options.core_fraction = x;
    }
    if let Some(x) = opt_finite("unsteady.max_node_speed", u.max_node_speed)? {
        options.max_node_speed = x;
    }
    if let Some(n) = u.max_wake_rings {
        options.max_wake_rings = usize::try_from(n)
            .ok()
            .filter(|&n| n > 0)
            .ok_or_else(|| format!("invalid unsteady.max_wake_rings = {n}: expected a whole number >= 1"))?;
    }
    if let Some(w) = u.free_wake {
        options.free_wake = w;
    }
    options.far_wake = match u.far_wake.as_deref() {
        None | Some("semi-infinite") => FarWake::SemiInfinite,
        Some("truncate") => FarWake::Truncate,
        Some(o) => {
            return Err(format!(
                "invalid unsteady.far_wake = \"{o}\": expected \"semi-infinite\" or \"truncate\""
            ));
        }
    };
    options.apex = match u.apex.as_deref() {
        None | Some("attached") => Apex::Attached,
        Some("shed") => Apex::Shed,
        Some(o) => {
            return Err(format!(
                "invalid unsteady.apex = \"{o}\": expected \"attached\" or \"shed\""
            ));
        }
    };
    options.kutta = match u.kutta.as_deref() {
        None | Some("explicit") => Kutta::Explicit,
        Some("implicit") => Kutta::Implicit,
        Some("implicit-trailing-edge") => Kutta::ImplicitTrailingEdge,
        Some(o) => {
            return Err(format!(
                "invalid unsteady.kutta = \"{o}\": expected \"explicit\", \"implicit\" or \"implicit-trailing-edge\""
            ));
        }
    };
    let alpha = alpha_deg.to_radians();
    let lattice = UnsteadyLattice::new(&geometry, &spec, alpha, options).map_err(|e| format!("unsteady: {e}"))?;
    let (s_ref, b_ref, _) = lattice.lattice().reference();
    let c_r = lattice.lattice().root_chord();
    let speed = flight.as_ref().and_then(|f| f.speed);
    let density = flight.as_ref().and_then(|f| f.density);
    let time_unit_s = match speed {
        Some(v) => Some(
            c_r / need("flight.speed", Some(v), "a speed > 0").and_then(|v| {
                if v > 0.0 {
                    Ok(v)
                } else {
                    Err(format!("invalid flight.speed = {v}: expected a speed > 0"))
                }
            })?,
        ),
        None => None,
    };
    let deg = |field: &str, v: Option<f64>, default: f64| -> Result<f64, String> {
        Ok(opt_finite(field, v)?.unwrap_or(default).to_radians())
    };
    let hold = opt_finite("unsteady.hold", u.hold)?;
    let (motion, duration) = match motion_name.as_str() {
        "impulsive" => (
            Motion::Impulsive {
                beta: deg("unsteady.beta_deg", u.beta_deg, 0.0)?,
            },
            opt_finite("unsteady.duration", u.duration)?.unwrap_or(10.0),
        ),
        "forced-roll" => {
            let k = opt_finite("unsteady.reduced_frequency", u.reduced_frequency)?.unwrap_or(0.1);
            let cycles = opt_finite("unsteady.cycles", u.cycles)?.unwrap_or(3.0);
            if !(cycles > 0.0 && cycles <= 1000.0) {
                return Err(format!(
                    "invalid unsteady.cycles = {cycles}: expected a number of cycles in (0, 1000]"
                ));
            }
            if k.is_nan() || k <= 0.0 {
                return Err(format!(
                    "invalid unsteady.reduced_frequency = {k}: expected k = Omega b / 2V > 0"
                ));
            }
            let f = ForcedRoll {
                phi0: deg("unsteady.phi0_deg", u.phi0_deg, 0.0)?,
                amplitude: deg("unsteady.amplitude_deg", u.amplitude_deg, 10.0)?,
                reduced_frequency: k,
                hold: hold.unwrap_or(5.0),
            };
            let period = std::f64::consts::PI * b_ref / k;
            (Motion::ForcedRoll(f), f.hold + cycles * period)
        }
        "free-roll" => {
            let m = raw.mass.as_ref().ok_or("missing table [mass]: free-roll needs Ixx")?;
            let ixx = need("mass.Ixx", m.Ixx, "the roll inertia about the body x axis (> 0)")?;
            for (k, v) in [("Izz", m.Izz), ("Ixz", m.Ixz), ("mass", m.mass)] {
                if v.is_some() {
                    notes.push(format!("note: mass.{k} is not used by the 1-DOF free-to-roll rig"));
                }
            }
            let v = speed.ok_or("missing key flight.speed: free-roll needs the tunnel speed")?;
            let rho = density.ok_or("missing key flight.density: free-roll needs the air density")?;
            let cf = opt_finite("mass.bearing_friction", m.bearing_friction)?.unwrap_or(0.0);
            // S and b from the lattice are in root chords: back to the case's units
            let inertia = RollInertia::from_dimensional(rho, v, ixx, cf, s_ref * c_r * c_r, b_ref * c_r, c_r)
                .map_err(|e| format!("unsteady: {e}"))?;
            let mut f = FreeRoll::new(deg("unsteady.phi0_deg", u.phi0_deg, 5.0)?, inertia);
            if let Some(h) = hold {
                f.hold = h;
            }
            if let Some(p) = opt_finite("unsteady.p0", u.p0)? {
                f.p0 = p;
            }
            if let Some(t) = opt_finite("unsteady.max_time", u.max_time)? {
                f.max_time = t;
            }
            if let Some(t) = opt_finite("unsteady.settle_tolerance", u.settle_tolerance)? {
                f.settle_tolerance = t;
            }
            if let Some(n) = u.settle_cycles {
                f.settle_cycles = usize::try_from(n)
                    .ok()
                    .filter(|&n| n > 0)
                    .ok_or_else(|| format!("invalid unsteady.settle_cycles = {n}: expected a whole number >= 1"))?;
            }
            if let Some(d) = opt_finite("unsteady.decay_floor_deg", u.decay_floor_deg)? {
                f.decay_floor = d.to_radians();
            }
            (Motion::FreeRoll(f), 0.0)
        }
        other => {
            return Err(format!(
                "invalid motion = \"{other}\": expected \"impulsive\", \"forced-roll\" or \"free-roll\""
            ));
        }
    };
    Ok(Setup {
        name: raw.name.unwrap_or_else(|| "unsteady case".into()),
        alpha_deg,
        lattice,
        motion,
        duration,
        time_unit_s,
        notes,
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
    }
}

/// Run the command; returns the text for stdout.
pub fn unsteady(
    case: &Path,
    motion: Option<&str>,
    alpha_deg: Option<f64>,
    out_dir: Option<&Path>,
    json: bool,
    vtk: Option<&Path>,
) -> Result<String, String> {
    let text = crate::case::read_case_text(case).map_err(|e| e.0)?;
    let setup = parse(&text, motion, alpha_deg).map_err(|e| format!("{}: {e}", case.display()))?;
    for n in &setup.notes {
        eprintln!("{n}");
    }
    let bar = std::io::stderr().is_terminal().then(|| {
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
    let result = setup
        .lattice
        .run(&setup.motion, setup.duration, Some(&observer))
        .map_err(|e| format!("{}: unsteady: {e}", case.display()));
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let out = result?;
    if let Some(dir) = out_dir {
        write_outputs(dir, &setup, &out)?;
    }
    if let Some(dir) = vtk {
        let t = out.history.time.last().copied().unwrap_or(0.0);
        crate::vtk::write_unsteady(dir, &setup.name, &[(t, &out.wake)])?;
    }
    if json {
        let r = record(&setup, &out);
        return serde_json::to_string(&r)
            .map(|s| s + "\n")
            .map_err(|e| format!("json: {e}"));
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
    let status = match out.status {
        RunStatus::Completed => "completed",
        RunStatus::LimitCycle => "limit_cycle",
        RunStatus::Decays => "decays",
        RunStatus::Diverges => "diverges",
        RunStatus::Unsettled => "unsettled",
    };
    t += &format!("status: {status}\n");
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
            },
            &curves,
        )?;
        write(name, &svg)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::parse;

    const CASE: &str = r#"
name = "t"
[geometry]
planform = "delta"
sweep_deg = 80.0
root_chord = 1.0
moment_ref_x = 0.6
[lattice]
n_span = 2
n_chord = 2
[flight]
speed = 50.0
density = 0.002377
alpha_deg = 20.0
[mass]
Ixx = 2.7e-4
"#;

    #[test]
    fn bad_keys_are_named() {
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
            let e = parse(&format!("{CASE}{extra}"), None, None).err().unwrap();
            assert!(e.contains(key), "{e} should name {key}");
        }
    }

    #[test]
    fn a_list_of_alphas_is_refused() {
        let text = CASE.replace("alpha_deg = 20.0", "alpha_deg = [10.0, 20.0]");
        assert!(parse(&text, None, None).err().unwrap().contains("flight.alpha_deg"));
    }
}
