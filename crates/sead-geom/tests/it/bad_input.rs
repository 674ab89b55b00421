//! Bad input returns a typed error, never a panic.

use sead_geom::{GeomError, Threat, ThreatField, ThreatSpec};

fn circle(x: f64, r: f64) -> ThreatSpec {
    ThreatSpec::Circle {
        center_m: [x, 0.0],
        radius_m: r,
    }
}

fn ellipse(r: f64, sigma: f64) -> ThreatSpec {
    ThreatSpec::Ellipse {
        center_m: [0.0, 0.0],
        semi_minor_m: r,
        axis_ratio: sigma,
        azimuth_rad: 0.0,
    }
}

fn polygon(v: &[[f64; 2]]) -> ThreatSpec {
    ThreatSpec::Polygon {
        vertices_m: v.to_vec(),
    }
}

#[test]
fn nan_and_infinite_numbers_are_rejected() {
    assert!(matches!(
        Threat::from_spec(&circle(f64::NAN, 1.0)),
        Err(GeomError::NotFinite { .. })
    ));
    assert!(matches!(
        Threat::from_spec(&circle(0.0, f64::INFINITY)),
        Err(GeomError::NotFinite { .. })
    ));
    let t = ThreatSpec::Triangle {
        center_m: [0.0, 0.0],
        side_m: 1.0,
        azimuth_rad: f64::NAN,
    };
    assert!(matches!(
        Threat::from_spec(&t),
        Err(GeomError::NotFinite {
            field: "azimuth_rad",
            ..
        })
    ));
    assert!(matches!(
        Threat::from_spec(&ellipse(1.0, f64::NAN)),
        Err(GeomError::NotFinite { .. })
    ));
    assert!(matches!(
        Threat::from_spec(&polygon(&[[0.0, 0.0], [1.0, f64::NAN], [0.0, 1.0]])),
        Err(GeomError::NotFinite { .. })
    ));
}

#[test]
fn non_positive_sizes_are_rejected() {
    assert_eq!(
        Threat::from_spec(&circle(0.0, -1.0)),
        Err(GeomError::NotPositive {
            field: "radius_m",
            value_m: -1.0
        })
    );
    assert!(matches!(
        Threat::from_spec(&circle(0.0, 0.0)),
        Err(GeomError::NotPositive { .. })
    ));
    let t = ThreatSpec::Triangle {
        center_m: [0.0, 0.0],
        side_m: 0.0,
        azimuth_rad: 0.0,
    };
    assert!(matches!(
        Threat::from_spec(&t),
        Err(GeomError::NotPositive {
            field: "side_m",
            ..
        })
    ));
    assert!(matches!(
        Threat::from_spec(&ellipse(-2.0, 3.0)),
        Err(GeomError::NotPositive { .. })
    ));
}

#[test]
fn axis_ratio_not_above_one_is_rejected() {
    for sigma in [1.0, 0.5, 0.0, -3.0] {
        assert_eq!(
            Threat::from_spec(&ellipse(1.0, sigma)),
            Err(GeomError::AxisRatioNotAboveOne { sigma })
        );
    }
    assert!(Threat::from_spec(&ellipse(1.0, 1.0 + 1e-12)).is_ok());
}

#[test]
fn bad_polygons_are_rejected() {
    assert_eq!(
        Threat::from_spec(&polygon(&[[0.0, 0.0], [1.0, 0.0]])),
        Err(GeomError::TooFewVertices { count: 2 })
    );
    assert_eq!(
        Threat::from_spec(&polygon(&[])),
        Err(GeomError::TooFewVertices { count: 0 })
    );
    // A dart (non-convex).
    let dart = [[0.0, 0.0], [2.0, 1.0], [0.0, 2.0], [0.5, 1.0]];
    assert!(matches!(
        Threat::from_spec(&polygon(&dart)),
        Err(GeomError::NotConvex { .. })
    ));
    // A bow tie (self-intersecting).
    let bow = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
    assert!(matches!(
        Threat::from_spec(&polygon(&bow)),
        Err(GeomError::NotConvex { .. })
    ));
    // A pentagram: every turn has the same sign but it winds twice.
    let star: Vec<[f64; 2]> = (0..5)
        .map(|k| {
            let a = k as f64 * 2.0 * core::f64::consts::TAU / 5.0;
            [a.cos(), a.sin()]
        })
        .collect();
    assert!(matches!(
        Threat::from_spec(&polygon(&star)),
        Err(GeomError::NotConvex { .. })
    ));
    // Collinear and repeated vertices.
    let collinear = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.0, 1.0]];
    assert!(matches!(
        Threat::from_spec(&polygon(&collinear)),
        Err(GeomError::NotConvex { .. })
    ));
    let repeated = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
    assert!(matches!(
        Threat::from_spec(&polygon(&repeated)),
        Err(GeomError::NotConvex { .. })
    ));
    let flat = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]];
    assert!(matches!(
        Threat::from_spec(&polygon(&flat)),
        Err(GeomError::NotConvex { .. })
    ));
    // Both orientations of a good polygon are accepted.
    let ccw = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let cw: Vec<[f64; 2]> = ccw.iter().rev().copied().collect();
    let a = Threat::from_spec(&polygon(&ccw)).unwrap();
    let b = Threat::from_spec(&polygon(&cw)).unwrap();
    assert!(a.contains([0.5, 0.5].into()) && b.contains([0.5, 0.5].into()));
}

