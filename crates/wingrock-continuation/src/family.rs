//! One-parameter families of models: what the continuation needs from a model at a parameter
//! value $\lambda$.
//!
//! The continuation works on the Poincaré return map of `wingrock_dynamics::shooting` (section
//! $\dot\varphi = 0$ at the positive roll peak), so a family supplies the map and its Jacobian,
//! the orbit measurement, the linear growth rate of the trim (for the Hopf point) and the
//! first-order cycles that are drawn alongside.

use crate::error::ContinuationError;
use crate::parameter::Parameter;
use serde::Serialize;
use wingrock_asymptotic::{CycleStability, averaging};
use wingrock_dynamics::{
    Case, Derivatives, Eq5Roll, FlightCondition, Kinematics, LateralModel, MassProperties, PeriodicOrbit,
    PolynomialRoll, SectionMap, ThreeDof, periodic_orbit_3dof, periodic_orbit_3dof_at, periodic_orbit_roll,
    periodic_orbit_roll_at, section_coordinates_3dof, section_map_3dof, section_map_roll,
};
use wingrock_model::AerodynamicModel;
use wingrock_solver::{
    Dof, LinearStability, Method, Outcome, PredictOptions, QuasiSteadyLateral, QuasiSteadyRoll, linear_stability_3dof,
    linear_stability_lateral, linear_stability_roll, predict,
};

/// The first-order method behind a [`FirstOrderCycle`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FirstOrderMethod {
    /// 1-DOF Eq. 9 in closed form, or the quadrature averaging of docs/theory.md §2.1 where Eq. 9
    /// does not apply ($C_{l_0} \ne 0$, exact kinematics, polynomial models): every root.
    Averaging,
    /// The paper's 3-DOF Eqs. 19–22, every root of the cubic (docs/theory.md §2.4).
    Paper,
    /// The consistent first-harmonic balance HB1 (docs/theory.md §2.5), every root.
    HarmonicBalance,
    /// The paper's outer aero–dynamics iteration at the average dynamic conditions
    /// (docs/theory.md §3) of a planform's sweep: its converged cycle at each swept α.
    OuterIteration,
}

/// One first-order limit cycle at one parameter value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FirstOrderCycle {
    /// The parameter, internal units.
    pub parameter: f64,
    /// First-harmonic roll amplitude, rad.
    pub amplitude: f64,
    /// Period, s.
    pub period: f64,
    /// The method's stability label.
    pub stable: bool,
}

/// A one-parameter family of roll models, as the continuation sees it.
pub trait Family: Sync {
    /// The parameter's name (a case key).
    fn parameter_name(&self) -> &'static str;
    /// The parameter value of the base case.
    fn base_value(&self) -> f64;
    /// Number of section coordinates and the index of the amplitude coordinate (the one that
    /// deflates the trivial fixed point, `wingrock_dynamics::shooting`).
    fn section(&self) -> (usize, usize);
    /// The return map at `lambda` from the section point `u`.
    fn section_map(&self, lambda: f64, u: &[f64]) -> Result<SectionMap, ContinuationError>;
    /// The measured orbit through the (converged) section point `u`.
    fn orbit(&self, lambda: f64, u: &[f64]) -> Result<PeriodicOrbit, ContinuationError>;
    /// The periodic orbit nearest a roll amplitude guess (rad) by shooting's own Newton.
    fn shoot(&self, lambda: f64, amplitude_guess: f64) -> Result<PeriodicOrbit, ContinuationError>;
    /// The section coordinates of an orbit's `initial_state`.
    fn section_point(&self, orbit: &PeriodicOrbit) -> Vec<f64>;
    /// A section point of roll amplitude `amplitude` near the trim (a start near a Hopf point).
    fn small_orbit_guess(&self, lambda: f64, amplitude: f64) -> Result<Vec<f64>, ContinuationError>;
    /// The largest real part of an oscillatory (complex) eigenvalue pair of the trim, 1/s, or
    /// `None` if the trim has none: its zeros are the Hopf points.
    fn linear_growth(&self, lambda: f64) -> Result<Option<f64>, ContinuationError>;
    /// Every first-order cycle at `lambda`, by method.
    fn first_order(&self, lambda: f64) -> Vec<(FirstOrderMethod, FirstOrderCycle)>;
}

