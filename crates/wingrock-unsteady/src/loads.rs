//! Stage 4: loads on the bound lattice.
//!
//! Kutta–Joukowski on every bound segment with the full local velocity relative to the moving
//! wing, plus the unsteady term of the pressure jump on every ring:
//!
//! $$\vec F = \rho\sum_{segments}\Gamma_s\,\vec V_{rel}(\vec m_s)\times\vec l_s
//!   + \rho\sum_{rings}\frac{d\Gamma_r}{dt}\,A_r\,\hat n_r,$$
//!
//! which is the unsteady Bernoulli equation integrated over each panel (Katz & Plotkin,
//! *Low-Speed Aerodynamics*, 2nd ed., 2001, §13.12, Eq. 13.148 and the Kutta–Joukowski form of
//! §12.3): the tangential-velocity terms of the pressure jump are the Kutta–Joukowski force of the
//! segments, and $\partial\Gamma/\partial t$ is the time derivative of the potential jump in the
//! wing-fixed frame. $\Gamma_s$ is the net circulation of segment $s$; on an edge whose sheet is
//! attached it includes the newest wake ring, so a separated edge carries no suction.
//! The moment is taken about the moment reference. Everything is per $\rho = V_\infty = c_r = 1$.

use serde::Serialize;

/// Force and moment coefficients at one instant.
///
/// Body axes ($x$ forward, $y$ right, $z$ down) for $C_X$, $C_Y$, $C_N$ and the moments;
/// $C_l$ positive right wing down, $C_m$ nose up, $C_n$ nose right, on the case's $S$, $b$ and
/// $\bar c$. $C_L$ and $C_D$ are in the tunnel frame: perpendicular to and along the freestream in
/// the sting's plane of symmetry (the unrolled $x$–$z$ plane).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
#[allow(non_snake_case)]
pub struct Coefficients {
    /// Lift, tunnel frame.
    pub CL: f64,
    /// Drag, tunnel frame.
    pub CD: f64,
    /// Side force, body axes.
    pub CY: f64,
    /// Normal force $-C_Z$, body axes (up positive).
    pub CN: f64,
    /// Rolling moment, body axes, positive right wing down.
    pub Cl: f64,
    /// Pitching moment, body axes, nose up.
    pub Cm: f64,
    /// Yawing moment, body axes, nose right.
    pub Cn: f64,
}

/// Coefficients from a force and a moment about the reference point, both in wing-fixed geometry
/// axes at $\rho = V = 1$, at angle of attack `alpha` and roll `phi`.
pub(crate) fn coefficients(
    force: [f64; 3],
    moment: [f64; 3],
    alpha: f64,
    phi: f64,
    s_ref: f64,
    b_ref: f64,
    c_ref: f64,
) -> Coefficients {
    let q_s = 0.5 * s_ref;
    // wing-fixed -> tunnel frame: rotation about geometry x by -phi
    let (sp, cp) = phi.sin_cos();
    let f_t = [force[0], force[1] * cp + force[2] * sp, -force[1] * sp + force[2] * cp];
    let (sa, ca) = alpha.sin_cos();
    Coefficients {
        CL: (-f_t[0] * sa + f_t[2] * ca) / q_s,
        CD: (f_t[0] * ca + f_t[2] * sa) / q_s,
        CY: force[1] / q_s,
        CN: force[2] / q_s,
        Cl: -moment[0] / (q_s * b_ref),
        Cm: moment[1] / (q_s * c_ref),
        Cn: -moment[2] / (q_s * b_ref),
    }
}
