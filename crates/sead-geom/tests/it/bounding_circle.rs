//! `Threat::bounding_circle` contains the whole inflated region: dense boundary samples,
//! random points and segments, near the origin and 10 km away; and it is tight.

use core::f64::consts::TAU;

use proptest::prelude::*;
use sead_geom::{BoundingCircle, Point2, Primitive, Segment, Threat, ThreatSpec, Vec2};

use crate::strategies;

/// Cases per property: 48 by default (fast CI); `SEAD_GEOM_CASES=5000` for a deep run.
fn cases() -> u32 {
    std::env::var("SEAD_GEOM_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(48)
}

/// Rays per boundary sampling: one every half degree.
const RAYS: usize = 720;

fn any_spec() -> impl Strategy<Value = ThreatSpec> {
    prop_oneof![
        strategies::circle(),
        strategies::triangle(),
        strategies::ellipse(),
        strategies::polygon()
    ]
}

/// No shift, or up to 10 km from the origin (where coordinates round more coarsely).
fn shift() -> impl Strategy<Value = Vec2> {
    prop_oneof![
        Just(Vec2::ZERO),
        (-1e4..1e4, -1e4..1e4).prop_map(|(x, y)| Vec2::new(x, y))
    ]
}

fn translated(spec: &ThreatSpec, by: Vec2) -> ThreatSpec {
    let mv = |p: [f64; 2]| [p[0] + by.x, p[1] + by.y];
    match spec.clone() {
        ThreatSpec::Circle { center_m, radius_m } => ThreatSpec::Circle {
            center_m: mv(center_m),
            radius_m,
        },
        ThreatSpec::Triangle {
            center_m,
            side_m,
            azimuth_rad,
        } => ThreatSpec::Triangle {
            center_m: mv(center_m),
            side_m,
            azimuth_rad,
        },
        ThreatSpec::Ellipse {
            center_m,
            semi_minor_m,
            axis_ratio,
            azimuth_rad,
        } => ThreatSpec::Ellipse {
            center_m: mv(center_m),
            semi_minor_m,
            axis_ratio,
            azimuth_rad,
        },
        ThreatSpec::Polygon { vertices_m } => ThreatSpec::Polygon {
            vertices_m: vertices_m.into_iter().map(mv).collect(),
        },
    }
}

/// A point inside the base shape: its centre, or the mean of a polygon's vertices.
fn interior(threat: &Threat) -> Point2 {
    match threat.spec() {
        ThreatSpec::Circle { center_m, .. }
        | ThreatSpec::Triangle { center_m, .. }
        | ThreatSpec::Ellipse { center_m, .. } => Point2::from(*center_m),
        ThreatSpec::Polygon { vertices_m } => {
            let n = vertices_m.len() as f64;
            let (sx, sy) = vertices_m
                .iter()
                .fold((0.0, 0.0), |(sx, sy), v| (sx + v[0], sy + v[1]));
            Point2::new(sx / n, sy / n)
        }
    }
}

/// The last point of the region along the ray from `from` (inside) at `angle_rad`,
/// to within rounding: bisection on `contains` between `from` and `reach_m` away (outside).
fn last_inside(threat: &Threat, from: Point2, angle_rad: f64, reach_m: f64) -> Point2 {
    let dir = Vec2::from_angle(angle_rad);
    let (mut lo, mut hi) = (0.0, reach_m);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if threat.contains(from + dir * mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    from + dir * lo
}

/// The region's boundary, sampled on `RAYS` rays from an interior point: points inside.
fn boundary_samples(threat: &Threat) -> Vec<Point2> {
    let from = interior(threat);
    assert!(threat.contains(from), "{threat:?}");
    let reach_m = 2.0 * threat.aabb().size().length();
    (0..RAYS)
        .map(|k| {
            let angle = k as f64 * TAU / RAYS as f64;
            assert!(!threat.contains(from + Vec2::from_angle(angle) * reach_m));
            last_inside(threat, from, angle, reach_m)
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    /// Every boundary sample lies in the circle; for circles, triangles and ellipses the
    /// farthest sample is within the sampling resolution of the radius (the circle is the
    /// smallest about the centre), and a polygon's circle is never looser than its box's.
    #[test]
    fn boundary_samples_lie_in_a_tight_circle(
        spec in any_spec(),
        m in strategies::margin(),
        by in shift(),
    ) {
        let threat = Threat::from_spec_with_margin(&translated(&spec, by), m).unwrap();
        let circle = threat.bounding_circle();
        let mut farthest_m: f64 = 0.0;
        for p in boundary_samples(&threat) {
            prop_assert!(threat.contains(p));
            prop_assert!(circle.contains(p), "{p:?} outside {circle:?} of {threat:?}");
            farthest_m = farthest_m.max(p.distance(circle.center));
        }
        prop_assert!(farthest_m <= circle.radius_m);
        if let ThreatSpec::Polygon { .. } = spec {
            // Equal when a vertex is a corner of the box (then to rounding).
            let box_radius_m = threat.aabb().size().length() * 0.5;
            prop_assert!(circle.radius_m <= (box_radius_m * (1.0 + 1e-9) + 1e-9) * (1.0 + 1e-12));
        } else {
            // A sharp triangle vertex between two rays: the boundary there is up to about
            // sqrt(3) x (a quarter degree) short of the circumradius.
            prop_assert!(farthest_m >= circle.radius_m * (1.0 - 1e-2), "{farthest_m} {circle:?}");
        }
    }

    /// Points of the region lie in the circle.
    #[test]
    fn points_in_the_region_lie_in_the_circle(
        spec in any_spec(),
        m in strategies::margin(),
        by in shift(),
        pts in prop::collection::vec((-90.0..90.0, -90.0..90.0), 64),
    ) {
        let threat = Threat::from_spec_with_margin(&translated(&spec, by), m).unwrap();
        let circle = threat.bounding_circle();
        for (x, y) in pts {
            let p = Point2::new(x, y) + by;
            if threat.contains(p) {
                prop_assert!(circle.contains(p), "{p:?} {circle:?} {threat:?}");
            }
        }
    }

    /// Segments that enter the region meet the circle: random ones, and ones through
    /// boundary points in any direction (grazing the region, where rounding matters).
    #[test]
    fn segments_that_enter_meet_the_circle(
        spec in any_spec(),
        m in strategies::margin(),
        by in shift(),
        prim in strategies::segment(),
        grazing in prop::collection::vec((0.0..TAU, 0.0..TAU, 0.0..100.0, 0.0..100.0), 16),
    ) {
        let threat = Threat::from_spec_with_margin(&translated(&spec, by), m).unwrap();
        let circle = threat.bounding_circle();
        let Primitive::Segment(s) = prim else { unreachable!() };
        let mut segments = vec![Segment::new(s.start + by, s.end + by)];
        let from = interior(&threat);
        let reach_m = 2.0 * threat.aabb().size().length();
        for (at, dir, back_m, ahead_m) in grazing {
            let p = last_inside(&threat, from, at, reach_m);
            let d = Vec2::from_angle(dir);
            segments.push(Segment::new(p - d * back_m, p + d * ahead_m));
        }
        let mut entering = 0;
        for seg in segments {
            if threat.intersects(&seg.into()) {
                entering += 1;
                prop_assert!(circle.meets_segment(&seg), "{seg:?} {circle:?} {threat:?}");
            }
        }
        // Most grazing segments pass through their boundary point's inside.
        prop_assert!(entering > 0);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 8 * cases(), ..ProptestConfig::default() })]

    /// `meets_segment` is the exact closed-disc test, against dense samples of the segment.
    #[test]
    fn meets_segment_matches_dense_sampling(
        (cx, cy, radius_m) in (-50.0..50.0, -50.0..50.0, 0.1..40.0),
        prim in strategies::segment(),
    ) {
        let circle = BoundingCircle { center: Point2::new(cx, cy), radius_m };
        let Primitive::Segment(seg) = prim else { unreachable!() };
        let samples = 4000;
        let closest_m = (0..=samples)
            .map(|k| seg.start.lerp(seg.end, k as f64 / samples as f64).distance(circle.center))
            .fold(f64::INFINITY, f64::min);
        // The true distance is at most the sampled one and at least half a step below it.
        let half_step_m = 0.5 * seg.length_m() / samples as f64;
        if closest_m <= radius_m {
            prop_assert!(circle.meets_segment(&seg));
        }
        if closest_m - half_step_m > radius_m * (1.0 + 1e-12) {
            prop_assert!(!circle.meets_segment(&seg));
        }
    }
}

/// The radius is the exact bound (margin included) grown by `1e-9` relative plus `1e-9` m,
/// the slack the SI-PPG prefilter has always used.
#[test]
fn radius_is_the_exact_bound_with_the_rounding_slack() {
    let slack = |r: f64| r * (1.0 + 1e-9) + 1e-9;
    let m = 25.0;
    let cases = [
        (
            ThreatSpec::Circle {
                center_m: [10.0, 20.0],
                radius_m: 100.0,
            },
            [10.0, 20.0],
            100.0 + m,
        ),
        (
            ThreatSpec::Triangle {
                center_m: [-5.0, 7.0],
                side_m: 300.0,
                azimuth_rad: 0.4,
            },
            [-5.0, 7.0],
            300.0 / 3f64.sqrt() + m,
        ),
        (
            ThreatSpec::Ellipse {
                center_m: [1.0, 2.0],
                semi_minor_m: 50.0,
                axis_ratio: 3.0,
                azimuth_rad: 1.0,
            },
            [1.0, 2.0],
            50.0 * 3.0 + m,
        ),
        (
            // A square's box centre is its centre, its farthest vertex half a diagonal away.
            ThreatSpec::Polygon {
                vertices_m: vec![[0.0, 0.0], [40.0, 0.0], [40.0, 40.0], [0.0, 40.0]],
            },
            [20.0, 20.0],
            20.0 * 2f64.sqrt() + m,
        ),
    ];
    for (spec, center, exact_m) in cases {
        let circle = Threat::from_spec_with_margin(&spec, m)
            .unwrap()
            .bounding_circle();
        assert_eq!(circle.center, Point2::from(center), "{spec:?}");
        assert_eq!(circle.radius_m, slack(exact_m), "{spec:?}");
    }
}

#[test]
fn segment_cases_and_non_finite_input() {
    let spec = ThreatSpec::Circle {
        center_m: [0.0, 0.0],
        radius_m: 1.0,
    };
    let circle = Threat::from_spec(&spec).unwrap().bounding_circle();
    let nan = Point2::new(f64::NAN, 0.0);
    assert!(circle.contains(nan));
    assert!(circle.meets_segment(&Segment::new(nan, Point2::new(5.0, 5.0))));
    let inf = Point2::new(f64::INFINITY, 0.0);
    assert!(circle.meets_segment(&Segment::new(Point2::new(5.0, 5.0), inf)));
    assert!(!circle.contains(Point2::new(1.1, 0.0)));
    assert!(!circle.meets_segment(&Segment::new(Point2::new(-5.0, 1.1), Point2::new(5.0, 1.1))));
    assert!(circle.meets_segment(&Segment::new(Point2::new(-5.0, 0.9), Point2::new(5.0, 0.9))));
    // A zero-length segment is its point.
    let p = Point2::new(0.5, 0.5);
    assert!(circle.meets_segment(&Segment::new(p, p)));
    let q = Point2::new(0.9, 0.9);
    assert!(!circle.meets_segment(&Segment::new(q, q)));
    // The closest point is an end, or inside the segment.
    let end_near = Segment::new(Point2::new(0.0, 0.99), Point2::new(0.0, 9.0));
    assert!(circle.meets_segment(&end_near));
    assert!(circle.meets_segment(&Segment::new(end_near.end, end_near.start)));
    let end_far = Segment::new(Point2::new(0.0, 1.01), Point2::new(0.0, 9.0));
    assert!(!circle.meets_segment(&end_far));
    assert!(!circle.meets_segment(&Segment::new(end_far.end, end_far.start)));
}
