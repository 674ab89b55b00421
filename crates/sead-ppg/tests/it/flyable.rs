//! The flyable-path stage: pruning, the exact chain check, and its typed errors.

use std::time::Duration;

use sead_geom::{Point2, Pose2, ThreatField, ThreatSpec};
use sead_ppg::{
    FlyableError, InfeasibleReason, PathObjective, PlanOutcome, PlanRequest, PlanStats, PlanStatus,
    PlannerKind, WaypointPruning, flyable_path, path,
};

use crate::common::*;

fn exact_outcome(waypoints: Vec<Point2>) -> PlanOutcome {
    PlanOutcome {
        status: PlanStatus::Exact,
        stats: PlanStats {
            length_m: path::polyline_length_m(&waypoints),
            nodes: waypoints.len(),
            tree_size: 0,
            evaluations: 0,
            iterations: 0,
            elapsed: Duration::ZERO,
            best_cost_history: Vec::new(),
            stopped_by: None,
        },
        waypoints,
    }
}

#[test]
fn a_planner_without_a_path_gives_no_flyable_path() {
    let field = crossing_field();
    let goal_in_threat = Pose2::new(3_000.0, 3_200.0, 0.0);
    let req = PlanRequest::new(crossing_start(), goal_in_threat, &field, 600.0);
    let planner = &six_planners(PathObjective::Polyline)[3];
    let outcome = planner
        .plan(&req, &mut sead_swarm::rng_from_seed(1))
        .unwrap();
    let err = flyable_path(&req, &outcome, WaypointPruning::LineOfSight).unwrap_err();
    assert_eq!(
        err,
        FlyableError::NoPath {
            status: PlanStatus::Infeasible {
                reason: InfeasibleReason::GoalInThreat
            }
        }
    );
    assert!(
        err.to_string().contains("goal lies inside a threat"),
        "{err}"
    );
}

#[test]
fn a_chain_entering_a_threat_is_reported_with_its_exact_exposure() {
    // Start heading north, goal to the east: the chain swings north of the straight line.
    let (start, goal) = (
        Pose2::new(0.0, 0.0, std::f64::consts::FRAC_PI_2),
        Pose2::new(10_000.0, 0.0, 0.0),
    );
    let empty = ThreatField::new(Vec::new());
    let line = vec![start.position, goal.position];
    let free_chain = path::smooth(&PlanRequest::new(start, goal, &empty, 2_000.0), &line).unwrap();
    let on_chain = free_chain.pose_at(0.2 * free_chain.length_m()).position;
    // The straight line is y = 0: the disc below misses it.
    assert!(
        on_chain.y > 300.0,
        "the chain must leave the line: {on_chain:?}"
    );
    // A small disc on the chain that the straight polyline misses.
    let field = ThreatField::from_specs(
        &[ThreatSpec::Circle {
            center_m: [on_chain.x, on_chain.y],
            radius_m: 100.0,
        }],
        0.0,
    )
    .unwrap();
    let req = PlanRequest::new(start, goal, &field, 2_000.0);
    assert!(!path::polyline_intersects(&field, &line));
    let err = flyable_path(&req, &exact_outcome(line), WaypointPruning::Keep).unwrap_err();
    match err {
        FlyableError::EntersThreat {
            radius_m,
            exposure_m,
        } => {
            assert_eq!(radius_m, 2_000.0);
            assert_eq!(exposure_m, path::chain_exposure_m(&field, &free_chain));
            assert!(exposure_m > 0.0);
        }
        other => panic!("expected EntersThreat, got {other:?}"),
    }
}

#[test]
fn rrt_waypoints_are_pruned_and_the_chain_is_threat_free() {
    let field = crossing_field();
    let req = PlanRequest::new(crossing_start(), crossing_goal(), &field, 300.0);
    let kinds = PlannerKind::ALL;
    let planners = six_planners(PathObjective::DubinsChain);
    let mut checked = 0;
    for (kind, planner) in kinds.iter().zip(&planners) {
        for seed in 0..3 {
            let outcome = planner
                .plan(&req, &mut sead_swarm::derive_rng(5, seed))
                .unwrap();
            let Ok(flyable) = flyable_path(&req, &outcome, kind.waypoint_pruning()) else {
                continue;
            };
            checked += 1;
            assert!(
                !path::chain_intersects(&field, &flyable.chain),
                "{}",
                kind.name()
            );
            assert_eq!(flyable.waypoints.first(), Some(&req.start.position));
            assert_eq!(flyable.waypoints.last(), Some(&req.goal.position));
            if kind.is_swarm() {
                assert_eq!(flyable.waypoints, outcome.waypoints);
            } else {
                assert!(flyable.waypoints.len() <= outcome.waypoints.len());
            }
            // Dense sampling of the chain agrees with the exact check.
            let n = (flyable.chain.length_m() / 10.0).ceil() as usize;
            for k in 0..=n {
                let p = flyable
                    .chain
                    .pose_at(flyable.chain.length_m() * k as f64 / n as f64);
                assert!(!field.contains(p.position), "{} at {k}/{n}", kind.name());
            }
        }
    }
    assert!(checked >= 9, "only {checked} flyable paths of 18");
}