fn oscillatory_growth(s: &LinearStability) -> Option<f64> {
    s.eigenvalues
        .iter()
        .filter(|e| e.1 != 0.0)
        .map(|e| e.0)
        .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))))
}

/// The number of 3-DOF section coordinates of `m` and the index of the amplitude coordinate.
fn section_shape_3dof<M: LateralModel + ?Sized>(m: &M) -> (usize, usize) {
    let (sec, amp) = section_coordinates_3dof(m);
    (sec.len(), sec.iter().position(|&i| i == amp).unwrap_or(0))
}

/// The 3-DOF section coordinates of an orbit's `initial_state` $[\beta, \varphi, p, \psi, \dot\psi]$
/// (the reduced index 3, $\dot\psi$, is its element 4).
fn section_point_3dof<M: LateralModel + ?Sized>(m: &M, orbit: &PeriodicOrbit) -> Vec<f64> {
    let (sec, _) = section_coordinates_3dof(m);
    let y = &orbit.initial_state;
    sec.iter().map(|&i| if i == 3 { y[4] } else { y[i] }).collect()
}

/// A 3-DOF section point of roll amplitude `amplitude` near the trim: the in-phase sideslip of
/// Eq. 12 (β ≈ Ȳ_p φ, the paper's start G_0); the corrector's Newton finds the true mode ratio
/// (near the trim the map is linear).
fn small_orbit_guess_3dof<M: LateralModel + ?Sized>(m: &M, amplitude: f64) -> Vec<f64> {
    let (sec, _) = section_coordinates_3dof(m);
    let z = [m.sideslip_per_roll() * amplitude, amplitude, 0.0, 0.0];
    sec.iter().map(|&i| z[i]).collect()
}

/// A derivative-set [`Case`] with one [`Parameter`] free, 1-DOF (Eq. 5) or 3-DOF (Eqs. 12–14).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaseFamily {
    /// The base case.
    pub case: Case,
    /// The free parameter.
    pub parameter: Parameter,
    /// Model.
    pub dof: Dof,
    /// Sideslip (1-DOF) or gravity (3-DOF) kinematics.
    pub kinematics: Kinematics,
    /// With [`Parameter::Alpha`], θ = α at every point (the CLI's default when the case sets no
    /// `theta_deg`).
    pub theta_follows_alpha: bool,
}

impl CaseFamily {
    /// The family of `case` in `parameter`; θ follows α when the case has θ = α.
    pub fn new(case: Case, parameter: Parameter, dof: Dof, kinematics: Kinematics) -> Result<Self, ContinuationError> {
        if dof == Dof::One && !parameter.acts_on_1dof() {
            return Err(ContinuationError::ParameterWithoutEffect {
                name: parameter.key(),
                dof: 1,
            });
        }
        Ok(Self {
            case,
            parameter,
            dof,
            kinematics,
            theta_follows_alpha: case.flight.theta == case.flight.alpha_s,
        })
    }

    /// The validated case at `lambda`.
    pub fn case_at(&self, lambda: f64) -> Result<Case, ContinuationError> {
        let c = self.parameter.set(&self.case, lambda, self.theta_follows_alpha);
        match self.dof {
            Dof::One => c.validate_1dof()?,
            Dof::Three => c.validate_3dof()?,
        }
        Ok(c)
    }

    fn roll(&self, lambda: f64) -> Result<Eq5Roll, ContinuationError> {
        Ok(Eq5Roll::from_case(&self.case_at(lambda)?, self.kinematics))
    }

