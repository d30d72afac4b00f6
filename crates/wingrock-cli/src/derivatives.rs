//! `wingrock derivatives`: stability derivatives of a planform from the vortex lattice.
//!
//! Reads the `[geometry]`, `[lattice]` and `[flight]` tables of a case file (README "Case files",
//! docs/aero-model.md), builds the vortex-lattice model once and evaluates the derivative set at
//! every requested angle of attack. The analytic potential-flow derivatives are always reported
//! (`body`, `stability`); without `--potential` the nonlinear model with vortex lift
//! adds the paper's derivatives at an average dynamic condition (docs/theory.md §3) and a table of each
//! effect's contribution. The optional `[vortex_lift]` table sets that condition and the
//! effects. The case-file keys and the JSON field names are a public contract. Degrees exist only
//! here; the library gets radians.

use crate::geometry_case::{RawGeometry, RawLattice, angle_deg, geometry_and_lattice, need};
use crate::output::table;
use serde::Deserialize;
use serde_json::{Value, json};
use std::path::Path;
use wingrock_aero::average_conditions::{AverageDerivatives, Reading, RecipeOptions, average_derivatives};
use wingrock_aero::{
    AeroModel, AxisDerivatives, FlightState, Geometry, LatticeSpec, NonlinearOptions, SolverOptions, Spacing,
    VortexLatticeOracle,
};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    name: Option<String>,
    units: Option<String>,
    geometry: Option<RawGeometry>,
    lattice: Option<RawLattice>,
    flight: Option<RawFlight>,
    // Tables of the `predict`/`simulate` contract may share the file. [reference] area and span,
    // when present, are the reference values of the coefficients; the others are not used here.
    reference: Option<RawReference>,
    mass: Option<toml::Value>,
    derivatives: Option<toml::Value>,
    model: Option<toml::Value>,
    vortex_lift: Option<RawVortexLift>,
    // a sweep case describes a planform too: its sweep tables are named on stderr as unused
    sweep: Option<toml::Value>,
    experiment: Option<toml::Value>,
}

/// `[vortex_lift]`: the average dynamic condition of the report and the effects of the model
/// (every key optional; defaults: the paper's β_ave = 10°, p̄_ave = 0.01, the paper reading R1,
/// every effect on, no core drift).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawVortexLift {
    beta_ave_deg: Option<f64>,
    pbar_ave: Option<f64>,
    reading: Option<String>,
    sideslip_asymmetry: Option<bool>,
    rotary: Option<bool>,
    breakdown: Option<bool>,
    side_edge: Option<bool>,
    vortex_span_fraction: Option<f64>,
    core_height_ratio: Option<f64>,
    retained_after_breakdown: Option<f64>,
}

