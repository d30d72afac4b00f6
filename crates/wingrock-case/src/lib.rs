//! The wingrock case file: one TOML schema with optional sections, parsed from text into the
//! input types of the library crates.
//!
//! [`CaseDocument`] is the schema: every section of every command (`[reference]`, `[mass]`,
//! `[flight]`, `[derivatives]`, `[polynomial]`, `[model]`, `[geometry]`, `[lattice]`,
//! `[vortex_lift]`, `[sweep]`, `[experiment]`, `[unsteady]`), each optional, every unknown key
//! an error. A command reads the document through its view:
//!
//! * [`PredictCase`] (`predict`, `simulate`): constant derivatives or a polynomial roll model at
//!   one or more α → [`wingrock_dynamics::Case`];
//! * [`SweepCase`] (`sweep`): a planform or a derivative table across α, speeds and
//!   configurations → [`wingrock_sweep::SweepSpec`];
//! * [`PlanformCase`] (`derivatives`, `aero`): a planform for the steady vortex lattice;
//! * [`UnsteadyCase`] (`unsteady`): a planform, a motion and the unsteady lattice's options.
//!
//! A view checks every value it reads (finite, in its physical domain, consistent with the
//! others) and returns a [`CaseError`] that names the key, the value and what was expected. A
//! section or key that the command cannot use is named in the view's `notes`, never dropped
//! silently. Degrees exist only in the file: every angle handed on is in radians, and every α
//! list or range is expanded and checked here (docs/case-files.md).
//!
//! The crate parses `&str` only: reading files (and the size cap on them) is the caller's.

pub mod common;
pub mod derivatives;
pub mod error;
pub mod geometry;
pub mod planform;
pub mod predict;
pub mod schema;
pub mod sweep;
pub mod table_family;
pub mod unsteady;
pub mod values;
pub mod vortex_lift;

pub use common::{ModelChoice, Notes};
pub use error::{CaseError, TomlError, num};
pub use geometry::{AvlGeometry, AvlLoader, default_lattice, with_avl_loader};
pub use planform::PlanformCase;
pub use predict::{PolynomialCase, PredictCase, RollCase};
pub use schema::{CaseDocument, Units};
pub use sweep::{AeroKind, Experiment, SweepCase};
pub use table_family::{TableFamilySource, derivatives_at};
pub use unsteady::{IdentifySource, UnsteadyCase, UnsteadyRun, UnsteadySweep};
pub use values::{MAX_ALPHA_POINTS, check_alpha, parse_alpha_list};
pub use vortex_lift::AverageCondition;
