//! Sweeps of models whose answers are known in closed form: the Eq. 3 derivative table (the
//! outer iteration under R3 reproduces Eq. 9 exactly), a damping that changes sign at a known
//! α (the onset), and the potential-flow lattice (runs, no nonlinearity).

use crate::first_harmonic;
use approx::assert_relative_eq;
use std::f64::consts::PI;
use std::sync::atomic::{AtomicU64, Ordering};
use wingrock_aero::{
    DerivativeTable, Geometry, LatticeSpec, MomentReference, ReferenceOverrides, SolverOptions, Spacing, Wing,
    average_conditions::Reading,
};
use wingrock_dynamics::{Case, MassProperties, reference_cases};
use wingrock_solver::{Criticality, Dof, Method, OuterIterationOptions};
use wingrock_sweep::{
    AeroSource, Configuration, DetailSelection, FlightPoint, Pitch, Progress, Silent, SweepError, SweepOptions,
    SweepResult, SweepSpec, run,
};

/// The docs/theory.md §4.1 80° delta free-to-roll model (ft, slug, s) of `reference_cases`.
fn delta80() -> Case {
    reference_cases::delta80_spec_4_1()
}
fn span() -> f64 {
    delta80().reference.span
}
fn area() -> f64 {
    delta80().reference.area
}
fn ixx() -> f64 {
    delta80().mass.ixx
}
fn speed() -> f64 {
    delta80().flight.speed
}
fn rho() -> f64 {
    delta80().flight.density
}

fn deg(a: &[f64]) -> Vec<f64> {
    a.iter().map(|x| x.to_radians()).collect()
}

/// The docs/theory.md §4.1 derivative set, constant over α in [10°, 50°], as a user table.
fn table_41(cl_p0: [f64; 2]) -> DerivativeTable {
    DerivativeTable {
        alpha: deg(&[10.0, 50.0]),
        cl_beta: Some(vec![-0.10, -0.10]),
        cl_p0: Some(cl_p0.to_vec()),
        cl_pbeta: Some(vec![-0.30, -0.30]),
        cl_pp: Some(vec![-1.0, -1.0]),
        ..Default::default()
    }
}

fn flight() -> FlightPoint {
    FlightPoint {
        name: "V = 50 ft/s".into(),
        speed: speed(),
        density: rho(),
        gravity: 32.174,
        pitch: Pitch::FlightPath { gamma: 0.0 },
    }
}

fn mass_1dof() -> MassProperties {
    MassProperties {
        mass: 1.0,
        ixx: ixx(),
        izz: 1.0,
        ixz: 0.0,
    }
}

fn spec(table: DerivativeTable, alphas_deg: &[f64], reading: Reading) -> SweepSpec {
    SweepSpec {
        configurations: vec![Configuration {
            name: "delta80".into(),
            aero: AeroSource::Polynomial {
                table,
                span: span(),
                area: area(),
            },
            mass: mass_1dof(),
        }],
        flights: vec![flight()],
        alphas: deg(alphas_deg),
        options: SweepOptions {
            outer: OuterIterationOptions {
                reading,
                ..Default::default()
            },
            ..Default::default()
        },
    }
}

/// Eq. 7 and Eq. 9 for the §4.1 wing at α (rad).
fn eq9(alpha: f64, cl_p0: f64) -> (f64, f64) {
    let q = 0.5 * rho() * speed() * speed();
    let s = alpha.sin();
    let omega = (-(q * area() * span() / ixx()) * s * -0.10).sqrt();
    let a = -(3.0 * PI / 4.0) * cl_p0 / (s * -0.30 - omega * span() / speed());
    (a, omega)
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a rayon pool")
        .install(f)
}

fn without_timing(mut r: SweepResult) -> SweepResult {
    r.timing = Default::default();
    r
}