/// The average dynamic condition of the nonlinear report.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AverageCondition {
    pub(crate) beta_ave_deg: f64,
    pub(crate) pbar_ave: f64,
    pub(crate) reading: Reading,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFlight {
    alpha_deg: Option<toml::Value>,
    mach: Option<f64>,
    // used by predict/simulate, accepted and ignored here (coefficients are nondimensional)
    speed: Option<f64>,
    density: Option<f64>,
    theta_deg: Option<f64>,
    gravity: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawReference {
    area: Option<f64>,
    span: Option<f64>,
}

/// A parsed `derivatives` (or `aero`) case.
pub(crate) struct AeroCase {
    pub(crate) name: String,
    pub(crate) geometry: Geometry,
    pub(crate) spec: LatticeSpec,
    pub(crate) options: SolverOptions,
    pub(crate) alphas_deg: Vec<f64>,
    pub(crate) nonlinear: NonlinearOptions,
    pub(crate) average: AverageCondition,
}

pub(crate) fn vortex_lift_options(v: Option<RawVortexLift>) -> Result<(NonlinearOptions, AverageCondition), String> {
    let v = v.unwrap_or_default();
    let mut o = NonlinearOptions::default();
    if let Some(b) = v.sideslip_asymmetry {
        o.sideslip_asymmetry = b;
    }
    if let Some(b) = v.rotary {
        o.rotary = b;
    }
    if let Some(b) = v.breakdown {
        o.breakdown = b;
    }
    if let Some(b) = v.side_edge {
        o.geometry.side_edge = b;
    }
    if let Some(x) = v.vortex_span_fraction {
        o.geometry.span_fraction = need("vortex_lift.vortex_span_fraction", Some(x), "a fraction in [0, 1]")?;
    }
    if let Some(x) = v.core_height_ratio {
        o.geometry.core_height_ratio = Some(need("vortex_lift.core_height_ratio", Some(x), "a ratio in [0, 2]")?);
    }
    if let Some(x) = v.retained_after_breakdown {
        o.retained_after_breakdown = need("vortex_lift.retained_after_breakdown", Some(x), "a fraction in [0, 1]")?;
    }
    o.validate().map_err(|e| format!("vortex_lift: {e}"))?;
    let beta_ave_deg = match v.beta_ave_deg {
        None => 10.0,
        Some(b) if b.is_finite() && b > 0.0 && b < 90.0 => b,
        Some(b) => {
            return Err(format!(
                "invalid vortex_lift.beta_ave_deg = {b}: expected an angle in (0, 90) deg"
            ));
        }
    };
    let pbar_ave = match v.pbar_ave {
        None => 0.01,
        Some(p) if p.is_finite() && p > 0.0 && p < 1.0 => p,
        Some(p) => {
            return Err(format!(
                "invalid vortex_lift.pbar_ave = {p}: expected a rate p b/2V in (0, 1)"
            ));
        }
    };
    let reading = match v.reading.as_deref() {
        None | Some("paper") => Reading::Paper,
        Some("consistent") => Reading::Consistent,
        Some(r) => {
            return Err(format!(
                "invalid vortex_lift.reading = \"{r}\": expected \"paper\" or \"consistent\""
            ));
        }
    };
    Ok((
        o,
        AverageCondition {
            beta_ave_deg,
            pbar_ave,
            reading,
        },
    ))
}

/// A number or a non-empty list of numbers, each an angle of attack in (-90, 90) deg.
fn alpha_list(field: &str, v: &toml::Value) -> Result<Vec<f64>, String> {
    let number = |x: &toml::Value| -> Result<f64, String> {
        match x {
            toml::Value::Float(f) => angle_deg(field, *f),
            toml::Value::Integer(i) => angle_deg(field, *i as f64),
            other => Err(format!(
                "invalid {field} = {other}: expected a number or a list of numbers (deg)"
            )),
        }
    };
    match v {
        toml::Value::Array(items) if items.is_empty() => {
            Err(format!("invalid {field} = []: expected at least one angle of attack"))
        }
        toml::Value::Array(items) => items.iter().map(number).collect(),
        toml::Value::Table(_) => crate::case::parse_alpha_list(field, v)
            .map_err(|e| e.0)?
            .into_iter()
            .map(|a| angle_deg(field, a))
            .collect(),
        other => Ok(vec![number(other)?]),
    }
}

/// One line for a TOML parse error: the message, and the line it points at.
fn parse(text: &str, default_name: &str, cli_alphas: &[f64]) -> Result<AeroCase, String> {
    let raw: RawCase = toml::from_str(text).map_err(|e| crate::case::one_line_toml_error(&e, text))?;
    match raw.units.as_deref() {
        Some("US" | "SI") => {}
        Some(u) => return Err(format!("invalid units = \"{u}\": expected \"US\" or \"SI\"")),
        None => return Err("missing key `units`: expected \"US\" or \"SI\"".into()),
    }
    let _ = (&raw.mass, &raw.derivatives, &raw.model);
    let (nonlinear, average) = vortex_lift_options(raw.vortex_lift)?;
    let g = raw
        .geometry
        .ok_or("missing table [geometry]: `wingrock derivatives` needs a planform")?;
    let reference = raw.reference.unwrap_or(RawReference { area: None, span: None });
    // without [lattice], the sweep's default (40 x 24 per semispan, uniform spanwise, cosine
    // chordwise), so that a sweep case gives the derivatives its sweep used
    let (geometry, spec, wake) = geometry_and_lattice(
        &g,
        raw.lattice.as_ref(),
        reference.area,
        reference.span,
        crate::sweep_case::default_lattice(),
    )?;
    for (present, table) in [
        (raw.sweep.is_some(), "[sweep]"),
        (raw.experiment.is_some(), "[experiment]"),
    ] {
        if present {
            eprintln!("note: {table} is not used by `wingrock derivatives`");
        }
    }

    let flight = raw.flight;
    let mach = match flight.as_ref().and_then(|f| f.mach) {
        None => 0.0,
        Some(m) if m.is_finite() && (0.0..0.99).contains(&m) => m,
        Some(m) => {
            return Err(format!(
                "invalid flight.mach = {m}: expected a Mach number in [0, 0.99) (Prandtl-Glauert)"
            ));
        }
    };
    if let Some(f) = &flight {
        for (k, v) in [
            ("speed", f.speed),
            ("density", f.density),
            ("theta_deg", f.theta_deg),
            ("gravity", f.gravity),
        ] {
            if let Some(x) = v {
                need(&format!("flight.{k}"), Some(x), "a finite number")?;
            }
        }
    }
    let alphas_deg = if cli_alphas.is_empty() {
        match flight.and_then(|f| f.alpha_deg) {
            Some(v) => alpha_list("flight.alpha_deg", &v)?,
            None => {
                return Err(
                    "missing key flight.alpha_deg: expected a number or a list of numbers (deg), or give --alpha-deg"
                        .into(),
                );
            }
        }
    } else {
        cli_alphas
            .iter()
            .map(|&a| angle_deg("--alpha-deg", a))
            .collect::<Result<_, _>>()?
    };
    let options = SolverOptions {
        mach,
        wake,
        ..SolverOptions::default()
    };
    Ok(AeroCase {
        name: raw.name.unwrap_or_else(|| default_name.to_string()),
        geometry,
        spec,
        options,
        alphas_deg,
        nonlinear,
        average,
    })
}

/// Read and parse a case file; `cli_alphas` (deg) replace the file's `flight.alpha_deg`.
pub(crate) fn load_case(path: &Path, cli_alphas: &[f64]) -> Result<AeroCase, String> {
    let text = crate::case::read_case_text(path).map_err(|e| e.to_string())?;
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    crate::avl_case::with_case_dir(path, || parse(&text, &stem, cli_alphas))
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// The case of `wingrock derivatives --avl FILE`: the file's geometry, lattice and Mach, the
/// default vortex-lift options, and `alphas_deg`.
pub(crate) fn avl_case(path: &Path, alphas_deg: &[f64]) -> Result<AeroCase, String> {
    if alphas_deg.is_empty() {
        return Err("--avl needs at least one --alpha-deg (an AVL geometry file has no flight condition)".into());
    }
    let (file, m) = crate::avl_case::load(path)?;
    if !(0.0..0.99).contains(&m.mach) {
        return Err(format!(
            "{}: Mach = {}: expected a Mach number in [0, 0.99) (Prandtl-Glauert)",
            path.display(),
            m.mach
        ));
    }
    let title = file.title;
    let (nonlinear, average) = vortex_lift_options(None)?;
    Ok(AeroCase {
        name: if title.is_empty() {
            path.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default()
        } else {
            title
        },
        geometry: m.geometry,
        spec: m.spec,
        options: SolverOptions {
            mach: m.mach,
            ..SolverOptions::default()
        },
        alphas_deg: alphas_deg
            .iter()
            .map(|&a| angle_deg("--alpha-deg", a))
            .collect::<Result<_, _>>()?,
        nonlinear,
        average,
    })
}

/// The nonlinear oracle of a case: the case's effects, or every effect off for `potential`.
pub(crate) fn build_oracle(case: &AeroCase, path: &Path, potential: bool) -> Result<VortexLatticeOracle, String> {
    let options = if potential {
        NonlinearOptions::potential()
    } else {
        case.nonlinear.clone()
    };
    VortexLatticeOracle::from_geometry(case.geometry.clone(), &case.spec, &case.options, options)
        .map_err(|e| format!("{}: lattice: {e}", path.display()))
}

/// The nonlinear derivatives at the average condition, and the same for each rung of the
/// effect ladder (label, derivatives, C_L at (α, β)).
struct NonlinearRecord {
    lift: f64,
    derivatives: AverageDerivatives,
    effects: Vec<(&'static str, AverageDerivatives, f64)>,
    breakdown: Option<[f64; 2]>,
}

fn nonlinear_record(
    oracle: &VortexLatticeOracle,
    case: &AeroCase,
    alpha: f64,
    beta: f64,
) -> Result<NonlinearRecord, String> {
    let recipe = RecipeOptions {
        reading: case.average.reading,
        ..RecipeOptions::default()
    };
    let (b, p) = (case.average.beta_ave_deg.to_radians(), case.average.pbar_ave);
    let state = FlightState::steady(alpha, beta).map_err(|e| e.to_string())?;
    let at = oracle.evaluate(&state);
    let derivatives = average_derivatives(oracle, alpha, b, p, &recipe).map_err(|e| e.to_string())?;
    let mut effects = Vec::new();
    let mut ladder = NonlinearOptions::ladder(case.nonlinear.geometry.core_height_ratio);
    // the ladder's last rung is the defaults; end it on the case's own options instead
    ladder.push(("case options", case.nonlinear.clone()));
    for (label, mut opts) in ladder {
        opts.geometry.span_fraction = case.nonlinear.geometry.span_fraction;
        opts.retained_after_breakdown = case.nonlinear.retained_after_breakdown;
        let o = oracle.with_options(opts).map_err(|e| e.to_string())?;
        let d = average_derivatives(&o, alpha, b, p, &recipe).map_err(|e| e.to_string())?;
        effects.push((label, d, o.evaluate(&state).loads.stability.lift));
    }
    Ok(NonlinearRecord {
        lift: at.loads.stability.lift,
        derivatives,
        effects,
        breakdown: at.breakdown.map(|c| [c[0].position.min(1.0), c[1].position.min(1.0)]),
    })
}

const NONLINEAR_KEYS: [&str; 16] = [
    "Cl0", "Cl_beta", "Cl_p0", "Cl_pbeta", "Cl_pp", "Cn0", "Cn_beta", "Cn_p0", "Cn_pbeta", "Cn_pp", "CY0", "CY_beta",
    "CY_p", "Cl_r", "Cn_r", "CY_r",
];

fn nonlinear_values(d: &AverageDerivatives) -> [f64; 16] {
    let r = d.yaw_rate.map_or([f64::NAN; 3], |y| [y.cl_r, y.cn_r, y.cy_r]);
    [
        d.cl0, d.cl_beta, d.cl_p0, d.cl_pbeta, d.cl_pp, d.cn0, d.cn_beta, d.cn_p0, d.cn_pbeta, d.cn_pp, d.cy0,
        d.cy_beta, d.cy_p, r[0], r[1], r[2],
    ]
    .map(|x| x + 0.0)
}

fn nonlinear_json(d: &AverageDerivatives) -> Value {
    let map: serde_json::Map<String, Value> = NONLINEAR_KEYS
        .iter()
        .zip(nonlinear_values(d))
        .map(|(k, v)| (k.to_string(), json!(v)))
        .collect();
    Value::Object(map)
}

fn reading_name(r: Reading) -> &'static str {
    match r {
        Reading::Paper => "paper",
        Reading::Consistent => "consistent",
    }
}

/// `x + 0.0` turns an exact negative zero (a sum of cancelling terms) into a positive one.
fn axis_values(d: &AxisDerivatives) -> [f64; 13] {
    [
        d.lift,
        d.lift_alpha,
        d.cy_beta,
        d.cl_beta,
        d.cn_beta,
        d.cy_p,
        d.cl_p,
        d.cn_p,
        d.cy_r,
        d.cl_r,
        d.cn_r,
        d.cm_alpha,
        d.cm_q,
    ]
    .map(|x| x + 0.0)
}

const AXIS_KEYS: [&str; 13] = [
    "CL", "CL_alpha", "CY_beta", "Cl_beta", "Cn_beta", "CY_p", "Cl_p", "Cn_p", "CY_r", "Cl_r", "Cn_r", "Cm_alpha",
    "Cm_q",
];

fn axis_json(d: &AxisDerivatives) -> Value {
    let map: serde_json::Map<String, Value> = AXIS_KEYS
        .iter()
        .zip(axis_values(d))
        .map(|(k, v)| (k.to_string(), json!(v)))
        .collect();
    Value::Object(map)
}

fn spacing_name(s: Spacing) -> &'static str {
    match s {
        Spacing::Uniform => "uniform",
        Spacing::Cosine => "cosine",
        Spacing::Avl(_) => "avl",
    }
}

/// The output of `wingrock derivatives`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Tables.
    Table,
    /// A JSON array, one object per angle of attack.
    Json,
    /// AVL's `ST` layout, one block per angle of attack (docs/avl.md).
    AvlSt,
}

