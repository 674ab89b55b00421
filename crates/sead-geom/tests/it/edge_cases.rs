//! Named edge cases: tangency, ends on the boundary, inside without touching, zero length,
//! full turns, thin ellipses, triangle vertices, rounded margins.

use core::f64::consts::{FRAC_PI_2, PI, TAU};

use sead_geom::testing::{ContractConfig, check_primitive};
use sead_geom::{ARC_TOLERANCE_M, Arc, Point2, Primitive, Segment, Threat, ThreatSpec};

fn circle(x: f64, y: f64, r: f64) -> Threat {
    Threat::from_spec(&ThreatSpec::Circle {
        center_m: [x, y],
        radius_m: r,
    })
    .unwrap()
}

fn square(m: f64) -> Threat {
    Threat::from_spec_with_margin(
        &ThreatSpec::Polygon {
            vertices_m: vec![[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]],
        },
        m,
    )
    .unwrap()
}

fn ellipse(r: f64, sigma: f64, m: f64) -> Threat {
    Threat::from_spec_with_margin(
        &ThreatSpec::Ellipse {
            center_m: [0.0, 0.0],
            semi_minor_m: r,
            axis_ratio: sigma,
            azimuth_rad: 0.0,
        },
        m,
    )
    .unwrap()
}

fn triangle() -> Threat {
    Threat::from_spec(&ThreatSpec::Triangle {
        center_m: [3.0, -2.0],
        side_m: 6.0,
        azimuth_rad: 0.4,
    })
    .unwrap()
}

fn seg(a: (f64, f64), b: (f64, f64)) -> Primitive {
    Segment::new(a.into(), b.into()).into()
}

fn all_shapes() -> Vec<Threat> {
    let mut v = Vec::new();
    for m in [0.0, 0.7] {
        v.push(circle(0.0, 0.0, 2.0).with_margin(m).unwrap());
        v.push(square(m));
        v.push(ellipse(1.0, 3.0, m));
        v.push(triangle().with_margin(m).unwrap());
    }
    v
}

#[test]
fn tangent_segment_does_not_intersect() {
    let c = circle(0.0, 0.0, 1.0);
    let s = seg((-2.0, 1.0), (2.0, 1.0));
    assert!(!c.intersects(&s));
    assert_eq!(c.exposure_m(&s), 0.0);
    assert_eq!(c.primitive_clearance_m(&s), 0.0);
    // Along a square's edge, and touching an ellipse at its co-vertex.
    let sq = square(0.0);
    let along = seg((-3.0, 1.0), (3.0, 1.0));
    assert!(!sq.intersects(&along));
    assert_eq!(sq.exposure_m(&along), 0.0);
    let e = ellipse(1.0, 2.0, 0.0);
    assert!(!e.intersects(&along));
    assert_eq!(e.exposure_m(&along), 0.0);
    assert!(e.primitive_clearance_m(&along).abs() < 1e-12);
    // A segment along a triangle edge, vertex to vertex.
    let t = triangle();
    let v = t.vertices().unwrap().to_vec();
    let edge: Primitive = Segment::new(v[0], v[1]).into();
    assert!(!t.intersects(&edge));
    assert!(t.exposure_m(&edge) < 1e-12);
}

#[test]
fn tangent_segment_to_inflated_shapes_does_not_intersect() {
    // Square with margin 1: the rounded corner at (1, 1) has radius 1.
    let sq = square(1.0);
    // The tangent line to the corner disc at 45 degrees: x + y = 2 + sqrt 2.
    let k = 2.0 + 2f64.sqrt();
    let s = seg((k - 3.0, 3.0), (k, 0.0));
    let c = sq.primitive_clearance_m(&s);
    assert!(c.abs() < 1e-9, "{c}");
    assert!(sq.exposure_m(&s) < 1e-6);
    // Ellipse a=2, b=1 with margin 0.5: the line y = 1.5 touches the offset curve.
    let e = ellipse(1.0, 2.0, 0.5);
    let s = seg((-5.0, 1.5), (5.0, 1.5));
    assert!(!e.intersects(&s));
    assert!(e.exposure_m(&s) < 1e-6);
    assert!(e.primitive_clearance_m(&s).abs() < 1e-12);
}

