//! Regressions of the cycle detection and the verdicts of `simulate` for motions whose start
//! decays or drifts (peaks falling faster than the swing, a mean that moves), for small
//! motions near the integrator's noise floor, for slow contraction (small ε) and for runs
//! stopped by `max_time`.
//!
//! Sets B and D are the 3-DOF sets of the solver tests (`delta76_300fps`, and D = B with
//! C_lp0 = 0.05, C_Yβ = −2.5); the two CLI reproductions were `wingrock simulate` on the
//! fixture with those edits (D from the default 5° bank, B with C_lp0 = 0 from 68°). Before
//! the fix both ran to max_time = 1e6 s with no cycle counted: the reference level for cycle
//! cutting was fixed by the first half-swing and never reached again.

use crate::common::{delta76_300fps, delta80, rel};
use nalgebra::Matrix4;
use std::f64::consts::TAU;
use wingrock_dynamics::{
    Eq5Roll, Kinematics, PolynomialRoll, SimOptions, StopReason, ThreeDof, Verdict, periodic_orbit_3dof,
    periodic_orbit_roll, simulate_3dof, simulate_roll,
};

/// Set D: the origin is stable although C_lp0 > 0 (the large side-force slope damps the
/// sideslip more than gravity feeds it).
fn set_d() -> ThreeDof {
    let mut c = delta76_300fps();
    c.derivatives.cl_p0 = 0.05;
    c.derivatives.cy_beta = -2.5;
    ThreeDof::from_case(&c, Kinematics::Paper)
}

/// The least stable eigenvalue (σ, |ω|) of the linearisation at the origin (the |β|, |p|
/// terms have zero derivative there).
fn least_stable_mode(m: &ThreeDof) -> (f64, f64) {
    let j = m.jacobian_reduced(&[0.0; 4]);
    let eig = Matrix4::from_fn(|i, k| j[i][k]).complex_eigenvalues();
    let top = eig.iter().max_by(|a, b| a.re.total_cmp(&b.re)).copied().unwrap();
    (top.re, top.im.abs())
}

/// CLI reproduction 1 (and a 68° start): the early peaks fall faster than the swing (the
/// two real modes, σ = −0.19 and −0.08 s⁻¹, decay under the oscillation), then the least
/// stable mode, an oscillation with σ = −0.022 s⁻¹, decays. The verdict must be a settled
/// decay, reached in about the time that mode needs to lose the decay fraction.
#[test]
fn stable_origin_with_decaying_drift_decays_and_settles() {
    let m = set_d();
    let (sigma, omega) = least_stable_mode(&m);
    assert!(sigma < 0.0 && omega > 0.0, "least stable mode {sigma} ± {omega}i");
    for phi0_deg in [5.0f64, 68.0] {
        let r = simulate_3dof(&m, [0.0, phi0_deg.to_radians(), 0.0, 0.0, 0.0], &SimOptions::default()).unwrap();
        assert_eq!(r.verdict, Verdict::Decays, "{phi0_deg} deg: {r:?}");
        assert!(r.settled, "{phi0_deg} deg: {r:?}");
        assert!(
            matches!(r.stop, StopReason::AmplitudeDecayed | StopReason::AtRest),
            "{r:?}"
        );
        // The oscillation is counted: it lasts ln(1e6)/|σ| ≈ 620 s, 250 periods.
        assert!(r.cycles > 100, "{phi0_deg} deg: {} cycles", r.cycles);
        // The slowest test (rates below 1e-7 of their largest values) is met once the least
        // stable mode, at most as large as the whole motion, has lost seven decades.
        let t_rest = (1e7f64).ln() / -sigma;
        assert!(r.time < t_rest, "{phi0_deg} deg: {} s vs {t_rest} s", r.time);
        // The last cycles are that mode: peak to peak 2π/ω. At ~1e-8 rad of amplitude the
        // state carries ~10 atol = 1e-11 rad of noise, 1e-3 of the amplitude, so the peak
        // times are good to ~1e-3/ω: 1e-3 relative is a safe bound.
        let period = r.period.unwrap();
        assert!(rel(period, TAU / omega) < 1e-3, "period {period} vs {}", TAU / omega);
    }
}