/// `wingrock derivatives CASE [--alpha-deg A]... [--beta-deg B] [--potential] [--json]`.
///
/// `alphas_deg` empty: the case's `[flight] alpha_deg`. The analytic potential-flow derivatives
/// at (α, β) are always given. Without `potential`, the nonlinear model with vortex lift also
/// gives the docs/theory.md §3 derivatives at the average condition of `[vortex_lift]` and the contribution
/// of each effect; the JSON says which with `"vortex_lift"`.
pub fn derivatives(
    path: &Path,
    from_avl: bool,
    alphas_deg: &[f64],
    beta_deg: f64,
    potential: bool,
    format: Format,
    vtk: Option<&Path>,
) -> Result<String, String> {
    let json = format == Format::Json;
    let case = if from_avl {
        avl_case(path, alphas_deg)?
    } else {
        load_case(path, alphas_deg)?
    };
    let beta_deg = angle_deg("--beta-deg", beta_deg)?;
    // --potential skips the suction tables (one more pass over the lattice)
    let (oracle, model) = if potential {
        let m = AeroModel::new(case.geometry.clone(), &case.spec, &case.options)
            .map_err(|e| format!("{}: lattice: {e}", path.display()))?;
        (None, Some(m))
    } else {
        (Some(build_oracle(&case, path, false)?), None)
    };
    let model_ref: &AeroModel = match (&oracle, &model) {
        (Some(o), _) => o.model(),
        (None, Some(m)) => m,
        (None, None) => return Err("internal: no model built".into()),
    };
    let r = model_ref.reference();
    let m = case.geometry.moment_reference();
    let n = model_ref.lattice().len();
    let mut records = Vec::with_capacity(case.alphas_deg.len());
    for &a in &case.alphas_deg {
        let d = model_ref
            .derivatives(a.to_radians(), beta_deg.to_radians())
            .map_err(|e| e.to_string())?;
        let nl = match &oracle {
            None => None,
            Some(o) => Some(nonlinear_record(o, &case, a.to_radians(), beta_deg.to_radians())?),
        };
        records.push((a, d, nl));
    }
    if let Some(dir) = vtk {
        let states = case
            .alphas_deg
            .iter()
            .map(|&a| {
                let s = FlightState::steady(a.to_radians(), beta_deg.to_radians()).map_err(|e| e.to_string())?;
                Ok((
                    format!("alpha = {a} deg, beta = {beta_deg} deg"),
                    model_ref.unit_solutions().circulation(&s),
                ))
            })
            .collect::<Result<Vec<_>, String>>()?;
        crate::vtk::write_steady(dir, &case.name, model_ref.geometry(), model_ref.lattice(), &states)?;
    }
    if format == Format::AvlSt {
        let strips = model_ref.lattice().strips().len();
        return Ok(records
            .iter()
            .map(|(_, d, _)| crate::avl_case::avl_st(&case.name, &case.geometry, case.options.mach, d, n, strips))
            .collect::<Vec<_>>()
            .join("\n"));
    }
    let model_name = if potential {
        "potential-flow vortex lattice"
    } else {
        "vortex lattice with vortex lift (Lamar/Polhamus suction analogy, vortex breakdown)"
    };
    if json {
        let arr: Vec<Value> = records
            .iter()
            .map(|(a, d, nl)| {
                let mut v = json!({
                    "case": case.name,
                    "alpha_deg": a,
                    "beta_deg": beta_deg,
                    "mach": case.options.mach,
                    "model": model_name,
                    "vortex_lift": !potential,
                    "reference": {
                        "area": r.area,
                        "span": r.span,
                        "chord": r.chord,
                        "moment_ref_x": m.x,
                        "moment_ref_z": m.z,
                    },
                    "lattice": {
                        "n_span": case.spec.n_span,
                        "n_chord": case.spec.n_chord,
                        "span_spacing": spacing_name(case.spec.span_spacing),
                        "chord_spacing": spacing_name(case.spec.chord_spacing),
                        "vortices": n,
                    },
                    "body": axis_json(&d.body),
                    "stability": axis_json(&d.stability),
                });
                for (key, sp) in [("sspace", case.spec.span_spacing), ("cspace", case.spec.chord_spacing)] {
                    if let Spacing::Avl(p) = sp {
                        v["lattice"][key] = json!(p);
                    }
                }
                if let Some(nl) = nl {
                    let effects: Vec<Value> = nl
                        .effects
                        .iter()
                        .map(|(label, e, cl)| {
                            let mut o = nonlinear_json(e);
                            o["effect"] = json!(label);
                            o["CL"] = json!(cl);
                            o
                        })
                        .collect();
                    v["nonlinear"] = json!({
                        "CL": nl.lift,
                        "average_condition": {
                            "beta_ave_deg": case.average.beta_ave_deg,
                            "pbar_ave": case.average.pbar_ave,
                            "pbar_max": 2.0 * case.average.pbar_ave,
                            "reading": reading_name(case.average.reading),
                        },
                        "derivatives": nonlinear_json(&nl.derivatives),
                        "breakdown_x_over_root_chord": nl.breakdown.map(|b| json!({"right": b[0], "left": b[1]})),
                        "effects": effects,
                    });
                }
                v
            })
            .collect();
        let mut s = serde_json::to_string_pretty(&arr).map_err(|e| e.to_string())?;
        s.push('\n');
        return Ok(s);
    }
    let header_model = if potential {
        "potential-flow vortex lattice (vortex lift not modelled)"
    } else {
        "vortex lattice; potential-flow derivatives, then the nonlinear model with vortex lift"
    };
    let mut out = format!(
        "{}: {header_model}, {} x {} per semispan ({n} vortices)\n\
         S = {:.6}, b = {:.6}, c = {:.6}, moment reference x = {:.6}; beta = {beta_deg} deg, Mach {}\n\
         per rad; body axes: rates p b/2V, r b/2V; stability axes: rates p' b/2V, r' b/2V\n\n",
        case.name, case.spec.n_span, case.spec.n_chord, r.area, r.span, r.chord, m.x, case.options.mach
    );
    let mut header = vec!["alpha_deg", "axes"];
    header.extend(AXIS_KEYS);
    let mut rows = Vec::new();
    for (a, d, _) in &records {
        for (label, x) in [("body", &d.body), ("stability", &d.stability)] {
            let mut row = vec![format!("{a}"), label.to_string()];
            row.extend(axis_values(x).iter().map(|v| format!("{v:.5}")));
            rows.push(row);
        }
    }
    out.push_str(&table(&header, &rows));
    if !potential {
        out.push_str(&format!(
            "\nNonlinear derivatives (body axes, secant, docs/theory.md \u{a7}3 reading \"{}\") at beta_ave = {} deg, pbar_ave = {}, pbar_max = {}:\n\n",
            reading_name(case.average.reading),
            case.average.beta_ave_deg,
            case.average.pbar_ave,
            2.0 * case.average.pbar_ave
        ));
        let mut header = vec!["alpha_deg", "effect", "CL"];
        header.extend(["Cl_beta", "Cl_p0", "Cl_pbeta", "Cl_pp", "Cn_beta", "Cn_p0", "CY_beta"]);
        let mut rows = Vec::new();
        for (a, _, nl) in &records {
            let Some(nl) = nl else { continue };
            for (label, e, cl) in &nl.effects {
                let v = nonlinear_values(e);
                let mut row = vec![format!("{a}"), (*label).to_string(), format!("{cl:.4}")];
                row.extend(
                    [v[1], v[2], v[3], v[4], v[6], v[7], v[11]]
                        .iter()
                        .map(|x| format!("{x:.4}")),
                );
                rows.push(row);
            }
        }
        out.push_str(&table(&header, &rows));
        out.push_str(
            "\nEach row adds one effect to the one above; the last row is the case's own options (the reported model).\n",
        );
    }
    Ok(out)
}
