//! Input types: flight condition, mass properties, reference geometry and the nondimensional
//! derivative set of Hsu & Lan (1985), Eqs. 2–3 and the nomenclature.
//!
//! Conventions (everywhere in wingrock):
//! * angles in **radians**; degrees only at the CLI edge;
//! * body axes; $\bar p = pb/2V$, $\bar r = rb/2V$;
//! * $C_l$ positive right wing down;
//! * derivatives **per radian**;
//! * a *positive* roll-damping term ($C_{l_{p0}} > 0$) is *destabilising*, as in the paper;
//! * the damping terms $C_{l_{p\beta}}$, $C_{l_{pp}}$ are slopes of the **secant** total damping
//!   $C_{l_{pt}}(\beta,\bar p) = [C_l(\beta,\bar p) - C_l(\beta,0)]/\bar p$ with respect to
//!   $|\beta|$ and $|\bar p|$ (docs/theory.md §1.1), not tangents.

use crate::error::{DynamicsError, finite, positive};
use serde::{Deserialize, Serialize};

/// Flight condition. Units are any consistent set (US: ft, slug, s; SI: m, kg, s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlightCondition {
    /// True airspeed V, length/s.
    pub speed: f64,
    /// Air density ρ, mass/length³.
    pub density: f64,
    /// Angle of attack of the roll (stability) axis α_s, rad, in (0, π/2).
    pub alpha_s: f64,
    /// Pitch attitude θ for the gravity term of Eq. 12 (Ȳ_φ = g cos θ / V), rad.
    pub theta: f64,
    /// Gravitational acceleration g, length/s².
    pub gravity: f64,
}

impl FlightCondition {
    /// Dynamic pressure q̄ = ρV²/2, force/length².
    pub fn dynamic_pressure(&self) -> f64 {
        0.5 * self.density * self.speed * self.speed
    }

    /// Check every field; α_s must lie in (0, π/2) because Eq. 5 uses |β| = sin α_s |φ|.
    pub fn validate(&self) -> Result<(), DynamicsError> {
        positive("flight.speed", self.speed)?;
        positive("flight.density", self.density)?;
        finite("flight.theta", self.theta)?;
        finite("flight.gravity", self.gravity)?;
        if !(self.alpha_s.is_finite() && self.alpha_s > 0.0 && self.alpha_s < std::f64::consts::FRAC_PI_2) {
            return Err(DynamicsError::InvalidInput {
                field: "flight.alpha",
                value: self.alpha_s.to_degrees(),
                expected: "an angle of attack in (0, 90) deg",
            });
        }
        if self.gravity < 0.0 {
            return Err(DynamicsError::InvalidInput {
                field: "flight.gravity",
                value: self.gravity,
                expected: "a finite number >= 0",
            });
        }
        Ok(())
    }
}

/// Mass properties in body axes. The 1-DOF model needs only `ixx`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MassProperties {
    /// Mass m, mass units (3-DOF only).
    pub mass: f64,
    /// Roll moment of inertia I_xx, mass·length².
    pub ixx: f64,
    /// Yaw moment of inertia I_zz, mass·length² (3-DOF only).
    pub izz: f64,
    /// Product of inertia I_xz, mass·length² (3-DOF only); I_xz² < I_xx I_zz required.
    pub ixz: f64,
}

impl MassProperties {
    /// Mass properties of a 1-DOF free-to-roll model: only I_xx matters.
    pub fn roll_only(ixx: f64) -> Self {
        Self {
            mass: f64::NAN,
            ixx,
            izz: f64::NAN,
            ixz: 0.0,
        }
    }

    /// Validate for the 1-DOF model (I_xx only).
    pub fn validate_1dof(&self) -> Result<(), DynamicsError> {
        positive("mass.Ixx", self.ixx).map(|_| ())
    }

    /// Validate for the 3-DOF model (m, I_xx, I_zz, I_xz with I_xz² < I_xx I_zz).
    pub fn validate_3dof(&self) -> Result<(), DynamicsError> {
        positive("mass.mass", self.mass)?;
        positive("mass.Ixx", self.ixx)?;
        positive("mass.Izz", self.izz)?;
        finite("mass.Ixz", self.ixz)?;
        if self.ixz * self.ixz >= self.ixx * self.izz {
            return Err(DynamicsError::InvalidInput {
                field: "mass.Ixz",
                value: self.ixz,
                expected: "|Ixz| < sqrt(Ixx Izz) (positive-definite inertia)",
            });
        }
        Ok(())
    }
}

/// Reference geometry for the coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReferenceGeometry {
    /// Reference area S, length².
    pub area: f64,
    /// Reference span b, length.
    pub span: f64,
}

impl ReferenceGeometry {
    /// Check both are finite and positive.
    pub fn validate(&self) -> Result<(), DynamicsError> {
        positive("reference.area", self.area)?;
        positive("reference.span", self.span)?;
        Ok(())
    }
}

