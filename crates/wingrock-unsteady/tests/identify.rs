//! The describing-function fit recovers the derivatives of a rolling moment that follows Eqs. 2–3
//! exactly, and a forced roll in attached flow gives the quasi-steady damping.

use crate::common::{delta80, spec};
use wingrock_unsteady::identify::{CycleResponse, PolynomialFit, first_harmonic, fit, fit_polynomial};
use wingrock_unsteady::{UnsteadyLattice, UnsteadyOptions};

/// Synthetic cycles: C_l(t) of the Eq. 3 model sampled at 20 000 points per period. The kinks of
/// |β| and |p̄| (four per period) make the rectangle rule second order, h² = (2π/20000)² ≈ 1e-7
/// relative on each harmonic, and the fit divides by the design's spread in A sin α (about 0.1),
/// hence the 1e-6 asserted; a wrong 4/3π or 8/3π factor is off by tens of percent.
/// The damping fit does not look at the polynomial: any value will do.
const NO_POLYNOMIAL: PolynomialFit = PolynomialFit {
    a: [0.0; 5],
    residual: 0.0,
    cl_rms: 0.0,
};

/// Samples `[φ, φ', C_l]` of forced cycles φ = A sin Ωt for a rolling moment `cl(φ, φ')`.
fn cycles(design: &[(f64, f64)], cl: impl Fn(f64, f64) -> f64) -> Vec<[f64; 3]> {
    design
        .iter()
        .flat_map(|&(a, w)| {
            let cl = &cl;
            (0..400).map(move |i| {
                let th = 2.0 * std::f64::consts::PI * i as f64 / 400.0;
                let (f, r) = (a * th.sin(), a * w * th.cos());
                [f, r, cl(f, r)]
            })
        })
        .collect()
}

/// A moment that is exactly the polynomial is recovered to round-off: the least-squares problem
/// has a zero residual, and the scaled 5 x 5 normal equations (condition about 1e6 on this
/// design) lose at most ten digits of sixteen, so 1e-8 relative is safe and a wrong term
/// (a φ² φ' written as |φ| φ', say) is off at the percent level.
#[test]
fn the_polynomial_fit_recovers_the_nem_coefficients() {
    // Nayfeh, Elzebda & Mook's 80° delta at α = 25° (the fixture's a1...a5)
    let want = [-0.05686, 0.03254, 0.07334, -0.35970, 1.46810];
    let design = [(0.087, 0.14), (0.26, 0.14), (0.44, 0.14), (0.26, 0.28)];
    let s = cycles(&design, |f, r| {
        want[0] * f + want[1] * r + want[2] * f * f * f + want[3] * f * f * r + want[4] * f * r * r
    });
    let fit = fit_polynomial(&s).unwrap();
    for (k, (got, w)) in fit.a.iter().zip(want).enumerate() {
        assert!((got - w).abs() < 1e-8 * w.abs(), "a{}: {got} vs {w}", k + 1);
    }
    assert!(fit.residual < 1e-10 * fit.cl_rms, "{fit:?}");
}

/// At one amplitude and one frequency φ φ'² = A²Ω² φ − Ω² φ³: the five terms are not separable
/// and the fit says so instead of returning a number.
#[test]
fn a_polynomial_design_at_one_amplitude_and_frequency_is_refused() {
    let s = cycles(&[(0.26, 0.14)], |f, r| -0.05 * f + 0.03 * r);
    assert!(fit_polynomial(&s).is_err());
}

