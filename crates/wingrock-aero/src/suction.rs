//! Leading-edge and side-edge suction of the potential solution, per station and per side
//! (the input of Polhamus' suction analogy, [`crate::vortex_lift`]).
//!
//! **Method: Lamar's vortex-lattice suction analogy** (J. E. Lamar and B. B. Gloss, NASA TN D-7921,
//! 1975; the lattice of R. J. Margason and J. E. Lamar, NASA TN D-6142, 1971). The thrust of each
//! chordwise row (one strip) is the in-plane Kutta–Joukowski force on its bound legs, evaluated
//! with the full local velocity at the leg midpoints. For a planar wing only the normal velocity
//! $w$ gives an in-plane force on an in-plane leg $\vec l$:
//!
//! $$T_j = \rho\sum_{i\in j}\Gamma_i\,w_i\,l_{y,i}\quad\text{(forward, body } x\text{)},\qquad
//!   S_j = \frac{T_j}{\cos\Lambda_j},$$
//!
//! with $\Lambda_j$ the leading-edge sweep across strip $j$ and $S_j$ the suction force of the
//! strip, normal to its leading edge (Polhamus, NASA TN D-3767, 1966: $C_S = C_T/\cos\Lambda$).
//! In 2-D the chordwise sum is exact: the mutual forces of the bound vortices cancel in pairs, and
//! what is left is $\rho\Gamma V\sin\alpha$, the flat-plate leading-edge suction.
//!
//! *Why Lamar's method and not Lan's quasi-vortex-lattice (QVLM, C. E. Lan, J. Aircraft 11(9),
//! 1974):* the QVLM needs its own chordwise (Chebyshev) lattice and an extra leading-edge
//! singularity row; Lamar's method is a post-processing of the lattice the crate already has,
//! and its strip thrusts add up **exactly** to the potential $C_X$ (tested), so the analogy keeps
//! the potential solution's force balance. Its known weakness is slow convergence of the
//! spanwise distribution near a pointed tip (Lamar & Gloss); the sensitivity study in
//! `docs/validation/vortex-lift.md` quantifies it.
//!
//! **Side edges.** On a cropped tip the chordwise vorticity on the side edge (the on-surface
//! outboard trailing legs of the tip strip) carries the outward force
//! $F_{se} = \rho\,\Gamma_i\,(\vec U\times\vec g_i)_y$ (Lamar, NASA TR R-428, 1974: the side-edge
//! suction). On a pointed tip these legs have zero length and $F_{se} = 0$.
//!
//! **Sideslip.** For a planar wing the circulation does not depend on β when the trailing legs
//! stay along body $x$ (the boundary condition sees only normal velocities), so the leading-edge
//! suction is symmetric in β to first order. The sideslip asymmetry of the suction comes from the
//! wake, which follows the freestream: behind the trailing edge the legs turn by
//! $\psi = \operatorname{atan2}(-\sin\beta,\ \cos\alpha\cos\beta)$ in the wing plane. It is taken to
//! first order in ψ with the same LU factors:
//! $\Gamma(\psi) = \Gamma_0 - \psi A_0^{-1}A_1\Gamma_0$, $A_1 = \partial A/\partial\psi$, and the
//! induced normal velocity at the bound legs likewise. Each unit field then has a second set of
//! thrust tables, so the strip thrust is $T_j = k^T(Q_j + \psi Q'_j)k$. The Prandtl–Glauert
//! stretch is not applied to this first-order term (it is a correction to a correction).
//!
//! Units: geometry axes inside ($x$ aft, $y$ right, $z$ up), $\rho = V = 1$; the coefficient
//! of a force $F$ is $2F/S$.

use crate::error::AeroError;
use crate::kernels::semi_infinite_velocity;
use crate::lattice::Surface;
use crate::model::AeroModel;
use crate::solve::{UNIT_FIELDS, unit_velocity};
use faer::Mat;
use serde::{Deserialize, Serialize};

/// Step of the central difference in the wake yaw angle ψ (rad) for $\partial A/\partial\psi$.
/// The kernel is smooth in ψ; the truncation error $\delta^2 v'''/6 \approx 10^{-12}$ relative and
/// the rounding error $\varepsilon/\delta \approx 2\times10^{-10}$ are both far below the
/// first-order model error $O(\psi^2)$.
const WAKE_YAW_STEP: f64 = 1e-6;

