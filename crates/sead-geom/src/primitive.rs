//! Path primitives: line segments and circular arcs.
//!
//! Dubins paths, loiter circles and detours are all sequences of these, and the threat
//! queries of this crate are exact for both kinds.
//!
//! The plain constructors ([`Segment::new`], [`Arc::new`]) do not check their numbers (they
//! are `const` and used in hot loops); [`Segment::try_new`] and [`Arc::try_new`] do. A
//! primitive that is not valid ([`Primitive::is_valid`]: a NaN or infinite number, or a
//! negative arc radius) is not a piece of path: every threat query propagates it as NaN
//! (clearance and exposure NaN, `intersects` false).

use core::f64::consts::FRAC_PI_2;

use serde::{Deserialize, Serialize};

use crate::{GeomError, Point2, Pose2, Vec2};

/// A straight line segment from `start` to `end`, metres.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// First end point.
    pub start: Point2,
    /// Second end point.
    pub end: Point2,
}

/// A circular arc: the points `center + radius * (cos a, sin a)` for `a` from
/// `start_angle_rad` to `start_angle_rad + sweep_rad`.
///
/// A positive sweep turns counter-clockwise (a left turn when flown), a negative one
/// clockwise (a right turn). `|sweep_rad|` may exceed `2 pi` (several loops).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Arc {
    /// Centre of the circle, metres.
    pub center: Point2,
    /// Radius of the circle, metres (positive).
    pub radius_m: f64,
    /// Polar angle of the first point around `center`, radians counter-clockwise from +x.
    pub start_angle_rad: f64,
    /// Signed angle swept, radians: positive counter-clockwise.
    pub sweep_rad: f64,
}

/// One piece of a flown path.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Primitive {
    /// A straight segment.
    Segment(Segment),
    /// A circular arc.
    Arc(Arc),
}

/// An axis-aligned bounding box, metres.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Aabb {
    /// Lower-left corner.
    pub min: Point2,
    /// Upper-right corner.
    pub max: Point2,
}

impl Segment {
    /// The segment from `start` to `end`.
    #[inline]
    pub const fn new(start: Point2, end: Point2) -> Self {
        Self { start, end }
    }

    /// The segment from `start` to `end`, checked.
    ///
    /// # Errors
    /// [`GeomError::NotFinite`] (field `start` or `end`) for a NaN or infinite coordinate.
    pub fn try_new(start: Point2, end: Point2) -> Result<Self, GeomError> {
        let seg = Self::new(start, end);
        for (field, p) in [("start", start), ("end", end)] {
            crate::threat::point(field, [p.x, p.y])?;
        }
        Ok(seg)
    }

    /// Every coordinate is finite (and their sum is: magnitudes beyond about 4e307 m, where
    /// lengths overflow anyway, count as invalid too). One check in the hot path.
    #[inline]
    #[allow(clippy::eq_op)]
    pub fn is_valid(&self) -> bool {
        let sum = self.start.x + self.start.y + self.end.x + self.end.y;
        // `is_finite` in float instructions and one branch instead of a move to the integer
        // unit and two 64-bit constants: `inf - inf` and `NaN - NaN` are NaN (unordered,
        // so `<=` is false), any finite `x - x` is +0.
        sum - sum <= 0.0
    }

    /// The same points flown from `end` to `start`.
    #[inline]
    pub const fn reversed(&self) -> Self {
        Self::new(self.end, self.start)
    }

    /// Length, metres.
    #[inline]
    pub fn length_m(&self) -> f64 {
        self.start.distance(self.end)
    }

    /// `end - start`.
    #[inline]
    pub fn delta(&self) -> Vec2 {
        self.end - self.start
    }

    /// The point at arc length `s_m` from `start`, clamped to the segment.
    pub fn point_at(&self, s_m: f64) -> Point2 {
        let len = self.length_m();
        if len <= 0.0 {
            return self.start;
        }
        self.start.lerp(self.end, (s_m / len).clamp(0.0, 1.0))
    }

    /// Heading of travel from `start` to `end`, radians (0 for a zero-length segment).
    #[inline]
    pub fn heading_rad(&self) -> f64 {
        self.delta().angle()
    }

    /// The two halves at arc length `s_m` (clamped).
    pub fn split_at(&self, s_m: f64) -> (Segment, Segment) {
        let mid = self.point_at(s_m);
        (Segment::new(self.start, mid), Segment::new(mid, self.end))
    }

