//! Stage 1: the bound vortex-ring lattice on the flat planform, in root-chord units.
//!
//! The panels are those of `wingrock_aero::Lattice` (the same strips, chordwise spacing and
//! control points), re-read as vortex rings (Katz & Plotkin, *Low-Speed Aerodynamics*, 2nd ed.,
//! 2001, §12.3 and §13.12): ring $(i, j)$ (chordwise row $i$, strip $j$ counted from the left tip)
//! has its leading segment on the quarter-chord line of panel $i$ and its trailing segment on the
//! quarter-chord line of panel $i+1$; the last row closes a quarter of its own panel length behind
//! the trailing edge. The control point is the panel's three-quarter-chord point at mid-strip, which
//! is the ring centre for uniform chordwise spacing and Katz & Plotkin's rule otherwise. With a
//! steady flat wake this ring system is exactly the horseshoe lattice of `wingrock-aero`, a
//! property the tests use.
//!
//! Frame: body-fixed geometry axes ($x$ aft from the apex, $y$ right, $z$ up), lengths divided by
//! the root chord $c_r$. The lattice is one structured sheet of $(n_c+1)\times(n_s+1)$ nodes
//! (rows chordwise, columns spanwise from the left tip), so the leading edge is node row 0 and the
//! trailing-edge closure node row $n_c$, each running continuously from tip to tip.
//!
//! Ring orientation: $N_{i,j}\to N_{i,j+1}\to N_{i+1,j+1}\to N_{i+1,j}$, so a positive $\Gamma$
//! has its leading segment pointing to the right and carries lift in a flow along $+x$.

use crate::error::UnsteadyError;
use wingrock_aero::{Geometry, Lattice, LatticeSpec};

/// Fraction of a strip's width used as the round-off guard core of bound segments evaluated at
/// control points (the same as `wingrock-aero`'s AVL-derived value): it changes no control-point
/// velocity beyond $10^{-7}$ relative and keeps on-line points finite.
pub const BOUND_GUARD_FRACTION: f64 = 1e-4;

/// The bound ring lattice.
#[derive(Debug, Clone)]
pub struct RingLattice {
    /// Chordwise rows of rings.
    pub(crate) n_rows: usize,
    /// Spanwise columns of rings (strips, tip to tip).
    pub(crate) n_cols: usize,
    /// Nodes, row-major: node $(i, j)$ at `i * (n_cols + 1) + j`.
    pub(crate) nodes: Vec<[f64; 3]>,
    /// Control points per ring, ring $(i,j)$ at `i * n_cols + j`.
    pub(crate) control: Vec<[f64; 3]>,
    /// Unit boundary-condition normals per ring.
    pub(crate) normal: Vec<[f64; 3]>,
    /// Ring areas (the region over which the potential jump is the ring's $\Gamma$).
    pub(crate) area: Vec<f64>,
    /// Ring centroids (vertex means).
    pub(crate) centroid: Vec<[f64; 3]>,
    /// Round-off guard core per ring column.
    pub(crate) guard: Vec<f64>,
    /// Moment reference point.
    pub(crate) moment_ref: [f64; 3],
    /// Reference area $S/c_r^2$.
    pub(crate) ref_area: f64,
    /// Reference span $b/c_r$.
    pub(crate) ref_span: f64,
    /// Reference chord $\bar c/c_r$.
    pub(crate) ref_chord: f64,
    /// The root chord used as the length unit, in the geometry's own units.
    pub(crate) root_chord: f64,
    /// Mean panel size $\sqrt{S_{wing}/N}$ in $c_r$.
    pub(crate) panel_size: f64,
    /// The `wingrock_aero::Lattice` panel of each ring.
    pub(crate) aero_panel: Vec<usize>,
    /// Trailing-edge station $x_{te}/c_r$ of each node column (where the last row's chordwise
    /// segments leave the wing).
    pub(crate) x_te: Vec<f64>,
}

/// A unique bound segment: nodes and the (ring, sign) pairs whose circulations add on it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BoundSegment {
    pub(crate) a: usize,
    pub(crate) b: usize,
    pub(crate) rings: [(usize, f64); 2],
}

