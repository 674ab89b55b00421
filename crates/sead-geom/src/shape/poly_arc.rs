//! Circular arcs against triangles and convex polygons (with margins), in closed form.
//!
//! The boundary of the region (the base polygon, or its rounded Minkowski sum with a disc
//! of radius `m`) lies on the edge lines offset by `m` and, for `m > 0`, on the circles of
//! radius `m` around the vertices. The arc's circle meets each of these lines and circles
//! in at most two points, found in closed form (`acos` of the normalised distance); between
//! consecutive such angles the arc is either wholly inside or wholly outside, and the
//! point predicate at the middle angle says which. Exposure is the sum of the inside
//! angles times the radius; `intersects` is "some piece is inside", from the same pieces,
//! so the two always agree.
//!
//! Clearance is the minimum of the signed distance over a finite set of candidate angles
//! that holds every local minimum: the arc's end points, the circle points nearest to and
//! farthest from each edge line (where the distance to an edge is extremal), the circle
//! point nearest each vertex, and, inside the base polygon, where two edge functions are
//! equal (the kinks of their maximum).

use core::f64::consts::{PI, TAU};

use super::polygon::{PolyView, SNAP_ULPS};
use crate::angle::wrap_to_2pi;
use crate::{Arc, Point2, Vec2};

/// Candidate angles that fit on the stack (polygons up to 15 vertices with a margin);
/// larger polygons spill to the heap.
const STACK_ANGLES: usize = 64;

/// The arc as a counter-clockwise range `[lo, lo + width]` of polar angles.
#[derive(Clone, Copy, Debug)]
struct Range {
    center: Point2,
    radius_m: f64,
    lo: f64,
    width: f64,
}

impl Range {
    fn new(arc: &Arc) -> Self {
        let lo = arc.start_angle_rad.min(arc.start_angle_rad + arc.sweep_rad);
        Self {
            center: arc.center,
            radius_m: arc.radius_m,
            lo,
            width: arc.sweep_rad.abs(),
        }
    }

    #[inline]
    fn point(&self, rel_rad: f64) -> Point2 {
        self.center + Vec2::from_angle(self.lo + rel_rad) * self.radius_m
    }
}

/// A small sorted set of angles relative to the range start, on the stack when it fits.
struct Angles {
    stack: [f64; STACK_ANGLES],
    len: usize,
    heap: Vec<f64>,
}

impl Angles {
    fn new() -> Self {
        Self {
            stack: [0.0; STACK_ANGLES],
            len: 0,
            heap: Vec::new(),
        }
    }

    /// Adds `theta` when it lies strictly inside the first `width` radians after `lo`.
    #[inline]
    fn push(&mut self, theta: f64, lo: f64, width: f64) {
        let rel = wrap_to_2pi(theta - lo);
        if rel > 0.0 && rel < width {
            if self.len < STACK_ANGLES {
                self.stack[self.len] = rel;
                self.len += 1;
            } else {
                if self.heap.is_empty() {
                    self.heap.extend_from_slice(&self.stack);
                }
                self.heap.push(rel);
            }
        }
    }

    fn sorted(&mut self) -> &[f64] {
        let v: &mut [f64] = if self.heap.is_empty() {
            &mut self.stack[..self.len]
        } else {
            &mut self.heap
        };
        v.sort_unstable_by(f64::total_cmp);
        v
    }
}

/// `+-acos(c)` around `center_angle`, when the circle meets the curve (`|c| <= 1`).
#[inline]
fn push_pair(out: &mut Angles, center_angle: f64, c: f64, lo: f64, width: f64) {
    if c.abs() <= 1.0 {
        let half = c.acos();
        out.push(center_angle - half, lo, width);
        out.push(center_angle + half, lo, width);
    }
}

/// Angles where the circle crosses the region's boundary curves, or `None` when the
/// whole circle is outside the grown edge half-plane of some edge (then nothing of it is
/// inside).
fn boundary_angles(view: &PolyView<'_>, r: &Range, width: f64) -> Option<Angles> {
    let mut out = Angles::new();
    let m = view.margin_m;
    let big_r = r.radius_m;
    // The rounding band of the edge functions (see `polygon`): a circle within it of
    // touching an edge line touches it, from outside or from inside, and does not cross.
    let tol =
        SNAP_ULPS * f64::EPSILON * (view.scale_m + r.center.x.abs() + r.center.y.abs() + big_r + m);
    for i in 0..view.normals.len() {
        let n = view.normals[i];
        // Edge function minus the margin at the centre; along the circle it is
        // k + R cos(theta - phi_i).
        let k = n.x * r.center.x + n.y * r.center.y - view.offsets[i] - m;
        if k >= big_r - tol {
            return None;
        }
        if k + big_r > tol {
            push_pair(&mut out, view.angles[i], -k / big_r, r.lo, width);
        } else {
            // Touching from inside at the circle point farthest along the normal: a cut,
            // so that no piece is classified by its midpoint on the boundary.
            out.push(view.angles[i], r.lo, width);
        }
    }
    if m > 0.0 {
        for v in view.verts {
            let to_v = *v - r.center;
            let dist = to_v.length();
            if dist > 0.0 {
                // |c + R u - v|^2 = R^2 + D^2 - 2 R D cos(theta - psi) = m^2.
                let c = (big_r * big_r + dist * dist - m * m) / (2.0 * big_r * dist);
                push_pair(&mut out, to_v.angle(), c, r.lo, width);
            }
        }
    }
    Some(out)
}

