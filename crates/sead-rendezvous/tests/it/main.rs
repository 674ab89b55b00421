//! Integration tests of sead-rendezvous (one binary).

// Helpers outside #[test] functions build fixtures that are known to be valid.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod errors;
mod props;
mod sec54;
mod separation;
mod table8;
