//! The nonlinear vortex-lattice aerodynamic model: potential flow plus Polhamus vortex lift,
//! asymmetric in sideslip and roll, with vortex breakdown.
//!
//! [`VortexLatticeOracle`] is built once per geometry: lattice, influence matrix (LU-factored
//! once), unit solutions, load table ([`AeroModel`]) and suction tables ([`SuctionModel`]). A state
//! $(\alpha, \beta, \bar p, \bar r)$ is then a few thousand flops: the quadratic forms of the
//! potential loads and of the strip thrusts, the breakdown table and the vortex-lift increment.
//!
//! $$C = C_{potential}(k) + \Delta C_{vortex}\big(S_j(k_s, \psi),\ r_j,\ \Delta y_j\big)$$
//!
//! Every effect is switchable ([`NonlinearOptions`]) so that the contribution of each can be
//! tabulated ([`NonlinearOptions::ladder`]):
//!
//! | switch | off means |
//! |---|---|
//! | `vortex_lift` | the potential solution, exactly |
//! | `sideslip_asymmetry` | suction and breakdown evaluated at β = 0 (the potential part keeps β) |
//! | `rotary` | suction, breakdown and core drift see $\bar p = \bar r = 0$ |
//! | `breakdown` | the vortex lift is kept over the whole wing |
//! | `geometry.side_edge` | no side-edge suction or augmented vortex lift |
//! | `geometry.core_height_ratio` | `None`: no core drift |
//!
//! Body axes, radians, $\bar p = pb/2V$, $\bar r = rb/2V$ (body-axis rates), $C_l$ right wing
//! down. The coefficients are totals, so damping derivatives taken from them by
//! [`crate::average_conditions`] are secant slopes (docs/theory.md §1.1).

use crate::breakdown::{BreakdownCorrelation, SideConditions, side_conditions};
use crate::error::AeroError;
use crate::geometry::Geometry;
use crate::influence_matrix::SolverOptions;
use crate::lattice::LatticeSpec;
use crate::loads::{Loads, to_stability};
use crate::model::AeroModel;
use crate::solve::FlightState;
use crate::suction::{Side, SuctionModel, wake_yaw};
use crate::vortex_lift::{VortexLiftGeometry, increment, retained_fraction};
use serde::Serialize;
use std::sync::Arc;
use wingrock_model::{AeroState, AerodynamicModel, Coefficients, ModelError};

/// Which effects the nonlinear model includes (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct NonlinearOptions {
    /// Polhamus vortex lift (off: the potential solution exactly).
    pub vortex_lift: bool,
    /// Sideslip asymmetry of the suction (wake yaw) and of breakdown (effective sweep Λ ∓ β).
    pub sideslip_asymmetry: bool,
    /// Roll and yaw rate in the suction, the breakdown incidence and the core drift.
    pub rotary: bool,
    /// Vortex breakdown reduces the vortex lift aft of the breakdown point.
    pub breakdown: bool,
    /// Where the vortex lift acts, side edges, core drift.
    pub geometry: VortexLiftGeometry,
    /// The breakdown table.
    pub correlation: BreakdownCorrelation,
    /// ξ: spanwise fraction of the semispan where the roll rate's incidence change is taken
    /// for breakdown (default ½).
    pub breakdown_span_fraction: f64,
    /// Fraction of the vortex lift kept aft of breakdown (default 0: the suction analogy is
    /// applied only ahead of breakdown; a modelling choice, reported).
    pub retained_after_breakdown: f64,
}

impl Default for NonlinearOptions {
    /// Everything on except the core drift (which needs a core height, [`VortexLiftGeometry`]).
    fn default() -> Self {
        Self {
            vortex_lift: true,
            sideslip_asymmetry: true,
            rotary: true,
            breakdown: true,
            geometry: VortexLiftGeometry::default(),
            correlation: BreakdownCorrelation::default(),
            breakdown_span_fraction: 0.5,
            retained_after_breakdown: 0.0,
        }
    }
}

impl NonlinearOptions {
    /// The potential solution (every effect off).
    pub fn potential() -> Self {
        Self {
            vortex_lift: false,
            sideslip_asymmetry: false,
            rotary: false,
            breakdown: false,
            geometry: VortexLiftGeometry {
                side_edge: false,
                ..VortexLiftGeometry::default()
            },
            ..Self::default()
        }
    }

