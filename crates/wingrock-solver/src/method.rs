//! Which model and which method: a leaf module, so that the outcome types and the entry point
//! can both name them without importing each other.

use serde::{Deserialize, Serialize};
use wingrock_dynamics::Kinematics;

/// The 3-DOF solution method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// The paper's Eqs. 19–22, every admissible root of the exact cubic in Ω (docs/theory.md §2.4).
    Paper,
    /// The consistent first-harmonic balance HB1 (docs/theory.md §2.5).
    HarmonicBalance,
}

/// Degrees of freedom of the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dof {
    /// Free-to-roll, Eq. 5.
    One,
    /// Sideslip, roll and yaw, Eqs. 12–14.
    Three,
}

/// The name of the method that actually solves a case, as reported by every command: the 1-DOF
/// cycle comes from Eq. 9 in closed form only when it is symmetric ($C_{l_0} = 0$) with the
/// paper's kinematics, and from quadrature averaging otherwise (docs/theory.md §2.1); the 3-DOF
/// method is the one chosen. `cl0` is the derivative set's $C_{l_0}$.
pub fn method_label(dof: Dof, method: Method, kinematics: Kinematics, cl0: f64) -> &'static str {
    match (dof, method) {
        (Dof::One, _) if cl0 == 0.0 && kinematics == Kinematics::Paper => "closed-form",
        (Dof::One, _) => "averaging",
        (Dof::Three, Method::Paper) => "paper",
        (Dof::Three, Method::HarmonicBalance) => "harmonic-balance",
    }
}