type Quadratic = [[f64; UNIT_FIELDS]; UNIT_FIELDS];

/// Which semispan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Side {
    /// Right wing, $y > 0$.
    Right,
    /// Left wing, $y < 0$.
    Left,
}

impl Side {
    /// $+1$ on the right, $-1$ on the left (the outboard direction in $y$).
    pub fn sign(self) -> f64 {
        match self {
            Side::Right => 1.0,
            Side::Left => -1.0,
        }
    }
}

/// One leading-edge station: the leading edge across one wing strip (geometry axes).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LeadingEdgeStation {
    /// The semispan.
    pub side: Side,
    /// Index of the strip in [`Lattice::strips`](crate::lattice::Lattice::strips).
    pub strip: usize,
    /// Signed spanwise station of the strip middle.
    pub y: f64,
    /// Leading-edge $x$ at the strip middle.
    pub x_le: f64,
    /// Leading-edge $x$ at the inboard and outboard strip edges.
    pub x_le_edges: [f64; 2],
    /// Leading-edge sweep across the strip, rad (aft positive).
    pub sweep: f64,
    /// Length of the leading edge across the strip.
    pub length: f64,
    /// $\int_{x_{apex}}^{x_{le}} s(x)\,dx$, the local-semispan integral from the apex to this
    /// station (for the vortex-core displacement of [`crate::vortex_lift`]).
    pub semispan_integral: f64,
}

/// The outboard on-surface trailing leg of one tip-strip panel (a side-edge element).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SideEdgeElement {
    /// The semispan.
    pub side: Side,
    /// Vortex index.
    pub vortex: usize,
    /// Leg midpoint (geometry axes).
    pub midpoint: [f64; 3],
    /// $x$ at its forward and aft ends.
    pub x_range: [f64; 2],
}

/// Suction of one state: every number dimensional ($\rho = V = 1$), geometry axes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SuctionDistribution {
    /// Strip thrust $T_j$ (forward positive), one per [`LeadingEdgeStation`].
    pub thrust: Vec<f64>,
    /// Suction $S_j = T_j/\cos\Lambda_j$, normal to the leading edge.
    pub suction: Vec<f64>,
    /// Sign of the strip's circulation (the side of the wing the vortex sits on: $+1$ upper).
    pub lift_sign: Vec<f64>,
    /// Side-edge force $F_{se}$, outboard positive, one per [`SideEdgeElement`].
    pub side_edge: Vec<f64>,
    /// Sign of the circulation of each side-edge element.
    pub side_edge_sign: Vec<f64>,
}

/// The suction tables of one model: quadratic forms in the unit-field weights $k$, built once.
#[derive(Debug, Clone)]
pub struct SuctionModel {
    stations: Vec<LeadingEdgeStation>,
    thrust: Vec<Quadratic>,
    thrust_wake: Vec<Quadratic>,
    circulation: Vec<[f64; UNIT_FIELDS]>,
    circulation_wake: Vec<[f64; UNIT_FIELDS]>,
    side_edges: Vec<SideEdgeElement>,
    side_force: Vec<Quadratic>,
    side_force_wake: Vec<Quadratic>,
    side_circulation: Vec<[f64; UNIT_FIELDS]>,
    area: f64,
}

fn quadratic(q: &Quadratic, k: &[f64; UNIT_FIELDS]) -> f64 {
    let mut s = 0.0;
    for a in 0..UNIT_FIELDS {
        if k[a] == 0.0 {
            continue;
        }
        for b in 0..UNIT_FIELDS {
            s += k[a] * k[b] * q[a][b];
        }
    }
    s
}

fn linear(c: &[f64; UNIT_FIELDS], k: &[f64; UNIT_FIELDS]) -> f64 {
    (0..UNIT_FIELDS).map(|a| c[a] * k[a]).sum()
}

/// The wake yaw angle $\psi = \operatorname{atan2}(-\sin\beta,\ \cos\alpha\cos\beta)$ (rad): the
/// direction of the freestream projected on the wing plane, geometry axes (β > 0, wind from the
/// right, turns the wake to the left).
pub fn wake_yaw(alpha: f64, beta: f64) -> f64 {
    (-beta.sin()).atan2(alpha.cos() * beta.cos())
}

