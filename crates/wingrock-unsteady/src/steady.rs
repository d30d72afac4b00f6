//! The steady ring-lattice solve with a flat wake: the attached-flow reference of the unsteady
//! run's steady limit.
//!
//! The trailing-edge rings are closed by a steady wake of semi-infinite vortex lines along a
//! chosen direction $\hat d$ from the closure nodes (their cross segment cancelled), i.e. every
//! column of rings ends in a horseshoe. With $\hat d = \hat x$ this is exactly the horseshoe
//! lattice of `wingrock-aero`; with $\hat d$ along the freestream it is the usual "wake along the
//! flow" variant. Loads are Kutta–Joukowski with the full local velocity ([`crate::loads`]).

use crate::biot_savart::{SegmentSet, SemiInfiniteSet};
use crate::error::UnsteadyError;
use crate::loads::{Coefficients, coefficients};
use crate::motion::body_freestream;
use crate::ring_lattice::{RingLattice, cross, dot, segment_gamma, sub};
use faer::Mat;
use faer::linalg::solvers::Solve;
use wingrock_aero::kernels::{segment_velocity, semi_infinite_velocity};

/// Steady solution: circulations and coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadySolution {
    /// Ring circulations, ring $(i,j)$ at `i * n_cols + j` ($\rho = V = c_r = 1$).
    pub gamma: Vec<f64>,
    /// Coefficients.
    pub coefficients: Coefficients,
}

/// Solve the steady attached flow at `alpha`, `beta` (rad) with the wake along `wake_dir`
/// (geometry axes; normalised here).
pub fn steady_solve(
    lattice: &RingLattice,
    alpha: f64,
    beta: f64,
    wake_dir: [f64; 3],
) -> Result<SteadySolution, UnsteadyError> {
    let dn = dot(wake_dir, wake_dir).sqrt();
    if !(dn.is_finite() && dn > 0.0) {
        return Err(UnsteadyError::InvalidInput {
            field: "wake_dir",
            value: dn,
            expected: "a non-zero finite direction",
        });
    }
    let d = [wake_dir[0] / dn, wake_dir[1] / dn, wake_dir[2] / dn];
    let n = lattice.len();
    let (nr, nc) = lattice.shape();
    let nodes = &lattice.nodes;
    // the ring plus, for trailing-edge rings, the cancelling cross segment and the two lines
    let unit_velocity = |r: usize, p: [f64; 3]| -> [f64; 3] {
        let q = lattice.ring_nodes(r);
        let guard = lattice.guard[r % nc];
        let mut v = [0.0; 3];
        for k in 0..4 {
            let s = segment_velocity(p, nodes[q[k]], nodes[q[(k + 1) % 4]], guard);
            v = [v[0] + s[0], v[1] + s[1], v[2] + s[2]];
        }
        if r / nc == nr - 1 {
            let j = r % nc;
            let (a, b) = (nodes[lattice.node(nr, j)], nodes[lattice.node(nr, j + 1)]);
            let s = segment_velocity(p, a, b, guard);
            let lb = semi_infinite_velocity(p, b, d, guard);
            let la = semi_infinite_velocity(p, a, d, guard);
            v = [
                v[0] + s[0] + lb[0] - la[0],
                v[1] + s[1] + lb[1] - la[1],
                v[2] + s[2] + lb[2] - la[2],
            ];
        }
        v
    };
    let aic = Mat::<f64>::from_fn(n, n, |c, r| {
        dot(unit_velocity(r, lattice.control[c]), lattice.normal[c])
    });
    let vb = body_freestream(alpha, 0.0, beta);
    let b = Mat::<f64>::from_fn(n, 1, |c, _| -dot(vb, lattice.normal[c]));
    let x = aic.partial_piv_lu().solve(&b);
    let gamma: Vec<f64> = (0..n).map(|i| x[(i, 0)]).collect();
    // the vortex system with its wake, for the local velocity at each segment midpoint
    let segments = lattice.segments();
    let guard = lattice.guard.iter().copied().fold(f64::INFINITY, f64::min);
    let mut set = SegmentSet::new(guard);
    let mut lines = SemiInfiniteSet::new(guard);
    let mut net = Vec::with_capacity(segments.len());
    for (s, seg) in segments.iter().enumerate() {
        let mut g = segment_gamma(seg, &gamma);
        if s >= nr * nc && s < (nr + 1) * nc {
            // closure row: the wake's cross segment cancels the rings' trailing segment
            g += gamma[lattice.ring(nr - 1, s - nr * nc)];
        }
        net.push(g);
        set.push(nodes[seg.a], nodes[seg.b], g);
    }
    for j in 0..=nc {
        let gl = if j > 0 { gamma[lattice.ring(nr - 1, j - 1)] } else { 0.0 };
        let gr = if j < nc { gamma[lattice.ring(nr - 1, j)] } else { 0.0 };
        lines.push(nodes[lattice.node(nr, j)], d, gl - gr);
    }
    let r0 = lattice.moment_ref;
    let mut f = [0.0; 3];
    let mut m = [0.0; 3];
    for (s, seg) in segments.iter().enumerate() {
        if net[s] == 0.0 {
            continue;
        }
        let (mid, l) = lattice.loaded_part(seg);
        let u = set.velocity_at(mid);
        let w = lines.velocity_at(mid);
        let v = [vb[0] + u[0] + w[0], vb[1] + u[1] + w[1], vb[2] + u[2] + w[2]];
        let fs = cross(v, l);
        let fs = [net[s] * fs[0], net[s] * fs[1], net[s] * fs[2]];
        let ms = cross(sub(mid, r0), fs);
        for k in 0..3 {
            f[k] += fs[k];
            m[k] += ms[k];
        }
    }
    let (s_ref, b_ref, c_ref) = lattice.reference();
    Ok(SteadySolution {
        gamma,
        coefficients: coefficients(f, m, alpha, 0.0, s_ref, b_ref, c_ref),
    })
}