#[test]
fn consistent_reading_reproduces_eq9_at_every_alpha() {
    let alphas = [15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0];
    let r = run(&spec(table_41([0.05, 0.05]), &alphas, Reading::Consistent), &Silent).unwrap();
    assert_eq!(r.points.len(), alphas.len());
    for (p, a) in r.points.iter().zip(deg(&alphas)) {
        assert_eq!(p.alpha, a, "input order kept");
        let c = p.cycle().expect("a converged cycle");
        let (amplitude, omega) = eq9(a, 0.05);
        // R3 is exact for the Eq. 3 model (docs/theory.md §3): the converged cycle is Eq. 9 to rounding.
        assert_relative_eq!(c.amplitude, amplitude, max_relative = 1e-10);
        assert_relative_eq!(c.omega, omega, max_relative = 1e-10);
        assert!(c.stable);
        // docs/theory.md §3: R3 converges in 2 iterations for the Eq. 3 model.
        assert_eq!(p.iteration.as_ref().unwrap().iterations(), 2);
    }
    let s = &r.series[0];
    assert_eq!(s.counts.limit_cycle, alphas.len());
    let m = s.max_amplitude.unwrap();
    let best = r
        .points
        .iter()
        .max_by(|x, y| x.cycle().unwrap().amplitude.total_cmp(&y.cycle().unwrap().amplitude))
        .unwrap();
    assert_eq!(m.alpha, best.alpha);
    assert_eq!(s.wing_rock_range, Some((15f64.to_radians(), 45f64.to_radians())));
}

#[test]
fn paper_reading_reaches_the_r1_fixed_point() {
    // docs/theory.md §3: R1's fixed point for the synthetic oracle is
    // A = -(3π/4) c0 / [s c1 + (1/2 + 3π/16)(Ωb/V) c2], 0.604371 rad at α = 30°.
    let r = run(&spec(table_41([0.05, 0.05]), &[30.0], Reading::Paper), &Silent).unwrap();
    let c = r.points[0].cycle().unwrap();
    let (_, omega) = eq9(30f64.to_radians(), 0.05);
    let fixed = -(0.75 * PI) * 0.05 / (0.5 * -0.30 - (0.5 + 3.0 * PI / 16.0) * omega * span() / speed());
    // The iteration stops at |Δβ| <= 1e-6 rad + 1e-6 |β| and A = 2β/s: within ~5e-6 rad.
    assert!((c.amplitude - fixed).abs() < 5e-6, "{} vs {fixed}", c.amplitude);
    assert!((c.amplitude - 0.604371).abs() < 1e-5);
    assert!(r.series[0].onset.is_none(), "one alpha: no onset search");
    assert!(r.series[0].onset_note.is_some());
}

#[test]
fn onset_where_the_damping_changes_sign() {
    // C_lp0 linear in α from -0.05 at 10° to +0.05 at 50°: zero at 30° exactly.
    let alphas: Vec<f64> = (20..=40).step_by(2).map(f64::from).collect();
    let r = run(&spec(table_41([-0.05, 0.05]), &alphas, Reading::Consistent), &Silent).unwrap();
    let s = &r.series[0];
    let onset = s.onset_alpha().expect("an onset");
    // Brent to 1e-10 rad on a linear indicator.
    assert!(
        (onset.alpha - 30f64.to_radians()).abs() < 1e-9,
        "{}",
        onset.alpha.to_degrees()
    );
    // D_c = s C_lpβ + (Ωb/V) C_lpp < 0: supercritical, a stable cycle grows from zero.
    assert_eq!(onset.criticality, Criticality::Supercritical);
    for p in &r.points {
        if p.alpha < 30f64.to_radians() {
            assert!(p.cycle().is_none(), "no wing rock below the onset");
            assert_eq!(p.origin.as_ref().map(|o| o.origin_stable), Some(true));
        } else if p.alpha > 30f64.to_radians() {
            let cl_p0 = -0.05 + 0.1 * (p.alpha.to_degrees() - 10.0) / 40.0;
            let (a, _) = eq9(p.alpha, cl_p0);
            assert_relative_eq!(p.cycle().unwrap().amplitude, a, max_relative = 1e-9);
            assert_eq!(p.origin.as_ref().map(|o| o.origin_stable), Some(false));
        }
    }
    assert_eq!(s.wing_rock_range.map(|r| r.0.to_degrees().round()), Some(32.0));
}

#[test]
fn same_result_whatever_the_thread_count() {
    let alphas: Vec<f64> = (15..=45).step_by(3).map(f64::from).collect();
    let mut sp = spec(table_41([-0.02, 0.06]), &alphas, Reading::Paper);
    sp.options.details = DetailSelection::AtMaxAmplitude;
    sp.options.detail.history_points = 200;
    let one = without_timing(in_pool(1, || run(&sp, &Silent).unwrap()));
    let two = without_timing(in_pool(2, || run(&sp, &Silent).unwrap()));
    assert_eq!(one, two);
    assert_eq!(one.details.len(), 1);
}