impl SuctionModel {
    /// Build the tables of `model` (one extra pass over the lattice for the first-order wake
    /// yaw: two Biot–Savart evaluations per shared point and target, and six solves).
    pub fn new(model: &AeroModel) -> Result<Self, AeroError> {
        let lattice = model.lattice();
        let unit = model.unit_solutions();
        let n = lattice.len();
        let wing = model.geometry().wing();
        let d0 = unit.wake_direction;

        // TE point of every shared point: where its trailing line leaves the surface.
        let mut te_x = vec![f64::NAN; lattice.points.len()];
        for i in 0..n {
            te_x[lattice.ia[i]] = lattice.te_x_a[i];
            te_x[lattice.ib[i]] = lattice.te_x_b[i];
        }
        let te_point = |e: usize| {
            let p = lattice.points[e];
            let t = (te_x[e] - p[0]) / d0[0];
            [p[0] + t * d0[0], p[1] + t * d0[1], p[2] + t * d0[2]]
        };
        let te_points: Vec<[f64; 3]> = (0..lattice.points.len()).map(te_point).collect();

        // ∂/∂ψ of the semi-infinite wake lines leaving the TE points, seen from a target.
        let yawed = |psi: f64| {
            let c = (d0[0] * d0[0] + d0[1] * d0[1]).sqrt();
            [c * psi.cos(), c * psi.sin(), d0[2]]
        };
        let (dp, dm) = (yawed(WAKE_YAW_STEP), yawed(-WAKE_YAW_STEP));
        let wake_derivative = |x: [f64; 3], out: &mut Vec<[f64; 3]>| {
            out.clear();
            for (e, &te) in te_points.iter().enumerate() {
                let core = lattice.point_core[e];
                let vp = semi_infinite_velocity(x, te, dp, core);
                let vm = semi_infinite_velocity(x, te, dm, core);
                let s = 0.5 / WAKE_YAW_STEP;
                out.push([(vp[0] - vm[0]) * s, (vp[1] - vm[1]) * s, (vp[2] - vm[2]) * s]);
            }
        };
        let gamma = &unit.gamma;
        let mut scratch = Vec::with_capacity(te_points.len());
        // rhs = −A1 Γ_f for the six unit fields
        let mut rhs = Mat::<f64>::zeros(n, UNIT_FIELDS);
        for i in 0..n {
            wake_derivative(lattice.control[i], &mut scratch);
            let nv = lattice.normal[i];
            for j in 0..n {
                let (a, b) = (scratch[lattice.ia[j]], scratch[lattice.ib[j]]);
                let v = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                let a1 = nv[0] * v[0] + nv[1] * v[1] + nv[2] * v[2];
                if a1 != 0.0 {
                    for f in 0..UNIT_FIELDS {
                        rhs[(i, f)] -= a1 * gamma[j][f];
                    }
                }
            }
        }
        let g_wake = model.influence().solve(&rhs)?;
        let induced_wake = model.influence().induced_at_bound(&g_wake);

        let mut stations = Vec::new();
        let mut thrust = Vec::new();
        let mut thrust_wake = Vec::new();
        let mut circulation = Vec::new();
        let mut circulation_wake = Vec::new();
        let mut side_edges = Vec::new();
        let mut side_force = Vec::new();
        let mut side_force_wake = Vec::new();
        let mut side_circulation = Vec::new();
        let strips = lattice.strips();
        let tip_strip = |surface: Surface| {
            strips
                .iter()
                .enumerate()
                .filter(|(_, s)| s.surface == surface)
                .max_by(|a, b| a.1.y.abs().total_cmp(&b.1.y.abs()))
                .map(|(k, _)| k)
        };
        let tips = [tip_strip(Surface::RightWing), tip_strip(Surface::LeftWing)];
        for (k, strip) in strips.iter().enumerate() {
            let (side, outline) = match strip.surface {
                Surface::RightWing => (Side::Right, wing.right()),
                Surface::LeftWing => (Side::Left, wing.left()),
                Surface::Fin => continue,
            };
            let ya = strip.y.abs();
            let (y0, y1) = (ya - 0.5 * strip.width, ya + 0.5 * strip.width);
            let (x0, x1) = (outline.x_le(y0), outline.x_le(y1));
            let sweep = (x1 - x0).atan2(y1 - y0);
            let length = ((x1 - x0).powi(2) + (y1 - y0).powi(2)).sqrt();
            let x_le = outline.x_le(ya);
            stations.push(LeadingEdgeStation {
                side,
                strip: k,
                y: strip.y,
                x_le,
                x_le_edges: [x0, x1],
                sweep,
                length,
                semispan_integral: semispan_integral(outline, x_le),
            });
            let mut q0 = [[0.0; UNIT_FIELDS]; UNIT_FIELDS];
            let mut q1 = [[0.0; UNIT_FIELDS]; UNIT_FIELDS];
            let mut c0 = [0.0; UNIT_FIELDS];
            let mut c1 = [0.0; UNIT_FIELDS];
            for i in strip.first..strip.first + strip.count {
                let mid = lattice.mid(i);
                let ly = lattice.b[i][1] - lattice.a[i][1];
                wake_derivative(mid, &mut scratch);
                // induced normal velocity change at the bound leg: W0 G + W1 Γ
                let mut dw = [0.0; UNIT_FIELDS];
                for f in 0..UNIT_FIELDS {
                    dw[f] = induced_wake[f][i][2];
                }
                for j in 0..n {
                    let (a, b) = (scratch[lattice.ia[j]], scratch[lattice.ib[j]]);
                    let w1 = b[2] - a[2];
                    if w1 != 0.0 {
                        for f in 0..UNIT_FIELDS {
                            dw[f] += w1 * gamma[j][f];
                        }
                    }
                }
                let mut w = [0.0; UNIT_FIELDS];
                for f in 0..UNIT_FIELDS {
                    w[f] = unit_velocity(f, mid, lattice)[2] + unit.induced[i][f][2];
                }
                for a in 0..UNIT_FIELDS {
                    c0[a] += gamma[i][a];
                    c1[a] += g_wake[(i, a)];
                    for b in 0..UNIT_FIELDS {
                        q0[a][b] += ly * gamma[i][a] * w[b];
                        q1[a][b] += ly * (g_wake[(i, a)] * w[b] + gamma[i][a] * dw[b]);
                    }
                }
            }
            thrust.push(q0);
            thrust_wake.push(q1);
            circulation.push(c0);
            circulation_wake.push(c1);

            if tips.contains(&Some(k)) {
                for i in strip.first..strip.first + strip.count {
                    let (p, x_te) = match side {
                        Side::Right => (lattice.b[i], lattice.te_x_b[i]),
                        Side::Left => (lattice.a[i], lattice.te_x_a[i]),
                    };
                    let t = (x_te - p[0]) / d0[0];
                    let te = [p[0] + t * d0[0], p[1] + t * d0[1], p[2] + t * d0[2]];
                    // D's orientation: right B-leg runs aft (te − b), left A-leg forward (a − te)
                    let g = match side {
                        Side::Right => [te[0] - p[0], te[1] - p[1], te[2] - p[2]],
                        Side::Left => [p[0] - te[0], p[1] - te[1], p[2] - te[2]],
                    };
                    let pm = [0.5 * (p[0] + te[0]), 0.5 * (p[1] + te[1]), 0.5 * (p[2] + te[2])];
                    let mut f0 = [[0.0; UNIT_FIELDS]; UNIT_FIELDS];
                    let mut f1 = [[0.0; UNIT_FIELDS]; UNIT_FIELDS];
                    for b in 0..UNIT_FIELDS {
                        let u = unit_velocity(b, pm, lattice);
                        let fy = u[2] * g[0] - u[0] * g[2];
                        for a in 0..UNIT_FIELDS {
                            f0[a][b] = gamma[i][a] * fy;
                            f1[a][b] = g_wake[(i, a)] * fy;
                        }
                    }
                    side_edges.push(SideEdgeElement {
                        side,
                        vortex: i,
                        midpoint: pm,
                        x_range: [p[0].min(te[0]), p[0].max(te[0])],
                    });
                    side_force.push(f0);
                    side_force_wake.push(f1);
                    side_circulation.push(gamma[i]);
                }
            }
        }
        Ok(Self {
            stations,
            thrust,
            thrust_wake,
            circulation,
            circulation_wake,
            side_edges,
            side_force,
            side_force_wake,
            side_circulation,
            area: lattice.reference().area,
        })
    }

