//! The view of `wingrock sweep` (README "Sweep cases").
//!
//! A sweep case is a `predict` case whose aerodynamics come from either `[geometry]` (the
//! vortex-lattice model; `[lattice]` and `[vortex_lift]` optional) or `[derivatives]` (user
//! data: constants, or a per-α table when `derivatives.alpha_deg` is given), never both.
//! `[flight] alpha_deg` may be a range `{ from, to, step }`. An optional `[sweep]` table adds
//! flight speeds, extra configurations (patches of the base case's tables) and the α of the
//! cycle details; an optional `[experiment]` table gives measured points for the plots.

use crate::common::{Notes, mass, model_choice, unused_keys, unused_sections};
use crate::error::{CaseError, TomlError};
use crate::geometry::{default_lattice, geometry_and_lattice};
use crate::schema::{CaseDocument, ExperimentTable, Units};
use crate::values::{
    ALPHA_EXPECTED, check_alpha, choice, optional_finite, parse_alpha_list, positive, standard_gravity,
};
use wingrock_aero::{NonlinearOptions, Reading, SolverOptions};
use wingrock_solver::{BetaUpdate, Dof, OuterIterationOptions};
use wingrock_sweep::{AeroSource, Configuration, DetailSelection, FlightPoint, Pitch, SweepOptions, SweepSpec};

/// Largest number of extra configurations in `[sweep]` (each builds its own model).
pub const MAX_CONFIGURATIONS: usize = 64;
/// Largest number of speeds in `[sweep]`.
pub const MAX_SPEEDS: usize = 64;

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

impl AeroKind {
    /// The name of the table (`geometry`, `derivatives`), as in results.json.
    pub fn name(self) -> &'static str {
        match self {
            Self::Geometry => "geometry",
            Self::Derivatives => "derivatives",
        }
    }
}

/// A parsed and validated sweep case.
#[derive(Debug, Clone)]
pub struct SweepCase {
    /// The `name` key, or the default name given to the parser.
    pub name: String,
    /// Where the aerodynamics come from.
    pub aero: AeroKind,
    /// Angles of attack, deg, in file order.
    pub alphas_deg: Vec<f64>,
    /// Measured points, if any.
    pub experiment: Option<Experiment>,
    /// The sweep to run (radians inside).
    pub spec: SweepSpec,
    /// Sections and keys of the file that the sweep does not use.
    pub notes: Notes,
    /// The `[uncertainty]` table, applied to each point's identified derivatives.
    pub uncertainty: Option<wingrock_sweep::uncertainty::UncertaintySpec>,
}

/// Everything but the aerodynamics that every configuration shares.
struct Shared<'a> {
    dof: Dof,
    aero: AeroKind,
    mach: f64,
    vortex_lift: bool,
    alphas_deg: &'a [f64],
}

impl SweepCase {
    /// Parse and validate a sweep case.
    pub fn parse(text: &str, default_name: &str) -> Result<Self, CaseError> {
        let doc = CaseDocument::parse(text)?;
        // The configuration patches merge over the document as a TOML table; parsing the text
        // into the typed document first keeps the line numbers of its errors.
        let table: toml::Table = toml::from_str(text).map_err(|e| CaseError::Toml(TomlError::new(&e, text)))?;
        Self::from_document(&doc, &table, default_name)
    }

