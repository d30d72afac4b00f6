//! The crate's one integration-test binary.

mod attached;
mod common;
mod faults;
mod kernels;
mod separated;