    /// Bounding box.
    pub fn aabb(&self) -> Aabb {
        Aabb::from_points(self.start, self.end)
    }
}

impl Arc {
    /// An arc from its circle and angles.
    #[inline]
    pub const fn new(center: Point2, radius_m: f64, start_angle_rad: f64, sweep_rad: f64) -> Self {
        Self {
            center,
            radius_m,
            start_angle_rad,
            sweep_rad,
        }
    }

    /// An arc from its circle and angles, checked.
    ///
    /// # Errors
    /// [`GeomError::NotFinite`] (field `center`, `radius_m`, `start_angle_rad` or
    /// `sweep_rad`) for a NaN or infinite number, [`GeomError::Negative`] (field
    /// `radius_m`) for a negative radius. A zero radius is accepted (the arc is a point).
    pub fn try_new(
        center: Point2,
        radius_m: f64,
        start_angle_rad: f64,
        sweep_rad: f64,
    ) -> Result<Self, GeomError> {
        crate::threat::point("center", [center.x, center.y])?;
        crate::threat::finite("radius_m", radius_m)?;
        crate::threat::finite("start_angle_rad", start_angle_rad)?;
        crate::threat::finite("sweep_rad", sweep_rad)?;
        if radius_m < 0.0 {
            return Err(GeomError::Negative {
                field: "radius_m",
                value_m: radius_m,
            });
        }
        Ok(Self::new(center, radius_m, start_angle_rad, sweep_rad))
    }

    /// Every number is finite and the radius is zero or positive.
    #[inline]
    pub fn is_valid(&self) -> bool {
        self.center.x.is_finite()
            & self.center.y.is_finite()
            & self.start_angle_rad.is_finite()
            & self.sweep_rad.is_finite()
            & (self.radius_m >= 0.0)
            & (self.radius_m < f64::INFINITY)
    }

    /// The same points flown the other way: from the end angle back by `-sweep_rad`.
    #[inline]
    pub fn reversed(&self) -> Self {
        Self::new(
            self.center,
            self.radius_m,
            self.start_angle_rad + self.sweep_rad,
            -self.sweep_rad,
        )
    }

    /// The arc flown from `start` turning left (`left = true`, counter-clockwise) or right
    /// at `radius_m` for `length_m` metres.
    pub fn from_pose(start: Pose2, radius_m: f64, left: bool, length_m: f64) -> Self {
        let side = if left { 1.0 } else { -1.0 };
        let center = start.position + start.direction().perp() * (side * radius_m);
        let start_angle_rad = start.heading_rad - side * FRAC_PI_2;
        let sweep_rad = side * length_m / radius_m;
        Self::new(center, radius_m, start_angle_rad, sweep_rad)
    }

    /// Length, metres.
    #[inline]
    pub fn length_m(&self) -> f64 {
        self.radius_m * self.sweep_rad.abs()
    }

    /// Turns counter-clockwise (a left turn).
    #[inline]
    pub fn is_counter_clockwise(&self) -> bool {
        self.sweep_rad >= 0.0
    }

    /// Polar angle around the centre at arc length `s_m` (clamped to the arc).
    #[inline]
    pub fn angle_at(&self, s_m: f64) -> f64 {
        let len = self.length_m();
        let frac = if len > 0.0 {
            (s_m / len).clamp(0.0, 1.0)
        } else {
            0.0
        };
        self.start_angle_rad + self.sweep_rad * frac
    }

    /// The point on the circle at polar angle `angle_rad`.
    #[inline]
    pub fn point_at_angle(&self, angle_rad: f64) -> Point2 {
        self.center + Vec2::from_angle(angle_rad) * self.radius_m
    }

    /// The point at arc length `s_m` from the start (clamped).
    #[inline]
    pub fn point_at(&self, s_m: f64) -> Point2 {
        self.point_at_angle(self.angle_at(s_m))
    }

    /// Heading of travel at arc length `s_m`, radians (not normalised).
    #[inline]
    pub fn heading_at(&self, s_m: f64) -> f64 {
        let a = self.angle_at(s_m);
        if self.is_counter_clockwise() {
            a + FRAC_PI_2
        } else {
            a - FRAC_PI_2
        }
    }

