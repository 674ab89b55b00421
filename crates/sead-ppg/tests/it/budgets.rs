//! Stop rules (iterations, evaluations, deadline), the area as the search region, the
//! disconnection proof over the area, the reference seed, and the defaults that work.

use std::time::Duration;

use sead_geom::{Aabb, Point2, Pose2, ThreatField, ThreatSpec};
use sead_ppg::{
    InfeasibleReason, PathObjective, PlanRequest, PlanStatus, Planner, PlannerConfig, PlannerKind,
    ReferencePlanner, Rrt, RrtParams, RrtStar, RrtStarParams, SwarmPlannerConfig, WaypointCount,
    build_planner, ipso_ppg, path,
};
use sead_swarm::{Deadline, StopReason, rng_from_seed};

use crate::common::*;

fn passed() -> Option<Deadline> {
    Some(Deadline::after(Duration::ZERO))
}

#[test]
fn a_passed_deadline_stops_every_planner_with_the_best_so_far() {
    let field = crossing_field();
    let req =
        PlanRequest::new(crossing_start(), crossing_goal(), &field, 300.0).with_deadline(passed());
    for p in six_planners(PathObjective::Polyline) {
        let out = p.plan(&req, &mut rng_from_seed(3)).unwrap();
        assert_eq!(
            out.stats.stopped_by,
            Some(StopReason::Deadline),
            "{}",
            p.name()
        );
        assert!(out.stats.deadline_reached());
        if p.name().ends_with("PPG") {
            // The initial population is evaluated: a path (maybe approximate) comes back.
            assert!(!out.waypoints.is_empty(), "{}", p.name());
            assert_eq!(out.stats.iterations, 0);
        } else {
            assert!(
                matches!(
                    out.status,
                    PlanStatus::Infeasible {
                        reason: InfeasibleReason::BudgetExhausted { iterations: 0, .. }
                    }
                ),
                "{}: {:?}",
                p.name(),
                out.status
            );
        }
    }
}

#[test]
fn a_far_deadline_changes_no_result() {
    let field = crossing_field();
    let plain = PlanRequest::new(crossing_start(), crossing_goal(), &field, 300.0);
    let far = plain.with_deadline(Some(Deadline::after(Duration::from_secs(3_600))));
    for p in six_planners(PathObjective::Polyline) {
        let a = p.plan(&plain, &mut rng_from_seed(5)).unwrap();
        let b = p.plan(&far, &mut rng_from_seed(5)).unwrap();
        assert_eq!(a.waypoints, b.waypoints, "{}", p.name());
        assert_eq!(a.status, b.status, "{}", p.name());
        assert_eq!(a.stats.stopped_by, b.stats.stopped_by, "{}", p.name());
    }
}

#[test]
fn evaluation_budgets_stop_swarm_and_rrt_runs() {
    let field = crossing_field();
    let req = PlanRequest::new(crossing_start(), crossing_goal(), &field, 300.0);
    let swarm = ipso_ppg(
        20,
        SwarmPlannerConfig {
            waypoints: WaypointCount::Fixed(3),
            max_iterations: 1_000,
            max_evaluations: Some(200),
            objective: PathObjective::Polyline,
            ..SwarmPlannerConfig::default()
        },
    )
    .unwrap();
    let out = swarm.plan(&req, &mut rng_from_seed(1)).unwrap();
    assert_eq!(out.stats.stopped_by, Some(StopReason::MaxEvaluations));
    assert_eq!(out.stats.evaluations, 200);

    let rrt = Rrt::new(RrtParams {
        max_evaluations: Some(50),
        ..RrtParams::paper().with_max_iterations(100_000)
    })
    .unwrap();
    let out = rrt.plan(&req, &mut rng_from_seed(1)).unwrap();
    assert_eq!(out.stats.stopped_by, Some(StopReason::MaxEvaluations));
    assert!(out.stats.evaluations <= 51, "{}", out.stats.evaluations);

    // RRT* keeps improving until its budget and returns the cheapest path found by then.
    let star = RrtStar::new(
        RrtParams {
            max_evaluations: Some(20_000),
            ..RrtParams::default().with_max_iterations(1_000_000)
        },
        RrtStarParams::default(),
    )
    .unwrap();
    let out = star.plan(&req, &mut rng_from_seed(1)).unwrap();
    assert_eq!(out.stats.stopped_by, Some(StopReason::MaxEvaluations));
    assert!(out.status.is_exact(), "{:?}", out.status);
    assert!(
        RrtParams {
            max_evaluations: Some(0),
            ..RrtParams::default()
        }
        .check()
        .is_err()
    );
}

