//! Property tests on random admissible derivative sets.
//!
//! 3-DOF sets are the constructed sets A and B of [`crate::common`] with every derivative scaled
//! by a random factor in [0.5, 1.5] (signs kept), a random basic roll damping, a random product
//! of inertia and ±5° of angle of attack: realistic neighbourhoods, all valid for
//! `Case::validate_3dof`.

use crate::common::*;
use proptest::prelude::*;
use std::f64::consts::PI;
use wingrock_asymptotic::closed_form;
use wingrock_dynamics::{BarredDerivatives, Case, Eq5Roll, Kinematics, MassProperties, ThreeDof};
use wingrock_solver::harmonic_balance::HarmonicBalanceOptions;
use wingrock_solver::paper3dof::FIXED_POINT_MAX_ITERATIONS;
use wingrock_solver::{Dof, LimitCycle, Method, PredictOptions, cubic_solutions, fixed_point, predict};

/// docs/theory.md §4.2: the paper's forms agree to 1e-10; the cubic's residual is at that level too.
const ALGEBRA_TOL: f64 = 1e-10;

/// HB1 converges to a scaled residual of 1e-12 (scale |L̄_β| ≈ ω²/G, G ≳ 0.3 here); the
/// Galerkin residual divided by Aω² is that times ω_ref²/ω² ≈ 1/G plus quadrature rounding
/// (~1e-15 of the largest term, ≈ Aω²): below 1e-11. 1e-9 leaves a margin of 100.
const GALERKIN_TOL: f64 = 1e-9;

fn scaled_case(template: bool, f: [f64; 14], cl_p0: f64, ixz_frac: f64, dalpha_deg: f64) -> Case {
    let mut c = if template { delta76_30fps() } else { delta76_300fps() };
    let d = &mut c.derivatives;
    let fields = [
        &mut d.cl_beta,
        &mut d.cl_pbeta,
        &mut d.cl_pp,
        &mut d.cl_r,
        &mut d.cn_beta,
        &mut d.cn_p0,
        &mut d.cn_pbeta,
        &mut d.cn_pp,
        &mut d.cn_r,
        &mut d.cy_beta,
        &mut d.cy_p,
        &mut d.cy_r,
    ];
    for (x, k) in fields.into_iter().zip(f) {
        *x *= k;
    }
    d.cl_p0 = cl_p0;
    c.mass.ixz = ixz_frac * (c.mass.ixx * c.mass.izz).sqrt();
    c.flight.alpha_s += dalpha_deg.to_radians();
    c.flight.theta = c.flight.alpha_s;
    c.mass.izz *= f[12];
    c.flight.speed *= f[13];
    c
}

fn check_cycle(c: &LimitCycle) {
    assert!(c.amplitude > 0.0 && c.amplitude.is_finite(), "{c:?}");
    assert!(c.omega > 0.0 && c.omega.is_finite(), "{c:?}");
    assert!(rel(c.period * c.omega, std::f64::consts::TAU).abs() < 1e-14);
    assert!(c.g > 0.0 && c.g.is_finite() && c.h.is_finite());
    assert!(c.growth_rate.is_finite());
    assert!(c.residual.is_finite());
}

