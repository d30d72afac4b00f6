//! The one serde schema of a case file: every section optional, every unknown key an error.
//!
//! Each command reads the sections it can use through a view ([`crate::PredictCase`],
//! [`crate::SweepCase`], [`crate::PlanformCase`], [`crate::UnsteadyCase`]) and names every other
//! section present in [`Notes`](crate::Notes) rather than ignoring it. The keys are a public
//! contract (README "Case files"); degrees are converted to radians by the views, never here.

use crate::error::{CaseError, TomlError};
use serde::Deserialize;

/// The unit system declared by a case. Only the default gravity and the speed label depend on
/// it: every other input is either nondimensional or taken in the declared consistent units.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub enum Units {
    /// ft, slug, lbf, s.
    US,
    /// m, kg, N, s.
    SI,
}

/// A whole case file as written. The sections are documented in README "Case files",
/// docs/aero-model.md (geometry, lattice, vortex lift) and docs/unsteady.md.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseDocument {
    pub(crate) name: Option<String>,
    pub(crate) units: Option<Units>,
    pub(crate) reference: Option<ReferenceTable>,
    pub(crate) mass: Option<MassTable>,
    pub(crate) flight: Option<FlightTable>,
    // A table, not a struct: its values are numbers or per-α lists (`derivatives.alpha_deg`),
    // and its keys are checked by hand against DERIVATIVE_KEYS.
    pub(crate) derivatives: Option<toml::Table>,
    pub(crate) polynomial: Option<PolynomialTable>,
    pub(crate) model: Option<ModelTable>,
    pub(crate) geometry: Option<GeometryTable>,
    pub(crate) lattice: Option<LatticeTable>,
    pub(crate) vortex_lift: Option<VortexLiftTable>,
    pub(crate) sweep: Option<SweepTable>,
    pub(crate) experiment: Option<ExperimentTable>,
    pub(crate) unsteady: Option<UnsteadyTable>,
    /// Per-derivative uncertainties of `predict` and `sweep` (docs/uncertainty.md); its keys
    /// are checked by `wingrock_sweep::uncertainty`.
    pub(crate) uncertainty: Option<wingrock_sweep::uncertainty::UncertaintySpec>,
}

impl CaseDocument {
    /// Parse case text (TOML). Only the syntax, the types and the key names are checked here;
    /// the views check values.
    pub fn parse(text: &str) -> Result<Self, CaseError> {
        toml::from_str(text).map_err(|e| CaseError::Toml(TomlError::new(&e, text)))
    }

    /// The sections present, by name (`[flight]`), in schema order.
    pub fn sections(&self) -> Vec<&'static str> {
        [
            (self.reference.is_some(), "[reference]"),
            (self.mass.is_some(), "[mass]"),
            (self.flight.is_some(), "[flight]"),
            (self.derivatives.is_some(), "[derivatives]"),
            (self.polynomial.is_some(), "[polynomial]"),
            (self.model.is_some(), "[model]"),
            (self.geometry.is_some(), "[geometry]"),
            (self.lattice.is_some(), "[lattice]"),
            (self.vortex_lift.is_some(), "[vortex_lift]"),
            (self.sweep.is_some(), "[sweep]"),
            (self.experiment.is_some(), "[experiment]"),
            (self.unsteady.is_some(), "[unsteady]"),
            (self.uncertainty.is_some(), "[uncertainty]"),
        ]
        .into_iter()
        .filter_map(|(present, name)| present.then_some(name))
        .collect()
    }
}

/// `[reference]`: the reference area S and span b of the coefficients.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ReferenceTable {
    pub(crate) area: Option<f64>,
    pub(crate) span: Option<f64>,
}

/// `[mass]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub(crate) struct MassTable {
    pub(crate) Ixx: Option<f64>,
    pub(crate) mass: Option<f64>,
    pub(crate) Izz: Option<f64>,
    pub(crate) Ixz: Option<f64>,
    /// Torque per rad/s of the free-to-roll rig's bearing (`wingrock unsteady` only).
    pub(crate) bearing_friction: Option<f64>,
}

