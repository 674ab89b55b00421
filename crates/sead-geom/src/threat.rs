//! Runtime threat shapes and their exact queries.
//!
//! A [`Threat`] is built once from a [`ThreatSpec`] by a checked constructor; its queries
//! dispatch with one `match` to a small private shape with precomputed data (squared
//! radius, edge normals, ellipse frame).
//!
//! | Shape | points | segments | arcs |
//! |---|---|---|---|
//! | circle | closed form | closed form (quadratic) | closed form (two circles) |
//! | triangle, polygon | edge functions, nearest edge | separating axes, Cyrus-Beck clip | closed form (circle-line and circle-circle crossings) |
//! | ellipse | implicit function, Eberly distance | quadratic; with a margin, two disc tests bracket a convex 1-D minimum and roots | certified subdivision |
//!
//! "Certified subdivision" (see [`crate::ARC_TOLERANCE_M`]): exposure is exact to within
//! `1e-9` m per boundary crossing, clearance to within `1e-9` m. The boundary and tangency
//! policy shared by all of them is in the crate docs.

use core::f64::consts::TAU;

use crate::shape::arcs::{self, ArcGeom};
use crate::shape::circle::Circle;
use crate::shape::ellipse::Ellipse;
use crate::shape::polygon::{Polygon, Triangle};
use crate::shape::{canonical, fix_exposure, fix_sign, poly_arc};
use crate::{Aabb, Arc, GeomError, Point2, Primitive, Segment, ThreatSpec, Vec2};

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

/// A checked threat region, possibly inflated by a safety margin (paper Sec. 2.3, Table 1).
///
/// The region is the open set of points whose distance to the base shape is less than
/// `margin_m` (or that lie inside it): for a polygon the rounded Minkowski sum with a disc,
/// for an ellipse the exact offset curve. A point exactly on the boundary is outside, and a
/// segment or arc that only touches the boundary does not intersect.
///
/// Invariants kept by every query: `contains(p) == (clearance_m(p) < 0.0)`,
/// `intersects(prim) == (primitive_clearance_m(prim) < 0.0)` and, for a primitive of
/// positive length, `intersects(prim) == (exposure_m(prim) > 0.0)`, the same for `prim` and
/// its reverse (crate docs, "Boundary and tangency policy"); clearance is the signed
/// distance to the region's boundary (for a margin `m`, the base shape's signed distance
/// minus `m`, exact because every base shape is convex).
///
/// ```
/// use sead_geom::{Point2, Primitive, Segment, Threat, ThreatSpec};
/// let spec = ThreatSpec::Ellipse {
///     center_m: [0.0, 0.0],
///     semi_minor_m: 1000.0,
///     axis_ratio: 2.0,
///     azimuth_rad: 0.0,
/// };
/// let threat = Threat::from_spec(&spec)?;
/// assert!(threat.contains(Point2::new(1900.0, 0.0)));
/// let seg: Primitive = Segment::new(Point2::new(-3000.0, 0.0), Point2::new(3000.0, 0.0)).into();
/// assert!((threat.exposure_m(&seg) - 4000.0).abs() < 1e-9);
/// assert!((threat.primitive_clearance_m(&seg) + 1000.0).abs() < 1e-6);
/// # Ok::<(), sead_geom::GeomError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Threat {
    spec: ThreatSpec,
    margin_m: f64,
    shape: Shape,
    aabb: Aabb,
    circle: BoundingCircle,
}

/// A closed disc that contains a threat's inflated region: a cheap, conservative
/// prefilter in front of the exact queries (see [`Threat::bounding_circle`]).
///
/// If the disc does not contain a point (or meet a segment), the threat does not contain it
/// (or intersect it); the converse does not hold, so a "yes" still needs the exact query.
///
/// ```
/// use sead_geom::{Point2, Segment, Threat, ThreatSpec};
/// let spec = ThreatSpec::Triangle { center_m: [0.0, 0.0], side_m: 3f64.sqrt(), azimuth_rad: 0.0 };
/// let threat = Threat::from_spec_with_margin(&spec, 0.5)?;
/// let circle = threat.bounding_circle();
/// // Circumradius 1 m plus the 0.5 m margin, plus a rounding slack.
/// assert!(circle.radius_m >= 1.5 && circle.radius_m < 1.5 + 1e-8);
/// let far = Segment::new(Point2::new(-5.0, 2.0), Point2::new(5.0, 2.0));
/// assert!(!circle.meets_segment(&far));
/// # Ok::<(), sead_geom::GeomError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundingCircle {
    /// Centre, world frame, metres.
    pub center: Point2,
    /// Radius, metres: margin and rounding slack included.
    pub radius_m: f64,
}

