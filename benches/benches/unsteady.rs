//! Unsteady vortex-lattice benchmarks: one time step of a 2 x 8 x 8 ring lattice (the 80° delta
//! at α = 20°, leading-edge separation on) with a developed wake of about 1500 rings; the cost of
//! one step against the wake size; and one free-to-roll run of the 80° delta at α = 30° at the
//! default settings, to its verdict; the identification of the Eq. 2-3 derivatives at one α.
//!
//! Targets (issues): one step under 10 ms on two cores (goal 5 ms); the free-roll run under 60 s;
//! the identification at one α under 30 s.

use criterion::{BatchSize, BenchmarkId, Criterion};
use std::hint::black_box;
use wingrock_aero::{Geometry, LatticeSpec, MomentReference, ReferenceOverrides, Spacing, Wing};
use wingrock_unsteady::{FreeRoll, Motion, Precision, RollInertia, UnsteadyLattice, UnsteadyOptions};

fn delta80() -> Geometry {
    Geometry::new(
        Wing::delta(80f64.to_radians(), 1.0).expect("valid planform"),
        None,
        MomentReference::new(0.6, 0.0, 0.0).expect("finite"),
        ReferenceOverrides::default(),
    )
    .expect("valid geometry")
}

/// The 80° delta on the 8 x 8 lattice at `alpha_deg` with `options`.
fn lattice_80(alpha_deg: f64, options: UnsteadyOptions) -> UnsteadyLattice {
    UnsteadyLattice::new(
        &delta80(),
        &LatticeSpec::new(8, 8, Spacing::Uniform),
        alpha_deg.to_radians(),
        options,
    )
    .expect("valid lattice")
}

/// A march with its wake developed to `rows` rows (`rows` x 32 rings on the 8 x 8 lattice), its
/// wake convected in `precision` and its influence at the control points summed in `influence`.
fn developed_in(
    rows: usize,
    precision: Precision,
    influence: Precision,
) -> (UnsteadyLattice, wingrock_unsteady::March, Motion) {
    let dt = 0.0625;
    let options = UnsteadyOptions {
        time_step: dt,
        wake_length: rows as f64 * dt,
        max_wake_rings: 1_000_000,
        wake_convection: precision,
        wake_influence: influence,
        ..UnsteadyOptions::default()
    };
    let lattice = lattice_80(20.0, options);
    let motion = Motion::Impulsive { beta: 0.0 };
    let mut march = lattice.begin(&motion).expect("prescribed motion");
    for _ in 0..rows {
        lattice.step(&mut march, &motion).expect("stable start");
    }
    (lattice, march, motion)
}

/// [`developed_in`] at the default precisions.
fn developed(rows: usize) -> (UnsteadyLattice, wingrock_unsteady::March, Motion) {
    let d = UnsteadyOptions::default();
    developed_in(rows, d.wake_convection, d.wake_influence)
}

pub fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("unsteady");
    g.sample_size(20);
    let (lattice, march, motion) = developed(48);
    g.bench_function("one step, 2x8x8 rings, 1536 wake rings", |b| {
        b.iter_batched(
            || march.clone(),
            |mut m| black_box(lattice.step(&mut m, &motion).expect("step")),
            BatchSize::LargeInput,
        )
    });
    let (lattice_f64, march_f64, _) = developed_in(48, Precision::Double, Precision::Double);
    g.bench_function("one step, 2x8x8 rings, 1536 wake rings, f64 convection", |b| {
        b.iter_batched(
            || march_f64.clone(),
            |mut m| black_box(lattice_f64.step(&mut m, &motion).expect("step")),
            BatchSize::LargeInput,
        )
    });
    // the fast sweep fixtures' settings: the influence in f32 too, at the default wake and at
    // their 1.5 c_r (768 rings)
    for rings in [1536usize, 768] {
        let (lattice_f32, march_f32, _) = developed_in(rings / 32, Precision::Single, Precision::Single);
        g.bench_with_input(
            BenchmarkId::new("one step, f32 influence, by wake rings", rings),
            &rings,
            |b, _| {
                b.iter_batched(
                    || march_f32.clone(),
                    |mut m| black_box(lattice_f32.step(&mut m, &motion).expect("step")),
                    BatchSize::LargeInput,
                )
            },
        );
    }
    for rings in [512usize, 768, 1024, 2048, 4096, 8192] {
        let (lattice, march, motion) = developed(rings / 32);
        g.bench_with_input(BenchmarkId::new("one step by wake rings", rings), &rings, |b, _| {
            b.iter_batched(
                || march.clone(),
                |mut m| black_box(lattice.step(&mut m, &motion).expect("step")),
                BatchSize::LargeInput,
            )
        });
    }
    g.sample_size(10);
    // the identification at one α (issue: under 30 s): the design of `wingrock identify`,
    // A = 5, 15, 25° at k0 = 0.025 and 15° at 2 k0, two cycles each, the four runs in parallel
    // (the CLI adds their attached twins for the lag candidate, about a fifth more wall time)
    let lattice25 = lattice_80(25.0, UnsteadyOptions::default());
    let d = |x: f64| x.to_radians();
    let design = [(d(5.0), 0.025), (d(15.0), 0.025), (d(25.0), 0.025), (d(15.0), 0.05)];
    g.bench_function("identification at one alpha, 80-deg delta, alpha 25, defaults", |b| {
        b.iter(|| black_box(lattice25.identify(&design, 2).map(|id| id.cl_p0)))
    });
    let lattice = lattice_80(30.0, UnsteadyOptions::default());
    // the representative free-to-roll model: c_r = 1 ft, Ixx = 2.7e-4 slug ft^2, 50 ft/s, sea level
    let (s, b, _) = lattice.lattice().reference();
    let inertia = RollInertia::from_dimensional(0.002377, 50.0, 2.7e-4, 0.0, s, b, 1.0).expect("valid");
    let motion = Motion::FreeRoll(FreeRoll::new(5f64.to_radians(), inertia));
    // the fast sweep fixtures' two settings (docs/unsteady.md, "Sweeps"): wake 1.5 c_r, f32 influence
    let fast = lattice_80(
        30.0,
        UnsteadyOptions {
            wake_length: 1.5,
            wake_influence: Precision::Single,
            ..UnsteadyOptions::default()
        },
    );
    for (name, l) in [("defaults", &lattice), ("fast fixtures' settings", &fast)] {
        // one untimed run first, so that the report says what each sample computes: a run that
        // ends in a blow-up or an unsettled budget would time the wrong thing
        match l.run(&motion, 0.0, None) {
            Ok(o) => eprintln!(
                "free roll at alpha 30, {name}: {:?}, {:?}, {} steps",
                o.status,
                o.cycle.map(|c| (c.amplitude.to_degrees(), c.period)),
                o.stats.steps
            ),
            Err(e) => eprintln!("free roll at alpha 30, {name}: {e}"),
        }
        g.bench_function(format!("free-roll run, 80-deg delta, alpha 30, {name}"), |bch| {
            bch.iter(|| black_box(l.run(&motion, 0.0, None).map(|o| o.stats.steps)))
        });
    }
    g.finish();
}