    /// First point.
    #[inline]
    pub fn start_point(&self) -> Point2 {
        self.point_at_angle(self.start_angle_rad)
    }

    /// Last point.
    #[inline]
    pub fn end_point(&self) -> Point2 {
        self.point_at_angle(self.start_angle_rad + self.sweep_rad)
    }

    /// The two pieces at arc length `s_m` (clamped).
    pub fn split_at(&self, s_m: f64) -> (Arc, Arc) {
        let a = self.angle_at(s_m);
        let first = Arc::new(
            self.center,
            self.radius_m,
            self.start_angle_rad,
            a - self.start_angle_rad,
        );
        let second = Arc::new(
            self.center,
            self.radius_m,
            a,
            self.start_angle_rad + self.sweep_rad - a,
        );
        (first, second)
    }

    /// Bounding box (exact: end points plus the axis extremes the arc passes).
    ///
    /// A non-finite arc gives a box with NaN corners (which intersects nothing).
    pub fn aabb(&self) -> Aabb {
        let mut bb = Aabb::from_points(self.start_point(), self.end_point());
        let width = self.sweep_rad.abs();
        if !(width.is_finite() && self.start_angle_rad.is_finite() && self.radius_m.is_finite()) {
            let nan = Point2::new(f64::NAN, f64::NAN);
            return Aabb { min: nan, max: nan };
        }
        if width >= core::f64::consts::TAU {
            return Aabb::from_center_half_extents(self.center, self.radius_m, self.radius_m);
        }
        let lo = crate::angle::wrap_to_2pi(
            self.start_angle_rad
                .min(self.start_angle_rad + self.sweep_rad),
        );
        let hi = lo + width;
        // Axis extremes are at multiples of pi/2; at most five lie in [lo, hi].
        let k = (lo / FRAC_PI_2).ceil();
        for i in 0..5 {
            let a = (k + i as f64) * FRAC_PI_2;
            if a > hi {
                break;
            }
            bb = bb.including(self.point_at_angle(a));
        }
        bb
    }
}

impl Primitive {
    /// The numbers describe a piece of path: finite, and for an arc a radius `>= 0`.
    #[inline]
    pub fn is_valid(&self) -> bool {
        match self {
            Primitive::Segment(s) => s.is_valid(),
            Primitive::Arc(a) => a.is_valid(),
        }
    }

    /// The same points flown the other way.
    #[inline]
    pub fn reversed(&self) -> Self {
        match self {
            Primitive::Segment(s) => Primitive::Segment(s.reversed()),
            Primitive::Arc(a) => Primitive::Arc(a.reversed()),
        }
    }

    /// Length, metres.
    #[inline]
    pub fn length_m(&self) -> f64 {
        match self {
            Primitive::Segment(s) => s.length_m(),
            Primitive::Arc(a) => a.length_m(),
        }
    }

    /// The point at arc length `s_m` from the start (clamped).
    #[inline]
    pub fn point_at(&self, s_m: f64) -> Point2 {
        match self {
            Primitive::Segment(s) => s.point_at(s_m),
            Primitive::Arc(a) => a.point_at(s_m),
        }
    }

    /// The pose (point and heading of travel) at arc length `s_m` (clamped).
    pub fn pose_at(&self, s_m: f64) -> Pose2 {
        match self {
            Primitive::Segment(s) => Pose2::at(s.point_at(s_m), s.heading_rad()),
            Primitive::Arc(a) => Pose2::at(a.point_at(s_m), a.heading_at(s_m)),
        }
    }

    /// First point.
    pub fn start_point(&self) -> Point2 {
        match self {
            Primitive::Segment(s) => s.start,
            Primitive::Arc(a) => a.start_point(),
        }
    }

    /// Last point.
    pub fn end_point(&self) -> Point2 {
        match self {
            Primitive::Segment(s) => s.end,
            Primitive::Arc(a) => a.end_point(),
        }
    }

    /// The two pieces at arc length `s_m` (clamped).
    pub fn split_at(&self, s_m: f64) -> (Primitive, Primitive) {
        match self {
            Primitive::Segment(s) => {
                let (a, b) = s.split_at(s_m);
                (Primitive::Segment(a), Primitive::Segment(b))
            }
            Primitive::Arc(arc) => {
                let (a, b) = arc.split_at(s_m);
                (Primitive::Arc(a), Primitive::Arc(b))
            }
        }
    }

