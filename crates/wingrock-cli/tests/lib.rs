//! CLI tests through the built `wingrock` binary: one test binary, modules per command.

mod aero;
mod bad_input;
mod derivatives;
mod help;
mod new_user;
mod predict;
mod reliability;
mod simulate;
mod support;
mod sweep;
mod sweep_bad_input;
mod unsteady;
