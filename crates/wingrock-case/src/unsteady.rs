//! The view of `wingrock unsteady`: the unsteady vortex lattice with leading-edge separation
//! (docs/unsteady.md). It reuses `[geometry]`, `[lattice]`, `[flight]` and `[mass]`, and adds
//! `[unsteady]`. Degrees and dimensional units come in; the lattice gets radians and c_r/V.

use crate::common::{Notes, unused_keys, unused_sections};
use crate::error::CaseError;
use crate::geometry::{build_geometry, build_lattice, count};
use crate::schema::{CaseDocument, MassTable, Units, UnsteadyTable};
use crate::values::{choice, need};
use wingrock_aero::{Geometry, LatticeSpec, Spacing};
use wingrock_unsteady::{
    Apex, FarWake, ForcedRoll, FreeRoll, Kutta, Motion, Precision, RollInertia, UnsteadyLattice, UnsteadyOptions,
    WakePenetration, separation_default,
};

/// The unsteady lattice per semispan when `[lattice]` is absent (docs/unsteady.md,
/// convergence): coarser than the steady default, because every step sums the whole wake.
pub const DEFAULT_UNSTEADY_LATTICE: (usize, usize) = (8, 8);

/// The motions of `[unsteady] motion` and `--motion`.
pub const MOTIONS: [&str; 3] = ["impulsive", "forced-roll", "free-roll"];

/// A parsed unsteady case, before the lattice is built.
#[derive(Debug, Clone)]
pub struct UnsteadyCase {
    /// The `name` key, or "unsteady case".
    pub name: String,
    /// Angle of attack, deg.
    pub alpha_deg: f64,
    /// The planform.
    pub geometry: Geometry,
    /// The ring lattice.
    pub spec: LatticeSpec,
    /// The lattice and wake options.
    pub options: UnsteadyOptions,
    /// The motion's name (one of [`MOTIONS`]).
    pub motion: String,
    /// c_r / V in seconds (None without `flight.speed`).
    pub time_unit_s: Option<f64>,
    /// Sections and keys of the file that the command does not use.
    pub notes: Notes,
    unsteady: UnsteadyTable,
    mass: Option<MassTable>,
    speed: Option<f64>,
    density: Option<f64>,
}

/// A built unsteady case: the factored lattice, the motion and its duration (c_r/V; 0 for a
/// free roll, which runs until it settles or reaches `max_time`).
pub struct UnsteadyRun {
    /// The factored lattice.
    pub lattice: UnsteadyLattice,
    /// The sting kinematics.
    pub motion: Motion,
    /// Duration in c_r/V.
    pub duration: f64,
    /// Notes found while building (mass keys the free-roll rig does not use).
    pub notes: Notes,
}

fn opt_finite(field: &str, v: Option<f64>) -> Result<Option<f64>, CaseError> {
    v.map(|x| need(field, Some(x), "a finite number")).transpose()
}

fn whole(field: &str, v: Option<i64>) -> Result<Option<usize>, CaseError> {
    count(field, v)
}