impl BoundingCircle {
    /// The disc around `center` of exact radius `exact_radius_m`, grown by a slack of
    /// `1e-9` relative plus `1e-9` m so that rounding in the radius, in the shape's own
    /// numbers (a triangle's vertices are computed, not given) and in a caller's distance
    /// test never leaves a point of the region outside. Rounding in a difference of
    /// coordinates of magnitude `X` metres is about `2.2e-16 X`: the absolute slack alone
    /// covers it up to `X` of several thousand kilometres.
    fn with_slack(center: Point2, exact_radius_m: f64) -> Self {
        Self {
            center,
            radius_m: exact_radius_m * (1.0 + 1e-9) + 1e-9,
        }
    }

    /// The closed disc contains `p` (a NaN coordinate counts as contained, leaving the
    /// decision to the exact query).
    #[inline]
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN takes the conservative branch.
    pub fn contains(&self, p: Point2) -> bool {
        !((p - self.center).length_squared() > self.radius_m * self.radius_m)
    }

    /// The closed segment meets the closed disc (a segment with a NaN or infinite end counts
    /// as meeting, leaving the decision to the exact query).
    ///
    /// A box test first (most segments of a field are far from most threats), then the
    /// distance from the centre to the segment, without a division: with `ab` the segment
    /// and `ac` the centre seen from its start, the closest point is an end unless
    /// `0 < ac . ab < |ab|^2`, and then the squared distance is `(ab x ac)^2 / |ab|^2`.
    /// Its rounding error is about `4.4e-16 |ac|` metres, far below the radius's slack.
    /// In a loop over circles the compiler hoists everything that depends on the segment
    /// only.
    #[inline]
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN takes the conservative branch.
    pub fn meets_segment(&self, seg: &Segment) -> bool {
        let (a, b) = (seg.start, seg.end);
        if !(a.is_finite() && b.is_finite()) {
            return true;
        }
        let (c, r) = (self.center, self.radius_m);
        if c.x + r < a.x.min(b.x)
            || c.x - r > a.x.max(b.x)
            || c.y + r < a.y.min(b.y)
            || c.y - r > a.y.max(b.y)
        {
            return false;
        }
        let ab = b - a;
        let ac = c - a;
        let r2 = r * r;
        let along = ac.dot(ab);
        if !(along > 0.0) {
            return !(ac.length_squared() > r2);
        }
        let len2 = ab.length_squared();
        if !(along < len2) {
            return !((c - b).length_squared() > r2);
        }
        let cross = ab.cross(ac);
        !(cross * cross > r2 * len2)
    }
}

/// The runtime shapes (margin folded in).
#[derive(Clone, Debug, PartialEq)]
enum Shape {
    Circle(Circle),
    Triangle(Triangle),
    Ellipse(Ellipse),
    Polygon(Polygon),
}

pub(crate) fn finite(field: &'static str, value: f64) -> Result<f64, GeomError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(GeomError::NotFinite {
            field,
            index: None,
            value,
        })
    }
}

fn positive(field: &'static str, value_m: f64) -> Result<f64, GeomError> {
    finite(field, value_m)?;
    if value_m > 0.0 {
        Ok(value_m)
    } else {
        Err(GeomError::NotPositive { field, value_m })
    }
}

pub(crate) fn point(field: &'static str, p: [f64; 2]) -> Result<Point2, GeomError> {
    finite(field, p[0])?;
    finite(field, p[1])?;
    Ok(Point2::new(p[0], p[1]))
}

