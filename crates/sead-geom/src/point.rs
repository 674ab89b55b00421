//! Points, vectors and poses in the world frame (metres, radians counter-clockwise from +x):
//! [`Point2`] and [`Vec2`] are newtypes over `glam::DVec2` (the design is on [`Point2`]).

use core::fmt;
use core::ops::{Add, AddAssign, Deref, DerefMut, Div, Mul, Neg, Sub, SubAssign};

use glam::DVec2;
use serde::{Deserialize, Serialize};

/// A location in the world frame, in metres.
///
/// [`Point2`] and [`Vec2`] are thin `#[repr(transparent)]` newtypes over [`glam::DVec2`]:
/// glam does the arithmetic, and the two types keep the affine distinction, which earns
/// its place by catching mistakes at compile time. A point is a location, a vector a
/// displacement: `point - point = vector`, `point + vector = point`, `vector * f64 =
/// vector`; there is no `point + point` and no `point * f64` (both depend on where the
/// origin is). Convert either way with `From`/`Into` or [`Point2::as_dvec2`] /
/// [`Vec2::as_dvec2`] (parry2d-f64's `math::Vector` is the same `DVec2`), and read or
/// write `.x` (east) and `.y` (north) as fields, through `Deref` to the inner `DVec2`
/// (which also lends glam's other methods; they return glam values, not points).
///
/// Where glam computes a quantity differently from the formula this crate has always used,
/// the crate's formula is kept, so that every result stays bit-identical: lengths and
/// distances are `hypot(x, y)` (glam: `sqrt(x * x + y * y)`), [`Vec2::normalized`]
/// divides by that length (glam multiplies by a reciprocal square root), [`Point2::lerp`]
/// is `a + (b - a) * t` (glam's `lerp`: `a * (1 - t) + b * t`) and [`Point2::midpoint`]
/// is `lerp(0.5)` (glam: `(a + b) * 0.5`). The serde form is the struct `{ x, y }` as
/// before (glam's own is a sequence `[x, y]`), and so is the `Debug` form.
///
/// ```
/// use sead_geom::{glam::DVec2, Point2, Vec2};
/// let a = Point2::new(0.0, 0.0);
/// let mut b = Point2::new(3.0, 4.0);
/// assert_eq!(a.distance(b), 5.0);
/// assert_eq!(b - a, Vec2::new(3.0, 4.0));
/// b.y = 5.0;
/// let v: DVec2 = b.into();
/// assert_eq!(v, DVec2::new(3.0, 5.0));
/// assert_eq!(Point2::from(v), b);
/// ```
#[derive(Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(from = "PointRepr", into = "PointRepr")]
#[repr(transparent)]
pub struct Point2(DVec2);

/// A displacement in the world frame, in metres (or a direction when unit length).
///
/// A newtype over [`glam::DVec2`], as [`Point2`] (whose docs give the design): `.x` / `.y`
/// read and write like fields.
///
/// ```
/// use sead_geom::{glam::DVec2, Vec2};
/// let v = Vec2::new(3.0, 4.0);
/// assert_eq!(v.length(), 5.0);
/// assert_eq!(v.perp(), Vec2::new(-4.0, 3.0));
/// assert_eq!(v.as_dvec2().perp_dot(DVec2::X), v.cross(Vec2::new(1.0, 0.0)));
/// ```
#[derive(Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(from = "VecRepr", into = "VecRepr")]
#[repr(transparent)]
pub struct Vec2(DVec2);

/// A position and a heading: where a UAV is and where it flies.
///
/// The heading is in radians, counter-clockwise from +x (east), not normalised.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Pose2 {
    /// Position in the world frame, metres.
    pub position: Point2,
    /// Heading, radians counter-clockwise from +x.
    pub heading_rad: f64,
}

impl Point2 {
    /// The origin of the world frame.
    pub const ORIGIN: Point2 = Point2(DVec2::ZERO);

    /// A point from its coordinates in metres.
    #[inline]
    pub const fn new(x: f64, y: f64) -> Self {
        Self(DVec2::new(x, y))
    }