#[derive(Default)]
struct Count {
    total: AtomicU64,
    done: AtomicU64,
    finished: AtomicU64,
}

impl Progress for Count {
    fn set_total(&self, total: u64) {
        self.total.store(total, Ordering::SeqCst);
    }
    fn advance(&self, n: u64) {
        self.done.fetch_add(n, Ordering::SeqCst);
    }
    fn finish(&self) {
        self.finished.fetch_add(1, Ordering::SeqCst);
    }
}

#[test]
fn progress_counts_every_unit() {
    let mut sp = spec(table_41([0.05, 0.05]), &[20.0, 30.0, 40.0], Reading::Consistent);
    sp.options.details = DetailSelection::Alphas(deg(&[30.0]));
    let c = Count::default();
    let r = run(&sp, &c).unwrap();
    // 3 points + 1 series + 1 detail.
    assert_eq!(c.total.load(Ordering::SeqCst), 5);
    assert_eq!(c.done.load(Ordering::SeqCst), 5);
    assert_eq!(c.finished.load(Ordering::SeqCst), 1);
    assert_eq!(r.details.len(), 1);
}

#[test]
fn cycle_detail_loops_and_ellipse() {
    let mut sp = spec(table_41([0.05, 0.05]), &[30.0], Reading::Consistent);
    sp.options.details = DetailSelection::AtMaxAmplitude;
    let r = run(&sp, &Silent).unwrap();
    let d = &r.details[0];
    let (a, omega) = eq9(30f64.to_radians(), 0.05);
    // docs/theory.md §5.8: the net work vanishes at the Eq. 9 amplitude (quadrature exact to rounding).
    let scale: f64 = d.theory_loop.cl.iter().fold(0.0_f64, |m, c| m.max(c.abs())) * a;
    assert!(
        d.theory_loop.net_work.abs() < 1e-12 * scale,
        "{}",
        d.theory_loop.net_work
    );
    // The simulated cycle (ε = L_p0/Ω ≈ 0.02) is Eq. 9 to 0.05 % (docs/theory.md §4.1 table).
    assert!((d.simulation.amplitude_first_harmonic / a - 1.0).abs() < 5e-4);
    let sim = d.simulated_loop.as_ref().expect("a full simulated cycle");
    // A periodic orbit does no net work; the trapezoidal sum over 200 samples per period errs by
    // O((2π/200)²) ≈ 1e-3 of the work of one lobe, itself below the loop's |C_l|max·A.
    assert!(sim.net_work.abs() < 2e-3 * scale, "{} vs {scale}", sim.net_work);
    assert_relative_eq!(d.ellipse.phi, a / 2.0, max_relative = 1e-12);
    assert_relative_eq!(d.ellipse.phi_dot, omega * a / 2.0, max_relative = 1e-10);
    assert!(d.history.time.len() <= 12_000 && d.history.time.len() > 100);
    assert_eq!(d.last_cycles.time.len(), 401);
    assert!(d.history.time.windows(2).all(|w| w[1] > w[0]));
    // The last samples end the run, and the finely sampled cycles peak near the amplitude.
    let peak = d.last_cycles.phi.iter().fold(0.0_f64, |m, p| m.max(p.abs()));
    assert!((peak / d.simulation.amplitude_peak - 1.0).abs() < 1e-3);
}

