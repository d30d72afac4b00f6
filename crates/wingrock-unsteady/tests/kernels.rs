//! The struct-of-arrays Biot–Savart sums against the pure kernels of `wingrock-aero`.

use proptest::prelude::*;
use wingrock_aero::kernels::{segment_velocity, semi_infinite_velocity};
use wingrock_unsteady::biot_savart::{SegmentSet, SemiInfiniteSet};

fn close(a: [f64; 3], b: [f64; 3], rel: f64) -> bool {
    let n = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
    let d = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
    d <= rel * n + 1e-300
}

fn dist_to_line(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let r = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
    let c = [
        d[1] * r[2] - d[2] * r[1],
        d[2] * r[0] - d[0] * r[2],
        d[0] * r[1] - d[1] * r[0],
    ];
    (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt() / (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

fn v3() -> impl Strategy<Value = [f64; 3]> {
    [-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64]
}

proptest! {
    /// Without a core the sum is the Katz–Plotkin segment formula: the same arithmetic as the
    /// aero kernel in another order, so only round-off separates them. Points at least 1e-3 from
    /// the line keep the condition number of the formula below about 1e4, hence 1e-11.
    #[test]
    fn bare_segment_matches_the_aero_kernel(a in v3(), b in v3(), p in v3(), g in -3.0..3.0f64) {
        prop_assume!(dist_to_line(p, a, b) > 1e-3);
        let mut set = SegmentSet::new(0.0);
        set.push(a, b, g);
        let v = set.velocity_at(p);
        let k = segment_velocity(p, a, b, 0.0);
        prop_assert!(close(v, [g * k[0], g * k[1], g * k[2]], 1e-11), "{v:?} vs {k:?}");
    }

    /// The semi-infinite line likewise.
    #[test]
    fn bare_line_matches_the_aero_kernel(a in v3(), d in v3(), p in v3(), g in -3.0..3.0f64) {
        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        prop_assume!(n > 0.1);
        let d = [d[0] / n, d[1] / n, d[2] / n];
        let far = [a[0] + d[0], a[1] + d[1], a[2] + d[2]];
        prop_assume!(dist_to_line(p, a, far) > 1e-3);
        let mut set = SemiInfiniteSet::new(0.0);
        set.push(a, d, g);
        let v = set.velocity_at(p);
        let k = semi_infinite_velocity(p, a, d, 0.0);
        prop_assert!(close(v, [g * k[0], g * k[1], g * k[2]], 1e-11));
    }

    /// The Vatistas n = 2 core scales the bare kernel by exactly $1/\sqrt{1+(r_c/h)^4}$ for any
    /// segment and point ($h$ the distance from the line), which is its definition.
    #[test]
    fn core_scales_by_the_vatistas_factor(a in v3(), b in v3(), p in v3(), rc in 1e-3..0.5f64) {
        let h = dist_to_line(p, a, b);
        prop_assume!(h > 1e-3);
        let mut bare = SegmentSet::new(0.0);
        let mut cored = SegmentSet::new(rc);
        bare.push(a, b, 1.0);
        cored.push(a, b, 1.0);
        let (v0, v1) = (bare.velocity_at(p), cored.velocity_at(p));
        let f = 1.0 / (1.0 + (rc / h).powi(4)).sqrt();
        prop_assert!(close(v1, [f * v0[0], f * v0[1], f * v0[2]], 1e-10));
    }
}

/// On the line, and at an end point, the sum is exactly zero with or without a core (never NaN).
#[test]
fn on_the_line_is_zero_and_finite() {
    for rc in [0.0, 0.1] {
        let mut set = SegmentSet::new(rc);
        set.push([0.0; 3], [1.0, 0.0, 0.0], 1.0);
        for p in [[0.5, 0.0, 0.0], [0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]] {
            assert_eq!(set.velocity_at(p), [0.0; 3]);
        }
    }
}

/// A closed square ring at its centre: $|v| = 2\sqrt2\,\Gamma/\pi a$ for side $a$ (four segments,
/// each $\Gamma\sqrt2/(4\pi\cdot a/2)$), the Biot–Savart textbook result.
#[test]
fn square_ring_centre() {
    let a = 0.7;
    let q = [[0.0, 0.0, 0.0], [a, 0.0, 0.0], [a, a, 0.0], [0.0, a, 0.0]];
    let mut set = SegmentSet::new(0.0);
    for k in 0..4 {
        set.push(q[k], q[(k + 1) % 4], 1.3);
    }
    let v = set.velocity_at([0.5 * a, 0.5 * a, 0.0]);
    let expect = 2.0 * 2f64.sqrt() * 1.3 / (std::f64::consts::PI * a);
    assert!((v[2] - expect).abs() < 1e-14 * expect, "{v:?} vs {expect}");
    assert!(v[0].abs() < 1e-15 && v[1].abs() < 1e-15);
}
