//! Dimensional and barred derivatives (docs/theory.md §1.1, Eq. 15, Eq. 19's g/f/h) against the
//! printed values and independent hand evaluations.

use crate::common::{delta80, rel};
use wingrock_dynamics::{
    BarredDerivatives, Case, Derivatives, DimensionalDerivatives, Eq5Roll, FlightCondition, Kinematics, MassProperties,
    ReferenceGeometry,
};

/// Formulas re-evaluated in a different order than the library: agreement is to round-off,
/// a few ulps per operation over ~10 operations.
const ROUND_OFF: f64 = 1e-12;

/// A fully populated 3-DOF case: every derivative nonzero, I_xz ≠ 0, α_s ≠ 30°.
fn full_case() -> Case {
    Case {
        flight: FlightCondition {
            speed: 120.0,
            density: 0.0023,
            alpha_s: 25f64.to_radians(),
            theta: 0.3,
            gravity: 32.174,
        },
        mass: MassProperties {
            mass: 1.7,
            ixx: 0.21,
            izz: 0.93,
            ixz: -0.04,
        },
        reference: ReferenceGeometry { area: 4.1, span: 2.3 },
        derivatives: Derivatives {
            cl0: 0.003,
            cl_beta: -0.11,
            cl_p0: 0.04,
            cl_pbeta: -0.27,
            cl_pp: -0.8,
            cl_r: 0.12,
            cn0: -0.002,
            cn_beta: 0.07,
            cn_p0: -0.03,
            cn_pbeta: 0.05,
            cn_pp: 0.2,
            cn_r: -0.35,
            cy0: 0.001,
            cy_beta: -0.6,
            cy_p: 0.09,
            cy_r: 0.4,
        },
    }
}

#[test]
fn spec_4_1_dimensional_derivatives() {
    let d = DimensionalDerivatives::from_case(&delta80());
    // Tolerance: half a unit in the last digit docs/theory.md prints.
    assert!((d.l.beta - -68.43).abs() <= 0.005, "L_beta = {}", d.l.beta);
    assert!((d.l.p0 - 0.1207).abs() <= 0.00005, "L_p0 = {}", d.l.p0);
    assert!((d.l.pbeta - -0.724).abs() <= 0.0005, "L_pbeta = {}", d.l.pbeta);
    assert!((d.l.pp - -0.00851).abs() <= 0.000005, "L_pp = {}", d.l.pp);
    // Ω = (−s L_β)^{1/2} = 5.8493 rad/s (Eq. 7), same rule.
    let omega = (-0.5 * d.l.beta).sqrt();
    assert!((omega - 5.8493).abs() <= 0.00005, "Omega = {omega}");
}

#[test]
fn dimensional_derivatives_match_hand_formulas() {
    let c = full_case();
    let d = DimensionalDerivatives::from_case(&c);
    let (rho, v) = (c.flight.density, c.flight.speed);
    let (s, b, m) = (c.reference.area, c.reference.span, c.mass.mass);
    let (ixx, izz) = (c.mass.ixx, c.mass.izz);
    let q = 0.5 * rho * v * v;
    let ca = c.flight.alpha_s.cos();
    let k = &c.derivatives;
    let checks = [
        ("L_0", d.l.x0, q * s * b * k.cl0 / ixx),
        ("L_beta", d.l.beta, q * s * b * k.cl_beta / ixx),
        ("L_p0", d.l.p0, q * s * b * b * k.cl_p0 / (2.0 * ixx * v)),
        ("L_pbeta", d.l.pbeta, q * s * b * b * k.cl_pbeta / (2.0 * ixx * v)),
        ("L_pp", d.l.pp, q * s * b * b * b * k.cl_pp / (4.0 * ixx * v * v)),
        ("L_r", d.l.r, q * s * b * b * k.cl_r / (2.0 * ixx * v) * ca),
        ("N_0", d.n.x0, q * s * b * k.cn0 / izz),
        ("N_beta", d.n.beta, q * s * b * k.cn_beta / izz),
        ("N_p0", d.n.p0, q * s * b * b * k.cn_p0 / (2.0 * izz * v)),
        ("N_pbeta", d.n.pbeta, q * s * b * b * k.cn_pbeta / (2.0 * izz * v)),
        ("N_pp", d.n.pp, q * s * b * b * b * k.cn_pp / (4.0 * izz * v * v)),
        ("N_r", d.n.r, q * s * b * b * k.cn_r / (2.0 * izz * v) * ca),
        ("Y_0", d.y0, q * s * k.cy0 / (m * v)),
        ("Y_beta", d.y_beta, q * s * k.cy_beta / (m * v)),
        ("Y_p", d.y_p, q * s * b * k.cy_p / (2.0 * m * v * v)),
        ("Y_r", d.y_r, q * s * b * k.cy_r / (2.0 * m * v * v)),
    ];
    for (name, got, want) in checks {
        assert!(rel(got, want) <= ROUND_OFF, "{name}: {got} vs {want}");
    }
}

