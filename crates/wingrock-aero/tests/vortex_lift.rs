//! The vortex-lift model: exact properties (vortex lift off is the potential solution,
//! symmetric states have no lateral loads, C_l odd in β and p̄, the suction adds up to C_X), the
//! finite-difference recipe on the nonlinear oracle, and the C_L(α) regression against
//! Polhamus' measured points.

use crate::support::{delta, delta_ar, fixture};
use proptest::prelude::*;
use std::sync::OnceLock;
use wingrock_aero::average_conditions::{Reading, RecipeOptions, average_derivatives};
use wingrock_aero::{
    FlightState, Geometry, LatticeSpec, MomentReference, NonlinearOptions, ReferenceOverrides, SolverOptions, Spacing,
    VortexLatticeOracle, Wing,
};

fn build(g: Geometry, ns: usize, nc: usize) -> VortexLatticeOracle {
    let spec = LatticeSpec::new(ns, nc, Spacing::Uniform).with_spacing(Spacing::Uniform, Spacing::Cosine);
    VortexLatticeOracle::from_geometry(g, &spec, &SolverOptions::default(), NonlinearOptions::default())
        .expect("oracle builds")
}

/// The 80° delta (moment reference 0.6 c_r) at 10 × 6, shared by the property tests.
fn delta80() -> &'static VortexLatticeOracle {
    static O: OnceLock<VortexLatticeOracle> = OnceLock::new();
    O.get_or_init(|| build(delta(80.0, 0.6), 10, 6))
}

/// A cropped 70° delta (taper 0.3): a side edge for the side-edge terms.
fn cropped() -> &'static VortexLatticeOracle {
    static O: OnceLock<VortexLatticeOracle> = OnceLock::new();
    O.get_or_init(|| {
        let g = Geometry::new(
            Wing::cropped_delta(70f64.to_radians(), 1.0, 0.3).unwrap(),
            None,
            MomentReference::new(0.55, 0.0, 0.0).unwrap(),
            ReferenceOverrides::default(),
        )
        .unwrap();
        build(g, 8, 5)
    })
}

