//! # sead-geom
//!
//! Geometry for UAV path planning against threat regions: points, poses, angle helpers,
//! path primitives (segments and circular arcs), threat shapes (circle, equilateral
//! triangle, rotated ellipse, convex polygon) and exact queries of primitives against them,
//! one threat at a time ([`Threat`]) or over a whole [`ThreatField`] with a broad phase.
//! It implements the threat model of the paper (Sec. 2.3, Table 1) and replaces its
//! availability tests ATPP (Sec. 4.1, points) and ATPS (Sec. 4.2, segments) by exact
//! predicates, extended to arcs, safety margins, exposure lengths and clearances.
//!
//! Points and vectors ([`Point2`], [`Vec2`]) are newtypes over [`glam::DVec2`] that keep
//! points and displacements apart; they convert both ways with glam (and parry2d-f64, whose
//! vector is the same type) through `From`/`Into`.
//!
//! Units: metres and radians, headings counter-clockwise from +x. This crate depends on no
//! other sead crate and knows nothing of Dubins words, swarms or schedules; parry2d-f64 is
//! an implementation detail (the field's BVH) and never appears in its API.
//!
//! ## Semantics
//!
//! - A threat region is **open**: a point on the boundary is outside, a segment or arc that
//!   only touches the boundary does not intersect.
//! - A **margin** `m` inflates the region exactly: points closer than `m` to the base shape
//!   (a rounded Minkowski sum for polygons, the offset curve for ellipses). Clearance with a
//!   margin is the base shape's signed distance minus `m`, exact because the shapes are
//!   convex.
//! - Points, segments, and arcs against circles, triangles and polygons are exact (closed
//!   forms, separating axes, Eberly's point-ellipse distance, convex one-dimensional
//!   minimisation, circle-line and circle-circle crossings); arcs against ellipses are
//!   certified to [`ARC_TOLERANCE_M`] by subdivision (see [`Threat`]).
//! - Bad input (NaN, non-positive sizes, `axis_ratio <= 1`, bad polygons, negative
//!   margins) is a [`GeomError`] from the checked constructors, naming the field at fault
//!   ([`GeomError::field`]); queries never panic.
//!
//! ## Boundary and tangency policy
//!
//! Every query of a primitive gives one answer, whatever the rounding near the boundary:
//! `intersects` is decided once, and the other two answers are derived to agree with it,
//! so that for every shape, margin and primitive of positive length `exposure_m > 0`
//! exactly when `intersects`, and `primitive_clearance_m < 0` exactly when `intersects`
//! (also `contains(p) == (clearance_m(p) < 0)`); where the computed magnitude disagrees
//! (only within rounding of a tangency) it is replaced by 0, or by the smallest positive
//! exposure / negative clearance the length resolves. Segments are evaluated in a canonical
//! (lexicographic) order of their end points, so a segment and its reverse get bit-identical
//! answers; an arc and its reverse agree to rounding of the start angle. Triangle and
//! polygon edges have a rounding band: an edge function, or the orientation of a vertex
//! against a segment, within 16 ulps of the magnitude of the coordinates involved counts as
//! zero, so a point that lies on an edge up to rounding is on the boundary, a segment along
//! an edge or through a vertex from outside does not enter, and a circle within the band of
//! touching an edge line touches it (from outside: no exposure; from inside: no crossing).
//! Against curved boundaries (circles, ellipses, offset curves) the decision is the
//! floating-point one, exact up to rounding; a primitive that enters by less than the
//! rounding error (about 1e-15 relative, [`ARC_TOLERANCE_M`] for arcs against ellipses) may
//! be reported either way, but all three answers report the same. Where the subdivision of
//! an arc against an ellipse runs out of budget (pathological input only) it answers
//! conservatively: inside for `intersects` and `exposure_m`, a lower bound for the
//! clearance. A primitive that is not valid ([`Primitive::is_valid`]: NaN or infinite
//! numbers, a negative arc radius) gives NaN clearance and exposure and `intersects` false;
//! [`Arc::try_new`] and [`Segment::try_new`] reject it up front.
//!
//! The [`testing`] module is a reusable contract suite for these rules.
//!
//! ## Example
//!
//! ```
//! use sead_geom::{Arc, Point2, Primitive, Segment, Threat, ThreatField, ThreatSpec};
//!
//! let specs = [
//!     ThreatSpec::Circle { center_m: [0.0, 0.0], radius_m: 1000.0 },
//!     ThreatSpec::Triangle { center_m: [5000.0, 0.0], side_m: 2000.0, azimuth_rad: 0.0 },
//!     ThreatSpec::Ellipse {
//!         center_m: [0.0, 5000.0],
//!         semi_minor_m: 500.0,
//!         axis_ratio: 3.0,
//!         azimuth_rad: 0.0,
//!     },
//! ];
//! let field = ThreatField::from_specs(&specs, 100.0)?; // 100 m safety margin
//!
//! // ATPP: a waypoint inside the inflated circle.
//! assert!(field.contains(Point2::new(1050.0, 0.0)));
//! assert_eq!(field.count_containing(Point2::new(2500.0, 2500.0)), 0);
//!
//! // ATPS: a leg through the circle's centre is inside it for 2 * 1100 m.
//! let leg: Primitive = Segment::new(Point2::new(-2000.0, 0.0), Point2::new(2000.0, 0.0)).into();
//! assert!((field.exposure_m(&leg) - 2200.0).abs() < 1e-9);
//!
//! // A turn that passes 400 m north of the ellipse's co-vertex (0, 5500) stays clear.
//! let turn: Primitive = Arc::new(Point2::new(0.0, 7000.0), 1100.0, -2.0, 1.0).into();
//! assert!(!field.intersects(&turn));
//! let one = Threat::from_spec_with_margin(&specs[2], 100.0)?;
//! assert!((one.primitive_clearance_m(&turn) - 300.0).abs() < 1e-6);
//! # Ok::<(), sead_geom::GeomError>(())
//! ```
#![cfg_attr(docsrs, feature(doc_cfg))]

#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

pub mod angle;
mod error;
mod field;
mod point;
mod primitive;
// The shapes compare with `!(x > 0.0)` on purpose: NaN takes the safe branch.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
mod shape;
mod spec;
pub mod testing;
mod threat;

/// The glam version this crate's [`Point2`] and [`Vec2`] wrap (and parry2d-f64 uses):
/// convert with `From`/`Into` to and from [`glam::DVec2`].
pub use glam;

pub use error::GeomError;
pub use field::{BVH_MIN_THREATS, ThreatField, ThreatHit};
pub use point::{Point2, Pose2, Vec2};
pub use primitive::{Aabb, Arc, Primitive, Segment};
pub use spec::{AzimuthUnitError, ThreatSpec};
pub use threat::{BoundingCircle, Threat, ThreatKind};

/// Sub-arc length at which the certified subdivision of arcs against ellipses stops,
/// metres: arc exposure against an ellipse is exact to within this per boundary crossing,
/// arc clearance to within this. (Arcs against circles, triangles and polygons are closed
/// form.)
pub const ARC_TOLERANCE_M: f64 = shape::arcs::ARC_TOL_M;