    fn from_document(raw: &CaseDocument, doc: &toml::Table, default_name: &str) -> Result<Self, CaseError> {
        if raw.polynomial.is_some() && raw.geometry.is_none() && raw.derivatives.is_none() {
            return Err(CaseError::not_used(
                "[polynomial]",
                "by `wingrock sweep`",
                "[geometry] or [derivatives] (a polynomial model holds at the one alpha it was fitted at: run `wingrock predict` or `wingrock simulate`)",
            ));
        }
        let units = raw
            .units
            .ok_or_else(|| CaseError::missing("units", "\"US\" or \"SI\""))?;
        let m = raw.model.as_ref();
        let model = model_choice(m)?;
        let aero = match (&raw.geometry, &raw.derivatives) {
            (Some(_), Some(_)) => {
                return Err(CaseError::conflict(
                    "both [geometry] and [derivatives]",
                    "one source of aerodynamics (the vortex lattice or user derivatives)",
                ));
            }
            (None, None) => {
                return Err(CaseError::missing_table(
                    "geometry] or [derivatives",
                    "a planform (vortex lattice) or user derivatives",
                ));
            }
            (Some(_), None) => AeroKind::Geometry,
            (None, Some(_)) => AeroKind::Derivatives,
        };
        if m.and_then(|m| m.aero.as_deref()) == Some("unsteady") {
            return Err(CaseError::invalid(
                "model.aero",
                "\"unsteady\"",
                "\"vortex-lift\" or \"potential\" here: an unsteady sweep is read by `UnsteadySweep` (`wingrock sweep` dispatches to it)",
            ));
        }
        if raw.sweep.as_ref().and_then(|s| s.free_roll).is_some() {
            return Err(CaseError::not_used(
                "sweep.free_roll",
                "without model.aero = \"unsteady\"",
                "a free-to-roll confirmation only of the unsteady lattice's sweep",
            ));
        }
        if raw.sweep.as_ref().and_then(|s| s.average_conditions).is_some() {
            return Err(CaseError::not_used(
                "sweep.average_conditions",
                "without model.aero = \"unsteady\"",
                "the re-identification at the average dynamic conditions only of the unsteady lattice's sweep",
            ));
        }
        let vortex_lift = choice(
            "model.aero",
            m.and_then(|m| m.aero.as_deref()),
            &[("vortex-lift", true), ("potential", false)],
        )?;
        if aero == AeroKind::Derivatives && m.and_then(|m| m.aero.as_ref()).is_some() {
            return Err(CaseError::not_used(
                "model.aero",
                "with [derivatives]",
                "an aerodynamic model only with [geometry]",
            ));
        }
        if aero == AeroKind::Derivatives && raw.vortex_lift.is_some() {
            return Err(CaseError::not_used(
                "[vortex_lift]",
                "with [derivatives]",
                "vortex-lift options only with [geometry]",
            ));
        }
        // R1 is the paper's reading for its aerodynamic code; for user derivatives in the Eq. 3
        // form R3 is exact, so the sweep then agrees with `wingrock predict` (docs/theory.md §3).
        let default_reading = match aero {
            AeroKind::Geometry => Reading::Paper,
            AeroKind::Derivatives => Reading::Consistent,
        };
        let reading = match m.and_then(|m| m.reading.as_deref()) {
            None => default_reading,
            r => choice(
                "model.reading",
                r,
                &[("paper", Reading::Paper), ("consistent", Reading::Consistent)],
            )?,
        };
        let beta_update = choice(
            "model.beta_update",
            m.and_then(|m| m.beta_update.as_deref()),
            &[
                ("sin-alpha", BetaUpdate::SinAlpha),
                ("mode-ratio", BetaUpdate::ModeRatio),
            ],
        )?;

        let flight = raw
            .flight
            .as_ref()
            .ok_or_else(|| CaseError::missing_table("flight", "speed, density and alpha_deg"))?;
        let speed = positive("flight.speed", flight.speed)?;
        let density = positive("flight.density", flight.density)?;
        let alphas_deg = match &flight.alpha_deg {
            None => return Err(CaseError::missing("flight.alpha_deg", ALPHA_EXPECTED)),
            Some(v) => parse_alpha_list("flight.alpha_deg", v)?,
        };
        let theta = optional_finite("flight.theta_deg", flight.theta_deg)?;
        let gravity = match optional_finite("flight.gravity", flight.gravity)? {
            Some(g) if g < 0.0 => return Err(CaseError::invalid_number("flight.gravity", g, "a number >= 0")),
            Some(g) => g,
            None => standard_gravity(units),
        };
        let mach = match flight.mach {
            None => 0.0,
            Some(_) if aero == AeroKind::Derivatives => {
                return Err(CaseError::not_used(
                    "flight.mach",
                    "with [derivatives]",
                    "a Mach number only with [geometry]",
                ));
            }
            Some(x) => mach_number(x)?,
        };
        let pitch = match theta {
            None => Pitch::FlightPath { gamma: 0.0 },
            Some(t) => Pitch::Fixed { theta: t.to_radians() },
        };
        let speed_unit = match units {
            Units::US => "ft/s",
            Units::SI => "m/s",
        };
        let sweep = raw.sweep.as_ref();
        let max_model_memory = match sweep.and_then(|s| s.max_memory_mib) {
            None => wingrock_sweep::spec::DEFAULT_MAX_MODEL_MEMORY,
            // 1 MiB to 1 TiB: a budget, not an allocation.
            Some(m) if (1..=1 << 20).contains(&m) => (m as u64) << 20,
            Some(m) => {
                return Err(CaseError::invalid(
                    "sweep.max_memory_mib",
                    m,
                    "a memory budget of 1 to 1048576 MiB",
                ));
            }
        };
        let mut speeds = vec![speed];
        if let Some(list) = sweep.and_then(|s| s.speeds.as_ref()) {
            if list.is_empty() || list.len() > MAX_SPEEDS {
                return Err(CaseError::invalid(
                    "sweep.speeds",
                    format!("a list of {} numbers", list.len()),
                    format!("1 to {MAX_SPEEDS} speeds"),
                ));
            }
            for &v in list {
                positive("sweep.speeds", Some(v))?;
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
        let shared = Shared {
            dof: model.dof,
            aero,
            mach,
            vortex_lift,
            alphas_deg: &alphas_deg,
        };
        let base_name = crate::common::name(raw, default_name);
        let mut configurations = vec![configuration(raw, base_name.clone(), &shared)?];
        if let Some(patches) = sweep.and_then(|s| s.configuration.as_ref()) {
            if patches.len() > MAX_CONFIGURATIONS {
                return Err(CaseError::invalid(
                    "sweep.configuration",
                    format!("a list of {} tables", patches.len()),
                    format!("at most {MAX_CONFIGURATIONS}"),
                ));
            }
            for (i, patch) in patches.iter().enumerate() {
                let at = format!("sweep.configuration[{i}]");
                let name = patched_name(patch, &at)?;
                let merged = patched(doc, patch, &at)?;
                let raw_i: CaseDocument = toml::Value::Table(merged).try_into().map_err(|e: toml::de::Error| {
                    CaseError::Toml(TomlError {
                        location: None,
                        key: None,
                        message: e.message().trim().replace('\n', " "),
                    })
                    .at(&at)
                })?;
                configurations.push(configuration(&raw_i, name, &shared).map_err(|e| e.at(&at))?);
            }
        }

        let details = match sweep.and_then(|s| s.loops_alpha_deg.as_ref()) {
            None => DetailSelection::AtMaxAmplitude,
            Some(v) => {
                let list = parse_alpha_list("sweep.loops_alpha_deg", v)?;
                let mut rad = Vec::with_capacity(list.len());
                for a in list {
                    // the swept α itself, so that the detail matches its point exactly
                    let k = alphas_deg.iter().position(|&s| (s - a).abs() <= 1e-6).ok_or_else(|| {
                        CaseError::invalid_number("sweep.loops_alpha_deg", a, "one of the swept flight.alpha_deg")
                    })?;
                    rad.push(alphas_rad[k]);
                }
                DetailSelection::Alphas(rad)
            }
        };
        let experiment = raw.experiment.as_ref().map(experiment).transpose()?;
        check_table_scales(&configurations, &flights, &alphas_rad, model.dof)?;

        let mut notes = unused_sections(
            raw,
            &[
                "[reference]",
                "[mass]",
                "[flight]",
                "[derivatives]",
                "[model]",
                "[geometry]",
                "[lattice]",
                "[vortex_lift]",
                "[sweep]",
                "[experiment]",
                "[uncertainty]",
            ],
            "sweep",
        );
        let v = raw.vortex_lift.clone().unwrap_or_default();
        notes.extend(unused_keys(
            &[
                (
                    "mass.bearing_friction",
                    raw.mass.as_ref().is_some_and(|m| m.bearing_friction.is_some()),
                ),
                ("vortex_lift.beta_ave_deg", v.beta_ave_deg.is_some()),
                ("vortex_lift.pbar_ave", v.pbar_ave.is_some()),
                ("vortex_lift.reading", v.reading.is_some()),
            ],
            "sweep",
            " (the sweep iterates the average condition; model.reading sets its reading)",
        ));
        let spec = SweepSpec {
            configurations,
            flights,
            alphas: alphas_rad,
            options: SweepOptions {
                outer: OuterIterationOptions {
                    dof: model.dof,
                    method: model.method,
                    kinematics: model.kinematics,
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
            wingrock_sweep::uncertainty::validate(u).map_err(CaseError::Uncertainty)?;
        }
        Ok(Self {
            name: base_name,
            aero,
            alphas_deg,
            experiment,
            spec,
            notes,
            uncertainty: raw.uncertainty.clone(),
        })
    }
}

/// `flight.mach` for the Prandtl–Glauert lattice.
pub(crate) fn mach_number(x: f64) -> Result<f64, CaseError> {
    if x.is_finite() && (0.0..0.99).contains(&x) {
        Ok(x)
    } else {
        Err(CaseError::invalid_number(
            "flight.mach",
            x,
            "a Mach number in [0, 0.99) (Prandtl-Glauert)",
        ))
    }
}

fn patched_name(patch: &toml::Table, at: &str) -> Result<String, CaseError> {
    const PATCHABLE: [&str; 7] = [
        "name",
        "geometry",
        "lattice",
        "vortex_lift",
        "mass",
        "derivatives",
        "reference",
    ];
    if let Some(key) = patch.keys().find(|k| !PATCHABLE.contains(&k.as_str())) {
        return Err(CaseError::unknown(
            format!("{at}.{key}"),
            "name and tables to override (geometry, lattice, vortex_lift, mass, derivatives, reference)",
        ));
    }
    match patch.get("name") {
        Some(toml::Value::String(s)) if !s.trim().is_empty() => Ok(s.clone()),
        Some(other) => Err(CaseError::invalid(format!("{at}.name"), other, "a non-empty string")),
        None => Err(CaseError::missing(format!("{at}.name"), "a name for the configuration")),
    }
}

/// The base case with `patch`'s tables merged key by key over its own (one level deep; a
/// `geometry.fin` table replaces the base's fin whole).
fn patched(doc: &toml::Table, patch: &toml::Table, at: &str) -> Result<toml::Table, CaseError> {
    let mut merged = doc.clone();
    merged.remove("sweep");
    merged.remove("experiment");
    merged.remove("name");
    for (key, value) in patch {
        if key == "name" {
            continue;
        }
        let toml::Value::Table(over) = value else {
            return Err(CaseError::invalid(
                format!("{at}.{key}"),
                value,
                "a table of keys to override",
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

fn configuration(raw: &CaseDocument, name: String, shared: &Shared<'_>) -> Result<Configuration, CaseError> {
    let mass = mass(raw.mass.as_ref(), shared.dof)?;
    let source = match shared.aero {
        AeroKind::Geometry => {
            let g = raw.geometry.as_ref().ok_or_else(|| {
                CaseError::missing_table(
                    "geometry",
                    "a planform: every configuration of a [geometry] case needs one",
                )
            })?;
            if raw.derivatives.is_some() {
                return Err(CaseError::conflict(
                    "both [geometry] and [derivatives]",
                    "one source of aerodynamics",
                ));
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
                    mach: shared.mach,
                    wake,
                    threads: 1,
                    ..SolverOptions::default()
                },
                nonlinear: if shared.vortex_lift {
                    crate::vortex_lift::effects(raw.vortex_lift.as_ref())?
                } else {
                    NonlinearOptions::potential()
                },
            }
        }
        AeroKind::Derivatives => {
            if raw.lattice.is_some() {
                return Err(CaseError::not_used(
                    "[lattice]",
                    "with [derivatives]",
                    "a lattice only with [geometry]",
                ));
            }
            let d = raw
                .derivatives
                .as_ref()
                .ok_or_else(|| CaseError::missing_table("derivatives", "the derivatives per rad"))?;
            let r = raw
                .reference
                .as_ref()
                .ok_or_else(|| CaseError::missing_table("reference", "area and span for the derivatives"))?;
            let area = positive("reference.area", r.area)?;
            let span = positive("reference.span", r.span)?;
            AeroSource::Polynomial {
                table: crate::derivatives::table(d, shared.dof, shared.alphas_deg)?,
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

/// The derived-quantity overflow check of `predict` cases for every derivative-table row,
/// configuration and flight, so that an overflow names the user's keys when the case is read
/// instead of surfacing as an infinite Ω² at one point. For a `[geometry]` configuration the
/// derivatives are not known before the model is built: its dynamic-pressure and inertia scales
/// are checked (with the geometry's S and b) at every swept α.
fn check_table_scales(
    configurations: &[Configuration],
    flights: &[FlightPoint],
    alphas: &[f64],
    dof: Dof,
) -> Result<(), CaseError> {
    for c in configurations {
        let (rows, reference): (Vec<(f64, wingrock_dynamics::Derivatives)>, _) = match &c.aero {
            AeroSource::Polynomial { table, span, area } => (
                table
                    .alpha
                    .iter()
                    .enumerate()
                    .map(|(i, &a)| (a, crate::derivatives::table_row(table, i)))
                    .collect(),
                wingrock_dynamics::ReferenceGeometry {
                    area: *area,
                    span: *span,
                },
            ),
            AeroSource::VortexLattice { geometry, .. } | AeroSource::PotentialLattice { geometry, .. } => {
                let r = geometry.reference();
                (
                    alphas
                        .iter()
                        .map(|&a| (a, wingrock_dynamics::Derivatives::default()))
                        .collect(),
                    wingrock_dynamics::ReferenceGeometry {
                        area: r.area,
                        span: r.span,
                    },
                )
            }
            AeroSource::Model(_) => continue,
        };
        for (alpha, derivatives) in rows {
            for f in flights {
                let case = wingrock_dynamics::Case {
                    flight: f.at(alpha),
                    mass: c.mass,
                    reference,
                    derivatives,
                };
                crate::predict::check_derived(&case, dof, alpha.to_degrees())?;
            }
        }
    }
    Ok(())
}

fn experiment(e: &ExperimentTable) -> Result<Experiment, CaseError> {
    let source = match &e.source {
        Some(s) if !s.trim().is_empty() => s.clone(),
        _ => {
            return Err(CaseError::missing(
                "experiment.source",
                "where the measured points come from",
            ));
        }
    };
    let alpha = e
        .alpha_deg
        .clone()
        .ok_or_else(|| CaseError::missing("experiment.alpha_deg", "a list of angles of attack (deg)"))?;
    for &a in &alpha {
        check_alpha("experiment.alpha_deg", a)?;
    }
    let check = |field: &str, v: &Option<Vec<f64>>| -> Result<(), CaseError> {
        let Some(v) = v else { return Ok(()) };
        if v.len() != alpha.len() {
            return Err(CaseError::invalid(
                format!("experiment.{field}"),
                format!("a list of {} values", v.len()),
                format!("one value per experiment.alpha_deg ({})", alpha.len()),
            ));
        }
        if let Some(&x) = v.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
            return Err(CaseError::invalid_number(
                format!("experiment.{field}"),
                x,
                "a finite number >= 0",
            ));
        }
        Ok(())
    };
    check("amplitude_deg", &e.amplitude_deg)?;
    check("period_s", &e.period_s)?;
    if e.amplitude_deg.is_none() && e.period_s.is_none() {
        return Err(CaseError::missing(
            "experiment.amplitude_deg or experiment.period_s",
            "measured values",
        ));
    }
    Ok(Experiment {
        source,
        alpha_deg: alpha,
        amplitude_deg: e.amplitude_deg.clone(),
        period_s: e.period_s.clone(),
    })
}