    /// The leading-edge stations (right wing root to tip, then left wing root to tip).
    pub fn stations(&self) -> &[LeadingEdgeStation] {
        &self.stations
    }

    /// The side-edge elements (empty parts for pointed tips have zero force).
    pub fn side_edges(&self) -> &[SideEdgeElement] {
        &self.side_edges
    }

    /// The suction at unit-field weights `k` (see [`crate::FlightState::weights`]) with the wake
    /// yawed by `wake_yaw` (rad, first order; 0 for the body-axis wake of the potential solution).
    pub fn distribution(&self, k: &[f64; UNIT_FIELDS], wake_yaw: f64) -> SuctionDistribution {
        let ns = self.stations.len();
        let mut thrust = Vec::with_capacity(ns);
        let mut suction = Vec::with_capacity(ns);
        let mut lift_sign = Vec::with_capacity(ns);
        for (j, st) in self.stations.iter().enumerate() {
            let mut t = quadratic(&self.thrust[j], k);
            let mut c = linear(&self.circulation[j], k);
            if wake_yaw != 0.0 {
                t += wake_yaw * quadratic(&self.thrust_wake[j], k);
                c += wake_yaw * linear(&self.circulation_wake[j], k);
            }
            thrust.push(t);
            suction.push(t / st.sweep.cos());
            lift_sign.push(if c < 0.0 { -1.0 } else { 1.0 });
        }
        let mut side_edge = Vec::with_capacity(self.side_edges.len());
        let mut side_edge_sign = Vec::with_capacity(self.side_edges.len());
        for (e, el) in self.side_edges.iter().enumerate() {
            let mut f = quadratic(&self.side_force[e], k);
            if wake_yaw != 0.0 {
                f += wake_yaw * quadratic(&self.side_force_wake[e], k);
            }
            side_edge.push(f * el.side.sign());
            side_edge_sign.push(if linear(&self.side_circulation[e], k) < 0.0 {
                -1.0
            } else {
                1.0
            });
        }
        SuctionDistribution {
            thrust,
            suction,
            lift_sign,
            side_edge,
            side_edge_sign,
        }
    }