fn check_margin(margin_m: f64) -> Result<f64, GeomError> {
    finite("margin_m", margin_m)?;
    if margin_m < 0.0 {
        Err(GeomError::Negative {
            field: "margin_m",
            value_m: margin_m,
        })
    } else {
        // Normalise -0.0.
        Ok(margin_m + 0.0)
    }
}

/// Checks a polygon and returns its vertices counter-clockwise.
///
/// Strictly convex: every turn has the same strict sign (no repeated or collinear
/// vertices) and the turns add up to one full turn (not a star).
fn convex_ccw(vertices_m: &[[f64; 2]]) -> Result<Vec<Point2>, GeomError> {
    let count = vertices_m.len();
    if count < 3 {
        return Err(GeomError::TooFewVertices { count });
    }
    let verts = vertices_m
        .iter()
        .enumerate()
        .map(|(index, v)| match point("vertices_m", *v) {
            Err(GeomError::NotFinite { field, value, .. }) => Err(GeomError::NotFinite {
                field,
                index: Some(index),
                value,
            }),
            other => other,
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut sign = 0.0;
    let mut turning = 0.0;
    let mut area2 = 0.0;
    for i in 0..count {
        let a = verts[i];
        let b = verts[(i + 1) % count];
        let c = verts[(i + 2) % count];
        let e1 = b - a;
        let e2 = c - b;
        let cross = e1.cross(e2);
        let s = if cross > 0.0 {
            1.0
        } else if cross < 0.0 {
            -1.0
        } else {
            0.0
        };
        if s == 0.0 || (sign != 0.0 && s != sign) {
            return Err(GeomError::NotConvex {
                vertex_index: (i + 1) % count,
            });
        }
        sign = s;
        turning += cross.atan2(e1.dot(e2));
        area2 += a.to_vec().cross(b.to_vec());
    }
    if (turning.abs() - TAU).abs() > 1e-6 {
        return Err(GeomError::NotConvex { vertex_index: 0 });
    }
    if area2 == 0.0 || !area2.is_finite() {
        return Err(GeomError::Degenerate);
    }
    let mut verts = verts;
    if sign < 0.0 {
        verts.reverse();
    }
    Ok(verts)
}

/// The vertices of an equilateral triangle, counter-clockwise, the first at `azimuth_rad`.
fn triangle_vertices(center: Point2, side_m: f64, azimuth_rad: f64) -> [Point2; 3] {
    let circumradius = side_m / 3f64.sqrt();
    core::array::from_fn(|k| {
        center + Vec2::from_angle(azimuth_rad + k as f64 * TAU / 3.0) * circumradius
    })
}

impl Threat {
    /// Checks `spec` and builds the runtime shape (margin zero).
    ///
    /// # Errors
    /// [`GeomError::NotFinite`] for a NaN or infinite number, [`GeomError::NotPositive`] for
    /// a size that is not > 0, [`GeomError::AxisRatioNotAboveOne`] for `axis_ratio <= 1`,
    /// [`GeomError::TooFewVertices`], [`GeomError::NotConvex`] (also self-intersecting,
    /// repeated or collinear vertices) and [`GeomError::Degenerate`] for polygons.
    pub fn from_spec(spec: &ThreatSpec) -> Result<Self, GeomError> {
        Self::build(spec.clone(), 0.0)
    }

    /// Checks `spec` and builds the runtime shape inflated by `margin_m` metres.
    ///
    /// # Errors
    /// As [`Threat::from_spec`], plus [`GeomError::Negative`] or
    /// [`GeomError::NotFinite`] for the margin.
    pub fn from_spec_with_margin(spec: &ThreatSpec, margin_m: f64) -> Result<Self, GeomError> {
        Self::build(spec.clone(), check_margin(margin_m)?)
    }

    fn build(spec: ThreatSpec, margin_m: f64) -> Result<Self, GeomError> {
        let margin_m = check_margin(margin_m)?;
        let (shape, aabb, circle) = match &spec {
            ThreatSpec::Circle { center_m, radius_m } => {
                let c = point("center_m", *center_m)?;
                let r = positive("radius_m", *radius_m)? + margin_m;
                finite("radius_m", r)?;
                (
                    Shape::Circle(Circle::new(c, r)),
                    Aabb::from_center_half_extents(c, r, r),
                    BoundingCircle::with_slack(c, r),
                )
            }
            ThreatSpec::Triangle {
                center_m,
                side_m,
                azimuth_rad,
            } => {
                let c = point("center_m", *center_m)?;
                let side = positive("side_m", *side_m)?;
                let az = finite("azimuth_rad", *azimuth_rad)?;
                let verts = triangle_vertices(c, side, az);
                let tri = Triangle::new(verts, margin_m);
                let aabb = bounds_of(tri.vertices()).inflated(margin_m);
                // The circumcircle: every vertex is one circumradius from the centre.
                let circle = BoundingCircle::with_slack(c, side / 3f64.sqrt() + margin_m);
                (Shape::Triangle(tri), aabb, circle)
            }
            ThreatSpec::Ellipse {
                center_m,
                semi_minor_m,
                axis_ratio,
                azimuth_rad,
            } => {
                let c = point("center_m", *center_m)?;
                let b = positive("semi_minor_m", *semi_minor_m)?;
                let sigma = finite("axis_ratio", *axis_ratio)?;
                if sigma <= 1.0 {
                    return Err(GeomError::AxisRatioNotAboveOne { sigma });
                }
                let a = finite("axis_ratio", sigma * b)?;
                let az = finite("azimuth_rad", *azimuth_rad)?;
                let e = Ellipse::new(c, az, a, b, margin_m);
                let (hx, hy) = e.half_extents();
                // The semi-major axis is the farthest any point of the ellipse gets.
                let circle = BoundingCircle::with_slack(c, a + margin_m);
                (
                    Shape::Ellipse(e),
                    Aabb::from_center_half_extents(c, hx, hy),
                    circle,
                )
            }
            ThreatSpec::Polygon { vertices_m } => {
                let verts = convex_ccw(vertices_m)?;
                let base = bounds_of(&verts);
                let (center, radius_m) = vertex_circle(&verts, base);
                let circle = BoundingCircle::with_slack(center, radius_m + margin_m);
                let aabb = base.inflated(margin_m);
                (Shape::Polygon(Polygon::new(verts, margin_m)), aabb, circle)
            }
        };
        Ok(Self {
            spec,
            margin_m,
            shape,
            aabb,
            circle,
        })
    }

    /// This threat inflated by `margin_m` metres (replacing any earlier margin).
    ///
    /// # Errors
    /// [`GeomError::Negative`] or [`GeomError::NotFinite`] (field `margin_m`).
    pub fn with_margin(&self, margin_m: f64) -> Result<Self, GeomError> {
        Self::build(self.spec.clone(), check_margin(margin_m)?)
    }

    /// The safety margin, metres.
    pub fn margin_m(&self) -> f64 {
        self.margin_m
    }

    /// The spec this threat was built from.
    pub fn spec(&self) -> &ThreatSpec {
        &self.spec
    }

    /// The shape kind.
    pub fn kind(&self) -> ThreatKind {
        match self.shape {
            Shape::Circle(_) => ThreatKind::Circle,
            Shape::Triangle(_) => ThreatKind::Triangle,
            Shape::Ellipse(_) => ThreatKind::Ellipse,
            Shape::Polygon(_) => ThreatKind::Polygon,
        }
    }

    /// Bounding box of the inflated region (exact for circles, ellipses and polygons).
    pub fn aabb(&self) -> Aabb {
        self.aabb
    }

    /// A closed disc containing the inflated region (margin included), for a cheap
    /// prefilter in front of [`Threat::contains`] and [`Threat::intersects`]: a point or
    /// segment that the disc misses is not in the region.
    ///
    /// Circles: the circle itself; triangles: the circumcircle; ellipses: the disc of the
    /// semi-major axis; polygons: centred on the box of the vertices, out to the farthest
    /// vertex. The margin is added to the radius, then a slack of `1e-9` relative plus
    /// `1e-9` m that covers rounding (see [`BoundingCircle`]). Precomputed: this is a copy.
    #[inline]
    pub fn bounding_circle(&self) -> BoundingCircle {
        self.circle
    }

    /// The vertices of a triangle or polygon threat (base shape, counter-clockwise),
    /// `None` for circles and ellipses.
    pub fn vertices(&self) -> Option<&[Point2]> {
        match &self.shape {
            Shape::Triangle(t) => Some(t.vertices()),
            Shape::Polygon(p) => Some(p.vertices()),
            Shape::Circle(_) | Shape::Ellipse(_) => None,
        }
    }

    /// Signed clearance of `p`: distance to the region's boundary, metres, negative inside
    /// (zero or positive on the boundary and outside; NaN for a non-finite point).
    #[inline]
    pub fn clearance_m(&self, p: Point2) -> f64 {
        if !(p.x.is_finite() & p.y.is_finite()) {
            return f64::NAN;
        }
        match &self.shape {
            Shape::Circle(c) => c.clearance(p),
            Shape::Triangle(t) => t.view().clearance(p),
            Shape::Ellipse(e) => e.clearance(p),
            Shape::Polygon(g) => g.view().clearance(p),
        }
    }

    /// `p` lies inside the open region (ATPP, paper Sec. 4.1, with exact predicates);
    /// false for a non-finite point.
    #[inline]
    pub fn contains(&self, p: Point2) -> bool {
        if !(p.x.is_finite() & p.y.is_finite()) {
            return false;
        }
        match &self.shape {
            Shape::Circle(c) => c.contains(p),
            Shape::Triangle(t) => t.view().contains(p),
            Shape::Ellipse(e) => e.contains(p),
            Shape::Polygon(g) => g.view().contains(p),
        }
    }

    /// `prim` has a point inside the open region (ATPS, paper Sec. 4.2, for segments; also
    /// arcs). A zero-length primitive intersects when its point is inside; an invalid
    /// primitive ([`Primitive::is_valid`]) never does.
    #[inline(always)]
    pub fn intersects(&self, prim: &Primitive) -> bool {
        match prim {
            Primitive::Segment(s) => self.segment_intersects(s),
            Primitive::Arc(a) => self.arc_intersects(a),
        }
    }

    /// Length of `prim` inside the region, metres: positive exactly when `prim` has a
    /// positive length and [`Threat::intersects`]; 0 for a zero-length primitive, NaN for
    /// an invalid one.
    #[inline]
    pub fn exposure_m(&self, prim: &Primitive) -> f64 {
        match prim {
            Primitive::Segment(s) => self.segment_exposure_m(s),
            Primitive::Arc(a) => self.arc_exposure_m(a),
        }
    }

    /// Minimum signed clearance along `prim`, metres (negative exactly when it
    /// [`Threat::intersects`]: minus the depth of its deepest point; NaN for an invalid
    /// primitive).
    #[inline]
    pub fn primitive_clearance_m(&self, prim: &Primitive) -> f64 {
        match prim {
            Primitive::Segment(s) => self.segment_clearance_m(s),
            Primitive::Arc(a) => self.arc_clearance_m(a),
        }
    }

    /// The closed segment has a point inside the open region.
    #[inline(always)]
    pub fn segment_intersects(&self, seg: &Segment) -> bool {
        seg.is_valid() && self.segment_hits(seg)
    }

    /// [`Threat::segment_intersects`] of a valid segment. Every shape's test is exactly
    /// symmetric in the end points (no canonical order needed).
    #[inline(always)]
    fn segment_hits(&self, seg: &Segment) -> bool {
        match &self.shape {
            Shape::Circle(c) => c.segment_intersects(seg),
            Shape::Triangle(t) => t.segment_intersects(seg),
            Shape::Ellipse(e) => e.segment_intersects(seg),
            Shape::Polygon(g) => g.view().segment_intersects(seg),
        }
    }

    /// Length of the segment inside the region, metres.
    pub fn segment_exposure_m(&self, seg: &Segment) -> f64 {
        if !seg.is_valid() {
            return f64::NAN;
        }
        let seg = canonical(seg);
        let len = seg.length_m();
        if len <= 0.0 || !self.segment_hits(&seg) {
            return 0.0;
        }
        let raw = match &self.shape {
            Shape::Circle(c) => c.segment_exposure(&seg),
            Shape::Triangle(t) => t.view().segment_exposure(&seg),
            Shape::Ellipse(e) => e.segment_exposure(&seg),
            Shape::Polygon(g) => g.view().segment_exposure(&seg),
        };
        fix_exposure(raw, true, len)
    }

    /// Minimum signed clearance along the segment, metres.
    pub fn segment_clearance_m(&self, seg: &Segment) -> f64 {
        if !seg.is_valid() {
            return f64::NAN;
        }
        let seg = canonical(seg);
        match &self.shape {
            Shape::Circle(c) => c.segment_clearance(&seg),
            Shape::Triangle(t) => t.view().segment_clearance(&seg),
            Shape::Ellipse(e) => e.segment_clearance(&seg),
            Shape::Polygon(g) => g.view().segment_clearance(&seg),
        }
    }

    /// The arc has a point inside the open region.
    pub fn arc_intersects(&self, arc: &Arc) -> bool {
        if !arc.is_valid() {
            return false;
        }
        if arc.length_m() <= 0.0 {
            return self.contains(arc.start_point());
        }
        match &self.shape {
            Shape::Circle(c) => c.arc_intersects(arc),
            _ if !arc.aabb().intersects(&self.aabb) => false,
            Shape::Triangle(t) => poly_arc::intersects(&t.view(), arc),
            Shape::Polygon(p) => poly_arc::intersects(&p.view(), arc),
            Shape::Ellipse(e) => arcs::intersects(e, &ArcGeom::new(arc)),
        }
    }

    /// Length of the arc inside the region, metres.
    pub fn arc_exposure_m(&self, arc: &Arc) -> f64 {
        if !arc.is_valid() {
            return f64::NAN;
        }
        let len = arc.length_m();
        if len <= 0.0 {
            return 0.0;
        }
        match &self.shape {
            // Both closed forms decide `intersects` from the exposure itself.
            Shape::Circle(c) => c.arc_exposure(arc),
            _ if !arc.aabb().intersects(&self.aabb) => 0.0,
            Shape::Triangle(t) => poly_arc::exposure(&t.view(), arc),
            Shape::Polygon(p) => poly_arc::exposure(&p.view(), arc),
            Shape::Ellipse(e) => {
                let g = ArcGeom::new(arc);
                fix_exposure(arcs::exposure(e, &g), arcs::intersects(e, &g), len)
            }
        }
    }

    /// Minimum signed clearance along the arc, metres.
    pub fn arc_clearance_m(&self, arc: &Arc) -> f64 {
        if !arc.is_valid() {
            return f64::NAN;
        }
        let raw = match &self.shape {
            Shape::Circle(c) => return c.arc_clearance(arc),
            Shape::Triangle(t) => poly_arc::min_clearance(&t.view(), arc),
            Shape::Polygon(p) => poly_arc::min_clearance(&p.view(), arc),
            Shape::Ellipse(e) => arcs::min_clearance(e, &ArcGeom::new(arc)),
        };
        fix_sign(raw, self.arc_intersects(arc))
    }
}

/// The disc centred on `bounds` (the box of `verts`) out to the farthest vertex: it
/// contains the convex hull of the vertices. Centre and exact radius, metres.
fn vertex_circle(verts: &[Point2], bounds: Aabb) -> (Point2, f64) {
    let center = bounds.min + bounds.size() * 0.5;
    let radius_m = verts.iter().map(|v| v.distance(center)).fold(0.0, f64::max);
    (center, radius_m)
}

fn bounds_of(points: &[Point2]) -> Aabb {
    let first = points.first().copied().unwrap_or_default();
    points
        .iter()
        .fold(Aabb::from_points(first, first), |bb, p| bb.including(*p))
}
