//! The C_l–φ loop (Figs. 3–4, docs/theory.md §5.8): zero net work at the Eq. 9 amplitude, its sign
//! below and above, the energy identity with ȧ, the loop's point symmetry, and the loop of a
//! sampled history.

use crate::common::{delta80, delta80_with, rel};
use std::f64::consts::{PI, TAU};
use wingrock_asymptotic::closed_form::{amplitude_rate, limit_cycle};
use wingrock_asymptotic::error::AsymptoticError;
use wingrock_asymptotic::roll_loop::{RollMomentCoefficient, net_roll_work, roll_moment_loop, sampled_roll_loop};
use wingrock_dynamics::{Case, Eq5Roll, Kinematics};

/// The work fed by one energy-feeding lobe: half the sum of the positive increments
/// C_l dφ of a finely sampled loop (two feeding lobes by symmetry). Only a scale: its
/// sampling error (~1e-8) is irrelevant for a 1e-12 relative test.
fn lobe_work(case: &Case, a: f64, omega: f64) -> f64 {
    let lp = roll_moment_loop(case, a, omega, 20_001).unwrap();
    let feeding: f64 = lp
        .phi
        .windows(2)
        .zip(lp.cl.windows(2))
        .map(|(p, c)| (0.5 * (c[0] + c[1]) * (p[1] - p[0])).max(0.0))
        .sum();
    0.5 * feeding
}

/// ∮ C_l dφ = 0 at the Eq. 9 amplitude (docs/theory.md §5.8), to 1e-12 of one lobe's work: the
/// quadrature is exact to rounding (≈ 1e-16 of the lobe work per term); positive below and
/// negative above for the stable cycle, the reverse for the unstable one.
#[test]
fn net_work_vanishes_at_bt_amplitude() {
    for (case, stable) in [(delta80(), true), (delta80_with(0.0, -0.1, -0.02, 0.3, 0.0), false)] {
        let m = Eq5Roll::from_case(&case, Kinematics::Paper);
        let bt = limit_cycle(&m).unwrap();
        let lobe = lobe_work(&case, bt.amplitude, bt.omega);
        assert!(lobe > 0.0);
        let w = net_roll_work(&case, bt.amplitude, bt.omega).unwrap();
        println!(
            "net work at A: {w:.2e} (lobe work {lobe:.3e}), relative {:.1e}",
            w.abs() / lobe
        );
        assert!(w.abs() <= 1e-12 * lobe, "W = {w}, lobe = {lobe}");
        let below = net_roll_work(&case, 0.5 * bt.amplitude, bt.omega).unwrap();
        let above = net_roll_work(&case, 1.5 * bt.amplitude, bt.omega).unwrap();
        if stable {
            assert!(below > 0.0 && above < 0.0);
        } else {
            assert!(below < 0.0 && above > 0.0);
        }
        // The loop carries the same net work.
        let lp = roll_moment_loop(&case, bt.amplitude, bt.omega, 101).unwrap();
        assert_eq!(lp.net_work, w);
    }
}

/// The energy form of docs/theory.md §2.1: ∮ C_l dφ = (2πΩ I_xx/(q̄Sb)) A ȧ(A) at any amplitude; both
/// sides are rounding-exact, 1e-12 relative.
#[test]
fn net_work_is_the_amplitude_rate() {
    let case = delta80();
    let m = Eq5Roll::from_case(&case, Kinematics::Paper);
    let bt = limit_cycle(&m).unwrap();
    let k = case.flight.dynamic_pressure() * case.reference.area * case.reference.span / case.mass.ixx;
    for a in [0.1, 0.4, 0.9, 1.4] {
        let w = net_roll_work(&case, a, bt.omega).unwrap();
        let expected = TAU * bt.omega / k * a * amplitude_rate(&m, a).unwrap();
        assert!(rel(w, expected) < 1e-12, "a = {a}: {w} vs {expected}");
    }
}

/// The loop is the figure-eight of Figs. 3–4, point-symmetric about the origin:
/// (φ, C_l)(θ + π) = −(φ, C_l)(θ). Sampled on an even number of intervals, sample j + n/2 is
/// the image of sample j up to the rounding of sin/cos at shifted angles (1e-15).
#[test]
fn loop_is_point_symmetric() {
    let case = delta80();
    let bt = limit_cycle(&Eq5Roll::from_case(&case, Kinematics::Paper)).unwrap();
    let lp = roll_moment_loop(&case, bt.amplitude, bt.omega, 201).unwrap();
    assert_eq!(lp.phi.len(), 201);
    assert_eq!((lp.phi[0], lp.cl[0]), (lp.phi[200], lp.cl[200]));
    let scale = lp.cl.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    for j in 0..100 {
        assert!((lp.phi[j] + lp.phi[j + 100]).abs() < 1e-15);
        assert!((lp.cl[j] + lp.cl[j + 100]).abs() < 1e-14 * scale);
    }
    // C_l0 is omitted as in the paper: an offset case has the same loop.
    let offset = delta80_with(0.01, -0.1, 0.05, -0.3, -1.0);
    assert_eq!(roll_moment_loop(&offset, bt.amplitude, bt.omega, 201).unwrap(), lp);
}

