//! Polhamus' leading-edge-suction analogy, station by station and side by side.
//!
//! E. C. Polhamus, "A concept of the vortex lift of sharp-edge delta wings based on a
//! leading-edge-suction analogy", NASA TN D-3767, 1966: with the flow separated at a sharp
//! leading edge, the potential-flow leading-edge suction is lost, and a force of the same size
//! acts normal to the surface instead (the vortex lift). For a flat delta this gives
//!
//! $$C_L = K_p\sin\alpha\cos^2\alpha + K_v\cos\alpha\sin^2\alpha,\qquad
//!   K_v = \frac{C_S}{\sin^2\alpha},\quad K_p = \frac{C_{N,p}}{\sin\alpha\cos\alpha}.$$
//!
//! Here, following Lamar's lattice form of the analogy (NASA TN D-7921), per leading-edge station
//! $j$ of [`crate::suction`]:
//!
//! * the potential suction vector $S_j\hat n_{le}$ (in the wing plane, normal to the leading
//!   edge, forward and outboard) is removed at the leading-edge point $P_j = (x_{le}(y_j), y_j, 0)$;
//! * the vortex normal force $N_j = r_j\,|S_j|$ is added along the wing normal, on the side of the
//!   strip's lift, at $Q_j = (x_{le}(y_j),\ \eta\,y_j + \Delta y_j,\ 0)$, where $r_j \in [0, 1]$ is the
//!   part of the strip's leading edge ahead of vortex breakdown ([`crate::breakdown`]; 1 without
//!   breakdown);
//! * **location**: $\eta = 1$ puts the force at the leading edge, Lamar's choice; $\eta < 1$ moves it
//!   inboard toward the vortex core. The chordwise position is the leading-edge station in both
//!   cases (the suction of a station feeds the vortex at that station);
//! * **core sidewash** (optional): a body-axis roll rate $p$ moves the air at the height $h$ of the
//!   vortex cores sideways relative to the surface, by $-p h$ (body $y$). If the cores follow that
//!   flow, they drift by $\Delta y(x) = -\frac{2\bar p}{b}\int_{apex}^{x} h\,dx'$ with
//!   $h = \zeta\,s(x')$, $s$ the local semispan. Both cores move the same way, so the moment arm of
//!   the vortex lift changes, and with it the rolling moment, an effect of the roll rate on the
//!   vortex positions that the potential lattice cannot give. ζ is an input (no
//!   default): measured core heights of slender deltas are of order 0.2–0.4 of the local semispan
//!   (e.g. the flow surveys reviewed by Nelson & Pelletier, Prog. Aerospace Sci. 39, 2003); the
//!   findings report the sensitivity to it.
//! * **side edges** (Lamar, NASA TR R-428, 1974): the side-edge suction of [`crate::suction`] is
//!   removed and rotated normal to the surface at each side-edge element. The **augmented vortex
//!   lift** (Lamar & Gloss, TN D-7921) models the leading-edge vortex that passes over the side edge
//!   on its way downstream: the suction per unit length at the tipmost leading-edge station, times
//!   the length of the side edge, acting at the middle of the side edge. This length rule is our
//!   reading of Lamar's term.
//!
//! Switching the vortex lift off returns the potential loads unchanged (the increment is never
//! added). Dimensional loads in geometry axes, $\rho = V = 1$, about the moment reference.

use crate::suction::{Side, SuctionDistribution, SuctionModel};
use serde::Serialize;

/// Where and how the vortex lift acts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VortexLiftGeometry {
    /// η: the vortex lift of a station acts at $\eta\,y_j$ (1 = at the leading edge, Lamar).
    pub span_fraction: f64,
    /// ζ = h/s, the core height over the local semispan, for the core-sidewash drift (`None`: no drift).
    pub core_height_ratio: Option<f64>,
    /// Include the side-edge suction and Lamar's augmented vortex lift.
    pub side_edge: bool,
}

impl Default for VortexLiftGeometry {
    fn default() -> Self {
        Self {
            span_fraction: 1.0,
            core_height_ratio: None,
            side_edge: true,
        }
    }
}

/// The vortex-lift increment of one state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VortexLiftIncrement {
    /// Force and moment to add to the potential loads, geometry axes, $\rho = V = 1$.
    pub loads: [f64; 6],
    /// Vortex normal-force coefficient of the right and left wing (leading edges and side edges).
    pub normal_force: [f64; 2],
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn add_force(loads: &mut [f64; 6], at: [f64; 3], reference: [f64; 3], f: [f64; 3]) {
    let arm = [at[0] - reference[0], at[1] - reference[1], at[2] - reference[2]];
    let m = cross(arm, f);
    for q in 0..3 {
        loads[q] += f[q];
        loads[3 + q] += m[q];
    }
}

