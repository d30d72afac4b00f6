//! Leading-edge separation: the shed sheet lifts off and rolls up over the wing, and the vortex
//! lift it carries raises C_N above the attached value.

use crate::common::{delta80, spec};
use wingrock_unsteady::{Apex, Motion, Precision, SheetKind, UnsteadyLattice, UnsteadyOptions, WakePenetration};

#[test]
fn leading_edge_sheet_rolls_up_above_the_wing_and_adds_normal_force() {
    let g = delta80();
    let alpha = 20f64.to_radians();
    let opts = UnsteadyOptions {
        time_step: 0.125,
        wake_length: 2.0,
        ..Default::default()
    };
    let sep = UnsteadyLattice::new(&g, &spec(6), alpha, opts).unwrap();
    let att = UnsteadyLattice::new(
        &g,
        &spec(6),
        alpha,
        UnsteadyOptions {
            leading_edge_separation: false,
            ..opts
        },
    )
    .unwrap();
    let out = sep.run(&Motion::Impulsive { beta: 0.0 }, 6.0, None).unwrap();
    let cn_sep = out.history.coefficients.last().unwrap().CN;
    let cn_att = att
        .run(&Motion::Impulsive { beta: 0.0 }, 6.0, None)
        .unwrap()
        .history
        .coefficients
        .last()
        .unwrap()
        .CN;
    eprintln!("CN separated {cn_sep} attached {cn_att}");
    assert!(cn_sep > cn_att, "vortex lift: {cn_sep} vs {cn_att}");
    let le = out
        .wake
        .sheets
        .iter()
        .find(|s| s.kind == SheetKind::LeadingEdge)
        .unwrap();
    // every node of the sheet that is over the wing (x < 1) is above it
    let over: Vec<[f64; 3]> = le.rows.iter().flatten().copied().filter(|p| p[0] < 1.0).collect();
    assert!(!over.is_empty());
    let min_z = over.iter().map(|p| p[2]).fold(f64::INFINITY, f64::min);
    let max_z = over.iter().map(|p| p[2]).fold(f64::NEG_INFINITY, f64::max);
    eprintln!("LE sheet over the wing: z in [{min_z}, {max_z}]");
    assert!(max_z > 0.05, "the sheet should leave the surface: max z {max_z}");
}

/// With the leading-edge segments at the apex attached (the default), the separated flow after an
/// impulsive start becomes steady. Measured on this case (80° delta, α = 20°, 6 × 6, Δt = 0.125,
/// wake 2 c_r): C_L approaches its final value exponentially and changes by under 1e-4 relative
/// from t = 12 to t = 16, while with one sheet through the apex (`Apex::Shed`) the circulation
/// rises without bound and C_L still grows by 1.5 % over the same interval
/// (`APEX=0 SWEEP=80 N=6 DT=0.125 WL=2 A1=20 DUR=16 cargo run --release -p wingrock-unsteady
/// --example explore -- sep`). A bound of 0.5 % separates the two.
#[test]
fn separated_flow_with_an_attached_apex_becomes_steady() {
    let g = delta80();
    let alpha = 20f64.to_radians();
    let opts = UnsteadyOptions {
        time_step: 0.125,
        wake_length: 2.0,
        // double precision throughout, so that the symmetry bound below is f64 round-off
        wake_convection: Precision::Double,
        ..Default::default()
    };
    assert_eq!(opts.apex, Apex::Attached);
    let ul = UnsteadyLattice::new(&g, &spec(6), alpha, opts).unwrap();
    let out = ul.run(&Motion::Impulsive { beta: 0.0 }, 16.0, None).unwrap();
    let h = &out.history;
    let at = |t: f64| {
        let i = h.time.iter().position(|&x| x >= t - 1e-9).unwrap();
        h.coefficients[i].CL
    };
    let (c12, c16) = (at(12.0), at(16.0));
    eprintln!("CL(12) {c12} CL(16) {c16}");
    assert!(
        ((c16 - c12) / c16).abs() < 5e-3,
        "not steady: CL(12) {c12} CL(16) {c16}"
    );
    // the symmetric flow carries no rolling moment: both halves shed their own sheet, built the
    // same way, so the moment is round-off of the size of C_N times machine epsilon times the
    // number of operations summed (about 1e4), i.e. below 1e-10
    let c = h.coefficients.last().unwrap();
    assert!(c.Cl.abs() < 1e-10, "C_l at zero sideslip: {}", c.Cl);
    // the conical feeding sheet: the edge ring circulation (the strength fed into each vortex so
    // far) grows from the apex to the tip along each half of the leading edge
    let (_, nc) = out.wake.bound_shape;
    let g0 = &out.wake.bound_gamma[..nc];
    for j in nc / 2..nc - 1 {
        assert!(
            g0[j + 1] > g0[j],
            "edge circulation along the right leading edge: {g0:?}"
        );
    }
    let le_sheets = out
        .wake
        .sheets
        .iter()
        .filter(|s| s.kind == SheetKind::LeadingEdge)
        .count();
    assert_eq!(le_sheets, 2, "one sheet per half of the leading edge");
}

