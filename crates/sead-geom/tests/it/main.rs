//! Integration tests of sead-geom: the contract suite on every shape, edge cases, bad input
//! and the field's broad phase.

// Helpers outside #[test] functions build fixtures that are known to be valid.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod bad_input;
mod bounding_circle;
mod contract;
mod edge_cases;
mod field;
mod issue16;
mod paper;
mod strategies;
