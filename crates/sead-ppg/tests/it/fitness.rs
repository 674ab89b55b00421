//! The penalty fitness of Eqs. (15)-(18) on hand-built cases.

use sead_dubins::{DubinsChain, PointAtNext};
use sead_geom::{Aabb, Point2, Pose2, ThreatField, ThreatSpec};
use sead_ppg::{PathObjective, WaypointProblem};

/// delta of the hand-built cases: 1000 (in metres here), so the sums read as in Eqs. 15-17.
const DELTA: f64 = 1000.0;
use sead_swarm::Problem;

fn disc_field() -> ThreatField {
    // One disc of 1 km at (5 km, 0); a second one overlapping it around (5.5 km, 0).
    ThreatField::from_specs(
        &[
            ThreatSpec::Circle {
                center_m: [5_000.0, 0.0],
                radius_m: 1_000.0,
            },
            ThreatSpec::Circle {
                center_m: [5_600.0, 0.0],
                radius_m: 500.0,
            },
        ],
        0.0,
    )
    .unwrap()
}

fn problem(field: &ThreatField, l: usize, objective: PathObjective) -> WaypointProblem<'_> {
    let region = Aabb {
        min: Point2::new(-5_000.0, -5_000.0),
        max: Point2::new(15_000.0, 5_000.0),
    };
    WaypointProblem::new(
        field,
        Pose2::new(0.0, 0.0, 0.0),
        Pose2::new(10_000.0, 0.0, 0.0),
        l,
        region,
        DELTA,
        objective,
        500.0,
        8,
    )
}

#[test]
fn waypoint_inside_one_threat_costs_delta_and_skips_j2() {
    let field = disc_field();
    let p = problem(&field, 1, PathObjective::Polyline);
    let x = [4_500.0, 0.0]; // inside the big disc only
    let t = p.terms(&x);
    assert_eq!(t.waypoint_hits, 1);
    assert_eq!(t.j1, 1000.0);
    assert_eq!(
        t.segment_hits, None,
        "Eq. 18: J2 is not computed when J1 != 0"
    );
    assert_eq!(t.j2, 0.0);
    assert!((t.length_m - 10_000.0).abs() < 1e-9);
    assert!((t.fitness - 11_000.0).abs() < 1e-9);
    assert_eq!(p.cost(&x), t.fitness);
    assert!(!t.feasible());
}

#[test]
fn waypoint_inside_two_overlapping_threats_counts_twice() {
    let field = disc_field();
    let p = problem(&field, 1, PathObjective::Polyline);
    let t = p.terms(&[5_500.0, 0.0]);
    assert_eq!(t.waypoint_hits, 2);
    assert!((t.fitness - (10_000.0 + 2_000.0)).abs() < 1e-9);
}

#[test]
fn free_waypoint_with_one_crossing_segment_costs_delta_per_threat() {
    let field = disc_field();
    let p = problem(&field, 1, PathObjective::Polyline);
    // A_S -> A_1 is clear of both discs; A_1 -> A_E passes 0.6 km from (5 km, 0): inside the
    // big disc only (the line passes 0.65 km from the small disc's centre).
    let a1 = Point2::new(2_000.0, 1_200.0);
    let t = p.terms(&[a1.x, a1.y]);
    assert_eq!(t.waypoint_hits, 0);
    assert_eq!(t.segment_hits, Some(1));
    let length = a1.distance(Point2::ORIGIN) + a1.distance(Point2::new(10_000.0, 0.0));
    assert!((t.length_m - length).abs() < 1e-9);
    assert!((t.fitness - (length + 1000.0)).abs() < 1e-9);
}

#[test]
fn segment_through_both_discs_counts_both() {
    let field = disc_field();
    let p = problem(&field, 1, PathObjective::Polyline);
    // A_1 above the field: both segments clear; A_1 on the axis before the discs: the second
    // segment crosses both discs.
    let clear = p.terms(&[5_000.0, 3_000.0]);
    assert_eq!((clear.waypoint_hits, clear.segment_hits), (0, Some(0)));
    assert!(clear.feasible());
    assert!((clear.fitness - 2.0 * (5_000.0f64.hypot(3_000.0))).abs() < 1e-9);
    let through = p.terms(&[2_000.0, 0.0]);
    assert_eq!((through.waypoint_hits, through.segment_hits), (0, Some(2)));
    assert!((through.fitness - (10_000.0 + 2_000.0)).abs() < 1e-9);
}

#[test]
fn several_waypoints_sum_hits_over_all_points_and_segments() {
    let field = disc_field();
    let p = problem(&field, 3, PathObjective::Polyline);
    // Two waypoints inside the big disc (one also in the small one): J1 = 3 delta.
    let x = [4_500.0, 0.0, 5_500.0, 0.0, 8_000.0, 3_000.0];
    let t = p.terms(&x);
    assert_eq!(t.waypoint_hits, 3);
    assert_eq!(t.segment_hits, None);
    let pts = p.decode(&x);
    assert_eq!(pts.len(), 5);
    let length: f64 = pts.windows(2).map(|w| w[0].distance(w[1])).sum();
    assert!((t.fitness - (length + 3_000.0)).abs() < 1e-9);
}

