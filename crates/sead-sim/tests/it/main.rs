//! Integration tests of sead-sim.

// Helpers outside #[test] functions unwrap too: a failure there is a test failure.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod bounds;
mod charts;
#[cfg(feature = "cli")]
mod export;
// The `sead` binary is built only with the `cli` feature (on by default).
#[cfg(feature = "cli")]
mod cli;
mod fixtures;
mod format;
mod invalid;
#[cfg(feature = "cli")]
mod outputs;
mod pipeline;
mod props;
mod raster;
mod report;
#[cfg(feature = "cli")]
mod safety;
mod separation;
mod study;

use std::path::PathBuf;

/// The workspace's `fixtures/` directory.
pub fn fixtures_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}
