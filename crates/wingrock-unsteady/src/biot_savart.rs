//! Biot–Savart sums over flat struct-of-arrays sets of vortex segments: the $O(N^2)$ core of the
//! unsteady lattice, kept free of any lattice or wake bookkeeping so that it can be tested on its
//! own against the pure kernels of `wingrock_aero::kernels`.
//!
//! A segment from $\vec a$ to $\vec b$ of circulation $\Gamma$ induces at $\vec p$
//!
//! $$\vec v = \frac{\Gamma}{4\pi}\,\frac{\vec r_1\times\vec r_2}{|\vec r_1\times\vec r_2|^2 + r_c^2|\vec r_0|^2}\;
//! \vec r_0\cdot\left(\frac{\vec r_1}{|\vec r_1|}-\frac{\vec r_2}{|\vec r_2|}\right),\qquad
//! \vec r_0 = \vec b-\vec a,\ \vec r_1 = \vec p-\vec a,\ \vec r_2 = \vec p-\vec b$$
//!
//! (Katz & Plotkin, *Low-Speed Aerodynamics*, 2nd ed., 2001, Eq. 10.115) with the bare
//! denominator $|\vec r_1\times\vec r_2|^2 = h^2|\vec r_0|^2$ ($h$ the distance from the segment's
//! line) regularised as
//!
//! $$|\vec r_1\times\vec r_2|^2 \;\to\; \sqrt{|\vec r_1\times\vec r_2|^4 + r_c^4|\vec r_0|^4},$$
//!
//! so that the swirl of a straight line vortex becomes $v_\theta = \Gamma h/2\pi\sqrt{h^4+r_c^4}$,
//! the $n = 2$ member of the Vatistas family (G. H. Vatistas, V. Kozel & W. C. Mih, "A simpler
//! model for concentrated vortices", *Experiments in Fluids* 11, 1991; the core Bagai & Leishman
//! recommend for rotor wakes). Its relative change of the far field is $(r_c/h)^4/2$, against
//! $(r_c/h)^2$ for the $n = 1$ (Scully) core, which keeps the wake's influence on the control
//! points close to the potential value while it bounds the self-induced speeds of a rolling-up
//! sheet. With $r_c = 0$ the sum returns exactly zero on a segment's line and at its end points,
//! never NaN.
//!
//! Every segment is stored once with its net circulation: where two rings share an edge, the
//! caller adds their contributions before pushing it (the "count each shared segment once" rule).

use rayon::prelude::*;

const INV_4PI: f64 = 0.25 / std::f64::consts::PI;

/// Below this squared denominator a segment contributes nothing (the point is on its line and the
/// core is zero, or the segment has zero length).
const DEN_FLOOR: f64 = 1e-300;

/// Independent partial sums in [`SegmentSet::velocity_at`].
pub const LANES: usize = 4;

/// One segment's scalar factor $k$ and the cross product $\vec r_1\times\vec r_2$ (the velocity is
/// $k\,\vec r_1\times\vec r_2/4\pi$).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn one(p: [f64; 3], ax: f64, ay: f64, az: f64, dx: f64, dy: f64, dz: f64, ct: f64, g: f64) -> (f64, [f64; 3]) {
    let r1 = [p[0] - ax, p[1] - ay, p[2] - az];
    let r2 = [r1[0] - dx, r1[1] - dy, r1[2] - dz];
    let c = [
        r1[1] * r2[2] - r1[2] * r2[1],
        r1[2] * r2[0] - r1[0] * r2[2],
        r1[0] * r2[1] - r1[1] * r2[0],
    ];
    let n1 = (r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2]).sqrt();
    let n2 = (r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2]).sqrt();
    let c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    // with ct = 0 this is c2 itself; one square root either way keeps the lanes branch-free
    let den = (c2 * c2 + ct).sqrt();
    let dot1 = dx * r1[0] + dy * r1[1] + dz * r1[2];
    let dot2 = dx * r2[0] + dy * r2[1] + dz * r2[2];
    // r0·(r1/|r1| − r2/|r2|)/den over one division; n1 n2 = 0 only on the line, where c = 0
    // too: the select keeps the sum finite
    let q = n1 * n2 * den;
    let k = if q > DEN_FLOOR {
        g * (dot1 * n2 - dot2 * n1) / q
    } else {
        0.0
    };
    (k, c)
}

