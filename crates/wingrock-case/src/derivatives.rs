//! `[derivatives]`: user derivatives (per rad, body axes, Eqs. 2–3), either constants or a
//! table against α (`derivatives.alpha_deg` with one value per row, or a number for every row).

use crate::error::{CaseError, num};
use crate::values::{finite, parse_alpha_list};
use wingrock_aero::DerivativeTable;
use wingrock_dynamics::Derivatives;
use wingrock_solver::Dof;

/// The case keys of `[derivatives]`, in the order of [`Derivatives`]' fields.
pub const DERIVATIVE_KEYS: [&str; 16] = [
    "Cl_0", "Cl_beta", "Cl_p0", "Cl_pbeta", "Cl_pp", "Cl_r", "Cn_0", "Cn_beta", "Cn_p0", "Cn_pbeta", "Cn_pp", "Cn_r",
    "CY_0", "CY_beta", "CY_p", "CY_r",
];

/// Required for every model.
const REQUIRED: [&str; 4] = ["Cl_beta", "Cl_p0", "Cl_pbeta", "Cl_pp"];
/// Required too for the 3-DOF model; optional (0) and unused for 1-DOF.
const THREE_DOF: [&str; 9] = [
    "Cl_r", "Cn_beta", "Cn_p0", "Cn_pbeta", "Cn_pp", "Cn_r", "CY_beta", "CY_p", "CY_r",
];

const PER_RAD: &str = "a number (per rad)";

/// Unknown keys, and the keys the model needs.
fn check_keys(d: &toml::Table, dof: Dof) -> Result<(), CaseError> {
    if let Some(key) = d
        .keys()
        .find(|k| k.as_str() != "alpha_deg" && !DERIVATIVE_KEYS.contains(&k.as_str()))
    {
        return Err(CaseError::unknown(
            format!("derivatives.{key}"),
            format!("alpha_deg or one of {}", DERIVATIVE_KEYS.join(", ")),
        ));
    }
    for key in REQUIRED {
        if !d.contains_key(key) {
            return Err(CaseError::missing(format!("derivatives.{key}"), PER_RAD));
        }
    }
    if dof == Dof::Three {
        for key in THREE_DOF {
            if !d.contains_key(key) {
                return Err(CaseError::missing(
                    format!("derivatives.{key}"),
                    format!("{PER_RAD} (required for model.dof = 3)"),
                ));
            }
        }
    }
    Ok(())
}

fn restoring(cl_beta: f64) -> Result<(), CaseError> {
    if cl_beta < 0.0 {
        Ok(())
    } else {
        Err(CaseError::invalid_number(
            "derivatives.Cl_beta",
            cl_beta,
            "Cl_beta < 0 (a restoring rolling moment; without it there is no roll oscillation)",
        ))
    }
}

fn number(field: &str, v: &toml::Value) -> Result<f64, CaseError> {
    match v {
        toml::Value::Float(f) => finite(field, *f),
        toml::Value::Integer(i) => Ok(*i as f64),
        other => Err(CaseError::invalid(field, other, PER_RAD)),
    }
}

/// Constant derivatives (the `predict` and `simulate` form). A per-α table is the sweep's
/// input: here it is an error that says so, not a silently picked row.
pub(crate) fn constants(d: &toml::Table, dof: Dof) -> Result<Derivatives, CaseError> {
    check_keys(d, dof)?;
    if d.contains_key("alpha_deg") {
        return Err(CaseError::not_used(
            "derivatives.alpha_deg",
            "by `wingrock predict` or `wingrock simulate`",
            "constant derivatives (a table against alpha is read by `wingrock sweep`, which interpolates it)",
        ));
    }
    let mut v = [0.0; 16];
    for (slot, key) in v.iter_mut().zip(DERIVATIVE_KEYS) {
        if let Some(x) = d.get(key) {
            *slot = number(&format!("derivatives.{key}"), x)?;
        }
    }
    restoring(v[1])?;
    Ok(from_values(v))
}