/// `[flight]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct FlightTable {
    pub(crate) speed: Option<f64>,
    pub(crate) density: Option<f64>,
    /// A number, a list, or a range table `{ from, to, step }` (deg).
    pub(crate) alpha_deg: Option<toml::Value>,
    pub(crate) theta_deg: Option<f64>,
    pub(crate) gravity: Option<f64>,
    pub(crate) mach: Option<f64>,
}

/// `[polynomial]`: a rolling-moment model of the literature's form (docs/theory.md §2.1),
/// $\ddot\phi = C_1 C_l - C_2 \dot\phi$ with
/// $C_l = a_1\phi + a_2\dot\phi + a_3\phi^3 + a_4\phi^2\dot\phi + a_5\phi\dot\phi^2$.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub(crate) struct PolynomialTable {
    pub(crate) C1: Option<f64>,
    pub(crate) C2: Option<f64>,
    pub(crate) a1: Option<f64>,
    pub(crate) a2: Option<f64>,
    pub(crate) a3: Option<f64>,
    pub(crate) a4: Option<f64>,
    pub(crate) a5: Option<f64>,
    /// Seconds per unit of the model's time (default 1: the model's time is in seconds, or
    /// nondimensional and reported as such).
    pub(crate) time_unit_s: Option<f64>,
}

/// `[model]`: the equations of motion and the sweep's iteration choices.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ModelTable {
    pub(crate) dof: Option<i64>,
    pub(crate) method: Option<String>,
    pub(crate) kinematics: Option<String>,
    pub(crate) reading: Option<String>,
    pub(crate) beta_update: Option<String>,
    pub(crate) aero: Option<String>,
}

/// `[geometry]`: a planform for the vortex lattice (docs/aero-model.md).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct GeometryTable {
    /// An AVL geometry file, relative to the case file (docs/avl.md); excludes every other key.
    pub(crate) avl: Option<String>,
    pub(crate) planform: Option<String>,
    pub(crate) root_chord: Option<f64>,
    pub(crate) sweep_deg: Option<f64>,
    pub(crate) span: Option<f64>,
    pub(crate) aspect_ratio: Option<f64>,
    pub(crate) taper: Option<f64>,
    pub(crate) te_sweep_deg: Option<f64>,
    pub(crate) quarter_chord_sweep_deg: Option<f64>,
    pub(crate) inner_sweep_deg: Option<f64>,
    pub(crate) outer_sweep_deg: Option<f64>,
    pub(crate) break_span: Option<f64>,
    // Lists, not `[f64; 2]`: serde's fixed arrays ignore extra elements (`[x, y, 3.0]` was
    // accepted once); the geometry view checks the length and names the point.
    pub(crate) leading_edge: Option<Vec<Vec<f64>>>,
    pub(crate) trailing_edge: Option<Vec<Vec<f64>>>,
    pub(crate) incidence_deg: Option<f64>,
    pub(crate) moment_ref_x: Option<f64>,
    pub(crate) moment_ref_z: Option<f64>,
    pub(crate) ref_area: Option<f64>,
    pub(crate) ref_span: Option<f64>,
    pub(crate) ref_chord: Option<f64>,
    pub(crate) fin: Option<FinTable>,
}

/// `[geometry.fin]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct FinTable {
    pub(crate) root_chord: Option<f64>,
    pub(crate) tip_chord: Option<f64>,
    pub(crate) sweep_deg: Option<f64>,
    pub(crate) height: Option<f64>,
    pub(crate) x: Option<f64>,
}

