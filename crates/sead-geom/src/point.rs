//! Points, vectors and poses in the world frame (metres, radians counter-clockwise from +x).

use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

use serde::{Deserialize, Serialize};

/// A location in the world frame, in metres.
///
/// ```
/// use sead_geom::Point2;
/// let a = Point2::new(0.0, 0.0);
/// let b = Point2::new(3.0, 4.0);
/// assert_eq!(a.distance(b), 5.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Point2 {
    /// East coordinate, metres.
    pub x: f64,
    /// North coordinate, metres.
    pub y: f64,
}

/// A displacement in the world frame, in metres (or a direction when unit length).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Vec2 {
    /// East component, metres.
    pub x: f64,
    /// North component, metres.
    pub y: f64,
}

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
    pub const ORIGIN: Point2 = Point2 { x: 0.0, y: 0.0 };

    /// A point from its coordinates in metres.
    #[inline]
    pub const fn new(x: f64, y: f64) -> Self {
        Self { x, y }
    }

    /// Euclidean distance to `other`, metres.
    #[inline]
    pub fn distance(self, other: Point2) -> f64 {
        (other - self).length()
    }

    /// Squared Euclidean distance to `other`, square metres.
    #[inline]
    pub fn distance_squared(self, other: Point2) -> f64 {
        (other - self).length_squared()
    }

    /// The displacement from the origin to this point.
    #[inline]
    pub const fn to_vec(self) -> Vec2 {
        Vec2 {
            x: self.x,
            y: self.y,
        }
    }

    /// Linear interpolation: `self` at `t = 0`, `other` at `t = 1`.
    #[inline]
    pub fn lerp(self, other: Point2, t: f64) -> Point2 {
        self + (other - self) * t
    }

    /// Midpoint of `self` and `other`.
    #[inline]
    pub fn midpoint(self, other: Point2) -> Point2 {
        self.lerp(other, 0.5)
    }

    /// Both coordinates are finite (neither NaN nor infinite).
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }

    /// The coordinates as an array `[x, y]`, metres.
    #[inline]
    pub const fn to_array(self) -> [f64; 2] {
        [self.x, self.y]
    }
}

impl From<[f64; 2]> for Point2 {
    #[inline]
    fn from([x, y]: [f64; 2]) -> Self {
        Point2 { x, y }
    }
}

impl From<(f64, f64)> for Point2 {
    #[inline]
    fn from((x, y): (f64, f64)) -> Self {
        Point2 { x, y }
    }
}

impl Vec2 {
    /// The zero displacement.
    pub const ZERO: Vec2 = Vec2 { x: 0.0, y: 0.0 };

    /// A vector from its components.
    #[inline]
    pub const fn new(x: f64, y: f64) -> Self {
        Self { x, y }
    }

    /// The unit vector at `angle_rad` counter-clockwise from +x.
    #[inline]
    pub fn from_angle(angle_rad: f64) -> Self {
        let (s, c) = angle_rad.sin_cos();
        Self { x: c, y: s }
    }

    /// Euclidean length.
    #[inline]
    pub fn length(self) -> f64 {
        self.x.hypot(self.y)
    }

    /// Squared Euclidean length.
    #[inline]
    pub fn length_squared(self) -> f64 {
        self.x * self.x + self.y * self.y
    }

    /// Dot product.
    #[inline]
    pub fn dot(self, other: Vec2) -> f64 {
        self.x * other.x + self.y * other.y
    }

    /// The z component of the 3-D cross product (`self.x * other.y - self.y * other.x`):
    /// positive when `other` is counter-clockwise of `self`.
    #[inline]
    pub fn cross(self, other: Vec2) -> f64 {
        self.x * other.y - self.y * other.x
    }

    /// This vector rotated by +90 degrees (counter-clockwise).
    #[inline]
    pub fn perp(self) -> Vec2 {
        Vec2 {
            x: -self.y,
            y: self.x,
        }
    }

    /// This vector rotated by `angle_rad` counter-clockwise.
    #[inline]
    pub fn rotate(self, angle_rad: f64) -> Vec2 {
        let (s, c) = angle_rad.sin_cos();
        Vec2 {
            x: c * self.x - s * self.y,
            y: s * self.x + c * self.y,
        }
    }

    /// The angle of this vector, radians in (-pi, pi], counter-clockwise from +x
    /// (`atan2(y, x)`; 0 for the zero vector).
    #[inline]
    pub fn angle(self) -> f64 {
        self.y.atan2(self.x)
    }

    /// This vector scaled to unit length, or `None` when its length is zero or not finite.
    #[inline]
    pub fn normalized(self) -> Option<Vec2> {
        let len = self.length();
        (len > 0.0 && len.is_finite()).then(|| self / len)
    }

    /// Both components are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }
}

impl Pose2 {
    /// A pose from its position in metres and its heading in radians.
    #[inline]
    pub const fn new(x: f64, y: f64, heading_rad: f64) -> Self {
        Self {
            position: Point2 { x, y },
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

macro_rules! vec_ops {
    ($t:ty) => {
        impl Mul<f64> for $t {
            type Output = $t;
            #[inline]
            fn mul(self, k: f64) -> $t {
                Self {
                    x: self.x * k,
                    y: self.y * k,
                }
            }
        }
        impl Div<f64> for $t {
            type Output = $t;
            #[inline]
            fn div(self, k: f64) -> $t {
                Self {
                    x: self.x / k,
                    y: self.y / k,
                }
            }
        }
    };
}
vec_ops!(Vec2);

impl Mul<Vec2> for f64 {
    type Output = Vec2;
    #[inline]
    fn mul(self, v: Vec2) -> Vec2 {
        v * self
    }
}

impl Add for Vec2 {
    type Output = Vec2;
    #[inline]
    fn add(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x + o.x, self.y + o.y)
    }
}

impl Sub for Vec2 {
    type Output = Vec2;
    #[inline]
    fn sub(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x - o.x, self.y - o.y)
    }
}

impl AddAssign for Vec2 {
    #[inline]
    fn add_assign(&mut self, o: Vec2) {
        *self = *self + o;
    }
}

impl SubAssign for Vec2 {
    #[inline]
    fn sub_assign(&mut self, o: Vec2) {
        *self = *self - o;
    }
}

impl Neg for Vec2 {
    type Output = Vec2;
    #[inline]
    fn neg(self) -> Vec2 {
        Vec2::new(-self.x, -self.y)
    }
}

impl Sub for Point2 {
    type Output = Vec2;
    #[inline]
    fn sub(self, o: Point2) -> Vec2 {
        Vec2::new(self.x - o.x, self.y - o.y)
    }
}

impl Add<Vec2> for Point2 {
    type Output = Point2;
    #[inline]
    fn add(self, v: Vec2) -> Point2 {
        Point2::new(self.x + v.x, self.y + v.y)
    }
}

impl Sub<Vec2> for Point2 {
    type Output = Point2;
    #[inline]
    fn sub(self, v: Vec2) -> Point2 {
        Point2::new(self.x - v.x, self.y - v.y)
    }
}

impl AddAssign<Vec2> for Point2 {
    #[inline]
    fn add_assign(&mut self, v: Vec2) {
        *self = *self + v;
    }
}

#[cfg(test)]
mod tests {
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
}
