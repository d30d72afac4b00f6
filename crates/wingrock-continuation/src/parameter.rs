//! The continuation parameter: one named quantity of a [`Case`].
//!
//! Internal units throughout (docs/theory.md, Conventions): α in rad, derivatives per rad,
//! speed in the case's length unit per s, inertias in the case's units. Degrees belong to the CLI.

use crate::error::ContinuationError;
use wingrock_dynamics::{Case, Derivatives};

/// A quantity of a derivative-set case to continue in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Parameter {
    /// $\alpha_s$, rad; the pitch attitude θ follows α when the case has θ = α.
    Alpha,
    /// Flight speed V.
    Speed,
    /// Air density ρ.
    Density,
    /// Mass m (3-DOF only).
    Mass,
    /// $I_{xx}$.
    Ixx,
    /// $I_{zz}$ (3-DOF only).
    Izz,
    /// $I_{xz}$ (3-DOF only).
    Ixz,
    /// A derivative, by its index in [`DERIVATIVE_KEYS`].
    Derivative(usize),
}

/// The case-file keys of the derivatives, in the order of [`Parameter::Derivative`].
pub const DERIVATIVE_KEYS: [&str; 16] = Derivatives::KEYS;

const EXPECTED: &str = "alpha, speed, density, mass, Ixx, Izz, Ixz, or a derivative key (Cl_0, Cl_beta, Cl_p0, Cl_pbeta, Cl_pp, Cl_r, Cn_0, Cn_beta, Cn_p0, Cn_pbeta, Cn_pp, Cn_r, CY_0, CY_beta, CY_p, CY_r)";

impl Parameter {
    /// The parameter named by a case key (`alpha`, `speed`, `density`, `mass`, `Ixx`, `Izz`,
    /// `Ixz`, or a derivative key such as `Cl_p0`).
    pub fn from_key(key: &str) -> Result<Self, ContinuationError> {
        Ok(match key {
            "alpha" => Self::Alpha,
            "speed" => Self::Speed,
            "density" => Self::Density,
            "mass" => Self::Mass,
            "Ixx" => Self::Ixx,
            "Izz" => Self::Izz,
            "Ixz" => Self::Ixz,
            _ => match DERIVATIVE_KEYS.iter().position(|&k| k == key) {
                Some(i) => Self::Derivative(i),
                None => {
                    return Err(ContinuationError::UnknownParameter {
                        name: key.to_string(),
                        expected: EXPECTED,
                    });
                }
            },
        })
    }

    /// The case key.
    pub fn key(self) -> &'static str {
        match self {
            Self::Alpha => "alpha",
            Self::Speed => "speed",
            Self::Density => "density",
            Self::Mass => "mass",
            Self::Ixx => "Ixx",
            Self::Izz => "Izz",
            Self::Ixz => "Ixz",
            Self::Derivative(i) => DERIVATIVE_KEYS.get(i).copied().unwrap_or("derivative"),
        }
    }

    /// Whether the parameter enters the 1-DOF model (Eq. 5): only α, V, ρ, $I_{xx}$ and the
    /// $C_l$ derivatives but $C_{l_r}$ do.
    pub fn acts_on_1dof(self) -> bool {
        match self {
            Self::Alpha | Self::Speed | Self::Density | Self::Ixx => true,
            Self::Mass | Self::Izz | Self::Ixz => false,
            Self::Derivative(i) => i <= 4,
        }
    }

    /// The value in `case`.
    pub fn get(self, case: &Case) -> f64 {
        let d = &case.derivatives;
        match self {
            Self::Alpha => case.flight.alpha_s,
            Self::Speed => case.flight.speed,
            Self::Density => case.flight.density,
            Self::Mass => case.mass.mass,
            Self::Ixx => case.mass.ixx,
            Self::Izz => case.mass.izz,
            Self::Ixz => case.mass.ixz,
            Self::Derivative(i) => {
                let mut d = *d;
                DERIVATIVE_KEYS
                    .get(i)
                    .and_then(|k| d.by_key_mut(k).map(|x| *x))
                    .unwrap_or(f64::NAN)
            }
        }
    }

    /// `case` with the parameter set to `value`; with `theta_follows_alpha` a new α also sets θ.
    pub fn set(self, case: &Case, value: f64, theta_follows_alpha: bool) -> Case {
        let mut c = *case;
        let d = &mut c.derivatives;
        match self {
            Self::Alpha => {
                c.flight.alpha_s = value;
                if theta_follows_alpha {
                    c.flight.theta = value;
                }
            }
            Self::Speed => c.flight.speed = value,
            Self::Density => c.flight.density = value,
            Self::Mass => c.mass.mass = value,
            Self::Ixx => c.mass.ixx = value,
            Self::Izz => c.mass.izz = value,
            Self::Ixz => c.mass.ixz = value,
            Self::Derivative(i) => {
                if let Some(x) = DERIVATIVE_KEYS.get(i).and_then(|k| d.by_key_mut(k)) {
                    *x = value;
                }
            }
        }
        c
    }
}
