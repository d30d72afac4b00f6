//! A `[derivatives]` table case as a one-parameter family in α, for `wingrock continue`: the
//! case at its first angle of attack, and the derivatives at any α of the table, interpolated
//! linearly between the tabulated angles exactly as the sweep's `PolynomialAero` reads them.

use crate::error::CaseError;
use crate::sweep::SweepCase;
use wingrock_aero::DerivativeTable;
use wingrock_dynamics::{Case, Derivatives, Kinematics, ReferenceGeometry};
use wingrock_solver::{Dof, Method};
use wingrock_sweep::AeroSource;

/// What `continue` needs from a table case.
#[derive(Debug, Clone)]
pub struct TableFamilySource {
    /// The case at the first α of `flight.alpha_deg` (radians inside).
    pub case: Case,
    /// The derivative table, α in rad.
    pub table: DerivativeTable,
    /// The model of `[model]` (1- or 3-DOF).
    pub dof: Dof,
    /// The first-order method of `[model]`.
    pub method: Method,
    /// The kinematics of `[model]`.
    pub kinematics: Kinematics,
    /// The tabulated α range, rad.
    pub alpha_range: (f64, f64),
}

/// The derivatives of `table` at `alpha` (rad), linear between the tabulated angles exactly as
/// the sweep's `PolynomialAero` reads them ([`DerivativeTable::value_at`]; an absent column is
/// zero); `None` outside the table.
pub fn derivatives_at(table: &DerivativeTable, alpha: f64) -> Option<Derivatives> {
    // the cell is checked once; every column is then inside the table
    table.value_at(&table.alpha, alpha).ok()?;
    Some(crate::derivatives::table_derivatives(table, |v| {
        table.value_at(v, alpha).unwrap_or(f64::NAN)
    }))
}

impl SweepCase {
    /// The case as an α family for continuation: one configuration and one flight condition
    /// with a `[derivatives]` table. A planform case is refused (its derivatives depend on the
    /// cycle through the average dynamic conditions, not on α alone), and so are
    /// `[sweep]` configurations or speeds (continue one of them).
    pub fn table_family(&self) -> Result<TableFamilySource, CaseError> {
        let spec = &self.spec;
        if spec.configurations.len() != 1 || spec.flights.len() != 1 {
            return Err(CaseError::invalid(
                "[sweep]",
                format!(
                    "{} configurations, {} speeds",
                    spec.configurations.len(),
                    spec.flights.len()
                ),
                "one configuration and one speed for `wingrock continue` (continue each configuration's own case)",
            ));
        }
        let conf = &spec.configurations[0];
        let AeroSource::Polynomial { table, span, area } = &conf.aero else {
            return Err(CaseError::invalid(
                "[geometry]",
                "a planform",
                "a [derivatives] table or a derivative set for `wingrock continue` (a planform's derivatives depend on the cycle's average dynamic conditions, not on alpha alone: run `wingrock sweep`)",
            ));
        };
        let alpha = spec.alphas.first().copied().unwrap_or(table.alpha[0]);
        let range = (table.alpha[0], table.alpha[table.alpha.len() - 1]);
        let at = alpha.clamp(range.0, range.1);
        let derivatives = derivatives_at(table, at).ok_or_else(|| {
            CaseError::invalid(
                "derivatives.alpha_deg",
                format!("{:?}", table.alpha.iter().map(|a| a.to_degrees()).collect::<Vec<_>>()),
                "a strictly increasing list of angles",
            )
        })?;
        let outer = &spec.options.outer;
        Ok(TableFamilySource {
            case: Case {
                flight: spec.flights[0].at(at),
                mass: conf.mass,
                reference: ReferenceGeometry {
                    area: *area,
                    span: *span,
                },
                derivatives,
            },
            table: table.clone(),
            dof: outer.dof,
            method: outer.method,
            kinematics: outer.kinematics,
            alpha_range: range,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Linear interpolation by hand: halfway between two rows, the mean; at a row, the row;
    /// outside, none; an absent column, zero.
    #[test]
    fn interpolation_is_linear_and_bounded() {
        let t = DerivativeTable {
            alpha: vec![0.1, 0.3, 0.5],
            cl_beta: Some(vec![-0.1, -0.2, -0.4]),
            cl_p0: Some(vec![0.0, 0.02, 0.06]),
            ..Default::default()
        };
        let d = derivatives_at(&t, 0.4).unwrap();
        assert!((d.cl_beta - (-0.3)).abs() < 1e-15 && (d.cl_p0 - 0.04).abs() < 1e-15);
        let d = derivatives_at(&t, 0.3).unwrap();
        assert_eq!((d.cl_beta, d.cl_p0, d.cn_beta), (-0.2, 0.02, 0.0));
        assert_eq!(derivatives_at(&t, 0.5).unwrap().cl_beta, -0.4);
        assert!(derivatives_at(&t, 0.55).is_none() && derivatives_at(&t, 0.05).is_none());
    }
}
