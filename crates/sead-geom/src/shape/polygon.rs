//! Convex polygons (and equilateral triangles), optionally inflated by a margin into the
//! rounded Minkowski sum with a disc.
//!
//! Points: the largest edge function `h = max_i (n_i . p - d_i)` decides inside (`h < 0`,
//! where `-h` is the exact depth); outside, the distance is the nearest edge. Segments: a
//! separating-axis test on the edge normals and the segment normal (margin zero), the
//! Cyrus-Beck clip for the chord, and for a margin the hull of the chords of the polygon,
//! its vertex discs and its edge rectangles (their union is the rounded polygon). Arcs:
//! closed form ([`super::poly_arc`]).
//!
//! Rounding band: an edge function within [`SNAP_ULPS`] units of the coordinates'
//! magnitude of zero counts as zero (the point lies on the edge line), and so does an
//! orientation of a vertex against a segment within its rounding error bound; so a
//! segment along an edge, or through a vertex from outside, does not enter.

use super::{
    clipped_unit_length, fix_sign, line_disc_chord, point_segment_closest, point_segment_dist2,
};
use crate::{Point2, Segment, Vec2};

/// Width of the rounding band of the edge functions, in units of `f64::EPSILON` times
/// the magnitude (1-norm) of the coordinates involved.
pub(crate) const SNAP_ULPS: f64 = 16.0;

/// A triangle with precomputed edge normals (fixed size, so the loops unroll).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Triangle {
    verts: [Point2; 3],
    normals: [Vec2; 3],
    offsets: [f64; 3],
    angles: [f64; 3],
    margin_m: f64,
    pub(crate) scale_m: f64,
}

/// A convex polygon with precomputed edge normals.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Polygon {
    verts: Vec<Point2>,
    normals: Vec<Vec2>,
    offsets: Vec<f64>,
    angles: Vec<f64>,
    margin_m: f64,
    pub(crate) scale_m: f64,
}

/// Counter-clockwise vertices, outward unit edge normals, edge offsets and the polar
/// angles of the normals.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PolyView<'a> {
    pub(crate) verts: &'a [Point2],
    pub(crate) normals: &'a [Vec2],
    pub(crate) offsets: &'a [f64],
    pub(crate) angles: &'a [f64],
    pub(crate) margin_m: f64,
    /// The shape's part of the rounding band, metres.
    pub(crate) scale_m: f64,
}

/// Largest 1-norm of a vertex, metres.
fn scale_of(verts: &[Point2]) -> f64 {
    verts
        .iter()
        .map(|v| v.x.abs() + v.y.abs())
        .fold(0.0, f64::max)
}

/// The rounding band of an edge function at `p`, metres: [`SNAP_ULPS`] ulps of the
/// magnitude of the shape and the point.
#[inline(always)]
fn band(scale_m: f64, p: Point2) -> f64 {
    SNAP_ULPS * f64::EPSILON * (scale_m + p.x.abs() + p.y.abs())
}

/// The rounding band of the edge functions at both end points of a segment: the band of
/// the larger end point (so a zero-length segment gets the band of its point).
#[inline(always)]
fn segment_band(scale_m: f64, s: Point2, e: Point2) -> f64 {
    SNAP_ULPS * f64::EPSILON * (scale_m + (s.x.abs() + s.y.abs()).max(e.x.abs() + e.y.abs()))
}

/// `v` is strictly left or strictly right of the line through `s` and `e` (both false
/// within the rounding band of the orientation). `band_scale` is [`SNAP_ULPS`] ulps of the
/// magnitude of the shape and both end points: the band covers the arithmetic error and
/// end points rounded off a vertex's line by a few ulps. Exactly antisymmetric in `s`, `e`.
#[inline(always)]
fn orientation(v: Point2, s: Point2, e: Point2, band_scale: f64) -> (bool, bool) {
    let a = v - s;
    let b = v - e;
    let c = a.cross(b);
    let bound = band_scale * (a.x.abs() + a.y.abs() + b.x.abs() + b.y.abs());
    (c > bound, c < -bound)
}

/// The scale of [`orientation`]'s band for the segment `s`-`e` against a shape of scale
/// `scale_m`, and a bound of the band over all vertices (for a fast path that needs no
/// band when every orientation clears it).
#[inline(always)]
fn orientation_scale(scale_m: f64, s: Point2, e: Point2) -> (f64, f64) {
    let sum = 2.0 * scale_m + s.x.abs() + s.y.abs() + e.x.abs() + e.y.abs();
    let k = SNAP_ULPS * f64::EPSILON * sum;
    (k, k * sum)
}

