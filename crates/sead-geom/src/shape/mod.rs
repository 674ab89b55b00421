//! Private runtime shapes and the numerical helpers shared by their queries.
//!
//! Every shape answers the same local questions (point clearance, segment chord, arc
//! bounds); [`crate::Threat`] dispatches to them with one `match` on a small enum.

pub(crate) mod arcs;
pub(crate) mod circle;
pub(crate) mod ellipse;
pub(crate) mod poly_arc;
pub(crate) mod polygon;

use crate::{Point2, Segment, Vec2};

/// The smallest positive normal `f64`, used as "just below zero" when a predicate and a
/// rounded distance disagree about the sign at the boundary.
pub(crate) const TINY: f64 = f64::MIN_POSITIVE;

/// `value` with its sign forced to agree with `inside` (negative inside, >= 0 outside).
///
/// The magnitude is only changed when the two disagree, which happens within a few
/// units in the last place of the boundary. NaN (from non-finite input) stays NaN.
#[inline(always)]
pub(crate) fn fix_sign(value: f64, inside: bool) -> f64 {
    if value.is_nan() {
        value
    } else if inside {
        if value < 0.0 { value } else { -TINY }
    } else if value >= 0.0 {
        value
    } else {
        0.0
    }
}

/// `value` (an exposure, metres) made to agree with `intersects` for a primitive of
/// length `length_m > 0`: zero when it does not intersect, and when it does but the
/// computed length rounded to zero, the resolution of the length (the true exposure is
/// below it).
#[inline(always)]
pub(crate) fn fix_exposure(value: f64, intersects: bool, length_m: f64) -> f64 {
    if !intersects {
        0.0
    } else if value > 0.0 {
        value
    } else {
        (length_m * f64::EPSILON).max(TINY)
    }
}

/// The segment with its end points in lexicographic order, so that a segment and its
/// reverse take the same rounding in every query.
#[inline(always)]
pub(crate) fn canonical(seg: &Segment) -> Segment {
    let (s, e) = (seg.start, seg.end);
    if (e.x < s.x) | ((e.x == s.x) & (e.y < s.y)) {
        Segment::new(e, s)
    } else {
        *seg
    }
}

