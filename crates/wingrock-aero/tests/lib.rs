//! Integration tests of wingrock-aero: one test binary, one module per stage or property.

mod avl;
mod convergence;
mod derivatives;
mod geometry_lattice;
mod influence;
mod kernels;
mod known_answers;
mod support;
mod symmetry;
mod vortex_lift;
