//! Named regressions of issue 16 (boundaries, tangency, arc exposure against straight
//! edges, invalid primitives).

use core::f64::consts::TAU;

use sead_geom::{Arc, GeomError, Point2, Primitive, Segment, Threat, ThreatSpec};

fn three_answers(t: &Threat, prim: &Primitive) -> (f64, bool, f64) {
    (
        t.exposure_m(prim),
        t.intersects(prim),
        t.primitive_clearance_m(prim),
    )
}

#[test]
fn segment_along_a_rotated_triangle_edge_has_no_exposure_either_way() {
    let t = Threat::from_spec(&ThreatSpec::Triangle {
        center_m: [0.0, 0.0],
        side_m: 3000.0,
        azimuth_rad: 0.1,
    })
    .unwrap();
    let v = t.vertices().unwrap().to_vec();
    assert_eq!(v[0], Point2::new(1723.3977680042015, 172.9165499254989));
    assert_eq!(v[1], Point2::new(-1011.4490089723428, 1406.0479729542894));
    let edge: Primitive = Segment::new(v[0], v[1]).into();
    for prim in [edge, edge.reversed()] {
        let (exposure, hit, clearance) = three_answers(&t, &prim);
        assert_eq!(exposure, 0.0, "{prim:?}");
        assert!(!hit);
        assert!((0.0..1e-9).contains(&clearance), "{clearance}");
    }
    // Pieces of the edge, and the edge extended past both vertices, for every edge.
    for i in 0..3 {
        let (a, b) = (v[i], v[(i + 1) % 3]);
        for (s, e) in [(0.1, 0.7), (-0.5, 1.5), (0.0, 0.5), (0.5, 1.0)] {
            let prim: Primitive = Segment::new(a.lerp(b, s), a.lerp(b, e)).into();
            for p in [prim, prim.reversed()] {
                let (exposure, hit, clearance) = three_answers(&t, &p);
                assert_eq!((exposure, hit), (0.0, false), "edge {i} {s}..{e}");
                assert!(clearance >= 0.0);
            }
        }
    }
}

#[test]
fn full_circle_touching_two_edges_of_a_rectangle_from_inside() {
    let rect = ThreatSpec::Polygon {
        vertices_m: vec![[0.0, 0.0], [4000.0, 0.0], [4000.0, 3000.0], [0.0, 3000.0]],
    };
    for offset in [0.0, 1e6] {
        let moved =
            sead_geom::testing::transform_spec(&rect, sead_geom::Vec2::new(offset, -offset), 0.0);
        let t = Threat::from_spec(&moved).unwrap();
        let center = Point2::new(2000.0 + offset, 1500.0 - offset);
        let arc: Primitive = Arc::new(center, 1500.0, 0.0, TAU).into();
        let (exposure, hit, clearance) = three_answers(&t, &arc);
        assert!((exposure - 9424.778).abs() < 1e-3, "{exposure}");
        assert!((exposure - 3000.0 * core::f64::consts::PI).abs() < 1e-6);
        assert!(hit);
        // The deepest point of the circle is about 719 m from the nearest edge.
        assert!(clearance < -700.0 && clearance > -750.0, "{clearance}");
        assert!((t.exposure_m(&arc.reversed()) - exposure).abs() < 1e-9);
    }
}

