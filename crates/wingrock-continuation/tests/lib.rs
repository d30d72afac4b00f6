//! The integration tests of `wingrock-continuation`, one binary.
mod validation;
