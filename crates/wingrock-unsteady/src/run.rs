//! Stage 5: time marching, in the wing-fixed frame.
//!
//! One step $n\to n+1$ (Katz & Plotkin, *Low-Speed Aerodynamics*, 2nd ed., 2001, §13.12, with the
//! free-flight sub-iteration of PteraSoftware's coupled solver as the model for free roll):
//!
//! 1. **Wake velocities.** The fluid velocity relative to the wing at every wake node and edge node,
//!    $\vec V_b(\phi_n) + \vec u_{bound+wake} - \vec\omega_n\times(\vec r-\vec r_{ref})$, with the
//!    wake core on every segment.
//! 2. **Convection and shedding** (first-order explicit Euler): every free node moves by
//!    $\Delta t$ times its velocity; the edge nodes release a new row at their own velocity, and the
//!    new ring row takes the edge rings' circulation $\Gamma_n$; rows beyond `wake_length` go to
//!    the far wake.
//! 3. **Bound solve.** The influence matrix is factored once (the wing is rigid). The wake's normal
//!    wash at the control points gives one solve per step, $\Gamma_w$; every other term is linear in
//!    $\vec V_b$ and $p$, so
//!    $\Gamma(\phi,p) = \Gamma_w + V_{b,x}\Gamma_x + V_{b,y}\Gamma_y + V_{b,z}\Gamma_z + p\,\Gamma_p$
//!    with four unit solutions computed once.
//! 4. **Motion.** Prescribed, or free to roll: $\phi$ and $p$ at $n+1$ from the second-order
//!    backward difference (BDF2, L-stable, so the added mass through $\dot\Gamma$ cannot destabilise
//!    it), with $\dot\Gamma$ from the same BDF2, and the roll equation solved to its tolerance by
//!    secant sub-iterations on $p_{n+1}$ against the frozen wake of step 2: the strong coupling.
//! 5. **Loads** at $n+1$ ([`crate::loads`]).

use crate::biot_savart::{SegmentSet, SemiInfiniteSet, SingleSegmentSet, induced_velocities};
use crate::cycle::{CycleMeasurement, CycleTracker, Verdict};
use crate::error::UnsteadyError;
use crate::loads::{Coefficients, coefficients};
use crate::motion::{Motion, body_freestream};
use crate::options::{FarWake, Precision, UnsteadyOptions, WakePenetration};
use crate::ring_lattice::{BoundSegment, RingLattice, cross, dot, norm, segment_gamma, sub};
use crate::wake::{Sheet, SheetKind};
use faer::Mat;
use faer::linalg::solvers::{PartialPivLu, Solve};
use serde::Serialize;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use wingrock_aero::kernels::segment_velocity;
use wingrock_aero::{Geometry, LatticeSpec};

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RunStatus {
    /// A prescribed motion ran for its duration.
    Completed,
    /// Free roll settled on a limit cycle.
    LimitCycle,
    /// Free roll decayed below the amplitude floor.
    Decays,
    /// Free roll passed 90°.
    Diverges,
    /// Free roll neither settled, decayed nor diverged within its time budget.
    Unsettled,
}

/// Most wake snapshots one run keeps ([`UnsteadyLattice::run_saving`]): a thousand sheets of a
/// few thousand nodes each is tens of megabytes, the most a ParaView series needs.
pub const MAX_SNAPSHOTS: usize = 1000;

/// Time histories, one entry per step (including $t = 0$ for the prescribed state).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct History {
    /// $tV/c_r$.
    pub time: Vec<f64>,
    /// Roll angle, rad.
    pub phi: Vec<f64>,
    /// Roll rate $p' = pc_r/V$.
    pub p: Vec<f64>,
    /// Coefficients per step.
    pub coefficients: Vec<Coefficients>,
}

/// Positions and strengths of the wake at the end of a run (for plots and files).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WakeSnapshot {
    /// One entry per sheet.
    pub sheets: Vec<SheetSnapshot>,
    /// Bound nodes (root-chord units), row-major `(n_rows + 1) x (n_cols + 1)`.
    pub bound_nodes: Vec<[f64; 3]>,
    /// Bound rows and columns of rings.
    pub bound_shape: (usize, usize),
    /// Bound ring circulations.
    pub bound_gamma: Vec<f64>,
}

/// One sheet's nodes (newest row first) and ring strengths.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SheetSnapshot {
    /// Which edge.
    pub kind: SheetKind,
    /// Edge node positions.
    pub edge: Vec<[f64; 3]>,
    /// Free node rows, newest first.
    pub rows: Vec<Vec<[f64; 3]>>,
    /// Ring strengths in the lattice's sign convention, newest first.
    pub gamma: Vec<Vec<f64>>,
}

/// Work counters of a run.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct RunStats {
    /// Steps taken.
    pub steps: usize,
    /// Largest number of wake rings held.
    pub wake_rings: usize,
    /// Largest number of sub-iterations in one step.
    pub max_sub_iterations: usize,
    /// Mean sub-iterations per free-roll step.
    pub mean_sub_iterations: f64,
    /// Wake-node moves that passed through the wing (the node's path crossed the wing's plane
    /// inside the bound lattice), summed over the run: a thin-sheet wake has no rule that keeps
    /// its nodes out of the wing, so this says how often it happened.
    pub wake_crossings: usize,
}

/// The result of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunOutcome {
    /// The motion's name.
    pub motion: &'static str,
    /// How it ended.
    pub status: RunStatus,
    /// Time histories.
    pub history: History,
    /// The last measured cycle (free roll).
    pub cycle: Option<CycleMeasurement>,
    /// The wake at the end.
    pub wake: WakeSnapshot,
    /// The wake every `save_every` steps, with its time $tV/c_r$ ([`UnsteadyLattice::run_saving`];
    /// empty from [`UnsteadyLattice::run`]).
    pub snapshots: Vec<(f64, WakeSnapshot)>,
    /// Work counters.
    pub stats: RunStats,
}

