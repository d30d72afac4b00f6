//! The true onset (docs/theory.md §5.2, §2.5): HB1's amplitude goes to zero exactly where the oscillatory
//! eigenvalue pair of the 4×4 linearization crosses the imaginary axis.
//!
//! Continuation parameter: $\mu = C_{l_{p0}}$ of set A (everything else fixed). The onset
//! $\mu_c$ is found by bisection on the real part of the 4×4 pair alone.

use crate::common::*;
use wingrock_dynamics::{BarredDerivatives, Case, Kinematics};
use wingrock_solver::harmonic_balance::HarmonicBalanceOptions;
use wingrock_solver::paper3dof::CubicInOmega;
use wingrock_solver::{Dof, HarmonicBalance, Method, Outcome, PredictOptions, lateral_matrix, predict};

fn case(mu: f64) -> Case {
    let mut c = delta76_30fps();
    c.derivatives.cl_p0 = mu;
    c
}

/// The oscillatory pair (Im > 0) of the 4×4 system: (σ, ω).
fn oscillatory_eigenvalue(mu: f64) -> (f64, f64) {
    let b = BarredDerivatives::from_case(&case(mu));
    let e = lateral_matrix(&b).complex_eigenvalues();
    let z = e
        .iter()
        .filter(|z| z.im > 0.0)
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .expect("an oscillatory mode");
    (z.re, z.im)
}

fn hb1(mu: f64) -> Outcome {
    let opts = PredictOptions {
        dof: Dof::Three,
        method: Method::HarmonicBalance,
        kinematics: Kinematics::Paper,
    };
    predict(&case(mu), &opts).unwrap().outcome
}

#[test]
fn hb1_amplitude_vanishes_at_the_linear_crossing() {
    // Bisection on σ(μ) of the linear pair: σ(−0.3) < 0 < σ(−0.02) (set A itself is unstable).
    let (mut lo, mut hi) = (-0.3, -0.02);
    assert!(oscillatory_eigenvalue(lo).0 < 0.0 && oscillatory_eigenvalue(hi).0 > 0.0);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if oscillatory_eigenvalue(mid).0 < 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let mu_c = 0.5 * (lo + hi);
    let omega_c = oscillatory_eigenvalue(mu_c).1;

    // Just past the onset HB1 has one small stable cycle; just before it, none (supercritical:
    // the nonlinear damping is stabilizing).
    let deltas = [2e-3, 1e-3];
    let mut points = Vec::new();
    for d in deltas {
        let Outcome::LimitCycles(c) = hb1(mu_c + d) else {
            panic!("no cycle at mu_c + {d}")
        };
        assert_eq!(c.len(), 1);
        assert!(c[0].stable);
        points.push((mu_c + d, c[0].amplitude, c[0].omega));
    }
    assert!(matches!(hb1(mu_c - 1e-3), Outcome::NoLimitCycle { .. }));

    // The amplitude is linear in μ − μ_c near a Hopf point of these |·| nonlinearities (docs/theory.md
    // §5.2, not a square root): A ≈ a₁δ + a₂δ². The secant through the two points hits zero at
    // μ_c − a₂δ₁δ₂/a₁; with |a₂/a₁| of the order of the inverse parameter range (≲ 10 here)
    // and δ₁δ₂ = 2e-6 that is below 2e-5.
    let [(m1, a1, w1), (m2, a2, w2)] = [points[0], points[1]];
    let mu_zero = m2 - a2 * (m1 - m2) / (a1 - a2);
    assert!(
        (mu_zero - mu_c).abs() < 2e-5,
        "A extrapolates to zero at {mu_zero}, onset at {mu_c}"
    );
    // Likewise ω(A) extrapolates to the linear frequency at A = 0: O(A₁A₂) ~ 1e-4 rad², times
    // a curvature of order 1 rad/s per rad², relative to ω ≈ 7 rad/s.
    let omega_zero = w2 - a2 * (w1 - w2) / (a1 - a2);
    assert!(
        rel(omega_zero, omega_c).abs() < 1e-5,
        "omega(A -> 0) = {omega_zero}, linear {omega_c}"
    );

    // The paper's onset P_0 = 0 is somewhere else: it drops Ȳ_β, Ȳ_φ and N̄_β (docs/theory.md §5.2).
    // P_0 is affine in C_lp0.
    let p = |mu: f64| {
        CubicInOmega::new(&BarredDerivatives::from_case(&case(mu)))
            .unwrap()
            .net_damping_p0
    };
    let mu_paper = -p(0.0) / (p(1.0) - p(0.0));
    eprintln!("onset of set A in C_lp0: true (4x4) {mu_c:.6}, paper (P_0 = 0) {mu_paper:.6}");
    assert!((mu_paper - mu_c).abs() > 0.01);
}

#[test]
fn amplitude_equation_starts_at_the_linear_eigenvalue() {
    let b = BarredDerivatives::from_case(&delta76_30fps());
    let hb = HarmonicBalance::new(&b, Kinematics::Paper);
    let opts = HarmonicBalanceOptions::default();
    let modes = hb.linear_modes(&opts);
    assert_eq!(modes.len(), 1, "one oscillatory mode");
    let (re, im) = oscillatory_eigenvalue(-0.02);
    // Both are the same eigenvalue to rounding (Schur vs Newton on the balance at A = 0).
    assert!((modes[0].sigma - re).abs() < 1e-10 * im);
    assert!((modes[0].omega - im).abs() < 1e-10 * im);
    // σ(A) of set A decreases through zero once, at the HB1 amplitude.
    let branch = hb.damping_branch(&modes[0], &opts);
    let crossings = branch
        .points
        .windows(2)
        .filter(|w| w[0].sigma > 0.0 && w[1].sigma <= 0.0)
        .count();
    assert_eq!(crossings, 1);
}