    /// The coordinates as a glam vector (the displacement from the origin), metres.
    #[inline]
    pub const fn as_dvec2(self) -> DVec2 {
        self.0
    }

    /// Euclidean distance to `other`, metres (`hypot`, see [`Point2`]).
    #[inline]
    pub fn distance(self, other: Point2) -> f64 {
        (other - self).length()
    }

    /// Squared Euclidean distance to `other`, square metres.
    #[inline]
    pub fn distance_squared(self, other: Point2) -> f64 {
        self.0.distance_squared(other.0)
    }

    /// The displacement from the origin to this point.
    #[inline]
    pub const fn to_vec(self) -> Vec2 {
        Vec2(self.0)
    }

    /// Linear interpolation: `self` at `t = 0`, `other` at `t = 1` (`self + (other - self) *
    /// t`, exact at both ends).
    #[inline]
    pub fn lerp(self, other: Point2, t: f64) -> Point2 {
        self + (other - self) * t
    }

    /// Midpoint of `self` and `other` (`lerp` at one half).
    #[inline]
    pub fn midpoint(self, other: Point2) -> Point2 {
        self.lerp(other, 0.5)
    }

    /// Both coordinates are finite (neither NaN nor infinite).
    #[inline]
    pub fn is_finite(self) -> bool {
        self.0.is_finite()
    }

    /// The coordinates as an array `[x, y]`, metres.
    #[inline]
    pub const fn to_array(self) -> [f64; 2] {
        [self.0.x, self.0.y]
    }
}

impl Vec2 {
    /// The zero displacement.
    pub const ZERO: Vec2 = Vec2(DVec2::ZERO);

    /// A vector from its components.
    #[inline]
    pub const fn new(x: f64, y: f64) -> Self {
        Self(DVec2::new(x, y))
    }

    /// The components as a glam vector.
    #[inline]
    pub const fn as_dvec2(self) -> DVec2 {
        self.0
    }

    /// The unit vector at `angle_rad` counter-clockwise from +x: `(cos, sin)`.
    #[inline]
    pub fn from_angle(angle_rad: f64) -> Self {
        Self(DVec2::from_angle(angle_rad))
    }

    /// Euclidean length, `hypot(x, y)` (see [`Point2`]).
    #[inline]
    pub fn length(self) -> f64 {
        self.0.x.hypot(self.0.y)
    }

    /// Squared Euclidean length.
    #[inline]
    pub fn length_squared(self) -> f64 {
        self.0.length_squared()
    }

    /// Dot product.
    #[inline]
    pub fn dot(self, other: Vec2) -> f64 {
        self.0.dot(other.0)
    }

    /// The z component of the 3-D cross product (`self.x * other.y - self.y * other.x`, glam's
    /// `perp_dot`): positive when `other` is counter-clockwise of `self`.
    #[inline]
    pub fn cross(self, other: Vec2) -> f64 {
        self.0.perp_dot(other.0)
    }

    /// This vector rotated by +90 degrees (counter-clockwise).
    #[inline]
    pub fn perp(self) -> Vec2 {
        Self(self.0.perp())
    }

    /// This vector rotated by `angle_rad` counter-clockwise.
    #[inline]
    pub fn rotate(self, angle_rad: f64) -> Vec2 {
        Self(DVec2::from_angle(angle_rad).rotate(self.0))
    }

    /// The angle of this vector, radians in (-pi, pi], counter-clockwise from +x
    /// (`atan2(y, x)`; 0 for the zero vector).
    #[inline]
    pub fn angle(self) -> f64 {
        self.0.to_angle()
    }

    /// This vector scaled to unit length (divided by [`Vec2::length`]), or `None` when its
    /// length is zero or not finite.
    #[inline]
    pub fn normalized(self) -> Option<Vec2> {
        let len = self.length();
        (len > 0.0 && len.is_finite()).then(|| self / len)
    }

    /// Both components are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.0.is_finite()
    }
}

impl Pose2 {
    /// A pose from its position in metres and its heading in radians.
    #[inline]
    pub const fn new(x: f64, y: f64, heading_rad: f64) -> Self {
        Self {
            position: Point2::new(x, y),
            heading_rad,
        }
    }

