//! Tests of wingrock-sweep: one test binary, modules per topic.

mod first_harmonic;
mod sweep;
mod uncertainty;
