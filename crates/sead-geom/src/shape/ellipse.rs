//! Rotated ellipses, optionally inflated by a margin: the region is the exact offset
//! `{p : distance(p, ellipse) < margin}` (its boundary is the parallel curve, not an
//! ellipse).
//!
//! Points: the implicit function `(x/a)^2 + (y/b)^2 < 1` in the ellipse frame decides the
//! base ellipse; distances are Eberly's exact point-ellipse distance ("Distance from a Point
//! to an Ellipse, an Ellipsoid, or a Hyperellipsoid", 2013), whose one-dimensional root is
//! found by a bracketed Newton iteration (monotone from the left bracket end, bisection
//! fallback). Segment intersection, margin zero: the segment's midpoint and half extent
//! mapped once into the frame where the ellipse is the unit circle, and a branch-free disc
//! test. With a margin, the same test in the frame of an ellipse inside the region, against
//! two radii: inside it hits, outside its scaled copy (which holds the region) it misses,
//! and only the thin band between them (1 of the bench's 1 024 segments) runs the exact
//! distance. Segment distances and exposure: the distance to a convex set is convex along
//! a segment, so its minimum is found in closed form (the support point of the ellipse in
//! the line's normal direction, or an end point) and the chord of the offset region by two
//! bracketed roots on either side of it. Arcs: certified
//! subdivision ([`super::arcs`]) with the curvature bound `2 b / a^2 + 1 / R`.

use super::arcs::{ArcClearance, ArcGeom, ArcSample};
use super::{
    bracketed_root, clipped_unit_length, convex_min, fix_sign, line_disc_chord, segment_hits_disc,
    segment_hits_unit_discs,
};
use crate::{Point2, Segment, Vec2};

/// An ellipse in its own frame: `axis` is the major-axis direction.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Ellipse {
    center: Point2,
    axis: Vec2,
    /// Semi-major axis, metres.
    a: f64,
    /// Semi-minor axis, metres.
    b: f64,
    margin_m: f64,
    inv_a: f64,
    inv_b: f64,
    /// `(a / b)^2`.
    r0: f64,
    /// `r0 - 1 = (a - b)(a + b) / b^2`, without cancellation.
    r0m1: f64,
    /// Smallest radius of curvature, `b^2 / a`.
    rho_min: f64,
    /// The inflated region lies inside the ellipse scaled by `k = 1 + margin / b`;
    /// implicit value `k^2` (with a relative safety of 1e-9).
    outer_q: f64,
    /// Rows of the map world -> frame where the base ellipse is the unit circle.
    row_x: Vec2,
    row_y: Vec2,
    /// `2 center` and the rows halved: a segment's midpoint and half extent map as
    /// `(start + end - 2 center) / 2` and `(end - start) / 2` with the halving folded in.
    center2: Point2,
    half_row_x: Vec2,
    half_row_y: Vec2,
    /// Halved rows of the map world -> frame where the ellipse of semi-axes `a + m'`,
    /// `b + m'` is the unit circle, `m' = margin (1 - 1e-6)`: that ellipse's interior lies
    /// in the inflated region (see [`Self::inflated_segment_intersects`]), so a segment
    /// entering it intersects without the exact distance. The base rows when `m'` is zero.
    half_inner_row_x: Vec2,
    half_inner_row_y: Vec2,
    /// `margin_m > 0` (a byte test in the hot path instead of a float compare).
    inflated: bool,
    /// `K^2`: the inflated region lies inside that inner ellipse scaled by `K`
    /// ([`inflated_bound`]), so a segment that misses the scaled copy misses the region.
    inflated_q: f64,
}

/// A point classified against the (inflated) ellipse, in the ellipse frame.
#[derive(Clone, Copy, Debug)]
struct Classified {
    /// Signed distance to the base ellipse.
    sd: f64,
    /// Nearest point of the base ellipse (ellipse frame).
    near: Vec2,
    /// Inside the inflated region.
    inside: bool,
}