/// Squared distance from `p` to the segment `a`-`b` and the closest point.
#[inline]
pub(crate) fn point_segment_closest(p: Point2, a: Point2, b: Point2) -> (f64, Point2) {
    let d = b - a;
    let f = p - a;
    let dd = d.length_squared();
    let t = if dd > 0.0 {
        (f.dot(d) / dd).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = a + d * t;
    ((p - q).length_squared(), q)
}

/// Squared distance from `p` to the segment `a`-`b`.
#[inline]
pub(crate) fn point_segment_dist2(p: Point2, a: Point2, b: Point2) -> f64 {
    point_segment_closest(p, a, b).0
}

/// The open parameter interval `(t_lo, t_hi)` of the line `s + t d` inside the open disc of
/// squared radius `r2` centred at `c`, or `None` when the line misses it or is tangent.
#[inline]
pub(crate) fn line_disc_chord(s: Point2, d: Vec2, c: Point2, r2: f64) -> Option<(f64, f64)> {
    let f = s - c;
    let a = d.length_squared();
    if a <= 0.0 {
        return None;
    }
    let b = f.dot(d);
    let cc = f.length_squared() - r2;
    let disc = b * b - a * cc;
    if disc.is_nan() || disc <= 0.0 {
        return None;
    }
    // Numerically stable roots.
    let q = -(b + b.signum() * disc.sqrt());
    let (t1, t2) = if q != 0.0 {
        (q / a, cc / q)
    } else {
        (0.0, 0.0)
    };
    let (lo, hi) = if t1 <= t2 { (t1, t2) } else { (t2, t1) };
    (lo < hi).then_some((lo, hi))
}

/// The closed segment `s`-`e` meets the open disc of squared radius `r2` at `c`.
///
/// Division-free and branch-free (random hit/miss patterns cost no mispredictions): the
/// start or end is inside, or the perpendicular foot lies strictly between them
/// (`f . d < 0 < g . d`) and is inside (`(f x g)^2 < r2 |d|^2`, the squared distance of the
/// line without the cancellation of `|f|^2 - (f . d)^2 / |d|^2`). Exactly symmetric in
/// `s` and `e`: swapping them negates `d` and `f x g` without rounding.
#[inline(always)]
pub(crate) fn segment_hits_disc(s: Point2, e: Point2, c: Point2, r2: f64) -> bool {
    let (fx, fy) = (s.x - c.x, s.y - c.y);
    let (gx, gy) = (e.x - c.x, e.y - c.y);
    let (dx, dy) = (e.x - s.x, e.y - s.y);
    let ff = fx * fx + fy * fy;
    let gg = gx * gx + gy * gy;
    let a = dx * dx + dy * dy;
    let fd = fx * dx + fy * dy;
    let gd = gx * dx + gy * dy;
    let cross = fx * gy - fy * gx;
    (ff < r2) | (gg < r2) | ((fd < 0.0) & (gd > 0.0) & (cross * cross < r2 * a))
}

/// The closed segment `mid - half`..`mid + half` meets the open unit disc at the origin
/// (`.0`) and the open disc of squared radius `r2_out >= 1` (`.1`).
///
/// The segment as its midpoint and half extent: three dot products and a cross product
/// instead of the six of [`segment_hits_disc`], and both radii from the same products,
/// without a branch. With `C = |mid|^2`, `A = |half|^2`, `B = mid . half`: the nearer end
/// has squared norm `C + A - 2 |B|`, and the foot of the origin lies strictly inside when
/// `|B| < A`, at squared distance `(mid x half)^2 / A`. Exactly symmetric in the ends:
/// swapping them negates `half` (and `B` and the cross product) without rounding, which
/// leaves every comparison the same. The nearer end's norm carries a rounding of a few
/// ulps of `C + A`, the segment's own extent in the unit frame.
#[inline(always)]
pub(crate) fn segment_hits_unit_discs(mid: Vec2, half: Vec2, r2_out: f64) -> (bool, bool) {
    let c = mid.x * mid.x + mid.y * mid.y;
    let a = half.x * half.x + half.y * half.y;
    let b = (mid.x * half.x + mid.y * half.y).abs();
    let cross = mid.x * half.y - mid.y * half.x;
    let cross2 = cross * cross;
    let near = c + a - (b + b);
    let foot = b < a;
    (
        (near < 1.0) | (foot & (cross2 < a)),
        (near < r2_out) | (foot & (cross2 < r2_out * a)),
    )
}

/// Length of the parameter interval `(lo, hi)` inside `[0, 1]`.
#[inline]
pub(crate) fn clipped_unit_length(lo: f64, hi: f64) -> f64 {
    (hi.min(1.0) - lo.max(0.0)).max(0.0)
}

/// Root of `f(t) = 0` in `[lo, hi]` given `f(lo) = f_lo` and `f(hi) = f_hi` of opposite
/// signs (Illinois variant of regula falsi, with bisection as a fallback). Converges to a
/// bracket of a few ulps.
pub(crate) fn bracketed_root(
    f: impl Fn(f64) -> f64,
    mut lo: f64,
    mut hi: f64,
    mut f_lo: f64,
    mut f_hi: f64,
) -> f64 {
    if f_lo == 0.0 {
        return lo;
    }
    if f_hi == 0.0 {
        return hi;
    }
    let mut side = 0i8;
    for iter in 0..200 {
        let width = hi - lo;
        if width <= 4.0 * f64::EPSILON * lo.abs().max(hi.abs()) || width <= 0.0 {
            break;
        }
        // Every 8th step bisect, to bound the worst case.
        let mut t = if iter % 8 == 7 {
            0.5 * (lo + hi)
        } else {
            (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        };
        if !(t > lo && t < hi) {
            t = 0.5 * (lo + hi);
            if !(t > lo && t < hi) {
                break;
            }
        }
        let ft = f(t);
        if ft == 0.0 {
            return t;
        }
        if (ft < 0.0) == (f_lo < 0.0) {
            lo = t;
            f_lo = ft;
            if side == -1 {
                f_hi *= 0.5;
            }
            side = -1;
        } else {
            hi = t;
            f_hi = ft;
            if side == 1 {
                f_lo *= 0.5;
            }
            side = 1;
        }
    }
    if f_lo.abs() <= f_hi.abs() { lo } else { hi }
}

/// Minimum of a convex function on `[lo, hi]` by golden-section search, until the bracket
/// is `tol` wide (or a few ulps). Returns `(t, f(t))`, the best of the sampled points (ends
/// included); for a 1-Lipschitz function of `t` scaled by `len`, the value is within
/// `tol * len` of the minimum.
pub(crate) fn convex_min(f: impl Fn(f64) -> f64, lo: f64, hi: f64, tol: f64) -> (f64, f64) {
    const INV_PHI: f64 = 0.618_033_988_749_894_8;
    let mut best = (lo, f(lo));
    let f_hi = f(hi);
    if f_hi < best.1 {
        best = (hi, f_hi);
    }
    if !(hi > lo) {
        return best;
    }
    let (mut a, mut b) = (lo, hi);
    let mut x1 = b - INV_PHI * (b - a);
    let mut x2 = a + INV_PHI * (b - a);
    let mut f1 = f(x1);
    let mut f2 = f(x2);
    for _ in 0..120 {
        if f1 < best.1 {
            best = (x1, f1);
        }
        if f2 < best.1 {
            best = (x2, f2);
        }
        if b - a <= tol || b - a <= 4.0 * f64::EPSILON * a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
        {
            break;
        }
        if f1 <= f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - INV_PHI * (b - a);
            f1 = f(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + INV_PHI * (b - a);
            f2 = f(x2);
        }
    }
    best
}