fn oracles() -> [&'static VortexLatticeOracle; 2] {
    [delta80(), cropped()]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// With `vortex_lift = false` the loads are those of the potential model bit for bit: the
    /// increment is never added.
    #[test]
    fn vortex_lift_off_is_the_potential_solution(which in 0usize..2, alpha in -0.6..0.8f64, beta in -0.3..0.3f64,
                                                  p in -0.1..0.1f64, r in -0.1..0.1f64) {
        let o = oracles()[which];
        let off = o.with_options(NonlinearOptions { vortex_lift: false, ..NonlinearOptions::default() }).unwrap();
        let s = FlightState::new(alpha, beta, p, 0.0, r).unwrap();
        prop_assert_eq!(off.evaluate(&s).loads, o.model().loads(&s));
        let pot = o.with_options(NonlinearOptions::potential()).unwrap();
        prop_assert_eq!(pot.evaluate(&s).loads, o.model().loads(&s));
    }

    /// At β = p̄ = r̄ = 0 the flow, the suction, breakdown and the vortex lift are mirror
    /// symmetric: side force, rolling and yawing moment vanish to the round-off of sums over a
    /// few hundred vortices (1e-12 of the longitudinal loads).
    #[test]
    fn symmetric_states_have_no_lateral_loads(which in 0usize..2, alpha in -0.6..0.8f64) {
        let l = oracles()[which].evaluate(&FlightState::steady(alpha, 0.0).unwrap()).loads;
        let scale = [l.body.cx, l.body.cz, l.body.cm].iter().fold(1e-3f64, |m, x| m.max(x.abs()));
        for x in [l.body.cy, l.body.cl, l.body.cn] {
            prop_assert!(x.abs() <= 1e-12 * scale, "lateral load {x} at scale {scale}");
        }
    }

    /// C_l(−β) = −C_l(β) at p̄ = 0 and C_l(−p̄) = −C_l(p̄) at β = 0, with every effect on
    /// (breakdown included, α up to 46°): mirror symmetry of a symmetric wing. Round-off bound
    /// 1e-10 of max(|C_l|, 1e-3): the two states sum the same terms in mirrored order.
    #[test]
    fn rolling_moment_is_odd(which in 0usize..2, alpha in 0.0..0.8f64, beta in 0.001..0.3f64, p in 0.001..0.1f64) {
        let o = oracles()[which];
        let cl = |b: f64, q: f64| o.evaluate(&FlightState::new(alpha, b, q, 0.0, 0.0).unwrap()).loads.body.cl;
        let (a, b) = (cl(beta, 0.0), cl(-beta, 0.0));
        prop_assert!((a + b).abs() <= 1e-10 * a.abs().max(1e-3), "beta: {a} {b}");
        let (a, b) = (cl(0.0, p), cl(0.0, -p));
        prop_assert!((a + b).abs() <= 1e-10 * a.abs().max(1e-3), "pbar: {a} {b}");
    }

    /// The strip thrusts add up to the potential C_X (planar wings without fin, wake along body
    /// x): every in-plane x-force of the lattice is on a bound leg. Any state, rates included.
    /// Round-off: 1e-12 of the largest load.
    #[test]
    fn suction_integrates_to_cx(which in 0usize..2, alpha in -0.6..0.8f64, beta in -0.3..0.3f64,
                                 p in -0.1..0.1f64, r in -0.1..0.1f64) {
        let o = oracles()[which];
        let s = FlightState::new(alpha, beta, p, 0.0, r).unwrap();
        let d = o.suction().distribution(&s.weights(), 0.0);
        let ct = o.suction().thrust_coefficient(&d);
        let l = o.model().loads(&s).body;
        let scale = [l.cx, l.cz, l.cm, l.cl].iter().fold(1e-3f64, |m, x| m.max(x.abs()));
        prop_assert!((ct - l.cx).abs() <= 1e-12 * scale, "C_T {ct} vs C_X {}", l.cx);
    }
}

/// The vortex lift is Polhamus': at β = 0 without breakdown, $C_L = K_p\sin\alpha\cos^2\alpha +
/// K_v\cos\alpha\sin^2\alpha$ with the model's own constants, to round-off (the circulation of a
/// flat wing is proportional to sin α, and the removed suction takes out all of C_X).
#[test]
fn lift_follows_polhamus_law_with_the_lattice_constants() {
    let o = delta80()
        .with_options(NonlinearOptions {
            breakdown: false,
            ..NonlinearOptions::default()
        })
        .unwrap();
    let (kp, kv) = o.polhamus_constants().unwrap();
    for a in [5.0f64, 15.0, 25.0, 40.0] {
        let l = o.evaluate(&FlightState::steady(a.to_radians(), 0.0).unwrap()).loads;
        let want = wingrock_aero::polhamus_lift(kp, kv, a.to_radians());
        assert!(
            (l.stability.lift - want).abs() < 1e-12,
            "{a}: {} vs {want}",
            l.stability.lift
        );
        assert!(l.body.cx.abs() < 1e-13, "suction removed: C_X = {}", l.body.cx);
    }
}

/// Side edges: a cropped tip has a side-edge suction and so more vortex lift with side edges
/// on; a pointed tip has none (the outboard legs of its tip strip have zero length).
#[test]
fn side_edges_add_lift_on_cropped_tips_only() {
    let s = FlightState::steady(15f64.to_radians(), 0.0).unwrap();
    let no_se = |o: &VortexLatticeOracle| {
        let mut opts = NonlinearOptions::default();
        opts.geometry.side_edge = false;
        o.with_options(opts).unwrap().evaluate(&s).loads.stability.lift
    };
    let c = cropped();
    let with = c.evaluate(&s).loads.stability.lift;
    assert!(with > no_se(c) + 1e-3, "{with} vs {}", no_se(c));
    let d = delta80();
    assert!((d.evaluate(&s).loads.stability.lift - no_se(d)).abs() < 1e-14);
}

