//! The reference planner against closed forms, a dense grid and the other planners.

use core::f64::consts::PI;
use std::collections::BinaryHeap;

use proptest::prelude::*;
use sead_geom::{Aabb, Point2, Pose2, Primitive, Segment, ThreatField, ThreatSpec};
use sead_ppg::{
    PlanRequest, Planner, PlannerConfig, PlannerKind, ReferenceError, ReferenceOptions,
    ReferencePath, ReferencePlanner, RrtParams, SwarmPlannerConfig, WaypointCount, build_planner,
    path, shortest_path,
};

fn area(half_m: f64) -> Aabb {
    Aabb::from_points(Point2::new(-half_m, -half_m), Point2::new(half_m, half_m))
}

fn circle(x: f64, y: f64, r: f64) -> ThreatSpec {
    ThreatSpec::Circle {
        center_m: [x, y],
        radius_m: r,
    }
}

fn solve(field: &ThreatField, s: Point2, g: Point2, a: Aabb) -> ReferencePath {
    shortest_path(field, s, g, a, &ReferenceOptions::default()).unwrap()
}

/// Every primitive clear of the real field, the chain continuous from start to goal, and
/// the length the sum of the pieces.
fn assert_valid(field: &ThreatField, p: &ReferencePath) {
    let mut at = p.start;
    for prim in &p.primitives {
        assert!(!field.intersects(prim), "{prim:?} enters a threat");
        assert_eq!(field.exposure_m(prim), 0.0);
        assert!(
            prim.start_point().distance(at) < 1e-6,
            "gap before {prim:?}"
        );
        at = prim.end_point();
    }
    assert!(at.distance(p.goal) < 1e-6);
    let len: f64 = p.primitives.iter().map(Primitive::length_m).sum();
    assert!((len - p.length_m).abs() < 1e-9);
    assert!(p.lower_bound_m <= p.length_m + 1e-9);
}

/// Start (-L, 0) to goal (L, 0) around two discs of radius r at (+-c, 0), over the top:
/// two tangents, two arcs and the common tangent of length 2c.
fn two_disc_closed_form(l: f64, c: f64, r: f64) -> f64 {
    let d = l - c;
    2.0 * ((d * d - r * r).sqrt() + r * (PI / 2.0 - (r / d).acos())) + 2.0 * c
}

#[test]
fn one_disc_with_and_without_margin() {
    for margin in [0.0, 150.0] {
        let field = ThreatField::from_specs(&[circle(0.0, 0.0, 1_000.0)], margin).unwrap();
        let p = solve(
            &field,
            Point2::new(-3_000.0, 0.0),
            Point2::new(3_000.0, 0.0),
            area(5e3),
        );
        let expected = two_disc_closed_form(3_000.0, 0.0, 1_000.0 + margin);
        assert!(
            (p.length_m - expected).abs() < 1e-3,
            "{} vs {expected}",
            p.length_m
        );
        assert!(p.exact);
        assert_valid(&field, &p);
    }
}

#[test]
fn two_discs_closed_form() {
    let field = ThreatField::from_specs(
        &[circle(-1_500.0, 0.0, 800.0), circle(1_500.0, 0.0, 800.0)],
        0.0,
    )
    .unwrap();
    let p = solve(
        &field,
        Point2::new(-4_000.0, 0.0),
        Point2::new(4_000.0, 0.0),
        area(6e3),
    );
    let expected = two_disc_closed_form(4_000.0, 1_500.0, 800.0);
    assert!(
        (p.length_m - expected).abs() < 1e-3,
        "{} vs {expected}",
        p.length_m
    );
    assert_valid(&field, &p);
}

#[test]
fn square_with_and_without_margin() {
    let square = ThreatSpec::Polygon {
        vertices_m: vec![[-1e3, -1e3], [1e3, -1e3], [1e3, 1e3], [-1e3, 1e3]],
    };
    // Margin 0: over two corners, 2 + 2 sqrt 2 km.
    let field = ThreatField::from_specs(std::slice::from_ref(&square), 0.0).unwrap();
    let p = solve(
        &field,
        Point2::new(-2e3, 0.0),
        Point2::new(2e3, 0.0),
        area(4e3),
    );
    assert!(
        (p.length_m - (2e3 + 2.0 * 2f64.sqrt() * 1e3)).abs() < 1e-3,
        "{}",
        p.length_m
    );
    assert_valid(&field, &p);
    // Margin m: the rounded square; a goal straight above the top-left corner disc gives a
    // closed form: tangent from the start to the corner disc, its arc up to the top, the
    // top edge.
    let m = 300.0;
    let field = ThreatField::from_specs(&[square], m).unwrap();
    let (s, g) = (Point2::new(-3e3, 0.0), Point2::new(3e3, 0.0));
    let p = solve(&field, s, g, area(5e3));
    let corner = Point2::new(-1e3, 1e3);
    let d = s.distance(corner);
    let to_start = (s - corner).angle();
    // The tangent point's normal, turning from the start direction towards +y.
    let normal = to_start - (m / d).acos();
    let sweep = sead_geom::angle::wrap_to_2pi(normal - PI / 2.0);
    let expected = 2.0 * ((d * d - m * m).sqrt() + m * sweep) + 2e3;
    assert!(
        (p.length_m - expected).abs() < 1e-3,
        "{} vs {expected}",
        p.length_m
    );
    assert_valid(&field, &p);
}

