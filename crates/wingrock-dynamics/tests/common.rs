//! Shared test cases and helpers.

use wingrock_dynamics::{Case, MassProperties};

/// The 80° delta free-to-roll model of docs/theory.md §4.1 (ft, slug, s), from
/// [`wingrock_dynamics::reference_cases`].
pub fn delta80() -> Case {
    wingrock_dynamics::reference_cases::delta80_spec_4_1()
}

/// The docs/theory.md §4.1 unstable-cycle case: C_lp0 = −0.02, C_lpβ = +0.3, C_lpp = 0 (A = π/10 exactly).
pub fn delta80_unstable() -> Case {
    let mut c = delta80();
    c.derivatives.cl_p0 = -0.02;
    c.derivatives.cl_pbeta = 0.3;
    c.derivatives.cl_pp = 0.0;
    c
}

/// The docs/theory.md §4.1 case made 3-DOF without coupling: Ȳ_p = sin α_s, Ȳ_β = Ȳ_r = Ȳ_φ = 0 (C_Yr chosen
/// so that Y_r = cos α_s; g = 0), I_xz = 0 and no yawing moments, so that a start with
/// β = φ sin α_s keeps β ≡ φ sin α_s and Eq. 13 is Eq. 5 exactly.
pub fn delta80_uncoupled_3dof() -> Case {
    let mut c = delta80();
    c.flight.gravity = 0.0;
    c.mass = MassProperties {
        mass: 0.05,
        ixx: 2.7e-4,
        izz: 1.2e-3,
        ixz: 0.0,
    };
    let (q, s, b, v) = (
        c.flight.dynamic_pressure(),
        c.reference.area,
        c.reference.span,
        c.flight.speed,
    );
    c.derivatives.cy_r = 2.0 * c.mass.mass * v * v * c.flight.alpha_s.cos() / (q * s * b);
    c
}

/// A coupled 3-DOF variant with a stable wing-rock cycle (A ≈ 0.885 rad): side force, yaw
/// damping, a product of inertia, roll–yaw cross derivatives and gravity (θ = 1.5 rad, so
/// Ȳ_φ = 0.046 s⁻¹ is small enough for a cycle to survive).
pub fn delta80_coupled_3dof() -> Case {
    let mut c = delta80_uncoupled_3dof();
    c.flight.gravity = 32.174;
    c.flight.theta = 1.5;
    c.mass.ixz = -1.0e-5;
    c.derivatives.cl_r = 0.02;
    c.derivatives.cn_r = -0.3;
    c.derivatives.cy_beta = -0.2;
    c.derivatives.cy_r = 0.0;
    c.derivatives.cn_p0 = -0.01;
    c
}

/// The solver tests' "set B" (`crates/wingrock-solver/tests/common.rs`, also
/// `fixtures/flying_wing_3dof.toml`): a constructed 76° delta flying wing with a fin at
/// 300 ft/s, α_s = θ = 25° (ft, slug, s), with gravity (Ȳ_φ = g cos θ/V ≠ 0).
pub fn delta76_300fps() -> Case {
    wingrock_dynamics::reference_cases::flying_wing_76_300fps()
}

/// |a/b − 1|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}
