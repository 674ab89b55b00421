//! Integration tests of sead-ppg.

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod bounded;
mod budgets;
mod common;
mod determinism;
mod exact;
mod fitness;
mod flyable;
mod infeasible;
mod planners;
mod reference;