impl Ellipse {
    /// `a > b > 0`, `margin_m >= 0` (checked by the caller).
    pub(crate) fn new(center: Point2, azimuth_rad: f64, a: f64, b: f64, margin_m: f64) -> Self {
        let k = 1.0 + margin_m / b;
        let axis = Vec2::from_angle(azimuth_rad);
        let inner_m = (margin_m * (1.0 - 1e-6)).max(0.0);
        Self {
            center,
            axis,
            row_x: axis / a,
            row_y: axis.perp() / b,
            inflated: margin_m > 0.0,
            inflated_q: inflated_bound(a, b, margin_m, inner_m),
            center2: Point2::new(2.0 * center.x, 2.0 * center.y),
            half_row_x: axis / (2.0 * a),
            half_row_y: axis.perp() / (2.0 * b),
            half_inner_row_x: axis / (2.0 * (a + inner_m)),
            half_inner_row_y: axis.perp() / (2.0 * (b + inner_m)),
            a,
            b,
            margin_m,
            inv_a: 1.0 / a,
            inv_b: 1.0 / b,
            r0: (a / b) * (a / b),
            r0m1: (a - b) * (a + b) / (b * b),
            rho_min: b * b / a,
            outer_q: k * k * (1.0 + 1e-9),
        }
    }

    /// Half extents of the axis-aligned bounding box of the inflated region.
    pub(crate) fn half_extents(&self) -> (f64, f64) {
        let (c, s) = (self.axis.x, self.axis.y);
        let hx = ((self.a * c).powi(2) + (self.b * s).powi(2)).sqrt();
        let hy = ((self.a * s).powi(2) + (self.b * c).powi(2)).sqrt();
        (hx + self.margin_m, hy + self.margin_m)
    }

    #[inline(always)]
    fn local(&self, p: Point2) -> Vec2 {
        let v = p - self.center;
        Vec2::new(v.dot(self.axis), self.axis.cross(v))
    }

    #[inline(always)]
    fn local_dir(&self, d: Vec2) -> Vec2 {
        Vec2::new(d.dot(self.axis), self.axis.cross(d))
    }

    #[inline(always)]
    fn implicit(&self, v: Vec2) -> f64 {
        let x = v.x * self.inv_a;
        let y = v.y * self.inv_b;
        x * x + y * y
    }

    #[inline(always)]
    fn scaled(&self, v: Vec2) -> Point2 {
        Point2::new(v.x * self.inv_a, v.y * self.inv_b)
    }

    /// Eberly's exact distance from `v` (ellipse frame) to the ellipse curve, and the
    /// nearest point.
    fn closest(&self, v: Vec2) -> (f64, Vec2) {
        let (a, b) = (self.a, self.b);
        let (y0, y1) = (v.x.abs(), v.y.abs());
        let (x0, x1) = if y1 > 0.0 {
            if y0 > 0.0 {
                let z0 = y0 / a;
                let z1 = y1 / b;
                let g = z0 * z0 + z1 * z1 - 1.0;
                if g != 0.0 {
                    let u = eberly_root(self.r0m1, self.r0 * z0, z1, g);
                    (self.r0 * y0 / (u + self.r0m1), y1 / u)
                } else {
                    (y0, y1)
                }
            } else {
                (0.0, b)
            }
        } else {
            let numer0 = a * y0;
            let denom0 = a * a - b * b;
            if numer0 < denom0 {
                let xde0 = numer0 / denom0;
                (a * xde0, b * (1.0 - xde0 * xde0).max(0.0).sqrt())
            } else {
                (a, 0.0)
            }
        };
        let dist = (x0 - y0).hypot(x1 - y1);
        (dist, Vec2::new(x0.copysign(v.x), x1.copysign(v.y)))
    }

    #[inline]
    fn classify(&self, v: Vec2) -> Classified {
        let q = self.implicit(v);
        let (dist, near) = self.closest(v);
        let m = self.margin_m;
        if q < 1.0 {
            Classified {
                sd: -dist,
                near,
                inside: true,
            }
        } else {
            Classified {
                sd: dist,
                near,
                inside: m > 0.0 && q < self.outer_q && dist < m,
            }
        }
    }

