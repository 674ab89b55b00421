//! # sead-geom
//!
//! Geometry for UAV path planning against threat regions: points, poses, angle helpers,
//! path primitives (segments and circular arcs), threat shapes (circle, equilateral
//! triangle, rotated ellipse, convex polygon) and exact queries of primitives against them,
//! one threat at a time or over a whole [`ThreatField`] with a broad phase.
//!
//! Units: metres and radians, headings counter-clockwise from +x. This crate depends on no
//! other sead crate; parry2d-f64 is an implementation detail and never appears in its API.
#![cfg_attr(docsrs, feature(doc_cfg))]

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

pub use error::GeomError;
pub use field::{BVH_MIN_THREATS, ThreatField, ThreatHit};
pub use point::{Point2, Pose2, Vec2};
pub use primitive::{Aabb, Arc, Primitive, Segment};
pub use spec::ThreatSpec;
pub use threat::{Threat, ThreatKind};

/// Sub-arc length at which the certified subdivision of arcs against triangles, polygons
/// and ellipses stops, metres: arc exposure is exact to within this per boundary
/// crossing, arc clearance to within this.
pub const ARC_TOLERANCE_M: f64 = shape::arcs::ARC_TOL_M;