impl RingLattice {
    /// Build the ring lattice of a wing from the same panels as `wingrock_aero::Lattice`.
    ///
    /// A fin is not supported (the ring lattice is one flat sheet); neither is a wing whose two
    /// halves have different root chords.
    pub fn new(geometry: &Geometry, spec: &LatticeSpec) -> Result<Self, UnsteadyError> {
        if geometry.fin().is_some() {
            return Err(UnsteadyError::Unsupported {
                what: "a fin (the unsteady lattice models the flat wing only; remove [geometry.fin])",
            });
        }
        let lattice = Lattice::new(geometry, spec)?;
        let wing = geometry.wing();
        let c_r = wing.right().root_chord();
        if (c_r - wing.left().root_chord()).abs() > 1e-9 * c_r {
            return Err(UnsteadyError::Unsupported {
                what: "left and right root chords that differ",
            });
        }
        let n_rows = spec.n_chord;
        let mut strips: Vec<usize> = (0..lattice.strips().len()).collect();
        strips.sort_by(|&a, &b| lattice.strips()[a].y.total_cmp(&lattice.strips()[b].y));
        let n_cols = strips.len();
        let nn = n_cols + 1;
        let scale = 1.0 / c_r;
        let sc = |p: [f64; 3]| [p[0] * scale, p[1] * scale, p[2] * scale];
        let (ba, bb, cps, nrm) = (
            lattice.bound_a(),
            lattice.bound_b(),
            lattice.control_points(),
            lattice.normals(),
        );
        let mut nodes = vec![[0.0; 3]; (n_rows + 1) * nn];
        let mut control = vec![[0.0; 3]; n_rows * n_cols];
        let mut normal = vec![[0.0; 3]; n_rows * n_cols];
        let mut guard = vec![0.0; n_cols];
        let mut aero_panel = vec![0; n_rows * n_cols];
        for (j, &s) in strips.iter().enumerate() {
            let strip = lattice.strips()[s];
            guard[j] = BOUND_GUARD_FRACTION * strip.width * scale;
            for i in 0..n_rows {
                let p = strip.first + i;
                nodes[i * nn + j] = sc(ba[p]);
                nodes[i * nn + j + 1] = sc(bb[p]);
                control[i * n_cols + j] = sc(cps[p]);
                aero_panel[i * n_cols + j] = p;
                normal[i * n_cols + j] = nrm[p];
            }
        }
        // trailing-edge closure row: a quarter of the last panel's length behind the trailing edge
        let mut x_te_col = vec![0.0; nn];
        for j in 0..nn {
            let q = nodes[(n_rows - 1) * nn + j];
            let y = q[1] * c_r;
            let x_te = if y >= 0.0 {
                wing.right().x_te(y)
            } else {
                wing.left().x_te(-y)
            } * scale;
            x_te_col[j] = x_te;
            let last = (x_te - q[0]) / 0.75;
            nodes[n_rows * nn + j] = [x_te + 0.25 * last, q[1], q[2]];
        }
        let mut area = vec![0.0; n_rows * n_cols];
        let mut centroid = vec![[0.0; 3]; n_rows * n_cols];
        for i in 0..n_rows {
            for j in 0..n_cols {
                let p = [
                    nodes[i * nn + j],
                    nodes[i * nn + j + 1],
                    nodes[(i + 1) * nn + j + 1],
                    nodes[(i + 1) * nn + j],
                ];
                let d1 = sub(p[2], p[0]);
                let d2 = sub(p[3], p[1]);
                area[i * n_cols + j] = 0.5 * norm(cross(d1, d2));
                centroid[i * n_cols + j] = [
                    0.25 * (p[0][0] + p[1][0] + p[2][0] + p[3][0]),
                    0.25 * (p[0][1] + p[1][1] + p[2][1] + p[3][1]),
                    0.25 * (p[0][2] + p[1][2] + p[2][2] + p[3][2]),
                ];
            }
        }
        let r = geometry.reference();
        let m = geometry.moment_reference();
        let wing_area = wing.right().area() + wing.left().area();
        Ok(Self {
            n_rows,
            n_cols,
            nodes,
            control,
            normal,
            area,
            centroid,
            guard,
            moment_ref: [m.x * scale, m.y * scale, m.z * scale],
            ref_area: r.area * scale * scale,
            ref_span: r.span * scale,
            ref_chord: r.chord * scale,
            root_chord: c_r,
            panel_size: (wing_area * scale * scale / (n_rows * n_cols) as f64).sqrt(),
            aero_panel,
            x_te: x_te_col,
        })
    }

    /// Number of bound rings.
    pub fn len(&self) -> usize {
        self.n_rows * self.n_cols
    }

