//! # sead-ppg
//!
//! Single-UAV waypoint planning through a field of threats: the paper's swarm-intelligence
//! path-point generation (SI-PPG, Sec. 4) and the RRT family it is compared with in Table 3
//! (Sec. 6.1), behind one OMPL-like [`Planner`] trait.
//!
//! - [`PlanRequest`] (start pose, goal pose with terminal heading, threat field already
//!   inflated by any safety radius, turn radius at `v_max`) and a seeded [`sead_swarm::SwarmRng`] go in; a
//!   [`PlanOutcome`] comes out: a [`PlanStatus`] (exact, approximate with the exposure left,
//!   infeasible with a reason), the waypoints (start and goal included) and [`PlanStats`].
//! - [`SwarmPlanner`] is SI-PPG over any sead-swarm method; [`ipso_ppg`] and [`ibats_ppg`]
//!   build the paper's IPSO-PPG and IBats-PPG. Its objective is [`WaypointProblem`], the
//!   penalty fitness of Eqs. (15)-(18) as a [`sead_swarm::Problem`].
//! - [`Rrt`], [`BiRrt`] (BERRT), [`SasRrt`] and [`RrtStar`]: defaults that cross fields of
//!   the paper's size ([`RrtParams::default`]), the paper's own settings as
//!   [`RrtParams::paper`] (and [`PlannerConfig::paper`]); every edge is checked exactly
//!   against the threats.
//! - Stop rules: every planner stops at its iteration budget, its evaluation budget or the
//!   request's wall-clock [`sead_swarm::Deadline`] ([`PlanRequest::with_deadline`]),
//!   whichever comes first, returns its best result so far and says which rule stopped it
//!   ([`PlanStats::stopped_by`]). Only the deadline makes a result depend on the machine.
//! - The search region: the search box of Eqs. (7)-(8) clipped to the request's area
//!   ([`PlanRequest::with_area`], [`PlanRequest::region`]).
//! - [`PlannerKind`] names the six planners (the names scenario files use) and
//!   [`build_planner`] builds any of them from one [`PlannerConfig`].
//! - [`flyable_path`] turns an outcome into the path a UAV flies: waypoints (pruned for the
//!   RRT family) and their Dubins chain, checked exactly against the threats.
//! - [`reference`](mod@reference): the exact shortest threat-free path ([`shortest_path`], [`ReferencePlanner`]),
//!   tangent segments and arcs around circles and rounded polygons, a certified bracket for
//!   ellipses: the optimum the other planners are measured against.
//! - [`path`] has the shared checks: exact polyline exposure, Dubins smoothing
//!   ([`path::smooth`]) and chain exposure, and a sound disconnection test.
//!
//! Units: metres, radians (counter-clockwise from +x), seconds. Every random choice comes
//! from the generator passed in; time is measured but never influences a result, except
//! through a deadline the caller sets.
//!
//! This crate depends on sead-geom, sead-dubins and sead-swarm only; it must not depend on
//! sead-rendezvous (timing) or sead-sim (scenario files): it is pure computation and fails
//! only with the typed [`PpgError`].
//!
//! ```
//! use sead_geom::{Pose2, ThreatField, ThreatSpec};
//! use sead_ppg::{BiRrt, PlanRequest, Planner, RrtParams, path};
//!
//! // One 1 km disc between start and goal.
//! let field = ThreatField::from_specs(
//!     &[ThreatSpec::Circle { center_m: [2_000.0, 0.0], radius_m: 1_000.0 }],
//!     0.0,
//! ).unwrap();
//! let req = PlanRequest::new(
//!     Pose2::new(0.0, 0.0, 0.0),
//!     Pose2::new(4_000.0, 0.0, 0.0),
//!     &field,
//!     300.0,
//! );
//! let planner = BiRrt::new(RrtParams::default().with_max_iterations(5_000)).unwrap();
//! let mut rng = sead_swarm::rng_from_seed(7);
//! let outcome = planner.plan(&req, &mut rng).unwrap();
//! assert!(outcome.status.is_exact());
//! assert_eq!(outcome.waypoints.first(), Some(&req.start.position));
//! assert_eq!(outcome.waypoints.last(), Some(&req.goal.position));
//! assert!(!path::polyline_intersects(&field, &outcome.waypoints));
//! assert!(outcome.stats.length_m > 4_000.0);
//! ```
#![cfg_attr(docsrs, feature(doc_cfg))]

mod broad;
mod error;
mod flyable;
mod kind;
pub mod path;
mod plan;
mod problem;
pub mod reference;
mod rrt;
mod swarm;

/// The README's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

pub use error::PpgError;
pub use flyable::{FlyableError, FlyablePath, WaypointPruning, flyable_path};
pub use kind::{PlannerConfig, PlannerKind, build_planner};
pub use path::SearchBox;
pub use plan::{InfeasibleReason, PlanOutcome, PlanRequest, PlanStats, PlanStatus, Planner};
pub use problem::{FitnessTerms, PAPER_PENALTY_DELTA, PathObjective, WaypointProblem};
pub use reference::{
    ReferenceError, ReferenceOptions, ReferencePath, ReferencePlanner, ReferenceStats,
    shortest_path,
};
pub use rrt::{BiRrt, Rrt, RrtParams, RrtStar, RrtStarParams, SasParams, SasRrt};
pub use swarm::{SwarmPlanner, SwarmPlannerConfig, WaypointCount, ibats_ppg, ipso_ppg};
