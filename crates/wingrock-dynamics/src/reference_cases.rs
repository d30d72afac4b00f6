//! Reference cases shared by the tests, the benchmarks and the docs, so that every place that
//! says "the docs/theory.md §4.1 case" or "the flying wing" means the same numbers.
//!
//! Units: ft, slug, s. Each case says where its numbers come from; "representative" means
//! chosen to exercise the theory, not measured.

use crate::types::{Case, Derivatives, FlightCondition, MassProperties, ReferenceGeometry};

/// Sea-level standard density, slug/ft³.
pub const RHO_SEA_LEVEL_US: f64 = 0.002377;
/// Standard gravity, ft/s² (rounded as in the solver tests).
pub const G_US: f64 = 32.174;

/// The 80° flat delta free-to-roll model of docs/theory.md §4.1 with the exact planform
/// ($c_r = 1$ ft, $b = 2c_r\tan 10°$, $S = c_r b/2$), $I_{xx} = 2.7\times10^{-4}$ slug ft²,
/// V = 50 ft/s, α_s = 30°, and the representative derivatives
/// (C_lβ = −0.10, C_lp0 = +0.05, C_lpβ = −0.30, C_lpp = −1.0). The printed
/// Ω = 5.8493 rad/s and A = 0.61598 rad come from this exact geometry.
pub fn delta80_spec_4_1() -> Case {
    let span = 2.0 * 10f64.to_radians().tan();
    let alpha = 30f64.to_radians();
    Case {
        flight: FlightCondition {
            speed: 50.0,
            density: RHO_SEA_LEVEL_US,
            alpha_s: alpha,
            theta: alpha,
            gravity: G_US,
        },
        mass: MassProperties::roll_only(2.7e-4),
        reference: ReferenceGeometry { area: 0.5 * span, span },
        derivatives: Derivatives {
            cl_beta: -0.10,
            cl_p0: 0.05,
            cl_pbeta: -0.30,
            cl_pp: -1.0,
            ..Default::default()
        },
    }
}

/// A constructed (representative) 76° delta flying wing with a fin as a free-flight model at
/// 300 ft/s, α_s = θ = 25° (`fixtures/flying_wing_3dof.toml`, the solver tests' "set B"): unstable
/// basic roll damping, light yaw damping, gravity, N_β and phase lags all present.
pub fn flying_wing_76_300fps() -> Case {
    let alpha = 25f64.to_radians();
    Case {
        flight: FlightCondition {
            speed: 300.0,
            density: RHO_SEA_LEVEL_US,
            alpha_s: alpha,
            theta: alpha,
            gravity: G_US,
        },
        mass: MassProperties {
            mass: 283.0,
            ixx: 917.0,
            izz: 8870.0,
            ixz: 150.0,
        },
        reference: ReferenceGeometry {
            area: 100.0,
            span: 10.0,
        },
        derivatives: Derivatives {
            cl0: 0.0,
            cl_beta: -0.12,
            cl_p0: 0.02,
            cl_pbeta: -0.3,
            cl_pp: -0.8,
            cl_r: 0.15,
            cn0: 0.0,
            cn_beta: 0.1,
            cn_p0: -0.05,
            cn_pbeta: 0.1,
            cn_pp: 0.2,
            cn_r: -0.5,
            cy0: 0.0,
            cy_beta: -0.8,
            cy_p: 0.15,
            cy_r: 0.4,
        },
    }
}
