//! Case files: the TOML contract of `wingrock predict` and `wingrock simulate`.
//!
//! The key names are a public contract (README "Case files"). Every unknown key is an error that
//! names the key; every value is checked for finiteness and its physical domain before any
//! numerics run. Degrees exist only here: everything handed to the library crates is in radians.

use serde::Deserialize;
use std::fmt;
use std::path::Path;
use wingrock_dynamics::{
    BarredDerivatives, Case, Derivatives, DimensionalDerivatives, FlightCondition, Kinematics, MassProperties,
    ReferenceGeometry,
};
use wingrock_solver::Method;

/// Standard gravity, m/s² (CGPM 1901 conventional value; ISO 80000-3).
pub(crate) const G_SI: f64 = 9.806_65;
/// Standard gravity in ft/s² (9.80665 / 0.3048).
pub(crate) const G_US: f64 = G_SI / 0.3048;

/// Largest case file read, bytes: 1 MiB, 200 times the largest fixture (5 kB) and more than any
/// hand-written case; a bound on the memory a wrong path (`/dev/urandom`, a binary) can take.
pub const MAX_CASE_FILE_BYTES: u64 = 1 << 20;

/// Read a case file as UTF-8 text, at most [`MAX_CASE_FILE_BYTES`] (read only that far: a
/// device that never ends fails at once).
pub fn read_case_text(path: &Path) -> Result<String, CaseError> {
    use std::io::Read;
    let cannot = |e: &dyn fmt::Display| CaseError(format!("cannot read case file {}: {e}", path.display()));
    let file = std::fs::File::open(path).map_err(|e| cannot(&e))?;
    let mut bytes = Vec::new();
    file.take(MAX_CASE_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| cannot(&e))?;
    if bytes.len() as u64 > MAX_CASE_FILE_BYTES {
        return err(format!(
            "cannot read case file {}: larger than {} MiB: expected a TOML case file",
            path.display(),
            MAX_CASE_FILE_BYTES >> 20
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        CaseError(format!(
            "cannot read case file {}: not UTF-8 text (invalid byte at offset {}): expected a TOML case file",
            path.display(),
            e.utf8_error().valid_up_to()
        ))
    })
}

/// A case-file problem: one readable line naming the field, the value and what was expected.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseError(pub String);

impl fmt::Display for CaseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CaseError {}

/// A number for a message: plain for ordinary magnitudes, in exponent form outside
/// [1e-4, 1e9) so that `1e-300` is not printed with 300 digits (issue 13).
pub fn num(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-4..1e9).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

pub(crate) fn err<T>(msg: impl Into<String>) -> Result<T, CaseError> {
    Err(CaseError(msg.into()))
}

/// The unit system declared by a case. Only the default gravity depends on it: every other input
/// is either nondimensional or taken in the declared consistent units.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub enum Units {
    /// ft, slug, lbf, s.
    US,
    /// m, kg, N, s.
    SI,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    name: Option<String>,
    units: Option<Units>,
    reference: Option<RawReference>,
    mass: Option<RawMass>,
    flight: Option<RawFlight>,
    derivatives: Option<RawDerivatives>,
    model: Option<RawModel>,
    uncertainty: Option<wingrock_sweep::uncertainty::UncertaintySpec>,
}

/// The `[reference]` table (shared with the sweep cases).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawReference {
    pub(crate) area: Option<f64>,
    pub(crate) span: Option<f64>,
}

