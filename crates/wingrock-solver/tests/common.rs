//! Shared derivative sets and helpers of the solver tests.
//!
//! The 3-DOF sets are **constructed, representative** sets (not measurements) for a 76° flat
//! delta wing with a vertical fin flown as a free-flight model, in US units (ft, slug, s). Each
//! has gravity ($\bar Y_\varphi \ne 0$), weathercock stability ($C_{n_\beta} \ne 0$), side force
//! and yaw coupling, so that the sideslip and yaw lag the roll (the phase lags the paper's
//! Eqs. 19–22 drop, docs/theory.md §2.3). Mass and lift are roughly consistent with level flight:
//! $W/(\bar qS) \approx C_L$ of a 76° delta at that α (≈ 1.0 at 30°, 0.85 at 25°).

#![allow(dead_code)] // each test module uses a different subset

use nalgebra::Complex;
use std::f64::consts::PI;
use wingrock_dynamics::{Case, Derivatives, FlightCondition, MassProperties, ReferenceGeometry, ThreeDof};
use wingrock_solver::LimitCycle;

/// Standard gravity, ft/s².
pub const G_US: f64 = 32.174;
/// Sea-level density, slug/ft³.
pub const RHO_US: f64 = 0.002377;

/// Set A: 30 ft/s, α = 30°, a 1.6 lb model (span 1.2 ft, root chord 2.41 ft, S = 1.444 ft²).
///
/// The basic roll damping is *stabilizing* ($C_{l_{p0}} = -0.02$); the origin is unstable
/// through the sideslip that gravity builds up in the bank and the roll-rate-induced sideslip,
/// both lagging the roll (an effective damping $\approx \bar Y_\varphi/G - |\bar Y_\beta|$).
/// The paper's Eqs. 19–22 see only $P_0 < 0$ and predict no wing rock.
pub fn delta76_30fps() -> Case {
    let alpha = 30f64.to_radians();
    Case {
        flight: FlightCondition {
            speed: 30.0,
            density: RHO_US,
            alpha_s: alpha,
            theta: alpha,
            gravity: G_US,
        },
        mass: MassProperties {
            mass: 0.05,
            ixx: 0.0028,
            izz: 0.028,
            ixz: 0.0008,
        },
        reference: ReferenceGeometry { area: 1.444, span: 1.2 },
        derivatives: Derivatives {
            cl0: 0.0,
            cl_beta: -0.15,
            cl_p0: -0.02,
            cl_pbeta: -0.2,
            cl_pp: -0.5,
            cl_r: 0.1,
            cn0: 0.0,
            cn_beta: 0.08,
            cn_p0: -0.02,
            cn_pbeta: 0.05,
            cn_pp: 0.1,
            cn_r: -0.4,
            cy0: 0.0,
            cy_beta: -0.6,
            cy_p: 0.1,
            cy_r: 0.3,
        },
    }
}

/// Set B: 300 ft/s, α = 25°, a 9100 lb vehicle (span 10 ft, root chord 20 ft, S = 100 ft²).
///
/// Unstable basic roll damping ($C_{l_{p0}} = +0.02$), light yaw damping
/// ($\Omega/|\bar N_r| \approx 30$: yaw is stiffness-dominated, where docs/theory.md §4.2 found the paper
/// worst).
pub fn delta76_300fps() -> Case {
    wingrock_dynamics::reference_cases::flying_wing_76_300fps()
}

/// Set C: the set-A model at α = 35°, with a negative product of inertia, weak weathercock
/// stability and a destabilizing yaw-due-to-roll-rate ($C_{n_{p0}} > 0$): strong yaw coupling
/// (|ψ/φ| ≈ 0.08 nearly in antiphase).
pub fn delta76_30fps_alpha35() -> Case {
    let alpha = 35f64.to_radians();
    Case {
        flight: FlightCondition {
            speed: 30.0,
            density: RHO_US,
            alpha_s: alpha,
            theta: alpha,
            gravity: G_US,
        },
        mass: MassProperties {
            mass: 0.05,
            ixx: 0.0028,
            izz: 0.028,
            ixz: -0.0015,
        },
        reference: ReferenceGeometry { area: 1.444, span: 1.2 },
        derivatives: Derivatives {
            cl0: 0.0,
            cl_beta: -0.2,
            cl_p0: 0.05,
            cl_pbeta: -0.25,
            cl_pp: -0.4,
            cl_r: 0.2,
            cn0: 0.0,
            cn_beta: 0.03,
            cn_p0: 0.06,
            cn_pbeta: -0.1,
            cn_pp: -0.2,
            cn_r: -0.25,
            cy0: 0.0,
            cy_beta: -0.5,
            cy_p: 0.2,
            cy_r: 0.25,
        },
    }
}

