//! The integration tests of `wingrock-model`, one binary.

mod dependency_rules;
mod interface;