fn from_values(v: [f64; 16]) -> Derivatives {
    Derivatives {
        cl0: v[0],
        cl_beta: v[1],
        cl_p0: v[2],
        cl_pbeta: v[3],
        cl_pp: v[4],
        cl_r: v[5],
        cn0: v[6],
        cn_beta: v[7],
        cn_p0: v[8],
        cn_pbeta: v[9],
        cn_pp: v[10],
        cn_r: v[11],
        cy0: v[12],
        cy_beta: v[13],
        cy_p: v[14],
        cy_r: v[15],
    }
}

/// Row `i` of a table as a derivative set (absent columns are 0).
pub(crate) fn table_row(table: &DerivativeTable, i: usize) -> Derivatives {
    table_derivatives(table, |v| v[i])
}

/// A derivative set from each present column of a table through `value` (absent columns are 0).
pub(crate) fn table_derivatives(table: &DerivativeTable, value: impl Fn(&[f64]) -> f64) -> Derivatives {
    let col = |v: &Option<Vec<f64>>| v.as_deref().map_or(0.0, &value);
    let t = table;
    from_values([
        col(&t.cl0),
        col(&t.cl_beta),
        col(&t.cl_p0),
        col(&t.cl_pbeta),
        col(&t.cl_pp),
        col(&t.cl_r),
        col(&t.cn0),
        col(&t.cn_beta),
        col(&t.cn_p0),
        col(&t.cn_pbeta),
        col(&t.cn_pp),
        col(&t.cn_r),
        col(&t.cy0),
        col(&t.cy_beta),
        col(&t.cy_p),
        col(&t.cy_r),
    ])
}

/// `[derivatives]` as a table against α (the sweep's form, docs/theory.md §3): with
/// `alpha_deg` (a strictly increasing list) every key is a number (the same at every α) or a
/// list with one value per α; without it every key is a number and the set holds at every
/// swept α (`alphas_deg`, which a table must cover: tables are not extrapolated).
pub(crate) fn table(d: &toml::Table, dof: Dof, alphas_deg: &[f64]) -> Result<DerivativeTable, CaseError> {
    check_keys(d, dof)?;
    let table_alpha = match d.get("alpha_deg") {
        None => None,
        Some(v @ toml::Value::Array(_)) => {
            let list = parse_alpha_list("derivatives.alpha_deg", v)?;
            if let Some(w) = list.windows(2).find(|w| w[1] <= w[0]) {
                return Err(CaseError::invalid_number(
                    "derivatives.alpha_deg",
                    w[1],
                    "strictly increasing angles of attack",
                ));
            }
            Some(list)
        }
        Some(other) => {
            return Err(CaseError::invalid(
                "derivatives.alpha_deg",
                other,
                "a list of angles of attack (deg), one per table row",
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
                return Err(CaseError::invalid_number(
                    "flight.alpha_deg",
                    bad,
                    format!(
                        "angles of attack within the derivatives.alpha_deg table [{}, {}] (tables are not extrapolated)",
                        num(first),
                        num(last)
                    ),
                ));
            }
            t.clone()
        }
        None if lo == hi => vec![lo],
        None => vec![lo, hi],
    };
    let n = rows_deg.len();
    let column = |key: &str| -> Result<Option<Vec<f64>>, CaseError> {
        let field = format!("derivatives.{key}");
        match d.get(key) {
            None => Ok(None),
            Some(toml::Value::Array(items)) if table_alpha.is_some() => {
                if items.len() != n {
                    return Err(CaseError::invalid(
                        &field,
                        format!("a list of {} values", items.len()),
                        format!("one value per derivatives.alpha_deg ({n})"),
                    ));
                }
                items
                    .iter()
                    .map(|x| number(&field, x))
                    .collect::<Result<_, _>>()
                    .map(Some)
            }
            Some(toml::Value::Array(_)) => Err(CaseError::invalid(
                &field,
                "a list",
                "a number, or give derivatives.alpha_deg (one angle of attack per value)",
            )),
            Some(x) => Ok(Some(vec![number(&field, x)?; n])),
        }
    };
    let cl_beta = column("Cl_beta")?;
    if table_alpha.is_none()
        && let Some(c) = &cl_beta
    {
        restoring(c[0])?;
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
