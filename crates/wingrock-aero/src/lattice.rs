//! Stage 2: the horseshoe-vortex lattice, a flat struct of arrays.
//!
//! Each semispan is cut into `n_span` spanwise strips and each strip into `n_chord` chordwise
//! panels. For every panel the lattice stores (geometry axes, see [`crate::geometry`]):
//! * the bound-leg endpoints $A$ (inboard) and $B$ (outboard) on the panel's quarter-chord line,
//!   so that $\vec l = \vec B - \vec A$ points to the right on both wings (up on the fin);
//! * the control point at the panel's three-quarter chord, half way across the strip;
//! * the boundary-condition normal $\hat n = \widehat{\hat c\times\vec l}$ with $\hat c$ the
//!   chordwise direction (tilted by the wing incidence, as in AVL);
//! * the trailing-edge stations at the strip edges, where the on-surface part of the trailing legs
//!   ends (for the loads).
//!
//! The 1/4–3/4 rule is the classical VLM choice (Pistolesi, Falkner; e.g. Bertin & Smith,
//! *Aerodynamics for Engineers*, ch. 7): with uniform chordwise spacing it gives the exact 2-D
//! lift slope $2\pi$ for any number of panels.
//!
//! Panel order: right wing (strip by strip from the root, leading edge first), left wing (the same
//! order, panel $i + n_R$ is the mirror image of right panel $i$ when the wing is symmetric), fin.

use crate::error::AeroError;
use crate::geometry::{Geometry, MomentReference, Outline, ReferenceValues};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Largest `n_span` or `n_chord` accepted.
pub const MAX_PER_DIRECTION: usize = 1000;

/// Largest total number of horseshoe vortices accepted. A symmetric lattice at this size needs two
/// dense matrices of $(n/2)^2$ doubles, 128 MiB each; a full one 512 MiB.
pub const MAX_VORTICES: usize = 8192;

/// Fraction of the mean panel area below which a panel counts as zero-area. A 1000-strip cosine
/// lattice on a pointed tip has tip panels near $10^{-8}$ of the mean; slivers from near-coincident
/// break points are far smaller.
const ZERO_AREA_REL: f64 = 1e-10;

/// Fraction of a vortex's spanwise width used as its core radius (AVL's default for points on the
/// same surface, `RCORE = 0.0001*DSYZ` in `aic.f`).
pub const CORE_FRACTION: f64 = 1e-4;

/// Distribution of panel edges across a strip or a semispan.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Spacing {
    /// Equal widths.
    Uniform,
    /// Cosine clustering. Chordwise: $f_i = \tfrac12(1-\cos(\pi i/N))$, clustered at both edges.
    /// Spanwise: the full-span cosine distribution, which on a semispan clusters at the tip,
    /// $y_k = s\sin(\pi k/2N)$; with break points, each outboard segment is cosine-clustered at
    /// both of its ends.
    Cosine,
    /// AVL's spacing parameter $p \in [-3, 3]$ (`Cspace`, `Sspace`; docs/avl.md): 0 and ±3 equal,
    /// 1 and −1 cosine, 2 sine (clustered at the start), −2 −sine (clustered at the end), and
    /// linear blends in between. It also places the vortices and control points as AVL does:
    /// chordwise on a $4N$ (uniform) or $4N+2$ (cosine) sub-grid (AVL `CSPACER`, so the bound
    /// vortex and control point of a panel are not at its 1/4 and 3/4 chord unless the spacing is
    /// uniform), spanwise with the control point of each strip at the even nodes of a
    /// $2N+1$-point distribution (AVL `SPACER`), with the strip edges moved onto the planform
    /// break points as AVL does for its sections; the bound leg's force and induced velocity
    /// are then taken at the control point's spanwise station, as AVL's `SFFORC` takes them.
    Avl(f64),
}

