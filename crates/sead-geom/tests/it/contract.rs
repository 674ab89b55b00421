//! The contract suite (`sead_geom::testing`) on all four shapes, segments and arcs, with
//! and without margins.

use proptest::prelude::*;
use sead_geom::testing::{
    ContractConfig, check_consistency, check_point, check_primitive, check_rigid_motion,
    edge_segment, edge_tangent_arc, ellipse_tangent_segment, vertex_segment,
};
use sead_geom::{Point2, Primitive, Threat, ThreatSpec, Vec2};

use crate::strategies;

fn cfg() -> ContractConfig {
    ContractConfig {
        samples: 1000,
        ..ContractConfig::default()
    }
}

fn run(
    spec: &ThreatSpec,
    margin: f64,
    prim: &Primitive,
    motion: (f64, f64, f64),
) -> Result<(), TestCaseError> {
    let threat = Threat::from_spec_with_margin(spec, margin)
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    check_primitive(&threat, prim, &cfg())
        .map_err(|e| TestCaseError::fail(format!("{e} ({spec:?}, margin {margin}, {prim:?})")))?;
    check_rigid_motion(
        spec,
        margin,
        prim,
        Vec2::new(motion.0, motion.1),
        motion.2,
        &cfg(),
    )
    .map_err(|e| TestCaseError::fail(format!("{e} ({spec:?}, margin {margin}, {prim:?})")))?;
    Ok(())
}

fn motion() -> impl Strategy<Value = (f64, f64, f64)> {
    (-1e4..1e4, -1e4..1e4, -4.0..4.0)
}

