//! Where a configuration's aerodynamics come from, and the one model built from it.
//!
//! Every source becomes one [`SharedModel`]: an [`AerodynamicModel`] behind an `Arc`, built
//! once per configuration (for the vortex lattice: assembled and LU-factored once) and then
//! shared read-only by every α and flight condition of that configuration.

use crate::error::SweepError;
use std::sync::Arc;
use wingrock_aero::{
    AeroError, AeroModel, FlightState, Geometry, Lattice, LatticeSpec, NonlinearOptions, SolverOptions,
    VortexLatticeOracle,
};
use wingrock_model::{AeroState, AerodynamicModel, Coefficients, DerivativeTable, ModelError, PolynomialAero};

/// An aerodynamic model shared between the rayon workers of a sweep.
pub type SharedModel = Arc<dyn AerodynamicModel + Send + Sync>;

/// The source of a configuration's aerodynamics.
#[derive(Clone)]
pub enum AeroSource {
    /// A planform through the vortex lattice with the nonlinear effects of `nonlinear`
    /// (Polhamus vortex lift, sideslip and rotary asymmetry, breakdown,
    /// [`VortexLatticeOracle`]); [`NonlinearOptions::potential`] gives the potential solution.
    VortexLattice {
        /// The planform, fin and moment reference.
        geometry: Geometry,
        /// The lattice.
        lattice: LatticeSpec,
        /// Mach number, wake, symmetry, threads (use 1 inside a sweep).
        solver: SolverOptions,
        /// Which effects.
        nonlinear: NonlinearOptions,
    },
    /// A planform through the potential-flow vortex lattice alone ([`PotentialFlow`]).
    ///
    /// The lattice is built with `solver.threads` as given; use 1 (faer sequential) inside a
    /// sweep, which already runs one configuration per worker.
    PotentialLattice {
        /// The planform, fin and moment reference.
        geometry: Geometry,
        /// The lattice.
        lattice: LatticeSpec,
        /// Mach number, wake, symmetry, threads.
        solver: SolverOptions,
    },
    /// User data: the Eq. 2–3 derivatives against α ([`PolynomialAero`]), radians inside.
    Polynomial {
        /// The derivative columns.
        table: DerivativeTable,
        /// Reference span b.
        span: f64,
        /// Reference area S.
        area: f64,
    },
    /// Any model already built (e.g. the vortex-lattice model with vortex lift).
    Model(SharedModel),
}

impl std::fmt::Debug for AeroSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::VortexLattice { lattice, nonlinear, .. } => f
                .debug_struct("VortexLattice")
                .field("n_span", &lattice.n_span)
                .field("n_chord", &lattice.n_chord)
                .field("vortex_lift", &nonlinear.vortex_lift)
                .finish_non_exhaustive(),
            Self::PotentialLattice { lattice, .. } => f
                .debug_struct("PotentialLattice")
                .field("n_span", &lattice.n_span)
                .field("n_chord", &lattice.n_chord)
                .finish_non_exhaustive(),
            Self::Polynomial { table, span, area } => f
                .debug_struct("Polynomial")
                .field("alpha", &table.alpha)
                .field("span", span)
                .field("area", area)
                .finish_non_exhaustive(),
            Self::Model(_) => f.write_str("Model(..)"),
        }
    }
}

impl AeroSource {
    /// Build the model (the expensive step for a lattice).
    pub fn build(&self) -> Result<SharedModel, AeroError> {
        Ok(match self {
            Self::VortexLattice {
                geometry,
                lattice,
                solver,
                nonlinear,
            } => Arc::new(VortexLatticeOracle::from_geometry(
                geometry.clone(),
                lattice,
                solver,
                nonlinear.clone(),
            )?),
            Self::PotentialLattice {
                geometry,
                lattice,
                solver,
            } => Arc::new(PotentialFlow::new(AeroModel::new(geometry.clone(), lattice, solver)?)),
            Self::Polynomial { table, span, area } => Arc::new(PolynomialAero::new(table, *span, *area)?),
            Self::Model(m) => Arc::clone(m),
        })
    }

