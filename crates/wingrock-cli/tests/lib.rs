//! CLI tests through the built `wingrock` binary: one test binary, modules per command.

mod aero;
mod bad_input;
mod continuation;
mod derivatives;
mod help;
mod predict;
mod reliability;
mod simulate;
mod support;
mod sweep;
mod sweep_bad_input;
mod uncertainty;
mod unsteady;