/// AVL's `SPACER` (Drela & Youngren, AVL `sgutil.f`; the parameter as described in the AVL user
/// guide, `avl_doc.txt`): `n` points from 0 to 1, a blend of equal, cosine and sine spacing.
///
/// With $f = k/(n-1)$ and $\theta = \pi f$: equal $f$, cosine $\tfrac12(1-\cos\theta)$, sine
/// $1-\cos(\theta/2)$ for $p > 0$ and $\sin(\theta/2)$ for $p < 0$. The weights
/// (equal, cosine, sine) are $(1-|p|, |p|, 0)$ on $|p| \le 1$, $(0, 2-|p|, |p|-1)$ on
/// $1 < |p| \le 2$ and $(|p|-2, 0, 3-|p|)$ above.
pub fn avl_spacer(n: usize, p: f64) -> Vec<f64> {
    let (w_equ, w_cos, w_sin) = avl_weights(p);
    (0..n)
        .map(|k| {
            let f = if n > 1 { k as f64 / (n - 1) as f64 } else { 0.0 };
            let th = PI * f;
            let sine = if p >= 0.0 {
                1.0 - (0.5 * th).cos()
            } else {
                (0.5 * th).sin()
            };
            w_equ * f + w_cos * 0.5 * (1.0 - th.cos()) + w_sin * sine
        })
        .collect()
}

fn avl_weights(p: f64) -> (f64, f64, f64) {
    let a = p.abs();
    if a < 1.0 {
        (1.0 - a, a, 0.0)
    } else if a < 2.0 {
        (0.0, 2.0 - a, a - 1.0)
    } else {
        (a - 2.0, 0.0, 3.0 - a)
    }
}

/// Chordwise stations of `n` panels as fractions of the local chord: the `n + 1` panel edges,
/// and per panel the bound vortex and the control point.
#[derive(Debug, Clone, PartialEq)]
pub struct ChordStations {
    /// Panel edges, $0 = e_0 < \dots < e_n = 1$.
    pub edges: Vec<f64>,
    /// Bound-vortex station of each panel.
    pub vortex: Vec<f64>,
    /// Control-point station of each panel.
    pub control: Vec<f64>,
}

/// AVL's `CSPACER` with unit section lift-slope factor (`CLAF` = 1, a flat plate): the blend
/// weights of [`avl_spacer`] applied to a uniform $4N$ sub-grid (edge, vortex, control point at
/// sub-nodes $4i$, $4i+1$, $4i+3$) and to cosine and sine sub-grids of $4N+2$ and $4N+1$
/// intervals; the first and last edges are put at exactly 0 and 1.
pub fn avl_chord_stations(n: usize, p: f64) -> ChordStations {
    let (f0, f1, f2) = avl_weights(p);
    let nf = n as f64;
    let dth1 = PI / (4.0 * nf + 2.0);
    let dth2 = 0.5 * PI / (4.0 * nf + 1.0);
    let dxc0 = 1.0 / (4.0 * nf);
    let mut st = ChordStations {
        edges: Vec::with_capacity(n + 1),
        vortex: Vec::with_capacity(n),
        control: Vec::with_capacity(n),
    };
    for i in 1..=n {
        let fi = i as f64;
        let xc0 = (4.0 * fi - 4.0) * dxc0;
        let (pt0, vr0, cp0) = (xc0, xc0 + dxc0, xc0 + 3.0 * dxc0);
        let th1 = (4.0 * fi - 3.0) * dth1;
        let c = |t: f64| 0.5 * (1.0 - t.cos());
        let (pt1, vr1, cp1) = (c(th1), c(th1 + dth1), c(th1 + 3.0 * dth1));
        let (pt2, vr2, cp2) = if p > 0.0 {
            let th2 = (4.0 * fi - 3.0) * dth2;
            let s = |t: f64| 1.0 - t.cos();
            (s(th2), s(th2 + dth2), s(th2 + 3.0 * dth2))
        } else {
            let th2 = (4.0 * fi - 4.0) * dth2;
            (th2.sin(), (th2 + dth2).sin(), (th2 + 3.0 * dth2).sin())
        };
        st.edges.push(f0 * pt0 + f1 * pt1 + f2 * pt2);
        st.vortex.push(f0 * vr0 + f1 * vr1 + f2 * vr2);
        st.control.push(f0 * cp0 + f1 * cp1 + f2 * cp2);
    }
    st.edges[0] = 0.0;
    st.edges.push(1.0);
    st
}

