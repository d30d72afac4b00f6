//! The integration tests of `wingrock-model`, one binary.

mod dependency_rules;
mod interface;
mod self_contained_docs;