    /// Signed distance to the base ellipse (ellipse frame).
    #[inline]
    fn signed_distance(&self, v: Vec2) -> f64 {
        let (dist, _) = self.closest(v);
        if self.implicit(v) < 1.0 { -dist } else { dist }
    }

    #[inline]
    pub(crate) fn contains(&self, p: Point2) -> bool {
        let v = self.local(p);
        let q = self.implicit(v);
        if q < 1.0 {
            return true;
        }
        let m = self.margin_m;
        m > 0.0 && q < self.outer_q && self.closest(v).0 < m
    }

    #[inline]
    pub(crate) fn clearance(&self, p: Point2) -> f64 {
        let c = self.classify(self.local(p));
        fix_sign(c.sd - self.margin_m, c.inside)
    }

    /// `p` in the frame where the base ellipse is the unit circle.
    #[inline(always)]
    fn unit_frame(&self, p: Point2) -> Point2 {
        let v = p - self.center;
        Point2::new(v.dot(self.row_x), v.dot(self.row_y))
    }

    /// The segment's midpoint and half extent in the frame of the rows `half_x`, `half_y`
    /// (a map's rows halved).
    #[inline(always)]
    fn mid_half(seg: &Segment, center2: Point2, half_x: Vec2, half_y: Vec2) -> (Vec2, Vec2) {
        let sum = Vec2::new(
            seg.start.x + seg.end.x - center2.x,
            seg.start.y + seg.end.y - center2.y,
        );
        let diff = seg.end - seg.start;
        (
            Vec2::new(sum.dot(half_x), sum.dot(half_y)),
            Vec2::new(diff.dot(half_x), diff.dot(half_y)),
        )
    }

    #[inline(always)]
    pub(crate) fn segment_intersects(&self, seg: &Segment) -> bool {
        if !self.inflated {
            let (mid, half) = Self::mid_half(seg, self.center2, self.half_row_x, self.half_row_y);
            return segment_hits_unit_discs(mid, half, 1.0).0;
        }
        self.inflated_segment_intersects(seg)
    }

    /// The margin case of [`Self::segment_intersects`].
    ///
    /// One disc test in the frame of the inner ellipse of semi-axes `a + m'`, `b + m'`
    /// (`m' < margin`), against two radii, brackets the exact distance. A segment entering
    /// the inner ellipse intersects: its points, `((a + m') cos t, (b + m') sin t)`, lie at
    /// distance `m'` from the base points `(a cos t, b sin t)`, and the set within `m'` of
    /// the (convex) base ellipse is convex, so it holds their hull; the gap
    /// `margin - m' = 1e-6 margin` is far above the rounding of the frame map. A segment
    /// missing the inner ellipse scaled by `K` ([`inflated_bound`], which contains the
    /// region) misses. Both answers come from the same products without a branch (hits
    /// and misses alternate at random); only segments between the two run the exact test.
    #[inline(always)]
    fn inflated_segment_intersects(&self, seg: &Segment) -> bool {
        let (mid, half) = Self::mid_half(
            seg,
            self.center2,
            self.half_inner_row_x,
            self.half_inner_row_y,
        );
        let (inner, outer) = segment_hits_unit_discs(mid, half, self.inflated_q);
        // `inner` implies `outer` (`K^2 >= 1`), so they differ exactly in the band; one
        // comparison keeps the compiler from splitting this into two unpredictable
        // branches (on `outer`, then `inner`).
        if outer != inner {
            return self.band_segment_intersects(seg);
        }
        inner
    }

    /// The exact test for a segment between the inner ellipse and its scaled copy: the
    /// base ellipse's disc test (it also settles segments that round into the base but not
    /// the inner ellipse when `m'` is below the rounding), else the exact distance.
    #[inline(never)]
    fn band_segment_intersects(&self, seg: &Segment) -> bool {
        segment_hits_disc(
            self.unit_frame(seg.start),
            self.unit_frame(seg.end),
            Point2::ORIGIN,
            1.0,
        ) || self.segment_distance_outside(self.local(seg.start), self.local(seg.end))
            < self.margin_m
    }