#[test]
fn arcs_tangent_to_a_triangle_edge_from_inside_and_outside() {
    let t = Threat::from_spec(&ThreatSpec::Triangle {
        center_m: [10.0, -20.0],
        side_m: 3000.0,
        azimuth_rad: 0.7,
    })
    .unwrap();
    let v = t.vertices().unwrap().to_vec();
    let (a, b) = (v[0], v[1]);
    let mid = a.lerp(b, 0.4);
    let n = (b - a).perp().normalized().unwrap() * -1.0; // outward (ccw polygon)
    for r in [50.0, 300.0] {
        // Outside, touching at `mid`: never enters.
        let out: Primitive = Arc::new(mid + n * r, r, 0.0, TAU).into();
        let (e, hit, c) = three_answers(&t, &out);
        assert_eq!((e, hit), (0.0, false));
        assert!((0.0..1e-9).contains(&c), "{c}");
        // Inside, touching at `mid`: the whole circle is inside.
        let inside: Primitive = Arc::new(mid - n * r, r, 1.0, -TAU).into();
        let (e, hit, c) = three_answers(&t, &inside);
        assert!((e - TAU * r).abs() < 1e-9 * r, "{e}");
        assert!(hit && c < 0.0);
    }
}

#[test]
fn invalid_primitives_propagate_nan() {
    let poly = Threat::from_spec(&ThreatSpec::Polygon {
        vertices_m: vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
    })
    .unwrap();
    let ell = Threat::from_spec(&ThreatSpec::Ellipse {
        center_m: [0.0, 0.0],
        semi_minor_m: 1.0,
        axis_ratio: 3.0,
        azimuth_rad: 0.0,
    })
    .unwrap();
    let nan: Primitive = Segment::new(Point2::new(f64::NAN, 0.0), Point2::new(1.0, 1.0)).into();
    let inf: Primitive =
        Segment::new(Point2::new(0.0, 0.0), Point2::new(f64::INFINITY, 1.0)).into();
    let neg: Primitive = Arc::new(Point2::new(0.2, 0.2), -1.0, 0.0, 1.0).into();
    for t in [&poly, &ell] {
        for prim in [nan, inf, neg] {
            let (e, hit, c) = three_answers(t, &prim);
            assert!(!hit, "{prim:?}");
            assert!(e.is_nan() && c.is_nan(), "{prim:?}: {e} {c}");
        }
    }
    assert!(poly.clearance_m(Point2::new(f64::NAN, 0.5)).is_nan());
    assert!(!poly.contains(Point2::new(f64::NAN, 0.5)));
    assert_eq!(
        Arc::try_new(Point2::ORIGIN, -1.0, 0.0, 1.0),
        Err(GeomError::Negative {
            field: "radius_m",
            value_m: -1.0
        })
    );
    assert_eq!(
        Arc::try_new(Point2::ORIGIN, 1.0, f64::NAN, 1.0)
            .unwrap_err()
            .field(),
        "start_angle_rad"
    );
    assert!(Arc::try_new(Point2::ORIGIN, 0.0, 0.0, 1.0).is_ok());
    assert_eq!(
        Segment::try_new(Point2::ORIGIN, Point2::new(1.0, f64::INFINITY))
            .unwrap_err()
            .field(),
        "end"
    );
}

#[test]
fn nearly_tangent_segments_to_a_thin_ellipse_give_one_answer() {
    let e = Threat::from_spec(&ThreatSpec::Ellipse {
        center_m: [3.0, -2.0],
        semi_minor_m: 1.0,
        axis_ratio: 20.0,
        azimuth_rad: 0.3,
    })
    .unwrap();
    let axis = sead_geom::Vec2::from_angle(0.3);
    let normal = axis.perp();
    let c = Point2::new(3.0, -2.0);
    for k in -40..40 {
        let depth = 10f64.powf(-9.0 - 0.1 * k as f64).copysign(k as f64);
        let base = c + normal * (1.0 - depth);
        for half in [30.0, 3000.0] {
            let seg: Primitive =
                Segment::new(base - axis * half, base + axis * (half * 0.7)).into();
            for prim in [seg, seg.reversed()] {
                let (ex, hit, cl) = three_answers(&e, &prim);
                assert_eq!(ex > 0.0, hit, "depth {depth} half {half}: {ex}");
                assert_eq!(cl < 0.0, hit, "depth {depth}: {cl}");
            }
            assert_eq!(e.exposure_m(&seg), e.exposure_m(&seg.reversed()));
        }
    }
}
