//! Every path of status exact has zero exposure: by exact queries and by dense sampling.

use sead_ppg::{PathObjective, PlanRequest, PlanStatus, path};

use crate::common::*;

fn check_exact_paths(objective: PathObjective, safety_radius_m: f64) {
    let field = crossing_field();
    // The request takes the field inflated by the safety radius.
    let planning = field.with_margin(safety_radius_m).unwrap();
    let req = PlanRequest::new(crossing_start(), crossing_goal(), &planning, 600.0);
    let mut exact = 0;
    for planner in six_planners(objective) {
        for seed in 0..3u64 {
            let mut rng = sead_swarm::derive_rng(11, seed);
            let out = planner.plan(&req, &mut rng).unwrap();
            if out.status != PlanStatus::Exact {
                continue;
            }
            exact += 1;
            let w = &out.waypoints;
            assert_eq!(w.first(), Some(&req.start.position), "{}", planner.name());
            assert_eq!(w.last(), Some(&req.goal.position), "{}", planner.name());
            assert_eq!(out.stats.nodes, w.len());
            assert!((out.stats.length_m - path::polyline_length_m(w)).abs() < 1e-6);
            assert!(
                !path::polyline_intersects(&planning, w),
                "{}",
                planner.name()
            );
            assert_eq!(
                path::polyline_exposure_m(&planning, w),
                0.0,
                "{}",
                planner.name()
            );
            assert!(
                polyline_samples_free(&planning, w, 5.0),
                "{}",
                planner.name()
            );
            // The raw field is a subset of the inflated one.
            assert!(polyline_samples_free(&field, w, 5.0));
            if safety_radius_m > 0.0 {
                // Dense check of the margin itself.
                for pair in w.windows(2) {
                    let n = (pair[0].distance(pair[1]) / 10.0).ceil().max(1.0) as usize;
                    for k in 0..=n {
                        let q = pair[0].lerp(pair[1], k as f64 / n as f64);
                        assert!(field.clearance_m(q) >= safety_radius_m - 1e-6);
                    }
                }
            }
            if objective == PathObjective::DubinsChain && planner.name().ends_with("PPG") {
                let chain = path::smooth(&req, w).unwrap();
                assert!(!path::chain_intersects(&planning, &chain));
                assert_eq!(path::chain_exposure_m(&planning, &chain), 0.0);
                let n = (chain.length_m() / 5.0).ceil() as usize;
                for k in 0..=n {
                    let pose = chain.pose_at(chain.length_m() * k as f64 / n as f64);
                    assert!(
                        !planning.contains(pose.position),
                        "{} at {k}/{n}",
                        planner.name()
                    );
                }
            }
        }
    }
    // The test must exercise something: most plans on this field succeed.
    assert!(exact >= 12, "only {exact} exact plans of 18");
}

#[test]
fn exact_paths_have_zero_exposure_polyline_objective() {
    check_exact_paths(PathObjective::Polyline, 0.0);
}

#[test]
fn exact_paths_have_zero_exposure_with_safety_radius() {
    check_exact_paths(PathObjective::Polyline, 150.0);
}

#[test]
fn exact_swarm_paths_have_threat_free_dubins_chains() {
    check_exact_paths(PathObjective::DubinsChain, 0.0);
}