    /// Distance to the base ellipse of a segment (ellipse frame) that does not enter it.
    fn segment_distance_outside(&self, s: Vec2, e: Vec2) -> f64 {
        let d = e - s;
        let dd = d.length_squared();
        if !(dd > 0.0) {
            return self.closest(s).0;
        }
        let sd = self.scaled(s);
        let dsc = Vec2::new(d.x * self.inv_a, d.y * self.inv_b);
        if let Some((t1, t2)) = line_disc_chord(sd, dsc, Point2::ORIGIN, 1.0) {
            // The distance is convex along the line and zero on the chord: its minimum
            // over the segment is at the chord's midpoint clamped to [0, 1] (the nearer end
            // when the chord lies outside; a point of a rounding-thin chord at tangency).
            let t = (0.5 * (t1 + t2)).clamp(0.0, 1.0);
            return self.closest(s + d * t).0;
        }
        // The line misses: the nearest point of the line is the foot of the ellipse's
        // support point in the line's normal direction.
        let len = dd.sqrt();
        let mut n = d.perp() / len;
        let mut delta = n.dot(s);
        if delta < 0.0 {
            n = -n;
            delta = -delta;
        }
        let (a2, b2) = (self.a * self.a, self.b * self.b);
        let h = (a2 * n.x * n.x + b2 * n.y * n.y).sqrt();
        let support = Vec2::new(a2 * n.x / h, b2 * n.y / h);
        let t_star = (support - s).dot(d) / dd;
        if (0.0..=1.0).contains(&t_star) {
            (delta - h).max(0.0)
        } else {
            self.closest(s + d * t_star.clamp(0.0, 1.0)).0
        }
    }

    pub(crate) fn segment_exposure(&self, seg: &Segment) -> f64 {
        let s = self.local(seg.start);
        let d = self.local_dir(seg.delta());
        let len = seg.length_m();
        let sc = self.scaled(s);
        let dsc = Vec2::new(d.x * self.inv_a, d.y * self.inv_b);
        let chord = line_disc_chord(sc, dsc, Point2::ORIGIN, 1.0);
        let m = self.margin_m;
        if m == 0.0 {
            return chord.map_or(0.0, |(lo, hi)| clipped_unit_length(lo, hi) * len);
        }
        if !(len > 0.0) {
            return 0.0;
        }
        // g(t) = signed distance - margin is convex in t; find where it is < 0.
        let g = |t: f64| self.signed_distance(s + d * t) - m;
        let t_min = match chord {
            Some((lo, hi)) => 0.5 * (lo + hi),
            None => {
                let dd = d.length_squared();
                let mut n = d.perp() / dd.sqrt();
                if n.dot(s) < 0.0 {
                    n = -n;
                }
                let (a2, b2) = (self.a * self.a, self.b * self.b);
                let h = (a2 * n.x * n.x + b2 * n.y * n.y).sqrt();
                let support = Vec2::new(a2 * n.x / h, b2 * n.y / h);
                (support - s).dot(d) / dd
            }
        };
        let tc = t_min.clamp(0.0, 1.0);
        let gc = g(tc);
        if !(gc < 0.0) {
            return 0.0;
        }
        let lo = if tc == 0.0 {
            0.0
        } else {
            let g0 = g(0.0);
            if g0 < 0.0 {
                0.0
            } else {
                bracketed_root(g, 0.0, tc, g0, gc)
            }
        };
        let hi = if tc == 1.0 {
            1.0
        } else {
            let g1 = g(1.0);
            if g1 < 0.0 {
                1.0
            } else {
                bracketed_root(g, tc, 1.0, gc, g1)
            }
        };
        (hi - lo).max(0.0) * len
    }