    /// The total leading-edge thrust coefficient $C_T = 2\sum_j T_j/S$ of a distribution
    /// (equals the potential $C_X$ of a planar wing without fin at zero wake yaw).
    pub fn thrust_coefficient(&self, d: &SuctionDistribution) -> f64 {
        2.0 * d.thrust.iter().sum::<f64>() / self.area
    }

    /// The total suction coefficient $C_S = 2\sum_j S_j/S$ on one side (`None`: both).
    pub fn suction_coefficient(&self, d: &SuctionDistribution, side: Option<Side>) -> f64 {
        let s: f64 = self
            .stations
            .iter()
            .zip(&d.suction)
            .filter(|(st, _)| side.is_none_or(|x| st.side == x))
            .map(|(_, s)| s)
            .sum();
        2.0 * s / self.area
    }
}

/// $\int_{x_{apex}}^{x} s(x')\,dx'$ for one semispan outline, with $s(x')$ the local semispan
/// (the largest $y$ whose leading edge lies ahead of $x'$), by the trapezoidal rule on 200
/// intervals (the integrand is piecewise linear, so the error is below $10^{-5}$ relative for
/// outlines with a few break points).
fn semispan_integral(outline: &crate::geometry::Outline, x: f64) -> f64 {
    let apex = outline.x_le(0.0);
    if x <= apex {
        return 0.0;
    }
    let s_max = outline.semispan();
    let local = |xp: f64| {
        // bisection on the monotone x_le(y) (leading edges swept back); a forward-swept part
        // only makes the local semispan the largest y reached so far
        let (mut lo, mut hi) = (0.0, s_max);
        if outline.x_le(s_max) <= xp {
            return s_max;
        }
        for _ in 0..60 {
            let m = 0.5 * (lo + hi);
            if outline.x_le(m) <= xp { lo = m } else { hi = m }
        }
        lo
    };
    let n = 200;
    let h = (x - apex) / n as f64;
    let mut sum = 0.5 * (local(apex) + local(x));
    for k in 1..n {
        sum += local(apex + k as f64 * h);
    }
    sum * h
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The first-order wake-yaw tables against an exact solve with the wake behind the trailing
    /// edge turned by ψ (dense assembly from the public kernels). The first-order change is
    /// $O(\psi)$ and its error $O(\psi^2)$, so at ψ = 0.03 rad the error must be a few per cent of
    /// the change (bound 5 %; measured 1.0 %: 7.9e-5 against 7.9e-3 of the largest strip thrust).
    /// This is what fixes the sign of the sideslip asymmetry of the suction.
    #[test]
    fn first_order_wake_yaw_matches_an_exact_yawed_wake() {
        use crate::geometry::{Geometry, MomentReference, ReferenceOverrides, Wing};
        use crate::influence_matrix::{LuFactor, SolverOptions};
        use crate::kernels::segment_velocity;
        use crate::lattice::{LatticeSpec, Spacing};
        use crate::solve::FlightState;
        let g = Geometry::new(
            Wing::delta(76f64.to_radians(), 1.0).unwrap(),
            None,
            MomentReference::new(0.6, 0.0, 0.0).unwrap(),
            ReferenceOverrides::default(),
        )
        .unwrap();
        let m = AeroModel::new(g, &LatticeSpec::new(6, 4, Spacing::Uniform), &SolverOptions::default()).unwrap();
        let sm = SuctionModel::new(&m).unwrap();
        let lat = m.lattice();
        let n = lat.len();
        let state = FlightState::steady(20f64.to_radians(), 0.0).unwrap();
        let k = state.weights();
        let psi = 0.03f64;
        let d = [psi.cos(), psi.sin(), 0.0];
        let hs = |p: [f64; 3], j: usize| {
            let (a, b) = (lat.a[j], lat.b[j]);
            let ta = [lat.te_x_a[j], a[1], a[2]];
            let tb = [lat.te_x_b[j], b[1], b[2]];
            let (ca, cb) = (lat.point_core[lat.ia[j]], lat.point_core[lat.ib[j]]);
            let v = [
                segment_velocity(p, a, b, lat.core[j]),
                segment_velocity(p, b, tb, cb),
                semi_infinite_velocity(p, tb, d, cb),
                segment_velocity(p, a, ta, ca),
                semi_infinite_velocity(p, ta, d, ca),
            ];
            std::array::from_fn::<f64, 3, _>(|q| v[0][q] + v[1][q] + v[2][q] - v[3][q] - v[4][q])
        };
        let a = Mat::from_fn(n, n, |i, j| {
            let v = hs(lat.control[i], j);
            (0..3).map(|q| v[q] * lat.normal[i][q]).sum::<f64>()
        });
        let mut gamma = Mat::from_fn(n, 1, |i, _| {
            -(0..UNIT_FIELDS)
                .map(|f| k[f] * unit_velocity(f, lat.control[i], lat)[2] * lat.normal[i][2])
                .sum::<f64>()
        });
        LuFactor::new(a, faer::Par::Seq)
            .unwrap()
            .solve_in_place(&mut gamma)
            .unwrap();
        let exact: Vec<f64> = sm
            .stations()
            .iter()
            .map(|st| {
                let s = lat.strips()[st.strip];
                (s.first..s.first + s.count)
                    .map(|i| {
                        let mid = lat.mid(i);
                        let mut w: f64 = (0..UNIT_FIELDS).map(|f| k[f] * unit_velocity(f, mid, lat)[2]).sum();
                        for j in 0..n {
                            w += hs(mid, j)[2] * gamma[(j, 0)];
                        }
                        gamma[(i, 0)] * w * (lat.b[i][1] - lat.a[i][1])
                    })
                    .sum()
            })
            .collect();
        let first = sm.distribution(&k, psi);
        let zero = sm.distribution(&k, 0.0);
        let scale = zero.thrust.iter().fold(0.0f64, |m, t| m.max(t.abs()));
        let (mut change, mut worst) = (0.0f64, 0.0f64);
        for j in 0..exact.len() {
            worst = worst.max((first.thrust[j] - exact[j]).abs() / scale);
            change = change.max((exact[j] - zero.thrust[j]).abs() / scale);
        }
        assert!(
            worst < 0.05 * change,
            "first-order error {worst} against a change of {change}"
        );
    }

    #[test]
    fn wake_yaw_follows_the_projected_freestream() {
        assert_eq!(wake_yaw(0.3, 0.0), 0.0);
        let b = 0.1f64;
        assert!((wake_yaw(0.0, b) + b).abs() < 1e-15);
        // at incidence the in-plane component cos α shrinks, so the yaw grows
        assert!(wake_yaw(0.5, b) < -b);
    }
}
