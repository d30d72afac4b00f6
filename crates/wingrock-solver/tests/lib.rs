//! Integration tests of `wingrock-solver`: the paper's 3-DOF algebra, the 1-DOF special case,
//! HB1 against the time domain, the onset, the `predict` API, property tests, and the outer
//! aero–dynamics iteration and onset α on synthetic aerodynamic oracles.

mod common;
mod harmonic_balance;
mod one_dof;
mod onset;
mod onset_alpha;
mod oracles;
mod outer_iteration;
mod paper3dof;
mod predict;
mod properties;
mod reliability;
