//! Same seed, same path, whatever the number of rayon threads.

use sead_ppg::{PathObjective, PlanOutcome, PlanRequest};

use crate::common::*;

fn plans(threads: usize) -> Vec<PlanOutcome> {
    let field = crossing_field();
    let req = PlanRequest::new(crossing_start(), crossing_goal(), &field, 600.0);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        six_planners(PathObjective::Polyline)
            .iter()
            .map(|p| {
                let mut out = p.plan(&req, &mut sead_swarm::derive_rng(5, 1)).unwrap();
                out.stats.elapsed = std::time::Duration::ZERO;
                out
            })
            .collect()
    })
}

#[test]
fn same_seed_gives_same_paths_with_one_and_two_threads() {
    let one = plans(1);
    let two = plans(2);
    assert_eq!(one.len(), 6);
    for (a, b) in one.iter().zip(&two) {
        assert_eq!(a, b);
    }
    // And a different seed gives a different swarm path.
    let field = crossing_field();
    let req = PlanRequest::new(crossing_start(), crossing_goal(), &field, 600.0);
    let planners = six_planners(PathObjective::Polyline);
    let other = planners[1]
        .plan(&req, &mut sead_swarm::derive_rng(5, 2))
        .unwrap();
    assert_ne!(other.waypoints, one[1].waypoints);
}
