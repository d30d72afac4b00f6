//! `wingrock aero CASE --alpha-deg A [--beta-deg B] [--pbar P] [--rbar R] [--potential] [--json]`:
//! the coefficients of one state from the vortex-lattice model with vortex lift.
//!
//! The case file is the one of `wingrock derivatives` (`[geometry]`, `[lattice]`, optional
//! `[flight] mach` and `[vortex_lift]` effects; `flight.alpha_deg` is not needed). Without
//! `--potential` the model includes the vortex lift. Output: one JSON object with `CL`, `CD`
//! (stability axes), `CY`, `Cl`, `Cm`, `Cn` (body axes; `Cl` positive right wing down, `Cn` nose
//! right), and `alpha_deg`, `beta_deg`, `pbar` ($pb/2V$), `rbar` ($rb/2V$), body-axis rates.

use crate::case::CaseSource;
use crate::derivatives::{angle_flag, build_oracle, load_case};
use crate::failure::Failure;
use serde_json::json;
use std::path::Path;
use wingrock_aero::FlightState;

/// Coefficients at one state; `json` selects the JSON object, otherwise a short table with the
/// same numbers.
pub fn aero(
    source: &CaseSource,
    alpha_deg: f64,
    beta_deg: f64,
    pbar: f64,
    rbar: f64,
    potential: bool,
    json: bool,
    vtk: Option<&Path>,
) -> Result<String, Failure> {
    let alpha_deg = angle_flag("--alpha-deg", alpha_deg)?;
    let beta_deg = angle_flag("--beta-deg", beta_deg)?;
    for (name, v) in [("--pbar", pbar), ("--rbar", rbar)] {
        if !v.is_finite() || v.abs() >= 1.0 {
            return Err(Failure::flag(
                name,
                format!("invalid {name} = {v}: expected a nondimensional rate in (-1, 1)"),
            ));
        }
    }
    let case = load_case(source, &[alpha_deg], "aero")?;
    let potential = potential || case.potential;
    let oracle = build_oracle(&case, &source.label, potential)?;
    let state =
        FlightState::new(alpha_deg.to_radians(), beta_deg.to_radians(), pbar, 0.0, rbar).map_err(|e| e.to_string())?;
    let l = oracle.evaluate(&state).loads;
    if let Some(dir) = vtk {
        let m = oracle.model();
        let gamma = m.unit_solutions().circulation(&state);
        let label = format!("alpha = {alpha_deg} deg, beta = {beta_deg} deg, pbar = {pbar}, rbar = {rbar}");
        crate::vtk::write_steady(dir, &case.name, m.geometry(), m.lattice(), &[(label, gamma)])?;
    }
    // `+ 0.0` turns an exact negative zero (cancelling sums in symmetric flight) into +0
    let (cl_, cd, cy, roll, pitch, yaw) = (
        l.stability.lift + 0.0,
        l.stability.drag + 0.0,
        l.body.cy + 0.0,
        l.body.cl + 0.0,
        l.body.cm + 0.0,
        l.body.cn + 0.0,
    );
    if json {
        let v = json!({
            "CL": cl_,
            "CD": cd,
            "CY": cy,
            "Cl": roll,
            "Cm": pitch,
            "Cn": yaw,
            "alpha_deg": alpha_deg,
            "beta_deg": beta_deg,
            "pbar": pbar,
            "rbar": rbar,
        });
        let mut s = serde_json::to_string(&v).map_err(|e| e.to_string())?;
        s.push('\n');
        return Ok(s);
    }
    let model = if potential {
        "potential-flow vortex lattice"
    } else {
        "vortex lattice with vortex lift"
    };
    Ok(format!(
        "{}: {model}; alpha = {alpha_deg} deg, beta = {beta_deg} deg, pbar = {pbar}, rbar = {rbar}\n\
         CL = {cl_:.6}  CD = {cd:.6}  (stability axes)\n\
         CY = {cy:.6}  Cl = {roll:.6}  Cm = {pitch:.6}  Cn = {yaw:.6}  (body axes, Cl right wing down)\n",
        case.name
    ))
}