    /// A pose at `position` with `heading_rad`.
    #[inline]
    pub const fn at(position: Point2, heading_rad: f64) -> Self {
        Self {
            position,
            heading_rad,
        }
    }

    /// Unit vector along the heading.
    #[inline]
    pub fn direction(self) -> Vec2 {
        Vec2::from_angle(self.heading_rad)
    }

    /// Position and heading are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.position.is_finite() && self.heading_rad.is_finite()
    }
}

/// The glue shared by the two newtypes: `Deref`/`DerefMut` to the `DVec2` (for `.x`/`.y`),
/// `From` both ways, `Debug` and serde as the former plain struct `$name { x, y }`.
macro_rules! dvec2_newtype {
    ($t:ident, $repr:ident, $name:literal) => {
        /// `.x` and `.y` (and glam's other methods, which give glam values).
        impl Deref for $t {
            type Target = DVec2;
            #[inline]
            fn deref(&self) -> &DVec2 {
                &self.0
            }
        }

        /// Writing `.x` and `.y`.
        impl DerefMut for $t {
            #[inline]
            fn deref_mut(&mut self) -> &mut DVec2 {
                &mut self.0
            }
        }

        impl From<DVec2> for $t {
            #[inline]
            fn from(v: DVec2) -> Self {
                Self(v)
            }
        }

        impl From<$t> for DVec2 {
            #[inline]
            fn from(v: $t) -> Self {
                v.0
            }
        }

        /// As the plain struct it used to be: `Name { x: 3.0, y: 4.0 }`.
        impl fmt::Debug for $t {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.debug_struct($name)
                    .field("x", &self.0.x)
                    .field("y", &self.0.y)
                    .finish()
            }
        }

        /// The serde form: the struct `{ x, y }` under the type's name, exactly what
        /// `#[derive(Serialize, Deserialize)]` on the former plain struct produced in every
        /// format (in JSON a map `{"x": .., "y": ..}`; a sequence `[x, y]` also reads).
        #[derive(Serialize, Deserialize)]
        #[serde(rename = $name)]
        struct $repr {
            x: f64,
            y: f64,
        }

        impl From<$repr> for $t {
            fn from(r: $repr) -> Self {
                Self(DVec2::new(r.x, r.y))
            }
        }

        impl From<$t> for $repr {
            fn from(v: $t) -> Self {
                $repr { x: v.0.x, y: v.0.y }
            }
        }
    };
}

dvec2_newtype!(Point2, PointRepr, "Point2");
dvec2_newtype!(Vec2, VecRepr, "Vec2");

impl From<[f64; 2]> for Point2 {
    #[inline]
    fn from([x, y]: [f64; 2]) -> Self {
        Point2::new(x, y)
    }
}

impl From<(f64, f64)> for Point2 {
    #[inline]
    fn from((x, y): (f64, f64)) -> Self {
        Point2::new(x, y)
    }
}

/// `impl $op<$rhs> for $lhs` with output `$out`, one glam operation on the inner vectors
/// (`.0`; a bare `f64` is passed as is).
macro_rules! glam_op {
    ($op:ident, $f:ident, $lhs:ty, $rhs:ty => $out:ident, $l:ident, $r:ident, $e:expr) => {
        impl $op<$rhs> for $lhs {
            type Output = $out;
            #[inline]
            fn $f(self, rhs: $rhs) -> $out {
                let ($l, $r) = (self, rhs);
                $out($e)
            }
        }
    };
}

// The affine rules: vectors add, subtract, negate and scale; points differ by a vector and
// move by one.
glam_op!(Add, add, Vec2, Vec2 => Vec2, a, b, a.0 + b.0);
glam_op!(Sub, sub, Vec2, Vec2 => Vec2, a, b, a.0 - b.0);
glam_op!(Mul, mul, Vec2, f64 => Vec2, v, k, v.0 * k);
glam_op!(Mul, mul, f64, Vec2 => Vec2, k, v, k * v.0);
glam_op!(Div, div, Vec2, f64 => Vec2, v, k, v.0 / k);
glam_op!(Sub, sub, Point2, Point2 => Vec2, p, q, p.0 - q.0);
glam_op!(Add, add, Point2, Vec2 => Point2, p, v, p.0 + v.0);
glam_op!(Sub, sub, Point2, Vec2 => Point2, p, v, p.0 - v.0);