#[test]
fn every_planner_stays_inside_the_area() {
    let field = crossing_field();
    // The search boxes (5 km around start and goal) reach far outside this area.
    let area = Aabb::from_points(Point2::new(0.0, 0.0), Point2::new(12_000.0, 12_000.0));
    let req = PlanRequest::new(crossing_start(), crossing_goal(), &field, 300.0).with_area(area);
    let region = req.region(&sead_ppg::SearchBox::default());
    assert_eq!((region.min, region.max), (area.min, area.max));
    for p in six_planners(PathObjective::Polyline) {
        let out = p.plan(&req, &mut rng_from_seed(2)).unwrap();
        for w in &out.waypoints {
            assert!(area.contains(*w), "{}: {w:?} outside the area", p.name());
        }
    }
}

/// A 30 km wall between a start and a goal 4 km apart: every route leaves the start-goal
/// box grown by 5 km, but the area lets it round the wall's end.
#[test]
fn the_disconnection_proof_covers_the_area_not_only_the_search_box() {
    let field = ThreatField::from_specs(
        &[ThreatSpec::Polygon {
            vertices_m: vec![
                [-15_000.0, -200.0],
                [15_000.0, -200.0],
                [15_000.0, 200.0],
                [-15_000.0, 200.0],
            ],
        }],
        0.0,
    )
    .unwrap();
    let (s, g) = (
        Pose2::new(0.0, -2_000.0, 0.0),
        Pose2::new(0.0, 2_000.0, 0.0),
    );
    let area = Aabb::from_points(
        Point2::new(-20_000.0, -20_000.0),
        Point2::new(20_000.0, 20_000.0),
    );
    let config = PlannerConfig {
        population: 20,
        swarm: SwarmPlannerConfig {
            waypoints: WaypointCount::Fixed(2),
            max_iterations: 10,
            objective: PathObjective::Polyline,
            ..SwarmPlannerConfig::default()
        },
        ..PlannerConfig::default()
    };
    let swarm = build_planner(PlannerKind::IpsoPpg, &config).unwrap();
    for req in [
        PlanRequest::new(s, g, &field, 300.0),
        PlanRequest::new(s, g, &field, 300.0).with_area(area),
    ] {
        let out = swarm.plan(&req, &mut rng_from_seed(1)).unwrap();
        assert!(
            !matches!(
                out.status,
                PlanStatus::Infeasible {
                    reason: InfeasibleReason::Disconnected
                }
            ),
            "a path round the wall exists: {:?}",
            out.status
        );
    }
    // The reference goes round the wall's end inside the area.
    let reference = ReferencePlanner {
        area: Some(area),
        ..ReferencePlanner::default()
    };
    let out = reference
        .plan(
            &PlanRequest::new(s, g, &field, 300.0),
            &mut rng_from_seed(1),
        )
        .unwrap();
    assert!(out.status.is_exact());
    assert!(out.stats.length_m > 30_000.0);
}

