//! # sead-sim
//!
//! The application layer of the sead workspace: the scenario file format and its
//! validation, the mission pipeline, and the `sead` command.
//!
//! - [`scenario`]: the RON scenario format ([`scenario::Scenario`]), parsing with field paths
//!   and line/column positions, and [`scenario::Scenario::validate`], which turns a parsed
//!   file into a checked [`scenario::ValidScenario`] or reports every problem found.
//! - [`summary`]: a human-readable summary of a checked scenario (what `sead check` prints).
//! - [`pipeline`]: the whole mission for a checked scenario (what `sead plan` runs): every
//!   UAV's waypoints planned in parallel, Dubins smoothing at `r_max`, the cooperative
//!   rendezvous, then an independent verification and a time-stepped flight simulation.
//! - [`bounds`]: the threat-free Dubins bound of a scenario (what `sead bounds` prints).
//! - [`draw`]: SVG drawings of threats, paths, points and headings in the mission area.
//! - [`run`]: one `sead plan` run (overrides, pipeline, report); [`report`]: the versioned
//!   `report.json` and its schema; [`outputs`], [`trajectory`], [`chart`] and [`map`]: the
//!   files of the output directory (summary, trajectory, charts and map as SVG with
//!   vector-drawn labels).
//! - [`study`]: Monte-Carlo studies (`sead generate`, `sead batch`, `sead merge`): random
//!   scenarios, sharded resumable batches of runs, merged result tables.
//!
//! This crate may depend on every other sead crate; none of them may depend on it. It is the
//! only library crate that touches files. Units inside are metres, seconds and radians,
//! headings counter-clockwise from +x; scenario files name the unit of every number.
//!
//! ```
//! use sead_sim::scenario::{parse_str, PAPER_SEAD_RON};
//!
//! let scenario = parse_str(PAPER_SEAD_RON, "paper-sead.ron").unwrap();
//! assert_eq!(scenario.uavs.len(), 8);
//! let valid = scenario.validate().unwrap();
//! let u4 = valid.uav("U4").unwrap();
//! // r_max = v_max / omega (paper Eq. (2)): 80 m/s / 0.1 rad/s.
//! assert!((u4.r_max_m() - 800.0).abs() < 1e-9);
//! // Table 7: U4's terminal attack angle is -120 degrees.
//! assert!((u4.goal.heading_rad + 120f64.to_radians()).abs() < 1e-12);
//! ```
#![cfg_attr(docsrs, feature(doc_cfg))]

pub mod bounds;
pub mod chart;
pub mod draw;
pub mod error;
pub mod export;
pub mod map;
pub mod outputs;
pub mod pipeline;
pub mod report;
pub mod run;
pub mod scenario;
pub mod study;
pub mod summary;
pub mod trajectory;

pub use error::{Problem, ProblemKind, ScenarioError, ValidationErrors};

// The README's example is compiled and run as a doc test.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