    /// Check the numeric options.
    pub fn validate(&self) -> Result<(), AeroError> {
        let check = |field: &'static str, v: f64, lo: f64, hi: f64, expected: &'static str| {
            if v.is_finite() && v >= lo && v <= hi {
                Ok(())
            } else {
                Err(AeroError::InvalidInput {
                    field,
                    value: v,
                    expected,
                })
            }
        };
        check(
            "vortex_span_fraction",
            self.geometry.span_fraction,
            0.0,
            1.0,
            "a fraction of the local semispan in [0, 1]",
        )?;
        if let Some(z) = self.geometry.core_height_ratio {
            check(
                "core_height_ratio",
                z,
                0.0,
                2.0,
                "a core height over the local semispan in [0, 2]",
            )?;
        }
        check(
            "breakdown_span_fraction",
            self.breakdown_span_fraction,
            0.0,
            1.0,
            "a fraction of the semispan in [0, 1]",
        )?;
        check(
            "retained_after_breakdown",
            self.retained_after_breakdown,
            0.0,
            1.0,
            "a fraction in [0, 1]",
        )?;
        self.correlation.validate()
    }

    /// The cumulative ladder of effects for a contribution table: potential; + symmetric vortex
    /// lift; + sideslip asymmetry; + rotary; + breakdown; + side edges (= the default); and, if
    /// `core_height_ratio` is given, + core drift. Each entry is (label, options).
    pub fn ladder(core_height_ratio: Option<f64>) -> Vec<(&'static str, NonlinearOptions)> {
        let mut o = Self::potential();
        let mut out = vec![("potential flow", o.clone())];
        o.vortex_lift = true;
        out.push(("+ vortex lift (symmetric suction)", o.clone()));
        o.sideslip_asymmetry = true;
        out.push(("+ sideslip asymmetry", o.clone()));
        o.rotary = true;
        out.push(("+ rotary (p, r in the suction)", o.clone()));
        o.breakdown = true;
        out.push(("+ vortex breakdown", o.clone()));
        o.geometry.side_edge = true;
        out.push(("+ side edges (= default)", o.clone()));
        if let Some(z) = core_height_ratio {
            o.geometry.core_height_ratio = Some(z);
            out.push(("+ core sidewash drift", o));
        }
        out
    }
}

/// The loads of one state with their parts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NonlinearLoads {
    /// The total (potential plus vortex lift), body and stability axes.
    pub loads: Loads,
    /// The potential solution alone.
    pub potential: Loads,
    /// Vortex normal-force coefficient of the right and left wing.
    pub vortex_normal_force: [f64; 2],
    /// Leading-edge suction coefficient $C_S$ of the right and left wing (before rotation).
    pub suction: [f64; 2],
    /// Breakdown of the right and left vortex (`None` when breakdown is off).
    pub breakdown: Option<[SideConditions; 2]>,
}

#[derive(Debug)]
struct Inner {
    model: AeroModel,
    suction: SuctionModel,
    /// Apex-to-tip leading-edge sweep of the right and left wing (rad), for the breakdown table.
    side_sweep: [f64; 2],
    /// Apex station and root chord (geometry x) for $x_{bd} = x_{apex} + (x_{bd}/c_r)\,c_r$.
    apex: f64,
    root_chord: f64,
}

/// The vortex-lattice model with vortex lift: an [`AerodynamicModel`] (module docs).
///
/// Cloning shares the factored model (an `Arc`); [`Self::with_options`] is cheap.
#[derive(Debug, Clone)]
pub struct VortexLatticeOracle {
    inner: Arc<Inner>,
    options: NonlinearOptions,
}

/// Another name for [`VortexLatticeOracle`]: the nonlinear aerodynamic model.
pub type NonlinearAero = VortexLatticeOracle;

impl VortexLatticeOracle {
    /// Wrap a built potential model (builds the suction tables once).
    pub fn new(model: AeroModel, options: NonlinearOptions) -> Result<Self, AeroError> {
        options.validate()?;
        let suction = SuctionModel::new(&model)?;
        let wing = model.geometry().wing();
        let sweep_of = |o: &crate::geometry::Outline| {
            let s = o.semispan();
            (o.x_le(s) - o.x_le(0.0)).atan2(s)
        };
        let side_sweep = [sweep_of(wing.right()), sweep_of(wing.left())];
        let apex = wing.right().x_le(0.0);
        let root_chord = wing.right().root_chord();
        Ok(Self {
            inner: Arc::new(Inner {
                model,
                suction,
                side_sweep,
                apex,
                root_chord,
            }),
            options,
        })
    }

    /// Build everything from a geometry.
    pub fn from_geometry(
        geometry: Geometry,
        spec: &LatticeSpec,
        solver: &SolverOptions,
        options: NonlinearOptions,
    ) -> Result<Self, AeroError> {
        Self::new(AeroModel::new(geometry, spec, solver)?, options)
    }

    /// The same factored model with other options.
    pub fn with_options(&self, options: NonlinearOptions) -> Result<Self, AeroError> {
        options.validate()?;
        Ok(Self {
            inner: Arc::clone(&self.inner),
            options,
        })
    }

    /// The options in use.
    pub fn options(&self) -> &NonlinearOptions {
        &self.options
    }

    /// The potential model underneath.
    pub fn model(&self) -> &AeroModel {
        &self.inner.model
    }

    /// The suction tables.
    pub fn suction(&self) -> &SuctionModel {
        &self.inner.suction
    }