/// Breakdown: no effect below the α at which it reaches the trailing edge (40° for 80°, from the
/// table), less lift above it.
#[test]
fn breakdown_reduces_lift_above_the_trailing_edge_angle() {
    let o = delta80();
    let off = o
        .with_options(NonlinearOptions {
            breakdown: false,
            ..NonlinearOptions::default()
        })
        .unwrap();
    let lift = |m: &VortexLatticeOracle, a: f64| {
        m.evaluate(&FlightState::steady(a.to_radians(), 0.0).unwrap())
            .loads
            .stability
            .lift
    };
    assert_eq!(lift(o, 35.0), lift(&off, 35.0));
    assert!(lift(o, 45.0) < lift(&off, 45.0) - 0.05);
}

/// The docs/theory.md §3 recipe runs on the nonlinear oracle in both readings; the two share C_lβ and
/// C_lpp (they differ only in C_lp0, C_lpβ), and every number is finite.
#[test]
fn the_recipe_runs_on_the_vortex_lattice_oracle() {
    let o = delta80();
    let (alpha, beta, pbar) = (30f64.to_radians(), 8f64.to_radians(), 0.015);
    let r1 = average_derivatives(o, alpha, beta, pbar, &RecipeOptions::default()).unwrap();
    let r3 = average_derivatives(
        o,
        alpha,
        beta,
        pbar,
        &RecipeOptions {
            reading: Reading::Consistent,
            ..RecipeOptions::default()
        },
    )
    .unwrap();
    assert_eq!(r1.cl_beta, r3.cl_beta);
    assert_eq!(r1.cl_pp, r3.cl_pp);
    for x in [r1.cl_p0, r1.cl_pbeta, r3.cl_p0, r3.cl_pbeta, r1.cn_p0, r1.cy_p] {
        assert!(x.is_finite());
    }
    // below breakdown the vortex lift damps the roll (the finding of docs/validation/vortex-lift.md)
    assert!(r3.cl_p0 < 0.0 && r1.cl_beta < 0.0, "{r3:?}");
    assert_eq!(r1.oracle_calls, 8);
    assert_eq!(r3.oracle_calls, 9);
}

/// Regression of C_L(α) for the A = 1 delta against the measured points of Polhamus, NASA TN
/// D-3767 Fig. 12 (fixtures/polhamus_tnd3767_fig12_cl_vs_alpha.csv), α ≤ 20°.
///
/// Tolerance 0.03, the accuracy goal set for the vortex-lift model. Measured: largest error 0.0264 at 40 × 24
/// (docs/validation/vortex-lift.md) and 0.0294 at the 20 × 12 lattice used here; the model is
/// above the data from α ≈ 12° on, and coarsening the lattice raises C_L (by 0.004 at 18.5°
/// from 40 × 24 to 20 × 12), so the bound holds for every lattice at least as fine as this one.
/// The data themselves carry about 0.01 of digitisation error (fixtures/README.md).
#[test]
fn lift_regression_against_tn_d3767_fig12() {
    let text = std::fs::read_to_string(fixture("polhamus_tnd3767_fig12_cl_vs_alpha.csv")).unwrap();
    let o = build(delta_ar(1.0), 20, 12);
    let mut worst = 0.0f64;
    let mut count = 0;
    for line in text.lines().filter(|l| l.starts_with("1.0,")) {
        let f: Vec<f64> = line.split(',').take(3).map(|x| x.parse().unwrap()).collect();
        if f[1] > 20.0 {
            continue;
        }
        let cl = o
            .evaluate(&FlightState::steady(f[1].to_radians(), 0.0).unwrap())
            .loads
            .stability
            .lift;
        worst = worst.max((cl - f[2]).abs());
        count += 1;
    }
    assert_eq!(count, 13);
    assert!(worst <= 0.03, "largest C_L error {worst}");
}