/// Progress of a run, reported once per step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Step index.
    pub step: usize,
    /// $tV/c_r$.
    pub time: f64,
    /// The time at which the run ends (the budget for free roll).
    pub end_time: f64,
    /// Roll angle, rad.
    pub phi: f64,
    /// Wake-node moves through the wing so far ([`RunStats::wake_crossings`]).
    pub wake_crossings: usize,
}

/// The factored ring lattice of one wing at one angle of attack, ready to march.
#[derive(Debug)]
pub struct UnsteadyLattice {
    lattice: RingLattice,
    segments: Vec<BoundSegment>,
    mid: Vec<[f64; 3]>,
    vec: Vec<[f64; 3]>,
    /// The bound rings' influence matrix (normal wash at control points per unit circulation).
    aic: Mat<f64>,
    /// Right-hand sides of the four unit fields $V_{b,x}, V_{b,y}, V_{b,z}, p$.
    unit_rhs: [Vec<f64>; 4],
    /// Bound-induced normal velocity at segment midpoints per unit ring circulation,
    /// row-major `n_seg x n_ring` (the planar lattice induces only $w$ in its own plane).
    bound_w: Vec<f64>,
    /// The influence matrix factored once, with its four unit solutions and their normal wash at
    /// the segment midpoints: every step uses them unless a newest wake ring is implicit.
    lu: PartialPivLu<f64>,
    unit: [Vec<f64>; 4],
    unit_w: [Vec<f64>; 4],
    options: UnsteadyOptions,
    core: f64,
    alpha: f64,
    /// Set from another thread to stop every run on this lattice before its next step
    /// ([`UnsteadyError::Cancelled`]); not part of the numerical setup.
    cancel: Option<Arc<AtomicBool>>,
}

#[derive(Clone)]
struct State {
    step: usize,
    t: f64,
    phi: f64,
    p: f64,
    phi_prev: f64,
    p_prev: f64,
    /// Steps of roll history available for BDF2 (0 or 1 = use BDF1).
    roll_history: usize,
    gamma: Vec<f64>,
    gamma_prev: Vec<f64>,
    sheets: Vec<Sheet>,
    /// Wake-node moves through the wing so far.
    wake_crossings: usize,
}

/// Everything about step $n+1$ that the sub-iterations hold fixed.
struct Frozen {
    /// Bound circulation from the explicit wake, and the four unit solutions, all with the
    /// newest wake rings tied to their edge rings.
    gamma_w: Vec<f64>,
    /// The unit solutions and their midpoint normal wash of this step's refactored matrix
    /// (implicit Kutta only; otherwise the lattice's own).
    units: Option<([Vec<f64>; 4], [Vec<f64>; 4])>,
    /// Bound-induced normal velocity at the segment midpoints of `gamma_w`.
    w_w: Vec<f64>,
    /// Velocity of the explicit wake (all rings but the newest) at the segment midpoints.
    u_mid: Vec<[f64; 3]>,
    /// The edge ring whose circulation each newest wake ring carries, and the newest ring's
    /// velocity per unit circulation at every segment midpoint (`k * n_seg + s`).
    newest_ring: Vec<usize>,
    newest_mid: Vec<[f64; 3]>,
    shedding: Vec<bool>,
}

impl UnsteadyLattice {
    /// Build and factor the lattice of `geometry` at angle of attack `alpha` (rad).
    pub fn new(
        geometry: &Geometry,
        spec: &LatticeSpec,
        alpha: f64,
        options: UnsteadyOptions,
    ) -> Result<Self, UnsteadyError> {
        let options = options.validated()?;
        crate::error::finite_in(
            "alpha_deg",
            alpha.to_degrees(),
            -89.0,
            89.0,
            "an angle of attack in degrees within (-90, 90)",
        )?;
        Ok(Self::from_lattice(RingLattice::new(geometry, spec)?, alpha, options))
    }

    /// The same lattice and angle of attack with other options (for example leading-edge
    /// separation off, for the attached part of a lag model), factored anew.
    pub fn with_options(&self, options: UnsteadyOptions) -> Result<Self, UnsteadyError> {
        let mut l = Self::from_lattice(self.lattice.clone(), self.alpha, options.validated()?);
        l.cancel = self.cancel.clone();
        Ok(l)
    }

