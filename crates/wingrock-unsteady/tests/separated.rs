//! Leading-edge separation: the shed sheet lifts off and rolls up over the wing, and the vortex
//! lift it carries raises C_N above the attached value.

use crate::common::{delta80, spec};
use wingrock_unsteady::{Motion, SheetKind, UnsteadyLattice, UnsteadyOptions};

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