/// A 3-DOF case that is the 1-DOF Eq. 5 in disguise: no side force, no gravity, no yaw
/// moments but yaw damping, $I_{xz} = 0$. Eq. 12 then gives $\beta = \varphi\sin\alpha_s$
/// exactly and the yaw stays at rest, so Eqs. 19–22 reduce to Eq. 9 at $G = \sin\alpha_s$,
/// $H = 0$ (docs/theory.md §2.4, last line) and HB1's roll balance is the averaged Eq. 5
/// (§2.5 with $b = \sin\alpha_s$, $s = 0$).
///
/// The roll damping is chosen so that Eq. 9 gives `amplitude`:
/// $C_{l_{p0}} = -(4/3\pi)A\,D_c$ with $D_c = sC_{l_{p\beta}} + (\Omega b/V)C_{l_{pp}} < 0$ and
/// Ω from Eq. 7 (which does not involve the damping). $C_{l_{p0}} > 0$ and $D_c < 0$ is the
/// supercritical row of the docs/theory.md §2.2 table: one stable cycle, at that amplitude.
fn disguised_one_dof(
    cl_beta: f64,
    cl_pbeta: f64,
    cl_pp: f64,
    alpha_deg: f64,
    speed_factor: f64,
    amplitude: f64,
) -> Case {
    let mut c = delta80_1dof();
    c.mass = MassProperties {
        mass: 0.05,
        ixx: 2.7e-4,
        izz: 1.0e-3,
        ixz: 0.0,
    };
    c.flight.gravity = 0.0;
    c.flight.speed *= speed_factor;
    c.flight.alpha_s = alpha_deg.to_radians();
    c.flight.theta = c.flight.alpha_s;
    let d = &mut c.derivatives;
    (d.cl_beta, d.cl_pbeta, d.cl_pp, d.cn_r) = (cl_beta, cl_pbeta, cl_pp, -0.3);
    let q = 0.5 * c.flight.density * c.flight.speed.powi(2);
    let s = c.flight.alpha_s.sin();
    let omega = (-q * c.reference.area * c.reference.span * s * cl_beta / c.mass.ixx).sqrt();
    let d_c = s * cl_pbeta + omega * c.reference.span / c.flight.speed * cl_pp;
    c.derivatives.cl_p0 = -4.0 / (3.0 * PI) * amplitude * d_c;
    c
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// On the region where the 3-DOF model is Eq. 5 (see [`disguised_one_dof`]), theory
    /// guarantees exactly one real, positive, stable cycle at the Eq. 9 amplitude: both 3-DOF
    /// methods must return it, so an empty answer fails.
    #[test]
    fn three_dof_methods_find_the_guaranteed_cycle(
        cl_beta in -0.2f64..-0.05,
        cl_pbeta in -0.6f64..-0.1,
        cl_pp in -2.0f64..-0.2,
        alpha_deg in 15.0f64..45.0,
        speed_factor in 0.6f64..1.6,
        amplitude in 0.1f64..1.2,
    ) {
        let case = disguised_one_dof(cl_beta, cl_pbeta, cl_pp, alpha_deg, speed_factor, amplitude);
        prop_assert!(case.validate_3dof().is_ok(), "{:?}", case.validate_3dof());
        let roll = Eq5Roll::from_case(&case, Kinematics::Paper);
        let omega = closed_form::omega(&roll).unwrap();
        let epsilon = roll.l_p0 / omega;
        // HB1's amplitude error is ~1e-12/(s ε) relative (Newton's scaled residual over the
        // amplitude equation's slope, as in one_dof.rs); keep ε ≥ 0.005 so that 1e-8 below
        // holds with a margin of ≥ 10 at s ≥ sin 15°.
        prop_assume!(epsilon >= 0.005);

        for method in [Method::Paper, Method::HarmonicBalance] {
            let p = predict(&case, &PredictOptions { dof: Dof::Three, method, kinematics: Kinematics::Paper }).unwrap();
            let cycles = p.outcome.cycles();
            prop_assert_eq!(cycles.len(), 1, "{:?}: {:?}", method, p.outcome);
            let c = &cycles[0];
            check_cycle(c);
            prop_assert!(c.stable, "{:?}: {:?}", method, c);
            // The cubic's admissible root is Eq. 9 up to root-polishing rounding
            // (ALGEBRA_TOL); HB1 up to its Newton tolerance (derived above).
            let tol = if method == Method::Paper { ALGEBRA_TOL } else { 1e-8 };
            prop_assert!(rel(c.amplitude, amplitude).abs() < tol, "{:?}: A = {} vs Eq. 9 {}", method, c.amplitude, amplitude);
            prop_assert!(rel(c.omega, omega).abs() < tol, "{:?}: Ω = {} vs Eq. 7 {}", method, c.omega, omega);
        }
    }

    #[test]
    fn every_three_dof_cycle_is_admissible_and_consistent(
        template in any::<bool>(),
        f in proptest::array::uniform14(0.5f64..1.5),
        cl_p0 in -0.1f64..0.1,
        ixz_frac in -0.3f64..0.3,
        dalpha in -5.0f64..5.0,
    ) {
        let case = scaled_case(template, f, cl_p0, ixz_frac, dalpha);
        prop_assume!(case.validate_3dof().is_ok());
        let b = BarredDerivatives::from_case(&case);

        // Paper: admissible, and the fixed point (when it converges) is one of the cubic roots.
        let paper = predict(&case, &PredictOptions { dof: Dof::Three, method: Method::Paper, kinematics: Kinematics::Paper }).unwrap();
        for c in paper.outcome.cycles() {
            check_cycle(c);
            prop_assert!(c.residual < ALGEBRA_TOL);
        }
        if let Ok(fp) = fixed_point(&b, case.flight.alpha_s.sin(), FIXED_POINT_MAX_ITERATIONS) {
            let roots = cubic_solutions(&b).unwrap_or_default();
            prop_assert!(roots.iter().any(|r| rel(fp.amplitude, r.amplitude).abs() < ALGEBRA_TOL
                && rel(fp.omega, r.omega).abs() < ALGEBRA_TOL), "fixed point {fp:?} not among {roots:?}");
        }

        // HB1: admissible, within the search range, and a first-harmonic solution of the
        // dynamics crate's own Eqs. 12–14 — and so is its mirror image −y(t).
        let model = ThreeDof::from_case(&case, Kinematics::Paper);
        let hb = predict(&case, &PredictOptions { dof: Dof::Three, method: Method::HarmonicBalance, kinematics: Kinematics::Paper }).unwrap();
        let cycles = hb.outcome.cycles();
        for w in cycles.windows(2) {
            prop_assert!(w[0].amplitude <= w[1].amplitude);
        }
        for c in cycles {
            check_cycle(c);
            prop_assert!(c.amplitude <= HarmonicBalanceOptions::default().amplitude_max);
            for mirror in [false, true] {
                let r = galerkin_residual(&model, c, mirror);
                prop_assert!(r.iter().all(|x| *x < GALERKIN_TOL), "mirror {mirror}: {r:?} for {c:?}");
            }
        }
    }

    #[test]
    fn one_dof_offset_is_mirror_symmetric(cl0 in 1e-4f64..5e-3, cl_p0 in 0.01f64..0.08) {
        // Mirror image of the model: C_l0 → −C_l0 flips φ; amplitude, period and stability stay.
        let mut case = delta80_1dof();
        case.derivatives.cl_p0 = cl_p0;
        case.derivatives.cl0 = cl0;
        let mut mirror = case;
        mirror.derivatives.cl0 = -cl0;
        let opts = PredictOptions { dof: Dof::One, method: Method::Paper, kinematics: Kinematics::Paper };
        let p = predict(&case, &opts).unwrap();
        let q = predict(&mirror, &opts).unwrap();
        let (pc, qc) = (p.outcome.cycles(), q.outcome.cycles());
        prop_assert_eq!(pc.len(), qc.len());
        for (a, b) in pc.iter().zip(qc) {
            check_cycle(a);
            // The averaging root is refined by Brent to a few ulp of a well-conditioned
            // crossing; the two runs differ only in rounding of mirrored quadrature nodes.
            prop_assert!(rel(a.amplitude, b.amplitude).abs() < 1e-9, "{} vs {}", a.amplitude, b.amplitude);
            prop_assert!(rel(a.period, b.period).abs() < 1e-9);
            prop_assert!((a.phi_mean + b.phi_mean).abs() < 1e-9 * a.amplitude);
            prop_assert_eq!(a.stable, b.stable);
        }
        let (po, qo) = (p.onset.unwrap(), q.onset.unwrap());
        for (x, y) in po.eigenvalues.iter().zip(&qo.eigenvalues) {
            prop_assert!((x.0 - y.0).abs() < 1e-9 && (x.1 - y.1).abs() < 1e-9 * x.1.abs().max(1.0));
        }
    }
}