#[test]
fn the_area_forces_the_long_way_round() {
    let field = ThreatField::from_specs(&[circle(0.0, 300.0, 1_000.0)], 0.0).unwrap();
    let (s, g) = (Point2::new(-3e3, 0.0), Point2::new(3e3, 0.0));
    let free = solve(&field, s, g, area(5e3));
    // Going below is shorter (the disc sits above the line): forbid it.
    let high = Aabb::from_points(Point2::new(-5e3, -0.5), Point2::new(5e3, 5e3));
    let forced = solve(&field, s, g, high);
    assert!(forced.length_m > free.length_m + 100.0);
    for prim in &forced.primitives {
        let bb = prim.aabb();
        assert!(bb.min.y >= -0.5 && bb.max.y <= 5e3);
    }
    assert_valid(&field, &forced);
    // An area the disc cuts in two: disconnected.
    let thin = Aabb::from_points(Point2::new(-5e3, -100.0), Point2::new(5e3, 100.0));
    assert_eq!(
        shortest_path(&field, s, g, thin, &ReferenceOptions::default()),
        Err(ReferenceError::Disconnected)
    );
}

#[test]
fn typed_errors() {
    let field = ThreatField::from_specs(&[circle(0.0, 0.0, 1_000.0)], 0.0).unwrap();
    let o = ReferenceOptions::default();
    let far = Point2::new(3e3, 0.0);
    assert_eq!(
        shortest_path(&field, Point2::new(10.0, 0.0), far, area(5e3), &o),
        Err(ReferenceError::StartInThreat)
    );
    assert_eq!(
        shortest_path(&field, far, Point2::new(0.0, 999.0), area(5e3), &o),
        Err(ReferenceError::GoalInThreat)
    );
    assert_eq!(
        shortest_path(&field, Point2::new(9e3, 0.0), far, area(5e3), &o),
        Err(ReferenceError::StartOutsideArea)
    );
    // A goal enclosed by four overlapping discs.
    let ring: Vec<ThreatSpec> = (0..6)
        .map(|k| {
            let a = k as f64 * PI / 3.0;
            circle(1_000.0 * a.cos(), 1_000.0 * a.sin(), 700.0)
        })
        .collect();
    let ring = ThreatField::from_specs(&ring, 0.0).unwrap();
    assert_eq!(
        shortest_path(&ring, Point2::new(-3e3, 0.0), Point2::ORIGIN, area(5e3), &o),
        Err(ReferenceError::Disconnected)
    );
    let bad = ReferenceOptions {
        ellipse_sides: 2,
        ..o
    };
    assert!(matches!(
        shortest_path(&field, far, Point2::new(-3e3, 0.0), area(5e3), &bad),
        Err(ReferenceError::InvalidOption { .. })
    ));
}

#[test]
fn ellipse_bracket_shrinks_and_the_upper_path_is_threat_free() {
    let specs = [
        ThreatSpec::Ellipse {
            center_m: [0.0, 0.0],
            semi_minor_m: 600.0,
            axis_ratio: 2.5,
            azimuth_rad: 1.2,
        },
        circle(2_000.0, -1_200.0, 500.0),
    ];
    for margin in [0.0, 120.0] {
        let field = ThreatField::from_specs(&specs, margin).unwrap();
        let (s, g) = (Point2::new(-3e3, -500.0), Point2::new(3e3, 400.0));
        let mut last_gap = f64::INFINITY;
        let mut last_upper = f64::INFINITY;
        for sides in [6, 12, 24, 48, 96] {
            let o = ReferenceOptions {
                ellipse_sides: sides,
                ..ReferenceOptions::default()
            };
            let p = shortest_path(&field, s, g, area(5e3), &o).unwrap();
            assert!(!p.exact);
            assert_valid(&field, &p);
            assert!(p.gap_m() >= 0.0);
            assert!(
                p.gap_m() < last_gap,
                "{sides}: gap {} after {last_gap}",
                p.gap_m()
            );
            // Doubling N shrinks the circumscribed polygon: the upper bound never grows.
            assert!(p.length_m <= last_upper + 1e-6);
            last_gap = p.gap_m();
            last_upper = p.length_m;
        }
        assert!(last_gap < 2.0, "gap at 96 sides {last_gap} m");
    }
}