    /// Factor `lattice` at `alpha` (rad) with validated `options`.
    fn from_lattice(lattice: RingLattice, alpha: f64, options: UnsteadyOptions) -> Self {
        let n = lattice.len();
        let (_, n_cols) = lattice.shape();
        let segments = lattice.segments();
        let nodes = &lattice.nodes;
        let (mid, vec): (Vec<[f64; 3]>, Vec<[f64; 3]>) = segments.iter().map(|s| lattice.loaded_part(s)).unzip();
        // influence of each ring (unit circulation) on the control points and segment midpoints,
        // with only the round-off guard core: the attached steady limit is then the steady solve
        let mut aic = Mat::<f64>::zeros(n, n);
        let mut bound_w = vec![0.0; segments.len() * n];
        for r in 0..n {
            let q = lattice.ring_nodes(r);
            let guard = lattice.guard[r % n_cols];
            for c in 0..n {
                let v = ring_velocity(nodes, q, lattice.control[c], guard);
                aic[(c, r)] = dot(v, lattice.normal[c]);
            }
            for (s, &m) in mid.iter().enumerate() {
                bound_w[s * n + r] = ring_velocity(nodes, q, m, guard)[2];
            }
        }
        let (yr, zr) = (lattice.moment_ref[1], lattice.moment_ref[2]);
        let nrm = &lattice.normal;
        let cp = &lattice.control;
        let unit_rhs: [Vec<f64>; 4] = [
            (0..n).map(|i| -nrm[i][0]).collect(),
            (0..n).map(|i| -nrm[i][1]).collect(),
            (0..n).map(|i| -nrm[i][2]).collect(),
            // p = 1: the relative velocity gains (0, -(z - z_ref), y - y_ref)
            (0..n)
                .map(|i| -(-(cp[i][2] - zr) * nrm[i][1] + (cp[i][1] - yr) * nrm[i][2]))
                .collect(),
        ];
        let lu = aic.partial_piv_lu();
        let b = Mat::<f64>::from_fn(n, 4, |i, k| unit_rhs[k][i]);
        let x = lu.solve(&b);
        let col = |k: usize| -> Vec<f64> { (0..n).map(|i| x[(i, k)]).collect() };
        let unit = [col(0), col(1), col(2), col(3)];
        let unit_w = unit.each_ref().map(|u| bound_matvec(&bound_w, u, segments.len()));
        let core = options.sheet_core.unwrap_or(options.core_fraction * lattice.panel_size);
        Self {
            lu,
            unit,
            unit_w,
            lattice,
            segments,
            mid,
            vec,
            aic,
            unit_rhs,
            bound_w,
            options,
            core,
            alpha,
            cancel: None,
        }
    }

    /// This lattice with a cancellation flag: once `flag` is set (from any thread), every run on
    /// it, and on the lattices [`Self::with_options`] derives from it, stops before its next
    /// step with [`UnsteadyError::Cancelled`]. Long calls from an interactive front end (Ctrl-C
    /// in Python) use it; it changes no result of a run that is not cancelled.
    pub fn with_cancel(mut self, flag: Arc<AtomicBool>) -> Self {
        self.cancel = Some(flag);
        self
    }

    /// Stop with [`UnsteadyError::Cancelled`] if the flag of [`Self::with_cancel`] is set.
    fn check_cancel(&self, step: usize, time: f64) -> Result<(), UnsteadyError> {
        match &self.cancel {
            Some(flag) if flag.load(Ordering::Relaxed) => Err(UnsteadyError::Cancelled { step, time }),
            _ => Ok(()),
        }
    }

    /// The ring lattice.
    pub fn lattice(&self) -> &RingLattice {
        &self.lattice
    }

    /// The settings in force.
    pub fn options(&self) -> &UnsteadyOptions {
        &self.options
    }

    /// The angle of attack, rad.
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// The core radius of the sheet's self-induction in root chords (`sheet_core`, or
    /// `core_fraction` times the mean panel size).
    pub fn core_radius(&self) -> f64 {
        self.core
    }

    /// Edge panels that shed (trailing edge, plus leading edge with separation).
    pub fn edge_panels(&self) -> usize {
        self.new_sheets().iter().map(|s| s.edge_rings.len()).sum()
    }

    /// Wake rings the settings will hold once the wake is fully developed.
    pub fn wake_rings_estimate(&self) -> usize {
        self.options.wake_rows() * self.edge_panels()
    }

    fn new_sheets(&self) -> Vec<Sheet> {
        let l = &self.lattice;
        let (nr, nc) = l.shape();
        let cf = self.options.core_fraction;
        let cores = |i: usize| (0..nc).map(|j| cf * l.area[l.ring(i, j)].sqrt()).collect();
        let mut sheets = vec![Sheet::new(
            SheetKind::TrailingEdge,
            (0..=nc).map(|j| l.node(nr, j)).collect(),
            (0..nc).map(|j| l.ring(nr - 1, j)).collect(),
            cores(nr - 1),
        )];
        if self.options.leading_edge_separation {
            let le = |cols: std::ops::Range<usize>| {
                Sheet::new(
                    SheetKind::LeadingEdge,
                    (cols.start..=cols.end).map(|j| l.node(0, j)).collect(),
                    cols.clone().map(|j| l.ring(0, j)).collect(),
                    cols.map(|j| cf * l.area[l.ring(0, j)].sqrt()).collect(),
                )
            };
            let m = nc / 2;
            if self.options.apex == crate::options::Apex::Attached && nc % 2 == 0 && m >= 2 {
                // the segments m-1 and m meet at the root node m and stay bound
                sheets.push(le(0..m - 1));
                sheets.push(le(m + 1..nc));
            } else {
                sheets.push(le(0..nc));
            }
        }
        sheets
    }

    /// Whether the newest ring of this sheet is implicit (see [`crate::options::Kutta`]).
    fn implicit(&self, kind: SheetKind) -> bool {
        use crate::options::Kutta;
        match self.options.kutta {
            Kutta::Implicit => true,
            Kutta::Explicit => false,
            Kutta::ImplicitTrailingEdge => kind == SheetKind::TrailingEdge,
        }
    }

    /// The bound circulation for a roll state against a frozen wake solution.
    fn gamma_of(&self, frozen: &Frozen, vb: [f64; 3], p: f64, out: &mut [f64]) {
        let c = [vb[0], vb[1], vb[2], p];
        let (g, u) = (&frozen.gamma_w, frozen.units.as_ref().map_or(&self.unit, |(u, _)| u));
        for (i, o) in out.iter_mut().enumerate() {
            *o = g[i] + c[0] * u[0][i] + c[1] * u[1][i] + c[2] * u[2][i] + c[3] * u[3][i];
        }
    }