impl Spacing {
    /// Edge fractions $0 = t_0 < \dots < t_n = 1$ for a full cosine (both ends) or, with
    /// `outer_only`, a half cosine clustered at $t = 1$.
    fn fractions(self, n: usize, outer_only: bool) -> Vec<f64> {
        (0..=n)
            .map(|k| {
                let u = k as f64 / n as f64;
                match self {
                    Spacing::Uniform | Spacing::Avl(_) => u,
                    Spacing::Cosine if outer_only => (0.5 * PI * u).sin(),
                    Spacing::Cosine => 0.5 * (1.0 - (PI * u).cos()),
                }
            })
            .collect()
    }

    /// The chordwise stations of `n` panels: the 1/4–3/4 rule on the panel edges for
    /// [`Spacing::Uniform`] and [`Spacing::Cosine`], AVL's sub-grid for [`Spacing::Avl`].
    pub fn chord_stations(self, n: usize) -> ChordStations {
        if let Spacing::Avl(p) = self {
            return avl_chord_stations(n, p);
        }
        let edges = self.fractions(n, false);
        let vortex = edges.windows(2).map(|w| w[0] + 0.25 * (w[1] - w[0])).collect();
        let control = edges.windows(2).map(|w| w[0] + 0.75 * (w[1] - w[0])).collect();
        ChordStations { edges, vortex, control }
    }

    fn check(self, field: &'static str) -> Result<(), AeroError> {
        match self {
            Spacing::Avl(p) if !(p.is_finite() && p.abs() <= 3.0) => Err(AeroError::InvalidInput {
                field,
                value: p,
                expected: "an AVL spacing parameter in [-3, 3]",
            }),
            _ => Ok(()),
        }
    }
}

/// How many strips and chordwise panels per semispan (and on the fin).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LatticeSpec {
    /// Spanwise strips per semispan.
    pub n_span: usize,
    /// Chordwise panels per strip.
    pub n_chord: usize,
    /// Spanwise spacing.
    pub span_spacing: Spacing,
    /// Chordwise spacing.
    pub chord_spacing: Spacing,
    /// Strips on the fin (default: `n_span` scaled by fin height over wing semispan, at least 1).
    pub fin_n_span: Option<usize>,
    /// Chordwise panels on the fin (default: `n_chord`).
    pub fin_n_chord: Option<usize>,
}

impl LatticeSpec {
    /// `n_span × n_chord` per semispan with the same spacing in both directions.
    pub fn new(n_span: usize, n_chord: usize, spacing: Spacing) -> Self {
        Self {
            n_span,
            n_chord,
            span_spacing: spacing,
            chord_spacing: spacing,
            fin_n_span: None,
            fin_n_chord: None,
        }
    }

    /// The same lattice with separate spanwise and chordwise spacing.
    pub fn with_spacing(mut self, span_spacing: Spacing, chord_spacing: Spacing) -> Self {
        self.span_spacing = span_spacing;
        self.chord_spacing = chord_spacing;
        self
    }

    /// The same lattice with `factor` times as many panels in both directions (for convergence
    /// studies; the fin counts scale too).
    pub fn refined(mut self, factor: usize) -> Self {
        self.n_span *= factor;
        self.n_chord *= factor;
        self.fin_n_span = self.fin_n_span.map(|n| n * factor);
        self.fin_n_chord = self.fin_n_chord.map(|n| n * factor);
        self
    }
}

/// Which lifting surface a panel or strip belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Surface {
    /// Right wing ($y > 0$).
    RightWing,
    /// Left wing ($y < 0$).
    LeftWing,
    /// Centreline fin ($z > 0$).
    Fin,
}

impl Surface {
    fn name(self) -> &'static str {
        match self {
            Surface::RightWing => "right",
            Surface::LeftWing => "left",
            Surface::Fin => "fin",
        }
    }
}