#[test]
fn segment_ending_exactly_on_boundary() {
    let c = circle(0.0, 0.0, 1.0);
    let s = seg((-3.0, 0.0), (-1.0, 0.0));
    assert!(!c.intersects(&s));
    assert_eq!(c.exposure_m(&s), 0.0);
    let s = seg((-3.0, 0.0), (0.0, 0.0));
    assert!(c.intersects(&s));
    assert!((c.exposure_m(&s) - 1.0).abs() < 1e-15);
    let sq = square(0.0);
    let s = seg((-3.0, 0.0), (-1.0, 0.0));
    assert!(!sq.intersects(&s));
    assert_eq!(sq.exposure_m(&s), 0.0);
    let e = ellipse(1.0, 2.0, 0.0);
    assert!(!e.intersects(&seg((-3.0, 0.0), (-2.0, 0.0))));
    assert!(!e.intersects(&seg((0.0, 3.0), (0.0, 1.0))));
}

#[test]
fn segment_inside_without_touching_boundary() {
    for t in all_shapes() {
        let s = seg((-0.2, 0.1), (0.3, -0.1));
        let len = s.length_m();
        assert!(t.intersects(&s) || t.kind() == sead_geom::ThreatKind::Triangle);
        if t.intersects(&s) && t.contains(s.start_point()) && t.contains(s.end_point()) {
            assert!((t.exposure_m(&s) - len).abs() < 1e-12, "{t:?}");
            assert!(t.primitive_clearance_m(&s) < 0.0);
        }
    }
    let c = circle(0.0, 0.0, 10.0);
    let s = seg((-1.0, 0.0), (1.0, 0.0));
    assert_eq!(c.exposure_m(&s), 2.0);
    assert_eq!(c.primitive_clearance_m(&s), -10.0);
    let e = ellipse(1.0, 20.0, 0.0);
    let s = seg((-5.0, 0.0), (5.0, 0.0));
    assert_eq!(e.exposure_m(&s), 10.0);
    assert!((e.primitive_clearance_m(&s) + 1.0).abs() < 1e-9);
    let sq = square(0.5);
    let s = seg((-0.5, 0.0), (0.5, 0.0));
    assert_eq!(sq.exposure_m(&s), 1.0);
    assert!((sq.primitive_clearance_m(&s) + 1.5).abs() < 1e-12);
}

#[test]
fn zero_length_segments_and_arcs() {
    for t in all_shapes() {
        for p in [
            Point2::new(0.0, 0.0),
            Point2::new(50.0, 3.0),
            Point2::new(0.9, 0.2),
        ] {
            let s = seg((p.x, p.y), (p.x, p.y));
            assert_eq!(t.intersects(&s), t.contains(p), "{t:?} {p:?}");
            assert_eq!(t.exposure_m(&s), 0.0);
            let c = t.primitive_clearance_m(&s);
            assert!((c - t.clearance_m(p)).abs() < 1e-12, "{t:?} {p:?}");
            let a: Primitive = Arc::new(p - sead_geom::Vec2::new(1.0, 0.0), 1.0, 0.0, 0.0).into();
            assert_eq!(t.exposure_m(&a), 0.0);
            assert_eq!(t.intersects(&a), t.contains(a.start_point()));
        }
    }
}

#[test]
fn full_turn_arcs() {
    let c = circle(5.0, 0.0, 1.0);
    let full: Primitive = Arc::new(Point2::ORIGIN, 5.0, 1.0, TAU).into();
    let alpha = (49.0f64 / 50.0).acos();
    assert!((c.exposure_m(&full) - 10.0 * alpha).abs() < 1e-12);
    let two: Primitive = Arc::new(Point2::ORIGIN, 5.0, 1.0, -2.0 * TAU).into();
    assert!((c.exposure_m(&two) - 20.0 * alpha).abs() < 1e-12);
    for t in all_shapes() {
        for (r, sweep) in [(1.5, TAU), (0.5, -TAU), (2.2, 3.0 * TAU)] {
            let a: Primitive = Arc::new(Point2::new(0.3, -0.2), r, 0.7, sweep).into();
            check_primitive(&t, &a, &ContractConfig::default()).unwrap();
            let once: Primitive =
                Arc::new(Point2::new(0.3, -0.2), r, 0.7, sweep.signum() * TAU).into();
            let loops = (sweep.abs() / TAU).round();
            assert!((t.exposure_m(&a) - loops * t.exposure_m(&once)).abs() < 1e-7 * loops);
        }
    }
}