    /// Force and moment (geometry axes, about the moment reference, $\rho = V = 1$).
    #[allow(clippy::too_many_arguments)]
    fn force_moment(
        &self,
        vb: [f64; 3],
        p: f64,
        gamma: &[f64],
        gamma_dot: &[f64],
        frozen: &Frozen,
    ) -> ([f64; 3], [f64; 3]) {
        let l = &self.lattice;
        let r0 = l.moment_ref;
        let c = [vb[0], vb[1], vb[2], p];
        let mut f = [0.0; 3];
        let mut m = [0.0; 3];
        for (s, seg) in self.segments.iter().enumerate() {
            // an edge segment with an attached sheet carries only the vorticity shed in this step
            // (the bound ring's circulation minus the newest wake ring's): it is part of the free
            // sheet and carries no force, as in Katz & Plotkin's panel-pressure form, where a
            // ring's pressure comes from its own leading segment and sides only
            if frozen.shedding[s] {
                continue;
            }
            let g = segment_gamma(seg, gamma);
            if g == 0.0 {
                continue;
            }
            let mp = self.mid[s];
            let uw = frozen.units.as_ref().map_or(&self.unit_w, |(_, w)| w);
            let w_b = frozen.w_w[s] + c[0] * uw[0][s] + c[1] * uw[1][s] + c[2] * uw[2][s] + c[3] * uw[3][s];
            let mut u = frozen.u_mid[s];
            let ns = self.segments.len();
            for (k, &r) in frozen.newest_ring.iter().enumerate() {
                let v = frozen.newest_mid[k * ns + s];
                u = [u[0] + gamma[r] * v[0], u[1] + gamma[r] * v[1], u[2] + gamma[r] * v[2]];
            }
            let v = [
                vb[0] + u[0],
                vb[1] + u[1] - p * (mp[2] - r0[2]),
                vb[2] + u[2] + w_b + p * (mp[1] - r0[1]),
            ];
            let fs = cross(v, self.vec[s]);
            let fs = [g * fs[0], g * fs[1], g * fs[2]];
            let arm = sub(mp, r0);
            let ms = cross(arm, fs);
            for k in 0..3 {
                f[k] += fs[k];
                m[k] += ms[k];
            }
        }
        for r in 0..l.len() {
            let k = gamma_dot[r] * l.area[r];
            let fr = [k * l.normal[r][0], k * l.normal[r][1], k * l.normal[r][2]];
            let mr = cross(sub(l.centroid[r], r0), fr);
            for q in 0..3 {
                f[q] += fr[q];
                m[q] += mr[q];
            }
        }
        (f, m)
    }

    fn coefficients(&self, f: [f64; 3], m: [f64; 3], phi: f64) -> Coefficients {
        let (s, b, c) = self.lattice.reference();
        coefficients(f, m, self.alpha, phi, s, b, c)
    }