/// Outward normal and offset of the edge `a -> b` of a counter-clockwise polygon.
fn edge_normal(a: Point2, b: Point2) -> (Vec2, f64) {
    let t = b - a;
    let len = t.length();
    let n = Vec2::new(t.y / len, -t.x / len);
    (n, n.dot(a.to_vec()))
}

impl Triangle {
    /// `verts` counter-clockwise and non-degenerate (checked by the caller).
    pub(crate) fn new(verts: [Point2; 3], margin_m: f64) -> Self {
        let mut normals = [Vec2::ZERO; 3];
        let mut offsets = [0.0; 3];
        for i in 0..3 {
            let (n, d) = edge_normal(verts[i], verts[(i + 1) % 3]);
            normals[i] = n;
            offsets[i] = d;
        }
        Self {
            verts,
            normals,
            offsets,
            angles: normals.map(Vec2::angle),
            margin_m,
            scale_m: scale_of(&verts),
        }
    }

    #[inline(always)]
    pub(crate) fn view(&self) -> PolyView<'_> {
        PolyView {
            verts: &self.verts,
            normals: &self.normals,
            offsets: &self.offsets,
            angles: &self.angles,
            margin_m: self.margin_m,
            scale_m: self.scale_m,
        }
    }

    pub(crate) fn vertices(&self) -> &[Point2] {
        &self.verts
    }

    /// Separating-axis test against the open base triangle, unrolled and branch-free,
    /// with the rounding band (see the module docs).
    #[inline(always)]
    fn segment_hits_base(&self, s: Point2, e: Point2) -> bool {
        let [n0, n1, n2] = self.normals;
        let [d0, d1, d2] = self.offsets;
        let bs = -segment_band(self.scale_m, s, e);
        let be = bs;
        let g = |n: Vec2, d: f64, p: Point2| n.x * p.x + n.y * p.y - d;
        let sep = ((g(n0, d0, s) >= bs) & (g(n0, d0, e) >= be))
            | ((g(n1, d1, s) >= bs) & (g(n1, d1, e) >= be))
            | ((g(n2, d2, s) >= bs) & (g(n2, d2, e) >= be));
        let (scale, loose) = orientation_scale(self.scale_m, s, e);
        let [v0, v1, v2] = self.verts;
        let c = |v: Point2| (v - s).cross(v - e);
        let (c0, c1, c2) = (c(v0), c(v1), c(v2));
        let straddles = if (c0.abs() > loose) & (c1.abs() > loose) & (c2.abs() > loose) {
            // Every orientation is far outside its rounding band.
            ((c0 > 0.0) | (c1 > 0.0) | (c2 > 0.0)) & ((c0 < 0.0) | (c1 < 0.0) | (c2 < 0.0))
        } else {
            let (p0, m0) = orientation(v0, s, e, scale);
            let (p1, m1) = orientation(v1, s, e, scale);
            let (p2, m2) = orientation(v2, s, e, scale);
            (p0 | p1 | p2) & (m0 | m1 | m2)
        };
        let point = (s.x == e.x) & (s.y == e.y);
        !sep & (straddles | point)
    }

    /// The closed segment meets the open (inflated) triangle.
    #[inline(always)]
    pub(crate) fn segment_intersects(&self, seg: &Segment) -> bool {
        if self.margin_m == 0.0 {
            self.segment_hits_base(seg.start, seg.end)
        } else {
            self.view().segment_intersects(seg)
        }
    }
}

impl Polygon {
    /// `verts` counter-clockwise and strictly convex (checked by the caller).
    pub(crate) fn new(verts: Vec<Point2>, margin_m: f64) -> Self {
        let n = verts.len();
        let (normals, offsets): (Vec<Vec2>, Vec<f64>) = (0..n)
            .map(|i| edge_normal(verts[i], verts[(i + 1) % n]))
            .unzip();
        let scale_m = scale_of(&verts);
        Self {
            angles: normals.iter().map(|v| v.angle()).collect(),
            verts,
            normals,
            offsets,
            margin_m,
            scale_m,
        }
    }

    #[inline(always)]
    pub(crate) fn view(&self) -> PolyView<'_> {
        PolyView {
            verts: &self.verts,
            normals: &self.normals,
            offsets: &self.offsets,
            angles: &self.angles,
            margin_m: self.margin_m,
            scale_m: self.scale_m,
        }
    }

    pub(crate) fn vertices(&self) -> &[Point2] {
        &self.verts
    }
}