    fn three(&self, lambda: f64) -> Result<ThreeDof, ContinuationError> {
        Ok(ThreeDof::from_case(&self.case_at(lambda)?, self.kinematics))
    }
}

impl Family for CaseFamily {
    fn parameter_name(&self) -> &'static str {
        self.parameter.key()
    }
    fn base_value(&self) -> f64 {
        self.parameter.get(&self.case)
    }
    fn section(&self) -> (usize, usize) {
        match self.dof {
            Dof::One => (1, 0),
            Dof::Three => section_shape_3dof(&ThreeDof::from_case(&self.case, self.kinematics)),
        }
    }
    fn section_map(&self, lambda: f64, u: &[f64]) -> Result<SectionMap, ContinuationError> {
        Ok(match self.dof {
            Dof::One => section_map_roll(&self.roll(lambda)?, u.first().copied().unwrap_or(f64::NAN))?,
            Dof::Three => section_map_3dof(&self.three(lambda)?, u)?,
        })
    }
    fn orbit(&self, lambda: f64, u: &[f64]) -> Result<PeriodicOrbit, ContinuationError> {
        Ok(match self.dof {
            Dof::One => periodic_orbit_roll_at(&self.roll(lambda)?, u.first().copied().unwrap_or(f64::NAN))?,
            Dof::Three => periodic_orbit_3dof_at(&self.three(lambda)?, u)?,
        })
    }
    fn shoot(&self, lambda: f64, amplitude_guess: f64) -> Result<PeriodicOrbit, ContinuationError> {
        Ok(match self.dof {
            Dof::One => periodic_orbit_roll(&self.roll(lambda)?, amplitude_guess)?,
            Dof::Three => periodic_orbit_3dof(&self.three(lambda)?, amplitude_guess, None)?,
        })
    }
    fn section_point(&self, orbit: &PeriodicOrbit) -> Vec<f64> {
        match self.dof {
            Dof::One => vec![orbit.initial_state[0]],
            Dof::Three => section_point_3dof(&ThreeDof::from_case(&self.case, self.kinematics), orbit),
        }
    }
    fn small_orbit_guess(&self, lambda: f64, amplitude: f64) -> Result<Vec<f64>, ContinuationError> {
        match self.dof {
            Dof::One => Ok(vec![amplitude]),
            Dof::Three => Ok(small_orbit_guess_3dof(&self.three(lambda)?, amplitude)),
        }
    }
    fn linear_growth(&self, lambda: f64) -> Result<Option<f64>, ContinuationError> {
        match self.dof {
            Dof::One => {
                let m = self.roll(lambda)?;
                let phi_guess = -m.l0 / (m.sin_alpha * m.l_beta);
                let (_, s) = linear_stability_roll(&m, phi_guess)?;
                Ok(oscillatory_growth(&s))
            }
            Dof::Three => {
                let m = self.three(lambda)?;
                Ok(oscillatory_growth(&linear_stability_3dof(&m.barred)?))
            }
        }
    }
    fn first_order(&self, lambda: f64) -> Vec<(FirstOrderMethod, FirstOrderCycle)> {
        let Ok(case) = self.case_at(lambda) else {
            return Vec::new();
        };
        let methods: &[(Method, FirstOrderMethod)] = match self.dof {
            Dof::One => &[(Method::Paper, FirstOrderMethod::Averaging)],
            Dof::Three => &[
                (Method::Paper, FirstOrderMethod::Paper),
                (Method::HarmonicBalance, FirstOrderMethod::HarmonicBalance),
            ],
        };
        let mut out = Vec::new();
        for &(method, label) in methods {
            let opts = PredictOptions {
                dof: self.dof,
                method,
                kinematics: self.kinematics,
            };
            if let Ok(p) = predict(&case, &opts)
                && let Outcome::LimitCycles(cycles) = p.outcome
            {
                out.extend(cycles.iter().map(|c| {
                    (
                        label,
                        FirstOrderCycle {
                            parameter: lambda,
                            amplitude: c.amplitude,
                            period: c.period,
                            stable: c.stable,
                        },
                    )
                }));
            }
        }
        out
    }
}

