//! Synthetic aerodynamic oracles for the outer-iteration and onset tests: the Eq. 2–3 model of
//! a derivative set, through `wingrock_model::PolynomialAero` (so the user-data path is tested
//! end to end).

#![allow(dead_code)] // each test module uses a different subset

use wingrock_dynamics::{Case, Derivatives};
use wingrock_model::{DerivativeTable, PolynomialAero};

/// One α row of a derivative table.
pub fn row(d: &Derivatives) -> [f64; 16] {
    [
        d.cl0, d.cl_beta, d.cl_p0, d.cl_pbeta, d.cl_pp, d.cl_r, d.cn0, d.cn_beta, d.cn_p0, d.cn_pbeta, d.cn_pp, d.cn_r,
        d.cy0, d.cy_beta, d.cy_p, d.cy_r,
    ]
}

/// A table with the given rows (α in rad, strictly increasing): piecewise linear in α.
pub fn table(rows: &[(f64, Derivatives)]) -> DerivativeTable {
    let col = |k: usize| Some(rows.iter().map(|(_, d)| row(d)[k]).collect::<Vec<f64>>());
    DerivativeTable {
        alpha: rows.iter().map(|(a, _)| *a).collect(),
        cl0: col(0),
        cl_beta: col(1),
        cl_p0: col(2),
        cl_pbeta: col(3),
        cl_pp: col(4),
        cl_r: col(5),
        cn0: col(6),
        cn_beta: col(7),
        cn_p0: col(8),
        cn_pbeta: col(9),
        cn_pp: col(10),
        cn_r: col(11),
        cy0: col(12),
        cy_beta: col(13),
        cy_p: col(14),
        cy_r: col(15),
        lift: Some(vec![1.0; rows.len()]),
        drag: None,
        pitching_moment: None,
    }
}

/// The case's derivatives as an oracle, constant over α ∈ [5°, 60°], with the case's
/// reference span and area.
pub fn constant_oracle(case: &Case) -> PolynomialAero {
    let d = case.derivatives;
    let t = table(&[(5f64.to_radians(), d), (60f64.to_radians(), d)]);
    PolynomialAero::new(&t, case.reference.span, case.reference.area).expect("valid table")
}
