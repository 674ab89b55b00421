//! # sead-dubins
//!
//! Exact, fast Dubins paths (Paper Sec. 2.4, Eq. (1)-(2); Sec. 3, Eq. (3), Table 2,
//! Figs. 4-6): the shortest paths of bounded curvature between two poses for a vehicle that
//! flies forward at constant speed, as used to smooth a UAV's waypoint polyline into a
//! flyable path.
//!
//! - [`DubinsPath`]: the path of one [`Word`] (LSL, LSR, RSL, RSR, RLR, LRL) or `None` when
//!   that word has none ([`DubinsPath::with_word`]); the shortest of all
//!   ([`DubinsPath::shortest`]) or of some ([`DubinsPath::shortest_among`]); a fast
//!   length-only query ([`DubinsPath::shortest_length_m`]); pose at arc length, sampling,
//!   end pose, and conversion to sead-geom [`Primitive`](sead_geom::Primitive)s (arcs with
//!   left = positive sweep, and segments) for threat queries, allocation-free through
//!   [`DubinsPath::primitives_iter`].
//! - [`DubinsChain`]: shortest legs through waypoints with headings from a [`HeadingRule`]
//!   ([`PointAtNext`] is the paper's, [`Bisector`] an alternative) and a terminal heading.
//! - [`batch`]: many pose pairs in parallel with rayon (bit-identical for any thread count).
//! - [`Airframe`]: a UAV's speed range and turn rate, and the turn radius `v / omega` they
//!   imply (`r_max = v_max / omega` is the radius the paper plans with).
//!
//! Geometry is standard (Shkel and Lumelsky 2001): headings in radians counter-clockwise
//! from +x, `L` turns counter-clockwise, lengths in metres; the turn radius is `r = v /
//! omega` (Eq. (2)), chosen by the caller (the paper uses `v_max`). Degenerate input is
//! handled: a radius that is not positive and finite, or a non-finite pose, is a typed
//! [`DubinsError`]; coincident start and goal give the zero-length path; a goal on a turning
//! circle gives the single arc; rounding noise never adds a full loop (turns within 1e-12
//! rad of 0 or 2 pi are 0).
//!
//! This crate depends only on sead-geom: it knows nothing of threats, swarms, optimisation
//! or UAV schedules.
//!
//! ```
//! use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};
//! use sead_dubins::{DubinsPath, Word};
//! use sead_geom::Pose2;
//!
//! // Paper Table 2 (r = 0.4 km), in metres.
//! let start = Pose2::new(0.0, 1000.0, FRAC_PI_2);
//! let goal = Pose2::new(500.0, 1500.0, FRAC_PI_4);
//! let all = DubinsPath::all_words(start, goal, 400.0)?;
//! let km: Vec<f64> = all.iter().map(|p| p.map_or(f64::NAN, |p| p.length_m() / 1000.0)).collect();
//! // LSL, LSR, RSL, RSR, RLR, LRL (the paper swaps the LSL and RSR labels).
//! let expected = [5.70925, 3.19621, 0.75918, 3.26758, 4.89482, 3.63620];
//! for (got, want) in km.iter().zip(expected) {
//!     assert!((got - want).abs() < 1e-5);
//! }
//! let best = DubinsPath::shortest(start, goal, 400.0)?;
//! assert_eq!(best.word(), Word::RSL);
//! let end = best.pose_at(best.length_m());
//! assert!(end.position.distance(goal.position) < 1e-6);
//! # Ok::<(), sead_dubins::DubinsError>(())
//! ```
#![cfg_attr(docsrs, feature(doc_cfg))]

mod airframe;
pub mod batch;
mod chain;
mod error;
mod heading;
pub mod paper;
mod path;
mod solve;
mod word;

pub use airframe::{Airframe, AirframeError};
pub use chain::DubinsChain;
pub use error::DubinsError;
pub use heading::{Bisector, HeadingRule, PointAtNext};
pub use path::{DirectedPose, DubinsPath, Primitives};
pub use word::{SegmentKind, Word};
