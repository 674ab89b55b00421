//! The paper's threat model (Sec. 2.3, Table 1), its ATPP (Sec. 4.1, Eqs. 4-6) and ATPS
//! (Sec. 4.2, Algorithm 2) against our exact predicates.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use sead_geom::{Point2, Primitive, Segment, Threat, ThreatSpec, Vec2};

/// Paper Eqs. (4)-(6): barycentric coordinates of `a` in the triangle `p1 p2 p3`, inside
/// when `u, w >= 0` and `u + w <= 1` (closed).
fn atpp_triangle(p: [Point2; 3], a: Point2) -> bool {
    let (v0, v1, v2) = (p[2] - p[0], p[1] - p[0], a - p[0]);
    let (d00, d01, d11, d20, d21) = (v0.dot(v0), v0.dot(v1), v1.dot(v1), v2.dot(v0), v2.dot(v1));
    let den = d00 * d11 - d01 * d01;
    let u = (d11 * d20 - d01 * d21) / den;
    let w = (d00 * d21 - d01 * d20) / den;
    u >= 0.0 && w >= 0.0 && u + w <= 1.0
}

/// Paper Sec. 4.1: the focal-distance test of an ellipse (closed).
fn atpp_ellipse(c: Point2, a: f64, b: f64, az: f64, p: Point2) -> bool {
    let f = (a * a - b * b).sqrt();
    let u = Vec2::from_angle(az);
    p.distance(c + u * f) + p.distance(c - u * f) <= 2.0 * a
}

#[test]
fn table1_threat_parameters() {
    // Circle: radius; triangle: side length; ellipse: semi-minor r, semi-major sigma r.
    let c = Threat::from_spec(&ThreatSpec::Circle {
        center_m: [0.0, 0.0],
        radius_m: 2.0,
    })
    .unwrap();
    assert!((c.clearance_m(Point2::ORIGIN) + 2.0).abs() < 1e-15);
    let e = Threat::from_spec(&ThreatSpec::Ellipse {
        center_m: [0.0, 0.0],
        semi_minor_m: 2.0,
        axis_ratio: 3.0,
        azimuth_rad: 0.5,
    })
    .unwrap();
    let major = Vec2::from_angle(0.5);
    assert!(e.clearance_m(Point2::ORIGIN + major * 6.0).abs() < 1e-12);
    assert!(e.clearance_m(Point2::ORIGIN + major.perp() * 2.0).abs() < 1e-12);
    let t = Threat::from_spec(&ThreatSpec::Triangle {
        center_m: [0.0, 0.0],
        side_m: 3.0,
        azimuth_rad: 0.5,
    })
    .unwrap();
    let v = t.vertices().unwrap();
    for i in 0..3 {
        assert!((v[i].distance(v[(i + 1) % 3]) - 3.0).abs() < 1e-12);
    }
}

#[test]
fn atpp_agrees_with_contains_off_the_boundary() {
    // The paper's regions are closed, ours open: they may differ only on the boundary.
    let mut rng = Pcg64::seed_from_u64(41);
    for _ in 0..200 {
        let c = Point2::new(rng.random_range(-10.0..10.0), rng.random_range(-10.0..10.0));
        let az = rng.random_range(-3.2..3.2);
        let tri = Threat::from_spec(&ThreatSpec::Triangle {
            center_m: c.to_array(),
            side_m: rng.random_range(1.0..8.0),
            azimuth_rad: az,
        })
        .unwrap();
        let v = tri.vertices().unwrap();
        let verts = [v[0], v[1], v[2]];
        let (b, sigma) = (rng.random_range(0.5..3.0), rng.random_range(1.05..6.0));
        let ell = Threat::from_spec(&ThreatSpec::Ellipse {
            center_m: c.to_array(),
            semi_minor_m: b,
            axis_ratio: sigma,
            azimuth_rad: az,
        })
        .unwrap();
        for _ in 0..50 {
            let p = c + Vec2::new(rng.random_range(-20.0..20.0), rng.random_range(-20.0..20.0));
            if tri.clearance_m(p).abs() > 1e-9 {
                assert_eq!(tri.contains(p), atpp_triangle(verts, p));
            }
            if ell.clearance_m(p).abs() > 1e-9 {
                assert_eq!(ell.contains(p), atpp_ellipse(c, sigma * b, b, az, p));
            }
        }
    }
}

#[test]
fn atps_ellipse_axis_condition_misses_corner_chords() {
    // Paper: a segment is unavailable only if the line meets the major or the minor axis
    // inside the ellipse. The line x/a + y/b = 1.3 cuts a cap off the first quadrant, yet
    // meets both axes outside the ellipse (at 1.3 a and 1.3 b).
    let (a, b) = (6.0, 2.0);
    let e = Threat::from_spec(&ThreatSpec::Ellipse {
        center_m: [0.0, 0.0],
        semi_minor_m: b,
        axis_ratio: a / b,
        azimuth_rad: 0.0,
    })
    .unwrap();
    let p = |x: f64| Point2::new(x, b * (1.3 - x / a));
    let seg: Primitive = Segment::new(p(1.0), p(6.8)).into();
    assert!(
        !e.contains(seg.start_point()) && !e.contains(seg.end_point()),
        "ATPP passes both ends"
    );
    let (q1, q2) = (Point2::new(1.3 * a, 0.0), Point2::new(0.0, 1.3 * b));
    assert!(
        !e.contains(q1) && !e.contains(q2),
        "the paper's axis condition fails"
    );
    assert!(e.intersects(&seg), "yet the segment enters the ellipse");
    assert!(e.exposure_m(&seg) > 1.0);
}

#[test]
fn atps_foot_condition_misses_segments_cutting_a_triangle_corner() {
    // Paper: Q is the foot of the perpendicular from the centre and must lie on the
    // segment. A short segment cutting a vertex obliquely has its foot elsewhere.
    let t = Threat::from_spec(&ThreatSpec::Triangle {
        center_m: [0.0, 0.0],
        side_m: 3f64.sqrt(),
        azimuth_rad: 0.0,
    })
    .unwrap();
    let through = Point2::new(0.97, 0.0);
    let u = Vec2::from_angle(115f64.to_radians());
    let seg: Primitive = Segment::new(through - u * 0.1, through + u * 0.1).into();
    assert!(
        !t.contains(seg.start_point()) && !t.contains(seg.end_point()),
        "ATPP passes both ends"
    );
    let foot_t = (Point2::ORIGIN - through).dot(u);
    assert!(
        foot_t.abs() > 0.1,
        "the foot lies off the segment, so the paper says available"
    );
    assert!(t.intersects(&seg), "yet the segment enters the triangle");
}

#[test]
fn atps_float_equality_fails_for_points_on_the_segment() {
    // `d_QAi + d_QAj - d_AiAj = 0` compared exactly: points computed on a segment often
    // miss it by a rounding error.
    let mut rng = Pcg64::seed_from_u64(7);
    let mut misses = 0;
    for _ in 0..1000 {
        let a = Point2::new(rng.random_range(-1e4..1e4), rng.random_range(-1e4..1e4));
        let b = Point2::new(rng.random_range(-1e4..1e4), rng.random_range(-1e4..1e4));
        let q = a.lerp(b, rng.random_range(0.0..1.0));
        if q.distance(a) + q.distance(b) - a.distance(b) != 0.0 {
            misses += 1;
        }
    }
    assert!(misses > 100, "{misses} of 1000");
}