/// Shortest path on a 16-connected grid of spacing `h` over `area` (every move checked
/// exactly): a feasible polyline, so never shorter than the optimum.
fn grid_shortest(field: &ThreatField, s: Point2, g: Point2, a: Aabb, h: f64) -> Option<f64> {
    let nx = ((a.max.x - a.min.x) / h) as i64 + 1;
    let ny = ((a.max.y - a.min.y) / h) as i64 + 1;
    let node = |i: i64, j: i64| Point2::new(a.min.x + i as f64 * h, a.min.y + j as f64 * h);
    let idx = |i: i64, j: i64| (i * ny + j) as usize;
    let n = (nx * ny) as usize;
    let snap = |p: Point2| {
        (
            ((p.x - a.min.x) / h).round() as i64,
            ((p.y - a.min.y) / h).round() as i64,
        )
    };
    let (si, sj) = snap(s);
    let (gi, gj) = snap(g);
    let free = |p: Point2, q: Point2| !field.intersects(&Segment::new(p, q).into());
    let mut dist = vec![f64::INFINITY; n];
    let mut heap = BinaryHeap::new();
    // Start and goal are joined to their nearest grid node.
    if !free(s, node(si, sj)) {
        return None;
    }
    dist[idx(si, sj)] = s.distance(node(si, sj));
    heap.push((std::cmp::Reverse(dist[idx(si, sj)].to_bits()), si, sj));
    let moves: Vec<(i64, i64)> = (-2..=2i64)
        .flat_map(|di| (-2..=2i64).map(move |dj| (di, dj)))
        .filter(|&(di, dj)| (di, dj) != (0, 0) && num_gcd(di.abs(), dj.abs()) == 1)
        .collect();
    while let Some((std::cmp::Reverse(bits), i, j)) = heap.pop() {
        let d = f64::from_bits(bits);
        if d > dist[idx(i, j)] {
            continue;
        }
        if (i, j) == (gi, gj) {
            return free(node(i, j), g).then(|| d + node(i, j).distance(g));
        }
        for &(di, dj) in &moves {
            let (ki, kj) = (i + di, j + dj);
            if ki < 0 || kj < 0 || ki >= nx || kj >= ny {
                continue;
            }
            let (p, q) = (node(i, j), node(ki, kj));
            let nd = d + p.distance(q);
            if nd < dist[idx(ki, kj)] && free(p, q) {
                dist[idx(ki, kj)] = nd;
                heap.push((std::cmp::Reverse(nd.to_bits()), ki, kj));
            }
        }
    }
    None
}

fn num_gcd(a: i64, b: i64) -> i64 {
    if b == 0 { a } else { num_gcd(b, a % b) }
}

fn random_spec(kind: u8, x: f64, y: f64, size: f64, az: f64) -> ThreatSpec {
    match kind % 4 {
        0 => circle(x, y, size),
        1 => ThreatSpec::Triangle {
            center_m: [x, y],
            side_m: 1.7 * size,
            azimuth_rad: az,
        },
        2 => ThreatSpec::Ellipse {
            center_m: [x, y],
            semi_minor_m: 0.6 * size,
            axis_ratio: 1.8,
            azimuth_rad: az,
        },
        _ => ThreatSpec::Polygon {
            vertices_m: (0..5)
                .map(|k| {
                    let a = az + k as f64 * 2.0 * PI / 5.0 + 0.2 * (k % 2) as f64;
                    [x + size * a.cos(), y + size * a.sin()]
                })
                .collect(),
        },
    }
}