/// One spanwise strip of panels.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Strip {
    /// The surface it belongs to.
    pub surface: Surface,
    /// Spanwise station of the strip middle (signed; 0 on the fin).
    pub y: f64,
    /// Vertical station of the strip middle (0 on the wing).
    pub z: f64,
    /// Chord at the strip middle.
    pub chord: f64,
    /// Strip width (spanwise, or vertical on the fin).
    pub width: f64,
    /// Index of its first panel.
    pub first: usize,
    /// Number of panels.
    pub count: usize,
}

/// The lattice: one entry per horseshoe vortex in each array (geometry axes).
#[derive(Debug, Clone)]
pub struct Lattice {
    pub(crate) a: Vec<[f64; 3]>,
    pub(crate) b: Vec<[f64; 3]>,
    pub(crate) control: Vec<[f64; 3]>,
    pub(crate) normal: Vec<[f64; 3]>,
    pub(crate) te_x_a: Vec<f64>,
    pub(crate) te_x_b: Vec<f64>,
    pub(crate) core: Vec<f64>,
    /// Where along $A \to B$ the bound leg's force and induced velocity are taken: its
    /// midpoint, or for [`Spacing::Avl`] the control point's spanwise station, as AVL's
    /// `SFFORC` evaluates them at `RV` (on the bound leg, at the strip's control station).
    pub(crate) force_at: Vec<f64>,
    pub(crate) strip_of: Vec<usize>,
    /// Bound-leg end points shared by spanwise neighbours (quarter-chord points on strip edges).
    pub(crate) points: Vec<[f64; 3]>,
    /// Core radius of the trailing leg leaving each shared point.
    pub(crate) point_core: Vec<f64>,
    /// Index into `points` of $A$ and $B$ of each vortex.
    pub(crate) ia: Vec<usize>,
    pub(crate) ib: Vec<usize>,
    strips: Vec<Strip>,
    n_right: usize,
    n_left: usize,
    n_fin: usize,
    symmetric: bool,
    reference: ReferenceValues,
    moment_reference: MomentReference,
    spec: LatticeSpec,
}

/// Panels of one surface before they are joined.
#[derive(Default)]
struct Half {
    a: Vec<[f64; 3]>,
    b: Vec<[f64; 3]>,
    control: Vec<[f64; 3]>,
    normal: Vec<[f64; 3]>,
    te_x_a: Vec<f64>,
    te_x_b: Vec<f64>,
    core: Vec<f64>,
    force_at: Vec<f64>,
    points: Vec<[f64; 3]>,
    point_core: Vec<f64>,
    ia: Vec<usize>,
    ib: Vec<usize>,
    strips: Vec<Strip>,
}

