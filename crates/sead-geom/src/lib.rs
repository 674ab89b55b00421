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
mod spec;
mod threat;

pub use error::GeomError;
pub use field::{ThreatField, ThreatHit};
pub use point::{Point2, Pose2, Vec2};
pub use primitive::{Aabb, Arc, Primitive, Segment};
pub use spec::ThreatSpec;
pub use threat::{Threat, ThreatKind};