    /// Bounding box.
    pub fn aabb(&self) -> Aabb {
        match self {
            Primitive::Segment(s) => s.aabb(),
            Primitive::Arc(a) => a.aabb(),
        }
    }
}

impl From<Segment> for Primitive {
    fn from(s: Segment) -> Self {
        Primitive::Segment(s)
    }
}

impl From<Arc> for Primitive {
    fn from(a: Arc) -> Self {
        Primitive::Arc(a)
    }
}

impl Aabb {
    /// The smallest box holding both points.
    #[inline]
    pub fn from_points(a: Point2, b: Point2) -> Self {
        Self {
            min: Point2::new(a.x.min(b.x), a.y.min(b.y)),
            max: Point2::new(a.x.max(b.x), a.y.max(b.y)),
        }
    }

    /// The box centred at `center` with the given half extents.
    #[inline]
    pub fn from_center_half_extents(center: Point2, half_x: f64, half_y: f64) -> Self {
        Self {
            min: Point2::new(center.x - half_x, center.y - half_y),
            max: Point2::new(center.x + half_x, center.y + half_y),
        }
    }

    /// This box grown to include `p`.
    #[inline]
    pub fn including(self, p: Point2) -> Self {
        Self {
            min: Point2::new(self.min.x.min(p.x), self.min.y.min(p.y)),
            max: Point2::new(self.max.x.max(p.x), self.max.y.max(p.y)),
        }
    }

    /// The smallest box holding both boxes.
    #[inline]
    pub fn union(self, other: Aabb) -> Self {
        self.including(other.min).including(other.max)
    }

    /// This box grown by `margin_m` on every side.
    #[inline]
    pub fn inflated(self, margin_m: f64) -> Self {
        Self {
            min: Point2::new(self.min.x - margin_m, self.min.y - margin_m),
            max: Point2::new(self.max.x + margin_m, self.max.y + margin_m),
        }
    }

    /// The boxes overlap (closed boxes: touching counts).
    #[inline]
    pub fn intersects(&self, other: &Aabb) -> bool {
        self.min.x <= other.max.x
            && other.min.x <= self.max.x
            && self.min.y <= other.max.y
            && other.min.y <= self.max.y
    }

    /// `p` lies in the closed box.
    #[inline]
    pub fn contains(&self, p: Point2) -> bool {
        (self.min.x..=self.max.x).contains(&p.x) && (self.min.y..=self.max.y).contains(&p.y)
    }

    /// Width and height, metres.
    #[inline]
    pub fn size(&self) -> Vec2 {
        self.max - self.min
    }
}

#[cfg(test)]
mod tests {
    use core::f64::consts::{PI, TAU};

    use super::*;

    #[test]
    fn arc_from_pose_starts_at_pose_with_its_heading() {
        let start = Pose2::new(1.0, 2.0, 0.3);
        for left in [true, false] {
            let arc = Arc::from_pose(start, 5.0, left, 7.0);
            assert!(arc.start_point().distance(start.position) < 1e-12);
            assert!((arc.heading_at(0.0) - 0.3).abs() < 1e-12);
            assert!((arc.length_m() - 7.0).abs() < 1e-12);
            assert_eq!(arc.is_counter_clockwise(), left);
        }
    }

    #[test]
    fn split_pieces_add_up() {
        let arc = Arc::new(Point2::new(0.0, 0.0), 2.0, 0.5, -4.0);
        let (a, b) = arc.split_at(3.0);
        assert!((a.length_m() - 3.0).abs() < 1e-12);
        assert!((a.length_m() + b.length_m() - arc.length_m()).abs() < 1e-12);
        assert!(a.end_point().distance(b.start_point()) < 1e-12);
    }

    #[test]
    fn arc_aabb_holds_dense_samples() {
        for (start, sweep) in [(0.1, 2.0), (-1.0, -5.0), (3.0, PI), (0.0, TAU), (2.0, 0.1)] {
            let arc = Arc::new(Point2::new(3.0, -1.0), 2.0, start, sweep);
            let bb = arc.aabb().inflated(1e-12);
            for i in 0..=1000 {
                let p = arc.point_at(arc.length_m() * i as f64 / 1000.0);
                assert!(bb.contains(p), "{p:?} outside {bb:?}");
            }
        }
    }
}