#[test]
fn eq5_coefficients_are_the_dimensional_rolling_derivatives() {
    let c = delta80();
    let d = DimensionalDerivatives::from_case(&c);
    let m = Eq5Roll::from_case(&c, Kinematics::Paper);
    assert_eq!(
        (m.l0, m.l_beta, m.l_p0, m.l_pbeta, m.l_pp),
        (d.l.x0, d.l.beta, d.l.p0, d.l.pbeta, d.l.pp)
    );
    assert!(rel(m.sin_alpha, 0.5) <= ROUND_OFF);
    assert_eq!(m.kinematics, Kinematics::Paper);
}

#[test]
fn eq15_barred_derivatives_match_hand_evaluation() {
    let c = full_case();
    let d = DimensionalDerivatives::from_case(&c);
    let bar = BarredDerivatives::from_case(&c);
    let (ixx, izz, ixz) = (c.mass.ixx, c.mass.izz, c.mass.ixz);
    let (sa, ca) = c.flight.alpha_s.sin_cos();
    let ibar = 1.0 / (1.0 - ixz * ixz / (ixx * izz));
    let lbar = |lx: f64, nx: f64| ibar * (lx + ixz / ixx * nx);
    let nbar = |lx: f64, nx: f64| ibar * (ixz / izz * lx + nx) / ca;
    let pairs = [
        ("0", bar.l.x0, bar.n.x0, d.l.x0, d.n.x0),
        ("beta", bar.l.beta, bar.n.beta, d.l.beta, d.n.beta),
        ("p0", bar.l.p0, bar.n.p0, d.l.p0, d.n.p0),
        ("pbeta", bar.l.pbeta, bar.n.pbeta, d.l.pbeta, d.n.pbeta),
        ("pp", bar.l.pp, bar.n.pp, d.l.pp, d.n.pp),
        ("r", bar.l.r, bar.n.r, d.l.r, d.n.r),
    ];
    for (x, lb, nb, lx, nx) in pairs {
        assert!(rel(lb, lbar(lx, nx)) <= ROUND_OFF, "Lbar_{x}: {lb} vs {}", lbar(lx, nx));
        assert!(rel(nb, nbar(lx, nx)) <= ROUND_OFF, "Nbar_{x}: {nb} vs {}", nbar(lx, nx));
    }
    assert_eq!(bar.y0, d.y0); // docs/theory.md §1.3
    assert_eq!(bar.y_beta, d.y_beta);
    assert!(rel(bar.y_p, d.y_p + sa) <= ROUND_OFF);
    assert!(rel(bar.y_r, (d.y_r - ca) * ca) <= ROUND_OFF);
    assert!(rel(bar.y_phi, c.flight.gravity / c.flight.speed * c.flight.theta.cos()) <= ROUND_OFF);
}

/// docs/theory.md §1.3 under Eq. 19: P_X = L̄_X − ρN̄_X = (Ī q̄Sb²/(2V I_xx))(g C_lX + f C_nX), with
/// ρ = L̄_r/N̄_r and an extra b/2V for X = pp. Both sides involve cancellation between terms of
/// similar size (ρN̄_X is comparable to L̄_X), so a looser 1e-10 than plain round-off.
#[test]
fn eq19_g_f_h_identity() {
    let c = full_case();
    let bar = BarredDerivatives::from_case(&c);
    let (ixx, izz, ixz) = (c.mass.ixx, c.mass.izz, c.mass.ixz);
    let k = &c.derivatives;
    let (v, s, b) = (c.flight.speed, c.reference.area, c.reference.span);
    let q = c.flight.dynamic_pressure();
    let ibar = 1.0 / (1.0 - ixz * ixz / (ixx * izz));
    let h = (izz * k.cl_r + ixz * k.cn_r) / (ixz * k.cl_r + ixx * k.cn_r);
    let g = 1.0 - h * ixz / izz;
    let f = (ixx / izz) * (ixz / ixx - h);
    let rho = bar.l.r / bar.n.r;
    assert!(rel(rho, h * c.flight.alpha_s.cos()) <= 1e-10, "rho = h cos(alpha)");
    let kp = ibar * q * s * b * b / (2.0 * v * ixx);
    let cases = [
        ("p0", bar.l.p0 - rho * bar.n.p0, kp * (g * k.cl_p0 + f * k.cn_p0)),
        (
            "pbeta",
            bar.l.pbeta - rho * bar.n.pbeta,
            kp * (g * k.cl_pbeta + f * k.cn_pbeta),
        ),
        (
            "pp",
            bar.l.pp - rho * bar.n.pp,
            kp * b / (2.0 * v) * (g * k.cl_pp + f * k.cn_pp),
        ),
        (
            "beta",
            bar.l.beta - rho * bar.n.beta,
            ibar * q * s * b / ixx * (g * k.cl_beta + f * k.cn_beta),
        ),
    ];
    for (x, lhs, rhs) in cases {
        assert!(rel(lhs, rhs) <= 1e-10, "P_{x}: {lhs} vs {rhs}");
    }
}