#[test]
fn three_dof_flying_wing_matches_predict() {
    // The flying wing of `reference_cases` (fixtures/flying_wing_3dof.toml) as a one-row user
    // table at α = 25°, HB1, R3: R3 returns the table's Eq. 2–3 derivatives exactly
    // (docs/theory.md §3), so every outer iteration solves the same HB1 problem and the sweep's
    // cycle is the HB1 root of the reference case itself.
    let case = reference_cases::flying_wing_76_300fps();
    let d = case.derivatives;
    let one = |x: f64| Some(vec![x]);
    let table = DerivativeTable {
        alpha: vec![case.flight.alpha_s],
        cl_beta: one(d.cl_beta),
        cl_p0: one(d.cl_p0),
        cl_pbeta: one(d.cl_pbeta),
        cl_pp: one(d.cl_pp),
        cl_r: one(d.cl_r),
        cn_beta: one(d.cn_beta),
        cn_p0: one(d.cn_p0),
        cn_pbeta: one(d.cn_pbeta),
        cn_pp: one(d.cn_pp),
        cn_r: one(d.cn_r),
        cy_beta: one(d.cy_beta),
        cy_p: one(d.cy_p),
        cy_r: one(d.cy_r),
        ..Default::default()
    };
    assert!(
        d.cl0 == 0.0 && d.cn0 == 0.0 && d.cy0 == 0.0,
        "HB1 assumes the symmetric trim"
    );
    let sp = SweepSpec {
        configurations: vec![Configuration {
            name: "flying wing".into(),
            aero: AeroSource::Polynomial {
                table,
                span: case.reference.span,
                area: case.reference.area,
            },
            mass: case.mass,
        }],
        flights: vec![FlightPoint {
            name: "V = 300 ft/s".into(),
            speed: case.flight.speed,
            density: case.flight.density,
            gravity: case.flight.gravity,
            pitch: Pitch::FlightPath {
                gamma: case.flight.theta - case.flight.alpha_s,
            },
        }],
        alphas: vec![case.flight.alpha_s],
        options: SweepOptions {
            outer: OuterIterationOptions {
                dof: Dof::Three,
                method: Method::HarmonicBalance,
                reading: Reading::Consistent,
                beta_update: wingrock_solver::BetaUpdate::ModeRatio,
                ..Default::default()
            },
            details: DetailSelection::AtMaxAmplitude,
            ..Default::default()
        },
    };
    let r = run(&sp, &Silent).unwrap();
    let c = r.points[0].cycle().expect("a 3-DOF cycle");

    // The expected cycle: HB1 solved in this test from the equations of docs/theory.md §2.5 and
    // the nomenclature (first_harmonic.rs), by Newton from the paper's in-phase guess, not from
    // the sweep's answer; it must be a root (scaled residual at rounding level).
    let (x, res) = first_harmonic::hb1_by_hand(&case, first_harmonic::in_phase_start(&case, 0.5));
    assert!(
        res < 1e-12,
        "independent HB1 did not converge: residual {res}, x = {x:?}"
    );
    // Tolerance: the solver's Newton stops at a scaled residual of 1e-12, and the R3
    // derivatives carry the recipe's rounding, 16 ε_mach/h ≈ 4e-11 absolute with h = 1e-4, i.e.
    // ≈ 2e-9 relative on C_lp0 = 0.02. The amplitude is set by the small net damping, whose
    // relative error it inherits (A ∝ the net damping over the nonlinear one, Eq. 19): a few
    // 1e-9. 1e-7 leaves a margin of more than 10; ω is not set by the damping and is tighter.
    assert_relative_eq!(c.amplitude, x[1], max_relative = 1e-7);
    assert_relative_eq!(c.omega, x[0], max_relative = 1e-8);
    assert_relative_eq!(c.g, x[2].hypot(x[3]), max_relative = 1e-7);
    assert_relative_eq!(c.h, x[4].hypot(x[5]), max_relative = 1e-7);

    let d = &r.details[0];
    // HB1 matches the 3-DOF simulation to 1 % in amplitude (docs/theory.md §4.2).
    assert!((d.simulation.amplitude_first_harmonic / c.amplitude - 1.0).abs() < 0.01);
    assert!(d.simulated_loop.is_some());
}

#[test]
fn potential_lattice_runs_and_shares_one_model() {
    let wing = Wing::delta(80f64.to_radians(), 1.0).unwrap();
    let geometry = Geometry::new(
        wing,
        None,
        MomentReference::new(0.6, 0.0, 0.0).unwrap(),
        ReferenceOverrides::default(),
    )
    .unwrap();
    let sp = SweepSpec {
        configurations: vec![Configuration {
            name: "delta80 lattice".into(),
            aero: AeroSource::PotentialLattice {
                geometry,
                lattice: LatticeSpec::new(6, 4, Spacing::Uniform),
                solver: SolverOptions::default(),
            },
            mass: mass_1dof(),
        }],
        flights: vec![flight()],
        alphas: deg(&[15.0, 25.0, 35.0]),
        options: SweepOptions::default(),
    };
    let r = run(&sp, &Silent).unwrap();
    assert_relative_eq!(
        r.configurations[0].reference_span,
        2.0 * 10f64.to_radians().tan(),
        max_relative = 1e-12
    );
    for p in &r.points {
        // Potential flow damps roll (C_lp < 0) and restores (C_lβ < 0) at every α.
        let linear = p.linear.as_ref().unwrap();
        assert!(linear.cl_p < 0.0 && linear.cl_beta < 0.0, "{linear:?}");
        assert_eq!(p.origin.as_ref().map(|o| o.origin_stable), Some(true));
        assert!(p.cycle().is_none(), "no wing rock from potential flow");
    }
    let json = serde_json::to_string(&r).unwrap();
    assert!(!json.contains("NaN"));
}