/// The shrunk counterexample of `every_three_dof_cycle_is_admissible_and_consistent` (its seed is
/// in proptest-regressions/properties.txt), pinned as a plain test: a small cycle near onset
/// (A = 5.5e-3 rad, $P_0 = 1.8\cdot10^{-4}$/s) where Eq. 19 amplifies an error of H by
/// $\bar L_r/(\bar L_{p0} + H\bar L_r) \approx 10^3$ and the iteration contracts by κ ≈ 0.40.
/// Stopping on the step $|\Delta G|, |\Delta H| < 10^{-12}$ left H 4.9e-13 from the root and A
/// 5.1e-10 (relative) from it, outside ALGEBRA_TOL; the error-estimate test must not.
#[test]
fn fixed_point_amplitude_near_onset_is_the_cubic_root() {
    let f = [
        0.5,
        0.5,
        0.5,
        1.3211322733550133,
        0.5,
        1.4577696132226465,
        0.5,
        0.5,
        1.2818536372043277,
        0.5,
        0.5,
        0.5,
        0.5,
        0.5,
    ];
    let case = scaled_case(false, f, 0.022764371319204557, -0.25898050426560093, 0.0);
    assert!(case.validate_3dof().is_ok(), "{:?}", case.validate_3dof());
    let b = BarredDerivatives::from_case(&case);
    let roots = cubic_solutions(&b).expect("one admissible root");
    assert_eq!(roots.len(), 1, "{roots:?}");
    let r = roots[0];
    // The case is the one described above (so that it keeps testing the ill-conditioned A).
    assert!(r.amplitude < 1e-2, "{r:?}");
    assert!((b.l.r / (b.l.p0 + r.h * b.l.r)).abs() > 500.0, "{r:?}");
    let fp = fixed_point(&b, case.flight.alpha_s.sin(), FIXED_POINT_MAX_ITERATIONS).expect("converges");
    for (x, y) in [
        (fp.amplitude, r.amplitude),
        (fp.omega, r.omega),
        (fp.g, r.g),
        (fp.h, r.h),
    ] {
        assert!(rel(x, y).abs() < ALGEBRA_TOL, "fixed point {fp:?} vs cubic {r:?}");
    }
}
