//! Vortex-lattice benchmarks: influence-matrix assembly, factorisation, one state
//! (solve plus loads), and the full derivative set at one and at ten angles of attack, on the
//! 80° delta at 20 × 12 (480 vortices) and 40 × 24 (1920 vortices) per semispan.
//!
//! Targets: the 10-α derivative set at 1920 vortices in under 0.5 s, one α at 480 vortices in
//! under 10 ms (AVL 3.40: about 0.4 s and 6.7 s + 2.4 s per further α on this kind of machine).
//! Everything runs sequentially (`threads = 1`, `faer::Par::Seq`); `threads2` repeats the
//! derivative sets with two worker threads.

use criterion::{BenchmarkId, Criterion};
use std::hint::black_box;
use wingrock_aero::{
    AeroModel, AssembledMatrices, FlightState, Geometry, Lattice, LatticeSpec, LoadTable, MomentReference,
    ReferenceOverrides, SolverOptions, Spacing, UnitSolutions, Wing,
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

/// Register the aero benchmarks.
pub fn benches(c: &mut Criterion) {
    let geometry = delta80();
    let sequential = SolverOptions::default();
    let two = SolverOptions {
        threads: 2,
        ..SolverOptions::default()
    };
    let alphas: Vec<f64> = (0..10).map(|k| (3.0 * k as f64).to_radians()).collect();
    let mut g = c.benchmark_group("aero");
    g.sample_size(20);
    for (ns, nc) in [(20usize, 12usize), (40, 24)] {
        let spec = LatticeSpec::new(ns, nc, Spacing::Uniform).with_spacing(Spacing::Uniform, Spacing::Cosine);
        let lattice = Lattice::new(&geometry, &spec).expect("lattice");
        let n = lattice.len();
        let assembled = AssembledMatrices::new(&lattice, &sequential).expect("assembly");
        let influence = assembled.clone().factor().expect("factorisation");
        let state = FlightState::new(20f64.to_radians(), 5f64.to_radians(), 0.05, 0.0, 0.0).expect("state");
        g.bench_function(BenchmarkId::new("assembly", n), |b| {
            b.iter(|| AssembledMatrices::new(black_box(&lattice), &sequential).expect("assembly"))
        });
        g.bench_function(BenchmarkId::new("factorisation", n), |b| {
            b.iter(|| black_box(assembled.clone()).factor().expect("factorisation"))
        });
        g.bench_function(BenchmarkId::new("one_state_solve_and_loads", n), |b| {
            b.iter(|| {
                let unit = UnitSolutions::new(&influence, &lattice).expect("solve");
                LoadTable::new(&lattice, &unit).loads(black_box(&state))
            })
        });
        for (label, options) in [("", &sequential), ("threads2_", &two)] {
            g.bench_function(BenchmarkId::new(format!("{label}derivatives_1_alpha"), n), |b| {
                b.iter(|| {
                    let m = AeroModel::new(geometry.clone(), &spec, options).expect("model");
                    m.derivatives(black_box(0.35), 0.0).expect("derivatives")
                })
            });
            g.bench_function(BenchmarkId::new(format!("{label}derivatives_10_alpha"), n), |b| {
                b.iter(|| {
                    let m = AeroModel::new(geometry.clone(), &spec, options).expect("model");
                    alphas
                        .iter()
                        .map(|&a| m.derivatives(a, 0.0).expect("derivatives"))
                        .collect::<Vec<_>>()
                })
            });
        }
    }
    g.finish();
}
