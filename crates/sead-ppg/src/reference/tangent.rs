//! The tangent geometry of the reference search: the common tangents of two discs, the
//! turning direction a tangent point imposes, and the two cheap tests that rule out an
//! obstacle before its tangents are generated (outside a corner's turned cones; the circle
//! inside a threat that hides what lies behind it).

use sead_geom::{Point2, Vec2};

use super::surrogate::Disc;

/// Turning directions, as bits: an arrival or departure counter-clockwise, clockwise, or
/// (start, goal, a degenerate zero-length tangent) either.
pub(super) const CCW: u8 = 1;
pub(super) const CW: u8 = 2;
pub(super) const EITHER: u8 = CCW | CW;

/// The common tangents of discs `a` and `b`: calls `f(n, s_b)` for the unit normal `n` of
/// each line with `a` on its positive side (tangent point `ca - ra n`) and `b` on side
/// `s_b` (tangent point `cb - s_b rb n`). Lines are not repeated when a radius is zero.
#[inline]
pub(crate) fn common_tangents(a: &Disc, b: &Disc, mut f: impl FnMut(Vec2, f64)) {
    let d = b.center - a.center;
    let len = d.length();
    if len.is_nan() || len <= 0.0 {
        return;
    }
    let e = d * (1.0 / len);
    let sides: &[f64] = if b.radius_m > 0.0 && a.radius_m > 0.0 {
        &[1.0, -1.0]
    } else {
        &[1.0]
    };
    let branches: &[f64] = if a.radius_m == 0.0 && b.radius_m == 0.0 {
        &[1.0]
    } else {
        &[1.0, -1.0]
    };
    for &s_b in sides {
        let c1 = (s_b * b.radius_m - a.radius_m) / len;
        if c1.is_nan() || c1.abs() > 1.0 {
            continue;
        }
        let s1 = (1.0 - c1 * c1).max(0.0).sqrt();
        for &branch in branches {
            f(e * c1 + e.perp() * (branch * s1), s_b);
        }
    }
}

/// The turning direction of a path along `t` at a tangent point of outward normal `n` on
/// a disc of radius `radius_m`: counter-clockwise when `t` is `n` turned left. `t` is
/// perpendicular to `n` up to rounding, so the cross product is `+-|t|`; a point disc or a
/// zero-length tangent turns either way.
#[inline]
pub(super) fn turn_of(n: Vec2, t: Vec2, radius_m: f64) -> u8 {
    let len2 = t.length_squared();
    let c = n.cross(t);
    if radius_m <= 0.0 || len2.is_nan() || len2 <= 1e-18 || c * c < 0.25 * len2 {
        EITHER
    } else if c > 0.0 {
        CCW
    } else {
        CW
    }
}

/// Whether a circle of radius `reach_m` about `x` comes within reach of the wedge of
/// directions from `u1` counter-clockwise to `u2` (unit vectors, at most pi apart).
#[inline]
fn near_wedge(x: Vec2, u1: Vec2, u2: Vec2, reach_m: f64) -> bool {
    if u1.cross(x) >= 0.0 && x.cross(u2) >= 0.0 {
        return true;
    }
    let to_ray = |u: Vec2| {
        if u.dot(x) >= 0.0 {
            u.cross(x).abs()
        } else {
            x.length_squared().sqrt()
        }
    };
    to_ray(u1).min(to_ray(u2)) < reach_m
}

/// The turning directions in which no tangent from the corner disc `a` can reach an
/// obstacle bounded by the circle `offset` (from `a`'s centre) and `radius_m`: a
/// tangent departs perpendicular to a normal of `a`'s cone, turned left
/// (counter-clockwise) or right (clockwise), from within `a`'s radius of its centre, so
/// its far end lies within that radius of the cone turned by a right angle.
#[inline]
pub(super) fn outside_cone_turns(a: &Disc, offset: Vec2, radius_m: f64) -> u8 {
    let (n1, n2) = (a.cone_first, a.cone_last);
    if a.is_full() || n1.length_squared() < 0.25 || n2.length_squared() < 0.25 {
        return 0;
    }
    let reach = radius_m + a.radius_m + 1e-6 + 1e-9 * offset.length_squared().sqrt();
    let mut out = 0;
    if !near_wedge(offset, n1.perp(), n2.perp(), reach) {
        out |= CCW;
    }
    if !near_wedge(offset, -n1.perp(), -n2.perp(), reach) {
        out |= CW;
    }
    out
}

/// The circle inside the threat of an obstacle with discs `own` (node radius `slack_m`
/// above the region's): a circle threat itself, a polygon's largest circle about
/// `center` (apothem plus margin); shrunk a little for rounding, 0 when nothing is left.
pub(super) fn occluder_radius_m(own: &[Disc], polygon: bool, center: Point2, slack_m: f64) -> f64 {
    let Some(first) = own.first() else {
        return 0.0;
    };
    let margin = first.radius_m - slack_m;
    let inner = if polygon {
        let mut apothem = f64::INFINITY;
        for (i, d) in own.iter().enumerate() {
            let e = own[(i + 1) % own.len()].center - d.center;
            let len = e.length();
            if len > 0.0 {
                apothem = apothem.min(e.cross(center - d.center) / len);
            }
        }
        apothem + margin
    } else {
        margin
    };
    (inner * (1.0 - 1e-9) - 1e-6).max(0.0)
}