/// Angle inside the region within `[lo, lo + width]` (`width <= 2 pi`); with
/// `first_only`, stops at the first inside piece.
fn inside_angle(view: &PolyView<'_>, r: &Range, width: f64, first_only: bool) -> f64 {
    let Some(mut angles) = boundary_angles(view, r, width) else {
        return 0.0;
    };
    let mut total = 0.0;
    let mut prev = 0.0;
    let cuts = angles.sorted();
    for next in cuts.iter().copied().chain(core::iter::once(width)) {
        if next > prev && view.contains(r.point(0.5 * (prev + next))) {
            total += next - prev;
            if first_only {
                return total;
            }
        }
        prev = next;
    }
    total
}

/// Angle of the arc inside the region, radians (every loop counted).
fn inside_angle_total(view: &PolyView<'_>, r: &Range, first_only: bool) -> f64 {
    let turns = (r.width / TAU).floor();
    let rem = r.width - turns * TAU;
    let mut total = 0.0;
    if turns >= 1.0 {
        let full = inside_angle(view, r, TAU, first_only);
        if first_only && full > 0.0 {
            return full;
        }
        total += turns * full;
    }
    total + inside_angle(view, r, rem, first_only)
}

/// The arc (positive length, valid) has a point inside the region.
pub(crate) fn intersects(view: &PolyView<'_>, arc: &Arc) -> bool {
    let r = Range::new(arc);
    if !(arc.length_m() > 0.0) {
        return view.contains(arc.start_point());
    }
    inside_angle_total(view, &r, true) > 0.0
}

/// Length of the arc inside the region, metres.
pub(crate) fn exposure(view: &PolyView<'_>, arc: &Arc) -> f64 {
    if !(arc.length_m() > 0.0) {
        return 0.0;
    }
    inside_angle_total(view, &Range::new(arc), false) * arc.radius_m
}

/// Minimum signed clearance along the arc (before the sign is made to agree with
/// `intersects`).
pub(crate) fn min_clearance(view: &PolyView<'_>, arc: &Arc) -> f64 {
    let r = Range::new(arc);
    let mut best = view
        .clearance(arc.start_point())
        .min(view.clearance(arc.end_point()));
    if !(arc.length_m() > 0.0) {
        return best;
    }
    let width = r.width.min(TAU);
    let mut cand = Angles::new();
    let n = view.normals.len();
    for i in 0..n {
        // Nearest to and farthest from the edge line.
        cand.push(view.angles[i] + PI, r.lo, width);
        cand.push(view.angles[i], r.lo, width);
    }
    for v in view.verts {
        let to_v = *v - r.center;
        if to_v.length_squared() > 0.0 {
            cand.push(to_v.angle(), r.lo, width);
        }
    }
    // Kinks of max_i g_i: (n_i - n_j) . (c + R u) = d_i - d_j.
    for i in 0..n {
        for j in i + 1..n {
            let w = view.normals[i] - view.normals[j];
            let len = w.length();
            if len > 0.0 {
                let e = view.offsets[i] - view.offsets[j] - w.dot(r.center.to_vec());
                push_pair(&mut cand, w.angle(), e / (r.radius_m * len), r.lo, width);
            }
        }
    }
    for rel in cand.sorted() {
        best = best.min(view.clearance(r.point(*rel)));
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::polygon::{Polygon, Triangle};

    /// Exposure, intersection and clearance against dense sampling of the arc.
    fn agrees_with_sampling(view: &PolyView<'_>, arc: &Arc) {
        let n = 20_000;
        let len = arc.length_m();
        let step = len / n as f64;
        let (mut inside, mut min_c) = (0usize, f64::INFINITY);
        for k in 0..n {
            let p = arc.point_at((k as f64 + 0.5) * step);
            inside += usize::from(view.contains(p));
            min_c = min_c.min(view.clearance(p));
        }
        let sampled = inside as f64 * step;
        let exact = exposure(view, arc);
        assert!(
            (exact - sampled).abs() <= 16.0 * step,
            "{exact} vs {sampled}"
        );
        assert_eq!(intersects(view, arc), inside > 0);
        let c = min_clearance(view, arc);
        assert!(c <= min_c + 1e-9 && c >= min_c - step, "{c} vs {min_c}");
    }

    #[test]
    fn polygon_and_triangle_arcs_agree_with_sampling() {
        let verts = vec![
            Point2::new(0.0, 0.0),
            Point2::new(4.0, 0.0),
            Point2::new(5.0, 3.0),
            Point2::new(1.0, 4.0),
        ];
        for m in [0.0, 0.8] {
            let p = Polygon::new(verts.clone(), m);
            let t = Triangle::new([verts[0], verts[1], verts[2]], m);
            for arc in [
                Arc::new(Point2::new(2.0, -1.0), 3.5, 0.1, 5.5),
                Arc::new(Point2::new(2.0, 4.0), 2.5, -2.0, 4.0),
                Arc::new(Point2::new(2.5, 2.0), 2.6, 0.3, -9.0),
                Arc::new(Point2::new(9.0, 2.0), 4.5, 2.0, 2.5),
            ] {
                agrees_with_sampling(&p.view(), &arc);
                agrees_with_sampling(&t.view(), &arc);
            }
        }
    }
}