#[test]
fn bad_margins_are_rejected() {
    let t = Threat::from_spec(&circle(0.0, 1.0)).unwrap();
    assert_eq!(
        t.with_margin(-0.5),
        Err(GeomError::Negative {
            field: "margin_m",
            value_m: -0.5
        })
    );
    assert!(matches!(
        t.with_margin(f64::NAN),
        Err(GeomError::NotFinite { .. })
    ));
    assert!(matches!(
        ThreatField::from_specs(&[], -1.0),
        Err(GeomError::Negative { .. })
    ));
    assert!(matches!(
        ThreatField::from_specs(&[circle(0.0, 1.0), circle(0.0, -1.0)], 0.0),
        Err(GeomError::NotPositive { .. })
    ));
    let f = ThreatField::from_specs(&[circle(0.0, 1.0)], 0.0).unwrap();
    assert!(matches!(
        f.with_margin(-1.0),
        Err(GeomError::Negative { .. })
    ));
}

#[test]
fn errors_name_the_field_at_fault() {
    let tri = |y: f64, side_m: f64, azimuth_rad: f64| ThreatSpec::Triangle {
        center_m: [0.0, y],
        side_m,
        azimuth_rad,
    };
    let field = |spec: &ThreatSpec| Threat::from_spec(spec).unwrap_err().field();
    assert_eq!(field(&tri(f64::NAN, 9.0, 0.0)), "center_m");
    assert_eq!(field(&tri(0.0, -1.0, 0.0)), "side_m");
    assert_eq!(field(&tri(0.0, 1.0, f64::INFINITY)), "azimuth_rad");
    assert_eq!(field(&circle(0.0, 0.0)), "radius_m");
    assert_eq!(field(&ellipse(f64::NAN, 2.0)), "semi_minor_m");
    assert_eq!(field(&ellipse(1.0, 0.5)), "axis_ratio");
    assert_eq!(field(&ellipse(1e300, 1e10)), "axis_ratio");
    let bad = polygon(&[[0.0, 0.0], [1.0, 0.0], [f64::INFINITY, 1.0]]);
    let e = Threat::from_spec(&bad).unwrap_err();
    assert_eq!((e.field(), e.vertex_index()), ("vertices_m", Some(2)));
    let dart = polygon(&[[0.0, 0.0], [2.0, 1.0], [0.0, 2.0], [0.5, 1.0]]);
    let e = Threat::from_spec(&dart).unwrap_err();
    assert_eq!(e.field(), "vertices_m");
    assert!(e.vertex_index().is_some());
    assert_eq!(field(&polygon(&[[0.0, 0.0]])), "vertices_m");
    let t = Threat::from_spec(&circle(0.0, 1.0)).unwrap();
    assert_eq!(t.with_margin(-1.0).unwrap_err().field(), "margin_m");
    assert_eq!(t.with_margin(f64::NAN).unwrap_err().field(), "margin_m");
}

#[test]
fn errors_carry_readable_messages() {
    let e = Threat::from_spec(&circle(0.0, -2.0)).unwrap_err();
    assert_eq!(e.to_string(), "radius_m must be positive, got -2 m");
}

#[test]
fn non_finite_primitives_neither_panic_nor_hang() {
    use sead_geom::{Arc, Point2, Primitive, Segment};
    let specs = [
        circle(0.0, 1.0),
        ellipse(1.0, 3.0),
        polygon(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]),
        ThreatSpec::Triangle {
            center_m: [0.0, 0.0],
            side_m: 1.0,
            azimuth_rad: 0.0,
        },
    ];
    let prims: Vec<Primitive> = vec![
        Segment::new(Point2::new(f64::NAN, 0.0), Point2::new(1.0, 1.0)).into(),
        Segment::new(Point2::new(0.0, 0.0), Point2::new(f64::INFINITY, 1.0)).into(),
        Arc::new(Point2::new(f64::NAN, 0.0), 1.0, 0.0, 1.0).into(),
        Arc::new(Point2::new(0.0, 0.0), f64::NAN, 0.0, 1.0).into(),
        Arc::new(Point2::new(0.0, 0.0), 1.0, f64::INFINITY, 1.0).into(),
        Arc::new(Point2::new(0.0, 0.0), 1.0, 0.0, f64::NAN).into(),
    ];
    for spec in &specs {
        for margin in [0.0, 0.5] {
            let t = Threat::from_spec(spec)
                .unwrap()
                .with_margin(margin)
                .unwrap();
            for prim in &prims {
                // Any answer will do; it must come back.
                let _ = (
                    t.intersects(prim),
                    t.exposure_m(prim),
                    t.primitive_clearance_m(prim),
                );
            }
            let _ = (
                t.contains(Point2::new(f64::NAN, 0.0)),
                t.clearance_m(Point2::new(0.0, f64::NAN)),
            );
        }
    }
}
