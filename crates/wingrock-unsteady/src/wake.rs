//! Stage 3: the shed vortex sheets.
//!
//! Each sheet leaves one edge of the bound lattice (the trailing edge, and the leading edge when
//! separation is on) as rows of vortex rings, newest first. Ring row $k$ lies between node row
//! $k-1$ (the edge itself for $k = 0$) and node row $k$. Shedding follows the unsteady
//! vortex-lattice method of Katz & Plotkin (*Low-Speed Aerodynamics*, 2nd ed., 2001, §13.12) as
//! extended to separating sharp leading edges by Konstadinopoulos, Thrasher, Mook, Nayfeh &
//! Watson ("A vortex-lattice method for general, unsteady aerodynamics", *J. Aircraft* 22(1),
//! 1985): at every step the nodes of the edge are released with the local fluid velocity relative
//! to the moving wing, and the newest ring takes the circulation of the bound ring at the edge
//! (the unsteady Kutta condition, which makes the net vorticity on the edge segment vanish).
//! Katz & Plotkin set that strength from the previous step's edge circulation, which keeps the
//! bound influence matrix constant; we do the same.
//!
//! Orientation: a sheet's ring $(k, j)$ runs edge-node $j$ → edge-node $j+1$ → downstream, times a
//! sign $s$: $s = +1$ on the trailing edge (the bound ring traverses its trailing segment to the
//! left) and $s = -1$ on the leading edge (the bound ring traverses its leading segment to the
//! right), so that the Kutta condition is $\Gamma_{wake} = \Gamma_{edge\ ring}$ on both.

use crate::biot_savart::{SegmentSet, SemiInfiniteSet};
use std::collections::VecDeque;

/// Which edge a sheet leaves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SheetKind {
    /// The trailing edge.
    TrailingEdge,
    /// The (sharp, swept) leading edge.
    LeadingEdge,
}

impl SheetKind {
    /// Name used in errors and output.
    pub fn name(self) -> &'static str {
        match self {
            SheetKind::TrailingEdge => "trailing-edge",
            SheetKind::LeadingEdge => "leading-edge",
        }
    }
}

/// One shed vortex sheet.
#[derive(Debug, Clone)]
pub struct Sheet {
    pub(crate) kind: SheetKind,
    pub(crate) sign: f64,
    /// Bound node index of each edge node, left to right.
    pub(crate) edge_nodes: Vec<usize>,
    /// Bound ring index whose circulation each edge panel sheds.
    pub(crate) edge_rings: Vec<usize>,
    /// Free node rows, newest first; each has `edge_nodes.len()` nodes.
    pub(crate) rows: VecDeque<Vec<[f64; 3]>>,
    /// Ring strengths, newest first; each row has `edge_nodes.len() - 1` rings.
    pub(crate) gamma: VecDeque<Vec<f64>>,
    /// Core radius of the segments of each ring column where they act on the wing (from the local
    /// size of the edge panel that shed it), and of each node column (the smaller of its
    /// neighbours).
    pub(crate) core_col: Vec<f64>,
    pub(crate) core_node: Vec<f64>,
}

impl Sheet {
    pub(crate) fn new(kind: SheetKind, edge_nodes: Vec<usize>, edge_rings: Vec<usize>, core_col: Vec<f64>) -> Self {
        let m = core_col.len();
        let core_node = (0..=m)
            .map(|j| {
                let l = if j > 0 { core_col[j - 1] } else { f64::INFINITY };
                let r = if j < m { core_col[j] } else { f64::INFINITY };
                l.min(r)
            })
            .collect();
        Self {
            core_col,
            core_node,
            kind,
            sign: match kind {
                SheetKind::TrailingEdge => 1.0,
                SheetKind::LeadingEdge => -1.0,
            },
            edge_nodes,
            edge_rings,
            rows: VecDeque::new(),
            gamma: VecDeque::new(),
        }
    }

    /// Which edge it leaves.
    pub fn kind(&self) -> SheetKind {
        self.kind
    }

    /// Rows of rings held.
    pub fn n_rows(&self) -> usize {
        self.gamma.len()
    }

    /// Rings held.
    pub fn n_rings(&self) -> usize {
        self.gamma.len() * (self.edge_nodes.len() - 1)
    }