impl Neg for Vec2 {
    type Output = Vec2;
    #[inline]
    fn neg(self) -> Vec2 {
        Self(-self.0)
    }
}

impl AddAssign for Vec2 {
    #[inline]
    fn add_assign(&mut self, o: Vec2) {
        self.0 += o.0;
    }
}

impl SubAssign for Vec2 {
    #[inline]
    fn sub_assign(&mut self, o: Vec2) {
        self.0 -= o.0;
    }
}

impl AddAssign<Vec2> for Point2 {
    #[inline]
    fn add_assign(&mut self, v: Vec2) {
        self.0 += v.0;
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    #[test]
    fn perp_is_counter_clockwise() {
        let v = Vec2::new(1.0, 0.0).perp();
        assert_eq!(v, Vec2::new(0.0, 1.0));
        assert!(Vec2::new(1.0, 0.0).cross(v) > 0.0);
    }

    #[test]
    fn rotate_quarter_turn_matches_perp() {
        let v = Vec2::new(2.0, -1.0);
        let r = v.rotate(core::f64::consts::FRAC_PI_2);
        assert!((r - v.perp()).length() < 1e-15);
    }

    #[test]
    fn normalized_rejects_zero() {
        assert!(Vec2::ZERO.normalized().is_none());
        assert_eq!(Vec2::new(0.0, 2.0).normalized(), Some(Vec2::new(0.0, 1.0)));
    }

    #[test]
    fn fields_read_and_write_through_the_glam_vector() {
        let mut p = Point2::new(1.0, 2.0);
        p.x += 1.0;
        p.y = -3.0;
        assert_eq!((p.x, p.y), (2.0, -3.0));
        let mut v = Vec2::new(0.5, 0.25);
        v.y *= 4.0;
        assert_eq!(v.to_array(), [0.5, 1.0]);
        assert_eq!(
            core::mem::size_of::<Point2>(),
            core::mem::size_of::<DVec2>()
        );
        assert_eq!(core::mem::size_of::<Vec2>(), core::mem::size_of::<DVec2>());
    }

    #[test]
    fn glam_and_parry_values_convert_both_ways() {
        // parry2d-f64's vector is glam's DVec2 itself: this only compiles while it is.
        let parry: parry2d_f64::math::Vector = DVec2::new(3.0, -4.0);
        let p = Point2::from(parry);
        let v: Vec2 = parry.into();
        assert_eq!(p.to_array(), [3.0, -4.0]);
        assert_eq!(v.length(), 5.0);
        let back: parry2d_f64::math::Vector = p.into();
        assert_eq!(back, parry);
        assert_eq!(DVec2::from(v), parry);
        assert_eq!(p.as_dvec2(), v.as_dvec2());
        assert_eq!(p.to_vec(), v);
    }

    #[test]
    fn serde_form_is_the_former_plain_struct() {
        let p = Point2::new(1.5, -2.0);
        let v = Vec2::new(0.0, 3.25);
        let pose = Pose2::at(p, 0.5);
        assert_eq!(serde_json::to_string(&p).unwrap(), r#"{"x":1.5,"y":-2.0}"#);
        assert_eq!(serde_json::to_string(&v).unwrap(), r#"{"x":0.0,"y":3.25}"#);
        assert_eq!(
            serde_json::to_string(&pose).unwrap(),
            r#"{"position":{"x":1.5,"y":-2.0},"heading_rad":0.5}"#
        );
        assert_eq!(
            serde_json::from_str::<Point2>(r#"{"y":-2.0,"x":1.5}"#).unwrap(),
            p
        );
        assert_eq!(serde_json::from_str::<Point2>("[1.5,-2.0]").unwrap(), p);
        assert_eq!(
            serde_json::from_str::<Vec2>(r#"{"x":0.0,"y":3.25}"#).unwrap(),
            v
        );
        assert_eq!(
            serde_json::from_str::<Pose2>(&serde_json::to_string(&pose).unwrap()).unwrap(),
            pose
        );
        assert!(serde_json::from_str::<Point2>(r#"{"x":1.5}"#).is_err());
    }

    #[test]
    fn debug_form_is_the_former_plain_struct() {
        assert_eq!(
            format!("{:?}", Pose2::new(1.0, -2.0, 0.5)),
            "Pose2 { position: Point2 { x: 1.0, y: -2.0 }, heading_rad: 0.5 }"
        );
        assert_eq!(
            format!("{:?}", Vec2::new(0.0, 3.0)),
            "Vec2 { x: 0.0, y: 3.0 }"
        );
    }

    /// Equal bits, or both NaN (a NaN's payload may depend on operand order).
    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    fn same2(a: impl Into<DVec2>, (x, y): (f64, f64)) -> bool {
        let a = a.into();
        same(a.x, x) && same(a.y, y)
    }

    /// Mostly ordinary numbers, sometimes any `f64` (NaN, infinities, subnormals, huge).
    fn num() -> impl Strategy<Value = f64> {
        prop_oneof![8 => -1e5..1e5f64, 1 => any::<f64>()]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2048))]

        /// Every method and operator gives the bits the former hand-written formulas gave.
        #[test]
        fn glam_gives_the_former_formulas_bit_for_bit(
            (x, y, ox, oy) in (num(), num(), num(), num()),
            k in num(),
            angle in prop_oneof![-10.0..10.0f64, num()],
        ) {
            let (p, q) = (Point2::new(x, y), Point2::new(ox, oy));
            let (v, w) = (Vec2::new(x, y), Vec2::new(ox, oy));
            let (s, c) = angle.sin_cos();
            prop_assert!(same(v.length(), x.hypot(y)));
            prop_assert!(same(v.length_squared(), x * x + y * y));
            prop_assert!(same(v.dot(w), x * ox + y * oy));
            prop_assert!(same(v.cross(w), x * oy - y * ox));
            prop_assert!(same2(v.perp(), (-y, x)));
            prop_assert!(same2(v.rotate(angle), (c * x - s * y, s * x + c * y)));
            prop_assert!(same2(Vec2::from_angle(angle), (c, s)));
            prop_assert!(same(v.angle(), y.atan2(x)));
            let len = x.hypot(y);
            match v.normalized() {
                Some(n) => prop_assert!(same2(n, (x / len, y / len))),
                None => prop_assert!(!(len > 0.0 && len.is_finite())),
            }
            prop_assert_eq!(v.is_finite(), x.is_finite() && y.is_finite());
            prop_assert_eq!(p.is_finite(), x.is_finite() && y.is_finite());
            let (dx, dy) = (ox - x, oy - y);
            prop_assert!(same(p.distance(q), dx.hypot(dy)));
            prop_assert!(same(p.distance_squared(q), dx * dx + dy * dy));
            prop_assert!(same2(p.lerp(q, k), (x + dx * k, y + dy * k)));
            prop_assert!(same2(p.midpoint(q), (x + dx * 0.5, y + dy * 0.5)));
            prop_assert!(same2(v * k, (x * k, y * k)));
            prop_assert!(same2(k * v, (x * k, y * k)));
            prop_assert!(same2(v / k, (x / k, y / k)));
            prop_assert!(same2(v + w, (x + ox, y + oy)));
            prop_assert!(same2(v - w, (x - ox, y - oy)));
            prop_assert!(same2(-v, (-x, -y)));
            prop_assert!(same2(q - p, (dx, dy)));
            prop_assert!(same2(p + w, (x + ox, y + oy)));
            prop_assert!(same2(p - w, (x - ox, y - oy)));
            let (mut pa, mut va, mut vs) = (p, v, v);
            pa += w;
            va += w;
            vs -= w;
            prop_assert!(same2(pa, (x + ox, y + oy)));
            prop_assert!(same2(va, (x + ox, y + oy)));
            prop_assert!(same2(vs, (x - ox, y - oy)));
            prop_assert_eq!(p.to_array(), [x, y]);
        }
    }
}