/// The nondimensional derivative set of Hsu & Lan (1985), Eqs. 2–3 and their C_n, C_Y analogues.
///
/// $$C_l = C_{l_0} + C_{l_\beta}\beta + (C_{l_{p0}} + C_{l_{p\beta}}|\beta| + C_{l_{pp}}|\bar p|)\bar p + C_{l_r}\bar r$$
///
/// Per radian, body axes, $\bar p = pb/2V$, $\bar r = rb/2V$; damping slopes are **secant**
/// slopes (docs/theory.md §1.1). The yaw-moment set has the same form; the side force is linear.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Derivatives {
    /// C_l0: rolling moment at zero sideslip and rate.
    pub cl0: f64,
    /// C_lβ, per rad. Must be < 0 (positive effective dihedral) for an oscillation.
    pub cl_beta: f64,
    /// C_lp0, per unit p̄; > 0 is destabilising (negative roll damping).
    pub cl_p0: f64,
    /// C_lpβ = ∂C_lpt/∂|β|, per rad.
    pub cl_pbeta: f64,
    /// C_lpp = ∂C_lpt/∂|p̄|.
    pub cl_pp: f64,
    /// C_lr, per unit r̄.
    pub cl_r: f64,
    /// C_n0.
    pub cn0: f64,
    /// C_nβ, per rad.
    pub cn_beta: f64,
    /// C_np0, per unit p̄.
    pub cn_p0: f64,
    /// C_npβ = ∂C_npt/∂|β|, per rad.
    pub cn_pbeta: f64,
    /// C_npp = ∂C_npt/∂|p̄|.
    pub cn_pp: f64,
    /// C_nr, per unit r̄.
    pub cn_r: f64,
    /// C_Y0.
    pub cy0: f64,
    /// C_Yβ, per rad.
    pub cy_beta: f64,
    /// C_Yp, per unit p̄.
    pub cy_p: f64,
    /// C_Yr, per unit r̄.
    pub cy_r: f64,
}

impl Derivatives {
    /// The case-file keys of the derivatives, in the order of [`Derivatives::by_key_mut`].
    pub const KEYS: [&'static str; 16] = [
        "Cl_0", "Cl_beta", "Cl_p0", "Cl_pbeta", "Cl_pp", "Cl_r", "Cn_0", "Cn_beta", "Cn_p0", "Cn_pbeta", "Cn_pp",
        "Cn_r", "CY_0", "CY_beta", "CY_p", "CY_r",
    ];

    /// The derivative named by its case-file key (`Cl_p0`, `CY_r`, …), or `None`.
    pub fn by_key_mut(&mut self, key: &str) -> Option<&mut f64> {
        Some(match key {
            "Cl_0" => &mut self.cl0,
            "Cl_beta" => &mut self.cl_beta,
            "Cl_p0" => &mut self.cl_p0,
            "Cl_pbeta" => &mut self.cl_pbeta,
            "Cl_pp" => &mut self.cl_pp,
            "Cl_r" => &mut self.cl_r,
            "Cn_0" => &mut self.cn0,
            "Cn_beta" => &mut self.cn_beta,
            "Cn_p0" => &mut self.cn_p0,
            "Cn_pbeta" => &mut self.cn_pbeta,
            "Cn_pp" => &mut self.cn_pp,
            "Cn_r" => &mut self.cn_r,
            "CY_0" => &mut self.cy0,
            "CY_beta" => &mut self.cy_beta,
            "CY_p" => &mut self.cy_p,
            "CY_r" => &mut self.cy_r,
            _ => return None,
        })
    }

    /// Every field must be finite.
    pub fn validate_finite(&self) -> Result<(), DynamicsError> {
        let fields: [(&'static str, f64); 16] = [
            ("derivatives.Cl_0", self.cl0),
            ("derivatives.Cl_beta", self.cl_beta),
            ("derivatives.Cl_p0", self.cl_p0),
            ("derivatives.Cl_pbeta", self.cl_pbeta),
            ("derivatives.Cl_pp", self.cl_pp),
            ("derivatives.Cl_r", self.cl_r),
            ("derivatives.Cn_0", self.cn0),
            ("derivatives.Cn_beta", self.cn_beta),
            ("derivatives.Cn_p0", self.cn_p0),
            ("derivatives.Cn_pbeta", self.cn_pbeta),
            ("derivatives.Cn_pp", self.cn_pp),
            ("derivatives.Cn_r", self.cn_r),
            ("derivatives.CY_0", self.cy0),
            ("derivatives.CY_beta", self.cy_beta),
            ("derivatives.CY_p", self.cy_p),
            ("derivatives.CY_r", self.cy_r),
        ];
        for (name, v) in fields {
            finite(name, v)?;
        }
        Ok(())
    }

    /// C_lβ < 0 is required: without a restoring moment there is no oscillation (Eq. 7).
    pub fn validate_restoring(&self) -> Result<(), DynamicsError> {
        if self.cl_beta < 0.0 {
            Ok(())
        } else {
            Err(DynamicsError::InvalidInput {
                field: "derivatives.Cl_beta",
                value: self.cl_beta,
                expected: "Cl_beta < 0 (a restoring rolling moment)",
            })
        }
    }
}

/// A complete case for the equations of motion: everything the dimensional derivatives need.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Case {
    /// Flight condition.
    pub flight: FlightCondition,
    /// Mass properties.
    pub mass: MassProperties,
    /// Reference geometry.
    pub reference: ReferenceGeometry,
    /// Nondimensional derivatives.
    pub derivatives: Derivatives,
}

impl Case {
    /// Validate for the 1-DOF roll model (Eq. 5).
    pub fn validate_1dof(&self) -> Result<(), DynamicsError> {
        self.flight.validate()?;
        self.mass.validate_1dof()?;
        self.reference.validate()?;
        self.derivatives.validate_finite()?;
        self.derivatives.validate_restoring()
    }

    /// Validate for the 3-DOF model (Eqs. 12–14).
    pub fn validate_3dof(&self) -> Result<(), DynamicsError> {
        self.flight.validate()?;
        self.mass.validate_3dof()?;
        self.reference.validate()?;
        self.derivatives.validate_finite()
    }
}
