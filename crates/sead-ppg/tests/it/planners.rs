//! Behaviour of the individual planners.

use sead_geom::{Pose2, ThreatField};
use sead_ppg::{
    PathObjective, PlanRequest, PlanStatus, Planner, RrtParams, SasParams, SasRrt,
    SwarmPlannerConfig, WaypointCount, ipso_ppg, path,
};

use crate::common::*;

#[test]
fn planner_names_follow_table3() {
    let names: Vec<String> = six_planners(PathObjective::Polyline)
        .iter()
        .map(|p| p.name().to_owned())
        .collect();
    assert_eq!(
        names,
        ["IBats-PPG", "IPSO-PPG", "RRT", "BERRT", "SAS-RRT", "RRT*"]
    );
}

#[test]
fn swarm_planner_finds_the_straight_line_in_an_empty_field() {
    let field = ThreatField::new(Vec::new());
    let req = PlanRequest::new(
        Pose2::new(0.0, 0.0, 0.0),
        Pose2::new(10_000.0, 5_000.0, 0.0),
        &field,
        500.0,
    );
    for p in &six_planners(PathObjective::Polyline)[..2] {
        let out = p.plan(&req, &mut sead_swarm::rng_from_seed(9)).unwrap();
        assert_eq!(out.status, PlanStatus::Exact);
        let direct = 10_000.0f64.hypot(5_000.0);
        assert!(
            out.stats.length_m < direct * 1.01,
            "{}: {}",
            p.name(),
            out.stats.length_m
        );
        assert!(out.stats.evaluations > 0);
    }
}

#[test]
fn swarm_planners_beat_the_rrt_family_on_length() {
    let field = crossing_field();
    let req = PlanRequest::new(crossing_start(), crossing_goal(), &field, 600.0);
    let planners = six_planners(PathObjective::Polyline);
    let mut best = [f64::INFINITY; 6];
    for (k, p) in planners.iter().enumerate() {
        for seed in 0..3 {
            let out = p.plan(&req, &mut sead_swarm::derive_rng(21, seed)).unwrap();
            if out.status.is_exact() {
                best[k] = best[k].min(out.stats.length_m);
            }
        }
    }
    let swarm = best[0].min(best[1]);
    assert!(swarm.is_finite());
    for (k, b) in best.iter().enumerate().skip(2) {
        assert!(swarm < *b, "swarm {swarm} vs {} {b}", planners[k].name());
    }
}

#[test]
fn auto_waypoint_count_is_no_worse_than_each_fixed_count() {
    let field = crossing_field();
    let req = PlanRequest::new(crossing_start(), crossing_goal(), &field, 600.0);
    let config = |waypoints| SwarmPlannerConfig {
        waypoints,
        max_iterations: 30,
        ..SwarmPlannerConfig::default()
    };
    let auto = ipso_ppg(30, config(WaypointCount::Auto { min: 2, max: 3 })).unwrap();
    let out = auto.plan(&req, &mut sead_swarm::rng_from_seed(4)).unwrap();
    assert!(out.status.is_exact());
    assert!(matches!(out.stats.nodes, 4 | 5));
    // The auto run draws one seed per L, in order, from the caller's generator; a fixed-L
    // planner draws one. Rerun each L with the generator in the same state.
    use rand::Rng;
    let fixed2 = ipso_ppg(30, config(WaypointCount::Fixed(2)))
        .unwrap()
        .plan(&req, &mut sead_swarm::rng_from_seed(4))
        .unwrap();
    let mut rng3 = sead_swarm::rng_from_seed(4);
    let _: u64 = rng3.random();
    let fixed3 = ipso_ppg(30, config(WaypointCount::Fixed(3)))
        .unwrap()
        .plan(&req, &mut rng3)
        .unwrap();
    let best = if fixed3.stats.length_m < fixed2.stats.length_m && fixed3.status.is_exact() {
        &fixed3
    } else {
        &fixed2
    };
    assert_eq!(out.waypoints, best.waypoints);
    assert_eq!(
        out.stats.evaluations,
        fixed2.stats.evaluations + fixed3.stats.evaluations
    );
}

#[test]
fn sas_rrt_steps_stay_within_its_range() {
    let field = crossing_field();
    let req = PlanRequest::new(crossing_start(), crossing_goal(), &field, 600.0);
    let p = SasRrt::new(
        RrtParams::paper().with_max_iterations(6_000),
        SasParams::paper(),
    )
    .unwrap();
    let out = p.plan(&req, &mut sead_swarm::rng_from_seed(8)).unwrap();
    assert!(out.status.is_exact());
    let w = &out.waypoints;
    let steps: Vec<f64> = w.windows(2).map(|s| s[0].distance(s[1])).collect();
    // Every tree edge is between 0.15 and 0.3 km except the last (to the goal, <= 0.2 km)
    // and edges that reached their sample early.
    assert!(steps.iter().all(|&d| d <= 300.0 + 1e-6));
    assert!(*steps.last().unwrap() <= 200.0 + 1e-6);
    assert!(steps.iter().filter(|&&d| d > 150.0 + 1e-6).count() > steps.len() / 2);
    assert!(!path::polyline_intersects(&field, w));
}

#[test]
fn rrt_family_respects_the_iteration_budget() {
    let field = crossing_field();
    let req = PlanRequest::new(crossing_start(), crossing_goal(), &field, 600.0);
    let paper = RrtParams::paper();
    let planners: Vec<Box<dyn Planner>> = vec![
        Box::new(sead_ppg::Rrt::new(paper).unwrap()),
        Box::new(SasRrt::new(paper, SasParams::paper()).unwrap()),
    ];
    for p in planners {
        let out = p.plan(&req, &mut sead_swarm::rng_from_seed(1)).unwrap();
        assert!(out.stats.iterations <= 500);
        assert!(out.stats.tree_size <= 501);
        match out.status {
            PlanStatus::Exact => assert!(out.stats.iterations <= 500),
            PlanStatus::Infeasible {
                reason:
                    sead_ppg::InfeasibleReason::BudgetExhausted {
                        iterations,
                        closest_m,
                    },
            } => {
                assert_eq!(iterations, 500);
                assert!(closest_m > 200.0);
            }
            other => panic!("{}: {other:?}", p.name()),
        }
    }
}

#[test]
fn the_factory_builds_every_kind_under_its_table_name() {
    let planners = six_planners(PathObjective::Polyline);
    for (kind, planner) in sead_ppg::PlannerKind::ALL.iter().zip(&planners) {
        assert_eq!(planner.name(), kind.display_name());
        assert_eq!(kind.is_swarm(), kind.display_name().ends_with("PPG"));
    }
}

#[test]
fn errors_do_not_print_their_source_twice() {
    let config = sead_ppg::PlannerConfig {
        population: 0,
        ..Default::default()
    };
    for kind in [
        sead_ppg::PlannerKind::IbatsPpg,
        sead_ppg::PlannerKind::IpsoPpg,
    ] {
        let Err(err) = sead_ppg::build_planner(kind, &config) else {
            panic!("population 0 must be rejected by {}", kind.name());
        };
        let source = std::error::Error::source(&err).expect("the swarm error is the source");
        assert!(
            !err.to_string().contains(&source.to_string()),
            "{err} repeats {source}"
        );
    }
}
