//! Runtime threat shapes and their exact queries.
//!
//! SKELETON: the public API below is the contract other crates code against. Bodies
//! marked `todo!()` are being implemented (issue 3).

use crate::{Aabb, GeomError, Point2, Primitive, ThreatSpec};

/// Which shape a threat has.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ThreatKind {
    /// A disc.
    Circle,
    /// An equilateral triangle.
    Triangle,
    /// A rotated ellipse.
    Ellipse,
    /// A convex polygon.
    Polygon,
}

/// A checked threat region, possibly inflated by a safety margin.
///
/// The region is the open set of points whose distance to the base shape is less than
/// `margin_m` (or that lie inside it): for a polygon the rounded Minkowski sum with a disc,
/// for an ellipse the exact offset curve. A point exactly on the boundary is outside.
#[derive(Clone, Debug, PartialEq)]
pub struct Threat {
    // implementation-defined
    _private: (),
}

impl Threat {
    /// Checks `spec` and builds the runtime shape (margin zero).
    ///
    /// # Errors
    /// Non-finite numbers, non-positive sizes, `axis_ratio <= 1`, fewer than three polygon
    /// vertices, a non-convex or degenerate polygon.
    pub fn from_spec(spec: &ThreatSpec) -> Result<Self, GeomError> {
        let _ = spec;
        todo!()
    }

    /// This threat inflated by `margin_m` metres (replacing any earlier margin).
    ///
    /// # Errors
    /// A negative or non-finite margin.
    pub fn with_margin(&self, margin_m: f64) -> Result<Self, GeomError> {
        let _ = margin_m;
        todo!()
    }

    /// The safety margin, metres.
    pub fn margin_m(&self) -> f64 {
        todo!()
    }

    /// The spec this threat was built from.
    pub fn spec(&self) -> &ThreatSpec {
        todo!()
    }

    /// The shape kind.
    pub fn kind(&self) -> ThreatKind {
        todo!()
    }

    /// Bounding box of the inflated region.
    pub fn aabb(&self) -> Aabb {
        todo!()
    }

    /// Signed clearance of `p`: distance to the region's boundary, negative inside.
    pub fn clearance_m(&self, p: Point2) -> f64 {
        let _ = p;
        todo!()
    }

    /// `p` lies inside the region (ATPP, paper Sec. 4.1).
    pub fn contains(&self, p: Point2) -> bool {
        let _ = p;
        todo!()
    }

    /// `prim` enters the region (ATPS, paper Sec. 4.2, for segments; also arcs).
    pub fn intersects(&self, prim: &Primitive) -> bool {
        let _ = prim;
        todo!()
    }

    /// Length of `prim` inside the region, metres.
    pub fn exposure_m(&self, prim: &Primitive) -> f64 {
        let _ = prim;
        todo!()
    }

    /// Minimum signed clearance along `prim`, metres (negative when it enters).
    pub fn primitive_clearance_m(&self, prim: &Primitive) -> f64 {
        let _ = prim;
        todo!()
    }
}
