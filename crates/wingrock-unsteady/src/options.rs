//! Numerical settings of the unsteady lattice, each with its default and the reason for it.
//! `docs/unsteady.md` shows the effect of every one of them on the results.

use crate::error::{UnsteadyError, finite_in, positive};
use serde::Serialize;

/// What happens to the wake beyond `wake_length`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FarWake {
    /// The oldest row is dropped and the last kept row continues to infinity as semi-infinite
    /// vortex lines along the freestream with the last row's strengths. In steady flow this is the
    /// exact continuation of a straight far wake; in slow unsteady flow it is a quasi-steady one.
    SemiInfinite,
    /// The oldest row is dropped and the sheet simply ends (its last row's cross segments remain,
    /// a "stopping vortex").
    Truncate,
}

/// How the newest wake ring's circulation is set (the unsteady Kutta condition).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kutta {
    /// The edge ring's circulation at the previous step (Katz & Plotkin, §13.12): the influence
    /// matrix stays constant.
    Explicit,
    /// The edge ring's circulation at the new step, solved with it: the newest rings' influence
    /// joins the matrix, which is refactored every step.
    Implicit,
    /// Implicit at the trailing edge, explicit at the leading edge.
    ImplicitTrailingEdge,
}

/// How the leading-edge sheets meet at the wing root, where the left and right leading edges join
/// (the apex of a delta).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Apex {
    /// One sheet from tip to tip, shed from every leading-edge segment, the two at the root
    /// included. Its material from the root node stays on the plane of symmetry, so the sheet
    /// bridges the wing between the two vortices.
    Shed,
    /// The two leading-edge segments that meet at the root stay bound (attached), and each half of
    /// the leading edge sheds its own sheet, whose root-side edge is a free vortex line: the left
    /// and right sheets are separate surfaces, as in the flow over a delta wing.
    Attached,
}

/// Floating-point precision of the sum that convects the wake nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Precision {
    /// `f64` throughout.
    Double,
    /// The segments and targets rounded to `f32` for the sum, the result and the node
    /// positions kept in `f64` (`biot_savart::SingleSegmentSet`, where the round-off bound and
    /// the reason are given). The control points, loads and steady solve stay in `f64`.
    Single,
}

/// What happens to a wake node whose move in one step would pass through the wing.
///
/// The wake is a material surface, and fluid does not cross a solid wall. The discrete wake can:
/// the lattice holds the normal wash to zero only at the control points, and the explicit step
/// moves a node along a straight line for a whole $\Delta t$. Counted in
/// [`crate::RunStats::wake_crossings`] either way.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum WakePenetration {
    /// The node goes where its velocity takes it, through the wing or not.
    Allowed,
    /// The node's move is mirrored in the wing's plane, so that it ends on the side it came
    /// from at the depth it would have passed through. Reflection at the wall is how random-vortex
    /// methods treat elements that a step carries into the body (Chorin, "Vortex sheet
    /// approximation of boundary layers", *J. Comput. Phys.* 27, 1978).
    Reflected,
}

