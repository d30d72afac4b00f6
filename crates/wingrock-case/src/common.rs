//! The parts every view reads the same way: `[model]` choices, `[mass]`, the name, and the
//! notes on sections a command does not use.

use crate::error::{CaseError, num};
use crate::schema::{CaseDocument, MassTable, ModelTable};
use crate::values::{choice, optional_finite, optional_positive, positive, positive_for_3dof};
use wingrock_dynamics::{Kinematics, MassProperties};
use wingrock_solver::{Dof, Method};

/// Sections and keys present in a case that the command reading it does not use, one line each
/// (`note: [sweep] is not used by `wingrock predict``), for the caller to show. A key a command
/// could use but cannot take in the form given is an error instead.
pub type Notes = Vec<String>;

/// `[model]` dof, method and kinematics.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModelChoice {
    /// Degrees of freedom: 1 (Eq. 5) or 3 (Eqs. 12–14).
    pub dof: Dof,
    /// The 3-DOF method (the 1-DOF model ignores it).
    pub method: Method,
    /// Small-angle (paper) or exact kinematics.
    pub kinematics: Kinematics,
}

pub(crate) fn model_choice(m: Option<&ModelTable>) -> Result<ModelChoice, CaseError> {
    let dof = match m.and_then(|m| m.dof) {
        None | Some(1) => Dof::One,
        Some(3) => Dof::Three,
        Some(n) => return Err(CaseError::invalid("model.dof", n, "1 or 3")),
    };
    let method = choice(
        "model.method",
        m.and_then(|m| m.method.as_deref()),
        &[("paper", Method::Paper), ("harmonic-balance", Method::HarmonicBalance)],
    )?;
    let kinematics = choice(
        "model.kinematics",
        m.and_then(|m| m.kinematics.as_deref()),
        &[("paper", Kinematics::Paper), ("exact", Kinematics::Exact)],
    )?;
    Ok(ModelChoice {
        dof,
        method,
        kinematics,
    })
}

/// `[mass]` for the model's degrees of freedom. The 1-DOF model needs only I_xx; mass and I_zz
/// are checked if given and otherwise NaN (not used, and serialised as null), and I_xz is 0
/// (it couples roll to yaw only in the 3-DOF model). `predict` and `sweep` used to differ here
/// (docs/case-files.md).
pub(crate) fn mass(m: Option<&MassTable>, dof: Dof) -> Result<MassProperties, CaseError> {
    let m = m.ok_or_else(|| CaseError::missing_table("mass", "Ixx (and mass, Izz for model.dof = 3)"))?;
    let ixx = positive("mass.Ixx", m.Ixx)?;
    let ixz = optional_finite("mass.Ixz", m.Ixz)?.unwrap_or(0.0);
    Ok(match dof {
        Dof::One => MassProperties {
            mass: optional_positive("mass.mass", m.mass)?.unwrap_or(f64::NAN),
            ixx,
            izz: optional_positive("mass.Izz", m.Izz)?.unwrap_or(f64::NAN),
            ixz: 0.0,
        },
        Dof::Three => {
            let p = MassProperties {
                mass: positive_for_3dof("mass.mass", m.mass)?,
                ixx,
                izz: positive_for_3dof("mass.Izz", m.Izz)?,
                ixz,
            };
            if p.ixz * p.ixz >= p.ixx * p.izz {
                return Err(CaseError::invalid("mass.Ixz", num(p.ixz), "|Ixz| < sqrt(Ixx Izz)"));
            }
            p
        }
    })
}

pub(crate) fn name(doc: &CaseDocument, default_name: &str) -> String {
    doc.name.clone().unwrap_or_else(|| default_name.to_string())
}

/// A note for each section of `doc` that `command` does not read (`used`).
pub(crate) fn unused_sections(doc: &CaseDocument, used: &[&str], command: &str) -> Notes {
    doc.sections()
        .into_iter()
        .filter(|s| !used.contains(s))
        .map(|s| format!("note: {s} is not used by `wingrock {command}`"))
        .collect()
}

/// A note for each key given that `command` does not read.
pub(crate) fn unused_keys(keys: &[(&str, bool)], command: &str, why: &str) -> Notes {
    keys.iter()
        .filter(|(_, present)| *present)
        .map(|(k, _)| format!("note: {k} is not used by `wingrock {command}`{why}"))
        .collect()
}
