//! Which model and which method: a leaf module, so that the outcome types and the entry point
//! can both name them without importing each other.

use serde::{Deserialize, Serialize};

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
