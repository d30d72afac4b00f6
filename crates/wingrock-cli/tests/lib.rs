//! CLI tests through the built `wingrock` binary: one test binary, modules per command.

mod aero;
mod avl;
mod bad_input;
mod continuation;
mod derivatives;
mod help;
mod new_user;
mod predict;
mod reliability;
mod shard;
mod simulate;
mod support;
mod sweep;
mod sweep_bad_input;
mod uncertainty;
mod unsteady;
mod vtk;