/// CLI reproduction 2: set B with C_lp0 = 0 from a 68° bank. The peaks first fall below the
/// first half-swing's mid-level (0.74 rad) for good, while the motion settles on a cycle of
/// 0.54 rad about zero mean: there is no drift to an offset. With zero x0 terms Eqs. 12–14
/// are odd in the state (the gravity term Ȳ_φφ included), so the only equilibrium is the
/// origin and a stable symmetric cycle has zero mean. Shooting gives the exact orbit.
#[test]
fn large_bank_start_settles_on_the_zero_mean_cycle() {
    let mut c = delta76_300fps();
    c.derivatives.cl_p0 = 0.0;
    let m = ThreeDof::from_case(&c, Kinematics::Paper);
    let r = simulate_3dof(&m, [0.0, 68f64.to_radians(), 0.0, 0.0, 0.0], &SimOptions::default()).unwrap();
    assert_eq!((r.verdict, r.stop), (Verdict::LimitCycle, StopReason::Settled), "{r:?}");
    assert!(r.settled);
    let orbit = periodic_orbit_3dof(&m, 0.55, None).unwrap();
    assert!(orbit.stable);
    // What is left to settle (≤ settle_tol = 1e-6) plus the integration bias at rtol 1e-10
    // (≲ 3e-7, module docs of `simulate`) bound the error, as for the 1-DOF defaults.
    for (got, want) in [
        (r.amplitude_peak, orbit.amplitude_peak),
        (r.amplitude_first_harmonic, orbit.amplitude_first_harmonic),
        (r.period.unwrap(), orbit.period),
    ] {
        assert!(rel(got, want) < 1.3e-6, "{got} vs {want}");
    }
    // Every Floquet multiplier is ≤ 0.9, so when amplitude and period have settled to 1e-6
    // any transient in the mean has decayed as far: |mean| ≤ settle_tol·A.
    assert!(r.phi_mean.abs() < 1e-6 * r.amplitude_peak, "mean {}", r.phi_mean);
}

/// A small start: at 0.01° the integrator's noise floor (a few tens of atol, i.e. ~1e-6 of
/// the motion here) lies above a fixed rest fraction of 1e-7. The rest test must still be
/// reached, in about the time the least stable mode needs to reach that floor.
#[test]
fn small_start_reaches_rest_above_the_noise_floor() {
    let m = set_d();
    let (sigma, _) = least_stable_mode(&m);
    let r = simulate_3dof(&m, [0.0, 0.01f64.to_radians(), 0.0, 0.0, 0.0], &SimOptions::default()).unwrap();
    assert_eq!((r.verdict, r.settled), (Verdict::Decays, true), "{r:?}");
    // The rest fraction is at most 1e-4 (REST_FRACTION_MAX) and at least 1e-7.
    assert!(r.time < (1e7f64).ln() / -sigma, "{} s", r.time);
}

/// Slow contraction (ε = L_p0/Ω = 0.01, 0.02: multiplier 0.97 per cycle, so r/(1 − r) ≈ 30
/// is sensitive to the ~1e-9 measurement noise of each cycle's change): the settled cycle must
/// still lie within settle_tol plus the integration bias (1.3e-6, as in `roll.rs`) of the exact
/// orbit. These starts exceeded that with single-cycle ratios alone (1.3e-6 … 1.6e-6).
#[test]
fn slow_contraction_settles_within_tolerance() {
    let base = Eq5Roll::from_case(&delta80(), Kinematics::Paper);
    let om = (-base.sin_alpha * base.l_beta).sqrt();
    for (eps, starts) in [(0.01, [0.05, 0.8]), (0.02, [0.02, 0.5])] {
        let lam = eps * om / base.l_p0;
        let m = Eq5Roll {
            l_p0: base.l_p0 * lam,
            l_pbeta: base.l_pbeta * lam,
            l_pp: base.l_pp * lam,
            ..base
        };
        let orbit = periodic_orbit_roll(&m, 0.6).unwrap();
        for phi0 in starts {
            let r = simulate_roll(&m, phi0, 0.0, &SimOptions::default()).unwrap();
            assert_eq!((r.verdict, r.stop), (Verdict::LimitCycle, StopReason::Settled));
            let da = rel(r.amplitude_peak, orbit.amplitude_peak);
            let dt = rel(r.period.unwrap(), orbit.period);
            assert!(da < 1.3e-6 && dt < 1.3e-6, "eps {eps} phi0 {phi0}: {da:e} {dt:e}");
        }
    }
}

/// A creep (φ̈ = −10⁻⁵φ − φ̇: modes −10⁻⁵ and −1 s⁻¹) has no cycle and needs ~1.6e6 s to come
/// to rest; stopped at max_time it says so, and says which way it is going once it has run
/// past two would-be periods 2π T0, T0 = √|φ0/φ̈0| = √(1e5) ≈ 316 s (≈ 3974 s): before that an
/// oscillation could still be inside its first swing, and the verdict is unresolved.
#[test]
fn creep_stopped_at_max_time_is_labelled() {
    for (max_time, early) in [(1000.0, true), (1.0e4, false)] {
        let opts = SimOptions {
            max_time,
            ..Default::default()
        };
        creep_case(&opts, early);
    }
}

fn creep_case(opts: &SimOptions, early: bool) {
    for (a1, want) in [(-1e-5, Verdict::Decays), (1e-5, Verdict::Diverges)] {
        let m = PolynomialRoll {
            phi: a1,
            phi_dot: -1.0,
            ..Default::default()
        };
        let want = if early { Verdict::Unresolved } else { want };
        let r = simulate_roll(&m, 0.3, 0.0, opts).unwrap();
        assert_eq!(
            (r.verdict, r.stop, r.settled, r.cycles),
            (want, StopReason::MaxTime, false, 0),
            "{r:?}"
        );
        assert!(r.time >= opts.max_time);
    }
}
