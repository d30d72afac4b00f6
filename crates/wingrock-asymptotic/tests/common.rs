//! Shared fixtures: the 80° delta free-to-roll model of docs/theory.md §4.1.

use wingrock_dynamics::Case;

/// The docs/theory.md §4.1 case of `reference_cases`: c_r = 1 ft, b = 2 c_r tan 10°,
/// S = c_r b/2, I_xx = 2.7e-4 slug ft², V = 50 ft/s, ρ = 0.002377 slug/ft³, α_s = 30°,
/// (C_lβ, C_lp0, C_lpβ, C_lpp) = (−0.10, +0.05, −0.30, −1.0). The exact geometry (not the rounded
/// S = 0.1763, b = 0.3527 of the table) is what reproduces the printed A = 0.61598 rad.
pub fn delta80() -> Case {
    wingrock_dynamics::reference_cases::delta80_spec_4_1()
}

/// [`delta80`] with other roll derivatives (C_l0, C_lβ, C_lp0, C_lpβ, C_lpp).
pub fn delta80_with(cl0: f64, cl_beta: f64, cl_p0: f64, cl_pbeta: f64, cl_pp: f64) -> Case {
    let mut case = delta80();
    let d = &mut case.derivatives;
    (d.cl0, d.cl_beta, d.cl_p0, d.cl_pbeta, d.cl_pp) = (cl0, cl_beta, cl_p0, cl_pbeta, cl_pp);
    case
}

/// Relative difference |a − b|/|b|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}
