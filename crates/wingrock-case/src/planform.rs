//! The view of `wingrock derivatives` and `wingrock aero`: a planform for the steady vortex
//! lattice, its effects and the report's average condition (docs/aero-model.md). A sweep case
//! with `[geometry]` is a planform case too.

use crate::common::{Notes, unused_keys, unused_sections};
use crate::error::CaseError;
use crate::geometry::{default_lattice, geometry_and_lattice};
use crate::schema::CaseDocument;
use crate::values::{angle_deg, choice, need};
use crate::vortex_lift::{AverageCondition, average_condition, effects};
use wingrock_aero::{Geometry, LatticeSpec, NonlinearOptions, SolverOptions};

/// A parsed planform case.
#[derive(Debug, Clone)]
pub struct PlanformCase {
    /// The `name` key, or the default name given to the parser.
    pub name: String,
    /// The planform with its reference values.
    pub geometry: Geometry,
    /// The lattice (`[lattice]`, or [`default_lattice`]).
    pub spec: LatticeSpec,
    /// Mach number and wake of `[flight]` and `[lattice]`.
    pub options: SolverOptions,
    /// Angles of attack, deg (the file's, or those given to [`PlanformCase::parse`]).
    pub alphas_deg: Vec<f64>,
    /// The nonlinear model's effects (`[vortex_lift]`; every effect off with `model.aero =
    /// "potential"`).
    pub nonlinear: NonlinearOptions,
    /// `model.aero = "potential"`: the case asks for potential flow only.
    pub potential: bool,
    /// The average dynamic condition of the nonlinear report.
    pub average: AverageCondition,
    /// Sections and keys of the file that these commands do not use.
    pub notes: Notes,
}

/// α for a planform: any angle in (-90, 90) deg (the lattice has no sin α > 0 premise).
fn alpha_list(field: &str, v: &toml::Value) -> Result<Vec<f64>, CaseError> {
    let number = |x: &toml::Value| -> Result<f64, CaseError> {
        match x {
            toml::Value::Float(f) => angle_deg(field, *f),
            toml::Value::Integer(i) => angle_deg(field, *i as f64),
            other => Err(CaseError::invalid(field, other, "a number or a list of numbers (deg)")),
        }
    };
    match v {
        toml::Value::Array(items) if items.is_empty() => {
            Err(CaseError::invalid(field, "[]", "at least one angle of attack"))
        }
        toml::Value::Array(items) => items.iter().map(number).collect(),
        toml::Value::Table(_) => crate::values::parse_alpha_list(field, v)?
            .into_iter()
            .map(|a| angle_deg(field, a))
            .collect(),
        other => Ok(vec![number(other)?]),
    }
}

impl PlanformCase {
    /// The nonlinear effects and the average condition of a case without `[vortex_lift]` (for
    /// a planform that comes from elsewhere, e.g. `wingrock derivatives --avl FILE`).
    pub fn defaults() -> (NonlinearOptions, AverageCondition) {
        (
            NonlinearOptions::default(),
            average_condition(None).expect("the defaults are valid"),
        )
    }

    /// Parse case text; `alphas_deg` (deg, from the command line), when not empty, replace the
    /// file's `flight.alpha_deg`, which is then not needed. `command` names the command in
    /// the notes.
    pub fn parse(text: &str, default_name: &str, alphas_deg: &[f64], command: &str) -> Result<Self, CaseError> {
        let doc = CaseDocument::parse(text)?;
        if doc.units.is_none() {
            return Err(CaseError::missing("units", "\"US\" or \"SI\""));
        }
        let g = doc
            .geometry
            .as_ref()
            .ok_or_else(|| CaseError::missing_table("geometry", format!("a planform for `wingrock {command}`")))?;
        let r = doc.reference.clone().unwrap_or_default();
        // without [lattice], the sweep's default, so that a sweep case gives the derivatives its
        // sweep used
        let (geometry, spec, wake) = geometry_and_lattice(g, doc.lattice.as_ref(), r.area, r.span, default_lattice())?;
        let m = doc.model.clone().unwrap_or_default();
        let potential = !choice(
            "model.aero",
            m.aero.as_deref(),
            &[("vortex-lift", true), ("potential", false)],
        )?;
        let nonlinear = effects(doc.vortex_lift.as_ref())?;
        let average = average_condition(doc.vortex_lift.as_ref())?;
        let flight = doc.flight.clone().unwrap_or_default();
        let mach = flight.mach.map_or(Ok(0.0), crate::sweep::mach_number)?;
        // used by predict/simulate/sweep; checked, not used here (coefficients are nondimensional)
        for (k, v) in [
            ("speed", flight.speed),
            ("density", flight.density),
            ("theta_deg", flight.theta_deg),
            ("gravity", flight.gravity),
        ] {
            if let Some(x) = v {
                need(&format!("flight.{k}"), Some(x), "a finite number")?;
            }
        }
        let alphas_deg = if alphas_deg.is_empty() {
            match &flight.alpha_deg {
                Some(v) => alpha_list("flight.alpha_deg", v)?,
                None => {
                    return Err(CaseError::missing(
                        "flight.alpha_deg",
                        "a number or a list of numbers (deg), or give --alpha-deg",
                    ));
                }
            }
        } else {
            alphas_deg
                .iter()
                .map(|&a| angle_deg("--alpha-deg", a))
                .collect::<Result<_, _>>()?
        };
        let mut notes = unused_sections(
            &doc,
            &[
                "[reference]",
                "[flight]",
                "[model]",
                "[geometry]",
                "[lattice]",
                "[vortex_lift]",
            ],
            command,
        );
        notes.extend(unused_keys(
            &[
                ("model.dof", m.dof.is_some()),
                ("model.method", m.method.is_some()),
                ("model.kinematics", m.kinematics.is_some()),
                ("model.reading", m.reading.is_some()),
                ("model.beta_update", m.beta_update.is_some()),
            ],
            command,
            " (a key of other commands; vortex_lift.reading sets the reading of the report)",
        ));
        Ok(Self {
            name: crate::common::name(&doc, default_name),
            geometry,
            spec,
            options: SolverOptions {
                mach,
                wake,
                ..SolverOptions::default()
            },
            alphas_deg,
            nonlinear,
            potential,
            average,
            notes,
        })
    }
}
