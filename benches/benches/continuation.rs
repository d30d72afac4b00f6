//! Continuation: a 200-point branch of the 1-DOF §4.1 case in C_lp0 from its Hopf point, and
//! a 200-point branch of the 3-DOF flying wing in α from its 25° cycle (targets in issue 12:
//! < 0.5 s and < 5 s); and the Monte Carlo band of 10 000 samples at each of 31 α of a
//! derivative table (< 2 s on two cores).

use criterion::Criterion;
use std::hint::black_box;
use wingrock_continuation::{
    BranchEnd, CaseFamily, ContinuationOptions, Parameter, ParameterRange, continue_from_cycle, continue_from_hopf,
};
use wingrock_dynamics::Kinematics;
use wingrock_dynamics::reference_cases::{delta80_spec_4_1, flying_wing_76_300fps};
use wingrock_solver::{Dof, Method, PredictOptions};
use wingrock_sweep::uncertainty::{DerivativeUncertainty, Distribution, UncertaintySpec, monte_carlo};

/// A small fixed step so that each branch has exactly 200 points inside its range.
fn opts() -> ContinuationOptions {
    ContinuationOptions {
        ds_initial: 0.004,
        ds_max: 0.004,
        max_points: 200,
        ..Default::default()
    }
}

/// Register the continuation benchmarks.
pub fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("continuation");
    g.sample_size(10);
    let fam = CaseFamily::new(
        delta80_spec_4_1(),
        Parameter::Derivative(2),
        Dof::One,
        Kinematics::Paper,
    )
    .unwrap();
    let range = ParameterRange::new(-0.02, 0.5).unwrap();
    let b = continue_from_hopf(&fam, 0.0, &range, &opts()).unwrap();
    assert_eq!(b.end, BranchEnd::MaxPoints { points: 200 }, "{:?}", b.end);
    g.bench_function("1dof_branch_200_points", |bch| {
        bch.iter(|| continue_from_hopf(black_box(&fam), 0.0, &range, &opts()).unwrap())
    });
    let fam3 = CaseFamily::new(flying_wing_76_300fps(), Parameter::Alpha, Dof::Three, Kinematics::Paper).unwrap();
    // The range starts at the start cycle, so the backward branch ends after one step and the
    // timing is that of the 200-point forward branch.
    let range3 = ParameterRange::new(25f64.to_radians(), 80f64.to_radians()).unwrap();
    let a0 = 25f64.to_radians();
    let [f, _] = continue_from_cycle(&fam3, a0, 0.75, &range3, &opts()).unwrap();
    assert_eq!(f.end, BranchEnd::MaxPoints { points: 200 }, "{:?}", f.end);
    g.bench_function("3dof_branch_200_points", |bch| {
        bch.iter(|| continue_from_cycle(black_box(&fam3), a0, 0.75, &range3, &opts()).unwrap())
    });

    // The table of fixtures/delta80_table_sweep.toml, linear between its 10-deg nodes, at
    // α = 15…45 deg: C_lβ and C_lp0 vary, C_lpβ = −0.3, C_lpp = −1.0.
    let node = |a: f64, v: [f64; 4]| {
        let x = ((a - 10.0) / 10.0).clamp(0.0, 2.999);
        let i = x.floor() as usize;
        v[i] + (x - i as f64) * (v[i + 1] - v[i])
    };
    let cases: Vec<_> = (0..31)
        .map(|k| {
            let a = 15.0 + k as f64;
            let mut c = delta80_spec_4_1();
            c.flight.alpha_s = a.to_radians();
            c.flight.theta = c.flight.alpha_s;
            c.derivatives.cl_beta = node(a, [-0.06, -0.08, -0.10, -0.11]);
            c.derivatives.cl_p0 = node(a, [-0.05, 0.0, 0.05, 0.07]);
            c
        })
        .collect();
    let rel = |sd: f64| DerivativeUncertainty {
        sd,
        relative: true,
        distribution: Distribution::Normal,
    };
    let spec = UncertaintySpec {
        samples: 10_000,
        seed: 1,
        correlation: Vec::new(),
        derivatives: [("Cl_pp".to_string(), rel(0.2)), ("Cl_pbeta".to_string(), rel(0.1))].into(),
    };
    let one_dof = PredictOptions {
        dof: Dof::One,
        method: Method::Paper,
        kinematics: Kinematics::Paper,
    };
    g.bench_function("monte_carlo_10000_samples_31_alphas", |bch| {
        bch.iter(|| {
            for c in &cases {
                black_box(monte_carlo(black_box(c), &spec, &one_dof).unwrap());
            }
        })
    });
    g.finish();
}