#[test]
fn the_fit_recovers_eq3_derivatives() {
    let alpha = 25f64.to_radians();
    let (cb, c0, cpb, cpp) = (-0.12, 0.04, -0.35, -0.9);
    let b = 0.35;
    let design = [(0.1, 0.03), (0.3, 0.03), (0.3, 0.06), (0.5, 0.045)];
    let responses: Vec<CycleResponse> = design
        .iter()
        .map(|&(a, k)| {
            let omega = 2.0 * k / b;
            let period = 2.0 * std::f64::consts::PI / omega;
            let n = 20_000;
            let samples: Vec<(f64, f64)> = (0..n)
                .map(|i| {
                    let t = period * i as f64 / n as f64;
                    let (phi, pbar) = (a * (omega * t).cos(), -a * k * (omega * t).sin());
                    let beta = phi * alpha.sin();
                    (t, cb * beta + (c0 + cpb * beta.abs() + cpp * pbar.abs()) * pbar)
                })
                .collect();
            let (a1, b1) = first_harmonic(&samples, 0.0, omega);
            CycleResponse {
                amplitude: a,
                reduced_frequency: k,
                cl_beta_equivalent: a1 / (a * alpha.sin()),
                cl_p_equivalent: b1 / (-a * k),
            }
        })
        .collect();
    let id = fit(alpha, &responses, NO_POLYNOMIAL).unwrap();
    for (got, want, name) in [
        (id.cl_beta, cb, "Cl_beta"),
        (id.cl_p0, c0, "Cl_p0"),
        (id.cl_pbeta, cpb, "Cl_pbeta"),
        (id.cl_pp, cpp, "Cl_pp"),
    ] {
        assert!(
            (got - want).abs() < 1e-6 * want.abs().max(1.0),
            "{name}: {got} vs {want}"
        );
    }
    assert!(id.damping_residual < 1e-6 && id.stiffness_residual < 1e-6);
}

#[test]
fn a_singular_design_is_refused() {
    let r = |a: f64, k: f64| CycleResponse {
        amplitude: a,
        reduced_frequency: k,
        cl_beta_equivalent: -0.1,
        cl_p_equivalent: -0.05,
    };
    // A and A k proportional: C_lpbeta and C_lpp cannot be told apart
    assert!(fit(0.4, &[r(0.1, 0.05), r(0.2, 0.05), r(0.3, 0.05)], NO_POLYNOMIAL).is_err());
    assert!(fit(0.4, &[r(0.1, 0.05), r(0.2, 0.05)], NO_POLYNOMIAL).is_err());
}

/// In attached flow at α = 10° a small slow forced roll identifies the lattice's static C_lβ:
/// its in-phase part must equal the steady sideslip derivative of the same lattice, which the
/// impulsive start at β = 2° gives; at k = 0.02 the unsteady correction of the stiffness is
/// O(k²) (a few 1e-4 relative), so 1 % is ample and still fails a sign or factor error.
#[test]
fn attached_forced_roll_stiffness_is_the_static_cl_beta() {
    let opts = UnsteadyOptions {
        leading_edge_separation: false,
        time_step: 0.125,
        wake_length: 3.0,
        ..UnsteadyOptions::default()
    };
    let alpha = 10f64.to_radians();
    let lattice = UnsteadyLattice::new(&delta80(), &spec(4), alpha, opts).unwrap();
    let r = lattice.cycle_response(2f64.to_radians(), 0.02, 2).unwrap();
    let beta = 2f64.to_radians();
    let out = lattice
        .run(&wingrock_unsteady::Motion::Impulsive { beta }, 30.0, None)
        .unwrap();
    let cl_beta = out.history.coefficients.last().unwrap().Cl / beta;
    eprintln!("in-phase {} static {}", r.cl_beta_equivalent, cl_beta);
    assert!(
        (r.cl_beta_equivalent / cl_beta - 1.0).abs() < 0.01,
        "{} vs {cl_beta}",
        r.cl_beta_equivalent
    );
}

