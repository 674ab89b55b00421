//! Threat outlines as polygons, and paths as polylines, each within a stated distance of the
//! true shape.
//!
//! Circles and ellipses become polygons **circumscribing** them (every edge tangent to the
//! curve), so an exclusion zone drawn from the polygon never leaves out a point of the
//! threat. For an ellipse with semi-major axis `a`, the regular `n`-gon circumscribing the
//! unit circle, mapped by the ellipse's affine map, lies within `a (sec(pi / n) - 1)` of the
//! ellipse: a polygon point `A w` with `1 <= |w| <= sec(pi / n)` is that far at most from
//! the ellipse point `A w / |w|`. `n` is the smallest count that keeps this below
//! [`THREAT_CHORD_ERROR_M`].

use std::f64::consts::{PI, TAU};

use sead_geom::{Point2, Primitive, Threat, ThreatSpec};

/// The largest distance, metres, between a circle's or ellipse's exported polygon and the
/// true curve (the polygon lies outside the curve, touching it at every edge's middle).
pub const THREAT_CHORD_ERROR_M: f64 = 5.0;

/// The fewest vertices of a circumscribed polygon of a circle or ellipse.
const MIN_OUTLINE_VERTICES: usize = 12;

/// The outline of a threat: its vertices counter-clockwise, metres in the local frame
/// (first vertex not repeated), and the largest distance from the true boundary, metres
/// (0 for triangles and polygons, which are exact).
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// Vertices, counter-clockwise.
    pub vertices: Vec<Point2>,
    /// Largest distance between the outline and the true boundary, metres.
    pub chord_error_m: f64,
}

/// The outline of `threat` (its own shape, without any safety margin).
pub fn threat_outline(threat: &Threat) -> Outline {
    match threat.spec() {
        ThreatSpec::Circle { center_m, radius_m } => circumscribed_ellipse(
            Point2::new(center_m[0], center_m[1]),
            *radius_m,
            *radius_m,
            0.0,
        ),
        ThreatSpec::Ellipse {
            center_m,
            semi_minor_m,
            axis_ratio,
            azimuth_rad,
        } => circumscribed_ellipse(
            Point2::new(center_m[0], center_m[1]),
            semi_minor_m * axis_ratio,
            *semi_minor_m,
            *azimuth_rad,
        ),
        ThreatSpec::Triangle { .. } | ThreatSpec::Polygon { .. } => {
            let mut vertices = threat
                .vertices()
                .map(<[Point2]>::to_vec)
                .unwrap_or_default();
            if signed_area(&vertices) < 0.0 {
                vertices.reverse();
            }
            Outline {
                vertices,
                chord_error_m: 0.0,
            }
        }
    }
}

/// The number of vertices of the polygon circumscribing an ellipse of semi-major axis
/// `semi_major_m` within [`THREAT_CHORD_ERROR_M`] of it.
pub fn outline_vertex_count(semi_major_m: f64) -> usize {
    // a (sec(pi / n) - 1) <= e  <=>  pi / n <= acos(a / (a + e)).
    let half_angle = (semi_major_m / (semi_major_m + THREAT_CHORD_ERROR_M)).acos();
    let n = (PI / half_angle).ceil();
    // n is finite and positive for any positive axis (half_angle in (0, pi / 2)).
    if n.is_finite() && n > 0.0 {
        (n as usize).max(MIN_OUTLINE_VERTICES)
    } else {
        MIN_OUTLINE_VERTICES
    }
}

fn circumscribed_ellipse(
    center: Point2,
    semi_major_m: f64,
    semi_minor_m: f64,
    azimuth_rad: f64,
) -> Outline {
    let n = outline_vertex_count(semi_major_m);
    let step = TAU / n as f64;
    let scale = 1.0 / (step / 2.0).cos();
    let (sin_az, cos_az) = azimuth_rad.sin_cos();
    let vertices = (0..n)
        .map(|k| {
            let (s, c) = (step * k as f64).sin_cos();
            let (u, v) = (semi_major_m * c * scale, semi_minor_m * s * scale);
            Point2::new(
                center.x + u * cos_az - v * sin_az,
                center.y + u * sin_az + v * cos_az,
            )
        })
        .collect();
    Outline {
        vertices,
        chord_error_m: semi_major_m * (scale - 1.0),
    }
}

fn signed_area(vertices: &[Point2]) -> f64 {
    let n = vertices.len();
    (0..n)
        .map(|i| {
            let (a, b) = (vertices[i], vertices[(i + 1) % n]);
            a.x * b.y - b.x * a.y
        })
        .sum::<f64>()
        / 2.0
}

/// The number of equal chords an arc of radius `radius_m` sweeping `sweep_rad` is cut into
/// so that every chord stays within `max_chord_error_m` of the arc: a chord spanning the
/// angle `t` is at most `r (1 - cos(t / 2))` from its arc (the sagitta), so `t` is at most
/// `2 acos(1 - e / r)` (and at most pi, where the sagitta is `r`).
pub fn arc_chord_count(radius_m: f64, sweep_rad: f64, max_chord_error_m: f64) -> usize {
    let max_angle = if max_chord_error_m >= radius_m {
        PI
    } else {
        (2.0 * (1.0 - max_chord_error_m / radius_m).acos()).min(PI)
    };
    let n = (sweep_rad.abs() / max_angle).ceil();
    if n.is_finite() && n >= 1.0 {
        n as usize
    } else {
        1
    }
}