    /// Whether the lattice is empty (never, for a validated geometry).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Chordwise rows and spanwise columns of rings.
    pub fn shape(&self) -> (usize, usize) {
        (self.n_rows, self.n_cols)
    }

    /// Node positions (root-chord units), row-major over `(n_rows + 1) x (n_cols + 1)`.
    pub fn nodes(&self) -> &[[f64; 3]] {
        &self.nodes
    }

    /// Control points (root-chord units), ring $(i,j)$ at `i * n_cols + j`.
    pub fn control_points(&self) -> &[[f64; 3]] {
        &self.control
    }

    /// The `wingrock_aero::Lattice` panel index of ring `ring` (ring $(i,j)$ at `i * n_cols + j`).
    pub fn aero_panel(&self, ring: usize) -> usize {
        self.aero_panel[ring]
    }

    /// Root chord in the geometry's length unit (the lattice's length scale).
    pub fn root_chord(&self) -> f64 {
        self.root_chord
    }

    /// Mean panel size $\sqrt{S/N}$ in root chords (the scale of the wake core radius).
    pub fn panel_size(&self) -> f64 {
        self.panel_size
    }

    /// Reference area, span and chord in root-chord units.
    pub fn reference(&self) -> (f64, f64, f64) {
        (self.ref_area, self.ref_span, self.ref_chord)
    }

    /// Whether the straight path of a wake node from `a` to `b` passes through the wing: it crosses
    /// the wing's plane strictly (from one side to the other) at a point inside the bound lattice,
    /// between the first bound row (the leading edge's quarter panel) and the trailing edge.
    ///
    /// A thin-sheet wake has no rule that keeps its nodes out of the wing, so this is counted as a
    /// diagnostic ([`crate::RunStats::wake_crossings`]), not prevented.
    pub(crate) fn path_crosses_wing(&self, a: [f64; 3], b: [f64; 3]) -> bool {
        let z = self.plane_z();
        let (da, db) = (a[2] - z, b[2] - z);
        // a NaN position (a blow-up, stopped elsewhere) crosses nothing
        let product = da * db;
        if product.is_nan() || product >= 0.0 {
            return false;
        }
        let s = da / (da - db);
        let (x, y) = (a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]));
        (0..self.n_cols).any(|j| {
            let (p, q) = (self.nodes[j], self.nodes[j + 1]);
            if !(p[1] <= y && y <= q[1]) || q[1] <= p[1] {
                return false;
            }
            let w = (y - p[1]) / (q[1] - p[1]);
            let front = p[0] + w * (q[0] - p[0]);
            let back = self.x_te[j] + w * (self.x_te[j + 1] - self.x_te[j]);
            front <= x && x <= back
        })
    }

    /// Height $z/c_r$ of the wing's plane (the lattice is one flat sheet).
    pub(crate) fn plane_z(&self) -> f64 {
        self.nodes[0][2]
    }

    /// Node index of $(i, j)$.
    #[inline]
    pub(crate) fn node(&self, i: usize, j: usize) -> usize {
        i * (self.n_cols + 1) + j
    }

    /// Ring index of $(i, j)$.
    #[inline]
    pub(crate) fn ring(&self, i: usize, j: usize) -> usize {
        i * self.n_cols + j
    }

    /// Every unique bound segment with the rings that share it: spanwise ("cross") segments at
    /// node row $i$ carry $\Gamma_{i,j}-\Gamma_{i-1,j}$, chordwise ("side") segments at column $j$
    /// carry $\Gamma_{i,j-1}-\Gamma_{i,j}$.
    pub(crate) fn segments(&self) -> Vec<BoundSegment> {
        let (nr, nc) = (self.n_rows, self.n_cols);
        let mut out = Vec::with_capacity((nr + 1) * nc + nr * (nc + 1));
        for i in 0..=nr {
            for j in 0..nc {
                let fwd = if i < nr {
                    (self.ring(i, j), 1.0)
                } else {
                    (usize::MAX, 0.0)
                };
                let back = if i > 0 {
                    (self.ring(i - 1, j), -1.0)
                } else {
                    (usize::MAX, 0.0)
                };
                out.push(BoundSegment {
                    a: self.node(i, j),
                    b: self.node(i, j + 1),
                    rings: [fwd, back],
                });
            }
        }
        for i in 0..nr {
            for j in 0..=nc {
                let left = if j > 0 {
                    (self.ring(i, j - 1), 1.0)
                } else {
                    (usize::MAX, 0.0)
                };
                let right = if j < nc {
                    (self.ring(i, j), -1.0)
                } else {
                    (usize::MAX, 0.0)
                };
                out.push(BoundSegment {
                    a: self.node(i, j),
                    b: self.node(i + 1, j),
                    rings: [left, right],
                });
            }
        }
        out
    }

    /// The part of segment `s` that carries force: the whole segment, except the chordwise
    /// segments of the last row, which end a quarter panel behind the trailing edge and carry
    /// force only up to it (as the panel pressure of Katz & Plotkin does). Returns (midpoint,
    /// vector).
    pub(crate) fn loaded_part(&self, seg: &BoundSegment) -> ([f64; 3], [f64; 3]) {
        let (a, b) = (self.nodes[seg.a], self.nodes[seg.b]);
        let last_side = seg.b >= self.n_rows * (self.n_cols + 1) && seg.a < self.n_rows * (self.n_cols + 1);
        let end = if last_side {
            let j = seg.b - self.n_rows * (self.n_cols + 1);
            let x_te = self.x_te[j];
            let f = if b[0] > a[0] {
                ((x_te - a[0]) / (b[0] - a[0])).clamp(0.0, 1.0)
            } else {
                1.0
            };
            [
                a[0] + f * (b[0] - a[0]),
                a[1] + f * (b[1] - a[1]),
                a[2] + f * (b[2] - a[2]),
            ]
        } else {
            b
        };
        (
            [0.5 * (a[0] + end[0]), 0.5 * (a[1] + end[1]), 0.5 * (a[2] + end[2])],
            sub(end, a),
        )
    }

    /// The four node indices of ring $(i,j)$ in circulation order.
    pub(crate) fn ring_nodes(&self, r: usize) -> [usize; 4] {
        let (i, j) = (r / self.n_cols, r % self.n_cols);
        [
            self.node(i, j),
            self.node(i, j + 1),
            self.node(i + 1, j + 1),
            self.node(i + 1, j),
        ]
    }
}

