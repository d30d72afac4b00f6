//! Value checks shared by every view: finiteness and sign, angles, the α list and range, and
//! the choice keys. Degrees come in; the views convert to radians.

use crate::error::{CaseError, num};
use crate::schema::Units;

/// Standard gravity, m/s² (CGPM 1901 conventional value; ISO 80000-3).
pub const G_SI: f64 = 9.806_65;
/// Standard gravity in ft/s² (9.80665 / 0.3048, the international foot).
pub const G_US: f64 = G_SI / 0.3048;

/// Largest number of angles of attack a range may expand to: far beyond any plot's need, and a
/// bound on the work a typo (`step = 1e-9`) can ask for.
pub const MAX_ALPHA_POINTS: usize = 10_000;

pub(crate) const ALPHA_EXPECTED: &str = "a number, a list of numbers or a range { from, to, step } in (0, 90) deg";

/// The default gravity of a unit system.
pub(crate) fn standard_gravity(units: Units) -> f64 {
    match units {
        Units::US => G_US,
        Units::SI => G_SI,
    }
}

pub(crate) fn finite(field: &str, v: f64) -> Result<f64, CaseError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(CaseError::invalid_number(field, v, "a finite number"))
    }
}

/// A finite number with `what` in the message ("a length > 0").
pub(crate) fn need(field: &str, v: Option<f64>, what: &str) -> Result<f64, CaseError> {
    match v {
        None => Err(CaseError::missing(field, what)),
        Some(x) if x.is_finite() => Ok(x),
        Some(x) => Err(CaseError::invalid_number(field, x, what)),
    }
}

pub(crate) fn positive(field: &str, v: Option<f64>) -> Result<f64, CaseError> {
    match v {
        None => Err(CaseError::missing(field, "a finite number > 0")),
        Some(x) if x.is_finite() && x > 0.0 => Ok(x),
        Some(x) => Err(CaseError::invalid_number(field, x, "a finite number > 0")),
    }
}

pub(crate) fn positive_for_3dof(field: &str, v: Option<f64>) -> Result<f64, CaseError> {
    positive(field, v).map_err(|e| e.expecting_also("(required for model.dof = 3)"))
}

pub(crate) fn optional_positive(field: &str, v: Option<f64>) -> Result<Option<f64>, CaseError> {
    v.map(|x| positive(field, Some(x))).transpose()
}

pub(crate) fn optional_finite(field: &str, v: Option<f64>) -> Result<Option<f64>, CaseError> {
    v.map(|x| finite(field, x)).transpose()
}

/// An angle in (-90, 90) deg (sweep, incidence, sideslip), returned in deg.
pub(crate) fn angle_deg(field: &str, v: f64) -> Result<f64, CaseError> {
    if v.is_finite() && v.abs() < 90.0 {
        Ok(v)
    } else {
        Err(CaseError::invalid_number(field, v, "an angle in (-90, 90) deg"))
    }
}

/// α must be finite and in the open interval (0, 90) deg: Eq. 5 takes |β| = sin α |φ|, which
/// needs sin α > 0, and the body-axis kinematics of Eqs. 10–11 need cos α > 0.
pub fn check_alpha(field: &str, alpha_deg: f64) -> Result<f64, CaseError> {
    if alpha_deg.is_finite() && alpha_deg > 0.0 && alpha_deg < 90.0 {
        Ok(alpha_deg)
    } else {
        Err(CaseError::invalid_number(
            field,
            alpha_deg,
            "an angle of attack in (0, 90) deg",
        ))
    }
}

fn toml_number(field: &str, x: &toml::Value, expected: &str) -> Result<f64, CaseError> {
    match x {
        toml::Value::Float(f) => Ok(*f),
        toml::Value::Integer(i) => Ok(*i as f64),
        other => Err(CaseError::invalid(field, other, expected)),
    }
}

/// Parse `alpha_deg`: a number, a non-empty list of numbers, or a range table
/// `{ from = A, to = B, step = S }` (A, A + S, ... up to B inclusive, B ≥ A, S > 0), each in
/// (0, 90) deg. Returned in deg, in the order written.
pub fn parse_alpha_list(field: &str, v: &toml::Value) -> Result<Vec<f64>, CaseError> {
    let list = match v {
        toml::Value::Array(items) => {
            if items.is_empty() {
                return Err(CaseError::invalid(field, "[]", "at least one angle of attack"));
            }
            items
                .iter()
                .map(|x| toml_number(field, x, ALPHA_EXPECTED))
                .collect::<Result<Vec<_>, _>>()?
        }
        toml::Value::Table(t) => alpha_range(field, t)?,
        other => vec![toml_number(field, other, ALPHA_EXPECTED)?],
    };
    for &a in &list {
        check_alpha(field, a)?;
    }
    Ok(list)
}

/// Expand `{ from, to, step }` (deg). Points are `from + k step` (no accumulated rounding); the
/// last is kept if it lies within 1e-9 step of `to`.
fn alpha_range(field: &str, t: &toml::Table) -> Result<Vec<f64>, CaseError> {
    const RANGE: &str = "a range { from = deg, to = deg, step = deg }";
    if let Some(k) = t.keys().find(|k| !matches!(k.as_str(), "from" | "to" | "step")) {
        return Err(CaseError::unknown(format!("{field}.{k}"), RANGE));
    }
    let get = |key: &str| -> Result<f64, CaseError> {
        let f = format!("{field}.{key}");
        match t.get(key) {
            None => Err(CaseError::missing(f, RANGE)),
            Some(v) => finite(&f, toml_number(&f, v, "a number (deg)")?),
        }
    };
    let (from, to, step) = (get("from")?, get("to")?, get("step")?);
    check_alpha(&format!("{field}.from"), from)?;
    check_alpha(&format!("{field}.to"), to)?;
    if step <= 0.0 {
        return Err(CaseError::invalid_number(
            format!("{field}.step"),
            step,
            "a step > 0 deg",
        ));
    }
    if to < from {
        return Err(CaseError::invalid(
            field,
            format!("{{ from = {}, to = {} }}", num(from), num(to)),
            "to >= from (the range is reversed or empty)",
        ));
    }
    let intervals = (to - from) / step;
    if intervals + 1.0 > MAX_ALPHA_POINTS as f64 {
        return Err(CaseError::invalid_number(
            format!("{field}.step"),
            step,
            format!(
                "at most {MAX_ALPHA_POINTS} angles of attack (this step gives {})",
                num(intervals.floor() + 1.0)
            ),
        ));
    }
    let n = (intervals + 1e-9).floor() as usize + 1;
    // min: the last point may overshoot `to` by a rounding error, and `to` is often a table edge.
    Ok((0..n).map(|k| (from + k as f64 * step).min(to)).collect())
}

/// One of `choices` (the first is the default when the key is absent).
pub(crate) fn choice<T: Copy>(field: &str, v: Option<&str>, choices: &[(&str, T)]) -> Result<T, CaseError> {
    let Some(s) = v else { return Ok(choices[0].1) };
    choices.iter().find(|(name, _)| *name == s).map(|c| c.1).ok_or_else(|| {
        let names: Vec<String> = choices.iter().map(|(n, _)| format!("\"{n}\"")).collect();
        let expected = match names.as_slice() {
            [a, b] => format!("{a} or {b}"),
            [rest @ .., last] => format!("{}, or {last}", rest.join(", ")),
            [] => String::new(),
        };
        CaseError::invalid(field, format!("\"{s}\""), expected)
    })
}