/// The polyline through `prims` (start point first) whose chords stay within
/// `max_chord_error_m` of the path: segment ends, and arcs cut as [`arc_chord_count`] says.
pub fn path_polyline(prims: &[Primitive], max_chord_error_m: f64) -> Vec<Point2> {
    let mut points = Vec::new();
    if let Some(first) = prims.first() {
        points.push(first.start_point());
    }
    for p in prims {
        push_primitive_points(&mut points, p, max_chord_error_m);
    }
    points
}

/// Appends the points after the start of `prim` (its end last), as in [`path_polyline`].
pub fn push_primitive_points(points: &mut Vec<Point2>, prim: &Primitive, max_chord_error_m: f64) {
    match prim {
        Primitive::Segment(s) => points.push(s.end),
        Primitive::Arc(a) => {
            let n = arc_chord_count(a.radius_m, a.sweep_rad, max_chord_error_m);
            let step = a.sweep_rad / n as f64;
            points.extend((1..=n).map(|k| a.point_at_angle(a.start_angle_rad + step * k as f64)));
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use proptest::prelude::*;
    use sead_geom::Arc;

    use super::*;

    /// Distance from `p` to the polyline `line`.
    pub(crate) fn distance_to_polyline(p: Point2, line: &[Point2]) -> f64 {
        line.windows(2)
            .map(|w| {
                let d = w[1] - w[0];
                let t =
                    ((p - w[0]).dot(d) / d.length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
                (w[0] + d * t).distance(p)
            })
            .fold(f64::INFINITY, f64::min)
    }

    fn ellipse_point(c: Point2, a: f64, b: f64, az: f64, t: f64) -> Point2 {
        let (u, v) = (a * t.cos(), b * t.sin());
        Point2::new(
            c.x + u * az.cos() - v * az.sin(),
            c.y + u * az.sin() + v * az.cos(),
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// The circumscribed outline contains the ellipse and stays within its stated
        /// chord error of it (dense sampling both ways).
        #[test]
        fn ellipse_outline_contains_the_ellipse_within_its_chord_error(
            cx in -5e4f64..5e4, cy in -5e4f64..5e4, b in 50.0f64..5000.0,
            sigma in 1.0f64..4.0, az in -3.2f64..3.2,
        ) {
            let (c, a) = (Point2::new(cx, cy), b * sigma);
            let o = circumscribed_ellipse(c, a, b, az);
            prop_assert!(o.chord_error_m <= THREAT_CHORD_ERROR_M);
            let mut ring = o.vertices.clone();
            ring.push(o.vertices[0]);
            let n = o.vertices.len();
            for k in 0..4000 {
                let t = TAU * f64::from(k) / 4000.0;
                let p = ellipse_point(c, a, b, az, t);
                // Inside the convex outline: left of every counter-clockwise edge.
                for w in ring.windows(2) {
                    let cross = (w[1].x - w[0].x) * (p.y - w[0].y) - (w[1].y - w[0].y) * (p.x - w[0].x);
                    prop_assert!(cross >= -1e-6 * a, "ellipse point outside the outline");
                }
                prop_assert!(distance_to_polyline(p, &ring) <= o.chord_error_m + 1e-6);
            }
            // Every outline point is within the chord error of the ellipse: its distance
            // to the ellipse, by a coarse scan refined by ternary search.
            let distance = |q: Point2, t: f64| ellipse_point(c, a, b, az, t).distance(q);
            for w in ring.windows(2) {
                for j in 0..=4 {
                    let q = w[0] + (w[1] - w[0]) * (f64::from(j) / 4.0);
                    let step = TAU / 720.0;
                    let coarse = (0..720)
                        .map(|k| step * f64::from(k))
                        .min_by(|&s, &t| distance(q, s).total_cmp(&distance(q, t)))
                        .unwrap_or(0.0);
                    let (mut lo, mut hi) = (coarse - step, coarse + step);
                    for _ in 0..100 {
                        let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
                        if distance(q, m1) < distance(q, m2) { hi = m2 } else { lo = m1 }
                    }
                    prop_assert!(distance(q, lo) <= o.chord_error_m + 1e-6);
                }
            }
            prop_assert!(n >= MIN_OUTLINE_VERTICES);
        }

        /// Every point of an arc lies within the chord error of its polyline, and every
        /// chord point within the chord error of the arc (the bound of arc_chord_count).
        #[test]
        fn arc_polyline_stays_within_the_chord_error(
            r in 1.0f64..5000.0, sweep in -20.0f64..20.0, start in -3.2f64..3.2,
            e in 0.5f64..50.0,
        ) {
            let arc = Arc { center: Point2::new(100.0, -200.0), radius_m: r, start_angle_rad: start, sweep_rad: sweep };
            let line = path_polyline(&[Primitive::Arc(arc)], e);
            prop_assert!(line.len() >= 2);
            for k in 0..=2000 {
                let p = arc.point_at_angle(start + sweep * f64::from(k) / 2000.0);
                prop_assert!(distance_to_polyline(p, &line) <= e + 1e-9);
            }
            for w in line.windows(2) {
                let mid = w[0] + (w[1] - w[0]) * 0.5;
                prop_assert!(r - mid.distance(arc.center) <= e + 1e-9);
            }
        }
    }

    #[test]
    fn polygon_outlines_are_exact_and_counter_clockwise() {
        let clockwise = ThreatSpec::Polygon {
            vertices_m: vec![[0.0, 0.0], [0.0, 100.0], [100.0, 100.0], [100.0, 0.0]],
        };
        let o = threat_outline(&Threat::from_spec(&clockwise).unwrap_or_else(|e| panic!("{e}")));
        assert_eq!(o.chord_error_m, 0.0);
        assert_eq!(o.vertices.len(), 4);
        assert!(signed_area(&o.vertices) > 0.0);
    }
}