/// Set D: set B with $C_{l_{p0}} = +0.05$ and a large side-force slope $C_{Y_\beta} = -2.5$
/// (a big fin): the sideslip damping now outweighs the gravity coupling and the origin is
/// **stable**, although $P_0 > 0$, so the paper predicts a stable 24° limit cycle where every
/// motion decays.
pub fn delta76_300fps_stable() -> Case {
    let mut c = delta76_300fps();
    c.derivatives.cl_p0 = 0.05;
    c.derivatives.cy_beta = -2.5;
    c
}

/// The 80° delta free-to-roll model of docs/theory.md §4.1 (Ω = 5.8493 rad/s, A = 0.61598 rad),
/// from [`wingrock_dynamics::reference_cases`].
pub fn delta80_1dof() -> Case {
    wingrock_dynamics::reference_cases::delta80_spec_4_1()
}

/// Relative difference (a − b)/b.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}

/// $(1/\pi)\int_0^{2\pi} g(\theta)e^{-i\theta}d\theta$ by the asymptotic crate's piecewise
/// Gauss–Legendre between `breaks` (where g has kinks): exact to rounding on smooth pieces.
pub fn first_harmonic(g: impl Fn(f64) -> f64, breaks: &[f64]) -> Complex<f64> {
    let (a1, b1) = wingrock_asymptotic::quadrature::first_harmonic(g, breaks);
    Complex::new(a1, -b1)
}

/// The first-harmonic (Galerkin) residual of Eqs. 12–14, evaluated with the *dynamics crate's*
/// right-hand side along the harmonic orbit of an HB1 cycle: $\varphi = A\cos\theta$,
/// $\beta = A|b|\cos(\theta + \arg b)$, $\psi = A|s|\cos(\theta + \arg s)$, $\theta = \omega t$.
/// `mirror` evaluates it on the mirror image $-y(\theta)$ instead. Returns the residuals of
/// the β, roll and yaw equations divided by $A\omega$, $A\omega^2$, $A\omega^2$.
pub fn galerkin_residual(model: &ThreeDof, c: &LimitCycle, mirror: bool) -> [f64; 3] {
    let (a, w) = (c.amplitude, c.omega);
    let (gb, pb) = (c.g, c.beta_phase);
    let (hs, ps) = (c.h, c.psi_phase);
    let sign = if mirror { -1.0 } else { 1.0 };
    let state = |t: f64| {
        [
            sign * a * gb * (t + pb).cos(),
            sign * a * t.cos(),
            -sign * a * w * t.sin(),
            sign * a * hs * (t + ps).cos(),
            -sign * a * w * hs * (t + ps).sin(),
        ]
    };
    let rate = |t: f64| {
        // d/dt of the orbit: [β̇, φ̇, ṗ, ψ̇, ψ̈]
        [
            -sign * a * w * gb * (t + pb).sin(),
            -sign * a * w * t.sin(),
            -sign * a * w * w * t.cos(),
            -sign * a * w * hs * (t + ps).sin(),
            -sign * a * w * w * hs * (t + ps).cos(),
        ]
    };
    // Kinks: |β| = 0 and |p| = 0.
    let breaks = [0.5 * PI - pb, 1.5 * PI - pb, 0.0, PI];
    let mut out = [0.0; 3];
    for (slot, (k, scale)) in out.iter_mut().zip([(0, a * w), (2, a * w * w), (4, a * w * w)]) {
        let r = first_harmonic(|t| rate(t)[k] - model.rhs(&state(t))[k], &breaks);
        *slot = r.norm() / scale;
    }
    out
}