impl UnsteadyCase {
    /// Parse case text. `motion` and `alpha_deg` (deg) come from the command line and override
    /// `unsteady.motion` and `flight.alpha_deg`.
    pub fn parse(text: &str, motion: Option<&str>, alpha_deg: Option<f64>) -> Result<Self, CaseError> {
        let doc = CaseDocument::parse(text)?;
        let mut notes = unused_sections(
            &doc,
            &[
                "[reference]",
                "[geometry]",
                "[lattice]",
                "[flight]",
                "[mass]",
                "[unsteady]",
            ],
            "unsteady",
        );
        let g = doc
            .geometry
            .as_ref()
            .ok_or_else(|| CaseError::missing_table("geometry", "a planform for `wingrock unsteady`"))?;
        let r = doc.reference.clone().unwrap_or_default();
        let geometry = build_geometry(g, r.area, r.span)?;
        let spec = match &doc.lattice {
            Some(l) => {
                if l.wake_angle_deg.is_some() {
                    notes.push(
                        "note: lattice.wake_angle_deg is not used by `wingrock unsteady` (the wake is shed and convected)"
                            .into(),
                    );
                }
                build_lattice(l)?.0
            }
            None => LatticeSpec::new(DEFAULT_UNSTEADY_LATTICE.0, DEFAULT_UNSTEADY_LATTICE.1, Spacing::Uniform),
        };
        let flight = doc.flight.clone().unwrap_or_default();
        notes.extend(unused_keys(
            &[
                ("flight.mach", flight.mach.is_some()),
                ("flight.theta_deg", flight.theta_deg.is_some()),
                ("flight.gravity", flight.gravity.is_some()),
            ],
            "unsteady",
            " (incompressible, sting-mounted)",
        ));
        let alpha_deg = match alpha_deg {
            Some(a) => a,
            None => match &flight.alpha_deg {
                Some(toml::Value::Float(a)) => *a,
                Some(toml::Value::Integer(a)) => *a as f64,
                Some(v) => {
                    return Err(CaseError::invalid(
                        "flight.alpha_deg",
                        v,
                        "one angle in deg for `wingrock unsteady` (or give --alpha-deg)",
                    ));
                }
                None => {
                    return Err(CaseError::missing(
                        "flight.alpha_deg",
                        "an angle in deg, or give --alpha-deg",
                    ));
                }
            },
        };
        if !(alpha_deg.is_finite() && alpha_deg > -89.0 && alpha_deg < 89.0) {
            return Err(CaseError::invalid_number(
                "alpha_deg",
                alpha_deg,
                "an angle in deg within (-89, 89)",
            ));
        }
        let u = doc.unsteady.clone().unwrap_or_default();
        let motion = motion
            .map(str::to_string)
            .or(u.motion.clone())
            .unwrap_or_else(|| "impulsive".into());
        if !MOTIONS.contains(&motion.as_str()) {
            return Err(CaseError::invalid(
                "unsteady.motion",
                format!("\"{motion}\""),
                "\"impulsive\", \"forced-roll\" or \"free-roll\"",
            ));
        }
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
        options.sheet_core = opt_finite("unsteady.sheet_core", u.sheet_core)?;
        if let Some(x) = opt_finite("unsteady.max_node_speed", u.max_node_speed)? {
            options.max_node_speed = x;
        }
        if let Some(n) = whole("unsteady.max_wake_rings", u.max_wake_rings)? {
            options.max_wake_rings = n;
        }
        if let Some(w) = u.free_wake {
            options.free_wake = w;
        }
        options.far_wake = choice(
            "unsteady.far_wake",
            u.far_wake.as_deref(),
            &[
                ("semi-infinite", FarWake::SemiInfinite),
                ("truncate", FarWake::Truncate),
            ],
        )?;
        options.wake_convection = choice(
            "unsteady.wake_convection",
            u.wake_convection.as_deref(),
            &[("single", Precision::Single), ("double", Precision::Double)],
        )?;
        options.wake_influence = choice(
            "unsteady.wake_influence",
            u.wake_influence.as_deref(),
            &[("double", Precision::Double), ("single", Precision::Single)],
        )?;
        options.wake_penetration = choice(
            "unsteady.wake_penetration",
            u.wake_penetration.as_deref(),
            &[
                ("allowed", WakePenetration::Allowed),
                ("reflected", WakePenetration::Reflected),
            ],
        )?;
        options.apex = choice(
            "unsteady.apex",
            u.apex.as_deref(),
            &[("attached", Apex::Attached), ("shed", Apex::Shed)],
        )?;
        options.kutta = choice(
            "unsteady.kutta",
            u.kutta.as_deref(),
            &[
                ("explicit", Kutta::Explicit),
                ("implicit", Kutta::Implicit),
                ("implicit-trailing-edge", Kutta::ImplicitTrailingEdge),
            ],
        )?;
        // the ranges now, so that a bad value is refused before any note about the case is printed
        let options = options.validated()?;
        let time_unit_s = match flight.speed {
            Some(v) if v.is_finite() && v > 0.0 => Some(geometry.wing().right().root_chord() / v),
            Some(v) => return Err(CaseError::invalid_number("flight.speed", v, "a speed > 0")),
            None => None,
        };
        if motion != "free-roll" && doc.mass.is_some() {
            notes.push(format!(
                "note: [mass] is not used by `wingrock unsteady` with motion \"{motion}\" (only by free-roll)"
            ));
        }
        Ok(Self {
            name: doc.name.clone().unwrap_or_else(|| "unsteady case".into()),
            alpha_deg,
            geometry,
            spec,
            options,
            motion,
            time_unit_s,
            notes,
            unsteady: u,
            mass: doc.mass.clone(),
            speed: flight.speed,
            density: flight.density,
        })
    }