/// A set of straight vortex segments with one core radius, as flat arrays.
#[derive(Debug, Clone, Default)]
pub struct SegmentSet {
    ax: Vec<f64>,
    ay: Vec<f64>,
    az: Vec<f64>,
    dx: Vec<f64>,
    dy: Vec<f64>,
    dz: Vec<f64>,
    /// $r_c^4|\vec r_0|^4$, precomputed.
    core_term: Vec<f64>,
    gamma: Vec<f64>,
    core_radius: f64,
}

impl SegmentSet {
    /// An empty set whose segments all carry the core radius `core_radius` (0 for the bare kernel).
    pub fn new(core_radius: f64) -> Self {
        Self {
            core_radius,
            ..Self::default()
        }
    }

    /// Empty the set, keeping its capacity and core radius.
    pub fn clear(&mut self) {
        self.ax.clear();
        self.ay.clear();
        self.az.clear();
        self.dx.clear();
        self.dy.clear();
        self.dz.clear();
        self.core_term.clear();
        self.gamma.clear();
    }

    /// Add the segment `a` → `b` with circulation `gamma` (right-hand rule about $\vec{ab}$)
    /// and the set's core radius. Segments of zero strength or zero length are skipped: they
    /// induce nothing.
    #[inline]
    pub fn push(&mut self, a: [f64; 3], b: [f64; 3], gamma: f64) {
        self.push_cored(a, b, gamma, self.core_radius);
    }

    /// Add a segment with its own core radius.
    #[inline]
    pub fn push_cored(&mut self, a: [f64; 3], b: [f64; 3], gamma: f64, core_radius: f64) {
        let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if gamma == 0.0 || d2 == 0.0 {
            return;
        }
        self.ax.push(a[0]);
        self.ay.push(a[1]);
        self.az.push(a[2]);
        self.dx.push(d[0]);
        self.dy.push(d[1]);
        self.dz.push(d[2]);
        let rc2 = core_radius * core_radius;
        self.core_term.push(rc2 * rc2 * d2 * d2);
        self.gamma.push(gamma);
    }

    /// Number of segments held.
    pub fn len(&self) -> usize {
        self.gamma.len()
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.gamma.is_empty()
    }

    /// Velocity induced at `p` by every segment of the set.
    ///
    /// The sum runs in [`LANES`] independent partial sums (fixed lanes, so the result does not
    /// depend on anything but the segment order): that frees the square roots and divisions of
    /// neighbouring segments from one long dependency chain and lets the compiler use SIMD.
    #[inline]
    pub fn velocity_at(&self, p: [f64; 3]) -> [f64; 3] {
        let n = self.gamma.len();
        let (ax, ay, az) = (&self.ax[..n], &self.ay[..n], &self.az[..n]);
        let (dx, dy, dz) = (&self.dx[..n], &self.dy[..n], &self.dz[..n]);
        let (ct, g) = (&self.core_term[..n], &self.gamma[..n]);
        let mut acc = [[0.0f64; LANES]; 3];
        let full = n / LANES * LANES;
        let mut base = 0;
        while base < full {
            let mut k = [0.0; LANES];
            let mut c = [[0.0; LANES]; 3];
            for l in 0..LANES {
                let i = base + l;
                let (kk, cc) = one(p, ax[i], ay[i], az[i], dx[i], dy[i], dz[i], ct[i], g[i]);
                k[l] = kk;
                c[0][l] = cc[0];
                c[1][l] = cc[1];
                c[2][l] = cc[2];
            }
            for l in 0..LANES {
                acc[0][l] += k[l] * c[0][l];
                acc[1][l] += k[l] * c[1][l];
                acc[2][l] += k[l] * c[2][l];
            }
            base += LANES;
        }
        for i in full..n {
            let (kk, cc) = one(p, ax[i], ay[i], az[i], dx[i], dy[i], dz[i], ct[i], g[i]);
            acc[0][0] += kk * cc[0];
            acc[1][0] += kk * cc[1];
            acc[2][0] += kk * cc[2];
        }
        let sum = |a: &[f64; LANES]| a.iter().sum::<f64>();
        [INV_4PI * sum(&acc[0]), INV_4PI * sum(&acc[1]), INV_4PI * sum(&acc[2])]
    }
}