    /// Step 1–3: move the wake from $t_n$ to $t_{n+1}$ and freeze what step $n+1$ needs.
    fn advance_wake(&self, st: &mut State, beta: f64, scratch: &mut Scratch) -> Result<Frozen, UnsteadyError> {
        let l = &self.lattice;
        let dt = self.options.time_step;
        let nodes = &l.nodes;
        let r0 = l.moment_ref;
        let vb = body_freestream(self.alpha, st.phi, beta);
        let vmag = norm(vb);
        let far_dir = [vb[0] / vmag, vb[1] / vmag, vb[2] / vmag];
        let closed = self.options.far_wake == FarWake::SemiInfinite;
        // 1. velocities at the edge and free wake nodes, from everything, with the wake core
        let set = &mut scratch.all;
        let lines = &mut scratch.lines;
        set.clear();
        lines.clear();
        for s in &self.segments {
            set.push(nodes[s.a], nodes[s.b], segment_gamma(s, &st.gamma));
        }
        for sh in &st.sheets {
            sh.push_segments(nodes, set, None, closed.then_some((&mut *lines, far_dir)), false);
        }
        let targets = &mut scratch.targets;
        targets.clear();
        for sh in &st.sheets {
            targets.extend(sh.edge_nodes.iter().map(|&k| nodes[k]));
            sh.free_nodes(targets);
        }
        let induced = if !self.options.free_wake {
            vec![[0.0; 3]; targets.len()]
        } else if self.options.wake_convection == Precision::Single {
            scratch.all_single.fill_from(set);
            induced_velocities(targets, &scratch.all_single, lines)
        } else {
            induced_velocities(targets, set, lines)
        };
        let mut k = 0;
        let step = st.step + 1;
        for sh in st.sheets.iter_mut() {
            let m1 = sh.edge_nodes.len();
            let count = m1 * (1 + sh.rows.len());
            let rel = |q: usize| {
                let r = targets[q];
                let u = induced[q];
                [
                    vb[0] + u[0],
                    vb[1] + u[1] - st.p * (r[2] - r0[2]),
                    vb[2] + u[2] + st.p * (r[1] - r0[1]),
                ]
            };
            for q in k..k + count {
                let v = rel(q);
                let speed = norm(v);
                if !speed.is_finite() || speed > self.options.max_node_speed {
                    return Err(UnsteadyError::WakeBlowUp {
                        step,
                        time: st.t + dt,
                        sheet: sh.kind.name(),
                        node: q - k,
                        speed,
                        limit: self.options.max_node_speed,
                    });
                }
            }
            // 2. convect the free rows, shed a new one from the edge
            let reflect = self.options.wake_penetration == WakePenetration::Reflected;
            for (row_i, row) in sh.rows.iter_mut().enumerate() {
                for (j, node) in row.iter_mut().enumerate() {
                    let v = rel(k + m1 * (row_i + 1) + j);
                    let from = *node;
                    for d in 0..3 {
                        node[d] += dt * v[d];
                    }
                    if l.path_crosses_wing(from, *node) {
                        st.wake_crossings += 1;
                        if reflect {
                            node[2] = 2.0 * l.plane_z() - node[2];
                        }
                    }
                }
            }
            let new_row: Vec<[f64; 3]> = (0..m1)
                .map(|j| {
                    let e = targets[k + j];
                    let v = rel(k + j);
                    [e[0] + dt * v[0], e[1] + dt * v[1], e[2] + dt * v[2]]
                })
                .collect();
            sh.rows.push_front(new_row);
            // implicit: the newest ring takes the edge ring's circulation at n+1 (zero in the
            // explicit wake); explicit (Katz & Plotkin): the edge ring's circulation at n
            let implicit = self.implicit(sh.kind);
            sh.gamma.push_front(if implicit {
                vec![0.0; sh.edge_rings.len()]
            } else {
                sh.edge_rings.iter().map(|&r| st.gamma[r]).collect()
            });
            let max_rows = self.options.wake_rows();
            while sh.rows.len() > max_rows {
                sh.rows.pop_back();
                sh.gamma.pop_back();
            }
            k += count;
        }
        // 3. the wake alone at t_{n+1}: normal wash at control points, velocity at midpoints
        let set = &mut scratch.wake;
        let attached = &mut scratch.attached;
        set.clear();
        attached.clear();
        lines.clear();
        for sh in &st.sheets {
            sh.push_segments(
                nodes,
                set,
                Some(&mut *attached),
                closed.then_some((&mut *lines, far_dir)),
                true,
            );
        }
        let none = SemiInfiniteSet::new(0.0);
        let add = |a: Vec<[f64; 3]>, b: Vec<[f64; 3]>| -> Vec<[f64; 3]> {
            a.iter()
                .zip(&b)
                .map(|(x, y)| [x[0] + y[0], x[1] + y[1], x[2] + y[2]])
                .collect()
        };
        let (u_cp_far, u_mid_far) = if self.options.wake_influence == Precision::Single {
            scratch.wake_single.fill_from(set);
            (
                induced_velocities(&l.control, &scratch.wake_single, lines),
                induced_velocities(&self.mid, &scratch.wake_single, lines),
            )
        } else {
            (
                induced_velocities(&l.control, set, lines),
                induced_velocities(&self.mid, set, lines),
            )
        };
        let u_cp = add(u_cp_far, induced_velocities(&l.control, attached, &none));
        let u_mid = add(u_mid_far, induced_velocities(&self.mid, attached, &none));
        // the newest rings: unit influence on the control points joins the influence matrix in the
        // edge rings' columns (the implicit unsteady Kutta condition)
        let n = l.len();
        let ns = self.segments.len();
        let guard = l.guard.iter().copied().fold(f64::INFINITY, f64::min);
        let any_implicit = st.sheets.iter().any(|sh| self.implicit(sh.kind));
        let mut aic = if any_implicit { self.aic.clone() } else { Mat::new() };
        let mut newest_ring = Vec::new();
        let mut newest_mid = Vec::new();
        let mut unit_set = SegmentSet::new(0.0);
        let mut unit_lines = SemiInfiniteSet::new(0.0);
        for sh in &st.sheets {
            if !self.implicit(sh.kind) {
                continue;
            }
            let row0 = &sh.rows[0];
            let last = sh.rows.len() == 1;
            for j in 0..sh.edge_rings.len() {
                let (e0, e1) = (nodes[sh.edge_nodes[j]], nodes[sh.edge_nodes[j + 1]]);
                let sg = sh.sign;
                unit_set.clear();
                unit_lines.clear();
                unit_set.push_cored(e0, e1, sg, guard);
                unit_set.push_cored(e0, row0[j], -sg, sh.core_node[j]);
                unit_set.push_cored(e1, row0[j + 1], sg, sh.core_node[j + 1]);
                if last && closed {
                    unit_lines.push_cored(row0[j], far_dir, -sg, sh.core_node[j]);
                    unit_lines.push_cored(row0[j + 1], far_dir, sg, sh.core_node[j + 1]);
                } else {
                    unit_set.push_cored(row0[j], row0[j + 1], -sg, sh.core_col[j]);
                }
                let r = sh.edge_rings[j];
                for c in 0..n {
                    let v = unit_set.velocity_at(l.control[c]);
                    let w = unit_lines.velocity_at(l.control[c]);
                    aic[(c, r)] += dot([v[0] + w[0], v[1] + w[1], v[2] + w[2]], l.normal[c]);
                }
                newest_ring.push(r);
                newest_mid.extend(self.mid.iter().map(|&m| {
                    let v = unit_set.velocity_at(m);
                    let w = unit_lines.velocity_at(m);
                    [v[0] + w[0], v[1] + w[1], v[2] + w[2]]
                }));
            }
        }
        let rhs_w = |i: usize| -dot(u_cp[i], l.normal[i]);
        let (gamma_w, units) = if any_implicit {
            let lu: PartialPivLu<f64> = aic.partial_piv_lu();
            let b = Mat::<f64>::from_fn(n, 5, |i, k| if k == 0 { rhs_w(i) } else { self.unit_rhs[k - 1][i] });
            let x = lu.solve(&b);
            let col = |k: usize| -> Vec<f64> { (0..n).map(|i| x[(i, k)]).collect() };
            let unit = [col(1), col(2), col(3), col(4)];
            let unit_w = unit.each_ref().map(|u| bound_matvec(&self.bound_w, u, ns));
            (col(0), Some((unit, unit_w)))
        } else {
            let x = self.lu.solve(&Mat::<f64>::from_fn(n, 1, |i, _| rhs_w(i)));
            ((0..n).map(|i| x[(i, 0)]).collect(), None)
        };
        let w_w = bound_matvec(&self.bound_w, &gamma_w, ns);
        let (nr, nc) = l.shape();
        let mut shedding = vec![false; self.segments.len()];
        for sh in &st.sheets {
            // cross segments come first in `segments`: row i, column j at i * nc + j
            let row = match sh.kind {
                SheetKind::TrailingEdge => nr,
                SheetKind::LeadingEdge => 0,
            };
            for &r in &sh.edge_rings {
                shedding[row * nc + r % nc] = true;
            }
        }
        Ok(Frozen {
            gamma_w,
            units,
            w_w,
            u_mid,
            newest_ring,
            newest_mid,
            shedding,
        })
    }