/// A case whose derivatives are tabulated against α, continued in α: at each α the derivatives
/// come from `derivatives_at` (for example the linear interpolation of a `[derivatives]` table,
/// as the sweep reads it), the rest of the case (flight, mass, reference) from the base case.
/// The caller keeps the range inside the table: the family does not extrapolate, and an α where
/// `derivatives_at` fails ends the branch as a corrector failure naming it.
pub struct TabulatedAlphaFamily<F> {
    base: CaseFamily,
    derivatives_at: F,
}

impl<F: Fn(f64) -> Result<Derivatives, ContinuationError>> TabulatedAlphaFamily<F> {
    /// The family of `case` (its derivatives replaced at each α by `derivatives_at(α)`, α in
    /// rad); θ follows α when the case has θ = α.
    pub fn new(case: Case, dof: Dof, kinematics: Kinematics, derivatives_at: F) -> Result<Self, ContinuationError> {
        let case = Case {
            derivatives: derivatives_at(case.flight.alpha_s)?,
            ..case
        };
        Ok(Self {
            base: CaseFamily::new(case, Parameter::Alpha, dof, kinematics)?,
            derivatives_at,
        })
    }

    /// The derivative-set family frozen at `alpha`: the base case with the derivatives there.
    pub fn at(&self, alpha: f64) -> Result<CaseFamily, ContinuationError> {
        Ok(CaseFamily {
            case: Case {
                derivatives: (self.derivatives_at)(alpha)?,
                ..self.base.case
            },
            ..self.base
        })
    }
}

impl<F: Fn(f64) -> Result<Derivatives, ContinuationError> + Sync> Family for TabulatedAlphaFamily<F> {
    fn parameter_name(&self) -> &'static str {
        self.base.parameter_name()
    }
    fn base_value(&self) -> f64 {
        self.base.base_value()
    }
    fn section(&self) -> (usize, usize) {
        self.base.section()
    }
    fn section_map(&self, lambda: f64, u: &[f64]) -> Result<SectionMap, ContinuationError> {
        self.at(lambda)?.section_map(lambda, u)
    }
    fn orbit(&self, lambda: f64, u: &[f64]) -> Result<PeriodicOrbit, ContinuationError> {
        self.at(lambda)?.orbit(lambda, u)
    }
    fn shoot(&self, lambda: f64, amplitude_guess: f64) -> Result<PeriodicOrbit, ContinuationError> {
        self.at(lambda)?.shoot(lambda, amplitude_guess)
    }
    fn section_point(&self, orbit: &PeriodicOrbit) -> Vec<f64> {
        self.base.section_point(orbit)
    }
    fn small_orbit_guess(&self, lambda: f64, amplitude: f64) -> Result<Vec<f64>, ContinuationError> {
        self.at(lambda)?.small_orbit_guess(lambda, amplitude)
    }
    fn linear_growth(&self, lambda: f64) -> Result<Option<f64>, ContinuationError> {
        self.at(lambda)?.linear_growth(lambda)
    }
    fn first_order(&self, lambda: f64) -> Vec<(FirstOrderMethod, FirstOrderCycle)> {
        self.at(lambda).map(|f| f.first_order(lambda)).unwrap_or_default()
    }
}