/// The vortex-lift increment (module docs) of a suction distribution.
///
/// `retained` gives $r_j$ per leading-edge station and `retained_side_edge` per side-edge element
/// (fractions ahead of breakdown); `pbar` drives the core drift; `span` is the reference span $b$
/// and `reference` the moment reference point (geometry axes).
#[allow(clippy::too_many_arguments)]
pub fn increment(
    model: &SuctionModel,
    d: &SuctionDistribution,
    retained: &[f64],
    retained_side_edge: &[f64],
    pbar: f64,
    span: f64,
    area: f64,
    reference: [f64; 3],
    geometry: &VortexLiftGeometry,
) -> VortexLiftIncrement {
    let mut loads = [0.0; 6];
    let mut normal = [0.0; 2];
    let side_index = |s: Side| usize::from(s == Side::Left);
    let drift_per_integral = geometry.core_height_ratio.map_or(0.0, |z| -2.0 * pbar * z / span);
    // tipmost station of each side: suction per unit leading-edge length for the augmented term
    let mut tip: [Option<(f64, f64, f64)>; 2] = [None, None];
    for (j, st) in model.stations().iter().enumerate() {
        let (sl, cl) = st.sweep.sin_cos();
        let s = d.suction[j];
        let p = [st.x_le, st.y, 0.0];
        // the potential suction, forward and outboard, is lost
        add_force(&mut loads, p, reference, [s * cl, -st.side.sign() * s * sl, 0.0]);
        let n = retained[j] * s.abs() * d.lift_sign[j];
        let q = [
            st.x_le,
            geometry.span_fraction * st.y + drift_per_integral * st.semispan_integral,
            0.0,
        ];
        add_force(&mut loads, q, reference, [0.0, 0.0, n]);
        normal[side_index(st.side)] += n;
        let k = side_index(st.side);
        if tip[k].is_none_or(|(y, _, _)| st.y.abs() > y) {
            tip[k] = Some((st.y.abs(), s.abs() / st.length.max(f64::MIN_POSITIVE), d.lift_sign[j]));
        }
    }
    if geometry.side_edge {
        let mut extent: [Option<(f64, f64, f64, f64)>; 2] = [None, None];
        for (e, el) in model.side_edges().iter().enumerate() {
            let f = d.side_edge[e];
            add_force(&mut loads, el.midpoint, reference, [0.0, -el.side.sign() * f, 0.0]);
            let n = retained_side_edge[e] * f.abs() * d.side_edge_sign[e];
            add_force(&mut loads, el.midpoint, reference, [0.0, 0.0, n]);
            normal[side_index(el.side)] += n;
            let k = side_index(el.side);
            let r = retained_side_edge[e];
            extent[k] = Some(match extent[k] {
                None => (el.x_range[0], el.x_range[1], el.midpoint[1], r),
                Some((a, b, y, rr)) => (a.min(el.x_range[0]), b.max(el.x_range[1]), y, rr.min(r)),
            });
        }
        for k in 0..2 {
            if let (Some((x0, x1, y, r)), Some((_, per_length, sign))) = (extent[k], tip[k]) {
                let n = r * per_length * (x1 - x0) * sign;
                add_force(&mut loads, [0.5 * (x0 + x1), y, 0.0], reference, [0.0, 0.0, n]);
                normal[k] += n;
            }
        }
    }
    let q = 0.5 * area;
    VortexLiftIncrement {
        loads,
        normal_force: normal.map(|n| n / q),
    }
}

/// Polhamus' lift law, $C_L = K_p\sin\alpha\cos^2\alpha + K_v\cos\alpha\sin^2\alpha$ (TN D-3767, Eq. 8), α in rad.
pub fn polhamus_lift(kp: f64, kv: f64, alpha: f64) -> f64 {
    let (s, c) = alpha.sin_cos();
    kp * s * c * c + kv * c * s * s
}

/// The fraction of the segment $[x_0, x_1]$ ahead of $x_{bd}$, plus `after` times the rest:
/// continuous in $x_{bd}$, so the loads stay continuous in α, β and $\bar p$.
pub fn retained_fraction(x0: f64, x1: f64, x_breakdown: f64, after: f64) -> f64 {
    let (a, b) = (x0.min(x1), x0.max(x1));
    let ahead = if b - a <= f64::MIN_POSITIVE {
        if x_breakdown >= a { 1.0 } else { 0.0 }
    } else {
        ((x_breakdown - a) / (b - a)).clamp(0.0, 1.0)
    };
    ahead + after * (1.0 - ahead)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polhamus_law_and_retained_fraction() {
        // small α: C_L = K_p α + K_v α² + O(α³); the vortex term is 3.1e-12 here
        let a = 1e-6;
        assert!((polhamus_lift(1.3, 3.1, a) - (1.3 * a + 3.1 * a * a)).abs() < 1e-17);
        assert_eq!(retained_fraction(0.0, 1.0, 2.0, 0.0), 1.0);
        assert_eq!(retained_fraction(0.0, 1.0, 0.25, 0.0), 0.25);
        assert_eq!(retained_fraction(0.0, 1.0, -1.0, 0.5), 0.5);
    }
}