/// The `[mass]` table (shared with the sweep cases).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub(crate) struct RawMass {
    pub(crate) Ixx: Option<f64>,
    pub(crate) mass: Option<f64>,
    pub(crate) Izz: Option<f64>,
    pub(crate) Ixz: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFlight {
    speed: Option<f64>,
    density: Option<f64>,
    alpha_deg: Option<toml::Value>,
    theta_deg: Option<f64>,
    gravity: Option<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct RawDerivatives {
    Cl_0: Option<f64>,
    Cl_beta: Option<f64>,
    Cl_p0: Option<f64>,
    Cl_pbeta: Option<f64>,
    Cl_pp: Option<f64>,
    Cl_r: Option<f64>,
    Cn_0: Option<f64>,
    Cn_beta: Option<f64>,
    Cn_p0: Option<f64>,
    Cn_pbeta: Option<f64>,
    Cn_pp: Option<f64>,
    Cn_r: Option<f64>,
    CY_0: Option<f64>,
    CY_beta: Option<f64>,
    CY_p: Option<f64>,
    CY_r: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawModel {
    dof: Option<i64>,
    method: Option<String>,
    kinematics: Option<String>,
}

/// Number of degrees of freedom of the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DofChoice {
    /// Eq. 5, roll only.
    One,
    /// Eqs. 12–14, roll, yaw and sideslip.
    Three,
}

impl DofChoice {
    /// 1 or 3, for output.
    pub fn number(self) -> u8 {
        match self {
            Self::One => 1,
            Self::Three => 3,
        }
    }
}

/// A parsed and validated case file.
#[derive(Debug, Clone)]
pub struct CaseFile {
    /// The `name` key, or the file stem.
    pub name: String,
    /// Model degrees of freedom.
    pub dof: DofChoice,
    /// 3-DOF method (ignored for 1-DOF).
    pub method: Method,
    /// Small-angle (paper) or exact kinematics.
    pub kinematics: Kinematics,
    /// Angles of attack, deg, in file order.
    pub alphas_deg: Vec<f64>,
    /// The `[uncertainty]` table (docs/uncertainty.md), checked when it is used.
    pub uncertainty: Option<wingrock_sweep::uncertainty::UncertaintySpec>,
    /// Pitch attitude override, deg (None: θ = α).
    theta_deg: Option<f64>,
    speed: f64,
    density: f64,
    gravity: f64,
    mass: MassProperties,
    reference: ReferenceGeometry,
    derivatives: Derivatives,
}

impl CaseFile {
    /// Read and validate a case file.
    pub fn read(path: &Path) -> Result<Self, CaseError> {
        let text = read_case_text(path)?;
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        Self::parse(&text, &stem).map_err(|e| CaseError(format!("{}: {}", path.display(), e.0)))
    }

    /// Parse and validate case-file text.
    pub fn parse(text: &str, default_name: &str) -> Result<Self, CaseError> {
        let raw: RawCase = toml::from_str(text).map_err(|e| CaseError(one_line_toml_error(&e, text)))?;
        let units = match raw.units {
            Some(u) => u,
            None => return err("missing key `units`: expected \"US\" or \"SI\""),
        };
        let model = raw.model.unwrap_or(RawModel {
            dof: None,
            method: None,
            kinematics: None,
        });
        let dof = match model.dof {
            None | Some(1) => DofChoice::One,
            Some(3) => DofChoice::Three,
            Some(n) => return err(format!("invalid model.dof = {n}: expected 1 or 3")),
        };
        let method = match model.method.as_deref() {
            None | Some("paper") => Method::Paper,
            Some("harmonic-balance") => Method::HarmonicBalance,
            Some(m) => {
                return err(format!(
                    "invalid model.method = \"{m}\": expected \"paper\" or \"harmonic-balance\""
                ));
            }
        };
        let kinematics = match model.kinematics.as_deref() {
            None | Some("paper") => Kinematics::Paper,
            Some("exact") => Kinematics::Exact,
            Some(k) => {
                return err(format!(
                    "invalid model.kinematics = \"{k}\": expected \"paper\" or \"exact\""
                ));
            }
        };

        let Some(reference) = raw.reference else {
            return err("missing table [reference]");
        };
        let reference = ReferenceGeometry {
            area: positive("reference.area", reference.area)?,
            span: positive("reference.span", reference.span)?,
        };
        let Some(mass) = raw.mass else {
            return err("missing table [mass]");
        };
        let ixx = positive("mass.Ixx", mass.Ixx)?;
        let mass = match dof {
            DofChoice::One => MassProperties {
                mass: optional_positive("mass.mass", mass.mass)?.unwrap_or(f64::NAN),
                ixx,
                izz: optional_positive("mass.Izz", mass.Izz)?.unwrap_or(f64::NAN),
                ixz: optional_finite("mass.Ixz", mass.Ixz)?.unwrap_or(0.0),
            },
            DofChoice::Three => {
                let m = MassProperties {
                    mass: positive_for_3dof("mass.mass", mass.mass)?,
                    ixx,
                    izz: positive_for_3dof("mass.Izz", mass.Izz)?,
                    ixz: optional_finite("mass.Ixz", mass.Ixz)?.unwrap_or(0.0),
                };
                if m.ixz * m.ixz >= m.ixx * m.izz {
                    return err(format!(
                        "invalid mass.Ixz = {}: expected |Ixz| < sqrt(Ixx Izz)",
                        num(m.ixz)
                    ));
                }
                m
            }
        };

        let Some(flight) = raw.flight else {
            return err("missing table [flight]");
        };
        let speed = positive("flight.speed", flight.speed)?;
        let density = positive("flight.density", flight.density)?;
        let alphas_deg = match flight.alpha_deg {
            None => return err("missing key flight.alpha_deg: expected a number or a list of numbers in (0, 90)"),
            Some(v) => parse_alpha_list("flight.alpha_deg", &v)?,
        };
        let theta_deg = optional_finite("flight.theta_deg", flight.theta_deg)?;
        let gravity = match optional_finite("flight.gravity", flight.gravity)? {
            Some(g) if g < 0.0 => return err(format!("invalid flight.gravity = {}: expected a number >= 0", num(g))),
            Some(g) => g,
            None => match units {
                Units::US => G_US,
                Units::SI => G_SI,
            },
        };

        let Some(d) = raw.derivatives else {
            return err("missing table [derivatives]");
        };
        let derivatives = derivatives(&d, dof)?;

        if let Some(u) = &raw.uncertainty {
            wingrock_sweep::uncertainty::validate(u).map_err(|e| CaseError(e.to_string()))?;
        }
        let cf = Self {
            name: raw.name.unwrap_or_else(|| default_name.to_string()),
            dof,
            method,
            kinematics,
            alphas_deg,
            uncertainty: raw.uncertainty,
            theta_deg,
            speed,
            density,
            gravity,
            mass,
            reference,
            derivatives,
        };
        // Overflow of the derived quantities is a property of the inputs, not of one α: check
        // it now, at every α, naming the user's keys (issue 13: `speed = 1e160` used to end in
        // "invalid roll.l0 = NaN").
        for &a in &cf.alphas_deg {
            check_derived(&cf.case_at(a)?, dof, a)?;
        }
        Ok(cf)
    }

    /// `derivatives.Cl_0` (which selects the 1-DOF method).
    pub fn cl0(&self) -> f64 {
        self.derivatives.cl0
    }

    /// The library case at one angle of attack (deg). The pitch attitude defaults to α.
    pub fn case_at(&self, alpha_deg: f64) -> Result<Case, CaseError> {
        check_alpha("flight.alpha_deg", alpha_deg)?;
        let alpha = alpha_deg.to_radians();
        Ok(Case {
            flight: FlightCondition {
                speed: self.speed,
                density: self.density,
                alpha_s: alpha,
                theta: self.theta_deg.map_or(alpha, f64::to_radians),
                gravity: self.gravity,
            },
            mass: self.mass,
            reference: self.reference,
            derivatives: self.derivatives,
        })
    }
}

/// Check the derived dimensional quantities of a case for overflow (and the scale factors for
/// underflow to 0), naming the case keys each comes from.
pub(crate) fn check_derived(case: &Case, dof: DofChoice, alpha_deg: f64) -> Result<(), CaseError> {
    let f = &case.flight;
    let (s, b, v) = (case.reference.area, case.reference.span, f.speed);
    let q = f.dynamic_pressure();
    const FLIGHT: &str = "flight.density, flight.speed";
    const ROLL: &str = "flight.density, flight.speed, reference.area, reference.span, mass.Ixx";
    const YAW: &str = "flight.density, flight.speed, reference.area, reference.span, mass.Izz";
    const SIDE: &str = "flight.density, flight.speed, reference.area, mass.mass";
    let mut scales = vec![
        ("q-bar = density speed^2 / 2", q, FLIGHT),
        ("q-bar S b / Ixx", q * s * b / case.mass.ixx, ROLL),
        (
            "q-bar S b^2 / (2 Ixx V)",
            q * s * b * b / (2.0 * case.mass.ixx * v),
            ROLL,
        ),
        (
            "q-bar S b^3 / (4 Ixx V^2)",
            q * s * b * b * b / (4.0 * case.mass.ixx * v * v),
            ROLL,
        ),
    ];
    if dof == DofChoice::Three {
        scales.extend([
            ("q-bar S b / Izz", q * s * b / case.mass.izz, YAW),
            ("q-bar S / (m V)", q * s / (case.mass.mass * v), SIDE),
            (
                "q-bar S b / (2 m V^2)",
                q * s * b / (2.0 * case.mass.mass * v * v),
                SIDE,
            ),
            ("g / V", f.gravity / v, "flight.gravity, flight.speed"),
        ]);
    }
    for (what, x, keys) in scales {
        if !x.is_finite() {
            return err(format!(
                "invalid case: {what} = {x:?} overflows (from {keys}): expected values whose product stays within f64 range"
            ));
        }
        if x == 0.0 && !what.starts_with("g /") {
            return err(format!(
                "invalid case: {what} underflows to 0 (from {keys}): expected values whose product is a nonzero f64"
            ));
        }
    }
    let dim = DimensionalDerivatives::from_case(case);
    let mut products = vec![
        ("Cl_0", dim.l.x0),
        ("Cl_beta", dim.l.beta),
        ("Cl_p0", dim.l.p0),
        ("Cl_pbeta", dim.l.pbeta),
        ("Cl_pp", dim.l.pp),
    ];
    if dof == DofChoice::Three {
        products.extend([
            ("Cl_r", dim.l.r),
            ("Cn_0", dim.n.x0),
            ("Cn_beta", dim.n.beta),
            ("Cn_p0", dim.n.p0),
            ("Cn_pbeta", dim.n.pbeta),
            ("Cn_pp", dim.n.pp),
            ("Cn_r", dim.n.r),
            ("CY_0", dim.y0),
            ("CY_beta", dim.y_beta),
            ("CY_p", dim.y_p),
            ("CY_r", dim.y_r),
        ]);
    }
    for (name, x) in products {
        if !x.is_finite() {
            return err(format!(
                "invalid derivatives.{name} = {:?}: its dimensional derivative (times q-bar S b / I, or q-bar S / (m V)) overflows to {x:?}: expected a smaller magnitude",
                raw_coefficient(&case.derivatives, name)
            ));
        }
    }
    // Eq. 9's denominator multiplies the roll frequency by L_pp: both must stay in range.
    let omega = (f.alpha_s.sin() * dim.l.beta.abs()).sqrt();
    let eq9 = [
        ("Omega = sqrt(sin(alpha) |L_beta|)", omega),
        ("Omega L_pp (Eq. 9)", omega * dim.l.pp),
        ("Omega^2 L_pp", omega * omega * dim.l.pp),
    ];
    for (what, x) in eq9 {
        if !x.is_finite() {
            return err(format!(
                "invalid case at alpha_deg = {alpha_deg:?}: {what} = {x:?} overflows (from derivatives.Cl_beta, derivatives.Cl_pp, {ROLL}): expected values whose product stays within f64 range"
            ));
        }
    }
    if dof == DofChoice::Three {
        let bar = BarredDerivatives::from_dimensional(&dim, case);
        // The inertia coupling of Eq. 15 mixes the roll and yaw rows; name both.
        for (name, x) in [
            ("Cl_beta with Cn_beta (Ixz coupling)", bar.l.beta),
            ("Cl_p0 with Cn_p0 (Ixz coupling)", bar.l.p0),
            ("Cl_pbeta with Cn_pbeta (Ixz coupling)", bar.l.pbeta),
            ("Cl_pp with Cn_pp (Ixz coupling)", bar.l.pp),
            ("Cl_r with Cn_r (Ixz coupling)", bar.l.r),
            ("Cn_beta with Cl_beta (Ixz coupling)", bar.n.beta),
            ("Cn_p0 with Cl_p0 (Ixz coupling)", bar.n.p0),
            ("Cn_pbeta with Cl_pbeta (Ixz coupling)", bar.n.pbeta),
            ("Cn_pp with Cl_pp (Ixz coupling)", bar.n.pp),
            ("Cn_r with Cl_r (Ixz coupling)", bar.n.r),
        ] {
            if !x.is_finite() {
                return err(format!(
                    "invalid derivatives.{name} at alpha_deg = {alpha_deg:?}: the dimensional derivative is {x:?}: expected a product with q-bar S b / I and 1/(1 - Ixz^2/(Ixx Izz)) within f64 range"
                ));
            }
        }
    }
    Ok(())
}

fn raw_coefficient(d: &Derivatives, name: &str) -> f64 {
    match name {
        "Cl_0" => d.cl0,
        "Cl_beta" => d.cl_beta,
        "Cl_p0" => d.cl_p0,
        "Cl_pbeta" => d.cl_pbeta,
        "Cl_pp" => d.cl_pp,
        "Cl_r" => d.cl_r,
        "Cn_0" => d.cn0,
        "Cn_beta" => d.cn_beta,
        "Cn_p0" => d.cn_p0,
        "Cn_pbeta" => d.cn_pbeta,
        "Cn_pp" => d.cn_pp,
        "Cn_r" => d.cn_r,
        "CY_0" => d.cy0,
        "CY_beta" => d.cy_beta,
        "CY_p" => d.cy_p,
        _ => d.cy_r,
    }
}

fn derivatives(d: &RawDerivatives, dof: DofChoice) -> Result<Derivatives, CaseError> {
    let required = |name: &str, v: Option<f64>| -> Result<f64, CaseError> {
        match v {
            Some(x) => finite(&format!("derivatives.{name}"), x),
            None => err(format!("missing key derivatives.{name}: expected a number (per rad)")),
        }
    };
    let optional = |name: &str, v: Option<f64>| -> Result<f64, CaseError> {
        v.map_or(Ok(0.0), |x| finite(&format!("derivatives.{name}"), x))
    };
    // Keys the 3-DOF model needs; for the 1-DOF model they are optional and unused.
    let three = |name: &str, v: Option<f64>| match dof {
        DofChoice::One => optional(name, v),
        DofChoice::Three => required(name, v).map_err(|e| CaseError(format!("{} (required for model.dof = 3)", e.0))),
    };
    let cl_beta = required("Cl_beta", d.Cl_beta)?;
    if cl_beta >= 0.0 {
        return err(format!(
            "invalid derivatives.Cl_beta = {}: expected Cl_beta < 0 (a restoring rolling moment; without it there is no roll oscillation)",
            num(cl_beta)
        ));
    }
    Ok(Derivatives {
        cl0: optional("Cl_0", d.Cl_0)?,
        cl_beta,
        cl_p0: required("Cl_p0", d.Cl_p0)?,
        cl_pbeta: required("Cl_pbeta", d.Cl_pbeta)?,
        cl_pp: required("Cl_pp", d.Cl_pp)?,
        cl_r: three("Cl_r", d.Cl_r)?,
        cn0: optional("Cn_0", d.Cn_0)?,
        cn_beta: three("Cn_beta", d.Cn_beta)?,
        cn_p0: three("Cn_p0", d.Cn_p0)?,
        cn_pbeta: three("Cn_pbeta", d.Cn_pbeta)?,
        cn_pp: three("Cn_pp", d.Cn_pp)?,
        cn_r: three("Cn_r", d.Cn_r)?,
        cy0: optional("CY_0", d.CY_0)?,
        cy_beta: three("CY_beta", d.CY_beta)?,
        cy_p: three("CY_p", d.CY_p)?,
        cy_r: three("CY_r", d.CY_r)?,
    })
}

/// Largest number of angles of attack a range may expand to: far beyond any plot's need, and a
/// bound on the work a typo (`step = 1e-9`) can ask for.
pub const MAX_ALPHA_POINTS: usize = 10_000;

/// Parse `alpha_deg`: a number, a non-empty list of numbers, or a range table
/// `{ from = A, to = B, step = S }` (A, A + S, ... up to B inclusive, B ≥ A, S > 0), each in
/// (0, 90) deg.
pub fn parse_alpha_list(field: &str, v: &toml::Value) -> Result<Vec<f64>, CaseError> {
    let number = |x: &toml::Value| -> Result<f64, CaseError> {
        match x {
            toml::Value::Float(f) => Ok(*f),
            toml::Value::Integer(i) => Ok(*i as f64),
            other => err(format!(
                "invalid {field} = {other}: expected a number, a list of numbers or a range {{ from, to, step }} in (0, 90) deg"
            )),
        }
    };
    let list = match v {
        toml::Value::Array(items) => {
            if items.is_empty() {
                return err(format!("invalid {field} = []: expected at least one angle of attack"));
            }
            items.iter().map(number).collect::<Result<Vec<_>, _>>()?
        }
        toml::Value::Table(t) => alpha_range(field, t)?,
        other => vec![number(other)?],
    };
    for &a in &list {
        check_alpha(field, a)?;
    }
    Ok(list)
}

/// Expand `{ from, to, step }` (deg). Points are `from + k step` (no accumulated rounding); the
/// last is kept if it lies within 1e-9 step of `to`.
fn alpha_range(field: &str, t: &toml::Table) -> Result<Vec<f64>, CaseError> {
    if let Some(k) = t.keys().find(|k| !matches!(k.as_str(), "from" | "to" | "step")) {
        return err(format!(
            "unknown key {field}.{k}: expected a range {{ from = deg, to = deg, step = deg }}"
        ));
    }
    let get = |key: &str| -> Result<f64, CaseError> {
        match t.get(key) {
            None => err(format!(
                "missing key {field}.{key}: expected a range {{ from = deg, to = deg, step = deg }}"
            )),
            Some(toml::Value::Float(f)) => finite(&format!("{field}.{key}"), *f),
            Some(toml::Value::Integer(i)) => Ok(*i as f64),
            Some(other) => err(format!("invalid {field}.{key} = {other}: expected a number (deg)")),
        }
    };
    let (from, to, step) = (get("from")?, get("to")?, get("step")?);
    check_alpha(&format!("{field}.from"), from)?;
    check_alpha(&format!("{field}.to"), to)?;
    if step <= 0.0 {
        return err(format!("invalid {field}.step = {}: expected a step > 0 deg", num(step)));
    }
    if to < from {
        return err(format!(
            "invalid {field} = {{ from = {}, to = {} }}: the range is reversed or empty (expected to >= from)",
            num(from),
            num(to)
        ));
    }
    let intervals = (to - from) / step;
    if intervals + 1.0 > MAX_ALPHA_POINTS as f64 {
        return err(format!(
            "invalid {field}.step = {}: the range would give {} angles of attack (at most {MAX_ALPHA_POINTS})",
            num(step),
            num(intervals.floor() + 1.0)
        ));
    }
    let n = (intervals + 1e-9).floor() as usize + 1;
    // min: the last point may overshoot `to` by a rounding error, and `to` is often a table edge.
    Ok((0..n).map(|k| (from + k as f64 * step).min(to)).collect())
}

/// α must be finite and in the open interval (0, 90) deg: Eq. 5 takes |β| = sin α |φ|, which
/// needs sin α > 0, and the body-axis kinematics of Eqs. 10–11 need cos α > 0.
pub fn check_alpha(field: &str, alpha_deg: f64) -> Result<f64, CaseError> {
    if alpha_deg.is_finite() && alpha_deg > 0.0 && alpha_deg < 90.0 {
        Ok(alpha_deg)
    } else {
        err(format!(
            "invalid {field} = {}: expected an angle of attack in (0, 90) deg",
            num(alpha_deg)
        ))
    }
}

pub(crate) fn finite(field: &str, v: f64) -> Result<f64, CaseError> {
    if v.is_finite() {
        Ok(v)
    } else {
        err(format!("invalid {field} = {}: expected a finite number", num(v)))
    }
}

pub(crate) fn positive(field: &str, v: Option<f64>) -> Result<f64, CaseError> {
    match v {
        None => err(format!("missing key {field}: expected a finite number > 0")),
        Some(x) if x.is_finite() && x > 0.0 => Ok(x),
        Some(x) => err(format!("invalid {field} = {}: expected a finite number > 0", num(x))),
    }
}

pub(crate) fn positive_for_3dof(field: &str, v: Option<f64>) -> Result<f64, CaseError> {
    positive(field, v).map_err(|e| CaseError(format!("{} (required for model.dof = 3)", e.0)))
}

pub(crate) fn optional_positive(field: &str, v: Option<f64>) -> Result<Option<f64>, CaseError> {
    v.map(|x| positive(field, Some(x))).transpose()
}

pub(crate) fn optional_finite(field: &str, v: Option<f64>) -> Result<Option<f64>, CaseError> {
    v.map(|x| finite(field, x)).transpose()
}

/// toml's errors span several lines (a source excerpt with a caret) and do not always name the
/// key; give the line, the dotted key (`flight.speed`) where the span points at one, and the message,
/// on one line.
pub fn one_line_toml_error(e: &toml::de::Error, text: &str) -> String {
    let msg = e.message().trim().replace('\n', " ");
    let Some(span) = e.span() else { return msg };
    let start = span.start.min(text.len());
    let line_no = text[..start].matches('\n').count() + 1;
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let column = text[line_start..start].chars().count() + 1;
    let line = text[line_start..].lines().next().unwrap_or("");
    let key = line
        .split_once('=')
        .map(|(k, _)| k.trim())
        .filter(|k| !k.is_empty() && !k.starts_with('['));
    let table = text[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('[') && l.ends_with(']'))
        .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim());
    let location = format!("line {line_no}, column {column}");
    match (table, key) {
        (Some(t), Some(k)) => format!("{location}: {t}.{k}: {msg}"),
        (None, Some(k)) => format!("{location}: {k}: {msg}"),
        _ => format!("{location}: {msg}"),
    }
}