    /// Free node rows, newest first.
    pub fn rows(&self) -> impl Iterator<Item = &Vec<[f64; 3]>> {
        self.rows.iter()
    }

    /// Ring strengths (signed as the sheet's own orientation, times [`Sheet::sign`] for the
    /// circulation in the lattice's convention), newest first.
    pub fn strengths(&self) -> impl Iterator<Item = &Vec<f64>> {
        self.gamma.iter()
    }

    /// Orientation sign $s$ of this sheet (see the module docs).
    pub fn sign(&self) -> f64 {
        self.sign
    }

    /// Push every segment of the sheet into `set`, with its net circulation. With `far_dir`, the
    /// last row's downstream cross segments are replaced by semi-infinite lines along `far_dir`
    /// carrying the last row's side-segment strengths (the far-wake closure); otherwise the sheet
    /// simply ends. `bound_nodes` gives the edge positions. The edge cross segments (ring row 0's
    /// leading side, which lie on the wing's own edge segment) go to `attached` when given, so that
    /// at the control points they carry the bound lattice's guard core and cancel the bound edge
    /// segment exactly in steady flow; otherwise they go to `set`.
    pub(crate) fn push_segments(
        &self,
        bound_nodes: &[[f64; 3]],
        set: &mut SegmentSet,
        mut attached: Option<&mut SegmentSet>,
        far: Option<(&mut SemiInfiniteSet, [f64; 3])>,
        local_cores: bool,
    ) {
        let inf = f64::INFINITY;
        let col_core = |j: usize| if local_cores { self.core_col[j] } else { inf };
        let node_core = |j: usize| if local_cores { self.core_node[j] } else { inf };
        let m = self.edge_nodes.len() - 1;
        let s = self.sign;
        let nrows = self.gamma.len();
        if nrows == 0 {
            return;
        }
        let node = |k: isize, j: usize| -> [f64; 3] {
            if k < 0 {
                bound_nodes[self.edge_nodes[j]]
            } else {
                self.rows[k as usize][j]
            }
        };
        let closed = far.is_some();
        // cross segments at node row k-1 (edge for k = 0): G[k] - G[k-1]
        for k in 0..=nrows {
            if k == nrows && closed {
                break;
            }
            for j in 0..m {
                let g_here = if k < nrows { self.gamma[k][j] } else { 0.0 };
                let g_prev = if k > 0 { self.gamma[k - 1][j] } else { 0.0 };
                let (a, b, g) = (
                    node(k as isize - 1, j),
                    node(k as isize - 1, j + 1),
                    s * (g_here - g_prev),
                );
                match (&mut attached, k) {
                    (Some(att), 0) => att.push(a, b, g),
                    _ => push(set, a, b, g, col_core(j)),
                }
            }
        }
        // side segments of ring row k at column j: G[k][j-1] - G[k][j]
        for k in 0..nrows {
            for j in 0..=m {
                let gl = if j > 0 { self.gamma[k][j - 1] } else { 0.0 };
                let gr = if j < m { self.gamma[k][j] } else { 0.0 };
                push(
                    set,
                    node(k as isize - 1, j),
                    node(k as isize, j),
                    s * (gl - gr),
                    node_core(j),
                );
            }
        }
        if let Some((lines, dir)) = far {
            let k = nrows - 1;
            for j in 0..=m {
                let gl = if j > 0 { self.gamma[k][j - 1] } else { 0.0 };
                let gr = if j < m { self.gamma[k][j] } else { 0.0 };
                if local_cores {
                    lines.push_cored(self.rows[k][j], dir, s * (gl - gr), self.core_node[j]);
                } else {
                    lines.push(self.rows[k][j], dir, s * (gl - gr));
                }
            }
        }
    }

    /// Every free node, newest row first (the convection targets).
    pub(crate) fn free_nodes(&self, out: &mut Vec<[f64; 3]>) {
        for row in &self.rows {
            out.extend_from_slice(row);
        }
    }
}

/// Push with a given core, or the set's own core when `core` is infinite.
#[inline]
fn push(set: &mut SegmentSet, a: [f64; 3], b: [f64; 3], g: f64, core: f64) {
    if core.is_finite() {
        set.push_cored(a, b, g, core);
    } else {
        set.push(a, b, g);
    }
}
