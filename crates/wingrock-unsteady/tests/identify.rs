//! The describing-function fit recovers the derivatives of a rolling moment that follows Eqs. 2–3
//! exactly, and a forced roll in attached flow gives the quasi-steady damping.

use crate::common::{delta80, spec};
use wingrock_unsteady::identify::{CycleResponse, first_harmonic, fit};
use wingrock_unsteady::{UnsteadyLattice, UnsteadyOptions};

/// Synthetic cycles: C_l(t) of the Eq. 3 model sampled at 20 000 points per period. The kinks of
/// |β| and |p̄| (four per period) make the rectangle rule second order, h² = (2π/20000)² ≈ 1e-7
/// relative on each harmonic, and the fit divides by the design's spread in A sin α (about 0.1),
/// hence the 1e-6 asserted; a wrong 4/3π or 8/3π factor is off by tens of percent.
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
    let id = fit(alpha, &responses).unwrap();
    for (got, want, name) in [(id.cl_beta, cb, "Cl_beta"), (id.cl_p0, c0, "Cl_p0"), (id.cl_pbeta, cpb, "Cl_pbeta"), (id.cl_pp, cpp, "Cl_pp")] {
        assert!((got - want).abs() < 1e-6 * want.abs().max(1.0), "{name}: {got} vs {want}");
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
    assert!(fit(0.4, &[r(0.1, 0.05), r(0.2, 0.05), r(0.3, 0.05)]).is_err());
    assert!(fit(0.4, &[r(0.1, 0.05), r(0.2, 0.05)]).is_err());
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
    let out = lattice.run(&wingrock_unsteady::Motion::Impulsive { beta }, 30.0, None).unwrap();
    let cl_beta = out.history.coefficients.last().unwrap().Cl / beta;
    eprintln!("in-phase {} static {}", r.cl_beta_equivalent, cl_beta);
    assert!((r.cl_beta_equivalent / cl_beta - 1.0).abs() < 0.01, "{} vs {cl_beta}", r.cl_beta_equivalent);
}

/// The describing-function cycle is Eq. 9: with the derivative set of docs/theory.md §4.1
/// (C_lβ = −0.10, C_lp0 = 0.05, C_lpβ = −0.30, C_lpp = −1.0 at α = 30°, the 80° delta rig with
/// the fixture's S = 0.17633 ft², b = 0.35265 ft, I_xx = 2.7e-4 slug ft², 50 ft/s, sea level)
/// it must give Eq. 9's A = 0.6159798 rad and Eq. 7's Ω = 5.849352 rad/s, to the 7 digits the
/// closed form is quoted with (fixtures/delta80_derivatives.toml and docs/validation/core.md).
#[test]
fn first_order_cycle_is_eq9() {
    use wingrock_unsteady::RollInertia;
    let (s, b) = (0.17633, 0.35265);
    let c1 = RollInertia::from_dimensional(0.002377, 50.0, 2.7e-4, 0.0, s, b, 1.0).unwrap().c1;
    let id = wingrock_unsteady::IdentifiedDerivatives {
        cl_beta: -0.10,
        cl_p0: 0.05,
        cl_pbeta: -0.30,
        cl_pp: -1.0,
        damping_residual: 0.0,
        stiffness_residual: 0.0,
        design: Vec::new(),
    };
    let cyc = id.first_order_cycle(c1, 30f64.to_radians(), b).unwrap();
    let a = cyc.amplitude.unwrap();
    assert!((a / 0.6159798 - 1.0).abs() < 2e-7, "A = {a}");
    // Omega' = Omega c_r / V with c_r = 1 ft, V = 50 ft/s
    assert!((cyc.omega * 50.0 / 5.849352 - 1.0).abs() < 2e-7, "Omega = {}", cyc.omega * 50.0);
    assert!(cyc.stable);
}
