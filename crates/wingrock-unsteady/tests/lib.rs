//! The crate's one integration-test binary.

mod attached;
mod common;
mod faults;
mod identify;
mod kernels;
mod separated;