/// Cases per property: 48 by default (fast CI); `SEAD_GEOM_CASES=10000` for a deep run.
fn cases() -> u32 {
    std::env::var("SEAD_GEOM_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(48)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn circle_contract(spec in strategies::circle(), m in strategies::margin(), prim in strategies::primitive(), mo in motion()) {
        run(&spec, m, &prim, mo)?;
    }

    #[test]
    fn triangle_contract(spec in strategies::triangle(), m in strategies::margin(), prim in strategies::primitive(), mo in motion()) {
        run(&spec, m, &prim, mo)?;
    }

    #[test]
    fn ellipse_contract(spec in strategies::ellipse(), m in strategies::margin(), prim in strategies::primitive(), mo in motion()) {
        run(&spec, m, &prim, mo)?;
    }

    #[test]
    fn polygon_contract(spec in strategies::polygon(), m in strategies::margin(), prim in strategies::primitive(), mo in motion()) {
        run(&spec, m, &prim, mo)?;
    }

    #[test]
    fn contains_agrees_with_clearance_sign_everywhere(
        spec in prop_oneof![strategies::circle(), strategies::triangle(), strategies::ellipse(), strategies::polygon()],
        m in strategies::margin(),
        pts in prop::collection::vec((-90.0..90.0, -90.0..90.0), 64),
    ) {
        let threat = Threat::from_spec_with_margin(&spec, m).unwrap();
        for (x, y) in pts {
            check_point(&threat, Point2::new(x, y)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        }
    }
}

/// Support function of the inflated region in direction `n` (unit): the largest `n . p`.
fn support(threat: &Threat, n: Vec2) -> f64 {
    let base = match threat.spec() {
        ThreatSpec::Circle { center_m, radius_m } => {
            n.dot(Point2::from(*center_m).to_vec()) + radius_m
        }
        ThreatSpec::Ellipse {
            center_m,
            semi_minor_m,
            axis_ratio,
            azimuth_rad,
        } => {
            let u = Vec2::from_angle(*azimuth_rad);
            let (a, b) = (axis_ratio * semi_minor_m, *semi_minor_m);
            n.dot(Point2::from(*center_m).to_vec())
                + (a * a * n.dot(u).powi(2) + b * b * n.dot(u.perp()).powi(2)).sqrt()
        }
        _ => threat
            .vertices()
            .unwrap()
            .iter()
            .map(|v| n.dot(v.to_vec()))
            .fold(f64::NEG_INFINITY, f64::max),
    };
    base + threat.margin_m()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    /// A line or circle touching the region from outside at a support point does not enter
    /// it; moved 1e-6 m inwards it does.
    #[test]
    fn tangent_lines_and_circles_touch_without_entering(
        spec in prop_oneof![strategies::circle(), strategies::triangle(), strategies::ellipse(), strategies::polygon()],
        m in strategies::margin(),
        dir in -3.2..3.2f64,
        radius in 0.5..80.0f64,
    ) {
        let threat = Threat::from_spec_with_margin(&spec, m).unwrap();
        let n = Vec2::from_angle(dir);
        let h = support(&threat, n);
        let t = n.perp();
        for (delta, inside) in [(1e-6, false), (-1e-6, true)] {
            // The line at offset `h + delta` along n, long enough to pass the whole region.
            let base = Point2::ORIGIN + n * (h + delta);
            let seg: Primitive = sead_geom::Segment::new(base + t * (-500.0), base + t * 500.0).into();
            prop_assert_eq!(threat.intersects(&seg), inside, "segment delta {}", delta);
            if !inside {
                prop_assert!(threat.exposure_m(&seg) == 0.0);
                prop_assert!((threat.primitive_clearance_m(&seg) - delta).abs() < 1e-7);
            }
        }
        // A circle of radius R outside the support line, touching it at the point of the
        // line closest to the region (found by the segment clearance being zero there).
        let line: Primitive = sead_geom::Segment::new(
            Point2::ORIGIN + n * h + t * (-500.0),
            Point2::ORIGIN + n * h + t * 500.0,
        ).into();
        prop_assert!(threat.primitive_clearance_m(&line).abs() < 1e-7);
        // Touch point: minimise the point clearance along the line (golden section).
        let f = |s: f64| threat.clearance_m(Point2::ORIGIN + n * h + t * s);
        let (mut lo, mut hi) = (-500.0f64, 500.0f64);
        for _ in 0..200 {
            let a = lo + 0.382 * (hi - lo);
            let b = lo + 0.618 * (hi - lo);
            if f(a) <= f(b) { hi = b } else { lo = a }
        }
        let touch = Point2::ORIGIN + n * h + t * (0.5 * (lo + hi));
        for (delta, inside) in [(1e-6, false), (-1e-4, true)] {
            let c = touch + n * (radius + delta);
            let arc: Primitive = sead_geom::Arc::new(c, radius, dir + core::f64::consts::PI - 1.0, 2.0).into();
            prop_assert_eq!(threat.intersects(&arc), inside, "arc delta {} {:?}", delta, arc);
            let cl = threat.primitive_clearance_m(&arc);
            if !inside {
                prop_assert!(threat.exposure_m(&arc) == 0.0);
                prop_assert!((0.0..2e-6).contains(&cl), "clearance {}", cl);
            } else {
                prop_assert!(threat.exposure_m(&arc) > 0.0);
            }
        }
    }
}

fn consistent(threat: &Threat, prim: &Primitive) -> Result<(), TestCaseError> {
    check_consistency(threat, prim, &cfg()).map_err(|e| {
        TestCaseError::fail(format!(
            "{e} ({:?}, margin {}, {prim:?})",
            threat.spec(),
            threat.margin_m()
        ))
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    /// Segments on and along the edges of rotated triangles and polygons, from their own
    /// vertices: without a margin they never enter; with one the answers still agree.
    #[test]
    fn segments_along_edges_do_not_enter(
        spec in strategies::straight_edged(),
        m in strategies::margin(),
        edge in 0usize..16,
        from in strategies::edge_fraction(),
        to in strategies::edge_fraction(),
    ) {
        let threat = Threat::from_spec_with_margin(&spec, m).unwrap();
        let seg = edge_segment(&threat, edge, from, to).unwrap();
        consistent(&threat, &seg)?;
        if m == 0.0 {
            prop_assert!(!threat.intersects(&seg), "{:?} {:?}", spec, seg);
            prop_assert_eq!(threat.exposure_m(&seg), 0.0);
            prop_assert_eq!(threat.exposure_m(&seg.reversed()), 0.0);
        }
    }

    /// Segments through (or ending at) the vertices of rotated triangles and polygons.
    #[test]
    fn segments_through_vertices_agree(
        spec in strategies::straight_edged(),
        m in strategies::margin(),
        vertex in 0usize..16,
        dir in -3.2..3.2f64,
        before in prop_oneof![Just(0.0), 0.01..100.0],
        after in prop_oneof![Just(0.0), 0.01..100.0],
    ) {
        let threat = Threat::from_spec_with_margin(&spec, m).unwrap();
        let seg = vertex_segment(&threat, vertex, dir, before, after).unwrap();
        consistent(&threat, &seg)?;
    }

    /// Arcs whose circle touches an edge from inside or outside, at or near a vertex too.
    #[test]
    fn arcs_tangent_to_edges_agree(
        spec in strategies::straight_edged(),
        m in strategies::margin(),
        edge in 0usize..16,
        at in strategies::edge_fraction(),
        radius in 0.5..80.0f64,
        inside in any::<bool>(),
        start in -3.2..3.2f64,
        sweep in prop_oneof![Just(core::f64::consts::TAU), Just(-core::f64::consts::TAU), -8.0..8.0],
    ) {
        let threat = Threat::from_spec_with_margin(&spec, m).unwrap();
        let arc = edge_tangent_arc(&threat, edge, at, radius, inside, start, sweep).unwrap();
        consistent(&threat, &arc)?;
        if m == 0.0 && !inside {
            prop_assert!(!threat.intersects(&arc), "{:?} {:?}", spec, arc);
            prop_assert_eq!(threat.exposure_m(&arc), 0.0);
        }
    }

    /// Segments nearly tangent to thin ellipses (with and without margins), both ways.
    #[test]
    fn nearly_tangent_segments_to_thin_ellipses_agree(
        spec in strategies::thin_ellipse(),
        m in strategies::margin(),
        param in -3.2..3.2f64,
        offset in strategies::near_tangent_offset(),
        before in prop_oneof![0.01..10.0, 10.0..1e4],
        after in prop_oneof![0.01..10.0, 10.0..1e4],
    ) {
        let threat = Threat::from_spec_with_margin(&spec, m).unwrap();
        let seg = ellipse_tangent_segment(&spec, param, offset, before, after).unwrap();
        consistent(&threat, &seg)?;
    }

    /// Random primitives and their reverses on every shape.
    #[test]
    fn reversed_primitives_agree(
        spec in prop_oneof![strategies::circle(), strategies::triangle(), strategies::ellipse(), strategies::polygon(), strategies::thin_ellipse()],
        m in strategies::margin(),
        prim in strategies::primitive(),
    ) {
        let threat = Threat::from_spec_with_margin(&spec, m).unwrap();
        consistent(&threat, &prim)?;
        consistent(&threat, &prim.reversed())?;
    }
}

/// The boundary generators on a few fixed shapes, checked against dense sampling too.
#[test]
fn boundary_generators_pass_the_full_contract() {
    let specs = [
        ThreatSpec::Triangle {
            center_m: [0.0, 0.0],
            side_m: 3000.0,
            azimuth_rad: 0.1,
        },
        ThreatSpec::Polygon {
            vertices_m: vec![[0.0, 0.0], [4000.0, 0.0], [4500.0, 2000.0], [0.0, 3000.0]],
        },
    ];
    for spec in &specs {
        for m in [0.0, 40.0] {
            let t = Threat::from_spec_with_margin(spec, m).unwrap();
            let n = t.vertices().unwrap().len();
            for i in 0..n {
                for (from, to) in [(0.0, 1.0), (1.0, 0.0), (0.2, 0.9), (-0.3, 1.4)] {
                    check_primitive(&t, &edge_segment(&t, i, from, to).unwrap(), &cfg()).unwrap();
                }
                for dir in [0.3, 1.9, -2.2] {
                    let s = vertex_segment(&t, i, dir, 500.0, 0.0).unwrap();
                    check_primitive(&t, &s, &cfg()).unwrap();
                }
                for inside in [true, false] {
                    for r in [100.0, 1400.0] {
                        let a = edge_tangent_arc(&t, i, 0.5, r, inside, 0.3, 5.0).unwrap();
                        check_primitive(&t, &a, &cfg()).unwrap();
                    }
                }
            }
        }
    }
    let ell = ThreatSpec::Ellipse {
        center_m: [1.0, 2.0],
        semi_minor_m: 1.0,
        axis_ratio: 20.0,
        azimuth_rad: 0.4,
    };
    for m in [0.0, 0.5] {
        let t = Threat::from_spec_with_margin(&ell, m).unwrap();
        for offset in [-1e-3, -1e-9, 0.0, 1e-9] {
            for param in [0.3, 1.57, 3.0] {
                let s = ellipse_tangent_segment(&ell, param, offset, 40.0, 25.0).unwrap();
                check_primitive(&t, &s, &cfg()).unwrap();
            }
        }
    }
}