impl Lattice {
    /// Cut the geometry into panels.
    pub fn new(geometry: &Geometry, spec: &LatticeSpec) -> Result<Self, AeroError> {
        check_count("n_span", spec.n_span)?;
        check_count("n_chord", spec.n_chord)?;
        spec.span_spacing.check("sspace")?;
        spec.chord_spacing.check("cspace")?;
        let wing = geometry.wing();
        let semispan = wing.right().semispan();
        let fin_counts = match geometry.fin() {
            Some(f) => {
                let ns = spec
                    .fin_n_span
                    .unwrap_or_else(|| ((spec.n_span as f64 * f.height / semispan).round() as usize).max(1));
                let nc = spec.fin_n_chord.unwrap_or(spec.n_chord);
                check_count("fin_n_span", ns)?;
                check_count("fin_n_chord", nc)?;
                Some((ns, nc))
            }
            None => None,
        };
        let total = 2 * spec.n_span * spec.n_chord + fin_counts.map_or(0, |(s, c)| s * c);
        if total > MAX_VORTICES {
            return Err(AeroError::TooManyPanels {
                field: "total vortices",
                value: total,
                limit: MAX_VORTICES,
            });
        }

        let (si, ci) = (wing.incidence().sin(), wing.incidence().cos());
        let wing_chordwise = [ci, 0.0, -si];
        let right = build_surface(
            wing.right(),
            spec.n_span,
            spec.n_chord,
            spec,
            wing_chordwise,
            Surface::RightWing,
            false,
        )?;
        let symmetric = wing.is_symmetric();
        let left_half = if symmetric {
            right_mirrored(&right)
        } else {
            let l = build_surface(
                wing.left(),
                spec.n_span,
                spec.n_chord,
                spec,
                wing_chordwise,
                Surface::LeftWing,
                false,
            )?;
            right_mirrored(&l)
        };
        let fin = match (geometry.fin(), fin_counts) {
            (Some(f), Some((ns, nc))) => Some(build_surface(
                &f.outline()?,
                ns,
                nc,
                spec,
                [1.0, 0.0, 0.0],
                Surface::Fin,
                true,
            )?),
            _ => None,
        };

        let n_right = right.a.len();
        let n_left = left_half.a.len();
        let n_fin = fin.as_ref().map_or(0, |f| f.a.len());
        let mut lattice = Lattice {
            a: Vec::with_capacity(total),
            b: Vec::with_capacity(total),
            control: Vec::with_capacity(total),
            normal: Vec::with_capacity(total),
            te_x_a: Vec::with_capacity(total),
            te_x_b: Vec::with_capacity(total),
            core: Vec::with_capacity(total),
            force_at: Vec::with_capacity(total),
            strip_of: Vec::with_capacity(total),
            points: Vec::new(),
            point_core: Vec::new(),
            ia: Vec::with_capacity(total),
            ib: Vec::with_capacity(total),
            strips: Vec::new(),
            n_right,
            n_left,
            n_fin,
            symmetric,
            reference: geometry.reference(),
            moment_reference: geometry.moment_reference(),
            spec: *spec,
        };
        for half in [Some(right), Some(left_half), fin].into_iter().flatten() {
            lattice.append(half);
        }
        Ok(lattice)
    }

    fn append(&mut self, half: Half) {
        let offset = self.a.len();
        let point_offset = self.points.len();
        self.ia.extend(half.ia.iter().map(|&k| k + point_offset));
        self.ib.extend(half.ib.iter().map(|&k| k + point_offset));
        self.points.extend(half.points);
        self.point_core.extend(half.point_core);
        let strip_offset = self.strips.len();
        for (k, s) in half.strips.iter().enumerate() {
            let mut s = *s;
            s.first += offset;
            self.strip_of.extend(std::iter::repeat_n(strip_offset + k, s.count));
            self.strips.push(s);
        }
        self.a.extend(half.a);
        self.b.extend(half.b);
        self.control.extend(half.control);
        self.normal.extend(half.normal);
        self.te_x_a.extend(half.te_x_a);
        self.te_x_b.extend(half.te_x_b);
        self.core.extend(half.core);
        self.force_at.extend(half.force_at);
    }

    /// Number of horseshoe vortices.
    pub fn len(&self) -> usize {
        self.a.len()
    }

    /// Whether the lattice is empty (never, for a validated geometry).
    pub fn is_empty(&self) -> bool {
        self.a.is_empty()
    }

    /// Vortices on the right wing, left wing and fin.
    pub fn counts(&self) -> (usize, usize, usize) {
        (self.n_right, self.n_left, self.n_fin)
    }

    /// Whether the left wing is the exact mirror image of the right (panel by panel).
    pub fn is_symmetric(&self) -> bool {
        self.symmetric
    }

    /// Bound-leg start points $A$.
    pub fn bound_a(&self) -> &[[f64; 3]] {
        &self.a
    }

    /// Bound-leg end points $B$.
    pub fn bound_b(&self) -> &[[f64; 3]] {
        &self.b
    }

    /// Control points (three-quarter chord, strip middle).
    pub fn control_points(&self) -> &[[f64; 3]] {
        &self.control
    }

    /// Unit normals of the boundary condition.
    pub fn normals(&self) -> &[[f64; 3]] {
        &self.normal
    }

