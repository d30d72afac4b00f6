//! # wingrock-sweep
//!
//! Wing rock across angle of attack, configurations and flight conditions, in parallel: the
//! paper's outer aero–dynamics iteration (Hsu & Lan 1985, Eqs. 23–26, docs/theory.md §3) at every point,
//! the onset α of each series (docs/theory.md §5.2), and the pictures behind chosen cycles (Figs. 3–4 and
//! the phase portrait with the average ellipse of Eq. 23, docs/theory.md §5.8–5.9).
//!
//! * [`spec`]: what to sweep ([`SweepSpec`]: [`Configuration`]s × [`FlightPoint`]s × α) and
//!   how ([`SweepOptions`]);
//! * [`oracle`]: where each configuration's aerodynamics come from ([`AeroSource`]), built once
//!   into a [`SharedModel`] that every α of that configuration reads;
//! * [`run()`](run::run): the parallel sweep (rayon), deterministic whatever the thread count;
//! * [`results`]: plain serde types ([`SweepResult`], [`AlphaPoint`], [`Series`]);
//! * [`detail`]: the C_l–φ loops, time histories and average ellipse of one cycle;
//! * [`progress`]: an observer the sweep reports to (it never prints);
//! * [`uncertainty`]: derivative uncertainty carried into amplitude and period (seeded Monte
//!   Carlo quantiles and the delta-method band of docs/theory.md §5.7).
//!
//! **Invariant:** this crate does no IO and no formatting (docs/ARCHITECTURE.md): it returns
//! data, and the CLI writes tables, CSV, JSON and SVG.
//!
//! Units: radians and seconds inside, body axes, $\bar p = pb/2V$, derivatives per radian; the
//! lengths, masses and speeds are the case's own consistent units.
#![cfg_attr(docsrs, feature(doc_cfg))]

pub mod detail;
pub mod error;
pub mod oracle;
pub mod progress;
pub mod results;
pub mod run;
pub mod shard;
pub mod spec;
pub mod uncertainty;

pub use detail::{AverageEllipse, CycleDetail, TimeHistory, cycle_detail};
pub use error::SweepError;
pub use oracle::{AeroSource, PotentialFlow, SharedModel};
pub use progress::{Progress, Silent};
pub use results::{
    AlphaPoint, ConfigurationInfo, Counts, MaxAmplitude, MissingDetail, MissingDetailReason, Series, SweepResult,
    Timing,
};
pub use run::run;
pub use shard::{Shard, ShardOnset, ShardPoint, ShardResult, merge, run_shard};
pub use spec::{
    ALPHA_MATCH, Configuration, DetailOptions, DetailSelection, FlightPoint, MAX_POINTS, Pitch, SweepOptions, SweepSpec,
};