    pub(crate) fn segment_clearance(&self, seg: &Segment) -> f64 {
        let s = self.local(seg.start);
        let e = self.local(seg.end);
        let d = e - s;
        let sc = self.scaled(s);
        let dsc = Vec2::new(d.x * self.inv_a, d.y * self.inv_b);
        let raw = if !(d.length_squared() > 0.0) {
            self.signed_distance(s)
        } else {
            match line_disc_chord(sc, dsc, Point2::ORIGIN, 1.0) {
                // The segment crosses the base ellipse: the signed distance is convex, its
                // minimum lies on the chord.
                Some((lo, hi)) if lo < 1.0 && hi > 0.0 => {
                    convex_min(
                        |t| self.signed_distance(s + d * t),
                        lo.max(0.0),
                        hi.min(1.0),
                        // 1e-10 m along the segment.
                        1e-10 / d.length().max(1e-300),
                    )
                    .1
                }
                _ => self.segment_distance_outside(s, e),
            }
        };
        fix_sign(raw - self.margin_m, self.segment_intersects(seg))
    }
}

/// `K^2` such that the inflated region (margin `m`) lies inside the ellipse of semi-axes
/// `K (a + mi)`, `K (b + mi)` (`mi <= m`), with a relative safety of 1e-9 for rounding.
///
/// A convex set contains another when its support function is at least the other's in
/// every direction `n`; with `c = n_x^2`, the region's is `H(c) + m`,
/// `H = sqrt(a^2 c + b^2 (1 - c))`, the ellipse's `K sqrt(D(c))`,
/// `D = (a + mi)^2 c + (b + mi)^2 (1 - c)`. So `K^2 = max R`, `R = (H + m)^2 / D` on
/// `[0, 1]`. `R >= 1` (`H` is at least the mean `a c + b (1 - c)`), and for `alpha >= 1`
/// the set `R >= alpha` is `{(1 - alpha) H^2 + 2 m H + m^2 - alpha (D - H^2) >= 0}`:
/// `H^2` and `D` are affine in `c` and `H` is strictly concave, so it is an interval and
/// `R` is unimodal. Golden-section search brackets its maximiser, and on the final
/// bracket `[lo, hi]` (`H` increasing, `D` affine) `R <= (H(hi) + m)^2 / min D(lo), D(hi)`.
fn inflated_bound(a: f64, b: f64, m: f64, mi: f64) -> f64 {
    const INV_PHI: f64 = 0.618_033_988_749_894_8;
    let (a2, b2) = (a * a, b * b);
    let (ai2, bi2) = ((a + mi) * (a + mi), (b + mi) * (b + mi));
    let h = |c: f64| (a2 * c + b2 * (1.0 - c)).sqrt();
    let den = |c: f64| ai2 * c + bi2 * (1.0 - c);
    let r = |c: f64| (h(c) + m).powi(2) / den(c);
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let mut x1 = hi - INV_PHI * (hi - lo);
    let mut x2 = lo + INV_PHI * (hi - lo);
    let (mut f1, mut f2) = (r(x1), r(x2));
    // 0.618^80 < 1e-16: the bracket shrinks to a few ulps of [0, 1].
    for _ in 0..80 {
        if f1 < f2 {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + INV_PHI * (hi - lo);
            f2 = r(x2);
        } else {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - INV_PHI * (hi - lo);
            f1 = r(x1);
        }
    }
    (h(hi) + m).powi(2) / den(lo).min(den(hi)) * (1.0 + 1e-9)
}

/// Root `u = s + 1` of Eberly's `G(s) = (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 - 1`.
///
/// Solving for `u` instead of `s` avoids the cancellation `s + 1` near `s = -1` (points
/// near the major axis, inside or beyond the vertices). In `u`,
/// `G(u) = (n0 / (u + r0 - 1))^2 + (z1 / u)^2 - 1` is convex and decreasing on `u > 0`, so
/// Newton from a point left of the root increases monotonically to it. The bracket is
/// Eberly's, tightened by `ratio0 <= 1`: `[max(z1, n0 - (r0 - 1)), g < 0 ? 1 : |(n0, z1)|]`;
/// a step that leaves it is replaced by bisection.
fn eberly_root(r0m1: f64, n0: f64, z1: f64, g: f64) -> f64 {
    let mut lo = z1.max(n0 - r0m1);
    let mut hi = if g < 0.0 { 1.0 } else { n0.hypot(z1) };
    if !(lo < hi) {
        return lo.min(hi);
    }
    let mut u = lo;
    for _ in 0..256 {
        let d0 = u + r0m1;
        let ratio0 = n0 / d0;
        let ratio1 = z1 / u;
        let gv = ratio0 * ratio0 + ratio1 * ratio1 - 1.0;
        if gv > 0.0 {
            lo = u;
        } else if gv < 0.0 {
            hi = u;
        } else {
            return u;
        }
        let dg = -2.0 * (ratio0 * ratio0 / d0 + ratio1 * ratio1 / u);
        let mut next = u - gv / dg;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
            if !(next > lo && next < hi) {
                return u;
            }
        }
        if (next - u).abs() <= 2.0 * f64::EPSILON * next {
            return next;
        }
        u = next;
    }
    u
}