/// An aerodynamic model (a planform's vortex lattice with vortex lift, or any other
/// [`AerodynamicModel`]) continued in α through its own quasi-steady equations of motion: at
/// each α the 1-DOF free-to-roll motion
/// $\ddot\varphi = \bar q S b\,C_l(\alpha, \beta(\varphi), \bar p)/I_{xx}$ ([`QuasiSteadyRoll`]), or
/// the paper's 3-DOF Eqs. 12–14 with the model's $C_Y$, $C_l$, $C_n$ in place of the derivative
/// expansion ([`QuasiSteadyLateral`]), so the branch needs no derivative set and no averaging.
/// The first-order theory drawn alongside is the paper's outer iteration on the same model, which
/// the caller supplies ([`Family::first_order`] here gives none; see there).
pub struct ModelAlphaFamily<'a, M: ?Sized> {
    model: &'a M,
    flight: FlightCondition,
    mass: MassProperties,
    dof: Dof,
    kinematics: Kinematics,
    /// θ = α at every point (when the base flight has θ = α).
    theta_follows_alpha: bool,
}

impl<'a, M: AerodynamicModel + ?Sized> ModelAlphaFamily<'a, M> {
    /// The family of `model` with the speed, density and gravity of `flight` (its `alpha_s` is
    /// the base value; θ follows α when the flight has θ = α) and the mass properties of `mass`;
    /// the inputs are checked here, once.
    pub fn new(
        model: &'a M,
        flight: FlightCondition,
        mass: MassProperties,
        dof: Dof,
        kinematics: Kinematics,
    ) -> Result<Self, ContinuationError> {
        let f = Self {
            model,
            flight,
            mass,
            dof,
            kinematics,
            theta_follows_alpha: flight.theta == flight.alpha_s,
        };
        // the equations at the base α check every input once
        match dof {
            Dof::One => {
                f.roll(flight.alpha_s)?;
            }
            Dof::Three => {
                f.lateral(flight.alpha_s)?;
            }
        }
        Ok(f)
    }

    fn flight_at(&self, alpha: f64) -> FlightCondition {
        FlightCondition {
            alpha_s: alpha,
            theta: if self.theta_follows_alpha {
                alpha
            } else {
                self.flight.theta
            },
            ..self.flight
        }
    }

    /// The 1-DOF roll equation at `alpha` (rad).
    pub fn roll(&self, alpha: f64) -> Result<QuasiSteadyRoll<'a, M>, ContinuationError> {
        Ok(QuasiSteadyRoll::new(
            self.model,
            &self.flight_at(alpha),
            &self.mass,
            self.kinematics,
        )?)
    }

    /// The 3-DOF equations at `alpha` (rad).
    pub fn lateral(&self, alpha: f64) -> Result<QuasiSteadyLateral<'a, M>, ContinuationError> {
        Ok(QuasiSteadyLateral::new(
            self.model,
            &self.flight_at(alpha),
            &self.mass,
            self.kinematics,
        )?)
    }
}

