//! `Problem::cost_below` of the waypoint problem: the exact fitness below the bound, a
//! value at or above the bound otherwise, on both objectives and on random decision
//! vectors (feasible or not), with bounds around the exact fitness, at its floors and ties.

use proptest::prelude::*;
use sead_dubins::{DubinsChain, PointAtNext};
use sead_geom::{Aabb, Point2, Pose2, ThreatField, ThreatSpec};
use sead_ppg::{PAPER_PENALTY_DELTA, PathObjective, WaypointProblem};
use sead_swarm::Problem;

use crate::common::{crossing_field, crossing_goal, crossing_start};

fn problem(field: &ThreatField, l: usize, objective: PathObjective) -> WaypointProblem<'_> {
    let region = Aabb {
        min: Point2::new(0.0, 0.0),
        max: Point2::new(12_000.0, 12_000.0),
    };
    WaypointProblem::new(
        field,
        crossing_start(),
        crossing_goal(),
        l,
        region,
        PAPER_PENALTY_DELTA,
        objective,
        400.0,
        8,
    )
}

/// The bounds to try for an exact fitness `c`: ties, the neighbouring floats, and
/// bounds below and above by a few relative steps (the floors of the lengths and of the
/// penalties).
fn bounds_around(c: f64, scales: &[f64]) -> Vec<f64> {
    let mut out = vec![
        c,
        f64::from_bits(c.to_bits() + 1),
        f64::from_bits(c.to_bits() - 1),
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
    ];
    for s in scales {
        out.push(c * (1.0 + s));
        out.push(c * (1.0 - s));
        out.push(c - s * PAPER_PENALTY_DELTA);
        out.push(c + s * PAPER_PENALTY_DELTA);
    }
    out
}

fn check(p: &WaypointProblem<'_>, x: &[f64], extra: f64) -> Result<(), TestCaseError> {
    let exact = p.cost(x);
    let mut bounds = bounds_around(exact, &[1e-12, 1e-9, 1e-6, 1e-3, 0.1, 0.5, 2.0]);
    bounds.push(extra);
    for bound in bounds {
        let got = p.cost_below(x, bound);
        if exact < bound {
            prop_assert_eq!(got.to_bits(), exact.to_bits(), "bound {}", bound);
        } else {
            prop_assert!(got >= bound, "bound {bound}: got {got}, exact {exact}");
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Random vectors: mostly infeasible (waypoints or segments in a threat), some with
    /// coincident waypoints (zero-length legs).
    #[test]
    fn bounded_cost_is_exact_below_the_bound(
        l in 1usize..=6,
        coords in prop::collection::vec(0.0f64..12_000.0, 12),
        duplicate in any::<bool>(),
        extra in 0.0f64..5.0e6,
    ) {
        let field = crossing_field();
        let mut x: Vec<f64> = coords[..2 * l].to_vec();
        if duplicate && l >= 2 {
            x[2] = x[0];
            x[3] = x[1];
        }
        for objective in [PathObjective::Polyline, PathObjective::DubinsChain] {
            check(&problem(&field, l, objective), &x, extra)?;
        }
    }

    /// Feasible vectors (from the problem's own initialisation), where the chain length and
    /// the chain hits decide.
    #[test]
    fn bounded_cost_is_exact_below_the_bound_on_feasible_vectors(
        l in 1usize..=5,
        seed in any::<u64>(),
        extra in 10_000.0f64..40_000.0,
    ) {
        let field = crossing_field();
        for objective in [PathObjective::Polyline, PathObjective::DubinsChain] {
            let p = problem(&field, l, objective);
            let mut x = vec![0.0; 2 * l];
            if p.feasible_individual(&mut sead_swarm::rng_from_seed(seed), &mut x) {
                check(&p, &x, extra)?;
            }
        }
    }
}

/// A chain longer than the legs kept between the length and the hit count computes the
/// rest again: the fitness equals the independent chain of sead-dubins (length and hits),
/// also when a leg beyond the kept ones cuts into a threat while the polyline is clear.
#[test]
fn bounded_cost_of_a_long_chain_matches_the_dubins_chain() {
    // A zigzag along the x axis with 20 waypoints; a disc placed where the 19th leg (one
    // that is computed again) strays farthest from the polyline, with a radius of half that
    // distance: the polyline stays clear and the chain cuts into it.
    let l = 20;
    let x: Vec<f64> = (1..=l)
        .flat_map(|i| [600.0 * i as f64, if i % 2 == 0 { 1_500.0 } else { 2_500.0 }])
        .collect();
    let start = Pose2::new(0.0, 2_000.0, 0.0);
    let goal = Pose2::new(13_000.0, 2_000.0, 0.0);
    let waypoints: Vec<Point2> = x.chunks(2).map(|c| Point2::new(c[0], c[1])).collect();
    let chain = DubinsChain::through(start, &waypoints, goal, 400.0, &PointAtNext).unwrap();
    let polyline: Vec<Point2> = std::iter::once(start.position)
        .chain(waypoints.iter().copied())
        .chain(std::iter::once(goal.position))
        .collect();
    let off_polyline = |q: Point2| {
        polyline
            .windows(2)
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                let t = ((q - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
                q.distance(a + (b - a) * t)
            })
            .fold(f64::INFINITY, f64::min)
    };
    let (farthest, off_m) = chain.legs()[18]
        .sample(5.0)
        .unwrap()
        .into_iter()
        .map(|pose| (pose.position, off_polyline(pose.position)))
        .fold((Point2::ORIGIN, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    assert!(off_m > 20.0, "{off_m}");
    let field = ThreatField::from_specs(
        &[ThreatSpec::Circle {
            center_m: [farthest.x, farthest.y],
            radius_m: 0.5 * off_m,
        }],
        0.0,
    )
    .unwrap();
    let region = Aabb {
        min: Point2::new(-1_000.0, -1_000.0),
        max: Point2::new(14_000.0, 5_000.0),
    };
    let p = WaypointProblem::new(
        &field,
        start,
        goal,
        l,
        region,
        PAPER_PENALTY_DELTA,
        PathObjective::DubinsChain,
        400.0,
        8,
    );
    let hits_per_leg: Vec<usize> = chain
        .legs()
        .iter()
        .map(|leg| {
            leg.primitives_iter()
                .map(|q| field.count_intersecting(&q))
                .sum()
        })
        .collect();
    assert!(hits_per_leg[18] > 0, "{hits_per_leg:?}");
    let t = p.terms(&x);
    assert_eq!(t.segment_hits, Some(0));
    assert_eq!(t.chain_hits, Some(hits_per_leg.iter().sum()));
    assert!((t.length_m - chain.length_m()).abs() < 1e-6);
    let exact = p.cost(&x);
    assert_eq!(exact, t.fitness);
    assert_eq!(p.cost_below(&x, f64::INFINITY), exact);
    assert_eq!(p.cost_below(&x, exact * 2.0), exact);
    assert!(p.cost_below(&x, exact) >= exact);
    assert!(p.cost_below(&x, t.length_m + 1.0) >= t.length_m + 1.0);
}
