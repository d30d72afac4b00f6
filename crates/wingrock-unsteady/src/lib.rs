//! wingrock-unsteady: an unsteady vortex-ring lattice with leading-edge separation and a
//! force-free wake, coupled with the roll equation of a free-to-roll rig.
//!
//! A pipeline of named stages, none writing back into an earlier one:
//!
//! 1. [`ring_lattice`]: the bound vortex rings on the flat planform (the panels of
//!    `wingrock_aero::Lattice`), in root-chord units;
//! 2. [`motion`]: the sting kinematics (fixed $\alpha$, roll about the body $x$ axis) and the
//!    prescribed or free-to-roll motions;
//! 3. [`wake`]: the sheets shed from the trailing edge and, with separation, the leading edge;
//! 4. [`loads`]: Kutta–Joukowski on the bound segments plus the $\partial\Gamma/\partial t$ term;
//! 5. [`run`]: time marching with the factored influence matrix, the force-free wake, and the
//!    sub-iterated (strong) coupling with $\phi'' = C_1C_l - C_2\phi'$;
//!
//! with [`biot_savart`] (flat struct-of-arrays sums, tested on their own), [`cycle`] (limit-cycle
//! measurement), [`steady`] (the steady ring solve the attached limit must reproduce) and
//! [`identify`] (the Eq. 2–3 derivatives fitted to forced-roll cycles: the link to the theory),
//! and [`average_conditions`] (the paper's outer iteration with those derivatives re-identified
//! at each iterate's own amplitude and frequency), with [`envelope`] (the free-roll cycle
//! bracketed by the amplitude growth of a few releases, where a single run would take hundreds
//! of cycles to settle).
//!
//! Conventions: wing-fixed geometry axes inside ($x$ aft, $y$ right, $z$ up); coefficients in body
//! axes ($x$ forward, $y$ right, $z$ down), $C_l$ positive right wing down; lengths in root chords
//! $c_r$, time $t' = tV_\infty/c_r$, roll rate $p' = pc_r/V_\infty$, angles in radians.
//!
//! ```
//! use wingrock_aero::{Geometry, LatticeSpec, MomentReference, ReferenceOverrides, Spacing, Wing};
//! use wingrock_unsteady::{Motion, UnsteadyLattice, UnsteadyOptions};
//! let wing = Wing::delta(80f64.to_radians(), 1.0)?;
//! let geometry = Geometry::new(wing, None, MomentReference::new(0.6, 0.0, 0.0)?,
//!                              ReferenceOverrides::default())?;
//! let options = UnsteadyOptions { time_step: 0.25, wake_length: 1.0, ..UnsteadyOptions::default() };
//! let spec = LatticeSpec::new(3, 3, Spacing::Uniform);
//! let lattice = UnsteadyLattice::new(&geometry, &spec, 20f64.to_radians(), options)?;
//! let out = lattice.run(&Motion::Impulsive { beta: 0.0 }, 2.0, None)?;
//! assert!(out.history.coefficients.last().unwrap().CL > 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

// Index loops mirror the subscripts of the equations (ring (i, j), segment s).
#![allow(clippy::needless_range_loop)]

pub mod average_conditions;
pub mod biot_savart;
pub mod cycle;
pub mod envelope;
pub mod error;
pub mod identify;
pub mod lag;
pub mod loads;
pub mod motion;
pub mod options;
pub mod ring_lattice;
pub mod run;
pub mod steady;
pub mod wake;

pub use average_conditions::{AverageConditionsCycle, Iterate, IterateEnd, IterateOptions, iterate_average_conditions};
pub use cycle::CycleMeasurement;
pub use envelope::{EnvelopeCycle, EnvelopePoint, envelope_cycle, envelope_point};
pub use error::UnsteadyError;
pub use identify::{CycleResponse, FirstOrderCycle, IdentifiedDerivatives, derivative_table};
pub use lag::{LagCycle, LagFit, LagSplit, fit_lag};
pub use loads::Coefficients;
pub use motion::{ForcedRoll, FreeRoll, Motion, RollInertia, body_freestream};
pub use options::{Apex, FarWake, Kutta, Precision, UnsteadyOptions, WakePenetration, separation_default};
pub use ring_lattice::RingLattice;
pub use run::{
    History, March, Progress, RunOutcome, RunStats, RunStatus, SheetSnapshot, UnsteadyLattice, WakeSnapshot, run,
};
pub use steady::{SteadySolution, steady_solve};
pub use wake::{Sheet, SheetKind};