impl<M: AerodynamicModel + ?Sized> Family for ModelAlphaFamily<'_, M> {
    fn parameter_name(&self) -> &'static str {
        Parameter::Alpha.key()
    }
    fn base_value(&self) -> f64 {
        self.flight.alpha_s
    }
    fn section(&self) -> (usize, usize) {
        match (self.dof, self.lateral(self.flight.alpha_s)) {
            (Dof::Three, Ok(m)) => section_shape_3dof(&m),
            _ => (1, 0),
        }
    }
    fn section_map(&self, lambda: f64, u: &[f64]) -> Result<SectionMap, ContinuationError> {
        Ok(match self.dof {
            Dof::One => section_map_roll(&self.roll(lambda)?, u.first().copied().unwrap_or(f64::NAN))?,
            Dof::Three => section_map_3dof(&self.lateral(lambda)?, u)?,
        })
    }
    fn orbit(&self, lambda: f64, u: &[f64]) -> Result<PeriodicOrbit, ContinuationError> {
        Ok(match self.dof {
            Dof::One => periodic_orbit_roll_at(&self.roll(lambda)?, u.first().copied().unwrap_or(f64::NAN))?,
            Dof::Three => periodic_orbit_3dof_at(&self.lateral(lambda)?, u)?,
        })
    }
    fn shoot(&self, lambda: f64, amplitude_guess: f64) -> Result<PeriodicOrbit, ContinuationError> {
        Ok(match self.dof {
            Dof::One => periodic_orbit_roll(&self.roll(lambda)?, amplitude_guess)?,
            Dof::Three => periodic_orbit_3dof(&self.lateral(lambda)?, amplitude_guess, None)?,
        })
    }
    fn section_point(&self, orbit: &PeriodicOrbit) -> Vec<f64> {
        match (self.dof, self.lateral(self.flight.alpha_s)) {
            (Dof::Three, Ok(m)) => section_point_3dof(&m, orbit),
            _ => vec![orbit.initial_state[0]],
        }
    }
    fn small_orbit_guess(&self, lambda: f64, amplitude: f64) -> Result<Vec<f64>, ContinuationError> {
        match self.dof {
            Dof::One => Ok(vec![amplitude]),
            Dof::Three => Ok(small_orbit_guess_3dof(&self.lateral(lambda)?, amplitude)),
        }
    }
    fn linear_growth(&self, lambda: f64) -> Result<Option<f64>, ContinuationError> {
        match self.dof {
            // the trim of a symmetric wing is φ = 0; an asymmetric one is found from there
            Dof::One => {
                let (_, s) = linear_stability_roll(&self.roll(lambda)?, 0.0)?;
                Ok(oscillatory_growth(&s))
            }
            // linearised at z = 0, as the derivative-set 3-DOF onset is (lateral_matrix)
            Dof::Three => Ok(oscillatory_growth(&linear_stability_lateral(&self.lateral(lambda)?)?)),
        }
    }
    /// None: the quadrature averaging of the 1-DOF equation costs about 0.8 s per α on the
    /// default 40 × 24 lattice (some 10⁵ model evaluations at 9 µs), two minutes for a diagram's
    /// 121 samples. The first-order theory of a planform is the paper's outer iteration at the
    /// average dynamic conditions (docs/theory.md §3), which `wingrock continue` draws beside the
    /// branch from the sweep's own results ([`FirstOrderMethod::OuterIteration`]).
    fn first_order(&self, _lambda: f64) -> Vec<(FirstOrderMethod, FirstOrderCycle)> {
        Vec::new()
    }
}

/// The coefficient of a [`PolynomialRoll`] to continue in (the field of the same name).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PolynomialCoefficient {
    /// $a_1$ (stiffness).
    Phi,
    /// $a_2$ (linear damping).
    PhiDot,
    /// $a_3$.
    Phi3,
    /// $a_4$.
    AbsPhiPhiDot,
    /// $a_5$.
    AbsPhiDotPhiDot,
    /// $a_6$.
    Phi2PhiDot,
    /// $a_7$.
    PhiPhiDot2,
}

/// A [`PolynomialRoll`] with one coefficient free.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolynomialFamily {
    /// The base model.
    pub model: PolynomialRoll,
    /// The free coefficient.
    pub coefficient: PolynomialCoefficient,
}

impl PolynomialFamily {
    /// The model at `lambda`.
    pub fn model_at(&self, lambda: f64) -> PolynomialRoll {
        let mut m = self.model;
        *self.slot(&mut m) = lambda;
        m
    }
    fn slot<'a>(&self, m: &'a mut PolynomialRoll) -> &'a mut f64 {
        match self.coefficient {
            PolynomialCoefficient::Phi => &mut m.phi,
            PolynomialCoefficient::PhiDot => &mut m.phi_dot,
            PolynomialCoefficient::Phi3 => &mut m.phi3,
            PolynomialCoefficient::AbsPhiPhiDot => &mut m.absphi_phidot,
            PolynomialCoefficient::AbsPhiDotPhiDot => &mut m.absphidot_phidot,
            PolynomialCoefficient::Phi2PhiDot => &mut m.phi2_phidot,
            PolynomialCoefficient::PhiPhiDot2 => &mut m.phi_phidot2,
        }
    }
}