    /// Steps 4–5 once $(\phi, p')$ at $n+1$ are known: the bound circulation, its rate, the loads,
    /// and the commit of the new state.
    fn conclude(
        &self,
        st: &mut State,
        frozen: &Frozen,
        (phi1, p1): (f64, f64),
        beta: f64,
        gamma1: &mut [f64],
        gamma_dot: &mut [f64],
    ) -> Result<Coefficients, UnsteadyError> {
        let dt = self.options.time_step;
        let (t1, step) = (st.t + dt, st.step + 1);
        let vb1 = body_freestream(self.alpha, phi1, beta);
        self.gamma_of(frozen, vb1, p1, gamma1);
        gamma_rate(st, gamma1, gamma_dot, dt);
        let (fv, mv) = self.force_moment(vb1, p1, gamma1, gamma_dot, frozen);
        let coeffs = self.coefficients(fv, mv, phi1);
        if !(coeffs.Cl.is_finite() && coeffs.CN.is_finite() && gamma1.iter().all(|g| g.is_finite())) {
            return Err(UnsteadyError::NonFinite {
                quantity: "bound circulation or loads",
                step,
                time: t1,
            });
        }
        // commit step n+1; the newest wake rings take the edge rings' circulation when implicit
        std::mem::swap(&mut st.gamma_prev, &mut st.gamma);
        st.gamma.copy_from_slice(gamma1);
        for sh in st.sheets.iter_mut() {
            if !self.implicit(sh.kind) {
                continue;
            }
            if let Some(front) = sh.gamma.front_mut() {
                for (g, &r) in front.iter_mut().zip(&sh.edge_rings) {
                    *g = gamma1[r];
                }
            }
        }
        if st.roll_history >= 1 {
            st.phi_prev = st.phi;
            st.p_prev = st.p;
            st.roll_history += 1;
        }
        st.phi = phi1;
        st.p = p1;
        st.t = t1;
        st.step = step;
        Ok(coeffs)
    }

    /// Start a step-by-step march of a prescribed motion (free roll goes through [`Self::run`]).
    pub fn begin(&self, motion: &Motion) -> Result<March, UnsteadyError> {
        motion.validate()?;
        if matches!(motion, Motion::FreeRoll(_)) {
            return Err(UnsteadyError::InvalidInput {
                field: "motion",
                value: f64::NAN,
                expected: "a prescribed motion for a step-by-step march (free roll runs with `run`)",
            });
        }
        let n = self.lattice.len();
        let (_, ref_span, _) = self.lattice.reference();
        let (phi0, p0) = motion.prescribed(0.0, ref_span);
        let guard = self.lattice.guard.iter().copied().fold(f64::INFINITY, f64::min);
        Ok(March {
            st: State {
                step: 0,
                t: 0.0,
                phi: phi0,
                p: p0,
                phi_prev: phi0,
                p_prev: 0.0,
                roll_history: 0,
                gamma: vec![0.0; n],
                gamma_prev: vec![0.0; n],
                sheets: self.new_sheets(),
                wake_crossings: 0,
            },
            scratch: Scratch::new(self.core, guard),
            gamma1: vec![0.0; n],
            gamma_dot: vec![0.0; n],
        })
    }

    /// One time step of a prescribed motion: convect and shed the wake, solve the bound lattice,
    /// compute the loads. Returns the time $tV/c_r$ reached and the coefficients there.
    pub fn step(&self, march: &mut March, motion: &Motion) -> Result<(f64, Coefficients), UnsteadyError> {
        let beta = motion.beta();
        let (_, ref_span, _) = self.lattice.reference();
        self.check_cancel(march.st.step + 1, march.st.t)?;
        let frozen = self.advance_wake(&mut march.st, beta, &mut march.scratch)?;
        let state = motion.prescribed(march.st.t + self.options.time_step, ref_span);
        let c = self.conclude(
            &mut march.st,
            &frozen,
            state,
            beta,
            &mut march.gamma1,
            &mut march.gamma_dot,
        )?;
        Ok((march.st.t, c))
    }

    /// Run `motion` for `duration` ($c_r/V$; for free roll the budget is the motion's own
    /// `hold + max_time`). `observer` is called after every step.
    pub fn run(
        &self,
        motion: &Motion,
        duration: f64,
        observer: Option<&dyn Fn(Progress)>,
    ) -> Result<RunOutcome, UnsteadyError> {
        self.run_saving(motion, duration, observer, 0)
    }