fn threats() -> impl Strategy<Value = (Vec<ThreatSpec>, f64)> {
    (
        prop::collection::vec(
            (
                0u8..4,
                1_000.0..9_000.0f64,
                1_000.0..9_000.0f64,
                400.0..1_800.0f64,
                0.0..PI,
            ),
            3..10,
        ),
        prop_oneof![Just(0.0), 50.0..200.0f64],
    )
        .prop_map(|(v, m)| {
            (
                v.into_iter()
                    .map(|(k, x, y, s, a)| random_spec(k, x, y, s, a))
                    .collect(),
                m,
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Never longer than a dense-grid path (a feasible polyline found independently),
    /// never shorter than the straight line, threat free (so never shorter than the
    /// optimum), and the lower bound below it. (The grid is not compared the other way:
    /// it cannot pass gaps narrower than its spacing, which the reference takes.)
    #[test]
    fn reference_against_a_dense_grid((specs, margin) in threats()) {
        let field = ThreatField::from_specs(&specs, margin).unwrap();
        let (s, g) = (Point2::new(200.0, 300.0), Point2::new(9_800.0, 9_600.0));
        let a = Aabb::from_points(Point2::new(0.0, 0.0), Point2::new(10_000.0, 10_000.0));
        prop_assume!(!field.contains(s) && !field.contains(g));
        let grid = grid_shortest(&field, s, g, a, 200.0);
        match shortest_path(&field, s, g, a, &ReferenceOptions::default()) {
            Ok(p) => {
                assert_valid(&field, &p);
                prop_assert!(p.length_m >= s.distance(g) - 1e-9);
                if let Some(grid) = grid {
                    prop_assert!(p.length_m <= grid + 1e-6, "{} > grid {grid}", p.length_m);
                }
            }
            Err(e) => prop_assert!(grid.is_none(), "{e} but the grid found {grid:?}"),
        }
    }

    /// No planner (the six of Table 3, a reference-seeded swarm, the reference planner)
    /// returns a threat-free polyline shorter than the reference's lower bound: that would
    /// be a geometry bug in one of them. And the reference path is threat free under the
    /// exact checks (`assert_valid`).
    #[test]
    fn no_planner_beats_the_reference((specs, margin) in threats(), seed in 0u64..1_000) {
        let field = ThreatField::from_specs(&specs, margin).unwrap();
        let (s, g) = (Pose2::new(200.0, 300.0, 0.0), Pose2::new(9_800.0, 9_600.0, 0.0));
        prop_assume!(!field.contains(s.position) && !field.contains(g.position));
        let req = PlanRequest::new(s, g, &field, 300.0);
        let reference = ReferencePlanner::default().reference(&req);
        let config = PlannerConfig {
            population: 20,
            swarm: SwarmPlannerConfig {
                waypoints: WaypointCount::Fixed(3),
                max_iterations: 20,
                ..SwarmPlannerConfig::default()
            },
            rrt: RrtParams { step_m: 500.0, ..RrtParams::default() }.with_max_iterations(1_500),
            ..PlannerConfig::default()
        };
        let mut planners: Vec<Box<dyn Planner>> = PlannerKind::ALL
            .iter()
            .map(|&k| build_planner(k, &config).unwrap())
            .collect();
        let mut seeded = config.clone();
        seeded.swarm.reference_seed = true;
        planners.push(build_planner(PlannerKind::IbatsPpg, &seeded).unwrap());
        planners.push(Box::new(ReferencePlanner::default()));
        for planner in &planners {
            let out = planner.plan(&req, &mut sead_swarm::rng_from_seed(seed)).unwrap();
            if out.status.is_exact() {
                prop_assert!(!path::polyline_intersects(&field, &out.waypoints));
                let lower = match &reference {
                    Ok(p) => p.lower_bound_m,
                    Err(e) => panic!("{} found a path, the reference says {e}", planner.name()),
                };
                let len = path::polyline_length_m(&out.waypoints);
                prop_assert!(len >= lower - 1e-6, "{}: {len} < {lower}", planner.name());
            }
        }
        if let Ok(p) = &reference {
            assert_valid(&field, p);
        }
    }
}

#[test]
fn the_planner_returns_a_threat_free_polyline_just_above_the_reference() {
    let field = crate::common::crossing_field();
    let req = PlanRequest::new(
        crate::common::crossing_start(),
        crate::common::crossing_goal(),
        &field,
        300.0,
    );
    let planner = ReferencePlanner::default();
    let reference = planner.reference(&req).unwrap();
    assert_valid(&field, &reference);
    let out = planner
        .plan(&req, &mut sead_swarm::rng_from_seed(0))
        .unwrap();
    assert!(out.status.is_exact());
    assert!(!path::polyline_intersects(&field, &out.waypoints));
    assert!(out.stats.length_m >= reference.lower_bound_m);
    assert!(out.stats.length_m < reference.length_m * 1.01);
    // The Dubins waypoints run from start to goal through the tangent points.
    let w = reference.waypoints();
    assert_eq!(w.first(), Some(&req.start.position));
    assert_eq!(w.last(), Some(&req.goal.position));
    assert!(path::polyline_length_m(&w) <= reference.length_m + 1e-6);
    // Deterministic.
    assert_eq!(planner.reference(&req).unwrap(), reference);
}
