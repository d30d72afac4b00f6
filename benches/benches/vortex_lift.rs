//! Vortex-lift benchmarks on the 80° delta at 40 × 24 per semispan (1920 vortices):
//! building the model (lattice, influence matrix factored once, unit solutions, load and suction
//! tables), one nonlinear state, one full average-condition derivative set (R1 with the yaw-rate
//! derivatives: 8 states), and the same for 31 α values. The factored model is shared by all the
//! state and derivative benchmarks: no matrix work inside their loops.

use criterion::{BenchmarkId, Criterion};
use std::hint::black_box;
use wingrock_aero::average_conditions::{RecipeOptions, average_derivatives};
use wingrock_aero::{
    FlightState, Geometry, LatticeSpec, MomentReference, NonlinearOptions, ReferenceOverrides, SolverOptions, Spacing,
    VortexLatticeOracle, Wing,
};

fn delta80() -> Geometry {
    let wing = Wing::delta(80f64.to_radians(), 1.0).expect("valid planform");
    Geometry::new(
        wing,
        None,
        MomentReference::new(0.6, 0.0, 0.0).expect("finite"),
        ReferenceOverrides::default(),
    )
    .expect("valid geometry")
}

/// Register the vortex-lift benchmarks.
pub fn benches(c: &mut Criterion) {
    let spec = LatticeSpec::new(40, 24, Spacing::Uniform).with_spacing(Spacing::Uniform, Spacing::Cosine);
    let solver = SolverOptions::default();
    let mut g = c.benchmark_group("vortex_lift");
    g.sample_size(10);
    g.bench_function(BenchmarkId::new("build_factored_model", 1920), |b| {
        b.iter(|| {
            VortexLatticeOracle::from_geometry(delta80(), &spec, &solver, NonlinearOptions::default()).expect("model")
        })
    });
    let oracle =
        VortexLatticeOracle::from_geometry(delta80(), &spec, &solver, NonlinearOptions::default()).expect("model");
    let state = FlightState::new(30f64.to_radians(), 5f64.to_radians(), 0.02, 0.0, 0.0).expect("state");
    g.sample_size(50);
    g.bench_function(BenchmarkId::new("one_state", 1920), |b| {
        b.iter(|| oracle.evaluate(black_box(&state)))
    });
    let recipe = RecipeOptions::default();
    let (beta_ave, pbar_ave) = (10f64.to_radians(), 0.01);
    g.bench_function(BenchmarkId::new("derivative_set_1_alpha", 1920), |b| {
        b.iter(|| {
            average_derivatives(&oracle, black_box(30f64.to_radians()), beta_ave, pbar_ave, &recipe)
                .expect("derivatives")
        })
    });
    let alphas: Vec<f64> = (0..31).map(|k| (10.0 + k as f64).to_radians()).collect();
    g.sample_size(20);
    g.bench_function(BenchmarkId::new("derivative_set_31_alpha", 1920), |b| {
        b.iter(|| {
            alphas
                .iter()
                .map(|&a| average_derivatives(&oracle, a, beta_ave, pbar_ave, &recipe).expect("derivatives"))
                .collect::<Vec<_>>()
        })
    });
    g.finish();
}
