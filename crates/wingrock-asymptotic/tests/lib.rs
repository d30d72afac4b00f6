//! Integration tests of `wingrock-asymptotic`: the closed form (Eqs. 7–9) against the reference values of docs/theory.md §4.1, the
//! numbers, the quadrature averaging against the closed form and analytic averages, the roll
//! loop's net work, the first-order theory against the time domain (simulation and shooting),
//! and property tests over random derivative sets.

mod averaging;
mod closed_form;
mod common;
mod properties;
mod quadrature;
mod roll_loop;
mod time_domain;
