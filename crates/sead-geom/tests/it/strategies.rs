//! proptest strategies for threat specs and primitives.

use core::f64::consts::{PI, TAU};

use proptest::prelude::*;
use sead_geom::{Arc, Point2, Primitive, Segment, ThreatSpec};

pub fn circle() -> impl Strategy<Value = ThreatSpec> {
    (-50.0..50.0, -50.0..50.0, 1.0..30.0).prop_map(|(x, y, r)| ThreatSpec::Circle {
        center_m: [x, y],
        radius_m: r,
    })
}

pub fn triangle() -> impl Strategy<Value = ThreatSpec> {
    (-50.0..50.0, -50.0..50.0, 2.0..50.0, -PI..PI).prop_map(|(x, y, side, az)| {
        ThreatSpec::Triangle {
            center_m: [x, y],
            side_m: side,
            azimuth_rad: az,
        }
    })
}

pub fn ellipse() -> impl Strategy<Value = ThreatSpec> {
    (-50.0..50.0, -50.0..50.0, 0.5..10.0, 1.01..20.0, -PI..PI).prop_map(|(x, y, r, sigma, az)| {
        ThreatSpec::Ellipse {
            center_m: [x, y],
            semi_minor_m: r,
            axis_ratio: sigma,
            azimuth_rad: az,
        }
    })
}

/// Convex polygons: distinct angles on an ellipse (an affine image of a circle), either
/// orientation.
pub fn polygon() -> impl Strategy<Value = ThreatSpec> {
    (
        -50.0..50.0,
        -50.0..50.0,
        3.0..30.0,
        0.3..1.0,
        -PI..PI,
        prop::collection::vec(0.2..1.0, 3..9),
        any::<bool>(),
    )
        .prop_map(|(x, y, r, squash, rot, gaps, clockwise)| {
            let total: f64 = gaps.iter().sum();
            let mut angle = 0.0;
            let mut vertices_m: Vec<[f64; 2]> = gaps
                .iter()
                .map(|g| {
                    angle += g / total * TAU;
                    let (s, c) = angle.sin_cos();
                    let (px, py) = (r * c, r * squash * s);
                    let (rs, rc) = f64::sin_cos(rot);
                    [x + rc * px - rs * py, y + rs * px + rc * py]
                })
                .collect();
            if clockwise {
                vertices_m.reverse();
            }
            ThreatSpec::Polygon { vertices_m }
        })
}

pub fn margin() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), 0.05..5.0]
}

pub fn segment() -> impl Strategy<Value = Primitive> {
    (-90.0..90.0, -90.0..90.0, -90.0..90.0, -90.0..90.0)
        .prop_map(|(a, b, c, d)| Segment::new(Point2::new(a, b), Point2::new(c, d)).into())
}

pub fn arc() -> impl Strategy<Value = Primitive> {
    (-80.0..80.0, -80.0..80.0, 1.0..60.0, -PI..PI, -8.0..8.0)
        .prop_map(|(x, y, r, a0, sweep)| Arc::new(Point2::new(x, y), r, a0, sweep).into())
}

pub fn primitive() -> impl Strategy<Value = Primitive> {
    prop_oneof![segment(), arc()]
}

/// Triangles and polygons anywhere up to 1e6 m from the origin, any rotation.
pub fn straight_edged() -> impl Strategy<Value = ThreatSpec> {
    (
        prop_oneof![triangle(), polygon()],
        prop_oneof![Just(0.0), -1e6..1e6],
        prop_oneof![Just(0.0), -1e6..1e6],
        -PI..PI,
    )
        .prop_map(|(spec, dx, dy, rot)| {
            sead_geom::testing::transform_spec(&spec, sead_geom::Vec2::new(dx, dy), rot)
        })
}

/// Thin ellipses (axis ratio 5 to 60), any rotation.
pub fn thin_ellipse() -> impl Strategy<Value = ThreatSpec> {
    (-50.0..50.0, -50.0..50.0, 0.2..10.0, 5.0..60.0, -PI..PI).prop_map(|(x, y, r, sigma, az)| {
        ThreatSpec::Ellipse {
            center_m: [x, y],
            semi_minor_m: r,
            axis_ratio: sigma,
            azimuth_rad: az,
        }
    })
}

/// A fraction along an edge: often exactly a vertex (0 or 1), else inside or beyond it.
pub fn edge_fraction() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), Just(1.0), -0.5..1.5, 0.0..1.0]
}

/// A depth or height near tangency: +-1e-12 m to +-1e-2 m, or exactly zero.
pub fn near_tangent_offset() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        (-12.0..-2.0f64, any::<bool>()).prop_map(|(e, neg)| {
            let v = 10f64.powf(e);
            if neg { -v } else { v }
        })
    ]
}