/// The loop of a sampled history: a synthetic φ = A cos Ωt over 3.4 cycles with C_l from
/// [`RollMomentCoefficient`] must give the quadrature net work. The trapezoidal sum is second
/// order in the sample spacing h = 2π/N (in θ): the smooth pieces cost (2π/12)h² max|g''| and
/// each kink of |β| and |p̄| O(h²) times its slope jump, all O(1) multiples of the lobe work
/// here; so the error must stay below 10 h² of the lobe work at N = 2000 and 4000 samples per
/// cycle (the measured errors are far smaller: the trapezoidal rule is spectrally accurate on
/// the smooth periodic parts).
#[test]
fn sampled_loop_converges_to_quadrature_work() {
    let case = delta80();
    let bt = limit_cycle(&Eq5Roll::from_case(&case, Kinematics::Paper)).unwrap();
    let a = 0.7 * bt.amplitude;
    let exact = net_roll_work(&case, a, bt.omega).unwrap();
    let lobe = lobe_work(&case, a, bt.omega);
    let coefficient = RollMomentCoefficient::from_case(&case).unwrap();
    let error = |per_cycle: usize| {
        let n = (3.4 * per_cycle as f64) as usize;
        let dt = bt.period / per_cycle as f64;
        // A phase offset keeps samples off the kinks and the crossings off sample points.
        let (phi, cl): (Vec<f64>, Vec<f64>) = (0..n)
            .map(|i| {
                let th = bt.omega * dt * i as f64 + 0.3;
                let (p, pd) = (a * th.cos(), -a * bt.omega * th.sin());
                (p, coefficient.cl(p, pd))
            })
            .unzip();
        let lp = sampled_roll_loop(&phi, &cl).unwrap();
        // One cycle: the loop spans the sampled extremes and closes in φ.
        assert_eq!(lp.phi.first(), lp.phi.last());
        assert!(lp.phi.len() >= per_cycle && lp.phi.len() <= per_cycle + 2);
        (lp.net_work - exact).abs()
    };
    let (e1, e2) = (error(2000), error(4000));
    println!(
        "sampled loop: error {:.1e} -> {:.1e} of the lobe work",
        e1 / lobe,
        e2 / lobe
    );
    for (e, n) in [(e1, 2000.0), (e2, 4000.0)] {
        assert!(e < 10.0 * (TAU / n).powi(2) * lobe, "N = {n}: error {e}");
    }
}

/// Bad inputs: lengths, too little history, non-finite samples, amplitude, frequency, points.
#[test]
fn roll_loop_errors() {
    let case = delta80();
    assert!(matches!(
        roll_moment_loop(&case, 0.0, 1.0, 10),
        Err(AsymptoticError::InvalidInput { field: "amplitude", .. })
    ));
    assert!(matches!(
        roll_moment_loop(&case, 0.5, f64::NAN, 10),
        Err(AsymptoticError::InvalidInput { field: "omega", .. })
    ));
    assert!(matches!(
        roll_moment_loop(&case, 0.5, 1.0, 2),
        Err(AsymptoticError::InvalidInput { field: "n_points", .. })
    ));
    assert!(matches!(
        net_roll_work(&case, -0.5, 1.0),
        Err(AsymptoticError::InvalidInput { .. })
    ));
    assert!(matches!(
        sampled_roll_loop(&[0.0, 1.0], &[0.0]),
        Err(AsymptoticError::InvalidInput { .. })
    ));
    assert!(matches!(
        sampled_roll_loop(&[0.0, f64::NAN, 1.0], &[0.0; 3]),
        Err(AsymptoticError::InvalidInput { .. })
    ));
    // Less than one full cycle: a single upward crossing.
    let phi: Vec<f64> = (0..160).map(|i| (PI * i as f64 / 60.0).sin()).collect();
    assert!(matches!(
        sampled_roll_loop(&phi, &phi),
        Err(AsymptoticError::NoFullCycle { crossings: 1, .. })
    ));
    let mut bad = case;
    bad.reference.span = 0.0;
    assert!(matches!(
        RollMomentCoefficient::from_case(&bad),
        Err(AsymptoticError::Dynamics(_))
    ));
}
