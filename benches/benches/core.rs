//! The mathematical core: closed form, quadrature averaging, the paper's 3-DOF cubic and fixed
//! point, HB1, one simulated limit cycle to steady state, one shooting solve.

use criterion::Criterion;
use std::hint::black_box;
use wingrock_asymptotic::{closed_form, limit_cycles};
use wingrock_dynamics::{BarredDerivatives, Case, Eq5Roll, Kinematics, SimOptions, periodic_orbit_roll, simulate_roll};
use wingrock_solver::{
    Dof, HarmonicBalance, HarmonicBalanceOptions, Method, ModePoint, PredictOptions, cubic_solutions, fixed_point,
    predict,
};

/// The docs/theory.md §4.1 80-deg delta free-to-roll case (fixtures/delta80_derivatives.toml).
fn delta80() -> Case {
    wingrock_dynamics::reference_cases::delta80_spec_4_1()
}

/// The 3-DOF flying wing of fixtures/flying_wing_3dof.toml (representative).
fn flying_wing() -> Case {
    wingrock_dynamics::reference_cases::flying_wing_76_300fps()
}

/// Register the core benchmarks.
pub fn benches(c: &mut Criterion) {
    let case = delta80();
    let model = Eq5Roll::from_case(&case, Kinematics::Paper);
    c.bench_function("1dof_closed_form", |b| {
        b.iter(|| closed_form::limit_cycle(black_box(&model)).unwrap())
    });
    c.bench_function("1dof_quadrature_all_roots", |b| {
        b.iter(|| limit_cycles(black_box(&model), std::f64::consts::FRAC_PI_2).unwrap())
    });

    let wing = flying_wing();
    let barred = BarredDerivatives::from_case(&wing);
    c.bench_function("3dof_paper_cubic", |b| {
        b.iter(|| cubic_solutions(black_box(&barred)).unwrap())
    });
    let g0 = wing.flight.alpha_s.sin();
    c.bench_function("3dof_paper_fixed_point", |b| {
        b.iter(|| fixed_point(black_box(&barred), g0, 200))
    });

    let hb = HarmonicBalance::new(&barred, Kinematics::Paper);
    let opts = HarmonicBalanceOptions::default();
    let hb1 = predict(
        &wing,
        &PredictOptions {
            dof: Dof::Three,
            method: Method::HarmonicBalance,
            kinematics: Kinematics::Paper,
        },
    )
    .unwrap();
    let cycle = match &hb1.outcome {
        wingrock_solver::Outcome::LimitCycles(c) => c[0].clone(),
        wingrock_solver::Outcome::NoLimitCycle { reason } => panic!("the flying wing has a cycle: {reason}"),
    };
    // Newton alone, from the paper-solution-like seed 10 % off in amplitude and frequency.
    let seed = ModePoint {
        amplitude: 0.9 * cycle.amplitude,
        sigma: 0.0,
        omega: 1.1 * cycle.omega,
        b: wingrock_solver::harmonic_balance::C64::from_polar(cycle.g, cycle.beta_phase),
        s: wingrock_solver::harmonic_balance::C64::from_polar(cycle.h, cycle.psi_phase),
    };
    c.bench_function("3dof_hb1_newton", |b| {
        b.iter(|| hb.solve(black_box(&seed), &opts).unwrap())
    });
    c.bench_function("3dof_hb1_predict_all_roots", |b| {
        b.iter(|| {
            predict(
                black_box(&wing),
                &PredictOptions {
                    dof: Dof::Three,
                    method: Method::HarmonicBalance,
                    kinematics: Kinematics::Paper,
                },
            )
            .unwrap()
        })
    });

    let sim = SimOptions::default();
    c.bench_function("1dof_simulated_limit_cycle_to_steady_state", |b| {
        b.iter(|| simulate_roll(black_box(&model), 0.1, 0.0, &sim).unwrap())
    });
    c.bench_function("1dof_shooting", |b| {
        b.iter(|| periodic_orbit_roll(black_box(&model), 0.5).unwrap())
    });
}