    /// Loads of one state with the options in use.
    pub fn evaluate(&self, state: &FlightState) -> NonlinearLoads {
        self.evaluate_with(state, &self.options)
    }

    /// Loads of one state with `options` (which need not be validated again if they came from
    /// [`NonlinearOptions::ladder`] or `Default`).
    pub fn evaluate_with(&self, state: &FlightState, options: &NonlinearOptions) -> NonlinearLoads {
        let inner = &*self.inner;
        let table = inner.model.load_table();
        let potential = table.loads(state);
        if !options.vortex_lift {
            return NonlinearLoads {
                loads: potential,
                potential,
                vortex_normal_force: [0.0; 2],
                suction: [0.0; 2],
                breakdown: None,
            };
        }
        let beta = if options.sideslip_asymmetry { state.beta } else { 0.0 };
        let (pbar, rbar) = if options.rotary {
            (state.pbar, state.rbar)
        } else {
            (0.0, 0.0)
        };
        let seen = FlightState {
            alpha: state.alpha,
            beta,
            pbar,
            qbar: state.qbar,
            rbar,
        };
        let psi = if options.sideslip_asymmetry {
            wake_yaw(state.alpha, state.beta)
        } else {
            0.0
        };
        let suction = &inner.suction;
        let d = suction.distribution(&seen.weights(), psi);
        let conditions = options.breakdown.then(|| {
            let [r, _] = side_conditions(
                &options.correlation,
                state.alpha,
                beta,
                pbar,
                inner.side_sweep[0],
                options.breakdown_span_fraction,
            );
            let [_, l] = side_conditions(
                &options.correlation,
                state.alpha,
                beta,
                pbar,
                inner.side_sweep[1],
                options.breakdown_span_fraction,
            );
            [r, l]
        });
        let x_bd = |side: Side| match conditions {
            None => f64::INFINITY,
            Some(c) => inner.apex + c[usize::from(side == Side::Left)].position * inner.root_chord,
        };
        let after = options.retained_after_breakdown;
        let retained: Vec<f64> = suction
            .stations()
            .iter()
            .map(|st| retained_fraction(st.x_le_edges[0], st.x_le_edges[1], x_bd(st.side), after))
            .collect();
        let retained_se: Vec<f64> = suction
            .side_edges()
            .iter()
            .map(|el| retained_fraction(el.x_range[0], el.x_range[1], x_bd(el.side), after))
            .collect();
        let reference = inner.model.lattice().moment_reference();
        let rv = inner.model.reference();
        let inc = increment(
            suction,
            &d,
            &retained,
            &retained_se,
            pbar,
            rv.span,
            rv.area,
            [reference.x, reference.y, reference.z],
            &options.geometry,
        );
        let mut g = table.geometry_loads(&state.weights());
        for q in 0..6 {
            g[q] += inc.loads[q];
        }
        let body = table.body_coefficients(&g);
        NonlinearLoads {
            loads: Loads {
                state: *state,
                body,
                stability: to_stability(&body, state.alpha),
            },
            potential,
            vortex_normal_force: inc.normal_force,
            suction: [
                suction.suction_coefficient(&d, Some(Side::Right)),
                suction.suction_coefficient(&d, Some(Side::Left)),
            ],
            breakdown: conditions,
        }
    }

    /// Polhamus' constants of this planform from the lattice: $K_p = C_{N,p}/(\sin\alpha\cos\alpha)$
    /// and $K_v = \sum_j|S_j|/(q S\sin^2\alpha)$ at β = 0, the vortex lift the model applies (both
    /// independent of α for a flat wing, since the circulation is proportional to $\sin\alpha$);
    /// computed at α = 10°. A few strips near a pointed tip have a small negative thrust in the
    /// lattice, so $K_v$ is about 1–2 % above $C_S/\sin^2\alpha$.
    pub fn polhamus_constants(&self) -> Result<(f64, f64), AeroError> {
        let a = 10f64.to_radians();
        let state = FlightState::steady(a, 0.0)?;
        let p = self.inner.model.loads(&state);
        let (s, c) = a.sin_cos();
        let kp = -p.body.cz / (s * c);
        let d = self.inner.suction.distribution(&state.weights(), 0.0);
        let area = self.inner.model.reference().area;
        let kv = 2.0 * d.suction.iter().map(|x| x.abs()).sum::<f64>() / area / (s * s);
        Ok((kp, kv))
    }
}

impl AerodynamicModel for VortexLatticeOracle {
    fn coefficients(&self, state: &AeroState) -> Result<Coefficients, ModelError> {
        let s = FlightState::new(state.alpha, state.beta, state.pbar, 0.0, state.rbar)?;
        let l = self.evaluate(&s).loads;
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
        self.inner.model.reference().span
    }

    fn reference_area(&self) -> f64 {
        self.inner.model.reference().area
    }
}