    /// [`Self::run`], keeping a snapshot of the wake every `save_every` steps (0: none) in
    /// [`RunOutcome::snapshots`], for a time series of the sheets (ParaView). At most
    /// [`MAX_SNAPSHOTS`] are kept: a finer request is refused before the run, not cut short.
    pub fn run_saving(
        &self,
        motion: &Motion,
        duration: f64,
        observer: Option<&dyn Fn(Progress)>,
        save_every: usize,
    ) -> Result<RunOutcome, UnsteadyError> {
        motion.validate()?;
        let rings = self.wake_rings_estimate();
        if rings > self.options.max_wake_rings {
            return Err(UnsteadyError::WakeTooLarge {
                rings,
                edge_panels: self.edge_panels(),
                cap: self.options.max_wake_rings,
            });
        }
        let free = match motion {
            Motion::FreeRoll(f) => Some(*f),
            _ => None,
        };
        let end_time = match free {
            Some(f) => f.hold + f.max_time,
            None => crate::error::positive("duration", duration, "a positive duration in c_r/V")?,
        };
        let dt = self.options.time_step;
        let n_steps = (end_time / dt).ceil() as usize;
        if save_every > 0 && n_steps / save_every > MAX_SNAPSHOTS {
            return Err(UnsteadyError::InvalidInput {
                field: "snapshot interval (steps)",
                value: save_every as f64,
                expected: "an interval that keeps at most 1000 wake snapshots over the run",
            });
        }
        let mut snapshots = Vec::new();
        let beta = motion.beta();
        let (_, ref_span, _) = self.lattice.reference();
        let n = self.lattice.len();
        let (phi0, p0) = motion.prescribed(0.0, ref_span);
        let mut st = State {
            step: 0,
            t: 0.0,
            phi: phi0,
            p: if free.is_some() { 0.0 } else { p0 },
            phi_prev: phi0,
            p_prev: 0.0,
            roll_history: 0,
            gamma: vec![0.0; n],
            gamma_prev: vec![0.0; n],
            sheets: self.new_sheets(),
            wake_crossings: 0,
        };
        let mut history = History::default();
        history.time.push(0.0);
        history.phi.push(st.phi);
        history.p.push(st.p);
        history.coefficients.push(Coefficients::default());
        let guard = self.lattice.guard.iter().copied().fold(f64::INFINITY, f64::min);
        let mut scratch = Scratch::new(self.core, guard);
        let mut tracker = free.map(|f| CycleTracker::new(f.settle_tolerance, f.settle_cycles, f.decay_floor));
        let mut stats = RunStats::default();
        let mut sub_total = 0usize;
        let mut free_steps = 0usize;
        let mut status = if free.is_some() {
            RunStatus::Unsettled
        } else {
            RunStatus::Completed
        };
        let mut gamma1 = vec![0.0; n];
        let mut gamma_dot = vec![0.0; n];
        for _ in 0..n_steps {
            self.check_cancel(st.step + 1, st.t)?;
            let frozen = self.advance_wake(&mut st, beta, &mut scratch)?;
            let t1 = st.t + dt;
            let step = st.step + 1;
            let (phi1, p1) = match free {
                Some(f) if t1 > f.hold + 0.5 * dt => {
                    if st.roll_history == 0 {
                        // release: the held state is the history; an initial rate enters here
                        st.p = f.p0;
                        st.p_prev = f.p0;
                        st.phi_prev = st.phi;
                        st.roll_history = 1;
                    }
                    let bdf2 = st.roll_history >= 2;
                    let phi_of = |p: f64| {
                        if bdf2 {
                            (4.0 * st.phi - st.phi_prev + 2.0 * dt * p) / 3.0
                        } else {
                            st.phi + dt * p
                        }
                    };
                    let residual = |p: f64, g1: &mut [f64], gd: &mut [f64]| {
                        let phi = phi_of(p);
                        let vb = body_freestream(self.alpha, phi, beta);
                        self.gamma_of(&frozen, vb, p, g1);
                        gamma_rate(&st, g1, gd, dt);
                        let (fv, mv) = self.force_moment(vb, p, g1, gd, &frozen);
                        let cl = self.coefficients(fv, mv, phi).Cl;
                        let acc = f.c1 * cl - f.c2 * p;
                        let lhs = if bdf2 {
                            (3.0 * p - 4.0 * st.p + st.p_prev) / (2.0 * dt)
                        } else {
                            (p - st.p) / dt
                        };
                        (lhs - acc, acc)
                    };
                    // secant from the extrapolated rate; the residual is affine in p but for the
                    // trigonometry of phi, so two or three iterations reach round-off
                    let mut pa = if bdf2 { 2.0 * st.p - st.p_prev } else { st.p };
                    let (mut ra, acc_a) = residual(pa, &mut gamma1, &mut gamma_dot);
                    let mut pb = pa + 1e-6 * (1.0 + pa.abs());
                    let mut iterations = 1;
                    let mut converged = ra.abs() <= self.options.coupling_tolerance + 1e-9 * acc_a.abs();
                    let mut p_best = pa;
                    let mut r_last = ra;
                    while !converged && iterations < self.options.max_sub_iterations {
                        let (rb, acc_b) = residual(pb, &mut gamma1, &mut gamma_dot);
                        iterations += 1;
                        r_last = rb;
                        p_best = pb;
                        if !rb.is_finite() {
                            return Err(UnsteadyError::NonFinite {
                                quantity: "roll-equation residual",
                                step,
                                time: t1,
                            });
                        }
                        if rb.abs() <= self.options.coupling_tolerance + 1e-9 * acc_b.abs() {
                            converged = true;
                            break;
                        }
                        let slope = (rb - ra) / (pb - pa);
                        if slope == 0.0 || !slope.is_finite() {
                            break;
                        }
                        let pc = pb - rb / slope;
                        pa = pb;
                        ra = rb;
                        pb = pc;
                    }
                    if !converged {
                        return Err(UnsteadyError::CouplingNotConverged {
                            step,
                            time: t1,
                            iterations,
                            residual: r_last.abs(),
                            tolerance: self.options.coupling_tolerance,
                        });
                    }
                    stats.max_sub_iterations = stats.max_sub_iterations.max(iterations);
                    sub_total += iterations;
                    free_steps += 1;
                    (phi_of(p_best), p_best)
                }
                Some(_) => (st.phi, 0.0),
                None => motion.prescribed(t1, ref_span),
            };
            let coeffs = self.conclude(&mut st, &frozen, (phi1, p1), beta, &mut gamma1, &mut gamma_dot)?;
            history.time.push(t1);
            history.phi.push(phi1);
            history.p.push(p1);
            history.coefficients.push(coeffs);
            stats.steps = step;
            if save_every > 0 && step.is_multiple_of(save_every) {
                snapshots.push((t1, self.snapshot(&st)));
            }
            stats.wake_rings = stats.wake_rings.max(st.sheets.iter().map(|s| s.n_rings()).sum());
            stats.wake_crossings = st.wake_crossings;
            if let Some(obs) = observer {
                obs(Progress {
                    step,
                    time: t1,
                    end_time,
                    phi: phi1,
                    wake_crossings: st.wake_crossings,
                });
            }
            if let (Some(tr), Some(f)) = (tracker.as_mut(), free)
                && t1 > f.hold
            {
                match tr.push(t1, phi1, p1) {
                    Verdict::Running => {}
                    Verdict::Settled => {
                        status = RunStatus::LimitCycle;
                        break;
                    }
                    Verdict::Decayed => {
                        status = RunStatus::Decays;
                        break;
                    }
                    Verdict::Diverged => {
                        status = RunStatus::Diverges;
                        break;
                    }
                }
            }
        }
        if free_steps > 0 {
            stats.mean_sub_iterations = sub_total as f64 / free_steps as f64;
        }
        let cycle = tracker.as_ref().and_then(|t| t.measurement());
        if status == RunStatus::LimitCycle && cycle.is_some_and(|c| c.amplitude < free.map_or(0.0, |f| f.decay_floor)) {
            status = RunStatus::Decays;
        }
        Ok(RunOutcome {
            motion: motion.name(),
            status,
            history,
            cycle,
            wake: self.snapshot(&st),
            snapshots,
            stats,
        })
    }