    /// The strips.
    pub fn strips(&self) -> &[Strip] {
        &self.strips
    }

    /// Reference values carried over from the geometry.
    pub fn reference(&self) -> ReferenceValues {
        self.reference
    }

    /// Moment reference point carried over from the geometry.
    pub fn moment_reference(&self) -> MomentReference {
        self.moment_reference
    }

    /// The spec it was built from.
    pub fn spec(&self) -> &LatticeSpec {
        &self.spec
    }

    /// Bound-leg midpoint of vortex `i`.
    pub(crate) fn mid(&self, i: usize) -> [f64; 3] {
        let (a, b) = (self.a[i], self.b[i]);
        match self.force_at[i] {
            0.5 => [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])],
            t => std::array::from_fn(|c| a[c] + t * (b[c] - a[c])),
        }
    }
}

fn check_count(field: &'static str, n: usize) -> Result<(), AeroError> {
    if n == 0 {
        Err(AeroError::ZeroCount { field })
    } else if n > MAX_PER_DIRECTION {
        Err(AeroError::TooManyPanels {
            field,
            value: n,
            limit: MAX_PER_DIRECTION,
        })
    } else {
        Ok(())
    }
}

/// Spanwise strip edges over the break-point segments of an outline.
fn strip_edges(breaks: &[f64], n: usize, spacing: Spacing) -> Result<Vec<f64>, AeroError> {
    let segments = breaks.len().saturating_sub(1);
    if n < segments {
        return Err(AeroError::TooFewStrips { n_span: n, segments });
    }
    let s = breaks.last().copied().unwrap_or(0.0);
    // largest-remainder allocation with at least one strip per segment, so strip edges fall on
    // every kink of the outline (a panel never straddles a break)
    let ideal: Vec<f64> = breaks.windows(2).map(|w| n as f64 * (w[1] - w[0]) / s).collect();
    let mut alloc: Vec<usize> = ideal.iter().map(|&x| (x.floor() as usize).max(1)).collect();
    let mut sum: usize = alloc.iter().sum();
    while sum < n {
        let k = argmax(ideal.iter().zip(&alloc).map(|(&i, &a)| i - a as f64));
        alloc[k] += 1;
        sum += 1;
    }
    while sum > n {
        let k = argmax(
            ideal
                .iter()
                .zip(&alloc)
                .map(|(&i, &a)| if a > 1 { a as f64 - i } else { f64::NEG_INFINITY }),
        );
        alloc[k] -= 1;
        sum -= 1;
    }
    let mut edges = vec![0.0];
    for (k, w) in breaks.windows(2).enumerate() {
        let t = spacing.fractions(alloc[k], k == 0);
        edges.extend(t.iter().skip(1).map(|&f| w[0] + f * (w[1] - w[0])));
    }
    if let (Some(e), Some(&b)) = (edges.last_mut(), breaks.last()) {
        *e = b;
    }
    Ok(edges)
}

/// Spanwise strip edges and the control-point station of each strip: the strip middle, or AVL's
/// `MAKESURF` placement for [`Spacing::Avl`].
fn strip_stations(breaks: &[f64], n: usize, spacing: Spacing) -> Result<(Vec<f64>, Vec<f64>), AeroError> {
    if let Spacing::Avl(p) = spacing {
        return avl_strip_stations(breaks, n, p);
    }
    let edges = strip_edges(breaks, n, spacing)?;
    let mid = edges.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
    Ok((edges, mid))
}