/// Net circulation of a bound segment from the ring circulations.
#[inline]
pub(crate) fn segment_gamma(s: &BoundSegment, gamma: &[f64]) -> f64 {
    let mut g = 0.0;
    for &(r, sign) in &s.rings {
        if sign != 0.0 {
            g += sign * gamma[r];
        }
    }
    g
}

#[inline]
pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline]
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use wingrock_aero::{MomentReference, ReferenceOverrides, Spacing, Wing};

    /// The 80° delta (root chord 1, apex at the origin) on an 8 × 8 lattice.
    fn delta80() -> RingLattice {
        let g = Geometry::new(
            Wing::delta(80f64.to_radians(), 1.0).expect("valid planform"),
            None,
            MomentReference::new(0.6, 0.0, 0.0).expect("finite"),
            ReferenceOverrides::default(),
        )
        .expect("valid geometry");
        RingLattice::new(&g, &LatticeSpec::new(8, 8, Spacing::Uniform)).expect("valid lattice")
    }

    /// The crossing test against the planform's own outline: at x = 0.8 the delta's half-span is
    /// 0.8 tan 10° = 0.141, so paths through (0.8, 0.1) cross the wing and paths through
    /// (0.8, 0.16) pass beside it; behind the trailing edge (x = 1.05) and ahead of the first
    /// bound row nothing crosses; a path that stays on one side, or starts on the plane (a node
    /// just shed from the edge), does not count.
    #[test]
    fn a_wake_path_crosses_the_wing_only_through_its_planform() {
        let l = delta80();
        let through = |x: f64, y: f64| l.path_crosses_wing([x, y, 0.01], [x, y, -0.01]);
        assert!(through(0.8, 0.1));
        assert!(through(0.8, -0.1));
        assert!(!through(0.8, 0.16));
        assert!(!through(0.8, -0.16));
        assert!(!through(1.05, 0.0));
        assert!(!through(-0.05, 0.0));
        // a slanted path: it crosses at the midpoint (0.8, 0.1) though both ends lie outside
        assert!(l.path_crosses_wing([0.7, 0.2, 0.02], [0.9, 0.0, -0.02]));
        assert!(!l.path_crosses_wing([0.8, 0.1, 0.02], [0.8, 0.1, 0.001]));
        assert!(!l.path_crosses_wing([0.8, 0.1, 0.0], [0.8, 0.1, -0.01]));
    }
}