    fn snapshot(&self, st: &State) -> WakeSnapshot {
        let nodes = &self.lattice.nodes;
        WakeSnapshot {
            sheets: st
                .sheets
                .iter()
                .map(|s| SheetSnapshot {
                    kind: s.kind,
                    edge: s.edge_nodes.iter().map(|&k| nodes[k]).collect(),
                    rows: s.rows.iter().cloned().collect(),
                    gamma: s.gamma.iter().map(|g| g.iter().map(|x| s.sign * x).collect()).collect(),
                })
                .collect(),
            bound_nodes: nodes.clone(),
            bound_shape: self.lattice.shape(),
            bound_gamma: st.gamma.clone(),
        }
    }
}

/// The circulation rate $\dot\Gamma_{n+1}$: BDF2 from the third step on. The first solution is
/// the flow at $t = 0^+$: the added-mass impulse of the sudden start is a delta function at
/// $t = 0$ and is left out of the history (as in the Wagner problem), so the first step has no
/// rate term and the second uses BDF1.
fn gamma_rate(st: &State, g1: &[f64], out: &mut [f64], dt: f64) {
    for i in 0..g1.len() {
        out[i] = match st.step {
            0 => 0.0,
            1 => (g1[i] - st.gamma[i]) / dt,
            _ => (3.0 * g1[i] - 4.0 * st.gamma[i] + st.gamma_prev[i]) / (2.0 * dt),
        };
    }
}

/// A step-by-step march of a prescribed motion ([`UnsteadyLattice::begin`]).
#[derive(Clone)]
pub struct March {
    st: State,
    scratch: Scratch,
    gamma1: Vec<f64>,
    gamma_dot: Vec<f64>,
}

impl March {
    /// Time reached, $tV/c_r$.
    pub fn time(&self) -> f64 {
        self.st.t
    }

    /// Wake rings held.
    pub fn wake_rings(&self) -> usize {
        self.st.sheets.iter().map(|s| s.n_rings()).sum()
    }
}

#[derive(Clone)]
struct Scratch {
    all: SegmentSet,
    all_single: SingleSegmentSet,
    wake: SegmentSet,
    wake_single: SingleSegmentSet,
    attached: SegmentSet,
    lines: SemiInfiniteSet,
    targets: Vec<[f64; 3]>,
}

impl Scratch {
    fn new(core: f64, guard: f64) -> Self {
        Self {
            all: SegmentSet::new(core),
            all_single: SingleSegmentSet::default(),
            wake: SegmentSet::new(core),
            wake_single: SingleSegmentSet::default(),
            attached: SegmentSet::new(guard),
            lines: SemiInfiniteSet::new(core),
            targets: Vec::new(),
        }
    }
}

/// The bound lattice's normal wash at the segment midpoints of a circulation `g`
/// (`bound_w` is row-major `n_seg x n_ring`).
fn bound_matvec(bound_w: &[f64], g: &[f64], n_seg: usize) -> Vec<f64> {
    let n = g.len();
    (0..n_seg)
        .map(|s| bound_w[s * n..(s + 1) * n].iter().zip(g).map(|(a, b)| a * b).sum())
        .collect()
}

/// Velocity at `p` induced by a unit ring with nodes `q` (circulation order) and a guard core.
fn ring_velocity(nodes: &[[f64; 3]], q: [usize; 4], p: [f64; 3], core: f64) -> [f64; 3] {
    let mut v = [0.0; 3];
    for k in 0..4 {
        let (a, b) = (nodes[q[k]], nodes[q[(k + 1) % 4]]);
        let s = segment_velocity(p, a, b, core);
        v[0] += s[0];
        v[1] += s[1];
        v[2] += s[2];
    }
    v
}

/// Build the lattice and run `motion` in one call.
pub fn run(
    geometry: &Geometry,
    spec: &LatticeSpec,
    alpha: f64,
    options: UnsteadyOptions,
    motion: &Motion,
    duration: f64,
) -> Result<RunOutcome, UnsteadyError> {
    UnsteadyLattice::new(geometry, spec, alpha, options)?.run(motion, duration, None)
}