/// `[lattice]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct LatticeTable {
    pub(crate) n_span: Option<i64>,
    pub(crate) n_chord: Option<i64>,
    pub(crate) spacing: Option<String>,
    pub(crate) span_spacing: Option<String>,
    pub(crate) chord_spacing: Option<String>,
    /// AVL's chordwise spacing parameter (docs/avl.md), instead of `chord_spacing`.
    pub(crate) cspace: Option<f64>,
    /// AVL's spanwise spacing parameter, instead of `span_spacing`.
    pub(crate) sspace: Option<f64>,
    pub(crate) fin_n_span: Option<i64>,
    pub(crate) fin_n_chord: Option<i64>,
    pub(crate) wake_angle_deg: Option<f64>,
}

/// `[vortex_lift]`: the effects of the nonlinear model, and the average dynamic condition of the
/// `derivatives` report.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct VortexLiftTable {
    pub(crate) beta_ave_deg: Option<f64>,
    pub(crate) pbar_ave: Option<f64>,
    pub(crate) reading: Option<String>,
    pub(crate) sideslip_asymmetry: Option<bool>,
    pub(crate) rotary: Option<bool>,
    pub(crate) breakdown: Option<bool>,
    pub(crate) side_edge: Option<bool>,
    pub(crate) vortex_span_fraction: Option<f64>,
    pub(crate) core_height_ratio: Option<f64>,
    pub(crate) retained_after_breakdown: Option<f64>,
}

/// `[sweep]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SweepTable {
    pub(crate) speeds: Option<Vec<f64>>,
    pub(crate) loops_alpha_deg: Option<toml::Value>,
    pub(crate) configuration: Option<Vec<toml::Table>>,
    pub(crate) max_memory_mib: Option<i64>,
    /// With `model.aero = "unsteady"`: confirm each α by a free-to-roll run of the lattice.
    pub(crate) free_roll: Option<bool>,
    /// With `model.aero = "unsteady"`: also run the outer iteration with the derivatives
    /// re-identified at each iterate's average dynamic conditions.
    pub(crate) average_conditions: Option<bool>,
}

/// `[experiment]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ExperimentTable {
    pub(crate) source: Option<String>,
    pub(crate) alpha_deg: Option<Vec<f64>>,
    pub(crate) amplitude_deg: Option<Vec<f64>>,
    pub(crate) period_s: Option<Vec<f64>>,
}

/// `[unsteady]` (docs/unsteady.md).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct UnsteadyTable {
    pub(crate) motion: Option<String>,
    pub(crate) time_step: Option<f64>,
    pub(crate) duration: Option<f64>,
    pub(crate) wake_length: Option<f64>,
    pub(crate) core_fraction: Option<f64>,
    /// Absolute core radius (root chords) at the wake nodes; absent: `core_fraction` of a panel.
    pub(crate) sheet_core: Option<f64>,
    /// `"allowed"` (default) or `"reflected"`: a wake node's move through the wing.
    pub(crate) wake_penetration: Option<String>,
    pub(crate) far_wake: Option<String>,
    pub(crate) wake_convection: Option<String>,
    /// `"double"` (default) or `"single"`: the wake's influence at control points and midpoints.
    pub(crate) wake_influence: Option<String>,
    pub(crate) kutta: Option<String>,
    /// `"attached"` (default) or `"shed"`: the leading-edge sheets at the apex.
    pub(crate) apex: Option<String>,
    pub(crate) leading_edge_separation: Option<bool>,
    pub(crate) free_wake: Option<bool>,
    pub(crate) max_node_speed: Option<f64>,
    pub(crate) max_wake_rings: Option<i64>,
    pub(crate) beta_deg: Option<f64>,
    pub(crate) phi0_deg: Option<f64>,
    pub(crate) amplitude_deg: Option<f64>,
    pub(crate) reduced_frequency: Option<f64>,
    pub(crate) cycles: Option<f64>,
    pub(crate) hold: Option<f64>,
    pub(crate) p0: Option<f64>,
    pub(crate) max_time: Option<f64>,
    pub(crate) settle_tolerance: Option<f64>,
    pub(crate) settle_cycles: Option<i64>,
    pub(crate) decay_floor_deg: Option<f64>,
}