/// Narrows the open interval `(lo, hi)` of `t` to where `min < a + b t < max`.
#[inline(always)]
fn clip_slab(lo: &mut f64, hi: &mut f64, a: f64, b: f64, min: f64, max: f64) {
    if b == 0.0 {
        if !(a > min && a < max) {
            *lo = f64::INFINITY;
            *hi = f64::NEG_INFINITY;
        }
    } else {
        let t1 = (min - a) / b;
        let t2 = (max - a) / b;
        let (t1, t2) = if t1 <= t2 { (t1, t2) } else { (t2, t1) };
        *lo = lo.max(t1);
        *hi = hi.min(t2);
    }
}

impl PolyView<'_> {
    #[inline(always)]
    pub(crate) fn edge(&self, i: usize) -> (Point2, Point2) {
        let j = if i + 1 == self.verts.len() { 0 } else { i + 1 };
        (self.verts[i], self.verts[j])
    }

    /// Largest edge function: negative exactly inside the base polygon, where it is minus
    /// the depth.
    #[inline(always)]
    fn edge_max(&self, p: Point2) -> f64 {
        let mut h = f64::NEG_INFINITY;
        for (n, d) in self.normals.iter().zip(self.offsets) {
            h = h.max(n.x * p.x + n.y * p.y - d);
        }
        h
    }

    /// Distance from `p` to the boundary of the base polygon, and the nearest point.
    fn boundary_closest(&self, p: Point2) -> (f64, Point2) {
        let mut best = (f64::INFINITY, p);
        for i in 0..self.verts.len() {
            let (a, b) = self.edge(i);
            let (d2, q) = point_segment_closest(p, a, b);
            if d2 < best.0 {
                best = (d2, q);
            }
        }
        (best.0.sqrt(), best.1)
    }

    /// `p` lies inside the open base polygon by more than the rounding band.
    #[inline(always)]
    fn inside_base(&self, p: Point2, h: f64) -> bool {
        h < -band(self.scale_m, p)
    }

    #[inline]
    pub(crate) fn contains(&self, p: Point2) -> bool {
        let h = self.edge_max(p);
        if self.inside_base(p, h) {
            return true;
        }
        let m = self.margin_m;
        m > 0.0 && h < m && self.boundary_closest(p).0 < m
    }

    #[inline]
    pub(crate) fn clearance(&self, p: Point2) -> f64 {
        let h = self.edge_max(p);
        if self.inside_base(p, h) {
            h - self.margin_m
        } else {
            // max(h, 0) is the distance in the band, where h may be a rounded negative.
            self.boundary_closest(p).0.max(h) - self.margin_m
        }
    }

    /// Separating-axis test of the closed segment against the open base polygon, with
    /// the rounding band.
    #[inline(always)]
    fn segment_hits_base(&self, s: Point2, e: Point2) -> bool {
        let bs = -segment_band(self.scale_m, s, e);
        let be = bs;
        for (n, d) in self.normals.iter().zip(self.offsets) {
            let a = n.x * s.x + n.y * s.y - d;
            let b = n.x * e.x + n.y * e.y - d;
            if a >= bs && b >= be {
                return false;
            }
        }
        if s.x == e.x && s.y == e.y {
            return true;
        }
        let (scale, loose) = orientation_scale(self.scale_m, s, e);
        let (mut pos, mut neg) = (false, false);
        for v in self.verts {
            let c = (*v - s).cross(*v - e);
            let (p, m) = if c.abs() > loose {
                (c > 0.0, c < 0.0)
            } else {
                orientation(*v, s, e, scale)
            };
            pos |= p;
            neg |= m;
        }
        pos && neg
    }

    /// No edge normal separates the segment from the polygon grown by `m` along its normals
    /// (a superset of the rounded polygon).
    #[inline(always)]
    fn segment_may_hit_mitred(&self, s: Point2, e: Point2, m: f64) -> bool {
        for (n, d) in self.normals.iter().zip(self.offsets) {
            let a = n.x * s.x + n.y * s.y - d;
            let b = n.x * e.x + n.y * e.y - d;
            if a >= m && b >= m {
                return false;
            }
        }
        true
    }

    /// Distance between a segment that does not enter the base polygon and the polygon.
    fn segment_distance_outside(&self, s: Point2, e: Point2) -> f64 {
        let mut d2 = f64::INFINITY;
        for i in 0..self.verts.len() {
            let (a, b) = self.edge(i);
            d2 = d2
                .min(point_segment_dist2(s, a, b))
                .min(point_segment_dist2(e, a, b))
                .min(point_segment_dist2(a, s, e));
        }
        d2.sqrt()
    }

    #[inline]
    pub(crate) fn segment_intersects(&self, seg: &Segment) -> bool {
        let (s, e) = (seg.start, seg.end);
        let m = self.margin_m;
        if m == 0.0 {
            return self.segment_hits_base(s, e);
        }
        self.segment_may_hit_mitred(s, e, m)
            && (self.segment_hits_base(s, e) || self.segment_distance_outside(s, e) < m)
    }

    /// Open chord `(lo, hi)`, within `[0, 1]`, of the segment `s`-`e` in the base polygon
    /// (Cyrus-Beck on the end points' edge values, which the rounding band snaps to zero
    /// as in the separating-axis test).
    fn base_chord(&self, s: Point2, e: Point2) -> (f64, f64) {
        let bs = segment_band(self.scale_m, s, e);
        let be = bs;
        let snap = |g: f64, b: f64| if g.abs() <= b { 0.0 } else { g };
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        for (n, off) in self.normals.iter().zip(self.offsets) {
            let a = snap(n.x * s.x + n.y * s.y - off, bs);
            let b = snap(n.x * e.x + n.y * e.y - off, be);
            if a >= 0.0 && b >= 0.0 {
                return (f64::INFINITY, f64::NEG_INFINITY);
            }
            if a < 0.0 && b >= 0.0 {
                hi = hi.min(a / (a - b));
            } else if b < 0.0 && a >= 0.0 {
                lo = lo.max(a / (a - b));
            }
        }
        (lo, hi)
    }

    pub(crate) fn segment_exposure(&self, seg: &Segment) -> f64 {
        let (s, d) = (seg.start, seg.delta());
        let m = self.margin_m;
        let (mut lo, mut hi) = self.base_chord(s, seg.end);
        if !(lo < hi) {
            // An empty chord must not widen the hull below.
            (lo, hi) = (f64::INFINITY, f64::NEG_INFINITY);
        }
        if m > 0.0 {
            let m2 = m * m;
            for i in 0..self.verts.len() {
                let (a, b) = self.edge(i);
                if let Some((l, h)) = line_disc_chord(s, d, a, m2) {
                    lo = lo.min(l);
                    hi = hi.max(h);
                }
                // Edge rectangle: 0 < tangent coordinate < length, |normal coordinate| < m.
                let n = self.normals[i];
                let tan = n.perp();
                let len = (b - a).length();
                let f = s - a;
                let (mut rl, mut rh) = (f64::NEG_INFINITY, f64::INFINITY);
                clip_slab(&mut rl, &mut rh, tan.dot(f), tan.dot(d), 0.0, len);
                clip_slab(&mut rl, &mut rh, n.dot(f), n.dot(d), -m, m);
                if rl < rh {
                    lo = lo.min(rl);
                    hi = hi.max(rh);
                }
            }
        }
        if lo < hi {
            clipped_unit_length(lo, hi) * seg.length_m()
        } else {
            0.0
        }
    }

    /// Minimum over `t` in `[0, 1]` of `max_i g_i(s + t (e - s))` (convex, piecewise linear),
    /// by bisection on the sign of its slope.
    fn deepest_edge_max(&self, s: Point2, e: Point2) -> f64 {
        let eval = |t: f64| {
            let p = s.lerp(e, t);
            let mut best = (f64::NEG_INFINITY, 0.0);
            for (n, d) in self.normals.iter().zip(self.offsets) {
                let g = n.x * p.x + n.y * p.y - d;
                if g > best.0 {
                    best = (g, n.dot(e - s));
                }
            }
            best
        };
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        let mut best = eval(0.0).0.min(eval(1.0).0);
        for _ in 0..64 {
            let mid = 0.5 * (lo + hi);
            if !(mid > lo && mid < hi) {
                break;
            }
            let (g, slope) = eval(mid);
            best = best.min(g);
            if slope > 0.0 {
                hi = mid;
            } else if slope < 0.0 {
                lo = mid;
            } else {
                break;
            }
        }
        best
    }

    pub(crate) fn segment_clearance(&self, seg: &Segment) -> f64 {
        let (s, e) = (seg.start, seg.end);
        let raw = if self.segment_hits_base(s, e) {
            self.deepest_edge_max(s, e)
        } else {
            self.segment_distance_outside(s, e)
        };
        fix_sign(raw - self.margin_m, self.segment_intersects(seg))
    }
}
