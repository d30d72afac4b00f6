//! Shared test planforms.

use wingrock_aero::{Geometry, LatticeSpec, MomentReference, ReferenceOverrides, Spacing, Wing};

/// The 80-deg flat delta, root chord 1, moment reference 0.6 c_r.
pub fn delta80() -> Geometry {
    Geometry::new(
        Wing::delta(80f64.to_radians(), 1.0).unwrap(),
        None,
        MomentReference::new(0.6, 0.0, 0.0).unwrap(),
        ReferenceOverrides::default(),
    )
    .unwrap()
}

/// A rectangle of aspect ratio 4, chord 1, moment reference at the quarter chord.
pub fn rect4() -> Geometry {
    Geometry::new(
        Wing::trapezoid_from_aspect_ratio(4.0, 1.0, 1.0, 0.0).unwrap(),
        None,
        MomentReference::new(0.25, 0.0, 0.0).unwrap(),
        ReferenceOverrides::default(),
    )
    .unwrap()
}

pub fn spec(n: usize) -> LatticeSpec {
    LatticeSpec::new(n, n, Spacing::Uniform)
}