/// With the reference seed, the swarm planner's result is threat free and within 1 % of
/// the reference length even with a tiny budget that fails without it.
#[test]
fn the_reference_seed_brings_a_tiny_swarm_close_to_the_optimum() {
    let field = crossing_field();
    let req = PlanRequest::new(crossing_start(), crossing_goal(), &field, 300.0);
    let reference = ReferencePlanner::default().reference(&req).unwrap();
    let tiny = |seeded: bool| {
        ipso_ppg(
            10,
            SwarmPlannerConfig {
                waypoints: WaypointCount::Auto { min: 2, max: 8 },
                max_iterations: 5,
                reference_seed: seeded,
                objective: PathObjective::Polyline,
                ..SwarmPlannerConfig::default()
            },
        )
        .unwrap()
    };
    let seeded = tiny(true).plan(&req, &mut rng_from_seed(4)).unwrap();
    assert!(seeded.status.is_exact(), "{:?}", seeded.status);
    assert!(!path::polyline_intersects(&field, &seeded.waypoints));
    assert!(seeded.stats.length_m >= reference.lower_bound_m - 1e-6);
    assert!(
        seeded.stats.length_m <= 1.01 * reference.length_m,
        "{} vs {}",
        seeded.stats.length_m,
        reference.length_m
    );
    let plain = tiny(false).plan(&req, &mut rng_from_seed(4)).unwrap();
    assert!(!plain.status.is_exact() || plain.stats.length_m > seeded.stats.length_m);
}

/// The default RRT-family settings cross the paper's 40 km Table 3 field (the paper's
/// own, 500 samples of 0.15 km, cannot).
#[test]
fn the_default_rrt_settings_cross_a_forty_km_field() {
    let specs = [
        ThreatSpec::Circle {
            center_m: [8_000.0, 8_500.0],
            radius_m: 2_500.0,
        },
        ThreatSpec::Triangle {
            center_m: [14_500.0, 13_500.0],
            side_m: 5_000.0,
            azimuth_rad: std::f64::consts::FRAC_PI_4,
        },
        ThreatSpec::Ellipse {
            center_m: [20_000.0, 20_000.0],
            semi_minor_m: 2_000.0,
            axis_ratio: 2.0,
            azimuth_rad: -std::f64::consts::FRAC_PI_4,
        },
        ThreatSpec::Circle {
            center_m: [26_500.0, 27_000.0],
            radius_m: 3_000.0,
        },
        ThreatSpec::Triangle {
            center_m: [33_000.0, 32_500.0],
            side_m: 4_500.0,
            azimuth_rad: -std::f64::consts::FRAC_PI_2,
        },
    ];
    let field = ThreatField::from_specs(&specs, 0.0).unwrap();
    let area = Aabb::from_points(Point2::new(0.0, 0.0), Point2::new(40_000.0, 40_000.0));
    let req = PlanRequest::new(
        Pose2::new(2_000.0, 2_000.0, std::f64::consts::FRAC_PI_4),
        Pose2::new(38_000.0, 38_000.0, std::f64::consts::FRAC_PI_4),
        &field,
        800.0,
    )
    .with_area(area);
    let config = PlannerConfig::default();
    let paper = PlannerConfig::paper();
    for kind in [
        PlannerKind::Rrt,
        PlannerKind::Berrt,
        PlannerKind::SasRrt,
        PlannerKind::RrtStar,
    ] {
        let planner = build_planner(kind, &config).unwrap();
        let paper_planner = build_planner(kind, &paper).unwrap();
        let mut ok = 0;
        let mut paper_ok = 0;
        for seed in 0..5 {
            ok += usize::from(
                planner
                    .plan(&req, &mut rng_from_seed(seed))
                    .unwrap()
                    .status
                    .is_exact(),
            );
            paper_ok += usize::from(
                paper_planner
                    .plan(&req, &mut rng_from_seed(seed))
                    .unwrap()
                    .status
                    .is_exact(),
            );
        }
        assert_eq!(ok, 5, "{}: {ok}/5 with the defaults", planner.name());
        assert!(
            paper_ok < 5,
            "{}: the paper's settings crossed {paper_ok}/5",
            planner.name()
        );
    }
}
