//! Requests without a threat-free answer return the infeasible status, quickly.

use sead_geom::{Pose2, ThreatField, ThreatSpec};
use sead_ppg::{InfeasibleReason, PathObjective, PlanRequest, PlanStatus, PpgError};

use crate::common::*;

#[test]
fn goal_inside_a_threat_is_infeasible_for_every_planner() {
    let field = crossing_field();
    // (3 km, 3.2 km) is the centre of the first disc.
    let req = PlanRequest::new(
        crossing_start(),
        Pose2::new(3_000.0, 3_200.0, 0.0),
        &field,
        600.0,
    );
    for p in six_planners(PathObjective::Polyline) {
        let out = p.plan(&req, &mut sead_swarm::rng_from_seed(1)).unwrap();
        assert_eq!(
            out.status,
            PlanStatus::Infeasible {
                reason: InfeasibleReason::GoalInThreat
            },
            "{}",
            p.name()
        );
        assert!(out.waypoints.is_empty());
    }
}

#[test]
fn start_inside_a_threat_is_infeasible() {
    let field = crossing_field();
    let req = PlanRequest::new(
        Pose2::new(6_000.0, 5_800.0, 0.0),
        crossing_goal(),
        &field,
        600.0,
    );
    for p in six_planners(PathObjective::Polyline) {
        let out = p.plan(&req, &mut sead_swarm::rng_from_seed(1)).unwrap();
        assert_eq!(
            out.status,
            PlanStatus::Infeasible {
                reason: InfeasibleReason::StartInThreat
            },
            "{}",
            p.name()
        );
    }
}

#[test]
fn goal_within_the_safety_radius_is_infeasible() {
    // 100 m outside the first disc's rim, inside its 150 m margin.
    let field = crossing_field().with_margin(150.0).unwrap();
    let req = PlanRequest::new(
        crossing_start(),
        Pose2::new(3_000.0, 4_500.0, 0.0),
        &field,
        600.0,
    );
    let p = &six_planners(PathObjective::Polyline)[3];
    let out = p.plan(&req, &mut sead_swarm::rng_from_seed(1)).unwrap();
    assert_eq!(
        out.status,
        PlanStatus::Infeasible {
            reason: InfeasibleReason::GoalInThreat
        }
    );
}

/// Twelve overlapping discs on a ring of radius 3 km around the start.
fn ring_field() -> ThreatField {
    let specs: Vec<ThreatSpec> = (0..12)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 12.0;
            ThreatSpec::Circle {
                center_m: [5_000.0 + 3_000.0 * a.cos(), 5_000.0 + 3_000.0 * a.sin()],
                radius_m: 1_200.0,
            }
        })
        .collect();
    ThreatField::from_specs(&specs, 0.0).unwrap()
}

#[test]
fn start_enclosed_by_threats_is_infeasible_for_every_planner() {
    let field = ring_field();
    let req = PlanRequest::new(
        Pose2::new(5_000.0, 5_000.0, 0.0),
        Pose2::new(15_000.0, 14_000.0, 0.0),
        &field,
        600.0,
    );
    for p in six_planners(PathObjective::Polyline) {
        let out = p.plan(&req, &mut sead_swarm::rng_from_seed(2)).unwrap();
        match (&out.status, p.name().ends_with("PPG")) {
            (
                PlanStatus::Infeasible {
                    reason: InfeasibleReason::Disconnected,
                },
                true,
            ) => {}
            (
                PlanStatus::Infeasible {
                    reason: InfeasibleReason::BudgetExhausted { iterations, .. },
                },
                false,
            ) => {
                assert!(*iterations <= 6_000);
            }
            (status, _) => panic!("{}: {status:?}", p.name()),
        }
        assert!(out.waypoints.is_empty());
    }
}

#[test]
fn goal_enclosed_by_threats_is_proved_disconnected() {
    let field = ring_field();
    let req = PlanRequest::new(
        Pose2::new(15_000.0, 14_000.0, 0.0),
        Pose2::new(5_000.0, 5_000.0, 0.0),
        &field,
        600.0,
    );
    let p = &six_planners(PathObjective::Polyline)[0];
    let out = p.plan(&req, &mut sead_swarm::rng_from_seed(2)).unwrap();
    assert_eq!(
        out.status,
        PlanStatus::Infeasible {
            reason: InfeasibleReason::Disconnected
        }
    );
}

#[test]
fn malformed_requests_are_errors() {
    let field = crossing_field();
    let planners = six_planners(PathObjective::Polyline);
    let mut bad = PlanRequest::new(crossing_start(), crossing_goal(), &field, 600.0);
    bad.goal.position.x = f64::NAN;
    let zero_radius = PlanRequest::new(crossing_start(), crossing_goal(), &field, 0.0);
    for p in &planners {
        let mut rng = sead_swarm::rng_from_seed(1);
        assert!(matches!(
            p.plan(&bad, &mut rng),
            Err(PpgError::NotFinite { what: "goal.x", .. })
        ));
        assert!(matches!(
            p.plan(&zero_radius, &mut rng),
            Err(PpgError::BadTurnRadius { .. })
        ));
    }
}