/// AVL's surface-wide spanwise spacing (`MAKESURF`, `Nspan Sspace` on the `SURFACE` line): a
/// $2N+1$-point [`avl_spacer`] over the semispan gives the strip edges (odd points) and control
/// points (even points); the node nearest each interior break is then moved onto it and the
/// nodes between rescaled linearly ("fudged", in AVL's words), so that no strip straddles a
/// break.
fn avl_strip_stations(breaks: &[f64], n: usize, p: f64) -> Result<(Vec<f64>, Vec<f64>), AeroError> {
    let segments = breaks.len().saturating_sub(1);
    let too_few = AeroError::TooFewStrips { n_span: n, segments };
    let s = breaks.last().copied().unwrap_or(0.0);
    let f = avl_spacer(2 * n + 1, p);
    let mut ypt: Vec<f64> = (0..=n).map(|k| s * f[2 * k]).collect();
    let mut ycp: Vec<f64> = (1..=n).map(|k| s * f[2 * k - 1]).collect();
    ypt[0] = 0.0;
    ypt[n] = s;
    let mut loc = vec![0; breaks.len()];
    for (isec, &yb) in breaks.iter().enumerate().skip(1).take(segments.saturating_sub(1)) {
        let mut best = (0, f64::INFINITY);
        for (k, &y) in ypt.iter().enumerate() {
            if (yb - y).abs() < best.1 {
                best = (k, (yb - y).abs());
            }
        }
        loc[isec] = best.0;
    }
    if let Some(last) = loc.last_mut() {
        *last = n;
    }
    fn rescale(ypt: &mut [f64], ycp: &mut [f64], i1: usize, i2: usize, y0: f64, scale: f64) {
        let y1 = ypt[i1];
        for k in i1..i2 {
            ypt[k] = y0 + scale * (ypt[k] - y1);
            ycp[k] = y0 + scale * (ycp[k] - y1);
        }
    }
    for isec in 1..segments {
        let (i1, i2) = (loc[isec - 1], loc[isec]);
        if i1 >= i2 {
            return Err(too_few);
        }
        let scale = (breaks[isec] - breaks[isec - 1]) / (ypt[i2] - ypt[i1]);
        rescale(&mut ypt, &mut ycp, i1, i2, breaks[isec - 1], scale);
        let (i1, i2) = (loc[isec], loc[isec + 1]);
        if i1 >= i2 {
            return Err(too_few);
        }
        let scale = (ypt[i2] - breaks[isec]) / (ypt[i2] - ypt[i1]);
        rescale(&mut ypt, &mut ycp, i1, i2, breaks[isec], scale);
    }
    if segments > n {
        return Err(too_few);
    }
    Ok((ypt, ycp))
}