impl Family for PolynomialFamily {
    fn parameter_name(&self) -> &'static str {
        match self.coefficient {
            PolynomialCoefficient::Phi => "phi",
            PolynomialCoefficient::PhiDot => "phi_dot",
            PolynomialCoefficient::Phi3 => "phi3",
            PolynomialCoefficient::AbsPhiPhiDot => "absphi_phidot",
            PolynomialCoefficient::AbsPhiDotPhiDot => "absphidot_phidot",
            PolynomialCoefficient::Phi2PhiDot => "phi2_phidot",
            PolynomialCoefficient::PhiPhiDot2 => "phi_phidot2",
        }
    }
    fn base_value(&self) -> f64 {
        let mut m = self.model;
        *self.slot(&mut m)
    }
    fn section(&self) -> (usize, usize) {
        (1, 0)
    }
    fn section_map(&self, lambda: f64, u: &[f64]) -> Result<SectionMap, ContinuationError> {
        Ok(section_map_roll(
            &self.model_at(lambda),
            u.first().copied().unwrap_or(f64::NAN),
        )?)
    }
    fn orbit(&self, lambda: f64, u: &[f64]) -> Result<PeriodicOrbit, ContinuationError> {
        Ok(periodic_orbit_roll_at(
            &self.model_at(lambda),
            u.first().copied().unwrap_or(f64::NAN),
        )?)
    }
    fn shoot(&self, lambda: f64, amplitude_guess: f64) -> Result<PeriodicOrbit, ContinuationError> {
        Ok(periodic_orbit_roll(&self.model_at(lambda), amplitude_guess)?)
    }
    fn section_point(&self, orbit: &PeriodicOrbit) -> Vec<f64> {
        vec![orbit.initial_state[0]]
    }
    fn small_orbit_guess(&self, _lambda: f64, amplitude: f64) -> Result<Vec<f64>, ContinuationError> {
        Ok(vec![amplitude])
    }
    fn linear_growth(&self, lambda: f64) -> Result<Option<f64>, ContinuationError> {
        let m = self.model_at(lambda);
        let (_, s) = linear_stability_roll(&m, 0.0)?;
        Ok(oscillatory_growth(&s))
    }
    fn first_order(&self, lambda: f64) -> Vec<(FirstOrderMethod, FirstOrderCycle)> {
        let m = self.model_at(lambda);
        averaging::limit_cycles(&m, wingrock_solver::roll_amplitude_limit(&m))
            .map(|cycles| {
                cycles
                    .iter()
                    .map(|c| {
                        (
                            FirstOrderMethod::Averaging,
                            FirstOrderCycle {
                                parameter: lambda,
                                amplitude: c.amplitude,
                                period: c.period,
                                stable: c.stability == CycleStability::Stable,
                            },
                        )
                    })
                    .collect()
            })
            .unwrap_or_default()
    }
}

/// A coefficient of the literature's polynomial form ([`LiteraturePolynomialFamily`]), by its
/// case key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LiteratureCoefficient {
    /// `a1`..`a5`: index 0..4 of $[a_1, \dots, a_5]$.
    A(usize),
    /// `C1`.
    C1,
    /// `C2`.
    C2,
}

impl LiteratureCoefficient {
    /// The case keys, in order.
    pub const KEYS: [&'static str; 7] = ["a1", "a2", "a3", "a4", "a5", "C1", "C2"];

    /// The coefficient named by a case key of `[polynomial]`.
    pub fn from_key(key: &str) -> Option<Self> {
        match key {
            "C1" => Some(Self::C1),
            "C2" => Some(Self::C2),
            _ => Self::KEYS[..5].iter().position(|k| *k == key).map(Self::A),
        }
    }

    fn key(self) -> &'static str {
        match self {
            Self::A(i) => Self::KEYS[i.min(4)],
            Self::C1 => "C1",
            Self::C2 => "C2",
        }
    }
}

