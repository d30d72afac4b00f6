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

use crate::case::CaseSource;
use crate::failure::Failure;
use crate::output::table;
use serde_json::{Value, json};
use std::path::Path;

/// Where `wingrock derivatives` takes its planform from: a case, or an AVL file (`--avl`).
#[derive(Debug, Clone, Copy)]
pub enum DerivativesInput<'a> {
    /// A case with `[geometry]` (and `[lattice]`, `[flight]`, `[vortex_lift]`).
    Case(&'a CaseSource),
    /// An AVL geometry file: its surfaces, reference values, Mach and lattice.
    Avl(&'a Path),
}
use wingrock_aero::average_conditions::{AverageDerivatives, Reading, RecipeOptions, average_derivatives};
use wingrock_aero::{
    AeroModel, AxisDerivatives, FlightState, NonlinearOptions, SolverOptions, Spacing, VortexLatticeOracle,
    effect_ladder,
};
use wingrock_case::PlanformCase;

/// Parse a case; `cli_alphas` (deg) replace the file's `flight.alpha_deg`.
pub(crate) fn load_case(source: &CaseSource, cli_alphas: &[f64], command: &str) -> Result<PlanformCase, Failure> {
    crate::case::load(
        source,
        |t, n| PlanformCase::parse(t, n, cli_alphas, command),
        |c| &c.notes,
    )
}

/// The case of `wingrock derivatives --avl FILE`: the file's geometry, lattice and Mach, the
/// default vortex-lift options, and `alphas_deg`.
pub(crate) fn avl_case(path: &Path, alphas_deg: &[f64]) -> Result<PlanformCase, Failure> {
    if alphas_deg.is_empty() {
        return Err(Failure::flag(
            "--alpha-deg",
            "--avl needs at least one --alpha-deg (an AVL geometry file has no flight condition)",
        ));
    }
    let (file, m) = crate::avl_case::load(path)?;
    if !(0.0..0.99).contains(&m.mach) {
        return Err(format!(
            "{}: Mach = {}: expected a Mach number in [0, 0.99) (Prandtl-Glauert)",
            path.display(),
            m.mach
        )
        .into());
    }
    let title = file.title;
    let defaults = PlanformCase::defaults();
    Ok(PlanformCase {
        name: if title.is_empty() {
            crate::case::stem(path)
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
            .map(|&a| angle_flag("--alpha-deg", a))
            .collect::<Result<_, _>>()?,
        nonlinear: defaults.0,
        potential: false,
        average: defaults.1,
        notes: Vec::new(),
    })
}

/// The nonlinear oracle of a case: the case's effects, or every effect off for `potential`.
pub(crate) fn build_oracle(case: &PlanformCase, label: &str, potential: bool) -> Result<VortexLatticeOracle, String> {
    let options = if potential {
        NonlinearOptions::potential()
    } else {
        case.nonlinear.clone()
    };
    VortexLatticeOracle::from_geometry(case.geometry.clone(), &case.spec, &case.options, options)
        .map_err(|e| format!("{label}: lattice: {e}"))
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
    case: &PlanformCase,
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
    let effects = effect_ladder(oracle, alpha, beta, b, p, &recipe)
        .map_err(|e| e.to_string())?
        .into_iter()
        .map(|r| (r.label, r.derivatives, r.lift))
        .collect();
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
    input: DerivativesInput<'_>,
    alphas_deg: &[f64],
    beta_deg: f64,
    potential: bool,
    format: Format,
    vtk: Option<&Path>,
) -> Result<String, Failure> {
    let json = format == Format::Json;
    let (case, label) = match input {
        DerivativesInput::Avl(path) => (avl_case(path, alphas_deg)?, path.display().to_string()),
        DerivativesInput::Case(source) => (load_case(source, alphas_deg, "derivatives")?, source.label.clone()),
    };
    let potential = potential || case.potential;
    let beta_deg = beta_flag(beta_deg)?;
    // --potential skips the suction tables (one more pass over the lattice)
    let (oracle, model) = if potential {
        let m = AeroModel::new(case.geometry.clone(), &case.spec, &case.options)
            .map_err(|e| format!("{label}: lattice: {e}"))?;
        (None, Some(m))
    } else {
        (Some(build_oracle(&case, &label, false)?), None)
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

/// `--beta-deg`: a sideslip in (-90, 90) deg.
pub(crate) fn beta_flag(beta_deg: f64) -> Result<f64, Failure> {
    angle_flag("--beta-deg", beta_deg)
}

/// An angle flag in (-90, 90) deg.
pub(crate) fn angle_flag(flag: &str, v: f64) -> Result<f64, Failure> {
    if v.is_finite() && v.abs() < 90.0 {
        Ok(v)
    } else {
        Err(Failure::flag(
            flag,
            format!(
                "invalid {flag} = {}: expected an angle in (-90, 90) deg",
                wingrock_case::num(v)
            ),
        ))
    }
}