#[test]
fn bad_specs_are_errors() {
    let good = spec(table_41([0.05, 0.05]), &[30.0], Reading::Paper);
    let mut s = good.clone();
    s.alphas.clear();
    assert!(matches!(
        run(&s, &Silent),
        Err(SweepError::InvalidInput {
            field: "sweep.alpha",
            ..
        })
    ));
    let mut s = good.clone();
    s.alphas = vec![0.0];
    assert!(matches!(run(&s, &Silent), Err(SweepError::InvalidInput { .. })));
    let mut s = good.clone();
    s.alphas = vec![f64::NAN];
    assert!(run(&s, &Silent).is_err());
    let mut s = good.clone();
    s.configurations[0].mass.ixx = 0.0;
    let e = run(&s, &Silent).unwrap_err().to_string();
    assert!(e.contains("Ixx") || e.contains("ixx"), "{e}");
    let mut s = good.clone();
    s.flights[0].speed = -1.0;
    assert!(run(&s, &Silent).unwrap_err().to_string().contains("speed"));
    let mut s = good.clone();
    s.alphas = deg(&[60.0]);
    // Outside the table: the aerodynamic model refuses to extrapolate. Issue 13: that is a row
    // with its reason (the other points would still be computed), not the end of the sweep.
    let r = run(&s, &Silent).unwrap();
    let e = r.points[0].error.as_deref().unwrap_or_default();
    assert_eq!(r.points[0].status(), "error");
    assert!(e.contains("alpha") && e.contains("1.047"), "{e}");
    assert_eq!(r.series[0].counts.failed, 1);
    let mut s = good;
    s.options.details = DetailSelection::Alphas(deg(&[31.0]));
    assert!(run(&s, &Silent).is_err());
}

#[test]
fn shards_merged_equal_the_single_run() {
    // a table whose damping changes sign (an onset to search) and a detail at the largest
    // amplitude: every kind of task in play; 3 shards of 12 points and 1 onset search
    let mut s = spec(
        table_41([-0.05, 0.05]),
        &[15.0, 18.0, 21.0, 24.0, 27.0, 30.0, 33.0, 36.0, 39.0, 42.0, 45.0, 48.0],
        Reading::Consistent,
    );
    s.options.details = DetailSelection::AtMaxAmplitude;
    let single = run(&s, &Silent).unwrap();
    for n in [1usize, 3, 20] {
        let shards: Vec<_> = (1..=n)
            .map(|k| wingrock_sweep::run_shard(&s, wingrock_sweep::Shard::new(k, n).unwrap(), &Silent).unwrap())
            .collect();
        // each task in exactly one shard
        let owned: usize = shards.iter().map(|r| r.points.len() + r.onsets.len()).sum();
        assert_eq!(owned, 12 + 1);
        let mut merged = wingrock_sweep::merge(&s, shards, &Silent).unwrap();
        // timings are wall clock, not results
        merged.timing = single.timing;
        assert_eq!(merged, single, "{n} shards");
    }
    // an incomplete set is an error naming the missing shard
    let one = wingrock_sweep::run_shard(&s, wingrock_sweep::Shard::new(2, 3).unwrap(), &Silent).unwrap();
    let e = wingrock_sweep::merge(&s, vec![one], &Silent).unwrap_err();
    assert!(e.to_string().contains("shard 1/3 is missing"), "{e}");
    assert!(wingrock_sweep::Shard::new(0, 3).is_err() && wingrock_sweep::Shard::new(4, 3).is_err());
}
