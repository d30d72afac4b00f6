//! Criterion benchmarks of the wingrock iteration core (one bench binary, as nalgebra does).
//!
//! Run with `cargo bench -p wingrock-benches`. Not built in CI.

use criterion::{criterion_group, criterion_main};

mod aero;
mod continuation;
mod core;
mod sweep;
mod unsteady;
mod vortex_lift;

criterion_group!(
    benches,
    core::benches,
    aero::benches,
    vortex_lift::benches,
    sweep::benches,
    unsteady::benches,
    continuation::benches
);
criterion_main!(benches);