/// Numerical settings. Lengths are in root chords $c_r$, times in $c_r/V_\infty$, speeds in
/// $V_\infty$.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct UnsteadyOptions {
    /// Time step $V\Delta t/c_r$.
    pub time_step: f64,
    /// Length of the force-free wake kept behind each edge, in $c_r$ of freestream travel
    /// (the number of wake rows is `ceil(wake_length / time_step)`).
    pub wake_length: f64,
    /// Wake core radius as a fraction of a panel size (Vatistas $n = 2$ core). Where the wake's
    /// velocity is evaluated at its own nodes (the sheet's self-induction, which the core exists
    /// to regularise) every segment, bound ones included, carries `core_fraction` times the mean
    /// panel size $\sqrt{S/N}$. Where the wake acts on the wing (control points and bound
    /// segments), each wake segment carries `core_fraction` times the local size $\sqrt{A}$ of
    /// the edge panel that shed it: beside the small panels near a pointed tip a global core
    /// would smear the wake's influence on the nearest control points.
    pub core_fraction: f64,
    /// An absolute core radius in $c_r$ for the velocities at the wake nodes (the sheet's
    /// self-induction, bound segments included), in place of `core_fraction` times the mean
    /// panel size; the wake's action on the wing keeps `core_fraction` of the local panel. `None`
    /// by default. With it a lattice can be refined at a fixed sheet core, the way a
    /// desingularised vortex sheet is converged: the number of elements first, the core after
    /// (Krasny, "Desingularization of periodic vortex sheet roll-up", *J. Comput. Phys.* 65,
    /// 1986). docs/unsteady.md shows what that refinement gives.
    pub sheet_core: Option<f64>,
    /// The far-wake model.
    pub far_wake: FarWake,
    /// The unsteady Kutta condition.
    pub kutta: Kutta,
    /// Shed a sheet from the leading edge (separation at the sharp edge).
    pub leading_edge_separation: bool,
    /// How the leading-edge sheets meet at the root.
    pub apex: Apex,
    /// Move wake nodes with the local velocity (force-free wake). `false` convects them with the
    /// freestream and the wing's own motion only (a prescribed wake, for checks).
    pub free_wake: bool,
    /// A wake node faster than this (in $V_\infty$) is a blow-up. Measured vortex-core axial
    /// speeds over delta wings reach about $3V_\infty$ (Earnshaw, ARC R&M 3424, 1961), so a
    /// node above $5V_\infty$ has left the physics behind.
    pub max_node_speed: f64,
    /// Cap on the wake rings (memory and $O(N^2)$ work), checked before a run starts.
    pub max_wake_rings: usize,
    /// Absolute tolerance on the residual of the roll equation in the free-to-roll sub-iteration,
    /// in rad per $(c_r/V)^2$; a relative $10^{-9}$ of the acceleration is added.
    pub coupling_tolerance: f64,
    /// Sub-iteration budget per step.
    pub max_sub_iterations: usize,
    /// Precision of the velocities that move the wake nodes (the $O(N^2)$ part of a step).
    pub wake_convection: Precision,
    /// Precision of the wake's induced velocity at the control points and at the bound-segment
    /// midpoints (the normal wash of the solve and the velocity of the loads), beyond the first
    /// wake row, which stays in `f64`. `Double` by default, so that the documented results are
    /// reproduced; `Single` makes a step about a quarter cheaper (docs/unsteady.md, "Sweeps").
    pub wake_influence: Precision,
    /// Whether a wake node may pass through the wing in one step.
    pub wake_penetration: WakePenetration,
}

impl Default for UnsteadyOptions {
    fn default() -> Self {
        Self {
            time_step: 0.0625,
            wake_length: 3.0,
            core_fraction: 0.5,
            sheet_core: None,
            far_wake: FarWake::SemiInfinite,
            kutta: Kutta::Explicit,
            leading_edge_separation: true,
            apex: Apex::Attached,
            free_wake: true,
            max_node_speed: 5.0,
            max_wake_rings: 40_000,
            coupling_tolerance: 1e-12,
            max_sub_iterations: 30,
            // about twice as fast as `Double`, with an effect on the forced-roll damping far
            // below the lattice's own convergence error (docs/unsteady.md, "Choices")
            wake_convection: Precision::Single,
            wake_influence: Precision::Double,
            wake_penetration: WakePenetration::Allowed,
        }
    }
}

impl UnsteadyOptions {
    /// Validate every setting, naming the case key on failure.
    pub fn validated(self) -> Result<Self, UnsteadyError> {
        finite_in(
            "time_step",
            self.time_step,
            1e-4,
            1.0,
            "a time step V dt / c_r in [1e-4, 1]",
        )?;
        finite_in(
            "wake_length",
            self.wake_length,
            0.0,
            200.0,
            "a wake length in root chords in [0, 200]",
        )?;
        finite_in(
            "core_fraction",
            self.core_fraction,
            0.0,
            10.0,
            "a core radius fraction of the panel size in [0, 10]",
        )?;
        if let Some(r) = self.sheet_core {
            finite_in(
                "sheet_core",
                r,
                0.0,
                1.0,
                "an absolute sheet core radius in root chords in [0, 1]",
            )?;
        }
        positive("max_node_speed", self.max_node_speed, "a positive speed in units of V")?;
        positive(
            "coupling_tolerance",
            self.coupling_tolerance,
            "a positive residual tolerance",
        )?;
        if self.max_sub_iterations == 0 {
            return Err(UnsteadyError::InvalidInput {
                field: "max_sub_iterations",
                value: 0.0,
                expected: "at least 1",
            });
        }
        Ok(self)
    }

    /// Wake rows kept behind each edge.
    pub fn wake_rows(&self) -> usize {
        ((self.wake_length / self.time_step).ceil() as usize).max(1)
    }
}

/// The default for leading-edge separation: on when every leading-edge segment of the planform is
/// swept by at least 45°, the "delta-type" wings with sharp swept edges on which a leading-edge
/// vortex forms at moderate incidence (Polhamus, NASA TN D-3767, 1966, treats sweeps from 45° up).
pub fn separation_default(geometry: &wingrock_aero::Geometry) -> bool {
    let le = geometry.wing().right().leading_edge();
    le.windows(2).all(|w| {
        let dx = w[1][0] - w[0][0];
        let dy = w[1][1] - w[0][1];
        dy > 0.0 && dx.atan2(dy) >= 45f64.to_radians() - 1e-12
    })
}
