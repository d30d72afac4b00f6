//! Integration tests of the case schema (one binary: one link step on 2 cores).

mod corpus;
mod schema;
