//! Sweep cases: the TOML contract of `wingrock sweep` (README "Sweep cases").
//!
//! A sweep case is a `predict` case whose aerodynamics come from either `[geometry]` (the
//! vortex-lattice model; `[lattice]` optional) or `[derivatives]` (user data: constants, or a
//! per-α table when `derivatives.alpha_deg` is given), never both. `[flight] alpha_deg` may be a
//! range `{ from, to, step }`. An optional `[sweep]` table adds flight speeds, extra
//! configurations (patches of the base case's tables) and the α of the cycle details; an
//! optional `[experiment]` table gives measured points for the plots. Every unknown key is an
//! error; degrees exist only here.

use crate::case::{
    G_SI, G_US, RawMass, RawReference, Units, check_alpha, finite, one_line_toml_error, optional_finite,
    optional_positive, parse_alpha_list, positive, positive_for_3dof,
};
use crate::geometry_case::{RawGeometry, RawLattice, geometry_and_lattice};
use serde::Deserialize;
use wingrock_aero::{DerivativeTable, LatticeSpec, NonlinearOptions, Reading, SolverOptions, Spacing};
use wingrock_dynamics::{Kinematics, MassProperties};
use wingrock_solver::{BetaUpdate, Dof, Method, OuterIterationOptions};
use wingrock_sweep::{AeroSource, Configuration, DetailSelection, FlightPoint, Pitch, SweepOptions, SweepSpec};

/// The lattice used when a `[geometry]` case has no `[lattice]`: 40 × 24 per semispan, uniform
/// spanwise and cosine chordwise (the fixtures' lattice; docs/validation.md shows its
/// convergence).
pub fn default_lattice() -> LatticeSpec {
    LatticeSpec::new(40, 24, Spacing::Uniform).with_spacing(Spacing::Uniform, Spacing::Cosine)
}

