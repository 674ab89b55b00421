//! Integration tests of sead-swarm (one binary).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers outside #[test] functions

mod common;
mod determinism;
mod errors;
mod invariants;
mod nelder_mead;
mod thresholds;