/// One sheet through the apex bridges the wing; its circulation rises uniformly without bound
/// (the measured cause of the separated results of the `Shed` topology).
#[test]
fn a_sheet_through_the_apex_has_a_rising_circulation() {
    let g = delta80();
    let alpha = 20f64.to_radians();
    let opts = UnsteadyOptions {
        time_step: 0.125,
        wake_length: 2.0,
        apex: Apex::Shed,
        ..Default::default()
    };
    let ul = UnsteadyLattice::new(&g, &spec(6), alpha, opts).unwrap();
    let mean = |t: f64| {
        let out = ul.run(&Motion::Impulsive { beta: 0.0 }, t, None).unwrap();
        let gb = &out.wake.bound_gamma;
        gb.iter().sum::<f64>() / gb.len() as f64
    };
    let (m4, m8) = (mean(4.0), mean(8.0));
    eprintln!("mean ring circulation: t=4 {m4}, t=8 {m8}");
    // a steady flow would keep it (the attached-apex run of the test above holds 0.23 from t = 8
    // on); the rise is linear in t, so from t = 4 to 8 it grows by more than a quarter
    assert!(m8 > 1.25 * m4, "t=4 {m4}, t=8 {m8}");
}

/// Single-precision wake convection against double precision on the separated impulsive start
/// (80° delta, α = 20°, 6 × 6, Δt = 0.125, 16 c_r/V, 128 steps). The kernel's round-off bound
/// (`biot_savart` unit tests) is about 1e-6 of the velocity near the sheet; without
/// amplification a node drifts by at most t·1e-6 ≈ 2e-5 c_r, and C_L, whose sensitivity to the
/// sheet's position is of order one per c_r, by a relative 2e-5. The bound 1e-4 allows the
/// rolling-up sheet to amplify that drift 5 times. A wrong term in the single path is an
/// order-one change and fails; so would a sheet that amplifies round-off enough to make single
/// precision unfit.
#[test]
fn single_precision_convection_tracks_double() {
    let (s, d) = (
        separated_start(Precision::Single, Precision::Double),
        separated_start(Precision::Double, Precision::Double),
    );
    within_1e4(s, d);
}

/// The wake's influence at the control points and bound midpoints in single precision
/// (`wake_influence`), against double, on the same separated start. Its round-off, about 1e-6 of
/// the induced velocity (the kernel's bound), enters the normal wash of the solve and the
/// velocity of the loads; through a solve whose influence matrix is well conditioned (the
/// circulations move by the same relative order) C_L and C_l move by about 1e-6, and the wake
/// they shed carries it on as in the test above. The same 1e-4 bound, for the same reasons: a
/// wrong term (a dropped far-wake line, a missing attached row) is an order-one change.
#[test]
fn single_precision_wake_influence_tracks_double() {
    let (s, d) = (
        separated_start(Precision::Double, Precision::Single),
        separated_start(Precision::Double, Precision::Double),
    );
    assert!(s != d, "the single-precision influence was not used");
    within_1e4(s, d);
}

/// C_L and C_l of the single-precision run `s` within a relative 1e-4 of the double one `d`.
fn within_1e4(s: wingrock_unsteady::Coefficients, d: wingrock_unsteady::Coefficients) {
    let gap_cl = (s.CL / d.CL - 1.0).abs();
    let gap_roll = (s.Cl / d.Cl - 1.0).abs();
    eprintln!(
        "CL {} vs {} ({gap_cl:e}); Cl {} vs {} ({gap_roll:e})",
        s.CL, d.CL, s.Cl, d.Cl
    );
    assert!(gap_cl < 1e-4, "CL single {} vs double {}", s.CL, d.CL);
    assert!(gap_roll < 1e-4, "Cl single {} vs double {}", s.Cl, d.Cl);
}

/// The separated impulsive start of the two precision tests, with the given precisions.
fn separated_start(wake_convection: Precision, wake_influence: Precision) -> wingrock_unsteady::Coefficients {
    let g = delta80();
    let alpha = 20f64.to_radians();
    let run = || {
        let opts = UnsteadyOptions {
            time_step: 0.125,
            wake_length: 2.0,
            wake_convection,
            wake_influence,
            ..Default::default()
        };
        let ul = UnsteadyLattice::new(&g, &spec(6), alpha, opts).unwrap();
        let out = ul
            .run(
                &Motion::Impulsive {
                    beta: 5f64.to_radians(),
                },
                16.0,
                None,
            )
            .unwrap();
        *out.history.coefficients.last().unwrap()
    };
    run()
}