    /// Build and factor the lattice (the expensive step) and the motion.
    pub fn build(&self) -> Result<UnsteadyRun, CaseError> {
        let u = &self.unsteady;
        let mut notes = Notes::new();
        let lattice = UnsteadyLattice::new(&self.geometry, &self.spec, self.alpha_deg.to_radians(), self.options)?;
        let (s_ref, b_ref, _) = lattice.lattice().reference();
        let c_r = lattice.lattice().root_chord();
        let deg = |field: &str, v: Option<f64>, default: f64| -> Result<f64, CaseError> {
            Ok(opt_finite(field, v)?.unwrap_or(default).to_radians())
        };
        let hold = opt_finite("unsteady.hold", u.hold)?;
        let (motion, duration) = match self.motion.as_str() {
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
                    return Err(CaseError::invalid_number(
                        "unsteady.cycles",
                        cycles,
                        "a number of cycles in (0, 1000]",
                    ));
                }
                if k.is_nan() || k <= 0.0 {
                    return Err(CaseError::invalid_number(
                        "unsteady.reduced_frequency",
                        k,
                        "k = Omega b / 2V > 0",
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
            _ => {
                let m = self
                    .mass
                    .as_ref()
                    .ok_or_else(|| CaseError::missing_table("mass", "Ixx for the free-roll motion"))?;
                let ixx = need("mass.Ixx", m.Ixx, "the roll inertia about the body x axis (> 0)")?;
                for (k, v) in [("Izz", m.Izz), ("Ixz", m.Ixz), ("mass", m.mass)] {
                    if v.is_some() {
                        notes.push(format!("note: mass.{k} is not used by the 1-DOF free-to-roll rig"));
                    }
                }
                let v = self
                    .speed
                    .ok_or_else(|| CaseError::missing("flight.speed", "the tunnel speed for the free-roll motion"))?;
                let rho = self
                    .density
                    .ok_or_else(|| CaseError::missing("flight.density", "the air density for the free-roll motion"))?;
                let cf = opt_finite("mass.bearing_friction", m.bearing_friction)?.unwrap_or(0.0);
                // S and b from the lattice are in root chords: back to the case's units
                let inertia = RollInertia::from_dimensional(rho, v, ixx, cf, s_ref * c_r * c_r, b_ref * c_r, c_r)?;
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
                if let Some(n) = whole("unsteady.settle_cycles", u.settle_cycles)? {
                    f.settle_cycles = n;
                }
                if let Some(d) = opt_finite("unsteady.decay_floor_deg", u.decay_floor_deg)? {
                    f.decay_floor = d.to_radians();
                }
                (Motion::FreeRoll(f), 0.0)
            }
        };
        Ok(UnsteadyRun {
            lattice,
            motion,
            duration,
            notes,
        })
    }
}

/// What `wingrock identify` reads of an unsteady case beside [`UnsteadyCase`]: its α list and
/// the rig values it copies into the derivative-table case it writes (units, `[mass] Ixx`,
/// `flight.speed`, `flight.density`), as given.
#[derive(Debug, Clone)]
pub struct IdentifySource {
    /// The `name` key.
    pub name: Option<String>,
    /// The declared unit system.
    pub units: Option<Units>,
    /// `flight.speed`.
    pub speed: Option<f64>,
    /// `flight.density`.
    pub density: Option<f64>,
    /// `mass.Ixx`.
    pub ixx: Option<f64>,
    alpha_deg: Option<toml::Value>,
}

impl IdentifySource {
    /// Parse case text (the schema's key and type checks; values are checked by
    /// [`UnsteadyCase`] at each α).
    pub fn parse(text: &str) -> Result<Self, CaseError> {
        let doc = CaseDocument::parse(text)?;
        let flight = doc.flight.clone().unwrap_or_default();
        Ok(Self {
            name: doc.name.clone(),
            units: doc.units,
            speed: flight.speed,
            density: flight.density,
            ixx: doc.mass.as_ref().and_then(|m| m.Ixx),
            alpha_deg: flight.alpha_deg,
        })
    }

    /// The angles of attack, deg: `flag` (from the command line) when not empty, else
    /// `flight.alpha_deg`, one angle or a list.
    pub fn alphas_deg(&self, flag: &[f64]) -> Result<Vec<f64>, CaseError> {
        if !flag.is_empty() {
            return Ok(flag.to_vec());
        }
        let v = self.alpha_deg.as_ref().ok_or_else(|| {
            CaseError::missing(
                "flight.alpha_deg",
                "an angle, a list of angles or a range { from, to, step } in deg, or give --alpha-deg",
            )
        })?;
        crate::values::parse_alpha_list("flight.alpha_deg", v)
    }
}

/// The sweep of the unsteady lattice through the paper's theory (`[model] aero = "unsteady"`,
/// docs/unsteady.md, "Sweeps"): per α, the Eq. 2–3 derivatives identified from forced-roll
/// cycles, the theory's cycle from them, and on request (`[sweep] free_roll = true`) a
/// free-to-roll run of the same lattice. The lattice, wake and rig come from the sections that
/// `wingrock unsteady` reads ([`UnsteadyCase`], built at each α).
#[derive(Debug, Clone, PartialEq)]
pub struct UnsteadySweep {
    /// The angles of attack, deg, in the order written.
    pub alphas_deg: Vec<f64>,
    /// Whether each α is confirmed by a free-to-roll run.
    pub free_roll: bool,
    /// Whether each α also runs the outer iteration with the derivatives re-identified at the
    /// average dynamic conditions of each iterate (`[sweep] average_conditions = true`).
    pub average_conditions: bool,
}

impl UnsteadySweep {
    /// `Some` when the case asks for the unsteady lattice (`model.aero = "unsteady"`); the keys
    /// of `[model]` and `[sweep]` that this sweep cannot honour are errors, not silent drops.
    pub fn detect(text: &str) -> Result<Option<Self>, CaseError> {
        let doc = CaseDocument::parse(text)?;
        let Some(m) = doc.model.as_ref() else {
            return Ok(None);
        };
        if m.aero.as_deref() != Some("unsteady") {
            return Ok(None);
        }
        if doc.geometry.is_none() {
            return Err(CaseError::missing_table(
                "geometry",
                "a planform for model.aero = \"unsteady\"",
            ));
        }
        if doc.derivatives.is_some() {
            return Err(CaseError::conflict(
                "[derivatives] with model.aero = \"unsteady\"",
                "a planform only: the lattice identifies the derivatives",
            ));
        }
        if let Some(d) = m.dof
            && d != 1
        {
            return Err(CaseError::invalid(
                "model.dof",
                d,
                "1 with model.aero = \"unsteady\" (the free-to-roll rig has one degree of freedom)",
            ));
        }
        let unused = |key: &str, given: bool| -> Result<(), CaseError> {
            if given {
                Err(CaseError::not_used(
                    key,
                    "with model.aero = \"unsteady\"",
                    "the keys of the unsteady sweep: model.dof, sweep.free_roll, sweep.average_conditions and the sections of `wingrock unsteady`",
                ))
            } else {
                Ok(())
            }
        };
        unused("model.method", m.method.is_some())?;
        unused("model.kinematics", m.kinematics.is_some())?;
        unused("model.reading", m.reading.is_some())?;
        unused("model.beta_update", m.beta_update.is_some())?;
        let sweep = doc.sweep.clone().unwrap_or_default();
        unused("sweep.speeds", sweep.speeds.is_some())?;
        unused("sweep.loops_alpha_deg", sweep.loops_alpha_deg.is_some())?;
        unused("sweep.configuration", sweep.configuration.is_some())?;
        unused("sweep.max_memory_mib", sweep.max_memory_mib.is_some())?;
        let alpha = doc
            .flight
            .as_ref()
            .and_then(|f| f.alpha_deg.as_ref())
            .ok_or_else(|| CaseError::missing("flight.alpha_deg", "the angles of attack of the sweep, deg"))?;
        let alphas_deg = crate::values::parse_alpha_list("flight.alpha_deg", alpha)?;
        let free_roll = sweep.free_roll.unwrap_or(false);
        let average_conditions = sweep.average_conditions.unwrap_or(false);
        let rig = || {
            let mass = doc.mass.as_ref().and_then(|m| m.Ixx);
            let f = doc.flight.as_ref();
            mass.is_some() && f.and_then(|f| f.speed).is_some() && f.and_then(|f| f.density).is_some()
        };
        if free_roll && !rig() {
            return Err(CaseError::missing(
                "mass.Ixx, flight.speed and flight.density",
                "the free-to-roll rig that sweep.free_roll = true runs",
            ));
        }
        if average_conditions && !rig() {
            return Err(CaseError::missing(
                "mass.Ixx, flight.speed and flight.density",
                "the rig whose cycle sweep.average_conditions = true iterates",
            ));
        }
        Ok(Some(Self {
            alphas_deg,
            free_roll,
            average_conditions,
        }))
    }
}