#[test]
fn dubins_objective_measures_the_chain() {
    let field = ThreatField::new(Vec::new());
    let p = problem(&field, 2, PathObjective::DubinsChain);
    let x = [3_000.0, 2_000.0, 7_000.0, -1_000.0];
    let t = p.terms(&x);
    let chain = DubinsChain::through(
        Pose2::new(0.0, 0.0, 0.0),
        &[
            Point2::new(3_000.0, 2_000.0),
            Point2::new(7_000.0, -1_000.0),
        ],
        Pose2::new(10_000.0, 0.0, 0.0),
        500.0,
        &PointAtNext,
    )
    .unwrap();
    assert!((t.length_m - chain.length_m()).abs() < 1e-6);
    assert_eq!(t.chain_hits, Some(0));
    assert!(
        t.fitness
            >= p.decode(&x)
                .windows(2)
                .map(|w| w[0].distance(w[1]))
                .sum::<f64>()
    );
}

#[test]
fn dubins_objective_penalises_a_chain_that_cuts_into_a_threat() {
    // The start heads straight at a 1 km disc from 0.3 km off its rim; with a 1.5 km turn
    // radius every flyable path enters it, although the polyline turns away cleanly.
    let field = ThreatField::from_specs(
        &[ThreatSpec::Circle {
            center_m: [5_000.0, 0.0],
            radius_m: 1_000.0,
        }],
        0.0,
    )
    .unwrap();
    let region = Aabb {
        min: Point2::new(0.0, -5_000.0),
        max: Point2::new(15_000.0, 8_000.0),
    };
    let p = WaypointProblem::new(
        &field,
        Pose2::new(5_000.0, 1_300.0, -std::f64::consts::FRAC_PI_2),
        Pose2::new(10_000.0, 3_000.0, 0.0),
        1,
        region,
        DELTA,
        PathObjective::DubinsChain,
        1_500.0,
        8,
    );
    let x = [8_000.0, 3_000.0];
    let t = p.terms(&x);
    assert_eq!((t.waypoint_hits, t.segment_hits), (0, Some(0)));
    assert!(t.chain_hits.unwrap() >= 1);
    assert!(t.j3 >= 1000.0);
    assert!((t.fitness - (t.length_m + t.j3)).abs() < 1e-9);
    assert!(!t.feasible());
}

#[test]
fn feasible_individual_is_feasible() {
    let field = disc_field();
    let p = problem(&field, 3, PathObjective::Polyline);
    let mut rng = sead_swarm::rng_from_seed(3);
    let mut x = [0.0; 6];
    let mut found = 0;
    for _ in 0..20 {
        if p.feasible_individual(&mut rng, &mut x) {
            found += 1;
            let t = p.terms(&x);
            assert!(t.feasible(), "{t:?}");
            assert!(sead_swarm::within_bounds(p.bounds(), &x));
        }
    }
    assert!(found >= 15, "only {found} of 20");
}

mod brute_force {
    use proptest::prelude::*;
    use sead_geom::{Aabb, Point2, Pose2, Primitive, Segment, ThreatField, ThreatSpec};
    use sead_ppg::{PAPER_PENALTY_DELTA, PathObjective, WaypointProblem};

    fn spec() -> impl Strategy<Value = ThreatSpec> {
        let c = (0.0..10_000.0f64, 0.0..10_000.0f64);
        prop_oneof![
            (c.clone(), 200.0..2_000.0f64).prop_map(|((x, y), r)| ThreatSpec::Circle {
                center_m: [x, y],
                radius_m: r
            }),
            (c.clone(), 300.0..3_000.0f64, -3.2..3.2f64).prop_map(|((x, y), s, a)| {
                ThreatSpec::Triangle {
                    center_m: [x, y],
                    side_m: s,
                    azimuth_rad: a,
                }
            }),
            (c, 200.0..1_500.0f64, 1.05..3.0f64, -3.2..3.2f64).prop_map(|((x, y), r, k, a)| {
                ThreatSpec::Ellipse {
                    center_m: [x, y],
                    semi_minor_m: r,
                    axis_ratio: k,
                    azimuth_rad: a,
                }
            }),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// Eqs. (15)-(18) computed directly with the field's own counting queries.
        #[test]
        fn fitness_matches_eqs_15_to_18_by_brute_force(
            specs in prop::collection::vec(spec(), 1..8),
            margin_m in prop_oneof![Just(0.0), 10.0..300.0f64],
            x in prop::collection::vec(0.0..10_000.0f64, 6),
        ) {
            let field = ThreatField::from_specs(&specs, margin_m).unwrap();
            let region = Aabb { min: Point2::new(0.0, 0.0), max: Point2::new(10_000.0, 10_000.0) };
            let (start, goal) = (Point2::new(0.0, 0.0), Point2::new(10_000.0, 10_000.0));
            let p = WaypointProblem::new(
                &field,
                Pose2::at(start, 0.0),
                Pose2::at(goal, 0.0),
                3,
                region,
                PAPER_PENALTY_DELTA,
                PathObjective::Polyline,
                500.0,
                4,
            );
            let pts = [start, Point2::new(x[0], x[1]), Point2::new(x[2], x[3]), Point2::new(x[4], x[5]), goal];
            let length: f64 = pts.windows(2).map(|w| w[0].distance(w[1])).sum();
            let j1 = PAPER_PENALTY_DELTA
                * pts[1..4].iter().map(|&q| field.count_containing(q)).sum::<usize>() as f64;
            let j2 = PAPER_PENALTY_DELTA
                * pts
                    .windows(2)
                    .map(|w| field.count_intersecting(&Primitive::Segment(Segment::new(w[0], w[1]))))
                    .sum::<usize>() as f64;
            let expected = length + j1 + if j1 == 0.0 { j2 } else { 0.0 };
            let t = p.terms(&x);
            prop_assert!((t.fitness - expected).abs() <= 1e-9 * expected, "{} vs {}", t.fitness, expected);
            prop_assert_eq!(t.j1, j1);
        }
    }
}