/// The identification stops a forced roll at the end of the period it analyses. The motion is
/// prescribed and the lattice causal, so its first harmonic must equal, bit for bit, the one
/// taken from the same window of a run over the full `cycles` periods. Separated flow, so that
/// both sheets and the leading-edge shedding are in the comparison. Exact equality: any
/// dependence of the window on the run's end (a resampling, a different step count in the
/// window) fails it.
#[test]
fn the_shortened_forced_roll_gives_the_full_runs_harmonic_bit_for_bit() {
    use wingrock_unsteady::{ForcedRoll, Motion};
    let opts = UnsteadyOptions {
        time_step: 0.125,
        wake_length: 2.0,
        ..UnsteadyOptions::default()
    };
    let alpha = 20f64.to_radians();
    let lattice = UnsteadyLattice::new(&delta80(), &spec(4), alpha, opts).unwrap();
    let (a, k, cycles) = (5f64.to_radians(), 0.1, 2usize);
    let r = lattice.cycle_response(a, k, cycles).unwrap();
    let (_, b, _) = lattice.lattice().reference();
    let omega = 2.0 * k / b;
    let period = 2.0 * std::f64::consts::PI / omega;
    let hold = 5.0;
    let motion = Motion::ForcedRoll(ForcedRoll {
        phi0: 0.0,
        amplitude: a,
        reduced_frequency: k,
        hold,
    });
    let out = lattice.run(&motion, hold + cycles as f64 * period, None).unwrap();
    let h = &out.history;
    let samples: Vec<(f64, f64)> = h.time.iter().zip(&h.coefficients).map(|(&t, c)| (t, c.Cl)).collect();
    let (a1, b1) = first_harmonic(&samples, hold + (cycles as f64 - 1.75) * period, omega);
    assert_eq!(r.cl_beta_equivalent, a1 / (a * alpha.sin()));
    assert_eq!(r.cl_p_equivalent, b1 / (-a * k));
}

/// The describing-function cycle is Eq. 9. Restated dimensionally (docs/theory.md §2.1:
/// L_β = q̄Sb C_lβ/I_xx, L_p0 = q̄Sb C_lp0 (b/2V)/I_xx, L_pβ likewise, L_pp = q̄Sb C_lpp (b/2V)²/I_xx;
/// Ω² = −L_β sin α, A = −L_p0 / (4/3π L_pβ sin α + 8/3π L_pp Ω)), the two unit paths must agree to
/// round-off; with the derivative set of docs/theory.md §4.1 on the 80° delta rig (c_r = 1 ft,
/// S = tan 10° ft², b = 2 tan 10° ft, I_xx = 2.7e-4 slug ft², 50 ft/s, ρ = 0.002377) both must also
/// give the printed A = 0.61598 rad and Ω = 5.8493 rad/s to their 5 digits.
#[test]
fn first_order_cycle_is_eq9() {
    use wingrock_unsteady::RollInertia;
    let t10 = 10f64.to_radians().tan();
    let (s, b, ixx, v, rho) = (t10, 2.0 * t10, 2.7e-4, 50.0, 0.002377);
    let (cb, c0, cpb, cpp, alpha) = (-0.10, 0.05, -0.30, -1.0, 30f64.to_radians());
    let c1 = RollInertia::from_dimensional(rho, v, ixx, 0.0, s, b, 1.0).unwrap().c1;
    let id = wingrock_unsteady::IdentifiedDerivatives {
        cl_beta: cb,
        cl_p0: c0,
        cl_pbeta: cpb,
        cl_pp: cpp,
        damping_residual: 0.0,
        stiffness_residual: 0.0,
        design: Vec::new(),
        polynomial: NO_POLYNOMIAL,
    };
    let cyc = id.first_order_cycle(c1, alpha, b).unwrap();
    let (a, omega) = (cyc.amplitude.unwrap(), cyc.omega * v); // Ω' c_r/V -> rad/s with c_r = 1 ft
    let qsb = 0.5 * rho * v * v * s * b / ixx;
    let h = b / (2.0 * v);
    let (lb, lp0, lpb, lpp) = (qsb * cb, qsb * c0 * h, qsb * cpb * h, qsb * cpp * h * h);
    let om = (-lb * alpha.sin()).sqrt();
    let pi = std::f64::consts::PI;
    let a9 = -lp0 / (4.0 / (3.0 * pi) * lpb * alpha.sin() + 8.0 / (3.0 * pi) * lpp * om);
    assert!((a / a9 - 1.0).abs() < 1e-12, "A = {a} vs Eq. 9 {a9}");
    assert!((omega / om - 1.0).abs() < 1e-12, "Omega = {omega} vs {om}");
    assert!(
        (a - 0.61598).abs() < 5e-6 && (omega - 5.8493).abs() < 5e-5,
        "A = {a}, Omega = {omega}"
    );
    assert!(cyc.stable);
}
