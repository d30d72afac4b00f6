//! Integration tests of `wingrock-dynamics` (one binary; each module covers one area).

mod budgets;
mod common;
mod conversions;
mod integrator;
mod properties;
mod roll;
mod three_dof;
mod transients;