#[test]
fn tangent_arcs_do_not_intersect() {
    // Externally tangent at (0, 1).
    let c = circle(0.0, 0.0, 1.0);
    let a: Primitive = Arc::new(Point2::new(0.0, 3.0), 2.0, -PI, PI).into();
    assert!(!c.intersects(&a));
    assert_eq!(c.exposure_m(&a), 0.0);
    // On the boundary itself.
    let on: Primitive = Arc::new(Point2::ORIGIN, 1.0, 0.3, 2.0).into();
    assert!(!c.intersects(&on));
    assert_eq!(c.exposure_m(&on), 0.0);
    // Tangent to the square's top edge from above at (0, 1).
    let sq = square(0.0);
    let a: Primitive = Arc::new(Point2::new(0.0, 2.0), 1.0, -PI, PI).into();
    assert!(!sq.intersects(&a));
    assert!(sq.exposure_m(&a) <= 2.0 * ARC_TOLERANCE_M);
    assert!(sq.primitive_clearance_m(&a).abs() <= 2.0 * ARC_TOLERANCE_M);
    // Tangent to an ellipse (a = 2, b = 1) at its co-vertex, from outside.
    let e = ellipse(1.0, 2.0, 0.0);
    let a: Primitive = Arc::new(Point2::new(0.0, 4.0), 3.0, -PI, PI).into();
    assert!(!e.intersects(&a));
    assert!(e.exposure_m(&a) <= 2.0 * ARC_TOLERANCE_M);
    let cl = e.primitive_clearance_m(&a);
    assert!((0.0..=2.0 * ARC_TOLERANCE_M).contains(&cl), "{cl}");
    // And to its offset by 0.5 (touching at (0, 1.5)).
    let e = ellipse(1.0, 2.0, 0.5);
    let a: Primitive = Arc::new(Point2::new(0.0, 4.5), 3.0, -PI, PI).into();
    assert!(e.exposure_m(&a) <= 2.0 * ARC_TOLERANCE_M);
    assert!(e.primitive_clearance_m(&a).abs() <= 2.0 * ARC_TOLERANCE_M);
}

#[test]
fn thin_ellipse_sigma_20() {
    let e = ellipse(1.0, 20.0, 0.0);
    assert!((e.exposure_m(&seg((0.0, -5.0), (0.0, 5.0))) - 2.0).abs() < 1e-12);
    assert!((e.exposure_m(&seg((-30.0, 0.0), (30.0, 0.0))) - 40.0).abs() < 1e-12);
    let y: f64 = 0.99;
    let expected = 40.0 * (1.0 - y * y).sqrt();
    assert!((e.exposure_m(&seg((-30.0, y), (30.0, y))) - expected).abs() < 1e-9);
    assert!((e.clearance_m(Point2::new(0.0, 3.0)) - 2.0).abs() < 1e-12);
    assert!((e.clearance_m(Point2::new(25.0, 0.0)) - 5.0).abs() < 1e-12);
    // Deep inside along the major axis the nearest boundary is about b away.
    assert!((e.clearance_m(Point2::new(0.0, 0.0)) + 1.0).abs() < 1e-12);
    let inflated = ellipse(1.0, 20.0, 0.5);
    assert!((inflated.exposure_m(&seg((0.0, -5.0), (0.0, 5.0))) - 3.0).abs() < 1e-9);
    assert!((inflated.exposure_m(&seg((-30.0, 0.0), (30.0, 0.0))) - 41.0).abs() < 1e-9);
    let cfg = ContractConfig::default();
    for prim in [
        seg((-25.0, 0.8), (25.0, -0.8)),
        seg((19.0, -3.0), (19.9, 3.0)),
        Arc::new(Point2::new(0.0, -30.0), 30.5, FRAC_PI_2 - 1.0, 2.0).into(),
        Arc::new(Point2::new(18.0, 0.0), 2.5, 0.0, TAU).into(),
    ] {
        check_primitive(&e, &prim, &cfg).unwrap();
        check_primitive(&inflated, &prim, &cfg).unwrap();
    }
}

