//! Sweep benchmarks: the whole 80° delta sweep (1-DOF, α from 15 to 45 deg step 1,
//! outer iteration, default 40 × 24 lattice, vortex lift on), split into the aerodynamic model
//! build (assembly, LU, unit solutions) and the points (outer iteration, linear derivatives,
//! onset search) on the built model; its growth with the α count and with the lattice; and a
//! 3-DOF (HB1) sweep of one flying wing with a fin.
//!
//! Target: the 1-DOF sweep under 0.5 s on two cores. Register with `sweep::benches` in
//! `benches/lib.rs`.

use criterion::{BenchmarkId, Criterion};
use std::hint::black_box;
use wingrock_aero::{
    Fin, Geometry, LatticeSpec, MomentReference, NonlinearOptions, ReferenceOverrides, SolverOptions, Spacing, Wing,
};
use wingrock_dynamics::MassProperties;
use wingrock_solver::{Dof, Method, OuterIterationOptions};
use wingrock_sweep::{AeroSource, Configuration, FlightPoint, Pitch, Silent, SweepOptions, SweepSpec, run};

fn geometry(sweep_deg: f64, root_chord: f64, moment_x: f64, fin: Option<Fin>) -> Geometry {
    let wing = Wing::delta(sweep_deg.to_radians(), root_chord).expect("valid planform");
    Geometry::new(
        wing,
        fin,
        MomentReference::new(moment_x, 0.0, 0.0).expect("finite"),
        ReferenceOverrides::default(),
    )
    .expect("valid geometry")
}

fn lattice(n_span: usize, n_chord: usize) -> LatticeSpec {
    LatticeSpec::new(n_span, n_chord, Spacing::Uniform).with_spacing(Spacing::Uniform, Spacing::Cosine)
}

fn source(g: Geometry, l: LatticeSpec) -> AeroSource {
    AeroSource::VortexLattice {
        geometry: g,
        lattice: l,
        solver: SolverOptions::default(),
        nonlinear: NonlinearOptions::default(),
    }
}

fn alphas(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step).round() as usize + 1;
    (0..n).map(|k| (from + k as f64 * step).to_radians()).collect()
}

/// The fixtures/delta80_sweep.toml case.
fn delta80(aero: AeroSource, alpha: Vec<f64>) -> SweepSpec {
    SweepSpec {
        configurations: vec![Configuration {
            name: "delta80".into(),
            aero,
            mass: MassProperties {
                mass: 1.0,
                ixx: 2.7e-4,
                izz: 2.7e-4,
                ixz: 0.0,
            },
        }],
        flights: vec![FlightPoint {
            name: "V = 50 ft/s".into(),
            speed: 50.0,
            density: 0.002377,
            gravity: 32.174,
            pitch: Pitch::FlightPath { gamma: 0.0 },
        }],
        alphas: alpha,
        options: SweepOptions::default(),
    }
}

/// Register the sweep benchmarks.
pub fn benches(c: &mut Criterion) {
    let g80 = geometry(80.0, 1.0, 0.6, None);
    let default = lattice(40, 24);
    let alpha = alphas(15.0, 45.0, 1.0);
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);

    let whole = delta80(source(g80.clone(), default), alpha.clone());
    group.bench_function("delta80_1dof_15_45_whole", |b| {
        b.iter(|| black_box(run(black_box(&whole), &Silent).expect("sweep runs")))
    });
    let src = source(g80.clone(), default);
    group.bench_function("delta80_aero_build_40x24", |b| {
        b.iter(|| black_box(src.build().expect("model builds")))
    });
    let built = AeroSource::Model(src.build().expect("model builds"));
    let points = delta80(built.clone(), alpha.clone());
    group.bench_function("delta80_1dof_15_45_points_only", |b| {
        b.iter(|| black_box(run(black_box(&points), &Silent).expect("sweep runs")))
    });
    for n in [8usize, 16, 31, 61] {
        let spec = delta80(built.clone(), alphas(15.0, 45.0, 30.0 / (n - 1) as f64));
        group.bench_with_input(BenchmarkId::new("points_by_alpha_count", n), &spec, |b, s| {
            b.iter(|| black_box(run(s, &Silent).expect("sweep runs")))
        });
    }
    for (ns, nc) in [(10usize, 6usize), (20, 12), (40, 24), (60, 36)] {
        let spec = delta80(source(g80.clone(), lattice(ns, nc)), alpha.clone());
        group.bench_with_input(
            BenchmarkId::new("whole_by_lattice", format!("{ns}x{nc}")),
            &spec,
            |b, s| b.iter(|| black_box(run(s, &Silent).expect("sweep runs"))),
        );
    }

    // The fixtures/flying_wings_3dof_sweep.toml 76° delta with a fin, HB1, α 10..40 step 2.
    let fin = Fin::new(0.5, 0.2, 50f64.to_radians(), 0.35, 1.5).expect("valid fin");
    let wing = SweepSpec {
        configurations: vec![Configuration {
            name: "76-deg delta flying wing".into(),
            aero: source(geometry(76.0, 2.0, 1.07, Some(fin)), lattice(16, 10)),
            mass: MassProperties {
                mass: 0.12,
                ixx: 0.02,
                izz: 0.06,
                ixz: 0.0,
            },
        }],
        flights: vec![FlightPoint {
            name: "V = 30 ft/s".into(),
            speed: 30.0,
            density: 0.002377,
            gravity: 32.174,
            pitch: Pitch::FlightPath { gamma: 0.0 },
        }],
        alphas: alphas(10.0, 40.0, 2.0),
        options: SweepOptions {
            outer: OuterIterationOptions {
                dof: Dof::Three,
                method: Method::HarmonicBalance,
                ..Default::default()
            },
            ..Default::default()
        },
    };
    group.bench_function("flying_wing76_3dof_hb1_10_40", |b| {
        b.iter(|| black_box(run(black_box(&wing), &Silent).expect("sweep runs")))
    });
    group.finish();
}