/// An absolute sheet core equal to the panel rule's (`core_fraction` times the mean panel size)
/// is the default run bit for bit, and half of it is a different run: the option replaces exactly
/// the core at the wake nodes, and nothing else.
#[test]
fn a_sheet_core_equal_to_the_panel_rule_is_the_default_bit_for_bit() {
    let g = delta80();
    let alpha = 20f64.to_radians();
    let run = |sheet_core: Option<f64>| {
        let opts = UnsteadyOptions {
            time_step: 0.125,
            wake_length: 2.0,
            sheet_core,
            ..Default::default()
        };
        let ul = UnsteadyLattice::new(&g, &spec(6), alpha, opts).unwrap();
        let rule = opts.core_fraction * ul.lattice().panel_size();
        assert_eq!(ul.core_radius(), sheet_core.unwrap_or(rule));
        let impulsive = Motion::Impulsive {
            beta: 5f64.to_radians(),
        };
        (
            *ul.run(&impulsive, 8.0, None)
                .unwrap()
                .history
                .coefficients
                .last()
                .unwrap(),
            rule,
        )
    };
    let (default, rule) = run(None);
    let (same, _) = run(Some(rule));
    assert_eq!(default, same);
    let (half, _) = run(Some(0.5 * rule));
    // the separated C_l at β = 5° is about 1e-2 and moves by percents with the core (docs); 1e-6
    // is far above round-off and far below that
    assert!((half.Cl - default.Cl).abs() > 1e-6, "{} {}", half.Cl, default.Cl);
}

/// Nodes through the wing between two consecutive wake snapshots, found from the snapshots'
/// geometry alone: node `j` of free row `r` at one step is node `j` of row `r + 1` at the next,
/// and its straight path crosses the wing's plane z = 0 strictly inside the bound lattice (behind
/// the first bound row, ahead of the 80° delta's trailing edge x = 1).
fn crossings_between(a: &wingrock_unsteady::WakeSnapshot, b: &wingrock_unsteady::WakeSnapshot) -> usize {
    let nc = a.bound_shape.1;
    let front = &a.bound_nodes[..=nc];
    let inside = |x: f64, y: f64| {
        front.windows(2).any(|w| {
            let (p, q) = (w[0], w[1]);
            if !(p[1] <= y && y <= q[1]) {
                return false;
            }
            let s = (y - p[1]) / (q[1] - p[1]);
            let x_front = p[0] + s * (q[0] - p[0]);
            x_front <= x && x <= 1.0
        })
    };
    let mut n = 0;
    for (sa, sb) in a.sheets.iter().zip(&b.sheets) {
        for (r, row) in sa.rows.iter().enumerate() {
            let Some(next) = sb.rows.get(r + 1) else { continue };
            for (p, q) in row.iter().zip(next) {
                if p[2] * q[2] < 0.0 {
                    let s = p[2] / (p[2] - q[2]);
                    n += usize::from(inside(p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])));
                }
            }
        }
    }
    n
}

/// A sheet core of a whole mean panel presses the separated sheet into the wing (docs/unsteady.md,
/// "Sheet core"): allowed, the nodes step through it, and the counter counts exactly the crossings
/// the snapshots show; reflected, the same attempts are counted but no node ends a step on the
/// far side of the wing.
#[test]
fn reflected_wake_nodes_never_step_through_the_wing() {
    let g = delta80();
    let run = |wake_penetration| {
        let opts = UnsteadyOptions {
            sheet_core: Some(0.0371),
            wake_penetration,
            ..Default::default()
        };
        let ul = UnsteadyLattice::new(&g, &spec(8), 20f64.to_radians(), opts).unwrap();
        let impulsive = Motion::Impulsive {
            beta: 5f64.to_radians(),
        };
        let out = ul.run_saving(&impulsive, 8.0, None, 1).unwrap();
        let seen: usize = out
            .snapshots
            .windows(2)
            .map(|w| crossings_between(&w[0].1, &w[1].1))
            .sum();
        (out.stats.wake_crossings, seen)
    };
    let (counted, seen) = run(WakePenetration::Allowed);
    eprintln!("allowed: counted {counted}, seen {seen}");
    assert!(counted > 0);
    assert_eq!(counted, seen);
    let (attempts, seen) = run(WakePenetration::Reflected);
    eprintln!("reflected: attempts {attempts}, seen {seen}");
    assert!(attempts > 0);
    assert_eq!(seen, 0);
}