impl ArcClearance for Ellipse {
    fn sample(&self, arc: &ArcGeom, s: f64, w: f64) -> ArcSample {
        let (p, tan) = arc.point_tangent(s);
        let v = self.local(p);
        let c = self.classify(v);
        let f = fix_sign(c.sd - self.margin_m, c.inside);
        let mut smp = ArcSample::lipschitz(f, w);
        // The gradient of the signed distance is the ellipse normal at the nearest point
        // (a subgradient on the medial axis).
        let normal = Vec2::new(
            c.near.x * self.inv_a * self.inv_a,
            c.near.y * self.inv_b * self.inv_b,
        );
        if let (Some(normal), true) = (normal.normalized(), w > 0.0) {
            let slope = normal.dot(self.local_dir(tan));
            // Convexity of the signed distance bounds it from below everywhere.
            smp = smp.with_convex_lower(slope, arc.curvature(), w);
            if c.sd - w > -0.5 * self.rho_min {
                // The interval lies where the signed distance is smooth, with |Hessian| <=
                // 2 / rho_min.
                smp = smp.with_second_order(slope, 2.0 / self.rho_min + arc.curvature(), w);
            }
        }
        smp
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;
    use rand::{Rng, SeedableRng};
    use rand_pcg::Pcg64;

    use super::*;

    /// The cheap inner-ellipse accept never says "hit" where the exact distance says
    /// "miss": segments aimed at the thin band between the base and the inflated boundary.
    #[test]
    fn inner_accept_agrees_with_the_exact_distance() {
        let mut rng = Pcg64::seed_from_u64(17);
        let mut accepted = 0;
        for k in 0..20_000 {
            let (a, b) = (
                rng.random_range(200.0..3_000.0),
                rng.random_range(50.0..200.0),
            );
            let (a, b) = if a > b { (a, b) } else { (b + 1.0, b) };
            let m = [1e-6, 0.5, 50.0, 400.0][k % 4];
            let e = Ellipse::new(Point2::new(1e4, -3e3), rng.random_range(0.0..6.3), a, b, m);
            let t = rng.random_range(0.0..core::f64::consts::TAU);
            // A point near the inflated boundary and a direction roughly tangent to it.
            let rim = e.center
                + e.axis * ((a + m) * t.cos())
                + e.axis.perp() * ((b + m) * t.sin() * rng.random_range(0.98..1.02));
            let dir = Vec2::from_angle(rng.random_range(0.0..core::f64::consts::TAU));
            let len = rng.random_range(1.0..2.0 * a);
            let seg = Segment::new(rim - dir * len, rim + dir * rng.random_range(0.0..len));
            let s = e.local(seg.start);
            let en = e.local(seg.end);
            let base_hit = segment_hits_disc(
                e.unit_frame(seg.start),
                e.unit_frame(seg.end),
                Point2::ORIGIN,
                1.0,
            );
            if base_hit {
                continue;
            }
            let exact = e.segment_distance_outside(s, en) < m;
            let fast = e.inflated_segment_intersects(&seg);
            assert_eq!(fast, exact, "a {a} b {b} m {m} seg {seg:?}");
            accepted += usize::from(fast);
        }
        assert!(accepted > 1_000, "only {accepted} hits exercised");
    }

    /// The exact answer the fast test must give: the base disc test, else the exact
    /// distance of a segment outside the base ellipse.
    fn exact(e: &Ellipse, seg: &Segment) -> bool {
        segment_hits_disc(
            e.unit_frame(seg.start),
            e.unit_frame(seg.end),
            Point2::ORIGIN,
            1.0,
        ) || e.segment_distance_outside(e.local(seg.start), e.local(seg.end)) < e.margin_m
    }

    /// `K^2` holds every point of the offset curve (densely sampled) and is tight: within
    /// 1e-6 of the sampled maximum (so the band that runs the exact test stays thin).
    #[test]
    fn inflated_bound_holds_the_offset_curve_tightly() {
        let mut rng = Pcg64::seed_from_u64(5);
        for k in 0..200 {
            let b = rng.random_range(1.0..2_000.0);
            let a = b * [1.0 + 1e-9, 1.01, 2.5, 30.0][k % 4] * rng.random_range(1.0..1.5);
            let m = b * [1e-9, 0.1, 1.0, 20.0][(k / 4) % 4] * rng.random_range(0.5..1.0);
            let e = Ellipse::new(Point2::ORIGIN, 0.0, a, b, m);
            let mi = m * (1.0 - 1e-6);
            let mut max = 0.0_f64;
            for i in 0..=20_000 {
                // Outward normal angles in the first quadrant.
                let phi = f64::from(i) / 20_000.0 * core::f64::consts::FRAC_PI_2;
                let (c, s) = (phi.cos(), phi.sin());
                let h = (a * a * c * c + b * b * s * s).sqrt();
                let x = c * (a * a / h + m) / (a + mi);
                let y = s * (b * b / h + m) / (b + mi);
                max = max.max(x * x + y * y);
            }
            assert!(
                e.inflated_q >= max,
                "a {a} b {b} m {m}: {} < {max}",
                e.inflated_q
            );
            assert!(
                e.inflated_q <= max * (1.0 + 1e-6),
                "a {a} b {b} m {m}: {} vs {max}",
                e.inflated_q
            );
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(4096))]
        /// The fast margin test (inner ellipse, scaled bound, band) equals the exact test
        /// on segments nearly tangent to the inflated boundary, ending near it, or far.
        #[test]
        fn fast_margin_test_equals_the_exact_test(
            b in 10.0..2_000.0_f64,
            ratio in 1.0001..20.0_f64,
            m_rel in prop_oneof![1e-7..1e-3_f64, 1e-3..1.0_f64, 1.0..10.0_f64],
            azimuth in 0.0..core::f64::consts::TAU,
            t in 0.0..core::f64::consts::TAU,
            offset_rel in prop_oneof![-1e-9..1e-9_f64, -1e-4..1e-4_f64, -0.1..0.1_f64],
            turn in prop_oneof![-1e-6..1e-6_f64, -0.3..0.3_f64],
            before in -2.0..1.0_f64,
            after in -1.0..2.0_f64,
        ) {
            let (a, m) = (b * ratio, b * m_rel);
            let center = Point2::new(3_000.0, -7_000.0);
            let e = Ellipse::new(center, azimuth, a, b, m);
            // The base point at parameter t, its outward normal and tangent (ellipse frame).
            let (c, s) = (t.cos(), t.sin());
            let n = Vec2::new(b * c, a * s) / (b * c).hypot(a * s);
            let tangent = n.perp().rotate(turn);
            let rim = Vec2::new(a * c, b * s) + n * (m * (1.0 + offset_rel));
            let to_world = |v: Vec2| center + e.axis * v.x + e.axis.perp() * v.y;
            let scale = a + m;
            let seg = Segment::new(
                to_world(rim + tangent * (before * scale)),
                to_world(rim + tangent * (after * scale)),
            );
            prop_assert_eq!(e.segment_intersects(&seg), exact(&e, &seg));
            prop_assert_eq!(e.segment_intersects(&seg.reversed()), exact(&e, &seg.reversed()));
        }
    }
}