/// Largest number of extra configurations in `[sweep]` (each builds its own model).
pub const MAX_CONFIGURATIONS: usize = 64;
/// Largest number of speeds in `[sweep]`.
pub const MAX_SPEEDS: usize = 64;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSweepCase {
    name: Option<String>,
    units: Option<Units>,
    reference: Option<RawReference>,
    mass: Option<RawMass>,
    flight: Option<RawFlight>,
    geometry: Option<RawGeometry>,
    lattice: Option<RawLattice>,
    derivatives: Option<toml::Table>,
    model: Option<RawModel>,
    sweep: Option<RawSweep>,
    experiment: Option<RawExperiment>,
    uncertainty: Option<wingrock_sweep::uncertainty::UncertaintySpec>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFlight {
    speed: Option<f64>,
    density: Option<f64>,
    alpha_deg: Option<toml::Value>,
    theta_deg: Option<f64>,
    gravity: Option<f64>,
    mach: Option<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawModel {
    dof: Option<i64>,
    method: Option<String>,
    kinematics: Option<String>,
    reading: Option<String>,
    beta_update: Option<String>,
    aero: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSweep {
    speeds: Option<Vec<f64>>,
    loops_alpha_deg: Option<toml::Value>,
    configuration: Option<Vec<toml::Table>>,
    max_memory_mib: Option<i64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawExperiment {
    source: Option<String>,
    alpha_deg: Option<Vec<f64>>,
    amplitude_deg: Option<Vec<f64>>,
    period_s: Option<Vec<f64>>,
}

/// Measured points to draw with the A(α) and P(α) curves.
#[derive(Debug, Clone, PartialEq)]
pub struct Experiment {
    /// Where they come from (required).
    pub source: String,
    /// Angles of attack, deg.
    pub alpha_deg: Vec<f64>,
    /// Amplitudes, deg, one per α (if given).
    pub amplitude_deg: Option<Vec<f64>>,
    /// Periods, s, one per α (if given).
    pub period_s: Option<Vec<f64>>,
}

/// Where the aerodynamics of a case come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AeroKind {
    /// `[geometry]`: the vortex-lattice model.
    Geometry,
    /// `[derivatives]`: user data.
    Derivatives,
}

/// A parsed and validated sweep case.
#[derive(Debug, Clone)]
pub struct SweepCase {
    /// The `name` key, or the file stem.
    pub name: String,
    /// Where the aerodynamics come from.
    pub aero: AeroKind,
    /// Angles of attack, deg, in file order.
    pub alphas_deg: Vec<f64>,
    /// Measured points, if any.
    pub experiment: Option<Experiment>,
    /// The sweep to run (radians inside).
    pub spec: SweepSpec,
    /// The `[uncertainty]` table, applied to each point's identified derivatives.
    pub uncertainty: Option<wingrock_sweep::uncertainty::UncertaintySpec>,
}

/// Parse and validate a sweep case.
pub fn parse(text: &str, default_name: &str) -> Result<SweepCase, String> {
    let doc: toml::Table = toml::from_str(text).map_err(|e| one_line_toml_error(&e, text))?;
    let raw: RawSweepCase = toml::from_str(text).map_err(|e| one_line_toml_error(&e, text))?;
    let units = raw.units.ok_or("missing key `units`: expected \"US\" or \"SI\"")?;
    let m = raw.model.as_ref();
    let dof = match m.and_then(|m| m.dof) {
        None | Some(1) => Dof::One,
        Some(3) => Dof::Three,
        Some(n) => return Err(format!("invalid model.dof = {n}: expected 1 or 3")),
    };
    let method = match m.and_then(|m| m.method.as_deref()) {
        None | Some("paper") => Method::Paper,
        Some("harmonic-balance") => Method::HarmonicBalance,
        Some(x) => {
            return Err(format!(
                "invalid model.method = \"{x}\": expected \"paper\" or \"harmonic-balance\""
            ));
        }
    };
    let kinematics = match m.and_then(|m| m.kinematics.as_deref()) {
        None | Some("paper") => Kinematics::Paper,
        Some("exact") => Kinematics::Exact,
        Some(x) => {
            return Err(format!(
                "invalid model.kinematics = \"{x}\": expected \"paper\" or \"exact\""
            ));
        }
    };
    let aero = match (&raw.geometry, &raw.derivatives) {
        (Some(_), Some(_)) => {
            return Err(
                "both [geometry] and [derivatives] given: expected one source of aerodynamics (the vortex lattice or user derivatives)"
                    .into(),
            );
        }
        (None, None) => {
            return Err(
                "missing table [geometry] or [derivatives]: expected a planform (vortex lattice) or user derivatives"
                    .into(),
            );
        }
        (Some(_), None) => AeroKind::Geometry,
        (None, Some(_)) => AeroKind::Derivatives,
    };
    let vortex_lift = match m.and_then(|m| m.aero.as_deref()) {
        None | Some("vortex-lift") => true,
        Some("potential") => false,
        Some(x) => {
            return Err(format!(
                "invalid model.aero = \"{x}\": expected \"vortex-lift\" (default) or \"potential\""
            ));
        }
    };
    if aero == AeroKind::Derivatives && m.and_then(|m| m.aero.as_ref()).is_some() {
        return Err("key model.aero is used only with [geometry]: expected no aero model with [derivatives]".into());
    }
    // R1 is the paper's reading for its aerodynamic code; for user derivatives in the Eq. 3
    // form R3 is exact, so the sweep then agrees with `wingrock predict` (docs/theory.md §3).
    let reading = match m.and_then(|m| m.reading.as_deref()) {
        None => match aero {
            AeroKind::Geometry => Reading::Paper,
            AeroKind::Derivatives => Reading::Consistent,
        },
        Some("paper") => Reading::Paper,
        Some("consistent") => Reading::Consistent,
        Some(x) => {
            return Err(format!(
                "invalid model.reading = \"{x}\": expected \"paper\" or \"consistent\""
            ));
        }
    };
    let beta_update = match m.and_then(|m| m.beta_update.as_deref()) {
        None | Some("sin-alpha") => BetaUpdate::SinAlpha,
        Some("mode-ratio") => BetaUpdate::ModeRatio,
        Some(x) => {
            return Err(format!(
                "invalid model.beta_update = \"{x}\": expected \"sin-alpha\" or \"mode-ratio\""
            ));
        }
    };

    let flight = raw.flight.as_ref().ok_or("missing table [flight]")?;
    let speed = positive("flight.speed", flight.speed).map_err(|e| e.0)?;
    let density = positive("flight.density", flight.density).map_err(|e| e.0)?;
    let alphas_deg = match &flight.alpha_deg {
        None => {
            return Err(
                "missing key flight.alpha_deg: expected a number, a list of numbers or a range { from, to, step } in (0, 90) deg"
                    .into(),
            );
        }
        Some(v) => parse_alpha_list("flight.alpha_deg", v).map_err(|e| e.0)?,
    };
    let theta = optional_finite("flight.theta_deg", flight.theta_deg).map_err(|e| e.0)?;
    let gravity = match optional_finite("flight.gravity", flight.gravity).map_err(|e| e.0)? {
        Some(g) if g < 0.0 => {
            return Err(format!(
                "invalid flight.gravity = {}: expected a number >= 0",
                crate::case::num(g)
            ));
        }
        Some(g) => g,
        None => match units {
            Units::US => G_US,
            Units::SI => G_SI,
        },
    };
    let mach = match flight.mach {
        None => 0.0,
        Some(_) if aero == AeroKind::Derivatives => {
            return Err(
                "key flight.mach is used only with [geometry]: expected no Mach number with [derivatives]".into(),
            );
        }
        Some(x) if x.is_finite() && (0.0..0.99).contains(&x) => x,
        Some(x) => {
            return Err(format!(
                "invalid flight.mach = {x}: expected a Mach number in [0, 0.99) (Prandtl-Glauert)"
            ));
        }
    };
    let pitch = match theta {
        None => Pitch::FlightPath { gamma: 0.0 },
        Some(t) => Pitch::Fixed { theta: t.to_radians() },
    };
    let speed_unit = match units {
        Units::US => "ft/s",
        Units::SI => "m/s",
    };
    let mut speeds = vec![speed];
    let sweep = raw.sweep.as_ref();
    let max_model_memory = match sweep.and_then(|s| s.max_memory_mib) {
        None => wingrock_sweep::spec::DEFAULT_MAX_MODEL_MEMORY,
        // 1 MiB to 1 TiB: a budget, not an allocation.
        Some(m) if (1..=1 << 20).contains(&m) => (m as u64) << 20,
        Some(m) => {
            return Err(format!(
                "invalid sweep.max_memory_mib = {m}: expected a memory budget of 1 to 1048576 MiB"
            ));
        }
    };
    if let Some(list) = sweep.and_then(|s| s.speeds.as_ref()) {
        if list.is_empty() || list.len() > MAX_SPEEDS {
            return Err(format!(
                "invalid sweep.speeds (a list of {} numbers): expected 1 to {MAX_SPEEDS} speeds",
                list.len()
            ));
        }
        for &v in list {
            positive("sweep.speeds", Some(v)).map_err(|e| e.0)?;
        }
        speeds = list.clone();
    }
    let flights: Vec<FlightPoint> = speeds
        .iter()
        .map(|&v| FlightPoint {
            name: format!("V = {v} {speed_unit}"),
            speed: v,
            density,
            gravity,
            pitch,
        })
        .collect();

    let alphas_rad: Vec<f64> = alphas_deg.iter().map(|a| a.to_radians()).collect();
    let mut configurations = vec![configuration(
        &raw,
        raw.name.clone().unwrap_or_else(|| default_name.to_string()),
        dof,
        aero,
        mach,
        vortex_lift,
        &alphas_deg,
    )?];
    if let Some(patches) = sweep.and_then(|s| s.configuration.as_ref()) {
        if patches.len() > MAX_CONFIGURATIONS {
            return Err(format!(
                "invalid sweep.configuration (a list of {} tables): expected at most {MAX_CONFIGURATIONS}",
                patches.len()
            ));
        }
        for (i, patch) in patches.iter().enumerate() {
            let at = format!("sweep.configuration[{i}]");
            let name = patched_name(patch, &at)?;
            let merged = patched(&doc, patch, &at)?;
            let raw_i: RawSweepCase = toml::Value::Table(merged)
                .try_into()
                .map_err(|e: toml::de::Error| format!("{at}: {}", e.message().trim().replace('\n', " ")))?;
            let c = configuration(&raw_i, name, dof, aero, mach, vortex_lift, &alphas_deg)
                .map_err(|e| format!("{at}: {e}"))?;
            configurations.push(c);
        }
    }

    let details = match sweep.and_then(|s| s.loops_alpha_deg.as_ref()) {
        None => DetailSelection::AtMaxAmplitude,
        Some(v) => {
            let list = parse_alpha_list("sweep.loops_alpha_deg", v).map_err(|e| e.0)?;
            for &a in &list {
                if !alphas_deg.iter().any(|&s| (s - a).abs() <= 1e-6) {
                    return Err(format!(
                        "invalid sweep.loops_alpha_deg = {a}: expected one of the swept flight.alpha_deg"
                    ));
                }
            }
            let rad = list
                .iter()
                .map(|&a| {
                    alphas_deg
                        .iter()
                        .position(|&s| (s - a).abs() <= 1e-6)
                        .map_or(a.to_radians(), |i| alphas_rad[i])
                })
                .collect();
            DetailSelection::Alphas(rad)
        }
    };
    let experiment = raw.experiment.as_ref().map(experiment).transpose()?;
    check_table_scales(&configurations, &flights, &alphas_rad, dof)?;

    let spec = SweepSpec {
        configurations,
        flights,
        alphas: alphas_rad,
        options: SweepOptions {
            outer: OuterIterationOptions {
                dof,
                method,
                kinematics,
                reading,
                beta_update,
                ..Default::default()
            },
            details,
            max_model_memory,
            ..Default::default()
        },
    };
    if let Some(u) = &raw.uncertainty {
        wingrock_sweep::uncertainty::validate(u).map_err(|e| e.to_string())?;
    }
    Ok(SweepCase {
        name: spec.configurations[0].name.clone(),
        aero,
        alphas_deg,
        experiment,
        spec,
        uncertainty: raw.uncertainty,
    })
}

fn patched_name(patch: &toml::Table, at: &str) -> Result<String, String> {
    for key in patch.keys() {
        if !matches!(
            key.as_str(),
            "name" | "geometry" | "lattice" | "mass" | "derivatives" | "reference"
        ) {
            return Err(format!(
                "unknown key {at}.{key}: expected name and tables to override (geometry, lattice, mass, derivatives, reference)"
            ));
        }
    }
    match patch.get("name") {
        Some(toml::Value::String(s)) if !s.trim().is_empty() => Ok(s.clone()),
        Some(other) => Err(format!("invalid {at}.name = {other}: expected a non-empty string")),
        None => Err(format!("missing key {at}.name: expected a name for the configuration")),
    }
}

/// The base case with `patch`'s tables merged key by key over its own (one level deep; a
/// `geometry.fin` table replaces the base's fin whole).
fn patched(doc: &toml::Table, patch: &toml::Table, at: &str) -> Result<toml::Table, String> {
    let mut merged = doc.clone();
    merged.remove("sweep");
    merged.remove("experiment");
    merged.remove("name");
    for (key, value) in patch {
        if key == "name" {
            continue;
        }
        let toml::Value::Table(over) = value else {
            return Err(format!(
                "invalid {at}.{key} = {value}: expected a table of keys to override"
            ));
        };
        match merged.get_mut(key) {
            Some(toml::Value::Table(base)) => {
                for (k, v) in over {
                    base.insert(k.clone(), v.clone());
                }
            }
            _ => {
                merged.insert(key.clone(), value.clone());
            }
        }
    }
    Ok(merged)
}

fn configuration(
    raw: &RawSweepCase,
    name: String,
    dof: Dof,
    aero: AeroKind,
    mach: f64,
    vortex_lift: bool,
    alphas_deg: &[f64],
) -> Result<Configuration, String> {
    let mass = mass(raw.mass.as_ref(), dof)?;
    let source = match aero {
        AeroKind::Geometry => {
            let g = raw
                .geometry
                .as_ref()
                .ok_or("missing table [geometry]: every configuration of a [geometry] case needs one")?;
            if raw.derivatives.is_some() {
                return Err("both [geometry] and [derivatives] given: expected one source of aerodynamics".into());
            }
            let r = raw.reference.as_ref();
            let (geometry, lattice, wake) = geometry_and_lattice(
                g,
                raw.lattice.as_ref(),
                r.and_then(|r| r.area),
                r.and_then(|r| r.span),
                default_lattice(),
            )?;
            AeroSource::VortexLattice {
                geometry,
                lattice,
                solver: SolverOptions {
                    mach,
                    wake,
                    threads: 1,
                    ..SolverOptions::default()
                },
                nonlinear: if vortex_lift {
                    NonlinearOptions::default()
                } else {
                    NonlinearOptions::potential()
                },
            }
        }
        AeroKind::Derivatives => {
            if raw.lattice.is_some() {
                return Err(
                    "table [lattice] is used only with [geometry]: expected no lattice with [derivatives]".into(),
                );
            }
            let d = raw.derivatives.as_ref().ok_or("missing table [derivatives]")?;
            let Some(r) = raw.reference.as_ref() else {
                return Err("missing table [reference]: expected area and span for the derivatives".into());
            };
            let area = positive("reference.area", r.area).map_err(|e| e.0)?;
            let span = positive("reference.span", r.span).map_err(|e| e.0)?;
            AeroSource::Polynomial {
                table: derivative_table(d, dof, alphas_deg)?,
                span,
                area,
            }
        }
    };
    Ok(Configuration {
        name,
        aero: source,
        mass,
    })
}

fn mass(m: Option<&RawMass>, dof: Dof) -> Result<MassProperties, String> {
    let m = m.ok_or("missing table [mass]")?;
    let e = |x: crate::case::CaseError| x.0;
    let ixx = positive("mass.Ixx", m.Ixx).map_err(e)?;
    let ixz = optional_finite("mass.Ixz", m.Ixz).map_err(e)?.unwrap_or(0.0);
    let props = match dof {
        // The 1-DOF model needs only I_xx; the others are checked if given but not used.
        Dof::One => MassProperties {
            mass: optional_positive("mass.mass", m.mass).map_err(e)?.unwrap_or(1.0),
            ixx,
            izz: optional_positive("mass.Izz", m.Izz).map_err(e)?.unwrap_or(ixx),
            ixz: 0.0,
        },
        Dof::Three => {
            let p = MassProperties {
                mass: positive_for_3dof("mass.mass", m.mass).map_err(e)?,
                ixx,
                izz: positive_for_3dof("mass.Izz", m.Izz).map_err(e)?,
                ixz,
            };
            if p.ixz * p.ixz >= p.ixx * p.izz {
                return Err(format!("invalid mass.Ixz = {}: expected |Ixz| < sqrt(Ixx Izz)", p.ixz));
            }
            p
        }
    };
    Ok(props)
}

/// The case keys of `[derivatives]` and the table column each fills.
const DERIVATIVE_KEYS: [&str; 16] = [
    "Cl_0", "Cl_beta", "Cl_p0", "Cl_pbeta", "Cl_pp", "Cl_r", "Cn_0", "Cn_beta", "Cn_p0", "Cn_pbeta", "Cn_pp", "Cn_r",
    "CY_0", "CY_beta", "CY_p", "CY_r",
];

/// Required for every model; the rest of `THREE_DOF` too for 3-DOF.
const REQUIRED: [&str; 4] = ["Cl_beta", "Cl_p0", "Cl_pbeta", "Cl_pp"];
const THREE_DOF: [&str; 9] = [
    "Cl_r", "Cn_beta", "Cn_p0", "Cn_pbeta", "Cn_pp", "Cn_r", "CY_beta", "CY_p", "CY_r",
];

/// `[derivatives]` as a table against α: with `alpha_deg` (a strictly increasing list) every key
/// is a number (the same at every α) or a list with one value per α; without it every key is a
/// number and the set holds at every swept α.
/// The derived-quantity overflow check of `predict` cases ([`crate::case::check_derived`]) for
/// every derivative-table row, configuration and flight, so that an overflow names the user's
/// keys when the case is read instead of surfacing as an infinite Omega^2 at one point. For a
/// `[geometry]` configuration the derivatives are not known before the model is built: its
/// dynamic-pressure and inertia scales are checked (with the geometry's S and b) at every swept α.
fn check_table_scales(
    configurations: &[Configuration],
    flights: &[FlightPoint],
    alphas: &[f64],
    dof: Dof,
) -> Result<(), String> {
    let choice = match dof {
        Dof::One => crate::case::DofChoice::One,
        Dof::Three => crate::case::DofChoice::Three,
    };
    for c in configurations {
        let (table, span, area) = match &c.aero {
            AeroSource::Polynomial { table, span, area } => (table, span, area),
            AeroSource::VortexLattice { geometry, .. } | AeroSource::PotentialLattice { geometry, .. } => {
                let reference = geometry.reference();
                for f in flights {
                    for &alpha in alphas {
                        let case = wingrock_dynamics::Case {
                            flight: f.at(alpha),
                            mass: c.mass,
                            reference: wingrock_dynamics::ReferenceGeometry {
                                area: reference.area,
                                span: reference.span,
                            },
                            derivatives: wingrock_dynamics::Derivatives::default(),
                        };
                        crate::case::check_derived(&case, choice, alpha.to_degrees()).map_err(|e| e.0)?;
                    }
                }
                continue;
            }
            AeroSource::Model(_) => continue,
        };
        let col = |v: &Option<Vec<f64>>, i: usize| v.as_ref().map_or(0.0, |v| v[i]);
        for (i, &alpha) in table.alpha.iter().enumerate() {
            let derivatives = wingrock_dynamics::Derivatives {
                cl0: col(&table.cl0, i),
                cl_beta: col(&table.cl_beta, i),
                cl_p0: col(&table.cl_p0, i),
                cl_pbeta: col(&table.cl_pbeta, i),
                cl_pp: col(&table.cl_pp, i),
                cl_r: col(&table.cl_r, i),
                cn0: col(&table.cn0, i),
                cn_beta: col(&table.cn_beta, i),
                cn_p0: col(&table.cn_p0, i),
                cn_pbeta: col(&table.cn_pbeta, i),
                cn_pp: col(&table.cn_pp, i),
                cn_r: col(&table.cn_r, i),
                cy0: col(&table.cy0, i),
                cy_beta: col(&table.cy_beta, i),
                cy_p: col(&table.cy_p, i),
                cy_r: col(&table.cy_r, i),
            };
            for f in flights {
                let case = wingrock_dynamics::Case {
                    flight: f.at(alpha),
                    mass: c.mass,
                    reference: wingrock_dynamics::ReferenceGeometry {
                        area: *area,
                        span: *span,
                    },
                    derivatives,
                };
                crate::case::check_derived(&case, choice, alpha.to_degrees()).map_err(|e| e.0)?;
            }
        }
    }
    Ok(())
}

fn derivative_table(d: &toml::Table, dof: Dof, alphas_deg: &[f64]) -> Result<DerivativeTable, String> {
    for key in d.keys() {
        if key != "alpha_deg" && !DERIVATIVE_KEYS.contains(&key.as_str()) {
            return Err(format!(
                "unknown key derivatives.{key}: expected alpha_deg or one of {}",
                DERIVATIVE_KEYS.join(", ")
            ));
        }
    }
    let table_alpha = match d.get("alpha_deg") {
        None => None,
        Some(toml::Value::Array(items)) => {
            if items.is_empty() {
                return Err("invalid derivatives.alpha_deg = []: expected at least one angle of attack".into());
            }
            let list =
                parse_alpha_list("derivatives.alpha_deg", &toml::Value::Array(items.clone())).map_err(|e| e.0)?;
            for w in list.windows(2) {
                if w[1] <= w[0] {
                    return Err(format!(
                        "invalid derivatives.alpha_deg = {}: expected strictly increasing angles of attack",
                        w[1]
                    ));
                }
            }
            Some(list)
        }
        Some(other) => {
            return Err(format!(
                "invalid derivatives.alpha_deg = {other}: expected a list of angles of attack (deg), one per table row"
            ));
        }
    };
    let (lo, hi) = alphas_deg
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &a| (l.min(a), h.max(a)));
    let rows_deg = match &table_alpha {
        Some(t) => {
            let (first, last) = (t[0], t[t.len() - 1]);
            // The table's own tolerance for a one-row table (rounding of deg -> rad).
            let tol = 1e-7;
            if lo < first - tol || hi > last + tol {
                let bad = if lo < first - tol { lo } else { hi };
                return Err(format!(
                    "invalid flight.alpha_deg = {bad}: expected angles of attack within the derivatives.alpha_deg table [{first}, {last}] (tables are not extrapolated)"
                ));
            }
            t.clone()
        }
        None if lo == hi => vec![lo],
        None => vec![lo, hi],
    };
    let n = rows_deg.len();
    let column = |key: &str| -> Result<Option<Vec<f64>>, String> {
        let field = format!("derivatives.{key}");
        match d.get(key) {
            None => Ok(None),
            Some(toml::Value::Float(x)) => Ok(Some(vec![finite(&field, *x).map_err(|e| e.0)?; n])),
            Some(toml::Value::Integer(i)) => Ok(Some(vec![*i as f64; n])),
            Some(toml::Value::Array(items)) if table_alpha.is_some() => {
                if items.len() != n {
                    return Err(format!(
                        "invalid {field} (a list of {} values): expected one value per derivatives.alpha_deg ({n})",
                        items.len()
                    ));
                }
                items
                    .iter()
                    .map(|x| match x {
                        toml::Value::Float(f) => finite(&field, *f).map_err(|e| e.0),
                        toml::Value::Integer(i) => Ok(*i as f64),
                        other => Err(format!("invalid {field} entry {other}: expected a number (per rad)")),
                    })
                    .collect::<Result<Vec<_>, _>>()
                    .map(Some)
            }
            Some(toml::Value::Array(_)) => Err(format!(
                "invalid {field}: a list needs derivatives.alpha_deg (one angle of attack per value)"
            )),
            Some(other) => Err(format!("invalid {field} = {other}: expected a number (per rad)")),
        }
    };
    for key in REQUIRED {
        if d.get(key).is_none() {
            return Err(format!("missing key derivatives.{key}: expected a number (per rad)"));
        }
    }
    if dof == Dof::Three {
        for key in THREE_DOF {
            if d.get(key).is_none() {
                return Err(format!(
                    "missing key derivatives.{key}: expected a number (per rad) (required for model.dof = 3)"
                ));
            }
        }
    }
    let cl_beta = column("Cl_beta")?;
    if table_alpha.is_none()
        && let Some(c) = &cl_beta
        && c[0] >= 0.0
    {
        return Err(format!(
            "invalid derivatives.Cl_beta = {}: expected Cl_beta < 0 (a restoring rolling moment; without it there is no roll oscillation)",
            c[0]
        ));
    }
    Ok(DerivativeTable {
        alpha: rows_deg.iter().map(|a| a.to_radians()).collect(),
        cl0: column("Cl_0")?,
        cl_beta,
        cl_p0: column("Cl_p0")?,
        cl_pbeta: column("Cl_pbeta")?,
        cl_pp: column("Cl_pp")?,
        cl_r: column("Cl_r")?,
        cn0: column("Cn_0")?,
        cn_beta: column("Cn_beta")?,
        cn_p0: column("Cn_p0")?,
        cn_pbeta: column("Cn_pbeta")?,
        cn_pp: column("Cn_pp")?,
        cn_r: column("Cn_r")?,
        cy0: column("CY_0")?,
        cy_beta: column("CY_beta")?,
        cy_p: column("CY_p")?,
        cy_r: column("CY_r")?,
        ..Default::default()
    })
}

fn experiment(e: &RawExperiment) -> Result<Experiment, String> {
    let source = match &e.source {
        Some(s) if !s.trim().is_empty() => s.clone(),
        _ => return Err("missing key experiment.source: expected where the measured points come from".into()),
    };
    let alpha = e
        .alpha_deg
        .clone()
        .ok_or("missing key experiment.alpha_deg: expected a list of angles of attack (deg)")?;
    for &a in &alpha {
        check_alpha("experiment.alpha_deg", a).map_err(|e| e.0)?;
    }
    let check = |field: &str, v: &Option<Vec<f64>>| -> Result<(), String> {
        if let Some(v) = v {
            if v.len() != alpha.len() {
                return Err(format!(
                    "invalid experiment.{field} (a list of {} values): expected one value per experiment.alpha_deg ({})",
                    v.len(),
                    alpha.len()
                ));
            }
            for &x in v {
                if !(x.is_finite() && x >= 0.0) {
                    return Err(format!(
                        "invalid experiment.{field} = {x}: expected a finite number >= 0"
                    ));
                }
            }
        }
        Ok(())
    };
    check("amplitude_deg", &e.amplitude_deg)?;
    check("period_s", &e.period_s)?;
    if e.amplitude_deg.is_none() && e.period_s.is_none() {
        return Err("missing key experiment.amplitude_deg or experiment.period_s: expected measured values".into());
    }
    Ok(Experiment {
        source,
        alpha_deg: alpha,
        amplitude_deg: e.amplitude_deg.clone(),
        period_s: e.period_s.clone(),
    })
}