/// A set of semi-infinite vortex lines: each starts at a point and runs to infinity along a unit
/// direction (vorticity along $+\hat d$). Used for the far-wake closure.
#[derive(Debug, Clone, Default)]
pub struct SemiInfiniteSet {
    start: Vec<[f64; 3]>,
    dir: Vec<[f64; 3]>,
    gamma: Vec<f64>,
    core4: Vec<f64>,
    core_radius: f64,
}

impl SemiInfiniteSet {
    /// An empty set with one core radius.
    pub fn new(core_radius: f64) -> Self {
        Self {
            core_radius,
            ..Self::default()
        }
    }

    /// Empty the set.
    pub fn clear(&mut self) {
        self.start.clear();
        self.dir.clear();
        self.gamma.clear();
        self.core4.clear();
    }

    /// Add a line from `a` along the unit vector `d` with circulation `gamma` and the set's core.
    pub fn push(&mut self, a: [f64; 3], d: [f64; 3], gamma: f64) {
        self.push_cored(a, d, gamma, self.core_radius);
    }

    /// Add a line with its own core radius.
    pub fn push_cored(&mut self, a: [f64; 3], d: [f64; 3], gamma: f64, core_radius: f64) {
        if gamma != 0.0 {
            self.start.push(a);
            self.dir.push(d);
            self.gamma.push(gamma);
            self.core4.push(core_radius.powi(4));
        }
    }

    /// Number of lines held.
    pub fn len(&self) -> usize {
        self.gamma.len()
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.gamma.is_empty()
    }

    /// Velocity induced at `p`:
    /// $\vec v = \frac{\Gamma}{4\pi}\frac{\hat d\times\vec r}{\sqrt{|\hat d\times\vec r|^4+r_c^4}}\left(1+\frac{\hat d\cdot\vec r}{|\vec r|}\right)$,
    /// $\vec r = \vec p-\vec a$ (the segment formula with its far end at infinity).
    pub fn velocity_at(&self, p: [f64; 3]) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (((a, d), g), &rc4) in self.start.iter().zip(&self.dir).zip(&self.gamma).zip(&self.core4) {
            let r = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
            let e = [
                d[1] * r[2] - d[2] * r[1],
                d[2] * r[0] - d[0] * r[2],
                d[0] * r[1] - d[1] * r[0],
            ];
            let e2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
            let den = if rc4 > 0.0 { (e2 * e2 + rc4).sqrt() } else { e2 };
            let nr = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
            if den <= DEN_FLOOR || nr == 0.0 {
                continue;
            }
            let k = INV_4PI * g * (1.0 + (d[0] * r[0] + d[1] * r[1] + d[2] * r[2]) / nr) / den;
            out[0] += k * e[0];
            out[1] += k * e[1];
            out[2] += k * e[2];
        }
        out
    }
}

/// Velocities induced at every target by `segments` and `lines`, in parallel over targets
/// (rayon; each target is an independent sum, so the result does not depend on the thread count).
pub fn induced_velocities(targets: &[[f64; 3]], segments: &SegmentSet, lines: &SemiInfiniteSet) -> Vec<[f64; 3]> {
    // Below this many targets the rayon split costs more than it saves.
    const PAR_MIN: usize = 64;
    let eval = |p: &[f64; 3]| {
        let s = segments.velocity_at(*p);
        if lines.is_empty() {
            s
        } else {
            let l = lines.velocity_at(*p);
            [s[0] + l[0], s[1] + l[1], s[2] + l[2]]
        }
    };
    if targets.len() < PAR_MIN {
        targets.iter().map(eval).collect()
    } else {
        targets.par_iter().with_min_len(16).map(eval).collect()
    }
}