    /// Bytes of the influence matrices a build will hold: 4n² for a symmetric lattice of n
    /// vortices (two (n/2)² halves), 8n² otherwise; 0 without a lattice. Builds only the
    /// lattice geometry (cheap: n ≤ `wingrock_aero::lattice::MAX_VORTICES`), so a bad lattice is the
    /// same error the build would give.
    pub fn memory_estimate(&self) -> Result<u64, AeroError> {
        let (geometry, spec) = match self {
            Self::VortexLattice { geometry, lattice, .. } | Self::PotentialLattice { geometry, lattice, .. } => {
                (geometry, lattice)
            }
            Self::Polynomial { .. } | Self::Model(_) => return Ok(0),
        };
        let lattice = Lattice::new(geometry, spec)?;
        let n = lattice.len() as u64;
        Ok(if lattice.is_symmetric() { 4 * n * n } else { 8 * n * n })
    }

    /// A short label for output.
    pub fn label(&self) -> &'static str {
        match self {
            Self::VortexLattice { nonlinear, .. } if nonlinear.vortex_lift => "vortex lattice with vortex lift",
            Self::VortexLattice { .. } => "vortex lattice, vortex lift off",
            Self::PotentialLattice { .. } => "potential-flow vortex lattice",
            Self::Polynomial { .. } => "derivative table",
            Self::Model(_) => "aerodynamic model",
        }
    }

    /// Build with `threads` workers for the lattice (the two half-problem factorisations of a
    /// symmetric lattice run on separate threads when > 1; faer itself stays sequential).
    pub(crate) fn build_named(&self, name: &str, threads: usize) -> Result<SharedModel, SweepError> {
        let with = |solver: &SolverOptions| SolverOptions {
            threads: threads.max(1),
            ..*solver
        };
        let source = match self {
            Self::VortexLattice {
                geometry,
                lattice,
                solver,
                nonlinear,
            } => Self::VortexLattice {
                geometry: geometry.clone(),
                lattice: *lattice,
                solver: with(solver),
                nonlinear: nonlinear.clone(),
            },
            Self::PotentialLattice {
                geometry,
                lattice,
                solver,
            } => Self::PotentialLattice {
                geometry: geometry.clone(),
                lattice: *lattice,
                solver: with(solver),
            },
            other => other.clone(),
        };
        source.build().map_err(|source| SweepError::Build {
            configuration: name.to_string(),
            source,
        })
    }
}

/// The potential-flow vortex lattice as an [`AerodynamicModel`]: a thin adapter over
/// [`AeroModel::loads`], for the potential solution without the vortex-lift machinery.
///
/// $C_L$ and $C_D$ are the stability-axis lift and induced drag; $C_Y$, $C_l$, $C_m$, $C_n$
/// are body-axis coefficients (the trait's convention); the pitch rate is zero. The loads are
/// quadratic in the state weights, so the secant damping $C_{l_{pt}}(\beta, \bar p)$ is linear
/// in β and p̄: this model gives $C_{l_{pp}} = 0$ and no vortex-lift nonlinearity.
#[derive(Debug, Clone)]
pub struct PotentialFlow {
    model: AeroModel,
}

impl PotentialFlow {
    /// Wrap a built lattice model.
    pub fn new(model: AeroModel) -> Self {
        Self { model }
    }

    /// The lattice model.
    pub fn model(&self) -> &AeroModel {
        &self.model
    }
}

impl AerodynamicModel for PotentialFlow {
    fn coefficients(&self, s: &AeroState) -> Result<Coefficients, ModelError> {
        let state = FlightState::new(s.alpha, s.beta, s.pbar, 0.0, s.rbar)?;
        let l = self.model.loads(&state);
        Ok(Coefficients {
            lift: l.stability.lift,
            drag: l.stability.drag,
            side_force: l.body.cy,
            rolling_moment: l.body.cl,
            pitching_moment: l.body.cm,
            yawing_moment: l.body.cn,
        })
    }

    fn reference_span(&self) -> f64 {
        self.model.reference().span
    }

    fn reference_area(&self) -> f64 {
        self.model.reference().area
    }
}