fn argmax(values: impl Iterator<Item = f64>) -> usize {
    let mut best = (0, f64::NEG_INFINITY);
    for (k, v) in values.enumerate() {
        if v > best.1 {
            best = (k, v);
        }
    }
    best.0
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// Panels of one surface laid out as a right semispan; `vertical` maps the outline's spanwise
/// coordinate to $z$ (the fin) instead of $y$.
fn build_surface(
    outline: &Outline,
    n_span: usize,
    n_chord: usize,
    spec: &LatticeSpec,
    chordwise: [f64; 3],
    surface: Surface,
    vertical: bool,
) -> Result<Half, AeroError> {
    let (edges, controls) = strip_stations(&outline.breaks(), n_span, spec.span_spacing)?;
    let avl_span = matches!(spec.span_spacing, Spacing::Avl(_));
    let stations = spec.chord_spacing.chord_stations(n_chord);
    let f = &stations.edges;
    let place = |x: f64, s: f64| if vertical { [x, 0.0, s] } else { [x, s, 0.0] };
    let scale = outline.area() / (n_span * n_chord) as f64;
    let mut h = Half::default();
    // shared quarter-chord points: point (e, i) at strip edge e, chordwise row i
    for (e, &se) in edges.iter().enumerate() {
        let (le, c) = (outline.x_le(se), outline.chord(se));
        let inner = if e > 0 { se - edges[e - 1] } else { f64::INFINITY };
        let outer = edges.get(e + 1).map_or(f64::INFINITY, |&s1| s1 - se);
        for i in 0..n_chord {
            let q = stations.vortex[i];
            h.points.push(place(le + q * c, se));
            h.point_core.push(CORE_FRACTION * inner.min(outer));
        }
    }
    for (k, w) in edges.windows(2).enumerate() {
        let (s0, s1) = (w[0], w[1]);
        let (le0, te0) = (outline.x_le(s0), outline.x_te(s0));
        let (le1, te1) = (outline.x_le(s1), outline.x_te(s1));
        let (c0, c1) = (te0 - le0, te1 - le1);
        let sm = 0.5 * (s0 + s1);
        h.strips.push(Strip {
            surface,
            y: if vertical { 0.0 } else { sm },
            z: if vertical { sm } else { 0.0 },
            chord: 0.5 * (c0 + c1),
            width: s1 - s0,
            first: h.a.len(),
            count: n_chord,
        });
        for i in 0..n_chord {
            let (fa, fb) = (f[i], f[i + 1]);
            let t = stations.control[i];
            let (ja, jb) = (k * n_chord + i, (k + 1) * n_chord + i);
            let (a, b) = (h.points[ja], h.points[jb]);
            // the control point lies on the panel's own straight edges at mid-strip (AVL: at its
            // own spanwise station, the same straight edges)
            let (x_cp, y_cp) = if avl_span {
                let fc = (controls[k] - s0) / (s1 - s0);
                ((1.0 - fc) * (le0 + t * c0) + fc * (le1 + t * c1), controls[k])
            } else {
                (0.5 * ((le0 + t * c0) + (le1 + t * c1)), sm)
            };
            let cp = place(x_cp, y_cp);
            let l = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let n = cross(chordwise, l);
            let nn = norm(n);
            // planar quadrilateral area from its diagonals
            let p00 = [le0 + fa * c0, s0];
            let p01 = [le0 + fb * c0, s0];
            let p10 = [le1 + fa * c1, s1];
            let p11 = [le1 + fb * c1, s1];
            let d1 = [p11[0] - p00[0], p11[1] - p00[1]];
            let d2 = [p10[0] - p01[0], p10[1] - p01[1]];
            let area = 0.5 * (d1[0] * d2[1] - d1[1] * d2[0]).abs();
            let has_area = area > ZERO_AREA_REL * scale && nn > 0.0;
            if !has_area {
                return Err(AeroError::ZeroAreaPanel {
                    side: surface.name(),
                    strip: k,
                    chordwise: i,
                    area,
                });
            }
            h.a.push(a);
            h.b.push(b);
            h.control.push(cp);
            h.normal.push([n[0] / nn, n[1] / nn, n[2] / nn]);
            h.te_x_a.push(te0);
            h.te_x_b.push(te1);
            h.core.push(CORE_FRACTION * (s1 - s0));
            h.force_at
                .push(if avl_span { (controls[k] - s0) / (s1 - s0) } else { 0.5 });
            h.ia.push(ja);
            h.ib.push(jb);
        }
    }
    Ok(h)
}

/// Mirror a right-semispan surface into a left wing: $A_L = M B_R$, $B_L = M A_R$ keeps the bound
/// leg pointing to the right, and $\hat n_L = M\hat n_R$ ($M$ = reflection $y\to -y$).
fn right_mirrored(r: &Half) -> Half {
    let m = |p: [f64; 3]| [p[0], -p[1], p[2]];
    Half {
        a: r.b.iter().map(|&p| m(p)).collect(),
        b: r.a.iter().map(|&p| m(p)).collect(),
        control: r.control.iter().map(|&p| m(p)).collect(),
        normal: r.normal.iter().map(|&p| m(p)).collect(),
        te_x_a: r.te_x_b.clone(),
        te_x_b: r.te_x_a.clone(),
        core: r.core.clone(),
        // A and B swap: the same station, measured from the other end
        force_at: r.force_at.iter().map(|&t| if t == 0.5 { t } else { 1.0 - t }).collect(),
        points: r.points.iter().map(|&p| m(p)).collect(),
        point_core: r.point_core.clone(),
        ia: r.ib.clone(),
        ib: r.ia.clone(),
        strips: r
            .strips
            .iter()
            .map(|s| Strip {
                surface: Surface::LeftWing,
                y: -s.y,
                ..*s
            })
            .collect(),
    }
}