#[test]
fn points_on_triangle_vertices_are_outside() {
    for az in [0.0, 0.4, 1.0, -2.5, PI] {
        let t = Threat::from_spec(&ThreatSpec::Triangle {
            center_m: [1e4, -3e3],
            side_m: 700.0,
            azimuth_rad: az,
        })
        .unwrap();
        let verts = t.vertices().unwrap().to_vec();
        assert_eq!(verts.len(), 3);
        for v in &verts {
            assert!(!t.contains(*v));
            assert!(t.clearance_m(*v) >= 0.0);
            assert!(t.clearance_m(*v) < 1e-9);
        }
        // Azimuth: the first vertex lies in the azimuth direction from the centroid.
        let dir = (verts[0] - Point2::new(1e4, -3e3)).angle();
        assert!(sead_geom::angle::angle_diff(dir, az).abs() < 1e-12);
        // Side length.
        assert!((verts[0].distance(verts[1]) - 700.0).abs() < 1e-9);
        // Centroid inside, depth = inradius.
        let inradius = 700.0 / (2.0 * 3f64.sqrt());
        assert!((t.clearance_m(Point2::new(1e4, -3e3)) + inradius).abs() < 1e-9);
    }
}

#[test]
fn polygon_margin_is_rounded_not_mitred() {
    let sq = square(1.0);
    assert!(sq.contains(Point2::new(1.7, 1.7)));
    assert!(!sq.contains(Point2::new(1.75, 1.75)));
    assert!((sq.clearance_m(Point2::new(2.0, 2.0)) - (2f64.sqrt() - 1.0)).abs() < 1e-12);
    assert!((sq.clearance_m(Point2::new(3.0, 0.0)) - 1.0).abs() < 1e-12);
    assert!((sq.clearance_m(Point2::new(0.5, 0.0)) + 1.5).abs() < 1e-12);
    let aabb = sq.aabb();
    assert_eq!(aabb.min, Point2::new(-2.0, -2.0));
}

#[test]
fn ellipse_margin_is_the_exact_offset_curve() {
    let e = ellipse(1.0, 3.0, 0.4);
    // Points on the parallel curve: an ellipse point plus 0.4 along its normal.
    for k in 0..32 {
        let t = k as f64 * TAU / 32.0;
        let (s, c) = t.sin_cos();
        let p = Point2::new(3.0 * c, s);
        let n = sead_geom::Vec2::new(c / 3.0, s).normalized().unwrap();
        let q = p + n * 0.4;
        assert!(e.clearance_m(q).abs() < 1e-9, "{k}: {}", e.clearance_m(q));
        assert!(e.contains(p + n * 0.399));
        assert!(!e.contains(p + n * 0.401));
    }
}

#[test]
fn inflated_thin_triangle_chord_ignores_missed_base() {
    // Found by the deep property run: the line misses the base triangle, whose empty
    // chord must not widen the chord of the rounded region.
    let spec = ThreatSpec::Polygon {
        vertices_m: vec![
            [-32.28790731013203, -23.072468317321384],
            [-35.28089234962883, -14.030954760887893],
            [-39.344238843152624, -10.076981615423268],
        ],
    };
    let t = Threat::from_spec_with_margin(&spec, 4.741149092376567).unwrap();
    let s = seg(
        (-74.54831815691117, 19.00886311880697),
        (-25.635863684723518, -14.840964711459504),
    );
    check_primitive(&t, &s, &ContractConfig::default()).unwrap();
    assert!((t.exposure_m(&s) - 8.2213).abs() < 1e-3);
}

#[test]
fn long_arc_through_thin_ellipse_finds_deepest_point() {
    // Found by the deep property run: the arc passes near the centre (depth about b);
    // the branch and bound must not stop at a shallow local minimum.
    let spec = ThreatSpec::Ellipse {
        center_m: [-7.296972718760156, 11.230703056343485],
        semi_minor_m: 9.686981873445648,
        axis_ratio: 7.458280567802039,
        azimuth_rad: 0.8997364671873135,
    };
    let t = Threat::from_spec(&spec).unwrap();
    let arc: Primitive = Arc::new(
        Point2::new(-4.93269827572872, -34.65897597118091),
        47.68272836033671,
        0.0,
        -5.6673583525125935,
    )
    .into();
    check_primitive(&t, &arc, &ContractConfig::default()).unwrap();
    assert!((t.primitive_clearance_m(&arc) + 9.68208).abs() < 1e-4);
}