/// The literature's polynomial model of a `[polynomial]` case with one of its own coefficients
/// free: $\varphi'' = C_1 C_l - C_2\varphi'$ with
/// $C_l = a_1\varphi + a_2\varphi' + a_3\varphi^3 + a_4\varphi^2\varphi' + a_5\varphi\varphi'^2$
/// ([`PolynomialRoll::literature`]), so that the branch is drawn against the number the case
/// file holds. Each evaluation builds the model at $\lambda$ and runs [`PolynomialFamily`]'s
/// machinery on it (its stiffness slot held at the built value).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiteraturePolynomialFamily {
    /// $[a_1, \dots, a_5]$ of the base case.
    pub a: [f64; 5],
    /// $C_1$ of the base case.
    pub c1: f64,
    /// $C_2$ of the base case.
    pub c2: f64,
    /// Seconds per unit of the model's time (1: the model's own time).
    pub time_unit: f64,
    /// The free coefficient.
    pub coefficient: LiteratureCoefficient,
}

impl LiteraturePolynomialFamily {
    /// The model at `lambda`.
    pub fn model_at(&self, lambda: f64) -> PolynomialRoll {
        let (mut a, mut c1, mut c2) = (self.a, self.c1, self.c2);
        match self.coefficient {
            LiteratureCoefficient::A(i) => a[i.min(4)] = lambda,
            LiteratureCoefficient::C1 => c1 = lambda,
            LiteratureCoefficient::C2 => c2 = lambda,
        }
        PolynomialRoll::literature(a, c1, c2, self.time_unit)
    }

    /// The general polynomial family at `lambda`, and the value of its (stiffness) parameter
    /// there: every call below evaluates the model at `lambda` through it.
    fn inner(&self, lambda: f64) -> (PolynomialFamily, f64) {
        let model = self.model_at(lambda);
        (
            PolynomialFamily {
                model,
                coefficient: PolynomialCoefficient::Phi,
            },
            model.phi,
        )
    }
}

impl Family for LiteraturePolynomialFamily {
    fn parameter_name(&self) -> &'static str {
        self.coefficient.key()
    }
    fn base_value(&self) -> f64 {
        match self.coefficient {
            LiteratureCoefficient::A(i) => self.a[i.min(4)],
            LiteratureCoefficient::C1 => self.c1,
            LiteratureCoefficient::C2 => self.c2,
        }
    }
    fn section(&self) -> (usize, usize) {
        (1, 0)
    }
    fn section_map(&self, lambda: f64, u: &[f64]) -> Result<SectionMap, ContinuationError> {
        let (f, l) = self.inner(lambda);
        f.section_map(l, u)
    }
    fn orbit(&self, lambda: f64, u: &[f64]) -> Result<PeriodicOrbit, ContinuationError> {
        let (f, l) = self.inner(lambda);
        f.orbit(l, u)
    }
    fn shoot(&self, lambda: f64, amplitude_guess: f64) -> Result<PeriodicOrbit, ContinuationError> {
        let (f, l) = self.inner(lambda);
        f.shoot(l, amplitude_guess)
    }
    fn section_point(&self, orbit: &PeriodicOrbit) -> Vec<f64> {
        vec![orbit.initial_state[0]]
    }
    fn small_orbit_guess(&self, _lambda: f64, amplitude: f64) -> Result<Vec<f64>, ContinuationError> {
        Ok(vec![amplitude])
    }
    fn linear_growth(&self, lambda: f64) -> Result<Option<f64>, ContinuationError> {
        let (f, l) = self.inner(lambda);
        f.linear_growth(l)
    }
    fn first_order(&self, lambda: f64) -> Vec<(FirstOrderMethod, FirstOrderCycle)> {
        let (f, l) = self.inner(lambda);
        f.first_order(l)
            .into_iter()
            .map(|(m, c)| (m, FirstOrderCycle { parameter: lambda, ..c }))
            .collect()
    }
}
